"""Hostile input through the command line: every failure a user can cause is one line on stderr,
exit status 2, no traceback and no warning; hostile but valid input (huge axes, a deep URDF) passes
without a word on stderr. Plus in-process fuzzing of the two parsers the user's text reaches."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from support import ROOT

from ikgen.cli_io import UserError, numbers
from ikgen.spec import SpecError, load_spec

SPEC_2R = ROOT / "specs" / "planar_2r.yaml"
SPEC_6R = ROOT / "specs" / "zyy_xyx_6r.yaml"
URDF_6R = ROOT / "tests" / "data" / "urdf" / "arm6.urdf"
HP_2R = "name: t\ntask: translation_xy2d\nhp: {{H: [{h1}, [0,0,1]], P: [[0,0,0], [1,0,0], {p2}]}}\n{extra}"


def _hp(h1: str = "[0,0,1]", p2: str = "[1,0,0]", extra: str = "") -> str:
    return HP_2R.format(h1=h1, p2=p2, extra=extra)


def _bomb(levels: int) -> str:
    lines = ["name: bomb", "l0: &l0 [" + ", ".join(["lol"] * 9) + "]"]
    lines += [f"l{k}: &l{k} [" + ", ".join([f"*l{k - 1}"] * 9) + "]" for k in range(1, levels + 1)]
    return "\n".join(lines) + "\n"


def _urdf(origin: str = 'xyz="0 0 0.1"', axis: str = "0 0 1", limit: str = 'lower="-1" upper="1"', extra=""):
    joint = (
        '<joint name="j{k}" type="revolute"><parent link="l{k}"/><child link="l{n}"/>'
        f'<origin {origin}/><axis xyz="{axis}"/><limit {limit} effort="1" velocity="1"/></joint>'
    )
    links = "".join(f'<link name="l{k}"/>' for k in range(3))
    joints = "".join(joint.format(k=k, n=k + 1) for k in range(2))
    return f'<robot name="r">{links}{joints}{extra}</robot>'


DEEP_XML = "<extra>" + "<a>" * 300 + "</a>" * 300 + "</extra>"  # lxml refuses > 256 levels

# file name -> contents (str, or bytes)
FILES: dict[str, str | bytes] = {
    "bomb.yaml": _bomb(9),
    "recursive.yaml": "lol: &x [*x]\n",
    "nested.yaml": "name: " + "[" * 500 + "]" * 500 + "\n",
    "nested_map.yaml": "name: " + "{a: " * 3000 + "1" + "}" * 3000 + "\n",
    "complex_key.yaml": "? [1, 2]\n: 3\n",
    "long_integer.yaml": _hp(p2="[1" + "0" * 5000 + ", 0, 0]"),
    "joints_300.yaml": "name: m\ntask: translation3d\nhp:\n  H: ["
    + ", ".join(["[0, 0, 1]"] * 300)
    + "]\n"
    + "  P: ["
    + ", ".join(["[0.1, 0, 0]"] * 301)
    + "]\n",
    "p_1e200.yaml": _hp(p2="[1e200, 0, 0]"),
    "limits_1e308.yaml": _hp(extra="joints: [{limits: [-1e308, 1e308]}, {}]\n"),
    "point_1e200.yaml": _hp().replace(
        "task: translation_xy2d", "task: {type: translation_xy2d, local_point: [1e200, 0, 0]}"
    ),
    "tool_1e300.yaml": _hp(extra="tool: {xyz: [0, 0, 1e300]}\n"),
    "zero_axis.yaml": _hp(h1="[0, 0, 0]"),
    "latin1.yaml": "name: st\xe4ubli\n".encode("latin-1"),
    "garbage.yaml": b"\x00\x01\x02\xff\xfe",
    "empty.yaml": "",
    "list.yaml": "- 1\n- 2\n",
    "tabs.yaml": "name: a\n\tbad: : x\n",
    "duplicate.yaml": "name: a\nname: b\n",
    "unknown.yaml": _hp(extra="colour: red\n"),
    "inf.yaml": _hp(p2="[.inf, 0, 0]"),
    # valid, if odd
    "axis_1e155.yaml": _hp(h1="[0, 0, 1e155]"),
    "axis_1e200.yaml": _hp(h1="[0, 1e200, 1e200]"),
    "direction_1e200.yaml": "name: d\ntask: {type: direction3d, local_direction: [0, 0, 1e200]}\n"
    "hp: {H: [[0,0,1], [0,1,0], [1,0,0]], P: [[0,0,0], [1,0,0], [1,0,0], [0,0,0]]}\n",
    "aliases.yaml": _hp(extra="joints: [{limits: &l [-1, 1]}, {limits: *l}]\n"),
    # URDF
    "xyz_1e300.urdf": _urdf(origin='xyz="1e300 0 0"'),
    "limit_1e308.urdf": _urdf(limit='lower="-1e308" upper="1e308"'),
    "zero_axis.urdf": _urdf(axis="0 0 0"),
    "axis_1e200.urdf": _urdf(axis="0 0 1e200"),
    "deep.urdf": _urdf(extra=DEEP_XML),
    "broken.urdf": "<robot name='r'><link name='a'></robot>",
}


@pytest.fixture(scope="module")
def files(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("hostile")
    for name, text in FILES.items():
        path = folder / name
        path.write_bytes(text if isinstance(text, bytes) else text.encode("utf-8"))
    (folder / "a_file").write_text("")
    return folder


def _run(args: list[str], env: dict[str, str] | None = None) -> subprocess.CompletedProcess:
    exe = shutil.which("ikgen")
    command = [exe] if exe else [sys.executable, "-m", "ikgen.cli"]
    environment = {**os.environ, "PYTHONPATH": str(ROOT), **(env or {})}
    environment.pop("PYTHONWARNINGS", None)
    return subprocess.run([*command, *args], capture_output=True, text=True, timeout=120, env=environment)


DEEP_JSON = "[" * 3000 + "]" * 3000
POSE_6R = "1 0 0 0.5 0 1 0 0 0 0 1 0.5 0 0 0 1"

# (id, arguments with {d} for the folder of FILES, text the one line must contain, environment)
ERRORS = [
    ("alias bomb", ["analyze", "{d}/bomb.yaml"], "YAML aliases expand to more than 100000 nodes", None),
    ("recursive alias", ["generate", "{d}/recursive.yaml"], "recursive YAML alias at line 1", None),
    ("nested 500", ["analyze", "{d}/nested.yaml"], "nested more than 100 levels deep", None),
    ("nested map 3000", ["explain", "{d}/nested_map.yaml"], "nested more than 100 levels deep", None),
    ("complex key", ["analyze", "{d}/complex_key.yaml"], "a mapping key must be a plain name", None),
    ("5000-digit integer", ["analyze", "{d}/long_integer.yaml"], "Exceeds the limit", None),
    ("300 joints", ["analyze", "{d}/joints_300.yaml"], "300 joints: at most 64 are supported", None),
    ("P 1e200", ["generate", "{d}/p_1e200.yaml", "-o", "{d}/out"], "hp.P[2][0]: must be at most 1e6", None),
    ("limits 1e308", ["analyze", "{d}/limits_1e308.yaml"], "joints[0].limits[0]: must be at most 1e6", None),
    ("local point 1e200", ["fk", "{d}/point_1e200.yaml", "--q", "0,0"], "task.local_point[0]: must be", None),
    ("tool 1e300", ["solve", "{d}/tool_1e300.yaml", "--xyz", "1", "0", "0"], "tool.xyz[2]: must be", None),
    ("zero axis", ["analyze", "{d}/zero_axis.yaml"], "hp.H[0]: joint axis is zero", None),
    ("latin-1", ["analyze", "{d}/latin1.yaml"], "latin1.yaml: not UTF-8 text", None),
    ("garbage", ["analyze", "{d}/garbage.yaml"], "garbage.yaml: not UTF-8 text", None),
    ("empty", ["analyze", "{d}/empty.yaml"], "empty spec", None),
    ("a list", ["analyze", "{d}/list.yaml"], "expected a mapping at the top level", None),
    ("tabs", ["analyze", "{d}/tabs.yaml"], "invalid YAML at line 2", None),
    ("duplicate key", ["analyze", "{d}/duplicate.yaml"], "duplicate key 'name'", None),
    ("unknown key", ["analyze", "{d}/unknown.yaml"], "colour: unknown key", None),
    ("infinite", ["analyze", "{d}/inf.yaml"], "hp.P[2][0]: must be a finite number", None),
    ("a folder", ["generate", "{d}"], "cannot read file (Is a directory)", None),
    ("missing", ["fk", "{d}/none.yaml", "--q", "0"], "none.yaml: file not found", None),
    ("newline in name", ["analyze", "{d}/a\nb.yaml"], "a\\nb.yaml: file not found", None),
    ("deep --pose", ["solve", str(SPEC_2R), "--pose", DEEP_JSON], "--pose: JSON nested too deeply", None),
    ("deep --q", ["fk", str(SPEC_2R), "--q", DEEP_JSON], "--q: JSON nested too deeply", None),
    ("5000 digits", ["fk", str(SPEC_2R), "--q", "1" * 5000 + ",0"], "--q: values must be finite", None),
    (
        "1e400",
        ["solve", str(SPEC_2R), "--pose", "[1e400" + ", 0" * 15 + "]"],
        "--pose: values must be finite",
        None,
    ),
    ("ragged", ["solve", str(SPEC_2R), "--pose", "[[1, 2], [3]]"], "--pose: expected 16 numbers", None),
    ("mapping", ["solve", str(SPEC_2R), "--pose", '{"a": 1}'], "--pose: expected numbers", None),
    ("booleans", ["fk", str(SPEC_2R), "--q", "[true, false]"], "--q: expected numbers", None),
    ("--xyz words", ["solve", str(SPEC_2R), "--xyz", "a", "b", "c"], "--xyz: expected numbers", None),
    ("--xyz inf", ["solve", str(SPEC_2R), "--xyz", "inf", "0", "0"], "--xyz: values must be finite", None),
    (
        "--rpy nan",
        ["solve", str(SPEC_6R), "--xyz", "1", "0", "0", "--rpy", "nan", "0", "0"],
        "--rpy: values",
        None,
    ),
    (
        "reflection",
        ["solve", str(SPEC_6R), "--pose", POSE_6R.replace("1 0 0 0.5", "-1 0 0 0.5", 1)],
        "--pose",
        None,
    ),
    ("--tol", ["analyze", str(SPEC_2R), "--tol", "nan"], "--tol: must be a positive finite number", None),
    ("--lang", ["solve", str(SPEC_2R), "--xyz", "1", "0", "0", "--lang", "rust"], "--lang: unknown", None),
    ("--method", ["explain", str(SPEC_2R), "--method", "magic"], "--method: unknown method", None),
    ("urdf xyz 1e300", ["import", "{d}/xyz_1e300.urdf", "--base", "l0", "--tip", "l2"], "at most 1e6", None),
    (
        "urdf limit 1e308",
        ["import", "{d}/limit_1e308.urdf", "--base", "l0", "--tip", "l2"],
        "at most 1e6",
        None,
    ),
    ("urdf zero axis", ["import", "{d}/zero_axis.urdf", "--base", "l0", "--tip", "l2"], "not all zero", None),
    (
        "deep urdf, bad tip",
        ["import", "{d}/deep.urdf", "--base", "l0", "--tip", "l9"],
        "--tip: no link named",
        None,
    ),
    (
        "broken urdf",
        ["import", "{d}/broken.urdf", "--base", "a", "--tip", "b"],
        "invalid XML at line 1",
        None,
    ),
    (
        "urdf folder",
        ["import", "{d}", "--base", "a", "--tip", "b"],
        "cannot read file (Is a directory)",
        None,
    ),
    (
        "long -o name",
        ["import", str(URDF_6R), "--base", "base_link", "--tip", "tool0", "-o", "{d}/new/" + "x" * 300],
        "-o: cannot write",
        None,
    ),
    (
        "long generate -o",
        ["generate", str(SPEC_2R), "-o", "{d}/gen/" + "x" * 300],
        "File name too long",
        None,
    ),
    (
        "IKGEN_CACHE",
        ["solve", str(SPEC_2R), "--xyz", "1", "0", "0", "--lang", "c"],
        "IKGEN_CACHE ({d}/a_file/cache): Not a directory",
        {"IKGEN_CACHE": "{d}/a_file/cache"},
    ),
]


def _fill(text: str, folder: Path) -> str:
    return text.replace("{d}", str(folder))


@pytest.mark.parametrize("args, needle, env", [e[1:] for e in ERRORS], ids=[e[0] for e in ERRORS])
def test_hostile_input_is_one_line_exit_2(files, args, needle, env):
    done = _run([_fill(a, files) for a in args], {k: _fill(v, files) for k, v in (env or {}).items()})
    assert done.returncode == 2, (done.returncode, done.stdout[-500:], done.stderr[-2000:])
    assert "Traceback" not in done.stderr + done.stdout
    assert "Warning" not in done.stderr + done.stdout
    assert done.stdout == ""
    lines = done.stderr.splitlines()
    assert len(lines) == 1, done.stderr[-2000:]
    assert lines[0].startswith("error: ") and _fill(needle, files) in lines[0], lines[0]


def test_no_folder_is_left_by_a_failed_write(files):
    for folder in ("new", "gen", "out"):
        assert not (files / folder).exists()


def test_the_alias_bomb_costs_no_more_than_a_missing_file(files):
    """9 levels of 9 aliases (9**10 nodes if built) are refused as fast as a missing file."""
    start = time.perf_counter()
    assert _run(["analyze", str(files / "none.yaml")]).returncode == 2
    baseline = time.perf_counter() - start
    start = time.perf_counter()
    assert _run(["analyze", str(files / "bomb.yaml")]).returncode == 2
    assert time.perf_counter() - start < baseline + 1.0


ACCEPTED = [
    ("axis 1e155", ["analyze", "{d}/axis_1e155.yaml"], "(0, 0, 1)"),
    ("axis 1e200", ["analyze", "{d}/axis_1e200.yaml"], "(0, 0.707107, 0.707107)"),
    ("direction 1e200", ["analyze", "{d}/direction_1e200.yaml"], "direction [0.0, 0.0, 1.0]"),
    ("ordinary aliases", ["analyze", "{d}/aliases.yaml"], "[-1, 1]"),
    ("generate, axis 1e155", ["generate", "{d}/axis_1e155.yaml", "-o", "{d}/ok"], "wrote"),
    (
        "urdf axis 1e200",
        ["import", "{d}/axis_1e200.urdf", "--base", "l0", "--tip", "l2", "--task", "plane"],
        "axis: [0.0, 0.0, 1.0]",
    ),
    (
        "deep urdf",
        ["import", "{d}/deep.urdf", "--base", "l0", "--tip", "l2", "--task", "translation_xy2d"],
        "chain:",
    ),
]


@pytest.mark.parametrize("args, needle", [e[1:] for e in ACCEPTED], ids=[e[0] for e in ACCEPTED])
def test_hostile_but_valid_input_passes_silently(files, args, needle):
    done = _run([_fill(a, files) for a in args])
    assert done.returncode == 0, done.stderr[-2000:]
    assert done.stderr == ""
    assert needle in done.stdout, done.stdout[-2000:]


# ---------------------------------------------------------------------------------------------
# In-process fuzzing: any text is a Robot or one SpecError line; any option text is numbers or
# one UserError line.

_YAML_BITS = [
    "name: a\n",
    "hp:",
    " {H: [[0,0,1]], P: [[0,0,0],[1,0,0]]}",
    "task: translation_xy2d\n",
    "&a ",
    "*a",
    "[",
    "]",
    "{",
    "}",
    ", ",
    ": ",
    "- ",
    "? ",
    "\n",
    "  ",
    "1e308",
    "-1e309",
    ".nan",
    "!!python/object",
    "#",
    "'",
    '"',
    "\\",
    "\t",
    "&b [*b]",
    "<<: *a",
    "~",
    "null",
    "0x1F",
    "1_000",
    "é",
    "\x85",
    "---\n",
    "...\n",
]


@settings(max_examples=300, deadline=None)
@given(st.lists(st.sampled_from(_YAML_BITS) | st.text(max_size=4), max_size=40).map("".join))
def test_any_yaml_text_is_a_robot_or_one_spec_error(tmp_path_factory, text):
    path = tmp_path_factory.mktemp("fuzz") / "fuzz.yaml"
    path.write_text(text, encoding="utf-8", errors="surrogatepass")
    try:
        load_spec(path)
    except SpecError as exc:
        assert "\n" not in str(exc) and str(exc).startswith(f"{path}: ")


_NUMBER_BITS = [
    "[",
    "]",
    ",",
    " ",
    "1",
    "-2.5",
    "1e400",
    "nan",
    "Infinity",
    "true",
    "null",
    '"3"',
    "{}",
    "9" * 400,
]


@settings(max_examples=300, deadline=None)
@given(st.lists(st.sampled_from(_NUMBER_BITS) | st.text(max_size=3), min_size=1, max_size=30).map("".join))
def test_any_option_text_is_finite_numbers_or_one_user_error(text):
    try:
        values = numbers(text, "--q")
    except UserError as exc:
        assert "\n" not in str(exc) and str(exc).startswith("--q: ")
    else:
        assert all(isinstance(v, float) and abs(v) < float("inf") for v in values)
