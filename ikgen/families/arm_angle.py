"""The arm angle's geometry: a 7R arm with a spherical shoulder and a spherical wrist (SRS).

Axes 1, 2, 3 meet at the shoulder S and axes 5, 6, 7 at the wrist W0 (at q = 0), each triple of
Euler type (h1 ⟂ h2 ⟂ h3, h5 ⟂ h6 ⟂ h7), and the elbow joint 4 changes the distance |S W|. Such an
arm (KUKA iiwa, a DLR/KUKA LWR, most SRS research arms) is parametrised by its arm angle ψ, the
turn of the elbow about the line SW, besides its free joint: the runtime (``runtime/arm_angle.*``)
solves every branch at a ψ, finds the intervals of ψ inside the joint limits in closed form and
searches over them for ``seed=``. This module only recognises the geometry, from the axes and
points alone, and hands the runtime its numbers.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..analysis import common_point
from ..kinematics import fk
from ..model import Robot
from ..tasks import TOOL

# What analyze and explain say of such an arm.
ARM_ANGLE_SUMMARY = (
    "an SRS arm (axes 1-3 and 5-7 meeting, each triple of Euler type): its arm angle ψ, the elbow's turn "
    "about the shoulder-wrist line, parametrises the self-motion too (arm_angle, solve_arm_angle, "
    "arm_angle_ranges: each branch's intervals of ψ inside the limits in closed form); seed= searches over ψ"
)


@dataclass(frozen=True)
class ArmAngleGeometry:
    """The numbers the arm angle's runtime reads (the base frame, q = 0)."""

    shoulder: tuple[float, ...]  # S: axes 1, 2, 3 meet there
    wrist: tuple[float, ...]  # W0: axes 5, 6, 7 meet there
    elbow_point: tuple[float, ...]  # a point on axis 4
    elbow: tuple[float, ...]  # E0: the point of axis 4 nearest S (the elbow the arm angle turns)
    axes: tuple[tuple[float, ...], ...]  # h1 … h7
    tool_rotation: tuple[tuple[float, ...], ...]  # R_M: the tool frame's rotation at q = 0
    wrist_from_tool: tuple[float, ...]  # d = R_Mᵀ·(p_M − W0): the wrist centre of a pose is p − R·d
    reach: float  # |o4 − S| + |W0 − o4|: the scale of |W − S|

    def as_dict(self) -> dict:
        return {name: getattr(self, name) for name in self.__dataclass_fields__}


def _point(v: np.ndarray) -> tuple[float, ...]:
    return tuple(float(x) for x in v)


def srs_geometry(robot: Robot, tol: float) -> ArmAngleGeometry | None:
    """The arm's SRS geometry, or None where it is not an SRS arm of Euler-type triples with a full
    pose on the tool. ``tol``: the snap tolerance (radians; metres over the length scale)."""
    task = robot.task.constraints
    if robot.dof != 7 or not robot.serial or robot.couplings or not all(j.revolute for j in robot.joints):
        return None
    if len(task) != 1 or task[0].kind != "transform6d" or task[0].link != TOOL or any(task[0].local_point):
        return None
    H, O, scale = robot.H, robot.joint_points(), robot.length_scale()
    S, miss_s = common_point(O[0:3], H[0:3])
    W0, miss_w = common_point(O[4:7], H[4:7])
    if max(miss_s, miss_w) > tol * scale:
        return None
    if max(abs(H[0] @ H[1]), abs(H[1] @ H[2]), abs(H[4] @ H[5]), abs(H[5] @ H[6])) > tol:
        return None
    h4, o4 = H[3], O[3]
    u, v = o4 - S, W0 - o4
    # |u + rot(h4, q4)·v|² = const + α cos q4 + β sin q4: the elbow must change it
    alpha = 2.0 * (u @ v - (u @ h4) * (h4 @ v))
    beta = 2.0 * (u @ np.cross(h4, v))
    if np.hypot(alpha, beta) <= tol * scale * scale:
        return None
    E0 = o4 + ((S - o4) @ h4) * h4
    M = fk(robot, np.zeros(7))
    R_M, p_M = M[:3, :3], M[:3, 3]
    return ArmAngleGeometry(
        shoulder=_point(S),
        wrist=_point(W0),
        elbow_point=_point(o4),
        elbow=_point(E0),
        axes=tuple(_point(h) for h in H),
        tool_rotation=tuple(_point(row) for row in R_M),
        wrist_from_tool=_point(R_M.T @ (p_M - W0)),
        reach=float(np.linalg.norm(u) + np.linalg.norm(v)),
    )
