"""Redundant arms (seven or eight joints, a full pose) in closed form with end joints free.

Random 7R geometries of each class the analysis parametrises (a spherical shoulder: joint 7 free;
a spherical wrist without one: joint 1 free; both: joint 7), random eight-joint arms (two end
joints free), and the shipped Panda and iiwa 14, on both backends: solve(T, free=q[FREE_JOINTS])
contains q and every solution meets T to 1e-10; solve(T, seed=q + noise) returns q's branch first;
the self-motion's samples all reach T.
"""

from __future__ import annotations

import ctypes
import dataclasses

import numpy as np
import pytest
from support import ROOT, load_c_solver, load_generated, unit

import ikgen
from ikgen import kinematics as kin
from ikgen.generate import build
from ikgen.model import Joint, Robot
from ikgen.spec import load_spec


def random_7r(kind: str, seed: int) -> Robot:
    """Random axes and offsets: ``shoulder`` (axes 1, 2, 3 meet), ``wrist`` (axes 5, 6, 7 meet),
    ``srs`` (both)."""
    rng = np.random.default_rng(seed)
    H = np.array([unit(rng.standard_normal(3)) for _ in range(7)])
    P = rng.uniform(-0.4, 0.4, (8, 3))
    if kind in ("shoulder", "srs"):
        P[1] = P[2] = 0.0
    if kind in ("wrist", "srs"):
        P[5] = P[6] = 0.0
    return Robot(name=f"r7_{kind}_{seed}", H=H, P=P, joints=tuple(Joint(f"j{i + 1}") for i in range(7)))


FREE = {"shoulder": 6, "wrist": 0, "srs": 6}


def check_free(robot: Robot, solver, free_joint: int | tuple[int, ...], samples: int, seed: int) -> None:
    rng = np.random.default_rng(seed)
    scale = robot.length_scale()
    joints = [free_joint] if isinstance(free_joint, int) else list(free_joint)
    for _ in range(samples):
        q = kin.random_configuration(robot, rng)
        T = kin.fk(robot, q)
        result = solver.solve_all(T.tolist(), free=[q[j] for j in joints], ignore_limits=True)
        assert result.solutions, q
        for s in result.solutions:
            position, rotation = kin.pose_error(robot, s, T)
            assert position <= 1e-10 * scale and rotation <= 1e-10, (q, s)
            assert all(abs(s[j] - q[j]) < 1e-12 for j in joints)  # the free joints where they were asked
        assert any(kin.same_configuration(robot, s, q, 1e-7) for s in result.solutions), q


def _distance(solver, a, b) -> float:
    """The runtime's joint distance: a continuous joint's difference modulo 2π."""
    d = np.asarray(a, dtype=float) - np.asarray(b, dtype=float)
    for j, limits in enumerate(solver.LIMITS):
        if limits is None:
            d[j] = np.remainder(d[j] + np.pi, 2 * np.pi) - np.pi
    return float(d @ d)


def check_seed(robot: Robot, solver, samples: int, seed: int) -> None:
    rng = np.random.default_rng(seed)
    scale = robot.length_scale()
    for _ in range(samples):
        q = kin.random_configuration(robot, rng)
        T = kin.fk(robot, q)
        seed_q = q + rng.uniform(-1e-3, 1e-3, robot.dof)
        near = solver.solve_all(T.tolist(), seed=list(seed_q))
        assert near.status == "infinite" and near.free_joints == list(solver.FREE_JOINTS) and near.solutions
        first = np.asarray(near.solutions[0])
        assert np.abs(first - q).max() < 1e-2, (q, first)  # q's branch, a step along its self-motion
        assert max(kin.pose_error(robot, first, T)) <= 1e-10 * max(scale, 1.0)
        distances = [_distance(solver, s, seed_q) for s in near.solutions]
        assert all(a <= b + 1e-12 for a, b in zip(distances, distances[1:], strict=False))  # nearest first


@pytest.mark.parametrize("kind, seed", [("shoulder", 1), ("wrist", 2), ("srs", 3)])
def test_random_7r_arms_are_solved_with_an_end_joint_free(kind, seed):
    robot = random_7r(kind, seed)
    generated = build(robot)
    assert generated.plan.pattern.startswith(f"joint {FREE[kind] + 1} free: ")
    module = generated.module
    assert module.FREE_JOINTS == (FREE[kind],)
    check_free(robot, module, FREE[kind], 25, seed)
    check_seed(robot, module, 4, seed + 10)


@pytest.mark.parametrize("kind", ["shoulder", "wrist"])
def test_random_7r_arms_in_c(kind):
    robot = random_7r(kind, 5)
    python, c = build(robot).module, ikgen.compile(robot)
    check_free(robot, c, FREE[kind], 25, 6)
    check_seed(robot, c, 4, 7)
    rng = np.random.default_rng(8)
    for _ in range(10):  # the backends agree at each free value
        q = kin.random_configuration(robot, rng)
        T = kin.fk(robot, q)
        a = sorted(map(tuple, python.solve(T.tolist(), free=[q[FREE[kind]]], ignore_limits=True)))
        b = sorted(map(tuple, c.solve(T, free=[q[FREE[kind]]], ignore_limits=True)))
        assert len(a) == len(b) and np.allclose(a, b, atol=1e-12)


@pytest.mark.parametrize("kind, seed", [("shoulder", 11), ("wrist", 12), ("srs", 13)])
def test_the_c_search_over_the_free_joint_finds_what_the_python_search_finds(kind, seed):
    """solve(T, seed=s) through C (NAME_ik_solve_near: the search in C, each step a closed-form solve
    or a Newton step) returns the Python module's solutions in its order, along the seed's branch
    (the default) and over the free joint's range (search='global'), from seeds next to the
    generating configuration, at mid-range and anywhere; the first is a local minimum of the distance
    along the self-motion: no solution at a free value 1e-3 or 1e-2 away (across ±π for these
    continuous joints) is nearer the seed after the global search, none 1e-6 away after the local
    one (which minimises along the curve in joint space: next to a fold of the free joint a step of
    1e-2 in it can be a long way along the curve). The C call keeps the nearest its buffer holds."""
    robot = random_7r(kind, seed)
    python, c = build(robot).module, ikgen.compile(robot)
    (joint,) = c.FREE_JOINTS
    rng = np.random.default_rng(seed)
    for _ in range(5):
        q = kin.random_configuration(robot, rng)
        T = kin.fk(robot, q)
        for s in (None, list(q + rng.uniform(-0.3, 0.3, 7)), list(kin.random_configuration(robot, rng))):
            for search in ("local", "global"):
                a = python.solve_all(T.tolist(), seed=s, search=search)
                b = c.solve_all(T, seed=s, search=search)
                assert (a.status, a.free_joints) == (b.status, b.free_joints) == ("infinite", [joint])
                assert len(a.solutions) == len(b.solutions)
                assert np.allclose(a.solutions, b.solutions, atol=1e-9)
                s_or_mid = [0.0] * 7 if s is None else s
                nearest = _distance(c, b.solutions[0], s_or_mid)
                for step in (1e-3, -1e-3, 1e-2, -1e-2) if search == "global" else (1e-6, -1e-6):
                    moved = float(np.remainder(b.solutions[0][joint] + step + np.pi, 2 * np.pi) - np.pi)
                    others = c.solve_all(T, free=[moved], seed=s_or_mid).solutions
                    assert all(_distance(c, x, s_or_mid) >= nearest - 1e-9 for x in others), (step, q, search)
    lib = ctypes.CDLL(c.library)  # the C entry point itself, with room for three solutions
    out, info = (ctypes.c_double * 21)(), (ctypes.c_int * 4)()
    pose = (ctypes.c_double * 16)(*np.asarray(T).ravel())
    call = getattr(lib, f"{robot.name}_ik_solve_near")
    refs = [ctypes.byref(info, 4 * k) for k in range(4)]
    seed_c = (ctypes.c_double * 7)(*s)
    for flags, search in ((8, "global"), (0, "local")):  # SEARCH_GLOBAL, or along the seed's branch
        expected = c.solve_all(T, seed=s, search=search).solutions
        n = call(pose, seed_c, None, flags, out, 3, *refs)
        assert n == min(3, len(expected)) and (search == "local" or n == 3)
        assert np.allclose(np.reshape(out, (3, 7))[:n], expected[:n], atol=1e-9)
        assert list(info) == [2, 0, 1 << joint, 0]  # INFINITE, not singular, the free joint, the nearest
    assert call(pose, (ctypes.c_double * 7)(*[float("nan")] * 7), None, 0, out, 3, *refs) == -1  # BAD_POSE
    negative = (ctypes.c_double * 7)(*[1.0] * 6, -1.0)
    assert call(pose, seed_c, negative, 0, out, 3, *refs) == -1  # a negative weight too
    assert info[0] == 0  # status NONE
    assert call(pose, seed_c, None, 0, out, 0, *refs) == 0 and info[0] == 2  # found, none written
    for far in (1e9, 1e20, 1e200):  # a seed so far away turns nothing (and does not loop over turns)
        for solver in (python, c):
            found = solver.solve_all(T.tolist(), seed=[far] * 7)
            assert found.solutions and all(max(kin.pose_error(robot, x, T)) <= 1e-10 for x in found.solutions)
    with pytest.raises(ValueError, match="search"):
        python.solve_all(T.tolist(), seed=s, search="nearest")
    with pytest.raises(ValueError, match="search"):
        c.solve(T, seed=s, search=1)


def test_the_seed_searches_take_turned_seeds_ties_and_ignored_limits():
    """From q itself with its continuous free joint's value a turn away (outside [-π, π]) q comes
    first, along the branch and over the range; with one joint weighted (solutions that differ in the
    others tie) C and Python list the same solutions in the same order, none twice; with ignore_limits
    a seed outside the Panda's limits that lies on the pose comes first, as it is; the xArm7's search
    over a free joint spanning two turns lists each solution once."""
    robot = random_7r("wrist", 1)  # continuous joints, joint 1 free
    python, c = build(robot).module, ikgen.compile(robot)
    rng = np.random.default_rng(5)
    for _ in range(3):
        q = kin.random_configuration(robot, rng)
        T = kin.fk(robot, q).tolist()
        turned = [q[0] + 2 * np.pi, *q[1:]]
        weights = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0]
        for search in ("local", "global"):
            for solver in (python, c):
                first = solver.solve_all(T, seed=turned, search=search).solutions[0]
                assert _distance(solver, first, q) < 1e-16, (search, solver)
            near = list(q + rng.uniform(-1e-2, 1e-2, 7))
            a = python.solve_all(T, seed=near, weights=weights, search=search).solutions
            b = c.solve_all(T, seed=near, weights=weights, search=search).solutions
            assert len(a) == len(b) and np.allclose(a, b, atol=1e-9), search
            gaps = np.abs(np.asarray(a)[:, None, :] - np.asarray(a)[None, :, :]).max(axis=2) + np.eye(len(a))
            assert gaps.min() > 1e-9, search  # each solution once
    panda = load_spec(ROOT / "specs" / "franka_panda.yaml")
    q = np.array([0.3, -0.4, 0.2, 0.5, 0.1, 1.2, -0.6])  # q4 = 0.5: above its upper limit, -0.0698
    T = kin.fk(panda, q).tolist()
    for solver in (load_generated("franka_panda"), load_c_solver("franka_panda")):
        found = solver.solve_all(T, seed=list(q), ignore_limits=True).solutions
        assert np.abs(np.asarray(found[0]) - q).max() < 1e-9
        assert all(s[3] <= -0.0698 + 1e-9 for s in solver.solve(T, seed=list(q)))  # inside, by default
    xarm = load_spec(ROOT / "specs" / "ufactory_xarm7.yaml")  # its joint 1 spans two turns: v, v ± 2π alike
    T = kin.fk(xarm, kin.random_configuration(xarm, rng)).tolist()
    for solver in (load_generated("ufactory_xarm7"), load_c_solver("ufactory_xarm7")):
        found = np.asarray(solver.solve(T))  # over the range, from mid-range
        gaps = np.abs(found[:, None, :] - found[None, :, :]).max(axis=2) + np.eye(len(found))
        assert len(found) and gaps.min() > 1e-9  # each solution once


SEVEN_AXIS = ["franka_panda", "franka_fr3", "kuka_iiwa14", "kuka_iiwa7", "ufactory_xarm7", "ur10e_on_track"]
FREE_OF = {"ur10e_on_track": 0}  # a UR10e on a 4 m track: the track is the free joint (else joint 7)


@pytest.mark.parametrize("name", SEVEN_AXIS)
@pytest.mark.parametrize("backend", ["python", "c"])
def test_shipped_seven_axis_arms(name, backend):
    """Each shipped seven-joint arm: every solution at its free joint's value, the seed's branch first,
    the self-motion along the free joint inside the limits and through the generating configuration,
    the free joint's ranges inside its limits."""
    robot = load_spec(ROOT / "specs" / f"{name}.yaml")
    solver = load_generated(name) if backend == "python" else load_c_solver(name)
    joint = FREE_OF.get(name, 6)
    assert solver.FREE_JOINTS == (joint,) and solver.METHOD == "closed form"
    check_free(robot, solver, joint, 20, 3)
    check_seed(robot, solver, 5, 4)
    q = kin.random_configuration(robot, np.random.default_rng(5))
    T = kin.fk(robot, q)
    curves = solver.self_motion(T.tolist(), samples=48)
    assert curves and sum(len(c) for c in curves) >= 10
    lo, hi = np.array(robot.limits_or_default()).T
    for curve in curves:
        for s in curve:
            assert max(kin.pose_error(robot, s, T)) <= 1e-10
            assert np.all(s >= lo - 1e-9) and np.all(s <= hi + 1e-9)
        free_values = [s[joint] for s in curve]
        assert free_values == sorted(free_values)  # along increasing values of the free joint
    # the generating configuration lies on one of the curves (between two samples)
    turned = [np.remainder(np.asarray(s) - q + np.pi, 2 * np.pi) - np.pi for c in curves for s in c]
    assert min(np.delete(np.abs(d), joint).max() for d in turned) < 0.6
    for a, b in solver.free_ranges(T.tolist()):
        assert lo[joint] - 1e-9 <= a <= b <= hi[joint] + 1e-9


def edge_configuration(robot: Robot, rng: np.random.Generator) -> np.ndarray:
    """A random configuration with one joint 1e-5 to 1e-2 inside a limit, or (a third of the time) the
    elbow (joint 4) as far from straight, where the branch nearest a seed runs along a limit or next
    to a fold: a heavily damped landing stalls there and a slide stops against the limit."""
    q = kin.random_configuration(robot, rng)
    lo, hi = np.array(robot.limits_or_default()).T
    j, gap = rng.integers(robot.dof), 10.0 ** rng.uniform(-5, -2)
    if rng.random() < 0.3:
        q[3] = np.clip(rng.choice([-1, 1]) * gap, lo[3], hi[3])
    else:
        q[j] = lo[j] + gap if rng.random() < 0.5 else hi[j] - gap
    return q


def check_edge_seeds(name: str, backend: str, samples: int, seed: int) -> None:
    """solve(T, seed=s) with s 1e-4 to 1e-2 from q (inside the limits), q at an edge: the first
    solution is at least as near s as q (q's branch, not one radians away)."""
    robot = load_spec(ROOT / "specs" / f"{name}.yaml")
    solver = load_generated(name) if backend == "python" else load_c_solver(name)
    rng = np.random.default_rng(seed)
    lo, hi = np.array(robot.limits_or_default()).T
    for _ in range(samples):
        q = edge_configuration(robot, rng)
        noise = 10.0 ** rng.uniform(-4, -2)
        seed_q = np.clip(q + rng.uniform(-noise, noise, robot.dof), lo, hi)
        T = kin.fk(robot, q)
        first = solver.solve_all(T.tolist(), seed=list(seed_q)).solutions[0]
        # (a point against a limit is the landed one, exact to the acceptance level, not polished)
        assert max(kin.pose_error(robot, first, T)) <= 1e-9 * max(robot.length_scale(), 1.0)
        nearest = _distance(solver, q, seed_q) * (1 + 1e-6) + 1e-12
        assert _distance(solver, first, seed_q) <= nearest, (q, seed_q)


@pytest.mark.parametrize("name", ["kuka_iiwa7", "franka_fr3", "franka_panda", "franka_panda_on_track"])
@pytest.mark.parametrize("backend", ["python", "c"])
def test_a_seed_next_to_a_limit_or_a_straight_elbow_keeps_its_branch(name, backend):
    check_edge_seeds(name, backend, 12, 11)


@pytest.mark.slow
@pytest.mark.parametrize("name", [*SEVEN_AXIS, "kinova_gen3", "abb_yumi_right", "franka_panda_on_track"])
@pytest.mark.parametrize("backend", ["python", "c"])
def test_a_seed_next_to_a_limit_or_a_straight_elbow_keeps_its_branch_long(name, backend):
    check_edge_seeds(name, backend, 100, 12)


def against_a_limit(robot: Robot, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """(q, seed): a random configuration with one limited joint exactly at a limit, and a seed 1e-3 to
    1e-1 past that limit along the joint, so that q's self-motion comes nearest the seed at q, its
    branch's end (the distance falls towards the limit at first order wherever the joint moves along
    the self-motion, and does not change where it does not)."""
    q = kin.random_configuration(robot, rng)
    j = rng.choice([k for k, lim in enumerate(robot.limits_or_default()) if robot.joints[k].limits])
    side = rng.integers(2)
    q[j] = robot.limits_or_default()[j][side]
    seed = q.copy()
    seed[j] += (1 if side else -1) * 10.0 ** rng.uniform(-3, -1)
    return q, seed


def count_closed_form_solves(module) -> list:
    """The list that each closed-form solve of the generated `module` (its _solve_at, which the seed
    search calls at each free value) appends its arguments to, from now on. The module is the test's
    own (load_generated and build execute a fresh one), so nothing else sees the wrapper."""
    solve_at, calls = module._solve_at, []

    def counted(*args):
        calls.append(args)
        return solve_at(*args)

    module._solve_at = counted
    return calls


@pytest.mark.parametrize("name", ["kinova_gen3", "abb_yumi_right", "franka_panda"])
def test_a_branch_cut_by_a_limit_ends_on_the_limit_in_few_closed_form_solves(name):
    """Where a limit cuts the seed's branch, the seed search lands on the branch's end (the joint held
    at its limit, the free joint polished instead) and takes the closed form's solution there: the
    first solution is q, exact, inside the limits, after at most four closed-form solves (a search
    over the free joint took dozens, of milliseconds each on a general 6R); the C search agrees."""
    robot = load_spec(ROOT / "specs" / f"{name}.yaml")
    module, c = load_generated(name), load_c_solver(name)
    lo, hi = np.array(robot.limits_or_default()).T
    calls = count_closed_form_solves(module)
    rng = np.random.default_rng(21)
    for _ in range(6):
        q, seed = against_a_limit(robot, rng)
        T = kin.fk(robot, q)
        calls.clear()
        first = module.solve_all(T.tolist(), seed=list(seed)).solutions[0]
        assert len(calls) <= 4, (q, seed, len(calls))
        for solutions in (first, c.solve_all(T, seed=list(seed)).solutions[0]):
            assert max(kin.pose_error(robot, solutions, T)) <= 1e-10
            assert np.all(solutions >= lo - 1e-9) and np.all(solutions <= hi + 1e-9)
            assert np.abs(np.asarray(solutions) - q).max() <= 1e-7, (q, seed)


@pytest.mark.parametrize("kind, seed", [("shoulder", 31), ("wrist", 32), ("srs", 33)])
def test_random_arms_with_limits_end_a_cut_branch_on_the_limit(kind, seed):
    """Random 7R geometries of each class with limits of ±1.5 to ±3 rad, a joint of q exactly at one
    and the seed past it: the first solution is q, from at most four closed-form solves in Python,
    and the C search returns the Python one's solutions."""
    robot = random_7r(kind, seed)
    rng = np.random.default_rng(seed)
    limits = rng.uniform(1.5, 3.0, robot.dof)
    joints = tuple(dataclasses.replace(j, limits=(-x, x)) for j, x in zip(robot.joints, limits, strict=True))
    robot = dataclasses.replace(robot, joints=joints)
    python, c = build(robot).module, ikgen.compile(robot)
    calls = count_closed_form_solves(python)
    for _ in range(5):
        q, seed_q = against_a_limit(robot, rng)
        T = kin.fk(robot, q)
        calls.clear()
        a = python.solve_all(T.tolist(), seed=list(seed_q)).solutions
        assert len(calls) <= 4, (q, seed_q, len(calls))
        assert np.abs(np.asarray(a[0]) - q).max() <= 1e-9, (q, seed_q)
        b = c.solve_all(T, seed=list(seed_q)).solutions
        assert len(a) == len(b) and np.allclose(a, b, atol=1e-9)


# Edge seeds whose first solution was farther from the seed than q (joint vector, seed): an iiwa's
# elbow 2.3e-3 rad from straight, where the polish of the slid point (q7 held) slid 1.5e-4 along the
# split of q3 and q5 (1.52 times q's squared distance), and a UR10e on a track with q7 1e-5 inside
# its upper limit, the polish past it turned back inside by 2π (a solution radians away), and a
# Panda with q4 at its upper limit, where the slide along the self-motion stopped 4e-8 rad of q7
# short of the branch's end (1.00007 times q's squared distance), and an iiwa 14 with the elbow
# 3.5e-4 rad from straight, where the distance's valley (4e-8 rad of q7 wide) was narrower than
# Brent's bracket (1.015 times)
EDGE_SEEDS = {
    "kuka_iiwa14": (
        [2.7283031839888476, -0.32555434817391915, 2.2834927120193687, 0.00035239512975326903,
         0.6992358917863899, 2.0898033358333272, 0.2493525816181692],
        [2.728192670149455, -0.32539628731502673, 2.2834036840485283, 0.0005334851858560492,
         0.6990960352832791, 2.0897951750965076, 0.24922075237652613],
    ),
    "franka_panda": (
        [-1.6587398945575569, 0.9986580420041169, 2.0997536500078327, -0.0698, -2.5656634694249414,
         3.074327084080519, 1.3298756704649501],
        [-1.657898113098763, 0.9980185657644016, 2.101337568740142, -0.0720356060100757,
         -2.566752790174818, 3.0742936198285067, 1.3325161698493995],
    ),
    "kuka_iiwa7": (
        [-0.5635716574496636, -2.0668235562994415, 1.9484957802521183, -0.0023412222423048784,
         2.0995059806019354, 0.01758969956998202, -2.5756249915316665],
        [-0.5636079079831603, -2.0669188074102083, 1.9484066131292517, -0.0022240565470615535,
         2.0994937390265167, 0.01778771242892345, -2.5757854097008988],
    ),
    "ur10e_on_track": (
        [3.891380752386065, -0.10763999811761682, 3.312128427020845, -5.1233344628086925,
         1.4172247193398846, 3.0557374622193834, 6.283174074272906],
        [3.8906184487991995, -0.10786593548292257, 3.3114761845035314, -5.122436854187007,
         1.4176517465207403, 3.0560008650715003, 6.283185307179586],
    ),
}  # fmt: skip


@pytest.mark.parametrize("name", sorted(EDGE_SEEDS))
@pytest.mark.parametrize("backend", ["python", "c"])
def test_a_seed_next_to_a_straight_elbow_or_a_limit_comes_no_farther_than_q(name, backend):
    """The review's edge seeds: the first solution exact, and no farther from the seed than q."""
    robot = load_spec(ROOT / "specs" / f"{name}.yaml")
    solver = load_generated(name) if backend == "python" else load_c_solver(name)
    q, seed_q = (np.array(v) for v in EDGE_SEEDS[name])
    T = kin.fk(robot, q)
    first = solver.solve_all(T.tolist(), seed=list(seed_q)).solutions[0]
    assert max(kin.pose_error(robot, first, T)) <= 1e-9 * max(robot.length_scale(), 1.0)
    assert _distance(solver, first, seed_q) <= _distance(solver, q, seed_q) * (1 + 1e-6) + 1e-12


# An adversarial review's seeds 1e-2 to 1e-1 from q on arms no test had seen (tests/data/seed_review_*:
# each file says what went wrong), where the search along the seed's branch returned a solution 1e3 to
# 1e5 times farther than q: the seed's Newton stalled next to the pose (a straight elbow, a limit) or
# ran off, and a pseudo-random start's landing lay on another branch (joint vector, seed)
REVIEW_SEEDS = {
    "seed_review_srs_stall": (
        [2.46245132, 1.49928288, 1.19842946, -2.87309286, -2.56585052, 1.02828289, -0.12719762],
        [2.45334368, 1.49246271, 1.18937845, -2.87477551, -2.56629069, 1.01955422, -0.13405987],
    ),
    "seed_review_srs_limit": (
        [-0.5076047069677205, -1.433783676672362, 0.3215029883805216, 1.5804882510953138,
         -1.533578130399822, -0.5518719485840509, -0.8443638181542843],
        [-0.5125247808851221, -1.4356838376870626, 0.32523458085509444, 1.5729534387468822,
         -1.5319085733091653, -0.5545021986248934, -0.8539609050343084],
    ),
    "seed_review_panda_calibrated": (
        [0.20597712, 1.70673927, 0.18341049, -0.45826344, 2.22030359, 2.60209286, -1.71469983],
        [0.12552553, 1.68753147, 0.26816092, -0.40694186, 2.3005148, 2.69244632, -1.6656621],
    ),
}  # fmt: skip


@pytest.mark.parametrize("name", sorted(REVIEW_SEEDS))
def test_a_seed_that_does_not_land_keeps_its_branch(name):
    """Both backends: the first solution exact, and no farther from the seed than q (where the seed
    stalls next to the pose the range is searched; where it runs off, the closed form at its own free
    values starts the slide)."""
    robot = load_spec(ROOT / "tests" / "data" / f"{name}.yaml")
    q, seed_q = (np.array(v) for v in REVIEW_SEEDS[name])
    T = kin.fk(robot, q)
    for solver in (build(robot).module, ikgen.compile(robot)):
        first = solver.solve_all(T.tolist(), seed=list(seed_q)).solutions[0]
        assert max(kin.pose_error(robot, first, T)) <= 1e-9 * max(robot.length_scale(), 1.0)
        assert _distance(solver, first, seed_q) <= _distance(solver, q, seed_q) * (1 + 1e-6) + 1e-12


def _straight_elbow(robot: Robot, q: np.ndarray) -> float:
    """The q4 at which an SRS arm's elbow is straight at q: the largest distance from the shoulder
    (joint 1's point) to the wrist (joint 5's), by bounded 1-D searches over the turn."""
    from scipy.optimize import minimize_scalar

    def gap(v: float) -> float:
        x = np.array(q, dtype=float)
        x[3] = v
        points = kin._walk(robot, x).points
        return -float(np.linalg.norm(np.asarray(points[4]) - np.asarray(points[0])))

    starts = np.arange(-np.pi, np.pi, 1.0)
    searched = [minimize_scalar(gap, bounds=(a, a + 1.0), method="bounded") for a in starts]
    return min(searched, key=lambda r: r.fun).x


@pytest.mark.parametrize("arm", range(7))
def test_random_srs_arms_with_an_elbow_next_to_straight_keep_the_seeds_branch(arm):
    """Random SRS arms, the elbow 1e-4 to 1e-2 rad from straight, the seed up to 1e-2 a joint from
    q: the first solution is no farther from the seed than q, or than the search over the range
    finds (next to a straight elbow the seed's Newton can land on the other bend, whose branch the
    slide follows; the search over the range samples that one too). Before the seed's landing was
    checked, 9 of 180 such seeds came back farther than q (up to 19.7 against q's 2.5e-4; now 1,
    as far as the search over the range), and this test failed on 5 of its 7 arms."""
    robot = random_7r("srs", arm)
    solver = build(robot).module
    rng = np.random.default_rng(arm)
    for _ in range(10):
        q = kin.random_configuration(robot, rng)
        q[3] = _straight_elbow(robot, q) + rng.choice([-1.0, 1.0]) * 10 ** rng.uniform(-4, -2)
        T = kin.fk(robot, q).tolist()
        seed_q = q + rng.uniform(-1e-2, 1e-2, 7)
        first = solver.solve_all(T, seed=list(seed_q)).solutions[0]
        assert max(kin.pose_error(robot, first, T)) <= 1e-9 * max(robot.length_scale(), 1.0)
        bound = _distance(solver, q, seed_q)
        if _distance(solver, first, seed_q) > bound * (1 + 1e-6):
            ranged = solver.solve_all(T, seed=list(seed_q), search="global").solutions[0]
            bound = max(bound, _distance(solver, ranged, seed_q))
        assert _distance(solver, first, seed_q) <= bound * (1 + 1e-6) + 1e-12, (q.tolist(), seed_q.tolist())


# A review's cases where search="global" ended radians or centiradians past what the seed's branch
# gives: an iiwa's arm angle with q2 3 mrad from its singular value, an FR3's q7 7e-9 inside the end
# of its range, a Panda on a track 1e-3 from a limit (joint vector, seed)
GLOBAL_MISSES = {
    "kuka_iiwa7": (
        [-2.2041087865754103, -0.003024882737354684, 0.6023033788040535, -1.974222865139759,
         -2.0892486717338885, 1.793686138557956, -2.6241513707253272],
        [-2.2632068943094015, 0.007721189835690881, 0.599028318188731, -2.0035678941276696,
         -2.07092961094408, 1.740746384891472, -2.5637108339696306],
    ),
    "franka_fr3": (
        [0.1171869061851809, 0.9944079138235473, 0.08183533340701166, -0.49755082800391426,
         -1.5694734900968865, 1.2199457812791197, -2.648242019575472],
        [0.12305543722717541, 0.9954139780737592, 0.08365084531122098, -0.49854251951546225,
         -1.5705317046973173, 1.2114984162557838, -2.657057020775325],
    ),
    "franka_panda_on_track": (
        [2.1847518290704917, 1.2760764042499777, 0.22936959969069193, 0.8051696930729193,
         -1.0028385905832309, -1.7489055801955162, 3.7514912892069945, -0.32732354487365445],
        [2.1768673889103334, 1.2715960237995547, 0.23696173357143846, 0.796689798790461,
         -1.0108096209327888, -1.7394047359658489, 3.74831717282902, -0.33350900510334247],
    ),
}  # fmt: skip


@pytest.mark.parametrize("name", sorted(GLOBAL_MISSES))
@pytest.mark.parametrize("backend", ["python", "c"])
def test_the_global_search_keeps_what_the_seeds_branch_gives(name, backend):
    """search="global" with a seed: its first solution at least as near the seed as the local
    search's (the branch's solutions join the range's), on the review's cases and at edges."""
    robot = load_spec(ROOT / "specs" / f"{name}.yaml")
    solver = load_generated(name) if backend == "python" else load_c_solver(name)
    rng = np.random.default_rng(21)
    lo, hi = np.array(robot.limits_or_default()).T
    cases = [tuple(np.array(v) for v in GLOBAL_MISSES[name])]
    for _ in range(6):
        q = edge_configuration(robot, rng)
        cases.append((q, np.clip(q + rng.uniform(-1e-2, 1e-2, robot.dof), lo, hi)))
    for q, seed_q in cases:
        T = kin.fk(robot, q).tolist()
        local = solver.solve_all(T, seed=list(seed_q)).solutions
        every = solver.solve_all(T, seed=list(seed_q), search="global").solutions
        assert every and max(kin.pose_error(robot, every[0], np.array(T))) <= 1e-9 * max(
            robot.length_scale(), 1
        )
        nearest = _distance(solver, local[0], seed_q) * (1 + 1e-9) + 1e-15
        assert _distance(solver, every[0], seed_q) <= nearest, (q, seed_q)
        distances = [_distance(solver, s, seed_q) for s in every]
        assert all(a <= b + 1e-12 for a, b in zip(distances, distances[1:], strict=False))


def random_straight_srs(seed: int) -> Robot:
    """A random SRS arm shaped like an iiwa: upper arm and forearm along joints 3 and 5 at q = 0,
    axes 1, 2, 3 meeting at the shoulder, 5, 6, 7 at the wrist, axis 4 across the arm there; the
    other axes, the lengths, the base offset and the tool random."""
    rng = np.random.default_rng(seed)
    u = unit(rng.standard_normal(3))
    across = unit(np.cross(u, rng.standard_normal(3)))
    base, upper, fore, tool = rng.uniform(0.1, 0.5, 4)
    H = np.array([unit(rng.standard_normal(3)) for _ in range(7)])
    H[2], H[3], H[4] = u, across, u
    shoulder = base * unit(rng.standard_normal(3))
    wrist = shoulder + (upper + fore) * u
    points = [shoulder, shoulder, shoulder, shoulder + upper * u, wrist, wrist, wrist]
    points.append(wrist + tool * unit(rng.standard_normal(3)))
    P = np.diff(np.array([np.zeros(3), *points]), axis=0)
    return Robot(name=f"straight_srs_{seed}", H=H, P=P, joints=tuple(Joint(f"j{i + 1}") for i in range(7)))


def check_nearly_straight(robot: Robot, solver, samples: int, seed: int) -> None:
    """solve(T, free=[q7]) with the elbow 1e-12 to 1e-5 rad from straight: solutions, each exact to
    1e-10, and among them q's branch. Next to straight the pose fixes the bend (q4, and q3 − q5, as
    axes 3 and 5 line up) only to √ε, so q's branch is told by the joints it does fix: q1, q2, q6
    and q3 + q5."""
    rng = np.random.default_rng(seed)
    scale = robot.length_scale()
    for _ in range(samples):
        q = kin.random_configuration(robot, rng)
        q[3] = rng.choice([-1, 1]) * 10.0 ** rng.uniform(-12, -5)
        T = kin.fk(robot, q)
        result = solver.solve_all(T.tolist(), free=[q[6]], ignore_limits=True)
        assert result.solutions, repr(q.tolist())
        for s in result.solutions:
            position, rotation = kin.pose_error(robot, s, T)
            assert position <= 1e-10 * scale and rotation <= 1e-10, (repr(q.tolist()), s)
        assert min(_fixed_gap(s, q) for s in result.solutions) < 1e-4, repr(q.tolist())


def _fixed_gap(s, q) -> float:
    """The largest difference of s from q in q1, q2, q6 and q3 + q5 (modulo 2π)."""
    d = np.asarray(s) - q
    d = np.append(d[[0, 1, 5]], d[2] + d[4])
    return float(np.abs(np.remainder(d + np.pi, 2 * np.pi) - np.pi).max())


@pytest.mark.parametrize("backend", ["python", "c"])
def test_an_elbow_next_to_straight_at_a_held_joint(backend):
    """The elbow taken at its tangent next to straight gets the least bend the shoulder's projection
    needs (subproblems/least_bend.py): before it, every such target of an iiwa up to 1e-7 rad of
    bend got no solution."""
    for name in ("kuka_iiwa14", "kuka_iiwa7"):
        robot = load_spec(ROOT / "specs" / f"{name}.yaml")
        solver = load_generated(name) if backend == "python" else load_c_solver(name)
        check_nearly_straight(robot, solver, 40, 1)


def test_random_arms_with_an_elbow_next_to_straight():
    robot = random_straight_srs(3)  # oblique axes 1 and 2: the projection's difference form
    check_nearly_straight(robot, build(robot).module, 40, 3)
    check_nearly_straight(robot, ikgen.compile(robot), 40, 3)


@pytest.mark.slow
@pytest.mark.parametrize("seed", [0, 1, 2, 4, 5, 6, 7, 8])
def test_random_arms_with_an_elbow_next_to_straight_long(seed):
    robot = random_straight_srs(seed)
    check_nearly_straight(robot, build(robot).module, 200, seed)
    check_nearly_straight(robot, ikgen.compile(robot), 200, seed)


@pytest.mark.parametrize("name", ["franka_panda", "kuka_iiwa14"])
def test_the_feasible_ranges_of_the_free_joint(name):
    """free_ranges(T): intervals of q7 where T has a solution inside the limits, the same in both
    backends and as solve_all's result reports them; the generating configuration's q7 lies in one,
    each end has solutions and a value 1e-5 beyond it (inside the joint's range) has none, and so does
    the middle of each gap."""
    robot = load_spec(ROOT / "specs" / f"{name}.yaml")
    python, c = load_generated(name), load_c_solver(name)
    lo, hi = robot.limits_or_default()[6]
    rng = np.random.default_rng(31)
    for _ in range(4):
        q = kin.random_configuration(robot, rng)
        T = kin.fk(robot, q)
        ranges = c.free_ranges(T)
        assert np.allclose(ranges, python.free_ranges(T.tolist()), atol=1e-9)
        for solver in (python, c):  # solve_all reports them, with free values asked or searched
            for asked in ({"seed": list(q)}, {"free": [q[6]]}):
                assert np.allclose(solver.solve_all(T.tolist(), **asked).free_ranges, ranges, atol=1e-9)
        assert any(a - 1e-7 <= q[6] <= b + 1e-7 for a, b in ranges), (q[6], ranges)
        for a, b in ranges:
            assert a <= b and len(c.solve(T, free=[a])) and len(c.solve(T, free=[b]))
            assert len(c.solve(T, free=[0.5 * (a + b)])) or b - a < 0.2  # a narrow window may dip
            for outside in (a - 1e-5, b + 1e-5):
                if lo < outside < hi and not any(x <= outside <= y for x, y in ranges):
                    assert not len(c.solve(T, free=[outside])), (outside, ranges)
        for (_, b), (a, _) in zip(ranges, ranges[1:], strict=False):
            assert not len(c.solve(T, free=[0.5 * (a + b)]))


@pytest.mark.parametrize("name", ["kinova_gen3", "abb_yumi_right"])
def test_seven_axis_arms_over_the_general_6r(name):
    """Kinova Gen3 and the YuMi arm (no spherical end: the general 6R at each value of joint 7)
    through C: at the configuration's own q7 it is among the solutions, each exact; the search from
    next to it gives its branch first."""
    robot = load_spec(ROOT / "specs" / f"{name}.yaml")
    solver = load_c_solver(name)
    assert solver.FREE_JOINTS == (6,) and solver.METHOD == "closed form"
    check_free(robot, solver, 6, 12, 21)
    check_seed(robot, solver, 4, 22)


def random_slide_arm(where: str, seed: int) -> Robot:
    """A random spherical-wrist 6R with a slide added along a random direction: ``first`` (a track
    under the arm) or ``last`` (a slide at the tool); the slide has limits, the revolute joints none."""
    rng = np.random.default_rng(seed)
    H6 = [unit(rng.standard_normal(3)) for _ in range(6)]
    P6 = rng.uniform(-0.4, 0.4, (7, 3))
    P6[4] = P6[5] = 0.0  # axes 4, 5, 6 meet
    slide, offset = unit(rng.standard_normal(3)), rng.uniform(-0.3, 0.3, 3)
    revolute = [Joint(f"j{i + 1}") for i in range(6)]
    track = Joint("slide", kind="prismatic", limits=(-0.3, 0.5))
    if where == "first":
        H, P, joints = [slide, *H6], [offset, *P6], [track, *revolute]
    else:
        H, P, joints = [*H6, slide], [*P6[:6], offset, P6[6]], [*revolute, track]
    return Robot(name=f"slide_{where}_{seed}", H=np.array(H), P=np.array(P), joints=tuple(joints))


@pytest.mark.parametrize("where, seed", [("first", 41), ("last", 42), ("first", 43)])
def test_random_arms_with_a_free_slide(where, seed):
    """A slide at either end is the free joint (E(−v) a shift): every solution at its value, in both
    backends, and the search over its range returns the generating configuration's branch first."""
    robot = random_slide_arm(where, seed)
    joint = 0 if where == "first" else 6
    generated = build(robot)
    assert generated.plan.pattern.startswith(
        f"joint {joint + 1} free: "
    ) and generated.module.FREE_JOINTS == (joint,)
    check_free(robot, generated.module, joint, 20, seed)
    check_seed(robot, generated.module, 4, seed + 1)
    compiled = ikgen.compile(robot)
    check_free(robot, compiled, joint, 20, seed + 2)
    check_seed(robot, compiled, 4, seed + 3)


@pytest.mark.parametrize("backend", ["python", "c"])
def test_free_values_are_checked(backend):
    solver = load_generated("franka_panda") if backend == "python" else load_c_solver("franka_panda")
    T = solver.fk([0.1] * 7)
    for bad in ([0.1, 0.2], [float("nan")], ["x"]):
        with pytest.raises(ValueError, match="free"):
            solver.solve(T, free=bad)
    puma = load_generated("puma560") if backend == "python" else load_c_solver("puma560")
    with pytest.raises((ValueError, TypeError)):
        puma.solve_all(puma.fk([0.1] * 6), free=[0.3])  # no free joints
    far = [[1.0, 0.0, 0.0, 5.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]]
    assert solver.solve_all(far).status == "none" and len(solver.solve(far, free=[0.0])) == 0


@pytest.mark.parametrize("backend, size", [("python", 4e-6), ("c", 1e-8), ("c", 4e-6)])
def test_calibrated_seven_axis_arm(backend, size):
    """The iiwa with every axis turned and every offset moved by about `size` (a calibrated arm,
    snapped for the derivation): at each free value every solution meets the pose to 1e-10 on the
    true fk, the free joint stays where it was asked, and the generating configuration comes back
    (away from the six joints' singularities, where a model error moves roots by its square root)."""
    robot = load_spec(ROOT / "specs" / "kuka_iiwa14.yaml")
    rng = np.random.default_rng(int(size * 1e9))
    H = robot.H + size * rng.standard_normal(robot.H.shape)
    H /= np.linalg.norm(H, axis=1)[:, None]
    P = robot.P + size * rng.standard_normal(robot.P.shape)
    robot = Robot(name="iiwa_cal", H=H, P=P, joints=robot.joints)
    generated = build(robot)
    assert generated.plan.pattern.startswith("joint 7 free: ")
    solver = generated.module if backend == "python" else ikgen.compile(robot)
    tried = 0
    for _ in range(60):
        q = kin.random_configuration(robot, rng)
        s = np.linalg.svd(np.delete(kin.jacobian(robot, q), 6, axis=1), compute_uv=False)
        if s[-1] / s[0] < 1e-3:
            continue
        tried += 1
        T = kin.fk(robot, q)
        result = solver.solve_all(T.tolist(), free=[q[6]], ignore_limits=True)
        for sol in result.solutions:
            assert max(kin.pose_error(robot, sol, T)) <= 1e-10 and abs(sol[6] - q[6]) < 1e-12
        assert any(kin.same_configuration(robot, sol, q, 1e-6) for sol in result.solutions), q
    assert tried > 30


def test_a_free_joint_only_where_holding_it_keeps_the_task():
    """A planar task reads x and y only: the base turned back about an axis across z would mix in z,
    so such an arm is not given joint 1 free; the same arm about z is (a planar 2R left)."""
    from ikgen.spec import robot_from_dict

    def arm(first_axis):
        return robot_from_dict(
            {
                "name": "arm3",
                "task": "translation_xy2d",
                "hp": {"H": [first_axis, [0, 0, 1], [0, 0, 1]], "P": [[0, 0, 0], *[[1, 0, 0]] * 3]},
            }
        )

    robot = arm([0, 0, 1])
    planar = build(robot)
    assert planar.plan.pattern.startswith("joint 1 free: ")
    check_free(robot, planar.module, 0, 10, 1)
    assert build(arm([1, 0, 0])).plan.method == "numeric"


def random_8_joint_arm(kind: str, seed: int) -> Robot:
    """Eight joints for a full pose, from a random closed-form 6R (``track_7r``: a 7R with a spherical
    shoulder on a slide; ``gantry``: a spherical-wrist 6R under two slides; ``ends``: a spherical-wrist
    6R between two more revolute joints). Slides have limits, revolute joints none."""
    rng = np.random.default_rng(seed)
    H = [unit(rng.standard_normal(3)) for _ in range(8)]
    P = rng.uniform(-0.4, 0.4, (9, 3))
    slide = Joint("slide", kind="prismatic", limits=(-0.3, 0.5))
    joints = [Joint(f"j{i + 1}") for i in range(8)]
    if kind == "track_7r":  # joints 2, 3, 4 meet
        P[2] = P[3] = 0.0
        joints[0] = slide
    elif kind == "gantry":  # joints 6, 7, 8 meet
        P[6] = P[7] = 0.0
        joints[0], joints[1] = slide, Joint("slide2", kind="prismatic", limits=(-0.4, 0.2))
    else:  # joints 5, 6, 7 meet: the 6R of joints 2-7
        P[5] = P[6] = 0.0
    return Robot(name=f"r8_{kind}_{seed}", H=np.array(H), P=P, joints=tuple(joints))


FREE_8 = {"track_7r": (0, 7), "gantry": (0, 1), "ends": (0, 7)}


def check_self_motion(robot: Robot, solver, q: np.ndarray, samples: int) -> None:
    """The self-motion at fk(q): every sample reaches the pose inside the limits, the curves run along
    increasing values of the first free joint with the others held, and at each sampled set of free
    values every solution there lies on a curve."""
    T = kin.fk(robot, q)
    first, *others = solver.FREE_JOINTS
    curves = solver.self_motion(T.tolist(), samples=samples)
    lo, hi = np.array(robot.limits_or_default()).T
    for curve in curves:
        for s in curve:
            assert max(kin.pose_error(robot, s, T)) <= 1e-10 * max(robot.length_scale(), 1.0)
            assert np.all(s >= lo - 1e-9) and np.all(s <= hi + 1e-9)
        assert [s[first] for s in curve] == sorted(s[first] for s in curve)
        assert all(s[j] == curve[0][j] for s in curve for j in others)
    points = [np.asarray(s) for c in curves for s in c]
    assert points
    for k in np.random.default_rng(samples).choice(len(points), 5):
        free = [points[k][j] for j in solver.FREE_JOINTS]
        there = [p for p in points if all(p[j] == v for j, v in zip(solver.FREE_JOINTS, free, strict=True))]
        assert len(there) == len(solver.solve(T, free=free))


@pytest.mark.parametrize("kind, seed", [("track_7r", 61), ("gantry", 62), ("ends", 63), ("track_7r", 64)])
def test_random_eight_joint_arms_hold_two_end_joints_free(kind, seed):
    """n = m + 2: two end joints are held (a slide, or the joint at the other end, then the next),
    and the six left solve in closed form. In both backends every solution at the free values is
    exact and q is among them, the search from next to q returns its branch first (over the plane of
    the two free values), the self-motion's samples reach the pose, and C finds what Python finds."""
    robot = random_8_joint_arm(kind, seed)
    generated = build(robot)
    python, c = generated.module, ikgen.compile(robot)
    assert python.FREE_JOINTS == c.FREE_JOINTS == FREE_8[kind], generated.plan.pattern
    check_free(robot, python, FREE_8[kind], 15, seed)
    check_free(robot, c, FREE_8[kind], 25, seed + 1)
    check_seed(robot, python, 3, seed + 2)
    check_seed(robot, c, 10, seed + 3)
    rng = np.random.default_rng(seed + 4)
    for s in (None, list(kin.random_configuration(robot, rng))):
        q = kin.random_configuration(robot, rng)
        T = kin.fk(robot, q)
        a, b = python.solve_all(T.tolist(), seed=s), c.solve_all(T, seed=s)
        assert (a.status, a.free_joints) == (b.status, b.free_joints) == ("infinite", list(FREE_8[kind]))
        assert len(a.solutions) == len(b.solutions)
        # the same minima of the distance over the plane of the free values, as near as the pair
        # refinement ends them: its Gauss-Newton steps stop where a step no longer lowers d, and next
        # to a kink of d (a branch's end) a rounding difference between the backends stops them up to
        # about 1e-7 of d apart (README "Known limits"): distances to 1e-6 relative, points to 1e-4
        mid = s or [(lo + hi) / 2 for lo, hi in robot.limits_or_default()]
        for x, y in zip(a.solutions, b.solutions, strict=True):
            dx, dy = _distance(c, x, mid), _distance(c, y, mid)
            assert abs(dx - dy) <= 1e-6 * (1.0 + dx) and np.abs(np.subtract(x, y)).max() < 1e-4, (x, y)
    check_self_motion(robot, c, kin.random_configuration(robot, rng), 24)


def test_the_shipped_arm_on_a_track():
    """The Panda on a 3 m track (eight joints): the track and joint 8 free; every solution at their
    values, the seed's branch first in both backends, the self-motion inside the limits, and each
    free joint's feasible values (the values at which some value of the other has a solution)."""
    name = "franka_panda_on_track"
    robot = load_spec(ROOT / "specs" / f"{name}.yaml")
    python, c = load_generated(name), load_c_solver(name)
    assert python.FREE_JOINTS == c.FREE_JOINTS == (0, 7) and python.METHOD == "closed form"
    for solver, samples in ((python, 6), (c, 20)):
        check_free(robot, solver, (0, 7), samples, 71)
        check_seed(robot, solver, samples, 72)
    rng = np.random.default_rng(73)
    q = kin.random_configuration(robot, rng)
    check_self_motion(robot, c, q, 40)
    T = kin.fk(robot, q)
    ranges = c.free_ranges(T, samples=12)
    assert np.allclose(
        np.concatenate(ranges[0]), np.concatenate(python.free_ranges(T.tolist(), samples=12)[0])
    )
    assert len(ranges) == 2
    assert all(any(a - 1e-7 <= q[j] <= b + 1e-7 for a, b in r) for j, r in zip((0, 7), ranges, strict=True))
    for a, b in ranges[0]:  # the track's ends: solutions at some value of joint 8
        assert 0.0 - 1e-9 <= a <= b <= 3.0 + 1e-9


def test_the_arm_on_a_track_solves_every_target_from_mid_range():
    """TRAC-IK's protocol on the Panda on its track: targets from uniform configurations inside the
    limits, the seed at mid-range. Every target gets a solution exact to 1e-10 in C (500 targets;
    while the landing ignored the joint limits, 4 of them got none), and the Python module finds the
    same first solution (40 of them)."""
    name = "franka_panda_on_track"
    robot = load_spec(ROOT / "specs" / f"{name}.yaml")
    python, c = load_generated(name), load_c_solver(name)
    rng = np.random.default_rng(0)
    targets = [kin.fk(robot, kin.random_configuration(robot, rng)) for _ in range(500)]
    mid = [0.5 * (lo + hi) for lo, hi in robot.limits_or_default()]
    for k, T in enumerate(targets):
        found = c.solve(T, seed=mid)
        assert len(found) and max(kin.pose_error(robot, found[0], T)) <= 1e-10, k
        if k < 40:
            assert np.allclose(python.solve(T.tolist(), seed=mid)[0], found[0], atol=1e-9), k


@pytest.mark.parametrize("kind, seed", [("gantry", 81), ("ends", 82)])
def test_the_two_joint_search_ends_at_a_local_minimum_and_lists_each_solution_once(kind, seed):
    """Over two free joints, from seeds anywhere: no solution a step of 1e-3 or 1e-2 along either free
    joint from the first one's free values (inside the limits: along a limit the first one is at) is
    nearer the seed; a seed that is itself a solution gives each solution once; with free values and a
    seed, the free joints stay where they were asked (continuous ones too); the feasible ranges end at
    a tolerance below a float's spacing too, and a count of samples must be an integer."""
    robot = random_8_joint_arm(kind, seed)
    c = ikgen.compile(robot)
    joints = c.FREE_JOINTS
    lo, hi = np.array(robot.limits_or_default()).T
    rng = np.random.default_rng(seed)
    for _ in range(4):
        q = kin.random_configuration(robot, rng)
        T = kin.fk(robot, q)
        for s in (list(kin.random_configuration(robot, rng)), list(q)):
            first = c.solve(T, seed=s)[0]
            nearest = _distance(c, first, s)
            for k, j in enumerate(joints):
                for step in (1e-3, -1e-3, 1e-2, -1e-2):
                    moved = [first[i] for i in joints]
                    moved[k] += step
                    if not lo[j] <= moved[k] <= hi[j]:
                        continue
                    others = c.solve(T, free=moved)
                    assert all(_distance(c, x, s) >= nearest - 1e-9 for x in others), (k, step, q)
        solutions = np.asarray(c.solve(T, seed=list(q)))
        gaps = np.abs(solutions[:, None, :] - solutions[None, :, :]).max(axis=2) + np.eye(len(solutions))
        assert gaps.min() > 1e-9  # each solution once
        asked = [
            q[j] + 2 * np.pi if robot.limits_or_default()[j] == (-np.pi, np.pi) else q[j] for j in joints
        ]
        held = c.solve(T, free=asked, seed=list(q + 3.0))
        assert len(held) and all(np.allclose([x[j] for j in joints], asked, atol=0) for x in held)
    assert len(c.free_ranges(T, samples=6, tol=1e-300)) == 2
    for bad in (2.5, "10", None, True, 10**12):
        with pytest.raises(ValueError, match="samples"):
            c.self_motion(T, samples=bad)
