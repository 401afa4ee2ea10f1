"""Tests for graphics_transforms.axis_angle (FIGURE 25-26, rotation vectors).

scipy's ``Rotation.from_rotvec`` / ``as_rotvec`` is the oracle.
"""

import numpy as np
import pytest
from hypothesis import given, strategies as st
from scipy.spatial.transform import Rotation

import graphics_transforms as gt
from graphics_transforms.axis_angle import (
    axis_angle_from_matrix,
    interpolate_axis_angle,
    matrix_from_axis_angle,
    matrix_from_rotation_vector,
    rotation_vector_from_matrix,
)

ATOL = 1e-12
seeds = st.integers(0, 2**32 - 1)
angle = st.floats(-10.0, 10.0, allow_nan=False)
coord = st.floats(-5.0, 5.0, allow_nan=False)
axis_st = st.tuples(coord, coord, coord).filter(lambda v: np.linalg.norm(v) > 1e-3)


def unit(v):
    v = np.asarray(v, float)
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def random_axes(seed, n):
    return unit(np.random.default_rng(seed).normal(size=(n, 3)))


# ------------------------------------------------------------ axis-angle -> R

@given(axis_st, angle)
def test_matrix_from_axis_angle_matches_scipy_rotvec(axis, theta):
    expected = Rotation.from_rotvec(unit(axis) * theta).as_matrix()
    np.testing.assert_allclose(matrix_from_axis_angle(axis, theta), expected, atol=ATOL)


@given(axis_st, angle)
def test_axis_is_fixed_and_length_does_not_matter(axis, theta):
    R = matrix_from_axis_angle(axis, theta)
    np.testing.assert_allclose(R @ unit(axis), unit(axis), atol=ATOL)
    np.testing.assert_allclose(matrix_from_axis_angle(3.5 * np.asarray(axis), theta), R, atol=ATOL)


def test_right_hand_rule_and_elementary_rotations():
    Rz = matrix_from_axis_angle([0, 0, 1], np.pi / 2)
    np.testing.assert_allclose(Rz @ [1, 0, 0], [0, 1, 0], atol=ATOL)  # x -> y
    t = 0.6
    c, s = np.cos(t), np.sin(t)
    np.testing.assert_allclose(
        matrix_from_axis_angle([1, 0, 0], t), [[1, 0, 0], [0, c, -s], [0, s, c]], atol=ATOL
    )  # EQ 12
    np.testing.assert_allclose(
        matrix_from_axis_angle([0, 1, 0], t), [[c, 0, s], [0, 1, 0], [-s, 0, c]], atol=ATOL
    )  # EQ 13


def test_matrix_from_axis_angle_broadcasts():
    axes = random_axes(0, 4)
    R = matrix_from_axis_angle(axes[:, None, :], np.linspace(0, 1, 3))
    assert R.shape == (4, 3, 3, 3)
    np.testing.assert_allclose(R[1, 2], matrix_from_axis_angle(axes[1], 1.0), atol=ATOL)
    assert matrix_from_axis_angle([0, 0, 1], np.zeros(5)).shape == (5, 3, 3)


# ------------------------------------------------------------ R -> axis-angle

@given(seeds)
def test_axis_angle_round_trip_against_scipy(seed):
    rot = Rotation.random(40, random_state=seed)
    R = rot.as_matrix()
    axis, theta = axis_angle_from_matrix(R)
    assert axis.shape == (40, 3) and theta.shape == (40,)
    np.testing.assert_allclose(np.linalg.norm(axis, axis=-1), 1.0, atol=ATOL)
    assert np.all((theta >= 0) & (theta <= np.pi))
    np.testing.assert_allclose(matrix_from_axis_angle(axis, theta), R, atol=ATOL)
    rv = rot.as_rotvec()
    np.testing.assert_allclose(theta, np.linalg.norm(rv, axis=-1), atol=1e-10)
    np.testing.assert_allclose(axis * theta[:, None], rv, atol=1e-9)


@pytest.mark.parametrize("theta", [1e-6, 1e-9, 1e-13, np.pi - 1e-6, np.pi - 1e-9, np.pi - 1e-13, np.pi])
@given(seed=seeds)
def test_axis_angle_round_trip_near_zero_and_pi(theta, seed):
    axes = random_axes(seed, 20)
    R = matrix_from_axis_angle(axes, theta)
    axis, got = axis_angle_from_matrix(R)
    np.testing.assert_allclose(got, theta, atol=1e-9)
    np.testing.assert_allclose(matrix_from_axis_angle(axis, got), R, atol=ATOL)
    if theta > 1e-7:  # the axis itself is determined (up to sign at exactly pi)
        dots = np.sum(axis * axes, axis=-1)
        np.testing.assert_allclose(np.abs(dots), 1.0, atol=1e-9)
        if theta < np.pi - 1e-7:
            assert np.all(dots > 0)


def test_identity_gives_the_conventional_x_axis():
    axis, theta = axis_angle_from_matrix(np.eye(3))
    np.testing.assert_array_equal(axis, [1.0, 0.0, 0.0])
    assert theta == 0.0


def test_axis_angle_from_matrix_keeps_stack_shape():
    R = Rotation.random(6, random_state=2).as_matrix().reshape(3, 2, 3, 3)
    axis, theta = axis_angle_from_matrix(R)
    assert axis.shape == (3, 2, 3) and theta.shape == (3, 2)


# ------------------------------------------------------------ rotation vectors

@given(seeds)
def test_rotation_vector_round_trip_against_scipy(seed):
    rot = Rotation.random(30, random_state=seed)
    rv = rotation_vector_from_matrix(rot.as_matrix())
    np.testing.assert_allclose(rv, rot.as_rotvec(), atol=1e-9)
    np.testing.assert_allclose(matrix_from_rotation_vector(rv), rot.as_matrix(), atol=ATOL)


@given(st.tuples(coord, coord, coord), st.sampled_from([1.0, 1e-4, 1e-9, 1e-15]))
def test_matrix_from_rotation_vector_matches_scipy_also_when_tiny(v, scale):
    r = np.asarray(v) * scale
    np.testing.assert_allclose(
        matrix_from_rotation_vector(r), Rotation.from_rotvec(r).as_matrix(), atol=1e-14
    )


def test_zero_rotation_vector_is_the_identity():
    np.testing.assert_array_equal(matrix_from_rotation_vector([0.0, 0.0, 0.0]), np.eye(3))
    np.testing.assert_array_equal(rotation_vector_from_matrix(np.eye(3)), [0.0, 0.0, 0.0])


# ------------------------------------------------------------ FIGURE 26

@given(axis_st, angle, axis_st, angle)
def test_figure_26_endpoints(a1, t1, a2, t2):
    axis0, th0 = interpolate_axis_angle(a1, t1, a2, t2, 0.0)
    axis1, th1 = interpolate_axis_angle(a1, t1, a2, t2, 1.0)
    np.testing.assert_allclose(axis0, unit(a1), atol=1e-12)
    np.testing.assert_allclose(th0, t1, atol=1e-12)
    np.testing.assert_allclose(th1, t2, atol=1e-12)
    if np.dot(unit(a1), unit(a2)) > -1 + 1e-9:  # antiparallel goes by an arbitrary plane
        np.testing.assert_allclose(axis1, unit(a2), atol=1e-7)


@given(seeds)
def test_figure_26_axis_swings_in_the_plane_at_constant_rate(seed):
    a1, a2 = random_axes(seed, 2)
    k = np.linspace(0, 1, 11)
    axis_k, theta_k = interpolate_axis_angle(a1, 0.3, a2, 1.3, k)
    assert axis_k.shape == (11, 3) and theta_k.shape == (11,)
    np.testing.assert_allclose(np.linalg.norm(axis_k, axis=-1), 1.0, atol=ATOL)
    B = np.cross(a1, a2)                                      # FIGURE 26: B = A1 x A2
    np.testing.assert_allclose(axis_k @ B, 0.0, atol=1e-12)   # stays in the A1-A2 plane
    phi = np.arccos(np.clip(a1 @ a2, -1, 1))
    swung = np.arccos(np.clip(axis_k @ a1, -1, 1))
    np.testing.assert_allclose(swung, k * phi, atol=1e-6)     # A_k = R_B(k phi) A1
    np.testing.assert_allclose(theta_k, 0.3 * (1 - k) + 1.3 * k, atol=1e-12)


def test_figure_26_parallel_axes_keep_the_axis():
    axis_k, theta_k = interpolate_axis_angle([0, 0, 1], 0.2, [0, 0, 5], 1.0, [0.0, 0.5, 1.0])
    np.testing.assert_allclose(axis_k, [[0, 0, 1]] * 3, atol=ATOL)
    np.testing.assert_allclose(theta_k, [0.2, 0.6, 1.0], atol=ATOL)


def test_figure_26_antiparallel_axes_swing_through_a_perpendicular():
    a1 = unit([1.0, 2.0, 3.0])
    axis_k, theta_k = interpolate_axis_angle(a1, 0.5, -a1, 0.5, np.linspace(0, 1, 5))
    assert np.all(np.isfinite(axis_k))
    np.testing.assert_allclose(axis_k[0], a1, atol=ATOL)
    np.testing.assert_allclose(axis_k[-1], -a1, atol=1e-12)
    np.testing.assert_allclose(axis_k[2] @ a1, 0.0, atol=1e-12)  # half way: perpendicular
    B = np.cross(axis_k[1], axis_k[3])                            # one plane throughout
    np.testing.assert_allclose(axis_k @ B, 0.0, atol=1e-12)


def test_figure_26_stack_and_k_shapes():
    a1 = random_axes(1, 4)
    a2 = random_axes(2, 4)
    axis_k, theta_k = interpolate_axis_angle(a1, np.zeros(4), a2, 1.0, np.linspace(0, 1, 5))
    assert axis_k.shape == (5, 4, 3) and theta_k.shape == (5, 4)
    single, th = interpolate_axis_angle(a1[2], 0.0, a2[2], 1.0, 0.25)
    np.testing.assert_allclose(axis_k[1, 2], single, atol=ATOL)
    assert single.shape == (3,) and np.shape(th) == ()


def test_names_are_exported():
    for name in ("matrix_from_axis_angle", "axis_angle_from_matrix", "interpolate_axis_angle",
                 "matrix_from_rotation_vector", "rotation_vector_from_matrix"):
        assert name in gt.__all__


# ------------------------------------------------------------ bad input

def test_zero_axis_is_rejected():
    with pytest.raises(ValueError, match="expected a non-zero axis, got length 0"):
        matrix_from_axis_angle([0.0, 0.0, 0.0], 1.0)


def test_axis_of_wrong_shape_is_rejected():
    with pytest.raises(ValueError, match=r"expected axis of shape \(\.\.\., 3\), got \(2,\)"):
        matrix_from_axis_angle([1.0, 0.0], 1.0)


def test_nan_angle_is_rejected():
    with pytest.raises(ValueError, match="expected finite values in angle"):
        matrix_from_axis_angle([1.0, 0.0, 0.0], np.nan)


def test_unbroadcastable_axis_and_angle_are_rejected():
    with pytest.raises(ValueError, match=r"broadcastable stacks, got \(2, 3\) and \(3,\)"):
        matrix_from_axis_angle(np.ones((2, 3)), np.zeros(3))


def test_non_rotation_is_rejected():
    with pytest.raises(ValueError, match="expected R to be a rotation matrix .* not orthonormal"):
        axis_angle_from_matrix(np.ones((3, 3)))


def test_reflection_is_rejected():
    with pytest.raises(ValueError, match=r"reflection \(det -1\)"):
        rotation_vector_from_matrix(-np.eye(3))


def test_rotation_vector_of_wrong_shape_is_rejected():
    with pytest.raises(ValueError, match=r"expected rotvec of shape \(\.\.\., 3\), got \(4,\)"):
        matrix_from_rotation_vector([0.0, 0.0, 0.0, 1.0])


def test_interpolate_rejects_zero_axis():
    with pytest.raises(ValueError, match="expected a non-zero axis2"):
        interpolate_axis_angle([1, 0, 0], 0.0, [0, 0, 0], 1.0, 0.5)


def test_interpolate_rejects_nan_k():
    with pytest.raises(ValueError, match="expected finite values in k"):
        interpolate_axis_angle([1, 0, 0], 0.0, [0, 1, 0], 1.0, [0.0, np.nan])


# ------------------------------------------------------------ FIGURE 25: the turn between two poses

@given(seeds)
def test_axis_angle_between_is_the_relative_rotation(seed):
    R1, R2 = Rotation.random(2, random_state=seed)
    axis, ang = gt.axis_angle_between(R1.as_matrix(), R2.as_matrix())
    rel = R2 * R1.inv()
    np.testing.assert_allclose(ang, rel.magnitude(), atol=1e-9)
    np.testing.assert_allclose(matrix_from_axis_angle(axis, ang) @ R1.as_matrix(), R2.as_matrix(),
                               atol=1e-9)


def test_axis_angle_between_stacks_identical_and_bad_input():
    R = Rotation.random(5, random_state=1).as_matrix()
    axis, ang = gt.axis_angle_between(R, R[::-1])
    assert axis.shape == (5, 3) and ang.shape == (5,)
    assert ang[2] == pytest.approx(0.0, abs=1e-7)  # the middle pose with itself
    with pytest.raises(ValueError, match="rotation matrix"):
        gt.axis_angle_between(np.eye(3), 2 * np.eye(3))
    with pytest.raises(ValueError, match="broadcast"):
        gt.axis_angle_between(R[:2], R[:3])
