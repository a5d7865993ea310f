"""What the command line reads and writes besides specs: poses (``--pose``, ``--xyz``/``--rpy``,
pose files), joint vectors, and joint paths written as .csv, .json or .npz, each problem a
``UserError`` naming the option or file."""

from __future__ import annotations

import contextlib
import json
import math
import os
from collections.abc import Callable
from pathlib import Path
from typing import BinaryIO

import numpy as np

from .model import Robot


class UserError(Exception):
    """A problem the user can fix; printed as one line, exit status 2."""


def read_poses(path: Path) -> list[np.ndarray]:
    """The poses of a --poses file (.npy, .json or .csv), each a 4×4 rigid transform."""
    try:
        if path.suffix == ".npy":
            data = np.load(path, allow_pickle=False)
        elif path.suffix == ".json":
            data = np.array(json.loads(path.read_text(encoding="utf-8")), dtype=float)
        elif path.suffix == ".csv":
            data = np.loadtxt(path, delimiter=",", ndmin=2)
        else:
            raise UserError(f"--poses: {path}: read .npy, .json or .csv")
    except (ValueError, TypeError, RecursionError, OverflowError) as exc:
        raise UserError(f"--poses: {path}: not a list of poses ({str(exc)[:60]})") from None
    shape_ok = isinstance(data, np.ndarray) and (
        data.shape == (4, 4) or (data.ndim in (2, 3) and data.shape[1:] in ((16,), (4, 4)))
    )
    if not shape_ok or data.dtype.kind not in "iuf" or data.size == 0 or not np.all(np.isfinite(data)):
        raise UserError(f"--poses: {path}: expected finite 4×4 poses ((K, 4, 4), or 16 numbers a row)")
    poses = list(np.asarray(data, dtype=float).reshape(-1, 4, 4))
    for k, T in enumerate(poses):
        if not is_rigid(T):
            raise UserError(f"--poses: {path}: pose {k} is not a rigid transform")
    return poses


def rigid_pose(text: str, option: str) -> np.ndarray:
    """A 4×4 rigid transform from an option (16 numbers row-major, 12 without the last row, or JSON)."""
    values = numbers(text, option)
    if len(values) == 12:
        values += [0.0, 0.0, 0.0, 1.0]
    if len(values) != 16:
        raise UserError(f"{option}: expected 16 numbers (a 4×4 matrix, row-major), got {len(values)}")
    T = np.array(values).reshape(4, 4)
    if not is_rigid(T):
        raise UserError(f"{option}: not a rigid transform (an orthonormal rotation, last row 0 0 0 1)")
    return T


def is_rigid(T: np.ndarray) -> bool:
    R = T[:3, :3]
    orthonormal = np.abs(R.T @ R - np.eye(3)).max() <= 1e-6 and abs(np.linalg.det(R) - 1) <= 1e-6
    return bool(orthonormal and not np.abs(T[3] - [0, 0, 0, 1]).max())


def write_path(output: Path, robot: Robot, result) -> None:
    """The path's configurations into -o (written whole or not at all)."""

    def fill(handle: BinaryIO) -> None:
        if output.suffix == ".npz":
            np.savez(handle, q=result.q, waypoints=np.array(result.waypoints))
        elif output.suffix == ".json":
            data = {"joints": list(robot.joint_names), "q": result.q.tolist(), "waypoints": result.waypoints}
            handle.write(json.dumps(data).encode())
        else:
            header = ",".join(_csv_name(n) for n in robot.joint_names)
            rows = "\n".join(",".join(repr(float(v)) for v in row) for row in result.q)
            handle.write(f"{header}\n{rows}\n".encode())

    write_atomic(output, "-o", fill)


def write_atomic(output: Path, option: str, fill: Callable[[BinaryIO], None]) -> None:
    """Write ``output`` through a temporary file in its folder renamed into place, so it is there
    whole or not at all; a problem is a UserError naming ``option``."""
    import tempfile

    folder = output.absolute().parent
    if not folder.is_dir():
        raise UserError(f"{option}: {output}: no folder {folder}")
    try:
        with tempfile.NamedTemporaryFile("wb", dir=folder, suffix=output.suffix, delete=False) as handle:
            fill(handle)
        os.chmod(handle.name, 0o666 & ~_umask())  # as a file written by open() (the temporary's is 0600)
        os.replace(handle.name, output)
    except BaseException as exc:  # nothing half-written stays, whatever stopped the writing
        with contextlib.suppress(OSError, UnboundLocalError):
            os.unlink(handle.name)
        if isinstance(exc, OSError):
            raise UserError(f"{option}: cannot write {output}: {exc.strerror or exc}") from None
        raise


FIGURE_SUFFIXES = (".png", ".svg", ".pdf")


def output_path(path: Path | None, option: str, suffixes: tuple[str, ...]) -> Path | None:
    """An output file's name, checked before any work: one of ``suffixes``, in a folder that is."""
    if path is None:
        return None
    if path.suffix.lower() not in suffixes:
        raise UserError(f"{option}: {path}: write {' or '.join(suffixes)}")
    folder = path.absolute().parent
    if not folder.is_dir():
        raise UserError(f"{option}: {path}: no folder {folder}")
    if path.is_dir():
        raise UserError(f"{option}: {path}: a folder, not a file")
    import tempfile

    try:  # the folder takes a file (a read-only one, or /proc, says so now rather than after the work)
        with tempfile.NamedTemporaryFile(dir=folder, prefix=".ikgen-probe-"):
            pass
    except OSError as exc:
        raise UserError(f"{option}: cannot write to {folder}: {exc.strerror or exc}") from None
    return path


def figure_path(path: Path | None, option: str = "--plot") -> Path | None:
    """A figure's file name (its suffix names the format), checked before any work."""
    return output_path(path, option, FIGURE_SUFFIXES)


def write_figure(figure, output: Path, option: str = "--plot") -> None:
    """A matplotlib figure into ``output`` (format from the suffix), whole or not at all."""
    from .view.figures import save

    write_atomic(output, option, lambda handle: save(figure, handle, output.suffix.lower()[1:]))


def write_text(output: Path, option: str, text: str) -> None:
    """A text file (UTF-8), whole or not at all."""
    write_atomic(output, option, lambda handle: handle.write(text.encode("utf-8")))


def _umask() -> int:

    mask = os.umask(0)
    os.umask(mask)
    return mask


def _csv_name(name: str) -> str:
    """A joint name as a CSV header field: quoted, its quotes doubled (any text a spec allows)."""
    return '"' + name.replace('"', '""') + '"'


def numbers(text: str, option: str) -> list[float]:
    """The finite numbers in `text`: JSON (a number, or lists of them nested in any shape) or numbers
    separated by commas or spaces. JSON nested too deeply, numbers too large for a float and anything
    else are one-line errors."""
    try:
        data = json.loads(text)
    except RecursionError:
        raise UserError(f"{option}: JSON nested too deeply") from None
    except ValueError:  # not JSON (or an integer of thousands of digits): numbers separated by , or spaces
        data = text.replace(",", " ").split()
    try:
        values = [_number(v) for v in _flatten(data)]
    except (TypeError, ValueError, OverflowError):
        shown = text if len(text) <= 40 else text[:37] + "..."
        raise UserError(f"{option}: expected numbers, got {shown!r}") from None
    if not all(math.isfinite(v) for v in values):
        raise UserError(f"{option}: values must be finite")
    return values


def _number(v: object) -> float:
    """A JSON number or a numeric string as a float (true, null and mappings are not numbers)."""
    if isinstance(v, bool) or not isinstance(v, (int, float, str)):
        raise TypeError(f"not a number: {v!r}")
    return float(v)


def _flatten(data: object) -> list:
    """The leaves of nested lists, in order, without recursion."""
    leaves, stack = [], [data]
    while stack:
        item = stack.pop()
        if isinstance(item, list):
            stack.extend(reversed(item))
        else:
            leaves.append(item)
    return leaves


def parse_pose(pose: str | None, xyz, rpy, targets: int = 1) -> np.ndarray:
    """The target: a 4×4 from --pose (16 numbers, or 12 without the last row) or --xyz/--rpy; for a
    task with k target frames, --pose holds k such matrices one after the other (k, 4, 4)."""
    from .kinematics import rpy_matrix

    if pose is not None:
        if xyz is not None or rpy is not None:
            raise UserError("--pose: give either --pose or --xyz/--rpy, not both")
        values = numbers(pose, "--pose")
        if targets == 1 and len(values) == 12:
            values += [0.0, 0.0, 0.0, 1.0]
        if len(values) != 16 * targets:
            what = "a 4×4 matrix" if targets == 1 else f"{targets} 4×4 matrices, one per target frame"
            raise UserError(f"--pose: expected {16 * targets} numbers ({what}, row-major), got {len(values)}")
        return np.array(values).reshape(4, 4) if targets == 1 else np.array(values).reshape(targets, 4, 4)
    if targets != 1:
        raise UserError(f"--pose: this task reads {targets} target poses; give them all with --pose")
    if xyz is None:
        raise UserError("--pose: give the target as --pose or as --xyz (and --rpy)")
    T = np.eye(4)
    T[:3, 3] = _three(xyz, "--xyz")
    if rpy is not None:
        T[:3, :3] = rpy_matrix(*_three(rpy, "--rpy"))
    return T


def _three(fields, option: str) -> list[float]:
    values = numbers(" ".join(fields), option)
    if len(values) != 3:
        raise UserError(f"{option}: expected 3 numbers, got {len(values)}")
    return values


def rpy_angles(R: np.ndarray) -> tuple[float, float, float]:
    """URDF roll, pitch, yaw of R = Rz(y)·Ry(p)·Rx(r)."""
    p = math.atan2(-R[2, 0], math.hypot(R[0, 0], R[1, 0]))
    return math.atan2(R[2, 1], R[2, 2]), p, math.atan2(R[1, 0], R[0, 0])
