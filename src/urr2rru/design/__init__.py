"""The design space (beyond the paper): normalization (:mod:`.space`), the list of the
indices computed over a workspace (:mod:`.indices`), the metrics of one design over its
workspace (:mod:`.metrics`), the self-motions of the paper's input model
for a general design (:mod:`.self_motion`), the atlas sweep over designs with any
executor (:mod:`.sweep`) and the Pareto fronts and constrained optima (:mod:`.front`)."""

from .indices import INDICES
from .indices import Index
from .indices import WorkspaceSample
from .indices import describe_indices
from .metrics import DEFAULT_GRID
from .metrics import GAMMA_READINGS
from .metrics import GOOD_TRANSMISSION
from .metrics import LINK_DIAMETER
from .metrics import WORKSPACE_READINGS
from .metrics import DesignMetrics
from .metrics import PoseGrid
from .metrics import evaluate
from .metrics import links_between_plates
from .metrics import workspace_grid
from .self_motion import SelfMotion
from .self_motion import beta_zero_rank_drop_heights
from .self_motion import rank_drop_in_workspace
from .self_motion import self_motion_families
from .self_motion import self_motion_in_workspace
from .space import DESIGN_BOX
from .space import HELD
from .space import PAPER_RATIOS
from .space import assemblable
from .space import design_from_ratios
from .space import normalization
from .space import ratio_axes
from .space import ratios
from .space import scaled

__all__ = ["DEFAULT_GRID", "DESIGN_BOX", "GAMMA_READINGS", "GOOD_TRANSMISSION", "HELD",
           "INDICES", "LINK_DIAMETER", "PAPER_RATIOS", "WORKSPACE_READINGS",
           "DesignMetrics", "Index", "PoseGrid", "SelfMotion", "WorkspaceSample",
           "assemblable", "beta_zero_rank_drop_heights", "describe_indices",
           "design_from_ratios", "evaluate", "links_between_plates", "normalization",
           "rank_drop_in_workspace", "ratio_axes", "ratios", "scaled",
           "self_motion_families", "self_motion_in_workspace", "workspace_grid"]
