"""Import a serial chain of a URDF robot as an ikgen ``chain`` spec (``ikgen import``).

URDF places each joint's child link at ``child = parent · origin · motion(q)``, with
``origin = Trans(xyz) · RPY(rpy)``; the chain spec writes the same product joint by joint,
``F_i = F_{i-1} · Trans(xyz_i) · RPY(rpy_i)`` with the motion of joint i applied after F_i, and the
tool ``F_n · Trans(tool.xyz) · RPY(tool.rpy)``. Importing the joints from ``base`` to ``tip`` is then
a matter of folding the fixed joints into their neighbours: with the moving joints m_1 … m_n and
the fixed joints between them,

    origin'(m_i) = origin(fixed …) · origin(m_i)   (the fixed joints just before m_i, in order),
    tool         = origin(fixed …)                 (the fixed joints after m_n),

each folded transform written back as xyz + rpy by `rpy_from_matrix`. Continuous joints become
revolute joints without limits; mimic joints become passive joints (``mimic:``), which follow their
source; floating and planar joints are refused. The URDF is read
with yourdfpy (no meshes or other referenced files are opened). Every problem is one line,
``FILE: FIELD: reason``, as a `URDFImportError`.
"""

from __future__ import annotations

import contextlib
import difflib
import io
import logging
import math
import os
import re
import tempfile
import xml.etree.ElementTree as ElementTree
from collections.abc import Iterator
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import yaml

from ikgen.spec import (
    MAX_MAGNITUDE,
    ROBOT_NAME,
    ROBOT_NAME_LENGTH,
    SpecError,
    parse_yaml,
    robot_from_dict,
    unit,
)
from ikgen.tasks import TASK_DIMENSIONS

if TYPE_CHECKING:
    import yourdfpy

MOVING = {"revolute": "revolute", "continuous": "revolute", "prismatic": "prismatic"}
UNSUPPORTED = ("floating", "planar")
GIMBAL_TOL = 1e-14  # |cos(pitch)| below this is gimbal lock: yaw is set to 0
NOISE = 1e-15  # written numbers smaller than this in magnitude are rounding noise: written as 0


class URDFImportError(SpecError):
    """A URDF that cannot be imported; ``str()`` is one line ``FILE: FIELD: reason``.

    FIELD names what is wrong: ``joint 'j3'``, ``link 'l2'``, ``--base``, ``--tip``, ``name``,
    ``task``, or nothing for a file-level problem (unreadable file, invalid XML).
    """


# ---------------------------------------------------------------------------------------------
# Rotation matrix -> URDF roll, pitch, yaw.


def rpy_from_matrix(R: Any) -> tuple[float, float, float]:
    """URDF (roll, pitch, yaw) of a rotation R = Rz(yaw) · Ry(pitch) · Rx(roll), pitch in [-π/2, π/2].

    yaw = atan2(R10, R00), or 0 at gimbal lock (|cos pitch| = hypot(R00, R10) ≈ 0, where only
    roll ∓ yaw is defined). The yaw is then taken out: M = Rz(yaw)ᵀ · R = Ry(pitch) · Rx(roll) =
    [[cp, sp·sr, sp·cr], [0, cr, −sr], [−sp, cp·sr, cp·cr]], so roll = atan2(−M12, M11) and
    pitch = atan2(−R20, hypot(R00, R10)). Roll comes from entries of size ~1 after the yaw is
    removed, so Rz·Ry·Rx of the result matches R to rounding, right up to the lock.
    """
    R = np.asarray(R, dtype=float)
    cos_pitch = math.hypot(R[0, 0], R[1, 0])
    yaw = math.atan2(R[1, 0], R[0, 0]) if cos_pitch > GIMBAL_TOL else 0.0
    cy, sy = math.cos(yaw), math.sin(yaw)
    roll = math.atan2(sy * R[0, 2] - cy * R[1, 2], cy * R[1, 1] - sy * R[0, 1])
    pitch = math.atan2(-R[2, 0], cos_pitch)
    return roll + 0.0, pitch + 0.0, yaw + 0.0  # + 0.0 turns -0.0 into 0.0


# ---------------------------------------------------------------------------------------------
# Reading the URDF.


def _read_urdf(path: str | os.PathLike, label: str) -> tuple[yourdfpy.URDF, dict]:
    """The file parsed by yourdfpy (no scene graph, no meshes) and `_written_origins`; raise on bad input."""
    try:
        raw = Path(path).read_bytes()
    except FileNotFoundError:
        raise URDFImportError(label, "", "file not found") from None
    except OSError as exc:
        raise URDFImportError(label, "", f"cannot read file ({exc.strerror or exc})") from None
    origins = _written_origins(_check_xml(raw, label), label)
    try:
        import yourdfpy
    except ImportError:
        raise URDFImportError(label, "", "URDF import needs yourdfpy (pip install yourdfpy)") from None
    try:
        with _quiet():  # it logs lxml's complaints, then "Using different parsing approach."
            urdf = yourdfpy.URDF.load(
                io.BytesIO(raw),
                build_scene_graph=False,
                build_collision_scene_graph=False,
                load_meshes=False,
                load_collision_meshes=False,
            )
    except (ValueError, TypeError, KeyError, AttributeError, IndexError) as exc:
        raise URDFImportError(label, "", f"malformed URDF ({type(exc).__name__}: {exc})") from None
    return urdf, origins


@contextlib.contextmanager
def _quiet() -> Iterator[None]:
    """Within the block, no logger prints anything (yourdfpy logs from its submodules' loggers)."""
    previous = logging.root.manager.disable
    logging.disable(logging.CRITICAL)
    try:
        yield
    finally:
        logging.disable(previous)


def _check_xml(raw: bytes, label: str) -> ElementTree.Element:
    """The XML root, after checking it is a <robot> whose links and joints have what the parser needs.

    yourdfpy falls back to a recovering parser on broken XML and fails with a bare KeyError or
    AttributeError on a missing name, parent or child, so those are checked here first, as are
    duplicate joint names (yourdfpy would keep only the last).
    """
    try:
        root = ElementTree.fromstring(raw)
    except ElementTree.ParseError as exc:
        line, column = exc.position
        reason = str(exc).split(":")[0]
        raise URDFImportError(
            label, "", f"invalid XML at line {line}, column {column + 1}: {reason}"
        ) from None
    if root.tag != "robot":
        raise URDFImportError(label, "", f"expected a <robot> root element, got <{root.tag}>")
    if root.get("name") is None:
        raise URDFImportError(label, "", "<robot> has no name attribute")
    for i, link in enumerate(root.findall("link")):
        if link.get("name") is None:
            raise URDFImportError(label, f"link #{i + 1}", "no name attribute")
    seen = set()
    for i, joint in enumerate(root.findall("joint")):
        name = joint.get("name")
        if name is None:
            raise URDFImportError(label, f"joint #{i + 1}", "no name attribute")
        if name in seen:
            raise URDFImportError(label, f"joint {name!r}", "duplicate joint name")
        seen.add(name)
        for tag in ("parent", "child"):
            element = joint.find(tag)
            if element is None or element.get("link") is None:
                raise URDFImportError(label, f"joint {name!r}", f'no <{tag} link="..."/> element')
    return root


def _written_origins(root: ElementTree.Element, label: str) -> dict[str, dict[str, list[float]]]:
    """Each joint's <origin> xyz and rpy as written in the file (3 finite numbers each, default 0 0 0).

    Folding copies them exactly when a joint has nothing folded into it.
    """
    origins = {}
    for joint in root.findall("joint"):
        origin = joint.find("origin")
        attrib = {} if origin is None else origin.attrib
        origins[joint.get("name")] = {
            key: _three_numbers(attrib.get(key, "0 0 0"), label, f"joint {joint.get('name')!r}", key)
            for key in ("xyz", "rpy")
        }
    return origins


def _three_numbers(text: str, label: str, where: str, key: str) -> list[float]:
    try:
        values = [float(v) + 0.0 for v in text.split()]  # + 0.0 turns -0.0 into 0.0
    except ValueError:
        values = []
    if len(values) != 3 or not all(math.isfinite(v) for v in values):
        raise URDFImportError(label, where, f"origin {key} must be 3 finite numbers, got {text!r}")
    if max(map(abs, values)) > MAX_MAGNITUDE:
        raise URDFImportError(
            label, where, f"origin {key} must be at most 1e6 in magnitude (metres or radians), got {text!r}"
        )
    return values


# ---------------------------------------------------------------------------------------------
# The joints from base to tip.


def _chain_joints(urdf: yourdfpy.URDF, label: str, base: str, tip: str) -> list:
    """The URDF joints from `base` down to `tip`, in that order; raise if there is no such chain."""
    links = [link.name for link in urdf.robot.links]
    for option, link in (("--base", base), ("--tip", tip)):
        if link not in links:
            close = difflib.get_close_matches(link, links, n=1)
            hint = f" (did you mean {close[0]!r}?)" if close else ""
            raise URDFImportError(label, option, f"no link named {link!r}{hint}")
    if base == tip:
        raise URDFImportError(label, "--tip", f"same link as --base ({tip!r}): no chain between them")
    parents: dict[str, list] = {}
    for joint in urdf.robot.joints:
        parents.setdefault(joint.child, []).append(joint)
    up = _path_to_root(parents, tip, label)  # tip's parent joint first
    above = [joint.parent for joint in up]
    if base not in above:
        root = above[-1] if above else tip
        reason = f"link {tip!r} is not below --base {base!r} (the root above it is {root!r})"
        if tip in [joint.parent for joint in _path_to_root(parents, base, label)]:
            reason += f"; {base!r} is below {tip!r}: swap --base and --tip?"
        raise URDFImportError(label, "--tip", reason)
    chain = up[: above.index(base) + 1][::-1]
    if all(joint.type == "fixed" for joint in chain):
        names = ", ".join(repr(joint.name) for joint in chain)
        raise URDFImportError(
            label, "--tip", f"no moving joint between {base!r} and {tip!r} (only fixed joints: {names})"
        )
    return chain


def _path_to_root(parents: dict[str, list], link: str, label: str) -> list:
    """The joints from `link` up to the root of its tree, nearest first; raise on a loop or two parents."""
    path, seen = [], {link}
    while parents.get(link):
        if len(parents[link]) > 1:
            names = ", ".join(repr(joint.name) for joint in parents[link])
            raise URDFImportError(label, f"link {link!r}", f"child of several joints ({names}): not a tree")
        joint = parents[link][0]
        path.append(joint)
        link = joint.parent
        if link in seen:
            raise URDFImportError(label, f"link {link!r}", "the joints form a loop: not a tree")
        seen.add(link)
    return path


def _check_joint(joint: Any, label: str) -> None:
    """Refuse what the chain spec cannot express: floating, planar, unknown types, bad axis/limits."""
    where = f"joint {joint.name!r}"
    if joint.type in UNSUPPORTED:
        raise URDFImportError(label, where, f"{joint.type} joints are not supported")
    if joint.type != "fixed" and joint.type not in MOVING:
        expected = ", ".join([*MOVING, "fixed"])
        raise URDFImportError(label, where, f"unknown joint type {joint.type!r} (expected one of {expected})")
    if joint.type == "fixed":
        return
    axis = np.asarray(joint.axis, dtype=float)
    if axis.shape != (3,) or not np.isfinite(axis).all() or math.hypot(*axis) < NOISE:
        raise URDFImportError(
            label, where, f"axis must be 3 finite numbers, not all zero; got {axis.tolist()}"
        )
    if joint.type != "continuous":
        _limits(joint, label)


def _limits(joint: Any, label: str) -> list[float]:
    """[lower, upper] of a revolute or prismatic joint; a missing lower or upper is 0, as in URDF."""
    where = f"joint {joint.name!r}"
    if joint.limit is None:
        raise URDFImportError(
            label, where, f"{joint.type} joint has no <limit> (a joint without limits is type continuous)"
        )
    lower, upper = (0.0 if v is None else float(v) for v in (joint.limit.lower, joint.limit.upper))
    if not (math.isfinite(lower) and math.isfinite(upper)):
        raise URDFImportError(label, where, f"limits must be finite, got lower {lower:g}, upper {upper:g}")
    if max(abs(lower), abs(upper)) > MAX_MAGNITUDE:
        raise URDFImportError(
            label, where, f"limits must be at most 1e6 in magnitude, got lower {lower:g}, upper {upper:g}"
        )
    if lower >= upper:
        raise URDFImportError(label, where, f"limits reversed or empty: lower {lower:g} >= upper {upper:g}")
    return [lower, upper]


# ---------------------------------------------------------------------------------------------
# Folding into chain entries.


def _origin(joint: Any) -> np.ndarray:
    """The joint's 4×4 origin Trans(xyz) · RPY(rpy) (identity when <origin> is absent)."""
    return np.eye(4) if joint.origin is None else np.asarray(joint.origin, dtype=float)


def _number(x: float) -> float:
    """A plain float, with rounding noise below NOISE (and -0.0) written as 0.0."""
    x = float(x)
    return 0.0 if abs(x) < NOISE else x


def _pose(T: np.ndarray) -> dict[str, list[float]]:
    """{xyz, rpy} of a rigid transform T = Trans(xyz) · RPY(rpy)."""
    return {"xyz": [_number(v) for v in T[:3, 3]], "rpy": [_number(v) for v in rpy_from_matrix(T[:3, :3])]}


def _entry(joint: Any, name: str, pose: dict[str, list[float]], label: str) -> dict[str, Any]:
    """The chain entry of a moving joint whose folded origin is `pose`; the axis is normalised."""
    axis = np.asarray(joint.axis, dtype=float)
    entry: dict[str, Any] = {"name": name, "type": MOVING[joint.type], **pose}
    entry["axis"] = [_number(v) for v in unit(axis)]  # no overflow for an axis of 1e200
    if joint.type != "continuous":
        entry["limits"] = _limits(joint, label)
    return entry


def _fold(chain: list, names: list[str], written: dict, label: str) -> tuple[list[dict], dict]:
    """Chain entries and tool: the chain cut after each moving joint into segments, one pose each.

    A moving joint's segment is the fixed joints just before it and the joint itself; the
    segment after the last moving joint (fixed joints only, maybe none) is the tool.
    """
    entries, segment, moving = [], [], iter(names)
    for joint in chain:
        segment.append(joint)
        if joint.type != "fixed":
            entries.append(_entry(joint, next(moving), _segment_pose(segment, written), label))
            segment = []
    return entries, _segment_pose(segment, written)


def _segment_pose(segment: list, written: dict[str, dict[str, list[float]]]) -> dict[str, list[float]]:
    """{xyz, rpy} of T = origin(j_1) · … · origin(j_k): as written in the URDF for a single joint,
    else from the product (T = I, all zeros, for an empty segment)."""
    if len(segment) == 1:
        return {key: list(values) for key, values in written[segment[0].name].items()}
    T = np.eye(4)
    for joint in segment:
        T = T @ _origin(joint)
    return _pose(T)


def _robot_identifier(name: str) -> str:
    """`name` lower-cased with every run of other characters as '_', so it matches ROBOT_NAME, and cut
    to ROBOT_NAME_LENGTH characters."""
    text = re.sub(r"[^a-z0-9]+", "_", name.lower()).strip("_") or "robot"
    text = text if text[0].isalpha() else f"robot_{text}"
    return text[:ROBOT_NAME_LENGTH].rstrip("_")


def _joint_identifier(name: str) -> str:
    """`name` with every other character as '_', so it matches JOINT_NAME."""
    text = re.sub(r"[^A-Za-z0-9_]", "_", name) or "j"
    return f"j_{text}" if text[0].isdigit() else text


def _joint_names(chain: list) -> tuple[list[str], dict[str, str]]:
    """Spec names of the moving joints (unique, matching JOINT_NAME) and the ones that had to change."""
    names, renamed = [], {}
    for joint in (j for j in chain if j.type != "fixed"):
        stem = name = _joint_identifier(joint.name)
        k = 2
        while name in names:
            name, k = f"{stem}_{k}", k + 1
        names.append(name)
        if name != joint.name:
            renamed[joint.name] = name
    return names, renamed


def _robot_name(name: str | None, urdf_name: str, label: str) -> str:
    if name is None:
        return _robot_identifier(urdf_name)
    if not ROBOT_NAME.fullmatch(name):
        raise URDFImportError(label, "name", f"must match {ROBOT_NAME.pattern}, got {name!r}")
    if len(name) > ROBOT_NAME_LENGTH:
        raise URDFImportError(label, "name", f"at most {ROBOT_NAME_LENGTH} characters, got {len(name)}")
    return name


def _check_task(task: str, n: int, base: str, tip: str, label: str, passive: int = 0) -> None:
    if task not in TASK_DIMENSIONS:
        raise URDFImportError(
            label, "task", f"unknown task {task!r} (expected one of {', '.join(TASK_DIMENSIONS)})"
        )
    if n - passive < TASK_DIMENSIONS[task]:
        fitting = ", ".join(t for t, m in TASK_DIMENSIONS.items() if m <= n - passive) or "none"
        mimic = f" ({passive} of them mimic joints, which follow others)" if passive else ""
        raise URDFImportError(
            label,
            "task",
            f"the chain from {base!r} to {tip!r} has {n} moving joint{'s' if n != 1 else ''}{mimic}, fewer "
            f"{'free ones ' if passive else ''}than the {TASK_DIMENSIONS[task]} that {task} constrains "
            f"(tasks that fit: {fitting})",
        )


def _mimic(chain: list, names: list[str], label: str) -> dict[str, dict[str, Any]]:
    """{spec joint name: mimic entry} for the chain's mimic joints, q = multiplier·q_source + offset.

    The source must be a moving joint of the chain that is not itself a mimic joint.
    """
    moving = [j for j in chain if j.type != "fixed"]
    spec_name = {j.name: n for j, n in zip(moving, names, strict=True)}
    out = {}
    for joint, name in zip(moving, names, strict=True):
        if joint.mimic is None:
            continue
        source = next((j for j in moving if j.name == joint.mimic.joint), None)
        where = f"joint {joint.name!r}"
        if source is None:
            raise URDFImportError(
                label,
                where,
                f"mimics {joint.mimic.joint!r}, which is not a moving joint between base and tip",
            )
        if source.mimic is not None:
            raise URDFImportError(label, where, f"mimics {source.name!r}, itself a mimic joint")
        multiplier = 1.0 if joint.mimic.multiplier is None else float(joint.mimic.multiplier)
        offset = 0.0 if joint.mimic.offset is None else float(joint.mimic.offset)
        if not max(abs(multiplier), abs(offset)) <= MAX_MAGNITUDE:  # also false for nan
            raise URDFImportError(
                label,
                where,
                f"mimic multiplier and offset must be finite and at most 1e6 in magnitude, "
                f"got {multiplier:g} and {offset:g}",
            )
        out[name] = {"joints": [spec_name[source.name]], "multipliers": [multiplier], "offset": offset}
    return out


# ---------------------------------------------------------------------------------------------
# Public API.


def urdf_to_spec(
    path: str | os.PathLike,
    base: str,
    tip: str,
    name: str | None = None,
    *,
    task: str = "transform6d",
) -> dict[str, Any]:
    """The chain spec (a plain dict, ready for `write_spec`) of the joints from link `base` to link `tip`.

    `name` defaults to the URDF robot name, lower-cased with other characters turned into '_'.
    Joint names that do not match ikgen's JOINT_NAME are changed the same way (and listed in the
    description). `task` must not constrain more dimensions than there are moving joints. The
    result is checked with `ikgen.spec.robot_from_dict` before it is returned. Raises
    `URDFImportError` on any problem.
    """
    label = os.fspath(path)
    urdf, origins = _read_urdf(path, label)
    chain = _chain_joints(urdf, label, base, tip)
    for joint in chain:
        _check_joint(joint, label)
    names, renamed = _joint_names(chain)
    mimic = _mimic(chain, names, label)
    _check_task(task, len(names), base, tip, label, passive=len(mimic))
    entries, tool = _fold(chain, names, origins, label)
    for entry in entries:  # a mimic joint is a passive one: it follows its source
        if entry["name"] in mimic:
            entry["mimic"] = mimic[entry["name"]]
    file = os.path.basename(label)
    description = f"{urdf.robot.name} from link {base} to link {tip} ({len(names)} joints)."
    if renamed:
        description += " Renamed URDF joints " + ", ".join(f"{a} -> {b}" for a, b in renamed.items()) + "."
    spec = {
        "name": _robot_name(name, urdf.robot.name, label),
        "description": description,
        "source": f"imported from {file}, base link {base!r}, tip link {tip!r}",
        "task": task,
        "chain": entries,
        "tool": tool,
    }
    try:
        robot_from_dict(spec, source=label)
    except SpecError as exc:  # a bug here, not in the URDF: still one line naming the file
        raise URDFImportError(label, exc.path, f"imported spec is invalid: {exc.reason}") from None
    return spec


HEADER = (
    "# Generated by `ikgen import` (source names the URDF file and the base and tip links).\n"
    "# Fixed joints are folded into the next joint's xyz/rpy, or into tool after the last one.\n"
)


class _Flow(dict):
    """A mapping written on one line (a chain entry, the tool)."""


class _Dumper(yaml.SafeDumper):
    """SafeDumper writing lists of numbers and `_Flow` mappings in flow style, the rest in block style."""

    def increase_indent(self, flow: bool = False, indentless: bool = False) -> None:
        super().increase_indent(flow, False)  # block lists indented under their key: "  - ..."

    def represent_list(self, data: list) -> yaml.Node:
        flat = all(isinstance(v, (int, float)) for v in data)
        return self.represent_sequence("tag:yaml.org,2002:seq", data, flow_style=flat or None)


_Dumper.add_representer(list, _Dumper.represent_list)
_Dumper.add_representer(
    _Flow, lambda dumper, data: dumper.represent_mapping("tag:yaml.org,2002:map", data, flow_style=True)
)


def _yaml_text(spec: dict[str, Any]) -> str:
    """The spec as YAML: a fixed header comment, then one `yaml.dump` of the whole mapping (so any
    name or file name, with newlines, quotes, ``#`` or ``: `` in it, is quoted as YAML needs), one
    flow line per chain joint, floats at repr precision.

    Text is written as UTF-8 unless PyYAML would then not read it back the same (it writes a NEL,
    U+0085, raw and reads it as a line break): then every non-ASCII character is escaped.
    """
    doc = {key: _Flow(value) if key == "tool" else value for key, value in spec.items()}
    if "chain" in doc:
        doc["chain"] = [_Flow(entry) for entry in doc["chain"]]
    for allow_unicode in (True, False):
        body = yaml.dump(doc, Dumper=_Dumper, sort_keys=False, allow_unicode=allow_unicode, width=math.inf)
        if parse_yaml(body, "<import>") == spec:
            break
    return HEADER + body


def missing_folders(folder: Path) -> list[Path]:
    """The folders from `folder` up that do not exist yet, deepest first (what mkdir -p would make)."""
    missing = []
    for p in (folder, *folder.parents):
        if p.exists() or p.is_symlink():
            break
        missing.append(p)
    return missing


def remove_empty(folders: list[Path]) -> None:
    """Remove each folder (deepest first) if it exists and is empty; keep going past any failure."""
    for p in folders:
        with contextlib.suppress(OSError):
            p.rmdir()


def _write_atomic(path: Path, text: str) -> None:
    """Write to a temporary file in the same folder, then os.replace it: all of `text` or nothing
    (and, on failure, no folder that was made for it)."""
    made = missing_folders(path.parent)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    except BaseException:
        remove_empty(made)
        raise
    try:
        with os.fdopen(fd, "w", encoding="utf-8", newline="\n") as fh:
            fh.write(text)
            fh.flush()
            os.fsync(fh.fileno())
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # mkstemp makes files private; a spec is not
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        remove_empty(made)
        raise


def write_spec(spec: dict[str, Any], out: str | os.PathLike | None = None) -> str:
    """The YAML text of `spec` (as from `urdf_to_spec`); also written atomically to `out` if given.

    The text starts with a fixed comment; the ``source`` field names the URDF file and the base and
    tip links. It loads back (`ikgen.spec.load_spec`) to the same values: strings are quoted by the
    YAML dumper and numbers written at repr precision. Missing folders of `out` are created; a
    write failure raises OSError and leaves any existing `out` untouched, and no folder it made.
    """
    text = _yaml_text(spec)
    if out is not None:
        _write_atomic(Path(out), text)
    return text
