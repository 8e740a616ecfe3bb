"""Exception types of the package: one per kind of failure.

All derive from :class:`ValueError` so that callers who do not care about the
kind can catch one type.
"""


class Urr2rruError(ValueError):
    """Base class of every error raised on purpose by the package."""


class InvalidDesignError(Urr2rruError):
    """The mechanism's dimensions are impossible (non-positive, non-finite,
    or such that no pose can be reached)."""


class InvalidPoseError(Urr2rruError):
    """A pose or an input angle is outside the domain of the model: NaN,
    infinite, z0 <= 0, |beta| >= 90 deg, or a value that looks like degrees
    where radians are expected."""


class InvalidOptionError(Urr2rruError):
    """A keyword option has a value outside its documented choices or range (an
    assembly mode, a reading, a kernel backend, a block size, a grid step ...)."""


class UnreachablePoseError(Urr2rruError):
    """A branch cannot close its loop at the requested pose: the distance
    from its base joint to its platform joint exceeds the reach 2l."""

    def __init__(self, message, branch=None, index=None):
        super().__init__(message)
        self.branch = branch
        self.index = index


class InvalidScrewError(Urr2rruError):
    """A screw or screw system is malformed: wrong shape, non-finite entries, a zero axis
    direction, a length scale that is not a positive length."""


class GridTooLargeError(Urr2rruError):
    """A grid would exceed its documented size limit. Raised before anything is allocated;
    the message names the grid, its estimated size (poses and memory) and the limit, and
    how to raise it (``max_poses=`` in the API, ``--max-poses`` on the command line). Also
    raised for an atlas whose estimated work exceeds its limit (``max_total_poses=``,
    ``--max-total-poses``), and by the batch entry points without a grid (inverse and
    forward kinematics, input angles, velocity matrices) when a batch runs out of memory,
    instead of a bare :class:`MemoryError`."""

    def __init__(self, message, poses=None, limit=None):
        super().__init__(message)
        self.poses = poses
        self.limit = limit


class NoSolutionError(Urr2rruError):
    """A forward problem has no real solution that satisfies the inputs."""


class DerivationError(Urr2rruError):
    """An invariant of a symbolic derivation does not hold (a bug, or a sympy that
    simplifies differently): raised instead of a bare ``assert``, which ``python -O``
    would drop."""


class OutputError(Urr2rruError):
    """An output file cannot be written (a missing directory, no permission, a full disk):
    the message names the file and the reason (the command line exits with status 1)."""


class MissingDependencyError(Urr2rruError):
    """An optional dependency is not installed (``mujoco`` for the simulation helpers,
    ``python-flint`` for the certified forward kinematics): the message says how to install
    it (e.g. ``pip install urr2rru[sim]``)."""
