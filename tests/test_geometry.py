import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from _helpers import random_poses
from urr2rru.errors import InvalidDesignError
from urr2rru.errors import InvalidPoseError
from urr2rru.geometry import Design
from urr2rru.geometry import base_points
from urr2rru.geometry import branch_chords
from urr2rru.geometry import check_pose
from urr2rru.geometry import platform_origin
from urr2rru.geometry import platform_points
from urr2rru.geometry import rotation_matrix
from urr2rru.geometry import tool_tip


def test_rotation_is_intrinsic_Y_then_u(rng):
    """Eq 8 against scipy's intrinsic Euler rotation 'YX' (an independent implementation)."""
    beta, gamma, _ = random_poses(rng, 50)
    R = rotation_matrix(beta, gamma)
    ref = Rotation.from_euler("YX", np.stack([beta, gamma], -1)).as_matrix()
    np.testing.assert_allclose(R, ref, atol=1e-15)


def test_rotation_printed_entries_eq8(rng):
    b, g = 0.3, -0.7
    cb, sb, cg, sg = np.cos(b), np.sin(b), np.cos(g), np.sin(g)
    printed = np.array([[cb, sb * sg, sb * cg], [0, cg, -sg], [-sb, cb * sg, cb * cg]])
    np.testing.assert_allclose(rotation_matrix(b, g), printed, atol=1e-15)


def test_platform_points_are_rigid_square(rng, design):
    beta, gamma, z0 = random_poses(rng, 20)
    A = platform_points(design, beta, gamma, z0)
    P = platform_origin(beta, z0)
    np.testing.assert_allclose(np.linalg.norm(A - P[:, None], axis=-1), design.e1, rtol=1e-13)
    np.testing.assert_allclose((A[:, 0] + A[:, 1]) / 2, P, atol=1e-12)
    # A1A2 is perpendicular to A3A4 and both have length 2 e1
    np.testing.assert_allclose(np.einsum("ij,ij->i", A[:, 1] - A[:, 0], A[:, 3] - A[:, 2]), 0,
                               atol=1e-9)


def test_base_points_eq15(design):
    B = base_points(design)
    assert B.shape == (4, 3)
    np.testing.assert_allclose(np.linalg.norm(B, axis=1), design.e2)
    assert np.all(B[:, 2] == 0)
    assert B[1, 1] > 0
    assert B[3, 0] > 0


def test_tool_tip_eq28_hand_case(design):
    # beta = gamma = 0: the tip is H straight below o
    np.testing.assert_allclose(tool_tip(design, 0.0, 0.0, 500.0), [0, 0, 550.0])
    # gamma only: the tip swings in the YZ plane towards -Y (eq 28: Hy = -H sin gamma)
    g = 0.4
    np.testing.assert_allclose(tool_tip(design, 0.0, g, 500.0),
                               [0, -50 * np.sin(g), 500 + 50 * np.cos(g)], atol=1e-12)


def test_branch_chords_match_points(rng, design):
    """The chord components are the B_i -> A_i vector in each branch plane."""
    beta, gamma, z0 = random_poses(rng, 20)
    ch = branch_chords(design, beta, gamma, z0)
    A = platform_points(design, beta, gamma, z0)
    d = A - base_points(design)
    np.testing.assert_allclose(np.hypot(ch[..., 0], ch[..., 1]), np.linalg.norm(d, axis=-1),
                               rtol=1e-12)
    np.testing.assert_allclose(ch[:, 2, 0], d[:, 2, 0], atol=1e-9)   # branch 3: +X inward
    np.testing.assert_allclose(ch[:, 3, 0], -d[:, 3, 0], atol=1e-9)  # branch 4: -X inward
    np.testing.assert_allclose(ch[:, 0, 0], d[:, 0, 1], atol=1e-9)   # branch 1: +Y inward
    np.testing.assert_allclose(ch[:, 1, 0], -d[:, 1, 1], atol=1e-9)  # branch 2: -Y inward
    # the URR branches' planes contain Y and the direction (sin beta, 0, cos beta)
    np.testing.assert_allclose(d[:, 0, 0] * np.cos(beta) - d[:, 0, 2] * np.sin(beta), 0,
                               atol=1e-9)


@pytest.mark.parametrize(("kwargs", "match"), [
    ({"l": 0}, "l must be positive"),
    ({"e1": -1}, "e1 must be positive"),
    ({"e2": float("nan")}, "e2 must be finite"),
    ({"H": -5}, "H must be >= 0"),
    ({"joint_limit": 50}, "radians"),
    ({"l": 50}, "no branch can reach"),
    ({"l": "abc"}, "must be a number"),
])
def test_invalid_design(kwargs, match):
    with pytest.raises(InvalidDesignError, match=match):
        Design(**kwargs)


@pytest.mark.parametrize(("pose", "match"), [
    ((np.nan, 0, 500), "beta is not finite"),
    ((0, 0, -1), "z0 must be > 0"),
    ((30, 0, 500), "radians"),
    ((0, 2.0, 500), "gamma"),
    ((0, [0, np.inf], 500), "gamma is not finite"),
])
def test_invalid_pose(pose, match):
    with pytest.raises(InvalidPoseError, match=match):
        check_pose(*pose)
