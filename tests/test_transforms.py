"""Tests for graphics_transforms.transforms (EQ 3-14, EQ 6/7, FIGURE 19); scipy is the oracle."""

import numpy as np
import pytest
from hypothesis import given, strategies as st
from hypothesis.extra.numpy import arrays
from scipy.spatial.transform import Rotation

from graphics_transforms import (
    compose,
    from_homogeneous,
    homogeneous_scale,
    identity,
    interpolate_matrices,
    rotate_axis,
    rotate_x,
    rotate_y,
    rotate_z,
    row_vector_form,
    scale,
    to_homogeneous,
    transform_points,
    transform_points_row,
    transform_vectors,
    translate,
)

angles = st.floats(-10, 10, allow_nan=False)
coords = st.floats(-100, 100, allow_nan=False)
vec3 = arrays(float, 3, elements=coords)
axis3 = arrays(float, 3, elements=st.floats(-1, 1)).filter(lambda a: np.linalg.norm(a) > 1e-3)
points = arrays(float, st.tuples(st.integers(1, 5), st.just(3)), elements=coords)


def rigid(seed):
    rng = np.random.default_rng(seed)
    return compose(translate(rng.normal(size=3)), rotate_axis(rng.normal(size=3), rng.normal()))


# --- against scipy ---------------------------------------------------------

@given(axis3, angles)
def test_rotate_axis_matches_scipy_rotvec(axis, angle):
    k = axis / np.linalg.norm(axis)
    expected = Rotation.from_rotvec(angle * k).as_matrix()
    M = rotate_axis(axis, angle)
    np.testing.assert_allclose(M[:3, :3], expected, atol=1e-12)
    np.testing.assert_array_equal(M[3], [0, 0, 0, 1])
    np.testing.assert_array_equal(M[:3, 3], 0)


@pytest.mark.parametrize("fn, axis", [(rotate_x, "x"), (rotate_y, "y"), (rotate_z, "z")])
@given(angle=angles)
def test_rotate_xyz_match_scipy_euler(fn, axis, angle):
    expected = Rotation.from_euler(axis, angle).as_matrix()
    np.testing.assert_allclose(fn(angle)[:3, :3], expected, atol=1e-12)


def test_rotations_follow_right_hand_rule():
    # EQ 12-14: +90 degrees takes y -> z (x axis), z -> x (y axis), x -> y (z axis)
    q = np.pi / 2
    np.testing.assert_allclose(transform_points(rotate_x(q), [0, 1, 0]), [0, 0, 1], atol=1e-15)
    np.testing.assert_allclose(transform_points(rotate_y(q), [0, 0, 1]), [1, 0, 0], atol=1e-15)
    np.testing.assert_allclose(transform_points(rotate_z(q), [1, 0, 0]), [0, 1, 0], atol=1e-15)


def test_rotate_y_matches_figure_19_matrices():
    np.testing.assert_allclose(rotate_y(np.pi / 2)[:3, :3], [[0, 0, 1], [0, 1, 0], [-1, 0, 0]], atol=1e-15)
    np.testing.assert_allclose(rotate_y(-np.pi / 2)[:3, :3], [[0, 0, -1], [0, 1, 0], [1, 0, 0]], atol=1e-15)


def test_rotate_stacks_broadcast():
    a = np.linspace(0, 1, 6).reshape(2, 3)
    assert rotate_x(a).shape == (2, 3, 4, 4)
    np.testing.assert_allclose(rotate_z(a)[1, 2], rotate_z(a[1, 2]))
    R = rotate_axis(np.eye(3), np.array([[0.1], [0.2]]))  # axes (3,3) x angles (2,1)
    assert R.shape == (2, 3, 4, 4)
    np.testing.assert_allclose(R[1, 0], rotate_x(0.2))


# --- translate / scale / homogeneous scale -----------------------------------

@given(vec3, vec3)
def test_translate_moves_points(t, p):
    np.testing.assert_allclose(transform_points(translate(*t), p), p + t)
    np.testing.assert_array_equal(translate(t), translate(*t))


def test_translate_stacks_and_vector_form():
    T = translate(np.arange(4.0), 0, 1)
    assert T.shape == (4, 4, 4)
    np.testing.assert_array_equal(T[2, :3, 3], [2, 0, 1])
    assert translate(np.ones((5, 3))).shape == (5, 4, 4)


def test_scale_uniform_and_per_axis():
    np.testing.assert_array_equal(np.diag(scale(2)), [2, 2, 2, 1])
    np.testing.assert_array_equal(np.diag(scale(1, 2, 3)), [1, 2, 3, 1])
    np.testing.assert_allclose(transform_points(scale(1, 2, 3), [1, 1, 1]), [1, 2, 3])
    assert scale([1, 2], 1, 1).shape == (2, 4, 4)


@given(st.floats(0.01, 100) | st.floats(-100, -0.01), vec3)
def test_homogeneous_scale_equals_scale(s, p):
    # EQ 11: diag(1,1,1,1/s) followed by the divide by w scales by s
    np.testing.assert_allclose(np.diag(homogeneous_scale(s)), [1, 1, 1, 1 / s])
    np.testing.assert_allclose(transform_points(homogeneous_scale(s), p), s * p, rtol=1e-12, atol=1e-9)


def test_identity_leaves_points():
    np.testing.assert_array_equal(identity(), np.eye(4))
    assert identity(3).shape == (3, 4, 4)
    p = np.array([[1.0, -2, 3]])
    np.testing.assert_array_equal(transform_points(identity(), p), p)


# --- composition EQ 6, row vectors EQ 7 --------------------------------------

@given(st.integers(0, 2**32 - 1), st.integers(0, 2**32 - 1), points)
def test_compose_rightmost_acts_first(sa, sb, P):
    A, B = rigid(sa), rigid(sb)
    np.testing.assert_allclose(
        transform_points(compose(A, B), P), transform_points(A, transform_points(B, P)), atol=1e-9
    )


def test_compose_order_matters_and_many_factors():
    T, R = translate(1, 0, 0), rotate_z(np.pi / 2)
    np.testing.assert_allclose(transform_points(compose(T, R), [1, 0, 0]), [1, 1, 0], atol=1e-15)
    np.testing.assert_allclose(transform_points(compose(R, T), [1, 0, 0]), [0, 2, 0], atol=1e-15)
    Ms = [rigid(i) for i in range(6)]  # EQ 6: M = M1 M2 ... M6
    np.testing.assert_allclose(compose(*Ms), np.linalg.multi_dot(Ms))


@given(st.integers(0, 2**32 - 1), st.integers(0, 2**32 - 1), points)
def test_row_and_column_conventions_agree(sa, sb, P):
    # EQ 7: P' = P M6^T ... M1^T = P (M1...M6)^T
    A, B = rigid(sa), rigid(sb)
    col = transform_points(compose(A, B), P)
    row = transform_points_row(P, row_vector_form(B) @ row_vector_form(A))
    np.testing.assert_allclose(row, col, atol=1e-9)
    np.testing.assert_allclose(row_vector_form(compose(A, B)), row_vector_form(B) @ row_vector_form(A))


def test_row_vector_form_puts_translation_in_bottom_row():
    np.testing.assert_array_equal(row_vector_form(translate(1, 2, 3))[3], [1, 2, 3, 1])


# --- transform_points / vectors ----------------------------------------------

@given(st.integers(0, 2**32 - 1), points)
def test_transform_points_matches_homogeneous_product(seed, P):
    M = rigid(seed)
    expected = (to_homogeneous(P) @ M.T)[:, :3]
    np.testing.assert_allclose(transform_points(M, P), expected, atol=1e-9)


def test_transform_points_shapes():
    M = rotate_z(0.3)
    assert transform_points(M, [1, 2, 3]).shape == (3,)
    assert transform_points(M, np.zeros((7, 3))).shape == (7, 3)
    assert transform_points(M, np.zeros((2, 5, 3))).shape == (2, 5, 3)
    stack = rotate_z(np.linspace(0, 1, 4))  # (4, 4, 4) against (4, 3): one matrix per point
    P = np.ones((4, 3))
    out = transform_points(stack, P)
    assert out.shape == (4, 3)
    np.testing.assert_allclose(out[2], transform_points(stack[2], P[2]))
    assert transform_points(stack[:, None], np.ones((5, 3))).shape == (4, 5, 3)


def test_transform_points_does_not_modify_input():
    P = np.ones((3, 3))
    transform_points(translate(1, 1, 1), P)
    np.testing.assert_array_equal(P, 1)


def test_transform_points_projective_divides_by_w():
    M = np.eye(4)
    M[3] = [0, 0, 1, 0]  # w = z: a perspective-like divide
    np.testing.assert_allclose(transform_points(M, [2, 4, 2]), [1, 2, 1])
    stack = np.stack([np.eye(4), M])
    np.testing.assert_allclose(transform_points(stack, [[2, 4, 2], [2, 4, 2]]), [[2, 4, 2], [1, 2, 1]])


def test_transform_vectors_ignore_translation():
    M = compose(translate(5, 5, 5), rotate_z(np.pi / 2))
    np.testing.assert_allclose(transform_vectors(M, [1, 0, 0]), [0, 1, 0], atol=1e-15)
    assert transform_vectors(rotate_z(np.zeros(3)), np.ones((3, 3))).shape == (3, 3)


def test_homogeneous_round_trip():
    P = np.arange(12.0).reshape(4, 3)
    h = to_homogeneous(P)
    np.testing.assert_array_equal(h[:, 3], 1)
    np.testing.assert_array_equal(from_homogeneous(h), P)
    np.testing.assert_allclose(from_homogeneous([2, 4, 6, 2]), [1, 2, 3])


# --- FIGURE 19 -----------------------------------------------------------------

def test_interpolate_matrices_figure_19():
    mid = interpolate_matrices(rotate_y(np.pi / 2), rotate_y(-np.pi / 2), 0.5)
    np.testing.assert_allclose(mid[:3, :3], [[0, 0, 0], [0, 1, 0], [0, 0, 0]], atol=1e-15)
    assert abs(np.linalg.det(mid[:3, :3])) < 1e-15  # not a rotation


def test_interpolate_matrices_endpoints_and_t_shape():
    A, B = rotate_x(0.2), translate(1, 2, 3)
    out = interpolate_matrices(A, B, np.linspace(0, 1, 5))
    assert out.shape == (5, 4, 4)
    np.testing.assert_allclose(out[0], A)
    np.testing.assert_allclose(out[-1], B)
    assert interpolate_matrices(np.stack([A, B]), B, [0.0, 0.5, 1.0]).shape == (3, 2, 4, 4)
    assert interpolate_matrices(A[:3, :3], B[:3, :3], 0.3).shape == (3, 3)


# --- bad input: one test per case ---------------------------------------------

def test_rotate_axis_zero_axis():
    with pytest.raises(ValueError, match="non-zero axis"):
        rotate_axis([0, 0, 0], 1.0)


def test_rotate_axis_wrong_shape():
    with pytest.raises(ValueError, match=r"axis of shape \(\.\.\., 3\), got \(2,\)"):
        rotate_axis([1, 0], 1.0)


def test_rotate_axis_shapes_do_not_broadcast():
    with pytest.raises(ValueError, match="broadcast"):
        rotate_axis(np.eye(3), [0.1, 0.2])


def test_rotate_nan_angle():
    with pytest.raises(ValueError, match="finite"):
        rotate_x(np.nan)


def test_rotate_non_numeric_angle():
    with pytest.raises(ValueError, match="numeric"):
        rotate_z("ninety")


def test_translate_two_offsets():
    with pytest.raises(ValueError, match="three offsets"):
        translate(1, 2)


def test_translate_vector_wrong_shape():
    with pytest.raises(ValueError, match=r"translation vector t of shape \(\.\.\., 3\), got \(2,\)"):
        translate([1, 2])


def test_translate_offsets_do_not_broadcast():
    with pytest.raises(ValueError, match="broadcast"):
        translate([1, 2], [1, 2, 3], 0)


def test_scale_two_factors():
    with pytest.raises(ValueError, match="uniform"):
        scale(1, 2)


def test_homogeneous_scale_zero():
    with pytest.raises(ValueError, match="non-zero scale"):
        homogeneous_scale(0)


def test_from_homogeneous_w_zero():
    with pytest.raises(ValueError, match="point at infinity"):
        from_homogeneous([1, 0, 0, 0])


def test_from_homogeneous_w_tiny_overflows():
    with pytest.raises(ValueError, match="effectively a point at infinity"):
        from_homogeneous([1e300, 0, 0, 1e-300])


def test_transform_points_to_infinity():
    M = np.eye(4)
    M[3] = [0, 0, 1, 0]
    with pytest.raises(ValueError, match="point at infinity"):
        transform_points(M, [1, 1, 0])


def test_transform_points_wrong_matrix_shape():
    with pytest.raises(ValueError, match=r"M of shape \(\.\.\., 4, 4\), got \(3, 3\)"):
        transform_points(np.eye(3), [1, 2, 3])


def test_transform_points_wrong_point_shape():
    with pytest.raises(ValueError, match=r"points of shape \(\.\.\., 3\), got \(4,\)"):
        transform_points(np.eye(4), [1, 2, 3, 1])


def test_transform_points_nan_point():
    with pytest.raises(ValueError, match="finite"):
        transform_points(np.eye(4), [1, np.nan, 3])


def test_transform_points_stack_mismatch():
    with pytest.raises(ValueError, match="broadcast"):
        transform_points(rotate_z(np.zeros(3)), np.zeros((4, 3)))


def test_transform_points_row_stack_mismatch():
    with pytest.raises(ValueError, match="broadcast"):
        transform_points_row(np.zeros((4, 3)), rotate_z(np.zeros(3)))


def test_compose_nothing():
    with pytest.raises(ValueError, match="at least one matrix"):
        compose()


def test_compose_mixed_sizes():
    with pytest.raises(ValueError, match=r"M2 of shape \(\.\.\., 4, 4\), got \(3, 3\)"):
        compose(np.eye(4), np.eye(3))


def test_row_vector_form_not_square():
    with pytest.raises(ValueError, match=r"\(\.\.\., 4, 4\) or \(\.\.\., 3, 3\), got \(3,\)"):
        row_vector_form([1, 2, 3])


def test_interpolate_matrices_size_mismatch():
    with pytest.raises(ValueError, match=r"M2 of shape \(\.\.\., 4, 4\), got \(3, 3\)"):
        interpolate_matrices(np.eye(4), np.eye(3), 0.5)


def test_interpolate_matrices_nan_t():
    with pytest.raises(ValueError, match="finite values in t"):
        interpolate_matrices(np.eye(4), np.eye(4), np.nan)
