"""The numeric methods of ikgen.numeric, each on its own, and the restart loop."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from support import ROOT

from ikgen import kinematics as kin
from ikgen import numeric
from ikgen.spec import load_spec, robot_from_dict

UR5 = load_spec(ROOT / "specs" / "ur5.yaml")
PUMA = load_spec(ROOT / "specs" / "puma560.yaml")
ZYY = load_spec(ROOT / "specs" / "zyy_3r.yaml")
PANDA = robot_from_dict(
    {
        "name": "panda_test",
        "task": "transform6d",
        "dh": {
            "convention": "modified",
            "alpha": [0, -math.pi / 2, math.pi / 2, math.pi / 2, -math.pi / 2, math.pi / 2, math.pi / 2],
            "a": [0, 0, 0, 0.0825, -0.0825, 0, 0.088],
            "d": [0.333, 0, 0.316, 0, 0.384, 0, 0],
        },
        "tool": {"xyz": [0, 0, 0.107]},
        "joints": [
            {"limits": [-2.8973, 2.8973]},
            {"limits": [-1.7628, 1.7628]},
            {"limits": [-2.8973, 2.8973]},
            {"limits": [-3.0718, -0.0698]},
            {"limits": [-2.8973, 2.8973]},
            {"limits": [-0.0175, 3.7525]},
            {"limits": [-2.8973, 2.8973]},
        ],
    }
)
angles = st.tuples(*[st.floats(-3.0, 3.0)] * 3)


@settings(max_examples=60, deadline=None, derandomize=True)
@given(angles, st.floats(0.0, math.pi))
def test_rotation_vector_inverts_rodrigues_up_to_pi(direction, angle):
    axis = np.array(direction)
    if np.linalg.norm(axis) < 1e-3:
        return
    axis /= np.linalg.norm(axis)
    w = numeric.rotation_vector(kin.rot(axis, angle))
    R = kin.rot(w, np.linalg.norm(w)) if np.linalg.norm(w) > 0 else np.eye(3)
    assert np.abs(R - kin.rot(axis, angle)).max() < 1e-9


def test_task_error_is_the_jacobian_direction():
    """For a small joint step dq, e(q) ≈ J(q)·dq when the target is fk(q + dq)."""
    rng = np.random.default_rng(0)
    q = kin.random_configuration(UR5, rng)
    dq = 1e-6 * rng.standard_normal(6)
    e = numeric.task_error(UR5, q, kin.fk(UR5, q + dq))
    assert np.abs(e - kin.task_jacobian(UR5, q) @ dq).max() < 1e-10


@pytest.mark.parametrize("robot", [UR5, PUMA, PANDA], ids=lambda r: r.name)
def test_newton_converges_from_a_nearby_start_to_the_common_tolerance(robot):
    rng = np.random.default_rng(1)
    for _ in range(10):
        q = kin.random_configuration(robot, rng)
        T = kin.fk(robot, q)
        start = np.clip(q + 0.2 * rng.standard_normal(robot.dof), *np.array(robot.limits_or_default()).T)
        result = numeric.newton(robot, T, start)
        assert result.converged, result
        assert result.position_error <= 1e-10 and result.rotation_error <= 1e-10
        assert max(kin.pose_error(robot, result.q, T)) <= 1e-9


def test_newton_never_leaves_the_joint_limits():
    rng = np.random.default_rng(2)
    lo, hi = np.array(PANDA.limits_or_default()).T
    for _ in range(10):
        T = kin.fk(PANDA, kin.random_configuration(PANDA, rng))
        result = numeric.newton(PANDA, T, kin.random_configuration(PANDA, rng))
        assert np.all(result.q >= lo - 1e-12) and np.all(result.q <= hi + 1e-12)


def test_null_space_preference_moves_a_redundant_arm_without_moving_the_tool():
    rng = np.random.default_rng(3)
    q = kin.random_configuration(PANDA, rng)
    T = kin.fk(PANDA, q)
    reference = numeric.mid_range(PANDA)
    plain = numeric.newton(PANDA, T, q + 0.05)
    preferred = numeric.newton(PANDA, T, q + 0.05, preference=lambda x: x - reference, max_iterations=200)
    assert plain.converged and preferred.converged
    assert np.linalg.norm(preferred.q - reference) < np.linalg.norm(plain.q - reference)


def test_ccd_brings_the_tool_point_close_and_newton_finishes():
    rng = np.random.default_rng(4)
    close = 0
    for _ in range(10):
        T = kin.fk(ZYY, kin.random_configuration(ZYY, rng))
        start = numeric.mid_range(ZYY)
        before = np.linalg.norm(kin.fk(ZYY, start)[:3, 3] - T[:3, 3])
        q = numeric.ccd(ZYY, T, start, sweeps=20)
        close += np.linalg.norm(kin.fk(ZYY, q)[:3, 3] - T[:3, 3]) < 0.01 * before
        assert numeric.newton(ZYY, T, q).converged
    assert close >= 8


@pytest.mark.parametrize("method", ["newton", "ccd+newton", "ipopt"])
def test_restarts_find_reachable_targets_and_spend_the_budget_on_unreachable_ones(method):
    rng = np.random.default_rng(5)
    for _ in range(5):
        T = kin.fk(UR5, kin.random_configuration(UR5, rng))
        report = numeric.solve_with_restarts(UR5, T, budget=20, method=method, seed=1)
        assert report.found and max(kin.pose_error(UR5, report.solutions[0], T)) <= 1e-9
    far = np.eye(4)
    far[:3, 3] = [3.0, 0.0, 0.0]
    report = numeric.solve_with_restarts(UR5, far, budget=6, method=method)
    assert not report.found and report.attempts == 6 and "whole budget" in report.message


def test_ipopt_solver_is_built_once_and_solves_many_targets():
    solver = numeric.IpoptSolver(PUMA)
    rng = np.random.default_rng(6)
    solved = 0
    for _ in range(5):
        q = kin.random_configuration(PUMA, rng)
        result = solver.solve(kin.fk(PUMA, q), numeric.mid_range(PUMA))
        solved += result.converged
        if result.converged:
            assert max(kin.pose_error(PUMA, result.q, kin.fk(PUMA, q))) <= 1e-9
    assert solved >= 3  # a cold start from mid-range; restarts cover the rest


def test_orientation_task_error_and_newton():
    """rotation3d: the error is the rotation vector alone, and Newton meets it from a cold start."""
    robot = load_spec(ROOT / "specs" / "gimbal_3r.yaml")
    rng = np.random.default_rng(12)
    for _ in range(5):
        q = kin.random_configuration(robot, rng)
        T = kin.fk(robot, q)
        T[:3, 3] += 1.0  # the position is not part of the task
        assert numeric.task_error(robot, q, T).shape == (3,)
        assert np.abs(numeric.task_error(robot, q, T)).max() < 1e-12
        report = numeric.solve_with_restarts(robot, T, budget=10)
        assert report.found and kin.pose_error(robot, report.solutions[0], T)[1] < 1e-9


# ---------------------------------------------------------------------------------------------
# Planar arms from singular starts (Lynch & Park's planar 4R), joint weights, CCD on planar tasks.


def planar(lengths, task: str = "translation_xy2d"):
    """A planar nR arm: every axis z, link i of length lengths[i] along x at q = 0."""
    n = len(lengths)
    hp = {"H": [[0, 0, 1]] * n, "P": [[0, 0, 0]] + [[float(v), 0, 0] for v in lengths]}
    return robot_from_dict({"name": f"planar{n}r", "task": task, "hp": hp})


PLANAR_4R = planar([1, 1, 1, 1])


def xy_target(x: float, y: float, z: float = 0.0) -> np.ndarray:
    T = np.eye(4)
    T[:3, 3] = [x, y, z]
    return T


def turned(a, b) -> np.ndarray:
    """|a − b| joint by joint, modulo 2π (every joint of these arms is revolute)."""
    return np.abs([math.remainder(v, 2 * math.pi) for v in np.asarray(a) - np.asarray(b)])


def test_newton_on_the_textbook_4r_from_the_straight_arm_stays_within_a_turn():
    """The textbook's pitfall: from q = 0 (singular) towards (2, 0.001), a fixed 1e-6 damping took
    the joints to |q| = 265 rad; the adaptive damping, the step cap and the wrap keep them in [−π, π]."""
    T = xy_target(2.0, 0.001)
    result = numeric.newton(PLANAR_4R, T, np.zeros(4))
    assert result.converged, result
    assert np.abs(result.q).max() <= math.pi
    assert max(kin.pose_error(PLANAR_4R, result.q, T)) <= 1e-9


@st.composite
def planar_problem(draw):
    """(arm, straight start, target inside the reach annulus, off the start's line)."""
    lengths = draw(st.lists(st.floats(0.1, 2.0), min_size=2, max_size=7))
    inner, outer = max(0.0, 2 * max(lengths) - sum(lengths)), sum(lengths)
    radius = inner + (outer - inner) * draw(st.floats(0.01, 0.99))
    heading = draw(st.floats(-math.pi, math.pi))
    # on the straight arm's own line the error has no gradient at all (a saddle no local method leaves)
    off = draw(st.sampled_from([-1.0, 1.0])) * draw(st.floats(1e-4, math.pi - 1e-4))
    start = np.zeros(len(lengths))
    start[0] = heading
    angle = heading + off
    target = xy_target(radius * math.cos(angle), radius * math.sin(angle), draw(st.floats(-1.0, 1.0)))
    return planar(lengths), start, target


@settings(max_examples=80, deadline=None, derandomize=True)
@given(planar_problem())
def test_newton_from_a_straight_planar_arm_converges_without_running_away(problem):
    robot, start, T = problem
    result = numeric.newton(robot, T, start)
    assert result.converged, result
    assert np.abs(result.q).max() <= math.pi  # continuous joints wrapped; no runaway
    assert max(kin.pose_error(robot, result.q, T)) <= 1e-9


@settings(max_examples=60, deadline=None, derandomize=True)
@given(st.lists(st.floats(-3.0, 3.0), min_size=1, max_size=8), st.floats(0.01, 3.0))
def test_cap_step_keeps_the_direction_and_bounds_the_length(values, max_step):
    dq = np.array(values)
    scale = np.linspace(1.0, 0.25, dq.size)
    capped = numeric.cap_step(dq, scale, max_step)
    assert np.linalg.norm(scale * capped) <= max_step * (1 + 1e-12)
    assert np.allclose(capped, dq) or np.isclose(np.linalg.norm(scale * capped), max_step)
    assert abs(np.dot(capped, dq)) >= np.linalg.norm(capped) * np.linalg.norm(dq) * (1 - 1e-12)


@settings(max_examples=60, deadline=None, derandomize=True)
@given(st.integers(0, 2**31 - 1), st.integers(0, 4), st.floats(1.5, 1e4))
def test_weighted_step_is_the_textbook_formula_and_a_heavier_joint_moves_less(seed, k, heavier):
    """Δq = W⁻¹Jᵀ(JW⁻¹Jᵀ + λ²I)⁻¹e; raising w_k never makes |Δq_k| larger."""
    rng = np.random.default_rng(seed)
    J, e, w = rng.standard_normal((3, 5)), rng.standard_normal(3), rng.uniform(0.5, 2.0, 5)
    damping = 0.1
    step = numeric.weighted_damped_step(J, e, damping, w)
    Wi = np.diag(1.0 / w)
    assert np.allclose(step, Wi @ J.T @ np.linalg.solve(J @ Wi @ J.T + damping**2 * np.eye(3), e))
    w_heavy = w.copy()
    w_heavy[k] *= heavier
    assert abs(numeric.weighted_damped_step(J, e, damping, w_heavy)[k]) <= abs(step[k]) + 1e-12


def test_newton_weights_are_joint_weights_and_a_heavy_joint_moves_less():
    """Weight 100 on one joint of the redundant 4R: both solves converge, and the heavy joint
    travels less than it does unweighted (wherever the unweighted solve moves it at all)."""
    rng = np.random.default_rng(13)
    ratios = []
    for _ in range(30):
        q0 = rng.uniform(-math.pi, math.pi, 4)
        T = kin.fk(PLANAR_4R, q0 + rng.uniform(-0.2, 0.2, 4))
        k = int(rng.integers(4))
        weights = np.ones(4)
        weights[k] = 100.0
        plain = numeric.newton(PLANAR_4R, T, q0)
        heavy = numeric.newton(PLANAR_4R, T, q0, weights=weights)
        assert plain.converged and heavy.converged, (plain, heavy)
        assert max(kin.pose_error(PLANAR_4R, heavy.q, T)) <= 1e-9
        moved, moved_heavy = turned(plain.q, q0)[k], turned(heavy.q, q0)[k]
        if moved > 0.01:
            assert moved_heavy < moved
            ratios.append(moved_heavy / moved)
    assert len(ratios) >= 20 and np.median(ratios) < 0.1


def test_newton_refuses_weights_that_are_not_one_per_joint():
    with pytest.raises(ValueError, match="4 positive joint weights"):
        numeric.newton(PLANAR_4R, xy_target(2.0, 0.5), np.zeros(4), weights=[1.0, 1.0])
    with pytest.raises(ValueError, match="positive"):
        numeric.newton(PLANAR_4R, xy_target(2.0, 0.5), np.zeros(4), weights=[1.0, 0.0, 1.0, 1.0])


@pytest.mark.parametrize("task", ["translation_xy2d", "translation_xy_orientation3d"])
def test_ccd_moves_a_planar_arm_onto_its_target(task):
    """The target's z (which the planar task ignores) does not stop CCD: it closes the xy gap."""
    robot = planar([1.0, 0.8, 0.6, 0.4], task)
    rng = np.random.default_rng(14)
    for _ in range(10):
        T = kin.fk(robot, kin.random_configuration(robot, rng))
        T[2, 3] = 0.7
        start = rng.uniform(-math.pi, math.pi, 4)
        q = numeric.ccd(robot, T, start, sweeps=50)
        gap, gap_before = (np.linalg.norm(kin.fk(robot, x)[:2, 3] - T[:2, 3]) for x in (q, start))
        assert gap < 0.01 * gap_before


def test_ccd_newton_runs_ccd_on_a_planar_task_and_converges(monkeypatch):
    calls = []
    plain_ccd = numeric.ccd
    monkeypatch.setattr(numeric, "ccd", lambda *a, **k: calls.append(1) or plain_ccd(*a, **k))
    T = xy_target(2.0, 0.001, 0.5)
    report = numeric.solve_with_restarts(PLANAR_4R, T, method="ccd+newton", first=np.zeros(4), budget=1)
    assert calls, "CCD was skipped"
    assert report.found and max(kin.pose_error(PLANAR_4R, report.solutions[0], T)) <= 1e-9


def test_ccd_newton_says_why_on_a_task_with_no_point():
    robot = load_spec(ROOT / "specs" / "gimbal_3r.yaml")  # rotation3d: CCD has no point to move
    with pytest.raises(ValueError, match="rotation3d places none"):
        numeric.solve_with_restarts(robot, np.eye(4), method="ccd+newton")
    with pytest.raises(ValueError, match="unknown method"):
        numeric.solve_with_restarts(robot, np.eye(4), method="gradient")
