"""Language-neutral lowering of a plan: common subexpressions shared, then printed by a printer.

Sharing works per *segment*, the run of steps between two branches: a temporary may only use names
defined before the step that first needs it, so each temporary is placed right before that step
(it is a subexpression of the step, hence uses only names the step may use).
"""

from __future__ import annotations

import functools
import math
from collections import OrderedDict
from collections.abc import Callable
from dataclasses import dataclass, field

import sympy as sp

from ..plan import (
    APPROXIMATE_ROOTS,
    Branch,
    Emit,
    Guard,
    Let,
    Roots,
    Step,
    When,
    fold_guards,
    hoist_invariants,
    is_boolean,
    lazy_arms,
    prune,
    share_trig,
)
from .encode import identifier


@dataclass
class Line:
    """One rendered step: kind in {let, set, guard, branch, roots, emit, when, end}, at nesting depth
    ``depth``. A ``when`` line opens a block of lines run where its ``expr`` holds, up to its ``end``;
    the block's ``set`` lines give the names its ``companions`` declare before it, (name, [type]).

    A ``roots`` line calls the runtime root finder ``name`` on ``args`` into the names ``options``.
    """

    kind: str
    depth: int
    name: str = ""
    expr: str = ""
    options: list[str] = field(default_factory=list)
    index: int = 0  # a unique number per branch (loop variable names in C)
    companions: list[tuple[str, list[str]]] = field(default_factory=list)  # (name, value per option)
    args: list[str] = field(default_factory=list)
    fails: str = ""  # a guard ~flag: the flag, printed (the guard fails where it holds)
    reads: frozenset[str] = frozenset()  # the names its expressions read (def-use from the IR)
    table: str = ""  # a roots line: the constant holding the robot's numbers the finder reads
    code: str = ""  # an emit line: its branch code, Σ b_i·stride_i over the branches around it

    @property
    def option_rows(self) -> list[list[str]]:
        """Per option: the option and its companions' values, in the order of ``companions``."""
        return [[o, *(values[i] for _, values in self.companions)] for i, o in enumerate(self.options)]

    is_bool: bool = False


def indexed(expr: sp.Basic, symbols: list[sp.Symbol], array: str) -> sp.Basic:
    """expr with each symbol replaced by ``array[k]`` (for checks written against a flat array)."""
    return sp.sympify(expr).xreplace({s: sp.Symbol(f"{array}[{k}]") for k, s in enumerate(symbols)})


LIMIT_SLACK = 1e-9  # a value this far past a limit is clamped onto it (the solvers' _LIMIT_SLACK)
GAP_MARGIN = 1e-10  # each gap narrowed by this: rounding never makes it reject a value a turn takes in


@dataclass(frozen=True)
class TurnGap:
    """The wrapped values (revolute: in [−π, π]) of joint ``joint`` outside its limits and their slack
    at every 2π turn: ``low < v < high`` (``between``), or ``v < low or v > high`` (the limits' span
    narrower than a turn, inside [−π, π], or a slide's)."""

    joint: int
    between: bool
    low: float
    high: float


def turn_gaps(plan) -> list[TurnGap]:
    """The gaps of the limited joints: a candidate with a value in one is rejected before its fk.

    A revolute joint limited to [lo, hi] (slack s, margin m) takes v + 2πk for some k iff v lies on
    the arc [a, a + (hi − lo) + 2(s + m)], a = (lo − s − m) mod 2π in [−π, π]; the gap is the rest of
    the circle. A span of a turn or more has none."""
    gaps = []
    for joint, (kind, lim) in enumerate(zip(plan.joint_kinds, plan.limits, strict=True)):
        if lim is None:
            continue
        lo, hi = float(lim[0]) - LIMIT_SLACK - GAP_MARGIN, float(lim[1]) + LIMIT_SLACK + GAP_MARGIN
        if kind != "revolute":
            gaps.append(TurnGap(joint, False, lo, hi))
        elif hi - lo < 2.0 * math.pi:
            start = math.remainder(lo, 2.0 * math.pi)
            end = start + (hi - lo)
            gaps.append(
                TurnGap(joint, False, start, end)
                if end <= math.pi
                else TurnGap(joint, True, end - 2.0 * math.pi, start)
            )
    return gaps


def turnable_joints(plan) -> list[int]:
    """The revolute joints whose wrapped value (in [−π, π]) may lie inside the limits only at another
    turn: limits past ±π on one side only (past both, every wrapped value is inside as it is)."""
    return [
        joint
        for joint, (kind, lim) in enumerate(zip(plan.joint_kinds, plan.limits, strict=True))
        if kind == "revolute" and lim is not None and (float(lim[0]) < -math.pi) != (float(lim[1]) > math.pi)
    ]


def shared_context(plan) -> dict:
    """Template values that do not depend on the language: numbers printed to round-trip, names, flags."""
    return {
        "plan": plan,
        "module": f"{identifier(plan.name)}_ik",  # a file name and C symbol prefix: checked, not escaped
        "joints": [str(q) for q in plan.joints],
        "inputs": [str(s) for s in plan.inputs],
        "fk_symbols": [str(s) for s in plan.kinematics.fk_symbols],
        "sine_names": [f"sin_{q}" for q in plan.joints],
        "cosine_names": [f"cos_{q}" for q in plan.joints],
        "limits": [
            None if lim is None else (repr(float(lim[0])), repr(float(lim[1]))) for lim in plan.limits
        ],
        "free_values": [repr(float(v)) for v in plan.free_values],
        "limit_slack": repr(LIMIT_SLACK),
        "turn_gaps": turn_gaps(plan),
        "turnable_joints": turnable_joints(plan),
        # numeric: joints held by an equation (one of two that only move together): free in every result
        "held_joints": sorted(j for j, f in plan.free_flags.items() if f is sp.true),
        "held_mask": sum(1 << j for j, f in plan.free_flags.items() if f is sp.true),
        "free_joint_mask": sum(1 << j for j in plan.free_joints),  # a redundant arm's free joints' bits
        "accept_position": repr(plan.runtime.accept_position),
        "accept_rotation": repr(plan.runtime.accept_rotation),
        "accept_singular": repr(float(plan.runtime.accept_singular)),
        # a root finder's tangency (a critical point where f nearly vanishes) counts as a root within
        # the coefficients' rounding, or on a snapped model within its error
        "tangency": repr(max(1e-9, float(plan.runtime.tangent_band))),
        "polish_position": repr(plan.runtime.polish_position),
        "polish_rotation": repr(plan.runtime.polish_rotation),
        "reads_rotation": plan.runtime.reads_rotation,
        "targets": len(plan.target_frames),
        "target_frames": [
            f"({link}, ({', '.join(repr(float(v)) for v in l)}))" for link, l in plan.target_frames
        ],
        # where the acceptance test needs every step of the fk walk (a transform task: it only skips a
        # few output entries), it calls the walk itself instead of a copy of it
        "check_is_fk": list(plan.kinematics.check_steps) == list(plan.kinematics.fk_steps),
        # pose value k of target t (r11..r33, px, py, pz) is fk entry value_entries[12 t + k] (the fk
        # entries are each target's top 3x4, row-major)
        "value_entries": [
            12 * t + (4 * (k // 3) + k % 3 if k < 9 else 4 * (k - 9) + 3)
            for t in range(len(plan.target_frames))
            for k in range(12)
        ],
        # an SRS arm's arm-angle geometry: {name: a tuple of floats, or of such tuples}
        "arm_angle": None if plan.runtime.arm_angle is None else plan.runtime.arm_angle.as_dict(),
        "root_finders": sorted({s.kind for s in plan.steps if isinstance(s, Roots)}),
        # roots by an eigenvalue solver: each candidate is an approximation the polish finishes (from
        # farther off), and two may finish at one solution
        "approximate": any(isinstance(s, Roots) and s.kind in APPROXIMATE_ROOTS for s in plan.steps),
        # (name, numbers) of each root finder's table of robot numbers, a constant of the solver
        "root_tables": [
            (root_table_name(s), [repr(float(v)) for v in s.table])
            for s in plan.steps
            if isinstance(s, Roots) and s.table
        ],
        "numeric": plan.method == "numeric",
        # a closed form derived on a snapped model recovers candidates next to folds and families
        "recovers": plan.method != "numeric" and plan.runtime.accept_singular > 1.0,
        # ... and its branches come in pairs (an even product of branch counts)
        "pairs": plan.method != "numeric"
        and plan.runtime.accept_singular > 1.0
        and plan.max_solutions % 2 == 0,
    }


def root_table_name(step: Roots) -> str:
    """The name of a root finder's table: after its first root, unique in the plan."""
    return f"table_{step.names[0]}"


def solver_outputs(plan, singular: sp.Basic, free: list[sp.Basic]) -> set[sp.Symbol]:
    """The names a candidate gives: the joints, and what its singular and free flags read."""
    return set(plan.joints).union(*(sp.sympify(f).free_symbols for f in [singular, *free]))


def solver_steps(plan) -> tuple[list[Step], sp.Basic, list[sp.Basic]]:
    """The IK steps cut to what the solver's outputs read, the singular flag, and each joint's free flag.

    Flags fold (a joint free on every path makes "singular" true; a flag a guard has settled is a
    constant past it, ``fold_guards``): a step only a folded-away flag read is dead, and no dead step
    reaches the printed code.
    """
    free = [plan.free_flags.get(i, sp.false) for i in range(plan.dof)]
    singular = sp.Or(*plan.singular_flags, *[f for f in free if f is not sp.false])
    steps, (singular, *free) = fold_guards(plan.steps, [singular, *free])
    return prune(steps, solver_outputs(plan, singular, free)), singular, free


def lower_steps(
    steps: list[Step],
    printer: Callable[[sp.Basic], str],
    temp_prefix: str = "t",
    outputs: set[sp.Symbol] | None = None,
) -> list[Line]:
    """The steps as lines, each value out of the branches it does not read (``hoist_invariants``);
    with ``outputs`` (the names read after the steps, a candidate's joints and flags) also the values
    only one arm of a conditional reads run where it is taken (``lazy_arms``)."""
    printer = _remembered(printer)
    steps = share_trig(steps)
    if outputs is not None:
        steps = lazy_arms(steps, outputs)
    steps = hoist_invariants(steps)
    booleans: set[str] = set()
    lines: list[Line] = []
    temps = Temporaries(temp_prefix)
    depth = 0
    segment: list[Step] = []
    branch_count = 0
    around: list[tuple[int, int]] = []  # (index, options) of the branches the next line is inside

    def flush(assigned: frozenset[str] = frozenset()) -> None:
        """Lines of the segment's steps, common subexpressions shared; a Let named in ``assigned``
        sets a name declared before its block (a ``When``'s exported value)."""
        if not segment:
            return
        per_step = [_expressions(s) for s in segment]
        flat = [e for exprs in per_step for e in exprs]
        replacements, flat_reduced = shared_subexpressions(flat, temps)
        replacements, flat_reduced = named_long_parts(replacements, flat_reduced, printer, temps)
        reduced, k = [], 0
        for exprs in per_step:
            reduced.append(flat_reduced[k : k + len(exprs)])
            k += len(exprs)
        pending = dict(replacements)
        position = {sym: k for k, (sym, _) in enumerate(replacements)}
        emitted: set[sp.Symbol] = set()

        def need(expr: sp.Basic) -> None:
            """Emit the temporaries ``expr`` reads, each after those it reads, in the order cse made them."""
            for sym in sorted((s for s in expr.free_symbols if s in position), key=position.__getitem__):
                if sym not in emitted:
                    need(pending[sym])
                    lines.append(
                        Line(
                            "let",
                            depth,
                            str(sym),
                            printer(pending[sym]),
                            is_bool=_is_bool(pending[sym], booleans),
                            reads=names_read(pending[sym]),
                        )
                    )
                    emitted.add(sym)

        for step, exprs in zip(segment, reduced, strict=True):
            for expr in exprs:
                need(expr)
            if isinstance(step, Roots):
                names = [str(n) for n in step.names]
                args = [printer(e) for e in exprs]
                table = root_table_name(step) if step.table else ""
                lines.append(
                    Line(
                        "roots",
                        depth,
                        step.kind,
                        options=names,
                        args=args,
                        reads=names_read(*exprs),
                        table=table,
                    )
                )
                continue
            expr = exprs[0]
            if isinstance(step, Let):
                flag = _is_bool(expr, booleans)
                if flag:
                    booleans.add(str(step.name))
                name = str(step.name)
                kind = "set" if name in assigned else "let"
                lines.append(Line(kind, depth, name, printer(expr), is_bool=flag, reads=names_read(expr)))
            else:
                fails = printer(expr.args[0]) if isinstance(expr, sp.Not) and expr.args[0].is_Symbol else ""
                lines.append(Line("guard", depth, expr=printer(expr), reads=names_read(expr), fails=fails))
        segment.clear()

    for step in steps:
        if isinstance(step, (Let, Guard, Roots)):
            segment.append(step)
        elif isinstance(step, Branch):
            flush()
            companions = [(str(n), [printer(v) for v in values]) for n, values in step.companions]
            options = [printer(o) for o in step.options]
            lines.append(
                Line(
                    "branch",
                    depth,
                    str(step.name),
                    options=options,
                    index=branch_count,
                    companions=companions,
                    reads=names_read(*step.options, *(v for _, values in step.companions for v in values)),
                )
            )
            around.append((branch_count, len(options)))
            branch_count += 1
            depth += 1
        elif isinstance(step, When):
            flush()
            exported = {str(n) for n in step.exported}
            opened = Line("when", depth, expr=printer(step.cond), reads=names_read(step.cond))
            lines.append(opened)
            first, depth = len(lines), depth + 1
            segment.extend(step.steps)
            flush(frozenset(exported))
            depth -= 1
            # the exported names, declared before the block (C), with their types
            opened.companions = [
                (ln.name, ["int" if ln.is_bool else "double"]) for ln in lines[first:] if ln.kind == "set"
            ]
            lines.append(Line("end", depth))
        elif isinstance(step, Emit):
            flush()
            lines.append(Line("emit", depth, code=branch_code(around)))
    flush()
    return lines


def branch_table(lines: list[Line], steps: list[Step], plan) -> list[tuple[str, int, int]]:
    """(name, options, stride) of each branch line, in the order they nest (see ``branch_code``).
    The name is the joint's (the spec's name) where the branch's symbol is a joint or the one value
    a joint is set from (q = −qr of a reversed chain, say), else the symbol's."""
    named = {str(q): name for q, name in zip(plan.joints, plan.joint_names, strict=True)}
    for step in steps:
        if isinstance(step, Let) and str(step.name) in named and len(step.expr.free_symbols) == 1:
            (symbol,) = step.expr.free_symbols
            named.setdefault(str(symbol), named[str(step.name)])
    out, stride = [], 1
    for line in lines:
        if line.kind == "branch":
            out.append((named.get(line.name, line.name), len(line.options), stride))
            stride *= len(line.options)
    return out


def branch_code(around: list[tuple[int, int]]) -> str:
    """The mixed-radix number of a candidate's branch, printed over the loop variables b<index>:
    b_0 + n_0·(b_1 + n_1·(…)) written as b_0 + n_0·b_1 + n_0·n_1·b_2 + …, with n_i the options of the
    i-th branch around it (0 with none)."""
    terms, stride = [], 1
    for index, options in around:
        terms.append(f"b{index}" if stride == 1 else f"{stride} * b{index}")
        stride *= options
    return " + ".join(terms) or "0"


def lower_outputs(
    exprs: list[sp.Basic], printer: Callable[[sp.Basic], str], temp_prefix: str
) -> tuple[list[Line], list[str], frozenset[str]]:
    """A list of output expressions with their common subexpressions shared: the temporaries as let
    lines (depth 0, in order), each output printed over them, and the names the outputs read."""
    printer = _remembered(printer)
    temps = Temporaries(temp_prefix)
    replacements, reduced = shared_subexpressions(list(exprs), temps)
    replacements, reduced = named_long_parts(replacements, reduced, printer, temps)
    lines = [Line("let", 0, str(sym), printer(value), reads=names_read(value)) for sym, value in replacements]
    return lines, [printer(e) for e in reduced], names_read(*reduced)


class Temporaries:
    """The temporaries t0, t1, … of one lowering (as sympy's numbered_symbols), counting those drawn."""

    def __init__(self, prefix: str) -> None:
        self.prefix, self.drawn = prefix, 0

    def __iter__(self) -> Temporaries:
        return self

    def __next__(self) -> sp.Symbol:
        self.drawn += 1
        return sp.Symbol(f"{self.prefix}{self.drawn - 1}")


CSE_KEPT = 64  # common-subexpression passes remembered: a plan's Python and C renderings, one after the other
_cse_results: OrderedDict[tuple, tuple] = OrderedDict()


def shared_subexpressions(
    exprs: list[sp.Basic], temps: Temporaries
) -> tuple[list[tuple[sp.Symbol, sp.Basic]], list[sp.Basic]]:
    """sympy's cse of ``exprs`` with temporaries from ``temps``, remembered for the last CSE_KEPT
    passes: the Python and the C printer lower the same steps, and the pass is language-neutral (a
    quarter of a build's time in a profile). The key holds the first temporary's number, so a hit
    names its temporaries as the pass itself would."""
    key = (temps.prefix, temps.drawn, tuple(exprs))
    if key in _cse_results:
        _cse_results.move_to_end(key)
        replacements, reduced, drawn = _cse_results[key]
        temps.drawn += drawn
        return list(replacements), list(reduced)
    start = temps.drawn
    replacements, reduced = sp.cse(exprs, symbols=temps, optimizations=None)
    _cse_results[key] = (tuple(replacements), tuple(reduced), temps.drawn - start)
    while len(_cse_results) > CSE_KEPT:
        _cse_results.popitem(last=False)
    return replacements, reduced


def _remembered(printer: Callable[[sp.Basic], str]) -> Callable[[sp.Basic], str]:
    """``printer`` printing each expression once: cutting long parts measures what is printed again
    (sympy's printers are pure, and a Float never equals an Integer of the same value)."""
    return functools.cache(printer)


LONG = 150  # characters: a sum or product printed longer than this is cut into named parts
PART = 100  # ... of about this many characters
SHORT = 20  # ... a part this short keeps its place


def named_long_parts(
    replacements: list[tuple[sp.Symbol, sp.Basic]],
    exprs: list[sp.Basic],
    printer: Callable[[sp.Basic], str],
    temps,
) -> tuple[list[tuple[sp.Symbol, sp.Basic]], list[sp.Basic]]:
    """The temporaries and expressions of a common-subexpression pass with every long sum or product
    cut into parts named by new temporaries (from ``temps``), so that no printed line is a wall of
    numbers (a robot mounted at a compound angle carries long constants into every term). Each part
    is named before what reads it. Only what is evaluated anyway is cut: sums, products, powers (a
    root's or a quotient's argument is evaluated wherever the root is) and comparisons, and the
    operands of a logical and/or only where they are plain polynomials (which cannot fail, so
    evaluating the one an or skips is harmless); never the inside of a conditional."""
    out: list[tuple[sp.Symbol, sp.Basic]] = []

    def name(part: sp.Basic) -> sp.Symbol:
        symbol = next(temps)
        out.append((symbol, part))
        return symbol

    def shortened(expr: sp.Basic, limit: int) -> sp.Basic:
        logical = isinstance(expr, (sp.And, sp.Or, sp.Not))
        if not (isinstance(expr, _ARITHMETIC) or (logical and _plain(expr))) or len(printer(expr)) <= limit:
            return expr
        args = [shortened(a, PART) for a in expr.args]
        if isinstance(expr, (sp.Add, sp.Mul)):  # consecutive terms (factors) in parts of PART characters
            groups: list[list[sp.Basic]] = [[]]
            bound = 0  # a sum's printed length is at most its terms' and 5 a term (sign, spaces, brackets)
            for a in args:
                bound += len(printer(a)) + 5
                # only a sum that may be long is built and printed (building each was quadratic)
                may_be_long = expr.is_Mul or bound > PART
                if groups[-1] and may_be_long and len(printer(expr.func(*groups[-1], a))) > PART:
                    groups.append([])
                    bound = len(printer(a)) + 5
                groups[-1].append(a)
            args = [expr.func(*g) for g in groups]
        if len(printer(expr.func(*args))) > limit:  # still long: each part but a name or a number named
            args = [a if a.is_Atom or len(printer(a)) <= SHORT else name(a) for a in args]
        return expr.func(*args)

    for symbol, value in replacements:
        out.append((symbol, shortened(value, LONG)))
    return out, [shortened(e, LONG) for e in exprs]


_ARITHMETIC = (sp.Add, sp.Mul, sp.Pow, sp.core.relational.Relational)


def _plain(expr: sp.Basic) -> bool:
    """A polynomial comparison or logic of them: symbols, numbers, sums, products, powers to
    positive whole exponents; evaluating it cannot fail (no division, root or call)."""
    if isinstance(expr, sp.Pow):
        return expr.exp.is_Integer and expr.exp > 0 and _plain(expr.base)
    if isinstance(expr, (sp.Symbol, sp.Number)):
        return True
    plain_nodes = (sp.Add, sp.Mul, sp.core.relational.Relational, sp.And, sp.Or, sp.Not)
    return isinstance(expr, plain_nodes) and all(_plain(a) for a in expr.args)


def names_read(*exprs: sp.Basic) -> frozenset[str]:
    """The names of the symbols the expressions read."""
    return frozenset(str(s) for e in exprs for s in sp.sympify(e).free_symbols)


def used(lines: list[Line], names: list[str], also: frozenset[str] = frozenset()) -> list[bool]:
    """Which of ``names`` the lines (or ``also``, what their outputs read) read: a C local nothing
    reads would be a warning."""
    read = also.union(*(ln.reads for ln in lines))
    return [n in read for n in names]


def _expressions(step: Step) -> list[sp.Basic]:
    if isinstance(step, Let):
        return [step.expr]
    if isinstance(step, Guard):
        return [step.cond]
    return list(step.args)


def _is_bool(expr: sp.Basic, names: set[str] | None = None) -> bool:
    """A boolean expression, or a plain symbol that names one (sympy's Symbol subclasses Boolean)."""
    if isinstance(expr, sp.Symbol):
        return str(expr) in (names or set())
    return is_boolean(expr)
