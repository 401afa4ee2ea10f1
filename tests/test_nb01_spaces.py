"""Notebook 01 (spaces, display pipeline, ray casting): pyvista cross-checks and control sweeps.

The package's own pipeline (FIGURE 8) is checked against VTK's camera: same
matrices, same pixel for a world point, the same spot in a rendered image, and
the same ray hit as pyvista's OBB-tree ray tracer (FIGURE 9).
"""

import numpy as np
import pytest

import graphics_transforms as gt

pv = pytest.importorskip("pyvista")
vtk = pytest.importorskip("vtk")

W, H = 400, 300
EYE = np.array([3.0, 2.0, 6.0])
COI = np.array([0.5, 0.0, 0.0])
FOV = np.radians(40.0)
NEAR, FAR = 0.5, 30.0


def _vtk_matrix(m):
    return np.array([[m.GetElement(i, j) for j in range(4)] for i in range(4)])


@pytest.fixture
def plotter():
    pl = pv.Plotter(off_screen=True, window_size=(W, H))
    yield pl
    pl.close()


def _set_camera(pl, eye, coi, up, fov, near, far):
    cam = pl.camera
    cam.position = eye
    cam.focal_point = coi
    cam.up = up
    cam.view_angle = np.degrees(fov)  # VTK: vertical view angle in degrees
    cam.clipping_range = (near, far)
    return cam


@pytest.mark.parametrize(
    "eye, coi, up",
    [(EYE, COI, (0, 1, 0)), ([-4, 1, -3], [1, 0.5, 0], (0, 1, 0)), ([0, 6, 0.01], [0, 0, 0], (0, 0, -1))],
)
def test_matrices_equal_vtk_camera(plotter, eye, coi, up):
    plotter.add_mesh(pv.Sphere())
    cam = _set_camera(plotter, eye, coi, up, FOV, NEAR, FAR)
    plotter.render()
    V = gt.view_matrix(eye, coi, up)
    P = gt.perspective_matrix(FOV, W / H, NEAR, FAR)
    np.testing.assert_allclose(_vtk_matrix(cam.GetModelViewTransformMatrix()), V, atol=1e-9)
    np.testing.assert_allclose(_vtk_matrix(cam.GetProjectionTransformMatrix(W / H, -1, 1)), P, atol=1e-9)


def test_pixels_equal_vtk_display_coordinates(plotter):
    plotter.add_mesh(pv.Sphere())
    _set_camera(plotter, EYE, COI, (0, 1, 0), FOV, NEAR, FAR)
    plotter.render()
    pts = np.random.default_rng(1).uniform(-2, 2, (20, 3))
    pr = gt.project_points(pts, gt.view_matrix(EYE, COI), gt.perspective_matrix(FOV, W / H, NEAR, FAR),
                           gt.viewport_matrix(W, H))
    assert pr.in_front.all()
    for p, px in zip(pts, pr.pixels):
        c = vtk.vtkCoordinate()
        c.SetCoordinateSystemToWorld()
        c.SetValue(*p)
        x, y = c.GetComputedDoubleDisplayValue(plotter.renderer)
        np.testing.assert_allclose(px, [x, H - y], atol=1e-6)  # VTK display y is up


def test_projected_point_matches_rendered_image_within_a_pixel(plotter):
    # a small bright sphere on a black background: its centroid in the screenshot is
    # where the package projects its centre (to within a pixel)
    target = np.array([1.2, 0.7, -0.4])
    plotter.set_background("black")
    plotter.add_mesh(pv.Sphere(radius=0.08, center=target), color="white", lighting=False)
    _set_camera(plotter, EYE, COI, (0, 1, 0), FOV, NEAR, FAR)
    img = plotter.screenshot(return_img=True)
    assert img.shape[:2] == (H, W)
    mask = img[..., :3].max(axis=-1) > 128
    assert mask.sum() > 10
    rows, cols = np.nonzero(mask)
    centroid = np.array([cols.mean() + 0.5, rows.mean() + 0.5])  # pixel centres
    pr = gt.project_points(target, gt.view_matrix(EYE, COI),
                           gt.perspective_matrix(FOV, W / H, NEAR, FAR), gt.viewport_matrix(W, H))
    assert np.linalg.norm(pr.pixels - centroid) < 1.0


def test_ray_mesh_matches_pyvista_ray_trace():
    mesh = pv.Sphere(radius=1.0, theta_resolution=24, phi_resolution=24).triangulate()
    verts, faces = np.asarray(mesh.points), np.asarray(mesh.regular_faces)
    P = gt.perspective_matrix(FOV, W / H, NEAR, FAR)
    Vinv = np.linalg.inv(gt.view_matrix(EYE, [0, 0, 0]))
    rng = np.random.default_rng(2)
    hits = 0
    for px, py in rng.uniform([150, 100], [250, 200], (15, 2)):
        o, d = gt.ray_to_space(Vinv, *gt.ray_from_pixel(px, py, P, gt.viewport_matrix(W, H)))
        mine = gt.ray_mesh_intersect(o, d, verts, faces)
        pts, cells = mesh.ray_trace(o, o + 20 * d, first_point=True)
        assert bool(mine) == (len(pts) > 0)
        if mine:
            hits += 1
            np.testing.assert_allclose(mine.point, pts, atol=1e-5)
            assert mine.triangle == cells[0]
    assert hits > 5
