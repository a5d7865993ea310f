"""The Jinja templates of every backend (``templates/``) and the environment that renders them."""

from __future__ import annotations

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


def environment() -> jinja2.Environment:
    """The templates' environment; text from a spec goes through the ``comment`` and ``docstring``
    filters (``ikgen.codegen.encode``), string constants through ``tojson``."""
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(template_dir())),
        keep_trailing_newline=True,
        trim_blocks=True,
        lstrip_blocks=True,
        undefined=jinja2.StrictUndefined,
    )
    env.filters["comment"] = comment_text
    env.filters["docstring"] = docstring_text
    return env


def html_environment() -> jinja2.Environment:
    """The environment of the HTML pages (templates/view/): every value escaped unless marked safe."""
    return jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(template_dir())),
        autoescape=True,
        undefined=jinja2.StrictUndefined,
        keep_trailing_newline=True,
    )
