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
``"overview"`` and ``"robot_eye"``.
"""

from __future__ import annotations

import base64
import importlib.util
import warnings
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import pybullet as pb

with warnings.catch_warnings():  # meshcat imports pyzmq's deprecated eventloop module
    warnings.filterwarnings("ignore", message=r"zmq\.eventloop\.ioloop is deprecated",
                            category=DeprecationWarning)
    import meshcat
    import meshcat.geometry as g
    import meshcat.transformations as tf
    from meshcat.animation import Animation

import umsgpack

if TYPE_CHECKING:
    from carebook.home import Home

STATIC = ("floor", "wall-", "floor-")  # body-name prefixes that never move
PRESETS = ("top", "overview", "robot_eye")


class StaticWindow:
    """A stand-in for meshcat's server window that keeps the scene in this process.

    Mirrors the server's scene tree (``set_object`` replaces an object and its
    properties, ``delete`` drops a subtree) so :meth:`get_scene` returns the same
    self-contained HTML that ``Visualizer.static_html()`` would.
    """

    def __init__(self) -> None:
        self.nodes: dict[str, dict[str, object]] = {}
        self.animation: bytes | None = None

    def send(self, command: object) -> None:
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
        node = self.nodes.setdefault(path, {"object": None, "transform": None, "props": []})
        if kind == "set_object":
            node["object"], node["props"] = packed, []
        elif kind == "set_transform":
            node["transform"] = packed
        elif kind == "set_property":
            node["props"].append(packed)

    def get_scene(self) -> str:
        commands = []
        for path in sorted(self.nodes, key=lambda p: p.count("/")):
            node = self.nodes[path]
            commands += [node["object"]] if node["object"] else []
            commands += node["props"]
            commands += [node["transform"]] if node["transform"] else []
        if self.animation is not None:
            commands.append(self.animation)
        script = Path(importlib.util.find_spec("meshcat").submodule_search_locations[0],
                      "viewer", "dist", "main.min.js").read_text(encoding="utf-8")
        calls = "\n".join(
            'fetch("data:application/octet-binary;base64,' + base64.b64encode(c).decode()
            + '").then(r => r.arrayBuffer())'
            '.then(b => viewer.handle_command_bytearray(new Uint8Array(b)));'
            for c in commands)
        return ("<!DOCTYPE html>\n<html><head><meta charset=utf-8><title>carebook home</title>"
                "<style>body{margin:0}#meshcat-pane{width:100vw;height:100vh;overflow:hidden}"
                "</style></head><body><div id=\"meshcat-pane\"></div>\n<script>" + script
                + "</script>\n<script>\nvar viewer = new MeshCat.Viewer("
                "document.getElementById(\"meshcat-pane\"));\n" + calls
                + "\n</script></body></html>\n")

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
    """

    def __init__(self, home: Home, live: bool = False) -> None:
        self.home = home
        self.window = None if live else StaticWindow()
        self.vis = meshcat.Visualizer() if live else meshcat.Visualizer(window=self.window)
        self.root = self.vis["home"]
        self._links: dict[str, list[tuple[int, int, str]]] = {}  # body -> (id, link, path)
        self.build()

    # -- scene ------------------------------------------------------------------------
    def build(self) -> None:
        """(Re)create every body's geometry and place it."""
        self.root.delete()
        c = self.home.client
        for name, body in self.home.bodies.items():
            links: list[tuple[int, int, str]] = []
            count: dict[int, int] = {}
            for shape in pb.getVisualShapeData(body, physicsClientId=c):
                link, geom, dims, local_pos, local_orn, rgba = (shape[1], shape[2], shape[3],
                                                                shape[5], shape[6], shape[7])
                path = f"{name}/{link}"
                if link not in count:
                    links.append((body, link, path))
                count[link] = count.get(link, 0) + 1
                self._add_shape(self.root[path][f"shape{count[link]}"], geom, dims,
                                _matrix(local_pos, local_orn), rgba)
            self._links[name] = links
        self.update(everything=True)

    def _add_shape(self, node: object, geom: int, dims: tuple, local: np.ndarray,
                   rgba: tuple) -> None:
        material = g.MeshLambertMaterial(color=_color(rgba), opacity=float(rgba[3]),
                                         transparent=rgba[3] < 1.0)
        upright = tf.rotation_matrix(np.pi / 2, [1, 0, 0])  # meshcat cylinders run along y
        if geom == pb.GEOM_BOX:
            node.set_object(g.Box(list(dims)), material)
            node.set_transform(local)
        elif geom == pb.GEOM_SPHERE:
            node.set_object(g.Sphere(dims[0]), material)
            node.set_transform(local)
        elif geom in (pb.GEOM_CYLINDER, pb.GEOM_CAPSULE):
            length, radius = dims[0], dims[1]
            node["shaft"].set_object(g.Cylinder(length, radius), material)
            node["shaft"].set_transform(upright)
            if geom == pb.GEOM_CAPSULE:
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

    def _frame(self, body: int, link: int) -> tuple[tuple, tuple]:
        """World pose of the frame visual shapes are given in (the link's inertial frame)."""
        c = self.home.client
        if link < 0:
            return pb.getBasePositionAndOrientation(body, physicsClientId=c)
        state = pb.getLinkState(body, link, computeForwardKinematics=True, physicsClientId=c)
        return state[0], state[1]

    def moving_paths(self) -> list[tuple[int, int, str]]:
        return [entry for name, links in self._links.items() if not name.startswith(STATIC)
                for entry in links]

    # -- camera -------------------------------------------------------------------------
    def set_camera(self, preset: str = "overview") -> None:
        """Point the viewer's camera: ``"top"``, ``"overview"`` or ``"robot_eye"``."""
        x0, y0, x1, y1 = self.home.layout.bounds()
        center = np.array([(x0 + x1) / 2, (y0 + y1) / 2, 0.0])
        size = max(x1 - x0, y1 - y0)
        if preset == "top":
            target, offset = center, np.array([0.0, -0.01, 1.3 * size])
        elif preset == "overview":
            target, offset = center, np.array([-0.6 * size, -0.8 * size, 0.8 * size])
        elif preset == "robot_eye":
            pos, quat = self.home.robot.link_pose("rgbd_camera_link")
            rot = np.array(pb.getMatrixFromQuaternion(quat.tolist())).reshape(3, 3)
            target, offset = pos + 2.0 * rot[:, 0], -2.0 * rot[:, 0]
        else:
            raise ValueError(f"unknown camera preset {preset!r}; choose from {PRESETS}")
        self.vis["/Cameras/default"].set_transform(tf.translation_matrix(target))
        # the camera object lives in a y-up frame: world (x, y, z) -> (x, z, -y)
        self.vis["/Cameras/default/rotated/<object>"].set_property(
            "position", [float(offset[0]), float(offset[2]), float(-offset[1])])

    # -- output -------------------------------------------------------------------------
    def static_html(self) -> str:
        """A self-contained HTML page of the current scene (and animation, if any)."""
        return self.vis.static_html()

    def save_html(self, path: str | Path) -> Path:
        """Write :meth:`static_html` to ``path`` (folders created; written atomically)."""
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_suffix(path.suffix + ".tmp")
        tmp.write_text(self.static_html(), encoding="utf-8")
        tmp.replace(path)
        return path

    def show(self, height: int = 450) -> object:
        """The static scene as an IPython HTML object (an iframe; no server needed)."""
        from IPython.display import HTML

        doc = self.static_html().replace("&", "&amp;").replace('"', "&quot;")
        return HTML(f'<iframe srcdoc="{doc}" style="width:100%;height:{height}px;border:none">'
                    "</iframe>")

    def jupyter_cell(self, height: int = 450) -> object:
        """The live viewer in a notebook cell (``live=True`` views only)."""
        if self.window is not None:
            return self.show(height)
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
    simulated time; ``recorder.finish()`` sends the meshcat animation to the view.
    """

    def __init__(self, view: HomeView, every: float = 0.5, fps: int = 10) -> None:
        self.view, self.every, self.fps = view, every, fps
        self.frames: list[tuple[float, list[np.ndarray]]] = []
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

    def finish(self, play: bool = True) -> Animation:
        """Stop recording and attach the animation to the view (one frame per sample)."""
        self._stop()
        animation = Animation(default_framerate=self.fps)
        for i, (_, poses) in enumerate(self.frames):
            with animation.at_frame(self.view.root, i) as frame:
                for (_, _, path), pose in zip(self._paths, poses, strict=True):
                    frame[path].set_transform(pose)
        self.view.vis.set_animation(animation, play=play, repetitions=1)
        return animation
