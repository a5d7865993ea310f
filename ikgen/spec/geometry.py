"""The three geometry forms (DH table, axes and offsets, a chain of joint frames) turned into joint
axes and points at q = 0, plus the flange frame.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..kinematics import rot, rpy_matrix
from ..model import Joint
from .schema import NOISE, ChainJoint, DHSpec, RobotSpec, SpecError, scaled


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


def dh_frames(dh: DHSpec, kinds: list[str]) -> tuple[list[np.ndarray], list[np.ndarray], np.ndarray]:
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


def chain_frames(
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


def link_rotations(spec: RobotSpec, parents: tuple[int, ...] | None) -> np.ndarray | None:
    """A chain spec's joint frames at q = 0 (a task on a link gives its local vectors in them)."""
    if spec.chain is None:
        return None
    order = list(parents) if parents is not None else [i - 1 for i in range(len(spec.chain))]
    R = np.array([F[:3, :3] for F in chain_frames(spec.chain, order)[2]])
    return None if np.allclose(R, np.eye(3), atol=1e-15) else clean(R)


def joint_parents(spec: RobotSpec, joints: list[Joint], label: str) -> tuple[int, ...] | None:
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


def clean(a: np.ndarray) -> np.ndarray:
    a = np.array(a, dtype=float)
    a[np.abs(a) < NOISE] = 0.0
    return a
