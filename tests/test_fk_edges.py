"""Forward kinematics at its edges (issue 23, item 1): it never says "no solution" when a
pose reproduces the inputs within their precision.

- rounded inputs (Table 1's 0.01 deg): the issue's examples, and a seeded round trip
  (all 16 modes, the paper's design and random designs with l from 1e-3 to 1e6 mm, poses
  with conditioning >= 0.05): the inputs of a pose, rounded to 0.01 deg, must give back a
  pose within the precision (the generating pose reproduces them within 0.005 deg);
  ``URR2RRU_FK_ROUNDTRIPS`` sets the number (default 400; the issue's 1e4:
  ``URR2RRU_FK_ROUNDTRIPS=10000 pytest tests/test_fk_edges.py -k rounded``);
- near-folded branches (a platform joint 1e-4 to 1e-8 of 2l from its base joint) and
  exact inputs 1e-9 to 1e-6 mm off the self-motion surface: the pose, or the self-motion
  error, never an empty answer; the continuum only for inputs on the surface;
- one z0 domain for the inverse and the forward kinematics (z0 >= Z0_MIN l).

Independent references: the acceptance is checked by the inverse kinematics of each
returned pose (every input within the precision, or its loop closed to 1e-9 mm); the
near-fold poses are built by hand from the chord of branch 1 (eq 19 written out here).
"""

from __future__ import annotations

import itertools
import math
import os

import numpy as np
import pytest

from urr2rru import position
from urr2rru.errors import InvalidPoseError
from urr2rru.errors import NoSolutionError
from urr2rru.geometry import PAPER_DESIGN
from urr2rru.geometry import Z0_MIN
from urr2rru.geometry import Design

D = PAPER_DESIGN
MODES = [tuple(m) for m in itertools.product(("out", "in"), repeat=4)]
TOL = position.INPUT_TOLERANCE
ROUNDTRIPS = int(os.environ.get("URR2RRU_FK_ROUNDTRIPS", "400"))
BACKENDS = ("auto", "numpy")


def wrapped(a):
    return np.abs(np.angle(np.exp(1j * np.asarray(a))))


def reproduces(theta, s, design, tol, used=range(4)):
    """Whether solution s reproduces the inputs used within tol (its own modes), by the
    inverse kinematics, or closes their loops to 1e-9 mm."""
    back = position.inverse_kinematics(s.beta, s.gamma, s.z0, design,
                                       tuple(m or "out" for m in s.modes),
                                       on_unreachable="nan").theta
    closure = np.abs(position.loop_closure_residual(theta, s.beta, s.gamma, s.z0, design))
    return all(wrapped(back[i] - theta[i]) <= tol * (1 + 1e-9) or closure[i] <= 1e-9
               for i in used)


def conditioning(beta, gamma, z0, modes, design):
    """sigma_min of G diag(1, 1, l) / l^2 (eq 29) at the pose, by central differences of
    the inverse kinematics' inputs against (beta, gamma, z0 / l) (times the diagonal T)."""
    from urr2rru.velocity import scale_columns
    from urr2rru.velocity import velocity_matrices
    G = velocity_matrices(beta, gamma, z0, design, modes).G
    return float(np.linalg.svd(scale_columns(G, design.l) / design.l ** 2,
                               compute_uv=False)[-1])


# ---------------------------------------------------------------------------
# Rounded inputs
# ---------------------------------------------------------------------------

ISSUE_EXAMPLES = [
    # (inputs [deg], a pose that reproduces them within 0.01 deg [deg, deg, mm])
    ([41.93, 102.35, 58.46, 52.83], (7.348054456684836, 16.353781103857727, 707.4837579985888)),
    ([51.71, 166.67, 48.54, 173.20], None),
]


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize(("inputs", "pose"), ISSUE_EXAMPLES)
def test_issue_examples_are_found_at_their_precision(inputs, pose, backend):
    theta = np.radians(inputs)
    sols = position.forward_kinematics(theta, D, tol=TOL, backend=backend)
    assert sols, "no solution"
    assert all(reproduces(theta, s, D, TOL) for s in sols)
    if pose is not None:
        b, g, z = np.radians(pose[0]), np.radians(pose[1]), pose[2]
        assert np.max(wrapped(position.inverse_kinematics(b, g, z, D).theta - theta)) < TOL
        near = min(max(abs(s.beta - b) * D.l, abs(s.gamma - g) * D.l, abs(s.z0 - z))
                   for s in sols)
        assert near < 0.5  # mm: the precision over the conditioning


def _random_design(rng):
    l = 10.0 ** rng.uniform(-3, 6)
    for _ in range(100):
        e1, e2 = rng.uniform(0.15, 1.5, 2)
        if abs(e2 - e1) < 1.2:
            return Design(l=l, e1=e1 * l, e2=e2 * l, H=0.125 * l)
    return Design(l=l, e1=0.6 * l, e2=l, H=0.125 * l)  # pragma: no cover


def _rounded_cases(n, seed=23):
    """n (design, pose, modes, rounded inputs) with conditioning >= 0.05: half the
    paper's design, half random designs."""
    rng = np.random.default_rng(seed)
    out = []
    while len(out) < n:
        design = D if len(out) % 2 == 0 else _random_design(rng)
        modes = MODES[rng.integers(16)]
        b, g = rng.uniform(-1.0, 1.0, 2)
        z = rng.uniform(0.05, 2.0) * design.l
        try:
            theta = position.inverse_kinematics(b, g, z, design, modes).theta
        except Exception:  # noqa: BLE001 - out of reach: draw again
            continue
        if conditioning(b, g, z, modes, design) < 0.05:
            continue
        rounded = np.radians(np.round(np.degrees(theta), 2))
        out.append((design, (b, g, z), modes, rounded))
    return out


@pytest.mark.parametrize("backend", BACKENDS)
def test_rounded_inputs_round_trip(backend):
    """No false "no solution": rounded to 0.01 deg, the inputs of a well-conditioned pose
    (reproduced by it within 0.005 deg) give at least one pose, every one reproducing them
    within 0.01 deg, and one of them near the generating pose."""
    n = ROUNDTRIPS if backend == "auto" else max(ROUNDTRIPS // 8, 20)
    cases = _rounded_cases(n)
    lost = []
    for design, (b, g, z), modes, theta in cases:
        sols = position.forward_kinematics(theta, design, tol=TOL, backend=backend)
        if not sols:
            lost.append((design, np.degrees(theta).round(2).tolist()))
            continue
        assert all(reproduces(theta, s, design, TOL) for s in sols)
        near = min(max(abs(s.beta - b), abs(s.gamma - g), abs(s.z0 - z) / design.l)
                   for s in sols)
        assert near < 0.02, (design, b, g, z, modes)
    assert not lost, f"{len(lost)} of {len(cases)} lost, e.g. {lost[:3]}"


# ---------------------------------------------------------------------------
# Near-folded branches
# ---------------------------------------------------------------------------

def fold_pose(design, rel, rng):
    """A pose whose branch 1 chord B1 -> A1 has length rel * 2l: with (h, v) = (e2 - e1
    cos gamma, w - e1 sin gamma) (eq 19, branch 1), gamma = acos((e2 - h) / e1), w = v +
    e1 sin gamma, beta free. Needs e1 > e2."""
    ang = rng.uniform(0, 2 * np.pi)
    h, v = rel * 2 * design.l * np.cos(ang), rel * 2 * design.l * np.sin(ang)
    g = math.acos((design.e2 - h) / design.e1)
    w = v + design.e1 * math.sin(g)
    b = rng.uniform(-0.4, 0.4)
    return b, g, w * math.cos(b)


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("rel", [1e-4, 1e-5, 1e-6, 1e-8])
def test_near_folded_branch_is_found(rel, backend):
    rng = np.random.default_rng(int(-math.log10(rel)))
    for l in (1e-3, 400.0, 1e6):
        design = Design(l, 0.75 * l, 0.625 * l, 0.125 * l)
        for _ in range(6):
            b, g, z = fold_pose(design, rel, rng)
            modes = MODES[rng.integers(16)]
            theta = position.inverse_kinematics(b, g, z, design, modes).theta
            sols = position.forward_kinematics(theta, design, backend=backend)
            assert sols, f"empty answer at r/2l = {rel:g}, {modes}"
            assert all(reproduces(theta, s, design, position.EXACT_PRECISION) for s in sols)
            near = min(max(abs(s.beta - b), abs(s.gamma - g), abs(s.z0 - z) / design.l)
                       for s in sols)
            assert near < 1e-6


# ---------------------------------------------------------------------------
# Near the self-motion (the paper's design: z0 = sqrt(l^2 - e1^2) cos(beta), gamma = 0)
# ---------------------------------------------------------------------------

def self_motion_z0(beta, design=D):
    return math.sqrt(design.l ** 2 - design.e1 ** 2) * math.cos(beta)


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("modes", [("in", "out", "out", "out"), ("out",) * 4])
@pytest.mark.parametrize("drop", [None, 1])
def test_near_self_motion_is_never_an_empty_answer(modes, drop, backend):
    rng = np.random.default_rng(7)
    for _ in range(3 if backend == "auto" else 2):
        b = rng.uniform(-0.6, 0.6)
        dz = 10.0 ** rng.uniform(-9, -6) * rng.choice([-1.0, 1.0])
        z = self_motion_z0(b) + dz
        theta = position.inverse_kinematics(b, 0.0, z, D, modes).theta
        used = [i for i in range(4) if drop is None or i != drop - 1]
        try:
            sols = position.forward_kinematics(theta, D, drop=drop, backend=backend)
        except NoSolutionError as exc:
            message = str(exc)
            if "self-motion" not in message and "continuum" not in message:
                raise
            continue
        assert sols, f"empty answer {dz:g} mm off the self-motion"
        assert all(reproduces(theta, s, D, position.EXACT_PRECISION, used) for s in sols)


def test_near_self_motion_with_a_dropped_input_finds_the_pose():
    """The issue's case: --drop 1, 1e-6 mm off the out x 4 surface: the pose, which the
    four-input solve finds too, not "continuum"."""
    b = 0.3
    z = self_motion_z0(b) + 1e-6
    theta = position.inverse_kinematics(b, 0.0, z, D).theta
    for drop in (None, 1):
        sols = position.forward_kinematics(theta, D, drop=drop)
        near = min(max(abs(s.beta - b) * D.l, abs(s.gamma) * D.l, abs(s.z0 - z))
                   for s in sols)
        assert near < 1e-3, (drop, near)


def test_on_the_self_motion_is_a_continuum():
    b = 0.3
    theta = position.inverse_kinematics(b, 0.0, self_motion_z0(b), D).theta
    with pytest.raises(NoSolutionError, match="self-motion|continuum"):
        position.forward_kinematics(theta, D, drop=1)


# ---------------------------------------------------------------------------
# One z0 domain
# ---------------------------------------------------------------------------

def test_one_height_domain():
    b, g = np.radians(5.0), np.radians(-10.0)
    with pytest.raises(InvalidPoseError, match="height domain"):
        position.inverse_kinematics(b, g, 1e-308, D)
    with pytest.raises(InvalidPoseError, match="height domain"):
        position.input_angles(b, g, 1e-308, D)
    for design in (D, Design(1e-3, 6.25e-4, 1e-3, 1.25e-4), Design(1e6, 6.25e5, 1e6, 1.25e5)):
        for z in (Z0_MIN * design.l * 1.001, 1e-6 * design.l, 1e-3 * design.l):
            try:
                theta = position.inverse_kinematics(b, g, z, design).theta
            except Exception:  # noqa: BLE001 - out of reach at this design
                continue
            sols = position.forward_kinematics(theta, design)
            assert any(abs(s.z0 - z) <= 1e-9 * design.l + 1e-6 * z for s in sols), (
                design, z, [s.z0 for s in sols])
