"""What the solvers accept: only joint vectors whose own fk meets the pose, whatever the closed form's
intermediate values say; NaN and overflow never pass; the status describes the pose, not the buffer;
the C of every class of arm compiles under the strict flags (no POSIX-only constants)."""

from __future__ import annotations

import ctypes
import functools
import math
import os
import shutil
import subprocess

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st
from support import ROOT
from test_random_arms import PATTERNS, random_arm

import ikgen
from ikgen import kinematics as kin
from ikgen.backends.c import CMathPrinter
from ikgen.backends.c.native import load_compiled
from ikgen.generate import build
from ikgen.model import Joint, Robot
from ikgen.spec import load_spec

CC = shutil.which(os.environ.get("CC", "cc")) or shutil.which("gcc")
needs_cc = pytest.mark.skipif(CC is None, reason="no C compiler")
STRICT = ["-std=c99", "-O2", "-Wall", "-Wextra", "-Werror", "-pedantic"]
SPECS = ["ur5", "puma560", "zyy_xyx_6r", "scara_ls6", "planar_2r"]


@functools.cache
def solvers(name: str):
    """(robot, Python module, compiled C solver) of a shipped spec, built from the spec."""
    robot = load_spec(ROOT / "specs" / f"{name}.yaml")
    return robot, build(robot, check=False).module, ikgen.compile(robot, check=False)


@needs_cc
@settings(max_examples=40, deadline=None, derandomize=True)
@given(
    st.sampled_from(SPECS),
    st.floats(3.0, 307.0),
    st.lists(st.floats(-1.0, 1.0), min_size=3, max_size=3),
)
def test_far_targets_have_no_solution_in_either_backend(name, exponent, direction):
    """ikgen solve specs/ur5.yaml --lang c --xyz 1e104 1e104 1e104 printed four rows: a translation far
    beyond reach (up to near overflow) has none, in both backends."""
    robot, python, c = solvers(name)
    d = np.array(direction) + np.array([1e-3, 0.0, 0.0])
    T = np.eye(4)
    T[:3, 3] = 10.0**exponent * d / np.linalg.norm(d)
    for solver in (python, c):
        result = solver.solve_all(T, ignore_limits=True)
        assert result.status == "none" and result.solutions == [], (solver, exponent)


@needs_cc
@settings(max_examples=30, deadline=None, derandomize=True)
@given(st.sampled_from(SPECS), st.integers(0, 2**32 - 1))
def test_every_returned_vector_meets_the_pose_on_its_own_fk(name, seed):
    """Every row, in both backends and with every flag, reproduces the pose to 1e-9 on the model's fk."""
    robot, python, c = solvers(name)
    rng = np.random.default_rng(seed)
    q = kin.random_configuration(robot, rng)
    T = kin.fk(robot, q)
    scale = max(robot.length_scale(), 1.0)
    for solver in (python, c):
        for flags in ({}, {"ignore_limits": True}, {"all_turns": True}):
            for s in solver.solve_all(T, **flags).solutions:
                position, rotation = kin.pose_error(robot, s, T)
                assert position <= 1e-9 * scale and rotation <= 1e-9, (solver, flags, q, s)


@needs_cc
@pytest.mark.parametrize("q", [[0.0] * 6, [0.3, -0.5, 0.9, 1.0, 0.0, 0.4], [0.1, 0.2, 0.3, 0.0, 0.0, 0.0]])
def test_c_status_and_flags_do_not_depend_on_the_buffer(q):
    """puma560 at q = 0 gave INFINITE and singular with room for 8, FINITE with room for 1, NONE with 0."""
    robot, _, c = solvers("puma560")
    lib = ctypes.CDLL(c.library)  # the extension module exports the C entry points too
    pose = (ctypes.c_double * 16)(*[v for row in c.fk(q) for v in row])
    seen = set()
    for capacity in (0, 1, 2, 8, 64):
        out = (ctypes.c_double * (max(capacity, 1) * 6))()
        status, singular, free, rep = (ctypes.c_int() for _ in range(4))
        refs = [ctypes.byref(v) for v in (status, singular, free, rep)]
        n = lib.puma560_ik_solve_ex(pose, 0, out, capacity, *refs)
        assert 0 <= n <= capacity
        assert rep.value < n
        seen.add((status.value, singular.value, free.value))
    assert len(seen) == 1, seen
    assert next(iter(seen))[0] != 0  # a reachable pose is never NONE


def test_c_printer_writes_exact_constants_as_literals():
    x = sp.Symbol("x")
    printer = CMathPrinter()
    for e in (sp.pi / 2, x + sp.pi / 4, 2 / sp.pi, sp.sqrt(2) / 2, sp.E * x, sp.log(2), x - sp.pi / 2):
        text = printer.doprint(e)
        assert "M_" not in text, text
        assert abs(eval(text.replace("x", "0.5")) - float(e.subs(x, 0.5))) < 1e-15  # noqa: S307


def axis_aligned_arm(kind: str, seed: int) -> Robot:
    """A random arm of a class with axes along ±x, ±y, ±z and offsets in centimetres, as DH tables give:
    its closed form folds constants such as π/2."""
    rng = np.random.default_rng(seed)
    frame = np.eye(3)[rng.permutation(3)] * rng.choice([-1.0, 1.0], 3)[:, None]
    H = np.array([frame[rng.integers(3)] for _ in range(6)])
    P = rng.integers(-40, 41, (7, 3)) / 100.0
    if kind == "spherical":
        H[3], H[4], H[5] = frame[0], frame[1], frame[0]
        P[4] = P[5] = 0.0
        H[1] = frame[1] if H[0] @ frame[1] == 0 else frame[2]
        H[2] = H[1]
    else:
        H[1] = H[2] = H[3] = frame[1]
        H[4] = frame[0]
        H[5] = frame[1]
        H[0] = frame[2]
    return Robot(name=f"aligned_{kind}_{seed}", H=H, P=P, joints=tuple(Joint(f"j{i + 1}") for i in range(6)))


def shoulder_parallel_arm(seed: int) -> Robot:
    """A random spherical-wrist arm with axes 1 ∥ 2 (its guards once printed a || b && c: -Wparentheses)."""
    robot = random_arm("spherical", seed)
    H = robot.H.copy()
    H[1] = H[0] * np.random.default_rng(seed).choice([-1.0, 1.0])
    return Robot(name=f"shoulder_parallel_{seed}", H=H, P=robot.P, joints=robot.joints)


def folded_constant_arm() -> Robot:
    """Three parallel axes 2 ∥ 3 ∥ 4 whose closed form folds an angle to π/2 (printed M_PI_2 once)."""
    H = [[0, 0, 1], [0, 1, 0], [0, 1, 0], [0, 1, 0], [0, 0, 1], [0, 1, 0]]
    P = [[0, 0, 0], [0.13, 0, 0], [0.1, 0, 0], [0, 0, 0.13], [0, -0.4, 0], [0, -0.4, 0], [0, -0.4, 0]]
    joints = tuple(Joint(f"j{i + 1}") for i in range(6))
    return Robot(name="folded_pi", H=np.array(H, float), P=np.array(P), joints=joints)


@needs_cc
@pytest.mark.parametrize(
    "robot",
    [random_arm(kind, 31) for kind in sorted(PATTERNS)]
    + [axis_aligned_arm(kind, seed) for kind in ("spherical", "three_parallel") for seed in (1,)]
    + [folded_constant_arm(), shoulder_parallel_arm(201)],
    ids=lambda r: r.name,
)
def test_c_of_every_class_compiles_under_strict_flags(robot, tmp_path):
    files = build(robot, lang="c", check=False).files
    for name, text in files.items():
        (tmp_path / name).write_text(text)
        if name.endswith((".c", ".h")):
            assert "M_PI" not in text and "M_SQRT" not in text and "M_E" not in text, name
    source = tmp_path / f"{robot.name}_ik.c"
    done = subprocess.run(
        [CC, *STRICT, "-c", str(source), "-o", str(tmp_path / "x.o")], capture_output=True, text=True
    )
    assert done.returncode == 0 and done.stderr == "", done.stderr
    # and it solves: the configuration that made a pose is among the solutions (these files, built)
    solver = load_compiled(tmp_path, robot.name)
    rng = np.random.default_rng(5)
    for _ in range(10):
        q = rng.uniform(-math.pi, math.pi, 6)
        if kin.singular_values(robot, q).min() < 1e-3:
            continue
        result = solver.solve_all(kin.fk(robot, q), ignore_limits=True)
        assert any(kin.same_configuration(robot, s, q, 1e-7) for s in result.solutions), q


def _pose_forms(T: np.ndarray) -> dict[str, tuple[object, bool]]:
    """Forms of one pose: (the object, whether it is a valid pose)."""
    import decimal
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", PendingDeprecationWarning)
        matrix = np.matrix(T)
    rows = T.tolist()
    return {
        "list": (rows, True),
        "tuple": (tuple(map(tuple, rows)), True),
        "array": (T, True),
        "matrix": (matrix, True),
        "fortran order": (np.asfortranarray(T), True),
        "float32": (T.astype(np.float32).astype(np.float64), True),
        "decimal": ([[decimal.Decimal(repr(v)) for v in row] for row in rows], True),
        "unmasked masked array": (np.ma.masked_array(T), True),
        "strings": ([[repr(v) for v in row] for row in rows], False),
        "numpy strings": (T.astype(str), False),
        "object array": (T.astype(object), False),
        "complex array": (T.astype(complex), False),
        "complex scalars": ([[np.complex128(v) for v in row] for row in rows], False),
        "masked entry": (np.ma.masked_array(T, mask=np.eye(4, dtype=bool)), False),
        "huge integer": ([[10**400] * 4] * 4, False),
        "nested too deep": ([[[v] for v in row] for row in rows], False),
        "3x4": (rows[:3], False),
        "string": ("1 0 0 0", False),
        "none": (None, False),
    }


@needs_cc
@pytest.mark.parametrize("form", list(_pose_forms(np.eye(4))))
def test_one_pose_reader_rule_for_both_backends(form):
    """Real finite numbers convertible to float64 are a pose, in every container both backends take;
    anything else is a ValueError (not OverflowError, no warning, no imaginary part dropped)."""
    import warnings

    robot, python, c = solvers("puma560")
    T = np.array(python.fk([0.1, 0.2, 0.3, 0.4, 0.5, 0.6]))
    pose, valid = _pose_forms(T)[form]
    outcomes = []
    for solver in (python, c):
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            try:
                outcomes.append(sorted(map(tuple, solver.solve(pose, ignore_limits=True))))
            except ValueError:
                outcomes.append("ValueError")
    assert outcomes[0] == "ValueError" if not valid else len(outcomes[0]) == 8
    assert outcomes[0] == outcomes[1] or np.allclose(outcomes[0], outcomes[1], atol=1e-12)


@pytest.mark.parametrize("constant", [sp.oo, -sp.oo, sp.nan, sp.zoo, sp.Float("inf")])
def test_printers_refuse_a_constant_that_is_not_finite(constant):
    """P of 1e200 once printed `inf` into a generated module (NameError at import): a derivation
    whose constants overflow is an error at generation, in both printers."""
    from ikgen.backends.python import MathPrinter

    x = sp.Symbol("x")
    for printer in (MathPrinter(), CMathPrinter()):
        with pytest.raises(ValueError, match="not finite"):
            printer.doprint(x + constant)


@needs_cc
def test_runtime_sin_cos_is_within_an_ulp_of_libm(tmp_path):
    """The C runtime's sin_cos (the acceptance test's fk of each returned vector) against libm over a
    dense sweep of [-4π, 4π], the quadrant boundaries, the libm fallback and NaN."""
    binary = tmp_path / "sincos_test"
    source = ROOT / "tests" / "c" / "sincos_test.c"
    command = [CC, *STRICT, str(source), "-o", str(binary), "-lm"]
    done = subprocess.run(command, capture_output=True, text=True)
    assert done.returncode == 0 and done.stderr == "", done.stderr
    run = subprocess.run([str(binary)], capture_output=True, text=True)
    assert run.returncode == 0, run.stdout
