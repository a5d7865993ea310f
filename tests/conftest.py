"""pytest configuration: ``--slow`` runs the long property runs, skipped by default; the C solvers are
built at -O0 (``IKGEN_CFLAGS``, unless set): the same bits as the shipped -O3 in a tenth to a quarter of
the build time (tests/test_c_backend.py checks the bits on one solver of each kind of C runtime)."""

from __future__ import annotations

import os

import pytest
from support import TEST_CFLAGS


def pytest_configure(config: pytest.Config) -> None:
    os.environ.setdefault("IKGEN_CFLAGS", TEST_CFLAGS)


def pytest_addoption(parser: pytest.Parser) -> None:
    parser.addoption("--slow", action="store_true", help="also run the long property runs (marked slow)")


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    for item in items:
        group = _derivation_group(item)
        if group is not None:
            item.add_marker(pytest.mark.xdist_group(group))
    if config.getoption("--slow"):
        return
    skip = pytest.mark.skip(reason="long property run: use --slow (CI runs the fixed seeded sample)")
    for item in items:
        if "slow" in item.keywords:
            item.add_marker(skip)


def _derivation_group(item: pytest.Item) -> str | None:
    """The tests that share a derivation cached in their process (``support.shipped_plan``, the
    calibrated arms' ``solver``) run in one worker (``--dist loadgroup``, pyproject.toml): split over
    two, each worker derived the same robots again."""
    params, file = (item.callspec.params if hasattr(item, "callspec") else {}), item.path.name
    if file == "test_calibrated.py":
        kind = params.get("kind") or (params["case"][0] if "case" in params else None)
        return None if kind is None else f"calibrated {kind}"
    if file == "test_general_6r.py" and isinstance(params.get("kind"), str):
        return f"general 6R {params['kind']}"  # solver_for(kind)
    if file in ("test_generated.py", "test_ikfast.py", "test_acceptance.py") and isinstance(
        params.get("name"), str
    ):
        return f"shipped {params['name']}"
    if file == "test_codegen_safety.py":
        return "codegen safety"  # _plan()
    return None
