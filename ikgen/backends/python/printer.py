"""The Python printer: a plan in, a standalone module (standard library only) out."""

from __future__ import annotations

import math
import types

import sympy as sp
from sympy.printing.pycode import PythonCodePrinter

from ...codegen.lower import (
    TurnGap,
    branch_table,
    indexed,
    lower_outputs,
    lower_steps,
    names_read,
    shared_context,
    solver_outputs,
    solver_steps,
    used,
)
from ...codegen.runtime import runtime_parts
from ...codegen.templates import environment
from ...plan import SolutionPlan


class MathPrinter(PythonCodePrinter):
    """sympy's Python printer with ``math.`` functions and floats printed so they round-trip."""

    def __init__(self) -> None:
        super().__init__({"fully_qualified_modules": True, "standard": "python3"})

    def _print_Float(self, expr: sp.Float) -> str:  # noqa: N802 - sympy's naming
        return repr(finite(expr))

    def _print_Infinity(self, expr) -> str:  # noqa: N802 - never printed: a derivation went wrong
        return repr(finite(expr))

    _print_NegativeInfinity = _print_ComplexInfinity = _print_NaN = _print_Infinity  # noqa: N815

    def _print_BooleanTrue(self, expr) -> str:  # noqa: N802
        return "True"

    def _print_is_finite(self, expr) -> str:
        return f"math.isfinite({self._print(expr.args[0])})"

    def _print_BooleanFalse(self, expr) -> str:  # noqa: N802
        return "False"


def finite(expr: sp.Basic) -> float:
    """A constant as a float; ValueError for inf or NaN, which no generated solver may carry
    (the spec bounds its numbers so that no derivation overflows)."""
    value = float(expr) if expr.is_real is not False and expr is not sp.zoo else math.nan
    if not math.isfinite(value):
        raise ValueError(f"a constant of the derivation is not finite ({expr}): the spec's numbers overflow")
    return value


def as_is_checks(plan: SolutionPlan) -> list[str]:
    """The comparisons of _as_is_inside: joint j's wrapped value against max(lo, −π) and min(hi, π)
    (a revolute joint's, whose value is in [−π, π] already) or lo and hi (a slide's), each only where
    the value can cross it."""
    checks = []
    for q, kind, lim in zip(plan.joints, plan.joint_kinds, plan.limits, strict=True):
        if lim is None:
            continue
        floor, ceiling = (-math.pi, math.pi) if kind == "revolute" else (-math.inf, math.inf)
        lo, hi = max(float(lim[0]), floor), min(float(lim[1]), ceiling)
        low, high = (f"{lo!r} <= " if lo > floor else ""), (f" <= {hi!r}" if hi < ceiling else "")
        if low or high:
            checks.append(f"{low}{q}{high}")
    return checks


def outside_checks(gaps: list[TurnGap], joints: list[str]) -> list[str]:
    """The comparisons of _outside_every_turn: one per gap (``turn_gaps``), true where q is in it."""
    return [
        f"{g.low!r} < {joints[g.joint]} < {g.high!r}"
        if g.between
        else f"{joints[g.joint]} < {g.low!r} or {joints[g.joint]} > {g.high!r}"
        for g in gaps
    ]


def render_python(plan: SolutionPlan) -> str:
    """Render ``plan`` through ``templates/python/module.py.j2``."""
    printer = MathPrinter()
    pr = printer.doprint
    steps, singular, free = solver_steps(plan)
    newton_lines, newton_error, _ = lower_outputs(plan.kinematics.newton_error, pr, "e")
    residual_lines, residual, _ = lower_outputs(
        plan.kinematics.residual_position + plan.kinematics.residual_rotation, pr, "w"
    )
    ik_lines = lower_steps(steps, pr, temp_prefix="t", outputs=solver_outputs(plan, singular, free))
    shared = shared_context(plan)
    positions = len(plan.kinematics.residual_position)
    fk_lines = lower_steps(plan.kinematics.fk_steps, pr, temp_prefix="k")
    fk_reads = names_read(*plan.kinematics.fk_outputs)
    context = {
        **shared,
        "runtime": runtime_parts("python"),
        "fk_lines": fk_lines,
        # the sines and cosines the fk walk reads (a slide's none)
        "fk_s_used": used(fk_lines, shared["sine_names"], fk_reads),
        "fk_c_used": used(fk_lines, shared["cosine_names"], fk_reads),
        "fk_outputs": [repr(float(e)) if e.is_Number else pr(e) for e in plan.kinematics.fk_outputs],
        "fkj_lines": lower_steps(plan.kinematics.fkj_steps, pr, temp_prefix="k"),
        "jacobian": [[pr(e) for e in row] for row in plan.kinematics.jacobian_outputs],
        "newton_lines": newton_lines,
        "newton_error": newton_error,
        "residual_lines": residual_lines,
        "ik_lines": ik_lines,
        "branches": branch_table(ik_lines, steps, plan),
        "singular": pr(singular),
        "free": [pr(f) for f in free],
        # a candidate's yield on several lines where one would be long (many joints, many flags)
        "yield_lines": len(", ".join([*shared["joints"], pr(singular), *(pr(f) for f in free)])) > 160,
        "residual_position": residual[: len(plan.kinematics.residual_position)],
        "residual_rotation": residual[len(plan.kinematics.residual_position) :],
        # the exact model's test, entry by entry (_exact_at)
        "exact_checks": [
            f"abs({e}) <= {'_POLISH_POSITION' if k < positions else '_POLISH_ROTATION'}"
            for k, e in enumerate(residual)
        ]
        or ["True"],
        "as_is_checks": as_is_checks(plan),
        "outside_checks": outside_checks(shared["turn_gaps"], shared["joints"]),
        "residual_names": {
            "position": [f"_p{k}" for k in range(len(plan.kinematics.residual_position))],
            "rotation": [f"_r{k}" for k in range(len(plan.kinematics.residual_rotation))],
        },
        "fkj_outputs": [str(s) for s in plan.kinematics.fkj_outputs],
        "heading_checks": [
            [pr(indexed(e, plan.inputs, "values")) for e in pair] for pair in plan.runtime.heading_checks
        ],
    }
    return environment().get_template("python/module.py.j2").render(**context)


def load_module(source: str, name: str = "ikgen_generated") -> types.ModuleType:
    """Execute generated source as a fresh module (used by tests and by ``ikgen solve``)."""
    module = types.ModuleType(name)
    exec(compile(source, f"<{name}>", "exec"), module.__dict__)
    return module
