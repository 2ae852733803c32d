"""OBJ text checked before trimesh reads it: the byte limit, the numbers of `v`, `vt` and
`vn` lines, and every index of every `f` line, each mistake an `FxError` (E0100) located at its
line and column in the file.

trimesh reads OBJ leniently and reports a mistake, when it does, in numpy's words ("index 97
is out of bounds for axis 0 with size 3") or not at all: `f 0 1 2` (OBJ counts from 1, so 0
names no vertex) is read as if it were valid. The checks here are the format's own rules:
a corner is `v`, `v/vt`, `v//vn` or `v/vt/vn`, each a non-zero integer; a positive index counts
from the file's first element of its kind, a negative one back from the last one before the
face; a face has at least three corners. Lines of other kinds (`o`, `g`, `s`, `usemtl`, `l`,
comments) are left to trimesh, which ignores what it does not draw.
"""

from __future__ import annotations

import math

import numpy as np

from fxcompat.diagnostics import Code, FxError
from fxcompat.source import SourceFile, Span

__all__ = ["MAX_OBJ_BYTES", "check_obj", "check_obj_size"]

MAX_OBJ_BYTES = 16 << 20  # as for .x: course models are a few MB; bigger is refused unread
# The numbers each element line holds: at least, at most (v: x y z [w], or x y z r g b).
_COUNTS = {"v": (3, 7), "vt": (1, 3), "vn": (3, 3)}
_CORNER_PARTS = ("v", "vt", "vn")  # v/vt/vn: what each part of a corner indexes


def check_obj_size(shown: str, size: int) -> None:
    """Refuse an OBJ file of `size` bytes before reading it when it is over MAX_OBJ_BYTES."""
    if size > MAX_OBJ_BYTES:
        limit = f"fxcompat reads OBJ files of at most {MAX_OBJ_BYTES >> 20} MiB"
        message = f"cannot load model {shown!r}: it is {size >> 20} MiB; {limit}"
        raise FxError.at(Code.CONTENT, message)


def check_obj(source: SourceFile) -> None:
    """FxError (E0100), located, for the first malformed element or face line of `source`."""
    if not _well_formed(source.text.replace("\r\n", "\n")):
        _locate_mistake(source)


def _well_formed(text: str) -> bool:
    """Whether every element and face line is well formed, judged a kind at a time with numpy
    (the line-by-line check locates a mistake, and takes what this does not: comments on
    data lines, continuations, tabs, mixed corner forms)."""
    if "\\\n" in text or "\t" in text:
        return False
    groups: dict[str, list[str]] = {"v ": [], "vt": [], "vn": [], "f ": []}
    for line in text.split("\n"):
        group = groups.get(line[:2])
        if group is not None:
            group.append(line)
        elif line[:1] in ("v", "f", " ") and line.split(None, 1)[:1] in (["v"], ["f"]):
            return False  # a bare or indented data line
    keys = ("v ", "vt", "vn")
    counts = {kind: len(groups[key]) for kind, key in zip(_CORNER_PARTS, keys, strict=True)}
    for kind, key in zip(_CORNER_PARTS, keys, strict=True):
        if not _numbers_well_formed(groups[key], kind):
            return False
    return _faces_well_formed(groups["f "], counts)


def _numbers_well_formed(lines: list[str], kind: str) -> bool:
    least, most = _COUNTS[kind]
    rows = [line.split()[1:] for line in lines]
    if any(not least <= len(row) <= most for row in rows):
        return False
    try:
        values = np.array([v for row in rows for v in row], dtype=np.float64)
    except ValueError:  # a token that is not a number
        return False
    return bool(np.isfinite(values).all())


def _faces_well_formed(lines: list[str], counts: dict[str, int]) -> bool:
    rows = [line.split()[1:] for line in lines]
    if not rows:
        return True
    if any(len(row) < 3 for row in rows):
        return False
    corners = np.array([c for row in rows for c in row])
    slashes, doubles = np.char.count(corners, "/"), np.char.count(corners, "//")
    if (slashes != slashes[0]).any() or (doubles != doubles[0]).any() or slashes[0] > 2:
        return False  # mixed forms: left to the line-by-line check
    kinds = [kind for kind, _ in zip(_CORNER_PARTS, range(int(slashes[0]) + 1), strict=False)]
    if doubles[0]:
        kinds = ["v", "vn"]
    flat = " ".join(corners.tolist()).replace("/", " ")
    try:
        table = np.array(flat.split(), dtype=np.int64).reshape(len(corners), len(kinds))
    except (ValueError, OverflowError):  # not integers, or beyond 64 bits
        return False
    for column, kind in enumerate(kinds):
        # A negative index is judged against the whole file here, and against the lines
        # before its face by the line-by-line check when there is any.
        indices = table[:, column]
        if (indices <= 0).any() or indices.max() > counts[kind]:
            return False
    return True


def _locate_mistake(source: SourceFile) -> None:
    """The line-by-line check: FxError at the first mistake."""
    lines = list(_logical_lines(source.text))
    totals = dict.fromkeys(_CORNER_PARTS, 0)
    for _, fields in lines:
        if fields and fields[0][1] in totals:
            totals[fields[0][1]] += 1
    seen = dict.fromkeys(_CORNER_PARTS, 0)
    for number, fields in lines:
        if not fields:
            continue
        keyword = fields[0][1]
        if keyword in _COUNTS:
            _check_numbers(source, number, fields)
            seen[keyword] += 1
        elif keyword == "f":
            _check_face(source, number, fields, seen, totals)


def _logical_lines(text: str) -> list[tuple[int, list[tuple[int, str]]]]:
    """(line number, [(column, field), ...]) per line, comments dropped; a line ending in a
    backslash continues on the next (trimesh joins them too), numbered by its first line."""
    result: list[tuple[int, list[tuple[int, str]]]] = []
    pending: list[tuple[int, str]] = []
    start = 0
    for number, line in enumerate(text.replace("\r\n", "\n").split("\n"), start=1):
        if not pending:
            start = number
        body = line.split("#", 1)[0]
        continued = body.rstrip().endswith("\\")
        if continued:
            body = body.rstrip()[:-1]
        pending += _fields(body) if not pending else [(0, f) for _, f in _fields(body)]
        if not continued:
            result.append((start, pending))
            pending = []
    if pending:
        result.append((start, pending))
    return result


def _fields(line: str) -> list[tuple[int, str]]:
    """The whitespace-separated fields of a line with their 1-based columns."""
    found, col = [], 0
    for part in line.replace("\t", " ").split(" "):
        if part:
            found.append((col + 1, part))
        col += len(part) + 1
    return found


def _error(source: SourceFile, line: int, col: int, width: int, message: str) -> FxError:
    span = Span(source.name, line, max(1, col), line, max(1, col) + max(1, width), source)
    return FxError.at(Code.CONTENT, message, span)


def _check_numbers(source: SourceFile, line: int, fields: list[tuple[int, str]]) -> None:
    keyword, values = fields[0][1], fields[1:]
    least, most = _COUNTS[keyword]
    for col, text in values:
        try:
            value = float(text)
        except ValueError:
            message = f"{text[:40]!r} is not a number ('{keyword}' lines hold numbers only)"
            raise _error(source, line, col, len(text), message) from None
        if not math.isfinite(value):
            message = f"{text[:40]!r} is not a finite number"
            raise _error(source, line, col, len(text), message)
    if not least <= len(values) <= most:
        wanted = f"{least}" if least == most else f"{least} to {most}"
        message = f"a '{keyword}' line holds {wanted} numbers, not {len(values)}"
        raise _error(source, line, fields[0][0], len(keyword), message)


def _check_face(
    source: SourceFile,
    line: int,
    fields: list[tuple[int, str]],
    seen: dict[str, int],
    totals: dict[str, int],
) -> None:
    corners = fields[1:]
    if len(corners) < 3:
        message = f"a face needs at least 3 corners, not {len(corners)}"
        raise _error(source, line, fields[0][0], 1, message)
    for col, corner in corners:
        parts = corner.split("/")
        if len(parts) > 3 or not parts[0]:
            message = f"{corner[:40]!r} is not a face corner (v, v/vt, v//vn or v/vt/vn)"
            raise _error(source, line, col, len(corner), message)
        for kind, text in zip(_CORNER_PARTS, parts, strict=False):
            if text or kind == "v":
                _check_index(source, (line, col, len(corner)), kind, text, seen, totals)


def _check_index(
    source: SourceFile,
    at: tuple[int, int, int],
    kind: str,
    text: str,
    seen: dict[str, int],
    totals: dict[str, int],
) -> None:
    line, col, width = at
    try:
        index = int(text)
    except ValueError:
        message = f"the {kind} index {text[:40]!r} is not a whole number"
        raise _error(source, line, col, width, message) from None
    if index == 0:
        message = f"{kind} index 0 names no element: OBJ indices count from 1 (or back from -1)"
        raise _error(source, line, col, width, message)
    count = totals[kind] if index > 0 else seen[kind]
    if abs(index) > count:
        where = "in all" if index > 0 else "before this face"
        lines = f"{count} '{kind}' line{'' if count == 1 else 's'}"
        shown = text if len(text) <= 20 else f"{text[:20]}... ({len(text)} digits)"
        message = f"{kind} index {shown} is out of range: the file has {lines} {where}"
        raise _error(source, line, col, width, message)
