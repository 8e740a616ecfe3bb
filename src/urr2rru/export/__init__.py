"""Exports of the mechanism to other tools: a MuJoCo model (MJCF, :mod:`.mjcf`) with its
four loops closed and the package's joint-angle conventions (:data:`.mjcf.CONVENTIONS`),
and the MuJoCo-side readings of it (:mod:`.simulation`, which imports ``mujoco`` when it
is called: ``pip install urr2rru[sim]``)."""

from .mjcf import CONVENTIONS
from .mjcf import ELBOW_ACTUATORS
from .mjcf import ELBOW_JOINTS
from .mjcf import ELBOW_LOCKS
from .mjcf import HINGES
from .mjcf import LENGTH_SCALE
from .mjcf import WELDS
from .mjcf import AngleConvention
from .mjcf import conventions_table
from .mjcf import hinge_angles
from .mjcf import home_pose
from .mjcf import mjcf_model
from .mjcf import write_mjcf

__all__ = ["CONVENTIONS", "ELBOW_ACTUATORS", "ELBOW_JOINTS", "ELBOW_LOCKS", "HINGES",
           "LENGTH_SCALE", "WELDS", "AngleConvention", "conventions_table", "hinge_angles",
           "home_pose", "mjcf_model", "write_mjcf"]
