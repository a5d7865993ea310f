"""The general 6R (families/general_6r.py, subproblems/loop_equations.py) and its runtime
(templates/*/runtime/general_6r.*): random arms of every class, both backends, the runtime's linear
algebra against numpy, and the C runtime against the Python one."""

from __future__ import annotations

import functools
import itertools
import math
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from support import RUNTIME_STRICT_FLAGS

from ikgen.derive import derive
from ikgen.families import general_6r as g6r
from ikgen.families.base import NoDecomposition
from ikgen.generate import build
from ikgen.kinematics import fk, pose_error
from ikgen.model import Joint, Robot
from ikgen.subproblems import loop_equations as loop

ROOT = Path(__file__).resolve().parent.parent
RUNTIME = g6r.runtime_module()


def seeded(examples: int):
    """A fixed, seeded sample (the same examples on every run)."""
    return settings(
        max_examples=examples, deadline=None, derandomize=True, suppress_health_check=list(HealthCheck)
    )


def unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v)


def arm(kind: str, seed: int) -> Robot:
    """A random 6R of a class: axes and offsets at random, then the class's relation imposed exactly
    (meeting axes: the next axis point on the previous axis; parallel axes: the same direction)."""
    rng = np.random.default_rng(seed)
    H = np.array([unit(rng.normal(size=3)) for _ in range(6)])
    P = rng.normal(size=(7, 3)) * 0.3
    if "meet12" in kind:
        P[1] = 0.25 * H[0]
    if "meet56" in kind:
        P[5] = 0.2 * H[4]
    if "par23" in kind:
        H[2] = H[1]
    if "par46" in kind:
        H[5] = H[3]
    return Robot(name=f"{kind}_{seed}", H=H, P=P, joints=tuple(Joint(f"j{i + 1}") for i in range(6)))


CLASSES = ["general", "meet12", "meet56", "par23", "meet12_par23_meet56", "meet12_par23_par46"]


@functools.cache
def solver_for(kind: str):
    """(robot, Python module) of a class's random arm, derived once (and only where a test needs it)."""
    robot = arm(kind, 100 + CLASSES.index(kind))
    return robot, build(robot, "python", check=False).module


def wrapped(a, b) -> float:
    return max(abs(math.remainder(x - y, 2 * math.pi)) for x, y in zip(a, b, strict=True))


def check_pose(robot: Robot, solver, q: np.ndarray) -> int:
    T = fk(robot, q)
    result = solver.solve_all(T.tolist())
    assert result.status == "finite"
    for s in result.solutions:
        ep, er = pose_error(robot, s, T)
        assert ep < 1e-10 and er < 1e-10, (s, ep, er)
    assert min(wrapped(s, q) for s in result.solutions) < 1e-7  # the generating configuration
    n = len(result.solutions)
    assert n <= 16
    return n


@pytest.mark.parametrize("kind", CLASSES)
def test_random_arms_of_every_class_give_back_their_configurations(kind):
    robot, solver = solver_for(kind)
    assert "general 6R" in solver.PATTERN

    @seeded(25)
    @given(st.lists(st.floats(-math.pi, math.pi), min_size=6, max_size=6))
    def run(q):
        n = check_pose(robot, solver, np.array(q))
        if kind == "general":
            assert n % 2 == 0  # real roots of a real degree-16 polynomial come in an even number

    run()


@pytest.mark.parametrize("kind", CLASSES)
def test_no_partial_structure_lowers_the_degree(kind):
    """The eliminant M0 + x·M1 + x²·M2 of random arms of each partial class (axes 1 and 2 meeting,
    5 and 6 meeting, 2 ∥ 3, their combinations) has 16 finite roots besides the half-angle's spurious
    x = ±i (LAPACK's generalised eigenvalues of its linearisation; bench/general6r_degree.py on the
    shipped arms): two meeting or parallel axes leave no lower-degree eliminant to use. Each real root
    is one solution (every branch, the limits aside)."""
    import scipy.linalg

    robot, solver = solver_for(kind)
    captured, roots = [], solver._general_6r_roots

    def capture(table, args, notes=None):
        captured.append((table, args))
        return roots(table, args, notes)

    rng = np.random.default_rng(CLASSES.index(kind))
    for _ in range(3):
        captured.clear()
        solver._general_6r_roots = capture
        try:
            found = solver.solve(fk(robot, rng.uniform(-math.pi, math.pi, 6)).tolist(), ignore_limits=True)
        finally:
            solver._general_6r_roots = roots
        table, args = captured[0]
        M0, M1, M2 = (np.array(m) for m in solver._g6r_pencil(table, solver._g6r_equations(table, args)))
        zero, one = np.zeros_like(M0), np.eye(len(M0))
        x = scipy.linalg.eig(
            np.block([[zero, one], [-M0, -M1]]), np.block([[one, zero], [zero, M2]]), right=False
        )
        x = x[np.isfinite(x) & (np.abs(x) < 1e8)]
        x = x[np.abs(x * x + 1.0) > 1e-6]
        assert len(x) == 16
        assert len(found) == int(np.sum(np.abs(x.imag) <= 1e-8 * (1.0 + np.abs(x))))


@pytest.mark.parametrize("kind", CLASSES)
def test_the_spurious_roots_are_divided_out(kind):
    """The table's basis of the spurious roots (four null vectors of M(±i), the pose aside) leaves a
    16 × 16 eigenproblem whose roots x0 + 1/μ are the 16 finite roots of det M(x) besides x = ±i
    (LAPACK on the 24 × 24 linearisation, as above); without the basis the runtime solves the whole
    24 × 24, whose roots are the same 16 and the spurious eight."""
    import scipy.linalg

    robot, solver = solver_for(kind)
    captured, roots = [], solver._general_6r_roots

    def capture(table, args, notes=None):
        captured.append((table, args))
        return roots(table, args, notes)

    solver._general_6r_roots = capture
    try:
        solver.solve(fk(robot, np.random.default_rng(7).uniform(-3, 3, 6)).tolist())
    finally:
        solver._general_6r_roots = roots
    table, args = captured[0]
    r, p = int(table[RUNTIME._G6R_BASIS]), int(table[RUNTIME._G6R_BASIS + 1])
    assert r + p == g6r.SPURIOUS
    M0, M1, M2 = (np.array(m) for m in RUNTIME._g6r_pencil(table, RUNTIME._g6r_equations(table, args)))
    zero, one = np.zeros_like(M0), np.eye(12)
    linearised = np.block([[zero, one], [-M0, -M1]]), np.block([[one, zero], [zero, M2]])
    want = scipy.linalg.eig(*linearised, right=False)
    want = want[np.isfinite(want) & (np.abs(want) < 1e8)]
    want = want[np.abs(want * want + 1.0) > 1e-6]
    assert len(want) == 16
    without = list(table)
    without[RUNTIME._G6R_BASIS : RUNTIME._G6R_WEIGHTS] = [0.0, 0.0, *np.eye(12).ravel()]
    for t, size in ((table, 16), (without, 24)):
        x0, C = RUNTIME._g6r_companion(t, M0.tolist(), M1.tolist(), M2.tolist())
        assert len(C) == size
        got = x0 + 1.0 / np.linalg.eigvals(np.array(C))
        assert int(np.sum(np.abs(got * got + 1.0) <= 1e-6)) == size - 16
        assert all(np.min(np.abs(got - w)) <= 1e-6 * (1.0 + abs(w)) for w in want)


def test_an_arm_near_real_null_vectors_keeps_its_roots_accurate():
    """The xArm6's axes tilted by about 1e-4 (a helper's review): its four null vectors at xo = i are
    complex, one pair nearly real, so dividing them out would leave a nearly singular pencil whose roots
    are off by 1e-7 and lose solutions next to a fold. Its basis is refused (the 24 × 24 problem, as
    accurate as ever), and at two poses 1e-5 from a fold every solution is found, q among them, in both
    backends."""
    H = [
        [1.2572216953998357e-05, -1.3209640351645043e-05, 0.9999999998337226],
        [1.0490573655769544e-05, 0.9999999992911489, 3.6161442523041656e-05],
        [0.000130387654315192, 0.9999999890237823, -7.036685849705237e-05],
        [-0.00012654266879562248, -6.232770320898357e-05, -0.9999999900511052],
        [-0.0002325081564593185, 0.9999999652081684, -0.00012459381639939472],
        [-7.32244190760622e-05, -5.44241766216581e-05, -0.9999999958380967],
    ]
    P = [[0, 0, 0.267], [0, 0, 0], [0.0535, 0, 0.2845], [0.0775, 0, -0.3425], [0, 0, 0], [0.076, 0, -0.097]]
    joints = tuple(Joint(f"j{i + 1}") for i in range(6))
    P, tool = np.array([*P, [0, 0, 0]]), np.diag([1.0, -1, -1])
    robot = Robot(name="xarm6_tilted", H=np.array(H), P=P, joints=joints, R_tool=tool)
    found = g6r.match(robot, 1e-9)
    assert found.eigenproblem == 24 and found.recovered == 1.0
    solvers = [build(robot, "python", check=False).module]
    if shutil.which("cc") or shutil.which("gcc"):
        from ikgen.backends.c.native import compile as compile_c

        solvers.append(compile_c(robot, check=False))
    near_folds = [
        ([1.9163929656370182, 1.934848178726512, 0.0962944958218815, -2.264837136806569], 11),
        ([-0.8301251353132282, -1.771511716849495, -0.6319304730179842, 2.742250171491801], 12),
    ]
    wrists = ([-2.802737988962353, -0.7328209088266022], [0.35286054694549135, -1.6327856354940673])
    near_folds = [(q + wrist, count) for (q, count), wrist in zip(near_folds, wrists, strict=True)]
    for (q, count), solver in itertools.product(near_folds, solvers):
        T = fk(robot, np.array(q))
        solutions = solver.solve_all(T.tolist(), ignore_limits=True).solutions
        assert len(solutions) == count
        assert min(wrapped(s, q) for s in solutions) < 1e-6
        assert all(max(pose_error(robot, s, T)) < 1e-10 for s in solutions)


def test_an_unreachable_pose_has_no_solution():
    robot, solver = solver_for("general")
    T = fk(robot, np.zeros(6))
    T[:3, 3] += 100.0
    result = solver.solve_all(T.tolist())
    assert result.status == "none" and result.solutions == []


def test_the_c_solver_gives_the_python_solutions():
    """The compiled solver on a partly special arm: every solution on its fk, the generating configuration
    among them, the same set as the Python module's."""
    from ikgen.backends.c.native import compile as compile_c

    if shutil.which("cc") is None and shutil.which("gcc") is None:
        pytest.skip("no C compiler")
    rng = np.random.default_rng(5)
    for kind, seed in (("meet12_par23_meet56", 8),):
        robot = arm(kind, seed)
        python = build(robot, "python", check=False).module
        compiled = compile_c(robot, check=False)
        for _ in range(40):
            q = rng.uniform(-math.pi, math.pi, 6)
            check_pose(robot, compiled, q)
            T = fk(robot, q).tolist()
            a = sorted(tuple(np.round(s, 7)) for s in compiled.solve_all(T).solutions)
            b = sorted(tuple(np.round(s, 7)) for s in python.solve_all(T).solutions)
            assert len(a) == len(b) and np.allclose(a, b, atol=1e-6)


def test_every_split_recovers_a_generic_arm():
    """Each way of cutting the loop (joint 6, 3 or 2 left out) gives back the sampled configurations of
    a generic arm, and the plan it derives solves poses."""
    robot = arm("general", 3)
    for split in g6r.SPLITS:
        found = g6r._try_split(g6r._slid(robot, split), split, np.random.default_rng(0))
        assert found.recovered == 1.0 and found.rank == 8, split.name
        decomposition = g6r.GENERAL_6R.decomposition_of(found.robot, found)
        assert split.name in decomposition.pattern


def test_the_shipped_offset_wrist_arms_are_general_6r():
    """Every shipped arm with an offset wrist (no special family) is solved by the eliminant."""
    from ikgen.spec import load_spec

    for name in ("fanuc_crx10ia", "ufactory_xarm6", "kinova_gen3_lite", "kinova_j2n6s300", "yaskawa_hc10"):
        plan = derive(load_spec(ROOT / "specs" / f"{name}.yaml"))
        assert plan.method == "closed form" and "general 6R" in plan.pattern, name


def test_a_prismatic_joint_is_refused():
    robot = arm("general", 1)
    joints = list(robot.joints)
    joints[2] = Joint("j3", kind="prismatic")
    with pytest.raises(NoDecomposition, match="six revolute joints"):
        g6r.match(Robot(name="rrprrr", H=robot.H, P=robot.P, joints=tuple(joints)), 1e-9)


# ---- the loop equations --------------------------------------------------------------------------


@seeded(30)
@given(st.integers(0, 10_000))
def test_shift_and_turn_keep_the_invariants(seed):
    """The invariants carried through a shift and a turn (parts 1, cos, sin) equal those computed from
    the moved point and direction (the formulas of subproblems/loop_equations.py)."""
    from ikgen.kinematics import rot

    rng = np.random.default_rng(seed)
    x, b, d = rng.normal(size=3), unit(rng.normal(size=3)), rng.normal(size=3)
    axis, angle, sign = unit(rng.normal(size=3)), rng.uniform(-3, 3), rng.choice([-1.0, 1.0])
    side = loop.turn(loop.shift(loop.starting_invariants(x, b), d), axis, sign)
    got = side[0] + math.cos(angle) * side[1] + math.sin(angle) * side[2]
    R = rot(axis, sign * angle)
    assert np.allclose(got, loop.starting_invariants(R @ (x + d), R @ b), atol=1e-12)


# ---- the runtime's linear algebra ----------------------------------------------------------------


def runtime_eigenvalues(A: np.ndarray) -> np.ndarray:
    a = A.tolist()
    RUNTIME._g6r_balance(a)
    RUNTIME._g6r_hessenberg(a)
    return np.array([complex(r, i) for r, i in RUNTIME._g6r_eigenvalues(a)])


def same_spectrum(got: np.ndarray, want: np.ndarray, tol: float) -> bool:
    return len(got) == len(want) and all(np.min(np.abs(got - w)) <= tol * (1 + abs(w)) for w in want)


@seeded(40)
@given(st.integers(2, 24), st.integers(0, 10_000), st.floats(0.0, 4.0))
def test_eigenvalues_match_numpy(n, seed, spread):
    """Balanced Hessenberg-QR gives numpy's eigenvalues of random matrices whose rows differ in size by
    up to 10^±spread (as the companion matrices' do)."""
    rng = np.random.default_rng(seed)
    A = rng.normal(size=(n, n)) * 10.0 ** rng.uniform(-spread, spread, size=(n, 1))
    assert same_spectrum(runtime_eigenvalues(A), np.linalg.eigvals(A), 1e-8)


def test_eigenvalues_of_a_companion_with_known_roots():
    """The companion matrix of (x − 1)(x + 2)(x − 0.5)(x² + 1)(x − 3): the real roots exact to 1e-12."""
    coefficients = np.poly([1.0, -2.0, 0.5, 1j, -1j, 3.0]).real
    C = np.zeros((6, 6))
    C[0, :] = -coefficients[1:] / coefficients[0]
    C[1:, :-1] = np.eye(5)
    got = runtime_eigenvalues(C)
    real = sorted(z.real for z in got if abs(z.imag) < 1e-9)
    assert np.allclose(real, [-2.0, 0.5, 1.0, 3.0], atol=1e-12)


@seeded(20)
@given(st.integers(0, 10_000), st.integers(1, 3))
def test_null_space_of_a_rank_deficient_matrix(seed, nullity):
    """A 12 × 12 matrix of rank 12 − k: k null vectors (and the smallest pivot's where k > 1), each
    annihilated to rounding."""
    rng = np.random.default_rng(seed)
    A = rng.normal(size=(12, 12 - nullity)) @ rng.normal(size=(12 - nullity, 12))
    basis = RUNTIME._g6r_null_space(A.tolist())
    assert len(basis) == (1 if nullity == 1 else nullity + 1)
    for v in map(np.array, basis):
        assert np.linalg.norm(A @ v) <= 1e-9 * np.linalg.norm(A) * np.linalg.norm(v)


def test_monomial_shaped_vectors_are_found_in_a_null_space():
    """Two vectors of the monomials' shape [xm^p·xi^q], mixed: the least-squares eigenproblem finds
    both xm (the shared-root case of two solutions with one outer angle)."""
    rng = np.random.default_rng(4)

    def shaped(xm, xi):
        return np.array([xm**p * xi**q for p in range(4) for q in range(3)])

    u, w = shaped(0.4, -1.3), shaped(-2.0, 0.7)
    mix = rng.normal(size=(2, 2)) @ np.array([u + 0.3 * w, 0.5 * u - w])
    found = RUNTIME._g6r_structured([*mix.tolist(), mix[0].tolist()])
    ratios = sorted(v[3] / v[0] for v in found[:-1])
    assert np.allclose(ratios, [-2.0, 0.4], atol=1e-9)


# ---- the C runtime against the Python one ---------------------------------------------------------


@pytest.fixture(scope="module")
def c_driver(tmp_path_factory):
    """tests/c/general_6r_test.c compiled with the strict flags (and the sanitisers where present)."""
    cc = shutil.which("cc") or shutil.which("gcc")
    if cc is None:
        pytest.skip("no C compiler")
    binary = tmp_path_factory.mktemp("g6r") / "general_6r_test"
    strict = RUNTIME_STRICT_FLAGS
    base = [
        cc,
        *strict,
        "-I",
        str(ROOT / "templates" / "c" / "runtime"),
        str(ROOT / "tests" / "c" / "general_6r_test.c"),
    ]
    for extra in (["-fsanitize=address,undefined", "-fno-sanitize-recover=all"], []):
        done = subprocess.run([*base, *extra, "-o", str(binary), "-lm"], capture_output=True, text=True)
        if done.returncode == 0:
            assert done.stderr == "", done.stderr
            return binary
    pytest.fail(done.stderr)


def run_driver(binary: Path, text: str) -> list[float]:
    done = subprocess.run([str(binary)], input=text, capture_output=True, text=True, check=True)
    return [float(x) for x in done.stdout.split()]


def test_c_eigenvalues_match_python(c_driver):
    rng = np.random.default_rng(11)
    for _ in range(10):
        A = rng.normal(size=(24, 24)) * 10.0 ** rng.uniform(-2, 2, size=(24, 1))
        values = run_driver(c_driver, "eig 24\n" + " ".join(repr(float(x)) for x in A.ravel()))
        got = np.array(values[0::2]) + 1j * np.array(values[1::2])
        assert same_spectrum(got, runtime_eigenvalues(A), 1e-9)


def test_c_roots_match_python(c_driver):
    """The same table and pose terms give the same roots in C and in Python, on each split of a generic
    arm and on the split that serves a degenerate one."""
    rng = np.random.default_rng(2)
    cases = [(arm("general", 4), split) for split in g6r.SPLITS] + [
        (arm("meet12_par23_meet56", 4), g6r.ACROSS)
    ]
    for robot, split in cases:
        found = g6r._try_split(g6r._slid(robot, split), split, np.random.default_rng(0))
        assert found.recovered == 1.0
        evaluate = g6r.pose_terms(found.placeholders, found.terms, found.stage, found.base)
        base_of = g6r.base_function(found.robot, split)
        for _ in range(3):
            args = evaluate(base_of(*g6r._poe_pose(found.robot, rng.uniform(-3, 3, 6))))
            text = f"roots {len(found.table)}\n" + " ".join(repr(float(x)) for x in (*found.table, *args))
            *values, doubt = run_driver(c_driver, text)
            c = np.array(values).reshape(3, -1)
            notes = {}
            py = np.array(RUNTIME._general_6r_roots(found.table, args, notes)).reshape(3, -1)
            assert bool(doubt) == ("doubt" in notes)
            key = lambda cols: sorted(tuple(np.round(col, 6)) for col in cols.T if np.isfinite(col[0]))  # noqa: E731
            assert np.allclose(key(c), key(py), atol=1e-6)


def test_c_and_python_doubt_the_same_degenerate_poses(c_driver):
    """At special poses of a shipped arm where the eliminant degenerates (singular for every value, or
    a null space of more dimensions), both runtimes say so, and agree where it does not."""
    from ikgen.spec import load_spec

    found = g6r.match(load_spec(ROOT / "specs" / "ufactory_xarm6.yaml"), 1e-9)
    evaluate = g6r.pose_terms(found.placeholders, found.terms, found.stage, found.base)
    base_of = g6r.base_function(found.robot, found.split)
    doubted = 0
    for q in (
        [0, 0, 0, 2, -1, 2],
        [-1, 2, 1, 2, -1, 0],
        [1, 2, -1, 0, 2, -1],
        [0, 1, 1, 1, 1, 0],
        [0.3, 1, -2, 0.5, 1, 2],
    ):
        args = evaluate(base_of(*g6r._poe_pose(found.robot, np.array(q) * math.pi / 2)))
        text = f"roots {len(found.table)}\n" + " ".join(repr(float(x)) for x in (*found.table, *args))
        doubt = run_driver(c_driver, text)[-1]
        notes = {}
        RUNTIME._general_6r_roots(found.table, args, notes)
        assert bool(doubt) == ("doubt" in notes), q
        doubted += "doubt" in notes
    assert doubted >= 3


@pytest.mark.parametrize("backend", ["python", "c"])
@pytest.mark.parametrize(
    "name", ["ufactory_xarm6", "kinova_gen3_lite", "abb_crb15000_5_95", "yaskawa_hc10", "fanuc_crx10ia"]
)
def test_special_poses_of_a_shipped_arm(name, backend):
    """Configurations with every joint at 0, ±π/2 or π (where an arm's axes line up and the eliminant
    can degenerate, README "The general 6R"): every solution returned meets the pose, every
    non-singular configuration is given back (the solver also solves poses next to a degenerate one),
    and a singular one's pose, reachable by construction, gets solutions (on the workspace's boundary
    too, where the poses next to it are reachable on one side only)."""
    from support import load_c_solver, load_generated

    from ikgen import kinematics as kin
    from ikgen.spec import load_spec

    if backend == "c" and shutil.which("cc") is None and shutil.which("gcc") is None:
        pytest.skip("no C compiler")
    robot = load_spec(ROOT / "specs" / f"{name}.yaml")
    solver = load_generated(name) if backend == "python" else load_c_solver(name)
    values = [0.0, math.pi / 2, -math.pi / 2, math.pi]
    rng = np.random.default_rng(0)
    hits = tried = singular = 0
    # the Python root finder takes milliseconds a pose, more next to a degenerate one: the first 16 of
    # the C backend's 40 poses
    for _ in range(40 if backend == "c" else 16):
        q = np.array([values[k] for k in rng.integers(0, 4, 6)])
        T = fk(robot, q)
        result = solver.solve_all(T.tolist(), ignore_limits=True)
        for s in result.solutions:
            assert max(pose_error(robot, s, T)) < 1e-9
        s = np.linalg.svd(kin.jacobian(robot, q), compute_uv=False)
        if s[-1] > 1e-9 * s[0]:
            tried += 1
            hits += bool(result.solutions) and min(wrapped(x, q) for x in result.solutions) < 1e-6
        else:
            singular += 1
            assert result.solutions, q
    assert hits == tried, (hits, tried)
    assert singular > 0


# Manocha and Canny 1994, Table III: the 16 real solutions (degrees) of their arm (tests/data) at the
# pose of their example, whose rotation and position are printed to four digits.
PUBLISHED_POSE = [
    [-0.7601, -0.6416, 0.1022, -1.1401],
    [0.1333, 0.0, 0.9910, 0.0],
    [-0.6359, 0.7669, 0.0855, 0.0],
]
PUBLISHED_SOLUTIONS = """
-96.28 -6.27 179.96 38.48 52.55 -39.40 | -120.78 172.33 -179.07 31.33 -146.71 142.82
88.67 -176.72 -176.72 -63.24 157.19 140.43 | 113.84 5.30 -177.74 -55.92 -62.98 -43.37
-178.12 108.19 -147.73 -5.69 -164.67 179.58 | 168.32 -103.89 146.60 -17.24 -171.87 98.16
-12.94 -105.09 -114.97 3.02 7.41 -79.42 | 2.51 108.07 112.04 -10.52 0.00 -0.10
2.51 108.07 -67.95 -169.47 179.99 179.89 | -12.94 -105.09 65.02 176.97 172.58 100.57
168.32 -103.89 -33.39 -162.75 -8.12 -81.83 | -178.12 108.19 32.26 -174.30 -15.32 -0.41
88.67 -176.72 3.27 -116.75 22.80 -39.56 | -96.28 -6.27 -0.03 141.51 127.44 140.59
-120.78 172.33 0.92 148.66 -33.28 -37.17 | 113.84 5.30 2.25 -124.07 -117.01 136.62
"""


def test_a_published_arm_with_sixteen_real_solutions_gives_all_sixteen():
    """The published pose (its rotation made orthonormal) gives exactly 16 solutions in both backends,
    each exact on the fk and each a different row of the published table to its rounding (the pose's
    four digits move the angles by up to 0.02 degrees)."""
    from ikgen.spec import load_spec

    robot = load_spec(ROOT / "tests" / "data" / "manocha_canny_16.yaml")
    u, _, vt = np.linalg.svd(np.array(PUBLISHED_POSE)[:, :3])
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = u @ vt, np.array(PUBLISHED_POSE)[:, 3]
    table = np.radians(
        [
            [float(x) for x in row.split()]
            for row in PUBLISHED_SOLUTIONS.replace("|", "\n").split("\n")
            if row.strip()
        ]
    )
    solvers = [build(robot, "python", check=False).module]
    if shutil.which("cc") or shutil.which("gcc"):
        from ikgen.backends.c.native import compile as compile_c

        solvers.append(compile_c(robot, check=False))
    for solver in solvers:
        result = solver.solve_all(T.tolist())
        assert result.status == "finite" and len(result.solutions) == 16
        rows = []
        for s in result.solutions:
            assert max(pose_error(robot, s, T)) < 1e-10
            gaps = [wrapped(s, row) for row in table]
            assert min(gaps) < math.radians(0.03), np.degrees(s)
            rows.append(int(np.argmin(gaps)))
        assert sorted(rows) == list(range(16))


@pytest.mark.parametrize("name", ["puma560", "ur5"])
def test_the_eliminant_agrees_with_a_special_family(name):
    """--method general6r on arms a special family serves (a spherical wrist, the UR type): the same
    solution set as the shipped closed form, pose by pose."""
    from support import load_generated

    from ikgen.kinematics import random_configuration
    from ikgen.spec import load_spec

    robot = load_spec(ROOT / "specs" / f"{name}.yaml")
    special = load_generated(name)
    plan_module = build(robot, "python", check=False, method="general6r").module
    assert "general 6R" in plan_module.PATTERN
    rng = np.random.default_rng(8)
    for _ in range(20):
        T = fk(robot, random_configuration(robot, rng)).tolist()
        a = sorted(tuple(np.round(s, 6)) for s in special.solve_all(T, ignore_limits=True).solutions)
        b = sorted(tuple(np.round(s, 6)) for s in plan_module.solve_all(T, ignore_limits=True).solutions)
        assert len(a) == len(b) and np.allclose(a, b, atol=2e-6), (a, b)
