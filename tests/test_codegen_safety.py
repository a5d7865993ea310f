"""Nothing a user supplies reaches generated code as code: hostile file, robot and joint names.

The property: text from a spec (its file name above all, which the header comments quote) changes
only comments, docstrings and string constants. The Python module's syntax tree without docstrings,
and the C files without comments, are those of a benign name; a payload never runs.
"""

from __future__ import annotations

import ast
import copy
import dataclasses
import functools
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from support import ROOT

from ikgen.backends.c import render_c
from ikgen.backends.python import render_python
from ikgen.codegen.encode import comment_text, identifier
from ikgen.derive import derive
from ikgen.spec import load_spec

CC = shutil.which(os.environ.get("CC", "cc")) or shutil.which("gcc")
STRICT = ["-std=c99", "-O2", "-Wall", "-Wextra", "-Werror", "-pedantic"]

# Each payload would run (Python) or define a symbol (C) if it were pasted into the file.
PAYLOADS = [
    "x\nimport pathlib; pathlib.Path('PWNED').touch()\n#.yaml",
    "x\r__import__('pathlib').Path('PWNED').touch()\r#.yaml",
    'x"""; __import__("pathlib").Path("PWNED").touch(); """.yaml',
    "x*/ int pwned_symbol(void) { return 1; } /*.yaml",
    "x\\\nimport pathlib\\\n.yaml",
    "x\u2028import pathlib\u2029\x0b\x0c\x1c.yaml",
    "x??/\n*/#error pwned\n/*.yaml",
    "naïve ∥ ünïcödé.yaml",
]


@functools.cache
def _plan():
    return derive(load_spec(ROOT / "specs" / "planar_2r.yaml"))


def _with(**changes):
    plan = copy.copy(_plan())
    return dataclasses.replace(plan, **changes)


def _python_tree(source: str) -> str:
    """The module's syntax tree without docstrings (comments are not in it)."""
    tree = ast.parse(source)
    for node in ast.walk(tree):
        body = getattr(node, "body", None)
        first = body[0] if isinstance(body, list) and body else None
        value = first.value if isinstance(first, ast.Expr) else None
        if isinstance(value, ast.Constant) and isinstance(value.value, str):
            body[0] = ast.Pass()
    return ast.dump(tree)


def _c_code(text: str) -> str:
    """C text without its /* */ comments (a comment ends at the first */, as the compiler reads it)."""
    return re.sub(r"/\*.*?\*/", " ", text, flags=re.S)


@settings(max_examples=25, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow])
@given(
    st.one_of(st.sampled_from(PAYLOADS), st.text(st.characters(blacklist_characters="/\x00"), max_size=40))
)
def test_a_file_name_changes_only_comments(name):
    benign = _with(spec_source="benign.yaml")
    hostile = _with(spec_source=name)
    assert _python_tree(render_python(hostile)) == _python_tree(render_python(benign))
    for (file, text), (_, reference) in zip(render_c(hostile).items(), render_c(benign).items(), strict=True):
        if file.endswith(".py"):
            assert _python_tree(text) == _python_tree(reference)
        else:
            assert _c_code(text) == _c_code(reference)


@pytest.mark.parametrize("text", PAYLOADS)
def test_comment_text_is_one_printable_line_that_cannot_close_a_comment(text):
    out = comment_text(text)
    assert out.isprintable() and "*/" not in out
    assert "\n" not in out and "\r" not in out


def test_joint_names_reach_code_as_string_literals():
    names = ["a\nimport os", 'b"); pwned("']
    source = render_python(_with(joint_names=names))
    module = {}
    exec(compile(source, "<hostile>", "exec"), module)
    assert list(module["JOINT_NAMES"]) == names


@pytest.mark.parametrize("name", ["planar 2r", "x\nimport os", "a*/b", "2r"])
def test_a_robot_name_that_is_not_an_identifier_is_refused(name):
    with pytest.raises(ValueError, match="not an identifier"):
        render_python(_with(name=name))
    with pytest.raises(ValueError, match="not an identifier"):
        identifier(name)


@pytest.mark.skipif(CC is None, reason="no C compiler")
@pytest.mark.parametrize("payload", [p for p in PAYLOADS if "/" not in p])  # a file name has no "/"
def test_generate_from_a_hostile_file_name_runs_no_payload(payload, tmp_path):
    """End to end: the spec file itself has the hostile name; generate (with its self-check, which
    imports the module and the loader) in both languages, then import and compile the results."""
    spec = tmp_path / payload
    spec.write_bytes((ROOT / "specs" / "planar_2r.yaml").read_bytes())
    out = tmp_path / "out"
    for lang in ("python", "c"):
        done = subprocess.run(
            [sys.executable, "-m", "ikgen.cli", "generate", str(spec), "--lang", lang, "-o", str(out)],
            capture_output=True,
            text=True,
            cwd=tmp_path,
        )
        assert done.returncode == 0, done.stderr
    for module in ("planar_2r_ik", "planar_2r_ik_c"):
        done = subprocess.run(
            [sys.executable, "-c", f"import {module}"], capture_output=True, text=True, cwd=out
        )
        assert done.returncode == 0, done.stderr
    done = subprocess.run(
        [CC, *STRICT, "-c", str(out / "planar_2r_ik.c"), "-o", str(tmp_path / "x.o")],
        capture_output=True,
        text=True,
    )
    assert done.returncode == 0 and done.stderr == "", done.stderr
    symbols = subprocess.run(["nm", str(tmp_path / "x.o")], capture_output=True, text=True).stdout
    assert "pwned" not in symbols
    assert not list(Path(tmp_path).rglob("PWNED"))
