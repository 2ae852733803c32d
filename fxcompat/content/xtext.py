"""DirectX `.x` text as records: the header and bounds checks, the parse, and numbers read.

Owns the text layer of the `.x` importer: refusing binary, compressed and oversized files and
C-runtime NaNs before anything is parsed, the lark parser over `grammar/x.lark` (the generic
structure: `XObject`s with their members, `XReference`s, strings, runs of numbers) with its
syntax errors located at a line and column, and `DataReader`, which reads an object's numbers
front to back as counts, floats, indices and polygons, blaming the number in question. What the
objects mean (frames, meshes, materials) is `xfile.py`'s business; every error here is an
`FxError` (E0100).
"""

from __future__ import annotations

import functools
import re
from collections.abc import Iterator
from dataclasses import field
from typing import Any

import numpy as np
from lark import Lark, Token, Transformer, v_args
from lark.exceptions import UnexpectedCharacters, UnexpectedInput, UnexpectedToken
from numpy.typing import NDArray

from fxcompat.diagnostics import Code, FxError
from fxcompat.records import record
from fxcompat.source import SourceFile, Span, split_lines

F64 = NDArray[np.float64]
I64 = NDArray[np.int64]
At = tuple[int, int]  # a 1-based line and column

MAX_X_BYTES = 16 << 20  # course models are a few MB; bigger input is refused before reading
MAX_OBJECTS = 1 << 17  # braces, strings, GUIDs: each an object or token (~20 us to parse)
MAX_NESTING = 200  # objects inside objects; frames are walked recursively
HEADER_CHARS = 16  # "xof 0303txt 0032"
_TEXT_HEADER = "'xof 0303txt 0032'"


def read_objects(source: SourceFile) -> tuple[XObject, ...]:
    """The top-level objects of a whole `.x` text, header included (checked, then skipped)."""
    _check_header(source)
    _check_bounds(source)
    return _parse(source)


# --- header and bounds -------------------------------------------------------------------------

_NOT_TEXT = {
    "bin ": "a binary DirectX .x file",
    "tzip": "a compressed (MSZip) text DirectX .x file",
    "bzip": "a compressed (MSZip) binary DirectX .x file",
}
_NAN = re.compile(r"[-+]?\d+\.#[A-Za-z]+\d*")  # how a C runtime prints NaN and infinity


def _check_header(source: SourceFile) -> None:
    """Refuse big, binary and compressed files, and any header but `xof 03xxtxt 0032|0064`."""
    text, shown = source.text, source.name
    head = text[:HEADER_CHARS]
    if len(text) > MAX_X_BYTES:
        raise _too_big(shown, len(text))
    kind = _NOT_TEXT.get(head[8:12]) if head.startswith("xof ") else None
    if kind is not None:
        message = f"it is {kind}; only text .x files ({_TEXT_HEADER}) are read"
        raise FxError.at(Code.CONTENT, f"cannot load model {shown!r}: {message}")
    checks = (
        (0, head[:4] == "xof ", "it does not begin with 'xof ' (not a DirectX .x file)"),
        (4, re.fullmatch(r"03\d\d", head[4:8]) is not None, "format version 03xx expected"),
        (8, head[8:12] == "txt ", "the format after the version should be 'txt '"),
        (12, head[12:16] in ("0032", "0064"), "float size 0032 or 0064 expected"),
    )
    for col, ok, problem in checks:
        if not ok:
            message = f"the header {head!r} is not a text .x header like {_TEXT_HEADER}: {problem}"
            raise FxError.at(Code.CONTENT, message, Span.point(source, 1, col + 1))


def _check_bounds(source: SourceFile) -> None:
    """Refuse text that would make too many objects, and C-runtime NaNs ('1.#QNAN0')."""
    text, shown = source.text, source.name
    structure = text.count("{") + text.count('"') // 2 + text.count("<")
    if structure > MAX_OBJECTS:
        message = f"{structure} braces, strings and GUIDs; fxcompat reads at most {MAX_OBJECTS}"
        raise FxError.at(Code.CONTENT, f"cannot load model {shown!r}: it has {message}")
    nan = _NAN.search(text) if ".#" in text else None
    if nan is not None:
        at, found = _line_col(text, nan.start()), nan.group()
        raise content_error(source, at, f"{found!r} is not a finite number", len(found))


def check_size(shown: str, size: int) -> None:
    """Refuse a file of `size` bytes before reading it when it is over MAX_X_BYTES."""
    if size > MAX_X_BYTES:
        raise _too_big(shown, size)


def _too_big(shown: str, size: int) -> FxError:
    limit = f"fxcompat reads .x files of at most {MAX_X_BYTES >> 20} MiB"
    return FxError.at(Code.CONTENT, f"cannot load model {shown!r}: it is {size >> 20} MiB; {limit}")


def _line_col(text: str, offset: int, start: At = (1, 1)) -> At:
    """The 1-based line and column of `offset` in `text`, which begins at `start`."""
    newlines = text.count("\n", 0, offset)
    if newlines == 0:
        return start[0], start[1] + offset
    return start[0] + newlines, offset - text.rfind("\n", 0, offset)


def span_at(source: SourceFile, at: At, width: int = 1) -> Span:
    return Span(source.name, at[0], at[1], at[0], at[1] + max(1, width), source)


def content_error(source: SourceFile, at: At, message: str, width: int = 1) -> FxError:
    return FxError.at(Code.CONTENT, message, span_at(source, at, width))


# --- parse tree: objects, references, strings, number runs ------------------------------------


@record(frozen=True, slots=True)
class XReference:
    # `{ Name }` or `{ Name <GUID> }` (at the name); name is None for `{ <GUID> }`.
    name: str | None
    at: At


@record(frozen=True, slots=True)
class XObject:
    # `Kind [Name] { members }`: the template name, the object's name or None, the members in
    # order (NUMBERS and STRING tokens, references, objects), where the kind and the closing
    # brace are, how many objects deep it goes.
    kind: str
    name: str | None
    members: tuple[Token | XReference | XObject, ...]
    at: At
    end: At
    depth: int = field(default=1, compare=False)

    @property
    def who(self) -> str:
        return f"{self.kind} {self.name!r}" if self.name else f"the unnamed {self.kind}"

    @property
    def key(self) -> str:
        return self.kind.casefold()  # exporters differ: TextureFilename, TextureFileName

    def children(self) -> Iterator[XObject | XReference]:
        return (m for m in self.members if isinstance(m, XObject | XReference))


class _TooDeep(Exception):
    def __init__(self, at: At) -> None:
        self.at = at


def token_at(token: Token) -> At:
    return int(token.line or 1), int(token.column or 1)


@v_args(inline=True)
class _Builder(Transformer[Token, Any]):
    """Makes the parse-tree records as the parser reduces (no lark Tree, no recursion)."""

    def start(self, *items: Any) -> tuple[XObject, ...]:
        return tuple(i for i in items if isinstance(i, XObject))  # templates go: not read

    def object(
        self, kind: Token, name: Token | None, lbrace: Token, guid: Token | None, *rest: Any
    ) -> XObject:
        *items, rbrace = rest
        depth = 1 + max((m.depth for m in items if isinstance(m, XObject)), default=0)
        if depth > MAX_NESTING:
            raise _TooDeep(token_at(kind))
        name_text = None if name is None else str(name)
        return XObject(str(kind), name_text, tuple(items), token_at(kind), token_at(rbrace), depth)

    def reference(self, lbrace: Token, name: Token | None, guid: Token | None, _: Token) -> Any:
        return (
            XReference(None, token_at(lbrace))
            if name is None
            else XReference(str(name), token_at(name))
        )


@functools.cache
def _parser() -> Lark:
    return Lark.open_from_package(
        "fxcompat.content",
        "x.lark",
        ("grammar",),
        parser="lalr",
        lexer="contextual",
        maybe_placeholders=True,
        cache=True,
        transformer=_Builder(),
    )


def _parse(source: SourceFile) -> tuple[XObject, ...]:
    """The top-level objects; syntax errors become located FxErrors."""
    body = " " * HEADER_CHARS + source.text[HEADER_CHARS:]  # columns stay those of the file
    try:
        objects = _parser().parse(body)
    except UnexpectedInput as exc:
        raise _syntax_error(exc, source) from None
    except _TooDeep as exc:
        raise content_error(
            source, exc.at, f"objects are nested more than {MAX_NESTING} deep"
        ) from None
    assert isinstance(objects, tuple)
    return objects


_TERMINAL_WORDS = {
    "LBRACE": "'{'",
    "RBRACE": "'}'",
    "NAME": "a name",
    "GUID": "a GUID",
    "STRING": "a string",
    "NUMBERS": "a number",
    "TEMPLATE_BODY": "the template's '{ ... }'",
    "TEMPLATE": "'template'",
}


def _syntax_error(exc: UnexpectedInput, source: SourceFile) -> FxError:
    at = (int(getattr(exc, "line", 0) or 0), int(getattr(exc, "column", 0) or 0))
    token = getattr(exc, "token", None)
    if isinstance(exc, UnexpectedCharacters):
        what = f"unexpected character {exc.char!r}"
    else:
        at_end = token is None or token.type == "$END"
        found = "end of file" if at_end else repr(str(token))
        expected = sorted({_TERMINAL_WORDS.get(t, t) for t in getattr(exc, "expected", ())})
        hint = f", expected {' or '.join(expected)}" if 0 < len(expected) <= 4 else ""
        what = f"unexpected {found}{hint}"
        if at_end or at[0] < 1:
            lines = split_lines(source.text.rstrip()) or [""]
            at = (len(lines), len(lines[-1]) + 1)
    width = len(str(token)) if isinstance(exc, UnexpectedToken) else 1
    return content_error(source, at, f"syntax error: {what}", width)


# --- numbers ----------------------------------------------------------------------------------

_COMMENT = re.compile(r"(?://|#)[^\n]*")
_TO_SPACES = bytes.maketrans(b",;", b"  ")
_NUMERIC = np.zeros(256, dtype=bool)
_NUMERIC[np.frombuffer(b"0123456789.+-eE", dtype=np.uint8)] = True
_FRACTIONAL = np.zeros(256, dtype=bool)
_FRACTIONAL[np.frombuffer(b".eE", dtype=np.uint8)] = True


def _run_codes(text: str) -> NDArray[np.uint8]:
    """The run's characters as bytes, comments blanked (so offsets are the text's)."""
    if "/" in text or "#" in text:
        text = _COMMENT.sub(lambda m: " " * len(m.group()), text)
    return np.frombuffer(text.encode("ascii", "replace"), dtype=np.uint8)


def _run_values(run: Token) -> tuple[F64, NDArray[np.bool_]]:
    """(values, integral): each number of the run, and whether it was written as an integer."""
    codes = _run_codes(str(run))
    numeric = _NUMERIC[codes]
    starts = numeric & ~np.concatenate(([False], numeric[:-1]))
    count = int(starts.sum())
    number_of_char = np.cumsum(starts) - 1
    fractional = np.bincount(number_of_char[_FRACTIONAL[codes]], minlength=count) > 0
    values = np.fromstring(codes.tobytes().translate(_TO_SPACES), sep=" ")
    assert len(values) == count, "the NUMBERS terminal admits only well-formed numbers"
    return values, ~fractional


def _run_number(run: Token, index: int) -> tuple[At, str]:
    """Where the run's `index`-th number is, and its text (for messages only)."""
    text = str(run)
    numeric = _NUMERIC[_run_codes(text)].astype(np.int8)
    edges = np.flatnonzero(np.diff(np.concatenate(([0], numeric, [0]))))
    start, stop = int(edges[2 * index]), int(edges[2 * index + 1])
    return _line_col(text, start, token_at(run)), text[start:stop]


@record(frozen=True, slots=True)
class Polygons:
    # sizes (f,): indices per face; corners (sum(sizes),): the indices, face after face;
    # size_at (f,): where each face's size is among the object's numbers (for messages).
    sizes: I64
    corners: I64
    size_at: I64


class DataReader:
    """The numbers of one object's data, read front to back.

    Errors name the object and what was being read, and point at the number in question, or
    at where the data ends when it runs out.
    """

    def __init__(self, obj: XObject, source: SourceFile) -> None:
        self.obj, self.source = obj, source
        self.runs, self.end = _numeric_data(obj, source)
        pairs = [_run_values(r) for r in self.runs]
        self.values = np.concatenate([v for v, _ in pairs]) if pairs else np.zeros(0)
        self.integral = np.concatenate([i for _, i in pairs]) if pairs else np.zeros(0, bool)
        self.run_starts = np.cumsum([0] + [len(v) for v, _ in pairs])
        self.pos = 0
        bad = np.flatnonzero(~np.isfinite(self.values))  # 1e999, or a 400-digit integer
        if bad.size:
            raise self.error(int(bad[0]), f"{self.number(int(bad[0]))[1]} is not a finite number")

    @property
    def left(self) -> int:
        return len(self.values) - self.pos

    def number(self, index: int) -> tuple[At, str]:
        run = int(np.searchsorted(self.run_starts, index, side="right")) - 1
        return _run_number(self.runs[run], index - int(self.run_starts[run]))

    def error(self, index: int | None, message: str) -> FxError:
        """An FxError about the object, at number `index` (None: where its data ends)."""
        if index is None or index >= len(self.values):
            span = span_at(self.source, self.end)
        else:
            at, text = self.number(index)
            span = span_at(self.source, at, len(text))
        return FxError.at(Code.CONTENT, f"{self.obj.who}: {message}", span)

    def count(self, what: str) -> int:
        """One non-negative integer: a count."""
        if self.left < 1:
            raise self.error(None, f"the data ends before {what}")
        index = self.pos
        if not self.integral[index] or not 0 <= self.values[index] <= 2**53:
            found = self.number(index)[1]
            raise self.error(index, f"{what} must be a non-negative integer, found {found}")
        self.pos += 1
        return int(self.values[index])

    def floats(self, rows: int, width: int, what: str) -> F64:
        """(rows, width) floats; `what` names the rows ('vertices')."""
        if rows * width > self.left:
            got = self.left // width
            raise self.error(None, f"the data ends after {got} of the {rows} {what}")
        block = self.values[self.pos : self.pos + rows * width]
        self.pos += rows * width
        return block.reshape(rows, width).copy()

    def indices(self, at: I64, limit: int, what: str) -> I64:
        """The integers at positions `at` (any shape), each in [0, limit)."""
        values = self.values[at]
        bad = ~self.integral[at] | (values < 0) | (values >= limit)
        if bad.any():
            index = int(at[bad][0])
            found = self.number(index)[1]
            raise self.error(index, f"{what} {found} is not one of the {limit}")
        return values.astype(np.int64)

    def polygons(self, count: int, limit: int, what: str) -> Polygons:
        """`count` faces `k; i1, ..., ik` (k >= 3), each index in [0, limit)."""
        if count > self.left:  # checked before anything of that size is made
            raise self.error(None, f"the data holds fewer than the {count} faces its count says")
        size_at = self._uniform_faces(count)
        if size_at is None:
            size_at = self._mixed_faces(count)
        sizes = self.values[size_at].astype(np.int64)
        self.pos = int(size_at[-1] + sizes[-1] + 1) if count else self.pos
        corners = self.indices(np.repeat(size_at + 1, sizes) + corner_ranks(sizes), limit, what)
        return Polygons(sizes, corners, size_at)

    def _uniform_faces(self, count: int) -> I64 | None:
        """Where each face's size is if every face has as many indices as the first (the fast
        path), else None."""
        if count == 0:
            return np.zeros(0, np.int64)
        if not self.integral[self.pos] or not 3 <= self.values[self.pos] <= self.left:
            return None
        size = int(self.values[self.pos])
        stop = self.pos + count * (size + 1)
        if stop > len(self.values):
            return None
        size_at = np.arange(self.pos, stop, size + 1)
        if np.all(self.values[size_at] == size) and np.all(self.integral[size_at]):
            return size_at
        return None

    def _mixed_faces(self, count: int) -> I64:
        """Where each face's size is, one face at a time (the fallback)."""
        size_at, pos, values = np.zeros(count, np.int64), self.pos, self.values
        for face in range(count):
            if pos >= len(values):
                raise self.error(None, f"the data ends after {face} of the {count} faces")
            size = values[pos]
            if not self.integral[pos] or size < 3:
                message = f"face {face} has {self.number(pos)[1]} indices; a face needs 3 or more"
                raise self.error(pos, message)
            if size >= len(values) - pos:
                raise self.error(None, f"the data ends in face {face} of the {count}")
            size_at[face], pos = pos, pos + int(size) + 1
        return size_at

    def done(self, what: str) -> None:
        if self.left:
            raise self.error(self.pos, f"{self.left} numbers after {what}")


def corner_ranks(sizes: I64) -> I64:
    """0, 1, ..., sizes[0]-1, 0, 1, ..., sizes[1]-1, ...: each corner's rank in its face."""
    total = int(sizes.sum())
    return np.arange(total) - np.repeat(np.cumsum(sizes) - sizes, sizes)


def _numeric_data(obj: XObject, source: SourceFile) -> tuple[list[Token], At]:
    """The runs before the first child object, and where that data ends."""
    runs: list[Token] = []
    end, in_children = obj.end, False
    for member in obj.members:
        if isinstance(member, Token) and member.type == "STRING":
            message = f"{obj.who}: unexpected string in its data"
            raise content_error(source, token_at(member), message, len(member))
        if isinstance(member, Token):
            if in_children:
                raise content_error(
                    source, token_at(member), f"{obj.who}: numbers after its child objects"
                )
            runs.append(member)
        elif not in_children:
            in_children, end = True, member.at
    return runs, end


__all__ = [
    "HEADER_CHARS",
    "MAX_NESTING",
    "MAX_OBJECTS",
    "MAX_X_BYTES",
    "At",
    "DataReader",
    "Polygons",
    "XObject",
    "XReference",
    "check_size",
    "content_error",
    "corner_ranks",
    "read_objects",
    "span_at",
    "token_at",
]
