"""One representative per infinite family: at a singular wrist the flipped branch is a member of the
same family (q4 + π, −q5, q6 + π with q5 = 0), not a second solution."""

from __future__ import annotations

import functools

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from support import ROOT

import ikgen
from ikgen import kinematics as kin
from ikgen.generate import build
from ikgen.spec import load_spec, robot_from_dict


def _frame(seed: int) -> np.ndarray:
    q, _ = np.linalg.qr(np.random.default_rng(seed).standard_normal((3, 3)))
    return q


@functools.cache
def zyz_wrist(seed: int):
    """A rotation3d ZYZ-type wrist (h1 ∥ h3 ⟂ h2) in a random frame with random offsets: Python, C."""
    rng = np.random.default_rng(seed)
    R = _frame(seed)
    H = [R[:, 2], R[:, 1], R[:, 2] * rng.choice([-1.0, 1.0])]
    hp = {"H": [list(h) for h in H], "P": rng.uniform(-0.2, 0.2, (4, 3)).tolist()}
    robot = robot_from_dict({"name": f"zyz_{seed}", "task": "rotation3d", "hp": hp})
    return robot, build(robot).module, ikgen.compile(robot)


@functools.cache
def gantry():
    robot = load_spec(ROOT / "specs" / "gantry_3p3r.yaml")
    return robot, build(robot, check=False).module, ikgen.compile(robot, check=False)


def _same_family(robot, s, q, i: int, k: int) -> bool:
    """s and q differ only along the family of the aligned axes i and k: q_i ± q_k (and the middle
    joint) agree modulo 2π (the sign of h_i·h_k, reversed when the middle joint is turned by π)."""
    sign = float(np.sign(robot.H[i] @ robot.H[k])) * float(np.sign(np.cos(q[i + 1])))
    turn = np.remainder((s[i] + sign * s[k]) - (q[i] + sign * q[k]) + np.pi, 2 * np.pi) - np.pi
    middle = np.remainder(s[i + 1] - q[i + 1] + np.pi, 2 * np.pi) - np.pi
    return abs(turn) < 1e-9 and abs(middle) < 1e-9


@settings(max_examples=25, deadline=None, derandomize=True)
@given(st.integers(0, 3), st.floats(-3.1, 3.1), st.floats(-3.1, 3.1), st.sampled_from([0.0, np.pi]))
def test_a_singular_zyz_wrist_lists_each_family_once(seed, a, b, middle):
    robot, python, c = zyz_wrist(seed)
    q = np.array([a, middle, b])
    T = kin.fk(robot, q)
    for solver in (python, c):
        result = solver.solve_all(T, ignore_limits=True)
        assert result.status == "infinite" and result.singular
        assert len(result.solutions) == 1, result.solutions
        (s,) = result.solutions
        assert max(kin.pose_error(robot, s, T)) < 1e-9 and s == result.representative
        assert _same_family(robot, s, q, 0, 2)


@settings(max_examples=15, deadline=None, derandomize=True)
@given(st.lists(st.floats(0.05, 0.15), min_size=3, max_size=3), st.floats(-3.0, 3.0), st.floats(-3.0, 3.0))
def test_the_gantry_at_a_straight_wrist_lists_its_family_once(xyz, a, c6):
    robot, python, c = gantry()
    q = np.array([*xyz, a, 0.0, c6])
    T = kin.fk(robot, q)
    for solver in (python, c):
        result = solver.solve_all(T, ignore_limits=True)
        assert result.status == "infinite" and len(result.solutions) == 1, result.solutions
        (s,) = result.solutions
        assert max(kin.pose_error(robot, s, T)) < 1e-9
        assert np.allclose(s[:3], q[:3]) and _same_family(robot, s, q, 3, 5)
