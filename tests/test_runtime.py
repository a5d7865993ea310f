"""The Python solvers' runtime (templates/python/runtime/), called directly: every generated module
copies these functions, so each is checked here on its own, against numpy or by its defining
property, with the stand-in robot (a planar 2R arm) where it needs one."""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from support import ROOT, RUNTIME_STRICT_FLAGS, load_generated, runtime_module

from ikgen.codegen.runtime import MARK, runtime_parts

linear = runtime_module("linear")
limits = runtime_module("limits")
read_pose = runtime_module("read_pose")
accept = runtime_module("accept")
weak = runtime_module("weak_directions")
numeric = runtime_module("numeric")
family_limits = runtime_module("family_limits")
robot = runtime_module("robot_stand_in")
nearby = runtime_module("nearby")

SETTINGS = settings(max_examples=60, deadline=None, derandomize=True)
angle = st.floats(-20.0, 20.0, allow_nan=False)


def test_every_runtime_file_has_its_marker_and_no_stand_in_reaches_a_solver():
    folder = ROOT / "templates" / "python" / "runtime"
    parts = runtime_parts("python")
    for path in folder.glob("*.py"):
        if path.name == "robot_stand_in.py":
            assert path.name not in parts
            continue
        assert MARK in path.read_text(), path.name
        assert "robot_stand_in" not in parts[path.name] and "import" not in parts[path.name].split("\ndef")[0]


@SETTINGS
@given(st.integers(1, 7), st.integers(0, 2**32 - 1))
def test_solve_damped_matches_numpy_on_positive_definite_systems(n, seed):
    rng = np.random.default_rng(seed)
    M = rng.normal(size=(n, n))
    A = M @ M.T + 0.1 * np.eye(n)
    b = rng.normal(size=n)
    x = linear._solve_damped(A.tolist(), b.tolist(), 0.0)
    assert np.allclose(x, np.linalg.solve(A, b), rtol=1e-9, atol=1e-9)


@SETTINGS
@given(st.integers(1, 8), st.integers(1, 12), st.integers(0, 2**32 - 1), st.sampled_from([1e-12, 1e-6, 1e-3]))
def test_least_squares_step_sums_as_the_c_runtime_does(n, m, seed, damping):
    """JᵀJ and Jᵀe summed row by row in order, as the C runtime's normal_matrix does (so both backends'
    polish and Newton steps agree to the bit), whatever the entries' sizes and zero columns."""
    rng = np.random.default_rng(seed)
    J = rng.normal(size=(m, n)) * 10.0 ** rng.uniform(-3, 3, size=(m, n))
    J[:, rng.integers(n)] *= rng.integers(2)  # a zero column, half the time
    e = rng.normal(size=m)
    rows, e = J.tolist(), e.tolist()
    A = [[0.0] * n for _ in range(n)]
    b = [0.0] * n
    for row, ek in zip(rows, e, strict=True):
        for i in range(n):
            b[i] += row[i] * ek
            for j in range(n):
                A[i][j] += row[i] * row[j]
    assert linear._least_squares_step(rows, e, damping) == linear._solve_damped(A, b, damping)


@SETTINGS
@given(st.integers(1, 6), st.integers(0, 2**32 - 1))
def test_least_squares_step_is_the_least_squares_solution(n, seed):
    rng = np.random.default_rng(seed)
    J, e = rng.normal(size=(n + 2, n)), rng.normal(size=n + 2)
    dq = linear._least_squares_step(J.tolist(), e.tolist(), 0.0)
    assert np.allclose(dq, np.linalg.lstsq(J, e, rcond=None)[0], rtol=1e-8, atol=1e-8)


@pytest.mark.parametrize("name", ["puma560", "pan_tilt", "spider_planar"])
@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_a_residual_lets_no_nan_or_infinity_pass(name, bad):
    """The generated residual (a full pose, a pointing task, three planar targets): an fk entry it
    reads that is NaN or infinite makes both maxima infinite (max() alone would drop a NaN that is not
    first); one it does not read leaves the residual as it is."""
    solver = load_generated(name)
    q = [0.1 * (j + 1) for j in range(solver.DOF)]
    frames = solver.fk(q)
    for frame in [frames] if len(solver.TARGETS) == 1 else frames:
        for row, shift in zip(frame[:3], (0.3, 0.2, 0.1), strict=True):
            row[3] += shift  # off the pose, so that a pointing task's direction is defined
    pose = solver._read_pose(frames)
    f = list(solver._fk_flat(q))
    clean = solver._residual(f, pose)
    assert math.isfinite(clean[0]) and math.isfinite(clean[1])
    reads = 0
    for k in range(len(f)):
        read = solver._residual(f[:k] + [f[k] + 1e3] + f[k + 1 :], pose) != clean
        position, rotation = solver._residual(f[:k] + [bad] + f[k + 1 :], pose)
        if read:  # no acceptance level, however loose, passes it
            assert not (position < math.inf and rotation < math.inf), k
        else:
            assert (position, rotation) == clean, k
        reads += read
    assert reads >= 3


@SETTINGS
@given(st.integers(2, 6), st.integers(1, 3), st.integers(0, 2**32 - 1))
def test_weak_directions_span_the_null_space_of_a_rank_deficient_jacobian(n, deficiency, seed):
    deficiency = min(deficiency, n - 1)
    rng = np.random.default_rng(seed)
    J = rng.normal(size=(6, n - deficiency)) @ rng.normal(size=(n - deficiency, n))
    V = np.array(weak._weak_directions(J.tolist(), deficiency))
    assert np.allclose(V @ V.T, np.eye(deficiency), atol=1e-9)
    assert np.abs(J @ V.T).max() <= 1e-7 * np.abs(J).max()


@SETTINGS
@given(angle, st.booleans(), st.booleans())
def test_turns_are_the_same_angle_inside_the_limits_nearest_zero_first(value, all_turns, ignore_limits):
    values = limits._turns(value, 1, all_turns, ignore_limits)  # joint 2: limits (-2.5, 2.5)
    for v in values:
        assert abs(math.remainder(v - value, 2 * math.pi)) <= 1e-12
        assert ignore_limits or -2.5 <= v <= 2.5
    if values:
        assert abs(values[0]) == min(abs(v) for v in values)
    inside = -2.5 <= math.remainder(value, 2 * math.pi) <= 2.5
    assert bool(values) == (inside or ignore_limits)
    assert len(values) <= (1 if not all_turns or ignore_limits else limits._TURNS_LISTED)


@SETTINGS
@given(angle, angle)
def test_expand_is_the_product_of_each_joints_turns(a, b):
    for all_turns in (False, True):
        expected = [
            [x, y]
            for x in limits._turns(a, 0, all_turns, False)
            for y in limits._turns(b, 1, all_turns, False)
        ]
        assert limits._expand((a, b), all_turns, False) == expected


def test_same_compares_revolute_joints_modulo_a_turn():
    assert limits._same([math.pi - 1e-9, 0.0], [-math.pi + 1e-9, 0.0], False)
    assert not limits._same([math.pi - 1e-9, 0.0], [-math.pi + 1e-9, 0.0], True)
    assert not limits._same([0.0, 0.0], [0.0, 1e-6], False)


def _rotation(rng):
    q, r = np.linalg.qr(rng.normal(size=(3, 3)))
    q = q * np.sign(np.diag(r))
    return q if np.linalg.det(q) > 0 else -q


@pytest.mark.parametrize(
    "pose",
    [
        [[1, 0, 0, 0.5], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]],
        ((1.0, 0.0, 0.0, 0.5), (0.0, 1.0, 0.0, 0.0), (0.0, 0.0, 1.0, 0.0), (0.0, 0.0, 0.0, 1.0)),
        np.array([[1, 0, 0, 0.5], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], dtype=np.float32),
        [[Fraction(1), 0, 0, Fraction(1, 2)], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]],
    ],
)
def test_the_reader_takes_every_real_matrix(pose):
    rows = read_pose._read_rows(pose, "pose")
    assert read_pose._entries(rows) == (1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.5, 0.0, 0.0)
    assert all(type(v) is float for row in rows for v in row)


@pytest.mark.parametrize(
    "pose, message",
    [
        ("1234", "real numbers"),
        ([[1j, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], "real numbers"),
        ([["1", 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], "real numbers"),
        ([[1, 0, 0], [0, 1, 0], [0, 0, 1]], "4x4"),
        ([[1, 0, 0, math.nan], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], "finite"),
        ([[1, 0, 0, 10**400], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], "finite"),
        ([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 1e-6, 1]], "last row"),
        (np.ma.masked_array(np.eye(4), mask=np.eye(4, dtype=bool)), "masked"),
    ],
)
def test_the_reader_names_what_is_wrong(pose, message):
    with pytest.raises(ValueError, match=message):
        read_pose._read_rows(pose, "pose")


@SETTINGS
@given(st.integers(0, 2**32 - 1), st.floats(0.0, 5e-7))
def test_a_rotation_off_by_rounding_is_replaced_by_the_nearest_rotation(seed, size):
    rng = np.random.default_rng(seed)
    R = _rotation(rng)
    noisy = R + size * rng.normal(size=(3, 3)) / 3.0
    rows = [[*noisy[i], 0.0] for i in range(3)] + [[0.0, 0.0, 0.0, 1.0]]
    read_pose._rotation_checked(rows, "pose")
    out = np.array([row[:3] for row in rows[:3]])
    assert np.abs(out.T @ out - np.eye(3)).max() <= 1e-15
    u, _, vt = np.linalg.svd(noisy)
    assert np.abs(out - u @ vt).max() <= 1e-12  # the polar factor: the nearest rotation


@pytest.mark.parametrize(
    "R, message", [(np.diag([1.0, 1.0, -1.0]), "reflection"), (np.diag([1.0, 1.0, 1.1]), "orthonormal")]
)
def test_the_reader_refuses_what_is_no_rotation(R, message):
    rows = [[*R[i], 0.0] for i in range(3)] + [[0.0, 0.0, 0.0, 1.0]]
    with pytest.raises(ValueError, match=message):
        read_pose._rotation_checked(rows, "pose")


def _values(q):
    f = robot._fk_flat(q)
    return (f[0], f[1], f[2], f[4], f[5], f[6], f[8], f[9], f[10], f[3], f[7], f[11])


@SETTINGS
@given(st.floats(-3.0, 3.0), st.floats(-2.4, 2.4).filter(lambda v: abs(v) > 0.05))
def test_accept_keeps_each_branch_once_and_polishes_a_perturbed_one(q1, q2):
    values = _values([q1, q2])
    found = []
    for q, singular, free in robot._candidates(*values):
        accepted, new = accept._accept(found, q, singular, free, values)
        assert accepted is not None and new
    assert len(found) == 2 and any(limits._same(q, (q1, q2), False, 1e-9) for q, _, _ in found)
    nudged = [found[0][0][0] + 1e-6, found[0][0][1] - 1e-6]
    q, position, rotation, polished = accept._finish(nudged, values)
    assert polished and position <= robot._ACCEPT_POSITION
    assert accept._accept(found, nudged, False, (False, False), values) == (q, False)  # a repeat


def test_accept_refuses_nan_and_a_far_candidate():
    values = _values([0.3, 0.4])
    assert accept._accept([], [math.nan, 0.4], False, (False, False), values)[0] is None
    assert accept._accept([], [2.0, -1.0], False, (False, False), values)[0] is None


def test_newton_converges_from_a_nearby_start_and_stays_inside_the_limits():
    values = _values([0.3, 1.2])
    q, converged = numeric._newton([0.6, 0.9], values)
    assert converged and -2.5 <= q[1] <= 2.5
    assert max(robot._residual(robot._fk_flat(q), values)) <= robot._ACCEPT_POSITION
    starts = list(numeric._starts(None, 4))
    assert starts[0] == [0.0, 0.0] and len(starts) == 4 and all(-2.5 <= s[1] <= 2.5 for s in starts)


@settings(max_examples=30, deadline=None, derandomize=True)
@given(
    st.integers(0, 10_000),
    st.sampled_from(nearby._NEARBY),
    st.integers(1, 2),
    st.sampled_from(["tool", "base"]),
)
def test_a_nearby_pose_is_the_target_moved_by_a_small_fixed_rigid_motion(seed, size, targets, side):
    """_nearby_pose(values, ε, side) = T·E ("tool") or E·T ("base") for every target T: E turns by ε
    about the line _NEARBY_LINE, whose point stays (against scipy's rotation); a redundant arm's free
    values ride along."""
    from scipy.spatial.transform import Rotation

    rng = np.random.default_rng(seed)
    axis, point = map(np.array, nearby._NEARBY_LINE)
    E = np.eye(4)
    E[:3, :3] = Rotation.from_rotvec(size * axis).as_matrix()
    E[:3, 3] = point - E[:3, :3] @ point
    poses = []
    for _ in range(targets):
        T = np.eye(4)
        T[:3, :3], T[:3, 3] = Rotation.random(random_state=seed).as_matrix(), rng.normal(size=3)
        poses.append(T)
    entries = lambda T: [*T[:3, :3].ravel(), *T[:3, 3]]  # noqa: E731
    free = [0.7, -1.3]
    moved = nearby._nearby_pose([v for T in poses for v in entries(T)] + free, size, side)
    want = [v for T in poses for v in entries(T @ E if side == "tool" else E @ T)] + free
    assert np.allclose(moved, want, rtol=0, atol=1e-15)


C_RUNTIME = ROOT / "templates" / "c" / "runtime"


@pytest.mark.parametrize("variant", [1, 2, 3, 4], ids=["exact", "numeric", "recovers", "free joint"])
def test_the_c_runtime_passes_its_unit_test(variant, tmp_path):
    """templates/c/runtime/ compiled strictly with the stand-in robot, the way each kind of solver
    combines its files (tests/c/runtime_test.c), and run."""
    import shutil
    import subprocess

    cc = shutil.which("cc") or shutil.which("gcc")
    if cc is None:
        pytest.skip("no C compiler")
    binary = tmp_path / "runtime_test"
    strict = RUNTIME_STRICT_FLAGS
    source = ROOT / "tests" / "c" / "runtime_test.c"
    command = [
        cc,
        *strict,
        f"-DVARIANT={variant}",
        "-I",
        str(C_RUNTIME),
        str(source),
        "-o",
        str(binary),
        "-lm",
    ]
    done = subprocess.run(command, capture_output=True, text=True)
    assert done.returncode == 0 and done.stderr == "", done.stderr
    run = subprocess.run([str(binary)], capture_output=True, text=True)
    assert run.returncode == 0 and run.stdout.strip() == "0 failed", run.stdout


def test_every_c_runtime_file_has_its_marker():
    parts = runtime_parts("c")
    for path in C_RUNTIME.glob("*.c"):
        assert MARK in path.read_text() and path.name in parts, path.name
        assert "robot_stand_in" not in parts[path.name] and "#include" not in parts[path.name], path.name


def test_the_runtime_reader_skips_what_is_not_a_source(tmp_path, monkeypatch):
    """An installed package has __pycache__ folders beside the runtime files (pip byte-compiles them):
    only .py and .c sources are parts."""
    import shutil

    from ikgen.codegen import runtime

    for language in ("python", "c"):
        shutil.copytree(ROOT / "templates" / language / "runtime", tmp_path / language / "runtime")
        (tmp_path / language / "runtime" / "__pycache__").mkdir()
        (tmp_path / language / "runtime" / "__pycache__" / "accept.cpython-311.pyc").write_bytes(b"\0")
    monkeypatch.setattr(runtime, "template_dir", lambda: tmp_path)
    runtime.runtime_parts.cache_clear()
    try:
        assert set(runtime.runtime_parts("python")) == {
            p.name for p in (tmp_path / "python" / "runtime").glob("*.py")
        } - {"robot_stand_in.py"}
        assert "sincos.c" in runtime.runtime_parts("c")
    finally:
        runtime.runtime_parts.cache_clear()


def test_solve_all_returns_every_branch_inside_the_limits_and_none_out_of_reach():
    """templates/python/runtime/solve.py (through solve_one.py, the public solve of a closed form with
    no free joint) on the stand-in 2R: both elbows, the configuration that made the pose among them,
    each on its own fk; a target beyond reach has none; free values and the self-motion are refused."""
    solve = runtime_module("solve_one")
    q = [0.7, 1.3]
    f = robot._fk_flat(q)
    pose = [
        [f[0], f[1], f[2], f[3]],
        [f[4], f[5], f[6], f[7]],
        [f[8], f[9], f[10], f[11]],
        [0.0, 0.0, 0.0, 1.0],
    ]
    result = solve.solve_all(pose)
    assert result.status == "finite" and len(result.solutions) == 2
    assert any(limits._same(s, q, False, 1e-9) for s in result.solutions)
    values = _values(q)
    assert all(
        max(robot._residual(robot._fk_flat(s), values)) <= robot._ACCEPT_POSITION for s in result.solutions
    )
    pose[0][3] = 3.0
    assert solve.solve_all(pose).status == "none"
    for call in (lambda: solve.solve_all(pose, free=[0.1]), lambda: solve.self_motion(pose)):
        with pytest.raises(ValueError, match="no free joints"):
            call()


@settings(max_examples=60, deadline=None, derandomize=True)
@given(
    st.floats(-9.0, 9.0),
    st.floats(-3.1, 3.1).filter(lambda v: abs(v) > 1e-3),
    st.booleans(),
    st.floats(-1e-6, 1e-6),
)
def test_the_plain_path_gives_what_the_full_path_gives(q1, q2, ignore_limits, miss):
    """solve.py's shortcut for an exact model's plain candidates (moved into the limits before their
    fk, so one outside them at every turn is never judged) returns the full path's solutions, in
    its order; it declines (None) a candidate that would need a polish or is flagged."""
    solve = runtime_module("solve")
    values = list(_values([q1, q2]))
    candidates = list(robot._candidates(*values))
    values[9] += miss  # the pose moved by up to 1e-6: the candidates would need a polish
    plain = solve._plain_solutions(candidates, values, ignore_limits)
    full = solve._candidates_judged(candidates, {}, values, False, ignore_limits)
    needs_polish = abs(miss) > robot._POLISH_POSITION
    assert plain == full.solutions if plain is not None else needs_polish
    assert plain is None or not (needs_polish and full.solutions)
    exact = _values([q1, q2])  # through solve_all's own path, on the pose the candidates solve
    judged = solve._candidates_judged(candidates, {}, exact, False, ignore_limits).solutions
    assert solve._solve_values(exact, False, ignore_limits).solutions == judged
    flagged = [(q, True, free) for q, _, free in candidates]
    assert not candidates or solve._plain_solutions(flagged, values, ignore_limits) is None


def test_the_trace_into_the_limits_needs_a_family():
    """The stand-in's solutions are finite (a full-rank Jacobian): one outside the limits has no family
    to trace (the free joint does not move along it), one inside is its own member."""
    outside, inside = [0.3, 2.8], [0.3, 1.0]
    assert family_limits._member_inside(outside, (False, True), _values(outside)) is None
    assert family_limits._member_inside(inside, (False, True), _values(inside)) == inside
    assert family_limits._inside_limits([9.0, 2.5]) and not family_limits._inside_limits([0.0, 2.6])
    assert family_limits._turned_towards_limits([9.0, 2.0 + 2 * math.pi]) == pytest.approx([9.0, 2.0])


def test_branch_of_names_the_nearest_candidate_of_the_stand_in():
    """The stand-in 2R's two candidates (q2 = ±acos) are branches 0 and 1: a solution moved a little,
    or turned by 2π, is still on its branch; a pose out of reach has none; IKResult reads it lazily."""
    branches = runtime_module("branches")
    result = runtime_module("result")
    values = (1, 0, 0, 0, 1, 0, 0, 0, 1, 1.2, 0.4, 0.0)
    up, down = [c for c, _, _ in branches._candidates(*values)]
    assert branches._branch_of(values, up) == (0,) and branches._branch_of(values, down) == (1,)
    assert branches._branch_of(values, [down[0] + 2 * math.pi, down[1] + 1e-6]) == (1,)
    assert branches._branch_of((1, 0, 0, 0, 1, 0, 0, 0, 1, 9.0, 0.0, 0.0), up) is None
    found = result.IKResult([up, down], "finite", False, [], None, lambda q: branches._branch_of(values, q))
    assert found.branches == [(0,), (1,)]
    assert result.IKResult([], "none", False, [], None).branches == []
    assert result.IKResult([up], "numeric", False, [], None).branches is None


def test_the_seed_search_samples_where_the_seed_lands_and_where_a_restart_lands(monkeypatch):
    """A stand-in closed form with solutions only in a sliver of the free joint's values (|v − 0.1234|
    < 1e-6), narrower than every sample: the search finds them where the seed lands on the pose (the
    first call of `onto`) and, where that misses, where one of the restarts lands (the second call,
    with _RESTARTS), and nowhere else."""
    free_search, free_one, result = (
        runtime_module("free_search"),
        runtime_module("free_one"),
        runtime_module("result"),
    )
    for module in (free_search, free_one):
        monkeypatch.setattr(module, "FREE_JOINTS", (1,))  # the stand-in 2R's joint 2, limits ±2.5

    def solve_at(values, all_turns, ignore_limits):
        v = values[-1]
        solutions = [[0.5 * v, v]] if abs(v - 0.1234) < 1e-6 else []
        return result.IKResult(solutions, "finite" if solutions else "none", False, [], None)

    for lands_at in (1, free_search._RESTARTS, None):  # the seed's landing, a restart's, none
        calls = []

        def onto(values, seed, restarts, lands_at=lands_at, calls=calls):
            calls.append(restarts)
            return [0.3, 0.1234] if restarts == lands_at else None

        found = free_search._free_search((0.0,) * 12, [0.0, 0.0], False, False, solve_at, None, onto)
        assert calls == [1] if lands_at == 1 else calls == [1, free_search._RESTARTS]
        if lands_at is None:
            assert found.status == "none" and not found.solutions
        else:
            assert found.status == "infinite" and abs(found.solutions[0][1] - 0.1234) < 1e-6


def test_a_slide_step_is_gauss_newton_first_then_a_secant_along_the_curve():
    """_slide_step with one tangent t (W = diag(w)): along the unit tangent n = t / |t|_W by the residual
    g = nᵀW r at first (Gauss–Newton: the minimum along a straight line); then by g / h, h the fall of
    the residual per unit step since the step before (a straight curve: h = 1, the same step; a
    curve twice as steep: half of it), n turned to face the way the step before went; an implausible
    h falls back to Gauss–Newton, and a tangent the weights do not see gives no step. Two tangents:
    Gauss–Newton over their span (the least-squares combination of the tangents nearest r)."""
    seed_onto = runtime_module("seed_onto")
    t, r, w = [[3.0, 4.0]], [2.0, 1.0], [1.0, 1.0]
    move, (n, g, alpha) = seed_onto._slide_step(t, r, w, None)
    assert np.allclose(n, [0.6, 0.8]) and g == pytest.approx(2.0) and alpha == g
    assert np.allclose(move, [1.2, 1.6])  # r projected onto the line
    for h, expected in ((1.0, 0.5), (2.0, 0.25), (0.5, 1.0), (100.0, 0.5)):  # 100: implausible, Gauss–Newton
        previous = (
            [0.6, 0.8],
            0.5 + h * 0.5,
            0.5,
        )  # the step before: 0.5 along n, the residual then 0.5 + h·0.5
        _, (_, g, alpha) = seed_onto._slide_step(t, [0.3, 0.4], w, previous)
        assert g == pytest.approx(0.5) and alpha == pytest.approx(expected)
    _, (n, g, _) = seed_onto._slide_step(t, r, w, ([-0.6, -0.8], 3.0, 1.0))
    assert np.allclose(n, [-0.6, -0.8]) and g == pytest.approx(-2.0)  # facing the step before
    assert seed_onto._slide_step([[0.0, 4.0]], r, [1.0, 0.0], None) is None  # the weights do not see it
    move, along = seed_onto._slide_step([[1.0, 0.0, 0.0], [0.0, 1.0, 1.0]], [1.0, 2.0, 0.0], [1.0] * 3, None)
    assert along is None and np.allclose(move, [1.0, 1.0, 1.0])


def test_no_two_python_runtime_files_define_the_same_name():
    """A generated module concatenates the runtime files it needs: a name two of them define would
    silently replace the other's. Alternatives (never both copied) and the SRS arm's search, copied
    after the free joint's on purpose, aside."""
    import ast

    alternatives = [{"free_one.py", "free_pair.py"}, {"solve_free.py", "solve_one.py"}]
    overrides = {("_seed_search", frozenset({"free_search.py", "arm_angle.py"}))}
    defined: dict[str, str] = {}
    for name, text in runtime_parts("python").items():
        for node in ast.parse(text).body:
            targets = [node.name] if isinstance(node, (ast.FunctionDef, ast.ClassDef)) else []
            if isinstance(node, ast.Assign):
                targets = [t.id for t in node.targets if isinstance(t, ast.Name)]
            for target in targets:
                other = defined.setdefault(target, name)
                pair = frozenset({other, name})
                allowed = pair in alternatives or (target, pair) in overrides
                assert other == name or allowed, (target, other, name)
