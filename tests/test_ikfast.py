"""The IKFast-compatible C++ backend (``--lang ikfast``): every shipped closed form whose task has an
IKFast IK type, compiled strictly with the system C++ compiler and used the way MoveIt's plugin uses
it (tests/cpp/ikfast_driver.cpp includes the solver's .cpp in a namespace, with IKFAST_NO_MAIN).

For configurations drawn inside the limits: ComputeFk agrees with the Python module's fk in IKFast's
layout, every ComputeIk solution gives back the target through ComputeFk, the generating
configuration is among them, and on full-pose tasks the set is the Python module's every branch.
"""

from __future__ import annotations

import math
import os
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from support import ROOT, SPECS, load_generated, one_per_shape, shipped_plan

from ikgen import kinematics as kin
from ikgen.backends import BACKENDS
from ikgen.backends.ikfast.printer import NoIkType, ik_type
from ikgen.generate import write_files
from ikgen.spec import load_spec

DRIVER = ROOT / "tests" / "cpp" / "ikfast_driver.cpp"
CXX = next(
    (c for c in (os.environ.get("CXX"), "c++", "g++", "clang++") if c and shutil.which(c.split()[0])), None
)
pytestmark = pytest.mark.skipif(CXX is None, reason="no C++ compiler (.ci/run installs g++)")


def _plans() -> dict[str, object]:
    """{name: plan} of the shipped specs IKFast's API serves (each plan derived once a process)."""
    out = {}
    for path in SPECS:
        plan = shipped_plan(path.stem)
        try:
            ik_type(plan)
        except NoIkType:
            continue
        out[path.stem] = plan
    return out


MAPPED = [
    p.stem
    for p in SPECS
    if p.stem
    not in {
        "cup_place",  # numeric: stacked tasks
        "cup_transit",
        "spider_planar",
    }
]


class Driver:
    """The compiled driver of one solver, one request a line."""

    def __init__(self, name: str, folder: Path) -> None:
        robot = load_spec(ROOT / "specs" / f"{name}.yaml")
        write_files(BACKENDS["ikfast"].render(shipped_plan(name)), folder)
        exe = folder / "driver"
        command = [*CXX.split(), "-std=c++11", "-Wall", "-Wextra", "-Werror", f"-I{folder}"]
        command += [f'-DSOLVER="{name}_ikfast.cpp"', str(DRIVER), "-o", str(exe)]
        done = subprocess.run(command, capture_output=True, text=True)
        assert done.returncode == 0, done.stderr[:3000]
        self.process = subprocess.Popen([str(exe)], stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
        self.robot = robot

    def _ask(self, line: str) -> str:
        self.process.stdin.write(line + "\n")
        self.process.stdin.flush()
        return self.process.stdout.readline()

    def fk(self, q) -> np.ndarray:
        """ComputeFk: eetrans (3) then eerot (9)."""
        return np.array([float(v) for v in self._ask("fk " + " ".join(repr(float(v)) for v in q)).split()])

    def ik(self, target: np.ndarray, free=()) -> list[tuple[list[int], np.ndarray, np.ndarray | None]]:
        """ComputeIk (the free parameters at `free`): (free joints, q with them at 0, q with them at
        0.7) a solution."""
        count = int(self._ask("ik " + " ".join(repr(float(v)) for v in [*target, *free])))
        out = []
        for _ in range(count):
            free, values = self.process.stdout.readline().split(";")
            q = np.array([float(v) for v in values.split()])
            joints = [int(j) for j in free.split()[1:]]
            moved = None
            if joints:
                moved = np.array([float(v) for v in self.process.stdout.readline().split(";")[1].split()])
            out.append((joints, q, moved))
        return out

    def close(self) -> None:
        self.process.stdin.close()
        self.process.wait(timeout=10)


def _same_target(kind: str, a: np.ndarray, b: np.ndarray) -> bool:
    """Two ComputeFk outputs give the same target for the IK type (an angle modulo 2π)."""
    if kind == "lookat3d":  # b is the target point: the tool's direction u points at it from p
        seen = b[:3] - a[:3]
        return bool(np.abs(seen / np.linalg.norm(seen) - a[3:6]).max() < 1e-9)
    if kind in ("translation_axis_angle4d", "translation_xy_orientation3d"):
        angle = abs(math.remainder(a[3] - b[3], 2 * math.pi))
        rows = [0, 1] if kind == "translation_xy_orientation3d" else [0, 1, 2]
        return angle < 1e-9 and np.abs(a[rows] - b[rows]).max() < 1e-9
    rows = {
        "transform6d": range(12),
        "rotation3d": range(3, 12),
        "translation3d": range(3),
        "direction3d": range(3, 6),
        "ray4d": range(3, 6),  # the point is any point of the line: checked through the module below
        "translation_direction5d": range(6),
        "translation_xy2d": range(2),
    }[kind]
    return bool(np.abs(a[list(rows)] - b[list(rows)]).max() < 1e-9)


def _wrapped(robot, a, b) -> float:
    d = np.asarray(a, dtype=float) - np.asarray(b, dtype=float)
    revolute = np.array([j.revolute for j in robot.joints])
    d[revolute] = np.remainder(d[revolute] + math.pi, 2 * math.pi) - math.pi
    return float(np.abs(d).max())


@pytest.mark.parametrize("name", one_per_shape(MAPPED))
def test_ikfast_solver_meets_its_targets(name, tmp_path):
    driver = Driver(name, tmp_path)
    robot, kind = driver.robot, driver.robot.task.kind
    python = load_generated(name)
    rng = np.random.default_rng(7)
    try:
        for _ in range(12):
            q = kin.random_configuration(robot, rng)
            target = driver.fk(q)
            if kind == "lookat3d":  # ComputeFk gives the tool point and its direction; a point seen ahead
                target[:3] += 0.7 * target[3:6]
            if kind == "transform6d":
                T = kin.fk(robot, q)
                assert np.abs(target - np.r_[T[:3, 3], T[:3, :3].ravel()]).max() < 1e-12
            held = [q[j] for j in python.FREE_JOINTS]  # a redundant arm's free parameters, at q's
            solutions = driver.ik(target, held)
            assert solutions, (q, target)
            for free, s, moved in solutions:
                assert _same_target(kind, driver.fk(s), target), (q, s)
                if moved is not None:  # a free joint: any value of it stays on the target
                    assert _same_target(kind, driver.fk(moved), target), (q, moved, free)
            if kind == "ray4d":  # the line, through the module: every solution meets q's pose
                T = kin.fk(robot, q)
                assert all(max(kin.pose_error(robot, s, T)) < 1e-9 for _, s, _ in solutions)
            if not any(free for free, _, _ in solutions):
                assert min(_wrapped(robot, s, q) for _, s, _ in solutions) < 1e-7, (q, len(solutions))
            if kind == "transform6d":
                every = python.solve(kin.fk(robot, q).tolist(), free=held or None, ignore_limits=True)
                assert len(every) == len(solutions)
                assert all(min(_wrapped(robot, s, e) for _, s, _ in solutions) < 1e-9 for e in every)
    finally:
        driver.close()


def test_a_wrist_singularity_is_one_solution_with_a_free_joint(tmp_path):
    """At q5 = 0 the Puma's q4 and q6 turn together: IKFast's form of it is one solution with joint 4
    free (GetFree), joint 6 = fmul·q4 + foffset, on the pose for any value of q4."""
    driver = Driver("puma560", tmp_path)
    try:
        q = [0.4, -0.6, 1.1, 0.3, 0.0, -0.2]
        target = driver.fk(q)
        solutions = driver.ik(target)
        families = [(free, s, moved) for free, s, moved in solutions if free]
        assert families and all(free == [3] for free, _, _ in families)
        for _, s, moved in families:
            assert _same_target("transform6d", driver.fk(s), target)
            assert _same_target("transform6d", driver.fk(moved), target) and abs(moved[3] - s[3]) > 0.5
    finally:
        driver.close()


@pytest.mark.parametrize("name", ["cup_place", "spider_planar"])
def test_ikfast_refuses_what_has_no_ik_type_in_one_line(name, tmp_path):
    from test_cli import ikgen

    done = ikgen("generate", str(ROOT / "specs" / f"{name}.yaml"), "--lang", "ikfast", "-o", str(tmp_path))
    assert done.returncode == 2 and "Traceback" not in done.stderr
    assert "--lang ikfast" in done.stderr and len(done.stderr.strip().splitlines()) == 1
    assert not list(tmp_path.iterdir())


def test_every_shipped_spec_but_the_numeric_and_stacked_ones_has_an_ik_type():
    assert sorted(_plans()) == sorted(MAPPED)


def test_the_api_part_compiles_alone_against_its_stand_in():
    runtime = ROOT / "templates" / "ikfast" / "runtime"
    command = [*CXX.split(), "-std=c++11", "-Wall", "-Wextra", "-Werror", "-fsyntax-only", f"-I{runtime}"]
    done = subprocess.run([*command, str(runtime / "ikfast_api.cpp")], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr[:2000]


def test_a_target_that_is_none_has_no_solution(tmp_path):
    """A zero or NaN direction, a NaN or far target: ComputeIk says false, with no solution."""
    pointer = Driver("pan_tilt_pointer", tmp_path / "pointer")
    puma = Driver("puma560", tmp_path / "puma")
    try:
        for direction in ([0.0, 0.0, 0.0], [math.nan, 0.0, 1.0], [math.inf, 0.0, 0.0]):
            assert pointer.ik(np.r_[0.0, 0.0, 0.0, direction, np.zeros(6)]) == []
        target = puma.fk([0.1, 0.2, 0.3, 0.4, 0.5, 0.6])
        for bad in (0, 5):
            broken = target.copy()
            broken[bad] = math.nan
            assert puma.ik(broken) == []
        far = target.copy()
        far[:3] = [10.0, 0.0, 0.0]
        assert puma.ik(far) == []
    finally:
        pointer.close()
        puma.close()
