"""Arms nobody has seen: random geometries of each class, generated and solved on both backends.

Geometry comes from seeded random axes and offsets, constrained only by the class (three axes through
one point, three parallel axes); the generator must recognise the class from the numbers alone.
"""

from __future__ import annotations

import numpy as np
import pytest
from support import assert_backends_agree, check_random_solver, unit

import ikgen
from ikgen import kinematics as kin
from ikgen.generate import build
from ikgen.model import Joint, Robot


def random_arm(kind: str, seed: int) -> Robot:
    """A random 6R arm of one class: ``spherical`` (general 3R + a wrist at the tip), ``spherical_base``
    (the wrist at the base), ``three_parallel`` (2 ∥ 3 ∥ 4, axes 5 and 6 skew), ``three_parallel_meeting``
    (axes 5 and 6 meeting), ``parallel_base`` (1 ∥ 2 ∥ 3, axes 5 and 6 meeting), ``parallel_tip``
    (4 ∥ 5 ∥ 6, axes 1 and 2 meeting). Parallel axes get random senses (h4 = −h2 is as parallel as
    h4 = h2)."""
    rng = np.random.default_rng(seed)
    H = np.array([unit(rng.standard_normal(3)) for _ in range(6)])
    P = rng.uniform(-0.5, 0.5, (7, 3))
    if kind == "spherical":
        P[4] = P[5] = 0.0
    elif kind == "spherical_base":
        P[1] = P[2] = 0.0
    elif kind == "parallel_base":
        H[1], H[2] = H[0] * rng.choice([-1, 1]), H[0] * rng.choice([-1, 1])
        P[5] = rng.uniform(-0.4, 0.4) * H[4]
    elif kind == "parallel_tip":
        H[4], H[5] = H[3] * rng.choice([-1, 1]), H[3] * rng.choice([-1, 1])
        P[1] = rng.uniform(-0.4, 0.4) * H[0]
    else:
        H[2], H[3] = H[1] * rng.choice([-1, 1]), H[1] * rng.choice([-1, 1])
        if kind == "three_parallel_meeting":
            P[5] = rng.uniform(-0.4, 0.4) * H[4]
    return Robot(name=f"{kind}_{seed}", H=H, P=P, joints=tuple(Joint(f"j{i + 1}") for i in range(6)))


PATTERNS = {
    "spherical": "wrist-centre split: RRR with axes 1 and 2 skew",
    "spherical_base": "reversed chain: wrist-centre split",
    "three_parallel": "three parallel axes 2 ∥ 3 ∥ 4, skew axes 5 and 6",
    "three_parallel_meeting": "three parallel axes 2 ∥ 3 ∥ 4, axes 5 and 6 meeting",
    "parallel_base": "three parallel axes 1 ∥ 2 ∥ 3, axes 5 and 6 meeting",
    "parallel_tip": "reversed chain: three parallel axes 1 ∥ 2 ∥ 3, axes 5 and 6 meeting",
}


def check_solver(robot: Robot, solver, samples: int, seed: int) -> None:
    """A 6R arm: at most 8 solutions at a generic pose, in pairs."""
    check_random_solver(robot, solver, samples, seed, 8, even=True)


@pytest.mark.parametrize("seed", [11, 12])
@pytest.mark.parametrize("kind", sorted(PATTERNS))
def test_random_arms_are_classified_and_solved(kind, seed):
    robot = random_arm(kind, seed)
    generated = build(robot)
    assert generated.plan.pattern.startswith(PATTERNS[kind])
    check_solver(robot, generated.module, 60, seed)


@pytest.mark.parametrize("kind", sorted(PATTERNS))
def test_random_arms_in_c_agree_with_python(kind):
    robot = random_arm(kind, 21)
    python, c = build(robot).module, ikgen.compile(robot)
    check_solver(robot, c, 40, 22)
    assert_backends_agree(robot, python, c, 23)


@pytest.mark.slow
@pytest.mark.parametrize("seed", range(30, 60))
@pytest.mark.parametrize("kind", sorted(PATTERNS))
def test_many_random_arms(kind, seed):
    robot = random_arm(kind, seed)
    check_solver(robot, build(robot).module, 100, seed)


def _wrapped_gap(a, b) -> float:
    d = np.asarray(a, dtype=float) - np.asarray(b, dtype=float)
    return float(np.abs(np.remainder(d + np.pi, 2 * np.pi) - np.pi).max())


@pytest.mark.parametrize("backend, seed", [("python", 5), ("c", 6)])
def test_parallel_base_axis_6_along_the_base_axes(backend, seed):
    """Axis 6 along the parallel base axes (h6 = h1 at q = 0, so at q4 = q5 = 0): θ = q1 + q2 + q3
    and q6 turn together about k. Exactly there the set is an infinite family flagged on joint 3 whose
    member meets the pose; from 1e-3 rad down to 1e-9 off it every solution is exact, and the
    generating configuration is among them wherever the set is reported finite (to 1e-6, plus the
    pose's rounding amplified by the distance to the singularity)."""
    robot = random_arm("parallel_base", seed)
    H = robot.H.copy()
    H[5] = H[0] * np.random.default_rng(seed).choice([-1, 1])
    robot = Robot(name=f"pb_{seed}", H=H, P=robot.P, joints=robot.joints)
    generated = build(robot)
    assert generated.plan.pattern.startswith(PATTERNS["parallel_base"])
    solver = generated.module if backend == "python" else ikgen.compile(robot)
    rng = np.random.default_rng(seed + 100)
    for offset in (0.0, 1e-9, 1e-7, 1e-5, 1e-3):
        for _ in range(4):
            q = rng.uniform(-np.pi, np.pi, 6)
            q[3], q[4] = 0.0, offset * rng.choice([-1, 1])
            T = kin.fk(robot, q)
            result = solver.solve_all(T.tolist(), ignore_limits=True)
            assert result.solutions, (offset, q)
            scale = robot.length_scale()
            for s in result.solutions:
                position, rotation = kin.pose_error(robot, s, T)
                assert position <= 1e-9 * scale and rotation <= 1e-9, (offset, q, s)
            if offset == 0.0:
                assert result.status == "infinite" and 2 in result.free_joints, (q, result.status)
            elif result.status == "finite":  # the pose fixes q only to its rounding over the distance
                near = 1e-6 + 1e-13 / offset
                assert min(_wrapped_gap(s, q) for s in result.solutions) < near, (offset, q)


def oblique_wrist_arm(seed: int) -> Robot:
    """A Puma-type arm (axes 2 ∥ 3, closed in square roots) carrying a spherical wrist of three random
    axes: its middle angle's two roots meet at a fold (where h4ᵀ·rot5·h6 is extreme), not at a
    wrist-straight family."""
    rng = np.random.default_rng(seed)
    H = np.array([[0, 0, 1], [0, 1, 0], [0, 1, 0], *(unit(rng.standard_normal(3)) for _ in range(3))])
    P = np.array([[0, 0, 0.3], [0.05, 0, 0], [0, 0, 0.4], [0.35, 0, 0.03], [0, 0, 0], [0, 0, 0]])
    P = np.vstack([P, [0.1, 0.02, 0.05]])  # the tool
    return Robot(name=f"oblique_{seed}", H=H, P=P, joints=tuple(Joint(f"j{i + 1}") for i in range(6)))


@pytest.mark.parametrize("seed", [0, 1, 2, 3])
def test_an_oblique_wrist_next_to_its_fold_gives_q_back(seed):
    """Targets with the middle wrist angle 1e-10 to 1e-5 from the fold, on either side: the middle
    angle's discriminant is written with |h4 × R h6| (two factors, each exact to its rounding), and
    one that the arm's rounding puts a little below zero is still followed, so q comes back (within
    1e-6: at the fold the two roots are one candidate). Before, 5 of 192 such targets missed q, one
    with no solution at all."""
    robot = oblique_wrist_arm(seed)
    solver = build(robot).module
    h4, h5, h6 = robot.H[3:]
    fold = np.arctan2(h4 @ np.cross(h5, h6), h4 @ h6 - (h5 @ h6) * (h4 @ h5))
    rng = np.random.default_rng(seed)
    for side in (fold, fold + np.pi):
        for eps in (1e-10, 1e-9, 1e-8, 1e-7, 1e-6, 1e-5):
            for sign in (1.0, -1.0):
                q = rng.uniform(-2.0, 2.0, 6)
                q[4] = side + sign * eps
                T = kin.fk(robot, q)
                result = solver.solve_all(T.tolist(), ignore_limits=True)
                assert all(max(kin.pose_error(robot, s, T)) <= 1e-9 for s in result.solutions)
                assert any(kin.same_configuration(robot, s, q, 1e-6) for s in result.solutions), (q, result)


@pytest.mark.parametrize("backend", ["python", "c"])
def test_a_skew_wrist_ur_next_to_a_straight_elbow_is_solved(backend):
    """A UR-type arm (2 ∥ 3 ∥ 4) with skew axes 5 and 6, its elbow 0 to 1e-5 from straight: the
    elbow's discriminant, computed after the base angle and the wrist, is below zero by more than
    its band there, and was dropped (no solution for poses up to 2e-6 from straight); it is now
    followed at the tangent and polished onto the pose, which gives q back within the distance the
    two merged roots lie apart."""
    robot = random_arm("three_parallel", 8102)
    solver = build(robot).module if backend == "python" else ikgen.compile(robot)
    q0 = np.array([1.983520247664278, -1.0033406265310987, -1.2383031291827105, 1.1547682064875922,
                   -2.9128924971397248, -0.7232678065457829])  # fmt: skip
    for eps in (0.0, 1e-12, 1e-9, 1e-7, -1e-6, 1e-6, 3e-6, 1e-5):
        q = q0.copy()
        q[2] += eps
        T = kin.fk(robot, q)
        result = solver.solve_all(T.tolist(), ignore_limits=True)
        assert result.solutions and all(max(kin.pose_error(robot, s, T)) <= 1e-9 for s in result.solutions)
        assert any(kin.same_configuration(robot, s, q, max(1e-5, 30 * abs(eps))) for s in result.solutions)
