"""Tests for graphics_transforms.pipeline: FIGURE 8 forwards, FIGURE 9 backwards."""

import numpy as np
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from scipy.spatial.transform import Rotation

import graphics_transforms as gt
from graphics_transforms.pipeline import (
    RayHit,
    frustum_corners,
    perspective_matrix,
    project_points,
    ray_from_pixel,
    ray_mesh_intersect,
    ray_sphere_intersect,
    ray_to_space,
    view_matrix,
    viewport_matrix,
)

coord = st.floats(-10, 10, allow_nan=False, allow_infinity=False)
vec3 = arrays(float, 3, elements=coord)
unit_quat = arrays(float, 4, elements=st.floats(-1, 1)).filter(lambda q: np.linalg.norm(q) > 0.1)


def _rigid(q, t):
    M = np.eye(4)
    M[:3, :3] = Rotation.from_quat(q).as_matrix()
    M[:3, 3] = t
    return M


def _camera_pair(eye, coi):
    d = coi - eye
    assume(np.linalg.norm(d) > 1e-3)
    assume(np.linalg.norm(np.cross(d / np.linalg.norm(d), [0, 1, 0])) > 1e-3)


# ----------------------------------------------------------------------------- view
def test_view_matrix_identity_camera():
    # eye at the origin looking down -z with y up: eye space == world space
    np.testing.assert_allclose(view_matrix([0, 0, 0], [0, 0, -1]), np.eye(4), atol=1e-15)


def test_view_matrix_known_values():
    V = view_matrix([0, 0, 5], [0, 0, 0])
    expected = np.eye(4)
    expected[2, 3] = -5.0
    np.testing.assert_allclose(V, expected, atol=1e-15)
    assert not np.signbit(V[V == 0]).any()  # no -0.0 in printed matrices


@given(vec3, vec3)
def test_view_matrix_moves_eye_to_origin_and_coi_down_minus_z(eye, coi):
    _camera_pair(eye, coi)
    V = view_matrix(eye, coi)
    R = V[:3, :3]
    # the rotation part is a proper rotation (scipy as the oracle)
    np.testing.assert_allclose(Rotation.from_matrix(R).as_matrix(), R, atol=1e-9)
    assert np.isclose(np.linalg.det(R), 1.0)
    np.testing.assert_allclose(gt.transform_points(V, eye), 0.0, atol=1e-9)
    dist = np.linalg.norm(coi - eye)
    np.testing.assert_allclose(gt.transform_points(V, coi), [0, 0, -dist], atol=1e-9)
    # the world up hint lands in the eye's y-z plane, pointing up (y > 0)
    up_eye = gt.transform_vectors(V, [0.0, 1.0, 0.0])
    assert abs(up_eye[0]) < 1e-9 and up_eye[1] > 0


@given(vec3, vec3)
def test_view_matrix_rows_are_the_camera_frame(eye, coi):
    _camera_pair(eye, coi)
    u, v, w = gt.camera_frame(eye, coi)
    V = view_matrix(eye, coi)
    np.testing.assert_allclose(V[:3, :3], np.stack([u, v, -w]), atol=1e-12)


def test_view_matrix_stack_and_broadcast():
    eyes = np.array([[0, 0, 5.0], [3, 1, 2], [-2, 4, 1]])
    V = view_matrix(eyes, [0, 0, 0])
    assert V.shape == (3, 4, 4)
    for i in range(3):
        np.testing.assert_allclose(V[i], view_matrix(eyes[i], [0, 0, 0]))


def test_view_matrix_looking_straight_up_is_a_clear_error_and_another_up_fixes_it():
    with pytest.raises(ValueError, match="parallel to up"):
        view_matrix([0, 0, 0], [0, 5, 0])
    V = view_matrix([0, 0, 0], [0, 5, 0], up=(0, 0, -1))
    np.testing.assert_allclose(gt.transform_points(V, [0, 5, 0]), [0, 0, -5], atol=1e-12)


def test_view_matrix_bad_input():
    with pytest.raises(ValueError, match="different points"):
        view_matrix([1, 2, 3], [1, 2, 3])
    with pytest.raises(ValueError, match=r"expected eye of shape \(\.\.\., 3\), got \(2,\)"):
        view_matrix([1, 2], [0, 0, 0])
    with pytest.raises(ValueError, match="finite"):
        view_matrix([np.nan, 0, 0], [0, 0, 0])


# ----------------------------------------------------------------------------- projection
def test_perspective_matrix_known_values():
    P = perspective_matrix(np.pi / 2, 2.0, 1.0, 3.0)
    expected = np.array(
        [[0.5, 0, 0, 0], [0, 1, 0, 0], [0, 0, -2.0, -3.0], [0, 0, -1, 0]]
    )
    np.testing.assert_allclose(P, expected, atol=1e-15)


@given(
    st.floats(0.1, 3.0), st.floats(0.2, 5.0), st.floats(0.01, 10.0), st.floats(1.01, 100.0),
    st.floats(-1, 1), st.floats(-1, 1), st.floats(0, 1),
)
def test_perspective_maps_frustum_to_ndc_cube(fov, aspect, near, ratio, a, b, c):
    far = near * ratio
    P = perspective_matrix(fov, aspect, near, far)
    # a point on the near plane at fractions (a, b) of the half-extent goes to NDC (a, b, -1)
    h = near * np.tan(fov / 2)
    def ndc(p):
        clip = P @ np.append(p, 1.0)
        return clip[:3] / clip[3]
    np.testing.assert_allclose(ndc([a * h * aspect, b * h, -near]), [a, b, -1], atol=1e-7)
    hf = far * np.tan(fov / 2)
    np.testing.assert_allclose(ndc([a * hf * aspect, b * hf, -far]), [a, b, 1], atol=1e-6)
    # depth in between stays inside [-1, 1] and grows with distance
    z1, z2 = near + c * (far - near), near + (c + 1) / 2 * (far - near)
    d1, d2 = ndc([0, 0, -z1])[2], ndc([0, 0, -z2])[2]
    assert -1 - 1e-9 <= d1 <= d2 + 1e-12 <= 1 + 1e-9


def test_perspective_matrix_stack():
    P = perspective_matrix(np.radians([30, 60, 90]), 1.5, 0.1, 50)
    assert P.shape == (3, 4, 4)
    np.testing.assert_allclose(P[1], perspective_matrix(np.radians(60), 1.5, 0.1, 50))


@pytest.mark.parametrize(
    "args, message",
    [
        ((60.0, 1, 0.1, 10), "degrees passed as radians"),
        ((0.0, 1, 0.1, 10), "0 < fov_y < pi"),
        ((1.0, 0, 0.1, 10), "aspect > 0"),
        ((1.0, 1, 0.0, 10), "near > 0"),
        ((1.0, 1, 5.0, 2.0), r"0 < near < far, got near = 5, far = 2"),
        ((1.0, 1, 2.0, 2.0), "near < far"),
        ((1.0, np.inf, 0.1, 10), "finite"),
    ],
)
def test_perspective_matrix_bad_input(args, message):
    with pytest.raises(ValueError, match=message):
        perspective_matrix(*args)


def test_viewport_matrix_corners_and_centre():
    W = viewport_matrix(400, 300)
    def px(x, y, z=0.0):
        return (W @ [x, y, z, 1.0])[:3]
    np.testing.assert_allclose(px(-1, 1, -1), [0, 0, 0])  # top-left corner, near
    np.testing.assert_allclose(px(1, -1, 1), [400, 300, 1])  # bottom-right corner, far
    np.testing.assert_allclose(px(0, 0), [200, 150, 0.5])
    with pytest.raises(ValueError, match="width > 0"):
        viewport_matrix(0, 300)
    with pytest.raises(ValueError, match="height > 0"):
        viewport_matrix(400, -3)
    assert viewport_matrix([100, 200], 50).shape == (2, 4, 4)


# ----------------------------------------------------------------------------- project_points
@pytest.fixture
def camera():
    V = view_matrix([0, 0, 5], [0, 0, 0])
    P = perspective_matrix(np.radians(60), 4 / 3, 0.5, 20)
    W = viewport_matrix(400, 300)
    return V, P, W


def test_project_points_known_values(camera):
    V, P, W = camera
    pr = project_points([[0, 0, 0], [0, 5 * np.tan(np.radians(30)), 0]], V, P, W)
    np.testing.assert_allclose(pr.pixels[0], [200, 150])
    np.testing.assert_allclose(pr.pixels[1], [200, 0], atol=1e-9)  # top edge of the fov: y = 0 (y down)
    np.testing.assert_allclose(pr.eye[0], [0, 0, -5])
    np.testing.assert_allclose(pr.clip[0, 3], 5.0)  # w_clip = distance in front of the eye
    assert pr.in_front.all() and pr.in_frustum.all()
    assert np.all((pr.depth > 0) & (pr.depth < 1))


def test_project_points_flags_points_behind_the_eye(camera):
    V, P, W = camera
    pr = project_points([[0, 0, 10], [0, 0, 5], [0, 0, 4.8], [50, 0, 0]], V, P, W)
    np.testing.assert_array_equal(pr.in_front, [False, False, True, True])
    np.testing.assert_array_equal(pr.in_frustum, [False, False, False, False])
    assert np.isnan(pr.pixels[:2]).all() and np.isnan(pr.depth[:2]).all()
    assert np.isfinite(pr.pixels[2:]).all()  # in front but outside: still projected
    assert np.isfinite(pr.eye).all() and np.isfinite(pr.clip).all()


def test_project_points_shapes(camera):
    V, P, W = camera
    pts = np.zeros((2, 5, 3))
    pr = project_points(pts, V, P, W)
    assert pr.pixels.shape == (2, 5, 2) and pr.depth.shape == (2, 5)
    assert pr.ndc.shape == (2, 5, 3) and pr.clip.shape == (2, 5, 4)
    single = project_points([0, 0, 0], V, P, W)
    assert single.pixels.shape == (2,) and single.in_front.shape == ()


def test_project_points_bad_input(camera):
    V, P, W = camera
    with pytest.raises(ValueError, match=r"points_world of shape \(\.\.\., 3\), got \(4,\)"):
        project_points([0, 0, 0, 1], V, P, W)
    with pytest.raises(ValueError, match="view to be an affine"):
        project_points([0, 0, 0], P, P, W)
    with pytest.raises(ValueError, match=r"proj of shape \(\.\.\., 4, 4\), got \(3, 3\)"):
        project_points([0, 0, 0], V, np.eye(3), W)


@given(
    st.floats(-1, 1), st.floats(-1, 1), st.floats(0.6, 19.0),
    st.floats(0.3, 2.5), st.floats(0.5, 2.0),
)
def test_ray_from_pixel_round_trips_project_points(a, b, dist, fov, aspect):
    # a point in front of the camera projects to a pixel whose ray passes through it
    P = perspective_matrix(fov, aspect, 0.5, 20)
    W = viewport_matrix(320, 240)
    h = dist * np.tan(fov / 2)
    p_eye = np.array([a * h * aspect, b * h, -dist])
    pr = project_points(p_eye, np.eye(4), P, W)
    origin, d = ray_from_pixel(pr.pixels[0], pr.pixels[1], P, W)
    np.testing.assert_allclose(origin, 0.0)
    np.testing.assert_allclose(np.linalg.norm(d), 1.0)
    np.testing.assert_allclose(d, p_eye / np.linalg.norm(p_eye), atol=1e-9)


def test_ray_from_pixel_centre_and_corners(camera):
    _, P, W = camera
    o, d = ray_from_pixel(200, 150, P, W)
    np.testing.assert_allclose(d, [0, 0, -1], atol=1e-12)
    o, d = ray_from_pixel([0, 400], [0, 300], P, W)
    assert d.shape == (2, 3) and o.shape == (2, 3)
    corners = frustum_corners(P)
    np.testing.assert_allclose(d[0], corners[3] / np.linalg.norm(corners[3]), atol=1e-9)  # top-left
    np.testing.assert_allclose(d[1], corners[1] / np.linalg.norm(corners[1]), atol=1e-9)  # bottom-right


def test_ray_from_pixel_orthographic_origin_on_near_plane():
    n, f = 1.0, 9.0
    ortho = np.diag([1.0, 1.0, -2 / (f - n), 1.0])
    ortho[2, 3] = -(f + n) / (f - n)
    o, d = ray_from_pixel(50, 50, ortho, viewport_matrix(100, 100))
    np.testing.assert_allclose(o, [0, 0, -1], atol=1e-12)
    np.testing.assert_allclose(d, [0, 0, -1], atol=1e-12)


def test_frustum_corners(camera):
    V, P, _ = camera
    c = frustum_corners(P)
    assert c.shape == (8, 3)
    np.testing.assert_allclose(c[:4, 2], -0.5)
    np.testing.assert_allclose(c[4:, 2], -20)
    h = 0.5 * np.tan(np.radians(30))
    np.testing.assert_allclose(c[2], [h * 4 / 3, h, -0.5])  # near top-right
    cw = frustum_corners(P, V)
    np.testing.assert_allclose(cw[:4, 2], 4.5)  # eye at z = 5 looking down -z
    assert frustum_corners(np.stack([P, P])).shape == (2, 8, 3)


# ----------------------------------------------------------------------------- ray_to_space
def test_ray_to_space_direction_ignores_translation():
    M = gt.translate(1, 2, 3)
    o, d = ray_to_space(M, [0, 0, 0], [0, 0, -1])
    np.testing.assert_allclose(o, [1, 2, 3])
    np.testing.assert_allclose(d, [0, 0, -1])


def test_ray_to_space_scale_and_normalize():
    M = gt.scale(2.0)
    o, d = ray_to_space(M, [1, 0, 0], [0, 3, 0])
    np.testing.assert_allclose(d, [0, 1, 0])
    o, d = ray_to_space(M, [1, 0, 0], [0, 3, 0], normalize=False)
    np.testing.assert_allclose((o, d), ([2, 0, 0], [0, 6, 0]))


def test_ray_to_space_bad_input():
    with pytest.raises(ValueError, match="affine 4x4 matrix with bottom row"):
        ray_to_space(perspective_matrix(1.0, 1.0, 1.0, 2.0), [0, 0, 0], [0, 0, 1])
    with pytest.raises(ValueError, match=r"expected M of shape \(\.\.\., 4, 4\)"):
        ray_to_space(np.eye(3), [0, 0, 0], [0, 0, 1])
    with pytest.raises(ValueError, match="non-zero"):
        ray_to_space(np.eye(4), [0, 0, 0], [0, 0, 0])


@given(unit_quat, vec3, vec3, vec3, st.floats(0.2, 5.0))
def test_ray_sphere_hit_is_the_same_in_every_space(q, t, origin, center, radius):
    # FIGURE 9: intersect in object space or in world space: the same hit point
    assume(np.linalg.norm(center - origin) > 1e-3)
    M = _rigid(q, t)
    d = center - origin + 0.3 * radius  # aim near the centre (may hit or miss)
    local = ray_sphere_intersect(origin, d, center, radius)
    ow, dw = ray_to_space(M, origin, d, normalize=False)
    world = ray_sphere_intersect(ow, dw, gt.transform_points(M, center), radius)
    assert bool(local.hit) == bool(world.hit)
    if local.hit:
        np.testing.assert_allclose(world.t, local.t, rtol=1e-6, atol=1e-8)
        np.testing.assert_allclose(world.point, gt.transform_points(M, local.point), atol=1e-6)


# ----------------------------------------------------------------------------- spheres
def test_ray_sphere_known_values():
    h = ray_sphere_intersect([0, 0, 5], [0, 0, -1], [0, 0, 0], 1)
    assert h and np.isclose(h.t, 4.0) and h.triangle is None
    np.testing.assert_allclose(h.point, [0, 0, 1])
    assert repr(h) == "RayHit(hit: t=4.0000, point=[0.0, 0.0, 1.0])"
    inside = ray_sphere_intersect([0, 0, 0], [0, 0, -2], [0, 0, 0], 1)  # from inside: far side
    assert np.isclose(inside.t, 0.5)
    miss = ray_sphere_intersect([0, 2, 5], [0, 0, -1], [0, 0, 0], 1)
    assert not miss and miss.t == np.inf and np.isnan(miss.point).all()
    assert repr(miss) == "RayHit(no hit)"
    behind = ray_sphere_intersect([0, 0, 5], [0, 0, 1], [0, 0, 0], 1)
    assert not behind


def test_ray_sphere_stack_and_bool_of_a_stack():
    h = ray_sphere_intersect([[0, 0, 5], [0, 3, 5]], [0, 0, -1], [0, 0, 0], [1, 2])
    np.testing.assert_array_equal(h.hit, [True, False])
    assert h.t.shape == (2,) and h.point.shape == (2, 3)
    assert repr(h) == "RayHit(1 of 2 rays hit)"
    with pytest.raises(ValueError, match="single ray"):
        bool(h)


def test_ray_sphere_bad_input():
    with pytest.raises(ValueError, match="radius > 0"):
        ray_sphere_intersect([0, 0, 5], [0, 0, -1], [0, 0, 0], 0)
    with pytest.raises(ValueError, match="non-zero ray direction"):
        ray_sphere_intersect([0, 0, 5], [0, 0, 0], [0, 0, 0], 1)


@given(vec3, vec3, st.floats(0.1, 5))
def test_ray_sphere_hit_point_on_surface(origin, target, radius):
    assume(np.linalg.norm(target - origin) > 1e-3)
    h = ray_sphere_intersect(origin, target - origin, target, radius)  # aimed at the centre
    assert h.hit
    np.testing.assert_allclose(np.linalg.norm(h.point - target), radius, rtol=1e-6, atol=1e-9)


# ----------------------------------------------------------------------------- meshes
TRI = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], float)


def _box():
    v = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], float)
    quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    f = [tri for a, b, c, d in quads for tri in ((a, b, c), (a, c, d))]
    return v, np.array(f)


def test_ray_mesh_single_triangle():
    h = ray_mesh_intersect([0.25, 0.25, 2], [0, 0, -1], TRI, [[0, 1, 2]])
    assert h and h.triangle == 0 and np.isclose(h.t, 2.0)
    np.testing.assert_allclose(h.point, [0.25, 0.25, 0])
    np.testing.assert_allclose(h.barycentric, [0.25, 0.25])
    assert repr(h) == "RayHit(hit: t=2.0000, point=[0.25, 0.25, 0.0], triangle=0)"
    back = ray_mesh_intersect([0.25, 0.25, -2], [0, 0, 1], TRI, [[0, 1, 2]])  # two-sided
    assert back and np.isclose(back.t, 2.0)
    miss = ray_mesh_intersect([0.75, 0.75, 2], [0, 0, -1], TRI, [[0, 1, 2]])
    assert not miss and miss.triangle == -1 and miss.t == np.inf
    assert np.isnan(miss.point).all() and np.isnan(miss.barycentric).all()
    parallel = ray_mesh_intersect([0.25, 0.25, 0], [1, 0, 0], TRI, [[0, 1, 2]])
    assert not parallel


@given(vec3, st.floats(0, 1), st.floats(0, 1), arrays(float, (3, 3), elements=coord))
def test_ray_mesh_hits_the_aimed_barycentric_point(origin, b1, b2, tri):
    # Möller–Trumbore against the definition: aim at (1-b1-b2) A + b1 B + b2 C
    if b1 + b2 > 1:
        b1, b2 = 1 - b1, 1 - b2
    A, B, C = tri
    n = np.cross(B - A, C - A)
    assume(np.linalg.norm(n) > 1e-2)
    target = (1 - b1 - b2) * A + b1 * B + b2 * C
    d = target - origin
    assume(np.linalg.norm(d) > 1e-2)
    assume(abs(np.dot(n / np.linalg.norm(n), d / np.linalg.norm(d))) > 1e-2)
    h = ray_mesh_intersect(origin, d, tri, [[0, 1, 2]])
    assert h.hit
    np.testing.assert_allclose(h.t, 1.0, atol=1e-6)
    np.testing.assert_allclose(h.point, target, atol=1e-6)
    np.testing.assert_allclose(h.barycentric, [b1, b2], atol=1e-6)


@given(arrays(float, 3, elements=st.floats(-0.99, 0.99)), unit_quat)
def test_ray_mesh_box_matches_slab_method(inner, q):
    # a ray from outside aimed at a point inside the cube [-1, 1]^3 enters where the
    # slab method says it does (an independent oracle)
    v, f = _box()
    d = Rotation.from_quat(q).apply([0, 0, 1.0])
    origin = inner - 10 * d
    h = ray_mesh_intersect(origin, d, v, f)
    with np.errstate(divide="ignore"):
        t1, t2 = (-1 - origin) / d, (1 - origin) / d
    t_enter = np.max(np.minimum(t1, t2))
    assert h.hit
    np.testing.assert_allclose(h.t, t_enter, atol=1e-7)
    assert np.all(np.abs(h.point) <= 1 + 1e-7)


def test_ray_mesh_nearest_of_several_and_stacks():
    v, f = _box()
    h = ray_mesh_intersect([[0.1, 0.2, 5], [3, 3, 5], [0, 0, 0]], [0, 0, -1], v, f)
    np.testing.assert_array_equal(h.hit, [True, False, True])
    np.testing.assert_allclose(h.t[[0, 2]], [4.0, 1.0])  # nearest face; from inside the far one
    assert h.triangle.shape == (3,) and h.triangle[1] == -1
    assert np.all(np.isin(h.triangle[[0, 2]], np.arange(len(f))))
    assert h.point.shape == (3, 3) and h.barycentric.shape == (3, 2)
    # chunking over rays gives the same answer
    rays = np.random.default_rng(0).uniform(-2, 2, (50, 3))
    a = ray_mesh_intersect(rays, -rays + 0.01, v, f)
    b = ray_mesh_intersect(rays, -rays + 0.01, v, f, chunk=12)
    np.testing.assert_array_equal(a.triangle, b.triangle)
    np.testing.assert_allclose(a.t, b.t)


def test_ray_mesh_t_min_skips_the_start_surface():
    v, f = _box()
    h = ray_mesh_intersect([0, 0, 1], [0, 0, -1], v, f)
    assert np.isclose(h.t, 0.0)
    h = ray_mesh_intersect([0, 0, 1], [0, 0, -1], v, f, t_min=1e-6)
    assert np.isclose(h.t, 2.0)


def test_ray_mesh_bad_input():
    with pytest.raises(ValueError, match="pyvista's flat"):
        ray_mesh_intersect([0, 0, 1], [0, 0, -1], TRI, [3, 0, 1, 2])
    with pytest.raises(ValueError, match=r"faces of shape \(F, 3\)"):
        ray_mesh_intersect([0, 0, 1], [0, 0, -1], TRI, [[0, 1, 2, 0]])
    with pytest.raises(ValueError, match=r"indices in \[0, 2\]"):
        ray_mesh_intersect([0, 0, 1], [0, 0, -1], TRI, [[0, 1, 3]])
    with pytest.raises(ValueError, match=r"vertices of shape \(V, 3\)"):
        ray_mesh_intersect([0, 0, 1], [0, 0, -1], TRI[None], [[0, 1, 2]])
    with pytest.raises(ValueError, match="integer vertex indices"):
        ray_mesh_intersect([0, 0, 1], [0, 0, -1], TRI, [[0, 1, 1.5]])
    with pytest.raises(ValueError, match="non-zero ray direction"):
        ray_mesh_intersect([0, 0, 1], [0, 0, 0], TRI, [[0, 1, 2]])


def test_rayhit_is_exported():
    assert gt.RayHit is RayHit and "ray_mesh_intersect" in gt.__all__
