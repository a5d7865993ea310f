"""The arm angle of SRS arms (a spherical shoulder and wrist of Euler type): every solution at an
arm angle, the arm angle of a configuration, the intervals inside the limits in closed form, and the
seed search over them; both backends, on random SRS geometries and the shipped iiwas.

Properties: solve_arm_angle(T, arm_angle(q)) contains q and every solution meets T to 1e-10; each
branch's feasible arcs agree with a dense sampling of the branch (inside the limits exactly where
the arcs say, away from their ends); from mid-range seeds every reachable target is solved (the
TRAC-IK protocol, where the search over q7 missed narrow windows next to a straight elbow); C and
Python give the same numbers.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from support import ROOT, load_c_solver, load_generated, unit
from test_redundant import random_7r

import ikgen
from ikgen import kinematics as kin
from ikgen.families.arm_angle import srs_geometry
from ikgen.generate import build
from ikgen.model import Joint, Robot
from ikgen.spec import load_spec


def _perpendicular(h: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    v = rng.standard_normal(3)
    return unit(v - (v @ h) * h)


def _euler_triple(rng: np.random.Generator) -> list[np.ndarray]:
    """Three axes a ⟂ b ⟂ c, c anywhere in the plane across b (a ∥ c, a ⟂ c, or between)."""
    a = unit(rng.standard_normal(3))
    b = _perpendicular(a, rng)
    c = _perpendicular(b, rng)
    return [a, b, c]


def random_srs(seed: int, limits: float | None = 2.6) -> Robot:
    """A random SRS arm: axes 1-3 meeting at P[0], axes 5-7 at the wrist, a random elbow axis and
    offsets, a random tool frame; every joint limited to ±limits (None: continuous)."""
    rng = np.random.default_rng(seed)
    H = np.array([*_euler_triple(rng), unit(rng.standard_normal(3)), *_euler_triple(rng)])
    P = rng.uniform(-0.4, 0.4, (8, 3))
    P[1] = P[2] = P[5] = P[6] = 0.0
    R_tool = kin.rot(unit(rng.standard_normal(3)), rng.uniform(-np.pi, np.pi))
    joints = tuple(Joint(f"j{i + 1}", limits=None if limits is None else (-limits, limits)) for i in range(7))
    return Robot(name=f"srs_{seed}", H=H, P=P, joints=joints, R_tool=R_tool)


def _regular(robot: Robot, q: np.ndarray) -> bool:
    """The Jacobian without its first column and without its last well conditioned (1e-2): away from
    the arm's configurations with two wrist or two shoulder axes lined up, where a snapped model's
    solutions at an arm angle move by the snap over the sine of the angle between them."""
    J = kin.task_jacobian(robot, q)
    sizes = [np.linalg.svd(np.delete(J, k, axis=1), compute_uv=False) for k in (0, 6)]
    return all(s[-1] > 1e-2 * s[0] for s in sizes)


def _check_at_its_arm_angle(robot: Robot, solver, samples: int, seed: int, near: float = 1e-7) -> None:
    """solve_arm_angle(T, arm_angle(q)) holds q (within `near`), each solution exact and at that angle;
    with a looser `near` (a calibrated arm) q is drawn away from singular configurations, next to
    which the polish may land on the other branch of a pair that nearly meet."""
    rng = np.random.default_rng(seed)
    scale = robot.length_scale()
    for _ in range(samples):
        q = kin.random_configuration(robot, rng)
        while near > 1e-7 and not _regular(robot, q):
            q = kin.random_configuration(robot, rng)
        T = kin.fk(robot, q)
        psi = solver.arm_angle(q)
        assert -math.pi <= psi <= math.pi
        solutions = solver.solve_arm_angle(T.tolist(), psi)
        assert len(solutions) and any(kin.same_configuration(robot, s, q, near) for s in solutions), q
        for s in solutions:
            position, rotation = kin.pose_error(robot, s, T)
            assert position <= 1e-10 * scale and rotation <= 1e-10, (q, s)
            assert abs(math.remainder(solver.arm_angle(s) - psi, 2 * math.pi)) < near  # at the angle asked
        ranges = solver.arm_angle_ranges(T.tolist())
        assert any(a - 1e-9 <= psi <= b + 1e-9 for arcs in ranges.values() for a, b in arcs), (psi, ranges)


def _check_arcs(module, T, points: int = 721) -> None:
    """Each branch exists inside the limits exactly on its arcs (a dense sweep, 1e-6 from their ends)."""
    values = module._read_pose(T)
    for _, forms in module._arm_branches(values, module._ARM_ANGLE):
        arcs = module._feasible_arcs(forms)
        ends = [x for arc in arcs for x in arc]
        for psi in np.linspace(-np.pi, np.pi, points)[:-1] + 1.234e-4:
            if ends and min(abs(psi - x) for x in ends) < 1e-6:
                continue
            q = module._branch_at(forms, psi)
            inside = q is not None and module._inside(q)
            assert inside == any(a <= psi <= b for a, b in arcs), (psi, arcs)


def test_only_euler_type_srs_arms_get_the_arm_angle():
    assert srs_geometry(load_spec(ROOT / "specs" / "kuka_iiwa14.yaml"), 1e-6) is not None
    for name in ("franka_panda", "kinova_gen3", "ufactory_xarm7"):  # offsets at the shoulder or wrist
        assert srs_geometry(load_spec(ROOT / "specs" / f"{name}.yaml"), 1e-6) is None
    assert srs_geometry(random_7r("srs", 3), 1e-6) is None  # meeting axes, not of Euler type
    assert srs_geometry(random_srs(1), 1e-6) is not None
    assert not hasattr(load_generated("franka_panda"), "arm_angle")


@settings(max_examples=4, deadline=None, derandomize=True)
@given(seed=st.integers(0, 10_000))
def test_random_srs_arms_at_their_arm_angle(seed):
    robot = random_srs(seed)
    module = build(robot).module
    assert module.FREE_JOINTS == (6,) and hasattr(module, "arm_angle")
    _check_at_its_arm_angle(robot, module, 12, seed)
    rng = np.random.default_rng(seed + 1)
    for _ in range(2):
        _check_arcs(module, kin.fk(robot, kin.random_configuration(robot, rng)).tolist())


@pytest.mark.parametrize("name", ["kuka_iiwa14", "kuka_iiwa7"])
def test_shipped_srs_arms_in_both_backends(name):
    robot = load_spec(ROOT / "specs" / f"{name}.yaml")
    python, c = load_generated(name), load_c_solver(name)
    _check_at_its_arm_angle(robot, python, 20, 1)
    _check_at_its_arm_angle(robot, c, 20, 2)
    rng = np.random.default_rng(3)
    for _ in range(6):  # the backends agree
        q = kin.random_configuration(robot, rng)
        T = kin.fk(robot, q)
        psi = float(rng.uniform(-np.pi, np.pi))
        assert python.arm_angle(q) == pytest.approx(c.arm_angle(q), abs=1e-12)
        a, b = python.solve_arm_angle(T.tolist(), psi), c.solve_arm_angle(T, psi)
        assert len(a) == len(b) and np.allclose(np.reshape(a, (-1, 7)), b, atol=1e-10)
        ra, rb = python.arm_angle_ranges(T.tolist()), c.arm_angle_ranges(T)
        assert ra.keys() == rb.keys() and all(np.allclose(ra[k], rb[k], atol=1e-12) for k in ra)
        for seed in (None, list(q + rng.uniform(-0.3, 0.3, 7)), list(kin.random_configuration(robot, rng))):
            x, y = python.solve_all(T.tolist(), seed=seed), c.solve_all(T, seed=seed)
            assert (x.status, x.free_joints) == (y.status, y.free_joints) == ("infinite", [6])
            assert len(x.solutions) == len(y.solutions)
            assert np.allclose(np.reshape(x.solutions, (-1, 7)), np.reshape(y.solutions, (-1, 7)), atol=1e-9)
        _check_arcs(python, T.tolist())


def test_every_target_is_solved_from_mid_range():
    """The TRAC-IK protocol on the iiwa 14 (targets from uniform configurations inside the limits, the
    seed at mid-range): every target solved, the solutions exact, the nearest first. The search over
    q7 missed 0.5 % of such targets (windows of q7 narrower than its samples next to a straight
    elbow); the arm angle's arcs are exact."""
    robot = load_spec(ROOT / "specs" / "kuka_iiwa14.yaml")
    c = load_c_solver("kuka_iiwa14")
    rng = np.random.default_rng(7)
    mid = np.mean(robot.limits_or_default(), axis=1)
    for _ in range(400):
        T = kin.fk(robot, kin.random_configuration(robot, rng))
        found = c.solve(T, seed=list(mid))
        assert len(found), T
        assert max(kin.pose_error(robot, found[0], T)) <= 1e-10
        d = [float(np.sum((s - mid) ** 2)) for s in found]
        assert d == sorted(d)


@pytest.mark.parametrize("backend", ["python", "c"])
def test_straight_elbows_and_lined_up_wrists(backend):
    """The iiwa's home pose (q = 0: elbow straight, axes 1, 3, 5, 7 in line) and others with q4 at or
    within 1e-8 of 0, where the elbow's two roots meet (within rounding one, or none, or two 3e-8
    apart): solved from mid-range and from q, q first, every solution once; and with the wrist's
    axes 5 and 7 lined up (q6 = 0), where only q5 + q7 is fixed at an arm angle, q first too; every
    solution at q's arm angle exact (the limits aside: the split of two lined-up angles is arbitrary)."""
    robot = load_spec(ROOT / "specs" / "kuka_iiwa14.yaml")
    solver = load_generated("kuka_iiwa14") if backend == "python" else load_c_solver("kuka_iiwa14")
    rng = np.random.default_rng(17)
    for k in range(24):
        q = kin.random_configuration(robot, rng)
        q[3] = (0.0, 1e-9, -1e-8)[k % 3] if k < 18 else q[3]
        q[5] = 0.0 if k >= 18 else q[5]
        if k == 0:
            q[:] = 0.0
        T = kin.fk(robot, q)
        assert len(solver.solve(T.tolist())), q  # from mid-range
        near = solver.solve_all(T.tolist(), seed=list(q))
        assert np.abs(np.asarray(near.solutions[0]) - q).max() < 1e-6, (q, near.solutions[0])
        # where two axes are in line their angles split arbitrarily at ψ: the split may be outside the
        # limits (the search's closed form at the seed's free value finds q itself)
        at_psi = solver.solve_arm_angle(T.tolist(), solver.arm_angle(q), ignore_limits=True)
        for found in (near.solutions, at_psi):
            assert len(found) and all(max(kin.pose_error(robot, s, T)) <= 1e-10 for s in found)
            gaps = [np.abs(np.asarray(a) - b).max() for i, a in enumerate(found) for b in found[:i]]
            assert min(gaps, default=1.0) > 1e-6  # no solution twice


def test_the_backends_agree_with_every_turn_and_a_far_seed():
    """all_turns (the samples over q7, which honour it) and seeds whose distances overflow give the
    same solutions in both backends."""
    robot = load_spec(ROOT / "specs" / "kuka_iiwa14.yaml")
    python, c = load_generated("kuka_iiwa14"), load_c_solver("kuka_iiwa14")
    q = kin.random_configuration(robot, np.random.default_rng(19))
    T = kin.fk(robot, q)
    a, b = (
        python.solve_all(T.tolist(), seed=list(q), all_turns=True),
        c.solve_all(T, seed=list(q), all_turns=True),
    )
    assert len(a.solutions) == len(b.solutions) > 8
    assert np.allclose(a.solutions, b.solutions, atol=1e-9)
    for seed in ([1e155] * 7, [0.0] * 6 + [1e155]):
        x, y = python.solve_all(T.tolist(), seed=seed), c.solve_all(T, seed=seed)
        assert x.status == y.status == "infinite" and len(x.solutions) == len(y.solutions) > 0
        assert all(max(kin.pose_error(robot, s, T)) <= 1e-10 for s in y.solutions)


@pytest.mark.parametrize("backend", ["python", "c"])
def test_arm_angle_inputs_are_checked(backend):
    solver = load_generated("kuka_iiwa14") if backend == "python" else load_c_solver("kuka_iiwa14")
    T = kin.fk(load_spec(ROOT / "specs" / "kuka_iiwa14.yaml"), np.zeros(7)).tolist()
    for bad in ([0.0] * 6, [math.nan] * 7, "abcdefg", None):
        with pytest.raises(ValueError):
            solver.arm_angle(bad)
    for psi in (math.nan, math.inf, "0.1"):
        with pytest.raises(ValueError):
            solver.solve_arm_angle(T, psi)
    with pytest.raises(ValueError):
        solver.arm_angle_ranges([[1.0, 0.0], [0.0, 1.0]])
    far = [[1.0, 0.0, 0.0, 50.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]]
    assert len(solver.solve_arm_angle(far, 0.0)) == 0 and solver.arm_angle_ranges(far) == {}
    assert len(solver.solve(far, seed=[0.0] * 7)) == 0


def test_a_calibrated_srs_arm():
    """An iiwa whose axes are off by 1e-7 rad: the arm angle runs on the snapped model, every
    candidate polished on the true fk, which moves it along the self-motion by about the snap
    (amplified where the arm is near singular): q is found within 1e-5."""
    robot = load_spec(ROOT / "specs" / "kuka_iiwa14.yaml")
    rng = np.random.default_rng(11)
    H = np.array([unit(h + 1e-7 * rng.standard_normal(3)) for h in robot.H])
    bent = Robot(name="iiwa_bent", H=H, P=robot.P, joints=robot.joints, R_tool=robot.R_tool)
    module = build(bent).module
    assert hasattr(module, "arm_angle")
    _check_at_its_arm_angle(bent, module, 10, 12, near=1e-5)
    compiled = ikgen.compile(bent)
    _check_at_its_arm_angle(bent, compiled, 10, 13, near=1e-5)


def test_analyze_and_explain_name_the_arm_angle():
    """`ikgen analyze` and the derivation (explain, the generated header) say where the arm angle
    parametrises the self-motion, and only there."""
    from test_cli import ikgen as run

    assert "arm angle" in run("analyze", str(ROOT / "specs" / "kuka_iiwa14.yaml")).stdout
    assert "arm angle" not in run("analyze", str(ROOT / "specs" / "franka_panda.yaml")).stdout
    assert "arm angle" in run("explain", str(ROOT / "specs" / "kuka_iiwa7.yaml")).stdout
