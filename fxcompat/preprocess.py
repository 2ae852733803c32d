"""The preprocessor stage: `.fx` text in, expanded text and a `LineMap` back to the sources out.

This module owns the lines, files and directives of effect text before parsing: backslash-newline
splicing, comment removal, `#include` (where it looks is `fxcompat.includes`'s), `#define`/
`#undef`, the conditionals `#if`/`#ifdef`/`#ifndef`/`#elif`/`#else`/`#endif` (evaluated by
`fxcompat.ppexpr`), `#error`, `#line`, `#pragma`, the predefined macros, and the bounds that
keep hostile input from hanging it (include depth, the number and size of the files included
in all, conditional depth, output size). Tokens and macro expansion, object-like and
function-like, live in `fxcompat.ppmacros`, with their own bounds (expansion size, nesting of
calls in arguments). It writes one output line per input line, so later stages map any
position back through the `LineMap`. Lines end at LF, CR LF or a lone CR, as fxc reads them
(`fxcompat.source.split_lines`), and a backslash before any of them splices.

Choices worth knowing:

* `#pragma` lines are kept verbatim (some, like `#pragma pack_matrix`, change meaning, so a later
  stage may read them; the parser skips them). `#pragma once` is also honoured.
* `#include` opens only files inside the include root (a folder holding the effect) and the
  include directories, judged after normalising `..` and resolving symlinks; absolute paths
  are refused. Names are read as Windows reads them: backslashes are `/`, and a name in the
  wrong case finds the file (see `fxcompat.includes`).
* After `#line`, origins name a text-less `SourceFile` (its lines are not in any file we hold, so
  no caret snippet is shown); errors found by the preprocessor itself still point at the real line.
* A line joined by backslash-newline, or changed by macro expansion, is marked `expanded` in its
  `LineOrigin`: its columns are approximate. All other lines keep their exact columns, because a
  comment on one line becomes spaces of the same length. A block comment that starts on a
  directive line and ends on a later one joins those lines into the directive, as in C; in
  other text it keeps its newlines.
* A macro call whose arguments run over several lines is joined onto the line of its first
  token, as one line, and the lines it took in are left empty, so the line count stays; a
  directive among those lines is an error (C leaves that undefined).
* Redefining a macro silently replaces it, and extra tokens after `#endif`, `#else`, `#ifdef`,
  `#ifndef` and `#undef` are ignored, as old compilers did, without a warning.
* Big files are fast paths: stretches of lines without a `#` are searched for macro names in
  one pass and copied as they are where there are none.
"""

from __future__ import annotations

import gc
import os
import re
from bisect import bisect_left
from collections.abc import Callable, Iterator, Mapping, Sequence, Set
from contextlib import contextmanager
from dataclasses import field
from functools import lru_cache
from typing import NamedTuple

from fxcompat.diagnostics import Code, Diagnostic, FxError
from fxcompat.files import read_input
from fxcompat.includes import (
    Found,
    IncludeFinder,
    IncludeProblem,
    IncludeRootArg,
    respelt_warning,
)
from fxcompat.ppexpr import IfExpression as _Expr
from fxcompat.ppexpr import Token as _Tok
from fxcompat.ppexpr import Where as _Where
from fxcompat.ppmacros import Expander, Macro, define_body, is_plain, parse_define, render, tokenize
from fxcompat.records import record
from fxcompat.source import LineMap, LineOrigin, SourceFile, Span, split_lines

__all__ = ["PREDEFINED", "Preprocessed", "files_read", "preprocess"]

PREDEFINED: Mapping[str, str] = {"FXCOMPAT": "1", "OPENGL": "1", "GLSL": "1", "MGFX": "1"}

MAX_INCLUDE_DEPTH = 32
# Work across all includes: an unguarded header included ten times by a header included ten
# times... multiplies without growing the output (empty headers write no lines), so the files
# read are counted, each inclusion once, and so is their text.
MAX_INCLUDES = 10_000
MAX_INCLUDED_CHARS = 32 * 1024 * 1024
MAX_IF_DEPTH = 256
MAX_OUTPUT_CHARS = 16 * 1024 * 1024
MAX_OUTPUT_LINES = 500_000
MAX_FILE_BYTES = 16 * 1024 * 1024

_COMMENT_RE = re.compile(r'(?P<string>"(?:\\.|[^"\\])*"?)|//.*|/\*.*?\*/|(?P<open>/\*.*)')
_DIRECTIVE_RE = re.compile(r"[ \t]*#[ \t]*([A-Za-z_][0-9A-Za-z_]*)?", re.ASCII)
_NAME_RE = re.compile(r"[A-Za-z_][0-9A-Za-z_]*", re.ASCII)
_NAME_CHARS = frozenset("0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz_")
_WORD_CHARS = _NAME_CHARS | {"."}  # what a name or number before a macro's name may end with
_FEW_MACROS = 32  # up to this many macros, lines are searched for all their names at once
# A backslash ending a line, before LF, CR LF, a lone CR or the end of the text.
_CONTINUED_RE = re.compile(r"\\[ \t]*(?:\r|\n|\Z)")
_CONDITIONALS = frozenset({"if", "ifdef", "ifndef", "elif", "else", "endif"})


@record(frozen=True, slots=True)
class Preprocessed:
    # text: the expanded text, one line per input line; line_map: the origin of each output line
    # (never empty: empty output maps to line 1 of the main file); files: the main file first,
    # then every included file in the order first included; warnings: an include found by a
    # name in another case (E0003), once per #include line.
    text: str
    line_map: LineMap
    files: tuple[SourceFile, ...]
    warnings: tuple[Diagnostic, ...] = ()  # e.g. `#if FOO(1)` with no macro FOO


def preprocess(
    source: SourceFile | str | os.PathLike[str],
    *,
    defines: Mapping[str, str] | None = None,
    include_dirs: Sequence[str | os.PathLike[str]] = (),
    include_root: IncludeRootArg = None,
) -> Preprocessed:
    """Run the preprocessor over an effect file.

    Args:
        source: a `SourceFile` (used as is; its includes resolve from the directory of its
            `name`), or the path of a file to read.
        defines: extra macros, name to replacement text ("" defines a macro as empty); they
            override the predefined `FXCOMPAT`, `OPENGL`, `GLSL` and `MGFX` (all `1`).
        include_dirs: directories searched, in order, after the including file's directory.
        include_root: the folder includes are confined to (it must contain the effect), or
            one `fxcompat.includes.find_include_root` found; default: the current folder
            when the effect is under it, else the effect's folder.

    Returns:
        The expanded text, its `LineMap` and the files read.

    Raises:
        FxError: for anything wrong in the input, located where possible.

    >>> out = preprocess(SourceFile("a.fx", "#define N 4\\nfloat v[N];\\n"))
    >>> out.text
    '\\nfloat v[4];\\n'
    >>> out.line_map.origin(2).line, out.line_map.origin(2).expanded
    (2, True)
    """
    main = source if isinstance(source, SourceFile) else _read_main(os.fspath(source))
    finder = IncludeFinder.of(main.name, include_dirs, include_root)
    with _without_cycle_collector():
        return _Run(main, defines or {}, finder).run()


def files_read(
    source: SourceFile | str | os.PathLike[str],
    *,
    defines: Mapping[str, str] | None = None,
    include_dirs: Sequence[str | os.PathLike[str]] = (),
    include_root: IncludeRootArg = None,
) -> tuple[SourceFile, ...]:
    """The files `preprocess` reads with these arguments, as far as it gets: the main file
    first, then each include in the order first included, up to the first error (an include
    that cannot be found, or is refused, is not among them). What `fxcompat.batch` keys its
    cache on: the preprocessor's output is a function of these files' names and texts and the
    arguments.

    Raises:
        FxError: only when the main file itself cannot be read, or `include_root` is given
            and is not a folder holding it.
    """
    main = source if isinstance(source, SourceFile) else _read_main(os.fspath(source))
    run = _Run(main, defines or {}, IncludeFinder.of(main.name, include_dirs, include_root))
    with _without_cycle_collector():
        try:
            run.run()
        except (FxError, RecursionError):
            pass  # the files read so far are what the error depends on
    return tuple(run.files.values())


@contextmanager
def _without_cycle_collector() -> Iterator[None]:
    """Pause Python's cycle collector for the run. A big file makes millions of small tuples
    and no reference cycles, and the collector's passes over them took over half of the time;
    reference counting still frees everything as usual."""
    enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if enabled:
            gc.enable()


# --- lines, comments and tokens ----------------------------------------------------------------


class _Logical(NamedTuple):
    # One logical line: its first physical line (1-based), how many physical lines it spans
    # (more than one after backslash-newline splicing), and its text.
    line: int
    height: int
    text: str


def _splice(text: str) -> list[_Logical]:
    """Split `text` into lines as `SourceFile.line` does (at LF, CR LF and lone CR only),
    joining backslash-newline pairs."""
    physical = split_lines(text)
    if not _CONTINUED_RE.search(text):  # the common case, kept fast for big files
        new = tuple.__new__  # several times faster than the NamedTuple constructor
        return [new(_Logical, (number, 1, line)) for number, line in enumerate(physical, 1)]
    lines: list[_Logical] = []
    start, parts = 0, []
    for index, line in enumerate(physical):
        body = line.rstrip(" \t")
        if body.endswith("\\") and index + 1 < len(physical):
            parts.append(body[:-1])
            continue
        parts.append(line)
        lines.append(_Logical(start + 1, index - start + 1, "".join(parts)))
        start, parts = index + 1, []
    return lines


def _strip_line(text: str, in_block: bool) -> tuple[str, int | None]:
    """Blank the comments of one line, keeping its length and its strings.

    Returns the new text and the state at its end: None outside a block comment, else the
    1-based column of the `/*` still open (0 when it was opened on an earlier line).
    """
    head = ""
    if in_block:
        end = text.find("*/")
        if end < 0:
            return " " * len(text), 0
        head, text = " " * (end + 2), text[end + 2 :]
    opened: list[int] = []

    def blank(found: re.Match[str]) -> str:
        if found.lastgroup == "string":
            return found.group()
        if found.lastgroup == "open":
            opened.append(len(head) + found.start() + 1)
        return " " * len(found.group())

    return head + _COMMENT_RE.sub(blank, text), (opened[0] if opened else None)


def _strip_comments(lines: list[_Logical]) -> tuple[list[_Logical], tuple[int, int] | None]:
    """Blank all comments; also return (line, col) of a block comment left open at the end.

    A directive line whose block comment goes on over later lines takes those lines in, up to
    the one where the comment ends (C reads the whole comment as one space).
    """
    out: list[_Logical] = []
    opened: tuple[int, int] | None = None
    joining = False
    for logical in lines:
        if opened is None and "/" not in logical.text:
            out.append(logical)
            continue
        text, state = _strip_line(logical.text, opened is not None)
        if state is None:
            opened = None
        elif state > 0:
            opened = (logical.line, state)
        if joining:
            head = out.pop()
            out.append(_Logical(head.line, head.height + logical.height, f"{head.text} {text}"))
        else:
            out.append(logical._replace(text=text))
        joining = state is not None and (joining or _DIRECTIVE_RE.match(text) is not None)
    return out, opened


# --- macros, files and positions ---------------------------------------------------------------


def _initial_macros(defines: Mapping[str, str]) -> dict[str, Macro]:
    """The predefined macros, then the caller's: `NAME` -> text, or `NAME(a, b)` -> body."""
    macros = {name: Macro(name, (), dynamic=name) for name in ("__FILE__", "__LINE__")}
    for name, value in {**PREDEFINED, **defines}.items():
        function_like = "(" in name  # -D 'F(a,b)=...'
        if not function_like and (not _NAME_RE.fullmatch(name) or name == "defined"):
            raise FxError.at(Code.OPTION, f"cannot define {name!r}: not a valid macro name")
        if len(split_lines(value)) > 1:
            raise FxError.at(Code.OPTION, f"the value of macro {name!r} must be a single line")
        if function_like:
            macro = _function_like_define(name, value)
        else:
            body = define_body(tokenize(_strip_line(value, False)[0]), name, None, None)
            macro = Macro(name, body, plain=is_plain(body))
        macros[macro.name] = macro
    return macros


def _function_like_define(head: str, value: str) -> Macro:
    """`-D "F(x)=x * 2"`: read as `#define F(x) x * 2` would be, errors located in the option."""
    text = f"{head} {value}"  # the option as a #define line; the caret shows it as typed
    where = _Where(SourceFile("<command line>", f"{head}={value}"), 1, "<command line>", 1)
    try:
        macro = parse_define(text, 0, where)
    except FxError as exc:  # a mistake in the option, not in the effect
        first = exc.diagnostics[0]
        raise FxError.at(Code.OPTION, first.message, first.span) from None
    if not text.startswith(f"{macro.name}("):  # `F (x)=...`: a space makes it object-like
        message = f"cannot define {head!r}: no space may come between a macro's name and '('"
        raise FxError.at(Code.OPTION, message)
    return macro


@lru_cache(maxsize=32)
def _mentions(names: frozenset[str]) -> re.Pattern[str]:
    """A pattern for any of `names` not followed by a name character (the character before
    is checked by the caller: a look-behind would keep `re` from skipping ahead quickly)."""
    words = "|".join(re.escape(name) for name in sorted(names, key=len, reverse=True))
    return re.compile(f"(?:{words})(?![0-9A-Za-z_])")


def _read_text(path: str) -> str:
    """Read a source file as UTF-8 (BOM or not), else as Latin-1, which never fails; only a
    regular file of at most MAX_FILE_BYTES (`fxcompat.files.read_input`)."""
    data = read_input(path, MAX_FILE_BYTES, "an effect or include file")
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError:
        return data.decode("latin-1")


def _read_main(path: str) -> SourceFile:
    try:
        return SourceFile(path, _read_text(path))
    except (OSError, ValueError) as exc:  # ValueError: a NUL in the path
        message = f"cannot open effect file {path!r}: {getattr(exc, 'strerror', None) or exc}"
        raise FxError.at(Code.INCLUDE_NOT_FOUND, message) from None


def _error_at(source: SourceFile, line: int, col: int, message: str) -> FxError:
    return FxError.at(Code.PREPROCESSOR, message, Span.point(source, line, col))


@record(frozen=True, slots=True)
class _Directive:
    # A directive line: its name (None for a bare '#'), the text after the name and the 0-based
    # column where that text starts, the column of the '#', the whole line, where it is, and
    # the first physical line after it.
    name: str | None
    rest: str
    offset: int
    col: int
    text: str
    where: _Where
    next_line: int


def _parse_directive(logical: _Logical, where: _Where) -> _Directive | None:
    found = _DIRECTIVE_RE.match(logical.text)
    if found is None:
        return None
    hash_col = logical.text.index("#") + 1
    rest = logical.text[found.end() :]
    next_line = logical.line + logical.height
    return _Directive(found.group(1), rest, found.end(), hash_col, logical.text, where, next_line)


@record(slots=True)
class _Cond:
    # One open conditional group: the directive that opened it and where, whether its lines are
    # active now, whether a branch was taken (or the group sits in an inactive one), and
    # whether its #else was seen.
    directive: str
    line: int
    col: int
    active: bool
    taken: bool
    seen_else: bool = False


@record(slots=True)
class _FileState:
    # One file being processed: the file and its real path, the file origins name and the line
    # offset (both changed by #line), and the stack of open conditional groups.
    source: SourceFile
    real: str
    presumed: SourceFile
    delta: int = 0
    conds: list[_Cond] = field(default_factory=list)

    def active(self) -> bool:
        return not self.conds or self.conds[-1].active


@record(slots=True)
class _Feed:
    # The logical lines of one file and the index of the next one to process: a macro call whose
    # arguments run past its line takes the following lines from here. `hashes` and `spliced`
    # are the indexes of the lines with a '#' (maybe directives) and of the spliced ones.
    # `block_end` ends the stretch of lines without a '#' surveyed last, and `busy` lists the
    # lines in it that need more than copying (a macro name or a splice), the next one last.
    lines: list[_Logical]
    pos: int = 0
    hashes: list[int] = field(default_factory=list)
    spliced: list[int] = field(default_factory=list)
    block_end: int = 0
    busy: list[int] = field(default_factory=list)

    def __post_init__(self) -> None:
        self.hashes = [i for i, logical in enumerate(self.lines) if "#" in logical.text]
        self.spliced = [i for i, logical in enumerate(self.lines) if logical.height > 1]


# --- the run -----------------------------------------------------------------------------------


class _Run:
    """The state of one `preprocess` call: macros, files, output and budgets."""

    def __init__(self, main: SourceFile, defines: Mapping[str, str], finder: IncludeFinder):
        self.main = main
        self.macros = _initial_macros(defines)
        self.finder = finder
        self.files: dict[str, SourceFile] = {}
        self.virtual: dict[str, SourceFile] = {}
        self.once: set[str] = set()
        # Names respelt to find an include, by the #include's place: each line warns once.
        self.respelt: dict[Span, Diagnostic] = {}
        self.stack: list[tuple[str, str]] = []  # (real path, name) along the include chain
        self.lines: list[str] = []
        self.origins: list[LineOrigin] = []
        self.chars = 0
        self.includes = 0  # files included so far, each inclusion counted
        self.included_chars = 0  # and the characters of their text
        self.expander = Expander(self.macros)
        self.warnings: list[Diagnostic] = []

    def run(self) -> Preprocessed:
        real = os.path.realpath(self.main.name)
        self.files[real] = self.main
        self._process(self.main, real)
        text = "\n".join(self.lines) + "\n" if self.lines else ""
        origins = tuple(self.origins) or (LineOrigin(self.main, 1),)
        files = tuple(self.files.values())
        warnings = (*self.respelt.values(), *self.warnings)
        return Preprocessed(text, LineMap(origins), files, warnings)

    def _process(self, source: SourceFile, real: str) -> None:
        state = _FileState(source, real, source)
        self.stack.append((real, source.name))
        lines, opened = _strip_comments(_splice(source.text))
        if opened is not None:
            raise _error_at(source, *opened, "this '/*' comment is never closed")
        self.expander.allow_lines(len(lines))
        feed = _Feed(lines)
        while feed.pos < len(lines):
            self._plain_lines(state, feed)
            if feed.pos < len(lines):
                feed.pos += 1
                self._line(state, lines[feed.pos - 1], feed)
        if state.conds:
            cond = state.conds[-1]
            message = f"{cond.directive!r} has no matching '#endif' in {source.name!r}"
            raise _error_at(source, cond.line, cond.col, message)
        self.stack.pop()

    def _plain_lines(self, state: _FileState, feed: _Feed) -> None:
        """Copy the lines from `feed.pos` that need no work to the output, stopping at the next
        directive, macro use or splice. Most lines of a big file are like that, so this avoids
        per-line work beyond appending the text and its origin."""
        if feed.pos >= feed.block_end:
            self._survey(state, feed)
        while feed.busy and feed.busy[-1] < feed.pos:
            feed.busy.pop()  # taken as arguments of a macro call spanning lines
        if feed.busy and feed.busy[-1] == feed.pos:
            return
        stop = min(feed.busy[-1], feed.block_end) if feed.busy else feed.block_end
        stop = min(stop, feed.pos + max(MAX_OUTPUT_LINES - len(self.lines), 0))
        presumed, delta = state.presumed, state.delta
        block = feed.lines[feed.pos : stop]
        if state.active():  # splices are busy lines here, so each line is one output line
            texts = [logical.text for logical in block]
            size = sum(map(len, texts)) + len(texts)
            if self.chars + size <= MAX_OUTPUT_CHARS:
                self.lines += texts
                self.origins += [LineOrigin(presumed, logical.line + delta) for logical in block]
                self.chars += size
                feed.pos = stop
                return
        for line, height, text in block:  # inactive, or the output is about to grow too big
            text = text if state.active() else ""
            self._emit(text, LineOrigin(presumed, line + delta))
            for extra in range(1, height):
                self._emit("", LineOrigin(presumed, line + extra + delta))
            feed.pos += 1

    def _survey(self, state: _FileState, feed: _Feed) -> None:
        """Find the stretch of lines from `feed.pos` up to the next line with a '#', and the
        lines in it that mention a macro (one regex pass over the whole stretch) or are
        spliced. The macro table cannot change inside the stretch: only directives change it."""
        start = feed.pos
        after = bisect_left(feed.hashes, start)
        end = feed.hashes[after] if after < len(feed.hashes) else len(feed.lines)
        feed.block_end, feed.busy = end, []
        if not state.active() or end == start:
            return
        spliced = feed.spliced[bisect_left(feed.spliced, start) : bisect_left(feed.spliced, end)]
        busy = set(spliced)
        joined = "\n".join([logical.text for logical in feed.lines[start:end]])
        names: Set[str] = self.macros.keys()
        if len(names) > _FEW_MACROS:  # a long alternation is slower than listing every name
            names = names & set(_NAME_RE.findall(joined))
        line, seen = start, 0
        for found in _mentions(frozenset(names)).finditer(joined) if names else ():
            at = found.start()
            if at and joined[at - 1] in _NAME_CHARS:
                continue  # the end of a longer name
            line += joined.count("\n", seen, at)
            seen = at
            busy.add(line)
        feed.busy = sorted(busy, reverse=True)

    def _line(self, state: _FileState, logical: _Logical, feed: _Feed) -> None:
        text, presumed_line = logical.text, logical.line + state.delta
        directive = None
        if "#" in text:
            where = _Where(state.source, logical.line, state.presumed.name, presumed_line)
            directive = _parse_directive(logical, where)
        if directive is not None:
            out = self._directive(state, directive)
            if out is not None:
                spliced = bool(out) and logical.height > 1
                self._emit(out, LineOrigin(state.presumed, presumed_line, spliced))
        elif not state.active():
            self._emit("", LineOrigin(state.presumed, presumed_line))
        elif self.macros.keys().isdisjoint(_NAME_RE.findall(text)):  # fast path: no macros
            self._emit(text, LineOrigin(state.presumed, presumed_line, logical.height > 1))
        else:
            where = _Where(state.source, logical.line, state.presumed.name, presumed_line)
            self._expand_line(state, logical, where, feed)
            return
        self._pad(state, logical)

    def _pad(self, state: _FileState, logical: _Logical) -> None:
        """Emit an empty line for each physical line after the first that `logical` spans."""
        for extra in range(1, logical.height):
            self._emit("", LineOrigin(state.presumed, logical.line + extra + state.delta))

    def _emit(self, text: str, origin: LineOrigin) -> None:
        self.chars += len(text) + 1
        if self.chars > MAX_OUTPUT_CHARS or len(self.lines) >= MAX_OUTPUT_LINES:
            message = f"the preprocessed effect grows past {MAX_OUTPUT_LINES} lines or "
            message += f"{MAX_OUTPUT_CHARS} characters; are files included over and over?"
            raise _error_at(origin.source, origin.line, 1, message)
        self.lines.append(text)
        self.origins.append(origin)

    # --- expansion ---

    def _expand_line(
        self, state: _FileState, logical: _Logical, where: _Where, feed: _Feed
    ) -> None:
        """Expand one text line; a macro call that goes on over the next lines joins them into
        this one, and each of those lines is left empty, so the line count stays."""
        taken: list[_Logical] = []

        def more(need_paren: bool) -> list[_Tok] | None:
            return self._take_line(feed, need_paren, taken)

        before = self.expander.replacements
        cut = self._first_macro(logical.text)
        head = logical.text[:cut]
        tokens = tokenize(logical.text[cut:], cut, logical.line)
        out = self.expander.expand(tokens, where, more)  # its size is bounded by the budget
        changed = bool(taken) or self.expander.replacements != before
        last = head[-1:] if head[-1:] not in ("", " ", "\t", "\f", "\v") else ""
        text = head + render(out, last) if changed else logical.text
        origin = LineOrigin(state.presumed, where.presumed_line, changed or logical.height > 1)
        self._emit(text, origin)
        if taken or logical.height > 1:
            for joined in (logical, *taken):
                first = 1 if joined is logical else 0
                for extra in range(first, joined.height):
                    self._emit("", LineOrigin(state.presumed, joined.line + extra + state.delta))

    def _first_macro(self, text: str) -> int:
        """Where the first macro name in `text` starts, if the text before it can be copied as
        it is (it holds no quote, and the name does not continue a name or a number); else 0.
        Tokenizing only from there saves most of the time on long lines."""
        for found in _NAME_RE.finditer(text):
            if found.group() in self.macros:
                cut = found.start()
                head = text[:cut]
                unsafe = head[-1:] in _WORD_CHARS or '"' in head or "'" in head
                return 0 if unsafe and cut else cut
        return 0

    def _take_line(self, feed: _Feed, need_paren: bool, taken: list[_Logical]) -> list[_Tok] | None:
        """The tokens of the next line with any, for a macro call that runs past its line (see
        `ppmacros.More`): blank lines are skipped and a directive line ends the search."""
        end = feed.pos
        while end < len(feed.lines) and not feed.lines[end].text.strip():
            end += 1
        if end == len(feed.lines) or _DIRECTIVE_RE.match(feed.lines[end].text):
            return None
        line = feed.lines[end]
        tokens = tokenize(line.text, 0, line.line)
        if need_paren and tokens[0].text != "(":
            return None
        taken.extend(feed.lines[feed.pos : end + 1])
        feed.pos = end + 1
        tokens[0] = tokens[0]._replace(lead=" ")  # the line break between the two lines
        return tokens

    # --- directives ---

    def _directive(self, state: _FileState, d: _Directive) -> str | None:
        """Run one directive; return its output line, or None when it wrote lines itself."""
        if d.name not in _CONDITIONALS and not state.active():
            return ""
        if d.name is None:
            if d.rest.strip():
                message = f"expected a directive name after '#', found {d.rest.strip()!r}"
                raise d.where.error(message, d.col)
            return ""
        handler = _HANDLERS.get(d.name)
        if handler is None:
            raise d.where.error(f"unknown preprocessor directive {'#' + d.name!r}", d.col)
        return handler(self, state, d)

    def _macro_name(self, d: _Directive) -> str:
        tokens = tokenize(d.rest, d.offset)
        if not tokens or tokens[0].kind != "id":
            col = tokens[0].col if tokens else d.col
            raise d.where.error(f"'#{d.name}' needs a macro name", col)
        return tokens[0].text

    def _d_define(self, state: _FileState, d: _Directive) -> str | None:
        macro = parse_define(d.rest, d.offset, d.where)
        self.macros[macro.name] = macro
        return ""

    def _d_undef(self, state: _FileState, d: _Directive) -> str | None:
        self.macros.pop(self._macro_name(d), None)
        return ""

    def _d_error(self, state: _FileState, d: _Directive) -> str | None:
        text = d.rest.strip()
        message = f"#error: {text}" if text else "an '#error' directive was reached"
        raise d.where.error(message, d.col, Code.USER_ERROR_DIRECTIVE)

    def _d_pragma(self, state: _FileState, d: _Directive) -> str | None:
        if d.rest.split()[:1] == ["once"]:
            self.once.add(state.real)
        return d.text

    def _d_line(self, state: _FileState, d: _Directive) -> str | None:
        tokens = [tok for tok in self._expand(tokenize(d.rest, d.offset), d.where) if tok.text]
        number = tokens[0].text if tokens else ""
        if not number.isdigit() or len(number) > 10 or int(number) > 2**31 - 1:
            raise d.where.error("'#line' needs a line number", d.col)
        name = state.presumed.name
        if len(tokens) > 1:
            quoted = tokens[1].text
            if len(tokens) > 2 or tokens[1].kind != "str" or not quoted.endswith('"'):
                message = "'#line' takes a line number and an optional \"file name\""
                raise d.where.error(message, tokens[1].col)
            name = re.sub(r"\\(.)", r"\1", quoted[1:-1])
        state.presumed = self.virtual.setdefault(name, SourceFile(name, ""))
        state.delta = int(number) - d.next_line
        return ""

    # --- conditionals ---

    def _open(self, state: _FileState, d: _Directive, test: Callable[[], bool]) -> str:
        if len(state.conds) >= MAX_IF_DEPTH:
            message = f"conditional directives are nested more than {MAX_IF_DEPTH} deep"
            raise d.where.error(message, d.col)
        outer = state.active()
        value = test() if outer else False
        state.conds.append(_Cond(f"#{d.name}", d.where.line, d.col, value, value or not outer))
        return ""

    def _d_if(self, state: _FileState, d: _Directive) -> str | None:
        """`#if`, `#ifdef` and `#ifndef`."""
        if d.name == "if":
            return self._open(state, d, lambda: self._condition(d))
        return self._open(
            state, d, lambda: (self._macro_name(d) in self.macros) == (d.name == "ifdef")
        )

    def _top(self, state: _FileState, d: _Directive) -> _Cond:
        if not state.conds:
            raise d.where.error(f"'#{d.name}' without a matching '#if'", d.col)
        cond = state.conds[-1]
        if cond.seen_else and d.name != "endif":
            message = f"'#{d.name}' after the '#else' of the {cond.directive!r} at line {cond.line}"
            raise d.where.error(message, d.col)
        return cond

    def _d_elif(self, state: _FileState, d: _Directive) -> str | None:
        cond = self._top(state, d)
        if cond.taken:
            cond.active = False
        else:
            cond.active = cond.taken = self._condition(d)
        return ""

    def _d_else(self, state: _FileState, d: _Directive) -> str | None:
        cond = self._top(state, d)
        cond.active, cond.taken, cond.seen_else = not cond.taken, True, True
        return ""

    def _d_endif(self, state: _FileState, d: _Directive) -> str | None:
        self._top(state, d)
        state.conds.pop()
        return ""

    def _expand(self, tokens: list[_Tok], where: _Where) -> list[_Tok]:
        """Expand a directive's tokens (a macro call in them must end on the line)."""
        return self.expander.expand(tokens, where)

    def _condition(self, d: _Directive) -> bool:
        tokens = self._replace_defined(tokenize(d.rest, d.offset), d)
        expanded = [tok for tok in self._expand(tokens, d.where) if tok.kind != "empty"]
        if not expanded:
            raise d.where.error(f"'#{d.name}' needs an expression", d.col)
        end, warnings = len(d.text) + 1, self.warnings  # the evaluator adds its warnings
        return _Expr(expanded, d.where, f"#{d.name}", end, warnings=warnings).value() != 0

    def _replace_defined(self, tokens: list[_Tok], d: _Directive) -> list[_Tok]:
        """Turn `defined NAME` and `defined(NAME)` into 1 or 0 before macros are expanded."""
        out: list[_Tok] = []
        i = 0
        while i < len(tokens):
            tok = tokens[i]
            if tok.kind != "id" or tok.text != "defined":
                out.append(tok)
                i += 1
                continue
            paren = tokens[i + 1].text == "(" if i + 1 < len(tokens) else False
            j = i + 2 if paren else i + 1
            closed = not paren or (j + 1 < len(tokens) and tokens[j + 1].text == ")")
            if j >= len(tokens) or tokens[j].kind != "id" or not closed:
                raise d.where.error("'defined' needs a macro name, as in 'defined(NAME)'", tok.col)
            out.append(tok._replace(kind="num", text=str(int(tokens[j].text in self.macros))))
            i = j + 2 if paren else j + 1
        return out

    # --- includes ---

    def _d_include(self, state: _FileState, d: _Directive) -> str | None:
        name, col = self._include_name(d)
        display, real, respelt = self._resolve(state, name, d.where, col)
        if respelt:  # said once per #include line, however often it is read
            span = Span.point(d.where.source, d.where.line, col)
            self.respelt.setdefault(span, respelt_warning(name, display, span))
        if real in self.once:
            return ""
        chain = [real_path for real_path, _ in self.stack]
        if real in chain:
            names = [repr(n) for _, n in self.stack[chain.index(real) :]] + [repr(display)]
            raise d.where.error(f"include cycle: {' includes '.join(names)}", col)
        if len(self.stack) > MAX_INCLUDE_DEPTH:
            message = f"includes are nested more than {MAX_INCLUDE_DEPTH} deep at {display!r}"
            raise d.where.error(message, col)
        source = self._load(display, real, d.where, col)
        self._count_include(source, d, col)
        self._process(source, real)
        return None

    def _count_include(self, source: SourceFile, d: _Directive, col: int) -> None:
        """Count one more inclusion of `source` against the budgets of the whole run."""
        self.includes += 1
        self.included_chars += len(source.text)
        if self.includes > MAX_INCLUDES:
            message = f"more than {MAX_INCLUDES} files are included in all (each inclusion "
        elif self.included_chars > MAX_INCLUDED_CHARS:
            message = f"the included files hold more than {MAX_INCLUDED_CHARS} characters in all "
            message += "(each inclusion "
        else:
            return
        message += "counts); is a header without an include guard included over and over?"
        raise d.where.error(message, col)

    def _include_name(self, d: _Directive) -> tuple[str, int]:
        spec = d.rest.strip()
        col = d.offset + len(d.rest) - len(d.rest.lstrip()) + 1
        if spec[:1] not in ('"', "<"):
            spec = render(self._expand(tokenize(d.rest, d.offset), d.where)).strip()
        end = spec.find('"' if spec[:1] == '"' else ">", 1) if spec[:1] in ('"', "<") else -1
        if end < 0:
            raise d.where.error("'#include' expects a file name in quotes or angle brackets", col)
        if spec[end + 1 :].strip():
            message = f"unexpected {spec[end + 1 :].strip()!r} after the '#include' file name"
            raise d.where.error(message, col)
        if end == 1:
            raise d.where.error("the '#include' file name is empty", col)
        return spec[1:end], col

    def _resolve(self, state: _FileState, name: str, where: _Where, col: int) -> Found:
        """Find an include (see `fxcompat.includes`); an error is located at its name."""
        try:
            return self.finder.find(name, state.source.name, state.real)
        except IncludeProblem as problem:
            raise where.error(problem.message, col, problem.code) from None

    def _load(self, display: str, real: str, where: _Where, col: int) -> SourceFile:
        if real not in self.files:
            try:
                self.files[real] = SourceFile(display, _read_text(real))
            except OSError as exc:
                message = f"cannot read include file {display!r}: {exc.strerror or exc}"
                raise where.error(message, col, Code.INCLUDE_NOT_FOUND) from None
        return self.files[real]


_Handler = Callable[[_Run, _FileState, _Directive], str | None]
_HANDLERS: dict[str, _Handler] = {
    name: getattr(_Run, f"_d_{name}")
    for name in "define undef include error pragma line if elif else endif".split()
}
_HANDLERS["ifdef"] = _HANDLERS["ifndef"] = _Run._d_if
