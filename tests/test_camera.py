"""Tests for graphics_transforms.camera (EQ 1, corrected and as printed)."""

import numpy as np
import pytest
from hypothesis import assume, given, strategies as st
from hypothesis.extra.numpy import arrays
from scipy.spatial.transform import Rotation

from graphics_transforms import camera_frame, camera_frame_book

vec3 = arrays(float, 3, elements=st.floats(-50, 50, allow_nan=False))


def test_looking_down_minus_z_gives_the_standard_frame():
    u, v, w = camera_frame([0, 0, 5], [0, 0, 0])
    np.testing.assert_allclose(u, [1, 0, 0])
    np.testing.assert_allclose(v, [0, 1, 0])  # up, not down
    np.testing.assert_allclose(w, [0, 0, -1])


def test_book_eq1_points_down_and_is_not_normalised():
    u, v, w = camera_frame_book([0, 0, 5], [0, 0, 0])
    np.testing.assert_allclose(w, [0, 0, -5])
    np.testing.assert_allclose(u, [5, 0, 0])
    np.testing.assert_allclose(v, [0, -25, 0])  # EQ 1's v = w x u points DOWN
    uc, vc, wc = camera_frame([0, 0, 5], [0, 0, 0])
    np.testing.assert_allclose(v / np.linalg.norm(v), -vc)


def test_book_eq1_gives_zero_u_when_looking_along_y():
    u, v, _ = camera_frame_book([0, 0, 0], [0, 3, 0])
    np.testing.assert_array_equal(u, 0)
    np.testing.assert_array_equal(v, 0)


@given(vec3, vec3)
def test_frame_is_orthonormal_right_handed_and_faces_coi(eye, coi):
    d = coi - eye
    assume(np.linalg.norm(d) > 1e-3)
    assume(np.linalg.norm(np.cross(d / np.linalg.norm(d), [0, 1, 0])) > 1e-3)
    u, v, w = camera_frame(eye, coi)
    B = np.stack([u, v, -w], axis=-1)  # camera looks down its own -z
    np.testing.assert_allclose(B.T @ B, np.eye(3), atol=1e-12)
    assert np.linalg.det(B) == pytest.approx(1.0)
    np.testing.assert_allclose(w, d / np.linalg.norm(d), atol=1e-12)
    assert v[1] >= -1e-12  # v leans towards world up (y), never away from it
    assert abs(u[1]) < 1e-12  # u is horizontal (perpendicular to up)


@given(st.integers(0, 2**32 - 1))
def test_frame_rotates_with_the_scene(seed):
    # Rotating eye, coi and up together rotates the frame (scipy as the oracle).
    rng = np.random.default_rng(seed)
    R = Rotation.random(random_state=rng)
    eye, coi = rng.normal(size=3), rng.normal(size=3)
    u, v, w = camera_frame(eye, coi, up=[0, 1, 0])
    u2, v2, w2 = camera_frame(R.apply(eye), R.apply(coi), up=R.apply([0, 1, 0]))
    for a, b in [(u, u2), (v, v2), (w, w2)]:
        np.testing.assert_allclose(R.apply(a), b, atol=1e-9)


def test_custom_up_and_stacks():
    u, v, w = camera_frame([0, 5, 0], [0, 0, 0], up=[0, 0, -1])
    np.testing.assert_allclose(w, [0, -1, 0])
    np.testing.assert_allclose(v, [0, 0, -1])
    eyes = np.array([[0, 0, 5], [5, 0, 0], [0, 1, 5]], float)
    u, v, w = camera_frame(eyes, [0, 0, 0])
    assert u.shape == v.shape == w.shape == (3, 3)
    np.testing.assert_allclose(w[1], [-1, 0, 0])
    np.testing.assert_allclose(np.einsum("ij,ij->i", u, v), 0, atol=1e-12)


# --- bad input -------------------------------------------------------------------

def test_eye_equals_coi():
    with pytest.raises(ValueError, match="eye == coi"):
        camera_frame([1, 2, 3], [1, 2, 3])


def test_book_eye_equals_coi():
    with pytest.raises(ValueError, match="eye == coi"):
        camera_frame_book([1, 2, 3], [1, 2, 3])


def test_view_parallel_to_up_has_no_frame():
    with pytest.raises(ValueError, match="frame is undefined.*pass a different up"):
        camera_frame([0, 0, 0], [0, -4, 0])


def test_zero_up():
    with pytest.raises(ValueError, match="non-zero up"):
        camera_frame([0, 0, 5], [0, 0, 0], up=[0, 0, 0])


def test_eye_wrong_shape():
    with pytest.raises(ValueError, match=r"eye of shape \(\.\.\., 3\), got \(2,\)"):
        camera_frame([0, 0], [0, 0, 0])


def test_coi_not_finite():
    with pytest.raises(ValueError, match="finite values in coi"):
        camera_frame([0, 0, 5], [0, np.inf, 0])


def test_eye_coi_stacks_do_not_broadcast():
    with pytest.raises(ValueError, match="broadcast"):
        camera_frame(np.ones((2, 3)), np.zeros((3, 3)))
