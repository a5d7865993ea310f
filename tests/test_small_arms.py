"""The small arms' closed forms: random geometries of each family, recognised from the numbers alone
and solved on both backends, and the singular families of the shipped arms.

* roll-across split (translation_direction5d): a yaw, three parallel pitches and a roll whose axis
  carries the tool point, the constrained direction off the roll axis;
* pointing head (direction3d): two revolute axes, any offsets;
* ray wrist split (ray4d): a planar 2R and a two-axis wrist whose centre is on the tool's line;
* turn among slides (translation_xy_orientation3d): one turn about z among slides in the plane;
* the position families PRP (slide, revolute, slide) and RRP with axes 1 ∥ 2 and a slide across them.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st
from support import ROOT, assert_backends_agree, check_random_solver, load_c_solver, load_generated, unit

import ikgen
from ikgen import kinematics as kin
from ikgen.generate import build
from ikgen.spec import load_spec, robot_from_dict


def roll_across_arm(seed: int):
    """Random axes and offsets with h2 ∥ h3 ∥ h4 (random senses), the tool point on axis 5 and a
    random tool direction: the only structure the family needs."""
    rng = np.random.default_rng(seed)
    h1, h2, h5 = (unit(rng.standard_normal(3)) for _ in range(3))
    H = [h1, h2, h2 * rng.choice([-1, 1]), h2 * rng.choice([-1, 1]), h5]
    P = rng.uniform(-0.3, 0.3, (6, 3))
    P[5] = rng.uniform(0.05, 0.2) * h5  # the tool point on the roll axis
    data = {
        "name": f"roll_across_{seed}",
        "task": {"type": "translation_direction5d", "local_direction": unit(rng.standard_normal(3)).tolist()},
        "hp": {"H": [h.tolist() for h in H], "P": P.tolist()},
    }
    return robot_from_dict(data)


def pointing_head(seed: int):
    """Two random axes with random offsets and a random tool direction (direction3d)."""
    rng = np.random.default_rng(seed)
    data = {
        "name": f"pointing_{seed}",
        "task": {"type": "direction3d", "local_direction": unit(rng.standard_normal(3)).tolist()},
        "hp": {
            "H": [unit(rng.standard_normal(3)).tolist() for _ in range(2)],
            "P": rng.uniform(-0.3, 0.3, (3, 3)).tolist(),
        },
    }
    return robot_from_dict(data)


def position_arm(kinds: str, seed: int):
    """Random axes and offsets for the position task, joint kinds ``kinds`` (R or P); for RRP the
    first two axes parallel (random senses), the slide random (across them)."""
    rng = np.random.default_rng(seed)
    H = [unit(rng.standard_normal(3)) for _ in range(3)]
    if kinds == "RRP":
        H[1] = H[0] * rng.choice([-1, 1])
    data = {
        "name": f"{kinds.lower()}_{seed}",
        "task": {"type": "translation3d"},
        "hp": {"H": [h.tolist() for h in H], "P": rng.uniform(-0.3, 0.3, (4, 3)).tolist()},
        "joints": [
            {"name": f"j{i + 1}", "type": "revolute" if k == "R" else "prismatic"}
            for i, k in enumerate(kinds)
        ],
    }
    return robot_from_dict(data)


def ray_arm(seed: int):
    """A random planar 2R (axes 1 ∥ 2, random senses) carrying two random wrist axes that meet, the
    tool point on the line through their meeting point along a random tool direction (ray4d)."""
    rng = np.random.default_rng(seed)
    h1, h3, h4 = (unit(rng.standard_normal(3)) for _ in range(3))
    d = unit(rng.standard_normal(3))
    P = rng.uniform(-0.3, 0.3, (5, 3))
    P[3] = 0.0  # axis 4 through axis 3's point: the wrist centre
    P[4] = rng.uniform(0.05, 0.2) * d
    data = {
        "name": f"ray_{seed}",
        "task": {"type": "ray4d", "local_direction": d.tolist()},
        "hp": {
            "H": [h1.tolist(), (h1 * rng.choice([-1, 1])).tolist(), h3.tolist(), h4.tolist()],
            "P": P.tolist(),
        },
    }
    return robot_from_dict(data)


def turn_among_slides(seed: int):
    """A planar chain of two random slides in the xy plane and one turn about z, the turn first or
    between the slides (RPP or PRP), for the planar position-and-heading task."""
    rng = np.random.default_rng(seed)
    kinds = ("RPP", "PRP")[seed % 2]
    H = [
        [0.0, 0.0, 1.0] if k == "R" else unit(np.append(rng.standard_normal(2), 0.0)).tolist() for k in kinds
    ]
    data = {
        "name": f"turn_among_slides_{seed}",
        "task": {"type": "translation_xy_orientation3d"},
        "hp": {"H": H, "P": rng.uniform(-0.3, 0.3, (4, 3)).tolist()},
        "joints": [
            {"name": f"j{i + 1}", "type": "revolute" if k == "R" else "prismatic"}
            for i, k in enumerate(kinds)
        ],
    }
    return robot_from_dict(data)


FAMILIES = {
    "roll-across split": (roll_across_arm, 8),
    "pointing head": (pointing_head, 2),
    "ray wrist split": (ray_arm, 4),
    "turn among slides": (turn_among_slides, 1),
    "position: PRP": (lambda seed: position_arm("PRP", seed), 2),
    "position: RRP with axes 1 ∥ 2": (lambda seed: position_arm("RRP", seed), 2),
}


check_solver = check_random_solver


@pytest.mark.parametrize("seed", [1, 2, 3])
@pytest.mark.parametrize("family", sorted(FAMILIES))
def test_random_geometries_are_recognised_and_solved(family, seed):
    make, most = FAMILIES[family]
    robot = make(seed)
    generated = build(robot)
    assert generated.plan.pattern.startswith(family)
    assert generated.plan.max_solutions == most
    check_solver(robot, generated.module, 60, seed, most)


@pytest.mark.parametrize("family", sorted(FAMILIES))
def test_random_geometries_in_c_agree_with_python(family):
    make, most = FAMILIES[family]
    robot = make(7)
    python, c = build(robot).module, ikgen.compile(robot)
    check_solver(robot, c, 30, 8, most)
    assert_backends_agree(robot, python, c, 9)


@pytest.mark.parametrize("backend", ["python", "c"])
def test_finger_direction_along_the_pitch_axes_is_a_family_kept_in_reach(backend):
    """WidowX 250 with the roll at 0: the fingers open along the pitch axes, so every pitch sum keeps
    the roll axis across them (status infinite, the wrist pitch free); the representative keeps the
    planar 2R in reach, so the pose is solved even where the sum at its free value would not reach."""
    name = "interbotix_wx250"
    robot = load_spec(ROOT / "specs" / f"{name}.yaml")
    solver = load_generated(name) if backend == "python" else load_c_solver(name)
    rng = np.random.default_rng(4)
    for _ in range(20):
        q = kin.random_configuration(robot, rng)
        q[4] = 0.0
        T = kin.fk(robot, q)
        result = solver.solve_all(T.tolist(), ignore_limits=True)
        assert result.status == "infinite" and 3 in result.free_joints, q
        assert result.solutions
        for s in result.solutions:
            assert max(kin.pose_error(robot, s, T)) < 1e-9
        # q is inside the limits: so is some member of its family (found by the walk into the limits
        # where the closed form's representatives are outside them)
        limited = solver.solve_all(T.tolist())
        assert limited.status == "infinite" and limited.solutions, q
        for s in limited.solutions:
            assert max(kin.pose_error(robot, s, T)) < 1e-9
            limits = robot.limits_or_default()
            assert all(lo - 1e-12 <= v <= hi + 1e-12 for v, (lo, hi) in zip(s, limits, strict=True))


@pytest.mark.parametrize("backend", ["python", "c"])
def test_pointing_beyond_the_tilt_limit_has_no_solution_within_the_limits(backend):
    """The pointer's tilt stops 80° down: the beam straight down (along the pan axis, where the pan
    is free) is solved by the closed form, and dropped by the limits."""
    name = "pan_tilt_pointer"
    solver = load_generated(name) if backend == "python" else load_c_solver(name)
    down = [[0.0, 0.0, 1.0, 0.0], [0.0, 1.0, 0.0, 0.0], [-1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0]]
    assert len(solver.solve(down)) == 0
    unlimited = solver.solve_all(down, ignore_limits=True)
    assert unlimited.status == "infinite" and unlimited.free_joints == [0]
    assert all(abs(s[1] - math.pi / 2) < 1e-9 for s in unlimited.solutions)


@pytest.mark.parametrize("backend", ["python", "c"])
def test_a_hole_axis_along_the_arms_plane_is_a_family(backend):
    """The drilling arm with its drill horizontal (head turn ±π/2): the hole's axis lies in the plane
    the planar 2R moves the head in, so every head centre along it is a member of a family; the one
    reported keeps the 2R in reach and reaches the target."""
    name = "drilling_4axis"
    robot = load_spec(ROOT / "specs" / f"{name}.yaml")
    solver = load_generated(name) if backend == "python" else load_c_solver(name)
    rng = np.random.default_rng(6)
    for _ in range(10):
        q = kin.random_configuration(robot, rng)
        q[2] = rng.choice([-1.0, 1.0]) * math.pi / 2
        T = kin.fk(robot, q)
        result = solver.solve_all(T.tolist(), ignore_limits=True)
        assert result.status == "infinite" and result.singular and result.solutions, q
        for s in result.solutions:
            assert max(kin.pose_error(robot, s, T)) < 1e-9


@pytest.mark.parametrize("backend", ["python", "c"])
@pytest.mark.parametrize("eps", [0.0, 1e-12, 1e-10, 1e-9, 1e-8, 1e-7, 1e-5])
@pytest.mark.parametrize(
    "name, q0, move",
    [
        ("pan_tilt_pointer", [0.3, math.pi / 2], [0.0, 1.0]),  # the beam eps from the pan axis
        ("cylindrical_prp", [0.5, 0.4, -0.15], [0.0, 0.0, 1.0]),  # the tool eps from the column axis
    ],
)
def test_targets_next_to_the_axis_keep_their_solutions(name, q0, move, eps, backend):
    """Between exactly singular (a free pan or turn: infinite) and generic (two solutions), every
    target is solved to 1e-9: the discriminants are sums of squares, so none falls in a dead band."""
    robot = load_spec(ROOT / "specs" / f"{name}.yaml")
    solver = load_generated(name) if backend == "python" else load_c_solver(name)
    q = np.array(q0) + eps * np.array(move)
    T = kin.fk(robot, q)
    result = solver.solve_all(T.tolist(), ignore_limits=True)
    assert result.solutions and result.status == ("infinite" if eps == 0.0 else "finite"), result
    for s in result.solutions:
        assert max(kin.pose_error(robot, s, T)) < 1e-9
    if eps >= 1e-10:
        assert any(kin.same_configuration(robot, s, q, 1e-6) for s in result.solutions)


@pytest.mark.parametrize("backend", ["python", "c"])
@settings(max_examples=25, deadline=None, derandomize=True)
@given(
    st.lists(st.floats(-1.5, 1.5), min_size=4, max_size=4),
    st.floats(-12.0, -3.0),
    st.sampled_from([1.0, -1.0]),
    st.booleans(),
)
def test_a_wrist_next_to_its_singular_direction_keeps_every_posture(backend, q, exponent, sign, back):
    """arm_5dof with its wrist pitch 1e-12 to 1e-3 from 0 or π (the tool direction next to the roll
    axis): the pitch's discriminant is a sum of squares (the direction's components across the roll
    axis), so no arm posture falls in a dead band where 1 − cos² of a cosine rounded to 1 is 0. q's
    posture is among the exact solutions; from 1e-9 on, where the roll is known to 1e-7, q itself."""
    robot = load_spec(ROOT / "specs" / "arm_5dof.yaml")
    q = np.array([*q, (math.pi if back else 0.0) + sign * 10.0**exponent])
    T = kin.fk(robot, q)
    solver = load_generated("arm_5dof") if backend == "python" else load_c_solver("arm_5dof")
    result = solver.solve_all(T.tolist(), ignore_limits=True)
    for s in result.solutions:
        assert max(kin.pose_error(robot, s, T)) < 1e-9
    posture = [0, 1, 2, 4]
    turned = [np.abs(np.angle(np.exp(1j * (np.array(s) - q))))[posture] for s in result.solutions]
    assert any(max(d) <= 1e-6 for d in turned), result
    if exponent >= -9:
        assert result.status == "finite"
        assert any(kin.same_configuration(robot, s, q, 1e-6) for s in result.solutions)


def xy_table_with_turn(slide_angle: float):
    """A PRP x–y table: a slide along x, a turn about z, a slide at ``slide_angle`` from x."""
    data = {
        "name": "prp_table",
        "task": {"type": "translation_xy_orientation3d"},
        "hp": {
            "H": [[1, 0, 0], [0, 0, 1], [math.cos(slide_angle), math.sin(slide_angle), 0]],
            "P": [[0, 0, 0], [0.1, 0, 0], [0.1, 0.05, 0], [0.05, 0, 0]],
        },
        "joints": [{"name": "x", "type": "prismatic"}, {"name": "t"}, {"name": "r", "type": "prismatic"}],
    }
    return robot_from_dict(data)


@pytest.mark.parametrize("slide_angle", [-1.0, -0.4, -2.3])
def test_a_turn_among_slides_is_recognised_whatever_the_slides_angle(slide_angle):
    """The slides' span is tested at several turns, so no angle between the slides is refused because
    one test angle turns them parallel."""
    robot = xy_table_with_turn(slide_angle)
    generated = build(robot)
    assert generated.plan.pattern.startswith("turn among slides")
    check_solver(robot, generated.module, 30, 1, 1)


@pytest.mark.parametrize("backend", ["python", "c"])
@pytest.mark.parametrize("eps", [0.0, 1e-13, 1e-11, 1e-7])
def test_slides_turned_parallel_are_a_flagged_family(eps, backend):
    """At the turn where the second slide is parallel to the first the two slides trade off (an
    infinite family, reported by a member); next to it the one solution is exact."""
    robot = xy_table_with_turn(-0.7)
    solver = build(robot).module if backend == "python" else ikgen.compile(robot)
    q = [0.2, 0.7 + eps, 0.3]
    T = kin.fk(robot, q)
    result = solver.solve_all(T.tolist(), ignore_limits=True)
    assert result.solutions
    for s in result.solutions:
        assert max(kin.pose_error(robot, s, T)) < 1e-9
    if eps <= 1e-13:
        assert result.status == "infinite" and result.singular
    if eps >= 1e-7:  # nearer, the pose's rounding moves the slides by about ε over the angle
        assert any(kin.same_configuration(robot, s, q, 1e-6) for s in result.solutions)


@pytest.mark.parametrize("backend", ["python", "c"])
def test_the_family_trace_finds_a_window_narrower_than_its_step(backend):
    """WidowX 250 with the roll at 0 (a family, the wrist pitch free) and the shoulder's limits a window
    of 1 mrad around the generating configuration: the trace steps over it and bisects into it."""
    rng = np.random.default_rng(5)
    for _ in range(3):
        spec = yaml.safe_load((ROOT / "specs" / "interbotix_wx250.yaml").read_text())
        robot = robot_from_dict(spec)
        q = kin.random_configuration(robot, rng)
        q[4] = 0.0
        spec["joints"][1]["limits"] = [float(q[1] - 5e-4), float(q[1] + 5e-4)]
        robot = robot_from_dict(spec)
        solver = (
            build(robot, check=False).module if backend == "python" else ikgen.compile(robot, check=False)
        )
        T = kin.fk(robot, q)
        result = solver.solve_all(T.tolist())
        assert result.status == "infinite" and result.solutions, q
        for s in result.solutions:
            assert max(kin.pose_error(robot, s, T)) < 1e-9
            assert q[1] - 5e-4 - 1e-12 <= s[1] <= q[1] + 5e-4 + 1e-12
