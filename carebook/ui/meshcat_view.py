"""meshcat 3D views of the simulated home (the one module of 3D viewer helpers).

:class:`HomeView` mirrors every pybullet body of a :class:`~carebook.home.Home` —
walls, furniture, the robot's links, the person — as meshcat primitives, and keeps
their transforms in step with :meth:`HomeView.update`.  Two back ends:

* **static** (default): no server.  Commands are kept in a scene tree in this process
  and :meth:`HomeView.static_html` packs them with meshcat's viewer script into one
  self-contained HTML page — for notebooks under test, reports and
  ``carebook home --html out/home.html``;
* **live** (``live=True``): a ``meshcat.Visualizer`` with its zmq/websocket server
  subprocess, shown in JupyterLab with :meth:`HomeView.jupyter_cell`.

:class:`EpisodeRecorder` samples body poses while the home runs and turns them into a
meshcat animation (played back in the static page too).  Camera presets: ``"top"``,
``"overview"``, ``"closeup"`` and ``"robot_eye"``.
"""

from __future__ import annotations

import base64
import contextlib
import importlib.util
import io
import warnings
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

with warnings.catch_warnings():  # meshcat imports pyzmq's deprecated eventloop module
    warnings.filterwarnings("ignore", message=r"zmq\.eventloop\.ioloop is deprecated",
                            category=DeprecationWarning)
    import meshcat
    import meshcat.geometry as g
    import meshcat.transformations as tf
    from meshcat.animation import Animation

import umsgpack

from carebook.atomic import write_text
from carebook.home.visuals import VisualShape, landmarks, link_frame, visual_shapes
from carebook.ui.playback import (
    FRAME_RATE,
    PlaybackTimeline,
    playback_bar,
    playback_timeline,
)
from carebook.ui.scene_labels import draw_labels
from carebook.ui.view_framing import (
    ASPECT,
    CameraPose,
    frame_close,
    frame_from_above,
    frame_house,
)

if TYPE_CHECKING:
    from carebook.home import Home

STATIC = ("floor", "wall-", "floor-")  # body-name prefixes that never move
PRESETS = ("top", "overview", "closeup", "robot_eye")
VIEWER_FOV = 75.0  # [deg] vertical field of view of meshcat's default camera


class StaticWindow:
    """A stand-in for meshcat's server window that keeps the scene in this process.

    Mirrors the server's scene tree (``set_object`` replaces an object and its
    properties, ``delete`` drops a subtree) so :meth:`get_scene` returns the same
    self-contained HTML that ``Visualizer.static_html()`` would.
    """

    def __init__(self) -> None:
        self.nodes: dict[str, dict] = {}
        self.animation: bytes | None = None
        self.playback: PlaybackTimeline | None = None  # the control under an animation

    def send(self, command: object) -> None:
        """Apply one meshcat command (``SetObject``, ``SetTransform``, ...) to the tree."""
        data = command.lower()
        kind, path = data["type"], data.get("path", "")
        packed = umsgpack.packb(data)
        if kind == "set_animation":
            self.animation = packed
            return
        if kind == "delete":
            for key in [k for k in self.nodes if k == path or k.startswith(path + "/")]:
                del self.nodes[key]
            return
        node = self.nodes.setdefault(path, {"object": None, "transform": None, "props": {}})
        if kind == "set_object":
            node["object"], node["props"] = packed, {}
        elif kind == "set_transform":
            node["transform"] = packed
        elif kind == "set_property":  # the latest value of each property
            node["props"].pop(data["property"], None)
            node["props"][data["property"]] = packed

    def commands(self) -> list[bytes]:
        """The packed commands that rebuild the scene, parents before children."""
        commands = []
        for path in sorted(self.nodes, key=lambda p: p.count("/")):
            node = self.nodes[path]
            commands += [node["object"]] if node["object"] else []
            commands += list(node["props"].values())
            commands += [node["transform"]] if node["transform"] else []
        if self.animation is not None:
            commands.append(self.animation)
        return commands

    def get_scene(self) -> str:
        """One self-contained HTML page: meshcat's viewer script and the scene.

        The commands are decoded and applied synchronously, in order, while the page
        loads; the page then logs ``carebook: scene loaded (N commands)`` to the
        browser console.
        """
        commands = self.commands()
        script = Path(importlib.util.find_spec("meshcat").submodule_search_locations[0],
                      "viewer", "dist", "main.min.js").read_text(encoding="utf-8")
        blobs = ",\n".join('"data:application/octet-binary;base64,'
                            + base64.b64encode(c).decode() + '"' for c in commands)
        return ("<!DOCTYPE html>\n<html><head><meta charset=utf-8><title>carebook home</title>"
                "<style>body{margin:0}#meshcat-pane{width:100vw;height:100vh;overflow:hidden}"
                "</style></head><body><div id=\"meshcat-pane\"></div>\n<script>" + script
                + "</script>\n<script>\nvar viewer = new MeshCat.Viewer("
                "document.getElementById(\"meshcat-pane\"));\nvar commands = [\n" + blobs
                + "];\nfor (const uri of commands) {\n"
                "  const text = atob(uri.slice(uri.indexOf(\",\") + 1));\n"
                "  const bytes = new Uint8Array(text.length);\n"
                "  for (let i = 0; i < text.length; i++) bytes[i] = text.charCodeAt(i);\n"
                "  viewer.handle_command_bytearray(bytes);\n}\n"
                "console.log(\"carebook: scene loaded (\" + commands.length + \" commands)\");\n"
                "</script>\n"
                + (playback_bar(self.playback) if self.playback and self.animation else "")
                + "</body></html>\n")

    def close(self) -> None:
        self.nodes.clear()


def _matrix(pos: tuple, quat: tuple) -> np.ndarray:
    x, y, z, w = quat
    m = tf.quaternion_matrix([w, x, y, z])
    m[:3, 3] = pos
    return m


def _color(rgba: tuple) -> int:
    r, gg, b = (round(255 * max(0.0, min(1.0, c))) for c in rgba[:3])
    return (r << 16) | (gg << 8) | b


class HomeView:
    """A meshcat scene mirroring one home's pybullet bodies.

    Parameters
    ----------
    home
        The home to show.
    live
        Start a meshcat server (for JupyterLab); otherwise build a static scene.
    camera
        The preset the view opens on (:meth:`set_camera`): the overview by default.
    """

    def __init__(self, home: Home, live: bool = False, labels: bool = True,
                 camera: str = "overview") -> None:
        self.home = home
        self.window = None if live else StaticWindow()
        with contextlib.redirect_stdout(io.StringIO()):  # the server's URL: in the cell
            self.vis = meshcat.Visualizer(window=self.window)
        self.root = self.vis["home"]
        self.labels = labels
        self._links: dict[str, list[tuple[str, int, str]]] = {}  # body -> (name, link, path)
        self.recording: EpisodeRecorder | None = None  # the last finished recording
        self.build()
        self.preset = "overview"
        self.camera: CameraPose | None = None
        self.set_camera(camera)  # a view opens framed on the house and the robot

    # -- scene ------------------------------------------------------------------------
    def build(self) -> None:
        """(Re)create every body's geometry and place it."""
        self.root.delete()
        for name in self.home.bodies:
            links: list[tuple[str, int, str]] = []
            count: dict[int, int] = {}
            for shape in visual_shapes(self.home, name):
                path = f"{name}/{shape.link}"
                if shape.link not in count:
                    links.append((name, shape.link, path))
                count[shape.link] = count.get(shape.link, 0) + 1
                self._add_shape(self.root[path][f"shape{count[shape.link]}"], shape)
            self._links[name] = links
        self.update(everything=True)

    def _add_shape(self, node: object, shape: VisualShape) -> None:
        rgba = shape.rgba
        material = g.MeshLambertMaterial(color=_color(rgba), opacity=float(rgba[3]),
                                         transparent=rgba[3] < 1.0)
        local = _matrix(shape.position, shape.orientation)
        upright = tf.rotation_matrix(np.pi / 2, [1, 0, 0])  # meshcat cylinders run along y
        if shape.geometry == "box":
            node.set_object(g.Box(list(shape.size)), material)
            node.set_transform(local)
        elif shape.geometry == "sphere":
            node.set_object(g.Sphere(shape.size[0]), material)
            node.set_transform(local)
        elif shape.geometry in ("cylinder", "capsule"):
            length, radius = shape.size
            node["shaft"].set_object(g.Cylinder(length, radius), material)
            node["shaft"].set_transform(upright)
            if shape.geometry == "capsule":
                for end, z in (("top", length / 2), ("bottom", -length / 2)):
                    node[end].set_object(g.Sphere(radius), material)
                    node[end].set_transform(tf.translation_matrix([0, 0, z]))
            node.set_transform(local)

    def update(self, everything: bool = False) -> None:
        """Copy the current pose of every moving body (all bodies if ``everything``)."""
        for name, links in self._links.items():
            if not everything and name.startswith(STATIC):
                continue
            for body, link, path in links:
                self.root[path].set_transform(_matrix(*self._frame(body, link)))

    def _frame(self, body: str, link: int) -> tuple[tuple, tuple]:
        """World pose of the frame a link's visual shapes are given in (its URDF frame)."""
        return link_frame(self.home, body, link)

    def moving_paths(self) -> list[tuple[str, int, str]]:
        return [entry for name, links in self._links.items() if not name.startswith(STATIC)
                for entry in links]

    # -- camera -------------------------------------------------------------------------
    def set_camera(self, preset: str = "overview", focus: Sequence[Sequence[float]] | None = None,
                   aspect: float = ASPECT) -> CameraPose:
        """Point the viewer's camera: ``"top"``, ``"overview"``, ``"closeup"``, ``"robot_eye"``.

        Parameters
        ----------
        preset
            ``"top"``: straight down on the whole house, centred, world +y up the
            screen; ``"overview"``: an oblique view of the whole house, from the
            direction (south-west first) in which the ``focus`` points are not behind a
            wall (:func:`carebook.ui.view_framing.frame_house`); ``"closeup"``: near the
            ``focus`` points (by default the robot's hand), from a direction in which no
            wall hides them (:func:`~carebook.ui.view_framing.frame_close`); ``"robot_eye"``: from
            the robot's RGB-D camera, with its field of view.
        focus
            World points ``(x, y, z)`` [m] the overview must show; by default the
            robot and the person.  :meth:`EpisodeRecorder.finish` passes the robot's path.
        aspect
            Width / height of the pane the view is shown in.

        Returns
        -------
        CameraPose
            Target (the point the mouse orbits about: the house's centre for ``top``
            and ``overview``), eye and field of view; the labels face this eye.

        Notes
        -----
        meshcat's viewer orbits (``OrbitControls``) about the *world origin* of the
        three.js scene and turns the camera towards it on every frame, whatever
        transform ``/Cameras/default`` has.  So instead of moving the camera's frame,
        the preset shifts the scene (``/meshcat``, the grid and axes with it) so that the
        point looked at lies at the viewer's origin, and places the camera relative to
        it.  Bodies keep their world poses below ``/meshcat``.
        """
        camera = self._camera_preset(preset, focus, aspect)
        self.preset, self.camera = preset, camera
        shift = tf.translation_matrix(-camera.target)
        self.vis.set_transform(shift)  # this view's root, "/meshcat"
        for helper in ("/Grid", "/Axes"):  # the floor grid and the world axes stay put
            self.vis[helper].set_transform(shift)
        self.vis["/Cameras/default"].set_transform(np.eye(4))
        eye_camera = self.vis["/Cameras/default/rotated/<object>"]
        eye_camera.set_property("fov", float(camera.fov))
        # the camera object lives in a y-up frame: world (x, y, z) -> (x, z, -y)
        offset = camera.offset
        eye_camera.set_property("position",
                                [float(offset[0]), float(offset[2]), float(-offset[1])])
        if self.labels:
            draw_labels(self.vis["labels"], landmarks(self.home), camera.offset)
        return camera

    def focus_points(self) -> list[tuple[float, float, float]]:
        """The robot's body and the person, as the overview keeps them in sight [m]."""
        x, y, _ = self.home.robot.base_pose()
        px, py = self.home.person.position[:2]
        return [(float(x), float(y), 0.6), (float(px), float(py), 1.0)]

    def _camera_preset(self, preset: str, focus: Sequence[Sequence[float]] | None,
                       aspect: float) -> CameraPose:
        layout = self.home.layout
        if preset == "top":
            return frame_from_above(layout, fov=VIEWER_FOV, aspect=aspect)
        if preset == "overview":
            points = self.focus_points() if focus is None else focus
            return frame_house(layout, points, fov=VIEWER_FOV, aspect=aspect)
        if preset == "closeup":
            points = [self.home.robot.link_pose("grasp_frame")[0]] if focus is None else focus
            return frame_close(layout, points, fov=VIEWER_FOV, aspect=aspect)
        if preset == "robot_eye":
            pos, quat = self.home.robot.link_pose("rgbd_camera_link")
            x, y, z, w = quat
            forward = tf.quaternion_matrix([w, x, y, z])[:3, 0]
            eye = pos + 0.02 * forward  # just in front of the camera's own housing
            return CameraPose(eye + 2.0 * forward, eye, self.home.robot.options.camera_fov)
        raise ValueError(f"unknown camera preset {preset!r}; choose from {PRESETS}")

    # -- output -------------------------------------------------------------------------
    def static_html(self) -> str:
        """A self-contained HTML page of the current scene (and animation, if any)."""
        return self.vis.static_html()

    def save_html(self, path: str | Path) -> Path:
        """Write :meth:`static_html` to ``path`` (folders created; written atomically)."""
        return write_text(path, self.static_html())

    def show(self, height: int = 450) -> object:
        """The static scene as an IPython HTML object (an iframe; no server needed).

        The iframe is wrapped in a ``<div>``: IPython warns "Consider using
        IPython.display.IFrame instead" for bare iframe HTML, and ``IFrame`` cannot carry
        the page inline (``srcdoc``).
        """
        from IPython.display import HTML

        doc = self.static_html().replace("&", "&amp;").replace('"', "&quot;")
        return HTML(f'<div><iframe srcdoc="{doc}" '
                    f'style="width:100%;height:{height}px;border:none"></iframe></div>')

    def jupyter_cell(self, height: int = 450) -> object:
        """The viewer in a notebook cell: a live view from meshcat's server -- with play /
        pause, a time slider, the clock and a speed choice once a recording is finished
        (:class:`~carebook.ui.live_playback.LivePlayback`) -- or the static page."""
        if self.window is not None:
            return self.show(height)
        if self.recording is not None:
            from carebook.ui.live_playback import LivePlayback

            return LivePlayback(self.recording, height=height)
        return self.vis.jupyter_cell(height=height)

    def close(self) -> None:
        """Stop a live view's server subprocess (static views hold nothing)."""
        if self.window is None:
            window = self.vis.window
            window.zmq_socket.close(linger=0)
            window.server_proc.kill()
            window.server_proc.wait()
            for stream in (window.server_proc.stdout, window.server_proc.stderr):
                if stream is not None:
                    stream.close()


class EpisodeRecorder:
    """Samples moving bodies while a home runs and plays them back as an animation.

    ``recorder = EpisodeRecorder(view, every=0.5)`` samples every ``every`` seconds of
    simulated time; ``recorder.finish()`` sends the meshcat animation to the view.  The
    animation runs at ``speed`` times the simulated clock (still spells shortened, see
    :mod:`carebook.ui.playback`) and waits for its play button: a static page carries
    play / pause, a time slider, the simulated clock and a speed choice under the view.
    """

    def __init__(self, view: HomeView, every: float = 0.5, speed: float = 1.0) -> None:
        self.view, self.every, self.speed = view, every, speed
        self.frames: list[tuple[float, list[np.ndarray]]] = []
        self.timeline: PlaybackTimeline | None = None
        self._paths = view.moving_paths()
        self._next = view.home.clock.now
        self._stop = view.home.on_step(self.capture)
        self.capture(view.home)

    def capture(self, home: Home) -> None:
        if home.clock.now + 1e-9 < self._next:
            return
        self._next = home.clock.now + self.every
        self.frames.append((home.clock.now, [_matrix(*self.view._frame(b, link))
                                             for b, link, _ in self._paths]))

    def finish(self, play: bool = False) -> Animation:
        """Stop recording and attach the animation to the view (one keyframe per sample,
        at its :class:`~carebook.ui.playback.PlaybackTimeline` time).

        ``play``: start playing at once (live views); a static page waits for its button.
        """
        self._stop()
        self.timeline = playback_timeline([t for t, _ in self.frames], self.every,
                                          self.speed)
        animation = Animation(default_framerate=FRAME_RATE)
        for frame_number, (_, poses) in zip(self.timeline.frames(), self.frames, strict=True):
            with animation.at_frame(self.view.root, frame_number) as frame:
                for (_, _, path), pose in zip(self._paths, poses, strict=True):
                    frame[path].set_transform(pose)
        self.view.vis.set_animation(animation, play=play, repetitions=1)
        self.view.recording = self
        if self.view.window is not None:
            self.view.window.playback = self.timeline
        if self.view.preset == "overview":  # frame the whole drive, not where it ended
            self.view.set_camera("overview", focus=self.robot_path())
        return animation

    @property
    def paths(self) -> list[tuple[str, int, str]]:
        """``(body, link, scene path)`` of each moving link, in the order of the poses."""
        return self._paths

    def robot_path(self) -> list[tuple[float, float, float]]:
        """Where the robot's base was at each sample [m] (at body height)."""
        index = next(i for i, (name, link, _) in enumerate(self._paths)
                     if name == "robot" and link == -1)
        return [(float(p[index][0, 3]), float(p[index][1, 3]), 0.6) for _, p in self.frames]
