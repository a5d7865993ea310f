"""Backends: one folder a language, each with its printer (``printer.py``: the plan rendered through
``templates/<language>/``, whose ``runtime/`` holds the runtime copied into every solver) and, for a
compiled language, what builds, loads and checks a solver (``c/native.py``).

``BACKENDS`` is what ``generate.build`` and the CLI look a language up in; adding C++ or Rust is a
folder here, a template folder and one row.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from ..plan import SolutionPlan
from .c.printer import render_c
from .ikfast.printer import render_ikfast
from .python.printer import render_python


@dataclass(frozen=True)
class Backend:
    """A language's printer: the plan in, {file name: text} out."""

    language: str
    render: Callable[[SolutionPlan], dict[str, str]]


BACKENDS: dict[str, Backend] = {
    "python": Backend("python", lambda plan: {f"{plan.name}_ik.py": render_python(plan)}),
    "c": Backend("c", render_c),
    "ikfast": Backend("ikfast", render_ikfast),
}
