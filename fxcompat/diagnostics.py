"""Diagnostics: the `Diagnostic` record, error codes, the `FxError` every stage raises, and the
fxc-style renderer (`file.fx(12,9): error X3004: undeclared identifier 'Foo'`, then the source
line and a caret under the culprit).

Codes follow the HLSL compiler (`X####`) where fxc has one for the same mistake, so a student can
search for it; fxcompat's own checks (content, runtime, options) use `E####`.
"""

from __future__ import annotations

import enum
import re
from collections.abc import Iterable, Sequence

from fxcompat.records import record
from fxcompat.source import Span
from fxcompat.suggest import did_you_mean

MAX_REPORTED = 20


class Severity(enum.Enum):
    ERROR = "error"
    WARNING = "warning"
    NOTE = "note"


class Code(enum.StrEnum):
    """Diagnostic codes; fxc's where it has one."""

    SYNTAX = "X3000"
    UNDECLARED = "X3004"
    REDEFINITION = "X3003"
    TYPE_MISMATCH = "X3017"
    BOOL_LVALUE = "X3020"
    BAD_CALL = "X3013"
    NO_MATCHING_OVERLOAD = "X3014"
    NOT_LVALUE = "X3025"
    BAD_SWIZZLE = "X3018"
    BAD_INDEX = "X3121"
    INDEX_OUT_OF_BOUNDS = "X3504"
    MISSING_RETURN = "X3080"
    NOT_ALL_PATHS_RETURN = "X3507"
    BAD_JUMP = "X3518"
    BAD_DIMENSION = "X3047"
    INTEGER_REQUIRED = "X3082"
    ARRAY_SIZE = "X3058"
    ARRAY_SIZE_RANGE = "X3059"
    RECURSION = "X3500"
    UNKNOWN_ENTRY = "X3501"
    BAD_SEMANTIC = "X4502"
    WRONG_STAGE = "X4532"
    IMPLICIT_TRUNCATION = "X3206"
    PRECISION_LOSS = "X3205"
    UNUSED_PARAMETER_OPTIMIZED = "X4717"
    UNKNOWN_ATTRIBUTE = "X3554"
    INCLUDE_NOT_FOUND = "X1507"
    PREPROCESSOR = "X1000"
    USER_ERROR_DIRECTIVE = "X1503"
    UNSUPPORTED = "E0001"
    DRIVER = "E0002"
    INCLUDE_CASE = "E0003"  # warning: an include found under a name in another case
    NOTHING_DRAWN = "E0004"  # warning: a render that shows nothing, with its likely cause
    CONTENT = "E0100"
    TEXTURE = "E0101"
    PARAMETER = "E0200"
    OPTION = "E0300"
    INTERNAL = "E0900"  # a bug in fxcompat, reported for one file so a batch goes on


@record(frozen=True, slots=True)
class Diagnostic:
    # One message: how bad, which code, the sentence, and where (None for file-less errors,
    # e.g. a missing model given on the command line).
    severity: Severity
    code: Code
    message: str
    span: Span | None = None

    def render(self, *, snippet: bool = True) -> str:
        """The fxc-style line, then (if the source is known) the source line and a caret.

        Control characters from the source (an ANSI escape, a bidirectional override) are
        shown escaped (`\\x1b`), here and in the message, so a file cannot drive the terminal
        it is checked in; a long line is cut to `SNIPPET_COLUMNS` around the caret, and a
        message longer than `MESSAGE_CHARS` (quoting a huge token) loses its middle.
        """
        where = f"{self.span}: " if self.span else ""
        message = shortened(self.message)
        head = escaped(f"{where}{self.severity.value} {self.code.value}: {message}")
        if not snippet or self.span is None or self.span.source is None:
            return head
        line = self.span.source.line(self.span.line)
        if not line.strip():
            return head
        width = 1
        if self.span.end_line == self.span.line:
            width = max(1, self.span.end_col - self.span.col)
        text, caret = source_snippet(line, self.span.col, width)
        return f"{head}\n    {text}\n    {caret}"

    def record(self) -> dict[str, str | int | None]:
        """The diagnostic as JSON data: code, severity, file, line, col (None without a
        location) and message, as `fxcompat check --json` and batch summaries give it."""
        span = self.span
        return {
            "code": self.code.value,
            "severity": self.severity.value,
            "file": span.file if span else None,
            "line": span.line if span else None,
            "col": span.col if span else None,
            "message": self.message,
        }


# ---- showing source text safely ----------------------------------------------------------------

SNIPPET_COLUMNS = 120  # a snippet's width; a longer line is cut around the caret, with "…"
_SNIPPET_BEFORE = 40  # columns kept before the caret when a line is cut (more near its end)
_TAB = 4
# What a terminal would act on rather than show: C0 and C1 controls (ESC starts an ANSI
# sequence), DEL, line and paragraph separators, the bidirectional marks and overrides that
# reorder what is shown ("Trojan source") and the zero-width no-break space.
_CONTROL = re.compile(
    "[\x00-\x08\x0b-\x1f\x7f-\x9f\u061c\u200e\u200f\u2028-\u202e\u2066-\u2069\ufeff]"
)


def _escape(char: str) -> str:
    code = ord(char)
    return f"\\x{code:02x}" if code < 0x100 else f"\\u{code:04x}"


MESSAGE_CHARS = 1000  # a message quoting a huge token or #error line keeps its ends


def shortened(message: str) -> str:
    """`message`, its middle cut to "…" when it is longer than MESSAGE_CHARS."""
    if len(message) <= MESSAGE_CHARS:
        return message
    keep = MESSAGE_CHARS // 2
    return f"{message[:keep]}…{message[-keep:]}"


def escaped(text: str) -> str:
    """`text` with every control character shown as an escape (`\\x1b`, `\\u202e`); tabs and
    line breaks stay (a message may span lines; the snippet expands tabs itself)."""
    return _CONTROL.sub(lambda m: _escape(m.group()), text)


def source_snippet(line: str, col: int, width: int = 1) -> tuple[str, str]:
    """A source line as shown under a message, and the caret line under it: `^~~` below the
    `width` characters from 1-based `col`. Tabs expand (4 columns), control characters and
    "\\n"/"\\r" show escaped, and a line wider than SNIPPET_COLUMNS is cut to a window around
    the caret marked "…" where it is cut, so a 4 MB line prints as one short one."""
    at = min(max(col - 1, 0), len(line))
    # Only the characters that can be shown are looked at: each shows as one column at least.
    first = max(0, at - SNIPPET_COLUMNS)
    pieces = _pieces(line[first : at + SNIPPET_COLUMNS])
    at -= first
    widths = [len(p) for p in pieces]
    before = sum(widths[:at])
    after = sum(widths[at:])
    cut_end = first + len(pieces) < len(line)
    if first == 0 and not cut_end and before + after <= SNIPPET_COLUMNS:
        start, end = 0, len(pieces)  # the whole line fits
    else:
        room = SNIPPET_COLUMNS - 2  # the two "…"
        keep_before = max(_SNIPPET_BEFORE, room - after)
        start, shown = at, 0
        while start > 0 and shown + widths[start - 1] <= keep_before:
            start -= 1
            shown += widths[start]
        end = at
        while end < len(pieces) and shown + widths[end] <= room:
            shown += widths[end]
            end += 1
    lead = "…" if first + start > 0 else ""
    tail = "…" if end < len(pieces) or cut_end else ""
    text = lead + "".join(pieces[start:end]) + tail
    offset = len(lead) + sum(widths[start:at])
    marked = max(1, sum(widths[at : min(at + width, end)]))
    return text, " " * offset + "^" + "~" * (marked - 1)


def _pieces(text: str) -> list[str]:
    """What each character of `text` shows as: itself, spaces for a tab, or its escape."""
    pieces: list[str] = []
    column = 0
    for char in text:
        if char == "\t":
            piece = " " * (_TAB - column % _TAB)
        elif char in "\n\r" or _CONTROL.match(char):
            piece = _escape(char)
        else:
            piece = char
        pieces.append(piece)
        column += len(piece)
    return pieces


def error(code: Code, message: str, span: Span | None = None) -> Diagnostic:
    return Diagnostic(Severity.ERROR, code, message, span)


def warning(code: Code, message: str, span: Span | None = None) -> Diagnostic:
    return Diagnostic(Severity.WARNING, code, message, span)


def render_all(diagnostics: Sequence[Diagnostic], limit: int = MAX_REPORTED) -> str:
    """Render up to `limit` diagnostics, then '... and N more'."""
    shown = [d.render() for d in diagnostics[:limit]]
    if len(diagnostics) > limit:
        shown.append(f"... and {len(diagnostics) - limit} more")
    return "\n".join(shown)


class FxError(Exception):
    """A failure the user caused; carries one or more located diagnostics."""

    def __init__(self, diagnostics: Diagnostic | Iterable[Diagnostic]):
        items = (diagnostics,) if isinstance(diagnostics, Diagnostic) else tuple(diagnostics)
        if not items:
            raise ValueError("FxError needs at least one diagnostic")
        self.diagnostics: tuple[Diagnostic, ...] = items
        super().__init__(render_all(items))

    @classmethod
    def at(cls, code: Code, message: str, span: Span | None = None) -> FxError:
        """Shorthand for an error with a single diagnostic."""
        return cls(error(code, message, span))


class DiagnosticSink:
    """Collects a stage's diagnostics; `raise_if_errors` raises the errors as one FxError."""

    def __init__(self) -> None:
        self.items: list[Diagnostic] = []
        self._seen: set[tuple[Severity, Code, str, str]] = set()

    def add(self, diagnostic: Diagnostic) -> None:
        # One message once: a vertex shader shared by several passes is checked per pass.
        key = (diagnostic.severity, diagnostic.code, diagnostic.message, str(diagnostic.span))
        if key not in self._seen:
            self._seen.add(key)
            self.items.append(diagnostic)

    def error(self, code: Code, message: str, span: Span | None = None) -> None:
        self.add(error(code, message, span))

    def warn(self, code: Code, message: str, span: Span | None = None) -> None:
        self.add(warning(code, message, span))

    @property
    def errors(self) -> list[Diagnostic]:
        return [d for d in self.items if d.severity is Severity.ERROR]

    @property
    def warnings(self) -> list[Diagnostic]:
        return [d for d in self.items if d.severity is Severity.WARNING]

    def raise_if_errors(self) -> None:
        if self.errors:
            raise FxError(self.errors)


# ---- what to do with warnings (-W) -------------------------------------------------------------

WARNING_ACTIONS = ("default", "ignore", "error")


@record(frozen=True, slots=True)
class WarningPolicy:
    # What becomes of warnings, as `-W` says: `default` is the action for every code, `codes`
    # overrides it per code (("X3206", "ignore"), ...). "default" prints the warning, "ignore"
    # drops it, "error" makes it an error (fxc's /WX), so the command fails and writes nothing.
    default: str = "default"
    codes: tuple[tuple[str, str], ...] = ()

    @classmethod
    def parse(cls, items: Sequence[str]) -> WarningPolicy:
        """The policy of `-W` items: `error`, `ignore`, `default`, or `ACTION:CODE` for one
        code (`ignore:X3206`); a later item wins over an earlier one for the codes it names.

        >>> WarningPolicy.parse(["error", "ignore:X3206"]).action(Code.IMPLICIT_TRUNCATION)
        'ignore'
        """
        default, codes = "default", dict[str, str]()
        for item in items:
            action, _, code = item.partition(":")
            action, code = action.strip().lower(), code.strip().upper()
            if action not in WARNING_ACTIONS:
                raise FxError.at(
                    Code.OPTION,
                    f"-W {item!r}: the action must be one of {', '.join(WARNING_ACTIONS)} "
                    "(optionally with :CODE, e.g. -W ignore:X3206)",
                )
            if not code:
                default, codes = action, {}
                continue
            if code not in _CODES:
                raise FxError.at(
                    Code.OPTION,
                    f"-W {item!r}: no diagnostic code {code!r}{did_you_mean(code, _CODES)}",
                )
            codes[code] = action
        return cls(default, tuple(codes.items()))

    def printing_nothing(self) -> WarningPolicy:
        """This policy with every warning it would print dropped instead (`-q`)."""
        quiet = {"default": "ignore"}
        codes = tuple((code, quiet.get(action, action)) for code, action in self.codes)
        return WarningPolicy(quiet.get(self.default, self.default), codes)

    def action(self, code: Code) -> str:
        return dict(self.codes).get(code.value, self.default)

    def apply(self, diagnostics: Iterable[Diagnostic]) -> list[Diagnostic]:
        """`diagnostics` with ignored warnings dropped and promoted ones made errors (marked
        `[-W error]`); errors and notes pass unchanged."""
        kept = []
        for item in diagnostics:
            action = self.action(item.code) if item.severity is Severity.WARNING else "default"
            if action == "error":
                item = Diagnostic(
                    Severity.ERROR, item.code, f"{item.message} [-W error]", item.span
                )
            if action != "ignore":
                kept.append(item)
        return kept


_CODES = [code.value for code in Code]
