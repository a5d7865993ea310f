"""Issue 15: the seed's distance, weighted, on every kind of solver (closed form, redundant search,
numeric; Python and C alike): the solutions come in order of Σ w_j Δq_j², the first is the nearest
in that metric, a bad weight is a ValueError naming it; and a numeric solve seeded from a database
(seed_from=) solves what one start at mid-range misses."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from support import ROOT, load_c_solver, load_generated

import ikgen
from ikgen import kinematics as kin
from ikgen.database import IKDatabase
from ikgen.spec import load_spec


def weighted(a, b, w, robot) -> float:
    total = 0.0
    for j, joint in enumerate(robot.joints):
        d = a[j] - b[j]
        if joint.revolute and joint.limits is None:
            d = math.remainder(d, 2 * math.pi)
        total += w[j] * d * d
    return total


@pytest.fixture(scope="module", params=["python", "c"])
def puma(request):
    name = "puma560"
    return load_spec(ROOT / "specs" / f"{name}.yaml"), (
        load_generated if request.param == "python" else load_c_solver
    )(name)


@settings(max_examples=15, deadline=None, derandomize=True)
@given(seed=st.integers(0, 10_000), w=st.lists(st.floats(0.0, 50.0), min_size=6, max_size=6).filter(any))
def test_solutions_come_in_order_of_the_weighted_distance(puma, seed, w):
    robot, solver = puma
    rng = np.random.default_rng(seed)
    q = kin.random_configuration(robot, rng)
    T = kin.fk(robot, q)
    start = q + rng.uniform(-1.5, 1.5, 6)
    solutions = solver.solve_all(T.tolist(), seed=start.tolist(), weights=w, ignore_limits=True).solutions
    distances = [weighted(s, start, w, robot) for s in solutions]
    assert distances == sorted(distances)
    assert len(solver.solve(T, seed=start.tolist(), weights=w, ignore_limits=True)) == len(solutions)


def test_a_heavy_joint_changes_which_solution_comes_first():
    """A seed with the base joint of one solution A and the other joints of another, B: unweighted,
    B comes first (one joint off); with the base weighed a hundredfold, one with A's base does."""
    robot = load_spec(ROOT / "specs" / "puma560.yaml")
    module, compiled = load_generated("puma560"), load_c_solver("puma560")
    q = np.array([0.4, -0.6, 0.5, 0.3, 0.8, -0.2])
    T = kin.fk(robot, q).tolist()
    solutions = [np.array(s) for s in module.solve_all(T, ignore_limits=True).solutions]
    A = min(solutions, key=lambda s: np.abs(s - q).max())
    B = max((s for s in solutions if abs(s[0] - A[0]) > 0.1), key=lambda s: np.sum((s[1:] - A[1:]) ** 2))
    start = np.concatenate([A[:1], B[1:]])
    assert np.sum((A[1:] - B[1:]) ** 2) > (A[0] - B[0]) ** 2  # B is the nearer unweighted
    heavy = [100.0, 1, 1, 1, 1, 1]
    for solver in (module, compiled):
        plain = solver.solve_all(T, seed=start.tolist(), ignore_limits=True).solutions[0]
        first = solver.solve_all(T, seed=start.tolist(), weights=heavy, ignore_limits=True).solutions[0]
        assert np.allclose(plain, B, atol=1e-9) and abs(first[0] - A[0]) < 1e-9
        assert np.allclose(first, min(solutions, key=lambda s: weighted(s, start, heavy, robot)), atol=1e-9)


@pytest.mark.parametrize("backend", ["python", "c"])
def test_the_redundant_search_weighs_its_distance(backend):
    """The Panda's search over its free joint: weighted, its first solution is no farther in the
    weighted metric than the unweighted search's first (which minimises the other metric)."""
    robot = load_spec(ROOT / "specs" / "franka_panda.yaml")
    solver = (load_generated if backend == "python" else load_c_solver)("franka_panda")
    rng = np.random.default_rng(4)
    w = [1, 1, 1, 1, 1, 1, 30.0]
    for _ in range(4):
        q = kin.random_configuration(robot, rng)
        T = kin.fk(robot, q).tolist()
        start = (q + rng.uniform(-0.3, 0.3, 7)).tolist()
        plain = solver.solve_all(T, seed=start).solutions[0]
        heavy = solver.solve_all(T, seed=start, weights=w).solutions[0]
        assert weighted(heavy, start, w, robot) <= weighted(plain, start, w, robot) + 1e-9
        assert max(kin.pose_error(robot, heavy, T)) <= 1e-9


def test_python_and_c_agree_on_the_weighted_search():
    python, c = load_generated("franka_panda"), load_c_solver("franka_panda")
    robot = load_spec(ROOT / "specs" / "franka_panda.yaml")
    T = kin.fk(robot, [0.2, -0.4, 0.3, -2.0, 0.1, 1.6, 0.5]).tolist()
    w = [5, 1, 1, 1, 1, 1, 2.0]
    a = python.solve_all(T, seed=[0.0, -0.3, 0.0, -1.8, 0.0, 1.5, 0.3], weights=w).solutions
    b = c.solve_all(T, seed=[0.0, -0.3, 0.0, -1.8, 0.0, 1.5, 0.3], weights=w).solutions
    assert np.allclose(a[0], b[0], atol=1e-9)


BAD_WEIGHTS = [
    ([1, 1, 1], "expected 6 numbers"),
    ([1, 1, -1, 1, 1, 1], ">= 0"),
    ([0] * 6, "not all zero"),
    ([1, 1, math.nan, 1, 1, 1], ">= 0"),
    ([1, 1, math.inf, 1, 1, 1], ">= 0"),
]


@pytest.mark.parametrize("weights, message", BAD_WEIGHTS)
@pytest.mark.parametrize("name", ["puma560", "cup_transit", "franka_panda"])
@pytest.mark.parametrize("backend", ["python", "c"])
def test_bad_weights_are_a_value_error(name, backend, weights, message):
    robot = load_spec(ROOT / "specs" / f"{name}.yaml")
    solver = (load_generated if backend == "python" else load_c_solver)(name)
    weights = (weights + [weights[-1]])[: robot.dof] if len(weights) == 6 and robot.dof != 6 else weights
    if len(weights) != robot.dof:
        message = f"expected {robot.dof} numbers"
    q = kin.random_configuration(robot, np.random.default_rng(0))
    T = kin.task_frames(robot, q)[0].tolist()
    with pytest.raises(ValueError, match=f"weights: .*{message}"):
        solver.solve_all(T, seed=list(q), weights=weights)


@pytest.mark.parametrize("name", ["puma560", "franka_panda"])
@pytest.mark.parametrize("backend", ["python", "c"])
def test_a_bad_seed_is_a_value_error_that_says_what_is_wrong(name, backend):
    """A seed of the wrong length names the count it got; one with a value that is not finite shows
    the values."""
    robot = load_spec(ROOT / "specs" / f"{name}.yaml")
    solver = (load_generated if backend == "python" else load_c_solver)(name)
    T = kin.task_frames(robot, kin.random_configuration(robot, np.random.default_rng(1)))[0].tolist()
    with pytest.raises(ValueError, match=f"seed: expected {robot.dof} numbers, got 3"):
        solver.solve_all(T, seed=[0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match=f"seed: expected {robot.dof} finite numbers, got 0.0, nan"):
        solver.solve_all(T, seed=[0.0, math.nan] + [0.0] * (robot.dof - 2))


@pytest.mark.parametrize("backend", ["python", "c"])
def test_a_numeric_solve_seeded_from_a_database(backend):
    """cup_transit (a numeric solver): seeded from a database, the solve starts from the stored
    configuration of the nearest pose (the same solutions as that seed's one start), solves every
    target of a seeded sample to the acceptance level; a database giving bad configurations is a
    ValueError."""
    robot = load_spec(ROOT / "specs" / "cup_transit.yaml")
    solver = (load_generated if backend == "python" else load_c_solver)("cup_transit")
    table = IKDatabase.build(robot, 5_000, seed=2)
    rng = np.random.default_rng(1)
    for _ in range(30):
        q = kin.random_configuration(robot, rng)
        T = kin.task_frames(robot, q)[0].tolist()
        found = solver.solve_all(T, seed_from=table, restarts=1).solutions
        assert len(found) and max(kin.pose_error(robot, found[0], T)) <= 1e-9
        nearest = table.nearest(np.array(T), 1)[0][0]
        first = solver.solve_all(T, seed=list(nearest), restarts=1).solutions
        if len(first):
            assert np.allclose(found, first, atol=0)

    class Broken:
        def nearest(self, pose, k):
            return [[0.0, 1.0]]

    with pytest.raises(ValueError, match="seed_from: nearest"):
        solver.solve_all(T, seed_from=Broken())


def test_compile_keeps_the_keywords():
    solver = ikgen.compile(ROOT / "specs" / "planar_2r.yaml", check=False)
    assert len(
        solver.solve(
            [[1, 0, 0, 0.5], [0, 1, 0, 0.3], [0, 0, 1, 0], [0, 0, 0, 1]], seed=[0.1, 0.2], weights=[1, 2]
        )
    )


BRANCHED = ["puma560", "ur5", "abb_irb120", "fanuc_crx10ia", "franka_panda", "scara_ls6", "planar_3r"]


@pytest.mark.parametrize("name", BRANCHED)
def test_each_solution_names_its_branch_alike_in_both_backends(name):
    """solve_all(T).branches: one tuple a solution, an option index for each of BRANCHES; the
    solutions of a generic pose of a closed form are on distinct branches (a general 6R's roots
    too), the generating configuration on the branch of the candidate it is, Python and C alike."""
    robot = load_spec(ROOT / "specs" / f"{name}.yaml")
    python, c = load_generated(name), load_c_solver(name)
    rng = np.random.default_rng(7)
    for _ in range(5):
        q = kin.random_configuration(robot, rng)
        T = kin.task_frames(robot, q)[0].tolist()
        free = {"free": [float(q[j]) for j in python.FREE_JOINTS]} if python.FREE_JOINTS else {}
        a, b = python.solve_all(T, ignore_limits=True, **free), c.solve_all(T, ignore_limits=True, **free)
        assert a.branches == b.branches and len(a.branches) == len(a.solutions)
        sizes = [options for _, options in python.BRANCHES]
        for branch in a.branches:
            assert branch is not None and len(branch) == len(sizes)
            assert all(0 <= k < n for k, n in zip(branch, sizes, strict=True))
        if not a.singular:
            assert len(set(a.branches)) == len(a.branches), a.branches


def test_a_branch_holds_along_a_path_away_from_singularities():
    """Following a random joint-space curve away from singular configurations, the solution that
    continues the generating one keeps its branch; the other branches keep theirs too."""
    robot = load_spec(ROOT / "specs" / "puma560.yaml")
    module = load_generated("puma560")
    rng = np.random.default_rng(11)
    held = 0
    for _ in range(20):
        a = kin.random_configuration(robot, rng)
        b = a + rng.uniform(-0.8, 0.8, 6)
        path = [a + t * (b - a) for t in np.linspace(0, 1, 25)]
        if min(kin.singular_values(robot, q)[-1] for q in path) < 1e-2:
            continue  # the curve passes near a singularity: branches may swap there
        labels = []
        for q in path:
            result = module.solve_all(kin.fk(robot, q).tolist(), ignore_limits=True)
            k = min(range(len(result.solutions)), key=lambda i: _gap(result.solutions[i], q))
            labels.append(result.branches[k])
        assert len(set(labels)) == 1, labels
        held += 1
    assert held >= 3


def _gap(a, b) -> float:
    return max(abs(math.remainder(x - y, 2 * math.pi)) for x, y in zip(a, b, strict=True))


def test_a_numeric_solver_has_no_branches():
    module = load_generated("cup_transit")
    robot = load_spec(ROOT / "specs" / "cup_transit.yaml")
    T = kin.task_frames(robot, kin.random_configuration(robot, np.random.default_rng(0)))[0].tolist()
    result = module.solve_all(T)
    assert not hasattr(module, "BRANCHES") and (result.branches is None) == bool(result.solutions)


@pytest.mark.parametrize("backend", ["python", "c"])
def test_scaled_weights_give_the_same_order(backend):
    """Weights w and 1e300·w (whose products overflow unscaled) order the solutions alike."""
    robot = load_spec(ROOT / "specs" / "puma560.yaml")
    solver = (load_generated if backend == "python" else load_c_solver)("puma560")
    rng = np.random.default_rng(5)
    for _ in range(5):
        q = kin.random_configuration(robot, rng)
        T, start = kin.fk(robot, q).tolist(), (q + rng.uniform(-2, 2, 6)).tolist()
        w = list(rng.uniform(0.1, 3.0, 6))
        a = solver.solve_all(T, seed=start, weights=w, ignore_limits=True).solutions
        b = solver.solve_all(T, seed=start, weights=[1e300 * x for x in w], ignore_limits=True).solutions
        assert np.allclose(a, b)


@pytest.mark.parametrize(
    "weights",
    [
        "abcdef",
        ["a"] * 6,
        1.0,
        (x for x in range(6)),
        [None] * 6,
        [1j] * 6,
        [10**400] * 6,
        {k: 1 for k in range(6)},
        set(range(1, 7)),
        ["1"] * 6,
    ],
)
@pytest.mark.parametrize("backend", ["python", "c"])
def test_weights_of_other_types_are_a_value_error(backend, weights):
    solver = (load_generated if backend == "python" else load_c_solver)("puma560")
    robot = load_spec(ROOT / "specs" / "puma560.yaml")
    T = kin.fk(robot, [0.3, -0.8, 1.2, 0.4, 0.7, 0.2]).tolist()
    with pytest.raises(ValueError, match="weights: "):
        solver.solve_all(T, seed=[0.0] * 6, weights=weights)


@pytest.mark.parametrize("backend", ["python", "c"])
def test_seed_from_answers_of_the_wrong_shape_are_a_value_error(backend):
    robot = load_spec(ROOT / "specs" / "cup_place.yaml")
    solver = (load_generated if backend == "python" else load_c_solver)("cup_place")
    q = kin.random_configuration(robot, np.random.default_rng(0))
    T = kin.task_frames(robot, q)[0].tolist()
    for answer in ((), None, list(q), "abc", {1: 2}, [[0.0] * 5], [[math.nan] * 6]):

        class Database:
            def nearest(self, pose, k, answer=answer):
                return answer

        with pytest.raises(ValueError, match="seed_from: "):
            solver.solve_all(T, seed_from=Database())

    class Pairs:  # two configurations in a tuple are configurations, not (configurations, distances)
        def nearest(self, pose, k):
            return (list(q), list(q))

    assert len(solver.solve_all(T, seed_from=Pairs(), restarts=1).solutions)


@pytest.mark.parametrize("backend", ["python", "c"])
def test_seed_from_keeps_the_whole_budget_when_asked_for_every_solution(backend):
    """first_only=False runs the stored starts and then the solver's own: at least as many
    solutions as without a database."""
    robot = load_spec(ROOT / "specs" / "cup_place.yaml")
    solver = (load_generated if backend == "python" else load_c_solver)("cup_place")
    table = IKDatabase.build(robot, 2_000, seed=3)
    rng = np.random.default_rng(2)
    for _ in range(3):
        T = kin.task_frames(robot, kin.random_configuration(robot, rng))[0].tolist()
        alone = solver.solve_all(T, first_only=False, restarts=4).solutions
        seeded = solver.solve_all(T, first_only=False, restarts=4, seed_from=table).solutions
        assert len(seeded) >= len(alone)
        assert all(max(kin.pose_error(robot, s, T)) <= 1e-9 for s in seeded)
