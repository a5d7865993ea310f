"""Language-neutral lowering of a plan: common subexpressions shared, then printed by a printer.

Sharing works per *segment*, the run of steps between two branches: a temporary may only use names
defined before the step that first needs it, so each temporary is placed right before that step
(it is a subexpression of the step, hence uses only names the step may use).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import sympy as sp

from ..plan import Branch, Emit, Guard, Let, Step, share_trig


@dataclass
class Line:
    """One rendered step: kind in {let, guard, branch, emit}, at nesting depth ``depth``."""

    kind: str
    depth: int
    name: str = ""
    expr: str = ""
    options: list[str] = field(default_factory=list)
    index: int = 0  # a unique number per branch (loop variable names in C)
    is_bool: bool = False


def lower_steps(
    steps: list[Step],
    printer: Callable[[sp.Basic], str],
    temp_prefix: str = "t",
    cse: bool = True,
) -> list[Line]:
    steps = share_trig(steps)
    lines: list[Line] = []
    temps = sp.numbered_symbols(temp_prefix)
    depth = 0
    segment: list[Step] = []
    branch_count = 0

    def flush() -> None:
        if not segment:
            return
        exprs = [s.expr if isinstance(s, Let) else s.cond for s in segment]
        if cse:
            replacements, reduced = sp.cse(exprs, symbols=temps, optimizations=None)
        else:
            replacements, reduced = [], exprs
        pending = dict(replacements)
        order = [sym for sym, _ in replacements]
        emitted: set[sp.Symbol] = set()

        def need(expr: sp.Basic) -> None:
            for sym in order:
                if sym in emitted or sym not in pending:
                    continue
                if expr.has(sym):
                    need(pending[sym])
                    lines.append(
                        Line("let", depth, str(sym), printer(pending[sym]), is_bool=_is_bool(pending[sym]))
                    )
                    emitted.add(sym)

        for step, expr in zip(segment, reduced, strict=True):
            need(expr)
            if isinstance(step, Let):
                lines.append(Line("let", depth, str(step.name), printer(expr), is_bool=_is_bool(expr)))
            else:
                lines.append(Line("guard", depth, expr=printer(expr)))
        segment.clear()

    for step in steps:
        if isinstance(step, (Let, Guard)):
            segment.append(step)
        elif isinstance(step, Branch):
            flush()
            lines.append(
                Line(
                    "branch",
                    depth,
                    str(step.name),
                    options=[printer(o) for o in step.options],
                    index=branch_count,
                )
            )
            branch_count += 1
            depth += 1
        elif isinstance(step, Emit):
            flush()
            lines.append(Line("emit", depth))
    flush()
    return lines


def _is_bool(expr: sp.Basic) -> bool:
    return isinstance(expr, (sp.logic.boolalg.Boolean, sp.core.relational.Relational))
