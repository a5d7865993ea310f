"""pytest configuration: ``--slow`` runs the long property runs, skipped by default."""

from __future__ import annotations

import pytest


def pytest_addoption(parser: pytest.Parser) -> None:
    parser.addoption("--slow", action="store_true", help="also run the long property runs (marked slow)")


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    if config.getoption("--slow"):
        return
    skip = pytest.mark.skip(reason="long property run: use --slow (CI runs the fixed seeded sample)")
    for item in items:
        if "slow" in item.keywords:
            item.add_marker(skip)
