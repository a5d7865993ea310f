"""The C solvers' build (templates/c/runtime/native_build.py), which every loader generated/NAME_ik_c.py
copies, called directly on a stand-in solver (templates/c/runtime/loader_stand_in.py): the compiler
and the flags chosen from the environment, one build per hash of the source and the flags, a build
found again without a compiler, a damaged build rebuilt, and the errors a user can cause."""

from __future__ import annotations

import importlib.util
import shutil
import sys

import pytest
from support import ROOT

FOLDER = ROOT / "templates" / "c" / "runtime"
SOURCE = "int stand_in_ik_answer(void) { return 42; }\n"
needs_cc = pytest.mark.skipif(
    not any(shutil.which(c) for c in ("cc", "gcc", "clang")), reason="no C compiler"
)


@pytest.fixture
def build(monkeypatch):
    """native_build.py as a module, its stand-ins imported from loader_stand_in.py; $CC and
    $IKGEN_CFLAGS unset."""
    monkeypatch.syspath_prepend(str(FOLDER))
    monkeypatch.delenv("CC", raising=False)
    monkeypatch.delenv("IKGEN_CFLAGS", raising=False)
    spec = importlib.util.spec_from_file_location("native_build_under_test", FOLDER / "native_build.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    yield module
    sys.modules.pop("loader_stand_in", None)


def test_the_flags_come_from_ikgen_cflags(build, monkeypatch):
    assert build.compiler_flags() == build.CFLAGS == ("-std=c99", "-O3", "-fno-math-errno", "-fPIC")
    monkeypatch.setenv("IKGEN_CFLAGS", "-O1 -g")
    assert build.compiler_flags() == ("-std=c99", "-O1", "-g", "-fPIC")
    monkeypatch.setenv("IKGEN_CFLAGS", '-O1 "-g')
    with pytest.raises(RuntimeError, match="IKGEN_CFLAGS"):
        build.compiler_flags()


def test_the_compiler_and_the_cache_come_from_the_environment(build, monkeypatch, tmp_path):
    monkeypatch.setenv("PATH", str(tmp_path))  # nothing on it
    assert build.find_compiler() is None
    (tmp_path / "mycc").write_text("#!/bin/sh\n")
    (tmp_path / "mycc").chmod(0o755)
    monkeypatch.setenv("CC", "mycc -m64")  # $CC first, with its own flags
    assert build.find_compiler() == "mycc -m64"
    monkeypatch.setenv("IKGEN_CACHE", str(tmp_path / "cache"))
    assert build.cache_dir() == tmp_path / "cache"
    monkeypatch.delenv("IKGEN_CACHE")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    assert build.cache_dir() == tmp_path / "xdg" / "ikgen"


@needs_cc
def test_a_source_is_built_once_per_hash_and_found_again_without_a_compiler(build, monkeypatch, tmp_path):
    source, cache = tmp_path / "stand_in_ik.c", tmp_path / "cache"
    source.write_text(SOURCE)
    calls, path = build.build(source, cache)
    assert calls.lib.stand_in_ik_answer() == 42
    assert path.parent.name == f"stand_in_ik-{build._build_key(source)}" and path.name == "libstand_in_ik.so"
    assert [p.name for p in cache.iterdir()] == [path.parent.name]  # no scratch folder left behind
    monkeypatch.setenv("PATH", str(tmp_path / "empty"))  # no compiler from here on
    assert build.build(source, cache)[1] == path  # the same hash: the build found, not made
    monkeypatch.setenv("IKGEN_CFLAGS", "-O1")  # other flags: another hash, which needs the compiler
    assert build._build_key(source) != path.parent.name.split("-")[1]
    with pytest.raises(build.CompilerNotFound, match="set \\$CC"):
        build.build(source, cache)
    monkeypatch.delenv("IKGEN_CFLAGS")
    source.write_text(SOURCE.replace("42", "43"))  # another source: another hash too
    with pytest.raises(build.CompilerNotFound):
        build.build(source, cache)


@needs_cc
def test_a_damaged_build_is_built_again_and_a_failing_compiler_is_one_message(build, tmp_path, monkeypatch):
    source, cache = tmp_path / "stand_in_ik.c", tmp_path / "cache"
    source.write_text(SOURCE)
    damaged = cache / f"stand_in_ik-{build._build_key(source)}" / "libstand_in_ik.so"
    damaged.parent.mkdir(parents=True)
    damaged.write_bytes(b"\x7fELF truncated")  # a build cut short (one loaded here cannot be changed)
    calls, path = build.build(source, cache)
    assert path == damaged and calls.lib.stand_in_ik_answer() == 42
    source.write_text("int stand_in_ik_answer(void) { return }\n")
    with pytest.raises(RuntimeError, match="stand_in_ik.c: the C compiler failed"):
        build.build(source, cache)
    with monkeypatch.context() as env:  # a compiler that fails saying nothing: its status, not a bare colon
        env.setenv("CC", "false")
        with pytest.raises(RuntimeError, match=r"failed \(false exited with status 1, saying nothing\)$"):
            build.build(source, cache / "silent")
    blocked = tmp_path / "a file"
    blocked.write_text("")
    source.write_text(SOURCE)
    with pytest.raises(PermissionError, match="cannot write the build cache.*IKGEN_CACHE"):
        build.build(source, blocked / "cache")
