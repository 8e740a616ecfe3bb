"""Workspace (paper §6, eqs 35–37): the conditions of §6 (1)–(4) (:mod:`.conditions`) and
the grid search of Fig. 8 (:mod:`.search`)."""

from .conditions import READING_LABELS
from .conditions import READINGS
from .conditions import SINGULARITY_MARGIN
from .conditions import VARIANTS
from .conditions import branch_link_distance
from .conditions import branch_plane_angles
from .conditions import branch_points
from .conditions import eq37_box
from .conditions import inverse_singularity_measure
from .conditions import joint_angles
from .conditions import largest_joint_angle
from .conditions import link_distance_of_points
from .conditions import lowest_z0_derived
from .conditions import reach_and_regular
from .conditions import segment_distance
from .conditions import singular_loci_residuals
from .conditions import tool_tip_jacobian_determinant
from .conditions import wide_box
from .search import WorkspaceResult
from .search import search
from .search import search_lattice

__all__ = ["READINGS", "READING_LABELS", "SINGULARITY_MARGIN", "VARIANTS", "WorkspaceResult",
           "branch_link_distance", "branch_plane_angles", "branch_points", "eq37_box",
           "inverse_singularity_measure", "joint_angles", "largest_joint_angle",
           "link_distance_of_points",
           "lowest_z0_derived", "reach_and_regular", "search", "search_lattice", "segment_distance",
           "singular_loci_residuals", "tool_tip_jacobian_determinant", "wide_box"]
