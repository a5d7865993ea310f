"""Degenerate chains: a task Jacobian whose rank is below min(n, m) at every configuration.

Random geometries of each class (a Puma-type arm with joint 2 turned onto joint 1's axis, a
spherical shoulder with a spherical wrist whose centre is the tool point, a 7R with one joint locked
so that two coaxial joints remain) must be reported with the generic rank and the geometry behind
it, and must still get a solver under --method auto whose solutions reproduce fk(q) targets and
that does not list one family as many solutions. A coaxial joint on a redundant arm is merged into
a closed form with status 'infinite'. A regular Puma keeps its closed form and its 8 solutions.
"""

from __future__ import annotations

import math
import subprocess
import sys
from dataclasses import replace

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from support import ROOT

import ikgen
from ikgen import kinematics as kin
from ikgen.analysis import Merge, degeneracy, generic_rank, without_joints
from ikgen.check import GenerationError
from ikgen.families import NoDecomposition, choose_decomposition
from ikgen.generate import build
from ikgen.model import Joint, Robot
from ikgen.spec import load_spec

SLOW = settings(max_examples=3, deadline=None, derandomize=True)
TWO_PI = 2 * math.pi


def unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v)


def spherical_wrist_arm(seed: int, n: int = 6) -> Robot:
    """A random 6R with a spherical wrist at the tip (a Puma-type arm of any proportions)."""
    rng = np.random.default_rng(seed)
    H = np.array([unit(rng.standard_normal(3)) for _ in range(n)])
    P = rng.uniform(-0.5, 0.5, (n + 1, 3))
    P[4] = P[5] = 0.0
    return Robot(name=f"arm_{seed}", H=H, P=P, joints=tuple(Joint(f"j{i + 1}") for i in range(n)))


def coaxial(robot: Robot, i: int, j: int, seed: int) -> Robot:
    """Joint j (> i) turned onto joint i's line: the same direction (random sense), its point moved
    onto that line; every later point stays where it was."""
    rng = np.random.default_rng(seed)
    H, P, O = robot.H.copy(), robot.P.copy(), robot.joint_points()
    H[j] = H[i] * rng.choice([-1.0, 1.0])
    o = O[i] + rng.uniform(-0.3, 0.3) * H[i]
    P[j] = o - O[j - 1]
    P[j + 1] = (O[j + 1] if j + 1 < robot.dof else robot.tool_point()) - o
    return replace(robot, H=H, P=P)


def lock(robot: Robot, k: int) -> Robot:
    """The chain with joint k locked at 0 (removed, its offsets joined)."""
    locked, _ = without_joints(robot, [Merge(k, None, 0.0, "idle")])
    return replace(locked, name=f"{robot.name}_locked{k + 1}")


def same_family(robot: Robot, a, b, merges, tol: float = 1e-6) -> bool:
    """a and b differ only along the families of merged joints: the other joints agree (revolute
    ones modulo 2π) and so does each pair's sum q_keep + s·q_drop."""
    d = np.asarray(a, float) - np.asarray(b, float)
    keep, drop = set(), set()
    sums = []
    for mg in merges:
        sums.append(d[mg.keep] + mg.sign * d[mg.drop] if mg.keep is not None else 0.0)
        keep.add(mg.keep)
        drop.add(mg.drop)
    rest = [d[k] for k in range(robot.dof) if k not in keep | drop] + sums
    return all(abs(math.remainder(x, TWO_PI)) <= tol for x in rest)


def assert_solves(robot: Robot, module, samples: int, seed: int, merges=(), **options) -> list:
    """Every solution of fk(q) reproduces it to 1e-9; no two solutions are one family."""
    rng = np.random.default_rng(seed)
    results = []
    for _ in range(samples):
        q = kin.random_configuration(robot, rng)
        T = kin.fk(robot, q)
        r = module.solve_all(T.tolist(), **options)
        assert r.solutions, (q, r)
        for s in r.solutions:
            assert max(kin.pose_error(robot, s, T)) < 1e-9, (q, s)
        for x in range(len(r.solutions)):
            for y in range(x):
                assert not same_family(robot, r.solutions[x], r.solutions[y], merges), (q, r.solutions)
        results.append((q, r))
    return results


# --- Puma-type arm, joint 2 coaxial with joint 1 -------------------------------------------------


@SLOW
@given(st.integers(0, 10_000))
def test_arm_with_joint_2_on_joint_1_is_degenerate_and_solved_numerically(seed):
    robot = coaxial(spherical_wrist_arm(seed), 0, 1, seed)
    deg = degeneracy(robot)
    assert (deg.n, deg.m, deg.rank, deg.degenerate) == (6, 6, 5, True)
    assert [(mg.keep, mg.drop, mg.why) for mg in deg.merges] == [(0, 1, "coaxial")]
    text = deg.describe()
    assert "n = 6 joints, generic Jacobian rank 5 < m = 6" in text
    assert "joints 1 and 2 are coaxial and move together" in text
    with pytest.raises(NoDecomposition, match="degenerate chain: .*rank 5 < m = 6"):
        choose_decomposition(robot, 1e-5)
    generated = build(robot)  # auto: no GenerationError, a numeric solver
    plan = generated.plan
    assert plan.method == "numeric"
    assert "rank 5 < m = 6" in plan.derivation[0].title
    assert "joint 2 held" in plan.pattern and set(plan.free_flags) == {1}
    for _, r in assert_solves(robot, generated.module, 3, seed, deg.merges, first_only=False, restarts=12):
        assert (r.status, r.free_joints, r.singular) == ("infinite", [1], True)  # the held joint is free


def puma_with_coaxial_shoulder() -> Robot:
    """The PUMA 560 spec (with its joint limits) with alpha1 = 0: joint 2 on joint 1's axis."""
    puma = load_spec(ROOT / "specs" / "puma560.yaml")
    return replace(coaxial(puma, 0, 1, 0), name="puma_coaxial")


def test_puma_with_coaxial_shoulder_reaches_every_sum_within_the_limits():
    """Joint 1's range (±160°) alone misses some headings; the hold q2 = a·q1 + b runs the pair along
    the diagonal of their limits, so every fk(q) target within the limits is found, once."""
    robot = puma_with_coaxial_shoulder()
    generated = build(robot)
    assert generated.plan.method == "numeric"
    deg = degeneracy(robot)
    lo, hi = np.array(robot.limits_or_default()).T
    for _, r in assert_solves(robot, generated.module, 6, 3, deg.merges, first_only=False, restarts=12):
        assert r.free_joints == [1]  # the held joint is named free, in both backends
        for s in r.solutions:
            assert np.all(s >= lo - 1e-9) and np.all(s <= hi + 1e-9)
    c = ikgen.compile(robot, check=False)
    T = kin.fk(robot, np.zeros(6) + 0.2)
    assert c.solve_all(T).free_joints == [1]


def test_analyze_reports_the_rank_and_the_coaxial_pair(tmp_path):
    spec = tmp_path / "puma_coaxial.yaml"
    text = (ROOT / "specs" / "puma560.yaml").read_text()
    spec.write_text(
        text.replace("alpha: [1.5707963267948966, 0,", "alpha: [0, 0,").replace("puma560", "puma_coaxial")
    )
    done = subprocess.run(
        [sys.executable, "-m", "ikgen.cli", "analyze", str(spec)], capture_output=True, text=True, timeout=120
    )
    out = " ".join(done.stdout.split())
    assert done.returncode == 0, done.stderr
    assert "generic Jacobian rank 5 < m = 6" in out
    assert "counting rule: n = 6 joints, generic Jacobian rank 5 < m = 6" in out  # not "finitely many"
    assert "joints 1 and 2 are coaxial and move together" in out


@pytest.mark.parametrize("a", [0.0, 1e-300])
def test_joints_that_all_merge_away_give_a_numeric_solver_not_a_traceback(tmp_path, a):
    """Two coaxial joints at the tool point of a planar point task (an adversarial review's spec):
    merging them leaves one joint that moves nothing, dropped too; with no joint left the families
    refuse (before: an IndexError in the task's fk of an empty chain), and generate says so in one
    line and writes the numeric solver."""
    spec = tmp_path / "t2r.yaml"
    dh = f"{{a: [{a!r}, {a!r}], alpha: [0, 0], d: [0, 0]}}"
    spec.write_text(f"name: t2r\ntask: translation_xy2d\ndh: {dh}\n")
    done = subprocess.run(
        [sys.executable, "-m", "ikgen.cli", "generate", str(spec), "-o", str(tmp_path / "out")],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert done.returncode == 0 and "Traceback" not in done.stderr, done.stderr
    assert "generic Jacobian rank 0 < m = 2" in " ".join(done.stdout.split())
    assert (tmp_path / "out" / "t2r_ik.py").exists()


# --- spherical shoulder + spherical wrist, tool at the wrist centre --------------------------------


def spherical_shoulder_and_wrist(seed: int) -> Robot:
    rng = np.random.default_rng(seed)
    H = np.array([unit(rng.standard_normal(3)) for _ in range(6)])
    P = np.zeros((7, 3))
    P[0], P[3] = rng.uniform(-0.5, 0.5, 3), rng.uniform(-0.5, 0.5, 3)
    return Robot(
        name=f"double_spherical_{seed}", H=H, P=P, joints=tuple(Joint(f"j{i + 1}") for i in range(6))
    )


@SLOW
@given(st.integers(0, 10_000))
def test_spherical_shoulder_and_wrist_at_the_tool_is_rank_5(seed):
    """The tool point moves on a sphere (2-D) and the tool turns (3-D): rank 2 + 3 = 5 < 6."""
    robot = spherical_shoulder_and_wrist(seed)
    deg = degeneracy(robot)
    assert (deg.rank, deg.degenerate, deg.merges) == (5, True, ())
    assert "axes 1, 2, 3 meet in one point" in deg.describe()
    assert "axes 4, 5, 6 meet at the tool point: they only turn the tool" in deg.describe()
    with pytest.raises(NoDecomposition, match="rank 5 < m = 6"):
        choose_decomposition(robot, 1e-5)
    generated = build(robot)
    assert generated.plan.method == "numeric" and generated.plan.family_dimension == 1
    assert generated.module.FAMILY_DIMENSION == 1
    for solver in (generated.module, ikgen.compile(robot, check=False)):
        for _, r in assert_solves(robot, solver, 2, seed):
            # one member of the family a call, status 'infinite', the joints it moves named free
            assert (r.status, r.singular, len(r.solutions)) == ("infinite", True, 1)
            assert r.free_joints == family_joints(robot, r.solutions[0])
            assert_family_direction(robot, r.solutions[0])


def family_joints(robot: Robot, q) -> list[int]:
    """The joints with a component above 1e-6 in the task Jacobian's null space at q (numpy's SVD)."""
    J = kin.jacobian(robot, np.asarray(q, dtype=float))
    _, sigma, Vt = np.linalg.svd(J)
    null = Vt[np.sum(sigma > 1e-9 * sigma[0]) :]
    return [j for j in range(robot.dof) if np.abs(null[:, j]).max() > 1e-6]


def assert_family_direction(robot: Robot, q) -> None:
    """Along the null direction v at a solution the pose moves to second order only: q ± t·v stays on
    the pose to O(t²), where a direction of an isolated solution would move it by O(t)."""
    J = kin.jacobian(robot, np.asarray(q, dtype=float))
    v = np.linalg.svd(J)[2][-1]
    T = kin.fk(robot, np.asarray(q, dtype=float))
    for t in (1e-3, -1e-3):
        assert max(kin.pose_error(robot, np.asarray(q) + t * v, T)) < 30 * t * t


# --- a 7R with one joint locked: two coaxial joints left -------------------------------------------


@SLOW
@given(st.sampled_from([("franka_panda", 1), ("kuka_iiwa14", 1), ("kuka_iiwa14", 3), ("kuka_iiwa14", 5)]))
def test_seven_axis_arm_with_a_locked_joint_has_a_coaxial_pair(case):
    name, k = case
    robot = lock(load_spec(ROOT / "specs" / f"{name}.yaml"), k)
    deg = degeneracy(robot)
    assert (deg.n, deg.rank, deg.degenerate) == (6, 5, True)
    assert [(mg.keep, mg.drop) for mg in deg.merges] == [(k - 1, k)]  # joints k and k + 2 of the 7R
    assert f"joints {k} and {k + 1} are coaxial and move together" in deg.describe()
    generated = build(robot)
    assert generated.plan.method == "numeric" and set(generated.plan.free_flags) == {k}
    for _, r in assert_solves(robot, generated.module, 3, k, deg.merges, first_only=False, restarts=12):
        assert (r.status, r.free_joints) == ("infinite", [k])  # the held joint (k + 2 of the 7R) is free


# --- a coaxial joint on a redundant arm: merged into a closed form ---------------------------------


def with_coaxial_roll(seed: int, limits=None) -> Robot:
    """A spherical-wrist 6R with a seventh joint on joint 6's axis (random sense and place)."""
    rng = np.random.default_rng(seed)
    arm = spherical_wrist_arm(seed)
    h7 = arm.H[5] * rng.choice([-1.0, 1.0])
    o7 = arm.joint_points()[5] + rng.uniform(-0.2, 0.2) * arm.H[5]
    P = np.vstack([arm.P[:6], o7 - arm.joint_points()[5], arm.tool_point() - o7])
    joints = list(arm.joints) + [Joint("j7")]
    if limits is not None:
        joints[5], joints[6] = replace(joints[5], limits=limits[0]), replace(joints[6], limits=limits[1])
    return Robot(name=f"roll7_{seed}", H=np.vstack([arm.H, h7]), P=P, joints=tuple(joints))


@SLOW
@given(st.integers(0, 10_000))
def test_coaxial_joint_on_a_redundant_arm_is_merged_into_the_closed_form(seed):
    robot = with_coaxial_roll(seed)
    deg = degeneracy(robot)
    assert (deg.n, deg.m, deg.rank, deg.degenerate) == (7, 6, 6, False)
    assert [(mg.keep, mg.drop) for mg in deg.merges] == [(5, 6)]
    generated = build(robot)
    plan = generated.plan
    assert plan.method == "closed form" and plan.pattern.startswith(
        "merged joints (6 = 7): wrist-centre split"
    )
    for q, r in assert_solves(robot, generated.module, 6, seed, deg.merges, ignore_limits=True):
        assert r.status == "infinite" and r.free_joints == [5, 6] and len(r.solutions) <= 8
        assert any(same_family(robot, s, q, deg.merges) for s in r.solutions), q
        assert r.representative is not None and r.representative[6] == 0.0


def test_merged_split_moves_the_free_joint_where_the_keeper_hits_its_limit():
    """q6 ∈ [−1, 1], q7 ∈ [−2, 2]: sums outside [−1, 1] need q7 ≠ 0, and are still found."""
    robot = with_coaxial_roll(5, limits=((-1.0, 1.0), (-2.0, 2.0)))
    generated = build(robot)
    deg = degeneracy(robot)
    sign = deg.merges[0].sign
    rng = np.random.default_rng(2)
    outside = 0
    for _ in range(12):
        q = kin.random_configuration(robot, rng)
        T = kin.fk(robot, q)
        r = generated.module.solve_all(T.tolist())
        assert any(same_family(robot, s, q, deg.merges) for s in r.solutions), q
        for s in r.solutions:
            assert max(kin.pose_error(robot, s, T)) < 1e-9
            assert abs(s[5]) <= 1.0 + 1e-9 and abs(s[6]) <= 2.0 + 1e-9
        outside += abs(math.remainder(q[5] + sign * q[6], TWO_PI)) > 1.0
    assert outside >= 3  # the clamped split was exercised


# --- controls: the detection must not fire on regular arms -----------------------------------------


def test_regular_puma_keeps_its_closed_form_with_8_solutions():
    robot = load_spec(ROOT / "specs" / "puma560.yaml")
    deg = degeneracy(robot)
    assert (deg.rank, deg.degenerate, deg.merges) == (6, False, ())
    generated = build(robot)
    assert generated.plan.pattern.startswith("wrist-centre split")
    q = np.array([0.3, -0.8, 0.9, 0.4, 0.7, -0.2])
    r = generated.module.solve_all(kin.fk(robot, q).tolist(), ignore_limits=True)
    assert r.status == "finite" and len(r.solutions) == 8


@SLOW
@given(st.integers(0, 10_000))
def test_random_regular_arms_are_not_degenerate(seed):
    robot = spherical_wrist_arm(seed)
    deg = degeneracy(robot)
    assert (deg.rank, deg.degenerate, deg.merges, deg.causes) == (6, False, (), ())
    assert choose_decomposition(robot, 1e-5).pattern.startswith("wrist-centre split")


def test_every_shipped_spec_has_full_generic_rank_or_a_known_free_joint():
    """Only the youBot's roll (about the tool direction the task fixes) is idle among the specs; its
    own closed form still serves it."""
    for path in sorted((ROOT / "specs").glob("*.yaml")):
        robot = load_spec(path)
        deg = degeneracy(robot)
        if robot.name == "youbot_arm":
            assert deg.rank == 4 and [(mg.drop, mg.keep) for mg in deg.merges] == [(4, None)]
            assert choose_decomposition(robot, 1e-5).pattern.startswith("direction wrist split")
        else:
            assert deg.rank == min(robot.dof, robot.task_dimension) and not deg.merges, robot.name
        assert generic_rank(robot) == deg.rank


# --- build: a closed form that fails its self-check gives way under auto --------------------------


def test_auto_falls_back_to_numeric_when_the_closed_form_fails_its_check(monkeypatch):
    """A closed form derived for other link lengths recovers nothing: auto says so and goes numeric,
    analytic stops with the self-check's message."""
    import ikgen.derive

    # a name of its own: build remembers the derivations of the robots it has seen (generate.derived)
    robot = replace(load_spec(ROOT / "specs" / "puma560.yaml"), name="puma560_wrong_plan")
    other = replace(robot, P=robot.P * 1.1)
    wrong = choose_decomposition(other, 1e-5)
    monkeypatch.setattr(ikgen.derive, "choose_decomposition", lambda ideal, tol: wrong)
    generated = build(robot)
    assert generated.plan.method == "numeric"
    assert "failed its self-check" in generated.plan.derivation[0].title
    with pytest.raises(GenerationError, match="recovered in 0 of"):
        build(robot, method="analytic")
