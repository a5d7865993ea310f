"""Forward kinematics, Jacobians, singularity and pose-error helpers."""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st
from support import ROOT

from ikgen.kinematics import (
    fk,
    fk_batch,
    is_singular,
    jacobian,
    pose_error,
    random_configuration,
    rot,
    rpy_matrix,
    singular_values,
    skew,
    task_jacobian,
)
from ikgen.model import Joint, Robot, Task
from ikgen.spec import robot_from_dict
from ikgen.symbolic_kinematics import fk_symbolic, joint_symbols

PI2 = math.pi / 2

PUMA = robot_from_dict(
    {
        "name": "puma560",
        "dh": {
            "convention": "standard",
            "alpha": [PI2, 0, -PI2, PI2, -PI2, 0],
            "a": [0, 0.4318, 0.0203, 0, 0, 0],
            "d": [0, 0, 0.15005, 0.4318, 0, 0],
        },
        "tool": {"xyz": [0.01, 0.02, 0.1], "rpy": [0.1, 0.2, 0.3]},
    }
)


def planar_2r(task: str = "translation_xy2d") -> Robot:
    return robot_from_dict(
        {
            "name": "planar_2r",
            "task": task,
            "dh": {"convention": "standard", "alpha": [0, 0], "a": [1, 0.5], "d": [0, 0]},
        }
    )


def random_robot(seed: int, task: str = "transform6d") -> Robot:
    """A random chain: arbitrary axes and offsets, mixed joint kinds, some limits."""
    rng = np.random.default_rng(seed)
    n = int(rng.integers(6, 8)) if task == "transform6d" else int(rng.integers(3, 7))
    H = rng.normal(size=(n, 3))
    H /= np.linalg.norm(H, axis=1, keepdims=True)
    kinds = rng.choice(["revolute", "prismatic"], n, p=[0.75, 0.25])
    joints = tuple(Joint(f"j{i + 1}", str(k), (-2.0, 1.5) if i % 2 else None) for i, k in enumerate(kinds))
    return Robot(
        name="random",
        H=H,
        P=rng.uniform(-0.5, 0.5, (n + 1, 3)),
        joints=joints,
        R_tool=rot(rng.normal(size=3), rng.uniform(-3, 3)),
        task=Task(task),
    )


CYLINDRICAL = robot_from_dict(
    {
        "name": "cylindrical",
        "task": "translation3d",
        "chain": [
            {"axis": [0, 0, 1]},
            {"type": "prismatic", "xyz": [0, 0, 0.3], "axis": [0, 0, 1], "limits": [0, 1]},
            {
                "type": "prismatic",
                "xyz": [0, 0, 0.3],
                "rpy": [-PI2, 0, 0],
                "axis": [0, 0, 1],
                "limits": [0, 0.5],
            },
        ],
    }
)

ROBOTS = [PUMA, CYLINDRICAL, planar_2r(), random_robot(1), random_robot(2, "translation_xy_orientation3d")]
IDS = ["puma", "cylindrical", "planar_2r", "random6d", "random_xy_theta"]
SEEDED = settings(max_examples=25, deadline=None, derandomize=True)


# --- rotations --------------------------------------------------------------------------------


def test_skew_is_the_cross_product():
    v, w = np.array([0.3, -1.2, 2.0]), np.array([-0.7, 0.1, 0.4])
    np.testing.assert_allclose(skew(v) @ w, np.cross(v, w), atol=1e-15)


def test_rot_known_values():
    np.testing.assert_allclose(rot([0, 0, 1], PI2), [[0, -1, 0], [1, 0, 0], [0, 0, 1]], atol=1e-15)
    np.testing.assert_allclose(rot([2, 0, 0], PI2) @ [0, 1, 0], [0, 0, 1], atol=1e-15)  # axis is normalised
    np.testing.assert_allclose(rot([0, 1, 0], math.pi) @ [1, 0, 0], [-1, 0, 0], atol=1e-15)


@SEEDED
@given(
    axis=st.lists(st.floats(-1, 1), min_size=3, max_size=3).filter(lambda v: np.linalg.norm(v) > 0.1),
    angle=st.floats(-10, 10),
)
def test_rot_is_a_rotation_about_its_axis(axis, angle):
    R = rot(axis, angle)
    np.testing.assert_allclose(R.T @ R, np.eye(3), atol=1e-13)
    assert np.linalg.det(R) == pytest.approx(1.0)
    np.testing.assert_allclose(R @ axis, axis, atol=1e-13)
    np.testing.assert_allclose(rot(axis, angle) @ rot(axis, -angle), np.eye(3), atol=1e-13)


def test_rpy_is_z_y_x():
    r, p, y = 0.3, -0.4, 1.1
    expected = rot([0, 0, 1], y) @ rot([0, 1, 0], p) @ rot([1, 0, 0], r)
    np.testing.assert_allclose(rpy_matrix(r, p, y), expected, atol=1e-15)
    np.testing.assert_allclose(rpy_matrix(0, 0, y) @ [1, 0, 0], [math.cos(y), math.sin(y), 0], atol=1e-15)


# --- forward kinematics -----------------------------------------------------------------------


def test_planar_2r_worked_example():
    """L1 = 1, L2 = 0.5 at q = (π/2, −π/2): link 1 points along +y, link 2 back along +x."""
    T = fk(planar_2r(), [PI2, -PI2])
    np.testing.assert_allclose(T[:3, 3], [0.5, 1.0, 0.0], atol=1e-15)
    np.testing.assert_allclose(T[:3, :3], np.eye(3), atol=1e-15)
    np.testing.assert_allclose(fk(planar_2r(), [0, 0])[:3, 3], [1.5, 0, 0], atol=1e-15)


def test_prismatic_fk():
    T = fk(CYLINDRICAL, [PI2, 0.2, 0.4])  # rotate a quarter turn, up 0.2, out 0.4
    np.testing.assert_allclose(T[:3, 3], [-0.4, 0, 0.8], atol=1e-15)


def test_fk_at_zero_is_the_sum_of_offsets():
    for robot in ROBOTS:
        T = fk(robot, np.zeros(robot.dof))
        np.testing.assert_allclose(T[:3, 3], robot.tool_point(), atol=1e-15)
        np.testing.assert_allclose(T[:3, :3], robot.R_tool, atol=1e-15)


def test_fk_rejects_wrong_length():
    with pytest.raises(ValueError, match="expected 6 joint values"):
        fk(PUMA, [0, 0, 0])


@pytest.mark.parametrize("robot", ROBOTS, ids=IDS)
def test_fk_batch_matches_fk(robot):
    rng = np.random.default_rng(7)
    Q = np.array([random_configuration(robot, rng) for _ in range(50)])
    T = fk_batch(robot, Q)
    assert T.shape == (50, 4, 4)
    for q, Tq in zip(Q, T, strict=True):
        np.testing.assert_allclose(Tq, fk(robot, q), atol=1e-13, rtol=0)


@pytest.mark.parametrize(
    "robot", [PUMA, CYLINDRICAL, random_robot(3, "translation3d")], ids=["puma", "cylindrical", "random"]
)
def test_fk_symbolic_matches_fk(robot):
    T = fk_symbolic(robot)
    qs = joint_symbols(robot)
    assert T.shape == (4, 4) and T.free_symbols <= set(qs)
    f = sp.lambdify(qs, T, "numpy")
    rng = np.random.default_rng(11)
    for _ in range(10):
        q = random_configuration(robot, rng)
        np.testing.assert_allclose(np.array(f(*q), dtype=float), fk(robot, q), atol=1e-12, rtol=0)
    # subs with user symbols works too
    x = sp.symbols(f"x1:{robot.dof + 1}")
    q = rng.uniform(-1, 1, robot.dof)
    Tx = fk_symbolic(robot, x).subs(dict(zip(x, q, strict=True)))
    np.testing.assert_allclose(np.array(Tx.evalf(), dtype=float), fk(robot, q), atol=1e-12, rtol=0)


def test_fk_symbolic_keeps_exact_zeros():
    T = fk_symbolic(planar_2r())
    q1, q2 = joint_symbols(planar_2r())
    assert T[2, 3] == 0 and T[2, 2] == 1 and T[3, :] == sp.Matrix([[0, 0, 0, 1]])
    assert sp.simplify(T[0, 3] - (sp.cos(q1) + 0.5 * sp.cos(q1 + q2))) == 0


# --- Jacobians --------------------------------------------------------------------------------


def numeric_jacobian(robot: Robot, q: np.ndarray, h: float = 1e-6) -> np.ndarray:
    """Central differences: linear rows from ṗ, angular rows from vee(Ṙ Rᵀ)."""
    R = fk(robot, q)[:3, :3]
    J = np.zeros((6, robot.dof))
    for i in range(robot.dof):
        dq = np.zeros(robot.dof)
        dq[i] = h
        Tp, Tm = fk(robot, q + dq), fk(robot, q - dq)
        J[:3, i] = (Tp[:3, 3] - Tm[:3, 3]) / (2 * h)
        W = (Tp[:3, :3] - Tm[:3, :3]) / (2 * h) @ R.T
        J[3:, i] = [W[2, 1], W[0, 2], W[1, 0]]
    return J


@SEEDED
@given(seed=st.integers(0, 2**31 - 1))
def test_jacobian_matches_finite_differences(seed):
    robot = random_robot(seed)
    rng = np.random.default_rng(seed)
    q = random_configuration(robot, rng)
    np.testing.assert_allclose(jacobian(robot, q), numeric_jacobian(robot, q), atol=1e-7, rtol=0)


@pytest.mark.parametrize("robot", ROBOTS, ids=IDS)
def test_jacobian_matches_finite_differences_named(robot):
    q = random_configuration(robot, np.random.default_rng(5))
    J = jacobian(robot, q)
    assert J.shape == (6, robot.dof)
    np.testing.assert_allclose(J, numeric_jacobian(robot, q), atol=1e-7, rtol=0)


def test_prismatic_column_is_the_moving_axis():
    J = jacobian(CYLINDRICAL, [PI2, 0.1, 0.2])
    np.testing.assert_allclose(J[:, 1], [0, 0, 1, 0, 0, 0], atol=1e-15)
    np.testing.assert_allclose(J[:, 2], [-1, 0, 0, 0, 0, 0], atol=1e-15)


@pytest.mark.parametrize(
    "task, rows",
    [
        ("transform6d", [0, 1, 2, 3, 4, 5]),
        ("translation3d", [0, 1, 2]),
        ("translation_xy2d", [0, 1]),
    ],
)
def test_task_jacobian_rows(task, rows):
    robot = random_robot(4, task)
    q = random_configuration(robot, np.random.default_rng(0))
    np.testing.assert_array_equal(task_jacobian(robot, q), jacobian(robot, q)[rows])
    assert singular_values(robot, q).shape == (min(len(rows), robot.dof),)
    assert singular_values(robot, q, task=False).shape == (min(6, robot.dof),)


# --- singularities ----------------------------------------------------------------------------


def test_planar_2r_singular_when_stretched_or_folded():
    robot = planar_2r()
    assert is_singular(robot, [0.3, 0.0])
    assert is_singular(robot, [0.3, math.pi])
    assert not is_singular(robot, [0.3, 1.0])
    s = singular_values(robot, [0.3, 0.0])
    assert s[-1] < 1e-12 < s[0]


def test_puma_wrist_singularity():
    q = np.array([0.3, -0.5, 0.7, 0.4, 0.0, -0.2])
    assert is_singular(PUMA, q)
    q[4] = 0.6
    assert not is_singular(PUMA, q)
    q[4] = 1e-9
    assert is_singular(PUMA, q, tol=1e-6) and not is_singular(PUMA, q, tol=1e-12)


def test_too_few_joints_is_singular():
    robot = Robot("short", np.eye(3), np.zeros((4, 3)), tuple(Joint(f"j{i}") for i in range(3)))
    assert robot.task.dimension == 6
    assert is_singular(robot, [0.1, 0.2, 0.3])


# --- pose errors ------------------------------------------------------------------------------


def _shifted(T: np.ndarray, dp=(0.0, 0.0, 0.0), R: np.ndarray | None = None) -> np.ndarray:
    out = T.copy()
    out[:3, 3] += dp
    if R is not None:
        out[:3, :3] = out[:3, :3] @ R
    return out


def test_pose_error_transform6d():
    q = np.array([0.1, 0.2, -0.3, 0.4, 0.5, 0.6])
    T = fk(PUMA, q)
    assert pose_error(PUMA, q, T) == pytest.approx((0.0, 0.0), abs=1e-7)
    pos, ang = pose_error(PUMA, q, _shifted(T, (0.03, 0.0, -0.04), rot([1, 2, 3], 0.25)))
    assert pos == pytest.approx(0.05, abs=1e-15)
    assert ang == pytest.approx(0.25, abs=1e-12)
    assert pose_error(PUMA, q, _shifted(T, R=rot([0, 1, 1], math.pi)))[1] == pytest.approx(math.pi, abs=1e-12)
    assert pose_error(PUMA, q, _shifted(T, R=rot([0, 1, 1], 1e-9)))[1] == pytest.approx(1e-9, rel=1e-5)


def test_pose_error_position_tasks():
    robot = planar_2r()
    T = fk(robot, [0.4, 0.9])
    assert pose_error(robot, [0.4, 0.9], _shifted(T, (0.3, 0.4, 7.0), rot([1, 0, 0], 1.0))) == pytest.approx(
        (0.5, 0.0), abs=1e-15
    )
    q = [0.4, 0.1, 0.2]
    T = fk(CYLINDRICAL, q)
    assert pose_error(CYLINDRICAL, q, _shifted(T, (0.0, 0.3, 0.4), rot([0, 0, 1], 1.0))) == pytest.approx(
        (0.5, 0.0), abs=1e-15
    )


def test_pose_error_planar_heading():
    robot = robot_from_dict(
        {
            "name": "planar_3r",
            "task": "translation_xy_orientation3d",
            "hp": {"H": [[0, 0, 1]] * 3, "P": [[0, 0, 0], [1, 0, 0], [0.5, 0, 0], [0.2, 0, 0]]},
        }
    )
    q = [0.5, -0.2, 3.0]
    T = fk(robot, q)
    pos, heading = pose_error(robot, q, _shifted(T, (0.0, 0.0, 1.0), rot([0, 0, 1], 0.3)))
    assert pos == pytest.approx(0.0, abs=1e-15) and heading == pytest.approx(0.3, abs=1e-12)
    # heading differences wrap: −3.0 rad from 3.0 rad is 0.28 rad away
    target = _shifted(T, R=rot([0, 0, 1], 2 * math.pi - 0.28))
    assert pose_error(robot, q, target)[1] == pytest.approx(0.28, abs=1e-12)


# --- random configurations --------------------------------------------------------------------


def test_random_configuration_respects_limits():
    robot = random_robot(9)
    rng = np.random.default_rng(0)
    samples = np.array([random_configuration(robot, rng) for _ in range(500)])
    lo, hi = np.array(robot.limits_or_default()).T
    assert samples.shape == (500, robot.dof)
    assert np.all(samples >= lo) and np.all(samples <= hi)
    assert np.all(samples.min(axis=0) < lo + 0.1 * (hi - lo)) and np.all(
        samples.max(axis=0) > hi - 0.1 * (hi - lo)
    )
    a = random_configuration(robot, np.random.default_rng(3))
    np.testing.assert_array_equal(a, random_configuration(robot, np.random.default_rng(3)))


def test_singularity_is_relative_to_scale():
    tiny = robot_from_dict(
        {
            "name": "tiny",
            "task": "translation_xy2d",
            "hp": {"H": [[0, 0, 1]] * 2, "P": [[0, 0, 0], [1e-7, 0, 0], [5e-8, 0, 0]]},
        }
    )
    assert not is_singular(tiny, [0.3, 1.0])
    assert is_singular(tiny, [0.3, 0.0])


@pytest.mark.parametrize("name", ["puma560", "spider_planar", "gantry_3p3r", "cup_grasp"])
def test_the_one_walk_agrees_in_every_arithmetic(name):
    """kinematics.walk in numbers, in batches, in sympy and in CasADi (branching chains and slides
    included) gives the same task frames."""
    import casadi as ca

    from ikgen.kinematics import NumberAlgebra, frame_of, task_frames, walk
    from ikgen.numeric import _casadi_frames
    from ikgen.spec import load_spec
    from ikgen.symbolic_kinematics import SymbolAlgebra

    robot = load_spec(ROOT / "specs" / f"{name}.yaml")
    rng = np.random.default_rng(7)
    Q = rng.uniform(-1.0, 1.0, size=(5, robot.dof))
    steps = walk(robot, Q.T, NumberAlgebra)  # the batch
    x = ca.SX.sym("q", robot.dof)
    frames = _casadi_frames(robot, [x[i] for i in range(robot.dof)])
    qs = sp.symbols(f"x1:{robot.dof + 1}", real=True)
    symbolic = walk(robot, qs, SymbolAlgebra)
    for n, q in enumerate(Q):
        expected = task_frames(robot, q)
        for t, (link, l) in enumerate(robot.task.targets):
            R, p = frame_of(robot, steps, link, l, NumberAlgebra)
            assert np.allclose(R[n], expected[t][:3, :3], atol=1e-12) and np.allclose(
                p[n], expected[t][:3, 3], atol=1e-12
            )
            Rc, pc = (ca.Function("f", [x], [e])(q).full() for e in frames[(link, l)])
            assert np.allclose(Rc, expected[t][:3, :3], atol=1e-12) and np.allclose(
                pc.ravel(), expected[t][:3, 3], atol=1e-12
            )
            Rs, ps = frame_of(robot, symbolic, link, l, SymbolAlgebra)
            values = dict(zip(qs, q, strict=True))
            assert np.allclose(np.array(Rs.subs(values), dtype=float), expected[t][:3, :3], atol=1e-12)
            assert np.allclose(np.array(ps.subs(values), dtype=float).ravel(), expected[t][:3, 3], atol=1e-12)
    if robot.serial:
        assert np.allclose(fk_batch(robot, Q), [fk(robot, q) for q in Q], atol=1e-12)
