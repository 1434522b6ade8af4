"""Reading a model file: size limit, empty and binary input, DOCTYPE/ENTITY
refusal on the raw bytes, XML parsing (encoding included) and namespaces."""

from __future__ import annotations

import os
import re
import xml.etree.ElementTree as ET
from pathlib import Path

from vmpin.errors import InvalidModel, ModelNotFound

from .limits import MAX_FILE_BYTES
from .messages import _show

_ENTITY_DECL = re.compile(rb"<!\s*(DOCTYPE|ENTITY)", re.IGNORECASE)


def _read(path: str | os.PathLike) -> tuple[str, Path, bytes]:
    """Return (name as given, path, bytes); refuse missing, odd or huge files."""
    p = Path(os.fspath(path))
    shown = _show(os.fspath(path), None)  # as given, on one line
    if not p.exists():
        raise ModelNotFound(f"{shown}: no such file")
    if not p.is_file():
        raise InvalidModel("not a regular file", file=shown)
    size = p.stat().st_size
    if size > MAX_FILE_BYTES:
        raise InvalidModel(f"file is {size / 2**20:.1f} MiB, larger than the "
                           f"{MAX_FILE_BYTES / 2**20:.0f} MiB limit", file=shown, value=size)
    with p.open("rb") as f:
        data = f.read(MAX_FILE_BYTES + 1)  # the file may grow after stat()
    if len(data) > MAX_FILE_BYTES:
        raise InvalidModel(f"file is larger than the {MAX_FILE_BYTES / 2**20:.0f} MiB limit",
                           file=shown)
    return shown, p, data


def _parse(shown: str, data: bytes) -> ET.Element:
    """Parse XML bytes after refusing empty, binary and DOCTYPE/ENTITY input."""
    if not data.strip():
        raise InvalidModel("file is empty", file=shown)
    if b"\x00" in data:
        raise InvalidModel("binary data (NUL bytes), not XML", file=shown)
    match = _ENTITY_DECL.search(data)
    if match:
        line = data.count(b"\n", 0, match.start()) + 1
        raise InvalidModel(f"<!{match.group(1).decode().upper()}> declarations are refused "
                           f"(entity expansion), line {line}", file=shown)
    try:
        root = ET.fromstring(_keep_attribute_whitespace(data))
    except ET.ParseError as err:
        raise InvalidModel(f"not well-formed XML: {_show(err, 120)}", file=shown) from None
    except (ValueError, LookupError, RecursionError) as err:  # e.g. encoding="foo"
        raise InvalidModel(f"not readable XML: {_show(err, 120)}", file=shown) from None
    _strip_default_namespace(root)
    return root


_START_TAG = re.compile(rb"<[A-Za-z_][^<>\"']*(?:(?:\"[^\"]*\"|'[^']*')[^<>\"']*)*>")
_DIRTY_VALUE = re.compile(rb"=\s*(?:\"[^\"]*[\t\r\n]|'[^']*[\t\r\n])")
_QUOTED = re.compile(rb"\"[^\"]*\"|'[^']*'")
_WHITESPACE = re.compile(rb"\r\n|[\r\n\t]")
_ATTR_WHITESPACE = {b"\r\n": b"&#10;", b"\n": b"&#10;", b"\r": b"&#13;", b"\t": b"&#9;"}


def _keep_attribute_whitespace(data: bytes) -> bytes:
    """Escape tabs and newlines inside attribute values.

    An XML parser turns them into spaces (attribute-value normalization), but
    urdfdom's tinyxml2 keeps them and then fails on ``xyz="0\t0 1"``, dropping
    the element silently. As character references they survive ElementTree,
    so the checks see what urdfdom sees.
    """
    if not _DIRTY_VALUE.search(data):  # fast path: no value holds a tab or newline
        return data

    def escape_whitespace(match: re.Match) -> bytes:
        return _WHITESPACE.sub(lambda c: _ATTR_WHITESPACE[c.group()], match.group())

    def escape_values(tag: re.Match) -> bytes:
        return _QUOTED.sub(escape_whitespace, tag.group())

    return _START_TAG.sub(escape_values, data)


def _strip_default_namespace(root: ET.Element) -> None:
    """``<robot xmlns="...">``: urdfdom ignores namespaces, so do the same."""
    if not root.tag.startswith("{"):
        return
    ns = root.tag[: root.tag.index("}") + 1]
    for elem in root.iter():
        if isinstance(elem.tag, str) and elem.tag.startswith(ns):
            elem.tag = elem.tag[len(ns):]
