"""Forward position kinematics (paper §3.2–3.3, eqs 21–26): every assembly mode for inputs.

With w = z0 sec(beta), the loop equation of each branch is a monic quadratic
in w whose coefficients are linear in (1, sin phi, cos phi), phi = gamma for
branches 1, 2 and phi = beta for branches 3, 4:

    w^2 + (p0 + ps sin phi + pc cos phi) w + (q0 + qs sin phi + qc cos phi) = 0.

Branches 1 and 2 thus involve (w, gamma) only, branches 3 and 4 (w, beta)
only. The resultant of two such quadratics in w is a trigonometric polynomial
of degree 3 in phi: a polynomial of degree 6 in t = tan(phi/2).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import InvalidOptionError
from ..errors import InvalidPoseError
from ..errors import NoSolutionError
from ..geometry import BRANCH_INPUT_NAMES
from ..geometry import MODES
from ..geometry import PAPER_DESIGN
from ..geometry import Design
from ..geometry import branch_angles_from_inputs
from ..geometry import branch_chords
from ..geometry import wrap_angle
from .inverse import inverse_kinematics
from .inverse import loop_closure_residual

INPUT_TOLERANCE = float(np.radians(0.01))
"""Default accepted |theta_IK - theta_input| of the redundant forward problem [rad]: 0.01°,
the rounding of the paper's Table 1."""

__all__ = ["INPUT_TOLERANCE", "ForwardSolution", "branch_equation_coefficients",
           "forward_kinematics", "pair_resultant_polynomial"]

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
    raise InvalidOptionError(f"branch_index must be 0..3, got {branch_index!r}")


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
    return wrap_angle(np.array([base + d, base - d]))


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
        errs = {m: abs(wrap_angle(sols[m].theta[i] - theta[i])) for m in MODES}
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


def forward_kinematics(theta, design: Design = PAPER_DESIGN, drop=None, tol=INPUT_TOLERANCE):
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
            raise InvalidOptionError(f"drop must be 1..4 or None, got {drop!r}")
        theta = theta.copy()
        theta[drop - 1] = 0.0 if not np.isfinite(theta[drop - 1]) else theta[drop - 1]
    used = tuple(i for i in range(4) if drop is None or i != drop - 1)
    bad = ~np.isfinite(theta[list(used)])
    if bad.any():
        raise InvalidPoseError(f"input {BRANCH_INPUT_NAMES[used[int(np.argmax(bad))]]} is not "
                               "finite")
    if np.any(np.abs(theta) > 2 * np.pi + 1e-9):
        raise InvalidPoseError(
            f"input angles must be in radians (|theta| <= 2 pi); got {theta} - did you pass "
            "degrees?")
    psi = branch_angles_from_inputs(theta)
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
        if c[2] <= 0 or abs(c[0]) >= np.pi / 2 or abs(wrap_angle(c[1])) >= np.pi / 2:
            continue
        if not any(abs(c[0] - u[0]) < 1e-6 and abs(wrap_angle(c[1] - u[1])) < 1e-6
                   and abs(c[2] - u[2]) < 1e-4 for u in unique):
            unique.append(c)
    solutions = []
    for beta, gamma, w in unique:
        beta, gamma, w = _polish((beta, gamma, w), psi, used, design)
        if not (abs(beta) < np.pi / 2 and w > 0 and abs(wrap_angle(gamma)) < np.pi / 2):
            continue
        gamma = float(wrap_angle(gamma))
        z0 = float(w * np.cos(beta))
        modes, res, closure, predicted = _certify(beta, gamma, z0, theta, used, design)
        if res > accept:
            continue
        if any(abs(beta - s.beta) < 1e-7 and abs(gamma - s.gamma) < 1e-7
               and abs(z0 - s.z0) < 1e-5 for s in solutions):
            continue
        solutions.append(ForwardSolution(float(beta), gamma, z0, modes, res, closure, predicted))
    # residuals below 1e-9 rad are round-off: ties broken by height, highest first
    solutions.sort(key=lambda s: (round(s.residual, 9), -s.z0))
    return solutions
