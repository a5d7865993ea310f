"""Task types (ikgen.tasks): their rows, their Jacobians, the spec syntax, and solvers for each.

Per task type: the Newton Jacobian is the derivative of the rows, a configuration meets its own
target, every solution a generated solver returns meets the constraint to 1e-9, and where the solver
is analytic the configuration that produced the target is among the solutions.
"""

from __future__ import annotations

import copy

import numpy as np
import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from support import ROOT

from ikgen import kinematics as kin
from ikgen import numeric
from ikgen.backends.python import load_module, render_python
from ikgen.derive import derive
from ikgen.spec import SpecError, robot_from_dict
from ikgen.tasks import NumberOps

PUMA = yaml.safe_load((ROOT / "specs" / "puma560.yaml").read_text())

# One spec `task:` per task type (and variants), all on the Puma's six joints.
TASKS = {
    "transform6d": "transform6d",
    "translation3d": {"type": "translation3d", "local_point": [0.0, 0.05, 0.1]},
    "rotation3d": "rotation3d",
    "direction3d": {"type": "direction3d", "local_direction": [0, 0, 1]},
    "ray4d": {"type": "ray4d", "local_direction": [1, 0, 0]},
    "lookat3d": {"type": "lookat3d", "local_direction": [0, 1, 1]},
    "translation_direction5d": {"type": "translation_direction5d"},
    "translation_xy2d": "translation_xy2d",
    "translation_xy_orientation3d": "translation_xy_orientation3d",
    "axis_angle_z": {"type": "translation_axis_angle4d", "axis": "z"},
    "axis_angle_x_from_z": {"type": "translation_axis_angle4d", "axis": "x", "reference": "z"},
    "axis_angle_y_from_x": {"type": "translation_axis_angle4d", "axis": "y", "local_direction": [0, 1, 0]},
    "translation_local_global6d": {"type": "translation_local_global6d", "local_point": [0, 0, 0.12]},
    "plane_from_target": {"type": "plane", "normal": [0, 1, 1]},
    "plane_fixed": {"type": "plane", "height": 0.2},
    "cup_place": [
        {"type": "direction3d", "local_point": [0, 0, -0.05]},
        {"type": "plane", "local_point": [0, 0, -0.05], "height": 0.1},
    ],
    "elbow_and_tool": [
        {"type": "translation3d", "link": "elbow", "local_point": [0.2, 0, 0]},
        {"type": "translation3d"},
    ],
}


def puma_with(task) -> object:
    data = copy.deepcopy(PUMA)
    data["task"] = task
    return robot_from_dict(data, f"puma_{task if isinstance(task, str) else 'task'}.yaml")


# Orientation as a rotation vector with the geometric ω rows: the rows' derivative only at the target
# (the derivative of log at the identity), which is where Newton converges.
ROTATION_VECTOR = {"transform6d", "rotation3d", "translation_local_global6d"}


@pytest.mark.parametrize("name", TASKS)
def test_newton_jacobian_is_the_derivative_of_the_rows(name):
    """J·Δq ≈ −Δe: central differences of e(q) = target − current against task_error's J, at the
    target's configuration and (rows other than rotation vectors) anywhere."""
    robot = puma_with(TASKS[name])
    rng = np.random.default_rng(1)
    exact_only_at_target = any(c.kind in ROTATION_VECTOR for c in robot.task.constraints)
    for k in range(6):
        reached = numeric.reachable_target(robot, kin.random_configuration(robot, rng))
        if reached is None:
            continue
        q, T = reached
        if k % 2 and not exact_only_at_target:
            q = kin.random_configuration(robot, rng)
        e, J = kin.task_error(robot, q, T)
        h = 1e-6
        numeric_J = np.zeros_like(J)
        for i in range(robot.dof):
            dq = np.zeros(robot.dof)
            dq[i] = h
            numeric_J[:, i] = -(kin.task_error(robot, q + dq, T)[0] - kin.task_error(robot, q - dq, T)[0]) / (
                2 * h
            )
        assert J.shape == (len(e), robot.dof)
        np.testing.assert_allclose(J, numeric_J, atol=1e-6, rtol=1e-5)


@pytest.mark.parametrize("name", TASKS)
def test_a_configuration_meets_its_own_target(name):
    robot = puma_with(TASKS[name])
    rng = np.random.default_rng(2)
    for _ in range(5):
        reached = numeric.reachable_target(robot, kin.random_configuration(robot, rng))
        if reached is None:
            continue
        q, T = reached
        pos, rot = kin.task_residual(robot, q, T)
        assert np.abs(np.concatenate([pos, rot])).max(initial=0.0) < 1e-10
        assert max(kin.pose_error(robot, q, T)) < 1e-10
        # and a different configuration does not (the task constrains something)
        other = kin.random_configuration(robot, rng)
        assert max(kin.pose_error(robot, other, T)) > 1e-6


def test_rows_and_dimensions_add_up_when_stacked():
    robot = puma_with(TASKS["cup_place"])
    assert robot.task.dimension == 3 and robot.task.kind == "direction3d+plane"
    assert len(robot.task.targets) == 1  # same link and local point: one target pose
    robot = puma_with(TASKS["elbow_and_tool"])
    assert robot.task.dimension == 6 and len(robot.task.targets) == 2
    q = kin.random_configuration(robot, np.random.default_rng(3))
    frames = kin.task_frames(robot, q)
    assert frames.shape == (2, 4, 4)
    # the elbow frame's point does not move with the wrist joints
    moved = q.copy()
    moved[3:] += 0.5
    np.testing.assert_allclose(kin.task_frames(robot, moved)[0][:3, 3], frames[0][:3, 3], atol=1e-14)


def test_angle_rows_wrap_and_measure_from_the_reference():
    """translation_axis_angle4d about z from x: ψ = atan2(u_y, u_x); across ±π the row stays small."""
    robot = puma_with(TASKS["axis_angle_z"])
    c = robot.task.constraints[0]
    R = kin.rot((0, 0, 1), np.pi - 0.01)
    Rt = kin.rot((0, 0, 1), -np.pi + 0.01)
    _, rows = c.residual(R, np.zeros(3), Rt, np.zeros(3), NumberOps)
    assert rows[0] == pytest.approx(-0.02, abs=1e-12)
    ref = puma_with(TASKS["axis_angle_x_from_z"]).task.constraints[0]
    assert ref.angle_axes == ("x", "z") and ref.direction == (0.0, 0.0, 1.0)


def _generated(robot, method="auto"):
    plan = derive(robot, method=method)
    return plan, load_module(render_python(plan))


@pytest.mark.parametrize("name", TASKS)
def test_every_solution_meets_the_constraint(name):
    """The Puma's generated solver for each task (closed form or numeric) on seeded targets."""
    robot = puma_with(TASKS[name])
    plan, module = _generated(robot)

    @settings(max_examples=6, deadline=None, derandomize=True, suppress_health_check=list(HealthCheck))
    @given(st.integers(0, 10**6))
    def run(seed):
        reached = numeric.reachable_target(
            robot, kin.random_configuration(robot, np.random.default_rng(seed))
        )
        if reached is None:
            return
        q, T = reached
        result = module.solve_all(T.tolist(), ignore_limits=True)
        assert result.solutions, (name, q)
        for s in result.solutions:
            assert max(kin.pose_error(robot, s, T)) < 1e-9
        if plan.method == "closed form" and not kin.is_singular(robot, q, 1e-7):
            free = result.free_joints  # a joint turning about the direction the task fixes is free
            assert any(kin.same_configuration(robot, s, q, free=free) for s in result.solutions)

    run()


def test_closed_forms_serve_points_of_the_tool_frame():
    """A local point of the tool frame is the same arm with its tool point there: still analytic."""
    plan = derive(puma_with(TASKS["translation_local_global6d"]))
    assert plan.method == "closed form" and plan.pattern.startswith("wrist-centre split"), plan.pattern
    data = yaml.safe_load((ROOT / "specs" / "zyy_3r.yaml").read_text())
    data["task"] = {"type": "translation3d", "local_point": [0.05, 0.02, 0.1]}
    assert derive(robot_from_dict(data, "zyy.yaml")).method == "closed form"


def _scara(axis: str, reference: str | None, slide_last: bool) -> object:
    """A SCARA whose parallel axes run along `axis` (a wall-mounted one for x), heading about it."""
    a = {"x": [1, 0, 0], "y": [0, 1, 0], "z": [0, 0, 1]}[axis]
    b = {"x": [0, 1, 0], "y": [0, 0, 1], "z": [1, 0, 0]}[axis]  # the arm stretches along b
    arm1, arm2 = [0.35 * v for v in b], [0.25 * v for v in b]
    revolute = {"axis": a, "limits": [-3.0, 3.0]}
    slide = {"type": "prismatic", "axis": [-v for v in a], "limits": [0, 0.3]}
    chain = [
        {"name": "j1", "xyz": [0.1 * v for v in a], **revolute},
        {"name": "j2", "xyz": arm1, **revolute},
    ]
    if slide_last:
        chain += [{"name": "j3", "xyz": arm2, **revolute}, {"name": "j4", **slide}]
    else:
        chain += [{"name": "j3", "xyz": arm2, **slide}, {"name": "j4", **revolute}]
    task = {"type": "translation_axis_angle4d", "axis": axis}
    if reference:
        task["reference"] = reference
    data = {
        "name": "scara",
        "task": task,
        "chain": chain,
        "tool": {"xyz": [0.02, 0.01, -0.03], "rpy": [0.3, 0.2, 0.1]},
    }
    return robot_from_dict(data, "scara.yaml")


@pytest.mark.parametrize(
    "axis, reference, slide_last",
    [("z", None, False), ("z", "y", True), ("x", None, True), ("y", "x", False)],
)
def test_scara_heading_split_any_axis(axis, reference, slide_last):
    robot = _scara(axis, reference, slide_last)
    plan, module = _generated(robot)
    assert plan.pattern.startswith(f"heading split about {axis}")
    rng = np.random.default_rng(4)
    for _ in range(40):
        q, T = numeric.reachable_target(robot, kin.random_configuration(robot, rng))
        solutions = module.solve(T.tolist(), ignore_limits=True)
        assert len(solutions) == 2
        assert all(max(kin.pose_error(robot, s, T)) < 1e-9 for s in solutions)
        assert any(kin.same_configuration(robot, s, q) for s in solutions)


def test_numeric_solver_of_a_branching_chain_in_c():
    """The spider's C solver: three feet, one target pose each, solutions on all three."""
    from support import load_c_solver

    robot = robot_from_dict(yaml.safe_load((ROOT / "specs" / "spider_planar.yaml").read_text()), "s.yaml")
    solver = load_c_solver("spider_planar")
    rng = np.random.default_rng(5)
    for _ in range(10):
        q, T = numeric.reachable_target(robot, kin.random_configuration(robot, rng))
        assert T.shape == (3, 4, 4)
        (s,) = solver.solve(T.tolist())
        assert max(kin.pose_error(robot, s, T)) < 1e-9
    with pytest.raises(ValueError, match="3 4x4 target poses"):
        solver.solve(np.eye(4).tolist())


def test_ipopt_serves_every_task():
    for name in ("lookat3d", "axis_angle_z", "cup_place", "elbow_and_tool"):
        robot = puma_with(TASKS[name])
        q, T = numeric.reachable_target(robot, kin.random_configuration(robot, np.random.default_rng(6)))
        result = numeric.IpoptSolver(robot).solve(T, q + 0.05)
        assert result.converged and max(kin.pose_error(robot, result.q, T)) < 1e-9


# ---------------------------------------------------------------------------------------------
# The spec syntax.


@pytest.mark.parametrize(
    "task, path, reason",
    [
        ({"type": "translation3d", "axis": "z"}, "task.axis", "not a parameter of translation3d"),
        (
            {"type": "translation_axis_angle4d", "axis": "z", "reference": "z"},
            "task.reference",
            "must differ",
        ),
        ({"type": "translation_axis_angle4d", "axis": "w"}, "task.axis", "expected 'x', 'y' or 'z'"),
        ({"type": "direction3d", "link": "wrist9"}, "task.link", "unknown joint 'wrist9'"),
        ({"type": "direction3d", "local_direction": [0, 0, 0]}, "task.local_direction", "zero"),
        ([{"type": "plane"}, {"type": "plane", "normal": [1, 2]}], "task[1].normal", "expected 3 numbers"),
        ([], "task", "at least one constraint"),
        (["transform6d", "translation3d"], "task", "over-constrained"),
    ],
)
def test_task_errors_name_the_field(task, path, reason):
    with pytest.raises(SpecError) as err:
        puma_with(task)
    assert err.value.path == path and reason in err.value.reason, str(err.value)


def test_parent_must_come_earlier():
    data = yaml.safe_load((ROOT / "specs" / "spider_planar.yaml").read_text())
    data["chain"][3]["parent"] = "knee_c"
    with pytest.raises(SpecError, match=r"chain\[3\]\.parent: the parent must come earlier"):
        robot_from_dict(data, "s.yaml")


def test_palletiser_keeps_the_flange_level():
    """Passive joint = −(shoulder + elbow) in every solution; the flange only turns about z."""
    robot = robot_from_dict(yaml.safe_load((ROOT / "specs" / "palletiser_4axis.yaml").read_text()), "p.yaml")
    assert robot.task_dimension == 5 and robot.couplings == [(3, ((1, -1.0), (2, -1.0)), 0.0)]
    plan, module = _generated(robot)
    assert plan.pattern.startswith("level-flange palletiser")
    rng = np.random.default_rng(7)
    for _ in range(30):
        q, T = numeric.reachable_target(robot, kin.random_configuration(robot, rng))
        solutions = module.solve(T.tolist(), ignore_limits=True)
        assert any(kin.same_configuration(robot, s, q) for s in solutions)
        for s in solutions:
            assert abs(np.remainder(s[3] + s[1] + s[2] + np.pi, 2 * np.pi) - np.pi) < 1e-9
            R = np.array(kin.fk(robot, s))[:3, :3]
            assert abs(R[2, 2] + 1.0) < 1e-12  # the flange faces straight down


def test_passive_joint_errors():
    data = yaml.safe_load((ROOT / "specs" / "palletiser_4axis.yaml").read_text())
    data["joints"][3]["mimic"] = {"joints": ["j2", "level"]}
    with pytest.raises(SpecError, match=r"joints\[3\]\.mimic\.joints\[1\]: 'level' is not an active joint"):
        robot_from_dict(data, "p.yaml")
    data["joints"][3]["mimic"] = {"joints": ["j2", "j3"], "multipliers": [-1]}
    with pytest.raises(SpecError, match="multipliers: expected 2 numbers"):
        robot_from_dict(data, "p.yaml")


@pytest.mark.parametrize("order", ["RPP", "PPR"])
@pytest.mark.parametrize("tilt", [0.0, 0.4])
def test_one_revolute_two_slides(order, tilt):
    """Cylindrical positioners (and the slides-first order), the turn axis tilted off the slides."""
    R = {"type": "revolute", "axis": [0, float(np.sin(tilt)), float(np.cos(tilt))], "limits": [-3, 3]}
    lift = {"type": "prismatic", "axis": [0, 0, 1], "limits": [0, 0.5]}
    reach = {"type": "prismatic", "axis": [1, 0, 0.2], "limits": [0.1, 0.6]}
    joints = [R, lift, reach] if order == "RPP" else [lift, reach, R]
    chain = [dict(j, name=f"j{i}", xyz=[0.05 * i, 0.02, 0.1]) for i, j in enumerate(joints)]
    data = {"name": "cyl", "task": "translation3d", "chain": chain, "tool": {"xyz": [0.1, 0.03, -0.05]}}
    robot = robot_from_dict(data, "cyl.yaml")
    plan, module = _generated(robot)
    assert plan.pattern.startswith("position: one revolute and two slides")
    rng = np.random.default_rng(9)
    for _ in range(40):
        q, T = numeric.reachable_target(robot, kin.random_configuration(robot, rng))
        solutions = module.solve(T.tolist(), ignore_limits=True)
        assert len(solutions) == 2 and all(max(kin.pose_error(robot, s, T)) < 1e-9 for s in solutions)
        assert any(kin.same_configuration(robot, s, q) for s in solutions)


@pytest.mark.parametrize("task", ["translation_xy2d", "translation_xy_orientation3d"])
def test_slide_then_revolute_in_the_plane(task):
    """A PR chain (the slide carries the turning axis), alone and under the heading split (PRR)."""
    chain = [
        {"name": "s", "type": "prismatic", "axis": [1, 0.3, 0], "limits": [-1, 1]},
        {"name": "r", "xyz": [0.1, 0.2, 0], "axis": [0, 0, 1]},
    ]
    if task == "translation_xy_orientation3d":
        chain.append({"name": "r2", "xyz": [0.3, 0, 0], "axis": [0, 0, 1]})
    robot = robot_from_dict(
        {"name": "pr", "task": task, "chain": chain, "tool": {"xyz": [0.25, 0.05, 0]}}, "pr.yaml"
    )
    plan, module = _generated(robot)
    assert "PR (slide, then revolute)" in plan.pattern
    rng = np.random.default_rng(10)
    for _ in range(40):
        q, T = numeric.reachable_target(robot, kin.random_configuration(robot, rng))
        solutions = module.solve(T.tolist(), ignore_limits=True)
        assert all(max(kin.pose_error(robot, s, T)) < 1e-9 for s in solutions)
        assert any(kin.same_configuration(robot, s, q) for s in solutions)


def test_youbot_roll_is_free_and_the_rest_is_found():
    """translation_direction5d along the roll axis: the roll keeps the direction, so it is free."""
    robot = robot_from_dict(yaml.safe_load((ROOT / "specs" / "youbot_arm.yaml").read_text()), "y.yaml")
    plan, module = _generated(robot)
    assert "roll free" in plan.pattern
    rng = np.random.default_rng(8)
    for _ in range(30):
        q, T = numeric.reachable_target(robot, kin.random_configuration(robot, rng))
        result = module.solve_all(T.tolist(), ignore_limits=True)
        assert result.status == "infinite" and result.free_joints == [4]
        assert all(max(kin.pose_error(robot, s, T)) < 1e-9 for s in result.solutions)
        assert any(
            np.allclose(np.remainder(np.array(s[:4]) - q[:4] + np.pi, 2 * np.pi) - np.pi, 0, atol=1e-7)
            for s in result.solutions
        )
        # a direction out of the arm's vertical plane is unreachable
        off = T.copy()
        off[:3, :3] = kin.rot((1, 0, 0), 0.3) @ off[:3, :3]
        off[:3, :3] = kin.rot(off[:3, 2], 0.0) @ off[:3, :3]
        assert all(
            max(kin.pose_error(robot, s, off)) < 1e-9 for s in module.solve(off.tolist(), ignore_limits=True)
        )
