"""The preprocessor's `#if` / `#elif` expressions, and the token and position types the
preprocessor shares with them.

Expressions are evaluated by a small recursive-descent evaluator over signed 64-bit integers
(C's `intmax_t` rules: wraparound, division toward zero), never by Python's `eval`. Macros and
`defined()` are already replaced when an expression gets here; an unknown identifier is 0. An
unknown identifier called like a function (`#if FOO(1)` with no macro FOO) is what Microsoft's
preprocessors, whose rules fxc follows, take as the identifier alone, 0, ignoring the rest of
the line with a warning (cl's C4067, "unexpected tokens following preprocessor directive");
fxcompat does the same and says so.
"""

from __future__ import annotations

import operator
import re
from collections.abc import Callable
from dataclasses import field
from typing import NamedTuple

from fxcompat.diagnostics import Code, Diagnostic, FxError, warning
from fxcompat.records import record
from fxcompat.source import SourceFile, Span

MAX_EXPR_DEPTH = 200  # recursion depth of the #if evaluator
_INT_RE = re.compile(r"(0[xX][0-9a-fA-F]+|0[0-7]*|[1-9][0-9]*)[uUlL]{0,3}")


class Token(NamedTuple):
    # One preprocessing token: kind ('id', 'num', 'str', 'chr', 'op', 'other', 'empty' for the
    # trace an empty macro leaves, 'end' for the end of a macro's rescan; inside a macro body
    # also 'param', 'stringize' and 'paste'), text, the whitespace before it, its 1-based
    # column, whether it is a macro name that must never expand (read while that macro was
    # being rescanned), whether a macro expansion produced it, and its physical line (0: the
    # line of the `Where` in hand; set when a macro call spans lines, so errors point there).
    kind: str
    text: str
    lead: str
    col: int
    painted: bool = False
    macro: bool = False
    line: int = 0


@record(frozen=True, slots=True)
class Where:
    # The logical line being processed: its real file and line (errors point there) and its
    # presumed file name and line (what __FILE__, __LINE__ and the LineMap say after #line).
    source: SourceFile
    line: int
    file_name: str
    presumed_line: int

    def error(
        self, message: str, col: int, code: Code = Code.PREPROCESSOR, line: int = 0
    ) -> FxError:
        """A located error at `col` of this line, or of physical `line` when that is given."""
        return FxError.at(code, message, Span.point(self.source, line or self.line, max(col, 1)))

    def presumed(self, line: int) -> int:
        """The presumed line number (after `#line`) of physical `line` (0: this line)."""
        return self.presumed_line + (line - self.line if line else 0)


_MOD = 2**64
_HALF = 2**63
_PRECEDENCE = {
    "||": 1,
    "&&": 2,
    "|": 3,
    "^": 4,
    "&": 5,
    "==": 6,
    "!=": 6,
    "<": 7,
    ">": 7,
    "<=": 7,
    ">=": 7,
    "<<": 8,
    ">>": 8,
    "+": 9,
    "-": 9,
    "*": 10,
    "/": 10,
    "%": 10,
}
_SIMPLE_OPS: dict[str, Callable[[int, int], int]] = {
    "||": lambda a, b: int(bool(a) or bool(b)),
    "&&": lambda a, b: int(bool(a) and bool(b)),
    "|": operator.or_,
    "^": operator.xor,
    "&": operator.and_,
    "+": operator.add,
    "-": operator.sub,
    "*": operator.mul,
    "==": lambda a, b: int(a == b),
    "!=": lambda a, b: int(a != b),
    "<": lambda a, b: int(a < b),
    ">": lambda a, b: int(a > b),
    "<=": lambda a, b: int(a <= b),
    ">=": lambda a, b: int(a >= b),
}
_UNARY: dict[str, Callable[[int], int]] = {
    "!": lambda a: int(a == 0),
    "~": operator.invert,
    "-": operator.neg,
    "+": operator.pos,
}


def _wrap(value: int) -> int:
    """Wrap to a signed 64-bit integer, as `intmax_t` arithmetic does."""
    return (value + _HALF) % _MOD - _HALF


@record(slots=True)
class IfExpression:
    """Recursive-descent evaluator of one `#if`/`#elif` expression over 64-bit integers.

    `live` is False inside an operand whose value cannot matter (the right side of `0 && x`,
    the untaken arm of `?:`), where C allows e.g. a division by zero.
    """

    tokens: list[Token]
    where: Where
    directive: str  # '#if' or '#elif', for messages
    end_col: int
    pos: int = 0
    warnings: list[Diagnostic] = field(default_factory=list)

    def value(self) -> int:
        self._drop_unknown_call()
        result = self._ternary(True, 0)
        if self.pos < len(self.tokens):
            raise self._unexpected(self.tokens[self.pos])
        return result

    def _drop_unknown_call(self) -> None:
        """`#if FOO(1)` with no macro FOO: the expression ends at FOO (which is 0), with a
        warning, as Microsoft's preprocessors do."""
        for i, tok in enumerate(self.tokens[:-1]):
            if tok.kind == "id" and self.tokens[i + 1].text == "(":
                message = (
                    f"{tok.text!r} is not a function-like macro, so it counts as 0 and the rest "
                    f"of the {self.directive} line is ignored (unexpected tokens following "
                    "preprocessor directive)"
                )
                span = Span.point(self.where.source, self.tokens[i + 1].line or self.where.line,
                                  self.tokens[i + 1].col)  # fmt: skip
                self.warnings.append(warning(Code.PREPROCESSOR, message, span))
                del self.tokens[i + 1 :]
                return

    def _unexpected(self, tok: Token) -> FxError:
        return self._fail(f"unexpected {tok.text!r}", tok.col)

    def _fail(self, what: str, col: int) -> FxError:
        return self.where.error(f"{what} in the {self.directive} expression", col)

    def _peek(self) -> str:
        return self.tokens[self.pos].text if self.pos < len(self.tokens) else ""

    def _next(self) -> Token:
        if self.pos >= len(self.tokens):
            message = f"the {self.directive} expression ends where a value was expected"
            raise self.where.error(message, self.end_col)
        self.pos += 1
        return self.tokens[self.pos - 1]

    def _expect(self, text: str) -> None:
        if self._peek() != text:
            col = self.tokens[self.pos].col if self.pos < len(self.tokens) else self.end_col
            raise self._fail(f"expected {text!r}", col)
        self.pos += 1

    def _ternary(self, live: bool, depth: int) -> int:
        cond = self._binary(1, live, depth + 1)
        if self._peek() != "?":
            return cond
        self.pos += 1
        yes = self._ternary(live and cond != 0, depth + 1)
        self._expect(":")
        no = self._ternary(live and cond == 0, depth + 1)
        return yes if cond else no

    def _binary(self, min_prec: int, live: bool, depth: int) -> int:
        """Precedence climbing over the left-associative binary operators."""
        left = self._unary(live, depth + 1)
        while _PRECEDENCE.get(self._peek(), 0) >= min_prec:
            tok = self._next()
            op = tok.text
            right_live = live and not (op == "&&" and not left) and not (op == "||" and left)
            right = self._binary(_PRECEDENCE[op] + 1, right_live, depth + 1)
            left = _wrap(self._apply(tok, left, right, right_live))
        return left

    def _unary(self, live: bool, depth: int) -> int:
        if depth > MAX_EXPR_DEPTH:
            col = self.tokens[self.pos].col if self.pos < len(self.tokens) else self.end_col
            raise self.where.error(f"the {self.directive} expression is nested too deeply", col)
        op = self._peek()
        if op in _UNARY:
            self.pos += 1
            return _wrap(_UNARY[op](self._unary(live, depth + 1)))
        return self._primary(live, depth + 1)

    def _primary(self, live: bool, depth: int) -> int:
        tok = self._next()
        if tok.text == "(":
            value = self._ternary(live, depth + 1)
            self._expect(")")
            return value
        if tok.kind == "num":
            return self._integer(tok)
        if tok.kind == "id":
            return 0  # an identifier that is not a macro counts as 0, as in C
        raise self._unexpected(tok)

    def _integer(self, tok: Token) -> int:
        found = _INT_RE.fullmatch(tok.text) if len(tok.text) <= 40 else None
        if found is None:
            message = f"{tok.text!r} is not an integer; {self.directive} works on integers only"
            raise self.where.error(message, tok.col)
        digits = found.group(1)
        if digits[:2] in ("0x", "0X"):
            return _wrap(int(digits, 16))
        return _wrap(int(digits, 8 if digits.startswith("0") else 10))

    def _apply(self, tok: Token, left: int, right: int, live: bool) -> int:
        op = tok.text
        if op in ("/", "%"):
            return self._divide(tok, left, right, live)
        if op in ("<<", ">>"):
            if not 0 <= right < 64:
                if live:
                    raise self._fail(f"shift count {right} (outside 0 to 63)", tok.col)
                return 0
            return left << right if op == "<<" else left >> right
        return _SIMPLE_OPS[op](left, right)

    def _divide(self, tok: Token, left: int, right: int, live: bool) -> int:
        """C division and remainder: truncate toward zero."""
        if right == 0:
            if live:
                raise self._fail("division by zero", tok.col)
            return 0
        quotient = abs(left) // abs(right) * (1 if (left < 0) == (right < 0) else -1)
        return quotient if tok.text == "/" else left - right * quotient
