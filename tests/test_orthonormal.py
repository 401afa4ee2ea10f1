"""Tests for graphics_transforms.orthonormal (FIGURE 16, FIGURE 18); scipy is the oracle."""

import numpy as np
import pytest
import scipy.linalg
from hypothesis import given, strategies as st
from scipy.spatial.transform import Rotation

from graphics_transforms import (
    interpolate_matrices,
    orthonormalize,
    rotate_y,
    rotation_drift,
    translate,
)

METHODS = ["book", "svd"]
seeds = st.integers(0, 2**32 - 1)
noise = st.floats(0.0, 0.05)


def noisy_rotation(seed, eps):
    rng = np.random.default_rng(seed)
    R = Rotation.random(random_state=rng).as_matrix()
    return R, R + eps * rng.normal(size=(3, 3))


def assert_rotation(Q):
    np.testing.assert_allclose(np.swapaxes(Q, -1, -2) @ Q, np.broadcast_to(np.eye(3), Q.shape), atol=1e-12)
    np.testing.assert_allclose(np.linalg.det(Q), 1.0, atol=1e-12)


@pytest.mark.parametrize("method", METHODS)
@given(seed=seeds, eps=noise)
def test_result_is_a_rotation(method, seed, eps):
    _, A = noisy_rotation(seed, eps)
    assert_rotation(orthonormalize(A, method))


@pytest.mark.parametrize("method", METHODS)
@given(seed=seeds, eps=noise)
def test_idempotent(method, seed, eps):
    _, A = noisy_rotation(seed, eps)
    Q = orthonormalize(A, method)
    np.testing.assert_allclose(orthonormalize(Q, method), Q, atol=1e-12)


@pytest.mark.parametrize("method", METHODS)
@given(seed=seeds)
def test_rotations_come_back_unchanged(method, seed):
    R = Rotation.random(random_state=np.random.default_rng(seed)).as_matrix()
    np.testing.assert_allclose(orthonormalize(R, method), R, atol=1e-12)


@given(seeds, noise)
def test_svd_is_scipy_polar_factor(seed, eps):
    _, A = noisy_rotation(seed, eps)
    U, _ = scipy.linalg.polar(A)
    np.testing.assert_allclose(orthonormalize(A, "svd"), U, atol=1e-10)


@given(seeds, noise)
def test_svd_is_nearest_in_frobenius_norm(seed, eps):
    # Nothing else, not the book's result nor random rotations near it, is closer.
    R, A = noisy_rotation(seed, eps)
    Q = orthonormalize(A, "svd")
    best = np.linalg.norm(A - Q)
    assert best <= np.linalg.norm(A - orthonormalize(A, "book")) + 1e-12
    assert best <= np.linalg.norm(A - R) + 1e-12
    rng = np.random.default_rng(seed + 1)
    for _ in range(10):
        near = Rotation.from_rotvec(0.05 * rng.normal(size=3)).as_matrix() @ Q
        assert best <= np.linalg.norm(A - near) + 1e-12


@given(seeds, noise)
def test_book_trusts_the_z_column(seed, eps):
    _, A = noisy_rotation(seed, eps)
    Q = orthonormalize(A, "book")
    np.testing.assert_allclose(Q[:, 2], A[:, 2] / np.linalg.norm(A[:, 2]), atol=1e-12)


def test_svd_fixes_a_reflection_to_det_plus_one():
    A = np.diag([1.0, 1.0, -1.0]) + 1e-3
    assert np.linalg.det(A) < 0
    assert_rotation(orthonormalize(A, "svd"))
    assert_rotation(orthonormalize(A, "book"))


def test_4x4_keeps_translation_and_bottom_row():
    _, A = noisy_rotation(1, 0.01)
    M = translate(1, 2, 3)
    M[:3, :3] = A
    M[3] = [0.1, 0.2, 0.3, 2.0]
    for method in METHODS:
        out = orthonormalize(M, method)
        assert out.shape == (4, 4)
        np.testing.assert_array_equal(out[:3, 3], [1, 2, 3])
        np.testing.assert_array_equal(out[3], [0.1, 0.2, 0.3, 2.0])
        np.testing.assert_allclose(out[:3, :3], orthonormalize(A, method))


@pytest.mark.parametrize("method", METHODS)
def test_stacks(method):
    As = np.stack([noisy_rotation(s, 0.02)[1] for s in range(6)]).reshape(2, 3, 3, 3)
    out = orthonormalize(As, method)
    assert out.shape == (2, 3, 3, 3)
    assert_rotation(out)
    np.testing.assert_allclose(out[1, 2], orthonormalize(As[1, 2], method))


def test_drift_of_incremental_updates_figure_16():
    # FIGURE 16: R = R * Rdy repeated; single precision makes the drift visible.
    Rdy = rotate_y(np.radians(5))[:3, :3].astype(np.float32)
    R = np.eye(3, dtype=np.float32)
    for _ in range(2000):
        R = R @ Rdy
    drift = rotation_drift(R)
    assert drift.orthogonality > 1e-6
    fixed = rotation_drift(orthonormalize(R.astype(float)))
    assert fixed.orthogonality < 1e-12 and fixed.determinant < 1e-12


def test_rotation_drift_values():
    d = rotation_drift(np.eye(3))
    assert d == (0.0, 0.0)
    assert isinstance(d.orthogonality, float)
    d = rotation_drift(np.diag([2.0, 1, 1]))
    assert d.orthogonality == pytest.approx(3.0)
    assert d.determinant == pytest.approx(1.0)
    assert rotation_drift(np.diag([1.0, 1, -1])).determinant == pytest.approx(2.0)
    stack = rotation_drift(np.stack([np.eye(4), np.diag([2.0, 1, 1, 1])]))
    np.testing.assert_allclose(stack.orthogonality, [0, 3])


# --- bad input -------------------------------------------------------------------

def test_figure_19_matrix_is_singular():
    mid = interpolate_matrices(rotate_y(np.pi / 2), rotate_y(-np.pi / 2), 0.5)
    with pytest.raises(ValueError, match=r"singular one \(rank 1 < 3"):
        orthonormalize(mid)


@pytest.mark.parametrize("method", METHODS)
def test_rank_two_is_singular(method):
    A = np.array([[1.0, 0, 1], [0, 1, 1], [0, 0, 0]])
    with pytest.raises(ValueError, match=r"singular one \(rank 2 < 3"):
        orthonormalize(A, method)


def test_zero_column_is_singular():
    with pytest.raises(ValueError, match="singular"):
        orthonormalize(np.diag([0.0, 1, 1]), "book")


def test_unknown_method():
    with pytest.raises(ValueError, match="method 'book', 'gram-schmidt' or 'svd', got 'qr'"):
        orthonormalize(np.eye(3), "qr")


def test_wrong_shape():
    with pytest.raises(ValueError, match=r"\(\.\.\., 3, 3\) or \(\.\.\., 4, 4\), got \(2, 2\)"):
        orthonormalize(np.eye(2))


def test_non_finite():
    with pytest.raises(ValueError, match="finite"):
        orthonormalize(np.full((3, 3), np.nan))


def test_drift_wrong_shape():
    with pytest.raises(ValueError, match=r"got \(3,\)"):
        rotation_drift([1, 2, 3])
