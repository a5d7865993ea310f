"""The lowering's cut of long expressions (ikgen.codegen.lower.named_long_parts): random long sums
and products with round-trip constants (a robot mounted at a compound angle) come out as named parts
that print within the line budget and give back the expression's value; the inside of a conditional
is never cut, so nothing is evaluated that the expression would not have evaluated."""

from __future__ import annotations

import math

import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from ikgen.backends.python.printer import MathPrinter
from ikgen.codegen.lower import LONG, named_long_parts

X = sp.symbols("x0:6")
PRINT = MathPrinter().doprint


@st.composite
def long_polynomials(draw) -> sp.Basic:
    """A sum of products of squares of linear forms with 17-digit coefficients (fk's shape)."""
    terms = []
    for _ in range(draw(st.integers(2, 6))):
        forms = []
        for _ in range(draw(st.integers(1, 3))):
            coefficients = draw(st.lists(st.floats(-2, 2, allow_nan=False, width=64), min_size=3, max_size=6))
            linear = sum(sp.Float(c, 17) * x for c, x in zip(coefficients, X, strict=False))
            forms.append(linear + sp.Float(0.1, 17))
        terms.append(sp.Mul(*[f ** draw(st.integers(1, 2)) for f in forms]))
    return sp.Add(*terms)


def substituted(parts: list[tuple[sp.Symbol, sp.Basic]], expr: sp.Basic) -> sp.Basic:
    for symbol, value in reversed(parts):
        expr = expr.subs(symbol, value)
    return expr


@settings(max_examples=25, deadline=None, derandomize=True)
@given(long_polynomials(), st.lists(st.floats(-1, 1, allow_nan=False), min_size=6, max_size=6))
def test_a_long_expression_is_cut_into_short_named_parts_of_the_same_value(expr, point):
    guard = sp.Or(expr <= 1e-24, sp.Add(*X) ** 2 >= 3)  # a logic of plain comparisons is cut too
    parts, (cut, cut_guard) = named_long_parts([], [expr, guard], PRINT, sp.numbered_symbols("t"))
    for _, value in parts:
        assert len(PRINT(value)) <= LONG, PRINT(value)
    assert len(PRINT(cut)) <= LONG and len(PRINT(cut_guard)) <= LONG
    at = dict(zip(X, point, strict=True))
    want = float(expr.subs(at))
    got = float(substituted(parts, cut).subs(at))
    assert math.isclose(got, want, rel_tol=1e-12, abs_tol=1e-12 * (1 + abs(want)))
    assert bool(substituted(parts, cut_guard).subs(at)) == bool(guard.subs(at))


def test_the_inside_of_a_conditional_is_not_cut():
    """A long sum in a branch of a conditional, or in an operand of a logical or that could fail (a
    division), stays whole: cutting it out would evaluate it where the expression does not (a branch
    not taken, an operand the or skips). Under a root it is cut: the root's argument is evaluated
    wherever the root is."""
    long_sum = sum(sp.Float(0.123456789012345678 * (k + 1), 17) * X[k % 6] ** 2 for k in range(12))
    conditional = sp.Piecewise((long_sum, X[0] > 0), (0.0, True))
    for expr in (conditional, sp.Or(long_sum > 0, 1 / X[1] > 0)):
        assert len(PRINT(expr)) > LONG
        parts, (cut,) = named_long_parts([], [expr], PRINT, sp.numbered_symbols("t"))
        assert parts == [] and cut == expr
    parts, (cut,) = named_long_parts([], [sp.sqrt(long_sum)], PRINT, sp.numbered_symbols("t"))
    assert parts and len(PRINT(cut)) <= LONG
    assert sp.simplify(substituted(parts, cut) - sp.sqrt(long_sum)) == 0


@settings(max_examples=40, deadline=None, derandomize=True)
@given(st.floats(-3, 3, allow_nan=False), st.floats(-3, 3, allow_nan=False))
def test_a_settled_flag_folds_in_every_later_step_and_the_values_stay(x, y):
    """Past a guard ``~free`` (and the parts of a conjunction), the flags it settles are constants:
    the conditionals and the guards that read them fold, and where the guards hold, every step gives
    the value it gave before (the reference interpreter ``run_steps``)."""
    from ikgen.plan import Guard, Let, fold_guards, run_steps

    a, b, free, near, out, more = sp.symbols("a b free near out more", real=True)
    steps = [
        Let(free, a <= 0),
        Let(near, sp.Abs(b) <= 1),
        Guard(sp.And(~free, near)),
        Let(out, sp.Piecewise((0.0, free), (a + b, True))),
        Guard(free | (a > -1)),
        Let(more, sp.Piecewise((1.0, near), (b, True))),
    ]
    folded, flags = fold_guards(steps, [free | near, free])
    assert flags == [sp.true, sp.false]
    assert folded[3].expr == a + b and folded[4].cond == (a > -1) and folded[5].expr == 1.0
    env = {a: x, b: y}
    before, after = list(run_steps(steps, env)), list(run_steps(folded, env))
    assert len(before) == len(after) == (x > 0 and abs(y) <= 1)
    for got, want in zip(after, before, strict=True):
        assert float(got[out]) == float(want[out]) and float(got[more]) == float(want[more])
