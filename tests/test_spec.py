"""Spec loading: the three geometry forms agree, and every invalid spec gives a one-line SpecError."""

from __future__ import annotations

import copy
import hashlib
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ikgen.kinematics import fk, rot, rpy_matrix
from ikgen.spec import SpecError, load_spec, robot_from_dict

PI2 = math.pi / 2
A2, A3, D3, D4 = 0.4318, 0.0203, 0.15005, 0.4318

# Puma 560, standard (distal) DH, and the same arm written by hand in hp and chain form.
PUMA_DH = {
    "name": "puma560",
    "dh": {
        "convention": "standard",
        "alpha": [PI2, 0, -PI2, PI2, -PI2, 0],
        "a": [0, A2, A3, 0, 0, 0],
        "d": [0, 0, D3, D4, 0, 0],
    },
}
PUMA_HP = {
    "name": "puma560",
    "hp": {
        "H": [[0, 0, 1], [0, -1, 0], [0, -1, 0], [0, 0, 1], [0, -1, 0], [0, 0, 1]],
        "P": [[0, 0, 0], [0, 0, 0], [A2, 0, 0], [A3, -D3, 0], [0, 0, D4], [0, 0, 0], [0, 0, 0]],
    },
}
# Each chain frame is the previous DH frame: xyz = (a, 0, d), rpy = (alpha, 0, 0) of the row before.
PUMA_CHAIN = {
    "name": "puma560",
    "chain": [
        {"axis": [0, 0, 1]},
        {"xyz": [0, 0, 0], "rpy": [PI2, 0, 0], "axis": [0, 0, 1]},
        {"xyz": [A2, 0, 0], "axis": [0, 0, 1]},
        {"xyz": [A3, 0, D3], "rpy": [-PI2, 0, 0], "axis": [0, 0, 1]},
        {"xyz": [0, 0, D4], "rpy": [PI2, 0, 0], "axis": [0, 0, 1]},
        {"rpy": [-PI2, 0, 0], "axis": [0, 0, 1]},
    ],
}

# Puma 560 in Craig's modified DH (rows: alpha_{i-1}, a_{i-1}, d_i), and by hand.
PUMA_MDH = {
    "name": "puma560_craig",
    "dh": {
        "convention": "modified",
        "alpha": [0, -PI2, 0, -PI2, PI2, -PI2],
        "a": [0, 0, A2, A3, 0, 0],
        "d": [0, 0, D3, D4, 0, 0],
    },
}
PUMA_MDH_HP = {
    "name": "puma560_craig",
    "hp": {
        "H": [[0, 0, 1], [0, 1, 0], [0, 1, 0], [0, 0, -1], [0, 1, 0], [0, 0, -1]],
        "P": [[0, 0, 0], [0, 0, 0], [A2, D3, 0], [A3, 0, -D4], [0, 0, 0], [0, 0, 0], [0, 0, 0]],
        "R_tool": [[1, 0, 0], [0, -1, 0], [0, 0, -1]],
    },
}
PUMA_MDH_CHAIN = {
    "name": "puma560_craig",
    "chain": [
        {"axis": [0, 0, 1]},
        {"rpy": [-PI2, 0, 0], "axis": [0, 0, 1]},
        {"xyz": [A2, 0, D3], "axis": [0, 0, 1]},
        {"xyz": [A3, D4, 0], "rpy": [-PI2, 0, 0], "axis": [0, 0, 1]},
        {"rpy": [PI2, 0, 0], "axis": [0, 0, 1]},
        {"rpy": [-PI2, 0, 0], "axis": [0, 0, 1]},
    ],
}

# A cylindrical RPP arm: base rotation, vertical and radial prismatic joints.
CYL_JOINTS = [{"type": "revolute"}, {"type": "prismatic", "limits": [0, 1]}, {"type": "prismatic"}]
CYL_DH = {
    "name": "cylindrical",
    "task": "translation3d",
    "dh": {
        "convention": "standard",
        "alpha": [0, -PI2, 0],
        "a": [0, 0, 0],
        "d": [0.3, 0.2, 0.1],
        "offset": [0, 0.1, 0],
    },
    "joints": CYL_JOINTS,
}
CYL_HP = {
    "name": "cylindrical",
    "task": "translation3d",
    "hp": {
        "H": [[0, 0, 1], [0, 0, 1], [0, 1, 0]],
        "P": [[0, 0, 0], [0, 0, 0.3], [0, 0, 0.3], [0, 0.1, 0]],
        "R_tool": [[1, 0, 0], [0, 0, 1], [0, -1, 0]],
    },
    "joints": CYL_JOINTS,
}
CYL_CHAIN = {
    "name": "cylindrical",
    "task": "translation3d",
    "chain": [
        {"type": "revolute", "axis": [0, 0, 1]},
        {"type": "prismatic", "xyz": [0, 0, 0.3], "axis": [0, 0, 1], "limits": [0, 1]},
        {"type": "prismatic", "xyz": [0, 0, 0.3], "rpy": [-PI2, 0, 0], "axis": [0, 0, 1]},
    ],
    "tool": {"xyz": [0, 0, 0.1]},
}
# The same arm in modified DH: frame i sits on joint i.
CYL_MDH = {
    "name": "cylindrical",
    "task": "translation3d",
    "dh": {
        "convention": "modified",
        "alpha": [0, 0, -PI2],
        "a": [0, 0, 0],
        "d": [0.3, 0.2, 0.1],
        "offset": [0, 0.1, 0],
    },
    "joints": CYL_JOINTS,
}


def _random_q(robot, rng: np.random.Generator) -> np.ndarray:
    return rng.uniform(-math.pi, math.pi, robot.dof)


def _assert_same_fk(a, b, seed: int = 0, count: int = 25) -> None:
    rng = np.random.default_rng(seed)
    for _ in range(count):
        q = _random_q(a, rng)
        np.testing.assert_allclose(fk(a, q), fk(b, q), atol=1e-12, rtol=0)


def _error(data: dict, source: str = "arm.yaml") -> str:
    with pytest.raises(SpecError) as info:
        robot_from_dict(data, source=source)
    message = str(info.value)
    assert "\n" not in message
    return message


# --- the forms agree ------------------------------------------------------------------------


@pytest.mark.parametrize(
    "forms",
    [
        (PUMA_DH, PUMA_HP, PUMA_CHAIN),
        (PUMA_MDH, PUMA_MDH_HP, PUMA_MDH_CHAIN),
        (CYL_DH, CYL_HP, CYL_CHAIN, CYL_MDH),
    ],
    ids=["puma-standard-dh", "puma-modified-dh", "prismatic"],
)
def test_forms_give_the_same_fk(forms):
    robots = [robot_from_dict(f) for f in forms]
    for other in robots[1:]:
        assert [j.kind for j in other.joints] == [j.kind for j in robots[0].joints]
        _assert_same_fk(robots[0], other)


def test_puma_poe_is_exact():
    """pi/2 noise is cleaned: the DH import gives exactly the hand-written axes and offsets."""
    dh, hp = robot_from_dict(PUMA_DH), robot_from_dict(PUMA_HP)
    assert np.array_equal(dh.H, hp.H)
    assert np.array_equal(dh.P == 0, hp.P == 0)
    np.testing.assert_allclose(dh.P, hp.P, atol=1e-15, rtol=0)
    assert np.array_equal(dh.R_tool, np.eye(3))
    assert dh.task.kind == "transform6d"
    assert dh.joint_names == ["j1", "j2", "j3", "j4", "j5", "j6"]
    assert all(j.revolute and j.limits is None for j in dh.joints)


def test_prismatic_zero_value_is_d_plus_offset():
    robot = robot_from_dict(CYL_DH)
    np.testing.assert_allclose(fk(robot, [0, 0, 0])[:3, 3], [0, 0.1, 0.6], atol=1e-15)
    np.testing.assert_allclose(fk(robot, [PI2, 0.25, 0.5])[:3, 3], [-0.6, 0, 0.85], atol=1e-15)


def _dh_link(convention: str, alpha: float, a: float, theta: float, d: float) -> np.ndarray:
    """One DH link transform, written out from the textbook matrices."""
    ca, sa, ct, st_ = math.cos(alpha), math.sin(alpha), math.cos(theta), math.sin(theta)
    if convention == "standard":  # Rz(theta) Tz(d) Tx(a) Rx(alpha)
        return np.array(
            [
                [ct, -st_ * ca, st_ * sa, a * ct],
                [st_, ct * ca, -ct * sa, a * st_],
                [0, sa, ca, d],
                [0, 0, 0, 1],
            ]
        )
    # Rx(alpha) Tx(a) Rz(theta) Tz(d)
    return np.array(
        [
            [ct, -st_, 0, a],
            [st_ * ca, ct * ca, -sa, -sa * d],
            [st_ * sa, ct * sa, ca, ca * d],
            [0, 0, 0, 1],
        ]
    )


def _dh_table(seed: int, convention: str) -> tuple[dict, list[str]]:
    """A random DH spec with 2..6 joints of random kinds (and a task that fits)."""
    rng = np.random.default_rng(seed)
    n = int(rng.integers(2, 7))
    kinds = [str(k) for k in rng.choice(["revolute", "prismatic"], n, p=[0.7, 0.3])]
    dh = {
        "convention": convention,
        "alpha": rng.uniform(-math.pi, math.pi, n).tolist(),
        "a": rng.uniform(-1, 1, n).tolist(),
        "d": rng.uniform(-1, 1, n).tolist(),
        "offset": rng.uniform(-math.pi, math.pi, n).tolist(),
    }
    task = "transform6d" if n == 6 else ("translation3d" if n >= 3 else "translation_xy2d")
    return {"name": "random", "task": task, "dh": dh, "joints": [{"type": k} for k in kinds]}, kinds


def _dh_product(dh: dict, kinds: list[str], q: np.ndarray) -> np.ndarray:
    """Direct product of DH link matrices; the joint variable adds to θ (revolute) or d (prismatic)."""
    T = np.eye(4)
    for i, kind in enumerate(kinds):
        if kind == "revolute":
            theta, d = dh["offset"][i] + q[i], dh["d"][i]
        else:
            theta, d = 0.0, dh["d"][i] + dh["offset"][i] + q[i]
        T = T @ _dh_link(dh["convention"], dh["alpha"][i], dh["a"][i], theta, d)
    return T


@settings(max_examples=40, deadline=None, derandomize=True)
@given(seed=st.integers(0, 2**31 - 1), convention=st.sampled_from(["standard", "modified"]))
def test_dh_matches_direct_product_of_dh_matrices(seed, convention):
    spec, kinds = _dh_table(seed, convention)
    robot = robot_from_dict(spec)
    rng = np.random.default_rng(seed)
    for _ in range(5):
        q = rng.uniform(-2, 2, len(kinds))
        np.testing.assert_allclose(fk(robot, q), _dh_product(spec["dh"], kinds, q), atol=1e-12, rtol=0)


@settings(max_examples=30, deadline=None, derandomize=True)
@given(seed=st.integers(0, 2**31 - 1))
def test_standard_dh_as_chain_with_tool(seed):
    """Standard DH row i becomes chain entry i + 1: xyz = Rz(θ0)(a, 0, d0), rpy = (α, 0, θ0)."""
    rng = np.random.default_rng(seed)
    n = 6
    kinds = [str(k) for k in rng.choice(["revolute", "prismatic"], n)]
    alpha, a, d, off = (rng.uniform(-3, 3, n) for _ in range(4))
    tool = {"xyz": rng.uniform(-1, 1, 3).tolist(), "rpy": rng.uniform(-3, 3, 3).tolist()}
    links = []
    for i, kind in enumerate(kinds):
        theta0 = off[i] if kind == "revolute" else 0.0
        d0 = d[i] + (off[i] if kind == "prismatic" else 0.0)
        xyz = [a[i] * math.cos(theta0), a[i] * math.sin(theta0), d0]
        links.append({"xyz": xyz, "rpy": [alpha[i], 0.0, theta0]})
    chain = [{"type": kinds[0], "axis": [0, 0, 1]}]
    chain += [{"type": kinds[i + 1], "axis": [0, 0, 1], **links[i]} for i in range(n - 1)]
    # The last link, then the tool, as one flange -> tool transform.
    T_last = np.eye(4)
    T_last[:3, :3] = rpy_matrix(*links[-1]["rpy"])
    T_last[:3, 3] = links[-1]["xyz"]
    T_tool = np.eye(4)
    T_tool[:3, :3] = rpy_matrix(*tool["rpy"])
    T_tool[:3, 3] = tool["xyz"]
    T_total = T_last @ T_tool
    # Recover an rpy for the combined rotation (Rz(y) Ry(p) Rx(r)).
    R = T_total[:3, :3]
    rpy = [math.atan2(R[2, 1], R[2, 2]), -math.asin(R[2, 0]), math.atan2(R[1, 0], R[0, 0])]
    np.testing.assert_allclose(rpy_matrix(*rpy), R, atol=1e-12)
    dh_spec = {
        "name": "random6",
        "dh": {
            "convention": "standard",
            "alpha": list(alpha),
            "a": list(a),
            "d": list(d),
            "offset": list(off),
        },
        "joints": [{"type": k} for k in kinds],
        "tool": tool,
    }
    chain_spec = {"name": "random6", "chain": chain, "tool": {"xyz": list(T_total[:3, 3]), "rpy": rpy}}
    _assert_same_fk(robot_from_dict(dh_spec), robot_from_dict(chain_spec), seed=seed, count=5)


def test_tool_with_hp():
    R0 = rot([1, 1, 0], 0.7)
    spec = {
        "name": "two",
        "task": "translation3d",
        "hp": {"H": [[0, 0, 1], [0, 1, 0], [1, 0, 0]], "P": [[0, 0, 1]] * 4, "R_tool": R0.tolist()},
        "tool": {"xyz": [0.1, 0.2, 0.3], "rpy": [0.3, -0.2, 0.1]},
    }
    robot = robot_from_dict(spec)
    np.testing.assert_allclose(robot.P[-1], [0, 0, 1] + R0 @ [0.1, 0.2, 0.3], atol=1e-14)
    np.testing.assert_allclose(robot.R_tool, R0 @ rpy_matrix(0.3, -0.2, 0.1), atol=1e-14)


def test_hp_axes_are_normalised_and_rotation_reorthonormalised():
    R = rot([0.2, 0.3, 1.0], 0.4) + 3e-7
    spec = {
        "name": "n2",
        "task": "translation_xy2d",
        "hp": {"H": [[0, 0, 2], [0, 3, 4]], "P": [[0, 0, 0], [1, 0, 0], [1, 0, 0]], "R_tool": R.tolist()},
    }
    robot = robot_from_dict(spec)
    np.testing.assert_allclose(robot.H, [[0, 0, 1], [0, 0.6, 0.8]], atol=1e-15)
    np.testing.assert_allclose(robot.R_tool.T @ robot.R_tool, np.eye(3), atol=1e-14)
    np.testing.assert_allclose(robot.R_tool, R, atol=2e-6)
    no_tool = spec | {"hp": spec["hp"] | {"R_tool": None}}
    assert np.array_equal(robot_from_dict(no_tool).R_tool, np.eye(3))


def test_joint_fields_and_task_forms():
    spec = copy.deepcopy(PUMA_HP)
    spec["joints"] = [{"name": f"axis_{i}", "limits": [-1 - i, 1 + i]} for i in range(6)]
    spec["joints"][2]["type"] = "revolute"
    spec["task"] = {"type": "translation3d"}
    spec["description"] = "a test arm"
    spec["source"] = "Corke, Robotics Toolbox"
    robot = robot_from_dict(spec)
    assert robot.joint_names == [f"axis_{i}" for i in range(6)]
    assert robot.joints[3].limits == (-4.0, 4.0)
    assert robot.task.kind == "translation3d"
    assert robot.description == "a test arm"
    assert robot_from_dict(PUMA_HP | {"task": "transform6d"}).task.kind == "transform6d"
    redundant = robot_from_dict(PUMA_HP | {"task": "translation_xy2d"})
    assert redundant.task.dimension == 2


# --- files, sources and hashes --------------------------------------------------------------

PUMA_YAML = """\
name: puma560              # must match [a-z][a-z0-9_]*
task: transform6d
description: free text
source: Corke & Armstrong-Helouvry 1994
dh:
  convention: standard
  alpha: [1.5708, 0, -1.5708, 1.5708, -1.5708, 0]
  a:     [0, 0.4318, 0.0203, 0, 0, 0]
  d:     [0, 0, 0.15005, 0.4318, 0, 0]
  offset: [0, 0, 0, 0, 0, 0]
"""

HP_YAML = """\
name: my_arm
task: translation_xy2d
hp:
  H: [[0,0,1], [0,1,0]]
  P: [[0,0,0.3], [0.1,0,0], [0.2,0,0]]
  R_tool: [[1,0,0],[0,1,0],[0,0,1]]
joints:
  - {name: j1, type: revolute, limits: [-2.8, 2.8]}
  - {name: j2}
"""

CHAIN_YAML = """\
name: my_arm
task: {type: translation_xy2d}
chain:
  - {name: j1, type: revolute, xyz: [0, 0, 0.1], rpy: [0, 0, 0], axis: [0, 0, 1], limits: [-3.1, 3.1]}
  - {name: j2, type: prismatic, xyz: [0.2, 0, 0], rpy: [0, 0, 0], axis: [1, 0, 0], limits: [0, 0.5]}
tool: {xyz: [0, 0, 0.05], rpy: [0, 0, 0]}
"""


def test_load_the_documented_forms(tmp_path):
    for name, text in [("puma.yaml", PUMA_YAML), ("hp.yaml", HP_YAML), ("chain.yaml", CHAIN_YAML)]:
        (tmp_path / name).write_text(text)
    puma = load_spec(tmp_path / "puma.yaml")
    assert puma.dof == 6 and puma.description == "free text"
    _assert_same_fk(
        puma,
        robot_from_dict(
            PUMA_DH | {"dh": PUMA_DH["dh"] | {"alpha": [1.5708, 0, -1.5708, 1.5708, -1.5708, 0]}}
        ),
    )
    hp = load_spec(str(tmp_path / "hp.yaml"))
    assert hp.joints[0].limits == (-2.8, 2.8) and hp.joints[1].limits is None
    np.testing.assert_allclose(fk(hp, [0, 0])[:3, 3], [0.3, 0, 0.3])
    chain = load_spec(tmp_path / "chain.yaml")
    assert [j.kind for j in chain.joints] == ["revolute", "prismatic"]
    np.testing.assert_allclose(fk(chain, [PI2, 0.5])[:3, 3], [0, 0.7, 0.15], atol=1e-15)


def test_source_and_hash(tmp_path):
    path = tmp_path / "planar_2r.yaml"
    path.write_text(CHAIN_YAML)
    robot = load_spec(path)
    assert robot.source == "planar_2r.yaml"
    assert robot.spec_hash == hashlib.sha256(path.read_bytes()).hexdigest()[:16]
    path.write_text(CHAIN_YAML + "# a comment changes the file\n")
    assert load_spec(path).spec_hash != robot.spec_hash

    a = robot_from_dict(PUMA_HP)
    b = robot_from_dict(dict(reversed(list(PUMA_HP.items()))))
    assert a.source == "<memory>" and len(a.spec_hash) == 16
    assert a.spec_hash == b.spec_hash
    assert robot_from_dict(PUMA_DH).spec_hash != a.spec_hash


def test_yaml_exponent_without_dot_is_a_number(tmp_path):
    path = tmp_path / "exp.yaml"
    path.write_text(HP_YAML.replace("[0.1,0,0]", "[1e-1,0,2.5E+2]"))
    np.testing.assert_allclose(load_spec(path).P[1], [0.1, 0, 250])


@pytest.mark.parametrize(
    "text, reason",
    [
        ("name: a\n  bad: : x\n", "invalid YAML at line 2"),
        ("name: a\nname: b\n", "duplicate key 'name'"),
        ("- 1\n- 2\n", "expected a mapping at the top level"),
        ("", "empty spec"),
    ],
)
def test_file_level_errors(tmp_path, text, reason):
    path = tmp_path / "arm.yaml"
    path.write_text(text)
    with pytest.raises(SpecError) as info:
        load_spec(path)
    message = str(info.value)
    assert message.startswith(f"{path}: ") and reason in message and "\n" not in message


def test_missing_file(tmp_path):
    with pytest.raises(SpecError, match="nothere.yaml: file not found"):
        load_spec(tmp_path / "nothere.yaml")


def test_field_error_from_file_names_the_file(tmp_path):
    path = tmp_path / "specs" / "arm.yaml"
    path.parent.mkdir()
    path.write_text(PUMA_YAML.replace("-1.5708, 0]", "-1.5708]"))
    with pytest.raises(SpecError) as info:
        load_spec(path)
    assert str(info.value) == f"{path}: dh.alpha: expected 6 numbers, got 5"


# --- every field error names its path and reason ---------------------------------------------


def _edit(base: dict, path: tuple, value) -> dict:
    data = copy.deepcopy(base)
    node = data
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = value
    return data


NAN, INF = float("nan"), float("inf")

FIELD_ERRORS = [
    # unknown keys, at every level
    (_edit(PUMA_DH, ("colour",), "red"), "colour", "unknown key"),
    (_edit(PUMA_DH, ("dh", "alpah"), [0] * 6), "dh.alpah", "did you mean 'alpha'"),
    (_edit(PUMA_HP, ("hp", "R"), [0] * 6), "hp.R", "unknown key"),
    (_edit(PUMA_CHAIN, ("chain", 2, "origin"), [0] * 3), "chain[2].origin", "unknown key"),
    (_edit(CYL_HP, ("joints", 1, "lim"), [0, 1]), "joints[1].lim", "unknown key"),
    (_edit(PUMA_DH, ("tool",), {"quat": [1, 0, 0, 0]}), "tool.quat", "unknown key"),
    (_edit(PUMA_DH, ("task",), {"type": "transform6d", "frame": "x"}), "task.frame", "unknown key"),
    # wrong lengths
    (_edit(PUMA_DH, ("dh", "alpha"), [0] * 5), "dh.alpha", "expected 6 numbers, got 5"),
    (_edit(PUMA_DH, ("dh", "d"), [0] * 7), "dh.d", "expected 6 numbers, got 7"),
    (_edit(PUMA_DH, ("dh", "offset"), [0] * 3), "dh.offset", "expected 6 numbers, got 3"),
    (_edit(PUMA_HP, ("hp", "P"), [[0, 0, 0]] * 6), "hp.P", "expected 7 vectors (n + 1 for 6 joints), got 6"),
    (_edit(PUMA_HP, ("hp", "H"), PUMA_HP["hp"]["H"][:-1] + [[0, 1]]), "hp.H[5]", "expected 3 numbers, got 2"),
    (_edit(PUMA_HP, ("hp", "R_tool"), [[1, 0, 0], [0, 1, 0]]), "hp.R_tool", "expected 3 rows, got 2"),
    (_edit(PUMA_DH, ("joints",), [{}] * 5), "joints", "expected 6 entries (one per joint), got 5"),
    (_edit(PUMA_CHAIN, ("chain", 0, "xyz"), [0, 0, 0, 1]), "chain[0].xyz", "expected 3 numbers, got 4"),
    (_edit(PUMA_DH, ("tool",), {"rpy": [0, 0]}), "tool.rpy", "expected 3 numbers, got 2"),
    (_edit(CYL_HP, ("joints", 1, "limits"), [0]), "joints[1].limits", "expected 2 numbers, got 1"),
    (
        _edit(PUMA_DH, ("dh",), {"convention": "standard", "alpha": [], "a": [], "d": []}),
        "dh.alpha",
        "expected at least one joint",
    ),
    (_edit(PUMA_HP, ("hp",), {"H": [], "P": [[0, 0, 0]]}), "hp.H", "expected at least one joint axis"),
    (_edit(PUMA_CHAIN, ("chain",), []), "chain", "expected at least one joint"),
    # zero axes
    (_edit(PUMA_HP, ("hp", "H", 2), [0, 0, 0]), "hp.H[2]", "joint axis is zero"),
    (_edit(PUMA_CHAIN, ("chain", 4, "axis"), [0.0, 0.0, 0.0]), "chain[4].axis", "joint axis is zero"),
    # limits reversed
    (
        _edit(CYL_HP, ("joints", 1, "limits"), [1, 0]),
        "joints[1].limits",
        "limits reversed: lower 1 >= upper 0",
    ),
    (_edit(CYL_HP, ("joints", 0, "limits"), [0.5, 0.5]), "joints[0].limits", "limits reversed"),
    (_edit(PUMA_CHAIN, ("chain", 1, "limits"), [3, -3]), "chain[1].limits", "limits reversed"),
    # NaN and inf anywhere
    (_edit(PUMA_DH, ("dh", "a", 1), NAN), "dh.a[1]", "must be a finite number, got nan"),
    (_edit(PUMA_DH, ("dh", "offset"), [0, 0, INF, 0, 0, 0]), "dh.offset[2]", "must be a finite number"),
    (_edit(PUMA_HP, ("hp", "P", 3, 1), -INF), "hp.P[3][1]", "must be a finite number, got -inf"),
    (_edit(PUMA_HP, ("hp", "H", 0, 2), NAN), "hp.H[0][2]", "must be a finite number"),
    (_edit(PUMA_HP, ("hp", "R_tool"), [[1, 0, 0], [0, NAN, 0], [0, 0, 1]]), "hp.R_tool[1][1]", "finite"),
    (_edit(PUMA_CHAIN, ("chain", 3, "rpy", 0), NAN), "chain[3].rpy[0]", "must be a finite number"),
    (_edit(CYL_HP, ("joints", 1, "limits"), [0, INF]), "joints[1].limits[1]", "must be a finite number"),
    (_edit(PUMA_DH, ("tool",), {"xyz": [0, NAN, 0]}), "tool.xyz[1]", "must be a finite number"),
    # wrong types
    (_edit(PUMA_DH, ("dh", "a", 0), "0.1"), "dh.a[0]", "expected a number, got '0.1'"),
    (_edit(PUMA_DH, ("dh", "d", 0), True), "dh.d[0]", "expected a number, got True"),
    (_edit(PUMA_DH, ("dh", "a"), 0.5), "dh.a", "expected a list"),
    (_edit(PUMA_DH, ("dh", "convention"), "craig"), "dh.convention", "expected 'standard' or 'modified'"),
    (_edit(CYL_HP, ("joints", 0, "type"), "rotary"), "joints[0].type", "expected 'revolute' or 'prismatic'"),
    (_edit(PUMA_DH, ("dh",), [1, 2]), "dh", "expected a mapping"),
    (_edit(PUMA_DH, ("description",), 3), "description", "expected a string"),
    # required fields
    ({k: v for k, v in PUMA_DH.items() if k != "name"}, "name", "required field missing"),
    (_edit(PUMA_CHAIN, ("chain", 0), {"xyz": [0, 0, 0]}), "chain[0].axis", "required field missing"),
    # names
    (_edit(PUMA_DH, ("name",), "Puma560"), "name", "must match [a-z][a-z0-9_]*, got 'Puma560'"),
    (_edit(PUMA_DH, ("name",), "2r"), "name", "must match"),
    (_edit(PUMA_DH, ("name",), "a" * 65), "name", "at most 64 characters (it names the generated files)"),
    (
        _edit(PUMA_DH, ("joints",), [{"name": "a"}, {"name": "b"}, {}, {}, {"name": "a"}, {}]),
        "joints[4].name",
        "duplicate joint name 'a'",
    ),
    (
        _edit(PUMA_DH, ("joints",), [{"name": "j2"}, {}, {}, {}, {}, {}]),
        "joints[1].name",
        "duplicate joint name 'j2'",
    ),
    (_edit(PUMA_CHAIN, ("chain", 5, "name"), "j1"), "chain[5].name", "duplicate joint name 'j1'"),
    (_edit(PUMA_DH, ("joints",), [{"name": "shoulder pan"}] + [{}] * 5), "joints[0].name", "must match"),
    # rotations
    (_edit(PUMA_HP, ("hp", "R_tool"), [[1, 0, 0], [0, 1, 0.01], [0, 0, 1]]), "hp.R_tool", "not orthonormal"),
    (_edit(PUMA_HP, ("hp", "R_tool"), [[1, 0, 0], [0, 1, 0], [0, 0, -1]]), "hp.R_tool", "determinant is -1"),
    # tasks
    (_edit(PUMA_DH, ("task",), "pose6d"), "task", "unknown task 'pose6d'"),
    (_edit(PUMA_DH, ("task",), {"type": "orientation"}), "task.type", "unknown task 'orientation'"),
    (_edit(PUMA_DH, ("task",), {}), "task.type", "required field missing"),
    (
        _edit(PUMA_DH, ("task",), 6),
        "task",
        "expected a task name, a mapping {type: NAME, ...} or a list of them, got 6",
    ),
    (
        _edit(CYL_HP, ("task",), "transform6d"),
        "task",
        "transform6d constrains 6 task dimensions but the chain has 3 joints "
        "(over-constrained: no solutions in general)",
    ),
    (
        {
            "name": "planar_2r",
            "task": "translation_xy_orientation3d",
            "hp": {"H": [[0, 0, 1]] * 2, "P": [[1, 0, 0]] * 3},
        },
        "task",
        "translation_xy_orientation3d constrains 3 task dimensions",
    ),
    ({k: v for k, v in CYL_HP.items() if k != "task"}, "task", "required for a chain with 3 joints"),
    # structure
    (_edit(PUMA_CHAIN, ("joints",), [{}] * 6), "joints", "not allowed with chain"),
]


@pytest.mark.parametrize(
    "data, path, reason", FIELD_ERRORS, ids=[f"{i}-{e[1]}" for i, e in enumerate(FIELD_ERRORS)]
)
def test_field_errors_name_path_and_reason(data, path, reason):
    message = _error(data)
    assert message.startswith(f"arm.yaml: {path}: "), message
    assert reason in message, message


@pytest.mark.parametrize(
    "data, reason",
    [
        (
            PUMA_DH | {"hp": PUMA_HP["hp"]},
            "expected exactly one geometry form among dh, hp, chain; got dh, hp",
        ),
        (
            {"name": "empty", "task": "transform6d"},
            "expected exactly one geometry form among dh, hp, chain; got none",
        ),
    ],
)
def test_exactly_one_geometry_form(data, reason):
    assert _error(data) == f"arm.yaml: {reason}"


def test_not_a_mapping():
    assert "expected a mapping at the top level, got list" in _error([1, 2])  # type: ignore[arg-type]


def test_numpy_input_is_accepted():
    spec = {"name": "np2", "task": "translation_xy2d", "hp": {"H": np.array([[0, 0, 1]] * 2), "P": np.eye(3)}}
    assert robot_from_dict(spec).dof == 2


def test_dh_convention_defaults_to_standard():
    data = _edit(PUMA_DH, ("dh",), {k: v for k, v in PUMA_DH["dh"].items() if k != "convention"})
    q = np.linspace(-1.0, 1.0, 6)
    assert np.allclose(fk(robot_from_dict(data), q), fk(robot_from_dict(PUMA_DH), q), atol=1e-12)


# --- hostile YAML and hostile numbers -------------------------------------------------------


def _bomb(levels: int, width: int = 9) -> str:
    """A "billion laughs" spec: each level is `width` aliases of the level before."""
    lines = ["name: bomb", "l0: &l0 [" + ", ".join(["lol"] * width) + "]"]
    for k in range(1, levels + 1):
        lines.append(f"l{k}: &l{k} [" + ", ".join([f"*l{k - 1}"] * width) + "]")
    return "\n".join(lines) + "\n"


def _load_text(tmp_path, text: str) -> str:
    path = tmp_path / "arm.yaml"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(SpecError) as info:
        load_spec(path)
    message = str(info.value)
    assert message.startswith(f"{path}: ") and "\n" not in message, message
    return message


def test_an_alias_bomb_is_refused_before_it_is_built(tmp_path):
    import time

    start = time.perf_counter()
    message = _load_text(tmp_path, _bomb(9))  # 9**10 nodes if expanded
    assert time.perf_counter() - start < 2.0
    assert message.endswith("YAML aliases expand to more than 100000 nodes"), message


@pytest.mark.parametrize(
    "text, reason",
    [
        ("lol: &x [*x]\n", "recursive YAML alias at line 1"),
        ("name: a\nm: &m {k: *m}\n", "recursive YAML alias at line 2"),
        ("name: " + "[" * 500 + "]" * 500 + "\n", "nested more than 100 levels deep"),
        ("name: " + "{a: " * 3000 + "1" + "}" * 3000 + "\n", "nested more than 100 levels deep"),
        (
            "\n".join(["a0: &a0 [1]"] + [f"a{i}: &a{i} [*a{i - 1}]" for i in range(1, 150)]),
            "YAML aliases nest more than 100 levels deep",
        ),
        ("? [1, 2]\n: 3\n", "a mapping key must be a plain name, not a list or mapping"),
        ("name: a\nhp: {? {a: 1} : 3}\n", "line 2"),
    ],
)
def test_hostile_yaml_is_one_spec_error(tmp_path, text, reason):
    assert reason in _load_text(tmp_path, text)


def test_ordinary_aliases_still_load(tmp_path):
    path = tmp_path / "aliased.yaml"
    path.write_text(HP_YAML.replace("limits: [-2.8, 2.8]", "limits: &lim [-2.8, 2.8]", 1))
    assert "&lim" in path.read_text()
    path.write_text(path.read_text().replace("limits: [-2.8, 2.8]", "limits: *lim"))
    plain = tmp_path / "plain.yaml"
    plain.write_text(HP_YAML)
    a, b = load_spec(path), load_spec(plain)
    assert a.joints == b.joints and np.array_equal(a.P, b.P)


HP_2R = {
    "name": "arm2",
    "task": "translation_xy2d",
    "hp": {"H": [[0, 0, 1], [0, 0, 1]], "P": [[0, 0, 0]] * 3},
}


_HUGE = [
    (("hp", "P", 2), [1e200, 0, 0], "hp.P[2][0]"),
    (("dh", "a"), [0, 1e7, 0, 0, 0, 0], "dh.a[1]"),
    (("dh", "d"), [0, 0, -1e300, 0, 0, 0], "dh.d[2]"),
    (("dh", "alpha"), [1e200, 0, 0, 0, 0, 0], "dh.alpha[0]"),
    (("joints",), [{"limits": [-1e308, 1e308]}] + [{}] * 5, "joints[0].limits[0]"),
    (("tool",), {"xyz": [0, 0, 1e300]}, "tool.xyz[2]"),
    (("tool",), {"rpy": [0, 1e200, 0]}, "tool.rpy[1]"),
    (("task",), {"type": "translation3d", "local_point": [1e200, 0, 0]}, "task.local_point[0]"),
    (("task",), {"type": "plane", "height": -2e6}, "task.height"),
]


@pytest.mark.parametrize("path, value, where", _HUGE, ids=[e[2] for e in _HUGE])
def test_huge_finite_numbers_are_refused_with_the_bound(path, value, where):
    base = HP_2R if path[0] == "hp" else PUMA_DH
    message = _error(_edit(base, path, value))
    assert message.startswith(f"arm.yaml: {where}: must be at most 1e6 in magnitude"), message


def test_the_bound_itself_is_allowed():
    robot = robot_from_dict(_edit(HP_2R, ("hp", "P", 2), [1e6, 0, -1e6]))
    assert np.array_equal(robot.P[2], [1e6, 0, -1e6])


@settings(max_examples=60, deadline=None)
@given(
    st.integers(-8, 307),
    st.lists(st.floats(-1, 1).filter(lambda x: abs(x) > 1e-3), min_size=3, max_size=3),
)
def test_axes_and_directions_of_any_finite_size_give_the_same_robot(exponent, direction):
    """An axis or direction scaled by 10**k (1e-11 … 1e307) is the same unit vector: never NaN,
    never "zero" for a huge vector (its squares overflow when taken naively)."""
    scale = 10.0**exponent
    big = [v * scale for v in direction]
    spec = {"name": "arm2", "task": {"type": "direction3d", "local_direction": direction}}

    def robot(axis, local):
        hp = {"H": [axis, [0, 1, 0], [1, 0, 0]], "P": [[0, 0, 0], [0.1, 0, 0], [0.2, 0, 0], [0, 0, 0]]}
        chain = [{"axis": axis}, {"axis": [0, 1, 0], "xyz": [0.1, 0, 0]}, {"axis": [1, 0, 0]}]
        task = {"type": "direction3d", "local_direction": local}
        return robot_from_dict(spec | {"hp": hp, "task": task}), robot_from_dict(spec | {"chain": chain})

    for small, huge in zip(robot(direction, direction), robot(big, big), strict=True):
        assert np.isfinite(huge.H).all()
        np.testing.assert_allclose(huge.H, small.H, atol=1e-15)
    c_small, c_huge = robot(direction, direction)[0].task.single, robot(big, big)[0].task.single
    np.testing.assert_allclose(c_huge.direction, c_small.direction, atol=1e-15)


def test_a_dict_that_contains_itself_is_one_spec_error():
    data = {"name": "loop"}
    data["hp"] = data
    assert _error(data) == "arm.yaml: the spec contains itself or nests too deeply"
