"""Position analysis (paper §3): the inverse kinematics (§3.1, :mod:`.inverse`), its fast
batch kernel (:mod:`.kernel`), the forward kinematics (§3.2, :mod:`.forward`) and the
numerical examples of §3.3, Tables 1–2 recomputed (:mod:`.examples`), and the forward
kinematics certified by ball arithmetic (:mod:`.certify`, python-flint imported lazily)."""

from ..geometry import BRANCH_INPUT_NAMES
from ..geometry import DEFAULT_MODES
from ..geometry import MODES
from .certify import certify_forward_kinematics
from .forward import EXACT_PRECISION
from .forward import INPUT_TOLERANCE
from .forward import SOLUTION_BOUND
from .forward import ForwardBatch
from .forward import ForwardSolution
from .forward import branch_equation_coefficients
from .forward import forward_kinematics
from .forward import forward_kinematics_batch
from .forward import pair_resultant_polynomial
from .inverse import InverseSolution
from .inverse import inverse_kinematics
from .inverse import joint_points
from .inverse import loop_closure_residual
from .kernel import BACKENDS
from .kernel import input_angles
from .kernel import kernel_backend

__all__ = ["BACKENDS", "BRANCH_INPUT_NAMES", "DEFAULT_MODES", "EXACT_PRECISION",
           "INPUT_TOLERANCE", "MODES",
           "SOLUTION_BOUND", "ForwardBatch", "ForwardSolution", "InverseSolution",
           "branch_equation_coefficients", "certify_forward_kinematics", "forward_kinematics",
           "forward_kinematics_batch",
           "input_angles", "inverse_kinematics", "joint_points", "kernel_backend",
           "loop_closure_residual",
           "pair_resultant_polynomial"]
