"""Load and validate YAML robot specs and convert them into the product-of-exponentials `Robot`.

A spec gives exactly one geometry form:

* ``dh``: a Denavit-Hartenberg table, ``convention: standard`` (distal) or ``modified`` (Craig);
* ``hp``: joint axes ``H`` (n) and offsets ``P`` (n + 1) at q = 0, optional ``R_tool``;
* ``chain``: URDF-like joint frames, each relative to the previous one (``xyz``, ``rpy``, ``axis``).

plus ``name`` and the optional ``task``, ``description``, ``source``, ``joints`` (dh/hp only) and
``tool`` (any form). Every problem is reported as one `SpecError` line: ``file: field.path: reason``.

Bounds: every number is finite and at most ``MAX_MAGNITUDE`` (1e6: metres, radians or a mimic
multiplier) in magnitude, except the components of a joint axis or a task direction, which may be
any finite numbers (only their direction is used). The YAML itself may nest at most ``MAX_DEPTH``
(100) levels and expand (aliases included) to at most ``MAX_NODES`` (100 000) nodes; a recursive
alias is refused. Real specs have a few hundred nodes and nest about five deep.
"""

from __future__ import annotations

import difflib
import hashlib
import json
import math
import os
import re
import typing
from collections import Counter
from typing import Annotated, Any, Literal

import numpy as np
import yaml
from pydantic import AfterValidator, BaseModel, BeforeValidator, ConfigDict, Strict, ValidationError
from pydantic_core import PydanticCustomError

from ikgen.kinematics import rot, rpy_matrix
from ikgen.model import Joint, Robot, Task
from ikgen.tasks import TASK_DIMENSIONS, TASK_PARAMETERS, TOOL, Constraint

ROBOT_NAME = re.compile(r"[a-z][a-z0-9_]*")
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


def _matching(pattern: re.Pattern):
    def check(v: str) -> str:
        if not pattern.fullmatch(v):
            raise _bad(f"must match {pattern.pattern}, got {v!r}")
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
RobotName = Annotated[str, _matching(ROBOT_NAME)]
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


# ---------------------------------------------------------------------------------------------
# Pydantic errors -> one line.


_UNION_TAGS = ("TaskSpec", "list[TaskSpec]")  # pydantic names the member of `task`'s union it tried


def _format_loc(loc: tuple) -> str:
    out = ""
    for part in _untagged(loc):
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else str(part))
    return out


def _untagged(loc: tuple) -> tuple:
    return tuple(p for p in loc if p not in _UNION_TAGS)


def _model_at(loc: tuple) -> type[BaseModel] | None:
    """The spec model that owns the mapping at `loc` (to list its keys for an unknown-key error)."""
    model: type[BaseModel] | None = RobotSpec
    for part in _untagged(loc):
        if isinstance(part, int):
            continue
        if model is None or part not in model.model_fields:
            return None
        model = _unwrap(model.model_fields[part].annotation)
    return model


def _unwrap(tp: Any) -> type[BaseModel] | None:
    """The model inside an annotation such as ``X | None`` or ``list[X]``, if any."""
    while not (isinstance(tp, type) and issubclass(tp, BaseModel)):
        args = [a for a in typing.get_args(tp) if a is not type(None)]
        if not args:
            return None
        tp = args[0]
    return tp


def _reason(err: dict) -> str:
    kind, value, ctx = err["type"], err.get("input"), err.get("ctx") or {}
    shown = repr(value) if len(repr(value)) <= 40 else repr(value)[:37] + "..."
    if kind == "spec":
        return err["msg"]
    if kind == "extra_forbidden":
        model, key = _model_at(err["loc"][:-1]), str(err["loc"][-1])
        if model is None:
            return "unknown key"
        close = difflib.get_close_matches(key, model.model_fields, n=1)
        hint = f"did you mean {close[0]!r}? " if close else ""
        return f"unknown key ({hint}allowed: {', '.join(model.model_fields)})"
    if kind == "missing":
        return "required field missing"
    if kind == "finite_number":
        return f"must be a finite number, got {shown}"
    if kind in ("float_type", "float_parsing"):
        return f"expected a number, got {shown}"
    if kind == "list_type":
        return f"expected a list, got {shown}"
    if kind in ("model_type", "dict_type", "model_attributes_type"):
        return f"expected a mapping, got {shown}"
    if kind == "string_type":
        return f"expected a string, got {shown}"
    if kind == "literal_error":
        return f"expected {ctx.get('expected')}, got {shown}"
    return f"{err['msg']} (got {shown})"


def _from_validation(exc: ValidationError, label: str, data: dict) -> SpecError:
    errors = exc.errors()
    # `task` is one constraint or a list of them: report only the errors of the form written
    written = "list[TaskSpec]" if isinstance(data.get("task"), list) else "TaskSpec"
    kept = [e for e in errors if written in e["loc"] or not any(t in e["loc"] for t in _UNION_TAGS)]
    errors = kept or errors
    first = errors[0]
    reason = _reason(first)
    if len(errors) > 1:
        reason += f" (and {len(errors) - 1} more error{'s' if len(errors) > 2 else ''})"
    return SpecError(label, _format_loc(first["loc"]), reason)


# ---------------------------------------------------------------------------------------------
# Geometry forms -> joint axes and points at q = 0, plus the flange frame.


def _frame(R: np.ndarray | None = None, p: Any = (0.0, 0.0, 0.0)) -> np.ndarray:
    T = np.eye(4)
    T[:3, :3] = np.eye(3) if R is None else R
    T[:3, 3] = p
    return T


def _rx(a: float) -> np.ndarray:
    return _frame(rot((1, 0, 0), a))


def _rz(a: float) -> np.ndarray:
    return _frame(rot((0, 0, 1), a))


def _tx(a: float) -> np.ndarray:
    return _frame(p=(a, 0.0, 0.0))


def _tz(d: float) -> np.ndarray:
    return _frame(p=(0.0, 0.0, d))


def _dh_frames(dh: DHSpec, kinds: list[str]) -> tuple[list[np.ndarray], list[np.ndarray], np.ndarray]:
    """Axes and points of a DH table at q = 0.

    Standard: A_i = Rz(θ_i) Tz(d_i) Tx(a_i) Rx(α_i); joint i acts along z of F_{i-1}.
    Modified: A_i = Rx(α_{i-1}) Tx(a_{i-1}) Rz(θ_i) Tz(d_i); joint i acts along z of F_i.
    At q = 0, θ_i = offset_i (revolute) or 0, and d_i is d_i + offset_i for a prismatic joint.
    """
    offset = dh.offset or [0.0] * len(dh.a)
    F, axes, points = np.eye(4), [], []
    for i, kind in enumerate(kinds):
        theta = offset[i] if kind == "revolute" else 0.0
        d = dh.d[i] + (offset[i] if kind == "prismatic" else 0.0)
        if dh.convention == "standard":
            axes.append(F[:3, 2].copy())
            points.append(F[:3, 3].copy())
            F = F @ _rz(theta) @ _tz(d) @ _tx(dh.a[i]) @ _rx(dh.alpha[i])
        else:
            F = F @ _rx(dh.alpha[i]) @ _tx(dh.a[i]) @ _rz(theta) @ _tz(d)
            axes.append(F[:3, 2].copy())
            points.append(F[:3, 3].copy())
    return axes, points, F


def _chain_frames(
    chain: list[ChainJoint], parents: list[int]
) -> tuple[list[np.ndarray], list[np.ndarray], list[np.ndarray]]:
    """F_i = F_parent · Trans(xyz_i) · RPY(rpy_i) (the parent is the previous joint unless given);
    axis_i = R(F_i) · axis. Returns the axes, the points and the frames (the flange is F_n)."""
    frames, axes, points = [], [], []
    for j, k in zip(chain, parents, strict=True):
        F = (frames[k] if k >= 0 else np.eye(4)) @ _frame(rpy_matrix(*j.rpy), j.xyz)
        frames.append(F)
        axes.append(F[:3, :3] @ scaled(j.axis))
        points.append(F[:3, 3].copy())
    return axes, points, frames


def _link_rotations(spec: RobotSpec, parents: tuple[int, ...] | None) -> np.ndarray | None:
    """A chain spec's joint frames at q = 0 (a task on a link gives its local vectors in them)."""
    if spec.chain is None:
        return None
    order = list(parents) if parents is not None else [i - 1 for i in range(len(spec.chain))]
    R = np.array([F[:3, :3] for F in _chain_frames(spec.chain, order)[2]])
    return None if np.allclose(R, np.eye(3), atol=1e-15) else _clean(R)


def _parents(spec: RobotSpec, joints: list[Joint], label: str) -> tuple[int, ...] | None:
    """Each joint's parent index (-1: the base), from the optional ``parent`` names; None if serial."""
    entries, where = (spec.chain, "chain") if spec.chain is not None else (spec.joints, "joints")
    if entries is None:
        return None
    names = [j.name for j in joints]
    parents = []
    for i, e in enumerate(entries):
        if e.parent is None:
            parents.append(i - 1)
            continue
        if spec.dh is not None:
            raise SpecError(
                label, f"{where}[{i}].parent", "not allowed with dh (a DH table is a serial chain)"
            )
        if e.parent not in names[:i]:
            reason = (
                "a joint cannot hang from itself"
                if e.parent == names[i]
                else ("the parent must come earlier in the list" if e.parent in names else "unknown joint")
            )
            raise SpecError(label, f"{where}[{i}].parent", f"{reason}: {e.parent!r}")
        parents.append(names.index(e.parent))
    if all(p == i - 1 for i, p in enumerate(parents)):
        return None
    return tuple(parents)


def _clean(a: np.ndarray) -> np.ndarray:
    a = np.array(a, dtype=float)
    a[np.abs(a) < NOISE] = 0.0
    return a


# ---------------------------------------------------------------------------------------------
# Cross-field checks and assembly.


def _dh_count(dh: DHSpec, label: str) -> int:
    arrays = {"alpha": dh.alpha, "a": dh.a, "d": dh.d}
    n = Counter(len(v) for v in arrays.values()).most_common(1)[0][0]
    if dh.offset is not None:
        arrays["offset"] = dh.offset
    for key, values in arrays.items():
        if len(values) != n:
            raise SpecError(label, f"dh.{key}", f"expected {n} numbers, got {len(values)}")
    if n == 0:
        raise SpecError(label, "dh.alpha", "expected at least one joint, got an empty table")
    return n


def _joints(spec: RobotSpec, n: int, label: str) -> list[Joint]:
    """Joint names, kinds and limits, from `chain` entries or the optional `joints` list."""
    if spec.chain is not None:
        if spec.joints is not None:
            raise SpecError(label, "joints", "not allowed with chain (give name, type, limits per entry)")
        entries, where = spec.chain, "chain"
    elif spec.joints is not None:
        if len(spec.joints) != n:
            raise SpecError(label, "joints", f"expected {n} entries (one per joint), got {len(spec.joints)}")
        entries, where = spec.joints, "joints"
    else:
        entries, where = [JointSpec() for _ in range(n)], "joints"
    joints, seen = [], {}
    for i, e in enumerate(entries):
        name = e.name or f"j{i + 1}"
        if name in seen:
            raise SpecError(
                label, f"{where}[{i}].name", f"duplicate joint name {name!r} (joint {seen[name]})"
            )
        seen[name] = i + 1
        limits = None if e.limits is None else (float(e.limits[0]), float(e.limits[1]))
        joints.append(Joint(name=name, kind=e.type, limits=limits))
    names = [j.name for j in joints]
    for i, e in enumerate(entries):
        if e.mimic is not None:
            joints[i] = _passive(joints[i], e.mimic, names, entries, label, f"{where}[{i}].mimic")
    return joints


def _passive(joint: Joint, mimic: MimicSpec, names: list[str], entries, label: str, where: str) -> Joint:
    """The joint as a passive one following `mimic` (its sources must be active joints)."""
    multipliers = mimic.multipliers if mimic.multipliers is not None else [1.0] * len(mimic.joints)
    if len(multipliers) != len(mimic.joints):
        raise SpecError(
            label,
            f"{where}.multipliers",
            f"expected {len(mimic.joints)} numbers (one per joint), got {len(multipliers)}",
        )
    sources = []
    for k, name in enumerate(mimic.joints):
        if name not in names:
            raise SpecError(label, f"{where}.joints[{k}]", f"unknown joint {name!r}")
        j = names.index(name)
        if j == names.index(joint.name) or entries[j].mimic is not None:
            raise SpecError(
                label,
                f"{where}.joints[{k}]",
                f"{name!r} is not an active joint (a passive joint follows active ones)",
            )
        sources.append((j, float(multipliers[k])))
    return Joint(joint.name, joint.kind, joint.limits, mimic=tuple(sources), mimic_offset=float(mimic.offset))


def _task(spec: RobotSpec, joints: list[Joint], label: str) -> Task:
    n = len(joints)
    if spec.task is None:
        if n != 6:
            raise SpecError(
                label,
                "task",
                f"required for a chain with {n} joint{'s' if n != 1 else ''} (the default transform6d "
                f"needs 6); choose one of {', '.join(TASK_DIMENSIONS)}",
            )
        return Task()
    entries = spec.task if isinstance(spec.task, list) else [spec.task]
    names = [j.name for j in joints]
    constraints = []
    for k, t in enumerate(entries):
        where = f"task[{k}]" if isinstance(spec.task, list) else "task"
        constraints.append(_constraint(t, names, label, where))
    task = Task(tuple(constraints))
    for k, c in enumerate(constraints):  # a look-at reads its target's position as the point seen
        where = f"task[{k}]" if isinstance(spec.task, list) else "task"
        if c.kind == "lookat3d" and any(
            o is not c and o.frame == c.frame and o.position_rows for o in constraints
        ):
            raise SpecError(
                label,
                f"{where}.local_point",
                "a look-at reads its target's position as the point to look at, so it cannot share its "
                "frame (link and local point) with a constraint on the frame's position: give it another "
                "local point",
            )
    passive = sum(j.mimic is not None for j in joints)
    m = task.dimension + passive
    if n < m:
        also = f" plus {passive} passive-joint equation{'s' if passive > 1 else ''}" if passive else ""
        raise SpecError(
            label,
            "task",
            f"{task.kind} constrains {task.dimension} task dimensions{also} but the chain has {n} "
            f"joint{'s' if n != 1 else ''} (over-constrained: no solutions in general)",
        )
    return task


def _constraint(t: TaskSpec, names: list[str], label: str, where: str) -> Constraint:
    allowed = TASK_PARAMETERS.get(t.type, ())
    for key in ("local_direction", "axis", "reference", "normal", "height"):
        if getattr(t, key) is not None and key not in allowed:
            takes = (
                f"its parameters: {', '.join(allowed)}"
                if allowed
                else "it takes none besides link, local_point"
            )
            raise SpecError(label, f"{where}.{key}", f"not a parameter of {t.type} ({takes})")
    if t.reference is not None and t.reference == (t.axis or "z"):
        raise SpecError(label, f"{where}.reference", f"must differ from the axis ({t.reference})")
    link = TOOL
    if t.link is not None and (t.link != "tool" or "tool" in names):  # a joint named tool wins
        if t.link not in names:
            close = difflib.get_close_matches(t.link, names, n=1)
            hint = f" (did you mean {close[0]!r}?)" if close else ""
            raise SpecError(
                label, f"{where}.link", f"unknown joint {t.link!r}{hint}; expected a joint name or 'tool'"
            )
        link = names.index(t.link)
    return Constraint(
        kind=t.type,
        link=link,
        local_point=tuple(float(v) for v in (t.local_point or (0.0, 0.0, 0.0))),
        local_direction=_direction(t.local_direction),
        axis=t.axis,
        reference=t.reference,
        normal=_direction(t.normal),
        height=None if t.height is None else float(t.height),
    )


def _direction(v: list[float] | None) -> tuple[float, float, float] | None:
    """A task direction as given, or scaled to a safe size (`scaled`) when its squares would overflow."""
    return None if v is None else tuple(float(x) for x in scaled(v))


MAX_JOINTS = 64  # more than any real arm or legged robot; analysis and derivation grow with n


def _dof(spec: RobotSpec, label: str) -> int:
    """The number of joints n (at most MAX_JOINTS), after checking the geometry's lists against each other."""
    n = _joint_count(spec, label)
    if n > MAX_JOINTS:
        form = "dh" if spec.dh is not None else "hp" if spec.hp is not None else "chain"
        raise SpecError(label, form, f"{n} joints: at most {MAX_JOINTS} are supported")
    return n


def _joint_count(spec: RobotSpec, label: str) -> int:
    if spec.dh is not None:
        return _dh_count(spec.dh, label)
    if spec.hp is not None:
        n = len(spec.hp.H)
        if n == 0:
            raise SpecError(label, "hp.H", "expected at least one joint axis, got none")
        if len(spec.hp.P) != n + 1:
            raise SpecError(
                label, "hp.P", f"expected {n + 1} vectors (n + 1 for {n} joints), got {len(spec.hp.P)}"
            )
        return n
    if not spec.chain:
        raise SpecError(label, "chain", "expected at least one joint, got none")
    return len(spec.chain)


def _geometry(
    spec: RobotSpec, joints: list[Joint], parents: tuple[int, ...] | None
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(H, P, R_flange) of the spec's geometry form.

    For dh and chain, from the joint axes a_i, points o_i and flange frame F at q = 0:
    P0 = o_1, P_i = o_i − o_parent(i) (o_{i−1} in a serial chain), P_n = origin(F) − o_n, R_flange = R(F).
    """
    if spec.hp is not None:
        R = np.array(spec.hp.R_tool) if spec.hp.R_tool is not None else np.eye(3)
        return np.array(spec.hp.H, dtype=float), np.array(spec.hp.P, dtype=float), R
    if spec.dh is not None:
        axes, points, F = _dh_frames(spec.dh, [j.kind for j in joints])
    else:
        order = list(parents) if parents is not None else [i - 1 for i in range(len(joints))]
        axes, points, frames = _chain_frames(spec.chain, order)
        F = frames[-1]
    P = np.diff(np.vstack([np.zeros(3), points, F[:3, 3]]), axis=0)
    if parents is not None:
        origin = [np.zeros(3) if k < 0 else points[k] for k in parents]
        P[:-1] = np.array(points) - np.array(origin)
    return np.array(axes), P, F[:3, :3]


def _build(data: Any, label: str, source: str, spec_hash: str) -> Robot:
    """Validate `data` and assemble the Robot; `label` names the spec in error messages."""
    if data is None:
        raise SpecError(label, "", "empty spec (expected a mapping with name and one of dh, hp, chain)")
    if not isinstance(data, dict):
        raise SpecError(label, "", f"expected a mapping at the top level, got {type(data).__name__}")
    try:
        spec = RobotSpec.model_validate(_plain(data))
    except ValidationError as exc:
        raise _from_validation(exc, label, data) from None

    forms = [k for k in ("dh", "hp", "chain") if getattr(spec, k) is not None]
    if len(forms) != 1:
        got = ", ".join(forms) if forms else "none"
        raise SpecError(label, "", f"expected exactly one geometry form among dh, hp, chain; got {got}")
    n = _dof(spec, label)
    joints = _joints(spec, n, label)
    task = _task(spec, joints, label)
    parents = _parents(spec, joints, label)

    H, P, R_tool = _geometry(spec, joints, parents)
    if spec.tool is not None:  # flange -> tool: P_n += R_flange · xyz, R_tool = R_flange · RPY(rpy)
        P[-1] += R_tool @ np.array(spec.tool.xyz)
        R_tool = R_tool @ rpy_matrix(*spec.tool.rpy)
    H = _clean(unit(H))
    H /= np.linalg.norm(H, axis=1, keepdims=True)
    return Robot(
        name=spec.name,
        H=H,
        P=_clean(P),
        joints=tuple(joints),
        R_tool=_clean(R_tool),
        task=task,
        source=source,
        spec_hash=spec_hash,
        description=spec.description,
        parents=parents,
        link_frames=_link_rotations(spec, parents),
    )


def _plain(x: Any) -> Any:
    """Numpy arrays and scalars (e.g. from a Python-built dict) as plain lists and floats."""
    if isinstance(x, dict):
        return {k: _plain(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_plain(v) for v in x]
    if isinstance(x, np.ndarray):
        return _plain(x.tolist())
    if isinstance(x, np.integer):
        return int(x)
    if isinstance(x, np.floating):
        return float(x)
    return x


# ---------------------------------------------------------------------------------------------
# YAML.


class _Loader(yaml.SafeLoader):
    """SafeLoader that nests at most MAX_DEPTH deep, takes only plain (scalar) mapping keys, rejects
    duplicate keys and reads 1e-3 (no dot) as a float, as YAML 1.2 does."""

    _depth = 0

    def compose_node(self, parent: yaml.Node | None, index: Any) -> yaml.Node:
        """One node, refused past MAX_DEPTH levels (long before Python's recursion limit)."""
        if self._depth >= MAX_DEPTH:
            mark = self.peek_event().start_mark
            raise yaml.composer.ComposerError(None, None, f"nested more than {MAX_DEPTH} levels deep", mark)
        self._depth += 1
        try:
            return super().compose_node(parent, index)
        finally:
            self._depth -= 1

    def construct_mapping(self, node: yaml.MappingNode, deep: bool = False) -> dict:
        seen = set()
        for key_node, _ in node.value:
            if key_node.tag == "tag:yaml.org,2002:merge":
                continue
            if not isinstance(key_node, yaml.ScalarNode):
                reason = "a mapping key must be a plain name, not a list or mapping"
                raise yaml.constructor.ConstructorError(None, None, reason, key_node.start_mark)
            key = self.construct_object(key_node, deep=deep)
            if key in seen:
                raise yaml.constructor.ConstructorError(
                    None, None, f"duplicate key {key!r}", key_node.start_mark
                )
            seen.add(key)
        return super().construct_mapping(node, deep)


def _children(node: yaml.Node) -> list[yaml.Node]:
    if isinstance(node, yaml.SequenceNode):
        return list(node.value)
    if isinstance(node, yaml.MappingNode):
        return [n for pair in node.value for n in pair]
    return []


def _check_expansion(root: yaml.Node, label: str) -> None:
    """Refuse a node graph that contains itself (a recursive alias), or that expands, aliases
    followed, to more than MAX_NODES nodes or MAX_DEPTH levels ("billion laughs").

    One iterative depth-first walk, memoised per node: linear in the file's size, however far
    its aliases would expand, and without recursion.
    """
    memo: dict[int, tuple[int, int]] = {}  # id(node) -> (expanded size capped at MAX_NODES + 1, depth)
    on_path: set[int] = set()
    shared = False
    stack: list[tuple[yaml.Node, bool]] = [(root, False)]
    while stack:
        node, finished = stack.pop()
        key = id(node)
        if finished:
            on_path.discard(key)
            sizes = [memo[id(c)] for c in _children(node)]
            size = 1 + sum(n for n, _ in sizes)
            depth = 1 + max((d for _, d in sizes), default=0)
            if size > MAX_NODES:
                what = "YAML aliases expand to" if shared else "the YAML has"
                raise SpecError(label, "", f"{what} more than {MAX_NODES} nodes")
            if depth > MAX_DEPTH:
                raise SpecError(label, "", f"YAML aliases nest more than {MAX_DEPTH} levels deep")
            memo[key] = (size, depth)
        elif key in memo:
            shared = True
        elif key in on_path:
            line = node.start_mark.line + 1
            raise SpecError(label, "", f"recursive YAML alias at line {line} (an anchor used inside itself)")
        else:
            on_path.add(key)
            stack.append((node, True))
            stack.extend((c, False) for c in _children(node))


def parse_yaml(text: str, label: str) -> Any:
    """The YAML document as Python data, checked by `_check_expansion` before it is built."""
    loader = _Loader(text)
    try:
        node = loader.get_single_node()
        if node is None:
            return None
        _check_expansion(node, label)
        return loader.construct_document(node)
    finally:
        loader.dispose()


_Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(?:[0-9][0-9_]*)(?:\.[0-9_]*)?[eE][-+]?[0-9]+$"),
    list("-+0123456789"),
)


def _yaml_error(exc: yaml.YAMLError) -> str:
    mark = getattr(exc, "problem_mark", None)
    problem = getattr(exc, "problem", None) or str(exc)
    where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark is not None else ""
    return f"invalid YAML{where}: {problem}"


def load_spec(path: str | os.PathLike) -> Robot:
    """Read, validate and convert a YAML spec file; raises `SpecError` on any problem."""
    label = os.fspath(path)
    try:
        with open(path, "rb") as fh:
            raw = fh.read()
    except FileNotFoundError:
        raise SpecError(label, "", "file not found") from None
    except OSError as exc:
        raise SpecError(label, "", f"cannot read file ({exc.strerror or exc})") from None
    try:
        data = parse_yaml(raw.decode("utf-8"), label)
    except UnicodeDecodeError:
        raise SpecError(label, "", "not UTF-8 text") from None
    except yaml.YAMLError as exc:
        raise SpecError(label, "", _yaml_error(exc)) from None
    except ValueError as exc:  # an integer literal past Python's digit limit for conversion, say
        raise SpecError(label, "", f"invalid YAML: {exc}") from None
    digest = hashlib.sha256(raw).hexdigest()[:16]
    return _build(data, label, os.path.basename(label), digest)


def robot_from_dict(data: dict, source: str = "<memory>") -> Robot:
    """Validate and convert an already-parsed spec mapping (same rules as `load_spec`).

    The spec hash is taken over a canonical JSON dump (sorted keys, compact separators).
    """
    try:
        canonical = json.dumps(_plain(data), sort_keys=True, separators=(",", ":"), default=str)
    except (RecursionError, ValueError):  # json's "Circular reference detected" is a ValueError
        raise SpecError(source, "", "the spec contains itself or nests too deeply") from None
    digest = hashlib.sha256(canonical.encode()).hexdigest()[:16]
    return _build(data, source, source, digest)
