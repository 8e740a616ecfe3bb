"""Position analysis (paper §3, eqs 16–26): inverse and forward kinematics.

Every branch is a planar two-link chain of equal links l in its branch plane
(eq 16). In that plane the chord from the base joint B_i to the platform joint
A_i has a horizontal component h_i (towards the mechanism's centre) and a
vertical one v_i (downwards), see :func:`urr2rru.geometry.branch_chords`. With
psi_i the absolute angle of the distal link measured from the inward horizontal
towards Z, eliminating the proximal link gives the scalar loop equation of the
branch (eqs 21–24)

    h_i^2 + v_i^2 - 2 l (h_i cos psi_i + v_i sin psi_i) = 0.

The paper's input angles are psi measured from its own branch axes (eq 16):
theta13 = psi_1, theta23 = pi - psi_2 (measured from +Y, branch 2 points to -Y),
theta32 = psi_3 and theta42 = psi_4 (measured from -X, the reading under which
eqs 20 and 24 hold, see erratum ``a4-definition``).

Assembly modes. Each branch closes in two ways: the elbow (the actuated middle
joint) lies on the outer side of the chord B_iA_i, away from the central axis
(``"out"``), or on the inner side (``"in"``). The mode that reproduces the
paper's Table 1 is ``"out"`` for all four branches; in the signs of eq 20 it is
the printed '-' root for theta13, theta32, theta42 but the '+' root for theta23.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .errors import InvalidPoseError, NoSolutionError, UnreachablePoseError
from .geometry import PAPER_DESIGN, Design, base_points, branch_chords, check_pose

__all__ = [
    "MODES",
    "DEFAULT_MODES",
    "BRANCH_INPUT_NAMES",
    "InverseSolution",
    "inverse_kinematics",
    "input_angles",
    "kernel_backend",
    "BACKENDS",
    "loop_closure_residual",
    "branch_equation_coefficients",
    "pair_resultant_polynomial",
    "ForwardSolution",
    "forward_kinematics",
]

MODES = ("out", "in")
DEFAULT_MODES = ("out", "out", "out", "out")
BRANCH_INPUT_NAMES = ("theta13", "theta23", "theta32", "theta42")

# Unit vectors of each branch plane in the fixed frame: inward horizontal and
# downward direction. Branches 1, 2 have their downward axis turned about Y by
# -theta11 = beta (eq 11), so it depends on beta; see _branch_axes.
_INWARD = np.array([[0.0, 1.0, 0.0], [0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [-1.0, 0.0, 0.0]])


def _branch_axes(beta):
    """Inward and downward unit vectors of the four branch planes, (..., 4, 3) each."""
    beta = np.asarray(beta, float)
    sb, cb = np.sin(beta), np.cos(beta)
    zero, one = np.zeros_like(sb), np.ones_like(sb)
    down12 = np.stack([sb, zero, cb], -1)
    down34 = np.stack([zero, zero, one], -1)
    down = np.stack([down12, down12, down34, down34], -2)
    inward = np.broadcast_to(_INWARD, down.shape)
    return inward, down


def _wrap(angle):
    """Wrap angles to (-pi, pi]."""
    return np.pi - np.mod(np.pi - np.asarray(angle, float), 2 * np.pi)


def _check_modes(modes):
    if isinstance(modes, str):
        modes = (modes,) * 4
    modes = tuple(modes)
    if len(modes) != 4 or any(m not in MODES for m in modes):
        raise ValueError(f"modes must be four of {MODES}, got {modes!r}")
    return modes


@dataclass(frozen=True)
class InverseSolution:
    """Joint angles and points of the four branches at a batch of poses.

    Attributes
    ----------
    theta : (..., 4) actuated input angles [rad] in the paper's convention,
        [theta13, theta23, theta32, theta42] (eq 20): the absolute angle of each
        branch's distal link (eq 16).
    proximal : (..., 4) absolute angles of the proximal links [rad],
        [theta12, theta22, theta31, theta41] in the conventions of eq 16
        (theta41 measured from +X, as printed in eq 16).
    base_u : (..., 2) rotation of the branch planes of the URR branches about Y,
        [theta11, theta21] = [-beta, -beta] in the convention of eqs 11–12.
    joint : (..., 4) relative angle of each actuated middle joint [rad]: distal
        link angle minus proximal link angle, in the branch plane.
    elbows : (..., 4, 3) middle-joint (elbow) points in the fixed frame [mm].
    platform : (..., 4, 3) platform joint points A_i in the fixed frame [mm].
    modes : the assembly mode of each branch.
    """

    theta: np.ndarray
    proximal: np.ndarray
    base_u: np.ndarray
    joint: np.ndarray
    elbows: np.ndarray
    platform: np.ndarray
    modes: tuple


def _branch_angles(design, chords, modes, on_unreachable):
    """psi_distal, psi_proximal in each branch plane; NaN or raise where unreachable."""
    h, v = chords[..., 0], chords[..., 1]
    r = np.hypot(h, v)
    ratio = r / (2 * design.l)
    bad = (ratio > 1 + 1e-12) | (r == 0)
    if on_unreachable == "raise" and bad.any():
        for i in range(4):
            bad_i = bad[..., i]
            if bad_i.any():
                first = tuple(int(k) for k in np.argwhere(bad_i)[0]) if bad_i.ndim else ()
                dist = float(r[..., i][bad_i].flat[0])
                why = (f"|B{i + 1}A{i + 1}| = {dist:.3f} mm > 2l = {2 * design.l:g} mm, "
                       "the two links cannot span it" if dist > 0 else
                       f"A{i + 1} coincides with B{i + 1}, the branch angle is undefined")
                count = f" ({int(bad_i.sum())} of {bad_i.size} poses, first at index {first})" \
                    if bad_i.ndim else ""
                raise UnreachablePoseError(
                    f"branch {i + 1} cannot reach the pose: {why}{count}", branch=i + 1,
                    index=first)
    phi = np.arctan2(v, h)
    delta = np.arccos(np.clip(ratio, 0.0, 1.0))
    sign = np.array([1.0 if m == "out" else -1.0 for m in modes])
    psi_d = phi - sign * delta
    psi_p = phi + sign * delta
    if bad.any():
        psi_d = np.where(bad, np.nan, psi_d)
        psi_p = np.where(bad, np.nan, psi_p)
    return psi_d, psi_p


def inverse_kinematics(beta, gamma, z0, design: Design = PAPER_DESIGN, modes=DEFAULT_MODES,
                       on_unreachable="raise"):
    """Inverse position kinematics (eqs 19–20), vectorized over poses.

    Parameters
    ----------
    beta, gamma : array_like
        Platform rotations about Y and about u [rad] (eq 8); broadcast together.
    z0 : array_like
        Height of the platform origin below the base [mm], > 0.
    design : Design
        Dimensions (default: the paper's).
    modes : str or sequence of 4 str
        Assembly mode of each branch, ``"out"`` (default, reproduces Table 1)
        or ``"in"``.
    on_unreachable : {"raise", "nan"}
        ``"raise"`` (default) raises :class:`UnreachablePoseError` naming the
        first branch that cannot reach; ``"nan"`` marks those entries with NaN
        (explicit opt-in for batch searches such as the workspace).

    Returns
    -------
    InverseSolution
    """
    modes = _check_modes(modes)
    if on_unreachable not in ("raise", "nan"):
        raise ValueError("on_unreachable must be 'raise' or 'nan'")
    beta, gamma, z0 = check_pose(beta, gamma, z0)
    chords = branch_chords(design, beta, gamma, z0)
    psi_d, psi_p = _branch_angles(design, chords, modes, on_unreachable)
    flip = np.array([False, True, False, False])  # branch 2 measured from +Y = -inward
    theta = _wrap(np.where(flip, np.pi - psi_d, psi_d))
    flip_p = np.array([False, True, False, True])  # theta22 from +Y, theta41 from +X (eq 16)
    proximal = _wrap(np.where(flip_p, np.pi - psi_p, psi_p))
    inward, down = _branch_axes(beta)
    l = design.l
    B = base_points(design)
    elbows = B + l * (np.cos(psi_p)[..., None] * inward + np.sin(psi_p)[..., None] * down)
    platform = B + chords[..., 0, None] * inward + chords[..., 1, None] * down
    base_u = np.stack([-beta, -beta], -1)
    return InverseSolution(theta=theta, proximal=proximal, base_u=base_u,
                           joint=_wrap(psi_d - psi_p), elbows=elbows, platform=platform,
                           modes=modes)


def _cos_sin_half_tangent(x, c, s, t, u):
    """cos x -> c and sin x -> s from t = tan(x/2), in place (t, u: work buffers).

    One tan instead of a sin and a cos: cos x = (1 - t^2)/(1 + t^2), sin x = 2t/(1 + t^2).
    """
    np.multiply(x, 0.5, out=t)
    np.tan(t, out=t)
    np.multiply(t, t, out=u)
    np.add(u, 1.0, out=c)
    np.reciprocal(c, out=c)
    np.multiply(t, c, out=s)
    s *= 2.0
    np.subtract(1.0, u, out=u)
    np.multiply(u, c, out=c)


def _block_is_valid(b, g, z):
    """Cheap check of a block (reductions only): |beta|, |gamma| < pi/2 and z0 > 0.

    NaN propagates through the reductions (the check fails); a non-finite z0 that
    passes is caught later by the reach check of the kernel."""
    extreme = np.array([b.max(), -b.min(), g.max(), -g.min()])
    return bool(np.max(extreme) < np.pi / 2 and z.min() > 0)


def _input_angles_block(b, g, z, out, design, signs, buffers):
    """Kernel of :func:`input_angles` on one cache-sized block (writes ``out``, (4, n)).

    For a chord (h, v) of length r, with k = sqrt(4l^2/r^2 - 1) = q/r, the distal
    angle is psi = atan2(v -/+ h k, h +/- v k): phi -/+ delta of
    :func:`inverse_kinematics` with one arctan2 and one sqrt (atan2 is invariant
    to the positive scale r). Every operation writes into preallocated buffers.
    Returns False if some entry of the block is invalid or unreachable.
    """
    if not _block_is_valid(b, g, z):
        return False
    n = b.size
    cb, sb, cg, sg, w, x0, h, v, r, k, t, u = (x[:n] for x in buffers)
    l, e1, e2 = design.l, design.e1, design.e2
    L2 = 4 * l * l
    _cos_sin_half_tangent(b, cb, sb, t, u)
    _cos_sin_half_tangent(g, cg, sg, t, u)
    np.divide(z, cb, out=w)   # w = z0 sec(beta)
    np.multiply(w, sb, out=x0)  # x0 = z0 tan(beta)
    for i in range(4):
        # chords of geometry.branch_chords: (h, v) of branch i (branches 1, 2 share h)
        if i == 0:
            np.multiply(cg, -e1, out=h)
            h += e2
        elif i == 2:
            np.multiply(cb, -e1, out=h)
            h += e2
            h += x0
        elif i == 3:
            x0 *= 2.0
            h -= x0                  # e2 - e1 cos(beta) - x0
        if i < 2:
            np.multiply(sg, e1 if i == 1 else -e1, out=v)
            v += w
        else:
            np.multiply(sb, e1 if i == 2 else -e1, out=v)
            v += z
        np.multiply(h, h, out=r)
        np.multiply(v, v, out=t)
        r += t                       # r = |B_iA_i|^2
        np.divide(L2, r, out=k)
        k -= 1.0                     # (4l^2 - r^2) / r^2; < 0 unreachable, inf if r = 0
        low, high = k.min(), k.max()
        if not (high < np.inf) or low < -1e-12:
            return False
        if low < 0:                  # round-off at full stretch
            np.maximum(k, 0.0, out=k)
        np.sqrt(k, out=k)            # k = sqrt(4l^2 - r^2) / r
        np.multiply(h, k, out=t)
        np.multiply(v, k, out=u)
        if signs[i] > 0:             # out: psi = phi - delta
            np.subtract(v, t, out=t)
            np.add(h, u, out=u)
        else:                        # in: psi = phi + delta
            np.add(v, t, out=t)
            np.subtract(h, u, out=u)
        if i == 1:                   # theta23 = pi - psi2: atan2(sin psi, -cos psi)
            np.negative(u, out=u)
        np.arctan2(t, u, out=out[i])
    return True


def _compiled_kernel():
    """The compiled kernel module (``_ikkernel.c``), or None if it was not built."""
    try:
        from . import _ikkernel
    except ImportError:
        return None
    return _ikkernel


BACKENDS = ("auto", "compiled", "numpy")
"""Kernels of :func:`input_angles`: the compiled one if built, else numpy ("auto")."""


def kernel_backend():
    """Which kernel ``input_angles(..., backend="auto")`` uses: "compiled" or "numpy".

    "compiled" when the optional C kernel (``src/urr2rru/_ikkernel.c``, built at
    install when a C compiler is available, see ``setup.py``) can be imported.
    """
    return "compiled" if _compiled_kernel() is not None else "numpy"


def _compiled_block(kernel, design, signs):
    l, e1, e2 = float(design.l), float(design.e1), float(design.e2)
    signs = tuple(float(x) for x in signs)

    def block(b, g, z, out, buffers):
        return kernel.input_angles(b, g, z, out[0], out[1], out[2], out[3],
                                   l, e1, e2, signs) == 0
    return block


def input_angles(beta, gamma, z0, design: Design = PAPER_DESIGN, modes=DEFAULT_MODES,
                 chunk=65536, threads=None, backend="auto"):
    """The four input angles [theta13, theta23, theta32, theta42] only (eq 20), fast.

    The same values as ``inverse_kinematics(...).theta`` (tested to 1e-12 rad,
    for both kernels), computed block by block, on ``threads`` threads for large
    batches (both kernels release the GIL; default
    :func:`urr2rru._threads.default_threads`). ``backend`` is "compiled" (one
    fused, vectorized C loop per block, ``_ikkernel.c``), "numpy" (ufuncs into
    preallocated buffers, :func:`_input_angles_block`) or "auto" (the compiled one
    if it was built, see :func:`kernel_backend`). For batch work such as grids
    and benchmarks; invalid or unreachable poses raise the same errors as
    :func:`inverse_kinematics`. Returns shape (..., 4).
    """
    modes = _check_modes(modes)
    signs = [1.0 if m == "out" else -1.0 for m in modes]
    if backend not in BACKENDS:
        raise ValueError(f"backend must be one of {BACKENDS}, got {backend!r}")
    kernel = _compiled_kernel() if backend != "numpy" else None
    if backend == "compiled" and kernel is None:
        raise RuntimeError("the compiled IK kernel is not built (no C compiler at install?); "
                           "use backend='numpy' or 'auto'")
    try:
        arrays = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (beta, gamma, z0)))
    except ValueError:
        check_pose(beta, gamma, z0)  # raises the package's error
        raise
    shape = arrays[0].shape
    b, g, z = (np.ascontiguousarray(a).reshape(-1) for a in arrays)
    out = np.empty((4, b.size))  # branch-major: each branch writes a contiguous row
    starts = list(range(0, b.size, chunk))
    if kernel is not None:
        block = _compiled_block(kernel, design, signs)
        n_buffers = 0
    else:
        def block(b, g, z, out, buffers):
            return _input_angles_block(b, g, z, out, design, signs, buffers)
        n_buffers = 12

    def run(part):
        buffers = [np.empty(min(chunk, b.size)) for _ in range(n_buffers)]
        with np.errstate(all="ignore"):  # invalid values are detected, not warned about
            return all(block(b[s:s + chunk], g[s:s + chunk], z[s:s + chunk],
                             out[:, s:s + chunk], buffers) for s in part)

    if threads is None:
        from ._threads import default_threads
        threads = default_threads()
    if threads > 1 and b.size >= 2 * chunk:
        from concurrent.futures import ThreadPoolExecutor
        with ThreadPoolExecutor(threads) as pool:
            ok = all(pool.map(run, [starts[i::threads] for i in range(threads)]))
    else:
        ok = run(starts)
    if not ok:  # let the full routine name the pose, the branch and the reason
        inverse_kinematics(b, g, z, design, modes=modes)
        raise UnreachablePoseError("a branch cannot reach a pose")  # pragma: no cover
    return out.T.reshape(shape + (4,))


def _paper_to_psi(theta):
    """The paper's input angles [theta13, theta23, theta32, theta42] -> psi_i."""
    theta = np.asarray(theta, float)
    return np.stack([theta[..., 0], np.pi - theta[..., 1], theta[..., 2], theta[..., 3]], -1)


def loop_closure_residual(theta, beta, gamma, z0, design: Design = PAPER_DESIGN):
    """Back-substitution check of a pose against input angles, in millimetres.

    For each branch, go back from the platform joint A_i along the distal link
    at the given input angle to the elbow, and return |elbow - B_i| - l: zero
    exactly when the inputs close the loop at this pose (in some mode). Uses
    only the geometry (eqs 10, 16, 17), not the inverse-kinematics formulas.
    Shape (..., 4).
    """
    chords = branch_chords(design, beta, gamma, z0)
    psi = _paper_to_psi(theta)
    l = design.l
    eh = chords[..., 0] - l * np.cos(psi)
    ev = chords[..., 1] - l * np.sin(psi)
    return np.hypot(eh, ev) - l


# ---------------------------------------------------------------------------
# Forward kinematics
# ---------------------------------------------------------------------------
#
# With w = z0 sec(beta), the loop equation of each branch is a monic quadratic
# in w whose coefficients are linear in (1, sin phi, cos phi), phi = gamma for
# branches 1, 2 and phi = beta for branches 3, 4:
#
#     w^2 + (p0 + ps sin phi + pc cos phi) w + (q0 + qs sin phi + qc cos phi) = 0.
#
# Branches 1 and 2 thus involve (w, gamma) only, branches 3 and 4 (w, beta)
# only. The resultant of two such quadratics in w is a trigonometric polynomial
# of degree 3 in phi: a polynomial of degree 6 in t = tan(phi/2).

def branch_equation_coefficients(psi, branch_index, design: Design = PAPER_DESIGN):
    """Coefficients (p0, ps, pc, q0, qs, qc) of a branch's loop equation.

    ``psi`` is the branch-plane distal angle (see module docstring);
    ``branch_index`` is 0..3. Derived by hand from
    :func:`urr2rru.geometry.branch_chords` and tested against the symbolic
    derivation of :mod:`urr2rru.symbolic`.
    """
    l, e1, e2 = design.l, design.e1, design.e2
    cp, sp = np.cos(psi), np.sin(psi)
    q0 = e1 * e1 + e2 * e2 - 2 * l * e2 * cp
    qc = -2 * e1 * e2 + 2 * l * e1 * cp
    zero = np.zeros_like(cp)
    if branch_index == 0:
        return (-2 * l * sp, -2 * e1 + zero, zero, q0, 2 * l * e1 * sp, qc)
    if branch_index == 1:
        return (-2 * l * sp, 2 * e1 + zero, zero, q0, -2 * l * e1 * sp, qc)
    if branch_index == 2:
        return (zero, 2 * e2 - 2 * l * cp, -2 * l * sp, q0, -2 * l * e1 * sp, qc)
    if branch_index == 3:
        return (zero, -(2 * e2 - 2 * l * cp), -2 * l * sp, q0, 2 * l * e1 * sp, qc)
    raise ValueError("branch_index must be 0..3")


def _trig_to_poly(c0, cs, cc):
    """c0 + cs sin + cc cos, times (1 + t^2), as a polynomial in t (low order first)."""
    return np.array([c0 + cc, 2 * cs, c0 - cc])


def _trig_eval(coeffs, phi):
    c0, cs, cc = coeffs
    return c0 + cs * np.sin(phi) + cc * np.cos(phi)


def pair_resultant_polynomial(psi_a, psi_b, branches, design: Design = PAPER_DESIGN):
    """Resultant in w of two branches sharing the angle phi, as a polynomial in t.

    Res = (q1 - q2)^2 + (p1 - p2)(p1 q2 - p2 q1) is the resultant of the two
    monic quadratics w^2 + p_i w + q_i; multiplied by (1 + t^2)^3 it is a
    polynomial of degree <= 6 in t = tan(phi / 2). Returns its coefficients,
    lowest order first. ``branches`` is (0, 1) (phi = gamma) or (2, 3)
    (phi = beta).
    """
    pa = branch_equation_coefficients(psi_a, branches[0], design)
    pb = branch_equation_coefficients(psi_b, branches[1], design)
    P1, Q1 = _trig_to_poly(*pa[:3]), _trig_to_poly(*pa[3:])
    P2, Q2 = _trig_to_poly(*pb[:3]), _trig_to_poly(*pb[3:])
    mul = np.convolve  # polynomial product, low order first; unlike polymul it never
    # trims trailing zeros (polymul did at symmetric poses, e.g. gamma = 0: shapes clashed)
    h = np.array([1.0, 0.0, 1.0])
    dq = Q1 - Q2
    res = mul(mul(dq, dq), h) + mul(P1 - P2, mul(P1, Q2) - mul(P2, Q1))
    out = np.zeros(7)
    out[: len(res)] = res
    return out


def _real_roots_phi(coeffs):
    """Real roots phi in (-pi, pi] of a polynomial in t = tan(phi/2) (low order first)."""
    scale = np.max(np.abs(coeffs))
    if scale == 0 or not np.isfinite(scale):
        return None  # identically zero: degenerate
    c = coeffs / scale
    if np.all(np.abs(c) < 1e-13):
        return None
    nz = np.nonzero(np.abs(c) > 1e-13)[0]
    top = nz[-1]
    roots = np.roots(c[: top + 1][::-1]) if top > 0 else np.array([])
    phis = [2 * np.arctan(t.real) for t in roots if abs(t.imag) <= 1e-6 * max(1.0, abs(t))]
    if top < len(c) - 1:  # degree dropped: t = infinity, phi = pi, is a root
        phis.append(np.pi)
    return np.array(phis)


class _Continuum(Exception):
    """A loop equation holds for every value of the remaining angle."""


def _solve_trig_linear(A, B, C, scale=1.0):
    """Solutions x of A cos x + B sin x + C = 0 (A, B, C scalars); raises _Continuum
    when the equation holds identically (A = B = C = 0 relative to ``scale``)."""
    rho = np.hypot(A, B)
    if rho <= 1e-12 * scale:
        if abs(C) <= 1e-9 * scale:
            raise _Continuum
        return np.array([])
    ratio = -C / rho
    if abs(ratio) > 1 + 1e-9:
        return np.array([])
    d = np.arccos(np.clip(ratio, -1, 1))
    base = np.arctan2(B, A)
    return _wrap(np.array([base + d, base - d]))


def _quadratic_in_w(coeffs, phi):
    p = _trig_eval(coeffs[:3], phi)
    q = _trig_eval(coeffs[3:], phi)
    return p, q


@dataclass(frozen=True)
class ForwardSolution:
    """One forward-kinematics solution (an assembly mode of the mechanism).

    Attributes
    ----------
    beta, gamma : float [rad]; z0 : float [mm]
    modes : the assembly mode of each branch that reproduces its input
        (None for a dropped branch).
    residual : largest |theta_IK - theta_input| over the branches used [rad].
    closure_mm : largest loop-closure residual over the branches used [mm]
        (:func:`loop_closure_residual`).
    predicted : for a dropped branch, its input angle in each mode [rad]
        ({"out": ..., "in": ...}), or None if that branch cannot reach the pose;
        None when no branch is dropped.
    """

    beta: float
    gamma: float
    z0: float
    modes: tuple
    residual: float
    closure_mm: float
    predicted: dict | None


def _candidates(psi, used, design):
    """Candidate poses (beta, gamma, w) solving the loop equations of `used` (3 branches)."""
    pair = (0, 1) if {0, 1} <= set(used) else (2, 3)
    third = [b for b in used if b not in pair][0]
    poly = pair_resultant_polynomial(psi[pair[0]], psi[pair[1]], pair, design)
    phis = _real_roots_phi(poly)
    if phis is None:
        return None
    ca = branch_equation_coefficients(psi[pair[0]], pair[0], design)
    cb = branch_equation_coefficients(psi[pair[1]], pair[1], design)
    ct = branch_equation_coefficients(psi[third], third, design)
    scale = (2 * design.l) ** 2
    out = []
    for phi in phis:
        pa, qa = _quadratic_in_w(ca, phi)
        pb, qb = _quadratic_in_w(cb, phi)
        disc = pa * pa - 4 * qa
        if disc < -1e-9 * scale:
            continue
        sq = np.sqrt(max(disc, 0.0))
        for w in {(-pa + sq) / 2, (-pa - sq) / 2}:
            if abs(w * w + pb * w + qb) > 1e-6 * scale:
                continue
            # third branch: A cos x + B sin x + C = 0 for the other angle
            p0, ps, pc, q0, qs, qc = ct
            A, B, C = pc * w + qc, ps * w + qs, w * w + p0 * w + q0
            for x in _solve_trig_linear(A, B, C, scale):
                beta, gamma = (x, phi) if pair == (0, 1) else (phi, x)
                out.append((float(beta), float(gamma), float(w)))
    return out


def _residual_vector(x, psi, used, design):
    beta, gamma, w = x
    chords = branch_chords(design, beta, gamma, w * np.cos(beta))
    l = design.l
    h, v = chords[..., 0], chords[..., 1]
    f = (h * h + v * v - 2 * l * (h * np.cos(psi) + v * np.sin(psi))) / (2 * l) ** 2
    return f[list(used)]


def _polish(x, psi, used, design, iterations=8):
    """Gauss–Newton on the loop equations of `used` (finite-difference Jacobian)."""
    x = np.array(x, float)
    for _ in range(iterations):
        f = _residual_vector(x, psi, used, design)
        if np.max(np.abs(f)) < 1e-15:
            break
        J = np.empty((len(used), 3))
        steps = np.array([1e-7, 1e-7, 1e-7 * max(1.0, abs(x[2]))])
        for k in range(3):
            dx = np.zeros(3)
            dx[k] = steps[k]
            J[:, k] = (_residual_vector(x + dx, psi, used, design)
                       - _residual_vector(x - dx, psi, used, design)) / (2 * steps[k])
        step, *_ = np.linalg.lstsq(J, -f, rcond=None)
        x_new = x + step
        if not np.all(np.isfinite(x_new)):
            break
        if np.linalg.norm(_residual_vector(x_new, psi, used, design)) > np.linalg.norm(f):
            break
        x = x_new
    return x


def _certify(beta, gamma, z0, theta, used, design):
    """Modes, angle residual, closure residual and predictions at a candidate pose."""
    sols = {m: inverse_kinematics(beta, gamma, z0, design, modes=m, on_unreachable="nan")
            for m in MODES}
    modes, res = [], 0.0
    for i in range(4):
        if i not in used:
            modes.append(None)
            continue
        errs = {m: abs(_wrap(sols[m].theta[i] - theta[i])) for m in MODES}
        errs = {m: (e if np.isfinite(e) else np.inf) for m, e in errs.items()}
        best = min(errs, key=errs.get)
        modes.append(best)
        res = max(res, errs[best])
    closure = np.abs(loop_closure_residual(np.nan_to_num(theta), beta, gamma, z0, design))
    closure = float(np.max(closure[list(used)]))
    dropped = [i for i in range(4) if i not in used]
    predicted = None
    if dropped:
        i = dropped[0]
        vals = {m: float(sols[m].theta[i]) for m in MODES}
        predicted = None if not np.all(np.isfinite(list(vals.values()))) else vals
    return tuple(modes), float(res), closure, predicted


def forward_kinematics(theta, design: Design = PAPER_DESIGN, drop=None, tol=np.radians(0.01)):
    """Forward position kinematics: every real assembly mode for given inputs.

    Parameters
    ----------
    theta : sequence of 4 floats
        Inputs [theta13, theta23, theta32, theta42] [rad] (Table 1 convention).
        With ``drop`` the dropped entry is ignored (it may be NaN).
    design : Design
    drop : None or 1..4
        Branch whose input is not used; its value is then predicted for each
        solution. With ``None`` the redundant system of all four inputs is
        solved and a solution is kept when every input is reproduced within
        ``tol``.
    tol : float
        Largest accepted |theta_IK - theta_input| [rad] for the redundant
        system (default 0.01 deg, the rounding of Table 1). Solutions of three
        inputs are exact up to round-off and are kept when within 1e-8 rad.

    Returns
    -------
    list of ForwardSolution, sorted by residual, with z0 > 0 and |beta| < 90 deg.

    Method: the two branches that share an angle (1–2 share gamma, 3–4 share
    beta) give, by a resultant in w = z0 sec(beta), a polynomial of degree 6 in
    tan(phi/2) (:func:`pair_resultant_polynomial`); its real roots give w, and
    the third branch's equation, linear in the cosine and sine of the other
    angle, gives that angle. Each candidate is polished by Gauss–Newton on the
    loop equations and certified by back-substitution.
    """
    theta = np.asarray(theta, dtype=float)
    if theta.shape != (4,):
        raise InvalidPoseError(f"forward kinematics needs 4 input angles, got shape {theta.shape}")
    if drop is not None:
        if drop not in (1, 2, 3, 4):
            raise ValueError(f"drop must be 1..4 or None, got {drop!r}")
        theta = theta.copy()
        theta[drop - 1] = 0.0 if not np.isfinite(theta[drop - 1]) else theta[drop - 1]
    used = tuple(i for i in range(4) if drop is None or i != drop - 1)
    bad = ~np.isfinite(theta[list(used)])
    if bad.any():
        raise InvalidPoseError(f"input {BRANCH_INPUT_NAMES[used[int(np.argmax(bad))]]} is not finite")
    if np.any(np.abs(theta) > 2 * np.pi + 1e-9):
        raise InvalidPoseError(
            f"input angles must be in radians (|theta| <= 2 pi); got {theta} - did you pass degrees?")
    psi = _paper_to_psi(theta)
    routes = [used] if drop is not None else [(0, 1, 2), (0, 1, 3), (0, 2, 3), (1, 2, 3)]
    candidates, degenerate, continuum = [], 0, 0
    for route in routes:
        try:
            c = _candidates(psi, route, design)
        except _Continuum:
            continuum += 1
            continue
        if c is None:
            degenerate += 1
            continue
        candidates += c
    if degenerate + continuum == len(routes):
        raise NoSolutionError(
            "the inputs lie on a self-motion (forward-singular) configuration: the loop "
            "equations leave one angle free, so a continuum of poses reproduces them"
            if continuum else
            "the inputs make the loop equations of the sharing branches coincide: the forward "
            "problem has a continuum of solutions (use the redundant input or other inputs)")
    accept = tol if drop is None else 1e-8
    unique = []
    for c in candidates:  # the four routes find the same roots: polish each once
        if c[2] <= 0 or abs(c[0]) >= np.pi / 2 or abs(_wrap(c[1])) >= np.pi / 2:
            continue
        if not any(abs(c[0] - u[0]) < 1e-6 and abs(_wrap(c[1] - u[1])) < 1e-6
                   and abs(c[2] - u[2]) < 1e-4 for u in unique):
            unique.append(c)
    solutions = []
    for beta, gamma, w in unique:
        beta, gamma, w = _polish((beta, gamma, w), psi, used, design)
        if not (abs(beta) < np.pi / 2 and w > 0 and abs(_wrap(gamma)) < np.pi / 2):
            continue
        gamma = float(_wrap(gamma))
        z0 = float(w * np.cos(beta))
        modes, res, closure, predicted = _certify(beta, gamma, z0, theta, used, design)
        if res > accept:
            continue
        if any(abs(beta - s.beta) < 1e-7 and abs(gamma - s.gamma) < 1e-7
               and abs(z0 - s.z0) < 1e-5 for s in solutions):
            continue
        solutions.append(ForwardSolution(float(beta), gamma, z0, modes, res, closure, predicted))
    solutions.sort(key=lambda s: (s.residual, -s.z0))
    return solutions
