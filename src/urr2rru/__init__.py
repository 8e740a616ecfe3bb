"""urr2rru: a reproducible companion to Wang & Zhang (2018), kinematics of the
redundantly actuated 2URR-2RRU parallel mechanism.

The public API: the design (:class:`Design`, :data:`PAPER_DESIGN`), the position
analysis (:func:`inverse_kinematics`, :func:`input_angles`, :func:`forward_kinematics`),
the velocity matrices and Jacobians (:func:`velocity_matrices`, :func:`input_jacobian`,
:func:`actuated_joint_jacobian`), the singularity and workspace searches
(:func:`search_box`, :func:`workspace_search`), the transmission index
(:func:`local_transmission_index`) and the constraint indices of the three-actuator subsets
(:func:`constraint_indices`), a design's indices over its workspace
(:func:`evaluate_design`, the list :data:`INDICES`), the MuJoCo export (:func:`mjcf_model`,
:func:`write_mjcf`; the simulation helpers in ``urr2rru.export.simulation``) and the error
types. Each function's docstring has an example that runs in the tests. Everything else is
in the section modules (``urr2rru.position``, ``urr2rru.workspace`` ...) and in the layers that
mirror the paper's sections: ``urr2rru.paper`` (printed values), ``urr2rru.errata``,
``urr2rru.figures``, ``urr2rru.cli``.
"""

from .constraint import constraint_indices
from .design import INDICES
from .design import evaluate as evaluate_design
from .errors import DerivationError
from .errors import GridTooLargeError
from .errors import InvalidDesignError
from .errors import InvalidOptionError
from .errors import InvalidPoseError
from .errors import InvalidScrewError
from .errors import MissingDependencyError
from .errors import NoSolutionError
from .errors import OutputError
from .errors import UnreachablePoseError
from .errors import Urr2rruError
from .export import mjcf_model
from .export import write_mjcf
from .geometry import DEFAULT_MODES
from .geometry import MODES
from .geometry import PAPER_DESIGN
from .geometry import Design
from .position import ForwardSolution
from .position import InverseSolution
from .position import forward_kinematics
from .position import input_angles
from .position import inverse_kinematics
from .singularity import search_box
from .transmission import local_transmission_index
from .velocity import actuated_joint_jacobian
from .velocity import input_jacobian
from .velocity import velocity_matrices
from .workspace import WorkspaceResult
from .workspace import search as workspace_search

__version__ = "0.1.0"

__all__ = ["DEFAULT_MODES", "INDICES", "MODES", "PAPER_DESIGN", "DerivationError", "Design",
           "ForwardSolution", "GridTooLargeError", "InvalidDesignError", "InvalidOptionError",
           "InvalidPoseError", "InvalidScrewError", "InverseSolution", "MissingDependencyError",
           "NoSolutionError", "OutputError", "UnreachablePoseError", "Urr2rruError",
           "WorkspaceResult", "__version__", "actuated_joint_jacobian", "constraint_indices",
           "evaluate_design",
           "forward_kinematics", "input_angles", "input_jacobian",
           "inverse_kinematics", "local_transmission_index", "mjcf_model", "search_box",
           "velocity_matrices", "workspace_search", "write_mjcf"]
