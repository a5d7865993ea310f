"""The spec's schema: field types and their validators (one reason a field), the pydantic models,
the bounds on every number, and SpecError.
"""

from __future__ import annotations

import math
import re
from typing import Annotated, Any, Literal

import numpy as np
from pydantic import AfterValidator, BaseModel, BeforeValidator, ConfigDict, Strict
from pydantic_core import PydanticCustomError

from ..tasks import TASK_DIMENSIONS

ROBOT_NAME = re.compile(r"[a-z][a-z0-9_]*")
ROBOT_NAME_LENGTH = 64  # characters: the name starts every generated file's name (at most 255 bytes)
JOINT_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
ROTATION_TOL = 1e-6
NOISE = 1e-12
MAX_MAGNITUDE = 1e6  # metres or radians: every spec number but axis and direction components
MAX_DEPTH = 100  # YAML nesting levels (aliases expanded)
MAX_NODES = 100_000  # YAML nodes (aliases expanded)
SAFE_SCALE = (1e-100, 1e100)  # a vector whose largest |component| is in here has finite squares


class SpecError(Exception):
    """An invalid spec; ``str()`` is one line ``file: field.path: reason``."""

    def __init__(self, file: str, path: str, reason: str):
        self.file, self.path, self.reason = file, path, " ".join(str(reason).split())
        super().__init__(f"{file}: {path}: {self.reason}" if path else f"{file}: {self.reason}")


# ---------------------------------------------------------------------------------------------
# Field types. Validators raise PydanticCustomError("spec", ...) so the reason reaches the user as is.


def _bad(reason: str) -> PydanticCustomError:
    return PydanticCustomError("spec", "{reason}", {"reason": reason})


def _length(n: int, what: str = "numbers"):
    def check(v: list) -> list:
        if len(v) != n:
            raise _bad(f"expected {n} {what}, got {len(v)}")
        return v

    return AfterValidator(check)


def _length_at_least(n: int):
    def check(v: list) -> list:
        if len(v) < n:
            raise _bad(f"expected at least {n} entr{'y' if n == 1 else 'ies'}, got {len(v)}")
        return v

    return AfterValidator(check)


def _bounded(v: float) -> float:
    if abs(v) > MAX_MAGNITUDE:
        raise _bad(f"must be at most 1e6 in magnitude (metres, radians or a multiplier), got {v:g}")
    return v


def scaled(v: Any) -> np.ndarray:
    """`v` (a vector, or the rows of an array) divided by its largest |component| when that is
    outside ``SAFE_SCALE``, else unchanged: its norm then neither overflows (an axis of 1e155 has
    squares of 1e310) nor underflows, and directions are kept exactly for ordinary vectors."""
    a = np.array(v, dtype=float)
    m = np.abs(a).max(axis=-1, keepdims=True)
    outside = (m < SAFE_SCALE[0]) | (m > SAFE_SCALE[1])
    return np.where(outside & (m > 0), a / np.where(m > 0, m, 1.0), a)


def unit(v: Any) -> np.ndarray:
    """`v` (or each row) as a unit vector, computed without overflow or underflow (see `scaled`)."""
    a = scaled(v)
    return a / np.linalg.norm(a, axis=-1, keepdims=True)


def _nonzero_direction(v: list[float]) -> list[float]:
    if math.hypot(*v) < NOISE:
        raise _bad("direction is zero")
    return v


def _nonzero(v: list[float]) -> list[float]:
    if math.hypot(*v) < NOISE:
        raise _bad("joint axis is zero")
    return v


def _ordered(v: list[float]) -> list[float]:
    if v[0] >= v[1]:
        raise _bad(f"limits reversed: lower {v[0]:g} >= upper {v[1]:g}")
    return v


def _rotation(rows: list[list[float]]) -> list[list[float]]:
    """Check R is a rotation (RᵀR = I and det R = +1 within tolerance); return its nearest rotation."""
    R = np.array(rows)
    err = float(np.abs(R.T @ R - np.eye(3)).max())
    if err > ROTATION_TOL:
        raise _bad(f"not orthonormal (max |RᵀR - I| = {err:.2g} > {ROTATION_TOL:g})")
    if np.linalg.det(R) < 0:
        raise _bad("determinant is -1 (a reflection, not a rotation)")
    U, _, Vt = np.linalg.svd(R)
    return (U @ Vt).tolist()


def _matching(pattern: re.Pattern, length: int | None = None):
    def check(v: str) -> str:
        if not pattern.fullmatch(v):
            raise _bad(f"must match {pattern.pattern}, got {v!r}")
        if length is not None and len(v) > length:
            raise _bad(f"at most {length} characters (it names the generated files), got {len(v)}")
        return v

    return AfterValidator(check)


def _task_from_string(v: Any) -> Any:
    """Accept ``task: NAME`` as shorthand for ``task: {type: NAME}``, also inside a list."""
    if isinstance(v, str):
        return {"type": _known_task(v)}
    if isinstance(v, list):
        if not v:
            raise _bad("expected at least one constraint, got an empty list")
        return [{"type": _known_task(e)} if isinstance(e, str) else e for e in v]
    if v is not None and not isinstance(v, dict):
        raise _bad(f"expected a task name, a mapping {{type: NAME, ...}} or a list of them, got {v!r}")
    return v


def _known_task(v: str) -> str:
    if v not in TASK_DIMENSIONS:
        raise _bad(f"unknown task {v!r} (expected one of {', '.join(TASK_DIMENSIONS)})")
    return v


Component = Annotated[float, Strict()]  # finite (model_config allow_inf_nan below), any size
Number = Annotated[float, Strict(), AfterValidator(_bounded)]  # finite, |x| <= MAX_MAGNITUDE
Vec3 = Annotated[list[Number], _length(3)]
Axis = Annotated[list[Component], _length(3), AfterValidator(_nonzero)]
Direction = Annotated[list[Component], _length(3), AfterValidator(_nonzero_direction)]
Limits = Annotated[list[Number], _length(2), AfterValidator(_ordered)]
Rotation = Annotated[list[Vec3], _length(3, "rows"), AfterValidator(_rotation)]
RobotName = Annotated[str, _matching(ROBOT_NAME, ROBOT_NAME_LENGTH)]
JointName = Annotated[str, _matching(JOINT_NAME)]
JointType = Literal["revolute", "prismatic"]


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)


AxisName = Literal["x", "y", "z"]


class TaskSpec(_Model):
    type: Annotated[str, AfterValidator(_known_task)]
    link: str | None = None  # a joint name (that joint's frame) or "tool" (the default)
    local_point: Vec3 | None = None
    local_direction: Direction | None = None
    axis: AxisName | None = None
    reference: AxisName | None = None
    normal: Direction | None = None
    height: Number | None = None


class MimicSpec(_Model):
    """A passive joint: q = Σ multipliers[k]·q_joints[k] + offset (a URDF mimic has one source)."""

    joints: Annotated[list[JointName], _length_at_least(1)]
    multipliers: list[Number] | None = None  # default 1 each
    offset: Number = 0.0


class JointSpec(_Model):
    name: JointName | None = None
    type: JointType = "revolute"
    limits: Limits | None = None
    parent: JointName | None = None  # a branching chain (a tree): the joint this one hangs from
    mimic: MimicSpec | None = None


class DHSpec(_Model):
    convention: Literal["standard", "modified"] = "standard"
    alpha: list[Number]
    a: list[Number]
    d: list[Number]
    offset: list[Number] | None = None


class HPSpec(_Model):
    H: list[Axis]
    P: list[Vec3]
    R_tool: Rotation | None = None


class ChainJoint(_Model):
    name: JointName | None = None
    type: JointType = "revolute"
    xyz: Vec3 = [0.0, 0.0, 0.0]
    rpy: Vec3 = [0.0, 0.0, 0.0]
    axis: Axis
    limits: Limits | None = None
    parent: JointName | None = None  # xyz/rpy are then relative to that joint's frame
    mimic: MimicSpec | None = None


class ToolSpec(_Model):
    xyz: Vec3 = [0.0, 0.0, 0.0]
    rpy: Vec3 = [0.0, 0.0, 0.0]


class RobotSpec(_Model):
    name: RobotName
    task: Annotated[TaskSpec | list[TaskSpec] | None, BeforeValidator(_task_from_string)] = None
    description: str = ""
    source: str = ""
    dh: DHSpec | None = None
    hp: HPSpec | None = None
    chain: list[ChainJoint] | None = None
    joints: list[JointSpec] | None = None
    tool: ToolSpec | None = None
