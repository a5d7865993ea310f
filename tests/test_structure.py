"""The package's structure: no import cycle among ikgen's modules (issue 12), counting the imports
made inside functions too, which only hide a cycle until the function runs."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest
from support import ROOT

PACKAGE = ROOT / "ikgen"


def _module_name(path: Path) -> str:
    parts = path.relative_to(ROOT).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def import_graph() -> dict[str, set[str]]:
    """module -> the ikgen modules it imports (relative imports, at any depth of the file)."""
    paths = {_module_name(p): p for p in PACKAGE.rglob("*.py")}
    graph = {}
    for name, path in paths.items():
        package = name if path.name == "__init__.py" else name.rsplit(".", 1)[0]
        deps = set()
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if not (isinstance(node, ast.ImportFrom) and node.level):
                continue
            base = package.split(".")[: len(package.split(".")) - node.level + 1]
            target = ".".join(base + ([node.module] if node.module else []))
            # `from . import kinematics` imports the module ikgen.kinematics, not the package
            subs = [f"{target}.{a.name}" for a in node.names if f"{target}.{a.name}" in paths]
            deps.update(subs or [target])
        graph[name] = deps & set(paths) - {name}
    return graph


def test_import_graph_has_no_cycle():
    graph = import_graph()
    assert "ikgen.generate" in graph and "ikgen.backends.c.native" in graph["ikgen.cli"]
    state: dict[str, int] = {}  # 1: on the current path, 2: done

    def visit(module: str, path: list[str]) -> None:
        state[module] = 1
        for dep in sorted(graph[module]):
            assert state.get(dep) != 1, "import cycle: " + " -> ".join([*path[path.index(dep) :], dep])
            if dep not in state:
                visit(dep, [*path, dep])
        state[module] = 2

    for module in sorted(graph):
        if module not in state:
            visit(module, [module])


def test_no_generated_line_is_over_200_characters():
    """The shipped solvers stay readable: every long expression is split into named steps."""
    long_lines = [
        f"{path.name}:{number}"
        for path in sorted((ROOT / "generated").iterdir())
        if path.suffix in (".py", ".c", ".h")
        for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1)
        if len(line) > 200
    ]
    assert not long_lines, f"{len(long_lines)} lines over 200 characters, e.g. {long_lines[:5]}"


def test_no_generated_python_names_what_it_does_not_define_or_use():
    """The shipped Python solvers carry no dead branch that names a function left out, no local that
    nothing reads, nothing defined twice: pyflakes' rules (ruff's F) pass on every one."""
    import shutil
    import subprocess

    ruff = shutil.which("ruff")
    if ruff is None:
        pytest.skip("ruff is not installed")
    files = sorted(str(p) for p in (ROOT / "generated").glob("*.py"))
    done = subprocess.run(
        [ruff, "check", "--no-cache", "--isolated", "--select", "F", *files], capture_output=True, text=True
    )
    assert done.returncode == 0, done.stdout[-3000:]


def test_every_subpackage_is_installed():
    """pyproject.toml lists the packages setuptools installs: a subpackage missing there imports from a
    checkout but not from `pip install .`."""
    tomllib = pytest.importorskip("tomllib")  # Python 3.11+

    listed = set(
        tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["tool"]["setuptools"]["packages"]
    )
    found = {_module_name(p.parent / "__init__.py") for p in PACKAGE.rglob("__init__.py")}
    assert found <= listed, f"not installed: {sorted(found - listed)}"


def test_every_family_is_one_module_with_match_derive_describe_and_one_row():
    """A decomposition rule is a module under families/ with match, derive and describe, found
    through the registry's table (the palletiser's row is its coupling test)."""
    import importlib

    from ikgen.families import registry
    from ikgen.families.base import Family

    listed = {family for families, _ in registry.RULES.values() for family in families}
    listed |= {registry.LEVEL_ARM, registry.GENERAL_6R}  # the coupling test's family, the 6R fallback
    defined = set()
    for path in sorted((PACKAGE / "families").glob("*.py")):
        module = importlib.import_module(f"ikgen.families.{path.stem}")
        families = [v for v in vars(module).values() if isinstance(v, Family)]
        if any(f.match.__module__ == module.__name__ for f in families):
            assert {"match", "derive", "describe"} <= set(vars(module)) or path.stem == "position_task", path
        defined |= {f for f in families if f.match.__module__ == module.__name__}
    assert defined == listed


def test_a_family_refuses_a_robot_it_does_not_fit_with_a_reason():
    from ikgen.families import NoDecomposition, registry
    from ikgen.spec import load_spec

    planar = load_spec(ROOT / "specs" / "planar_2r.yaml")  # fits the position and heading families only
    for task in ("transform6d", "lookat3d", "translation_direction5d", "direction3d", "ray4d", "rotation3d"):
        for family in registry.RULES[task][0]:
            with pytest.raises(NoDecomposition, match=r"\w"):
                family.match(planar, 1e-9)
    with pytest.raises(NoDecomposition, match="passive joints"):
        registry.LEVEL_ARM.match(planar, 1e-9)
