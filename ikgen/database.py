"""An IK database: sampled (pose, configuration) pairs of a robot, queried for the stored poses nearest
a target, to seed the numeric solvers (the textbook's practical IK: a table lookup, then Newton).

Samples: configurations drawn uniformly within the joint limits (seeded, so a table is reproducible),
their tool poses by forward kinematics. Query: a k-d tree (scipy's ``cKDTree``) over the features
(p / L, R / √2), L the robot's length scale, so that the squared distance between two poses is
|Δp|² / L² + ‖ΔR‖²_F / 2 ≈ |Δp|² / L² + θ² for a small rotation θ between them: a metre of
position weighs as much as L radians of rotation.

``solve(solver, T, db, tries=8)`` seeds ``solver.solve_all(T, seed=q)`` with the stored
configurations of the poses nearest T, nearest first, until one gives a solution.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

import numpy as np
from scipy.spatial import cKDTree

from . import kinematics
from .model import Robot


class IKDatabase:
    """Poses (N, 4, 4) and the configurations (N, n) that reach them, with a k-d tree over the
    poses (see the module docstring). ``scale`` is the length L of the pose metric."""

    def __init__(self, poses: np.ndarray, configurations: np.ndarray, scale: float, name: str = "") -> None:
        self.poses = np.asarray(poses, dtype=float).reshape(-1, 4, 4)
        self.configurations = np.asarray(configurations, dtype=float).reshape(len(self.poses), -1)
        if not (np.isfinite(scale) and scale > 0):
            raise ValueError(f"scale: a positive length, got {scale}")
        self.scale = float(scale)
        self.name = name
        self._tree = cKDTree(self._features(self.poses))

    @classmethod
    def build(cls, robot: Robot, samples: int = 20_000, seed: int = 0) -> IKDatabase:
        """``samples`` configurations uniform within the limits (from ``seed``) and their poses."""
        if samples < 1:
            raise ValueError(f"samples: at least 1, got {samples}")
        rng = np.random.default_rng(seed)
        Q = np.array([kinematics.random_configuration(robot, rng) for _ in range(samples)])
        return cls(kinematics.fk_batch(robot, Q), Q, max(robot.length_scale(), 1e-9), robot.name)

    def _features(self, poses: np.ndarray) -> np.ndarray:
        poses = np.asarray(poses, dtype=float).reshape(-1, 4, 4)
        return np.hstack([poses[:, :3, 3] / self.scale, poses[:, :3, :3].reshape(-1, 9) / np.sqrt(2.0)])

    def nearest(self, pose, k: int = 1) -> tuple[np.ndarray, np.ndarray]:
        """The configurations of the k stored poses nearest ``pose`` (k, n), nearest first, and their
        distances in the pose metric (k,)."""
        k = min(int(k), len(self.poses))
        distances, rows = self._tree.query(self._features(pose), k=k)
        rows, distances = np.atleast_1d(rows).ravel(), np.atleast_1d(distances).ravel()
        return self.configurations[rows], distances

    def save(self, path: str | os.PathLike) -> Path:
        """Write the table to ``path`` (.npz), whole or not at all."""
        path = Path(path)
        arrays = {
            "poses": self.poses,
            "configurations": self.configurations,
            "scale": self.scale,
            "name": self.name,
        }
        with tempfile.NamedTemporaryFile(
            "wb", dir=path.absolute().parent, suffix=".npz", delete=False
        ) as handle:
            try:
                np.savez(handle, **arrays)
            except BaseException:
                handle.close()
                Path(handle.name).unlink(missing_ok=True)
                raise
        os.replace(handle.name, path)
        return path

    @classmethod
    def load(cls, path: str | os.PathLike) -> IKDatabase:
        """A table written by ``save``."""
        with np.load(path, allow_pickle=False) as data:
            return cls(data["poses"], data["configurations"], float(data["scale"]), str(data["name"]))


def solve(solver, pose, db: IKDatabase, tries: int = 8):
    """``solver.solve_all(pose, seed=q)`` from the stored configurations of the poses nearest ``pose``,
    nearest first, until one gives a solution (at most ``tries``); the last result when none does."""
    T = np.asarray(pose, dtype=float).tolist()
    result = None
    for q in db.nearest(pose, tries)[0]:
        result = solver.solve_all(T, seed=[float(v) for v in q])
        if len(result.solutions):
            return result
    return result
