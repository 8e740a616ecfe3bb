"""Plain scalar reference implementations for the benchmarks (math module only).

Written from the geometry, independently of the ``urr2rru`` package: one pose
(or one input set) at a time, no numpy. ``run.py`` times the package against
these and checks, before timing anything, that ``ik_scalar`` agrees with the
package's inverse kinematics.

Units: angles in radians, lengths in millimetres. Design: l = 400, e1 = 250,
e2 = 400 (the paper's).
"""

from __future__ import annotations

import math

L, E1, E2 = 400.0, 250.0, 400.0
TWO_PI = 2.0 * math.pi


def wrap(angle):
    """Wrap an angle to (-pi, pi]."""
    return math.pi - (math.pi - angle) % TWO_PI


def chords(beta, gamma, z0, e1=E1, e2=E2):
    """(h, v) of the four branches: inward horizontal and downward vertical chord."""
    cb, sb = math.cos(beta), math.sin(beta)
    cg, sg = math.cos(gamma), math.sin(gamma)
    w = z0 / cb
    x0 = z0 * sb / cb
    h12 = e2 - e1 * cg
    return ((h12, w - e1 * sg),
            (h12, w + e1 * sg),
            (e2 - e1 * cb + x0, z0 + e1 * sb),
            (e2 - e1 * cb - x0, z0 - e1 * sb))


def ik_scalar(beta, gamma, z0, l=L, e1=E1, e2=E2):
    """Inverse kinematics of one pose, "out" mode on every branch.

    Returns (theta13, theta23, theta32, theta42) [rad], each in (-pi, pi].
    Raises ValueError if a branch chord is longer than 2l.
    """
    cb, sb = math.cos(beta), math.sin(beta)
    cg, sg = math.cos(gamma), math.sin(gamma)
    w = z0 / cb
    x0 = z0 * sb / cb
    h12 = e2 - e1 * cg
    reach = 2.0 * l
    out = []
    for i, (h, v) in enumerate(((h12, w - e1 * sg),
                                (h12, w + e1 * sg),
                                (e2 - e1 * cb + x0, z0 + e1 * sb),
                                (e2 - e1 * cb - x0, z0 - e1 * sb))):
        r = math.hypot(h, v)
        if r > reach:
            raise ValueError(f"branch {i + 1}: chord {r:.3f} mm > 2l = {reach:g} mm")
        psi = math.atan2(v, h) - math.acos(r / reach)
        out.append(wrap(math.pi - psi) if i == 1 else wrap(psi))
    return tuple(out)


# ---------------------------------------------------------------------------
# Forward kinematics: multistart Newton (a different algorithm from the
# package's resultant elimination; a local search can miss solutions).
# ---------------------------------------------------------------------------

def _grid(values_b=(-0.6, 0.0, 0.6), values_g=(-0.6, 0.0, 0.6), values_z=(350.0, 600.0, 850.0)):
    return [(b, g, z) for b in values_b for g in values_g for z in values_z]


START_GRID = _grid()
"""27 fixed starting points (beta [rad], gamma [rad], z0 [mm])."""


def _equations(x, psi, branches, l, e1, e2):
    """Loop equations F_i = h^2 + v^2 - 2l (h cos psi + v sin psi) and their Jacobian rows."""
    beta, gamma, z0 = x
    cb, sb = math.cos(beta), math.sin(beta)
    cg, sg = math.cos(gamma), math.sin(gamma)
    tb = sb / cb
    w = z0 / cb
    dw_db = z0 * sb / (cb * cb)
    F, J = [], []
    for i in branches:
        if i == 0:
            h, v = e2 - e1 * cg, w - e1 * sg
            dh, dv = (0.0, e1 * sg, 0.0), (dw_db, -e1 * cg, 1.0 / cb)
        elif i == 1:
            h, v = e2 - e1 * cg, w + e1 * sg
            dh, dv = (0.0, e1 * sg, 0.0), (dw_db, e1 * cg, 1.0 / cb)
        elif i == 2:
            h, v = e2 - e1 * cb + z0 * tb, z0 + e1 * sb
            dh, dv = (e1 * sb + z0 / (cb * cb), 0.0, tb), (e1 * cb, 0.0, 1.0)
        else:
            h, v = e2 - e1 * cb - z0 * tb, z0 - e1 * sb
            dh, dv = (e1 * sb - z0 / (cb * cb), 0.0, -tb), (-e1 * cb, 0.0, 1.0)
        cp, sp = math.cos(psi[i]), math.sin(psi[i])
        F.append(h * h + v * v - 2.0 * l * (h * cp + v * sp))
        a, b = 2.0 * h - 2.0 * l * cp, 2.0 * v - 2.0 * l * sp
        J.append((a * dh[0] + b * dv[0], a * dh[1] + b * dv[1], a * dh[2] + b * dv[2]))
    return F, J


def _solve3(J, r):
    """Solve the 3x3 system J x = r by Gaussian elimination with partial pivoting."""
    A = [list(J[0]) + [r[0]], list(J[1]) + [r[1]], list(J[2]) + [r[2]]]
    for c in range(3):
        p = max(range(c, 3), key=lambda k: abs(A[k][c]))
        if abs(A[p][c]) < 1e-300:
            return None
        A[c], A[p] = A[p], A[c]
        for k in range(c + 1, 3):
            f = A[k][c] / A[c][c]
            for m in range(c, 4):
                A[k][m] -= f * A[c][m]
    x = [0.0, 0.0, 0.0]
    for c in (2, 1, 0):
        s = A[c][3] - sum(A[c][m] * x[m] for m in range(c + 1, 3))
        x[c] = s / A[c][c]
    return x


def _newton(x, psi, branches, l, e1, e2, iterations=40):
    scale = (2.0 * l) ** 2
    for _ in range(iterations):
        F, J = _equations(x, psi, branches, l, e1, e2)
        if max(abs(f) for f in F) < 1e-13 * scale:
            return x
        step = _solve3(J, [-f for f in F])
        if step is None:
            return None
        # limit the step (angles in rad, z0 in mm) to keep the local search sane
        s = max(abs(step[0]) / 0.3, abs(step[1]) / 0.3, abs(step[2]) / 150.0, 1.0)
        x = (x[0] + step[0] / s, x[1] + step[1] / s, x[2] + step[2] / s)
        if not (abs(x[0]) < 1.5 and abs(x[1]) < 1.5 and 0.0 < x[2] < 4.0 * l):
            return None
        if abs(step[0]) < 1e-13 and abs(step[1]) < 1e-13 and abs(step[2]) < 1e-10:
            return x
    F, _ = _equations(x, psi, branches, l, e1, e2)
    return x if max(abs(f) for f in F) < 1e-9 * scale else None


def _branch_input_error(x, i, theta_i, l, e1, e2):
    """Smallest |wrap(theta_IK - theta_i)| over the two assembly modes of branch i."""
    h, v = chords(*x, e1=e1, e2=e2)[i]
    r = math.hypot(h, v)
    if r > 2.0 * l or r == 0.0:
        return math.inf
    phi, delta = math.atan2(v, h), math.acos(r / (2.0 * l))
    best = math.inf
    for psi in (phi - delta, phi + delta):
        t = wrap(math.pi - psi) if i == 1 else wrap(psi)
        best = min(best, abs(wrap(t - theta_i)))
    return best


FK_TOLERANCE = math.radians(0.01)
"""Accepted input residual of a forward solution [rad] (Table 1's rounding)."""


def fk_multistart(theta, l=L, e1=E1, e2=E2, tol=FK_TOLERANCE, starts=START_GRID):
    """Forward kinematics of one input set by multistart Newton.

    ``theta`` = (theta13, theta23, theta32, theta42) [rad]. Newton on the loop
    equations of branches 1, 2, 3 from each starting point; a converged pose
    with |beta|, |gamma| < pi/2 and z0 > 0 is kept when it also reproduces the
    fourth input within ``tol`` (either mode), duplicates removed. Returns a
    list of (beta, gamma, z0). Being a local search, it can miss solutions.
    """
    psi = (theta[0], math.pi - theta[1], theta[2], theta[3])
    branches = (0, 1, 2)
    found = []
    for x0 in starts:
        x = _newton(x0, psi, branches, l, e1, e2)
        if x is None:
            continue
        beta, gamma, z0 = x
        if not (abs(beta) < math.pi / 2 and abs(gamma) < math.pi / 2 and z0 > 0):
            continue
        if _branch_input_error(x, 3, theta[3], l, e1, e2) > tol:
            continue
        if any(abs(beta - b) < 1e-7 and abs(gamma - g) < 1e-7 and abs(z0 - z) < 1e-5
               for b, g, z in found):
            continue
        found.append((beta, gamma, z0))
    return found


def cross(a, b):
    """a × b of two 3-sequences."""
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def dot(a, b):
    """a · b of two 3-sequences."""
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def null_vector(rows):
    """A null vector of a 5x6 matrix (list of lists) by Gaussian elimination."""
    m = [list(r) for r in rows]
    pivots, r = [], 0
    for c in range(6):
        best = max(range(r, 5), key=lambda i: abs(m[i][c]), default=None)
        if best is None or abs(m[best][c]) < 1e-12:
            continue
        m[r], m[best] = m[best], m[r]
        p = m[r][c]
        m[r] = [x / p for x in m[r]]
        for i in range(5):
            if i != r and m[i][c] != 0:
                f = m[i][c]
                m[i] = [x - f * y for x, y in zip(m[i], m[r])]
        pivots.append(c)
        r += 1
        if r == 5:
            break
    free = [c for c in range(6) if c not in pivots][0]
    x = [0.0] * 6
    x[free] = 1.0
    for i, c in enumerate(pivots):
        x[c] = -m[i][free]
    return x
