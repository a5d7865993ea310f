"""Forward kinematics in sympy: the walk of ``ikgen.kinematics`` over the joint symbols.

T(q) comes out as a 4×4 sympy Matrix in sin and cos of the joints (not simplified); the derivation
walks it through ``SymbolAlgebra`` (a subclass: ``derive.PlanAlgebra``).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import sympy as sp

from ikgen.kinematics import NumberAlgebra, frame_of, walk
from ikgen.model import Robot
from ikgen.subproblems.rotation import rot as symbolic_rot
from ikgen.tasks import TOOL


class SymbolAlgebra(NumberAlgebra):
    """The walk in sympy: sines and cosines of the joint symbols (numbers as sympy numbers)."""

    zero = sp.Integer(0)

    @staticmethod
    def identity():
        return sp.eye(3)

    @staticmethod
    def origin():
        return sp.zeros(3, 1)

    @staticmethod
    def times(R, v):
        return R * _sym_matrix(np.asarray(v, dtype=float))

    @staticmethod
    def composed(R, M):
        return R * _sym_matrix(np.asarray(M, dtype=float))

    @staticmethod
    def scaled(v, s):
        return v * s

    @staticmethod
    def cross(a, b):
        return a.cross(b)

    @staticmethod
    def turned(R, h, angle):
        return R * symbolic_rot(h, angle)


def joint_symbols(robot: Robot) -> tuple[sp.Symbol, ...]:
    """The default joint symbols q1 … qn (real) used by `fk_symbolic`."""
    return tuple(sp.symbols(f"q1:{robot.dof + 1}", real=True))


def _sym(x: float) -> sp.Expr:
    """A sympy number for x: an Integer when x is a whole number (keeps 0 and ±1 exact), else a Float."""
    x = float(x)
    return sp.Integer(int(x)) if x.is_integer() else sp.Float(x)


def _sym_matrix(a: np.ndarray) -> sp.Matrix:
    return sp.Matrix(a.shape[0], a.shape[1] if a.ndim == 2 else 1, [_sym(x) for x in a.reshape(-1)])


def fk_symbolic(robot: Robot, q_symbols: Sequence[sp.Symbol] | None = None) -> sp.Matrix:
    """T(q) as a 4×4 sympy Matrix in sin/cos of the joint symbols (not simplified): the walk in sympy.

    Numbers become sympy Floats (whole numbers such as 0 and ±1 become Integers).
    """
    qs = tuple(q_symbols) if q_symbols is not None else joint_symbols(robot)
    if len(qs) != robot.dof:
        raise ValueError(f"{robot.name}: expected {robot.dof} joint symbols, got {len(qs)}")
    R, p = frame_of(robot, walk(robot, qs, SymbolAlgebra), TOOL, (0.0, 0.0, 0.0), SymbolAlgebra)
    T = sp.eye(4)
    T[:3, :3] = R
    T[:3, 3] = p
    return T
