"""URDF import: the chain spec has the URDF's own forward kinematics, and bad chains are refused."""

from __future__ import annotations

import math
import os
import tempfile
import xml.etree.ElementTree as ElementTree
from pathlib import Path

import numpy as np
import pytest
import yaml
import yourdfpy
from hypothesis import example, given, settings
from hypothesis import strategies as st

from ikgen.kinematics import fk, rpy_matrix
from ikgen.spec import SpecError, load_spec, robot_from_dict
from ikgen.tasks import TASK_DIMENSIONS
from ikgen.urdf import URDFImportError, rpy_from_matrix, urdf_to_spec, write_spec

DATA = Path(__file__).parent / "data" / "urdf"
ARM = DATA / "arm6.urdf"
GANTRY = DATA / "gantry.urdf"
REJECTS = DATA / "rejects.urdf"
TOL = 1e-12

# (file, base, tip, the URDF's moving joints from base to tip)
CHAINS = {
    "arm6": (
        ARM,
        "world",
        "tool0",
        ["shoulder_pan", "shoulder_lift", "elbow", "wrist-1", "wrist-2", "wrist-3"],
    ),
    "arm6_from_base_link": (
        ARM,
        "base_link",
        "flange",
        ["shoulder_pan", "shoulder_lift", "elbow", "wrist-1", "wrist-2", "wrist-3"],
    ),
    "gantry": (GANTRY, "floor", "wrist_c", ["x", "y", "z", "a", "b", "c"]),
}


# ---------------------------------------------------------------------------------------------
# Reference forward kinematics of the URDF itself.


def _rpy(r: float, p: float, y: float) -> np.ndarray:
    """Rz(y) · Ry(p) · Rx(r) from the elementary matrices (independent of ikgen.kinematics)."""
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    Rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    Ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    Rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return Rz @ Ry @ Rx


def _homogeneous(R: np.ndarray | None = None, p=(0.0, 0.0, 0.0)) -> np.ndarray:
    T = np.eye(4)
    T[:3, :3] = np.eye(3) if R is None else R
    T[:3, 3] = p
    return T


def _numbers(element: ElementTree.Element | None, key: str, default: str) -> list[float]:
    return [float(v) for v in (default if element is None else element.get(key, default)).split()]


def fk_matrices(path: Path, base: str, tip: str, q: dict[str, float]) -> np.ndarray:
    """T_base_tip = Π origin_j · motion_j(q_j) over the joints from base to tip, read with ElementTree.

    origin = Trans(xyz) · RPY(rpy); motion = Rot(â, q) (revolute, continuous) or Trans(â q)
    (prismatic), â the unit axis; joints not in `q` (fixed) do not move.
    """
    joints = {j.find("child").get("link"): j for j in ElementTree.parse(path).getroot().findall("joint")}
    T, link = np.eye(4), tip
    while link != base:
        joint = joints[link]
        origin = joint.find("origin")
        xyz, rpy = _numbers(origin, "xyz", "0 0 0"), _numbers(origin, "rpy", "0 0 0")
        axis = np.array(_numbers(joint.find("axis"), "xyz", "1 0 0"))
        axis /= np.linalg.norm(axis)
        motion = np.eye(4)
        if joint.get("type") in ("revolute", "continuous"):
            motion = _homogeneous(_rodrigues(axis, q[joint.get("name")]))
        elif joint.get("type") == "prismatic":
            motion = _homogeneous(p=axis * q[joint.get("name")])
        T = _homogeneous(_rpy(*rpy), xyz) @ motion @ T
        link = joint.find("parent").get("link")
    return T


def _rodrigues(k: np.ndarray, angle: float) -> np.ndarray:
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + math.sin(angle) * K + (1 - math.cos(angle)) * K @ K


def fk_yourdfpy(path: Path, base: str, tip: str, q: dict[str, float]) -> np.ndarray:
    """yourdfpy's own FK (scene graph, no meshes): T_base_tip = get_transform(tip, base).

    yourdfpy moves a prismatic joint by q · axis without normalising the axis (urdfdom, and the
    import, normalise it), so such a joint is given q / |axis|.
    """
    urdf = yourdfpy.URDF.load(str(path), build_scene_graph=True, load_meshes=False)
    cfg = {}
    for name, value in q.items():
        joint = urdf.joint_map[name]
        cfg[name] = value / np.linalg.norm(joint.axis) if joint.type == "prismatic" else value
    urdf.update_cfg(cfg)
    return urdf.get_transform(frame_to=tip, frame_from=base)


def random_q(names: list[str], spec: dict, rng: np.random.Generator) -> dict[str, float]:
    """A random value per moving joint, inside its limits (or within ±π for a continuous joint)."""
    q = {}
    for name, entry in zip(names, spec["chain"], strict=True):
        lo, hi = entry.get("limits", (-math.pi, math.pi))
        q[name] = float(rng.uniform(lo, hi))
    return q


# ---------------------------------------------------------------------------------------------
# rpy_from_matrix


def _random_rotation(rng: np.random.Generator) -> np.ndarray:
    """A uniformly random rotation, from a normalised Gaussian quaternion (w, x, y, z)."""
    w, x, y, z = (q := rng.normal(size=4)) / np.linalg.norm(q)
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


def _signed_permutations() -> list[np.ndarray]:
    """The 24 rotations that map axes to axes (every 90° and 180° case, 8 of them at gimbal lock)."""
    out = []
    for perm in ([0, 1, 2], [0, 2, 1], [1, 0, 2], [1, 2, 0], [2, 0, 1], [2, 1, 0]):
        for signs in np.ndindex(2, 2, 2):
            R = np.zeros((3, 3))
            for row, (col, s) in enumerate(zip(perm, signs, strict=True)):
                R[row, col] = -1.0 if s else 1.0
            if np.linalg.det(R) > 0:
                out.append(R)
    return out


def _check_rpy(R: np.ndarray) -> tuple[float, float, float]:
    r, p, y = rpy_from_matrix(R)
    assert abs(p) <= math.pi / 2 + 1e-15
    assert max(abs(r), abs(y)) <= math.pi
    assert np.abs(rpy_matrix(r, p, y) - R).max() < TOL
    return r, p, y


def test_rpy_round_trip_random_rotations():
    rng = np.random.default_rng(7)
    for _ in range(2000):
        _check_rpy(_random_rotation(rng))


def test_rpy_round_trip_axis_aligned_rotations():
    rotations = _signed_permutations()
    assert len(rotations) == 24
    locked = 0
    for R in rotations:
        _, p, y = _check_rpy(R)
        if abs(abs(p) - math.pi / 2) < 1e-12:
            locked += 1
            assert y == 0.0  # the convention at gimbal lock
    assert locked == 8


@pytest.mark.parametrize("pitch", [math.pi / 2, -math.pi / 2])
def test_rpy_gimbal_lock(pitch):
    rng = np.random.default_rng(11)
    for r, y in rng.uniform(-math.pi, math.pi, size=(200, 2)):
        r_, p_, y_ = _check_rpy(rpy_matrix(r, pitch, y))
        assert y_ == 0.0 and p_ == pytest.approx(pitch, abs=1e-7)


@pytest.mark.parametrize("offset", [1e-15, 1e-12, 1e-9, 1e-7, 1e-5, 1e-3])
def test_rpy_near_gimbal_lock(offset):
    rng = np.random.default_rng(13)
    for r, y in rng.uniform(-math.pi, math.pi, size=(200, 2)):
        for pitch in (math.pi / 2 - offset, -math.pi / 2 + offset):
            _check_rpy(rpy_matrix(r, pitch, y))


def test_rpy_recovers_angles_away_from_lock():
    rng = np.random.default_rng(17)
    for r, p, y in rng.uniform([-3, -1.5, -3], [3, 1.5, 3], size=(500, 3)):
        assert np.allclose(rpy_from_matrix(rpy_matrix(r, p, y)), (r, p, y), atol=1e-12)
    assert rpy_from_matrix(np.eye(3)) == (0.0, 0.0, 0.0)
    negative_zeros = np.array([[1.0, -0.0, -0.0], [-0.0, 1.0, -0.0], [-0.0, -0.0, 1.0]])
    assert all(math.copysign(1, v) > 0 for v in rpy_from_matrix(negative_zeros))


# ---------------------------------------------------------------------------------------------
# The imported chain


@pytest.mark.parametrize("chain", list(CHAINS))
def test_fk_matches_the_urdf(chain):
    path, base, tip, names = CHAINS[chain]
    spec = urdf_to_spec(path, base, tip)
    robot = robot_from_dict(spec)
    assert robot.dof == len(names)
    rng = np.random.default_rng(3)
    for _ in range(25):
        q = random_q(names, spec, rng)
        T = fk(robot, list(q.values()))
        assert np.abs(T - fk_matrices(path, base, tip, q)).max() < TOL
        assert np.abs(T - fk_yourdfpy(path, base, tip, q)).max() < TOL


def test_arm_entries():
    spec = urdf_to_spec(ARM, "world", "tool0")
    chain = spec["chain"]
    assert [j["name"] for j in chain] == [
        "shoulder_pan",
        "shoulder_lift",
        "elbow",
        "wrist_1",
        "wrist_2",
        "wrist_3",
    ]
    assert [j["type"] for j in chain] == ["revolute"] * 6
    # URDF limits carried over; the continuous joint has none.
    assert chain[0]["limits"] == [-2.9, 2.9]
    assert chain[3]["limits"] == [-3.07, -0.07]
    assert chain[5]["limits"] == [-0.0175, 3.75]
    assert "limits" not in chain[4]
    # Axes normalised: 0 0 2 and 1 1 0.
    assert chain[3]["axis"] == [0.0, 0.0, 1.0]
    assert chain[4]["axis"] == pytest.approx([math.sqrt(0.5), math.sqrt(0.5), 0.0], abs=1e-15)
    # Joints with nothing folded in keep the URDF's numbers exactly.
    assert chain[1]["rpy"] == [-1.5707963267948966, 0.0, 0.0]
    assert chain[2]["xyz"] == [0.0, -0.316, 0.0]
    # world_to_base folds into the first joint: Trans(0.5, -0.2, 0.1) · Rz(0.7) · Trans(0, 0, 0.333).
    assert chain[0]["xyz"] == pytest.approx([0.5, -0.2, 0.433], abs=1e-15)
    assert chain[0]["rpy"] == pytest.approx([0.0, 0.0, 0.7], abs=1e-15)
    # Two fixed joints after wrist-3 fold into the tool.
    T = _homogeneous(_rpy(math.pi, 0, 0), (0.088, 0, 0.107)) @ _homogeneous(
        _rpy(0, 0, -math.pi / 4), (0, 0.01, 0.1034)
    )
    tool = _homogeneous(_rpy(*spec["tool"]["rpy"]), spec["tool"]["xyz"])
    assert np.abs(tool - T).max() < TOL
    assert spec["name"] == "test_arm_6r"
    assert spec["task"] == "transform6d"
    assert spec["description"] == (
        "Test-Arm 6R from link world to link tool0 (6 joints). "
        "Renamed URDF joints wrist-1 -> wrist_1, wrist-2 -> wrist_2, wrist-3 -> wrist_3."
    )
    assert spec["source"] == "imported from arm6.urdf, base link 'world', tip link 'tool0'"


def test_fixed_joint_between_moving_joints_folds_into_the_next_origin():
    spec = urdf_to_spec(ARM, "world", "tool0")
    elbow_offset = _homogeneous(_rpy(0.3, math.pi / 2, -0.2), (0.0825, 0, 0.01))
    wrist_origin = _homogeneous(_rpy(0.1, -0.4, 2.5), (0.02, 0.03, 0.2))
    entry = spec["chain"][3]
    assert (
        np.abs(_homogeneous(rpy_matrix(*entry["rpy"]), entry["xyz"]) - elbow_offset @ wrist_origin).max()
        < TOL
    )


def test_gantry_entries():
    spec = urdf_to_spec(GANTRY, "floor", "wrist_c", name="my_gantry")
    chain = spec["chain"]
    assert spec["name"] == "my_gantry"
    assert [j["type"] for j in chain] == ["prismatic"] * 3 + ["revolute"] * 3
    assert chain[0]["axis"] == [1.0, 0.0, 0.0]  # <axis> absent: URDF's default
    assert chain[1]["axis"] == [0.0, 1.0, 0.0]  # 0 2 0 normalised
    assert chain[1]["limits"] == [-0.8, 0.8]  # metres along the unit axis, unchanged
    assert chain[2]["rpy"] == [0.1, 0.2, 0.3]  # nothing folded in: copied, not via a matrix
    assert chain[5]["limits"] == [0.0, 3.0]  # a missing lower limit is 0, as in URDF
    assert "limits" not in chain[3]
    assert spec["tool"] == {"xyz": [0.0, 0.0, 0.0], "rpy": [0.0, 0.0, 0.0]}


def test_sub_chain_and_task():
    spec = urdf_to_spec(ARM, "link3", "link5", task="translation_xy2d")
    assert [j["name"] for j in spec["chain"]] == ["wrist_1", "wrist_2"]
    robot = robot_from_dict(spec)
    q = {"wrist-1": -1.0, "wrist-2": 0.4}
    assert np.abs(fk(robot, list(q.values())) - fk_matrices(ARM, "link3", "link5", q)).max() < TOL


# ---------------------------------------------------------------------------------------------
# write_spec


def test_write_spec_round_trip(tmp_path):
    spec = urdf_to_spec(ARM, "world", "tool0")
    out = tmp_path / "specs" / "arm.yaml"
    text = write_spec(spec, out)
    assert out.read_text(encoding="utf-8") == text
    assert text.startswith("# Generated by `ikgen import`")
    assert "\nsource: imported from arm6.urdf, base link 'world', tip link 'tool0'\n" in text
    assert yaml.safe_load(text) == spec  # every float written at repr precision
    from_file, in_memory = load_spec(out), robot_from_dict(spec)
    for key in ("H", "P", "R_tool"):
        assert np.array_equal(getattr(from_file, key), getattr(in_memory, key))
    rng = np.random.default_rng(5)
    names = CHAINS["arm6"][3]
    for _ in range(10):
        q = random_q(names, spec, rng)
        assert np.abs(fk(from_file, list(q.values())) - fk_yourdfpy(ARM, "world", "tool0", q)).max() < TOL
    assert [p.name for p in out.parent.iterdir()] == ["arm.yaml"]  # no temporary file left
    assert (out.stat().st_mode & 0o777) == 0o666 & ~_umask()


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def test_write_spec_without_out_writes_nothing(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    text = write_spec(urdf_to_spec(GANTRY, "floor", "wrist_c"), None)
    assert "chain:\n  - {name: x, type: prismatic" in text
    assert list(tmp_path.iterdir()) == []


def test_write_spec_is_atomic(tmp_path, monkeypatch):
    out = tmp_path / "arm.yaml"
    out.write_text("old contents\n")

    def fail(src, dst):
        raise OSError("disk full")

    monkeypatch.setattr(os, "replace", fail)
    with pytest.raises(OSError, match="disk full"):
        write_spec(urdf_to_spec(ARM, "world", "tool0"), out)
    assert out.read_text() == "old contents\n"
    assert [p.name for p in tmp_path.iterdir()] == ["arm.yaml"]


def test_write_spec_quotes_yaml_keywords():
    spec = urdf_to_spec(ARM, "link3", "link5", task="translation_xy2d")
    spec["chain"][0]["name"] = "on"  # YAML 1.1 would read a bare on as true
    spec["description"] = "x: y # not a comment"
    assert yaml.safe_load(write_spec(spec, None)) == spec


# ---------------------------------------------------------------------------------------------
# Rejections: one line FILE: FIELD: reason, naming the joint or link.


def _error(path, base, tip, **kwargs) -> str:
    with pytest.raises(URDFImportError) as info:
        urdf_to_spec(path, base, tip, **kwargs)
    message = str(info.value)
    assert "\n" not in message
    assert isinstance(info.value, SpecError)
    return message


@pytest.mark.parametrize(
    "tip, expected",
    [
        (
            "mimic_tip",
            "task: the chain from 'base' to 'mimic_tip' has 2 moving joints (1 of them mimic joints, "
            "which follow others), fewer free ones than the 2 that translation_xy2d constrains "
            "(tasks that fit: plane)",
        ),
        ("floating_tip", "joint 'drifter': floating joints are not supported"),
        ("planar_tip", "joint 'slider_plane': planar joints are not supported"),
        ("island", "--tip: link 'island' is not below --base 'base' (the root above it is 'island')"),
        ("tool9", "--tip: no link named 'tool9'"),
        ("base", "--tip: same link as --base ('base'): no chain between them"),
        ("bracket", "--tip: no moving joint between 'base' and 'bracket' (only fixed joints: 'bolt')"),
    ],
)
def test_rejected_chains(tip, expected):
    assert _error(REJECTS, "base", tip, task="translation_xy2d") == f"{REJECTS}: {expected}"


def test_unknown_base_suggests_a_name():
    assert _error(ARM, "base_lnk", "tool0").endswith(
        "--base: no link named 'base_lnk' (did you mean 'base_link'?)"
    )


def test_tip_above_base_suggests_swapping():
    message = _error(ARM, "link4", "link2")
    assert "--tip: link 'link2' is not below --base 'link4'" in message
    assert "swap --base and --tip" in message


def test_off_chain_joints_are_not_checked():
    # The arm has a mimic finger on link6; a chain that does not include it imports fine.
    assert len(urdf_to_spec(ARM, "world", "tool0")["chain"]) == 6


def test_mimic_joints_become_passive_joints():
    """The finger mimics wrist-3 (×0.01): a passive joint, one more equation of the task."""
    spec = urdf_to_spec(ARM, "world", "finger")
    finger = spec["chain"][-1]
    assert finger["mimic"] == {"joints": ["wrist_3"], "multipliers": [0.01], "offset": 0.0}
    robot = robot_from_dict(spec, "arm6.yaml")
    assert robot.couplings == [(6, ((5, 0.01),), 0.0)] and robot.task_dimension == 7
    q = robot.coupled([0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.0])
    assert q[6] == pytest.approx(0.006)


def test_too_few_joints_for_the_task():
    message = _error(REJECTS, "base", "arm")
    assert message.startswith(
        f"{REJECTS}: task: the chain from 'base' to 'arm' has 1 moving joint, fewer than the 6"
    )
    assert _error(ARM, "world", "tool0", task="pose9d").endswith(
        f"task: unknown task 'pose9d' (expected one of {', '.join(TASK_DIMENSIONS)})"
    )


def test_bad_name():
    assert _error(ARM, "world", "tool0", name="Arm-1").endswith(
        "name: must match [a-z][a-z0-9_]*, got 'Arm-1'"
    )
    assert _error(ARM, "world", "tool0", name="a" * 65).endswith("name: at most 64 characters, got 65")


def test_a_long_robot_name_is_cut_to_a_file_name_that_fits(tmp_path):
    """The robot's name starts every generated file's name: a URDF's 3000-character name is cut."""
    path = tmp_path / "long.urdf"
    links = "".join(f'<link name="{c}"/>' for c in "abcd")
    joint = '<joint name="j{}" type="continuous"><parent link="{}"/><child link="{}"/></joint>'
    joints = "".join(joint.format(k, a, b) for k, (a, b) in enumerate(["ab", "bc", "cd"]))
    path.write_text(f'<robot name="{"Arm " * 750}">{links}{joints}</robot>')
    spec = urdf_to_spec(path, "a", "d", task="translation3d")
    assert spec["name"] == ("arm_" * 16)[:64].rstrip("_") and len(spec["name"]) <= 64


ROBOT = '<robot name="r"><link name="a"/><link name="b"/>{joint}</robot>'
JOINT = '<joint name="j" type="{type}"><parent link="a"/><child link="b"/>{body}</joint>'
LIMIT = '<limit lower="-1" upper="1" effort="1" velocity="1"/>'


@pytest.mark.parametrize(
    "text, expected",
    [
        ("<robot name='r'><link name='a'></robot>", ": invalid XML at line 1, column "),
        ("<rob name='r'/>", ": expected a <robot> root element, got <rob>"),
        (
            ROBOT.format(joint=JOINT.format(type="revolute", body="")),
            ": joint 'j': revolute joint has no <limit>",
        ),
        (
            ROBOT.format(
                joint=JOINT.format(
                    type="prismatic", body='<limit lower="1" upper="0" effort="1" velocity="1"/>'
                )
            ),
            ": joint 'j': limits reversed or empty: lower 1 >= upper 0",
        ),
        (
            ROBOT.format(joint=JOINT.format(type="revolute", body='<axis xyz="0 0 0"/>' + LIMIT)),
            ": joint 'j': axis must be 3 finite numbers, not all zero; got [0.0, 0.0, 0.0]",
        ),
        (ROBOT.format(joint=JOINT.format(type="hinge", body="")), ": joint 'j': unknown joint type 'hinge'"),
        (
            ROBOT.format(joint=JOINT.format(type="continuous", body='<origin xyz="0 nan 0"/>')),
            ": joint 'j': origin xyz must be 3 finite numbers, got '0 nan 0'",
        ),
        (
            ROBOT.format(joint=JOINT.format(type="continuous", body='<origin rpy="0 1"/>')),
            ": joint 'j': origin rpy must be 3 finite numbers, got '0 1'",
        ),
        (
            ROBOT.format(joint='<joint name="j" type="fixed"><child link="b"/></joint>'),
            ": joint 'j': no <parent link=\"...\"/> element",
        ),
        (
            ROBOT.format(joint=JOINT.format(type="continuous", body="") * 2),
            ": joint 'j': duplicate joint name",
        ),
        (
            ROBOT.format(joint=JOINT.format(type="continuous", body="") * 2).replace('"j"', '"k"', 1),
            ": link 'b': child of several joints ('k', 'j'): not a tree",
        ),
    ],
)
def test_malformed_urdf(tmp_path, text, expected):
    path = tmp_path / "bad.urdf"
    path.write_text(text)
    assert _error(path, "a", "b", task="translation_xy2d").startswith(str(path) + expected)


def test_missing_file(tmp_path):
    assert _error(tmp_path / "none.urdf", "a", "b") == f"{tmp_path / 'none.urdf'}: file not found"


def test_sanitised_names(tmp_path):
    path = tmp_path / "odd.urdf"
    links = "".join(f'<link name="{c}"/>' for c in "abcd")
    joint = '<joint name="{}" type="continuous"><parent link="{}"/><child link="{}"/></joint>'
    joints = "".join(
        joint.format(*names) for names in [("1st", "a", "b"), ("a.b", "b", "c"), ("a-b", "c", "d")]
    )
    path.write_text(f'<robot name="9 Axis-Bot!">{links}{joints}</robot>')
    spec = urdf_to_spec(path, "a", "d", task="translation3d")
    assert spec["name"] == "robot_9_axis_bot"
    assert [j["name"] for j in spec["chain"]] == ["j_1st", "a_b", "a_b_2"]


# ---------------------------------------------------------------------------------------------
# Hostile names and numbers: the written spec loads back to the same values.


_NASTY = ["\n", "\r", "\t", "\x85", "\u2028", "#", ": ", "*/", "'", '"', "&", "<", "- ", "{", "]", "ü", "…"]


def _strings(chars: st.SearchStrategy[str], max_size: int, no: str = "") -> st.SearchStrategy[str]:
    """Strings of `chars` and of the fragments in _NASTY (some longer than one character) without `no`."""
    nasty = [f for f in _NASTY if not set(f) & set(no)]
    return st.lists(chars | st.sampled_from(nasty), min_size=1, max_size=max_size).map("".join)


_NAMES = _strings(st.characters(blacklist_categories=("Cs", "Cc", "Cn", "Co")), 12)
_FILE_NAMES = _strings(
    st.characters(blacklist_categories=("Cs", "Cn"), blacklist_characters="/\x00"), 30, no="/"
).filter(lambda s: s not in (".", "..") and len(os.fsencode(s)) < 200)


def _two_joint_urdf(robot: str, links: list[str], joints: list[str]) -> bytes:
    """A URDF with links[0] -j0 (revolute)-> links[1] -j1 (continuous)-> links[2], built by ElementTree
    (which escapes every name as XML needs)."""
    root = ElementTree.Element("robot", name=robot)
    for link in links:
        ElementTree.SubElement(root, "link", name=link)
    for k, (name, kind) in enumerate(zip(joints, ("revolute", "continuous"), strict=True)):
        joint = ElementTree.SubElement(root, "joint", name=name, type=kind)
        ElementTree.SubElement(joint, "parent", link=links[k])
        ElementTree.SubElement(joint, "child", link=links[k + 1])
        ElementTree.SubElement(joint, "origin", xyz="0.1 0 0.2", rpy="0 0.3 0")
        ElementTree.SubElement(joint, "axis", xyz="0 0 1")
        if kind == "revolute":
            ElementTree.SubElement(joint, "limit", lower="-1", upper="1", effort="1", velocity="1")
    return ElementTree.tostring(root, encoding="utf-8")


@example("arm\n#1: 'x\".urdf", "Robot\x85x\u2028y #: */", ["base: x", "- mid", "tip\n"], ["j 0", "*/j1"])
@settings(max_examples=40, deadline=None)
@given(
    _FILE_NAMES,
    _NAMES,
    st.lists(_NAMES, min_size=3, max_size=3, unique=True),
    st.lists(_NAMES, min_size=2, max_size=2, unique=True),
)
def test_hostile_names_are_written_as_yaml_that_loads_back(file_name, robot, links, joints):
    with tempfile.TemporaryDirectory() as tmp:
        urdf = Path(tmp) / file_name
        urdf.write_bytes(_two_joint_urdf(robot, links, joints))
        spec = urdf_to_spec(urdf, links[0], links[2], task="translation_xy2d")
        assert file_name in spec["source"] and robot in spec["description"]
        out = Path(tmp) / "out" / "spec.yaml"
        text = write_spec(spec, out)
        assert yaml.safe_load(text) == spec
        loaded = load_spec(out)
        assert loaded.source == "spec.yaml" and loaded.description == spec["description"]
        assert loaded.joint_names == [j["name"] for j in spec["chain"]]
        np.testing.assert_array_equal(loaded.P, robot_from_dict(spec).P)


def test_a_file_name_that_is_not_utf8_is_written_as_an_escape(tmp_path):
    urdf = tmp_path / os.fsdecode(b"arm\xff\xfe\n.urdf")  # a surrogate escape in the str
    urdf.write_bytes(_two_joint_urdf("r", ["a", "b", "c"], ["j0", "j1"]))
    spec = urdf_to_spec(urdf, "a", "c", task="translation_xy2d")
    text = write_spec(spec, tmp_path / "spec.yaml")
    assert text.isascii() and yaml.safe_load(text) == spec


def test_a_huge_urdf_axis_is_normalised_not_zero(tmp_path):
    path = tmp_path / "big_axis.urdf"
    path.write_bytes(
        _two_joint_urdf("r", ["a", "b", "c"], ["j0", "j1"]).replace(b'"0 0 1"', b'"0 1e200 1e200"')
    )
    spec = urdf_to_spec(path, "a", "c", task="translation_xy2d")
    s = math.sqrt(0.5)
    np.testing.assert_allclose([entry["axis"] for entry in spec["chain"]], [[0.0, s, s]] * 2, atol=1e-16)


@pytest.mark.parametrize(
    "old, new, expected",
    [
        (b'xyz="0.1 0 0.2"', b'xyz="1e300 0 0.2"', "origin xyz must be at most 1e6 in magnitude"),
        (b'rpy="0 0.3 0"', b'rpy="0 -2e6 0"', "origin rpy must be at most 1e6 in magnitude"),
        (b'lower="-1" upper="1"', b'lower="-1e308" upper="1e308"', "limits must be at most 1e6 in magnitude"),
    ],
)
def test_huge_urdf_numbers_are_refused(tmp_path, old, new, expected):
    path = tmp_path / "huge.urdf"
    path.write_bytes(_two_joint_urdf("r", ["a", "b", "c"], ["j0", "j1"]).replace(old, new, 1))
    assert expected in _error(path, "a", "c", task="translation_xy2d")


def test_yourdfpy_fallback_parser_prints_nothing(tmp_path, capfd, caplog):
    """lxml refuses 256 levels of nesting; yourdfpy then logs its error and "Using different parsing
    approach." to stderr. The import itself says nothing."""
    deep = b"<extra>" + b"<a>" * 300 + b"</a>" * 300 + b"</extra></robot>"
    path = tmp_path / "deep.urdf"
    path.write_bytes(_two_joint_urdf("r", ["a", "b", "c"], ["j0", "j1"]).replace(b"</robot>", deep))
    spec = urdf_to_spec(path, "a", "c", task="translation_xy2d")
    assert len(spec["chain"]) == 2
    assert capfd.readouterr().err == ""
    assert caplog.records == []  # pytest's own handler would otherwise take what reaches stderr


def test_a_failed_write_leaves_no_folder_behind(tmp_path):
    out = tmp_path / "new" / "deeper" / ("x" * 300 + ".yaml")  # ENAMETOOLONG
    with pytest.raises(OSError):
        write_spec(urdf_to_spec(ARM, "world", "tool0"), out)
    assert list(tmp_path.iterdir()) == []
