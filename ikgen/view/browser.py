"""One static HTML page that shows the robot in every solution of a pose, in MeshCat's viewer.

MeshCat (the three.js viewer of Drake and Pinocchio) takes a scene as a list of commands:
``set_object`` with a three.js object, ``set_transform`` with a column-major 4×4, ``set_property``.
The commands are computed here from ``scene.draw`` and written, with MeshCat's bundled script, into
one page (``templates/view/show.html.j2``) that opens from disk without a server. Each solution is
the folder ``/solutions/k``; the page's list shows one or all of them.

A cylinder of three.js lies along its local y axis, centred on its origin, so a segment a → b is
the cylinder of height |b − a| under the transform that takes y to (b − a)/|b − a| and the origin
to (a + b)/2.
"""

from __future__ import annotations

import importlib.util
import itertools
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..codegen.templates import html_environment
from ..kinematics import as_targets
from ..model import Robot
from .scene import Pose, branch_label, draw, extent

# one colour a solution (the tableau palette), the target frame's, and the axes' red, green, blue
PALETTE = (0x1F77B4, 0xFF7F0E, 0x2CA02C, 0xD62728, 0x9467BD, 0x8C564B, 0xE377C2, 0x7F7F7F)
AXIS_COLOURS = (0xD62728, 0x2CA02C, 0x1F77B4)
TARGET_COLOUR = 0x111111
ZERO_COLOUR = 0xAAAAAA  # the robot drawn at q = 0 when the pose has no solution


class ViewerMissing(RuntimeError):
    """MeshCat (the ``meshcat`` package) is not installed."""


@dataclass(frozen=True)
class Solution:
    """One solution as the page lists it: its number, branch flags and joint values."""

    number: int
    label: str
    q: list[float]


def meshcat_script() -> str:
    """MeshCat's bundled viewer (three.js included), read from the installed package."""
    found = importlib.util.find_spec("meshcat")
    if found is None or not found.submodule_search_locations:
        raise ViewerMissing("the 3D view needs the meshcat package: pip install meshcat")
    path = Path(found.submodule_search_locations[0]) / "viewer" / "dist" / "main.min.js"
    # inside <script>, only "</" can end the element early; a bundled script has none (checked)
    return path.read_text(encoding="utf-8").replace("</", "<\\/")


def show_page(robot: Robot, solutions: Sequence[Sequence[float]], pose=None, title: str = "") -> str:
    """The page of ``robot`` in every configuration of ``solutions`` with the target ``pose``; with
    no solution, the robot at q = 0 in grey (``/robot at q = 0``) beside the target it cannot reach."""
    poses = [draw(robot, q) for q in solutions]
    drawn_poses = poses or [draw(robot, np.zeros(robot.dof))]
    targets = [] if pose is None else list(as_targets(robot, pose))
    points = [T[:3, 3] for T in targets]
    scale = max([extent(drawn_poses)] + [float(np.linalg.norm(p)) for p in points])
    commands = []
    for k, drawn in enumerate(poses, 1):
        commands += _pose_commands(f"/solutions/{k}", drawn, PALETTE[(k - 1) % len(PALETTE)], scale)
    if not poses:
        commands += _pose_commands("/robot at q = 0", drawn_poses[0], ZERO_COLOUR, scale)
    for i, T in enumerate(targets):
        commands += _frame_commands(f"/target/{i + 1}", T, scale * 0.18, TARGET_COLOUR, scale)
    listed = [Solution(k, branch_label(robot, q), [float(v) for v in q]) for k, q in enumerate(solutions, 1)]
    env = html_environment()
    return env.get_template("view/show.html.j2").render(
        title=title or robot.name,
        robot=robot,
        solutions=listed,
        commands=_numbered_uuids(commands),
        camera=_camera(drawn_poses, points, scale),
        colours=[f"#{PALETTE[(k - 1) % len(PALETTE)]:06x}" for k in range(1, len(listed) + 1)],
        script=meshcat_script(),
    )


def _pose_commands(folder: str, drawn: Pose, colour: int, scale: float) -> list[dict]:
    """Links as cylinders, joints as short thick cylinders along their axes with an arrow, the tool
    frame as three arrows."""
    r = scale * 0.012
    out = []
    for i, link in enumerate(drawn.links):
        out += _segment(f"{folder}/links/{i}", link.start, link.end, r, colour)
    for i, joint in enumerate(drawn.joints):
        half = joint.axis * scale * 0.03
        body = 0x444444 if joint.revolute else 0x888888
        out += _segment(f"{folder}/joints/{i}/body", joint.point - half, joint.point + half, r * 2.2, body)
        out += _arrow(f"{folder}/joints/{i}/axis", joint.point, joint.axis * scale * 0.12, r * 0.5, colour)
    out += _frame_commands(f"{folder}/tool", drawn.tool, scale * 0.12, None, scale)
    return out


def _frame_commands(folder: str, T: np.ndarray, length: float, colour: int | None, scale: float):
    """A frame's x, y, z as red, green, blue arrows (one colour for all when ``colour`` is given)."""
    out = []
    for axis, c in zip("xyz", AXIS_COLOURS, strict=True):
        d = T[:3, "xyz".index(axis)] * length
        out += _arrow(f"{folder}/{axis}", T[:3, 3], d, scale * 0.005, c if colour is None else colour)
    return out


def _arrow(path: str, start: np.ndarray, d: np.ndarray, r: float, colour: int) -> list[dict]:
    """A shaft of 80 % of d and a cone of the rest."""
    tip = start + d
    neck = start + 0.8 * d
    return _segment(f"{path}/shaft", start, neck, r, colour) + _segment(
        f"{path}/head", neck, tip, r * 2.5, colour, top=0.0
    )


def _segment(path: str, a, b, r: float, colour: int, top: float | None = None) -> list[dict]:
    """A cylinder (a cone when ``top`` = 0) from a to b (module docstring), as two commands."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    d = b - a
    length = float(np.linalg.norm(d))
    if length < 1e-12:
        return []
    geometry = {
        "uuid": "g",
        "type": "CylinderGeometry",
        "radiusTop": r if top is None else top,
        "radiusBottom": r,
        "height": length,
        "radialSegments": 24,
    }
    material = {"uuid": "m", "type": "MeshLambertMaterial", "color": colour, "side": 2}
    obj = {
        "metadata": {"version": 4.5, "type": "Object"},
        "geometries": [geometry],
        "materials": [material],
        "object": {"uuid": "o", "type": "Mesh", "geometry": "g", "material": "m"},
    }
    return [
        {"type": "set_object", "path": path, "object": obj},
        {"type": "set_transform", "path": path, "matrix": _column_major(_y_onto(d / length, (a + b) / 2))},
    ]


def _y_onto(u: np.ndarray, centre: np.ndarray) -> np.ndarray:
    """A rigid transform taking the y axis to the unit vector u and the origin to ``centre``."""
    helper = np.array([1.0, 0.0, 0.0]) if abs(u[0]) < 0.9 else np.array([0.0, 0.0, 1.0])
    x = np.cross(u, helper)
    x /= np.linalg.norm(x)
    z = np.cross(x, u)
    T = np.eye(4)
    T[:3, 0], T[:3, 1], T[:3, 2], T[:3, 3] = x, u, z, centre
    return T


def _column_major(T: np.ndarray) -> list[float]:
    return [round(float(v), 9) for v in T.T.reshape(-1)]


def _camera(poses: Sequence[Pose], targets: Sequence[np.ndarray], scale: float) -> dict[str, list[float]]:
    """MeshCat's camera, in its y-up frame (x, z, −y of ours): looking at the middle of the drawn
    points and targets from a corner 2.2 extents away."""
    pts = np.array([x for p in poses for link in p.links for x in (link.start, link.end)] + list(targets))
    mid = (pts.min(axis=0) + pts.max(axis=0)) / 2
    eye = mid + scale * np.array([1.5, -1.3, 0.9])
    y_up = lambda v: [round(float(v[0]), 6), round(float(v[2]), 6), round(float(-v[1]), 6)]  # noqa: E731
    return {"position": y_up(eye), "target": y_up(mid)}


def _numbered_uuids(commands: list[dict]) -> list[dict]:
    """Unique three.js ids, numbered in order (a page rebuilt from the same solutions is the same)."""
    counter = itertools.count(1)
    for cmd in commands:
        if cmd["type"] != "set_object":
            continue
        obj = cmd["object"]
        k = next(counter)
        g, m, o = (f"{kind}{k}" for kind in "gmo")
        obj["geometries"][0]["uuid"], obj["materials"][0]["uuid"] = g, m
        obj["object"].update(uuid=o, geometry=g, material=m)
    return commands
