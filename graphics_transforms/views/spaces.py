"""Controller, scene actors, figures and checkers for notebook 01 (spaces, FIGURE 7–9).

GUIDE §5 pattern: :class:`SpacesController` holds the state of the notebook's
live demo (the aircraft's object → world matrix, the camera's EYE / COI / up
hint / field of view / near / far, and a picked pixel) and does all the math
through the core (:mod:`graphics_transforms.pipeline`,
:mod:`graphics_transforms.camera`). The widgets only call
:meth:`SpacesController.set`; :class:`WorldActors` copies the controller's
matrices into a :class:`~graphics_transforms.views.Scene` (the world view of
FIGURE 7); :class:`ImagePanel` draws what the camera sees twice: the package's
own projection (matplotlib) beside pyvista's render from the same camera
(:class:`CameraRender`).

Degenerate slider positions (EYE on COI, looking straight along the up hint,
near ≥ far) never raise and never put a NaN into a scene: the controller keeps
its last valid state and says why in :attr:`SpacesController.note`.

:class:`SpacesDemo` is the notebook's whole live demo in one object (world
view with the sliders beside it, image space below, a status note); a
rejected position only changes the note (:func:`show_note`: a note, not an
error). :meth:`SpacesDemo.closeup` adds a second world view with its own
camera (later cells never turn the demo's view), :meth:`SpacesDemo.snapshot`
a static picture of the moment for cells that move the sliders.

Also here: :func:`pipeline_diagram` (FIGURE 8 with a vertex's coordinates at
every stage) and the exercise checkers of notebook 01.
"""

from __future__ import annotations

import io

import numpy as np

from .. import camera as _cam
from .. import pipeline as _pl
from .. import transforms as _t
# notebook 01's checkers live in the exercises package; re-exported for the notebook
from ..exercises.spaces import (  # noqa: F401
    check_camera_frame,
    check_object_direction,
    check_pixel,
)

__all__ = [
    "UP_HINTS",
    "SpacesController",
    "CameraRender",
    "ImagePanel",
    "WorldActors",
    "spaces_layout",
    "spaces_controls",
    "control_columns",
    "mesh_arrays",
    "aircraft_parts",
    "show",
    "SpacesDemo",
    "Snapshot",
    "show_note",
    "visible_polygons",
    "pipeline_diagram",
    "Picture",
    "ray_cast_depth",
    "depth_picture",
    "check_camera_frame",
    "check_pixel",
    "check_object_direction",
]

#: Up hints offered by the notebook's dropdown (label -> vector).
UP_HINTS = {
    "+y (EQ 1)": (0.0, 1.0, 0.0),
    "+z": (0.0, 0.0, 1.0),
    "-z": (0.0, 0.0, -1.0),
    "+x": (1.0, 0.0, 0.0),
}


def mesh_arrays(mesh) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(vertices (V, 3), faces (F, 3), rgb (F, 3) uint8)`` of a triangulated pyvista mesh."""
    m = mesh.triangulate()
    faces = np.asarray(m.regular_faces, dtype=np.int64)
    if "rgb" in m.cell_data:
        rgb = np.asarray(m.cell_data["rgb"], dtype=np.uint8)
    else:
        rgb = np.full((len(faces), 3), 200, dtype=np.uint8)
    return np.asarray(m.points, dtype=float), faces, rgb


def aircraft_parts(mesh) -> list[str]:
    """A name for each triangle of :func:`~graphics_transforms.views.models.aircraft`.

    From the face colours and, for the blue faces, where they sit in object
    space: the wing's two halves and the tailplane. With the nose on +z and up
    +y, **+x is the aircraft's left** (port, red tip) and −x its right
    (starboard, green tip). The main wing is one box whose triangles span both
    halves, so its faces are called ``"the wing"``;
    :meth:`SpacesController.hit_part` adds the side from the hit point
    (``"the right wing (−x)"``).
    """
    from .models import COLORS

    verts, faces, rgb = mesh_arrays(mesh)
    centre = verts[faces].mean(axis=1)
    s = max(float(verts[:, 2].max()) / 1.6, 1e-9)  # aircraft(length): the nose tip is at z = 1.6 s
    names = {COLORS["body"]: "the fuselage", COLORS["nose"]: "the nose cone",
             (40, 40, 60): "the cockpit", COLORS["tail"]: "the tail fin",
             COLORS["port"]: "the left wing tip (+x)", COLORS["starboard"]: "the right wing tip (−x)"}
    out = []
    for c, (x, _, z) in zip(map(tuple, rgb.tolist()), centre):
        if c in names:
            out.append(names[c])
        elif c == COLORS["wing"]:
            # one box spans both halves: the side comes from the hit point (SpacesController.hit_part)
            out.append("the tailplane" if z < -0.6 * s else "the wing")
        else:
            out.append("the aircraft")
    return out


def show(name: str, a, width: int = 18) -> None:
    """Print ``name = array`` rounded to 3 decimals, without ``-0.``, names right-aligned."""
    print(f"{name:>{width}} =", np.round(np.asarray(a, dtype=float), 3) + 0.0)


def show_note(status, message: str) -> None:
    """Put ``message`` on a ``views.StatusLine`` as a note (amber, no ⚠: not an error).

    For slider positions the demo refuses on purpose (near ≥ far, EYE on COI,
    a camera frame that is undefined): the pictures keep the last valid camera and the
    line says why.
    """
    import html

    status.is_error = False
    status.message = message
    status.value = (f'<span style="color:#8a5300">&#9758; not a valid camera: {html.escape(message)}'
                    " (the pictures keep the last valid one)</span>")


def _vec3(v, name) -> tuple[float, float, float]:
    a = np.asarray(v, dtype=float).ravel()
    if a.shape != (3,) or not np.all(np.isfinite(a)):
        raise ValueError(f"expected {name} as 3 finite numbers, got {v!r}")
    return tuple(float(x) for x in a)


class SpacesController:
    """The state of notebook 01's demo and everything computed from it.

    Parameters
    ----------
    vertices, faces : array_like, shapes (V, 3) and (F, 3)
        The object (object space), e.g. from :func:`mesh_arrays`.
    model : array_like, shape (4, 4)
        Object → world matrix of the object (FIGURE 7).
    size : (int, int)
        Image width and height in pixels.
    eye, coi, up : 3-vectors
        Camera (EQ 1).
    fov : float
        Vertical field of view, **radians**.
    near, far : float
        Clipping distances.
    pixel : (int, int), optional
        Column and row of the picked pixel (default: the centre); the ray goes
        through its centre ``(col + 0.5, row + 0.5)``.
    parts : sequence of str, optional
        A name for each face (e.g. from :func:`aircraft_parts`); :meth:`summary`
        then names the part the picked pixel's ray hits.

    Attributes
    ----------
    params : dict
        The last **valid** state.
    note : str
        ``""`` when the last :meth:`set` was valid, otherwise why it was not
        (the package's ``ValueError`` message); the state then stays as it was.
    view, proj, viewport, camera_to_world : ndarray (4, 4)
        ``V`` (world → eye), ``P`` (eye → clip), viewport (NDC → pixels), ``V⁻¹``.
    frame : (u, v, w)
        The camera frame (EQ 1, corrected).
    projection : Projection
        The object's vertices through the whole pipeline.
    ray : dict
        ``eye``, ``world``, ``object`` (each ``(origin, direction)``), ``hit``
        (a :class:`~graphics_transforms.pipeline.RayHit` in object space),
        ``hit_world`` (3-vector or None), ``length`` (world length to draw).
    """

    def __init__(self, vertices, faces, model=None, size=(320, 240), eye=(6.0, 4.0, 9.0),
                 coi=(0.0, 0.0, 0.0), up=(0.0, 1.0, 0.0), fov=np.radians(40.0), near=2.0,
                 far=16.0, pixel=None, parts=None):
        self.vertices = np.asarray(vertices, dtype=float)
        self.faces = np.asarray(faces, dtype=np.int64)
        self.model = np.eye(4) if model is None else np.asarray(model, dtype=float)
        w, h = (int(size[0]), int(size[1]))
        if w <= 0 or h <= 0:
            raise ValueError(f"expected a positive image size, got {size!r}")
        self.size = (w, h)
        self.model_inv = np.linalg.inv(self.model)
        self.parts = None if parts is None else [str(p) for p in parts]
        if self.parts is not None and len(self.parts) != len(self.faces):
            raise ValueError(f"expected one part name per face ({len(self.faces)}), "
                             f"got {len(self.parts)}")
        self.world_vertices = _t.transform_points(self.model, self.vertices)
        self.note = ""
        self.params: dict = {}
        pixel = (w // 2, h // 2) if pixel is None else pixel
        state = dict(eye=_vec3(eye, "eye"), coi=_vec3(coi, "coi"), up=_vec3(up, "up"),
                     fov=float(fov), near=float(near), far=float(far),
                     pixel=(int(pixel[0]), int(pixel[1])))
        self._install(state, self._compute(state))  # invalid defaults: raise now

    # -- state ---------------------------------------------------------------
    def set(self, **changes) -> bool:
        """Change some of ``eye, coi, up, fov, near, far, pixel``; True if valid.

        Also accepts ``eye_x, eye_y, eye_z, coi_x, coi_y, coi_z, px, py`` (what
        the sliders give). An invalid combination leaves the state unchanged
        and puts the reason in :attr:`note` (no exception).
        """
        new = dict(self.params)
        eye, coi, pix = list(new["eye"]), list(new["coi"]), list(new["pixel"])
        for key, value in changes.items():
            if key in ("eye", "coi"):
                (eye if key == "eye" else coi)[:] = _vec3(value, key)
            elif key == "up":
                new["up"] = _vec3(value, key)
            elif key in ("fov", "near", "far"):
                # a slider's float noise (0.1 + 99 * 0.1 = 9.999999999999998) must not make
                # near = far = 10 look valid
                new[key] = round(float(value), 9)
            elif key == "pixel":
                pix = [int(round(float(value[0]))), int(round(float(value[1])))]
            elif key[:4] in ("eye_", "coi_") and key[4:] in ("x", "y", "z"):
                (eye if key[:3] == "eye" else coi)["xyz".index(key[4:])] = float(value)
            elif key in ("px", "py"):
                pix["xy".index(key[1])] = int(round(float(value)))
            else:
                raise ValueError(f"expected parameters among eye, coi, up, fov, near, far, pixel, "
                                 f"eye_x..coi_z, px, py; got {key!r}")
        new["eye"], new["coi"] = _vec3(eye, "eye"), _vec3(coi, "coi")
        w, h = self.size
        new["pixel"] = (int(np.clip(pix[0], 0, w - 1)), int(np.clip(pix[1], 0, h - 1)))
        try:
            computed = self._compute(new)
        except ValueError as exc:
            self.note = str(exc)
            return False
        self._install(new, computed)
        self.note = ""
        return True

    def _compute(self, s: dict) -> dict:
        near, far = s["near"], s["far"]
        if np.isfinite(near) and np.isfinite(far) and 0 < near < far and far - near < 1e-6 * far:
            raise ValueError(f"expected 0 < near < far, got near = {near:.6g}, far = {far:.6g}")
        V = _pl.view_matrix(s["eye"], s["coi"], s["up"])  # raises on the degenerate cases
        P = _pl.perspective_matrix(s["fov"], self.size[0] / self.size[1], s["near"], s["far"])
        Wv = _pl.viewport_matrix(*self.size)
        frame = _cam.camera_frame(s["eye"], s["coi"], s["up"])
        C = np.linalg.inv(V)
        proj = _pl.project_points(self.world_vertices, V, P, Wv)
        px, py = s["pixel"][0] + 0.5, s["pixel"][1] + 0.5
        o_e, d_e = _pl.ray_from_pixel(px, py, P, Wv)  # FIGURE 9: eye space
        o_w, d_w = _pl.ray_to_space(C, o_e, d_e)  # eye -> world: V^-1
        o_o, d_o = _pl.ray_to_space(self.model_inv, o_w, d_w)  # world -> object: M^-1
        hit = _pl.ray_mesh_intersect(o_o, d_o, self.vertices, self.faces)
        hit_world = _t.transform_points(self.model, hit.point) if hit else None
        length = float(np.linalg.norm(hit_world - o_w)) if hit else s["far"] / abs(d_e[2])
        ray = dict(eye=(o_e, d_e), world=(o_w, d_w), object=(o_o, d_o), hit=hit,
                   hit_world=hit_world, length=length, pixel_center=(px, py))
        return dict(view=V, proj=P, viewport=Wv, frame=frame, camera_to_world=C,
                    projection=proj, ray=ray)

    def _install(self, state: dict, computed: dict) -> None:
        self.params = state
        for k, v in computed.items():
            setattr(self, k, v)

    # -- conveniences ----------------------------------------------------------
    @property
    def eye(self) -> np.ndarray:
        return np.array(self.params["eye"])

    @property
    def coi(self) -> np.ndarray:
        return np.array(self.params["coi"])

    def trace(self, point_object) -> dict:
        """One object-space point through every space of FIGURE 8 (a dict of arrays)."""
        p = np.asarray(point_object, dtype=float)
        world = _t.transform_points(self.model, p)
        pr = _pl.project_points(world, self.view, self.proj, self.viewport)
        return {"object": p, "world": world, "eye": pr.eye, "clip": pr.clip, "ndc": pr.ndc,
                "pixel": pr.pixels, "depth": pr.depth, "in_front": bool(pr.in_front),
                "in_frustum": bool(pr.in_frustum)}

    def hit_part(self) -> str | None:
        """Name of the part the picked pixel's ray hits (``None``: a miss or no part names)."""
        hit = self.ray["hit"]
        if not hit:
            return None
        if self.parts is None:
            return "the object"
        name = self.parts[int(hit.triangle)]
        if name == "the wing":  # +x is the aircraft's left (nose +z, up +y)
            name = "the left wing (+x)" if hit.point[0] > 0 else "the right wing (−x)"
        return name

    def summary(self) -> str:
        """One line about the camera and the picked pixel's ray (for a status line)."""
        hit = self.ray["hit"]
        px, py = self.params["pixel"]
        if hit:
            x, y, z = np.round(self.ray["hit_world"], 2) + 0.0
            dist = float(np.linalg.norm(self.ray["hit_world"] - self.eye))
            what = (f"hits {self.hit_part()} {dist:.2f} from the eye, at world point "
                    f"({x:g}, {y:g}, {z:g})")
        else:
            what = "misses the aircraft"
        if hit:
            depth = -float(_t.transform_points(self.view, self.ray["hit_world"])[2])
            if not self.params["near"] <= depth <= self.params["far"]:
                what += " (outside near-far: clipped, not in the picture)"
        f = np.degrees(self.params["fov"])
        return (f"fov {f:.0f}°, near {self.params['near']:.1f}, far {self.params['far']:.1f}; "
                f"ray through pixel ({px}, {py}) {what}")


# --------------------------------------------------------------------------- pyvista side
class CameraRender:
    """pyvista's picture of the object from the controller's camera (same EYE, COI, fov...).

    An off-screen ``pyvista.Plotter`` of the controller's image size; create it
    and call :meth:`image` on the kernel's main thread (a callback wired with
    ``views.connect`` runs there).
    """

    def __init__(self, mesh, controller: SpacesController, background="white"):
        from ._env import ensure_setup

        ensure_setup()
        import pyvista as pv

        self.ctl = controller
        self.plotter = pv.Plotter(off_screen=True, window_size=list(controller.size))
        self.plotter.set_background(background)
        opts = dict(show_scalar_bar=False, reset_camera=False, smooth_shading=False)
        if "rgb" in mesh.cell_data:
            opts.update(scalars="rgb", rgb=True, preference="cell")
        self.actor = self.plotter.add_mesh(mesh, **opts)
        self.actor.user_matrix = controller.model

    def image(self) -> np.ndarray:
        """Render with the controller's camera; ``(h, w, 3)`` uint8."""
        p = self.ctl.params
        cam = self.plotter.camera
        cam.position = p["eye"]
        cam.focal_point = p["coi"]
        cam.up = p["up"]  # VTK orthogonalises it, as camera_frame does
        cam.view_angle = float(np.degrees(p["fov"]))  # vertical angle, degrees
        cam.clipping_range = (p["near"], p["far"])
        self.plotter.render()  # screenshot() alone may hand back the previous frame
        return self.plotter.screenshot(return_img=True)

    def close(self) -> None:
        self.plotter.close()


class WorldActors:
    """The world view of FIGURE 7 in a :class:`Scene`: object, eye, COI, frame, frustum, ray.

    Actors (all placed with 4x4 matrices): ``plane`` (object → world matrix),
    ``world_axes``, ``camera`` (u red, v green, w blue arrows at the eye, drawn
    in eye space and placed with ``V⁻¹``), ``frustum`` and ``planes`` (near and
    far plane, also in eye space), ``coi``, ``ray`` and ``hit``.
    """

    def __init__(self, scene, mesh, controller: SpacesController, frame_scale: float = 1.5):
        import pyvista as pv

        from . import models

        self.scene, self.ctl, self.pv, self.models = scene, controller, pv, models
        self._shape = None
        scene.add_mesh(mesh, name="plane", matrix=controller.model)
        # thin world axes, tips and labels beyond the object (they would cover it otherwise)
        scene.add_world_axes("origin", name="world_axes")
        s = float(frame_scale)
        cam = [models.arrow((0, 0, 0), (s, 0, 0), "x"), models.arrow((0, 0, 0), (0, s, 0), "y"),
               models.arrow((0, 0, 0), (0, 0, -s), "z"),  # w = view direction = eye-space -z
               models.colored(pv.Sphere(radius=0.18, center=(0, 0, 0)), (40, 40, 40))]
        merged = cam[0]
        for m in cam[1:]:
            merged = merged.merge(m, merge_points=False)
        scene.add_mesh(merged, name="camera")
        scene.add_mesh(models.colored(pv.Sphere(radius=0.15), (230, 120, 20)), name="coi")
        scene.add_mesh(models.colored(pv.Sphere(radius=0.15), (220, 20, 60)), name="hit")
        self.update()

    def _frustum(self) -> None:
        p = self.ctl.params
        shape = (p["fov"], p["near"], p["far"])
        if shape == self._shape:
            return
        aspect = self.ctl.size[0] / self.ctl.size[1]
        edges = self.models.camera_frustum((0, 0, 0), (0, 0, -1), p["fov"], p["near"], p["far"],
                                           aspect=aspect)
        self.scene.add_mesh(edges, name="frustum")
        c = _pl.frustum_corners(self.ctl.proj)  # eye space, near then far
        quads = self.pv.PolyData(c, faces=np.array([4, 0, 1, 2, 3, 4, 4, 5, 6, 7]))
        self.scene.add_mesh(self.models.colored(quads, "frustum"), name="planes", opacity=0.18,
                            smooth_shading=False)
        self._shape = shape

    def update(self) -> None:
        """Copy the controller's current state into the scene (finite by construction)."""
        ctl, sc = self.ctl, self.scene
        self._frustum()
        C = ctl.camera_to_world
        for name in ("camera", "frustum", "planes"):
            sc.set_matrix(name, C)
        sc.set_matrix("coi", _t.translate(*ctl.params["coi"]))
        o_e, d_e = ctl.ray["eye"]
        line = self.pv.Line(tuple(o_e), tuple(o_e + d_e * ctl.ray["length"] / np.linalg.norm(d_e)))
        sc.add_mesh(line, name="ray", matrix=C, color="crimson", line_width=3)
        if ctl.ray["hit_world"] is not None:
            sc.set_matrix("hit", _t.translate(*ctl.ray["hit_world"]))
            sc.set_visible("hit", True)
        else:
            sc.set_visible("hit", False)


# --------------------------------------------------------------------------- matplotlib side
def _new_figure(w_in: float, h_in: float, dpi: int = 100):
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(w_in, h_in), dpi=dpi, layout="none")  # fixed axes: no tight_layout per frame
    FigureCanvasAgg(fig)
    return fig


def _shade(ctl: SpacesController, rgb: np.ndarray) -> np.ndarray:
    """Flat colours with a head-light: brightness |n · view direction| (eye space)."""
    eye_pts = ctl.projection.eye[ctl.faces]  # (F, 3, 3)
    n = np.cross(eye_pts[:, 1] - eye_pts[:, 0], eye_pts[:, 2] - eye_pts[:, 0])
    nn = np.linalg.norm(n, axis=-1)
    centre = eye_pts.mean(axis=1)
    cn = np.linalg.norm(centre, axis=-1)
    ok = (nn > 1e-12) & (cn > 1e-12)
    lam = np.where(ok, np.abs(np.sum(n * centre, -1)) / np.where(ok, nn * cn, 1.0), 0.6)
    return np.clip(rgb / 255.0 * (0.35 + 0.65 * lam[:, None]), 0, 1)


def _clip_z(poly: np.ndarray, c: float, keep_below: bool) -> np.ndarray:
    """Sutherland–Hodgman: the part of an eye-space polygon with ``z ≤ c`` (or ``z ≥ c``)."""
    out = []
    n = len(poly)
    for i in range(n):
        a, b = poly[i], poly[(i + 1) % n]
        ina = a[2] <= c if keep_below else a[2] >= c
        inb = b[2] <= c if keep_below else b[2] >= c
        if ina:
            out.append(a)
        if ina != inb:  # the edge crosses the plane: keep the crossing point
            t = (c - a[2]) / (b[2] - a[2])
            out.append(a + t * (b - a))
    return np.array(out).reshape(-1, 3)


def visible_polygons(ctl: SpacesController):
    """The object's faces clipped to the near and far planes, in pixels (FIGURE 8).

    Clipping happens in eye space, *before* the perspective divide, as a GPU
    does it: a triangle wholly between the planes is kept as it is, one that
    crosses a plane is cut along it (Sutherland–Hodgman), one wholly outside is
    dropped. So nothing behind the eye ever reaches the divide.

    Returns
    -------
    polygons : list of ndarray (k, 2)
        Pixel coordinates of each visible (possibly clipped) face, 3 to 5 corners.
    face : ndarray of int
        Which face of ``ctl.faces`` each polygon comes from.
    z : ndarray
        Mean eye-space z of each polygon (more negative = farther).
    """
    near, far = ctl.params["near"], ctl.params["far"]
    tri_eye = ctl.projection.eye[ctl.faces]  # (F, 3, 3)
    z = tri_eye[..., 2]
    inside = (z <= -near) & (z >= -far)
    whole = inside.all(axis=1)
    polys = list(ctl.projection.pixels[ctl.faces[whole]])
    face = list(np.nonzero(whole)[0])
    zs = list(z[whole].mean(axis=1))
    partial = np.nonzero(~whole & ~((z > -near).all(axis=1) | (z < -far).all(axis=1)))[0]
    for k in partial:
        poly = _clip_z(_clip_z(tri_eye[k], -near, True), -far, False)
        if len(poly) >= 3:
            pr = _pl.project_points(poly, np.eye(4), ctl.proj, ctl.viewport)  # already eye space
            polys.append(pr.pixels)
            face.append(k)
            zs.append(poly[:, 2].mean())
    return polys, np.array(face, dtype=np.int64), np.array(zs)


class ImagePanel:
    """What the camera sees, twice: the package's pipeline (left) and pyvista (right).

    Left: every triangle, clipped to the near and far planes
    (:func:`visible_polygons`), is projected with
    :func:`~graphics_transforms.pipeline.project_points` (the perspective
    divide) and painted far-to-near (painter's algorithm) with matplotlib; y
    points **down** as in the pixel convention. Right: the
    :class:`CameraRender` image on the same pixel axes. The picked pixel is
    marked on both.

    Parameters
    ----------
    controller : SpacesController
    rgb : array_like, shape (F, 3)
        Face colours (uint8).
    render : CameraRender, optional
        pyvista's picture beside the package's (omitted: one picture).
    dpi : int
        Figure resolution at ``scale = 1``: one image pixel is one screen pixel.
    stacked : bool
        The two pictures one above the other (True) or side by side (False).
    scale : float
        Screen pixels per image pixel; titles and tick labels grow with it
        (1.5: a 256×192 image drawn 384×288 with about 12 px tick labels).

    Attributes
    ----------
    widget : ipywidgets.Image
        The PNG of the figure (updated by :meth:`update`).
    """

    def __init__(self, controller: SpacesController, rgb, render: CameraRender | None = None,
                 dpi: int = 80, stacked: bool = True, scale: float = 1.0):
        if not (np.isfinite(scale) and 0.25 <= scale <= 4):
            raise ValueError(f"expected 0.25 <= scale <= 4, got {scale!r}")
        self.ctl, self.render = controller, render
        self.rgb = np.asarray(rgb, dtype=float)
        w, h = controller.size
        n = 2 if render is not None else 1
        # each axes is exactly w x h screen pixels (one data unit = one pixel); margins in inches
        left, right, top, bottom = 0.42, 0.22, 0.26, 0.22
        cell_w, cell_h = left + w / dpi + right, top + h / dpi + bottom
        fw, fh = (cell_w, n * cell_h) if stacked else (n * cell_w, cell_h)
        self.fig = _new_figure(fw, fh, dpi * scale)  # inches fixed: pixels and fonts scale
        self._cell_px = (int(round(cell_w * dpi * scale)), int(round(cell_h * dpi * scale)))
        self.axes = []
        for i in range(n):
            x0 = (0 if stacked else i * cell_w) + left
            y0 = ((n - 1 - i) * cell_h if stacked else 0) + bottom
            self.axes.append(self.fig.add_axes([x0 / fw, y0 / fh, w / dpi / fw, h / dpi / fh]))
        from matplotlib.collections import PolyCollection

        ax = self.axes[0]
        self.polys = PolyCollection([], edgecolors="none", antialiased=False, animated=True)
        ax.add_collection(self.polys)
        ax.set_title("package pipeline (matplotlib)", fontsize=9)
        self.marks = []
        self.img = None
        if render is not None:
            self.img = self.axes[1].imshow(np.zeros((h, w, 3), np.uint8), extent=(0, w, h, 0),
                                           interpolation="nearest", animated=True)
            self.axes[1].set_title("pyvista render, same camera", fontsize=9)
        for ax in self.axes:
            ax.set_xlim(0, w)
            ax.set_ylim(h, 0)  # y down: row 0 at the top
            ax.set_aspect("equal")
            ax.set_facecolor("white")
            ax.grid(False)
            ax.set_xticks(np.linspace(0, w, 5).round().astype(int))
            ax.set_yticks(np.linspace(0, h, 5 if h >= 128 else 3).round().astype(int))
            ax.tick_params(labelsize=7, length=2, pad=1)
            for colour, mew in (("white", 4.0), ("crimson", 1.8)):  # a haloed cross
                self.marks.append((ax, ax.plot([], [], "+", color=colour, ms=16, mew=mew,
                                               animated=True)[0]))
        # Blitting: the axes, ticks and titles never change, so they are drawn once and
        # each frame only redraws the animated artists on top (about 5x faster).
        self.fig.canvas.draw()
        self._background = self.fig.canvas.copy_from_bbox(self.fig.bbox)
        self._widget = None
        self.update()

    def update(self) -> None:
        """Redraw from the controller (and re-render pyvista's view)."""
        ctl = self.ctl
        polys, face, z = visible_polygons(ctl)
        order = np.argsort(z)  # most negative z (farthest) first
        self.polys.set_verts([polys[i] for i in order])
        self.polys.set_facecolors(_shade(ctl, self.rgb)[face[order]] if len(face) else [])
        px, py = ctl.ray["pixel_center"]
        for _, m in self.marks:
            m.set_data([px], [py])
        if self.render is not None:
            self.img.set_data(self.render.image())
        if self._widget is not None:
            self._widget.value = self.png()

    def png(self) -> bytes:
        """The figure as PNG bytes (one Agg draw, Pillow's fast PNG encoder)."""
        from .scene import encode_png

        canvas = self.fig.canvas
        canvas.restore_region(self._background)
        if self.img is not None:
            self.axes[1].draw_artist(self.img)
        self.axes[0].draw_artist(self.polys)
        for ax in self.axes:
            for spine in ax.spines.values():  # the frame stays on top of the picture
                ax.draw_artist(spine)
        for ax, m in self.marks:
            ax.draw_artist(m)
        return encode_png(np.asarray(canvas.buffer_rgba())[..., :3].copy())

    @property
    def png_size(self) -> tuple[int, int]:
        """(width, height) of :meth:`png` in pixels."""
        w, h = self.fig.get_size_inches() * self.fig.dpi
        return int(round(w)), int(round(h))

    @property
    def widget(self):
        if self._widget is None:
            import ipywidgets as W

            self._widget = W.Image(value=self.png(), format="png")
            self._widget.add_class("gt-image-space")
        return self._widget

    def _repr_png_(self) -> bytes:
        return self.png()

    def __repr__(self) -> str:
        w, h = self.ctl.size
        return f"[image space {w}x{h}: the package's projection beside pyvista's render]"

    def silhouette_iou(self) -> float:
        """Overlap (intersection over union) of the object's silhouette in both pictures.

        The package's silhouette is its projected triangles filled at pixel
        resolution; pyvista's is every pixel of :class:`CameraRender` that is not
        background. 1.0 means the two pictures cover exactly the same pixels.
        """
        if self.render is None:
            raise ValueError("expected an ImagePanel made with a CameraRender to compare with")
        polys, _, _ = visible_polygons(self.ctl)
        fan = [np.stack([p[0], p[i], p[i + 1]]) for p in polys for i in range(1, len(p) - 1)]
        ours = _rasterise(np.array(fan).reshape(-1, 3, 2), self.ctl.size)
        img = self.render.image()[..., :3].astype(int)
        bg = np.array(self.render.plotter.background_color.int_rgb)
        theirs = np.abs(img - bg).sum(axis=-1) > 0  # not the background colour
        union = np.logical_or(ours, theirs).sum()
        return float(np.logical_and(ours, theirs).sum() / union) if union else 1.0


# --------------------------------------------------------------------------- controls
#: Slider ranges of the demo: (min, max, step).
RANGES = {
    "eye": (-10.0, 10.0, 0.1),
    "coi": (-3.0, 3.0, 0.1),
    "fov": (5.0, 150.0, 1.0),  # degrees in the UI, radians for the controller
    "near": (0.1, 10.0, 0.1),
    "far": (1.0, 40.0, 0.5),
}


def spaces_controls(ctl: SpacesController) -> dict:
    """The demo's widgets, named as :meth:`SpacesController.set` expects them.

    ``eye_x, eye_y, eye_z, coi_x, coi_y, coi_z`` (FloatSliders), ``fov``
    (an :class:`~graphics_transforms.views.AngleSlider`: degrees shown,
    radians delivered), ``near``, ``far``, ``up`` (a Dropdown of
    :data:`UP_HINTS`), ``px``, ``py`` (the picked pixel). ``eye_x`` is marked as
    the notebook's main slider (CSS class ``gt-main-slider``).
    """
    import ipywidgets as W

    from .widgets import angle_slider, main_slider

    style = {"description_width": "62px"}
    lay = W.Layout(width="265px")

    def fs(desc, value, rng, fmt=".1f"):
        lo, hi, st = rng
        return W.FloatSlider(value=float(np.clip(value, lo, hi)), min=lo, max=hi, step=st,
                             description=desc, readout_format=fmt, continuous_update=True,
                             style=style, layout=lay)

    p = ctl.params
    c = {}
    for i, ax in enumerate("xyz"):
        c[f"eye_{ax}"] = fs(f"EYE {ax}", p["eye"][i], RANGES["eye"])
    for i, ax in enumerate("xyz"):
        c[f"coi_{ax}"] = fs(f"COI {ax}", p["coi"][i], RANGES["coi"])
    lo, hi, st = RANGES["fov"]
    c["fov"] = angle_slider("fov", float(np.degrees(p["fov"])), lo, hi, st, style=style,
                            layout=W.Layout(width="265px"))
    c["near"] = fs("near", p["near"], RANGES["near"])
    c["far"] = fs("far", p["far"], RANGES["far"])
    up_opts = [(k, v) for k, v in UP_HINTS.items()]
    current = next((v for k, v in up_opts if np.allclose(v, p["up"])), up_opts[0][1])
    c["up"] = W.Dropdown(options=up_opts, value=current, description="up hint", style=style,
                         layout=lay)
    w, h = ctl.size
    c["px"] = W.IntSlider(value=p["pixel"][0], min=0, max=w - 1, description="pixel x",
                          continuous_update=True, style=style, layout=lay)
    c["py"] = W.IntSlider(value=p["pixel"][1], min=0, max=h - 1, description="pixel y",
                          continuous_update=True, style=style, layout=lay)
    main_slider(c["eye_x"])
    return c


#: Width of one column of controls (a slider is 265 px: description, track, readout).
COLUMN_PX = 272


def control_columns(controls: dict) -> list[list]:
    """The widgets of :func:`spaces_controls` in two columns: EYE, up hint, COI | lens, pixel."""
    return [[controls[k] for k in ("eye_x", "eye_y", "eye_z", "up", "coi_x", "coi_y", "coi_z")],
            [controls[k] for k in ("fov", "near", "far", "px", "py")]]


def _rasterise(triangles: np.ndarray, size) -> np.ndarray:
    """Boolean ``(h, w)`` mask of the pixels whose centre ``(i + ½, j + ½)`` is in a triangle."""
    w, h = size
    mask = np.zeros((h, w), dtype=bool)
    for tri in np.asarray(triangles, dtype=float):
        lo = np.clip(np.floor(tri.min(axis=0) - 0.5), 0, [w - 1, h - 1]).astype(int)
        hi = np.clip(np.ceil(tri.max(axis=0) + 0.5), 0, [w - 1, h - 1]).astype(int)
        xs, ys = np.meshgrid(np.arange(lo[0], hi[0] + 1) + 0.5, np.arange(lo[1], hi[1] + 1) + 0.5)
        e = []
        for k in range(3):  # edge functions: the same sign for all three inside the triangle
            (x0, y0), (x1, y1) = tri[k], tri[(k + 1) % 3]
            e.append((x1 - x0) * (ys - y0) - (y1 - y0) * (xs - x0))
        inside = (np.all([x >= 0 for x in e], axis=0) | np.all([x <= 0 for x in e], axis=0))
        mask[lo[1]:hi[1] + 1, lo[0]:hi[0] + 1] |= inside
    return mask


# --------------------------------------------------------------------------- layout
def _compose_png(pngs, vertical: bool = False) -> bytes:
    """PNGs side by side (or one under the other, left-aligned), 8 px apart, on white."""
    from PIL import Image

    ims = [Image.open(io.BytesIO(p)).convert("RGB") for p in pngs]
    gap = 8 * (len(ims) - 1)
    if vertical:
        w, h = max(i.width for i in ims), sum(i.height for i in ims) + gap
    else:
        w, h = sum(i.width for i in ims) + gap, max(i.height for i in ims)
    out = Image.new("RGB", (w, h), "white")
    x = 0
    for i in ims:
        out.paste(i, (0, x) if vertical else (x, 0))
        x += (i.height if vertical else i.width) + 8
    buf = io.BytesIO()
    out.save(buf, format="PNG", compress_level=6)
    return buf.getvalue()


def spaces_layout(view, panel: ImagePanel, control_columns, note=None):
    """The world view with the controls (and the status note) beside it, image space below.

    Returns a ``views.Panel`` whose static PNG (what nbconvert, GitHub and an
    unexecuted notebook show) has the world view above the image-space
    pictures. Make it the last expression of the cell.

    Live, nothing is cut at the right edge: the columns of controls wrap under
    each other when the space beside the view holds only one (JupyterLab at
    1280 px with the file browser open), the controls wrap under the view when
    not even one fits (1024 px), and the image-space picture shrinks to the
    output area's width.
    """
    import ipywidgets as W

    from .widgets import Panel

    left = W.VBox([view.image, view.status], layout=W.Layout(flex="0 0 auto"))
    pw = panel.widget
    # never wider than the output area: scaled down (aspect kept) rather than cut at the right
    pw.layout = W.Layout(flex="0 0 auto", width=f"{panel.png_size[0]}px",
                         max_width="calc(100% - 4px)",  # its 2 px margins
                         height="auto", object_fit="contain")
    # Nothing may be cut at the right edge (JupyterLab at 1280 px with the file browser open
    # leaves about 840 px: the view and one column). The columns wrap under each other when
    # the box beside the view is too narrow for both; the whole box wraps under the view when
    # not even one column fits beside it (flex-basis: one column, so it shrinks before it wraps).
    cols = [W.VBox(list(c), layout=W.Layout(width=f"{COLUMN_PX}px", flex="0 0 auto"))
            for c in control_columns]
    right = [W.HBox(cols, layout=W.Layout(flex_flow="row wrap"))]
    right += [note] if note is not None else []
    right_box = W.VBox(right, layout=W.Layout(flex=f"1 1 {COLUMN_PX + 8}px",
                                              min_width=f"{COLUMN_PX + 8}px",
                                              padding="4px 0 0 8px"))
    top = W.HBox([left, right_box], layout=W.Layout(flex_flow="row wrap",
                                                    align_items="flex-start"))
    box = W.VBox([top, pw])

    class _SpacesPanel(Panel):
        def _repr_mimebundle_(self, **kwargs):
            # static fallback: the world view beside the controls' state, the note, image space
            data = super()._repr_mimebundle_(**kwargs)
            import base64

            b64 = lambda b: base64.b64encode(b).decode("ascii")  # noqa: E731
            png = panel.png()
            data["image/png"] = b64(_compose_png([view.image.value, png], vertical=True))
            pw, ph = panel.png_size
            msg = f'<div style="margin:4px 0">{note.value}</div>' if note is not None else ""
            data["text/html"] = (
                f'<div class="gt-static-spaces">{self.static_html()}{msg}'
                f'<img src="data:image/png;base64,{b64(png)}" width="{pw}" height="{ph}" '
                'alt="image space: the package\'s projection beside pyvista\'s render"></div>')
            return data

    out = _SpacesPanel(view, [box], layout=W.Layout(display="flex", flex_flow="column"))
    out._gt_controls = [w for c in control_columns for w in c]
    return out


class SpacesDemo:
    """Notebook 01's live demo in one object (the wiring of FIGURE 7 + image space).

    Builds a :class:`~graphics_transforms.views.Scene` with :class:`WorldActors`
    (the world, the eye and its frame, the frustum, the COI, the picked pixel's
    ray), its :class:`~graphics_transforms.views.LiveView`, an
    :class:`ImagePanel` (the package's picture beside pyvista's, side by side,
    ``scale`` times the image size), the sliders of :func:`spaces_controls` and
    a status note, and connects them. Display it (last expression of a cell)
    to get :func:`spaces_layout`.

    A slider position the controller refuses (near ≥ far, EYE on COI, looking
    along the up hint) changes nothing but the note (:func:`show_note`, not an
    error): the pictures keep the last valid camera.

    Parameters
    ----------
    mesh : pyvista.PolyData
        The object in object space (the controller's vertices and faces).
    rgb : array_like, shape (F, 3)
        Its face colours (:func:`mesh_arrays`).
    controller : SpacesController
    scale : float
        Image-space pictures' screen pixels per image pixel.
    **scene
        Home orbit of the world view (``azimuth, elevation, distance,
        focal_point``, as :class:`~graphics_transforms.views.Scene`).

    Attributes
    ----------
    ctl, scene, world, view, panel, controls, note, layout
        The parts (``note`` is a ``views.StatusLine``; ``layout`` the panel).
    """

    def __init__(self, mesh, rgb, controller: SpacesController, scale: float = 1.5, **scene):
        from .live import LiveView, connect
        from .scene import Scene
        from .widgets import StatusLine

        self.ctl, self._mesh = controller, mesh
        self.scene = Scene(**scene)
        self.world = WorldActors(self.scene, mesh, controller)
        self.view = LiveView(self.scene)
        self.panel = ImagePanel(controller, rgb, CameraRender(mesh, controller), stacked=False,
                                scale=scale)
        self.controls = spaces_controls(controller)
        self.note = StatusLine()
        self._closeups: list = []  # (WorldActors, LiveView) that follow the sliders too
        self.update = connect(self.controls, self._update, self.view)
        self.layout = spaces_layout(self.view, self.panel, control_columns(self.controls),
                                    self.note)

    def _update(self, **values) -> None:  # runs on the kernel's main thread (views.connect)
        if not self.ctl.set(**values):
            show_note(self.note, self.ctl.note)  # nothing else moves: the last valid camera stays
            return
        self.note.info(self.ctl.summary())
        self.world.update()
        self.panel.update()
        for world, view in self._closeups:
            world.update()
            view.refresh()

    def closeup(self, azimuth: float = -90.0, elevation: float = 60.0, distance: float = 10.0,
                focal_point=None):
        """A second world view with its own Scene and camera (the main view is left alone).

        It follows the sliders like the main one. Default ``focal_point``: halfway
        between the eye and the ray's hit (or the COI), so the eye, the ray and
        the hit are in the picture together. Returns the ``LiveView``; display it.
        """
        from .live import LiveView
        from .scene import Scene

        if focal_point is None:
            end = self.ctl.ray["hit_world"]
            end = self.ctl.coi if end is None else end
            focal_point = tuple((self.ctl.eye + end) / 2)
        scene = Scene(azimuth=azimuth, elevation=elevation, distance=distance,
                      focal_point=focal_point)
        world = WorldActors(scene, self._mesh, self.ctl)
        view = LiveView(scene)
        self._closeups.append((world, view))
        return view

    def snapshot(self) -> "Snapshot":
        """The world view, the package's image-space picture and the note as they are now.

        Static: for cells that move the sliders, their output keeps showing what
        that cell did even after later cells move the demo on.
        """
        from PIL import Image

        im = Image.open(io.BytesIO(self.panel.png()))
        cw, ch = self.panel._cell_px  # the first picture only (the package's projection)
        buf = io.BytesIO()
        im.crop((0, 0, min(cw, im.width), min(ch, im.height))).save(buf, format="PNG")
        return Snapshot(_compose_png([self.view.image.value, buf.getvalue()]), self.note.message,
                        self.note.value)

    def _repr_mimebundle_(self, **kwargs):
        return self.layout._repr_mimebundle_(**kwargs)

    def __repr__(self) -> str:
        return self.layout.text()


class Snapshot:
    """A PNG with the status line under it; ``text/plain`` is the status message."""

    def __init__(self, png: bytes, message: str, message_html: str = ""):
        self.png, self.message = png, message
        self.message_html = message_html or f"<span>{message}</span>"

    def _repr_mimebundle_(self, **kwargs):
        import base64

        b64 = base64.b64encode(self.png).decode("ascii")
        html = (f'<div><img src="data:image/png;base64,{b64}" style="max-width:100%"/>'
                f'<div class="gt-snapshot-note" style="font-size:13px">{self.message_html}</div></div>')
        return {"text/html": html, "image/png": b64, "text/plain": repr(self)}

    def __repr__(self) -> str:
        return f"[snapshot of the demo: {self.message}]"


# --------------------------------------------------------------------------- FIGURE 8
class Picture:
    """A matplotlib figure that a notebook displays as a PNG with a fixed text caption."""

    def __init__(self, figure, caption: str):
        self.figure, self.caption = figure, caption

    def _repr_png_(self) -> bytes:
        from .scene import encode_png

        self.figure.canvas.draw()
        return encode_png(np.asarray(self.figure.canvas.buffer_rgba())[..., :3].copy(), 6)

    def __repr__(self) -> str:
        return f"[{self.caption}]"


def pipeline_diagram(trace: dict | None = None, digits: int = 2) -> Picture:
    """FIGURE 8 drawn: the spaces as boxes and the matrices between them.

    With a ``trace`` (from :meth:`SpacesController.trace`) each box also shows the
    point's coordinates in that space. The lower arrows are FIGURE 9's way
    back (inverse matrices) used by ray casting.

    Returns
    -------
    Picture
        Displays as a PNG; its ``figure`` is the matplotlib figure.
    """
    fig = _new_figure(10.5, 3.0, 100)
    ax = fig.add_axes([0, 0, 1, 1])
    ax.set_xlim(0, 10.5)
    ax.set_ylim(0, 2.9)
    ax.axis("off")
    boxes = [("object space", "object"), ("world space", "world"), ("eye space", "eye"),
             ("clip space", "clip"), ("NDC", "ndc"), ("image space\n(pixels)", "pixel")]
    arrows = ["model M\n(FIGURE 7)", "view V\n(EQ 1 frame)", "projection Proj", "÷ w\n(divide)",
              "viewport"]
    back = ["M⁻¹", "V⁻¹", "Proj⁻¹", "", "viewport⁻¹"]
    xs = np.arange(len(boxes)) * 1.75 + 0.15
    bw, bh, y0 = 1.45, 1.25, 1.25
    for x, (label, key) in zip(xs, boxes):
        ax.add_patch(_box(x, y0, bw, bh))
        ax.text(x + bw / 2, y0 + bh - 0.2, label, ha="center", va="top", fontsize=9, weight="bold")
        if trace is not None:
            v = np.asarray(trace[key], dtype=float)
            txt = "\n".join(f"{c} = {0.0 if abs(x_) < 0.5 * 10**-digits else x_:.{digits}f}"
                            for c, x_ in zip("xyzw", v))
            ax.text(x + bw / 2, y0 + 0.08, txt, ha="center", va="bottom", fontsize=7.5,
                    family="monospace")
    for i, (lab, blab) in enumerate(zip(arrows, back)):
        x1, x2 = xs[i] + bw, xs[i + 1]
        ax.annotate("", (x2, y0 + 0.85), (x1, y0 + 0.85),
                    arrowprops=dict(arrowstyle="->", lw=1.4, color="#1f4e9a"))
        ax.text((x1 + x2) / 2, y0 + bh + 0.08, lab, ha="center", va="bottom", fontsize=7.5,
                color="#1f4e9a")
        if blab:
            ax.annotate("", (x1, y0 - 0.25), (x2, y0 - 0.25),
                        arrowprops=dict(arrowstyle="->", lw=1.2, color="#b00020", ls="--"))
            ax.text((x1 + x2) / 2, y0 - 0.35, blab, ha="center", va="top", fontsize=8,
                    color="#b00020")
    ax.text(0.15, 0.42, "FIGURE 8 (blue): a vertex on its way to the screen.", fontsize=8.5,
            color="#1f4e9a")
    ax.text(0.15, 0.12, "FIGURE 9 (red, dashed): a ray through a pixel carried back with the "
            "inverses (the divide has no inverse: a pixel is a whole line of points, a ray).",
            fontsize=8.5, color="#b00020")
    cap = "FIGURE 8: the display pipeline" + (" with one vertex traced" if trace else "")
    return Picture(fig, cap)


def _box(x, y, w, h):
    from matplotlib.patches import FancyBboxPatch

    return FancyBboxPatch((x, y), w, h, boxstyle="round,pad=0.02,rounding_size=0.08",
                          fc="#eef3fb", ec="#1f4e9a", lw=1.2)


# --------------------------------------------------------------------------- FIGURE 9, every pixel
def ray_cast_depth(ctl: SpacesController, scale: float = 1.0) -> np.ndarray:
    """Cast one ray through every pixel centre (FIGURE 9 for a whole image).

    Each ray is built in eye space (:func:`~graphics_transforms.pipeline.ray_from_pixel`),
    carried to object space with ``M⁻¹ V⁻¹`` in one matrix, and intersected with
    the mesh there.

    Parameters
    ----------
    ctl : SpacesController
        The camera and the object.
    scale : float
        Image resolution relative to ``ctl.size`` (0.5: half the pixels each way).

    Returns
    -------
    t : ndarray, shape (h, w)
        Ray parameter of the hit (the distance from the eye for a rigid model
        matrix); ``inf`` where the ray misses.
    """
    if not (np.isfinite(scale) and 0 < scale <= 4):
        raise ValueError(f"expected 0 < scale <= 4, got {scale!r}")
    w, h = (max(1, int(round(n * scale))) for n in ctl.size)
    ys, xs = np.mgrid[0:h, 0:w] + 0.5  # pixel centres
    o, d = _pl.ray_from_pixel(xs, ys, ctl.proj, _pl.viewport_matrix(w, h))
    o, d = _pl.ray_to_space(ctl.model_inv @ ctl.camera_to_world, o, d)  # eye -> object
    return _pl.ray_mesh_intersect(o, d, ctl.vertices, ctl.faces).t


def depth_picture(t: np.ndarray, size=None) -> Picture:
    """The result of :func:`ray_cast_depth` as an image: colour = distance, white = miss."""
    h, w = t.shape
    W_, H_ = size if size is not None else (w, h)
    fig = _new_figure(5.0, 5.0 * H_ / W_ * 0.82 + 0.5, 80)
    ax = fig.add_axes([0.08, 0.1, 0.72, 0.8])
    masked = np.ma.masked_invalid(np.where(np.isfinite(t), t, np.nan))
    im = ax.imshow(masked, extent=(0, W_, H_, 0), cmap="viridis", interpolation="nearest")
    ax.set_facecolor("white")
    ax.grid(False)
    ax.set_title(f"ray casting: one ray per pixel ({w}x{h} rays)", fontsize=9)
    ax.tick_params(labelsize=7)
    cax = fig.add_axes([0.83, 0.1, 0.03, 0.8])
    cb = fig.colorbar(im, cax=cax)
    cb.set_label("distance from the eye", fontsize=8)
    cb.ax.tick_params(labelsize=7)
    return Picture(fig, f"ray-cast depth image, {w}x{h} rays")


