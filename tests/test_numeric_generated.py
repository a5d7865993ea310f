"""Generated numeric solvers (the redundant arms in specs/, and --method numeric), both backends."""

from __future__ import annotations

import numpy as np
import pytest
from support import NUMERIC_NAMES, ROOT, far_target, load_c_solver, load_generated, reads_position, target_for

from ikgen import kinematics as kin
from ikgen.generate import build
from ikgen.spec import load_spec


@pytest.fixture(params=["python", "c"])
def backend(request) -> str:
    return request.param


def solver_for(name: str, backend: str):
    return load_generated(name) if backend == "python" else load_c_solver(name)


def test_the_redundant_arms_ship_numeric_solvers():
    redundant = ["cup_place", "cup_transit", "franka_panda", "kuka_iiwa14", "spider_planar"]
    assert sorted(NUMERIC_NAMES) == redundant


@pytest.mark.parametrize("name", NUMERIC_NAMES)
def test_numeric_solver_finds_a_solution_on_the_pose_within_the_limits(name, backend):
    robot = load_spec(ROOT / "specs" / f"{name}.yaml")
    solver = solver_for(name, backend)
    assert solver.METHOD == "numeric"
    rng = np.random.default_rng(8)
    lo, hi = np.array(robot.limits_or_default()).T
    for _ in range(15):
        _, T = target_for(robot, kin.random_configuration(robot, rng))
        result = solver.solve_all(T.tolist())
        assert result.status == "numeric" and len(result.solutions) == 1
        (q,) = result.solutions
        assert max(kin.pose_error(robot, q, T)) <= 1e-9
        assert np.all(np.array(q) >= lo - 1e-12) and np.all(np.array(q) <= hi + 1e-12)


@pytest.mark.parametrize("name", NUMERIC_NAMES)
def test_seeded_solve_returns_the_nearest_solution_first(name, backend):
    robot = load_spec(ROOT / "specs" / f"{name}.yaml")
    solver = solver_for(name, backend)
    rng = np.random.default_rng(9)
    for _ in range(5):
        q, T = target_for(robot, kin.random_configuration(robot, rng))
        near = solver.solve(T.tolist(), seed=list(q + 1e-3))
        # the seed's own basin: q's neighbourhood (the solver lists the 2π turn nearest zero)
        assert kin.same_configuration(robot, near[0], q, tol=0.05)
        several = solver.solve_all(T.tolist(), seed=list(q), first_only=False, restarts=12).solutions
        distances = [np.linalg.norm(np.array(s) - q) for s in several]
        assert distances == sorted(distances) and len(several) >= 1


@pytest.mark.parametrize("name", NUMERIC_NAMES)
def test_unreachable_pose_spends_the_budget_and_says_none(name, backend):
    robot = load_spec(ROOT / "specs" / f"{name}.yaml")
    if not reads_position(robot):
        pytest.skip(f"{robot.task.kind} reads no point from the target: every target is in reach")
    result = solver_for(name, backend).solve_all(far_target(robot).tolist(), restarts=8)
    assert result.status == "none" and result.solutions == []


def test_ipopt_path_of_the_python_module():
    robot = load_spec(ROOT / "specs" / "franka_panda.yaml")
    module = load_generated("franka_panda")
    T = kin.fk(robot, kin.random_configuration(robot, np.random.default_rng(10)))
    (q,) = module.solve_ipopt(T.tolist())
    assert max(kin.pose_error(robot, q, T)) <= 1e-9


def test_method_numeric_on_an_arm_with_a_closed_form():
    """--method numeric on a 6R arm: one solution, and it is one of the closed form's."""
    robot = load_spec(ROOT / "specs" / "puma560.yaml")
    numeric = build(robot, method="numeric").module
    closed = load_generated("puma560")
    rng = np.random.default_rng(11)
    for _ in range(5):
        T = kin.fk(robot, kin.random_configuration(robot, rng)).tolist()
        (q,) = numeric.solve(T)
        assert any(np.allclose(q, s, atol=1e-7) for s in closed.solve(T))
