"""Where the arm reaches, sampled with the solver itself: the voxel map of ``ikgen reach`` (computed
in chunks on Dask) and the planar figure of ``ikgen solve --plot``.

**The map.** Voxel centres c_ijk = origin + h·(i, j, k) fill the cube of the arm's reach about the
first joint's point (h the resolution). Each voxel is solved at a fixed, seeded set of K
orientations R_1 … R_K (uniform on SO(3); one, the identity, for a task that reads no
orientation), as the poses (R_k, c_ijk). Per voxel:

* ``reachable``: the fraction of the K poses with a solution inside the joint limits;
* ``solutions``: their mean number of solutions;
* ``manipulability``: the largest Yoshikawa measure w = √det(J_t·J_tᵀ) over every solution found
  (J_t the geometric Jacobian's rows the task reads: six for a full pose, three for a position;
  √det(J_tᵀ·J_t) when the arm has fewer joints than rows), 0 where none is.

The voxels are cut into chunks in their index order, each solved by one task (``solve_chunk``)
with the C batch solver (or the Python module) rebuilt in the worker from the generated files, so
the map is the same, bit for bit, on one worker, several, or a remote cluster.

**The planar region.** A planar arm's plane through the target, the number of solutions at each
point, the target's orientation held.
"""

from __future__ import annotations

import hashlib
import types
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation

from .kinematics import jacobian_batch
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


@dataclass(frozen=True)
class ReachMap:
    """The voxel map (module docstring): arrays of ``shape``, voxel (i, j, k) at origin + h·(i, j, k)."""

    robot: str
    origin: np.ndarray
    resolution: float
    orientations: np.ndarray  # (K, 3, 3)
    reachable: np.ndarray
    solutions: np.ndarray
    manipulability: np.ndarray

    @property
    def shape(self) -> tuple[int, int, int]:
        return self.reachable.shape

    def axis(self, d: int) -> np.ndarray:
        """The voxel centres' coordinates along base axis d."""
        return self.origin[d] + self.resolution * np.arange(self.shape[d])

    def centroid(self) -> np.ndarray:
        """The reachability-weighted mean of the voxel centres (the grid's centre where none is)."""
        weight = self.reachable.sum()
        if weight == 0:
            return self.origin + self.resolution * (np.array(self.shape) - 1) / 2
        grids = np.meshgrid(*(self.axis(d) for d in range(3)), indexing="ij")
        return np.array([(g * self.reachable).sum() / weight for g in grids])

    def slices(self, through) -> list[Slice]:
        """The horizontal, x–z and y–z slices of ``reachable`` through the voxel nearest ``through``."""
        index = [
            int(np.clip(np.rint((through[d] - self.origin[d]) / self.resolution), 0, self.shape[d] - 1))
            for d in range(3)
        ]
        cuts = (
            (f"horizontal, z = {self.axis(2)[index[2]]:.3g} m", "xy", self.reachable[:, :, index[2]]),
            (f"x–z plane, y = {self.axis(1)[index[1]]:.3g} m", "xz", self.reachable[:, index[1], :]),
            (f"y–z plane, x = {self.axis(0)[index[0]]:.3g} m", "yz", self.reachable[index[0], :, :]),
        )
        return [
            Slice(name, (a, b), self.axis("xyz".index(a)), self.axis("xyz".index(b)), values)
            for name, (a, b), values in cuts
        ]

    def save(self, target) -> None:
        """Write the map as .npz (a path or a binary file)."""
        np.savez(
            target,
            robot=np.array(self.robot),
            origin=self.origin,
            resolution=np.array(self.resolution),
            orientations=self.orientations,
            reachable=self.reachable,
            solutions=self.solutions,
            manipulability=self.manipulability,
        )

    @classmethod
    def load(cls, path) -> ReachMap:
        with np.load(path, allow_pickle=False) as data:
            return cls(
                str(data["robot"]),
                data["origin"],
                float(data["resolution"]),
                data["orientations"],
                data["reachable"],
                data["solutions"],
                data["manipulability"],
            )


def reach_radius(robot: Robot) -> float:
    """An upper bound on the distance of the tool from the first joint: the sum of the offsets
    after it and the longest travel of each slide."""
    P = np.asarray(robot.P, float)
    limits = zip(robot.limits_or_default(), robot.joints, strict=True)
    slides = [max(abs(lo), abs(hi)) for (lo, hi), j in limits if not j.revolute]
    return float(np.linalg.norm(P[1:], axis=1).sum() + sum(slides)) or 0.1


def grid_size(robot: Robot, resolution: float) -> int:
    """Voxels along each side of the cube that holds the reach (5 % beyond it) at ``resolution``."""
    return int(np.ceil(2.1 * reach_radius(robot) / resolution)) + 1


@dataclass(frozen=True)
class Job:
    """What a worker needs to solve chunks: the robot, the generated solver's files and their
    language, the orientations and the grid."""

    robot: Robot
    lang: str
    files: dict[str, str]
    orientations: np.ndarray
    origin: np.ndarray
    resolution: float
    shape: tuple[int, int, int]


def plan_map(
    robot: Robot,
    files: dict[str, str],
    lang: str,
    resolution: float,
    orientations: int,
    seed: int,
    orients: bool,
) -> Job:
    """The grid and the orientations of a map of ``robot`` (module docstring)."""
    centre = np.asarray(robot.joint_points()[0], float)
    n = grid_size(robot, resolution)
    origin = centre - resolution * (n - 1) / 2
    R = Rotation.random(orientations, random_state=seed).as_matrix() if orients else np.eye(3)[None]
    return Job(robot, lang, files, R, origin, float(resolution), (n, n, n))


def chunks(job: Job, size: int) -> list[range]:
    """The voxels (flat indices, C order) in chunks of ``size``: the same cut for any cluster."""
    total = int(np.prod(job.shape))
    return [range(a, min(a + size, total)) for a in range(0, total, size)]


_SOLVERS: dict[str, object] = {}  # per worker process: the solver of each job, built once


def solve_chunk(job: Job, voxels: range) -> tuple[int, np.ndarray, np.ndarray, np.ndarray]:
    """(first voxel, reachable, mean solutions, best manipulability) of a chunk of voxels."""
    solver = _solver_of(job)
    ijk = np.array(np.unravel_index(np.arange(voxels.start, voxels.stop), job.shape)).T
    centres = job.origin + job.resolution * ijk
    K, V = len(job.orientations), len(centres)
    poses = np.broadcast_to(np.eye(4), (V, K, 4, 4)).copy()
    poses[:, :, :3, :3] = job.orientations[None]
    poses[:, :, :3, 3] = centres[:, None]
    solutions, counts = _solve_batch(solver, poses.reshape(-1, 4, 4))
    counts = np.maximum(counts, 0).reshape(V, K)
    found = solutions[np.arange(solutions.shape[1])[None] < counts.reshape(-1)[:, None]]
    best = np.zeros(V * K)
    if len(found):
        owner = np.repeat(np.arange(V * K), counts.reshape(-1))
        np.maximum.at(best, owner, manipulability(job.robot, found))
    return (voxels.start, (counts > 0).mean(axis=1), counts.mean(axis=1), best.reshape(V, K).max(axis=1))


def manipulability(robot: Robot, Q: np.ndarray) -> np.ndarray:
    """Yoshikawa's w = √det(J_t·J_tᵀ) of each row of Q (module docstring)."""
    J = jacobian_batch(robot, Q)
    if robot.task.kind in ("translation3d", "position3d"):
        J = J[:, :3]
    gram = J @ J.transpose(0, 2, 1) if J.shape[1] <= J.shape[2] else J.transpose(0, 2, 1) @ J
    return np.sqrt(np.maximum(np.linalg.det(gram), 0.0))


def prepare(job: Job):
    """The job's solver, built in this process (a C build lands in the cache the workers read)."""
    return _solver_of(job)


def _solver_of(job: Job):
    key = hashlib.sha256("".join(job.files[k] for k in sorted(job.files)).encode()).hexdigest()
    if key not in _SOLVERS:
        _SOLVERS[key] = _load_solver(job.robot.name, job.lang, job.files, key)
    return _SOLVERS[key]


def _load_solver(name: str, lang: str, files: dict[str, str], key: str):
    if lang == "python":
        module = types.ModuleType(f"{name}_ik_reach")
        exec(compile(files[f"{name}_ik.py"], f"{name}_ik.py", "exec"), module.__dict__)  # noqa: S102
        return module
    from .backends.c.native import cache_dir, load_compiled
    from .generate import write_files

    folder = cache_dir() / f"{name}-{key[:16]}"
    if not (folder / f"{name}_ik_c.py").exists():
        write_files(files, folder)
    return load_compiled(folder, name)


def _solve_batch(solver, poses: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(solutions (N, MAX, n), counts (N,)): the C batch call, or the Python module pose by pose."""
    if hasattr(solver, "solve_batch"):
        return solver.solve_batch(poses)
    results = [solver.solve_all(T.tolist()).solutions for T in poses]
    most = max([len(r) for r in results] + [1])
    out = np.full((len(poses), most, solver.DOF), np.nan)
    for k, r in enumerate(results):
        if r:  # a pose with none leaves its row NaN
            out[k, : len(r)] = r
    return out, np.array([len(r) for r in results])


def reach_map(job: Job, client=None, chunk: int = 2048, progress=None) -> ReachMap:
    """The map of ``job``: its chunks on the Dask ``client`` (else here, one after the other),
    assembled in voxel order; ``progress(done, total)`` after each chunk."""
    parts = chunks(job, chunk)
    if client is None:
        results = []
        for k, voxels in enumerate(parts):
            results.append(solve_chunk(job, voxels))
            if progress:
                progress(k + 1, len(parts))
    else:
        from dask.distributed import as_completed

        shared = client.scatter(job, broadcast=True, hash=False)  # its own key: a repeat frees no other
        futures = client.map(solve_chunk, [shared] * len(parts), parts, pure=False)
        results = []
        for k, future in enumerate(as_completed(futures)):
            results.append(future.result())
            if progress:
                progress(k + 1, len(parts))
    total = int(np.prod(job.shape))
    maps = [np.zeros(total) for _ in range(3)]
    for start, *values in results:
        for target, value in zip(maps, values, strict=True):
            target[start : start + len(value)] = value
    return ReachMap(
        job.robot.name, job.origin, job.resolution, job.orientations, *(m.reshape(job.shape) for m in maps)
    )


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
