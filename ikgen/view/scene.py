"""What a picture of the robot draws, computed once from the model for every viewer and figure.

A configuration q is drawn as a stick figure: every joint is a point on its axis (the walk's
o_i = o_parent + R_parent·P_i) with the axis ω_i = R_parent·H_i through it, every link a segment
from the parent's origin (moved on by ω·q for a slide) to the next joint point, and the tool a
segment from the last origin to o_n + R_n·P_n with the tool frame (R_n·R_tool) at its end.

The branch a solution lies on is named the way arm vendors name their configuration flags, from
the geometry rather than from the joint numbers a vendor uses:

* shoulder ``front``/``back``: the wrist point lies on the side of the plane of the first two axes
  where it lies at q = 0 (where the elbow lies, if the wrist is on the plane then), or the other;
* elbow ``up``/``down`` (spatial arms): the elbow point (joint 3's) lies above or below the line
  from the shoulder (joint 2's) to the wrist point, above meaning along the first axis; an arm
  whose first two axes are parallel (planar arms, SCARA) turns its elbow ``ccw``/``cw`` about
  them from its first link to the next;
* wrist ``flip``/``no flip``: the sign of the wrist's bend, the sine of the second joint from the
  tip (q_5 of a 6R arm) when the last three joints turn.

The wrist point is the wrist centre (``wrist_point``), which the last two joints do not move. A
flag whose geometry is degenerate (the wrist on that plane, a straight elbow, a wrist exactly
unbent) is left out rather than guessed. The flags tell apart the eight branches of an arm that
splits into shoulder × elbow × wrist (spherical wrists, UR-type arms); a general 6R's up to
sixteen solutions can share them (the view numbers every solution as well).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ..analysis import DEFAULT_TOL, is_parallel
from ..kinematics import NumberAlgebra, frame_of, walk
from ..model import Robot
from ..tasks import TOOL

_FLAG_TOL = 1e-9  # metres² or a sine: below this a flag's sign is noise


@dataclass(frozen=True)
class Link:
    """A segment of the stick figure, from ``start`` to ``end`` (world, metres)."""

    start: np.ndarray
    end: np.ndarray


@dataclass(frozen=True)
class JointMark:
    """A joint drawn at ``point`` along ``axis`` (unit, world); a slide or a turn."""

    name: str
    point: np.ndarray
    axis: np.ndarray
    revolute: bool


@dataclass(frozen=True)
class Pose:
    """The robot drawn at one configuration: its joints, links and the tool frame (4×4)."""

    q: np.ndarray
    joints: tuple[JointMark, ...]
    links: tuple[Link, ...]
    tool: np.ndarray


def draw(robot: Robot, q: Sequence[float]) -> Pose:
    """The stick figure of ``robot`` at ``q`` (see the module docstring for what is drawn)."""
    q = np.asarray(q, dtype=float).reshape(-1)
    w = walk(robot, q, NumberAlgebra)
    joints, links = [], []
    for i, joint in enumerate(robot.joints):
        k = robot.parent(i)
        start = w.origins[k] if k >= 0 else np.zeros(3)
        links.append(Link(np.asarray(start, float), np.asarray(w.points[i], float)))
        if not joint.revolute:  # a slide: the link runs on along its axis by q_i
            links.append(Link(np.asarray(w.points[i], float), np.asarray(w.origins[i], float)))
        axis = np.asarray(w.axes[i], float)
        joints.append(JointMark(joint.name, np.asarray(w.points[i], float), axis, joint.revolute))
    R, p = frame_of(robot, w, TOOL, (0.0, 0.0, 0.0), NumberAlgebra)
    links.append(Link(np.asarray(w.origins[-1], float), np.asarray(p, float)))
    tool = np.eye(4)
    tool[:3, :3], tool[:3, 3] = R, p
    return Pose(q, tuple(joints), tuple(links), tool)


def extent(poses: Sequence[Pose]) -> float:
    """The radius about the base origin that holds every drawn point (at least 0.1 m)."""
    pts = [x for p in poses for link in p.links for x in (link.start, link.end)]
    return max(0.1, max((float(np.linalg.norm(x)) for x in pts), default=0.0))


def is_planar(robot: Robot, tol: float = DEFAULT_TOL) -> bool:
    """Every revolute axis parallel to one normal n and every slide perpendicular to it: the arm
    moves in planes ⊥ n."""
    H = np.asarray(robot.H, float)
    turns = [h for h, j in zip(H, robot.joints, strict=True) if j.revolute]
    if not turns:
        return False
    n = turns[0] / np.linalg.norm(turns[0])
    return all(abs(abs(h @ n) - np.linalg.norm(h)) <= tol for h in turns) and all(
        abs(h @ n) <= tol for h, j in zip(H, robot.joints, strict=True) if not j.revolute
    )


def branch_label(robot: Robot, q: Sequence[float], tol: float = DEFAULT_TOL) -> str:
    """The configuration flags of ``q`` (module docstring), e.g. ``front, elbow up, no flip``;
    empty when the arm has none that its geometry defines."""
    drawn = draw(robot, q)
    flags = []
    revolute = [j.revolute for j in robot.joints]
    if len(revolute) >= 2 and all(revolute[:2]) and is_parallel(robot.H[0], robot.H[1], tol):
        flags += _planar_elbow(drawn)
    elif robot.dof >= 3 and robot.serial and all(revolute[:3]):
        side = _shoulder_side(drawn)
        if abs(side) > _FLAG_TOL:
            flags.append(
                "front" if side * _shoulder_side(draw(robot, np.zeros(robot.dof)), True) > 0 else "back"
            )
        flags += _elbow(drawn)
    if robot.dof >= 5 and all(j.revolute for j in robot.joints[-3:]):
        s = math.sin(q[-2])
        if abs(s) > _FLAG_TOL:
            flags.append("flip" if s < 0 else "no flip")
    return ", ".join(flags)


def _shoulder_side(drawn: Pose, reference: bool = False) -> float:
    """(w − o_1)·(h_1 × h_2): which side of the plane of the first two axes the wrist point w is
    on; the two shoulder solutions of a pose lie on opposite sides. As the ``reference`` (at
    q = 0) an arm standing on that plane counts the elbow point's side, then +1."""
    h1, h2, o1 = drawn.joints[0].axis, drawn.joints[1].axis, drawn.joints[0].point
    normal = np.cross(h1, h2)
    side = (wrist_point(drawn) - o1) @ normal
    if reference and abs(side) <= _FLAG_TOL:
        side = (drawn.joints[2].point - o1) @ normal
    return side if not reference or abs(side) > _FLAG_TOL else 1.0


def wrist_point(drawn: Pose) -> np.ndarray:
    """Where the wrist sits, whatever the wrist joints do: on the third axis from the tip, the foot
    of its common normal with the second (the wrist centre of a spherical wrist); the last joint's
    point on a short arm or where those two axes are parallel."""
    if len(drawn.joints) < 5:
        return drawn.joints[-1].point
    a, b = drawn.joints[-3], drawn.joints[-2]
    n = np.cross(a.axis, b.axis)
    if n @ n < 1e-12:
        return a.point
    # a.point + s·a.axis nearest the line b: s solves the 2×2 normal equations of the two lines
    d = b.point - a.point
    s = (np.cross(d, b.axis) @ n) / (n @ n)
    return a.point + s * a.axis


def _planar_elbow(drawn: Pose) -> list[str]:
    """The turn about the common axis from the first link (o_1 → o_2) to the next (o_2 → o_3, or
    the tool point for two joints)."""
    shoulder, elbow = drawn.joints[0].point, drawn.joints[1].point
    after = drawn.joints[2].point if len(drawn.joints) > 2 else drawn.tool[:3, 3]
    turn = drawn.joints[0].axis @ np.cross(elbow - shoulder, after - elbow)
    if abs(turn) <= _FLAG_TOL:
        return []
    return ["elbow ccw" if turn > 0 else "elbow cw"]


def _elbow(drawn: Pose) -> list[str]:
    """The elbow point's height (along the first axis) above the shoulder–wrist line."""
    shoulder, elbow, wrist = drawn.joints[1].point, drawn.joints[2].point, wrist_point(drawn)
    line = wrist - shoulder
    if line @ line <= _FLAG_TOL:
        return []
    off = elbow - shoulder - (elbow - shoulder) @ line / (line @ line) * line
    height = off @ drawn.joints[0].axis
    if abs(height) <= _FLAG_TOL:
        return []
    return ["elbow up" if height > 0 else "elbow down"]


def _perpendicular(v: np.ndarray, axis: np.ndarray) -> np.ndarray:
    return v - (v @ axis) * axis
