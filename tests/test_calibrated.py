"""Calibrated arms: axes a few micro-radians off the exact model, across the whole snap range.

A calibrated URDF turns an arm's axes by up to the snap tolerance (1e-5 by default) and moves its
offsets a little. The derivation uses the snapped (exact) model; every candidate is then finished on
the true forward kinematics. Whatever the turn, from 1e-9 up to the tolerance, every configuration
that produced a pose must come back, a reachable pose is never 'none', and every solution meets the
pose to 1e-9 (issue 11, item 3).

Each class of six-axis arm is built exactly, then its wrist's outer axes are turned by δ about random
directions perpendicular to them and every offset is moved by 0.3·δ; configurations are drawn by
hypothesis (derandomized, no shrinking: a failure prints the configuration).
"""

from __future__ import annotations

import dataclasses
import functools
import math

import numpy as np
import pytest
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st

import ikgen
from ikgen import kinematics as kin
from ikgen.families.reversal import reversed_robot
from ikgen.generate import build
from ikgen.model import Joint, Robot
from ikgen.snap import model_error, snap_axes
from ikgen.spec import robot_from_dict

HALF_PI = math.pi / 2
DELTAS = (1e-9, 1e-8, 1e-7, 1e-6, 4e-6, 9e-6)  # log-spaced up to the default tolerance 1e-5
KUKA = {  # spherical wrist, axes 2 ∥ 3, shoulder offset a1 (KUKA KR 6 class)
    "name": "kuka_cal",
    "dh": {
        "alpha": [-HALF_PI, 0, -HALF_PI, HALF_PI, -HALF_PI, 0],
        "a": [0.025, 0.455, 0.035, 0, 0, 0],
        "d": [0.400, 0, 0, 0.420, 0, 0.080],
    },
}
DOBOT = {  # UR-like DH of a Dobot CR5 / Nova class cobot: three parallel axes, axes 5 and 6 meeting
    "name": "dobot_cal",
    "dh": {
        "alpha": [HALF_PI, 0, 0, HALF_PI, -HALF_PI, 0],
        "a": [0, -0.427, -0.357, 0, 0, 0],
        "d": [0.147, 0, 0, 0.141, 0.116, 0.105],
    },
}
SKEW_WRIST = {  # the same with a 3 cm offset a5: axes 5 and 6 skew
    "name": "skew_cal",
    "dh": {
        "alpha": [HALF_PI, 0, 0, HALF_PI, -HALF_PI, 0],
        "a": [0, -0.4, -0.36, 0, 0.03, 0],
        "d": [0.15, 0, 0, 0.13, 0.12, 0.09],
    },
}


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v)


def _arm(name: str, H, P) -> Robot:
    joints = tuple(Joint(f"j{i + 1}") for i in range(6))
    return Robot(name=name, H=np.array(H, dtype=float), P=np.array(P, dtype=float), joints=joints)


def _shoulder_parallel() -> Robot:
    """Axes 1 ∥ 2, a spherical wrist at the tip."""
    rng = np.random.default_rng(1)
    H = [[0, 0, 1], [0, 0, 1]] + [_unit(rng.standard_normal(3)) for _ in range(4)]
    P = rng.uniform(-0.4, 0.4, (7, 3))
    P[4] = P[5] = 0.0
    return _arm("parallel_shoulder_cal", H, P)


def _shoulder_meeting() -> Robot:
    """Axes 1 and 2 meeting, a spherical wrist at the tip."""
    rng = np.random.default_rng(2)
    second = _unit(np.cross([0, 0, 1], rng.standard_normal(3)))
    H = [[0, 0, 1], second] + [_unit(rng.standard_normal(3)) for _ in range(4)]
    P = rng.uniform(-0.4, 0.4, (7, 3))
    P[1] = P[4] = P[5] = 0.0
    return _arm("meeting_shoulder_cal", H, P)


def _random_wrist(at_base: bool) -> Robot:
    """Random axes and offsets with three axes through one point: at the tip (the shoulder by
    Pieper's quartic) or at the base (solved through the reversed chain)."""
    rng = np.random.default_rng(11)
    H = [_unit(rng.standard_normal(3)) for _ in range(6)]
    P = rng.uniform(-0.5, 0.5, (7, 3))
    if at_base:
        P[1] = P[2] = 0.0
    else:
        P[4] = P[5] = 0.0
    return _arm("base_wrist_cal" if at_base else "skew_shoulder_cal", H, P)


def _random_parallel_base() -> Robot:
    """Random axes and offsets with axes 1 ∥ 2 ∥ 3 (random senses) and axes 5 and 6 meeting."""
    rng = np.random.default_rng(12)
    H = [_unit(rng.standard_normal(3)) for _ in range(6)]
    H[1], H[2] = -H[0], H[0]
    P = rng.uniform(-0.5, 0.5, (7, 3))
    P[5] = 0.2 * H[4]
    return _arm("parallel_base_cal", H, P)


# class -> (the exact arm, the 0-based axes turned: the wrist's outer ones, or 4 and 6)
CLASSES = {
    "wrist, axes 2 ∥ 3": (lambda: robot_from_dict(KUKA), (3, 5)),
    "wrist, axes 1 ∥ 2": (_shoulder_parallel, (3, 5)),
    "wrist, axes 1 × 2": (_shoulder_meeting, (3, 5)),
    "wrist, skew shoulder": (lambda: _random_wrist(False), (3, 5)),
    "wrist at the base": (lambda: _random_wrist(True), (0, 2)),
    "wrist at the base, 2 ∥ 3 reversed": (lambda: reversed_robot(robot_from_dict(KUKA)), (0, 2)),
    "three parallel, wrist axes meeting": (lambda: robot_from_dict(DOBOT), (3, 5)),
    "three parallel, wrist axes skew": (lambda: robot_from_dict(SKEW_WRIST), (3, 5)),
    "three parallel, reversed": (lambda: reversed_robot(robot_from_dict(DOBOT)), (0, 2)),
    "three parallel base axes": (_random_parallel_base, (0, 2)),  # read reversed: 4 ∥ 5 ∥ 6, 1 × 2
}


def _turned(h: np.ndarray, delta: float, rng: np.random.Generator) -> np.ndarray:
    """h turned by delta about a random direction perpendicular to it."""
    d = _unit(np.cross(h, rng.standard_normal(3)))
    return _unit(h * math.cos(delta) + np.cross(d, h) * math.sin(delta))


def calibrated(robot: Robot, axes: tuple[int, ...], delta: float, seed: int) -> Robot:
    """The arm with ``axes`` turned by delta and every offset moved by 0.3·delta (metres)."""
    rng = np.random.default_rng(seed)
    H = robot.H.copy()
    for k in axes:
        H[k] = _turned(H[k], delta, rng)
    P = robot.P + np.array([0.3 * delta * _unit(rng.standard_normal(3)) for _ in robot.P])
    return dataclasses.replace(robot, H=H, P=P)


def turns(kind: str) -> tuple[float, ...]:
    """The turns a class is solved at in the default run: the top of the snap range (where the misses
    were) and two smaller ones, a different pair per class, so that the classes share every turn of
    DELTAS between them (each turn is a derivation; the long run, --slow, solves every class at every
    turn)."""
    i, smaller = sorted(CLASSES).index(kind), DELTAS[:-1]
    return smaller[i % len(smaller)], smaller[(i + 2) % len(smaller)], DELTAS[-1]


def calibrated_arm(kind: str, delta: float) -> Robot:
    """The class's arm turned by delta (one seed per turn)."""
    exact, axes = CLASSES[kind]
    return calibrated(exact(), axes, delta, seed=DELTAS.index(delta) + 100)


@functools.cache
def solver(kind: str, delta: float):
    robot = calibrated_arm(kind, delta)
    return robot, build(robot, "python", check=False).module


def check_configuration(robot: Robot, module, q) -> None:
    """The configuration's pose: status not none, every solution on the pose to 1e-9 (relative to the
    arm's size for positions), the configuration itself among them, an even count away from folds."""
    q = np.asarray(q, dtype=float)
    T = kin.fk(robot, q)
    result = module.solve_all(T.tolist())
    assert result.status != "none", f"no solution at the pose of q = {q.tolist()}"
    scale = max(1.0, robot.length_scale())
    for s in result.solutions:
        position, rotation = kin.pose_error(robot, s, T)
        assert position <= 1e-9 * scale and rotation <= 1e-9, (q.tolist(), s, position, rotation)
    smin = float(kin.singular_values(robot, q).min())
    # |s − q| ≲ residual / σ_min: next to a singularity a 1e-9 residual leaves the joints looser
    tol = max(1e-6, min(1e-2, 1e-8 / max(smin, 1e-300)))
    free = result.free_joints if result.status == "infinite" else []
    assert any(kin.same_configuration(robot, s, q, tol, free=free) for s in result.solutions), (
        f"q = {q.tolist()} (σ_min {smin:.1e}) not recovered: {len(result.solutions)} solutions"
    )
    if result.status == "finite" and smin > 1e-5:
        # real solutions appear and vanish in pairs: an odd count lost one of a near-double root
        assert len(result.solutions) % 2 == 0, (q.tolist(), len(result.solutions))


CONFIGURATIONS = st.lists(st.floats(-math.pi, math.pi, allow_nan=False), min_size=6, max_size=6)
NO_SHRINK = [Phase.explicit, Phase.generate]  # a failure names its configuration; shrinking takes minutes


def _property(examples: int):
    return settings(
        max_examples=examples,
        derandomize=True,
        database=None,
        deadline=None,
        phases=NO_SHRINK,
        suppress_health_check=list(HealthCheck),
    )


def _misses(robot: Robot, module, configurations) -> list[str]:
    """What check_configuration says of each configuration it rejects."""
    out = []
    for q in configurations:
        try:
            check_configuration(robot, module, q)
        except AssertionError as exc:
            out.append(str(exc)[:240])
    return out


# Measured over 300 uniform configurations per class and turn (16 200 in all), the runtime's recovery
# leaves no miss; of 21 600 more from other seeds, one pose next to a singularity at a 9e-6 turn returns
# 7 of its 8 solutions (the fold twin of its configuration). Target correction keeps a polished
# candidate on its branch, a snapped family the true model does not have is scanned along an end
# joint, and a branch a little below its tangent band is still followed (a probe). The default run
# checks 50 configurations at each of a class's three turns (turns()); the long run (--slow) 1000 more
# per turn and class.
MISSES_PER_CLASS = 0  # of 150 configurations (50 per turn)

# The configurations the recovery used to miss (issue 11, item 3): next to singularities, at the top of
# the snap range. (class, turn, q)
FORMER_MISSES = [
    (
        "three parallel, wrist axes skew",
        4e-6,
        [
            0.6576811530567523,
            2.1844344731481042,
            -0.9442047777520961,
            -2.4676596442572674,
            -0.048924776707902407,
            -1.8198632028038624,
        ],
    ),
    (
        "wrist at the base, 2 ∥ 3 reversed",
        9e-6,
        [
            -2.122241944535885,
            -0.020076946145765717,
            1.3623650688396696,
            -1.0052864648237665,
            2.7934540980210194,
            -2.0697596591820084,
        ],
    ),
    (
        "wrist at the base, 2 ∥ 3 reversed",
        9e-6,
        [
            -1.7020548627244174,
            -1.235652999607986,
            -0.6190218332287687,
            -1.9443653814206874,
            0.5937290083540301,
            0.703570564324528,
        ],
    ),
    (
        "wrist, axes 1 ∥ 2",
        9e-6,
        [
            2.263009809390354,
            1.9613242444922383,
            -2.7999881748729654,
            -0.2662531154192127,
            0.5349757223814682,
            2.9993852362543327,
        ],
    ),
    (
        "wrist, skew shoulder",
        9e-6,
        [
            0.33683229560043815,
            1.111220406407739,
            -2.7412968569099867,
            1.109369181392224,
            -0.7357297242690808,
            2.306376560189669,
        ],
    ),
]


@pytest.mark.parametrize("backend", ["python", "c"])
@pytest.mark.parametrize("case", FORMER_MISSES, ids=[f"{k} {d:g}" for k, d, _ in FORMER_MISSES])
def test_calibrated_arm_recovers_its_former_misses(case, backend):
    kind, delta, q = case
    robot, module = solver(kind, delta)
    if backend == "c":
        module = ikgen.compile(robot, check=False)
    check_configuration(robot, module, q)


@pytest.mark.parametrize("kind", sorted(CLASSES))
@_property(20)
@given(q=CONFIGURATIONS, d=st.floats(-math.pi, math.pi))
def test_turning_an_end_joint_moves_the_pose_rigidly(kind, q, d):
    """The runtime's _turned_pose (the family scan's map): fk(q + d·e_k) = E(d)·fk(q) for joint 1,
    fk(q)·E(d) for the last joint, E the joint's rotation."""
    robot, module = solver(kind, turns(kind)[0])
    assert {t[1] for t in module._END_TURNS} == {"base", "tool"}
    for joint, side, axis, point in module._END_TURNS:
        turned = np.array(q, dtype=float)
        turned[joint] += d
        moved = module._turned_pose(module._read_pose(kin.fk(robot, q).tolist()), side, axis, point, d)
        assert np.allclose(moved, module._read_pose(kin.fk(robot, turned).tolist()), atol=1e-12)


@pytest.mark.parametrize("kind", sorted(CLASSES))
def test_calibrated_arm_recovers_its_configurations(kind):
    rng = np.random.default_rng(sorted(CLASSES).index(kind))
    misses = []
    for delta in turns(kind):
        robot, module = solver(kind, delta)
        misses += _misses(robot, module, rng.uniform(-math.pi, math.pi, (50, 6)))
    assert len(misses) <= MISSES_PER_CLASS, "\n".join(misses)


@pytest.mark.parametrize("kind", sorted(CLASSES))
def test_calibrated_arm_in_c_recovers_its_configurations(kind):
    """The same recovery in the C runtime, at a turn of 4e-6 rad (a calibrated URDF's)."""
    robot = calibrated_arm(kind, 4e-6)
    compiled = ikgen.compile(robot, check=False)
    rng = np.random.default_rng(50 + sorted(CLASSES).index(kind))
    misses = _misses(robot, compiled, rng.uniform(-math.pi, math.pi, (100, 6)))
    assert len(misses) <= MISSES_PER_CLASS, "\n".join(misses)


@pytest.mark.slow
@pytest.mark.parametrize("delta", DELTAS, ids=[f"{d:g}" for d in DELTAS])
@pytest.mark.parametrize("kind", sorted(CLASSES))
@_property(1000)
@given(q=CONFIGURATIONS)
def test_calibrated_arm_recovers_every_configuration_long(kind, delta, q):
    robot, module = solver(kind, delta)
    check_configuration(robot, module, q)


@pytest.mark.parametrize("kind", sorted(CLASSES))
def test_calibrated_arms_keep_their_class_and_a_small_model_error(kind):
    """The class's turns are solved as the class (the same pattern), and at every turn up to the
    tolerance the snapped model's error stays a small multiple of the turn (it sizes the derivation's
    bands)."""
    pattern = build(CLASSES[kind][0](), "python", check=False).plan.pattern
    for delta in turns(kind):
        assert solver(kind, delta)[1].PATTERN == pattern
    for delta in DELTAS:
        robot = calibrated_arm(kind, delta)
        ideal, moves = snap_axes(robot, 1e-5)
        error = model_error(robot, ideal)
        assert 0.0 < error <= 20 * delta * max(1.0, robot.length_scale())
