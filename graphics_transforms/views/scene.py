"""A pyvista scene with named actors that 4x4 matrices move in place."""

from __future__ import annotations

import struct
import threading
import zlib

import numpy as np

from ._env import default_size, ensure_setup

__all__ = ["Scene", "check_matrix", "encode_png", "moved_corners"]


def check_matrix(M, name: str = "matrix") -> np.ndarray:
    """A finite float 4x4 array (a 3x3 one is embedded as the rotation block)."""
    try:
        a = np.asarray(M, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"expected {name} as a 4x4 array of numbers, got {type(M).__name__}") from exc
    if a.shape == (3, 3):
        b = np.eye(4)
        b[:3, :3] = a
        a = b
    if a.shape != (4, 4):
        raise ValueError(f"expected {name} of shape (4, 4), got {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"expected finite values in {name}, got {a[~np.isfinite(a)][0]} "
                         "(no NaN or inf may reach the scene)")
    return a


def _chunk(kind: bytes, data: bytes) -> bytes:
    return (struct.pack(">I", len(data)) + kind + data
            + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))


def encode_png(img: np.ndarray, compress_level: int = 1) -> bytes:
    """PNG bytes of an ``(h, w, 3|4)`` uint8 image.

    A minimal encoder (filter type 0 on every row, zlib level 1): the views'
    frames are mostly flat background, which zlib compresses well without PNG
    row filters. Measured here at 480x360: about 1 ms and 14 KB, against
    7-10 ms for Pillow at ``compress_level=1`` (same size) and about 20 ms for
    vtkPNGWriter writing to memory.
    """
    a = np.asarray(img)
    if a.dtype != np.uint8 or a.ndim != 3 or a.shape[2] not in (3, 4):
        raise ValueError(f"expected an (h, w, 3|4) uint8 image, got {a.dtype} {a.shape}")
    h, w, c = a.shape
    rows = np.empty((h, 1 + w * c), dtype=np.uint8)
    rows[:, 0] = 0  # filter type None
    rows[:, 1:] = a.reshape(h, w * c)
    ihdr = struct.pack(">IIBBBBB", w, h, 8, 2 if c == 3 else 6, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + _chunk(b"IHDR", ihdr)
            + _chunk(b"IDAT", zlib.compress(rows.tobytes(), compress_level))
            + _chunk(b"IEND", b""))


def moved_corners(mesh, matrices) -> np.ndarray:
    """The 8 corners of ``mesh``'s bounding box under each 4x4 matrix, shape ``(8 * k, 3)``.

    For :meth:`Scene.fit_to`: pass the matrices at the sliders' extremes.
    """
    b = np.asarray(mesh.bounds, dtype=float)
    c = np.array([[x, y, z, 1.0] for x in b[0:2] for y in b[2:4] for z in b[4:6]])
    out = [(c @ check_matrix(M).T)[:, :3] for M in matrices]
    if not out:
        raise ValueError("expected at least one matrix")
    return np.vstack(out)


class Scene:
    """One off-screen ``pyvista.Plotter`` and its named actors.

    Parameters
    ----------
    size : (int, int), optional
        Window (frame) size in pixels; default the size given to :func:`setup`.
    azimuth, elevation : float
        Initial orbit of the camera about the focal point, degrees
        (azimuth about world +y, 0 = camera on +z; elevation above the xz plane).
    distance : float, optional
        Camera distance; default fits every actor's bounds at the first render.
    focal_point : array_like, shape (3,), or "auto"
        The point the camera orbits (default the origin); ``"auto"``: the
        centre of the bounding box of the scene at the first render.

    Notes
    -----
    Meshes are added once (``add_mesh(..., name=...)``); each frame only
    changes ``actor.user_matrix`` (:meth:`set_matrix`), pyvista's pattern for
    fast updates. The camera up vector is world +y.
    """

    def __init__(self, size=None, azimuth: float = -35.0, elevation: float = 25.0,
                 distance: float | None = None, focal_point=(0.0, 0.0, 0.0)):
        ensure_setup()
        import pyvista as pv

        self.size = tuple(int(v) for v in (size or default_size()))
        self.plotter = pv.Plotter(off_screen=True, window_size=list(self.size))
        self.actors: dict[str, object] = {}
        self.matrices: dict[str, np.ndarray] = {}
        self.meshes: dict[str, object] = {}
        self._labels: dict[str, list] = {}
        self.thread = threading.get_ident()  # the thread that owns the GL context
        self.home = dict(azimuth=float(azimuth), elevation=float(elevation),
                         distance=None if distance is None else float(distance),
                         focal_point=None if isinstance(focal_point, str) and focal_point == "auto"
                         else np.asarray(focal_point, dtype=float))
        self._orbit = dict(self.home)
        self._lock = threading.RLock()
        self.frames = 0
        self._corner = None  # (renderer, actors) of a corner triad, see add_world_axes

    # -- actors -----------------------------------------------------------
    def add_mesh(self, mesh, name: str, matrix=None, color=None, **kwargs):
        """Add (or replace) the actor ``name``; returns the actor.

        A mesh with a cell array ``"rgb"`` (all of :mod:`.models`) is drawn in
        those colours unless ``color`` is given. Extra keywords go to
        ``pyvista.Plotter.add_mesh``.
        """
        if not isinstance(name, str) or not name:
            raise ValueError(f"expected a non-empty actor name, got {name!r}")
        opts = dict(smooth_shading=True, show_scalar_bar=False, reset_camera=False)
        if color is None and "rgb" in mesh.cell_data and "scalars" not in kwargs:
            opts.update(scalars="rgb", rgb=True, preference="cell")
        elif color is not None:
            opts["color"] = color
        if getattr(mesh, "n_lines", 0) and getattr(mesh, "n_cells", 0) == mesh.n_lines:
            opts.update(line_width=2, smooth_shading=False)  # a wireframe model
        opts.update(kwargs)
        with self._lock:
            if name in self.actors:
                self._remove_labels(name)
            actor = self.plotter.add_mesh(mesh, name=name, **opts)
            self.actors[name] = actor
            self.meshes[name] = mesh
            self._add_labels(name, mesh)
            self.set_matrix(name, np.eye(4) if matrix is None else matrix)
        return actor

    def _add_labels(self, name, mesh) -> None:
        fd = mesh.field_data
        if "label_text" not in fd:
            return
        import vtk

        texts = [str(t) for t in fd["label_text"]]
        pos = np.asarray(fd["label_pos"], dtype=float).reshape(-1, 3)
        rgb = np.asarray(fd["label_rgb"], dtype=float).reshape(-1, 3) / 255.0
        made = []
        for text, p, c in zip(texts, pos, rgb):
            a = vtk.vtkBillboardTextActor3D()
            a.SetInput(text)
            tp = a.GetTextProperty()
            tp.SetFontSize(max(12, int(round(self.size[1] / 17))))
            tp.SetColor(*c)
            tp.BoldOn()
            tp.SetJustificationToCentered()
            tp.SetVerticalJustificationToCentered()
            self.plotter.renderer.AddActor(a)
            made.append((a, p))
        self._labels[name] = made

    def _place_labels(self, name, M) -> None:
        for a, p in self._labels.get(name, ()):
            a.SetPosition(*(M[:3, :3] @ p + M[:3, 3]))

    def _remove_labels(self, name) -> None:
        for a, _ in self._labels.pop(name, ()):
            self.plotter.renderer.RemoveActor(a)

    def add_meshes(self, meshes: dict, prefix: str = "", **kwargs) -> dict:
        """Add every ``{name: mesh}`` of a dict (e.g. ``models.gimbal_rings()``)."""
        return {k: self.add_mesh(m, name=prefix + k, **kwargs) for k, m in meshes.items()}

    def _actor(self, name):
        try:
            return self.actors[name]
        except KeyError:
            raise ValueError(f"expected an actor name among {sorted(self.actors)}, got {name!r}") from None

    def set_matrix(self, name: str, M) -> None:
        """Place actor ``name`` with the 4x4 matrix ``M`` (object -> world, ``P' = M P``).

        Raises ``ValueError`` for a wrong shape or any NaN / inf: nothing
        non-finite reaches VTK.
        """
        actor = self._actor(name)
        a = check_matrix(M, f"the matrix for {name!r}")
        with self._lock:
            actor.user_matrix = a
            self.matrices[name] = a
            self._place_labels(name, a)

    def matrix(self, name: str) -> np.ndarray:
        """The matrix actor ``name`` currently has (read back from VTK)."""
        return np.array(self._actor(name).user_matrix, dtype=float)

    def set_visible(self, name: str, visible: bool = True) -> None:
        self._actor(name).SetVisibility(bool(visible))
        for a, _ in self._labels.get(name, ()):
            a.SetVisibility(bool(visible))

    def remove(self, name: str) -> None:
        actor = self._actor(name)
        with self._lock:
            self.plotter.remove_actor(actor)
            self._remove_labels(name)
            del self.actors[name]
            self.meshes.pop(name, None)
            self.matrices.pop(name, None)

    # -- world axes ---------------------------------------------------------
    def add_world_axes(self, style: str = "corner", scale: float | None = None,
                       labels: bool = True, name: str = "world", size: float = 0.3):
        """Draw the world x/y/z triad so it does not hide the model.

        Parameters
        ----------
        style : "corner" or "origin"
            ``"corner"``: a small triad in the bottom-left corner of the frame,
            drawn over the scene in its own viewport; it turns with the camera
            (mouse orbit) and shows the world axes' directions, never covering
            a model. ``"origin"``: a thin triad at the world origin (hairline
            shafts, :func:`models.axes_triad` ``thin=True``), long enough that
            its tips and labels sit outside every actor already added.
        scale : float, optional
            ``"origin"`` only: arrow length; default 1.25 × the radius of the
            actors added so far (at least 1).
        labels : bool
            Letters x, y, z beyond the tips.
        name : str
            ``"origin"`` only: the actor's name.
        size : float
            ``"corner"`` only: the corner viewport's height as a fraction of the
            frame (0.1 to 0.5).

        Returns the actor (``"origin"``) or the corner renderer (``"corner"``).
        """
        from . import models

        if style == "origin":
            if scale is None:
                pts = self._visible_points()
                scale = max(1.0, 1.25 * float(np.linalg.norm(pts, axis=1).max()))
            return self.add_mesh(models.axes_triad(float(scale), labels=labels, thin=True,
                                                   label_offset=1.12), name=name)
        if style != "corner":
            raise ValueError(f"expected style 'corner' or 'origin', got {style!r}")
        size = float(size)
        if not (0.1 <= size <= 0.5):
            raise ValueError(f"expected 0.1 <= size <= 0.5, got {size!r}")
        import vtk

        with self._lock:
            self.remove_corner_axes()
            w, h = self.size
            ren = vtk.vtkRenderer()
            ren.SetViewport(0.0, 0.0, size * h / w, size)
            ren.SetLayer(1)
            ren.InteractiveOff()
            win = self.plotter.render_window
            win.SetNumberOfLayers(max(2, win.GetNumberOfLayers()))
            win.AddRenderer(ren)
            mesh = models._merge([models.arrow((0, 0, 0), np.eye(3)[i], key, scale=1.0,
                                               shaft_radius=0.045, tip_radius=0.11,
                                               tip_length=0.25)
                                  for i, key in enumerate("xyz")])
            mapper = vtk.vtkPolyDataMapper()
            mapper.SetInputData(mesh)
            mapper.SetScalarModeToUseCellFieldData()
            mapper.SelectColorArray("rgb")
            mapper.SetColorModeToDirectScalars()
            mapper.ScalarVisibilityOn()
            actor = vtk.vtkActor()
            actor.SetMapper(mapper)
            ren.AddActor(actor)
            made = [actor]
            if labels:
                for i, key in enumerate("xyz"):
                    t = vtk.vtkBillboardTextActor3D()
                    t.SetInput(key)
                    p = np.zeros(3)
                    p[i] = 1.32
                    t.SetPosition(*p)
                    tp = t.GetTextProperty()
                    tp.SetFontSize(max(11, int(round(h * size / 6.5))))
                    tp.SetColor(*(np.array(models.COLORS[key]) / 255.0))
                    tp.BoldOn()
                    tp.SetJustificationToCentered()
                    tp.SetVerticalJustificationToCentered()
                    ren.AddActor(t)
                    made.append(t)
            self._corner = (ren, made)
        return ren

    def remove_corner_axes(self) -> None:
        """Remove the corner triad of :meth:`add_world_axes` (if any)."""
        if self._corner is not None:
            ren, _ = self._corner
            self.plotter.render_window.RemoveRenderer(ren)
            self._corner = None

    def _apply_corner_camera(self, direction) -> None:
        if self._corner is None:
            return
        ren, _ = self._corner
        cam = ren.GetActiveCamera()
        cam.SetFocalPoint(0.0, 0.0, 0.0)
        cam.SetPosition(*(5.6 * direction))
        cam.SetViewUp(0.0, 1.0, 0.0)
        cam.SetViewAngle(30.0)
        ren.ResetCameraClippingRange()

    # -- camera -----------------------------------------------------------
    def _visible_points(self) -> np.ndarray:
        chunks = []
        for name, mesh in self.meshes.items():
            if not self.actors[name].GetVisibility() or mesh.n_points == 0:
                continue
            M = self.matrices.get(name, np.eye(4))
            pts = np.asarray(mesh.points, dtype=float)
            if "label_pos" in mesh.field_data:  # leave room for the labels
                lp = np.asarray(mesh.field_data["label_pos"], dtype=float).reshape(-1, 3)
                pts = np.vstack([pts, lp * 1.08])
            chunks.append(pts @ M[:3, :3].T + M[:3, 3])
        return np.vstack(chunks) if chunks else np.zeros((1, 3))

    def _fit_distance(self) -> float:
        """Distance at which a sphere about the focal point holding every
        visible point (under its current matrix) fills the view."""
        pts = self._visible_points()
        if self._orbit["focal_point"] is None:  # "auto": centre of the bounding box
            f = 0.5 * (pts.min(axis=0) + pts.max(axis=0))
            self._orbit["focal_point"] = self.home["focal_point"] = f
        f = self._orbit["focal_point"]
        radius = float(np.linalg.norm(pts - f, axis=1).max())
        if not np.isfinite(radius) or radius <= 0:
            radius = 3.0
        view_angle = np.radians(self.plotter.camera.view_angle)
        return max(radius, 0.5) / np.sin(view_angle / 2) * 1.0

    def fit_to(self, points=(), include_actors: bool = True, margin: float = 1.05) -> float:
        """Set the home camera distance so ``points`` (world, shape ``(N, 3)``) stay in view.

        For sliders that move a model: pass the model's points (or bounding-box
        corners) moved to the slider ranges' ends, e.g. ``scene.fit_to(
        views.scene.moved_corners(mesh, [translate(4, 0, 0), translate(-4, 0, 0)]))``,
        so nothing is cut off at the ends. With ``include_actors`` the actors'
        current points count too. Returns the distance (also the new home).
        """
        pts = np.asarray(points, dtype=float).reshape(-1, 3) if len(points) else np.zeros((0, 3))
        if not np.all(np.isfinite(pts)):
            raise ValueError("expected finite points to fit the camera to")
        if include_actors:
            pts = np.vstack([pts, self._visible_points()])
        if len(pts) == 0:
            raise ValueError("expected points to fit the camera to, got none")
        f = self._orbit["focal_point"]
        if f is None:
            f = 0.5 * (pts.min(axis=0) + pts.max(axis=0))
            self._orbit["focal_point"] = self.home["focal_point"] = f
        radius = max(float(np.linalg.norm(pts - f, axis=1).max()), 0.5)
        w, h = self.size
        half_v = np.radians(self.plotter.camera.view_angle) / 2
        half = min(half_v, np.arctan(np.tan(half_v) * w / h))  # the narrower side
        d = float(margin) * radius / np.sin(half)
        self._orbit["distance"] = self.home["distance"] = d
        return d

    def orbit(self, azimuth: float | None = None, elevation: float | None = None,
              distance: float | None = None, d_azimuth: float = 0.0, d_elevation: float = 0.0,
              zoom: float = 1.0) -> None:
        """Set or change the camera orbit (degrees); elevation is clamped to +-89."""
        o = self._orbit
        vals = [v for v in (azimuth, elevation, distance, d_azimuth, d_elevation, zoom) if v is not None]
        if not all(np.isfinite(float(v)) for v in vals):
            raise ValueError(f"expected finite camera values, got {vals}")
        if azimuth is not None:
            o["azimuth"] = float(azimuth)
        if elevation is not None:
            o["elevation"] = float(elevation)
        if distance is not None:
            o["distance"] = float(distance)
        o["azimuth"] = (o["azimuth"] + float(d_azimuth) + 180.0) % 360.0 - 180.0
        o["elevation"] = float(np.clip(o["elevation"] + float(d_elevation), -89.0, 89.0))
        if zoom != 1.0:
            if o["distance"] is None:
                o["distance"] = self._fit_distance()
            o["distance"] = float(np.clip(o["distance"] / float(zoom), 0.5, 500.0))

    def reset_camera(self) -> None:
        """Back to the home orbit given at construction."""
        self._orbit = dict(self.home)

    def _apply_camera(self) -> None:
        o = self._orbit
        if o["focal_point"] is None:
            d = self._fit_distance()  # also fixes the automatic focal point
            if o["distance"] is None:
                o["distance"] = self.home["distance"] = d
        if o["distance"] is None:
            o["distance"] = self.home["distance"] = self._fit_distance()
        az, el = np.radians(o["azimuth"]), np.radians(o["elevation"])
        f = o["focal_point"]
        offset = o["distance"] * np.array([np.sin(az) * np.cos(el), np.sin(el), np.cos(az) * np.cos(el)])
        cam = self.plotter.camera
        cam.focal_point = tuple(f)
        cam.position = tuple(f + offset)
        cam.up = (0.0, 1.0, 0.0)
        self.plotter.renderer.ResetCameraClippingRange()
        self._apply_corner_camera(offset / np.linalg.norm(offset))

    @property
    def camera_state(self) -> dict:
        o = self._orbit
        return {"azimuth": o["azimuth"], "elevation": o["elevation"], "distance": o["distance"]}

    # -- frames -----------------------------------------------------------
    def frame(self) -> np.ndarray:
        """Render now and return the image, shape ``(h, w, 3)`` uint8.

        Must run on the thread that created the scene (VTK's EGL window renders
        correctly only there; see the black-view trap in the package docstring).
        """
        if threading.get_ident() != self.thread:
            raise RuntimeError(
                "Scene.frame() called from another thread; VTK renders only on the "
                "thread that created the scene (use LiveView, which hands renders "
                "to the main thread)")
        with self._lock:
            self._apply_camera()
            # screenshot() renders only the very first time; render explicitly
            if not self.plotter._first_time:
                self.plotter.render_window.Render()
            img = self.plotter.screenshot(return_img=True)
            self.frames += 1
        return img

    def render(self) -> bytes:
        """Render now and return the frame as PNG bytes."""
        return encode_png(self.frame())

    def close(self) -> None:
        self.plotter.close()
