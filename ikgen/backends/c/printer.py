"""The C printer: a plan in, a C99 header and source out (only <math.h>, no allocation, no globals)."""

from __future__ import annotations

import math

import sympy as sp
from sympy.printing.c import C99CodePrinter

from ...codegen.encode import identifier
from ...codegen.lower import (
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
from ..python.printer import MathPrinter, finite


class CMathPrinter(C99CodePrinter):
    """sympy's C99 printer, with floats that round-trip, inline ternaries and x*x for small powers.

    Exact constants (π/2, √2/2, e) print as literals: sympy's M_PI_2 and friends are POSIX, not C99.
    """

    def __init__(self, settings: dict | None = None) -> None:
        super().__init__(settings)
        self.math_macros = {}

    def _print(self, expr, **kwargs) -> str:
        if isinstance(expr, sp.Expr) and not expr.is_Rational and expr.is_number and expr.is_extended_real:
            text = self._print_Float(sp.Float(float(expr)))
            return f"({text})" if text.startswith("-") else text
        return super()._print(expr, **kwargs)

    def _print_Float(self, expr: sp.Float) -> str:  # noqa: N802 - sympy's naming
        text = repr(finite(expr))
        return text if any(c in text for c in ".en") else text + ".0"

    def _print_Infinity(self, expr) -> str:  # noqa: N802 - never printed: a derivation went wrong
        return repr(finite(expr))

    _print_NegativeInfinity = _print_ComplexInfinity = _print_NaN = _print_Infinity  # noqa: N815

    def _print_Integer(self, expr: sp.Integer) -> str:  # noqa: N802
        return f"{int(expr)}.0" if abs(int(expr)) < 2**52 else repr(float(expr))

    def _print_Pow(self, expr: sp.Pow) -> str:  # noqa: N802
        base, exp = expr.args
        if exp == sp.Rational(1, 2):
            return f"sqrt({self._print(base)})"
        if exp == -sp.Rational(1, 2):
            return f"(1.0/sqrt({self._print(base)}))"
        if exp.is_Integer and 1 < abs(int(exp)) <= 4:
            factor = "*".join([self.parenthesize(base, 50)] * abs(int(exp)))
            return f"({factor})" if exp > 0 else f"(1.0/({factor}))"
        if exp == -1:
            return f"(1.0/{self.parenthesize(base, 50)})"
        return super()._print_Pow(expr)

    def _print_Piecewise(self, expr: sp.Piecewise) -> str:  # noqa: N802
        *cases, (last, _) = expr.args
        text = self._print(last)
        for value, cond in reversed(cases):
            text = f"(({self._print(cond)}) ? ({self._print(value)}) : ({text}))"
        return text

    def _print_Pi(self, expr) -> str:  # noqa: N802 - M_PI is not C99
        return repr(float(sp.pi))

    def _print_Max(self, expr: sp.Max) -> str:  # noqa: N802 - an inline max, not a call to fmax()
        *rest, last = expr.args
        text = self._print(last)
        for arg in reversed(rest):
            a = self._print(arg)
            text = f"(({a}) > ({text}) ? ({a}) : ({text}))"
        return text

    def _print_is_finite(self, expr) -> str:
        return f"isfinite({self._print(expr.args[0])})"

    def _print_And(self, expr: sp.And) -> str:  # noqa: N802 - each operand parenthesised: no
        return " && ".join(f"({self._print(a)})" for a in expr.args)  # -Wparentheses in a || b && c

    def _print_Or(self, expr: sp.Or) -> str:  # noqa: N802
        return " || ".join(f"({self._print(a)})" for a in expr.args)

    def _print_BooleanTrue(self, expr) -> str:  # noqa: N802
        return "1"

    def _print_BooleanFalse(self, expr) -> str:  # noqa: N802
        return "0"


# all_turns lists at most this many 2π turns of one joint (limits of ±3e6 rad exist in specs).
MAX_TURNS_LISTED = 8


def joint_turns(plan: SolutionPlan) -> list[int]:
    """How many 2π turns of each joint fit inside its limits (1 for slides and continuous joints),
    at most MAX_TURNS_LISTED."""
    turns = []
    for kind, lim in zip(plan.joint_kinds, plan.limits, strict=True):
        if kind == "revolute" and lim is not None:
            turns.append(min(int(math.floor((lim[1] - lim[0]) / (2 * math.pi))) + 1, MAX_TURNS_LISTED))
        else:
            turns.append(1)
    return turns


def max_turns(plan: SolutionPlan) -> int:
    return max(joint_turns(plan))


def render_c(plan: SolutionPlan) -> dict[str, str]:
    """Render ``plan`` through templates/c/: ``<name>_ik.h``, ``<name>_ik.c``, its Python
    binding ``<name>_ik_py.c`` and the Python loader ``<name>_ik_c.py`` that builds and loads it."""
    context = c_context(plan)
    env = environment()
    return {
        f"{plan.name}_ik.h": env.get_template("c/header.h.j2").render(**context),
        f"{plan.name}_ik.c": env.get_template("c/source.c.j2").render(**context),
        f"{plan.name}_ik_py.c": env.get_template("c/extension.c.j2").render(**context),
        f"{plan.name}_ik_c.py": env.get_template("c/loader.py.j2").render(**context),
    }


def c_context(plan: SolutionPlan, embedded: bool = False) -> dict:
    """What templates/c/ render ``plan`` from; ``embedded``: the header and the source go into one
    file of another backend (no ``#include`` of the header, no ``extern "C"`` block)."""
    pr = CMathPrinter().doprint
    py = MathPrinter().doprint
    steps, singular, free = solver_steps(plan)
    mask = sum(
        (sp.Piecewise((1 << i, f), (0, True)) for i, f in enumerate(free) if f is not sp.false), sp.Integer(0)
    )
    ik_lines = lower_steps(steps, pr, temp_prefix="t", outputs=solver_outputs(plan, singular, free))
    shared = shared_context(plan)
    inputs, fk_symbols = shared["inputs"], shared["fk_symbols"]
    singular_text, mask_text = pr(singular), _print_int(mask)
    residual_lines, residual, residual_reads = lower_outputs(
        plan.kinematics.residual_position + plan.kinematics.residual_rotation, pr, "w"
    )
    newton_lines, newton, newton_reads = lower_outputs(plan.kinematics.newton_error, pr, "e")
    lower = [lim[0] if lim is not None else -math.pi for lim in plan.limits]
    upper = [lim[1] if lim is not None else math.pi for lim in plan.limits]
    sine_names, cosine_names, joints = shared["sine_names"], shared["cosine_names"], shared["joints"]
    fk_lines = lower_steps(plan.kinematics.fk_steps, pr, temp_prefix="k")
    fkj_lines = lower_steps(plan.kinematics.fkj_steps, pr, temp_prefix="k")
    fk_outputs = [pr(sp.sympify(e)) for e in plan.kinematics.fk_outputs]
    jacobian = [[pr(sp.sympify(e)) for e in row] for row in plan.kinematics.jacobian_outputs]
    fkj_outputs = [str(v) for v in plan.kinematics.fkj_outputs]
    check_lines = lower_steps(plan.kinematics.check_steps, pr, temp_prefix="k")
    check_outputs = [pr(sp.sympify(e)) for e in plan.kinematics.check_outputs]
    fk_reads = names_read(*plan.kinematics.fk_outputs)
    check_reads = names_read(*plan.kinematics.check_outputs)
    fkj_reads = names_read(*plan.kinematics.fkj_outputs, *sum(plan.kinematics.jacobian_outputs, []))
    context = {
        **shared,
        "fk_q_used": used(fk_lines, joints, fk_reads),
        "fk_s_used": used(fk_lines, sine_names, fk_reads),
        "fk_c_used": used(fk_lines, cosine_names, fk_reads),
        "check_lines": check_lines,
        "check_outputs": check_outputs,
        "check_q_used": used(check_lines, joints, check_reads),
        "check_s_used": used(check_lines, sine_names, check_reads),
        "check_c_used": used(check_lines, cosine_names, check_reads),
        "fkj_q_used": used(fkj_lines, joints, fkj_reads),
        "fkj_s_used": used(fkj_lines, sine_names, fkj_reads),
        "fkj_c_used": used(fkj_lines, cosine_names, fkj_reads),
        "fkj_in_used": used(fkj_lines, inputs, fkj_reads),
        "fkj_outputs": fkj_outputs,
        "c_heading_checks": [
            [pr(indexed(e, plan.inputs, "in")) for e in ab] for ab in plan.runtime.heading_checks
        ],
        # the loader's Python pose reader
        "heading_checks": [
            [py(indexed(e, plan.inputs, "values")) for e in ab] for ab in plan.runtime.heading_checks
        ],
        "prefix": identifier(plan.name),
        "macro": identifier(plan.name).upper(),
        "ik_inputs_used": used(ik_lines, inputs, names_read(singular, mask)),
        "ik_lines": ik_lines,
        "branches": branch_table(ik_lines, steps, plan),
        "closers": sorted((ln.depth for ln in ik_lines if ln.kind == "branch"), reverse=True),
        "singular": singular_text,
        "free_mask": mask_text,
        "fk_lines": fk_lines,
        "fk_outputs": fk_outputs,
        "fkj_lines": fkj_lines,
        "jacobian": jacobian,
        "task_rows": len(plan.kinematics.jacobian_outputs),
        "residual_lines": residual_lines,
        "residual_position": residual[: len(plan.kinematics.residual_position)],
        "residual_rotation": residual[len(plan.kinematics.residual_position) :],
        "residual_f_used": used(residual_lines, fk_symbols, residual_reads),
        "residual_in_used": used(residual_lines, inputs, residual_reads),
        "newton_lines": newton_lines,
        "newton_error": newton,
        "newton_f_used": used(newton_lines, fk_symbols, newton_reads),
        "newton_in_used": used(newton_lines, inputs, newton_reads),
        "revolute": [1 if k == "revolute" else 0 for k in plan.joint_kinds],
        "limited": [0 if lim is None else 1 for lim in plan.limits],
        "lower": [repr(float(v)) for v in lower],
        "upper": [repr(float(v)) for v in upper],
        # outside_every_turn's comparisons: one per gap (turn_gaps), true where q's value is in it
        "outside_checks": [
            f"(q[{g.joint}] > {g.low!r} && q[{g.joint}] < {g.high!r})"
            if g.between
            else f"(q[{g.joint}] < {g.low!r} || q[{g.joint}] > {g.high!r})"
            for g in shared["turn_gaps"]
        ],
        "max_turns": max_turns(plan),
        "max_all_turns": min(plan.max_solutions * math.prod(joint_turns(plan)), 4096),
    }
    # the solver's runtime, and the loader's pose reader and result
    context["runtime"] = {**runtime_parts("c"), **runtime_parts("python")}
    context["embedded"] = embedded
    return context


def _print_int(expr: sp.Basic) -> str:
    """An integer-valued expression (the free-joint bit mask) with integer literals."""
    if expr == 0:
        return "0"
    terms = expr.args if isinstance(expr, sp.Add) else (expr,)
    parts = []
    for t in terms:
        if t.is_Integer:  # a joint free on every path (a roll about the direction the task fixes)
            parts.append(str(int(t)))
            continue
        (bit, cond), _ = t.args
        parts.append(f"(({CMathPrinter().doprint(cond)}) ? {int(bit)} : 0)")
    return " | ".join(parts)
