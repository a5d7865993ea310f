"""The C backend: strict compilation, sanitizers, and agreement with the Python solvers to 1e-12."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from support import (
    GENERATED,
    NUMERIC_NAMES,
    ROOT,
    SPECS,
    TEST_CFLAGS,
    far_target,
    load_c_solver,
    load_generated,
    one_per_shape,
    reads_position,
    target_for,
)

import ikgen
from ikgen import kinematics as kin
from ikgen.backends.c.native import CompilerNotFound
from ikgen.spec import load_spec

NAMES = [p.stem for p in SPECS]
CC = shutil.which(os.environ.get("CC", "cc")) or shutil.which("gcc")
pytestmark = pytest.mark.skipif(CC is None, reason="no C compiler")
STRICT = ["-std=c99", "-O2", "-Wall", "-Wextra", "-Werror", "-pedantic"]


def poses_for(robot, count: int, seed: int) -> list[np.ndarray]:
    """Seeded random configurations within the limits, the zero configuration, and some at 0/±π/2;
    a redundant arm's free joints at their FREE values (where solve, without `free`, solves)."""
    rng = np.random.default_rng(seed)
    qs = [kin.random_configuration(robot, rng) for _ in range(count)]
    qs.append(np.zeros(robot.dof))
    for special in (0.0, np.pi / 2, -np.pi / 2):
        q = kin.random_configuration(robot, rng)
        q[robot.dof // 2 :] = special  # wrist or last joints at a special value: singular families
        qs.append(q)
    module = load_generated(robot.name)
    for q in qs:
        for j in module.FREE_JOINTS:
            q[j] = module.FREE_VALUES[j]
    return [target_for(robot, q)[1] for q in qs]


@pytest.mark.parametrize("name", NAMES)
def test_generated_c_has_no_front_end_warnings(name):
    """Every solver through the compiler's front end under the strict flags: an unused or shadowed
    name, a pedantic construct, a bad conversion; the optimiser's warnings are the next test's."""
    done = subprocess.run(
        [CC, *STRICT, "-fsyntax-only", str(GENERATED / f"{name}_ik.c")], capture_output=True, text=True
    )
    assert done.returncode == 0 and done.stderr == "", done.stderr


@pytest.mark.parametrize("name", one_per_shape(NAMES))
def test_generated_c_compiles_without_warnings(name, tmp_path):
    """A whole -O2 compile under the strict flags, whose flow analysis adds warnings (a value maybe
    used uninitialized, an array bound), on one solver of each shape (every one with --slow)."""
    done = subprocess.run(
        [CC, *STRICT, "-c", str(GENERATED / f"{name}_ik.c"), "-o", str(tmp_path / "x.o")],
        capture_output=True,
        text=True,
    )
    assert done.returncode == 0 and done.stderr == "", done.stderr


def test_c_source_includes_only_math_and_allocates_nothing():
    for path in GENERATED.glob("*_ik.[ch]"):
        lines = path.read_text().splitlines()
        includes = {line.split()[1] for line in lines if line.startswith("#include")}
        assert includes <= {"<math.h>", "<stddef.h>", "<stdint.h>", f'"{path.stem}.h"'}, path
        code = [line for line in lines if not line.lstrip().startswith(("/*", "*", "//"))]
        assert not any(re.search(r"\b(malloc|calloc|realloc|free)\s*\(", line) for line in code), path
        # file-scope data must be constant: only functions and `static const` tables
        for line in lines:
            if line.startswith("static ") and not line.startswith("static const") and "(" not in line:
                raise AssertionError(f"{path.name}: mutable global state: {line}")


@pytest.mark.parametrize("name", NAMES)
def test_c_and_python_agree(name):
    robot = load_spec(ROOT / "specs" / f"{name}.yaml")
    py, c = load_generated(name), load_c_solver(name)
    far = far_target(robot, 10.0)
    if name in NUMERIC_NAMES:  # one solution each, maybe not the same one: both must be on the pose
        for T in [*poses_for(robot, 10, seed=7), far]:
            a, b = py.solve_all(T.tolist()), c.solve_all(T.tolist())
            reachable = T is not far or not reads_position(robot)
            assert a.status == b.status and (a.status == "numeric") == reachable
            for s in a.solutions + b.solutions:
                assert max(kin.pose_error(robot, s, T)) < 1e-9
        return
    # a redundant arm at its free joints' FREE values (where poses_for put them); its seed search
    # refines by comparisons, so the backends' last bits may lead it apart (test_redundant.py)
    held = {"free": [py.FREE_VALUES[j] for j in py.FREE_JOINTS]} if py.FREE_JOINTS else {}
    # an eigenvalue solver's roots differ between the backends in their last bits, and the polish that
    # finishes them stops anywhere below its level: the same solutions to well within the acceptance
    # finishes them stops anywhere below its level: the same set to well within the acceptance, in the
    # eigenvalues' order, on the generic poses (at the special ones, members of a family may differ)
    approximate = py._APPROXIMATE
    poses = poses_for(robot, 40, seed=7)
    for T in [*(poses[:40] if approximate else poses), far]:
        for options in ({}, {"ignore_limits": True}, {"all_turns": True}):
            options = {**options, **held}
            a, b = py.solve_all(T.tolist(), **options), c.solve_all(T.tolist(), **options)
            assert (a.status, a.singular, a.free_joints) == (b.status, b.singular, b.free_joints)
            assert len(a.solutions) == len(b.solutions)
            x, y = np.array(a.solutions), np.array(b.solutions)
            if approximate and len(x):
                x, y = x[np.lexsort(np.round(x, 6).T[::-1])], y[np.lexsort(np.round(y, 6).T[::-1])]
            assert np.abs(x - y).max(initial=0.0) <= (1e-9 if approximate else 1e-12)
            if a.representative is not None:
                assert np.allclose(a.representative, b.representative, atol=1e-12, rtol=0)
        q = kin.random_configuration(robot, np.random.default_rng(3))
        assert np.abs(np.array(py.fk(list(q))) - np.array(c.fk(list(q)))).max() <= 1e-14
        assert np.abs(np.array(c.fk(list(q))).reshape(-1, 4, 4) - kin.task_frames(robot, q)).max() <= 1e-12


@pytest.mark.parametrize("name", ["zyy_xyx_6r", "planar_2r", "gantry_3p3r"])
def test_batch_equals_single_calls(name):
    robot = load_spec(ROOT / "specs" / f"{name}.yaml")
    c = load_c_solver(name)
    poses = np.array(poses_for(robot, 25, seed=11))
    poses[3, 3, 3] = 2.0  # not a rigid transform
    solutions, counts = c.solve_batch(poses, ignore_limits=True)
    assert solutions.shape == (len(poses), c.MAX_SOLUTIONS, robot.dof) and counts[3] == -1
    for i, T in enumerate(poses):
        if i == 3:
            continue
        single = c.solve(T, ignore_limits=True)
        assert counts[i] == len(single)
        assert np.array_equal(solutions[i, : counts[i]], np.array(single).reshape(-1, robot.dof))


@pytest.mark.parametrize("name", one_per_shape(NAMES))
def test_sanitizers_on_property_poses(name, tmp_path):
    """The C solver under AddressSanitizer and UBSan on the property-test poses, checked against fk.
    Built at -O0: every access as written is instrumented, in a third of -O1's build time (only
    UBSan's object-size check needs the optimiser; AddressSanitizer covers the bounds it checks)."""
    exe = tmp_path / "driver"
    macro = name.upper()
    build_cmd = [
        CC, "-std=c99", "-O0", "-g1", "-fsanitize=address,undefined", "-fno-sanitize-recover=all",
        "-I", str(GENERATED), f"-DIK_HEADER=\"{name}_ik.h\"", f"-DIK_SOLVE_EX={name}_ik_solve_ex",
        f"-DIK_FK={name}_fk", f"-DIK_DOF={macro}_IK_DOF", f"-DIK_MAX={macro}_IK_MAX_SOLUTIONS",
        f"-DIK_TARGETS={macro}_IK_TARGETS",
        str(ROOT / "tests" / "c" / "driver.c"), str(GENERATED / f"{name}_ik.c"), "-lm", "-o", str(exe),
    ]  # fmt: skip
    done = subprocess.run(build_cmd, capture_output=True, text=True)
    if done.returncode != 0 and "asan" in done.stderr.lower():
        pytest.skip("the sanitizer runtimes are not installed")
    assert done.returncode == 0, done.stderr
    robot = load_spec(ROOT / "specs" / f"{name}.yaml")
    poses = poses_for(robot, 60, seed=5)
    lines = [" ".join(["2", *(repr(float(v)) for v in T.ravel())]) for T in poses]
    lines.append(" ".join(["0", *["nan"] * (16 * len(robot.task.targets))]))  # a bad pose
    run = subprocess.run(
        [str(exe)], input="\n".join(lines) + "\n", capture_output=True, text=True, timeout=120
    )
    assert run.returncode == 0 and "runtime error" not in run.stderr, run.stderr
    out = iter(run.stdout.splitlines())
    for T in poses:
        n, status, _, _ = map(int, next(out).split())
        assert n >= 1 and status in ((3,) if name in NUMERIC_NAMES else (1, 2))
        for _ in range(n):
            q = np.array(next(out).split(), dtype=float)
            back = np.array(next(out).split(), dtype=float).reshape(-1, 4, 4)
            assert np.allclose(back, kin.task_frames(robot, q), atol=1e-12)
            ep, er = kin.pose_error(robot, q, T)
            assert ep < 1e-9 and er < 1e-9
    assert next(out).split()[:2] == ["-1", "0"]


# one solver of each kind of C runtime: a closed form exact and snapped (recovered candidates), the
# general 6R, one and two free joints (the seed search), the numeric solver, a task other than the pose
SHIPPED_FLAG_CHECKS = [
    "puma560",
    "ur5",
    "kinova_gen3_lite",
    "franka_panda",
    "franka_panda_on_track",
    "cup_place",
    "scara_ls6",
]


@pytest.mark.parametrize("name", SHIPPED_FLAG_CHECKS)
def test_the_shipped_flags_give_the_bits_the_tests_build(name, tmp_path, monkeypatch):
    """The suite builds its C solvers at $IKGEN_CFLAGS (tests/conftest.py: -O0, a quicker build); the
    shipped flags (-O3 -fno-math-errno) must give the same solutions to the bit, seed searches included."""
    from ikgen.backends.c.native import load_loader

    if os.environ.get("IKGEN_CFLAGS") != TEST_CFLAGS:
        pytest.skip("IKGEN_CFLAGS was set before the tests ran")
    tested = load_c_solver(name)
    monkeypatch.delenv("IKGEN_CFLAGS")
    shipped = load_loader(GENERATED, name).load(folder=tmp_path)
    assert tested.library != shipped.library
    robot = load_spec(ROOT / "specs" / f"{name}.yaml")
    poses = np.array(poses_for(robot, 40, seed=9))
    for flags in ({}, {"all_turns": True}, {"ignore_limits": True}):
        a, b = tested.solve_batch(poses, **flags), shipped.solve_batch(poses, **flags)
        assert np.array_equal(a[1], b[1]) and np.array_equal(a[0], b[0], equal_nan=True), flags
    rng = np.random.default_rng(9)
    for T in poses[:10]:
        seed = {"seed": kin.random_configuration(robot, rng)} if robot.dof > robot.task.dimension else {}
        a, b = tested.solve_all(T, **seed), shipped.solve_all(T, **seed)
        assert a.status == b.status and np.array_equal(np.array(a.solutions), np.array(b.solutions))


def test_compile_caches_by_source_hash(tmp_path, monkeypatch):
    monkeypatch.setenv("IKGEN_CACHE", str(tmp_path))
    first = ikgen.compile(ROOT / "specs" / "planar_2r.yaml")
    second = ikgen.compile(ROOT / "specs" / "planar_2r.yaml")
    assert first.library == second.library and tmp_path in Path(first.library).parents
    assert len(list(tmp_path.rglob("*.so"))) == 1
    T = first.fk([0.3, 0.4])
    assert len(first.solve(T)) == 2


def test_compile_without_a_compiler_is_a_clear_error(tmp_path, monkeypatch):
    monkeypatch.setenv("IKGEN_CACHE", str(tmp_path))
    monkeypatch.setenv("PATH", str(tmp_path))
    monkeypatch.delenv("CC", raising=False)
    with pytest.raises(CompilerNotFound, match="no C compiler"):
        ikgen.compile(ROOT / "specs" / "planar_rp.yaml")


def run_ikgen(*args, env=None):
    exe = shutil.which("ikgen")
    command = [exe] if exe else [sys.executable, "-m", "ikgen.cli"]
    base = {**os.environ, "PYTHONPATH": str(ROOT)}
    return subprocess.run([*command, *args], capture_output=True, text=True, env={**base, **(env or {})})


def test_cli_generate_c_writes_header_source_and_loader(tmp_path):
    done = run_ikgen("generate", str(ROOT / "specs" / "zyy_3r.yaml"), "--lang", "c", "-o", str(tmp_path))
    assert done.returncode == 0, done.stderr
    assert "compiled and checked" in done.stdout
    assert sorted(p.name for p in tmp_path.iterdir()) == [
        "zyy_3r_ik.c",
        "zyy_3r_ik.h",
        "zyy_3r_ik_c.py",
        "zyy_3r_ik_py.c",
    ]
    header = (tmp_path / "zyy_3r_ik.h").read_text()
    for needle in (
        "ZYY_3R_IK_DOF 3",
        "ZYY_3R_IK_MAX_SOLUTIONS 4",
        "int zyy_3r_ik_solve(const double pose[16]",
    ):
        assert needle in header


def test_cli_generate_c_without_a_compiler_exits_2(tmp_path):
    env = {"PATH": str(tmp_path), "CC": ""}
    spec = str(ROOT / "specs" / "zyy_3r.yaml")
    done = run_ikgen("generate", spec, "--lang", "c", "-o", str(tmp_path / "out"), env=env)
    assert done.returncode == 2 and "no C compiler" in done.stderr and "Traceback" not in done.stderr
    assert not (tmp_path / "out").exists()
    unchecked = run_ikgen("generate", spec, "--lang", "c", "--no-check", "-o", str(tmp_path / "out"), env=env)
    assert unchecked.returncode == 0 and (tmp_path / "out" / "zyy_3r_ik.c").exists()


@pytest.mark.parametrize(
    "flags, reason",
    [
        ('-O1 "-march', "IKGEN_CFLAGS: No closing quotation"),
        ("-Onot-a-level", "compiler failed"),
        ("-E", "output does not load"),  # preprocessed text where the library should be
        ("--version", "output does not load"),  # no library at all
    ],
)
def test_cli_compile_with_bad_ikgen_cflags_exits_2(flags, reason, tmp_path):
    env = {"IKGEN_CFLAGS": flags, "IKGEN_CACHE": str(tmp_path / "cache")}
    done = run_ikgen(
        "generate",
        str(ROOT / "specs" / "planar_2r.yaml"),
        "--lang",
        "c",
        "-o",
        str(tmp_path / "out"),
        env=env,
    )
    lines = done.stderr.strip().splitlines()
    assert done.returncode == 2 and len(lines) == 1 and reason in lines[0] and "Traceback" not in done.stderr
    assert not (tmp_path / "out").exists()


def test_loader_works_without_ikgen_sympy_or_jinja(tmp_path):
    for suffix in ("_ik.h", "_ik.c", "_ik_py.c", "_ik_c.py"):
        shutil.copy(GENERATED / f"zyy_xyx_6r{suffix}", tmp_path)
    code = (
        "import sys\n"
        "for m in ('sympy', 'jinja2', 'casadi', 'ikgen', 'cffi', 'numpy'): sys.modules[m] = None\n"
        f"sys.path.insert(0, {str(tmp_path)!r})\n"
        "import zyy_xyx_6r_ik_c as loader\n"
        "s = loader.load()\n"
        "print(len(s.solve(s.fk([0.1, 0.2, 0.3, 0.4, 0.5, 0.6]), ignore_limits=True)))\n"
    )
    env = {**os.environ, "IKGEN_CACHE": str(tmp_path / "cache")}
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, check=True)
    assert done.stdout.strip() == "8"


def _fresh_loader(name):
    """The generated loader of `name`, imported afresh (its module state is the test's own)."""
    from ikgen.backends.c.native import load_loader

    return load_loader(GENERATED, name)


@pytest.mark.parametrize("name", ["zyy_xyx_6r", "cup_place", "cup_grasp", "franka_panda"])
def test_the_ctypes_fallback_gives_what_the_extension_gives(name, tmp_path):
    """Where Python's headers are missing the loader builds a plain library and calls it through
    ctypes: every call answers as the extension module does (closed form, numeric, several targets,
    a free joint)."""
    robot = load_spec(ROOT / "specs" / f"{name}.yaml")
    loader = _fresh_loader(name)
    extension = loader.load(tmp_path / "extension")
    assert Path(extension.library).name.startswith(f"_{name}_ik_ext")
    loader._python_headers = lambda: None
    fallback = loader.load(tmp_path / "plain")
    assert Path(fallback.library).name == f"lib{name}_ik.so"
    rng = np.random.default_rng(3)
    for _ in range(5):
        q = [float(v) for v in rng.uniform(-1.0, 1.0, robot.dof)]
        T = extension.fk(q)
        assert fallback.fk(q) == T
        for flags in ({}, {"ignore_limits": True}, {"all_turns": True}):
            a, b = extension.solve_all(T, **flags), fallback.solve_all(T, **flags)
            assert (a.solutions, a.status, a.singular, a.free_joints) == (
                b.solutions,
                b.status,
                b.singular,
                b.free_joints,
            )
        a, b = extension.solve(T), fallback.solve(T)
        assert type(a) is type(b) is np.ndarray and a.shape == b.shape == (len(a), robot.dof)
        assert np.array_equal(a, b)
    poses = np.array([extension.fk([0.1 * k] * robot.dof) for k in range(4)])
    for x, y in zip(extension.solve_batch(poses), fallback.solve_batch(poses), strict=True):
        assert np.array_equal(x, y, equal_nan=True)


def test_the_extension_reads_every_pose_the_python_module_reads():
    """The binding reads float64 arrays (any strides) and lists of floats or ints itself; anything
    else goes through the Python reader, whose error names the problem."""
    python, c = load_generated("puma560"), load_c_solver("puma560")
    T = python.fk([0.1, 0.2, 0.3, 0.4, 0.5, 0.6])
    expected = c.solve(T)
    assert isinstance(expected, np.ndarray) and expected.shape == (3, 6)  # 3 of the 8 inside the limits
    assert np.allclose(python.solve(T), expected, atol=1e-12)
    A = np.array(T)
    variants = [
        A,
        np.asfortranarray(A),
        np.array(A.T).T,  # a strided view
        np.zeros((4, 8))[:, ::2] + A,
        tuple(tuple(row) for row in T),
        [[np.float64(v) for v in row] for row in T],
        A.astype(np.longdouble) if np.dtype(np.longdouble).itemsize > 8 else A,
        np.ma.masked_array(A),
    ]
    for pose in variants:
        assert np.array_equal(c.solve(pose), expected), type(pose)
    assert np.array_equal(
        c.solve([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]), c.solve(np.eye(4))
    )
    masked = np.ma.masked_array(A, mask=np.eye(4, dtype=bool))
    for bad, message in [
        (masked, "masked"),
        ("pose", "real numbers"),
        ([[1.0] * 4] * 3, "4x4"),
        (np.diag([2.0, 1.0, 1.0, 1.0]), "orthonormal"),
        ([[float("nan")] * 4] * 4, "finite"),
        (A.astype(np.complex128), "real numbers"),
        (A.reshape(2, 8), "4x4"),
    ]:
        for solve in (c.solve, c.solve_all, python.solve):
            with pytest.raises(ValueError, match=message):
                solve(bad)


def test_the_extension_refuses_what_the_python_module_refuses():
    """Found by an adversarial review: the binding took a flat list of 16 numbers and a (1, 4, 4) array
    as a pose, refused pose= as a keyword; solve_batch took complex, string and masked poses; fk of an
    infinite joint value gave NaN. Each now answers as the Python module does."""
    import decimal

    python, c = load_generated("puma560"), load_c_solver("puma560")
    T = python.fk([0.3, -0.9, 1.1, 0.4, 0.7, -0.2])
    for bad in (sum(T, []), tuple(sum(T, [])), np.array(T)[None]):
        for solve in (c.solve, c.solve_all, python.solve):
            with pytest.raises(ValueError, match="4x4"):
                solve(bad)
    assert np.array_equal(c.solve(pose=T), c.solve(T)) and python.solve(pose=T)
    for fk in (c.fk, python.fk):
        with pytest.raises(ValueError, match="finite"):
            fk([float("inf")] * 6)
    poses = np.array([T, T])
    masked = np.ma.masked_array(poses, mask=np.arange(32).reshape(2, 4, 4) == 3)
    for bad, message in (
        (poses + 1j, "real numbers"),
        (poses.astype(str), "real numbers"),
        (masked, "masked"),
        (poses > 0.5, "real numbers"),  # a boolean is no number (as solve() says): a later review
        ([[["abc"] * 4] * 4], "poses: expected an array of real numbers"),  # numpy's own words, named
    ):
        with pytest.raises(ValueError, match=message):
            c.solve_batch(bad)
    numeric = load_c_solver("cup_place")
    Tn = numeric.fk([0.1] * numeric.DOF)
    assert len(numeric.solve(Tn, seed=[decimal.Decimal("0.1")] * numeric.DOF)) and len(
        numeric.solve(Tn, restarts=2**63)
    )
    spider_python, spider = load_generated("spider_planar"), load_c_solver("spider_planar")
    targets = spider_python.fk([0.1] * 9)
    assert np.array_equal(spider.solve(targets), spider.solve(np.array(targets)))
    with pytest.raises(ValueError, match="3 4x4 target poses"):
        spider.solve(np.array(targets).ravel().tolist())


def test_a_robot_compiled_before_is_not_derived_again(tmp_path, monkeypatch):
    """ikgen.compile finds a robot it built before through the build cache's index, without deriving
    (a fresh process's second compile); a changed robot, a changed option or an index entry naming no
    folder of that robot derives again."""
    import dataclasses

    import ikgen.generate

    monkeypatch.setenv("IKGEN_CACHE", str(tmp_path))
    robot = load_spec(ROOT / "specs" / "puma560.yaml")
    first = ikgen.compile(robot, check=False)
    derived = ikgen.generate.derived

    def counted(*args, **kwargs):
        calls.append(args[0].name)
        return derived(*args, **kwargs)

    calls: list[str] = []
    monkeypatch.setattr(ikgen.generate, "derived", counted)
    T = kin.fk(robot, [0.3, -0.4, 0.5, 0.2, 0.6, -0.1])
    same = lambda solver: np.array_equal(np.array(solver.solve(T)), np.array(first.solve(T)))  # noqa: E731
    assert same(ikgen.compile(robot, check=False)) and calls == []
    moved = dataclasses.replace(robot, P=robot.P + 1e-3)
    ikgen.compile(moved, check=False)
    ikgen.compile(robot, tol=1e-6, check=False)
    assert calls == ["puma560", "puma560"]
    for entry in (tmp_path / "derived").iterdir():
        entry.write_text("../elsewhere-0123456789abcdef\n")  # not a folder the cache names
    assert same(ikgen.compile(robot, check=False)) and len(calls) == 3
