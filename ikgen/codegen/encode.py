"""Safe encodings for text a user supplies (file, robot and joint names) on its way into generated code.

Nothing from a spec reaches a generated file as raw text: names the code uses are validated
identifiers, strings are quoted literals, and text in comments is escaped so that it cannot end the
comment (a newline in a Python comment, ``*/`` in a C one) or the docstring it stands in.
"""

from __future__ import annotations

import json
import re

IDENTIFIER = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")


def comment_text(text: object) -> str:
    """``text`` on one line, safe inside a ``#`` comment and a ``/* */`` comment.

    Every character that is not printable (newlines, carriage returns, other control and separator
    characters) is written as its escape (``\\n``, ``\\x0b``, ``\\u2028``); ``*/`` becomes ``*\\/``.
    """
    out = "".join(ch if ch.isprintable() else _escape(ch) for ch in str(text))
    return out.replace("*/", "*\\/")


def _escape(ch: str) -> str:
    return json.dumps(ch)[1:-1] if ord(ch) < 0x80 else ch.encode("unicode_escape").decode("ascii")


def docstring_text(text: object) -> str:
    """``text`` safe inside a triple-quoted Python docstring (also escapes backslashes and quotes)."""
    return comment_text(text).replace("\\", "\\\\").replace('"', '\\"')


def string_literal(text: object) -> str:
    """A double-quoted literal that Python and C both read back as ``text`` (ASCII, JSON escapes)."""
    return json.dumps(str(text), ensure_ascii=True)


def identifier(text: object) -> str:
    """``text`` when it is an identifier ([A-Za-z_][A-Za-z0-9_]*), else ValueError: names that
    become code (the module prefix, symbol names) are never escaped, only checked."""
    text = str(text)
    if not IDENTIFIER.fullmatch(text):
        raise ValueError(f"not an identifier: {text!r}")
    return text
