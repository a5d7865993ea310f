"""Where the arm reaches, sampled on planes with the solver itself (``ikgen reach``, the planar
figure of ``ikgen solve --plot``).

A slice is a grid of points c + a·u + b·v on a plane through c with unit axes u, v. At each point
the target's position is set to the point and its orientation to each of a fixed, seeded set of
orientations (uniform on SO(3)); the cell's reachability is the fraction of them with a solution
inside the joint limits. A task that reads no orientation has one sample: the point is reached or
not. A planar arm's region counts the solutions at each point, the target's orientation held.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation

from .model import Robot


@dataclass(frozen=True)
class Slice:
    """A plane's grid: coordinates ``u``, ``v`` (m) along its axes, one value a cell (u-major)."""

    name: str
    axes: tuple[str, str]
    u: np.ndarray
    v: np.ndarray
    fraction: np.ndarray


@dataclass(frozen=True)
class PlanarRegion:
    """The number of solutions at each point of a planar arm's plane, around the first joint."""

    centre: np.ndarray
    basis: np.ndarray  # rows u, v
    u: np.ndarray
    v: np.ndarray
    counts: np.ndarray

    def project(self, point) -> np.ndarray:
        """(u, v) of a point's projection onto the plane."""
        return self.basis @ (np.asarray(point, float) - self.centre)


def reach_radius(robot: Robot) -> float:
    """An upper bound on the distance of the tool from the first joint: the sum of the offsets
    after it and the longest travel of each slide."""
    P = np.asarray(robot.P, float)
    limits = zip(robot.limits_or_default(), robot.joints, strict=True)
    slides = [max(abs(lo), abs(hi)) for (lo, hi), j in limits if not j.revolute]
    return float(np.linalg.norm(P[1:], axis=1).sum() + sum(slides)) or 0.1


def reach_slices(
    robot: Robot,
    solve_all: Callable,
    grid: int = 31,
    orientations: int = 16,
    seed: int = 0,
    orients: bool = True,
) -> list[Slice]:
    """Three slices through the first joint's point: horizontal (x, y), and the (x, z) and (y, z)
    planes; ``orients`` False samples the position alone."""
    centre = np.asarray(robot.joint_points()[0], float)
    r = reach_radius(robot) * 1.1
    rotations = Rotation.random(orientations, random_state=seed).as_matrix() if orients else [np.eye(3)]
    planes = (
        ("horizontal, through joint 1", ("x", "y")),
        ("x–z plane", ("x", "z")),
        ("y–z plane", ("y", "z")),
    )
    out = []
    span = np.linspace(-r, r, grid)
    for name, (a, b) in planes:
        ia, ib = "xyz".index(a), "xyz".index(b)
        fraction = np.zeros((grid, grid))
        for i, x in enumerate(span):
            for j, y in enumerate(span):
                point = centre.copy()
                point[ia] += x
                point[ib] += y
                fraction[i, j] = np.mean([bool(solve_all(_pose(R, point)).solutions) for R in rotations])
        out.append(Slice(name, (a, b), span + centre[ia], span + centre[ib], fraction))
    return out


def planar_region(robot: Robot, solve_all: Callable, target, grid: int = 81) -> PlanarRegion:
    """The solution count over the plane of a planar arm through the target (its orientation
    held), on a square of the arm's reach about the first joint."""
    T = np.asarray(target, float).reshape(-1, 4, 4)[0]
    n = np.asarray(robot.H[0], float)
    n /= np.linalg.norm(n)
    helper = np.array([1.0, 0.0, 0.0]) if abs(n[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    u = helper - (helper @ n) * n
    u /= np.linalg.norm(u)
    basis = np.vstack([u, np.cross(n, u)])
    base = np.asarray(robot.joint_points()[0], float)
    centre = base + ((T[:3, 3] - base) @ n) * n  # the first joint's point moved into the plane
    r = reach_radius(robot) * 1.1
    span = np.linspace(-r, r, grid)
    counts = np.zeros((grid, grid))
    for i, a in enumerate(span):
        for j, b in enumerate(span):
            counts[i, j] = len(solve_all(_pose(T[:3, :3], centre + a * basis[0] + b * basis[1])).solutions)
    return PlanarRegion(centre, basis, span, span, counts)


def _pose(R: np.ndarray, p: Sequence[float]) -> list[list[float]]:
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = R, p
    return T.tolist()
