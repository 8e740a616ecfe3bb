"""Screw core: hand cases and properties (frame invariance, intersecting and parallel
lines, reciprocal of reciprocal), each against an independent computation."""

import numpy as np
import pytest
from scipy.linalg import expm
from scipy.linalg import null_space
from scipy.spatial.transform import Rotation

from urr2rru import screws as sc

L = 400.0


def random_rigid(rng, n=None):
    R = Rotation.random(n, random_state=rng).as_matrix()
    p = rng.uniform(-500, 500, (3,) if n is None else (n, 3))
    return R, p


def random_lines(rng, n):
    return rng.normal(size=(n, 3)), rng.uniform(-500, 500, (n, 3))


def test_line_twist_hand_case():
    # rotation about Z through (1, 0, 0): the origin moves with v = -ω × q = (0, -1, 0)
    t = sc.line_twist([0, 0, 2.0], [1.0, 0, 0])
    np.testing.assert_allclose(t, [0, 0, 1, 0, -1, 0], atol=1e-15)
    # helix: pitch adds h ω to v
    t = sc.line_twist([0, 0, 1.0], [0, 0, 5.0], pitch=3.0)
    np.testing.assert_allclose(t, [0, 0, 1, 0, 0, 3], atol=1e-15)
    # force along X through (0, 2, 0): moment about the origin r × f = (0, 0, -2)
    np.testing.assert_allclose(sc.line_wrench([1, 0, 0], [0, 2, 0]), [1, 0, 0, 0, 0, -2])
    np.testing.assert_allclose(sc.couple([0, 0, 3]), [0, 0, 0, 0, 0, 1])
    np.testing.assert_allclose(sc.translation([0, 4, 0]), [0, 0, 0, 0, 1, 0])


def test_line_twist_is_velocity_field(rng):
    """v is the velocity of the body point at the origin: compare with ω × (0 - q)."""
    d, q = random_lines(rng, 50)
    t = sc.line_twist(d, q)
    w = d / np.linalg.norm(d, axis=-1, keepdims=True)
    np.testing.assert_allclose(t[:, 3:], np.cross(w, -q), atol=1e-9)


def test_bad_direction_raises():
    with pytest.raises(ValueError, match="non-zero"):
        sc.line_twist([0, 0, 0], [1, 2, 3])
    with pytest.raises(ValueError, match="length_scale"):
        sc.system_rank(np.eye(6), -1.0)
    with pytest.raises(ValueError, match="shape"):
        sc.system_rank(np.ones(6), 1.0)


def test_pitch_and_axis_recover_line(rng):
    d, q = random_lines(rng, 30)
    h = rng.uniform(-50, 50, 30)
    s = sc.line_twist(d, q, h)
    np.testing.assert_allclose(sc.pitch(s), h, atol=1e-9)
    direction, point, hh, is_line = sc.screw_axis(s)
    assert is_line.all()
    np.testing.assert_allclose(np.abs(np.einsum("ij,ij->i", direction, d))
                               / np.linalg.norm(d, axis=-1), 1, atol=1e-12)
    # point lies on the line (q - point parallel to d) and is nearest the origin
    np.testing.assert_allclose(np.cross(q - point, direction), 0, atol=1e-8)
    np.testing.assert_allclose(np.einsum("ij,ij->i", point, direction), 0, atol=1e-8)
    assert np.isinf(sc.pitch(sc.couple([1, 2, 3])))
    assert not sc.screw_axis(sc.couple([1, 2, 3]))[3]


def test_intersecting_and_parallel_lines_are_reciprocal(rng):
    d1, q = random_lines(rng, 40)
    d2 = rng.normal(size=(40, 3))
    # intersecting: both through q
    assert np.allclose(sc.reciprocal_product(sc.line_twist(d1, q), sc.line_wrench(d2, q)), 0,
                       atol=1e-9)
    # parallel: same direction, different points
    q2 = q + rng.uniform(-300, 300, (40, 3))
    assert np.allclose(sc.reciprocal_product(sc.line_twist(d1, q), sc.line_wrench(d1, q2)), 0,
                       atol=1e-9)
    # skew lines: the product is -|d1 x d2| * distance * sin(angle)... non-zero
    q3 = q + 100 * np.cross(d1, d2)
    assert np.all(np.abs(sc.reciprocal_product(sc.line_twist(d1, q), sc.line_wrench(d2, q3))) > 1)
    # a couple is reciprocal to every pure translation and to rotations about axes normal to it
    assert sc.reciprocal_product(sc.translation([1, 2, 3]), sc.couple([3, 2, 1])) == 0
    assert abs(sc.reciprocal_product(sc.line_twist([1, 0, 0], [0, 5, 7]), sc.couple([0, 0, 1]))) \
        < 1e-15


def test_reciprocal_product_is_power(rng):
    """ω·m + v·f is the power of a force f at point r on a body with twist (ω; v):
    f · (velocity of the body point r) = f · (v + ω × r)."""
    w, v = rng.normal(size=(20, 3)), rng.normal(size=(20, 3)) * 100
    f, r = rng.normal(size=(20, 3)), rng.uniform(-400, 400, (20, 3))
    twist = np.concatenate([w, v], -1)
    wrench = np.concatenate([f, np.cross(r, f)], -1)
    np.testing.assert_allclose(sc.reciprocal_product(twist, wrench),
                               np.einsum("ij,ij->i", f, v + np.cross(w, r)), rtol=1e-12)


def test_reciprocity_is_frame_invariant(rng):
    R, p = random_rigid(rng, 25)
    t = rng.normal(size=(25, 6)) * [1, 1, 1, 300, 300, 300]
    w = rng.normal(size=(25, 6)) * [1, 1, 1, 300, 300, 300]
    before = sc.reciprocal_product(t, w)
    after = sc.reciprocal_product(sc.transform_twist(R, p, t), sc.transform_wrench(R, p, w))
    np.testing.assert_allclose(after, before, rtol=1e-10, atol=1e-8)


def test_adjoint_matches_matrix_exponential(rng):
    """[Ad_T] S is the twist whose matrix is T [S] T^-1 (independent: 4x4 matrices)."""
    R, p = random_rigid(rng)
    S = rng.normal(size=6)
    hat = np.zeros((4, 4))
    hat[:3, :3] = sc.skew(S[:3])
    hat[:3, 3] = S[3:]
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = R, p
    conj = T @ hat @ np.linalg.inv(T)
    expect = np.concatenate([[conj[2, 1], conj[0, 2], conj[1, 0]], conj[:3, 3]])
    np.testing.assert_allclose(sc.transform_twist(R, p, S), expect, atol=1e-9)
    Ri, pi = sc.rigid_inverse(R, p)
    np.testing.assert_allclose(sc.transform_twist(Ri, pi, sc.transform_twist(R, p, S)), S,
                               atol=1e-9)


def test_wrench_transform_hand_case():
    """A force along X at the origin of frame b, with b's origin at (0, 0, 10) in s:
    in s the moment is (0, 0, 10) x (1, 0, 0) = (0, 10, 0)."""
    np.testing.assert_allclose(sc.transform_wrench(np.eye(3), [0, 0, 10], [1, 0, 0, 0, 0, 0]),
                               [1, 0, 0, 0, 10, 0])


def test_exponential_matches_expm(rng):
    for _ in range(10):
        d, q = random_lines(rng, 1)
        S = sc.line_twist(d[0], q[0], rng.uniform(-20, 20))
        th = rng.uniform(-3, 3)
        hat = np.zeros((4, 4))
        hat[:3, :3] = sc.skew(S[:3])
        hat[:3, 3] = S[3:]
        T = expm(hat * th)
        R, p = sc.twist_exponential(S, th)
        np.testing.assert_allclose(R, T[:3, :3], atol=1e-10)
        np.testing.assert_allclose(p, T[:3, 3], atol=1e-8)
    R, p = sc.twist_exponential(sc.translation([0, 0, 1]), 7.0)
    np.testing.assert_allclose(p, [0, 0, 7])
    np.testing.assert_allclose(sc.rotation_exponential(np.array([1e-12, 0, 0])), np.eye(3),
                               atol=1e-11)


def test_rank_hand_cases():
    # four parallel lines (not all coplanar): rotation about Z plus translations in XY, rank 3
    lines = np.stack([sc.line_twist([0, 0, 1], [x, 0, 0]) for x in (0, 100, 250)]
                     + [sc.line_twist([0, 0, 1], [0, 80, 0])])
    assert sc.system_rank(lines, L) == 3
    assert sc.system_rank(lines[:2], L) == 2
    planar = np.stack([sc.line_twist([0, 0, 1], [0, 0, 0]), sc.translation([1, 0, 0]),
                       sc.translation([0, 1, 0]), sc.line_twist([0, 0, 1], [5, 5, 0])])
    assert sc.system_rank(planar, L) == 3
    assert sc.system_rank(np.eye(6)[None], L) == 6
    assert sc.system_rank(np.zeros((1, 2, 6)), L) == 0


def test_reciprocal_system_against_scipy_null_space(rng):
    """Independent: the null space of the matrix of rows (v; ω) computed by scipy."""
    for k in (1, 2, 3, 4, 5):
        S = rng.normal(size=(k, 6)) * [1, 1, 1, 200, 200, 200]
        W = sc.reciprocal_system(S, L)
        assert W.shape == (6 - k, 6)
        prod = sc.reciprocal_product(S[:, None, :], W[None, :, :])
        assert np.abs(prod).max() < 1e-8 * L
        ref = null_space(np.concatenate([S[:, 3:], S[:, :3]], -1))
        assert sc.system_rank(np.concatenate([W, ref.T]), L) == 6 - k


def test_reciprocal_of_reciprocal_spans_original(rng):
    S = rng.normal(size=(7, 4, 6)) * [1, 1, 1, 200, 200, 200]   # batch of 7 systems
    back = sc.reciprocal_system(sc.reciprocal_system(S, L), L)
    assert back.shape == (7, 4, 6)
    both = np.concatenate([S, back], -2)
    assert np.all(sc.system_rank(both, L) == 4)
    assert np.all(sc.span_contains(back, S[:, 0], L))


def test_stacked_matches_one_by_one(rng):
    S = rng.normal(size=(5, 3, 4, 6)) * [1, 1, 1, 100, 100, 100]
    ranks = sc.system_rank(S, L)
    assert ranks.shape == (5, 3)
    W = sc.reciprocal_system(S, L)
    for i in range(5):
        for j in range(3):
            Wij = sc.reciprocal_system(S[i, j], L)
            assert sc.system_rank(np.concatenate([W[i, j], Wij]), L) == 2


def test_non_uniform_rank_batch_pads_with_zero_screws():
    """A batch whose systems differ in rank (a degenerate pose among regular ones): the
    basis has 6 - (smallest rank) rows, the extra rows of a larger-rank system are zero,
    and each system's nonzero rows are its reciprocal (checked by reciprocity and rank)."""
    a = np.stack([np.eye(6)[:3], np.concatenate([np.eye(6)[:2], np.eye(6)[:1]])])
    r = sc.reciprocal_system(a, L)
    assert r.shape == (2, 4, 6)
    for k, rank in enumerate((3, 2)):
        rows = r[k][np.linalg.norm(r[k], axis=-1) > 0]
        assert len(rows) == 6 - rank
        assert np.allclose(sc.reciprocal_product(a[k][:, None, :], rows[None, :, :]), 0)
        assert sc.system_rank(rows, L) == 6 - rank


def test_span_intersection_against_linear_algebra(rng):
    """Independent: U ∩ V from the null space of [A; -B]ᵀ (coefficients a, b with aA = bB)."""
    base = rng.normal(size=(2, 6))
    A = np.concatenate([base, rng.normal(size=(2, 6))])        # 4-system
    B = np.concatenate([rng.normal(size=(2, 2)) @ base, rng.normal(size=(1, 6))])  # 3-system
    got = sc.span_intersection([A, B], 1.0)
    N = null_space(np.concatenate([A, -B]).T)
    expect = N[:4].T @ A
    assert got.shape[0] == expect.shape[0] == 2
    assert sc.system_rank(np.concatenate([got, expect]), 1.0) == 2


def test_units_scale_invariance(rng):
    """Rank does not depend on the unit of length: the same lines in mm and in metres."""
    d, q = random_lines(rng, 5)
    s_mm = sc.line_twist(d, q)
    s_m = sc.line_twist(d, q / 1000)
    assert sc.system_rank(s_mm, 400.0) == sc.system_rank(s_m, 0.4) == 5


def test_spatial_twist_of_screw_motion(rng):
    """Moving a frame along exp([S] t) has spatial twist S (finite differences)."""
    d, q = random_lines(rng, 1)
    S = sc.line_twist(d[0], q[0], 12.0)
    R0, p0 = random_rigid(rng)
    h = 1e-6

    def pose(t):
        R, p = sc.twist_exponential(S, t)
        return R @ R0, R @ p0 + p

    (Rp, pp), (Rm, pm), (Rc, pc) = pose(h), pose(-h), pose(0.0)
    got = sc.spatial_twist(Rc, (Rp - Rm) / (2 * h), pc, (pp - pm) / (2 * h))
    np.testing.assert_allclose(got, S, atol=1e-6)


def test_reduced_row_echelon_canonical(rng):
    S = rng.normal(size=(3, 6)) * [1, 1, 1, 100, 100, 100]
    M = rng.normal(size=(3, 3))
    np.testing.assert_allclose(sc.reduced_row_echelon(S, L), sc.reduced_row_echelon(M @ S, L),
                               atol=1e-8)
    assert sc.reduced_row_echelon(np.stack([S[0], 2 * S[0]]), L).shape == (1, 6)


def test_normalize(rng):
    d, q = random_lines(rng, 4)
    s = 3.5 * sc.line_twist(d, q, 2.0)
    np.testing.assert_allclose(sc.normalize(s), sc.line_twist(d, q, 2.0), atol=1e-12)
    np.testing.assert_allclose(sc.normalize([0, 0, 0, 0, 0, -7.0]), [0, 0, 0, 0, 0, -1])
