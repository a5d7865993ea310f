"""Pydantic's validation errors turned into one line: ``file: field.path: reason``."""

from __future__ import annotations

import difflib
import typing
from typing import Any

from pydantic import BaseModel, ValidationError

from .schema import RobotSpec, SpecError

_UNION_TAGS = ("TaskSpec", "list[TaskSpec]")  # pydantic names the member of `task`'s union it tried


def _format_loc(loc: tuple) -> str:
    out = ""
    for part in _untagged(loc):
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else str(part))
    return out


def _untagged(loc: tuple) -> tuple:
    return tuple(p for p in loc if p not in _UNION_TAGS)


def _model_at(loc: tuple) -> type[BaseModel] | None:
    """The spec model that owns the mapping at `loc` (to list its keys for an unknown-key error)."""
    model: type[BaseModel] | None = RobotSpec
    for part in _untagged(loc):
        if isinstance(part, int):
            continue
        if model is None or part not in model.model_fields:
            return None
        model = _unwrap(model.model_fields[part].annotation)
    return model


def _unwrap(tp: Any) -> type[BaseModel] | None:
    """The model inside an annotation such as ``X | None`` or ``list[X]``, if any."""
    while not (isinstance(tp, type) and issubclass(tp, BaseModel)):
        args = [a for a in typing.get_args(tp) if a is not type(None)]
        if not args:
            return None
        tp = args[0]
    return tp


def _reason(err: dict) -> str:
    kind, value, ctx = err["type"], err.get("input"), err.get("ctx") or {}
    shown = repr(value) if len(repr(value)) <= 40 else repr(value)[:37] + "..."
    if kind == "spec":
        return err["msg"]
    if kind == "extra_forbidden":
        model, key = _model_at(err["loc"][:-1]), str(err["loc"][-1])
        if model is None:
            return "unknown key"
        close = difflib.get_close_matches(key, model.model_fields, n=1)
        hint = f"did you mean {close[0]!r}? " if close else ""
        return f"unknown key ({hint}allowed: {', '.join(model.model_fields)})"
    if kind == "missing":
        return "required field missing"
    if kind == "finite_number":
        return f"must be a finite number, got {shown}"
    if kind in ("float_type", "float_parsing"):
        return f"expected a number, got {shown}"
    if kind == "list_type":
        return f"expected a list, got {shown}"
    if kind in ("model_type", "dict_type", "model_attributes_type"):
        return f"expected a mapping, got {shown}"
    if kind == "string_type":
        return f"expected a string, got {shown}"
    if kind == "literal_error":
        return f"expected {ctx.get('expected')}, got {shown}"
    return f"{err['msg']} (got {shown})"


def from_validation(exc: ValidationError, label: str, data: dict) -> SpecError:
    errors = exc.errors()
    # `task` is one constraint or a list of them: report only the errors of the form written
    written = "list[TaskSpec]" if isinstance(data.get("task"), list) else "TaskSpec"
    kept = [e for e in errors if written in e["loc"] or not any(t in e["loc"] for t in _UNION_TAGS)]
    errors = kept or errors
    first = errors[0]
    reason = _reason(first)
    if len(errors) > 1:
        reason += f" (and {len(errors) - 1} more error{'s' if len(errors) > 2 else ''})"
    return SpecError(label, _format_loc(first["loc"]), reason)
