"""What every family shares: the pose symbols, a decomposition, sub-chains of a robot, and the
position family a sub-chain needs.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
import sympy as sp

from ..analysis import is_parallel
from ..errors import NoDecomposition
from ..model import Robot, Task
from ..plan import PlanBuilder
from ..subproblems.rotation import rot
from .chain import SubChain
from .position import POSITION_FAMILIES, PositionFamily, find_position_family

Z = np.array([0.0, 0.0, 1.0])


@dataclass
class PoseSymbols:
    R: sp.Matrix  # r11 … r33
    p: sp.Matrix  # px, py, pz

    @classmethod
    def make(cls) -> PoseSymbols:
        R = sp.Matrix(3, 3, [sp.Symbol(f"r{i}{j}", real=True) for i in range(1, 4) for j in range(1, 4)])
        p = sp.Matrix([sp.Symbol(f"p{a}", real=True) for a in "xyz"])
        return cls(R, p)

    @property
    def all(self) -> list[sp.Symbol]:
        return list(self.R) + list(self.p)


@dataclass
class Decomposition:
    """The pattern chosen for a robot: a name, the steps in words, and the derivation."""

    pattern: str
    summary: list[str]
    derive: Callable[[PlanBuilder, PoseSymbols, list[sp.Symbol]], None]


@dataclass(frozen=True)
class Family:
    """One decomposition rule, in its own module under ``families/`` and one row of the registry.

    ``match(robot, tol)`` tests the geometry once and returns a frozen description of what it found
    (the centre, the sub-chains, the levers), or raises NoDecomposition saying what it looked for;
    ``derive(plan, pose, q, match)`` writes the closed form from that description alone;
    ``describe(match)`` gives the pattern's name and the derivation's steps in words.
    """

    name: str
    match: Callable[[Robot, float], Any]
    derive: Callable[[PlanBuilder, PoseSymbols, list[sp.Symbol], Any], None]
    describe: Callable[[Any], tuple[str, list[str]]]

    def decomposition(self, robot: Robot, tol: float) -> Decomposition:
        """The decomposition of ``robot`` by this family (NoDecomposition where it does not fit)."""
        return self.decomposition_of(robot, self.match(robot, tol))

    def decomposition_of(self, robot: Robot, found: Any) -> Decomposition:
        """The decomposition of ``robot`` from what ``match`` found on it."""
        pattern, summary = self.describe(found)

        def derive(plan: PlanBuilder, pose: PoseSymbols, q: list[sp.Symbol]) -> None:
            for i, qi in enumerate(q):  # the joints once: subproblems look up their index and free value
                plan.joint(qi, i, free_value(robot, i))
            self.derive(plan, pose, q, found)

        return Decomposition(pattern, summary, derive)


def free_value(robot: Robot, i: int) -> float:
    """The value a free joint takes in the representative solution: 0, or mid-range if 0 is outside."""
    lim = robot.joints[i].limits
    if lim is None or lim[0] <= 0.0 <= lim[1]:
        return 0.0
    return 0.5 * (lim[0] + lim[1])


def sub_chain(robot: Robot, indices: list[int], q: list[sp.Symbol] | None, point: np.ndarray) -> SubChain:
    O = robot.joint_points()
    return SubChain(
        indices=list(indices),
        kinds=[robot.joints[i].kind for i in indices],
        H=robot.H[indices],
        O=O[indices],
        point=np.asarray(point, dtype=float),
        q=[q[i] for i in indices] if q is not None else [sp.Symbol(f"q{i + 1}") for i in indices],
        free_values=[free_value(robot, i) for i in indices],
        scale=robot.length_scale(),
        limits=[robot.joints[i].limits for i in indices],
    )


def undo_chain_rotation(
    plan: PlanBuilder, robot: Robot, q: list[sp.Symbol], upto: int, M: sp.Matrix
) -> sp.Matrix:
    """R₀ₖᵀ·M = rot(hk, −qk)·…·rot(h1, −q1)·M over the revolute joints among the first ``upto``.

    Applied one joint at a time, each product named, so no entry multiplies out into a long sum.
    """
    for i in range(upto):
        if robot.joints[i].revolute:
            M = plan.let_matrix(f"M{i + 1}_", sp.expand(rot(robot.H[i], -q[i]) * M))
    return M


def is_planar_xy(robot: Robot, tol: float) -> bool:
    """Revolute axes along ±z and slides in the xy plane: the tool moves in a plane z = const."""
    for h, j in zip(robot.H, robot.joints, strict=True):
        if j.revolute and not is_parallel(h, Z, tol):
            return False
        if not j.revolute and abs(h @ Z) > tol:
            return False
    return True


def tool_at(robot: Robot, local_point) -> Robot:
    """The robot with its tool point moved to a point given in the tool frame: P_n += R_tool·l."""
    P = robot.P.copy()
    P[-1] = P[-1] + robot.R_tool @ np.asarray(local_point, dtype=float)
    c = replace(robot.task.constraints[0], local_point=(0.0, 0.0, 0.0))
    return replace(robot, P=P, task=Task((c,)))


def need_position_family(ch: SubChain, tol: float, role: str) -> PositionFamily:
    """The position family that places ``ch``'s point, or a refusal naming every known one."""
    fam = find_position_family(ch, tol)
    if fam is None:
        known = "; ".join(f.name for f in POSITION_FAMILIES)
        joints = [i + 1 for i in ch.indices]
        raise NoDecomposition(
            f"{role}: no position family fits joints {joints} ({ch.signature}); known: {known}"
        )
    return fam
