"""Helpers shared by the tests: the shipped specs and their committed generated solvers."""

from __future__ import annotations

import functools
import importlib.util
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SPECS = sorted((ROOT / "specs").glob("*.yaml"))
GENERATED = ROOT / "generated"


# the C solvers' optimisation flags in the tests (tests/conftest.py sets $IKGEN_CFLAGS to them unless it
# is set): the same bits as the shipped -O3 -fno-math-errno, in about half of -O1's build time (a tenth to a
# quarter of -O3's); the solves the tests run are short enough that -O0's slower code costs less
TEST_CFLAGS = "-O0"


def is_numeric(name: str) -> bool:
    """The committed solver of spec `name` is a numeric one (no closed form fits the robot)."""
    return 'METHOD = "numeric"' in (GENERATED / f"{name}_ik.py").read_text()


ALL_NAMES = [p.stem for p in SPECS]
ANALYTIC_NAMES = [n for n in ALL_NAMES if not is_numeric(n)]
NUMERIC_NAMES = [n for n in ALL_NAMES if is_numeric(n)]


def _shape(name: str) -> tuple[str, ...]:
    """What makes one committed solver's code unlike another's: its decomposition (PATTERN), its
    task, and whether its closed form recovers candidates (a snapped model)."""
    lines = (GENERATED / f"{name}_ik.py").read_text().splitlines()
    return tuple(line for line in lines if line.startswith(("PATTERN = ", "TASK = ", "_RECOVERS = ")))


# one shipped spec per shape of solver (the first by name): the long per-spec checks (sanitizers, the
# C++ backend) run on these by default and on every spec with --slow (``one_per_shape``)
ONE_PER_SHAPE = sorted({_shape(n): n for n in reversed(ALL_NAMES)}.values())


def one_per_shape(names: list[str]) -> list:
    """``names`` as parameters, those of a shape ONE_PER_SHAPE already has marked slow."""
    import pytest

    return [n if n in ONE_PER_SHAPE else pytest.param(n, marks=pytest.mark.slow) for n in names]


# the strict flags the C runtime files are compiled with in their unit tests (runtime files hold
# functions some solvers leave unused)
RUNTIME_STRICT_FLAGS = [
    "-std=c99",
    "-O2",
    "-Wall",
    "-Wextra",
    "-Werror",
    "-pedantic",
    "-Wshadow",
    "-Wno-unused-function",
]


def load_generated(name: str, folder: Path = GENERATED):
    """Import generated/<name>_ik.py as a module, the way a user of the file would."""
    path = folder / f"{name}_ik.py"
    spec = importlib.util.spec_from_file_location(f"{name}_ik", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def load_c_solver(name: str, folder: Path = GENERATED):
    """The compiled C solver, through the generated loader generated/<name>_ik_c.py."""
    from ikgen.backends.c.native import load_loader

    return load_loader(folder, name).load()


def target_for(robot, q):
    """(q′, T): a target the configuration meets in the form solve() reads (a 4×4, or one per task
    frame), q′ = q unless the task fixes something no pose gives (then q is moved onto it)."""
    from ikgen.numeric import reachable_target

    reached = reachable_target(robot, q)
    assert reached is not None, "could not put the configuration on the task"
    return reached


def reads_position(robot) -> bool:
    """Some constraint places a point at the target's (a target far away is then out of reach; a
    look-at target is seen from anywhere)."""
    return any(
        c.position_rows > 0 and not (c.kind == "plane" and c.height is not None)
        for c in robot.task.constraints
    )


def far_target(robot, scales: float = 5.0):
    """Targets `scales` length scales away (identity rotation), one per task frame."""
    import numpy as np

    T = np.eye(4)
    T[:3, 3] = [scales * robot.length_scale(), 0.0, 0.5]
    frames = [T] * len(robot.task.targets)
    return frames[0] if len(frames) == 1 else np.array(frames)


def runtime_module(name: str):
    """A runtime source file of the Python solvers (templates/python/runtime/<name>.py) as a module,
    importing its stand-ins for the robot's part (robot_stand_in.py: a planar 2R arm)."""
    import sys

    folder = str(ROOT / "templates" / "python" / "runtime")
    if folder not in sys.path:
        sys.path.insert(0, folder)
    return importlib.import_module(name)


@functools.cache
def shipped_plan(name: str):
    """The derived plan of specs/<name>.yaml, once per test process: the Python and the C file
    checks render the same plan (deriving is the slow part, rendering is not)."""
    from ikgen.derive import derive
    from ikgen.spec import load_spec

    return derive(load_spec(ROOT / "specs" / f"{name}.yaml"))


def unit(v):
    """v / |v|."""
    import numpy as np

    return v / np.linalg.norm(v)


def check_random_solver(robot, solver, samples: int, seed: int, most: int, even: bool = False) -> None:
    """For seeded configurations over every turn: each solution reaches its target to 1e-10; at a
    generic configuration (task singular values ≥ 1e-4) the set is finite, holds the configuration
    that made the target and has at most ``most`` members (an even count when ``even``), and most
    configurations are generic."""
    import math

    import numpy as np

    from ikgen import kinematics as kin

    rng = np.random.default_rng(seed)
    generic = 0
    for _ in range(samples):
        q = rng.uniform(-math.pi, math.pi, robot.dof)
        T = kin.fk(robot, q)
        result = solver.solve_all(T.tolist(), ignore_limits=True)
        for s in result.solutions:
            assert max(kin.pose_error(robot, s, T)) < 1e-10, (q, s)
        if kin.singular_values(robot, q).min() < 1e-4:
            continue
        generic += 1
        assert result.status == "finite" and len(result.solutions) <= most
        assert not even or len(result.solutions) % 2 == 0
        assert any(kin.same_configuration(robot, s, q, 1e-7) for s in result.solutions), q
    assert generic > samples // 2


def assert_backends_agree(robot, python, c, seed: int, poses: int = 20) -> None:
    """The Python module and the compiled solver give the same solutions on seeded targets."""
    import math

    import numpy as np

    from ikgen import kinematics as kin

    rng = np.random.default_rng(seed)
    for _ in range(poses):
        T = kin.fk(robot, rng.uniform(-math.pi, math.pi, robot.dof)).tolist()
        a = sorted(map(tuple, python.solve(T, ignore_limits=True)))
        b = sorted(map(tuple, c.solve(T, ignore_limits=True)))
        assert len(a) == len(b) and np.allclose(a, b, atol=1e-9)


def free_kwargs(solver, q) -> dict:
    """solve()'s keywords that hold a redundant arm's free joints at q's values ({} for other arms)."""
    free = [float(q[j]) for j in getattr(solver, "FREE_JOINTS", ())]
    return {"free": free} if free else {}


def is_singular_held(robot, solver, q, tol: float) -> bool:
    """kinematics.is_singular of the joints the closed form solves: a redundant arm's Jacobian without
    its free joints' columns (the six-joint arm at the free value)."""
    import numpy as np

    from ikgen import kinematics as kin

    free = list(getattr(solver, "FREE_JOINTS", ()))
    if not free:
        return kin.is_singular(robot, q, tol)
    s = np.linalg.svd(np.delete(kin.jacobian(robot, q), free, axis=1), compute_uv=False)
    return bool(s[0] == 0.0 or s[-1] / s[0] < tol)
