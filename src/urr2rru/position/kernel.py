"""The batch inverse kinematics: the four input angles only, fast (paper eq 20).

:func:`input_angles` computes what :func:`urr2rru.position.inverse.inverse_kinematics`
returns as ``theta``, block by block over a batch of poses: with the optional compiled
kernel (``_ikkernel.c``, one fused, vectorized C loop: the one deliberate second copy
of the chord formulas of :func:`urr2rru.geometry.chord_components`, held to it by a
parity test) or with numpy (the same formulas through
:func:`urr2rru.geometry.chord_components` and :func:`urr2rru.geometry.branch_links`).
"""

from __future__ import annotations

import numpy as np

from ..checks import check_threads
from ..compiled import BACKENDS
from ..compiled import ik_kernel
from ..compiled import kernel_backend
from ..errors import InvalidOptionError
from ..errors import UnreachablePoseError
from ..geometry import BRANCH_SIGN
from ..geometry import DEFAULT_MODES
from ..geometry import PAPER_DESIGN
from ..geometry import STRETCH_TOLERANCE
from ..geometry import Z0_MIN
from ..geometry import Design
from ..geometry import check_design
from ..geometry import check_modes
from ..geometry import check_pose
from ..geometry import chord_components
from ..geometry import mode_signs
from ..geometry import stretch_slack
from ..grid import refuse_out_of_memory
from ..parallel import fan_out
from .inverse import inverse_kinematics

__all__ = ["BACKENDS", "input_angles", "kernel_backend"]


def _block_is_valid(b, g, z):
    """Cheap check of a block (reductions only): |beta|, |gamma| < pi/2 and z0 > 0.

    NaN propagates through the reductions (the check fails); a non-finite z0 that
    passes is caught by the reach check of the kernel."""
    extreme = np.array([b.max(), -b.min(), g.max(), -g.min()])
    return bool(np.max(extreme) < np.pi / 2 and z.min() > 0)


def _numpy_block(b, g, z, out, design, signs):
    """One block of :func:`input_angles` with numpy (writes ``out``, (4, n)).

    For a chord (h, v) of length r, with k = s sqrt(4l^2/r^2 - 1), the distal link is
    d = ((h + k v)/2, (v - k h)/2) (:func:`urr2rru.geometry.branch_links`), so
    psi = atan2(v - k h, h + k v) (atan2 is invariant to the positive factor 1/2).
    Returns False if some entry of the block is invalid or unreachable.
    """
    if not _block_is_valid(b, g, z):
        return False
    chords = chord_components(design, np.cos(b), np.sin(b), np.cos(g), np.sin(g), z)
    limit = -2.0 * STRETCH_TOLERANCE
    for i, (h, v) in enumerate(chords):
        k2 = stretch_slack(design, h, v)
        low, high = k2.min(), k2.max()
        if not (high < np.inf) or not (low >= limit):  # r = 0, NaN or unreachable
            return False
        k = signs[i] * np.sqrt(np.maximum(k2, 0.0))
        y, x = v - k * h, h + k * v
        np.arctan2(y, x if BRANCH_SIGN[i] > 0 else -x, out=out[i])  # theta23 = pi - psi2
    return True


def _compiled_block(kernel, design, signs):
    l, e1, e2 = float(design.l), float(design.e1), float(design.e2)
    signs = tuple(float(x) for x in signs)

    def block(b, g, z, out):
        return kernel.input_angles(b, g, z, out[0], out[1], out[2], out[3],
                                   l, e1, e2, signs) == 0
    return block


@refuse_out_of_memory("input angles")
def input_angles(beta, gamma, z0, design: Design = PAPER_DESIGN, modes=DEFAULT_MODES,
                 chunk=65536, threads=None, backend="auto"):
    """The four input angles [theta13, theta23, theta32, theta42] only (eq 20), fast.

    The same values as ``inverse_kinematics(...).theta`` (tested to 1e-12 rad, for
    both kernels), computed block by block of ``chunk`` poses on ``threads`` threads
    (:func:`urr2rru.parallel.fan_out`). ``backend`` is "compiled" (``_ikkernel.c``),
    "numpy" or "auto" (the compiled one if it was built, see
    :func:`urr2rru.compiled.kernel_backend`).
    Invalid or unreachable poses raise the same errors as :func:`inverse_kinematics`.

    Parameters
    ----------
    beta, gamma : array_like
        Platform rotations [rad]; z0 : array_like, height [mm] (broadcast together).
    design : Design; modes : the assembly modes (default every elbow out).
    chunk, threads, backend
        Block size, threads and kernel (above).

    Returns
    -------
    numpy.ndarray
        (..., 4) [theta13, theta23, theta32, theta42] [rad].

    Examples
    --------
    Two poses at once, in degrees (the second is the paper's Table 2, first row):

    >>> import numpy as np
    >>> theta = input_angles(np.radians([5.0, 12.40]), np.radians([-10.0, 30.99]),
    ...                      [550.0, 603.02])
    >>> np.round(np.degrees(theta), 2).tolist()
    [[35.77, 155.19, 29.99, 31.26], [20.0, 120.0, 40.0, 40.99]]
    """
    modes = check_modes(modes)
    check_design(design)
    threads = check_threads(threads)
    signs = mode_signs(modes)
    kernel = ik_kernel(backend)
    if isinstance(chunk, bool) or not isinstance(chunk, (int, np.integer)) or chunk < 1:
        raise InvalidOptionError(f"chunk must be a positive integer, got {chunk!r}")
    try:
        arrays = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (beta, gamma, z0)))
    except (TypeError, ValueError):
        check_pose(beta, gamma, z0)  # raises the package's error
        raise
    shape = arrays[0].shape
    b, g, z = (np.ascontiguousarray(a).reshape(-1) for a in arrays)
    out = np.empty((4, b.size))  # branch-major: each branch writes a contiguous row
    if kernel is not None:
        block = _compiled_block(kernel, design, signs)
    else:
        def block(b, g, z, out):
            return _numpy_block(b, g, z, out, design, signs)

    def run(starts):
        with np.errstate(all="ignore"):  # invalid values are detected, not warned about
            return all(block(b[s:s + chunk], g[s:s + chunk], z[s:s + chunk],
                             out[:, s:s + chunk]) for s in starts)

    starts = range(0, b.size, chunk)
    if b.size and not (z >= Z0_MIN * design.l).all():  # the height domain FK shares
        inverse_kinematics(b, g, z, design, modes=modes)
    if not all(fan_out(run, starts, threads if b.size >= 2 * chunk else 1, dynamic=True)):
        # let the full routine name the pose, the branch and the reason
        inverse_kinematics(b, g, z, design, modes=modes)
        raise UnreachablePoseError("a branch cannot reach a pose")  # pragma: no cover
    return out.T.reshape(shape + (4,))
