"""Reading input files within bounds: a size limit, safe YAML, nesting limits for YAML and JSON.

Every YAML file of the workspace (scenarios, the ontology, formulas, representations,
configurations, reward tables) is read with :func:`load_yaml`, which refuses

* a file larger than ``max_bytes`` (default :data:`MAX_FILE_BYTES`), before reading it;
* anchors and aliases (``&a``, ``*a``, ``<<: *a``): a few lines of them can expand to
  gigabytes, and no file of ours needs them;
* a key given twice in one mapping (YAML would keep the last without a word);
* collections nested deeper than ``max_depth`` (default :data:`MAX_DEPTH`).

:func:`load_json` does the same for JSON (indexes, records): size limit and nesting limit.
Each refusal is an :class:`InputFileError` that names the file, the line where known, and
the limit with the parameter that sets it.
"""

from __future__ import annotations

import json
import os
import re
from typing import Any

import yaml

from rs_util.cli import InputError

MAX_FILE_BYTES = 8 * 1024 * 1024
"""Default size limit of an input file read whole (8 MiB: our largest YAML is a few kB)."""
MAX_JSON_BYTES = 256 * 1024 * 1024
"""Default size limit of a JSON file (256 MiB: a dataset index of 3060 samples is ~10 MB)."""
MAX_DEPTH = 32
"""Default nesting limit of YAML and JSON collections (ours nest at most 5 deep)."""


class InputFileError(InputError):
    """An input file that is too large, nested too deeply, or uses refused YAML features."""


def read_text(path: str | os.PathLike, max_bytes: int = MAX_FILE_BYTES) -> str:
    """The UTF-8 text of ``path``, refused before reading when larger than ``max_bytes``."""
    size = check_size(path, max_bytes)
    with open(path, "rb") as stream:
        data = stream.read(max_bytes + 1)
    if len(data) > max_bytes:
        raise _too_large(path, max(size, len(data)), max_bytes)
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as error:
        raise InputFileError(f"{os.fspath(path)}: not UTF-8 text (byte {error.start})") from None


def check_size(path: str | os.PathLike, max_bytes: int) -> int:
    """The size of ``path`` in bytes; `InputFileError` above ``max_bytes``."""
    size = os.stat(path).st_size
    if size > max_bytes:
        raise _too_large(path, size, max_bytes)
    return size


def load_yaml(
    path: str | os.PathLike,
    max_bytes: int = MAX_FILE_BYTES,
    max_depth: int = MAX_DEPTH,
) -> Any:
    """The YAML document of the file at ``path`` (None when empty), read safely."""
    return parse_yaml(read_text(path, max_bytes), os.fspath(path), max_depth)


def parse_yaml(text: str, where: str = "<text>", max_depth: int = MAX_DEPTH) -> Any:
    """The YAML document in ``text`` (``where`` names it in errors), read safely."""
    try:
        # PyYAML's reader checks every character as the loader is made: a NUL or another
        # control character is refused there, before any parsing.
        loader = _BoundedLoader(text, where, max_depth)
    except yaml.reader.ReaderError as error:
        raise InputFileError(f"{where}:{_unacceptable(text, error)}") from None
    try:
        return loader.get_single_data()
    except yaml.YAMLError as error:
        if isinstance(error, _Refused):
            raise InputFileError(str(error)) from None
        if isinstance(error, yaml.reader.ReaderError):
            raise InputFileError(f"{where}:{_unacceptable(text, error)}") from None
        raise InputFileError(f"{where}: not valid YAML: {' '.join(str(error).split())}") from None
    finally:
        loader.dispose()


def _unacceptable(text: str, error: yaml.reader.ReaderError) -> str:
    """Where and which character YAML does not allow (NUL, other controls, lone surrogates)."""
    line = text.count("\n", 0, error.position) + 1
    return f"{line}: character U+{error.character:04X} is not allowed in YAML"


def load_json(
    path: str | os.PathLike,
    max_bytes: int = MAX_JSON_BYTES,
    max_depth: int = MAX_DEPTH,
) -> Any:
    """The JSON document of the file at ``path``, within size and nesting limits."""
    return parse_json(read_text(path, max_bytes), os.fspath(path), max_depth)


def parse_json(text: str, where: str = "<text>", max_depth: int = MAX_DEPTH) -> Any:
    """The JSON document in ``text``; `InputFileError` if invalid or nested too deeply."""
    depth = _bracket_depth(text)
    if depth > max_depth:
        raise InputFileError(
            f"{where}: nested {depth} deep, more than the limit of {max_depth} (max_depth)"
        )
    try:
        return json.loads(text)
    except json.JSONDecodeError as error:
        raise InputFileError(f"{where}: not valid JSON: {error}") from None


def _bracket_depth(text: str) -> int:
    """The deepest nesting of ``[`` and ``{`` outside strings (without parsing the text)."""
    # Strings are cut out first (the regular expression engine is fast) so that brackets
    # inside them do not count; what is left is only structure and scalars.
    structure = re.sub(r'"(?:[^"\\]|\\.)*"', "", text)
    depth = deepest = 0
    for char in re.sub(r"[^\[\]{}]", "", structure):
        depth += 1 if char in "[{" else -1
        deepest = max(deepest, depth)
    return deepest


def _too_large(path: str | os.PathLike, size: int, max_bytes: int) -> InputFileError:
    return InputFileError(
        f"{os.fspath(path)}: {size} bytes, more than the limit of {max_bytes} bytes (max_bytes)"
    )


class _Refused(yaml.YAMLError):
    """A YAML feature or shape this loader refuses (the message is complete)."""


class _BoundedLoader(yaml.SafeLoader):
    """PyYAML's safe loader without anchors, aliases and duplicate keys, depth bounded."""

    def __init__(self, text: str, where: str, max_depth: int) -> None:
        super().__init__(text)
        self.name = where
        self.where, self.max_depth, self.depth = where, max_depth, 0

    def _at(self, mark: Any) -> str:
        return f"{self.where}:{mark.line + 1}" if mark is not None else self.where

    def compose_node(self, parent: Any, index: Any) -> Any:
        event = self.peek_event()
        if isinstance(event, yaml.AliasEvent):
            raise _Refused(
                f"{self._at(event.start_mark)}: alias '*{event.anchor}' refused "
                "(anchors and aliases are not allowed)"
            )
        anchor = getattr(event, "anchor", None)
        if anchor is not None:
            raise _Refused(
                f"{self._at(event.start_mark)}: anchor '&{anchor}' refused "
                "(anchors and aliases are not allowed)"
            )
        collection = isinstance(event, (yaml.SequenceStartEvent, yaml.MappingStartEvent))
        if collection:
            self.depth += 1
            if self.depth > self.max_depth:
                raise _Refused(
                    f"{self._at(event.start_mark)}: nested more than {self.max_depth} deep "
                    "(max_depth)"
                )
        try:
            return super().compose_node(parent, index)
        finally:
            if collection:
                self.depth -= 1

    def construct_mapping(self, node: yaml.MappingNode, deep: bool = False) -> Any:
        seen: dict[Any, Any] = {}
        for key_node, _value in node.value:
            key = self.construct_object(key_node, deep=True)
            try:
                hash(key)
            except TypeError:
                raise _Refused(f"{self._at(key_node.start_mark)}: a key must be a scalar") from None
            if key in seen:
                raise _Refused(
                    f"{self._at(key_node.start_mark)}: key '{key}' is given twice "
                    f"(first on line {seen[key].line + 1})"
                )
            seen[key] = key_node.start_mark
        return super().construct_mapping(node, deep)
