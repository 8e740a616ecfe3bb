"""The full inverse kinematics' compiled kernel (_ikkernel.inverse_full) against the numpy
computation (backend="numpy"), every field of the record, over random poses of every
assembly mode, other designs, poses near |beta| = 90°, batch shapes and thread counts; and
the same errors for invalid and unreachable poses."""

import os
from itertools import product

import numpy as np
import pytest

from _helpers import random_poses
from urr2rru import compiled
from urr2rru.errors import InvalidOptionError
from urr2rru.errors import UnreachablePoseError
from urr2rru.geometry import Design
from urr2rru.geometry import base_points
from urr2rru.geometry import platform_points
from urr2rru.position import inverse_kinematics

COMPILED = compiled.kernel_backend() == "compiled"
pytestmark = pytest.mark.skipif(not COMPILED and not os.environ.get("URR2RRU_REQUIRE_KERNEL"),
                                reason="compiled kernels not built")
FIELDS = ("theta", "proximal", "base_u", "joint", "elbows", "platform")
ALL_MODES = list(product(("out", "in"), repeat=4))


def _assert_same(a, b, rtol=1e-12):
    for name in FIELDS:
        x, y = getattr(a, name), getattr(b, name)
        assert x.shape == y.shape, name
        scale = np.maximum(1.0, np.abs(y))
        assert np.all(np.abs(x - y) <= rtol * scale * 100), (name, np.max(np.abs(x - y)))


@pytest.mark.parametrize("modes", ALL_MODES, ids=lambda m: "".join(x[0] for x in m))
def test_compiled_record_equals_numpy_in_every_mode(rng, modes):
    beta, gamma, z0 = random_poses(rng, 600)
    a = inverse_kinematics(beta, gamma, z0, modes=modes, backend="compiled")
    b = inverse_kinematics(beta, gamma, z0, modes=modes, backend="numpy")
    _assert_same(a, b)


def test_compiled_record_is_a_closed_assembly(rng):
    """Independent of numpy's record: every link has length l and every platform joint is
    where the platform's geometry puts it."""
    design = Design(l=300.0, e1=120.0, e2=260.0, H=80.0)
    beta, gamma, z0 = random_poses(rng, 2000, design)
    sol = inverse_kinematics(beta, gamma, z0, design, backend="compiled")
    base = base_points(design)
    np.testing.assert_allclose(sol.platform, platform_points(design, beta, gamma, z0),
                               atol=1e-9)
    for a, b in ((base, sol.elbows), (sol.elbows, sol.platform)):
        np.testing.assert_allclose(np.linalg.norm(b - a, axis=-1), design.l, rtol=1e-12)


def test_near_ninety_degrees_and_shapes(rng):
    """Poses with |beta| close to 90° (sec(beta) large) and broadcast shapes."""
    beta = np.radians(np.array([-89.9, -60.0, 0.0, 45.0, 89.5]))[:, None]
    gamma = np.radians(np.array([-30.0, 0.0, 30.0]))[None, :]
    z0 = 1.0
    design = Design(l=4000.0, e1=250.0, e2=400.0, H=50.0)
    a = inverse_kinematics(beta, gamma, z0, design, backend="compiled")
    b = inverse_kinematics(beta, gamma, z0, design, backend="numpy")
    assert a.theta.shape == (5, 3, 4)
    assert a.elbows.shape == (5, 3, 4, 3)
    _assert_same(a, b, rtol=1e-10)


def test_threads_do_not_change_the_record(rng):
    beta, gamma, z0 = random_poses(rng, 70_000)
    one = inverse_kinematics(beta, gamma, z0, threads=1, backend="compiled")
    two = inverse_kinematics(beta, gamma, z0, threads=2, backend="compiled")
    for name in FIELDS:
        np.testing.assert_array_equal(getattr(one, name), getattr(two, name))


def test_auto_uses_the_kernel_for_batches_only(rng):
    beta, gamma, z0 = random_poses(rng, 1000)
    auto = inverse_kinematics(beta, gamma, z0)
    for name in FIELDS:
        np.testing.assert_array_equal(
            getattr(auto, name),
            getattr(inverse_kinematics(beta, gamma, z0, backend="compiled"), name))
    one = inverse_kinematics(beta[0], gamma[0], z0[0])
    np.testing.assert_array_equal(
        one.theta, inverse_kinematics(beta[0], gamma[0], z0[0], backend="numpy").theta)


def test_unreachable_poses_give_the_same_error_and_nans(rng):
    beta, gamma, z0 = random_poses(rng, 500)
    z0 = z0.copy()
    z0[123] = 5000.0
    with pytest.raises(UnreachablePoseError, match=r"branch \d cannot reach.*first at index "
                                                   r"\(123,\)"):
        inverse_kinematics(beta, gamma, z0, backend="compiled")
    a = inverse_kinematics(beta, gamma, z0, on_unreachable="nan", backend="compiled")
    b = inverse_kinematics(beta, gamma, z0, on_unreachable="nan", backend="numpy")
    assert np.isnan(a.theta[123]).all()
    ok = np.arange(500) != 123
    np.testing.assert_allclose(a.theta[ok], b.theta[ok], atol=1e-12)


def test_bad_backend_and_threads_are_refused():
    with pytest.raises(InvalidOptionError, match="backend"):
        inverse_kinematics(0.1, 0.1, 500.0, backend="fortran")
    with pytest.raises(InvalidOptionError, match="threads"):
        inverse_kinematics(0.1, 0.1, 500.0, threads=0)
