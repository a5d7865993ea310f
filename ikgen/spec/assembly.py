"""Cross-field checks and the assembly of a validated spec into a `Robot`."""

from __future__ import annotations

import difflib
from collections import Counter
from typing import Any

import numpy as np
from pydantic import ValidationError

from ..kinematics import rpy_matrix
from ..model import Joint, Robot, Task
from ..tasks import TASK_DIMENSIONS, TASK_PARAMETERS, TOOL, Constraint
from .errors import from_validation
from .geometry import chain_frames, clean, dh_frames, joint_parents, link_rotations
from .schema import DHSpec, JointSpec, MimicSpec, RobotSpec, SpecError, TaskSpec, scaled, unit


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
        axes, points, F = dh_frames(spec.dh, [j.kind for j in joints])
    else:
        order = list(parents) if parents is not None else [i - 1 for i in range(len(joints))]
        axes, points, frames = chain_frames(spec.chain, order)
        F = frames[-1]
    P = np.diff(np.vstack([np.zeros(3), points, F[:3, 3]]), axis=0)
    if parents is not None:
        origin = [np.zeros(3) if k < 0 else points[k] for k in parents]
        P[:-1] = np.array(points) - np.array(origin)
    return np.array(axes), P, F[:3, :3]


def build_robot(data: Any, label: str, source: str, spec_hash: str) -> Robot:
    """Validate `data` and assemble the Robot; `label` names the spec in error messages."""
    if data is None:
        raise SpecError(label, "", "empty spec (expected a mapping with name and one of dh, hp, chain)")
    if not isinstance(data, dict):
        raise SpecError(label, "", f"expected a mapping at the top level, got {type(data).__name__}")
    try:
        spec = RobotSpec.model_validate(plain(data))
    except ValidationError as exc:
        raise from_validation(exc, label, data) from None

    forms = [k for k in ("dh", "hp", "chain") if getattr(spec, k) is not None]
    if len(forms) != 1:
        got = ", ".join(forms) if forms else "none"
        raise SpecError(label, "", f"expected exactly one geometry form among dh, hp, chain; got {got}")
    n = _dof(spec, label)
    joints = _joints(spec, n, label)
    task = _task(spec, joints, label)
    parents = joint_parents(spec, joints, label)

    H, P, R_tool = _geometry(spec, joints, parents)
    if spec.tool is not None:  # flange -> tool: P_n += R_flange · xyz, R_tool = R_flange · RPY(rpy)
        P[-1] += R_tool @ np.array(spec.tool.xyz)
        R_tool = R_tool @ rpy_matrix(*spec.tool.rpy)
    H = clean(unit(H))
    H /= np.linalg.norm(H, axis=1, keepdims=True)
    return Robot(
        name=spec.name,
        H=H,
        P=clean(P),
        joints=tuple(joints),
        R_tool=clean(R_tool),
        task=task,
        source=source,
        spec_hash=spec_hash,
        description=spec.description,
        parents=parents,
        link_frames=link_rotations(spec, parents),
    )


def plain(x: Any) -> Any:
    """Numpy arrays and scalars (e.g. from a Python-built dict) as plain lists and floats."""
    if isinstance(x, dict):
        return {k: plain(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [plain(v) for v in x]
    if isinstance(x, np.ndarray):
        return plain(x.tolist())
    if isinstance(x, np.integer):
        return int(x)
    if isinstance(x, np.floating):
        return float(x)
    return x
