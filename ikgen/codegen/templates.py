"""The Jinja templates of every backend (``templates/``) and the environment that renders them."""

from __future__ import annotations

import functools
from pathlib import Path

import jinja2

from .encode import comment_text, docstring_text


def template_dir() -> Path:
    """The Jinja templates: inside the installed package, or the repository's top-level folder."""
    here = Path(__file__).resolve().parent.parent
    for candidate in (here / "templates", here.parent / "templates"):
        if candidate.is_dir():
            return candidate
    raise FileNotFoundError("ikgen templates folder not found")


@functools.cache
def environment() -> jinja2.Environment:
    """The templates' environment; text from a spec goes through the ``comment`` and ``docstring``
    filters (``ikgen.codegen.encode``), string constants through ``tojson``. One per process, so each
    template compiles once (Jinja reloads a template whose file changed)."""
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(template_dir())),
        keep_trailing_newline=True,
        trim_blocks=True,
        lstrip_blocks=True,
        undefined=jinja2.StrictUndefined,
    )
    env.filters["comment"] = comment_text
    env.filters["docstring"] = docstring_text
    env.filters["py_numbers"] = py_numbers
    env.filters["c_numbers"] = c_numbers
    return env


def py_numbers(value) -> str:
    """A number, or nested tuples of numbers, as a Python literal that reads back the same floats."""
    if isinstance(value, tuple):
        return "(" + ", ".join(py_numbers(v) for v in value) + ")"
    return repr(float(value))


def c_numbers(value) -> str:
    """Nested tuples of numbers as the inside of a C array initialiser: ``1.0, 2.0`` or
    ``{ 1.0, 2.0 }, { 3.0, 4.0 }``."""
    return ", ".join("{ " + c_numbers(v) + " }" if isinstance(v, tuple) else repr(float(v)) for v in value)


@functools.cache
def html_environment() -> jinja2.Environment:
    """The environment of the HTML pages (templates/view/): every value escaped unless marked safe."""
    return jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(template_dir())),
        autoescape=True,
        undefined=jinja2.StrictUndefined,
        keep_trailing_newline=True,
    )
