"""Properties of the committed solvers in generated/, one parametrised suite over every shipped spec.

For seeded random configurations q within the limits, with T = FK(q) from the numpy model:
every solution reproduces T to 1e-9, q is among the solutions (modulo 2π), and the number of
branches matches the theory at generic poses. Plus unreachable, singular and infinite cases.
"""

from __future__ import annotations

import ast
import functools
import math
import subprocess
import sys

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from support import (
    ANALYTIC_NAMES,
    GENERATED,
    NUMERIC_NAMES,
    ROOT,
    SPECS,
    far_target,
    free_kwargs,
    is_singular_held,
    load_c_solver,
    load_generated,
    reads_position,
    shipped_plan,
    target_for,
)

from ikgen import kinematics as kin
from ikgen.backends import BACKENDS as PRINTERS
from ikgen.generate import build
from ikgen.spec import load_spec, robot_from_dict

# Solutions at a generic pose, ignoring joint limits: the product of the branch counts of the
# decomposition (2R: elbow up/down; 3R: front/back × elbow; wrist: ±q5). With a shoulder offset
# (the KUKA's a1) the arm reaching backwards cannot reach every wrist centre the forward one can:
# such poses have half the solutions.
THEORY = {
    "franka_panda": {4, 8},  # at each value of the free joint 7
    "franka_fr3": {4, 8},
    "franka_panda_on_track": {4, 8},  # at each value of the free joints (the track and joint 8)
    "kuka_iiwa14": {8},
    "kuka_iiwa7": {8},
    "ufactory_xarm7": {4, 8},
    "planar_2r": {2},
    "planar_rp": {2},
    "planar_3r": {2},
    "zyy_3r": {4},
    "spherical_2rp": {4},
    "gantry_3p3r": {2},
    "gimbal_3r": {2},  # rotation3d: pitch ±
    "zyy_xyx_6r": {8},
    "puma560": {8},
    "kuka_kr6_r900": {4, 8},
    # Real arms with a spherical wrist, axes 2 ∥ 3: a shoulder offset (a1 ≠ 0) halves some poses' count.
    **dict.fromkeys(
        ["abb_irb120", "staubli_tx2_60", "kawasaki_rs007n", "denso_vs060", "mitsubishi_rv4fr"], {8}
    ),
    **dict.fromkeys(
        [
            "kuka_kr210_r2700",
            "abb_irb1600",
            "abb_irb6700",
            "fanuc_lrmate200id",
            "fanuc_m710ic",
            "fanuc_r2000ic",
            "staubli_rx160",
            "yaskawa_gp8",
        ],
        {4, 8},
    ),
    # UR type (2 ∥ 3 ∥ 4): q1 (2) × q5 (2) × elbow (2 where the planar 2R reaches, else 0).
    **dict.fromkeys(["ur3e", "ur5", "ur5e", "ur10e", "ur16e", "ur20", "cup_grasp"], {2, 4, 6, 8}),
    "ur10e_on_track": {2, 4, 6, 8},  # at each track position (the free joint), the UR10e's
    # Tasks other than the full pose (issue 6)
    "scara_ls6": {2},  # elbow left / right
    "scara_rrrp": {2},
    "pan_tilt": {2},  # upright, or over the top with the pan turned by π
    "arm_5dof": {4, 8},  # arm postures × two wrists
    "gantry_xyz": {1},
    "palletiser_4axis": {2, 4},  # shoulder front/back × elbow up/down, where the arm reaches
    "youbot_arm": {2, 4},  # the same, with the roll free (status infinite everywhere)
    "cylindrical_rpp": {2},  # the radial slide on either side of the column
    # The small arms (issue 18)
    "interbotix_wx250": {4, 8},  # yaw × pitch sum × elbow, where the planar 2R reaches
    "pan_tilt_pointer": {2},  # tilt up, or over the top with the pan turned by π
    "cylindrical_prp": {2},  # the radial slide on either side of the column
    "drilling_4axis": {4},  # elbow left/right × the head's two ways of pointing the drill
    # General 6R (issue 13): the real roots of a degree-16 eliminant come in an even number; Kinova
    # Gen3 and the YuMi arm are 7R arms with joint 7 held at the configuration's value over the same
    # eliminant
    **dict.fromkeys(
        [
            "fanuc_crx10ia",
            "ufactory_xarm6",
            "kinova_gen3_lite",
            "kinova_j2n6s300",
            "yaskawa_hc10",
            "abb_crb15000_5_95",
            "kinova_gen3",
            "abb_yumi_right",
        ],
        {2, 4, 6, 8, 10, 12, 14, 16},
    ),
}
# Branch products above the largest count seen: the look-at distance has two roots, but one of them
# looks away from the target unless the target is nearer than the lens offset.
BRANCHES = {"pan_tilt": 4}
# The general 6R: 24 eigenvalue slots (16 real at most) times joint 1's two distances
BRANCHES.update(dict.fromkeys([n for n, c in THEORY.items() if max(c) == 16], 48))
NAMES = [p.stem for p in SPECS]


def test_every_shipped_spec_has_a_theory_count():
    """Every closed-form spec has its count (the numeric ones are the stacked tasks)."""
    assert sorted(THEORY) == sorted(ANALYTIC_NAMES)
    for n in NUMERIC_NAMES:  # redundant for their task, or a branching chain
        robot = load_spec(ROOT / "specs" / f"{n}.yaml")
        assert robot.dof > robot.task.dimension or not robot.serial


BACKENDS = ["python", "c"]


@pytest.fixture(params=BACKENDS)
def backend(request) -> str:
    """Every solver test runs on the Python module and on the compiled C solver."""
    return request.param


def robot_and_solver(name: str, backend: str = "python"):
    robot = load_spec(ROOT / "specs" / f"{name}.yaml")
    return robot, (load_generated(name) if backend == "python" else load_c_solver(name))


def angle_diff(robot, a, b) -> np.ndarray:
    d = np.asarray(a, dtype=float) - np.asarray(b, dtype=float)
    for i, j in enumerate(robot.joints):
        if j.revolute:
            d[i] = math.remainder(d[i], 2 * math.pi)
    return np.abs(d)


def configurations(robot) -> st.SearchStrategy:
    return st.tuples(*[st.floats(lo, hi, allow_nan=False) for lo, hi in robot.limits_or_default()])


@functools.cache
def approximate(name: str) -> bool:
    """The spec's solver finds its roots by an eigenvalue solver (the general 6R)."""
    return bool(load_generated(name)._APPROXIMATE)


def check_configuration(robot, solver, q, expected: set[int]) -> None:
    q, T = target_for(robot, q)
    held = free_kwargs(solver, q)  # a redundant arm: its free joints at q's values
    unlimited = solver.solve_all(T.tolist(), ignore_limits=True, **held)
    # At a singular configuration q belongs to a family (or a merged pair), so it need not be listed:
    # those poses are checked one by one below. Everywhere else q is found and the count is the theory's.
    # the general 6R's roots come from an eigenvalue solver: within a condition of 1e-5 of singular, q
    # is fixed only to ~1e-10/σ_min along the weak direction (README "Known limits"), so it counts
    # as singular there; a closed form's exact roots hold to 1e-7
    generic = not is_singular_held(robot, solver, q, 1e-5 if approximate(robot.name) else 1e-7)
    if approximate(robot.name):
        # the general 6R's split (joints 6 and 1 across the pose) degenerates where axes 1 and 6 are
        # parallel: the poses next to it are solved too, which recovers most but not all of that set
        # (README "Known limits"; the special poses in tests/test_general_6r.py)
        axes = kin.jacobian(robot, q)[3:]
        generic = generic and abs(axes[:, 0] @ axes[:, 5]) < 1.0 - 1e-6
    # within 1e-7 of a singular one a closed form can still lose every branch (README "Known limits":
    # the general 6R next to a singular configuration; an elbow next to straight along the next axis
    # is solved, tests/test_redundant.py)
    assert unlimited.status in ("finite", "infinite") or not generic
    for s in unlimited.solutions:
        ep, er = kin.pose_error(robot, s, T)
        assert ep < 1e-9 and er < 1e-9, (q, s, ep, er)
        frames = np.array(solver.fk(s)).reshape(-1, 4, 4)
        assert np.abs(frames - kin.task_frames(robot, s)).max() < 1e-12
    if generic:
        assert unlimited.status == "finite" and not unlimited.singular
        assert min(angle_diff(robot, s, q).max() for s in unlimited.solutions) < 1e-6
        assert len(unlimited.solutions) in expected
    limited = solver.solve_all(T.tolist(), **held)
    for s in limited.solutions:
        for v, j, (lo, hi) in zip(s, robot.joints, robot.limits_or_default(), strict=True):
            if j.limits is not None:
                assert lo - 1e-12 <= v <= hi + 1e-12
            elif j.revolute:
                assert -math.pi <= v <= math.pi
    if generic:  # q is within the limits, so its branch must survive them
        assert min(angle_diff(robot, s, q).max() for s in limited.solutions) < 1e-6


def property_test(examples: int):
    def decorate(fn):
        return settings(
            max_examples=examples, deadline=None, derandomize=True, suppress_health_check=list(HealthCheck)
        )(fn)

    return decorate


@pytest.mark.parametrize("name", ANALYTIC_NAMES)
def test_random_configurations_are_recovered(name, backend):
    robot, solver = robot_and_solver(name, backend)
    if approximate(name) and backend == "python":
        # the general 6R's Python module takes milliseconds a pose (its many classes are sampled in
        # tests/test_general_6r.py; the long run below takes 3000 a spec)
        @property_test(10)
        @given(configurations(robot))
        def run_general(q):
            check_configuration(robot, solver, q, THEORY[name])

        run_general()
        return

    @property_test(60)
    @given(configurations(robot))
    def run(q):
        check_configuration(robot, solver, q, THEORY[name])

    run()


@pytest.mark.slow
@pytest.mark.parametrize("name", ANALYTIC_NAMES)
def test_random_configurations_are_recovered_long(name, backend):
    robot, solver = robot_and_solver(name, backend)
    rng = np.random.default_rng(2026)
    for _ in range(3000):
        check_configuration(robot, solver, kin.random_configuration(robot, rng), THEORY[name])


@pytest.mark.parametrize("name", NAMES)
def test_unreachable_pose_has_no_solution(name, backend):
    robot, solver = robot_and_solver(name, backend)
    T = far_target(robot, 10.0)
    result = solver.solve_all(T.tolist())
    if not reads_position(robot):  # no point of the target is part of the task: it is reachable
        assert result.status in ("finite", "infinite", "numeric") and result.solutions
        return
    assert result.status == "none" and result.solutions == [] and len(solver.solve(T.tolist())) == 0


@pytest.mark.parametrize("name", ANALYTIC_NAMES)
def test_generated_module_metadata(name, backend):
    robot, solver = robot_and_solver(name, backend)
    assert solver.DOF == robot.dof and list(solver.JOINT_NAMES) == robot.joint_names
    assert solver.TASK == robot.task.kind
    assert solver.MAX_SOLUTIONS == BRANCHES.get(name, max(THEORY[name]))
    assert [None if lim is None else tuple(lim) for lim in solver.LIMITS] == [j.limits for j in robot.joints]
    header = (GENERATED / f"{name}_ik.py").read_text().splitlines()[:3]
    assert f"{name}.yaml" in header[0] and robot.spec_hash in header[0] and "ikgen 0.1.0" in header[0]
    assert header[1].startswith("# Pattern: ")


@pytest.mark.parametrize("name", NAMES)
def test_generated_is_up_to_date(name):
    """Regenerating gives identical bytes, the Python module and the C files from one derivation (CI
    fails when generated/ is stale)."""
    plan = shipped_plan(name)
    for language, how in (("python", "ikgen generate"), ("c", "ikgen generate --lang c")):
        for file, text in PRINTERS[language].render(plan).items():
            assert text == (GENERATED / file).read_text(), f"generated/{file} is stale: run {how}"


@pytest.mark.parametrize("name", NAMES)
def test_generated_module_imports_only_math(name):
    """At module level only math; a numeric solver imports casadi inside solve_ipopt, on demand."""
    tree = ast.parse((GENERATED / f"{name}_ik.py").read_text())
    top = {a.name for n in tree.body if isinstance(n, ast.Import) for a in n.names}
    top |= {n.module for n in tree.body if isinstance(n, ast.ImportFrom)}
    assert top == {"math"}
    imported = {a.name for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names}
    imported |= {n.module for n in ast.walk(tree) if isinstance(n, ast.ImportFrom)}
    assert imported == ({"math", "casadi"} if name in NUMERIC_NAMES else {"math"})


@pytest.mark.parametrize("name", NAMES)
def test_residual_lets_no_nan_or_infinity_pass(name):
    """A NaN in any fk entry the residual reads makes it infinite (max() alone would drop a NaN that
    is not its first argument); an entry it does not read leaves it as it was."""
    ik = load_generated(name)
    rng = np.random.default_rng(7)
    q = [float(v) for v in rng.uniform(-1.0, 1.0, ik.DOF)]
    f = list(ik._fk_flat(q))
    values = [float(v) for v in rng.uniform(-1.0, 1.0, 12 * len(ik.TARGETS) + len(ik.FREE_JOINTS))]
    clean = ik._residual(f, values)
    assert all(math.isfinite(v) for v in clean)
    poisoned = 0
    for k in range(len(f)):
        got = ik._residual(f[:k] + [math.nan] + f[k + 1 :], values)
        assert got in ((math.inf, math.inf), clean), (k, got)
        poisoned += got == (math.inf, math.inf)
    assert poisoned >= 2


def test_generated_module_runs_without_sympy_numpy_or_jinja():
    code = (
        "import sys\n"
        "for m in ('sympy', 'numpy', 'jinja2', 'casadi', 'ikgen'): sys.modules[m] = None\n"
        f"sys.path.insert(0, {str(GENERATED)!r})\n"
        "import zyy_xyx_6r_ik as ik\n"
        "T = ik.fk([0.1, 0.2, 0.3, 0.4, 0.5, 0.6])\n"
        "print(len(ik.solve(T, ignore_limits=True)))\n"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert done.stdout.strip() == "8"


def test_numpy_pose_and_nested_lists_agree(backend):
    robot, solver = robot_and_solver("zyy_xyx_6r", backend)
    T = kin.fk(robot, [0.3, -0.5, 0.9, 1.0, -0.7, 2.0])
    assert np.array_equal(solver.solve(T), solver.solve(T.tolist()))


@pytest.mark.parametrize(
    "pose, message",
    [
        ([[1, 0, 0], [0, 1, 0], [0, 0, 1]], "4x4"),
        ([[1, 0, 0, 0]] * 4, "last row"),
        ([[1, 0, 0, float("nan")], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], "finite"),
        ([[2, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], "orthonormal"),
        ([[-1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], "reflection"),
        ("pose", "4x4"),
        (np.eye(4, dtype=bool), "real numbers"),
        ([[True, False, False, 0], [False, True, False, 0], [False, False, True, 0], [0, 0, 0, 1]], "bool"),
    ],
)
def test_bad_pose_is_a_clear_value_error(pose, message, backend):
    _, solver = robot_and_solver("zyy_xyx_6r", backend)
    with pytest.raises(ValueError, match=message):
        solver.solve(pose)


@pytest.mark.parametrize(
    "q, message",
    [
        (None, "expected 6 joint values"),
        (5, "expected 6 joint values"),
        ("0.1 0.2", "expected 6 joint values"),
        ({0, 1, 2, 3, 4, 5}, "expected 6 joint values"),
        ([0.0] * 5, "got 5"),
        (["0.1"] * 6, "got str"),
        ([True] * 6, "got bool"),
        (np.zeros(6, dtype=bool), "got bool"),
        ([0.0] * 5 + [complex(1, 0)], "got complex"),
        ([0.0] * 5 + [float("inf")], "finite"),
    ],
)
def test_bad_joint_vector_is_a_clear_value_error(q, message, backend):
    """fk reads a joint vector by the pose reader's rule: real numbers, never parsed from strings."""
    _, solver = robot_and_solver("zyy_xyx_6r", backend)
    with pytest.raises(ValueError, match=message):
        solver.fk(q)
    assert len(solver.fk(np.arange(6, dtype=np.int32))) == 4  # integers are real numbers


# --- the five cases of the planar 2R closed form -----------------------------------------------


def planar_pose(x: float, y: float) -> list[list[float]]:
    return [[1, 0, 0, x], [0, 1, 0, y], [0, 0, 1, 0], [0, 0, 0, 1]]


def test_planar_2r_two_solutions_elbow_up_and_down(backend):
    _, solver = robot_and_solver("planar_2r", backend)
    result = solver.solve_all(planar_pose(1.1, 0.4))
    assert result.status == "finite" and not result.singular and len(result.solutions) == 2
    assert result.solutions[0][1] == pytest.approx(-result.solutions[1][1])


@pytest.mark.parametrize("radius", [1.6, 0.4])  # L1 + L2 (stretched) and L1 − L2 (folded)
def test_planar_2r_boundary_has_one_singular_solution(radius, backend):
    _, solver = robot_and_solver("planar_2r", backend)
    c, s = math.cos(0.7), math.sin(0.7)
    result = solver.solve_all(planar_pose(radius * c, radius * s))
    assert result.status == "finite" and result.singular and len(result.solutions) == 1
    assert abs(math.cos(result.solutions[0][1])) == pytest.approx(1.0, abs=1e-12)


@pytest.mark.parametrize("radius", [1.7, 0.3, 0.0])  # beyond reach, inside |L1 − L2|, at the base
def test_planar_2r_out_of_the_annulus_has_none(radius, backend):
    _, solver = robot_and_solver("planar_2r", backend)
    assert solver.solve_all(planar_pose(radius, 0.0)).status == "none"


def equal_link_2r():
    data = {
        "name": "equal_2r",
        "task": "translation_xy2d",
        "hp": {"H": [[0, 0, 1], [0, 0, 1]], "P": [[0, 0, 0], [0.5, 0, 0], [0.5, 0, 0]]},
    }
    robot = robot_from_dict(data)
    return robot, build(robot).module


def test_planar_2r_equal_links_origin_is_an_infinite_family():
    robot, solver = equal_link_2r()
    result = solver.solve_all(planar_pose(0.0, 0.0))
    assert result.status == "infinite" and result.singular and result.free_joints == [0]
    assert result.representative in result.solutions
    assert abs(result.representative[1]) == pytest.approx(math.pi)
    for s in result.solutions:
        assert kin.pose_error(robot, s, np.array(planar_pose(0, 0)))[0] < 1e-12


# --- singular families of the other shipped robots -----------------------------------------------


@pytest.mark.parametrize(
    "name, q, free",
    [
        ("zyy_xyx_6r", [0.3, -0.4, 0.8, 0.5, 0.0, -0.2], [3]),  # wrist axes 4 and 6 aligned
        ("gantry_3p3r", [0.5, 0.4, -0.1, 0.7, 0.0, 0.3], [3]),  # ZYZ wrist at q5 = 0
        ("zyy_3r", [0.0, math.pi / 2, 0.0], [0]),  # tool point on the base axis
        ("spherical_2rp", [0.0, math.pi / 2, 0.5], [0]),  # on the z axis above the shoulder
        ("spherical_2rp", [0.0, 0.0, 0.0], [0, 1]),  # at the shoulder
    ],
)
def test_singular_families_are_flagged_and_still_solved(name, q, free, backend):
    robot, solver = robot_and_solver(name, backend)
    T = kin.fk(robot, q)
    result = solver.solve_all(T.tolist(), ignore_limits=True)
    assert result.solutions
    for s in result.solutions:
        ep, er = kin.pose_error(robot, s, T)
        assert ep < 1e-9 and er < 1e-9
    assert result.status == "infinite" and result.singular and result.free_joints == free
    assert kin.is_singular(robot, q)


def test_wrist_singularity_solutions_reproduce_the_pose_with_the_representative(backend):
    robot, solver = robot_and_solver("zyy_xyx_6r", backend)
    T = kin.fk(robot, [0.3, -0.4, 0.8, 0.5, 0.0, -0.2])
    rep = solver.solve_all(T.tolist()).representative
    assert rep[3] == 0.0  # the free joint at its representative value; q6 takes up q4 + q6
    assert kin.pose_error(robot, rep, T)[1] < 1e-9


def test_elbow_stretched_is_singular_with_fewer_solutions(backend):
    robot, solver = robot_and_solver("zyy_3r", backend)
    T = kin.fk(robot, [0.5, 0.3, 0.0])
    result = solver.solve_all(T.tolist(), ignore_limits=True)
    assert result.singular and result.status == "finite" and len(result.solutions) == 2


def test_planar_rp_tangent_slide_is_singular(backend):
    _, solver = robot_and_solver("planar_rp", backend)
    # |p| = 0.1 = the slide's offset: the slide line touches the circle, d = −0.3 only
    result = solver.solve_all(planar_pose(0.0, 0.1))
    assert result.singular and len(result.solutions) == 1
    assert result.solutions[0][1] == pytest.approx(-0.3, abs=1e-6)


# --- joint limits and 2π turns ---------------------------------------------------------------------


def test_all_turns_lists_every_turn_inside_the_limits(backend):
    robot, solver = robot_and_solver("zyy_xyx_6r", backend)  # j6 spans [−6.3, 6.3]: about two turns
    T = kin.fk(robot, [0.3, -0.5, 0.9, 1.0, -0.7, 2.0])
    nearest = solver.solve(T)
    every = solver.solve(T, all_turns=True)
    assert len(every) > len(nearest)
    for s in every:
        assert -6.3 <= s[5] <= 6.3
        assert min(angle_diff(robot, s, n).max() for n in nearest) < 1e-12
    for n in nearest:  # the default keeps the turn nearest zero
        assert abs(n[5]) <= math.pi + 1e-12


def test_branches_outside_the_limits_are_dropped(backend):
    robot, solver = robot_and_solver(
        "spherical_2rp", backend
    )  # slide limited to [0, 1.2]: no negative lengths
    T = kin.fk(robot, [0.4, 0.3, 0.8])
    assert len(solver.solve(T, ignore_limits=True)) == 4
    limited = solver.solve(T)
    assert len(limited) == 2 and all(s[2] >= 0 for s in limited)


# --- regressions: frame independence, rounding in poses, odd inputs ----------------------------


def turned_base(robot, rpy=(0.3, 0.2, 0.1)):
    """The same robot with its base frame turned: every axis, offset and the tool rotated."""
    from dataclasses import replace

    Rb = kin.rpy_matrix(*rpy)
    return replace(robot, name="turned", H=robot.H @ Rb.T, P=robot.P @ Rb.T, R_tool=Rb @ robot.R_tool)


def solver_for(robot, backend):
    import ikgen

    return build(robot).module if backend == "python" else ikgen.compile(robot)


@pytest.mark.parametrize("name, q, free", [("puma560", [0.3, -0.4, 0.8, 0.5, 0.0, -0.2], [3])])
def test_singular_family_is_found_in_a_turned_base_frame(name, q, free, backend):
    robot = turned_base(load_spec(ROOT / "specs" / f"{name}.yaml"))
    solver = solver_for(robot, backend)
    T = kin.fk(robot, q)
    result = solver.solve_all(T.tolist(), ignore_limits=True)
    assert result.status == "infinite" and result.free_joints == free and result.singular
    for s in result.solutions:
        assert max(kin.pose_error(robot, s, T)) < 1e-9


def test_rounding_in_the_rotation_block_loses_no_solution(backend):
    robot, solver = robot_and_solver("zyy_xyx_6r", backend)
    T = kin.fk(robot, [0.3, -0.5, 0.9, 1.0, -0.7, 0.4])
    exact = solver.solve(T)
    for bump in (lambda M: M.__setitem__((0, 1), M[0, 1] + 3e-7), lambda M: M[:3, :3].__imul__(1 + 3e-7)):
        R = T.copy()
        bump(R)
        assert np.allclose(solver.solve(R), exact, atol=1e-5)


def test_ragged_and_huge_poses(backend):
    _, solver = robot_and_solver("zyy_xyx_6r", backend)
    with pytest.raises(ValueError, match="4x4"):
        solver.solve([[1, 0, 0], [1.2, 0, 1, 0, 0.3], [0, 0, 1, 0], [0, 0, 0, 1]])
    far = np.eye(4)
    far[0, 3] = 1e100
    assert solver.solve_all(far).status == "none"


def test_dependent_slides_are_not_a_closed_form():
    from ikgen.families import NoDecomposition

    robot = robot_from_dict(
        {
            "name": "twin_slides",
            "task": "translation_xy2d",
            "hp": {"H": [[1, 0, 0], [1, 0, 0]], "P": [[0, 0, 0], [0, 0, 0], [0, 0, 0]]},
            "joints": [{"type": "prismatic"}, {"type": "prismatic"}],
        }
    )
    with pytest.raises(NoDecomposition, match="rank 1 < m = 2"):
        build(robot, method="analytic")
    assert build(robot).plan.method == "numeric"  # auto: the numeric fallback


@settings(max_examples=60, deadline=None, derandomize=True, suppress_health_check=list(HealthCheck))
@given(
    axis=st.tuples(*[st.sampled_from([0.0, 1.0, -1.0, 0.3, -0.7])] * 3).filter(lambda a: any(a)),
    short=st.floats(0.0, 1e-6),
)
def test_task_error_at_a_half_turn_is_defined_and_a_half_turn(axis, short):
    """The Newton error's rotation rows at (nearly) a half turn, about axes with zero components
    (where a diagonal of (R_t·Rᵀ + I)/2 is zero and rounds below it): defined, of length π − short,
    in both backends' shared formula (the Python module evaluates every shared subexpression)."""
    module = load_generated("puma560")
    angle = math.pi - short
    turn = kin.rot(np.array(axis) / np.linalg.norm(axis), angle)
    q = [0.1, -0.4, 0.3, 0.2, 0.5, -0.6]
    T = np.array(module.fk(q))
    target = T.copy()
    target[:3, :3] = turn @ T[:3, :3]
    error = module._task_error(module._fk_flat(q), module._read_pose(target.tolist()))
    assert all(math.isfinite(x) for x in error)
    assert abs(np.linalg.norm(error[3:6]) - angle) < 1e-6


def test_seed_orders_the_solutions_nearest_first_with_the_turn_nearest_it(backend):
    """solve(T, seed=q): the solutions nearest q first (the runtime's metric), each joint whose
    limits span more than a turn at the turn nearest the seed."""
    robot, solver = robot_and_solver("zyy_xyx_6r", backend)  # j6 spans [−6.3, 6.3]: about two turns
    q = np.array([0.3, -0.5, 0.9, 1.0, -0.7, 2.0])
    T = kin.fk(robot, q)
    seed = q + np.array([1e-3, -1e-3, 1e-3, 0.0, 0.0, -2 * np.pi])  # j6 a turn down
    solutions = np.asarray(solver.solve(T, seed=list(seed)))
    assert np.abs(solutions[0] - (q - [0, 0, 0, 0, 0, 2 * np.pi])).max() < 1e-9
    distances = [float((s - seed) @ (s - seed)) for s in solutions]
    assert distances == sorted(distances) and len(solutions) == len(solver.solve(T))
    with pytest.raises(ValueError, match="free"):
        solver.solve(T, free=[0.1])  # no free joints here


def test_a_build_derives_each_robot_once_and_a_changed_robot_again():
    """The Python and the C solver of one robot come from one derivation (generate.derived); a robot
    with other link lengths, or another method, is derived anew."""
    from dataclasses import replace

    robot = load_spec(ROOT / "specs" / "planar_2r.yaml")
    python, c = (
        build(robot, "python", check=False),
        build(load_spec(ROOT / "specs" / "planar_2r.yaml"), "c", check=False),
    )
    assert c.plan is python.plan
    longer = build(replace(robot, P=robot.P * 1.5), "python", check=False)
    assert longer.plan is not python.plan
    T = kin.fk(replace(robot, P=robot.P * 1.5), [0.3, 0.4])
    assert any(np.allclose(s, [0.3, 0.4]) for s in longer.module.solve_all(T.tolist()).solutions)
    assert build(robot, "python", check=False, method="numeric").plan.method == "numeric"


def test_the_language_names_the_command_line_reads_are_the_backends():
    """errors.LANGUAGES (read without importing the printers) lists exactly the backends, in order."""
    from ikgen.errors import LANGUAGES

    assert tuple(PRINTERS) == LANGUAGES
