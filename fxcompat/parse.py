"""Parsing: preprocessed effect text -> `ast.Module`, with spans in the original files.

The entry point of the stage. Owns the input limits (size, bracket depth, how many syntax
errors and trial parses one file gets) and the parse loop: the building parser (`lalr`, calling
`astbuild.ToAst` as it reduces) runs over the text; after a syntax error the pure-Python parser
names it and `recovery` repairs the text so the loop can go on and report the next one.
`warm()` makes both parsers ready at once, as a parent process does before forking workers.
"""

from __future__ import annotations

import functools
from typing import TYPE_CHECKING, Any

from lark import Lark
from lark.exceptions import UnexpectedInput

from fxcompat import ast
from fxcompat.astbuild import ToAst
from fxcompat.diagnostics import Code, FxError
from fxcompat.lalr import BuildingLark, make_ready, open_grammar, trial_parser, unboxed
from fxcompat.recovery import recovered, syntax_error
from fxcompat.source import Span

if TYPE_CHECKING:
    from fxcompat.preprocess import Preprocessed


@functools.cache
def _parser(compiled: bool = True) -> BuildingLark:
    """The parser that builds the Module while it parses (no lark Tree in between)."""
    builder = ToAst()
    parser = open_grammar(BuildingLark, compiled, transformer=builder)
    assert isinstance(parser, BuildingLark)
    parser.builder = builder
    return parser


def warm() -> None:
    """Makes the parsers fully ready now (tables, lexer, the parser that names syntax errors),
    as a process does when it first parses: call it in a parent before forking workers, so
    they share it. Each process that parses many files gains by it (see `lalr.make_ready`)."""
    make_ready(_parser())
    make_ready(trial_parser())


MAX_SOURCE_CHARS = 1 << 20  # course effects are tens of KB; a bigger input is a mistake
MAX_NESTING = 256  # brackets; deeper trees would exhaust Python's stack in later stages
MAX_SYNTAX_ERRORS = 10
MAX_RECOVERY_PARSES = 8  # trial parses spent on recovery per file: keeps bad input fast


def parse(pre: Preprocessed) -> ast.Module:
    """Parse preprocessed text into a Module; raises FxError (X3000) on syntax errors.

    After a syntax error the parser recovers where it can (a missing ';' is assumed, or the
    rest of the statement skipped) and goes on, so one run reports up to MAX_SYNTAX_ERRORS.
    """
    return _parse_with(_parser(), pre)


def _parse_with(parser: BuildingLark, pre: Preprocessed) -> ast.Module:
    _check_size(pre)
    with parser.lock:  # the builder holds this parse's line map
        parser.builder.line_map = pre.line_map
        try:
            module, errors = _parse_recovering(parser, pre)
        except RecursionError:
            raise _too_deep(pre) from None
    if errors:
        raise FxError(d for e in errors for d in e.diagnostics)
    assert isinstance(module, ast.Module)
    return module


def _check_size(pre: Preprocessed) -> None:
    if len(pre.text) > MAX_SOURCE_CHARS:
        message = (
            f"the effect is {len(pre.text) // 1024} KiB after preprocessing; fxcompat reads at "
            f"most {MAX_SOURCE_CHARS // 1024} KiB (the limit is crossed here)"
        )
        raise FxError.at(Code.SYNTAX, message, _span_at(pre, MAX_SOURCE_CHARS))
    text = pre.text
    if text.count("(") + text.count("[") + text.count("{") <= MAX_NESTING:
        return  # too few brackets to nest that deep: skip the scan
    offset = _too_deep_at(text)
    if offset is not None:
        message = f"brackets nested deeper than {MAX_NESTING} levels"
        raise FxError.at(Code.SYNTAX, message, _span_at(pre, offset))


def _span_at(pre: Preprocessed, offset: int) -> Span:
    """Where character `offset` of the preprocessed text came from (in an include, there)."""
    line = pre.text.count("\n", 0, offset) + 1
    col = offset - (pre.text.rfind("\n", 0, offset) + 1) + 1
    return pre.line_map.span(line, col)


def _too_deep_at(text: str) -> int | None:
    """The offset of the first bracket ( [ { that opens a level deeper than MAX_NESTING.

    Inputs can be large, so most of the text is counted, not walked: a stretch of no more
    characters than the levels left cannot go too deep, and `bytes.count` gives its depth."""
    data = text.encode("latin-1", "replace").translate(_AS_PARENTHESES)
    depth = start = 0
    while start < len(data):
        end = min(start + max(MAX_NESTING - depth, _STRETCH), len(data))
        opened = data.count(b"(", start, end)
        if depth + opened <= MAX_NESTING:
            depth += opened - data.count(b")", start, end)
        else:  # it might go too deep: walk it
            for offset in range(start, end):
                depth += _STEPS[data[offset]]
                if depth > MAX_NESTING:
                    return offset
        start = end
    return None


_AS_PARENTHESES = bytes.maketrans(b"[{]}", b"(())")
_STEPS = [1 if c == ord("(") else -1 if c == ord(")") else 0 for c in range(256)]
_STRETCH = 64  # characters walked at least at once near the limit


def _too_deep(pre: Preprocessed) -> FxError:
    return FxError.at(Code.SYNTAX, "an expression is nested too deeply to process",
                      pre.line_map.span(1, 1))  # fmt: skip


def too_deep(tree: Any) -> FxError:
    """The error for a tree too deep for a later stage's recursion (the stages walk operator
    chains in loops, so this takes nesting: calls in calls, else-if ladders, `- - - x`),
    located at the first construct MAX_NESTING levels down, where the depth is crossed."""
    node = ast.deepest(tree, MAX_NESTING)
    message = f"expressions or statements nested deeper than {MAX_NESTING} levels"
    return FxError.at(Code.SYNTAX, message, getattr(node, "span", None))


def _parse_recovering(parser: Lark, pre: Preprocessed) -> tuple[Any, list[FxError]]:
    text: str | None = pre.text
    errors: list[FxError] = []
    budget = [MAX_RECOVERY_PARSES]
    while text is not None:
        try:
            return unboxed(parser.parse(text)), errors
        except UnexpectedInput:
            exc = _trial_error(text)
            errors.append(syntax_error(exc, pre))
            more = len(errors) < MAX_SYNTAX_ERRORS
            text = recovered(trial_parser(), text, exc, budget) if more else None
        except FxError as exc:  # a builder's error (a bad literal) after recovered syntax errors
            if not errors:
                raise
            errors.append(exc)
            text = None
    return None, errors


def _trial_error(text: str) -> UnexpectedInput:
    """The syntax error of `text`, as the pure-Python parser reports it."""
    try:
        trial_parser().parse(text)
    except UnexpectedInput as exc:
        return exc
    raise AssertionError("the two parsers disagree on whether the text parses")


__all__ = ["ToAst", "parse", "too_deep", "warm"]
