"""Cartesian path following (ikgen.motion.follow, ``ikgen path``): on random short straight paths of
shipped arms the branch is held (every waypoint's configuration meets its pose, no joint moves more
than the bound between rows, the joint-interpolated motion stays within the Cartesian bounds), and
where the path stops the reason given is true: a singular configuration, a joint limit, or a pose
out of reach. A path through the Puma's wrist singularity stops there instead of flipping the wrist;
a path out of the workspace stops where it leaves it; the command line writes the path whole or not
at all."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation
from support import ROOT, load_c_solver, load_generated

from ikgen import kinematics as kin
from ikgen import motion
from ikgen.spec import load_spec

BOUNDS = {"max_deviation": 1e-3, "max_rotation": 1e-3, "max_joint_step": 0.05}


def off_segment(p, a, b) -> float:
    """The distance from the point p to the segment from a to b."""
    d = b - a
    t = 0.0 if not d @ d else min(1.0, max(0.0, float((p - a) @ d / (d @ d))))
    return float(np.linalg.norm(p - a - t * d))


def check_path(solver, robot, poses, q0, result) -> None:
    """The properties of a followed path (see the module docstring)."""
    assert np.array_equal(result.q[0], q0) or result.poses_reached == 0
    for k, row in enumerate(result.waypoints):
        position, rotation = kin.pose_error(robot, result.q[row], poses[k])
        assert position <= 1e-9 * max(1.0, robot.length_scale()) and rotation <= 1e-9
    steps = np.abs(np.diff(result.q, axis=0))
    assert steps.size == 0 or steps.max() <= BOUNDS["max_joint_step"] + 1e-12
    for k, (first, last) in enumerate(zip(result.waypoints, result.waypoints[1:], strict=False)):
        # the rows from pose k to pose k + 1 lie on the straight segment between their positions, and
        # the joint-interpolated motion between two rows within max_deviation of it
        pa, pb = poses[k][:3, 3], poses[k + 1][:3, 3]
        scale = max(1.0, robot.length_scale())
        for row in range(first, last + 1):
            assert off_segment(kin.fk(robot, result.q[row])[:3, 3], pa, pb) <= 1e-9 * scale
        for row in range(first, last):
            middle = kin.fk(robot, (result.q[row] + result.q[row + 1]) / 2)[:3, 3]
            assert off_segment(middle, pa, pb) <= BOUNDS["max_deviation"] + 1e-9
    assert result.ok == (result.poses_reached == len(poses))
    for event in result.events:
        q = result.q[-1] if len(result.q) else q0
        if event.kind == "singular":
            s = np.linalg.svd(kin.jacobian(robot, q), compute_uv=False)
            assert s[-1] <= 2e-3 * s[0], s
        elif event.kind == "limit":
            lo, hi = np.array(robot.limits_or_default()).T
            assert np.min(np.minimum(np.abs(q - lo), np.abs(q - hi))) <= 1e-3
        else:
            assert event.kind in ("unreachable", "jump")


@pytest.mark.parametrize("name, backend", [("puma560", "python"), ("ur5", "c"), ("ufactory_xarm6", "c")])
@settings(max_examples=8, deadline=None, derandomize=True)
@given(
    st.integers(0, 2**32 - 1),
    st.floats(0.01, 0.15),
    st.floats(0.0, 0.5),
)
def test_random_straight_paths_hold_the_branch(name, backend, seed, length, turn):
    robot = load_spec(ROOT / "specs" / f"{name}.yaml")
    solver = load_generated(name) if backend == "python" else load_c_solver(name)
    rng = np.random.default_rng(seed)
    q0 = kin.random_configuration(robot, rng)
    T0 = kin.fk(robot, q0)
    T1 = T0.copy()
    direction = rng.normal(size=3)
    T1[:3, 3] += length * robot.length_scale() * direction / np.linalg.norm(direction)
    axis = Rotation.random(random_state=seed).as_rotvec()
    T1[:3, :3] = Rotation.from_rotvec(turn * axis / np.linalg.norm(axis)).as_matrix() @ T0[:3, :3]
    poses = motion.straight_line(T0, T1, 8)
    result = motion.follow(solver, poses, q0, **BOUNDS)
    check_path(solver, robot, poses, q0, result)
    FOLLOWED.append(result.ok)


FOLLOWED: list[bool] = []  # which random paths were followed to the end (the test's own count)


@pytest.mark.parametrize("name, backend", [("puma560", "c"), ("ufactory_xarm6", "c"), ("franka_panda", "c")])
@settings(max_examples=8, deadline=None, derandomize=True)
@given(st.integers(0, 2**32 - 1))
def test_a_path_made_by_a_regular_motion_is_followed_to_the_end(name, backend, seed):
    """Poses along a joint-space line q0 + t·Δ whose Jacobian stays well conditioned (σ ratio above
    0.02): a branch goes on through all of them, so the path is followed to the end."""
    robot = load_spec(ROOT / "specs" / f"{name}.yaml")
    solver = load_c_solver(name)
    rng = np.random.default_rng(seed)
    lo, hi = np.array(robot.limits_or_default()).T

    def regular(q) -> bool:
        s = np.linalg.svd(kin.jacobian(robot, q), compute_uv=False)
        return s[-1] > 0.02 * s[0]

    for _ in range(100):  # a line away from singular configurations (those are the other test's)
        q0 = lo + (hi - lo) * (0.2 + 0.6 * rng.random(robot.dof))
        line = [q0 + t * rng.uniform(-0.3, 0.3, robot.dof) for t in np.linspace(0.0, 1.0, 9)]
        if all(regular(q) for q in line):
            break
    else:
        raise AssertionError("no regular line found")
    poses = [kin.fk(robot, q) for q in line]
    result = motion.follow(solver, poses, q0, **BOUNDS)
    assert result.ok, result.events
    check_path(solver, robot, poses, q0, result)


def test_a_path_through_the_wrist_singularity_stops_there():
    """The Puma's wrist bend through zero along a straight line: the branch cannot go on without a
    wrist flip, so the path stops at the singular configuration (no joint step above the bound)."""
    robot = load_spec(ROOT / "specs" / "puma560.yaml")
    solver = load_generated("puma560")
    qa = np.array([0.2, -0.5, 0.3, 0.4, 0.3, 0.1])
    qb = qa.copy()
    qb[4] = -0.3
    poses = motion.straight_line(kin.fk(robot, qa), kin.fk(robot, qb), 20)
    result = motion.follow(solver, poses, qa, **BOUNDS)
    assert not result.ok and result.events[0].kind == "singular" and result.poses_reached == 10
    assert abs(result.q[-1][4]) < 1e-3
    check_path(solver, robot, poses, qa, result)


def test_a_path_out_of_reach_stops_where_it_leaves():
    robot = load_spec(ROOT / "specs" / "ur5.yaml")
    solver = load_c_solver("ur5")
    q0 = np.array([0.3, -1.2, 1.4, -0.4, 1.2, 0.2])
    T0 = kin.fk(robot, q0)
    T1 = T0.copy()
    T1[:3, 3] *= 4.0
    poses = motion.straight_line(T0, T1, 30)
    result = motion.follow(solver, poses, q0, **BOUNDS)
    assert not result.ok and result.events[0].kind in ("unreachable", "singular")
    assert 0 < result.poses_reached < len(poses)
    reach = max(np.linalg.norm(kin.fk(robot, row)[:3, 3]) for row in result.q)
    assert reach < np.linalg.norm(T1[:3, 3])
    check_path(solver, robot, poses, q0, result)


def test_a_redundant_arm_follows_a_path_nearest_its_start():
    """The Panda through C: each waypoint solved by the seed search from the last configuration."""
    robot = load_spec(ROOT / "specs" / "franka_panda.yaml")
    solver = load_c_solver("franka_panda")
    q0 = np.array([0.1, -0.4, 0.2, -2.0, 0.1, 1.8, 0.6])
    T0 = kin.fk(robot, q0)
    T1 = T0.copy()
    T1[:3, 3] += [0.05, 0.08, -0.04]
    poses = motion.straight_line(T0, T1, 10)
    result = motion.follow(solver, poses, q0, **BOUNDS)
    assert result.ok
    check_path(solver, robot, poses, q0, result)


def _cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "ikgen.cli", *args], capture_output=True, text=True)


def test_the_path_command_writes_the_path_whole_or_not_at_all(tmp_path):
    spec = str(ROOT / "specs" / "puma560.yaml")
    robot = load_spec(spec)
    q0 = [0.2, -0.5, 0.3, 0.4, 0.6, 0.1]
    T0, T1 = kin.fk(robot, q0), kin.fk(robot, [0.4, -0.3, 0.5, 0.2, 0.5, 0.3])
    start, end = json.dumps(T0.tolist()), json.dumps(T1.tolist())
    for suffix in (".csv", ".json", ".npz"):
        target = tmp_path / f"path{suffix}"
        done = _cli(
            "path",
            spec,
            "--from",
            start,
            "--to",
            end,
            "--steps",
            "6",
            "--q0",
            " ".join(map(str, q0)),
            "-o",
            str(target),
        )
        assert done.returncode == 0, done.stderr
        if suffix == ".csv":
            q = np.loadtxt(target, delimiter=",", skiprows=1)
        elif suffix == ".json":
            q = np.array(json.loads(target.read_text())["q"])
        else:
            q = np.load(target)["q"]
        assert np.allclose(q[0], q0) and np.allclose(kin.fk(robot, q[-1]), T1, atol=1e-9)
    far = T1.copy()
    far[:3, 3] *= 10
    target = tmp_path / "far.csv"
    done = _cli("path", spec, "--from", start, "--to", json.dumps(far.tolist()), "-o", str(target))
    assert done.returncode == 2 and done.stderr.count("\n") == 1 and "unreachable" in done.stderr
    assert not target.exists() and list(tmp_path.glob("*.csv")) == [tmp_path / "path.csv"]
    planar = str(ROOT / "specs" / "planar_2r.yaml")  # a position task: the bounds compare whole poses
    done = _cli("path", planar, "--from", start, "--to", end)
    assert done.returncode == 2 and "task" in done.stderr and done.stderr.count("\n") == 1
    for option, value in (("--max-joint-step", "0"), ("--max-deviation", "-1"), ("--max-rotation", "nan")):
        done = _cli("path", spec, "--from", start, "--to", end, option, value)
        assert (
            done.returncode == 2
            and done.stderr.startswith(f"error: {option}")
            and done.stderr.count("\n") == 1
        )
    sheared = [[1, 0.5, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [5, 5, 5, 5]]
    done = _cli("path", spec, "--from", start, "--to", json.dumps(sheared))
    assert done.returncode == 2 and done.stderr.startswith("error: --to: not a rigid transform")
    archive = tmp_path / "archive.npy"  # an .npz archive under an .npy name
    with archive.open("wb") as handle:
        np.savez(handle, poses=np.array([T0, T1]))
    done = _cli("path", spec, "--poses", str(archive))
    assert done.returncode == 2 and "archive.npy" in done.stderr and done.stderr.count("\n") == 1
    bad = tmp_path / "bad.json"
    bad.write_text("[[1, 2, 3]]")
    done = _cli("path", spec, "--poses", str(bad))
    assert done.returncode == 2 and "bad.json" in done.stderr and "Traceback" not in done.stderr
