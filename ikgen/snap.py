"""Snapping nearly-special axes to the exact model the closed forms need.

Real data is never exact: a URDF's 1.5708 or a calibrated arm tilts an axis by 1e-6, and a wrist
whose axes "meet" misses by a micrometre. The families need exact relations (a wrist centre that
is a point, parallel axes whose rotations add up), so the derivation uses an *ideal* robot:

1. directions: axes with |hᵢ × hⱼ| ≤ tol are made parallel (their sign-aligned mean), and an axis
   within tol of a base axis ±e_k is set to it;
2. lines: consecutive revolute axes that meet within tol are moved, each perpendicular to itself,
   through their common point c (least squares over the group): oᵢ ← oᵢ + (I − hᵢhᵢᵀ)(c − oᵢ);
   three consecutive axes meeting in one point (a spherical wrist) form one group. Groups sharing an
   axis are satisfied by alternating projections.

The generated solver evaluates the closed forms of the ideal robot and then polishes every candidate
by Gauss-Newton steps on the true forward kinematics, so the returned solutions are those of the
robot as specified. ``analyze`` prints each move (angle turned, distance shifted).

How far the closed forms' candidates land from the true solutions is set by the *model error*
(``model_error``), the largest difference between the ideal and the true forward kinematics, not by
the moves alone: an axis turned by δ at a lever of length ℓ moves the tool by about δ·ℓ, and a line
shifted to meet its neighbours (with no turn at all) still tilts the wrist's effective rotation. On
the calibrated arms of issue 11 the model error is 3–4 times the largest move, and on arms whose
wrist axes are only shifted (random directions, nothing to align) up to 10 times the move over the
length scale; the bands in which a snapped derivation keeps a near-tangent root must use it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from .analysis import common_point, line_distance
from .model import Robot

EXACT = 1e-15  # a relation already this close needs no move


@dataclass(frozen=True)
class SnapMove:
    """How far snapping moved one joint axis."""

    joint: int  # 0-based
    angle: float  # radians the direction turned
    distance: float  # metres the line shifted at its reference point, perpendicular to itself
    reason: str

    def describe(self) -> str:
        moved = (
            f"turned {self.angle:.3g} rad, shifted {self.distance:.3g} m"  # the shift: at the meeting point
        )
        return f"joint {self.joint + 1}: {moved} ({self.reason})"


def snap_axes(robot: Robot, tol: float) -> tuple[Robot, list[SnapMove]]:
    """The ideal robot (relations within tol made exact) and the moves that made it."""
    H0, O0 = np.array(robot.H, dtype=float), robot.joint_points()
    revolute = [j.revolute for j in robot.joints]
    scale = robot.length_scale()
    groups = _meeting_groups(O0, H0, revolute, tol)  # on the lines as given
    H, reasons = _snap_directions(H0, tol)
    if not reasons and all(common_point(O0[g], H0[g])[1] <= EXACT * scale for g in groups):
        return robot, []  # exact already: the spec's own numbers are used untouched
    # a turned axis pivots about its point nearest where its group meets (else about its own point),
    # so that turning it does not carry it away from the meeting point
    O = O0.copy()
    for group in groups:
        c, _ = common_point(O0[group], H0[group])
        for k in group:
            O[k] = O0[k] + (H0[k] @ (c - O0[k])) * H0[k]
    pivots = O.copy()
    for _ in range(200):
        worst = 0.0
        for group in groups:
            c, miss = common_point(O[group], H[group])
            worst = max(worst, miss)
            for k in group:
                O[k] = O[k] + (np.eye(3) - np.outer(H[k], H[k])) @ (c - O[k])
        if worst <= EXACT * scale:
            break
    moves = []
    for k in range(robot.dof):
        angle = math.atan2(np.linalg.norm(np.cross(robot.H[k], H[k])), float(robot.H[k] @ H[k]))
        shift = (np.eye(3) - np.outer(H[k], H[k])) @ (O[k] - pivots[k])  # at the pivot, off the new line
        distance = float(np.linalg.norm(shift)) if revolute[k] else 0.0
        why = list(reasons.get(k, []))
        if distance > EXACT * scale:
            why += ["axes " + " and ".join(str(i + 1) for i in g) + " meet" for g in groups if k in g]
        if angle > EXACT or distance > EXACT * scale:
            moves.append(SnapMove(k, angle, distance, "; ".join(why)))
    if not moves:
        return robot, []
    tool = robot.tool_point()
    P = np.vstack([O[:1], np.diff(O, axis=0), (tool - O[-1])[None, :]])
    return replace(robot, H=H, P=P), moves


MODEL_ERROR_SAMPLES = 64  # configurations model_error compares the two models at


def model_error(robot: Robot, ideal: Robot, samples: int = MODEL_ERROR_SAMPLES) -> float:
    """The snapped model's error: the largest tool-pose difference between ``ideal`` and ``robot``
    over a fixed set of configurations (reproducible: a seeded sample within the limits), as
    max(position difference / length scale, rotation angle between the two, by atan2: no acos
    rounding near 0). 0 when nothing moved.

    This, not the largest single move, is the size of a snapped candidate's residual on the true fk
    (up to the arm's conditioning), so the tangent and degenerate bands of the derivation should be
    a multiple of it.
    """
    if ideal is robot:
        return 0.0
    from .kinematics import fk

    rng = np.random.default_rng(20240611)
    lows, highs = np.array(robot.limits_or_default(), dtype=float).T
    scale = robot.length_scale()
    lows, highs = np.maximum(lows, -scale), np.minimum(highs, scale)  # slides: within a reach
    worst = 0.0
    for _ in range(samples):
        q = rng.uniform(lows, highs)
        a, b = fk(robot, q), fk(ideal, q)
        moved = float(np.linalg.norm(a[:3, 3] - b[:3, 3])) / scale
        turn = a[:3, :3].T @ b[:3, :3]
        axis = np.array([turn[2, 1] - turn[1, 2], turn[0, 2] - turn[2, 0], turn[1, 0] - turn[0, 1]])
        angle = math.atan2(float(np.linalg.norm(axis)) / 2.0, (float(np.trace(turn)) - 1.0) / 2.0)
        worst = max(worst, moved, angle)
    return worst


def _snap_directions(H: np.ndarray, tol: float) -> tuple[np.ndarray, dict[int, list[str]]]:
    """Parallel groups get one direction; directions within tol of ±e_k become ±e_k."""
    n = len(H)
    group = list(range(n))  # union-find of nearly parallel axes

    def root(i: int) -> int:
        while group[i] != i:
            i = group[i]
        return i

    for i in range(n):
        for j in range(i + 1, n):
            if np.linalg.norm(np.cross(H[i], H[j])) <= tol:
                group[root(j)] = root(i)
    reasons: dict[int, list[str]] = {}
    out = H.copy()
    for r in {root(i) for i in range(n)}:
        members = [i for i in range(n) if root(i) == r]
        signs = [1.0 if H[i] @ H[r] >= 0 else -1.0 for i in members]
        mean = sum(s * H[i] for s, i in zip(signs, members, strict=True))
        mean = mean / np.linalg.norm(mean)
        k = int(np.argmax(np.abs(mean)))
        if np.linalg.norm(np.cross(mean, np.eye(3)[k])) <= tol:
            mean = np.sign(mean[k]) * np.eye(3)[k]
        for s, i in zip(signs, members, strict=True):
            if np.linalg.norm(np.cross(H[i], mean)) > EXACT:
                out[i] = s * mean
                label = "parallel to " + ", ".join(str(m + 1) for m in members if m != i)
                reasons.setdefault(i, []).append(label if len(members) > 1 else "along a base axis")
    return out, reasons


def _meeting_groups(O: np.ndarray, H: np.ndarray, revolute: list[bool], tol: float) -> list[list[int]]:
    """Consecutive revolute axes that meet within tol: triples first, then pairs."""
    n = len(H)
    groups: list[list[int]] = []

    def non_parallel(i: int, j: int) -> bool:
        return np.linalg.norm(np.cross(H[i], H[j])) > tol

    for i in range(n - 2):
        trio = [i, i + 1, i + 2]
        if all(revolute[k] for k in trio) and non_parallel(i, i + 1) and non_parallel(i + 1, i + 2):
            _, miss = common_point(O[trio], H[trio])
            if miss <= tol:
                groups.append(trio)
    for i in range(n - 1):
        pair = [i, i + 1]
        if any(set(pair) <= set(g) for g in groups):
            continue
        meets = line_distance(O[i], H[i], O[i + 1], H[i + 1]) <= tol
        if revolute[i] and revolute[i + 1] and non_parallel(i, i + 1) and meets:
            groups.append(pair)
    return groups
