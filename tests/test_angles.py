"""Tests for graphics_transforms.angles (FIGURE 20-24, EQ 18-19, gimbal lock).

scipy.spatial.transform is the oracle: fixed angles are its extrinsic 'xyz',
Euler angles (x, y', z'') its intrinsic 'XYZ'.
"""

import warnings

import numpy as np
import pytest
from hypothesis import given, strategies as st
from scipy.spatial.transform import Rotation

import graphics_transforms as gt
from graphics_transforms.angles import (
    GIMBAL_LOCK_ATOL,
    GimbalLockWarning,
    _rx,
    _ry,
    _rz,
    eq18_check,
    eq19_check,
    euler_angles_from_matrix,
    euler_angles_matrix,
    fixed_angles_from_matrix,
    fixed_angles_matrix,
    gimbal_lock_distance,
    interpolate_fixed_angles,
    nose_direction,
)
from graphics_transforms.axis_angle import axis_angle_from_matrix, matrix_from_axis_angle

ATOL = 1e-12
angle = st.floats(-np.pi, np.pi, allow_nan=False)
wide_angle = st.floats(-20.0, 20.0, allow_nan=False)
# middle angles safely away from gimbal lock
middle = st.floats(-np.pi / 2 + 1e-3, np.pi / 2 - 1e-3, allow_nan=False)
seeds = st.integers(0, 2**32 - 1)


def wrap(a):
    """Angle difference wrapped to (-pi, pi]."""
    return np.angle(np.exp(1j * np.asarray(a)))


def random_angles(seed, n=50, middle_range=np.pi / 2):
    rng = np.random.default_rng(seed)
    a = rng.uniform(-np.pi, np.pi, (n, 3))
    a[:, 1] = rng.uniform(-middle_range, middle_range, n)
    return a


# ---------------------------------------------------------------- EQ 12-14

def test_elementary_rotations_are_eq_12_to_14():
    t = 0.4
    c, s = np.cos(t), np.sin(t)
    np.testing.assert_allclose(_rx(t), [[1, 0, 0], [0, c, -s], [0, s, c]], atol=ATOL)  # EQ 12
    np.testing.assert_allclose(_ry(t), [[c, 0, s], [0, 1, 0], [-s, 0, c]], atol=ATOL)  # EQ 13
    np.testing.assert_allclose(_rz(t), [[c, -s, 0], [s, c, 0], [0, 0, 1]], atol=ATOL)  # EQ 14


def test_single_axis_fixed_and_euler_angles_are_the_elementary_rotations():
    t = 0.7
    np.testing.assert_allclose(fixed_angles_matrix(t, 0, 0), _rx(t), atol=ATOL)
    np.testing.assert_allclose(fixed_angles_matrix(0, t, 0), _ry(t), atol=ATOL)
    np.testing.assert_allclose(fixed_angles_matrix(0, 0, t), _rz(t), atol=ATOL)
    np.testing.assert_allclose(euler_angles_matrix(t, 0, 0), _rx(t), atol=ATOL)
    np.testing.assert_allclose(euler_angles_matrix(0, t, 0), _ry(t), atol=ATOL)
    np.testing.assert_allclose(euler_angles_matrix(0, 0, t), _rz(t), atol=ATOL)


# ------------------------------------------------------- angles -> matrix

@given(wide_angle, wide_angle, wide_angle)
def test_fixed_angles_matrix_is_scipy_extrinsic_xyz(x, y, z):
    expected = Rotation.from_euler("xyz", [x, y, z]).as_matrix()
    np.testing.assert_allclose(fixed_angles_matrix(x, y, z), expected, atol=ATOL)


@given(wide_angle, wide_angle, wide_angle)
def test_fixed_angles_matrix_is_rz_ry_rx(x, y, z):
    np.testing.assert_allclose(
        fixed_angles_matrix(x, y, z), _rz(z) @ _ry(y) @ _rx(x), atol=ATOL
    )


@given(wide_angle, wide_angle, wide_angle)
def test_euler_angles_matrix_is_scipy_intrinsic_XYZ(a, b, c):
    expected = Rotation.from_euler("XYZ", [a, b, c]).as_matrix()
    np.testing.assert_allclose(euler_angles_matrix(a, b, c), expected, atol=ATOL)


@given(wide_angle, wide_angle, wide_angle)
def test_euler_angles_equal_fixed_angles_in_reverse_order(a, b, c):
    # EQ 19's identity, checked against scipy's extrinsic 'zyx' (global z, y, x)
    expected = Rotation.from_euler("zyx", [c, b, a]).as_matrix()
    np.testing.assert_allclose(euler_angles_matrix(a, b, c), expected, atol=ATOL)
    # ... and as the transpose of fixed angles of the negated angles
    np.testing.assert_allclose(
        euler_angles_matrix(a, b, c), fixed_angles_matrix(-a, -b, -c).T, atol=ATOL
    )


def test_fixed_angles_of_figure_21_point_the_nose_along_x():
    R = fixed_angles_matrix(0, np.pi / 2, 0)  # FIGURE 21: (0, 90, 0)
    np.testing.assert_allclose(R @ [0, 0, 1], [1, 0, 0], atol=ATOL)


def test_matrices_broadcast_and_keep_stack_shape():
    x = np.linspace(0, 1, 4)[:, None]
    y = np.linspace(0, 1, 3)
    R = fixed_angles_matrix(x, y, 0.2)
    assert R.shape == (4, 3, 3, 3)
    np.testing.assert_allclose(R[2, 1], fixed_angles_matrix(x[2, 0], y[1], 0.2), atol=ATOL)
    E = euler_angles_matrix(x, y, 0.2)
    assert E.shape == (4, 3, 3, 3)
    np.testing.assert_allclose(E[3, 2], euler_angles_matrix(x[3, 0], y[2], 0.2), atol=ATOL)
    assert fixed_angles_matrix(0.1, 0.2, 0.3).shape == (3, 3)


@given(seeds)
def test_angle_matrices_are_rotations(seed):
    a = random_angles(seed, middle_range=4.0)
    for R in (fixed_angles_matrix(*a.T), euler_angles_matrix(*a.T)):
        np.testing.assert_allclose(np.swapaxes(R, -1, -2) @ R, np.broadcast_to(np.eye(3), R.shape), atol=ATOL)
        np.testing.assert_allclose(np.linalg.det(R), 1.0, atol=ATOL)


# ------------------------------------------------------- matrix -> angles

@given(angle, middle, angle)
def test_fixed_angles_round_trip_recovers_the_angles(x, y, z):
    got = fixed_angles_from_matrix(fixed_angles_matrix(x, y, z))
    assert got.shape == (3,)
    np.testing.assert_allclose(wrap(got - [x, y, z]), 0.0, atol=1e-9)


@given(angle, middle, angle)
def test_euler_angles_round_trip_recovers_the_angles(a, b, c):
    got = euler_angles_from_matrix(euler_angles_matrix(a, b, c))
    np.testing.assert_allclose(wrap(got - [a, b, c]), 0.0, atol=1e-9)


@given(seeds)
def test_angles_from_scipy_random_rotations_agree_with_scipy_and_reproduce(seed):
    rot = Rotation.random(40, random_state=seed)
    R = rot.as_matrix()
    fixed = fixed_angles_from_matrix(R)
    euler = euler_angles_from_matrix(R)
    assert fixed.shape == euler.shape == (40, 3)
    np.testing.assert_allclose(fixed_angles_matrix(*fixed.T), R, atol=ATOL)
    np.testing.assert_allclose(euler_angles_matrix(*euler.T), R, atol=ATOL)
    # away from lock the angles are unique with the middle one in [-pi/2, pi/2]
    np.testing.assert_allclose(wrap(fixed - rot.as_euler("xyz")), 0.0, atol=1e-8)
    np.testing.assert_allclose(wrap(euler - rot.as_euler("XYZ")), 0.0, atol=1e-8)
    assert np.all(np.abs(fixed[:, 1]) <= np.pi / 2)
    assert np.all(np.abs(euler[:, 1]) <= np.pi / 2)


def test_from_matrix_keeps_the_stack_shape():
    R = Rotation.random(6, random_state=1).as_matrix().reshape(2, 3, 3, 3)
    assert fixed_angles_from_matrix(R).shape == (2, 3, 3)
    angles, locked = euler_angles_from_matrix(R, return_lock=True)
    assert angles.shape == (2, 3, 3) and locked.shape == (2, 3) and locked.dtype == bool


# ------------------------------------------------------------ gimbal lock

@pytest.mark.parametrize("sign", [1.0, -1.0])
@given(x=angle, z=angle)
def test_fixed_angles_exactly_at_gimbal_lock_warn_and_reproduce(sign, x, z):
    R = fixed_angles_matrix(x, sign * np.pi / 2, z)
    with pytest.warns(GimbalLockWarning, match="gimbal lock in 1 of 1 matrix"):
        got = fixed_angles_from_matrix(R)
    assert got[0] == 0.0                                 # first angle set to 0
    np.testing.assert_allclose(got[1], sign * np.pi / 2, atol=1e-12)
    # the whole twist goes to z: z - x at +90 deg, z + x at -90 deg
    np.testing.assert_allclose(wrap(got[2] - (z - sign * x)), 0.0, atol=1e-9)
    np.testing.assert_allclose(fixed_angles_matrix(*got), R, atol=ATOL)


@pytest.mark.parametrize("sign", [1.0, -1.0])
@given(a=angle, c=angle)
def test_euler_angles_exactly_at_gimbal_lock_warn_and_reproduce(sign, a, c):
    R = euler_angles_matrix(a, sign * np.pi / 2, c)
    with pytest.warns(GimbalLockWarning, match="middle Euler angle is ±90°"):
        got = euler_angles_from_matrix(R)
    assert got[0] == 0.0
    assert not np.signbit(got[0])                        # 0.0, not -0.0
    np.testing.assert_allclose(got[1], sign * np.pi / 2, atol=1e-12)
    np.testing.assert_allclose(euler_angles_matrix(*got), R, atol=ATOL)


def test_return_lock_gives_a_mask_and_no_warning():
    a = np.array([[0.3, np.pi / 2, 1.1], [0.3, 0.2, 1.1], [-2.0, -np.pi / 2, 0.5],
                  [0.1, np.pi / 2 - 1e-3, 0.2]])
    R = fixed_angles_matrix(*a.T)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        got, locked = fixed_angles_from_matrix(R, return_lock=True)
        got_e, locked_e = euler_angles_from_matrix(euler_angles_matrix(*a.T), return_lock=True)
    np.testing.assert_array_equal(locked, [True, False, True, False])
    np.testing.assert_array_equal(locked_e, [True, False, True, False])
    np.testing.assert_allclose(got[[1, 3]], a[[1, 3]], atol=1e-9)  # unlocked: the angles
    np.testing.assert_allclose(fixed_angles_matrix(*got.T), R, atol=ATOL)


def test_stack_warning_counts_locked_matrices():
    y = np.array([np.pi / 2, 0.1, -np.pi / 2, 0.3])
    R = fixed_angles_matrix(0.2, y, 0.4)
    with pytest.warns(GimbalLockWarning, match="gimbal lock in 2 of 4 matrices"):
        fixed_angles_from_matrix(R)


def test_near_lock_inside_tolerance_is_flagged_and_still_close():
    # |cos y| = 1e-7 < 1e-6: flagged; setting x = 0 costs at most ~|cos y|
    y = np.pi / 2 - 1e-7
    R = fixed_angles_matrix(0.3, y, 1.1)
    got, locked = fixed_angles_from_matrix(R, return_lock=True)
    assert locked and got[0] == 0.0
    np.testing.assert_allclose(fixed_angles_matrix(*got), R, atol=10 * GIMBAL_LOCK_ATOL)


def test_near_lock_outside_tolerance_is_exact():
    # |cos y| = 1e-5 > 1e-6: not flagged, angles and matrix recovered
    y = np.pi / 2 - 1e-5
    R = fixed_angles_matrix(0.3, y, 1.1)
    got, locked = fixed_angles_from_matrix(R, return_lock=True)
    assert not locked
    np.testing.assert_allclose(fixed_angles_matrix(*got), R, atol=ATOL)
    np.testing.assert_allclose(got, [0.3, y, 1.1], atol=1e-8)


def test_gimbal_lock_loses_a_degree_of_freedom():
    # FIGURE 22: at y = 90 deg, changing x and z by the same amount is no change
    R1 = fixed_angles_matrix(0.2, np.pi / 2, 0.5)
    R2 = fixed_angles_matrix(0.2 + 0.3, np.pi / 2, 0.5 + 0.3)
    np.testing.assert_allclose(R1, R2, atol=ATOL)


def test_gimbal_lock_warning_is_an_exported_user_warning():
    assert issubclass(GimbalLockWarning, UserWarning)
    assert gt.GimbalLockWarning is GimbalLockWarning
    for name in ("fixed_angles_matrix", "euler_angles_matrix", "fixed_angles_from_matrix",
                 "euler_angles_from_matrix", "eq19_check", "interpolate_fixed_angles",
                 "nose_direction", "gimbal_lock_distance"):
        assert name in gt.__all__ and callable(getattr(gt, name))


@pytest.mark.parametrize(
    "deg, expected",
    [(90, 0.0), (-90, 0.0), (0, 90.0), (270, 0.0), (100, 10.0), (-45, 45.0), (180, 90.0)],
)
def test_gimbal_lock_distance_values(deg, expected):
    d = gimbal_lock_distance(np.radians([10.0, deg, -20.0]))
    np.testing.assert_allclose(np.degrees(d), expected, atol=1e-9)


@given(wide_angle)
def test_gimbal_lock_distance_matches_cosine_of_middle_angle(y):
    d = gimbal_lock_distance([0.0, y, 0.0])
    assert 0.0 <= d <= np.pi / 2
    np.testing.assert_allclose(np.sin(d), abs(np.cos(y)), atol=1e-9)


# ---------------------------------------------------------------- EQ 18, 19

@given(wide_angle, wide_angle)
def test_eq18_identity(alpha, beta):
    d = eq18_check(alpha, beta)
    np.testing.assert_allclose(d["lhs"], d["rhs"], atol=ATOL)
    np.testing.assert_allclose(d["middle"], d["rhs"], atol=ATOL)


@given(wide_angle, wide_angle, wide_angle)
def test_eq19_identity_with_moving_axes(alpha, beta, gamma):
    d = eq19_check(alpha, beta, gamma)
    for key in ("lhs", "middle", "rhs"):
        np.testing.assert_allclose(d[key], d["euler"], atol=ATOL, err_msg=key)
    np.testing.assert_allclose(
        d["euler"], Rotation.from_euler("XYZ", [alpha, beta, gamma]).as_matrix(), atol=ATOL
    )


def test_eq19_as_printed_differs_from_the_identity():
    d = eq19_check(0.3, 0.7, 0.5)
    assert np.abs(d["middle_as_printed"] - d["euler"]).max() > 0.1
    np.testing.assert_allclose(d["middle"], d["euler"], atol=ATOL)


def test_eq19_check_broadcasts():
    d = eq19_check(np.zeros(4), 0.2, np.linspace(0, 1, 4))
    assert all(v.shape == (4, 3, 3) for v in d.values())


# ----------------------------------------------------------------- FIGURE 23

def nose_angle_from_x_deg(R):
    n = nose_direction(R)
    return np.degrees(np.arccos(np.clip(n[..., 0] / np.linalg.norm(n, axis=-1), -1, 1)))


def test_interpolate_fixed_angles_endpoints_and_shape():
    a1, a2 = np.array([0.1, 0.2, 0.3]), np.array([1.0, -0.5, 2.0])
    t = np.linspace(0, 1, 5)
    out = interpolate_fixed_angles(a1, a2, t)
    assert out.shape == (5, 3)
    np.testing.assert_allclose(out[0], a1)
    np.testing.assert_allclose(out[-1], a2)
    np.testing.assert_allclose(out[2], (a1 + a2) / 2)
    stack = interpolate_fixed_angles(np.zeros((4, 3)), a2, np.zeros((2, 3)))
    assert stack.shape == (2, 3, 4, 3)
    assert interpolate_fixed_angles(a1, a2, 0.25).shape == (3,)


def test_figure_23_lerping_fixed_angles_makes_the_nose_wander():
    a1, a2 = np.radians([0, 90, 0]), np.radians([90, 45, 90])
    t = np.linspace(0, 1, 21)
    angles = interpolate_fixed_angles(a1, a2, t)
    R = fixed_angles_matrix(angles[..., 0], angles[..., 1], angles[..., 2])
    off = nose_angle_from_x_deg(R)
    # both keys point the nose along world +x ...
    np.testing.assert_allclose(off[[0, -1]], 0.0, atol=1e-6)
    # ... but half way the nose has wandered off it (GUIDE §2: about 16 deg)
    assert 10.0 < off[10] < 25.0
    assert off[10] == pytest.approx(off.max(), abs=1.0)


def test_figure_23_a_single_rotation_keeps_the_nose_fixed():
    # the contrast: the relative rotation R2 R1^T, as axis-angle, scaled by k
    R1 = fixed_angles_matrix(*np.radians([0, 90, 0]))
    R2 = fixed_angles_matrix(*np.radians([90, 45, 90]))
    axis, theta = axis_angle_from_matrix(R2 @ R1.T)
    np.testing.assert_allclose(np.degrees(theta), 45.0, atol=1e-9)  # the roll about the nose
    np.testing.assert_allclose(np.abs(axis), [1, 0, 0], atol=1e-9)
    k = np.linspace(0, 1, 11)
    R = matrix_from_axis_angle(axis, k * theta) @ R1
    np.testing.assert_allclose(nose_angle_from_x_deg(R), 0.0, atol=1e-6)
    np.testing.assert_allclose(R[-1], R2, atol=1e-12)


def test_nose_direction_is_r_times_z():
    R = Rotation.random(5, random_state=3).as_matrix()
    np.testing.assert_allclose(nose_direction(R), R @ [0, 0, 1], atol=ATOL)


# ---------------------------------------------------------------- bad input

def test_from_matrix_rejects_a_scaled_matrix():
    with pytest.raises(ValueError, match="rotation matrix .* not orthonormal"):
        fixed_angles_from_matrix(2 * np.eye(3))


def test_from_matrix_rejects_a_reflection():
    with pytest.raises(ValueError, match=r"reflection \(det -1\)"):
        euler_angles_from_matrix(np.diag([1.0, 1.0, -1.0]))


def test_from_matrix_rejects_a_4x4():
    with pytest.raises(ValueError, match=r"expected R of shape \(\.\.\., 3, 3\), got \(4, 4\)"):
        fixed_angles_from_matrix(np.eye(4))


def test_angles_matrix_rejects_nan():
    with pytest.raises(ValueError, match="expected finite values in y"):
        fixed_angles_matrix(0.0, np.nan, 0.0)


def test_angles_matrix_rejects_non_numeric():
    with pytest.raises(ValueError, match="expected c to be numeric"):
        euler_angles_matrix(0.0, 0.0, "ninety")


def test_angles_matrix_rejects_unbroadcastable_shapes():
    with pytest.raises(ValueError, match=r"broadcastable shapes, got \(2,\), \(3,\), \(\)"):
        fixed_angles_matrix(np.zeros(2), np.zeros(3), 0.0)


def test_interpolate_rejects_angles_of_wrong_shape():
    with pytest.raises(ValueError, match=r"expected angles1 of shape \(\.\.\., 3\), got \(2,\)"):
        interpolate_fixed_angles([0.0, 1.0], [0.0, 1.0, 2.0], 0.5)


def test_interpolate_rejects_unbroadcastable_stacks():
    with pytest.raises(ValueError, match=r"angles1 and angles2 with broadcastable shapes"):
        interpolate_fixed_angles(np.zeros((2, 3)), np.zeros((3, 3)), 0.5)


def test_nose_direction_rejects_non_rotation():
    with pytest.raises(ValueError, match="expected R to be a rotation matrix"):
        nose_direction(np.ones((3, 3)))


def test_gimbal_lock_distance_rejects_wrong_shape():
    with pytest.raises(ValueError, match=r"expected angles of shape \(\.\.\., 3\), got \(2,\)"):
        gimbal_lock_distance([0.0, 1.0])


# ------------------------------------------ all 24 conventions (notebook 04)

ALL_SEQUENCES = [s for seq in gt.AXIS_SEQUENCES for s in (seq, seq.upper())]


def _canonical_angles(rng, seq, n):
    """Random angles in scipy's canonical ranges for ``seq`` (middle away from lock)."""
    a = rng.uniform(-np.pi, np.pi, (n, 3))
    if gt.is_proper_euler(seq):
        a[:, 1] = rng.uniform(1e-3, np.pi - 1e-3, n)
    else:
        a[:, 1] = rng.uniform(-np.pi / 2 + 1e-3, np.pi / 2 - 1e-3, n)
    return a


def test_there_are_twelve_orders_six_of_each_kind():
    assert len(set(gt.AXIS_SEQUENCES)) == 12
    assert sum(gt.is_proper_euler(s) for s in gt.AXIS_SEQUENCES) == 6
    assert all(s == s.lower() for s in gt.AXIS_SEQUENCES)


@pytest.mark.parametrize("seq", ALL_SEQUENCES)
def test_matrix_from_angles_is_scipy_from_euler(seq):
    a = np.random.default_rng(7).uniform(-20, 20, (200, 3))
    np.testing.assert_allclose(gt.matrix_from_angles(a, seq),
                               Rotation.from_euler(seq, a).as_matrix(), atol=ATOL)


def test_matrix_from_angles_agrees_with_the_named_functions():
    a = random_angles(3)
    np.testing.assert_allclose(gt.matrix_from_angles(a, "xyz"),
                               fixed_angles_matrix(a[:, 0], a[:, 1], a[:, 2]), atol=ATOL)
    np.testing.assert_allclose(gt.matrix_from_angles(a, "XYZ"),
                               euler_angles_matrix(a[:, 0], a[:, 1], a[:, 2]), atol=ATOL)


@pytest.mark.parametrize("seq", ALL_SEQUENCES)
def test_angles_from_matrix_is_scipy_as_euler_away_from_lock(seq):
    rng = np.random.default_rng(11)
    R = Rotation.from_euler(seq, _canonical_angles(rng, seq, 300)).as_matrix()
    got = gt.angles_from_matrix(R, seq)
    np.testing.assert_allclose(wrap(got - Rotation.from_matrix(R).as_euler(seq)), 0, atol=1e-9)
    np.testing.assert_allclose(gt.matrix_from_angles(got, seq), R, atol=ATOL)
    lo, hi = (0, np.pi) if gt.is_proper_euler(seq) else (-np.pi / 2, np.pi / 2)
    assert np.all((got[:, 1] >= lo - 1e-12) & (got[:, 1] <= hi + 1e-12))
    assert np.all(np.abs(got[:, [0, 2]]) <= np.pi + 1e-12)


@pytest.mark.parametrize("seq", ALL_SEQUENCES)
def test_angles_from_matrix_at_lock_sets_the_first_angle_to_zero(seq):
    rng = np.random.default_rng(5)
    a = rng.uniform(-np.pi, np.pi, (200, 3))
    a[:, 1] = rng.choice(gt.lock_middle_angles(seq), 200)
    R = gt.matrix_from_angles(a, seq)
    got, locked = gt.angles_from_matrix(R, seq, return_lock=True)
    assert locked.all()
    assert np.all(got[:, 0] == 0.0) and not np.signbit(got[:, 0]).any()
    np.testing.assert_allclose(gt.matrix_from_angles(got, seq), R, atol=1e-12)
    with pytest.warns(GimbalLockWarning, match="200 of 200"):
        gt.angles_from_matrix(R, seq)


def test_angles_from_matrix_matches_the_named_functions_at_and_off_lock():
    a = random_angles(8, 300)
    a[::3, 1], a[1::3, 1] = np.pi / 2, -np.pi / 2
    R = fixed_angles_matrix(a[:, 0], a[:, 1], a[:, 2])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", GimbalLockWarning)
        np.testing.assert_array_equal(gt.angles_from_matrix(R, "xyz"), fixed_angles_from_matrix(R))
        np.testing.assert_allclose(gt.angles_from_matrix(R, "XYZ"), euler_angles_from_matrix(R),
                                   atol=1e-15)


@pytest.mark.parametrize("seq", ALL_SEQUENCES)
def test_euler_in_one_order_is_fixed_in_the_reverse_order(seq):
    # EQ 19 for every order, against scipy
    a = np.random.default_rng(2).uniform(-np.pi, np.pi, (50, 3))
    rev = gt.reversed_sequence(seq)
    assert rev.lower() == seq.lower()[::-1] and rev.isupper() != seq.isupper()
    assert gt.reversed_sequence(rev) == seq
    np.testing.assert_allclose(Rotation.from_euler(rev, a[:, ::-1]).as_matrix(),
                               gt.matrix_from_angles(a, seq), atol=ATOL)


@pytest.mark.parametrize("seq", ALL_SEQUENCES)
@pytest.mark.parametrize("frame", ["world", "body"])
def test_angle_rate_jacobian_is_the_derivative_of_the_matrix(seq, frame):
    # omega from finite differences: dR R^T = [w]x (world), R^T dR = [w]x (body)
    rng = np.random.default_rng(4)
    h = 1e-6
    for a in rng.uniform(-np.pi, np.pi, (5, 3)):
        J = gt.angle_rate_jacobian(a, seq, frame=frame)
        R = gt.matrix_from_angles(a, seq)
        for n in range(3):
            d = np.zeros(3)
            d[n] = h
            dR = (gt.matrix_from_angles(a + d, seq) - gt.matrix_from_angles(a - d, seq)) / (2 * h)
            W = dR @ R.T if frame == "world" else R.T @ dR
            np.testing.assert_allclose(W, -W.T, atol=1e-8)
            np.testing.assert_allclose([W[2, 1], W[0, 2], W[1, 0]], J[:, n], atol=1e-8)


def test_angle_rate_jacobian_of_fixed_angles_has_det_cos_y():
    a = random_angles(9, 100, middle_range=np.pi)
    J = gt.angle_rate_jacobian(a, "xyz")
    np.testing.assert_allclose(np.linalg.det(J), np.cos(a[:, 1]), atol=1e-12)
    assert J.shape == (100, 3, 3)


@pytest.mark.parametrize("sign", [1, -1])
def test_at_figure_21_the_x_and_z_columns_lie_on_one_axis(sign):
    J = gt.angle_rate_jacobian([0.3, sign * np.pi / 2, -0.8], "xyz")
    # x's axis is -sign * world z, z's axis is world z: one line (FIGURE 22)
    np.testing.assert_allclose(J[:, 0], [0, 0, -sign], atol=1e-15)
    np.testing.assert_allclose(J[:, 2], [0, 0, 1], atol=0)
    assert abs(np.linalg.det(J)) < 1e-15


@pytest.mark.parametrize("seq", ALL_SEQUENCES)
def test_gimbal_lock_gauge_is_the_smallest_singular_value(seq):
    rng = np.random.default_rng(6)
    a = rng.uniform(-np.pi, np.pi, (100, 3))
    a[:10, 1] = rng.choice(gt.lock_middle_angles(seq), 10)
    sv = np.linalg.svd(gt.angle_rate_jacobian(a, seq), compute_uv=False)
    gauge = gt.gimbal_lock_gauge(a, seq)
    np.testing.assert_allclose(gauge, sv[:, -1], atol=1e-7)  # svd near 0 is only ~1e-8 exact
    assert np.all(gauge[:10] < 1e-7) and np.all((gauge >= 0) & (gauge <= 1))


def test_gimbal_lock_gauge_of_fixed_angles_in_closed_form():
    y = np.linspace(-np.pi, np.pi, 181)
    a = np.stack([np.full_like(y, 0.4), y, np.full_like(y, -1.0)], axis=-1)
    np.testing.assert_allclose(gt.gimbal_lock_gauge(a), np.sqrt(1 - np.abs(np.sin(y))),
                               atol=1e-12)
    assert gt.gimbal_lock_gauge([0.0, 0.0, 0.0]) == pytest.approx(1.0)


def test_lock_middle_angles_by_kind():
    assert gt.lock_middle_angles("xyz") == (-np.pi / 2, np.pi / 2)
    assert gt.lock_middle_angles("ZXZ") == (0.0, np.pi)


@pytest.mark.parametrize("bad", ["xxy", "xyy", "xYz", "abc", "xy", "xyzx", 3, None])
def test_bad_axis_orders_are_refused_with_the_rule(bad):
    with pytest.raises(ValueError, match=r"expected an axis order of three letters.*got"):
        gt.matrix_from_angles([0, 0, 0], bad)
    with pytest.raises(ValueError, match="expected an axis order"):
        gt.reversed_sequence(bad)


def test_new_functions_refuse_bad_angles_and_frames():
    with pytest.raises(ValueError, match=r"expected angles of shape \(\.\.\., 3\), got \(2,\)"):
        gt.angle_rate_jacobian([0.0, 1.0])
    with pytest.raises(ValueError, match="expected frame 'world' or 'body', got 'space'"):
        gt.angle_rate_jacobian([0.0, 1.0, 2.0], frame="space")
    with pytest.raises(ValueError, match="expected finite values in angles"):
        gt.gimbal_lock_gauge([0.0, np.nan, 0.0])
    with pytest.raises(ValueError, match="expected R to be a rotation matrix"):
        gt.angles_from_matrix(np.diag([1.0, 1.0, 2.0]), "zxz")


def test_angles_from_matrix_refuses_bad_options():
    with pytest.raises(ValueError, match="expected atol to be a tolerance"):
        gt.angles_from_matrix(np.eye(3), "zxz", atol=-1.0)
    with pytest.raises(ValueError, match="expected return_lock to be True or False"):
        gt.angles_from_matrix(np.eye(3), "xyz", return_lock="yes")
