"""Tests for graphics_transforms.placement (FIGURE 10–13, EQ 15–17).

scipy.spatial.transform.Rotation is the oracle for the rotations.
"""

import numpy as np
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from scipy.spatial.transform import Rotation

import graphics_transforms as gt
from graphics_transforms.placement import (
    align_rotations_from_projections,
    frame_from_direction,
    is_rigid_motion,
    matrix_from_axes,
    rigid_motion_report,
    rotate_about_point,
)

finite = st.floats(-10, 10, allow_nan=False, allow_infinity=False)
vec3 = arrays(float, 3, elements=finite)
angle = st.floats(-2 * np.pi, 2 * np.pi, allow_nan=False)
seed = st.integers(0, 2**32 - 1)


def random_rotation(s):
    return Rotation.random(random_state=s).as_matrix()


def big_enough(v, n=1e-3):
    return np.linalg.norm(v) > n


# --------------------------------------------------------------------------- matrix_from_axes


@given(seed, vec3)
def test_matrix_from_axes_puts_axes_in_columns(s, p):
    R = random_rotation(s)
    M = matrix_from_axes(R[:, 0], R[:, 1], R[:, 2], position=p)
    assert M.shape == (4, 4)
    np.testing.assert_allclose(M[:3, :3], R, atol=1e-12)
    np.testing.assert_allclose(M[:3, 3], p)
    np.testing.assert_array_equal(M[3], [0, 0, 0, 1])
    # EQ 15: X = M·x, Y = M·y, Z = M·z (directions, w = 0)
    for i in range(3):
        e = np.zeros(4)
        e[i] = 1
        np.testing.assert_allclose((M @ e)[:3], R[:, i], atol=1e-12)


def test_matrix_from_axes_default_position_and_stack():
    Rs = Rotation.random(5, random_state=1).as_matrix()
    M = matrix_from_axes(Rs[..., 0], Rs[..., 1], Rs[..., 2])
    assert M.shape == (5, 4, 4)
    np.testing.assert_allclose(M[:, :3, 3], 0)
    np.testing.assert_allclose(M[:, :3, :3], Rs, atol=1e-12)
    # broadcasting one position over the stack
    M2 = matrix_from_axes(Rs[..., 0], Rs[..., 1], Rs[..., 2], position=[1, 2, 3])
    np.testing.assert_allclose(M2[:, :3, 3], np.tile([1, 2, 3], (5, 1)))


def test_matrix_from_axes_example_from_docstring():
    M = matrix_from_axes([0, 0, -1], [0, 1, 0], [1, 0, 0], position=[5, 0, 0])
    np.testing.assert_allclose(M @ [0, 0, 1, 1], [6, 0, 0, 1])


def test_matrix_from_axes_not_unit_says_which_and_by_how_much():
    with pytest.raises(ValueError, match=r"unit axes.*\|Y\| = 2.*off by 1"):
        matrix_from_axes([1, 0, 0], [0, 2, 0], [0, 0, 1])


def test_matrix_from_axes_not_orthogonal_gives_angle():
    c, s = np.cos(np.radians(80)), np.sin(np.radians(80))
    with pytest.raises(ValueError, match=r"orthogonal.*X·Y = 0.17.*80°"):
        matrix_from_axes([1, 0, 0], [c, s, 0], [0, 0, 1])


def test_matrix_from_axes_left_handed():
    with pytest.raises(ValueError, match=r"right-handed.*\(X × Y\)·Z = -1.*reflection"):
        matrix_from_axes([1, 0, 0], [0, 1, 0], [0, 0, -1])


def test_matrix_from_axes_stack_error_names_item():
    X = np.tile([1.0, 0, 0], (3, 1))
    Y = np.tile([0.0, 1, 0], (3, 1))
    Z = np.tile([0.0, 0, 1], (3, 1))
    Z[2] = [0, 0, -1]
    with pytest.raises(ValueError, match=r"left-handed one \(stack item \(2,\)\)"):
        matrix_from_axes(X, Y, Z)


@pytest.mark.parametrize(
    "args, pattern",
    [
        (([1, 0], [0, 1, 0], [0, 0, 1]), r"expected X of shape \(\.\.\., 3\), got \(2,\)"),
        (([1, 0, 0], [0, 1, 0], [0, 0, np.nan]), r"finite values in Z"),
        (([1, 0, 0], [0, 1, 0], "z"), r"Z to be numeric"),
        ((np.eye(3)[:2], np.eye(3)[:3], np.eye(3)[:3]), r"broadcast"),
    ],
)
def test_matrix_from_axes_bad_input(args, pattern):
    with pytest.raises(ValueError, match=pattern):
        matrix_from_axes(*args)


# --------------------------------------------------------------------------- frame_from_direction


@given(vec3, vec3, vec3)
def test_frame_from_direction_properties(nose, up, p):
    assume(big_enough(nose) and big_enough(up))
    n, u = nose / np.linalg.norm(nose), up / np.linalg.norm(up)
    assume(np.linalg.norm(np.cross(n, u)) > 1e-3)
    M = frame_from_direction(nose, up, p)
    assert is_rigid_motion(M)
    np.testing.assert_allclose(M[:3, 2], n, atol=1e-9)  # nose +z goes to the nose
    np.testing.assert_allclose(M[:3, 3], p)
    X, Y = M[:3, 0], M[:3, 1]
    assert Y @ u > 0  # up stays on the side of the hint
    assert abs(X @ u) < 1e-9  # X ⟂ up: Y lies in the plane of nose and up
    np.testing.assert_allclose(np.cross(X, Y), n, atol=1e-9)


def test_frame_from_direction_default_up_and_level_flight():
    M = frame_from_direction([1, 0, 0])
    # nose along +x, up stays +y, so the wing (X) is along -z (a yaw of +90° about y)
    np.testing.assert_allclose(M[:3, :3], gt.rotate_y(np.pi / 2)[:3, :3], atol=1e-12)


def test_frame_from_direction_stack():
    noses = np.array([[0, 0, 1], [1, 0, 0], [0, 0.5, 1]], float)
    M = frame_from_direction(noses, [0, 1, 0], np.zeros((3, 3)))
    assert M.shape == (3, 4, 4)
    assert np.all(is_rigid_motion(M))


@pytest.mark.parametrize("up", [[0, 2, 0], [0, -1, 0]])
def test_frame_from_direction_parallel_is_an_error(up):
    with pytest.raises(ValueError, match=r"up_hint not parallel to nose.*roll about the nose"):
        frame_from_direction([0, 3, 0], up)


def test_frame_from_direction_zero_vectors():
    with pytest.raises(ValueError, match=r"non-zero nose"):
        frame_from_direction([0, 0, 0])
    with pytest.raises(ValueError, match=r"non-zero up_hint"):
        frame_from_direction([0, 0, 1], [0, 0, 0])


# --------------------------------------------------------------------------- FIGURE 11-12 route


@given(vec3)
def test_projection_route_points_the_nose(d):
    assume(np.hypot(d[1], d[2]) > 1e-3)
    a = align_rotations_from_projections(d)
    n = d / np.linalg.norm(d)
    np.testing.assert_allclose(a.matrix[:3, 2], n, atol=1e-9)
    assert a.z_angle == 0
    assert -np.pi / 2 <= a.y_angle <= np.pi / 2
    # the composition is the one documented: Rx(x_angle) Ry(y_angle) Rz(roll), i.e.
    # scipy's intrinsic 'XYZ' with the same angles
    R = Rotation.from_euler("XYZ", [a.x_angle, a.y_angle, a.z_angle]).as_matrix()
    np.testing.assert_allclose(a.matrix[:3, :3], R, atol=1e-9)
    # FIGURE 11: the y-z projection, and the x-rotation (by -x_angle) that takes the
    # direction into the x-z plane (FIGURE 12)
    np.testing.assert_allclose(a.yz_projection, [0, n[1], n[2]], atol=1e-12)
    into_xz = gt.rotate_x(-a.x_angle)[:3, :3] @ n
    np.testing.assert_allclose(into_xz, a.xz_projection, atol=1e-9)
    assert abs(a.xz_projection[1]) == 0
    # and the y-rotation takes that onto z
    np.testing.assert_allclose(gt.rotate_y(-a.y_angle)[:3, :3] @ into_xz, [0, 0, 1], atol=1e-9)


@given(vec3, vec3, vec3)
def test_projection_route_with_up_agrees_with_axes_route(d, up, p):
    assume(np.hypot(d[1], d[2]) > 1e-3 and big_enough(up))
    n, u = d / np.linalg.norm(d), up / np.linalg.norm(up)
    assume(np.linalg.norm(np.cross(n, u)) > 1e-3)
    a = align_rotations_from_projections(d, up=up, position=p)
    np.testing.assert_allclose(a.matrix, frame_from_direction(d, up, p), atol=1e-8)


def test_projection_route_known_angles():
    # nose straight up (+y): pitch by -90° about x (Rx(-90°) z = +y), no y turn
    a = align_rotations_from_projections([0, 5, 0])
    np.testing.assert_allclose([a.x_angle, a.y_angle], [-np.pi / 2, 0], atol=1e-12)
    # nose along (1, 0, 1): only the FIGURE 12 angle, 45°
    a = align_rotations_from_projections([1, 0, 1])
    np.testing.assert_allclose([a.x_angle, a.y_angle], [0, np.pi / 4], atol=1e-12)


def test_projection_route_stack_and_position():
    d = np.array([[0, 0, 1], [0, 1, 1], [1, 1, 1], [-1, -1, -1]], float)
    a = align_rotations_from_projections(d, position=[1, 2, 3])
    assert a.matrix.shape == (4, 4, 4) and a.x_angle.shape == (4,)
    np.testing.assert_allclose(a.matrix[:, :3, 2], d / np.linalg.norm(d, axis=1)[:, None])
    np.testing.assert_allclose(a.matrix[:, :3, 3], np.tile([1, 2, 3], (4, 1)))


@pytest.mark.parametrize("d", [[1, 0, 0], [-2, 0, 0], [1, 1e-13, 0]])
def test_projection_route_degenerate_direction(d):
    with pytest.raises(ValueError, match=r"projection onto the y-z plane \(FIGURE 11\).*along ±x"):
        align_rotations_from_projections(d)
    a = align_rotations_from_projections(d, allow_degenerate=True)
    assert a.x_angle == 0
    np.testing.assert_allclose(a.matrix[:3, 2], np.sign(d[0]) * np.array([1, 0, 0]), atol=1e-9)
    assert np.all(np.isfinite(a.matrix))


def test_projection_route_errors():
    with pytest.raises(ValueError, match=r"non-zero direction"):
        align_rotations_from_projections([0, 0, 0])
    with pytest.raises(ValueError, match=r"up not parallel to direction"):
        align_rotations_from_projections([0, 1, 1], up=[0, -2, -2])
    with pytest.raises(ValueError, match=r"expected direction of shape"):
        align_rotations_from_projections([0, 1])


# --------------------------------------------------------------------------- rigid motions


@given(seed, vec3)
def test_rigid_motions_are_rigid(s, p):
    M = gt.compose(gt.translate(p), gt.rotate_axis(*_rotvec_axis_angle(s)))
    assert is_rigid_motion(M) is True
    r = rigid_motion_report(M)
    assert r.rigid and r.kinds == () and str(r).startswith("rigid motion")


def _rotvec_axis_angle(s):
    rv = Rotation.random(random_state=s).as_rotvec()
    ang = np.linalg.norm(rv)
    return (rv / ang if ang > 1e-9 else np.array([0, 0, 1.0])), ang


@given(seed, st.floats(0.2, 5).filter(lambda k: abs(k - 1) > 1e-3))
def test_scaled_rotation_is_not_rigid(s, k):
    R = gt.rotate_axis(*_rotvec_axis_angle(s))
    M = gt.compose(R, gt.scale(k))
    assert is_rigid_motion(M) is False
    r = rigid_motion_report(M)
    assert r.kinds == ("scale",)
    assert "uniform scale by" in r.reasons[0]


def test_is_rigid_motion_stack():
    Ms = np.stack([gt.identity(), gt.scale(2), gt.rotate_z(0.3), gt.homogeneous_scale(2)])
    np.testing.assert_array_equal(is_rigid_motion(Ms), [True, False, True, False])
    assert is_rigid_motion(Ms).shape == (4,)


@pytest.mark.parametrize(
    "M, kinds, text",
    [
        (gt.scale(1, 2, 1), ("scale",), r"non-uniform.*\[1\.0, 2\.0, 1\.0\]"),
        (gt.homogeneous_scale(2), ("homogeneous_scale",), r"1/w = 2 \(EQ 11\)"),
        (np.diag([1.0, 1, 1, 0]), ("homogeneous_scale",), r"w = 0"),
        (gt.scale(1, 1, -1), ("reflection",), r"det .* -1"),
        (gt.scale(-1), ("reflection",), r"det .* -1"),
        (gt.scale(2, 2, -2), ("scale", "reflection"), r"uniform scale by 2"),
        (np.array([[1, 1, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]]), ("shear",),
         r"columns X and Y .* 45°"),
        (np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, -1, 0.0]]), ("projective",),
         r"perspective"),
        (np.diag([1.0, 1, 0, 1]), ("scale",), r"singular"),
    ],
)
def test_rigid_motion_report_names_the_reason(M, kinds, text):
    r = rigid_motion_report(M)
    assert not r.rigid
    assert r.kinds == kinds
    assert len(r.reasons) == len(kinds)
    assert is_rigid_motion(M) is False
    import re

    assert re.search(text, str(r)), str(r)


def test_rigid_motion_report_shear_with_volume_change():
    M = gt.identity()
    M[:3, :3] = [[2, 1, 0], [0, 1, 0], [0, 0, 1]]
    assert rigid_motion_report(M).kinds == ("shear", "scale")


def test_rigid_motion_report_rejects_stacks_and_bad_shapes():
    with pytest.raises(ValueError, match=r"one matrix M of shape \(4, 4\), got a stack"):
        rigid_motion_report(np.stack([np.eye(4)] * 2))
    with pytest.raises(ValueError, match=r"expected M of shape \(\.\.\., 4, 4\), got \(3, 3\)"):
        rigid_motion_report(np.eye(3))
    with pytest.raises(ValueError, match=r"expected M of shape"):
        is_rigid_motion(np.eye(3))


# --------------------------------------------------------------------------- rotate_about_point


@given(vec3, vec3, angle, vec3)
def test_rotate_about_point_matches_scipy(p, axis, theta, x):
    assume(big_enough(axis))
    M = rotate_about_point(p, axis, theta)
    R = Rotation.from_rotvec(axis / np.linalg.norm(axis) * theta)
    expected = R.apply(x - p) + p
    np.testing.assert_allclose(gt.transform_points(M, x), expected, atol=1e-8)
    np.testing.assert_allclose(gt.transform_points(M, p), p, atol=1e-8)  # the pivot stays
    assert is_rigid_motion(M)


def test_rotate_about_point_is_T_R_T_inverse():
    p = np.array([1.0, 2, 3])
    M = rotate_about_point(p, [0, 0, 1], np.pi / 2)
    np.testing.assert_allclose(
        M, gt.translate(p) @ gt.rotate_z(np.pi / 2) @ gt.translate(-p), atol=1e-12
    )
    # a stack of angles
    Ms = rotate_about_point(p, [0, 0, 1], np.linspace(0, np.pi, 5))
    assert Ms.shape == (5, 4, 4)
    np.testing.assert_allclose(Ms[..., :3, 3] @ [0, 0, 1], 0, atol=1e-12)


def test_rotate_about_point_errors():
    with pytest.raises(ValueError, match=r"axis"):
        rotate_about_point([0, 0, 0], [0, 0, 0], 1.0)
    with pytest.raises(ValueError, match=r"expected point of shape"):
        rotate_about_point([0, 0], [0, 0, 1], 1.0)
    with pytest.raises(ValueError, match=r"finite values in angle"):
        rotate_about_point([0, 0, 0], [0, 0, 1], np.inf)


def test_reexported_from_package():
    for name in ("matrix_from_axes", "frame_from_direction", "align_rotations_from_projections",
                 "is_rigid_motion", "rigid_motion_report", "rotate_about_point"):
        assert getattr(gt, name) is getattr(gt.placement, name)


@given(arrays(float, (4, 4), elements=st.floats(-2, 2, allow_nan=False)), st.booleans())
def test_report_agrees_with_is_rigid_motion(M, affine):
    if affine:
        M[3] = [0, 0, 0, 1]
    r = rigid_motion_report(M)
    assert r.rigid == is_rigid_motion(M)
    assert len(r.kinds) == len(r.reasons)
    assert r.rigid or r.kinds  # not rigid -> at least one reason


@given(seed, vec3)
def test_report_of_a_rigid_motion_with_its_transpose(s, p):
    M = matrix_from_axes(*random_rotation(s).T, position=p)
    assert rigid_motion_report(M).rigid
    if np.linalg.norm(p) > 1e-3:
        assert "projective" in rigid_motion_report(M.T).kinds  # row-vector form: t in the bottom row
