"""The solution plan: the intermediate representation between derivation and printing.

A derivation (``ikgen.families``) writes a plan; the printers (``ikgen.codegen``) and templates only
render it. The solver part of a plan is a flat list of four kinds of step, evaluated top to bottom:

* ``Let(name, expr)``      name := expr (a sympy expression in the pose inputs and earlier names);
* ``Guard(cond)``          the current branch survives only if cond holds (else: no solution here);
* ``Branch(name, opts)``   name takes each of the candidate expressions in turn; every later step
                           runs once per candidate (a nested loop in the generated code);
* ``Roots(names, kind, args)`` names := the real roots of a runtime root finder (``kind``, e.g.
                           ``trig_quadric``) applied to args, NaN where there are fewer roots;
* ``Emit()``               the joint values q1…qn, as defined on this path, are one candidate
                           (accepted only on the fk of the joint vector itself, at run time).

A revolute joint's sine and cosine are named ``sin_qk``/``cos_qk``. Subproblems define them
algebraically next to the angle where they can (atan2(y, x) has sine y/√(x² + y²)), so the solver
calls one atan2 per joint value and no sin or cos.

Alongside, a plan carries the forward kinematics (``fk``), the task residual used to accept
candidates, the per-branch flags (which booleans mean "singular" or "joint j is free") and a
human-readable derivation (``derivation``) for ``ikgen explain``.
"""

from __future__ import annotations

import contextlib
import itertools
import math
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field

import sympy as sp


@dataclass
class Let:
    name: sp.Symbol
    expr: sp.Basic


@dataclass
class Guard:
    cond: sp.Basic  # a sympy boolean; the branch dies where it is false


@dataclass
class Branch:
    name: sp.Symbol
    options: list[sp.Basic]
    # Values that go with each option, e.g. (sin_q1, [sin of option 1, sin of option 2]): a joint's
    # sine and cosine known algebraically, so later steps need no trigonometric call.
    companions: list[tuple[sp.Symbol, list[sp.Basic]]] = field(default_factory=list)


@dataclass
class Roots:
    """names := the real roots of the runtime root finder ``kind`` at ``args`` (NaN-padded)."""

    names: list[sp.Symbol]
    kind: str  # one of ROOT_FINDERS
    args: list[sp.Basic]
    table: tuple[float, ...] = ()  # the robot's numbers the finder reads (printed once, as a constant)


# Root finders in the generated runtime: name -> (number of arguments, number of roots).
ROOT_FINDERS = {"trig_quadric": (6, 4), "general_6r": (126, 72)}
# finders whose roots are approximations (polished from farther off; two may finish at one solution)
APPROXIMATE_ROOTS = ("general_6r",)


class is_finite(sp.logic.boolalg.BooleanFunction):  # noqa: N801 - printed as math.isfinite / isfinite
    """True where x is a number (a root finder pads missing roots with NaN)."""

    @classmethod
    def eval(cls, x):
        if x.is_Number:
            return sp.true if x.is_finite and x == x else sp.false
        if x is sp.nan:
            return sp.false
        return None


@dataclass
class Emit:
    """One candidate: the joint values as defined on this path."""


@dataclass
class When:
    """steps (Lets only) run only where the boolean ``cond`` holds: the values one arm of a later
    ``Piecewise((a, cond), (b, True))`` reads and nothing else does (``lazy_arms``); ``exported`` is
    the one name of them that Piecewise reads (the arm's value). Made by lowering, never by a
    derivation."""

    cond: sp.Symbol
    steps: list[Let]
    exported: list[sp.Symbol]


Step = Let | Guard | Branch | Roots | Emit | When


@dataclass
class ExplainStep:
    """One step of the derivation as a human reads it: a title and equations (sympy Eq)."""

    title: str
    equations: list[sp.Basic] = field(default_factory=list)
    note: str = ""


@dataclass
class KinematicsProgram:
    """The kinematics a solver runs on the true model: fk, the task Jacobian with fk, the residual and
    the Newton error, each as steps (lowered with shared subexpressions) and outputs."""

    fk_steps: list[Let]  # in terms of joints
    fk_outputs: list[sp.Basic]  # 12 entries a target frame: rotation rows then position (row-major 3×4)
    fk_symbols: list[sp.Symbol]  # names of the fk outputs, used by the residuals
    check_steps: list[Let]  # only the fk entries the acceptance test reads (check_outputs; others 0)
    check_outputs: list[sp.Basic]
    fkj_steps: list[Let]  # fk and the task Jacobian together (the polishing step needs both)
    fkj_outputs: list[sp.Symbol]  # the fk entries as fkj_steps name them
    jacobian_outputs: list[list[sp.Basic]]  # the task Jacobian (rows of newton_error) × n, in fkj names
    newton_error: list[sp.Basic]  # task error (target − current) in the same rows, in pose and fk symbols
    residual_position: list[sp.Basic]  # in terms of inputs and fk outputs symbols
    residual_rotation: list[sp.Basic]


@dataclass
class RuntimeConfig:
    """How the runtime judges and finishes candidates, and what its pose reader checks."""

    accept_position: float  # metres: a candidate whose task residual is larger is dropped
    accept_rotation: float  # largest |entry| of the rotation residual (about radians)
    polish_position: float  # metres: a candidate above this gets Gauss-Newton steps on the exact fk
    polish_rotation: float
    # a candidate the closed form flags singular may stay above accept_* by the snap of a snapped model
    # (polishing cannot remove an error along a direction the singular Jacobian does not see)
    accept_singular: float = 1.0  # factor on accept_* for flagged candidates (1: none)
    # relative size under which two branches meet (a discriminant, a root finder's tangency): the
    # rounding on an exact model, about the model's error on a snapped one
    tangent_band: float = 1e-14
    # (joint, side, axis, point) of each revolute end joint whose turn moves every target pose rigidly:
    # joint 1 on the left ("base": axis and point in the base frame), the last joint on the right
    # ("tool": in the task frame at q = 0, a single full-pose target on the tool). A snapped model's
    # failed family is scanned along them.
    end_turns: list[tuple[int, str, tuple[float, ...], tuple[float, ...]]] = field(default_factory=list)
    reads_rotation: bool = True  # the pose reader checks (and re-orthonormalises) the rotation blocks
    # (b·u_t, c·u_t) in the inputs for each angle measured in a plane: the reader rejects a target
    # whose measured direction is (nearly) along the angle's axis
    heading_checks: list[tuple[sp.Basic, sp.Basic]] = field(default_factory=list)
    # an SRS redundant arm's geometry for the arm angle's runtime (families.arm_angle), else None
    arm_angle: object | None = None


@dataclass
class SolutionPlan:
    """Everything a printer needs to emit a standalone solver: the IK program (the steps, the flags,
    the branch count), the kinematics program and the runtime configuration."""

    name: str
    pattern: str  # the decomposition chosen, e.g. "wrist-centre split: 3R (axes 2 ∥ 3) + spherical wrist"
    joint_names: list[str]
    joint_kinds: list[str]
    limits: list[tuple[float, float] | None]
    task: str
    spec_source: str
    spec_hash: str
    inputs: list[sp.Symbol]  # pose entries the solver reads (r11…r33, px, py, pz)
    joints: list[sp.Symbol]  # q1…qn
    steps: list[Step]
    singular_flags: list[sp.Symbol]  # booleans: any of them true on a path -> singular
    free_flags: dict[int, sp.Symbol]  # joint index -> boolean: joint is free on this path
    free_values: list[float]  # representative value of each joint when it is free
    max_solutions: int  # upper bound on the number of candidates (product of branch counts)
    kinematics: KinematicsProgram
    runtime: RuntimeConfig
    derivation: list[ExplainStep] = field(default_factory=list)
    ikgen_version: str = ""
    # "closed form", or "numeric": no steps, the runtime's damped Newton with restarts finds one
    # solution at a time (status 'numeric'), from `seed` or mid-range, then pseudo-random starts
    method: str = "closed form"
    restarts: int = 0  # numeric: the default budget of starts
    # numeric, on a chain whose generic rank r is below min(n, m) with nothing merged: every solution
    # lies on a family of dimension n − r (the Jacobian's null space there names the joints it moves)
    family_dimension: int = 0
    target_frames: list[tuple[int, tuple[float, float, float]]] = field(
        default_factory=lambda: [(-1, (0.0, 0.0, 0.0))]
    )
    constraints: tuple = ()  # the task's constraints (ikgen.tasks.Constraint), for a printer that maps them
    # a redundant arm's free joints: their values are inputs after the pose entries (inputs[-k:])
    free_joints: list[int] = field(default_factory=list)

    @property
    def dof(self) -> int:
        return len(self.joints)


def trig_names(joint: sp.Symbol) -> tuple[sp.Symbol, sp.Symbol]:
    """The names of a joint's sine and cosine: sin_qk, cos_qk."""
    return sp.Symbol(f"sin_{joint}", real=True), sp.Symbol(f"cos_{joint}", real=True)


def equation(name: str, value: sp.Basic) -> sp.Basic:
    """``name = value`` for ``explain``, unevaluated, for a scalar or a vector value."""
    if isinstance(value, sp.MatrixBase):
        return sp.Eq(sp.MatrixSymbol(name, *value.shape), value, evaluate=False)
    return sp.Eq(sp.Symbol(name), value, evaluate=False)


def ratio(num: sp.Basic, den: sp.Basic) -> sp.Basic:
    """num/den kept as a fraction for display (sympy would distribute 1/den over a sum)."""
    return sp.Mul(num, sp.Pow(den, -1, evaluate=False), evaluate=False)


class PlanBuilder:
    """Accumulates steps and explanation while a family derives a solver.

    Subproblem functions call ``let``/``guard``/``branch`` to emit steps; names are made unique
    here, so two subproblems may both ask for a name like ``a``.
    """

    def __init__(self, tangent_tol: float = 1e-14, degenerate_tol: float = 1e-12) -> None:
        # relative sizes under which a discriminant counts as zero and a vector as on an axis (a free
        # joint): subproblems.TANGENT_TOL and DEGENERATE_TOL, or more when the derivation runs on a
        # snapped model, whose poses are off by about the snap
        self.tangent_tol = tangent_tol
        self.degenerate_tol = degenerate_tol
        self.steps: list[Step] = []
        self.derivation: list[ExplainStep] = []
        self.singular_flags: list[sp.Symbol] = []
        self.free_flags: dict[int, sp.Symbol] = {}
        self.branch_product = 1
        self._joints: dict[sp.Symbol, tuple[int, float]] = {}
        self.free_inputs: list[tuple[int, sp.Symbol]] = []  # (joint, its value's input) of a redundant arm
        self._used: set[str] = set()
        self._counter = itertools.count()

    def joint(self, q: sp.Symbol, index: int, free_value: float) -> None:
        """Register joint symbol ``q``: its index in the chain being derived and the value it takes in
        a family's representative (what a subproblem marks free, and at what)."""
        self._joints[q] = (index, free_value)

    def fresh_joint(self, stem: str, of: sp.Symbol) -> sp.Symbol:
        """A new name for a value of joint ``of`` (one branch's copy, before the joint is assigned),
        registered as that joint."""
        name = self.fresh(stem)
        self._joints[name] = self.joint_of(of)
        return name

    def joint_of(self, q: sp.Symbol) -> tuple[int, float]:
        """(index, free value) of a registered joint symbol."""
        if q not in self._joints:
            raise KeyError(f"{q} is not a registered joint of this derivation")
        return self._joints[q]

    def free_input(self, joint: int) -> sp.Symbol:
        """The input that holds joint ``joint``'s value (a redundant arm's free parameter, given to
        the closed form after the pose entries)."""
        symbol = self.fresh(f"free_{joint + 1}")
        self.free_inputs.append((joint, symbol))
        return symbol

    def mark_free(self, joint: int, flag: sp.Basic) -> None:
        """Joint ``joint`` (its index in the chain being derived) is free where ``flag`` holds, or where
        a flag marked before holds (two steps may each find it free)."""
        earlier = self.free_flags.get(joint)
        self.free_flags[joint] = flag if earlier is None else sp.Or(earlier, flag)

    @contextlib.contextmanager
    def renumbered(self, index_of: Callable[[int], int]) -> Iterator[PlanBuilder]:
        """A sub-derivation that numbers the joints its own way (the chain read from the tool, a chain
        without its merged joints, or without a free joint): the free flags it marks and the free
        inputs it adds are renumbered into this plan's on exit."""
        outer, self.free_flags = self.free_flags, {}
        before = len(self.free_inputs)
        try:
            yield self
        finally:
            inner, self.free_flags = self.free_flags, outer
            self.free_flags.update({index_of(i): f for i, f in inner.items()})
            added = [(index_of(j), symbol) for j, symbol in self.free_inputs[before:]]
            self.free_inputs[before:] = added

    def fresh(self, stem: str) -> sp.Symbol:
        """A new symbol named after ``stem``, unique within this plan."""
        name = stem
        while name in self._used:
            name = f"{stem}_{next(self._counter)}"
        self._used.add(name)
        return sp.Symbol(name, real=True)

    def reserve(self, *symbols: sp.Symbol) -> None:
        self._used.update(str(s) for s in symbols)

    def let(self, stem: str, expr: sp.Basic) -> sp.Basic:
        """Emit ``stem := expr`` and return the new symbol; constants are returned as they are."""
        expr = sp.sympify(expr)
        if expr.is_Number or expr.is_Symbol:
            return expr
        sym = self.fresh(stem)
        self.steps.append(Let(sym, expr))
        return sym

    def let_vector(self, stem: str, vec: sp.Matrix) -> sp.Matrix:
        return sp.Matrix([self.let(f"{stem}_{axis}", v) for axis, v in zip("xyz", vec, strict=True)])

    def let_matrix(self, stem: str, mat: sp.Matrix) -> sp.Matrix:
        return sp.Matrix(
            3, 3, [self.let(f"{stem}{i + 1}{j + 1}", mat[i, j]) for i in range(3) for j in range(3)]
        )

    def let_flag(self, stem: str, cond: sp.Basic) -> sp.Basic:
        """Emit a boolean; constant booleans are returned without a step."""
        if cond in (sp.true, sp.false):
            return cond
        sym = self.fresh(stem)
        self.steps.append(Let(sym, cond))
        return sym

    def guard(self, cond: sp.Basic) -> None:
        if cond is sp.true:
            return
        self.steps.append(Guard(cond))

    def branch(
        self,
        joint: sp.Symbol,
        options: list[sp.Basic],
        sines: list[sp.Basic] | None = None,
        cosines: list[sp.Basic] | None = None,
    ) -> None:
        """The joint (already a reserved symbol) takes each option in turn, with its sine and cosine."""
        companions = []
        if sines is not None and cosines is not None:
            s, c = trig_names(joint)
            companions = [(s, list(sines)), (c, list(cosines))]
        self.steps.append(Branch(joint, list(options), companions))
        self.branch_product *= len(options)

    def branch_together(self, joint: sp.Symbol, options: list[sp.Basic], companions: dict) -> None:
        """The joint takes each option in turn, and with it every name in ``companions``
        (name -> one value per option): several joints decided by one choice."""
        self.steps.append(Branch(joint, list(options), [(n, list(v)) for n, v in companions.items()]))
        self.branch_product *= len(options)

    def assign(
        self, joint: sp.Symbol, expr: sp.Basic, sine: sp.Basic | None = None, cosine: sp.Basic | None = None
    ) -> None:
        """The joint has one value on this path (with its sine and cosine, when known)."""
        self.steps.append(Let(joint, sp.sympify(expr)))
        if sine is not None and cosine is not None:
            s, c = trig_names(joint)
            self.steps.append(Let(s, sp.sympify(sine)))
            self.steps.append(Let(c, sp.sympify(cosine)))

    def explain(self, title: str, *equations: sp.Basic, note: str = "") -> None:
        self.derivation.append(ExplainStep(title, list(equations), note))


def prune(steps: list[Step], live: set[sp.Symbol]) -> list[Step]:
    """Drop the ``Let`` steps nothing needs (dead code), walking backwards from the outputs ``live``.

    A name sin_x or cos_x (a branch's companion, or a Let) stays when a later step reads it, by name or
    as the call sin(x) that lowering writes as that name (``share_trig``).
    """
    live = set(live)
    calls: set[sp.Basic] = set()  # sin(x) and cos(x) that later steps evaluate
    kept: list[Step] = []
    for step in reversed(steps):
        if isinstance(step, Let):
            if not _read(step.name, live, calls):
                continue
            live |= step.expr.free_symbols
            calls |= step.expr.atoms(sp.sin, sp.cos)
        elif isinstance(step, Guard):
            live |= step.cond.free_symbols
            calls |= step.cond.atoms(sp.sin, sp.cos)
        elif isinstance(step, Branch):
            companions = [(n, vs) for n, vs in step.companions if _read(n, live, calls)]
            step = Branch(step.name, step.options, companions)
            for option in step.options + [v for _, values in step.companions for v in values]:
                live |= option.free_symbols
                calls |= option.atoms(sp.sin, sp.cos)
        elif isinstance(step, Roots):
            if not live & set(step.names):
                continue
            for arg in step.args:
                live |= arg.free_symbols
                calls |= arg.atoms(sp.sin, sp.cos)
        kept.append(step)
    return kept[::-1]


def _read(name: sp.Symbol, live: set[sp.Symbol], calls: set[sp.Basic]) -> bool:
    """A companion ``name`` is read: by name, or (sin_x, cos_x) as the call sin(x), cos(x)."""
    if name in live:
        return True
    text = str(name)
    if text[:4] in ("sin_", "cos_"):
        base = sp.Symbol(text[4:], real=True)
        return (sp.sin(base) if text[:4] == "sin_" else sp.cos(base)) in calls
    return False


def ensure_trig(steps: list, q: list[sp.Symbol], names: list[tuple]) -> list:
    """Make sure every revolute joint's sin_qk/cos_qk is defined right after the joint is (by its
    subproblem, algebraically, or here with sin/cos calls)."""
    defined = {str(s.name) for s in steps if isinstance(s, Let)}
    defined |= {str(n) for s in steps if isinstance(s, Branch) for n, _ in s.companions}
    out = []
    for step in steps:
        out.append(step)
        name = getattr(step, "name", None)
        if name in q and not isinstance(step, Guard):
            sk, ck = names[q.index(name)]
            for sym, fn in ((sk, sp.sin), (ck, sp.cos)):
                if sym is not None and str(sym) not in defined:
                    out.append(Let(sym, fn(name)))
                    defined.add(str(sym))
    return out


def share_trig(steps: list[Step]) -> list[Step]:
    """Name sin q and cos q once, right after q is defined, for every q whose sine or cosine is used.

    A Branch with companions may already name them; later ``sin(q)``/``cos(q)`` become those names.
    """
    steps = list(steps)
    # every sin and cos call of the steps: a name none of them turns needs no scan of the later steps
    # (substitutions only remove calls, so the set stays a superset)
    calls = {c for s in steps for e in _step_expressions(s) for c in e.atoms(sp.sin, sp.cos)}
    out: list[Step] = []
    for k in range(len(steps)):
        step = steps[k]
        out.append(step)
        if isinstance(step, Let) and is_boolean(step.expr) or not isinstance(step, (Let, Branch)):
            continue
        rest = steps[k + 1 :]
        known = {n for n, _ in step.companions} if isinstance(step, Branch) else set()
        defined_here = [step.name, *known] if isinstance(step, Branch) else [step.name]
        table = {}
        for name in defined_here:
            for fn, trig_name in zip((sp.sin, sp.cos), trig_names(name), strict=True):
                call = fn(name)
                if call not in calls or not any(_mentions(s, call) for s in rest):
                    continue
                table[call] = trig_name
                if trig_name not in known and not any(
                    isinstance(s, Let) and s.name == trig_name for s in rest
                ):
                    out.append(Let(trig_name, call))
                    known.add(trig_name)
        if table:  # (a step that defines sin_q := sin(q) itself keeps its call)
            defines = {v: c for c, v in table.items()}
            steps[k + 1 :] = [
                s if isinstance(s, Let) and defines.get(s.name) == s.expr else _substitute(s, table)
                for s in rest
            ]
    return out


def hoist_invariants(steps: list[Step]) -> list[Step]:
    """Each ``Let`` moved out of the branches it does not depend on: a value that reads none of a
    branch's names is the same for every option, so it is computed once before the branch (on a UR
    arm the wrist's products of q1 were computed for both q5 options, twice each).

    A Let only moves over Lets and Roots that define nothing it reads, and over branches, never over
    a guard: a guard protects what follows it (a square root, a division) on the paths it kills, and
    a step past it runs on fewer paths, not more. Every option of a branch runs the steps up to its
    first guard, so the moved value is computed on no path that did not compute it before.
    """
    out = list(steps)
    read = {id(s): _step_symbols(s) for s in out}  # once a step: sympy recomputes free_symbols per call
    for p in range(len(out)):
        step = out[p]
        if not isinstance(step, Let):
            continue
        reads, target = read[id(step)], None
        for k in range(p - 1, -1, -1):
            other = out[k]
            if isinstance(other, (Guard, Emit, When)):
                break
            defined = [other.name] if isinstance(other, Let) else list(getattr(other, "names", []))
            if isinstance(other, Branch):
                defined = [other.name, *(n for n, _ in other.companions)]
            if reads.intersection(defined) or step.name in read[id(other)]:
                break
            if isinstance(other, Branch):
                target = k  # right before this branch
        if target is not None:
            out.insert(target, out.pop(p))
    return out


def lazy_arms(steps: list[Step], outputs: set[sp.Symbol]) -> list[Step]:
    """The Lets that only one arm of a ``Piecewise((a, c), (b, True))`` reads, run only where c holds
    (a ``When`` right before it): a UR arm's family value of q6, twenty lines with an arccosine,
    is read only where the wrist is singular, and was computed for every candidate.

    A Let moves into the block when the arm ``a`` reads it (or another Let of the block does) and no
    other step, nor the steps' ``outputs`` (the joints and flags a candidate gives), reads it; only
    Lets between c's definition and the Piecewise, with no branch between them, move (a later place
    runs on no more paths). Lets move later, past steps that do not read them. The arm itself is
    computed in the block (``x_when`` for the Let x), so that the Piecewise reads one name of it and
    nothing the sharing of subexpressions could take out of the conditional.
    """
    out, p = list(steps), len(steps)
    while p > 0:
        p -= 1
        step = out[p]
        if not (isinstance(step, Let) and isinstance(step.expr, sp.Piecewise) and len(step.expr.args) == 2):
            continue
        (arm, cond), (other, rest) = step.expr.args
        if not (isinstance(cond, sp.Symbol) and rest is sp.true):
            continue
        ends = (k for k in range(p) if isinstance(out[k], (Branch, When)) or _defines(out[k], cond))
        start = max(ends, default=-1)
        if start < 0 or not _defines(out[start], cond):
            continue  # c is defined in an outer loop (or not by a Let): a block there runs on more paths
        outside = set().union(*(_step_symbols(s) for s in out[p + 1 :]), outputs, other.free_symbols, {cond})
        lazy, inside = set(arm.free_symbols), []
        for k in range(p - 1, start, -1):
            candidate = out[k]
            if isinstance(candidate, Let) and candidate.name in lazy and candidate.name not in outside:
                lazy |= candidate.expr.free_symbols
                inside.append(k)
            else:
                outside |= _step_symbols(candidate)
        if not inside:
            continue
        block = [out[k] for k in sorted(inside)]
        value = arm
        if not isinstance(arm, sp.Symbol):  # the arm's value, computed in the block
            value = sp.Symbol(f"{step.name}_when", real=True)
            block.append(Let(value, arm))
        kept = [s for k, s in enumerate(out[:p]) if k not in set(inside)]
        chosen = Let(step.name, sp.Piecewise((value, cond), (other, True)))
        out, p = [*kept, When(cond, block, [value]), chosen, *out[p + 1 :]], len(kept)
    return out


def _defines(step: Step, name: sp.Symbol) -> bool:
    return isinstance(step, Let) and step.name == name


def _step_symbols(step: Step) -> set[sp.Symbol]:
    """Every symbol a step's expressions read."""
    return set().union(*(sp.sympify(e).free_symbols for e in _step_expressions(step)))


def fold_guards(steps: list[Step], flags: list[sp.Basic]) -> tuple[list[Step], list[sp.Basic]]:
    """The steps, and the flags read at their end, with what each guard establishes put into every
    later step: past ``if not (~free_q1): return`` free_q1 is False, so ``0.0 if free_q1 else x`` is
    x and ``free_q1 | d >= 0`` is ``d >= 0``. (Every later step runs only where the guard held: a
    branch nests the rest of the list.)"""
    known: dict[sp.Basic, sp.Basic] = {}
    out: list[Step] = []
    for step in steps:
        if known:
            step = _substitute(step, known)
        if isinstance(step, Guard):
            if step.cond is sp.true:
                continue
            known.update(_facts(step.cond))
        out.append(step)
    return out, [sp.sympify(f).xreplace(known) for f in flags]


def _facts(cond: sp.Basic) -> dict[sp.Basic, sp.Basic]:
    """The flags a true ``cond`` fixes: a flag itself, a negated one, the parts of a conjunction."""
    if isinstance(cond, sp.Symbol):
        return {cond: sp.true}
    if isinstance(cond, sp.Not) and isinstance(cond.args[0], sp.Symbol):
        return {cond.args[0]: sp.false}
    if isinstance(cond, sp.And):
        return {k: v for part in cond.args for k, v in _facts(part).items()}
    return {}


def _step_expressions(step: Step) -> list[sp.Basic]:
    if isinstance(step, When):
        return [step.cond, *(e for s in step.steps for e in _step_expressions(s))]
    if isinstance(step, Let):
        return [sp.sympify(step.expr)]
    if isinstance(step, Guard):
        return [sp.sympify(step.cond)]
    if isinstance(step, Branch):
        return [*step.options, *(v for _, vs in step.companions for v in vs)]
    if isinstance(step, Roots):
        return list(step.args)
    return []


def _mentions(step: Step, call: sp.Basic) -> bool:
    if isinstance(step, Let):
        return step.expr.has(call)
    if isinstance(step, Guard):
        return step.cond.has(call)
    if isinstance(step, Branch):
        return any(o.has(call) for o in step.options + [v for _, vs in step.companions for v in vs])
    if isinstance(step, Roots):
        return any(a.has(call) for a in step.args)
    return False


def _substitute(step: Step, table: dict) -> Step:
    if isinstance(step, Let):
        return Let(step.name, step.expr.xreplace(table))
    if isinstance(step, Guard):
        return Guard(step.cond.xreplace(table))
    if isinstance(step, Branch):
        return Branch(
            step.name,
            [o.xreplace(table) for o in step.options],
            [(n, [v.xreplace(table) for v in vs]) for n, vs in step.companions],
        )
    if isinstance(step, Roots):
        return Roots(step.names, step.kind, [a.xreplace(table) for a in step.args], step.table)
    return step


def is_boolean(expr: sp.Basic) -> bool:
    """A relation or a logic expression (not a plain Symbol: sympy's Symbol subclasses Boolean)."""
    return isinstance(
        expr, (sp.core.relational.Relational, sp.logic.boolalg.BooleanFunction, sp.logic.boolalg.BooleanAtom)
    )


def run_steps(steps: list[Step], env: dict[sp.Symbol, float]):
    """Reference interpreter of the step list (slow; for tests of single subproblems).

    Yields the environment at every ``Emit`` (or at the end of the list when there is none), so a
    test can read any name the steps defined on each surviving branch.
    """
    yield from _run(steps, 0, dict(env))


def _run(steps: list[Step], start: int, env: dict):
    for k in range(start, len(steps)):
        step = steps[k]
        if isinstance(step, Let):
            env[step.name] = _value(step.expr, env)
        elif isinstance(step, Guard):
            if not bool(_value(step.cond, env)):
                return
        elif isinstance(step, Branch):
            for i, option in enumerate(step.options):
                branch_env = {**env, step.name: _value(option, env)}
                for name, values in step.companions:
                    branch_env[name] = _value(values[i], env)
                yield from _run(steps, k + 1, branch_env)
            return
        elif isinstance(step, Roots):
            roots = reference_roots(step.kind, [_value(a, env) for a in step.args], step.table)
            env.update(zip(step.names, roots, strict=True))
        elif isinstance(step, When):
            if bool(_value(step.cond, env)):
                for inner in step.steps:
                    env[inner.name] = _value(inner.expr, env)
        elif isinstance(step, Emit):
            yield env
            return
    yield env


def reference_roots(kind: str, args: list[float], table: tuple[float, ...] = ()) -> list[float]:
    """The roots a runtime root finder must return, by numpy (independent of the generated code; the
    general 6R's by the runtime itself, which tests/test_runtime.py checks against numpy)."""
    import numpy as np

    if kind == "general_6r":
        from .codegen.runtime import python_runtime

        return list(python_runtime("general_6r.py")._general_6r_roots(table, args))
    if kind != "trig_quadric":
        raise ValueError(f"unknown root finder {kind}")
    A, B, C, D, E, F = args
    # t = tan(θ/2): (1 + t²)²·f(θ) is a quartic in t; θ = π is a root when its t⁴ coefficient vanishes
    quartic = [A - D + F, 2 * (E - B), 4 * C - 2 * A + 2 * F, 2 * (B + E), A + D + F]
    scale = max(abs(x) for x in quartic)
    if scale == 0.0:
        return [math.nan] * 4  # 0 = 0: every θ, which a finite root list cannot say
    out = [2 * math.atan(t.real) for t in np.roots(quartic) if abs(t.imag) <= 1e-9 * (1 + abs(t))]
    if abs(quartic[0]) <= 1e-12 * scale:
        out.append(math.pi)
    return sorted(out)[:4] + [math.nan] * (4 - min(len(out), 4))


def _value(expr: sp.Basic, env: dict):
    value = sp.sympify(expr).subs(env)
    if isinstance(value, sp.logic.boolalg.Boolean) or value.is_Relational:
        return bool(value)
    return float(sp.re(value.evalf()))
