"""The preprocessor stage: `.fx` text in, expanded text and a `LineMap` back to the sources out.

This module owns everything that happens to effect text before parsing: backslash-newline
splicing, comment removal, `#include` and its sandbox, object-like `#define`/`#undef` and their
expansion (with C's rule that a macro is not expanded again inside its own expansion), the
conditionals `#if`/`#ifdef`/`#ifndef`/`#elif`/`#else`/`#endif` with a small integer evaluator
of its own, `#error`, `#line`, `#pragma`, the predefined macros, and the bounds that keep hostile
input from hanging it (include depth, conditional depth, expansion size, output size). It writes
one output line per input line, so later stages map any position back through the `LineMap`.

Choices worth knowing:

* `#pragma` lines are kept verbatim (some, like `#pragma pack_matrix`, change meaning, so a later
  stage may read them; the parser skips them). `#pragma once` is also honoured.
* `#include` opens only files inside the including file's directory, the main file's directory
  or an include directory, judged after normalising `..` and resolving symlinks; absolute paths
  are refused. Backslashes in include names are read as `/`, as XNA projects wrote them.
* After `#line`, origins name a text-less `SourceFile` (its lines are not in any file we hold, so
  no caret snippet is shown); errors found by the preprocessor itself still point at the real line.
* A line joined by backslash-newline, or changed by macro expansion, is marked `expanded` in its
  `LineOrigin`: its columns are approximate. All other lines keep their exact columns, because a
  comment on one line becomes spaces of the same length. A block comment spanning lines keeps
  its newlines, so it ends a directive line (C would continue the directive after the comment).
* Redefining a macro silently replaces it, and extra tokens after `#endif`, `#else`, `#ifdef`,
  `#ifndef` and `#undef` are ignored, as old compilers did (there is no warning channel here).
"""

from __future__ import annotations

import os
import re
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field, replace

from fxcompat.diagnostics import Code, FxError
from fxcompat.ppexpr import IfExpression as _Expr
from fxcompat.ppexpr import Token as _Tok
from fxcompat.ppexpr import Where as _Where
from fxcompat.source import LineMap, LineOrigin, SourceFile, Span

__all__ = ["PREDEFINED", "Preprocessed", "preprocess"]

PREDEFINED: Mapping[str, str] = {"FXCOMPAT": "1", "OPENGL": "1", "GLSL": "1", "MGFX": "1"}

MAX_INCLUDE_DEPTH = 32
MAX_IF_DEPTH = 256
MAX_EXPANSION_TOKENS = 500_000  # tokens produced by all macro expansions of one run
MAX_OUTPUT_CHARS = 16 * 1024 * 1024
MAX_OUTPUT_LINES = 500_000
MAX_FILE_BYTES = 16 * 1024 * 1024

_TOKEN_RE = re.compile(
    r"""(?P<ws>[ \t\f\v]+)
      | (?P<str>"(?:\\.|[^"\\])*"?)
      | (?P<num>\.?[0-9](?:[eEpP][+-]|[0-9A-Za-z_.])*)
      | (?P<id>[A-Za-z_][0-9A-Za-z_]*)
      | (?P<op><<=|>>=|\.\.\.|->|\+\+|--|<<|>>|<=|>=|==|!=|&&|\|\||[-+*/%&|^]=|\#\#|::|//|/\*|\*/)
      | (?P<other>.)""",
    re.VERBOSE | re.ASCII | re.DOTALL,
)
_COMMENT_RE = re.compile(r'(?P<string>"(?:\\.|[^"\\])*"?)|//.*|/\*.*?\*/|(?P<open>/\*.*)')
_DIRECTIVE_RE = re.compile(r"[ \t]*#[ \t]*([A-Za-z_][0-9A-Za-z_]*)?", re.ASCII)
_NAME_AT_RE = re.compile(r"[ \t]*([A-Za-z_][0-9A-Za-z_]*)?", re.ASCII)
_NAME_RE = re.compile(r"[A-Za-z_][0-9A-Za-z_]*", re.ASCII)
_DRIVE_RE = re.compile(r"[A-Za-z]:")
_CONDITIONALS = frozenset({"if", "ifdef", "ifndef", "elif", "else", "endif"})


@dataclass(frozen=True, slots=True)
class Preprocessed:
    # text: the expanded text, one line per input line; line_map: the origin of each output line
    # (never empty: empty output maps to line 1 of the main file); files: the main file first,
    # then every included file in the order first included.
    text: str
    line_map: LineMap
    files: tuple[SourceFile, ...]


def preprocess(
    source: SourceFile | str | os.PathLike[str],
    *,
    defines: Mapping[str, str] | None = None,
    include_dirs: Sequence[str | os.PathLike[str]] = (),
) -> Preprocessed:
    """Run the preprocessor over an effect file.

    Args:
        source: a `SourceFile` (used as is; its includes resolve from the directory of its
            `name`), or the path of a file to read.
        defines: extra macros, name to replacement text ("" defines a macro as empty); they
            override the predefined `FXCOMPAT`, `OPENGL`, `GLSL` and `MGFX` (all `1`).
        include_dirs: directories searched, in order, after the including file's directory.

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
    if isinstance(include_dirs, (str, os.PathLike)):
        include_dirs = (include_dirs,)
    return _Run(main, defines or {}, [os.fspath(d) for d in include_dirs]).run()


# --- lines, comments and tokens ----------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class _Logical:
    # One logical line: its first physical line (1-based), how many physical lines it spans
    # (more than one after backslash-newline splicing), and its text.
    line: int
    count: int
    text: str


def _splice(text: str) -> list[_Logical]:
    """Split `text` into lines as `SourceFile.line` does, joining backslash-newline pairs."""
    physical = text.splitlines()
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
    """Blank all comments; also return (line, col) of a block comment left open at the end."""
    out: list[_Logical] = []
    opened: tuple[int, int] | None = None
    for logical in lines:
        text, state = _strip_line(logical.text, opened is not None)
        if state is None:
            opened = None
        elif state > 0:
            opened = (logical.line, state)
        out.append(replace(logical, text=text))
    return out, opened


def _tokenize(text: str, offset: int = 0) -> list[_Tok]:
    """Split comment-free text into tokens; `offset` is the 0-based column where `text` starts."""
    tokens: list[_Tok] = []
    lead = ""
    for found in _TOKEN_RE.finditer(text):
        kind = found.lastgroup or "other"
        if kind == "ws":
            lead = found.group()
            continue
        tokens.append(_Tok(kind, found.group(), lead, offset + found.start() + 1))
        lead = ""
    return tokens


def _pastes(left: str, right: str) -> bool:
    """Whether writing `left` right before `right` would lex as something else."""
    return [tok.text for tok in _tokenize(left + right)] != [left, right]


def _render(tokens: Sequence[_Tok]) -> str:
    """Write tokens back as text, adding a space where a macro boundary would paste two tokens."""
    parts: list[str] = []
    prev, near_macro = "", False
    for tok in tokens:
        near_macro = near_macro or tok.macro
        if not tok.text:
            parts.append(tok.lead)
            continue
        lead = tok.lead
        if not lead and near_macro and prev and _pastes(prev, tok.text):
            lead = " "
        parts.append(lead + tok.text)
        prev, near_macro = tok.text, tok.macro
    return "".join(parts)


# --- macros, files and positions ---------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class _Macro:
    # An object-like macro and its replacement tokens; `dynamic` names a built-in whose body is
    # computed where it is used ('__LINE__' or '__FILE__').
    name: str
    body: tuple[_Tok, ...]
    dynamic: str | None = None


def _body(tokens: Sequence[_Tok]) -> tuple[_Tok, ...]:
    """Replacement tokens with their spacing reduced to 'none' or 'one space'."""
    return tuple(tok._replace(lead=" " if tok.lead and i else "") for i, tok in enumerate(tokens))


def _initial_macros(defines: Mapping[str, str]) -> dict[str, _Macro]:
    macros = {name: _Macro(name, (), dynamic=name) for name in ("__FILE__", "__LINE__")}
    for name, value in {**PREDEFINED, **defines}.items():
        if not _NAME_RE.fullmatch(name) or name == "defined":
            raise FxError.at(Code.OPTION, f"cannot define {name!r}: not a valid macro name")
        if len(value.splitlines()) > 1:
            raise FxError.at(Code.OPTION, f"the value of macro {name!r} must be a single line")
        macros[name] = _Macro(name, _body(_tokenize(_strip_line(value, False)[0])))
    return macros


def _quote(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _directory(name: str) -> str:
    return os.path.dirname(name) or "."


def _inside(path: str, root: str) -> bool:
    try:
        return os.path.commonpath([path, root]) == root
    except ValueError:  # different drives
        return False


def _read_text(path: str) -> str:
    """Read a source file as UTF-8 (BOM or not), else as Latin-1, which never fails."""
    with open(path, "rb") as handle:
        data = handle.read(MAX_FILE_BYTES + 1)
    if len(data) > MAX_FILE_BYTES:
        raise OSError(f"it is larger than {MAX_FILE_BYTES} bytes")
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


@dataclass(frozen=True, slots=True)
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
    next_line = logical.line + logical.count
    return _Directive(found.group(1), rest, found.end(), hash_col, logical.text, where, next_line)


@dataclass(slots=True)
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


@dataclass(slots=True)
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


# --- the run -----------------------------------------------------------------------------------


class _Run:
    """The state of one `preprocess` call: macros, files, output and budgets."""

    def __init__(self, main: SourceFile, defines: Mapping[str, str], include_dirs: list[str]):
        self.main = main
        self.macros = _initial_macros(defines)
        self.include_dirs = include_dirs
        roots = (_directory(main.name), *include_dirs)
        self.roots = tuple(os.path.realpath(root) for root in roots)
        self.files: dict[str, SourceFile] = {}
        self.virtual: dict[str, SourceFile] = {}
        self.once: set[str] = set()
        self.stack: list[tuple[str, str]] = []  # (real path, name) along the include chain
        self.lines: list[str] = []
        self.origins: list[LineOrigin] = []
        self.chars = 0
        self.expansion_tokens = 0

    def run(self) -> Preprocessed:
        real = os.path.realpath(self.main.name)
        self.files[real] = self.main
        self._process(self.main, real)
        text = "".join(line + "\n" for line in self.lines)
        origins = tuple(self.origins) or (LineOrigin(self.main, 1),)
        return Preprocessed(text, LineMap(origins), tuple(self.files.values()))

    def _process(self, source: SourceFile, real: str) -> None:
        state = _FileState(source, real, source)
        self.stack.append((real, source.name))
        lines, opened = _strip_comments(_splice(source.text))
        if opened is not None:
            raise _error_at(source, *opened, "this '/*' comment is never closed")
        for logical in lines:
            self._line(state, logical)
        if state.conds:
            cond = state.conds[-1]
            message = f"{cond.directive!r} has no matching '#endif' in {source.name!r}"
            raise _error_at(source, cond.line, cond.col, message)
        self.stack.pop()

    def _line(self, state: _FileState, logical: _Logical) -> None:
        where = _Where(state.source, logical.line, state.presumed.name, logical.line + state.delta)
        origin = LineOrigin(state.presumed, where.presumed_line)
        directive = _parse_directive(logical, where)
        if directive is not None:
            out = self._directive(state, directive)
            if out is not None:
                self._emit(out, replace(origin, expanded=bool(out) and logical.count > 1))
        elif state.active():
            text, changed = self._expand_text(logical.text, where)
            self._emit(text, replace(origin, expanded=changed or logical.count > 1))
        else:
            self._emit("", origin)
        for extra in range(1, logical.count):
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

    def _expand_text(self, text: str, where: _Where) -> tuple[str, bool]:
        tokens = _tokenize(text)
        if not any(tok.kind == "id" and tok.text in self.macros for tok in tokens):
            return text, False
        return _render(self._expand(tokens, where)), True

    def _expand(self, tokens: list[_Tok], where: _Where) -> list[_Tok]:
        """Expand macros in `tokens` (Prosser's hide-set algorithm, iterative, bounded)."""
        out: list[_Tok] = []
        pending = tokens[::-1]
        size, root = self.chars, ""
        while pending:
            tok = pending.pop()
            macro = self.macros.get(tok.text) if tok.kind == "id" else None
            if macro is None or macro.name in tok.hide:
                out.append(tok)
                size += len(tok.lead) + len(tok.text)
                if size > MAX_OUTPUT_CHARS:
                    message = f"macro expansion makes the output longer than {MAX_OUTPUT_CHARS}"
                    raise where.error(message + " characters", tok.col)
                continue
            root = root if tok.hide else tok.text
            pending.extend(reversed(self._replacement(macro, tok, where, root)))
        return out

    def _replacement(self, macro: _Macro, tok: _Tok, where: _Where, root: str) -> list[_Tok]:
        body = self._macro_body(macro, where)
        self.expansion_tokens += len(body) + 1
        if self.expansion_tokens > MAX_EXPANSION_TOKENS:
            message = f"macro expansion passes {MAX_EXPANSION_TOKENS} tokens at {root!r}"
            raise where.error(message + "; do macros use each other many times over?", tok.col)
        hide = tok.hide | {macro.name}
        if not body:
            return [_Tok("empty", "", tok.lead, tok.col, hide, True)]
        return [
            _Tok(b.kind, b.text, b.lead if i else tok.lead, tok.col, hide, True)
            for i, b in enumerate(body)
        ]

    def _macro_body(self, macro: _Macro, where: _Where) -> tuple[_Tok, ...]:
        if macro.dynamic == "__LINE__":
            return (_Tok("num", str(where.presumed_line), "", 0),)
        if macro.dynamic == "__FILE__":
            return (_Tok("str", _quote(where.file_name), "", 0),)
        return macro.body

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
        tokens = _tokenize(d.rest, d.offset)
        if not tokens or tokens[0].kind != "id":
            col = tokens[0].col if tokens else d.col
            raise d.where.error(f"'#{d.name}' needs a macro name", col)
        return tokens[0].text

    def _d_define(self, state: _FileState, d: _Directive) -> str | None:
        found = _NAME_AT_RE.match(d.rest)
        name = found.group(1) if found else None
        if found is None or name is None:
            words = d.rest.split()
            message = f"a macro name must be an identifier, not {words[0]!r}" if words else ""
            raise d.where.error(message or "'#define' needs a name", d.col)
        col = d.offset + found.start(1) + 1
        if d.rest[found.end() :].startswith("("):
            message = f"function-like macro {name!r} is not supported yet; only object-like ones"
            raise d.where.error(message + " (#define NAME value) are", col, Code.UNSUPPORTED)
        if name == "defined":
            raise d.where.error("'defined' cannot be a macro name", col)
        body = _tokenize(d.rest[found.end() :], d.offset + found.end())
        for tok in body:
            if tok.text == "##":
                message = f"token pasting ('##') in macro {name!r} is not supported yet"
                raise d.where.error(message, tok.col, Code.UNSUPPORTED)
        self.macros[name] = _Macro(name, _body(body))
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
        tokens = [tok for tok in self._expand(_tokenize(d.rest, d.offset), d.where) if tok.text]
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

    def _condition(self, d: _Directive) -> bool:
        tokens = self._replace_defined(_tokenize(d.rest, d.offset), d)
        expanded = [tok for tok in self._expand(tokens, d.where) if tok.kind != "empty"]
        if not expanded:
            raise d.where.error(f"'#{d.name}' needs an expression", d.col)
        return _Expr(expanded, d.where, f"#{d.name}", len(d.text) + 1).value() != 0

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
        display, real = self._resolve(state, name, d.where, col)
        if real in self.once:
            return ""
        chain = [real_path for real_path, _ in self.stack]
        if real in chain:
            names = [repr(n) for _, n in self.stack[chain.index(real) :]] + [repr(display)]
            raise d.where.error(f"include cycle: {' includes '.join(names)}", col)
        if len(self.stack) > MAX_INCLUDE_DEPTH:
            message = f"includes are nested more than {MAX_INCLUDE_DEPTH} deep at {display!r}"
            raise d.where.error(message, col)
        self._process(self._load(display, real, d.where, col), real)
        return None

    def _include_name(self, d: _Directive) -> tuple[str, int]:
        spec = d.rest.strip()
        col = d.offset + len(d.rest) - len(d.rest.lstrip()) + 1
        if spec[:1] not in ('"', "<"):
            spec = _render(self._expand(_tokenize(d.rest, d.offset), d.where)).strip()
        end = spec.find('"' if spec[:1] == '"' else ">", 1) if spec[:1] in ('"', "<") else -1
        if end < 0:
            raise d.where.error("'#include' expects a file name in quotes or angle brackets", col)
        if spec[end + 1 :].strip():
            message = f"unexpected {spec[end + 1 :].strip()!r} after the '#include' file name"
            raise d.where.error(message, col)
        if end == 1:
            raise d.where.error("the '#include' file name is empty", col)
        return spec[1:end], col

    def _resolve(self, state: _FileState, name: str, where: _Where, col: int) -> tuple[str, str]:
        """Find an include: (name to show, real path). Refuses anything outside the sandbox."""
        path = name.replace("\\", "/")
        if "\0" in path:
            raise where.error(f"include file name {name!r} contains a NUL character", col)
        if path.startswith("/") or _DRIVE_RE.match(path):
            message = f"absolute include path {name!r} is not allowed; name it relative to the"
            raise where.error(message + " file or an include dir", col)
        here = _directory(state.source.name)
        allowed = (*self.roots, os.path.realpath(here))
        looked, escaped = [], False
        for base in (here, *self.include_dirs):
            display = os.path.normpath(os.path.join(base, path))
            real = os.path.realpath(display)
            if not any(_inside(real, root) for root in allowed):
                escaped = True
            elif os.path.isfile(real):
                return display, real
            else:
                looked.append(repr(base))
        if escaped:
            message = f"include path {name!r} leads outside the effect's directory and the"
            raise where.error(message + " include directories", col)
        message = f"cannot open include file {name!r}; looked in {', '.join(looked)}"
        raise where.error(message, col, Code.INCLUDE_NOT_FOUND)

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
