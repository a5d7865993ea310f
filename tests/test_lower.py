"""The lowering's cut of long expressions (ikgen.codegen.lower.named_long_parts): random long sums
and products with round-trip constants (a robot mounted at a compound angle) come out as named parts
that print within the line budget and give back the expression's value; the inside of a conditional
is never cut, so nothing is evaluated that the expression would not have evaluated."""

from __future__ import annotations

import math
from types import SimpleNamespace

import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from ikgen.backends.python.printer import MathPrinter
from ikgen.codegen.lower import GAP_MARGIN, LIMIT_SLACK, LONG, named_long_parts, turn_gaps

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


@st.composite
def branching_programs(draw):
    """A random step list in the closed forms' shape: levels of Lets over the inputs and the names
    before them, a guard now and then, a flag and a conditional on it (one arm's inputs used nowhere
    else, sometimes), each level ending in a two-option branch; an Emit at the end."""
    from ikgen.plan import Branch, Emit, Guard, Let

    inputs = list(sp.symbols("x0:3", real=True))
    names, steps, count = list(inputs), [], iter(range(1000))

    def fresh(prefix="v"):
        return sp.Symbol(f"{prefix}{next(count)}", real=True)

    def expression():
        picked = draw(st.lists(st.sampled_from(names), min_size=1, max_size=3))
        weights = draw(st.lists(st.integers(-3, 3), min_size=len(picked), max_size=len(picked)))
        return sum(w * p for w, p in zip(weights, picked, strict=True)) + draw(st.integers(-2, 2))

    for _ in range(draw(st.integers(1, 3))):
        for _ in range(draw(st.integers(0, 4))):
            name = fresh()
            steps.append(Let(name, expression()))
            names.append(name)
        if draw(st.booleans()):
            steps.append(Guard(expression() <= 0))
        if draw(st.booleans()):
            flag, arm, value = fresh("f"), fresh("a"), fresh("p")
            steps.append(Let(flag, expression() <= 0))
            for _ in range(draw(st.integers(0, 3))):
                name = fresh("u")  # what the arm's value is made of, or not
                steps.append(Let(name, expression()))
                names.append(name)
            steps.append(Let(arm, expression()))
            names.append(arm)
            steps.append(Let(value, sp.Piecewise((arm, flag), (expression(), True))))
            names.append(value)
        branch = fresh("b")
        steps.append(Branch(branch, [expression(), expression()]))
        names.append(branch)
    steps.append(Emit())
    lets = [s.name for s in steps if isinstance(s, Let)]
    outputs = draw(st.sets(st.sampled_from(lets))) if lets else set()  # what a candidate gives
    return steps, inputs, names, outputs


@settings(max_examples=60, deadline=None, derandomize=True)
@given(branching_programs(), st.lists(st.integers(-3, 3), min_size=3, max_size=3))
def test_hoisted_and_lazy_steps_give_the_same_values_and_run_no_more_often(program, point):
    """A Let moved out of the branches it does not read (``hoist_invariants``) and the Lets only one
    arm of a conditional reads, run only where its flag holds (``lazy_arms``): every candidate keeps
    the values it had (the reference interpreter ``run_steps``), and no Let runs more often."""
    from ikgen import plan as plan_module
    from ikgen.plan import Let, When, hoist_invariants, lazy_arms, run_steps

    steps, inputs, names, outputs = program
    env = dict(zip(inputs, point, strict=True))
    moved = hoist_invariants(lazy_arms(steps, outputs))
    lets = {s.name for s in steps if isinstance(s, Let)}
    assert lets <= {s.name for s in moved if isinstance(s, Let)} | {
        inner.name for s in moved if isinstance(s, When) for inner in s.steps
    }
    for block in (s for s in moved if isinstance(s, When)):  # the conditional reads the block's value
        (value,) = block.exported
        assert value in {inner.name for inner in block.steps}

    def runs(program_steps):
        counted, value = {}, plan_module._value

        def counting(expr, at):
            counted[expr] = counted.get(expr, 0) + 1
            return value(expr, at)

        plan_module._value = counting
        try:
            return list(run_steps(program_steps, env)), counted
        finally:
            plan_module._value = value

    (before, before_runs), (after, after_runs) = runs(steps), runs(moved)
    assert len(after) == len(before)
    lazy = {inner.name for s in moved if isinstance(s, When) for inner in s.steps}
    assert lazy or not any(isinstance(s, When) for s in moved)
    assert not lazy & outputs  # what a candidate gives is computed on every path
    kept = [n for n in names if n not in inputs and n not in lazy]  # a lazy value may be left out
    for got, want in zip(after, before, strict=True):
        assert [got.get(n) for n in kept] == [want.get(n) for n in kept]
    conditions = {s.cond for s in moved if isinstance(s, When)}  # a block's test reads its flag
    for expr, count in after_runs.items():
        assert expr in conditions or count <= before_runs.get(expr, 0), expr


def test_a_lazy_block_leaves_nothing_outside_it_that_reads_inside_it():
    """A conditional whose arm repeats a subexpression of a lazy value (a review's case): the arm is
    computed inside the block, so the sharing of subexpressions takes nothing out of it, and after
    the block only its one exported value is read, by the conditional; a candidate's outputs stay
    outside it."""
    from ikgen.codegen.lower import lower_steps
    from ikgen.plan import Emit, Let

    x, y, c, g, u, p = sp.symbols("x y c g u p", real=True)
    t = u + 1
    steps = [
        Let(c, x <= 0),
        Let(g, x < -1),  # read by the arm and given by the candidate (a flag): never lazy
        Let(u, sp.sqrt(x**2 + 3)),
        Let(
            p, sp.Piecewise((sp.sqrt(t) + sp.atan2(t, y) + sp.Piecewise((1.0, g), (2.0, True)), c), (y, True))
        ),
        Emit(),
    ]
    lines = lower_steps(steps, PRINT, outputs={p, g})
    kinds = [ln.kind for ln in lines]
    assert "when" in kinds and "end" in kinds
    first, end = kinds.index("when"), kinds.index("end")
    inside = {ln.name for ln in lines[first + 1 : end]}
    (exported,) = [name for name, _ in lines[first].companions]
    assert "g" not in inside and "u" in inside and exported in inside
    for ln in lines[end + 1 :]:
        assert not (ln.reads & inside) - {exported}, ln


def test_the_c_rendering_reuses_the_python_renderings_common_subexpressions():
    """The cse pass is language-neutral: after the Python module, the C files of the same plan run
    fewer passes of their own (none on a UR5: every program is one the Python module lowers too), and
    print the same bytes as a C rendering that ran them all."""
    from support import ROOT

    from ikgen.backends import BACKENDS
    from ikgen.codegen import lower
    from ikgen.derive import derive
    from ikgen.spec import load_spec

    plan = derive(load_spec(ROOT / "specs" / "ur5.yaml"))
    lower._cse_results.clear()
    alone = BACKENDS["c"].render(plan)
    passes_alone = len(lower._cse_results)
    lower._cse_results.clear()
    BACKENDS["python"].render(plan)
    passes_python = len(lower._cse_results)
    after_python = BACKENDS["c"].render(plan)
    assert passes_alone > 0 and len(lower._cse_results) - passes_python < passes_alone
    assert after_python == alone


@settings(max_examples=400, deadline=None, derandomize=True)
@given(
    lo=st.floats(-3.0 * math.pi, 3.0 * math.pi),
    span=st.floats(0.0, 7.0),
    v=st.floats(-10.0, 10.0),
    revolute=st.booleans(),
    at=st.sampled_from([None, "low", "high"]),
)
def test_a_turn_gap_holds_the_values_no_turn_brings_inside_the_limits(lo, span, v, revolute, at):
    """turn_gaps: a wrapped value (a slide's as it is) lies in its joint's gap exactly where no 2π turn
    of it lies inside the limits and their slack; within the gap's margin of an end it may lie outside
    the gap, never the other way round (a value a turn takes in is never rejected: `at` puts it on an
    end of the slack, where rounding the turn would put a gap without its margin)."""
    hi = lo + span
    if at is not None:
        v = lo - LIMIT_SLACK if at == "low" else hi + LIMIT_SLACK
    if revolute:
        v = math.remainder(v, 2.0 * math.pi)
    plan = SimpleNamespace(joint_kinds=["revolute" if revolute else "prismatic"], limits=[(lo, hi)])
    in_gap = any(g.low < v < g.high if g.between else (v < g.low or v > g.high) for g in turn_gaps(plan))
    turns = range(-3, 4) if revolute else (0,)
    values = [v + 2.0 * math.pi * k for k in turns]
    inside = any(lo - LIMIT_SLACK <= x <= hi + LIMIT_SLACK for x in values)
    ends = (lo - LIMIT_SLACK, hi + LIMIT_SLACK)
    near_an_end = any(abs(x - end) <= 2 * GAP_MARGIN for x in values for end in ends)
    assert not (in_gap and (inside or at is not None))
    assert in_gap or inside or near_an_end
