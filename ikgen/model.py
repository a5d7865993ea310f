"""The internal robot model: a serial chain in product-of-exponentials form.

Every spec form (DH table, URDF-like chain, H/P lists) is imported into this one model,
the convention used by IK-Geo, EAIK and ssik. All vectors are expressed in the base frame with the
robot at its zero configuration:

    T(q) = Trans(P[0]) · J1(q1) · Trans(P[1]) · J2(q2) · … · Jn(qn) · Trans(P[n]) · Rot(R_tool)

where Ji(q) = Rot(H[i], q) (rotation about the axis through the current point) for a revolute joint
and Ji(q) = Trans(H[i]·q) for a prismatic one. P[0] runs from the base to a point on axis 1, P[i]
from axis i to axis i+1, P[n] from axis n to the tool point; R_tool is the tool orientation at q = 0.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Literal

import numpy as np

from .tasks import TASK_DIMENSIONS, TOOL, Constraint  # noqa: F401 (re-exported)

JointKind = Literal["revolute", "prismatic"]


@dataclass(frozen=True)
class Joint:
    """One joint: its name, kind and limits (``None`` for a continuous revolute joint).

    A *passive* joint follows others, q = Σ mⱼ·q_sⱼ + offset (``mimic``: (source index, multiplier)
    pairs; a parallelogram keeping a palletiser's flange level is q4 = −q2 − q3). It stays in the
    joint vector, and the equation is one more row of the task (m grows by one).
    """

    name: str
    kind: JointKind = "revolute"
    limits: tuple[float, float] | None = None
    mimic: tuple[tuple[int, float], ...] | None = None
    mimic_offset: float = 0.0

    @property
    def revolute(self) -> bool:
        return self.kind == "revolute"


@dataclass(frozen=True)
class Task:
    """What the solver must match: one or more constraints (see `ikgen.tasks`), stacked.

    Each constraint reads one target pose; constraints on the same link and local point share one.
    """

    constraints: tuple[Constraint, ...] = (Constraint("transform6d"),)

    def __post_init__(self) -> None:
        # Task("translation3d") is shorthand for one constraint of that kind on the tool frame
        if isinstance(self.constraints, str):
            object.__setattr__(self, "constraints", (Constraint(self.constraints),))
        elif isinstance(self.constraints, Constraint):
            object.__setattr__(self, "constraints", (self.constraints,))

    @property
    def kind(self) -> str:
        """The constraint's name, or the names joined by '+' for a stacked task."""
        return "+".join(c.kind for c in self.constraints)

    @property
    def dimension(self) -> int:
        """m of the constraints on the frames: the sum of their dimensions (``Robot.task_dimension``
        adds the passive joints' equations)."""
        return sum(c.dimension for c in self.constraints)

    @property
    def single(self) -> Constraint | None:
        """The constraint of a single-constraint task, else None."""
        if len(self.constraints) == 1:
            return self.constraints[0]
        return None

    @property
    def targets(self) -> list[tuple[int, tuple[float, float, float]]]:
        """The target frames (link, local point) in order of first use; one target pose each."""
        out: list[tuple[int, tuple[float, float, float]]] = []
        for c in self.constraints:
            if c.frame not in out:
                out.append(c.frame)
        return out

    def target_of(self, c: Constraint) -> int:
        return self.targets.index(c.frame)


@dataclass(frozen=True, eq=False)
class Robot:
    """A serial chain in product-of-exponentials form (see the module docstring)."""

    name: str
    H: np.ndarray  # (n, 3) unit joint axes, base frame, q = 0
    P: np.ndarray  # (n + 1, 3) offsets, base frame, q = 0
    joints: tuple[Joint, ...]
    R_tool: np.ndarray = field(default_factory=lambda: np.eye(3))
    task: Task = field(default_factory=Task)
    source: str = "<memory>"  # the spec file name, for messages and generated headers
    spec_hash: str = ""  # sha256 of the spec file bytes (first 16 hex digits)
    description: str = ""
    # parent joint of each joint (-1: the base); None for a serial chain (joint i's parent is i - 1).
    # P[i] then runs from the parent's axis point (the base origin for -1) to joint i's.
    parents: tuple[int, ...] | None = None
    # orientation at q = 0 of each joint's own frame, in which a task on that link gives its local
    # point and direction (a chain spec's joint frame); None: the base axes for every joint
    link_frames: np.ndarray | None = None

    def link_rotation(self, i: int) -> np.ndarray:
        return np.eye(3) if self.link_frames is None else self.link_frames[i]

    @property
    def serial(self) -> bool:
        return self.parents is None or all(p == i - 1 for i, p in enumerate(self.parents))

    def parent(self, i: int) -> int:
        return i - 1 if self.parents is None else self.parents[i]

    def ancestors(self, link: int) -> list[int]:
        """The joints that move `link` (a joint index, or TOOL for the last joint's tool), base first."""
        i = self.dof - 1 if link == TOOL else link
        out = []
        while i >= 0:
            out.append(i)
            i = self.parent(i)
        return out[::-1]

    @property
    def couplings(self) -> list[tuple[int, tuple[tuple[int, float], ...], float]]:
        """(joint, sources, offset) of each passive joint: q_joint = Σ m·q_source + offset."""
        return [(i, j.mimic, j.mimic_offset) for i, j in enumerate(self.joints) if j.mimic is not None]

    @property
    def task_dimension(self) -> int:
        """m: the task's constraints plus one equation per passive joint."""
        return self.task.dimension + len(self.couplings)

    def coupled(self, q) -> np.ndarray:
        """q with every passive joint set from its sources."""
        q = np.array(q, dtype=float)
        for i, sources, offset in self.couplings:
            q[i] = sum(m * q[j] for j, m in sources) + offset
        return q

    @property
    def dof(self) -> int:
        return len(self.joints)

    @property
    def joint_names(self) -> list[str]:
        return [j.name for j in self.joints]

    def joint_points(self) -> np.ndarray:
        """Points on each joint axis at q = 0: o_i = o_parent + P[i] (serial: P[0] + … + P[i]), (n, 3)."""
        if self.parents is None:
            return np.cumsum(self.P[:-1], axis=0)
        out = np.zeros((self.dof, 3))
        for i in range(self.dof):
            k = self.parent(i)
            out[i] = (out[k] if k >= 0 else 0.0) + self.P[i]
        return out

    def tool_point(self) -> np.ndarray:
        """The tool point at q = 0: the last joint's point plus P[n]."""
        return self.joint_points()[-1] + self.P[-1]

    def length_scale(self) -> float:
        """A characteristic length of the robot (sum of offset lengths, at least 1 mm)."""
        return max(float(np.linalg.norm(self.P, axis=1).sum()), 1e-3)

    def row_scale(self) -> np.ndarray:
        """Weights of the task's Newton rows: 1/L for rows in metres (L = length_scale), 1 for the
        others (angles, and one row per passive-joint equation), so that rows compare as fractions."""
        L = self.length_scale()
        out = []
        for c in self.task.constraints:
            out += [1.0 / L] * c.position_rows + [1.0] * (c.newton_rows - c.position_rows)
        return np.array(out + [1.0] * len(self.couplings))

    def limits_or_default(self) -> list[tuple[float, float]]:
        """Joint limits, with (-π, π] for continuous revolute joints."""
        out = []
        for j in self.joints:
            if j.limits is not None:
                out.append((float(j.limits[0]), float(j.limits[1])))
            elif j.revolute:
                out.append((-math.pi, math.pi))
            else:
                out.append((-1.0, 1.0))
        return out
