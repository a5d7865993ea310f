"""Task constraints: what of a target pose a solver must match.

A task is one constraint or several stacked ones. Every constraint acts on a *task frame*
F = (R, p): a link's frame (the tool frame by default) moved to a local point l, p = p_link + R·l.
Its target is a 4×4 pose (R_t, p_t) of that frame, and the constraint compares one feature of the
current frame with the same feature of the target (a pose from fk always meets its own
constraints). With u = R·d the current direction of a local direction d and u_t = R_t·d:

========================== === ======================== =======================================
task                        m   reads of the target      constraint
========================== === ======================== =======================================
transform6d                 6   R_t, p_t                 p = p_t, R = R_t
translation3d               3   p_t                      p = p_t
rotation3d                  3   R_t                      R = R_t
direction3d                 2   R_t·d                    u = u_t
ray4d                       4   p_t, R_t·d               p on the line p_t + s·u_t, u = u_t
lookat3d                    2   p_t                      u = (p_t − p)/|p_t − p| (d points at p_t)
translation_direction5d     5   p_t, R_t·d               p = p_t, u = u_t
translation_xy2d            2   p_t,x, p_t,y             p_x = p_t,x, p_y = p_t,y
translation_xy_orientation3d 3  p_t,xy, heading of R_t·x  p_xy = p_t,xy, ψ(R·x) = ψ(R_t·x) about z
translation_axis_angle4d    4   p_t, ψ of R_t·d          p = p_t, ψ(u) = ψ(u_t), ψ the angle about
                                                         ``axis`` a from ``reference`` b:
                                                         ψ(u) = atan2((a×b)·u, b·u)
translation_local_global6d  6   R_t, p_t                 p_link + R·l = p_t, R = R_t
plane                       1   n·p_t (if no height)     n·p = h
========================== === ======================== =======================================

Defaults: d = z of the frame; for translation_axis_angle4d the reference b is the axis after a in
x → y → z → x and d is the frame's own b axis (axis z: the heading of the tool's x axis, as a
SCARA or a palletiser holds it; ``reference`` picks another, as in IKFast's
TranslationXAxisAngleZNorm4D family). plane: ``normal`` n (default z) and ``height`` h, read from
the target when omitted.

Each constraint gives three things, written once for numbers (numpy), sympy and CasADi through
``ops`` (sqrt, atan2):

* ``residual``: rows (position rows in metres, rotation rows dimensionless), zero on the target;
  the acceptance test is max |row| ≤ tolerance, and IPOPT's least squares minimises them;
* ``newton``: e = target − current and the maps A_v, A_ω with J_task = A_v·J_v + A_ω·J_ω, so that
  J_task·Δq ≈ e (J_v, J_ω the frame's geometric Jacobian rows, the frame moving as
  ṗ = v, Ṙ = [ω]×R, u̇ = ω × u).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

AXES = {"x": (1.0, 0.0, 0.0), "y": (0.0, 1.0, 0.0), "z": (0.0, 0.0, 1.0)}
NEXT_AXIS = {"x": "y", "y": "z", "z": "x"}

TASK_DIMENSIONS: dict[str, int] = {
    "transform6d": 6,
    "translation3d": 3,
    "rotation3d": 3,
    "direction3d": 2,
    "ray4d": 4,
    "lookat3d": 2,
    "translation_direction5d": 5,
    "translation_xy2d": 2,
    "translation_xy_orientation3d": 3,
    "translation_axis_angle4d": 4,
    "translation_local_global6d": 6,
    "plane": 1,
}
# The parameters each task takes (besides link and local_point, which every task takes).
TASK_PARAMETERS: dict[str, tuple[str, ...]] = {
    "direction3d": ("local_direction",),
    "ray4d": ("local_direction",),
    "lookat3d": ("local_direction",),
    "translation_direction5d": ("local_direction",),
    "translation_axis_angle4d": ("axis", "reference", "local_direction"),
    "plane": ("normal", "height"),
}
# Tasks that read the target's rotation (the pose reader checks it is one).
READS_ROTATION = {
    "transform6d",
    "rotation3d",
    "direction3d",
    "ray4d",
    "translation_direction5d",
    "translation_xy_orientation3d",
    "translation_axis_angle4d",
    "translation_local_global6d",
}
TOOL = -1

Vec = tuple[float, float, float]


@dataclass(frozen=True)
class Constraint:
    """One constraint of a task: its kind, the link it acts on (TOOL or a joint index) and parameters."""

    kind: str = "transform6d"
    link: int = TOOL
    local_point: Vec = (0.0, 0.0, 0.0)
    local_direction: Vec | None = None
    axis: str | None = None
    reference: str | None = None
    normal: Vec | None = None
    height: float | None = None

    @property
    def dimension(self) -> int:
        return TASK_DIMENSIONS[self.kind]

    @property
    def position_rows(self) -> int:
        """How many of the leading Newton rows (and residual rows) are in metres."""
        return {
            "transform6d": 3,
            "translation_local_global6d": 3,
            "translation3d": 3,
            "ray4d": 3,
            "translation_direction5d": 3,
            "translation_axis_angle4d": 3,
            "translation_xy2d": 2,
            "translation_xy_orientation3d": 2,
            "plane": 1,
        }.get(self.kind, 0)

    @property
    def newton_rows(self) -> int:
        """How many rows ``newton`` gives (more than the dimension where rows are redundant)."""
        return {
            "transform6d": 6,
            "translation_local_global6d": 6,
            "translation3d": 3,
            "rotation3d": 3,
            "translation_xy2d": 2,
            "plane": 1,
            "direction3d": 3,
            "translation_direction5d": 6,
            "ray4d": 6,
            "lookat3d": 3,
            "translation_axis_angle4d": 4,
            "translation_xy_orientation3d": 3,
        }[self.kind]

    @property
    def frame(self) -> tuple[int, Vec]:
        """(link, local point): constraints on the same frame read the same target pose."""
        return (self.link, tuple(float(v) for v in self.local_point))

    @property
    def direction(self) -> Vec:
        """d: the local direction (unit), by default z (or the reference axis for axis-angle tasks)."""
        if self.local_direction is not None:
            return _unit(self.local_direction)
        if self.kind == "translation_axis_angle4d":
            return AXES[self.angle_axes[1]]
        if self.kind == "translation_xy_orientation3d":
            return AXES["x"]
        return AXES["z"]

    @property
    def angle_axes(self) -> tuple[str, str]:
        """(a, b): the world axis the angle is about and the one it is measured from."""
        if self.kind == "translation_xy_orientation3d":
            return "z", "x"
        a = self.axis or "z"
        return a, self.reference or NEXT_AXIS[a]

    @property
    def plane_normal(self) -> Vec:
        return _unit(self.normal) if self.normal is not None else AXES["z"]

    def describe(self) -> str:
        parts = []
        if self.link != TOOL:
            parts.append(f"link {self.link + 1}")
        if any(self.local_point):
            parts.append(f"local point {list(self.local_point)}")
        if self.kind in ("direction3d", "ray4d", "lookat3d", "translation_direction5d"):
            parts.append(f"local direction {list(self.direction)}")
        if self.kind == "translation_axis_angle4d":
            a, b = self.angle_axes
            parts.append(f"angle about {a} from {b} of local {list(self.direction)}")
        if self.kind == "plane":
            h = "the target's" if self.height is None else f"{self.height:g}"
            parts.append(f"normal {list(self.plane_normal)}, height {h}")
        return self.kind + (f" ({', '.join(parts)})" if parts else "")

    # -----------------------------------------------------------------------------------------
    # Residual rows: current − target, zero on the target.

    def residual(self, R, p, Rt, pt, ops) -> tuple[list, list]:
        """(position rows [m], rotation rows) of frame (R, p) against target (R_t, p_t)."""
        kind = self.kind
        dp = [p[i] - pt[i] for i in range(3)]
        if kind in ("transform6d", "translation_local_global6d"):  # two columns fix a rotation
            return dp, [R[i, j] - Rt[i, j] for j in range(2) for i in range(3)]
        if kind == "translation3d":
            return dp, []
        if kind == "rotation3d":
            return [], [R[i, j] - Rt[i, j] for j in range(2) for i in range(3)]
        if kind == "translation_xy2d":
            return dp[:2], []
        if kind == "plane":
            n = self.plane_normal
            return [_dot(n, p) - self._height(n, pt)], []
        u, ut = _apply(R, self.direction), _apply(Rt, self.direction)
        du = [u[i] - ut[i] for i in range(3)]
        if kind == "direction3d":
            return [], du
        if kind == "translation_direction5d":
            return dp, du
        if kind == "ray4d":
            along = _dot(ut, dp)
            return [dp[i] - along * ut[i] for i in range(3)], du
        if kind == "lookat3d":
            w = [pt[i] - p[i] for i in range(3)]
            length = ops.length(_dot(w, w))
            return [], [u[i] - w[i] / length for i in range(3)]
        if kind in ("translation_axis_angle4d", "translation_xy_orientation3d"):
            rows = dp[:2] if kind == "translation_xy_orientation3d" else dp
            return rows, [self._angle_difference(u, ut, ops)]
        raise ValueError(f"unknown task {kind!r}")

    def _height(self, n: Vec, pt) -> object:
        return _dot(n, pt) if self.height is None else float(self.height)

    def _angle_difference(self, u, ut, ops):
        """ψ(u) − ψ(u_t) wrapped to (−π, π]: atan2 of the cross and dot of the two projections."""
        a, b = self.angle_axes
        bx, cx = AXES[b], _cross(AXES[a], AXES[b])
        ub, uc, tb, tc = _dot(bx, u), _dot(cx, u), _dot(bx, ut), _dot(cx, ut)
        return ops.atan2(uc * tb - ub * tc, ub * tb + uc * tc)

    # -----------------------------------------------------------------------------------------
    # Newton rows: e = target − current, J_task = A_v·J_v + A_ω·J_ω.

    def newton(self, R, p, Rt, pt, ops) -> tuple[list, list, list]:
        """(e, A_v, A_ω): the error rows and the maps from the frame's velocity (v, ω) to them."""
        kind = self.kind
        e_p = [pt[i] - p[i] for i in range(3)]
        eye, zero = _eye(), _zeros(3)
        if kind in ("transform6d", "translation_local_global6d", "rotation3d"):
            w = rotation_vector_of(Rt, R, ops)
            if kind == "rotation3d":
                return w, zero, eye
            return e_p + w, eye + zero, zero + eye
        if kind == "translation3d":
            return e_p, eye, zero
        if kind == "translation_xy2d":
            return e_p[:2], eye[:2], zero[:2]
        if kind == "plane":
            n = self.plane_normal
            return [self._height(n, pt) - _dot(n, p)], [list(n)], [[0.0, 0.0, 0.0]]
        u, ut = _apply(R, self.direction), _apply(Rt, self.direction)
        # u̇ = ω × u = −[u]× ω
        du_dw = [[-x for x in row] for row in _skew(u)]
        e_u = [ut[i] - u[i] for i in range(3)]
        if kind == "direction3d":
            return e_u, zero, du_dw
        if kind == "translation_direction5d":
            return e_p + e_u, eye + zero, zero + du_dw
        if kind == "ray4d":
            along = _dot(ut, e_p)
            e_line = [e_p[i] - along * ut[i] for i in range(3)]
            project = [[(1.0 if i == j else 0.0) - ut[i] * ut[j] for j in range(3)] for i in range(3)]
            return e_line + e_u, project + zero, zero + du_dw
        if kind == "lookat3d":
            w = e_p
            length = ops.length(_dot(w, w))
            wh = [x / length for x in w]
            # feature r = u − ŵ (zero on target): ŵ̇ = −(I − ŵŵᵀ)·v/|w|, so ṙ = −[u]×ω + (I − ŵŵᵀ)·v/|w|
            dv = [[((1.0 if i == j else 0.0) - wh[i] * wh[j]) / length for j in range(3)] for i in range(3)]
            return [wh[i] - u[i] for i in range(3)], dv, du_dw
        if kind in ("translation_axis_angle4d", "translation_xy_orientation3d"):
            a, b = self.angle_axes
            bx, cx = AXES[b], _cross(AXES[a], AXES[b])
            ub, uc = _dot(bx, u), _dot(cx, u)
            rho2 = ops.length(ub * ub + uc * uc) ** 2  # kept off zero: u along a has no angle
            # ψ̇ = (u_b·(c·u̇) − u_c·(b·u̇)) / (u_b² + u_c²)
            g = [(ub * cx[k] - uc * bx[k]) / rho2 for k in range(3)]
            row = [sum(g[k] * du_dw[k][j] for k in range(3)) for j in range(3)]
            e_angle = [-self._angle_difference(u, ut, ops)]
            if kind == "translation_xy_orientation3d":
                return e_p[:2] + e_angle, eye[:2] + [[0.0, 0.0, 0.0]], zero[:2] + [row]
            return e_p + e_angle, eye + [[0.0, 0.0, 0.0]], zero + [row]
        raise ValueError(f"unknown task {kind!r}")


def rotation_vector_of(Rt, R, ops) -> list:
    """ω with R_t = exp([ω]×)·R: v = ½·Σᵢ rᵢ × tᵢ over the columns (= sin θ·n), cos θ = (Σᵢ rᵢ·tᵢ − 1)/2,
    ω = atan2(|v|, cos θ)·v/|v| (v itself where |v| is tiny). v alone would do near the solution,
    but its size falls again past θ = π/2, where a cold-started Newton would stall."""
    v = [0.0, 0.0, 0.0]
    for j in range(3):
        r, t = [R[i, j] for i in range(3)], [Rt[i, j] for i in range(3)]
        c = _cross(r, t)
        v = [v[i] + c[i] / 2 for i in range(3)]
    cos_angle = (sum(R[i, j] * Rt[i, j] for i in range(3) for j in range(3)) - 1) / 2
    sin_angle = ops.sqrt(_dot(v, v))
    gain = ops.gain(sin_angle, cos_angle)
    w = [x * gain for x in v]
    # A half turn (sin θ ≈ 0, cos θ < 0) leaves v ≈ 0: the axis is then n from the symmetric part
    # (R_t·Rᵀ + I)/2 = n nᵀ, the column with the largest diagonal, and ω = π·n (either sign).
    M = [
        [(sum(Rt[a, k] * R[b, k] for k in range(3)) + (1.0 if a == b else 0.0)) / 2 for b in range(3)]
        for a in range(3)
    ]
    first = ops.both(ops.at_least(M[0][0], M[1][1]), ops.at_least(M[0][0], M[2][2]))
    column = [
        ops.select(
            first,
            M[i][0] / ops.length(M[0][0]),
            ops.select(
                ops.at_least(M[1][1], M[2][2]), M[i][1] / ops.length(M[1][1]), M[i][2] / ops.length(M[2][2])
            ),
        )
        for i in range(3)
    ]
    half = ops.both(sin_angle <= 1e-9, cos_angle < 0)
    return [ops.select(half, math.pi * column[i], w[i]) for i in range(3)]


# ---------------------------------------------------------------------------------------------
# The few operations the constraints need, for numbers and for sympy.


class NumberOps:
    sqrt = staticmethod(math.sqrt)
    atan2 = staticmethod(math.atan2)

    @staticmethod
    def length(squared: float) -> float:
        """√x, kept off zero (a look-at target on the lens itself is no solution, not a crash) and
        defined for an x rounded below zero (generated code may evaluate it on a branch not taken)."""
        return max(math.sqrt(max(squared, 0.0)), 1e-300)

    @staticmethod
    def gain(s: float, c: float) -> float:
        return math.atan2(s, c) / s if s > 1e-9 else 1.0

    @staticmethod
    def select(condition, a, b):
        return a if condition else b

    @staticmethod
    def at_least(a, b):
        return a >= b

    @staticmethod
    def both(a, b):
        return bool(a) and bool(b)


def sympy_ops():
    import sympy as sp

    class SympyOps:
        sqrt = staticmethod(sp.sqrt)
        atan2 = staticmethod(sp.atan2)

        @staticmethod
        def length(squared):
            # unevaluated: sympy's Max asks its arguments' signs, which on a rotation's large entries
            # took a third of a derivation's time in a profile; a sum of squares is nonnegative as written
            squared = sp.sympify(squared)
            inner = squared if _square_sum(squared) else sp.Max(squared, 0, evaluate=False)
            return sp.Max(sp.sqrt(inner), sp.Float(1e-300), evaluate=False)

        @staticmethod
        def gain(s, c):
            return sp.Piecewise((sp.atan2(s, c) / s, s > 1e-9), (1, True))

        @staticmethod
        def select(condition, a, b):
            return sp.Piecewise((a, condition), (b, True))

        @staticmethod
        def at_least(a, b):
            # unevaluated: sympy decides a >= b by asking the sign of a − b, which it cannot tell for
            # two entries of a rotation and takes long to find out
            return sp.Ge(a, b, evaluate=False)

        @staticmethod
        def both(a, b):
            return sp.And(a, b)

    return SympyOps


def _square_sum(expr) -> bool:
    """Whether ``expr`` is, as written, a sum of squares of real values (so nonnegative): a square times
    positive numbers, or a sum of them (the generator's symbols are real)."""
    if expr.is_Add:
        return all(_square_sum(term) for term in expr.args)
    if expr.is_Mul:
        squares = [f for f in expr.args if not (f.is_Number and f > 0)]
        return len(squares) > 0 and all(_square_sum(f) for f in squares)
    return expr.is_Pow and expr.exp == 2 and expr.base.is_real is not False


def casadi_ops():
    import casadi as ca

    class CasadiOps:
        sqrt = staticmethod(ca.sqrt)
        atan2 = staticmethod(ca.atan2)

        @staticmethod
        def length(squared):
            return ca.fmax(ca.sqrt(ca.fmax(squared, 0)), 1e-300)

        @staticmethod
        def gain(s, c):
            return ca.if_else(s > 1e-9, ca.atan2(s, c) / s, 1.0)

        @staticmethod
        def select(condition, a, b):
            return ca.if_else(condition, a, b)

        @staticmethod
        def at_least(a, b):
            return a >= b

        @staticmethod
        def both(a, b):
            return ca.logic_and(a, b)

    return CasadiOps


def _unit(v) -> Vec:
    n = math.sqrt(sum(float(x) ** 2 for x in v))
    return tuple(float(x) / n for x in v)


def _dot(a, b):
    return _sum3(a[i] * b[i] for i in range(3) if not _is_zero(a[i]) and not _is_zero(b[i]))


def _sum3(terms):
    total = 0.0
    for t in terms:
        total = t if _is_zero(total) else total + t
    return total


def _is_zero(x) -> bool:
    return isinstance(x, (int, float)) and x == 0.0


def _cross(a, b) -> list:
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def _apply(R, d: Vec) -> list:
    """R·d, skipping the zero components of d (keeps sympy expressions short)."""
    return [_sum3(R[i, j] * d[j] for j in range(3) if d[j] != 0.0) for i in range(3)]


def _skew(u) -> list[list]:
    return [[0.0, -u[2], u[1]], [u[2], 0.0, -u[0]], [-u[1], u[0], 0.0]]


def _eye() -> list[list[float]]:
    return [[1.0 if i == j else 0.0 for j in range(3)] for i in range(3)]


def _zeros(rows: int) -> list[list[float]]:
    return [[0.0, 0.0, 0.0] for _ in range(rows)]
