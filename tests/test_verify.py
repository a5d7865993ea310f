"""``ikgen verify``: every shipped solver passes it on a small fixed sample, it catches a solver
that drops a branch, and a check with nothing to judge says "not run" and fails unless skipped."""

from __future__ import annotations

import dataclasses
import sys

import numpy as np
import pytest
from support import ALL_NAMES, ROOT, load_generated
from test_cli import assert_user_error, ikgen

import ikgen.verify as verify_module
from ikgen.spec import load_spec
from ikgen.verify import generic_rank, task_rank, verify


@pytest.mark.parametrize("name", ALL_NAMES)
def test_every_shipped_solver_passes_verify(name):
    robot = load_spec(ROOT / "specs" / f"{name}.yaml")
    module = load_generated(name)
    # the general 6R at a singular special configuration on the workspace's boundary (CRX-10iA and
    # HC10 with the wrist straight, q5 = 0 or π) can return no solution (README "Known limits"); its
    # non-singular special poses are all given back (tests/test_general_6r.py)
    skip = {"special"} if getattr(module, "_APPROXIMATE", False) else set()
    report = verify(robot, module, samples=3, seed=0, starts=2, skip=skip)
    assert report.passed, [c for c in report.checks if not c.passed] + report.misses


class DropsABranch:
    """A solver that loses its last solution: the kind of bug verify exists to catch."""

    def __init__(self, module):
        self.module = module

    def solve_all(self, pose, **options):
        result = self.module.solve_all(pose, **options)
        result.solutions = result.solutions[:-1]
        return result


def test_verify_reports_a_missed_branch_with_its_pose():
    robot = load_spec(ROOT / "specs" / "puma560.yaml")
    report = verify(robot, DropsABranch(load_generated("puma560")), samples=6, seed=1, starts=6)
    assert not report.passed
    failed = {c.name for c in report.checks if not c.passed}
    assert "completeness vs IPOPT" in failed or "recovery" in failed
    assert report.misses and "IPOPT found q =" in report.misses[0]


def test_verify_command_exit_status():
    done = ikgen("verify", str(ROOT / "specs" / "ur5.yaml"), "--samples", "3", "--starts", "2")
    assert done.returncode == 0, done.stdout + done.stderr
    assert "completeness vs IPOPT" in done.stdout and "FAIL" not in done.stdout


def checks_of(report) -> dict:
    return {c.name: c for c in report.checks}


PLANAR_2R = load_spec(ROOT / "specs" / "planar_2r.yaml")


def test_completeness_without_casadi_is_not_run_and_fails_unless_skipped(monkeypatch):
    monkeypatch.setitem(sys.modules, "casadi", None)  # `import casadi` raises ImportError
    module = load_generated("planar_2r")
    report = verify(PLANAR_2R, module, samples=3, starts=2)
    check = checks_of(report)["completeness vs IPOPT"]
    assert check.result == "not run" and "casadi is not installed" in check.detail
    assert not report.passed
    asked = verify(PLANAR_2R, module, samples=3, starts=2, skip={"completeness"})
    assert checks_of(asked)["completeness vs IPOPT"].result == "skipped"
    assert asked.passed, asked.checks


def test_recovery_with_no_generic_configuration_is_not_run_and_fails_unless_skipped():
    """The elbow held straight by its limits: every sampled configuration is singular."""
    joints = (PLANAR_2R.joints[0], dataclasses.replace(PLANAR_2R.joints[1], limits=(0.0, 0.0)))
    straight = dataclasses.replace(PLANAR_2R, joints=joints)
    assert generic_rank(straight, np.random.default_rng(0)) == 2
    assert task_rank(straight, [0.3, 0.0]) == 1
    module = load_generated("planar_2r")
    report = verify(straight, module, samples=4, starts=2)
    check = checks_of(report)["recovery"]
    assert check.result == "not run" and "none of the 4 configurations tried was generic" in check.detail
    assert not report.passed
    asked = verify(straight, module, samples=4, starts=2, skip={"recovery"})
    assert checks_of(asked)["recovery"].result == "skipped" and asked.passed, asked.checks


def test_a_numeric_solver_with_nothing_tried_is_not_run_and_fails_unless_skipped(monkeypatch):
    """No configuration can be put on the task: found, residual and special poses judged nothing."""
    monkeypatch.setattr(verify_module, "reachable_target", lambda robot, q: None)
    robot = load_spec(ROOT / "specs" / "spider_planar.yaml")
    module = load_generated("spider_planar")
    report = verify(robot, module, samples=3)
    results = {c.name: c.result for c in report.checks}
    assert results == {"worst residual": "not run", "found": "not run", "special poses": "not run"}
    assert "no pose was tried" in checks_of(report)["found"].detail and not report.passed
    partly = verify(robot, module, samples=3, skip={"found", "special"})
    assert not partly.passed  # the residual still judged nothing
    asked = verify(robot, module, samples=3, skip={"found", "special", "residual"})
    assert asked.passed and {c.result for c in asked.checks} == {"skipped"}


def test_verify_refuses_to_skip_a_check_it_does_not_have():
    with pytest.raises(ValueError, match="unknown check completenes"):
        verify(PLANAR_2R, load_generated("planar_2r"), samples=1, skip={"completenes"})


def test_verify_command_fails_on_a_check_not_run_and_passes_when_it_is_skipped():
    spec = str(ROOT / "specs" / "planar_2r.yaml")
    done = ikgen("verify", spec, "--samples", "3", "--starts", "0")
    assert done.returncode == 1, done.stdout + done.stderr
    assert "not run" in done.stdout and "no IPOPT starts" in done.stdout
    done = ikgen("verify", spec, "--samples", "3", "--starts", "0", "--skip", "completeness")
    assert done.returncode == 0, done.stdout + done.stderr
    assert "skipped" in done.stdout and "not run" not in done.stdout
    assert_user_error(ikgen("verify", spec, "--skip", "everything"), "--skip", "everything")
