"""Stiffness and accuracy of the overconstrained, redundantly actuated machine (beyond the
paper): the 6×6 stiffness by virtual joints (:mod:`.model`), how joint tolerances and
actuator errors move the tool tip (:mod:`.accuracy`) and their maps over the workspace
(:mod:`.maps`)."""

from .accuracy import *  # noqa: F403
from .accuracy import __all__ as _accuracy_all
from .maps import *  # noqa: F403
from .maps import __all__ as _maps_all
from .model import *  # noqa: F403
from .model import __all__ as _model_all

__all__ = list(_model_all) + list(_accuracy_all) + list(_maps_all)
