"""Reading YAML safely (bounded nesting and alias expansion, no complex keys) and the entry points
``load_spec`` and ``robot_from_dict``.
"""

from __future__ import annotations

import hashlib
import json
import os
import re
from typing import Any

import yaml

from ..model import Robot
from .assembly import build_robot, plain
from .schema import MAX_DEPTH, MAX_NODES, SpecError


class _Loader(yaml.SafeLoader):
    """SafeLoader that nests at most MAX_DEPTH deep, takes only plain (scalar) mapping keys, rejects
    duplicate keys and reads 1e-3 (no dot) as a float, as YAML 1.2 does."""

    _depth = 0

    def compose_node(self, parent: yaml.Node | None, index: Any) -> yaml.Node:
        """One node, refused past MAX_DEPTH levels (long before Python's recursion limit)."""
        if self._depth >= MAX_DEPTH:
            mark = self.peek_event().start_mark
            raise yaml.composer.ComposerError(None, None, f"nested more than {MAX_DEPTH} levels deep", mark)
        self._depth += 1
        try:
            return super().compose_node(parent, index)
        finally:
            self._depth -= 1

    def construct_mapping(self, node: yaml.MappingNode, deep: bool = False) -> dict:
        seen = set()
        for key_node, _ in node.value:
            if key_node.tag == "tag:yaml.org,2002:merge":
                continue
            if not isinstance(key_node, yaml.ScalarNode):
                reason = "a mapping key must be a plain name, not a list or mapping"
                raise yaml.constructor.ConstructorError(None, None, reason, key_node.start_mark)
            key = self.construct_object(key_node, deep=deep)
            if key in seen:
                raise yaml.constructor.ConstructorError(
                    None, None, f"duplicate key {key!r}", key_node.start_mark
                )
            seen.add(key)
        return super().construct_mapping(node, deep)


def _children(node: yaml.Node) -> list[yaml.Node]:
    if isinstance(node, yaml.SequenceNode):
        return list(node.value)
    if isinstance(node, yaml.MappingNode):
        return [n for pair in node.value for n in pair]
    return []


def _check_expansion(root: yaml.Node, label: str) -> None:
    """Refuse a node graph that contains itself (a recursive alias), or that expands, aliases
    followed, to more than MAX_NODES nodes or MAX_DEPTH levels ("billion laughs").

    One iterative depth-first walk, memoised per node: linear in the file's size, however far
    its aliases would expand, and without recursion.
    """
    memo: dict[int, tuple[int, int]] = {}  # id(node) -> (expanded size capped at MAX_NODES + 1, depth)
    on_path: set[int] = set()
    shared = False
    stack: list[tuple[yaml.Node, bool]] = [(root, False)]
    while stack:
        node, finished = stack.pop()
        key = id(node)
        if finished:
            on_path.discard(key)
            sizes = [memo[id(c)] for c in _children(node)]
            size = 1 + sum(n for n, _ in sizes)
            depth = 1 + max((d for _, d in sizes), default=0)
            if size > MAX_NODES:
                what = "YAML aliases expand to" if shared else "the YAML has"
                raise SpecError(label, "", f"{what} more than {MAX_NODES} nodes")
            if depth > MAX_DEPTH:
                raise SpecError(label, "", f"YAML aliases nest more than {MAX_DEPTH} levels deep")
            memo[key] = (size, depth)
        elif key in memo:
            shared = True
        elif key in on_path:
            line = node.start_mark.line + 1
            raise SpecError(label, "", f"recursive YAML alias at line {line} (an anchor used inside itself)")
        else:
            on_path.add(key)
            stack.append((node, True))
            stack.extend((c, False) for c in _children(node))


def parse_yaml(text: str, label: str) -> Any:
    """The YAML document as Python data, checked by `_check_expansion` before it is built."""
    loader = _Loader(text)
    try:
        node = loader.get_single_node()
        if node is None:
            return None
        _check_expansion(node, label)
        return loader.construct_document(node)
    finally:
        loader.dispose()


_Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(?:[0-9][0-9_]*)(?:\.[0-9_]*)?[eE][-+]?[0-9]+$"),
    list("-+0123456789"),
)


def _yaml_error(exc: yaml.YAMLError) -> str:
    mark = getattr(exc, "problem_mark", None)
    problem = getattr(exc, "problem", None) or str(exc)
    where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark is not None else ""
    return f"invalid YAML{where}: {problem}"


def load_spec(path: str | os.PathLike) -> Robot:
    """Read, validate and convert a YAML spec file; raises `SpecError` on any problem."""
    label = os.fspath(path)
    try:
        with open(path, "rb") as fh:
            raw = fh.read()
    except FileNotFoundError:
        raise SpecError(label, "", "file not found") from None
    except OSError as exc:
        raise SpecError(label, "", f"cannot read file ({exc.strerror or exc})") from None
    try:
        data = parse_yaml(raw.decode("utf-8"), label)
    except UnicodeDecodeError:
        raise SpecError(label, "", "not UTF-8 text") from None
    except yaml.YAMLError as exc:
        raise SpecError(label, "", _yaml_error(exc)) from None
    except ValueError as exc:  # an integer literal past Python's digit limit for conversion, say
        raise SpecError(label, "", f"invalid YAML: {exc}") from None
    digest = hashlib.sha256(raw).hexdigest()[:16]
    return build_robot(data, label, os.path.basename(label), digest)


def robot_from_dict(data: dict, source: str = "<memory>") -> Robot:
    """Validate and convert an already-parsed spec mapping (same rules as `load_spec`).

    The spec hash is taken over a canonical JSON dump (sorted keys, compact separators).
    """
    try:
        canonical = json.dumps(plain(data), sort_keys=True, separators=(",", ":"), default=str)
    except (RecursionError, ValueError):  # json's "Circular reference detected" is a ValueError
        raise SpecError(source, "", "the spec contains itself or nests too deeply") from None
    digest = hashlib.sha256(canonical.encode()).hexdigest()[:16]
    return build_robot(data, source, source, digest)
