"""Syntax errors: what lark's exceptions mean as X3000 diagnostics, and repairs to go on past them.

Owns the wording of a syntax error (the token found, what was expected, in words a student
reads: `';'` rather than SEMICOLON) and its span in the original files, and the repairs that
let one run report several errors: each keeps every character offset, so later errors keep
their positions. The parse loop that uses both is `parse.parse`; this module only reads text
and exceptions and asks a given parser how far a repaired text gets.
"""

from __future__ import annotations

import re
from typing import TYPE_CHECKING

from lark import Lark
from lark.exceptions import (
    UnexpectedCharacters,
    UnexpectedEOF,
    UnexpectedInput,
    UnexpectedToken,
)

from fxcompat.diagnostics import Code, FxError
from fxcompat.source import split_lines
from fxcompat.suggest import keyword_hint

if TYPE_CHECKING:
    from fxcompat.preprocess import Preprocessed

# Friendlier words for the terminals lark reports as expected.
_TERMINAL_WORDS = {
    "SEMICOLON": "';'",
    "RBRACE": "'}'",
    "LBRACE": "'{'",
    "RPAR": "')'",
    "LPAR": "'('",
    "RSQB": "']'",
    "COMMA": "','",
    "EQUAL": "'='",
    "IDENT": "an identifier",
    "COLON": "':'",
    "MORETHAN": "'>'",
}


def recovered(parser: Lark, text: str, exc: UnexpectedInput, budget: list[int]) -> str | None:
    """`text` repaired past the error at `exc`, or None when no repair gets further.

    Repairs keep every character offset, so later errors keep their positions: a ';' put in
    the whitespace before the offending token (a missing semicolon), the rest of the statement
    blanked, or the whole statement blanked. The first repair whose next parse gets past the
    statement wins, else the one that gets furthest; one that fails no later than this error is
    no repair. `budget` (a one-item list, shared across a file) bounds the trial parses.
    """
    pos = _error_offset(exc, text)
    if pos is None:
        return None
    end = _statement_end(text, pos)
    candidates = []
    if end is not None and text[end - 1] == ";":
        candidates.append(_blanked(text, pos, end - 1))  # keep the ';': `return @;`
    if pos > 0 and text[pos - 1] in " \t\n" and not isinstance(exc, UnexpectedCharacters):
        candidates.append(text[: pos - 1] + ";" + text[pos:])  # a missing ';'
    if end is not None:
        start = max(text.rfind(c, 0, pos) for c in ";{}") + 1
        candidates += [_blanked(text, pos, end), _blanked(text, start, end)]
    # Good enough: the parser got through the statement after the repaired one.
    enough = _statement_end(text, end) if end is not None else None
    best, best_reach = None, float(pos)
    for candidate in candidates:
        if budget[0] <= 0:
            break
        budget[0] -= 1
        reach = _reach(parser, candidate)
        if reach > best_reach:
            best, best_reach = candidate, reach
        if best_reach == float("inf") or (enough is not None and best_reach > enough):
            break
    return best


def _error_offset(exc: UnexpectedInput, text: str) -> int | None:
    if isinstance(exc, UnexpectedToken) and exc.token.type != "$END":
        return int(exc.token.start_pos or 0)
    if isinstance(exc, UnexpectedCharacters):
        return int(exc.pos_in_stream or 0)
    return None


def _statement_end(text: str, pos: int) -> int | None:
    """Offset just past the ';' ending the statement at `pos` (not crossing braces)."""
    for offset in range(pos, len(text)):
        char = text[offset]
        if char == ";":
            return offset + 1
        if char in "{}" and offset > pos:
            return offset
    return None


def _blanked(text: str, begin: int, stop: int) -> str:
    """`text` with [begin, stop) turned to spaces, newlines kept (offsets do not move)."""
    return text[:begin] + "".join(c if c == "\n" else " " for c in text[begin:stop]) + text[stop:]


def _reach(parser: Lark, text: str) -> float:
    """How far `text` parses: the offset of its first error, or infinity if it parses."""
    try:
        parser.parse(text)
    except UnexpectedInput as exc:
        offset = _error_offset(exc, text)
        return -1.0 if offset is None else float(offset)
    return float("inf")


def syntax_error(exc: UnexpectedInput, pre: Preprocessed) -> FxError:
    line = getattr(exc, "line", None) or pre.text.count("\n") + 1
    col = getattr(exc, "column", None) or 1
    at_end = isinstance(exc, UnexpectedToken) and exc.token.type == "$END"
    if isinstance(exc, UnexpectedEOF) or at_end or line < 1:
        line, col = _last_position(pre.text)
    token = getattr(exc, "token", None)
    end = getattr(token, "end_column", None) if token is not None and token.type != "$END" else None
    span = pre.line_map.span(line, col, line, end)
    offset = _error_offset(exc, pre.text)
    hint = "" if offset is None else _case_hint(pre.text, offset)
    return FxError.at(Code.SYNTAX, f"syntax error: {_describe(exc)}{hint}", span)


_WORDS_BEFORE = re.compile(r"(?:([A-Za-z_]\w*)\s+)?([A-Za-z_]\w*)\s*$")
_FIRST_WORD = re.compile(r"[A-Za-z_]\w*")


def _case_hint(text: str, offset: int) -> str:
    """` (did you mean 'sampler_state'? ...)` when a word at or just before the error is a
    keyword in the wrong letter case (`Sampler_State {`, `Compile vs_2_0`, `Return f(x);`)."""
    before = _WORDS_BEFORE.search(text, max(0, offset - 96), offset)
    at = _FIRST_WORD.match(text, offset)
    words = [*(before.groups() if before else ()), at.group(0) if at else None]
    return next((hint for w in words if w and (hint := keyword_hint(w))), "")


def _last_position(text: str) -> tuple[int, int]:
    lines = split_lines(text.rstrip()) or [""]
    return len(lines), len(lines[-1]) + 1


def _describe(exc: UnexpectedInput) -> str:
    if isinstance(exc, UnexpectedCharacters):
        return f"unexpected character {exc.char!r}"
    if isinstance(exc, UnexpectedEOF):
        return "unexpected end of file"
    assert isinstance(exc, UnexpectedToken)
    token = exc.token
    found = "end of file" if token.type == "$END" else repr(str(token))
    expected = sorted(_TERMINAL_WORDS.get(t, "") for t in exc.accepts or exc.expected)
    expected = [e for e in expected if e]
    hint = f", expected {' or '.join(expected[:4])}" if 0 < len(expected) <= 4 else ""
    return f"unexpected {found}{hint}"


__all__ = ["recovered", "syntax_error"]
