"""Each subproblem on its own: emitted steps run through the reference interpreter."""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from ikgen.plan import PlanBuilder, run_steps
from ikgen.subproblems.linear import solve_linear_joints
from ikgen.subproblems.prismatic_length import solve_prismatic_length
from ikgen.subproblems.sp1 import sp1_rotate_onto
from ikgen.subproblems.sp3 import distance_factors, sp3_distance
from ikgen.subproblems.sp4 import sp4_projection
from ikgen.subproblems.trig_linear import solve_trig_linear

SETTINGS = settings(max_examples=40, deadline=None, derandomize=True)
coef = st.floats(-2.0, 2.0, allow_nan=False)
angle = st.floats(-math.pi, math.pi, allow_nan=False)
unit3 = (
    st.tuples(coef, coef, coef)
    .filter(lambda v: np.linalg.norm(v) > 0.2)
    .map(lambda v: np.array(v) / np.linalg.norm(v))
)
point3 = st.tuples(coef, coef, coef).map(np.array)


def rot(k: np.ndarray, t: float) -> np.ndarray:
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + math.sin(t) * K + (1 - math.cos(t)) * K @ K


def symbols(stem: str, n: int = 3) -> list[sp.Symbol]:
    return [sp.Symbol(f"{stem}{i}", real=True) for i in range(n)]


def fresh(*reserved: sp.Symbol) -> PlanBuilder:
    plan = PlanBuilder()
    plan.reserve(*reserved)
    return plan


THETA = sp.Symbol("theta", real=True)
FREE = sp.Symbol("free_theta", real=True)
TANGENT = sp.Symbol("tangent_theta", real=True)


def trig_plan() -> tuple[PlanBuilder, list[sp.Symbol]]:
    a, b, c = symbols("k")
    plan = fresh(a, b, c, THETA)
    solve_trig_linear(plan, THETA, a, b, c, scale=1.0, free_value=0.25, joint_index=0)
    return plan, [a, b, c]


@SETTINGS
@given(coef, coef, coef)
def test_trig_linear_roots_solve_the_equation_and_count_is_right(a, b, c):
    plan, syms = trig_plan()
    envs = list(run_steps(plan.steps, dict(zip(syms, (a, b, c), strict=True))))
    disc = a * a + b * b - c * c
    if abs(disc) < 1e-6 or a * a + b * b < 1e-6:
        return  # near the tangent or degenerate case: covered by the exact tests below
    assert len(envs) == (2 if disc > 0 else 0)
    for env in envs:
        t = env[THETA]
        assert abs(a * math.sin(t) + b * math.cos(t) + c) < 1e-12
    if envs:
        assert abs(math.remainder(envs[0][THETA] - envs[1][THETA], 2 * math.pi)) > 1e-6


def test_trig_linear_tangent_case_is_one_singular_root():
    plan, syms = trig_plan()
    envs = list(run_steps(plan.steps, dict(zip(syms, (0.6, 0.8, -1.0), strict=True))))
    assert len(envs) == 2 and all(env[TANGENT] for env in envs)
    assert envs[0][THETA] == pytest.approx(envs[1][THETA]) == pytest.approx(math.atan2(0.6, 0.8))


def test_trig_linear_degenerate_cases():
    plan, syms = trig_plan()
    free = list(run_steps(plan.steps, dict(zip(syms, (0.0, 0.0, 0.0), strict=True))))
    assert free and all(env[FREE] and env[THETA] == 0.25 for env in free)
    assert list(run_steps(plan.steps, dict(zip(syms, (0.0, 0.0, 0.5), strict=True)))) == []


def test_trig_linear_closed_form_is_acos_when_sine_term_vanishes():
    plan, syms = trig_plan()
    plan2 = fresh(THETA)
    solve_trig_linear(plan2, THETA, sp.Integer(0), syms[1], syms[2], scale=1.0, free_value=0.0, joint_index=0)
    text = str(plan2.derivation[0].equations[1])
    assert "acos" in text and "±" in text


@SETTINGS
@given(unit3, point3, angle)
def test_sp1_recovers_the_rotation(k, p1, theta):
    u = p1 - (p1 @ k) * k
    if np.linalg.norm(u) < 0.05:
        return
    p2 = rot(k, theta) @ p1
    P1, P2 = sp.Matrix(symbols("a")), sp.Matrix(symbols("b"))
    plan = fresh(*P1, *P2, THETA)
    sp1_rotate_onto(plan, THETA, k, P1, P2, scale=1.0, free_value=0.0, joint_index=0)
    (env,) = run_steps(plan.steps, {**dict(zip(P1, p1, strict=True)), **dict(zip(P2, p2, strict=True))})
    assert abs(math.remainder(env[THETA] - theta, 2 * math.pi)) < 1e-9
    assert not env[FREE]


def test_sp1_point_on_the_axis_is_free():
    k = np.array([0.0, 0.0, 1.0])
    P1, P2 = sp.Matrix(symbols("a")), sp.Matrix(symbols("b"))
    plan = fresh(*P1, *P2, THETA)
    sp1_rotate_onto(plan, THETA, k, P1, P2, scale=1.0, free_value=0.5, joint_index=2)
    (env,) = run_steps(
        plan.steps, {**dict(zip(P1, (0, 0, 2.0), strict=True)), **dict(zip(P2, (0, 0, 2.0), strict=True))}
    )
    assert env[FREE] and env[THETA] == 0.5
    assert plan.free_flags == {2: FREE}


@SETTINGS
@given(unit3, point3, point3, angle)
def test_sp3_every_root_has_the_distance_and_the_true_angle_is_found(k, p1, p2, theta):
    if min(np.linalg.norm(np.cross(k, p1)), np.linalg.norm(np.cross(k, p2))) < 0.05:
        return  # a point (nearly) on the axis: the distance (nearly) ignores θ, an ill-posed instance
    delta2 = float(np.sum((rot(k, theta) @ p1 - p2) ** 2))
    P1, P2, D = sp.Matrix(symbols("a")), sp.Matrix(symbols("b")), sp.Symbol("D", real=True)
    plan = fresh(*P1, *P2, D, THETA)
    sp3_distance(plan, THETA, k, P1, P2, D, scale=1.0, free_value=0.0, joint_index=0)
    env0 = {**dict(zip(P1, p1, strict=True)), **dict(zip(P2, p2, strict=True)), D: delta2}
    envs = list(run_steps(plan.steps, env0))
    if envs[0][FREE]:
        return
    for env in envs:
        assert abs(np.sum((rot(k, env[THETA]) @ p1 - p2) ** 2) - delta2) < 1e-9
    assert min(abs(math.remainder(env[THETA] - theta, 2 * math.pi)) for env in envs) < 1e-5


@SETTINGS
@given(unit3, point3, point3, st.floats(0.0, 4.0))
def test_sp3_discriminant_factors_multiply_to_the_discriminant(k, p1, p2, delta2):
    """(δ² − m²)(M² − δ²) = a² + b² − c², for robot numbers (folded once) and for named points."""
    kv = sp.Matrix(k)
    a = -2 * kv.dot(sp.Matrix(p1).cross(sp.Matrix(p2)))
    b = -2 * (float(p1 @ p2) - float(k @ p1) * float(k @ p2))
    c = float(p1 @ p1 + p2 @ p2 - 2 * (k @ p1) * (k @ p2)) - delta2
    expected = float(a**2 + b**2 - c**2)
    constant_factors = distance_factors(fresh(), kv, sp.Matrix(p1), sp.Matrix(p2), sp.Float(delta2), 1.0)
    P1, P2, D = sp.Matrix(symbols("a")), sp.Matrix(symbols("b")), sp.Symbol("D", real=True)
    plan = fresh(*P1, *P2, D)
    named_factors = distance_factors(plan, kv, P1, P2, D, 1.0)
    (env,) = run_steps(
        plan.steps, {**dict(zip(P1, p1, strict=True)), **dict(zip(P2, p2, strict=True)), D: delta2}
    )
    for factors, values in ((constant_factors, {}), (named_factors, env)):
        product = float(sp.Mul(*[f for f, _ in factors]).xreplace(values))
        assert product == pytest.approx(expected, abs=1e-9)


def test_sp3_keeps_its_roots_next_to_the_folded_family():
    """Equal radii (a planar 2R with L1 = L2), δ = 2 sin(ε/2): the target ε from the shoulder. The
    roots θ = ±(π − ε) keep their digits for every ε (the difference a² + b² − c² would be rounding
    noise below ε ≈ 1e-7 and the roots lost); within a rounding of the target (ε ≲ 1e-14) it is the
    tangent θ = π, off by ε."""
    P1, P2 = sp.Matrix([1.0, 0.0, 0.0]), sp.Matrix([-1.0, 0.0, 0.0])
    D = sp.Symbol("D", real=True)
    plan = fresh(D, THETA)
    sp3_distance(plan, THETA, (0.0, 0.0, 1.0), P1, P2, D, scale=1.0, free_value=0.0, joint_index=0)
    for eps in [10.0**-k for k in range(17)] + [0.0]:
        envs = list(run_steps(plan.steps, {D: (2 * math.sin(eps / 2)) ** 2}))
        assert len(envs) == 2, eps
        tangent = envs[0][TANGENT]
        assert tangent == (eps < 1e-13) and envs[1][TANGENT] == tangent, eps
        for env, sign in zip(envs, (1, -1), strict=True):
            error = abs(env[THETA] - sign * (math.pi - eps))
            assert error <= (eps + 1e-15 if tangent else 1e-15 + 1e-12 * eps), eps


def test_sp3_boundary_targets_within_rounding_are_tangent_and_beyond_are_missed():
    """Radii 1 and 0.6: the folded boundary δ = 0.4 and the stretched one δ = 1.6. A target off a
    boundary by a rounding of the input (1e-16 relative) is taken at the tangent; 1e-6 off, missed."""
    P1, P2 = sp.Matrix([1.0, 0.0, 0.0]), sp.Matrix([-0.6, 0.0, 0.0])
    D = sp.Symbol("D", real=True)
    plan = fresh(D, THETA)
    sp3_distance(plan, THETA, (0.0, 0.0, 1.0), P1, P2, D, scale=1.0, free_value=0.0, joint_index=0)
    for boundary, at in ((0.4, math.pi), (1.6, 0.0)):
        for off in (0.0, 2e-16, -2e-16):
            envs = list(run_steps(plan.steps, {D: (boundary * (1 + off)) ** 2}))
            assert len(envs) == 2 and all(env[TANGENT] for env in envs), (boundary, off)
            assert all(abs(math.remainder(env[THETA] - at, 2 * math.pi)) < 1e-12 for env in envs)
        inside = boundary * (1 + 1e-6 if boundary < 1 else 1 - 1e-6)
        assert len(list(run_steps(plan.steps, {D: inside**2}))) == 2
        outside = boundary * (1 - 1e-6 if boundary < 1 else 1 + 1e-6)
        assert list(run_steps(plan.steps, {D: outside**2})) == []


@SETTINGS
@given(unit3, unit3, point3, angle)
def test_sp4_every_root_has_the_projection_and_the_true_angle_is_found(h, k, p, theta):
    if np.linalg.norm(np.cross(h, k)) < 0.1 or np.linalg.norm(np.cross(k, p)) < 0.05:
        return  # h ∥ k or p on the axis: hᵀ rot(k, θ) p (nearly) ignores θ, an ill-posed instance
    delta = float(h @ rot(k, theta) @ p)
    P, D = sp.Matrix(symbols("a")), sp.Symbol("D", real=True)
    plan = fresh(*P, D, THETA)
    sp4_projection(plan, THETA, h, k, P, D, scale=1.0, free_value=0.0, joint_index=0)
    envs = list(run_steps(plan.steps, {**dict(zip(P, p, strict=True)), D: delta}))
    if envs[0][FREE]:
        return
    for env in envs:
        assert abs(h @ rot(k, env[THETA]) @ p - delta) < 1e-9
    assert min(abs(math.remainder(env[THETA] - theta, 2 * math.pi)) for env in envs) < 1e-5


def test_prismatic_length_two_roots_and_miss():
    d = sp.Symbol("d", real=True)
    U, R = sp.Matrix(symbols("u")), sp.Symbol("R", real=True)
    plan = fresh(*U, R, d)
    h = np.array([1.0, 0.0, 0.0])
    solve_prismatic_length(plan, d, h, U, R, scale=1.0)
    u = np.array([0.3, 0.1, 0.0])
    roots = sorted(env[d] for env in run_steps(plan.steps, {**dict(zip(U, u, strict=True)), R: 0.5**2}))
    expected = sorted(-0.3 + s * math.sqrt(0.25 - 0.01) for s in (1, -1))
    assert roots == pytest.approx(expected, abs=1e-12)
    assert list(run_steps(plan.steps, {**dict(zip(U, u, strict=True)), R: 0.05**2})) == []


def test_linear_joints_solve_a_gantry():
    q = symbols("q")
    target = sp.Matrix(symbols("t"))
    plan = fresh(*q, *target)
    directions = np.array([[1.0, 0, 0], [0, 1.0, 0], [0, 0.6, 0.8]])
    solve_linear_joints(plan, q, directions, target)
    want = np.array([0.2, -0.4, 0.7])
    point = directions.T @ want
    (env,) = run_steps(plan.steps, dict(zip(target, point, strict=True)))
    assert [env[s] for s in q] == pytest.approx(want.tolist(), abs=1e-12)


# ---- two projections and the trig quadric -------------------------------------------------------


@SETTINGS
@given(unit3, point3, point3, point3, angle)
def test_two_projections_condition_vanishes_at_the_rotation_and_gives_it_back(k, v, a1, a2, theta):
    from ikgen.subproblems.rotation import axis_matrix
    from ikgen.subproblems.two_projections import (
        projection_determinant,
        two_projections_condition,
        two_projections_target,
    )

    if abs(projection_determinant(k, a1, a2)) < 0.05:
        return  # a1, a2 project onto one line: the subproblem does not apply
    u = rot(k, theta) @ v
    b1, b2 = float(a1 @ u), float(a2 @ u)
    scale = (1 + np.linalg.norm(v)) ** 2 * (1 + np.linalg.norm(a1) + np.linalg.norm(a2)) ** 4
    condition = two_projections_condition(k, axis_matrix(v), a1, a2, b1, b2)
    assert abs(float(condition)) < 1e-11 * scale
    target = np.array(two_projections_target(k, axis_matrix(v), a1, a2, b1, b2), dtype=float).ravel()
    assert np.allclose(target, u, atol=1e-9 * (1 + np.linalg.norm(v)))
    # a projection the rotation cannot reach breaks the condition
    off = two_projections_condition(k, axis_matrix(v), a1, a2, b1 + 10 * (1 + np.linalg.norm(v)), b2)
    assert abs(float(off)) > 1e-6


def _trig_quadric_runtime():
    """The solvers' root finder, from its runtime source file (templates/python/runtime/)."""
    from support import runtime_module

    return runtime_module("trig_quadric")._trig_quadric_roots


@SETTINGS
@given(st.tuples(*[coef] * 6))
def test_trig_quadric_roots_match_numpy_and_solve_the_equation(coefficients):
    from ikgen.plan import reference_roots

    A, B, C, D, E, F = coefficients
    roots = [r for r in _trig_quadric_runtime()(*coefficients) if not math.isnan(r)]
    expected = [r for r in reference_roots("trig_quadric", list(coefficients)) if not math.isnan(r)]
    for t in roots:
        c, s = math.cos(t), math.sin(t)
        assert abs(A * c * c + B * c * s + C * s * s + D * c + E * s + F) < 1e-9
    # every simple root numpy finds is found (multiple roots are ill-conditioned and may merge)
    for t in expected:
        c, s = math.cos(t), math.sin(t)
        slope = 2 * (C - A) * s * c + B * (c * c - s * s) - D * s + E * c
        if abs(slope) > 1e-2:
            assert min(abs(math.remainder(t - r, 2 * math.pi)) for r in roots) < 1e-6, (roots, expected)


def test_trig_quadric_special_roots():
    # cos θ = −1 (θ = π, where t = tan(θ/2) is infinite): A − D + F = 0 ⇔ (cos θ + 1)·(…)
    roots = [r for r in _trig_quadric_runtime()(0, 0, 0, 1.0, 0, 1.0) if not math.isnan(r)]
    assert roots == [math.pi]
    # a tangency (double root) counts once: (cos θ − 0.5)² ⇔ cos² − cos + 0.25
    roots = [r for r in _trig_quadric_runtime()(1.0, 0, 0, -1.0, 0, 0.25) if not math.isnan(r)]
    assert len(roots) == 2 and np.allclose(sorted(roots), [-math.pi / 3, math.pi / 3], atol=1e-7)
    # four roots: cos 2θ = 0.1 ⇔ cos² − sin² − 0.1
    roots = [r for r in _trig_quadric_runtime()(1.0, 0, -1.0, 0, 0, -0.1) if not math.isnan(r)]
    assert len(roots) == 4 and all(abs(math.cos(2 * r) - 0.1) < 1e-12 for r in roots)
    # no root, and the all-zero equation (every θ) gives none rather than garbage
    assert all(math.isnan(r) for r in _trig_quadric_runtime()(0, 0, 0, 0, 0, 1.0))
    assert all(math.isnan(r) for r in _trig_quadric_runtime()(0, 0, 0, 0, 0, 0))


@SETTINGS
@given(angle, st.floats(0.2, 2.0))
def test_trig_quadric_double_roots_are_found_where_they_are(t0, a):
    """a·sin²(θ − t0): double roots at t0 and t0 + π, anywhere on the circle (in t = tan(θ/2) a root
    near ±π has a huge t, where the quartic's rounding is largest)."""
    A, B, C = a * math.sin(t0) ** 2, -2 * a * math.sin(t0) * math.cos(t0), a * math.cos(t0) ** 2
    roots = [r for r in _trig_quadric_runtime()(A, B, C, 0.0, 0.0, 0.0) if not math.isnan(r)]
    for want in (t0, t0 + math.pi):
        assert min(abs(math.remainder(want - r, 2 * math.pi)) for r in roots) < 1e-6, (roots, t0)
    assert len(roots) == 2


def test_trig_quadric_keeps_an_accurate_double_root():
    """A finishing Newton step at a double root (f and f' both at rounding level) must not move it."""
    roots = _trig_quadric_runtime()(0.11221706074487493, -0.631266637872321, 0.8877829392551252, 0, 0, 0)
    assert np.allclose(sorted(r for r in roots if not math.isnan(r)), [-2.8, 0.3415926535897931], atol=1e-7)


def test_a_subproblem_takes_its_joint_from_the_plans_registration():
    """Joints are registered once (PlanBuilder.joint): sp1 marks the registered index free, a copy made
    by fresh_joint stands for the same joint, and an unregistered symbol is an error that names it."""
    from ikgen.subproblems.sp1 import sp1_rotate_onto

    q = sp.Symbol("q3", real=True)
    plan = fresh(q)
    plan.joint(q, 2, 0.5)
    copy = plan.fresh_joint("q3_a", q)
    assert plan.joint_of(copy) == (2, 0.5)
    on_axis = sp.Matrix([0, 0, 1])  # a point on the axis: the joint is free
    sp1_rotate_onto(plan, copy, (0.0, 0.0, 1.0), on_axis, on_axis, scale=1.0)
    assert set(plan.free_flags) == {2}
    with pytest.raises(KeyError, match="q9"):
        sp1_rotate_onto(plan, sp.Symbol("q9"), (0.0, 0.0, 1.0), on_axis, on_axis, scale=1.0)
