"""Bounds on the TOML of scene files and the JSON of parameter files, checked on the text before
it is parsed: how deeply arrays and tables nest, and how many digits one number has.

`tomllib` and `json` recurse once per level of nesting and stop with a RecursionError near a
thousand levels, and Python refuses to turn an integer of more than 4300 digits into a number
(ValueError); both would reach the user as a traceback. `check_text` refuses such a text first,
with an E0300 error at the bracket or the number. A scene needs three levels at most (a list of
matrices) and a number never needs more than a few dozen digits (a float has 17 significant
ones; an exponent writes anything bigger or smaller), so the bounds are far from real files.
`out_of_range` finds a parameter value that a 32-bit float cannot hold (1e39, or a 400-digit
integer), which a parameter would otherwise silently receive as infinity.
"""

from __future__ import annotations

import re

from fxcompat.diagnostics import Code, FxError
from fxcompat.source import SourceFile, Span

__all__ = [
    "FLOAT_MAX",
    "MAX_DIGITS",
    "MAX_NESTING",
    "check_text",
    "describe_number",
    "out_of_range",
]

MAX_NESTING = 32  # arrays and inline tables (TOML) or arrays and objects (JSON) inside each other
MAX_DIGITS = 100  # digits in one number (hexadecimal ones and TOML's '_' separators too)
FLOAT_MAX = 3.4028234663852886e38  # the largest finite 32-bit float, what a parameter holds

# What the scan steps over whole (strings, comments), and what it looks at: a bracket or a
# run of digits over the bound. Everything else is skipped by `finditer` without a look.
_DIGITS = rf"(?P<digits>[0-9A-Fa-f_]{{{MAX_DIGITS + 1},}})"
_BRACKET = r"(?P<open>[\[{])|(?P<close>[\]}])"
_TOML_SKIP = r'"""[\s\S]*?"""|\'\'\'[\s\S]*?\'\'\'|"(?:[^"\\\n]|\\.)*"|\'[^\'\n]*\'|#[^\n]*'
_JSON_SKIP = r'"(?:[^"\\]|\\.)*"'
_SCANS = {
    "TOML": re.compile(f"{_TOML_SKIP}|{_BRACKET}|{_DIGITS}"),
    "JSON": re.compile(f"{_JSON_SKIP}|{_BRACKET}|{_DIGITS}"),
}


def check_text(source: SourceFile, language: str, what: str) -> None:
    """Refuse `source` (TOML or JSON, the `language`) if it nests deeper than `MAX_NESTING` or
    has a number of more than `MAX_DIGITS` digits; `what` names the file in the message.

    Raises:
        FxError: E0300 at the bracket that goes past the bound, or at the number.
    """
    depth = 0
    for found in _SCANS[language].finditer(source.text):
        kind = found.lastgroup
        if kind == "open":
            depth += 1
            if depth > MAX_NESTING:
                message = (
                    f"the {what} nests lists or tables more than {MAX_NESTING} deep here; "
                    "a value needs three levels at most (a list of matrices)"
                )
                raise FxError.at(Code.OPTION, message, _span(source, found.start(), 1))
        elif kind == "close":
            depth = max(depth - 1, 0)  # a stray bracket is the parser's to report
        elif kind == "digits":
            count = len(found.group())
            message = (
                f"a number in the {what} has more than {MAX_DIGITS} digits ({count}); "
                "write a very large or small number with an exponent, as 1e30"
            )
            raise FxError.at(Code.OPTION, message, _span(source, found.start(), count))


def out_of_range(value: object) -> int | float | None:
    """The first number in `value` (a number or nested lists, as TOML or JSON give them) that a
    32-bit float cannot hold: infinite, NaN, or over `FLOAT_MAX` in magnitude; else None.
    Booleans are 0 and 1."""
    stack = [value]
    while stack:
        item = stack.pop()
        if isinstance(item, list):
            stack.extend(reversed(item))
        elif isinstance(item, int) and not isinstance(item, bool):
            if abs(item) > FLOAT_MAX:
                return item
        elif isinstance(item, float) and not abs(item) <= FLOAT_MAX:  # NaN compares False
            return item
    return None


def describe_number(number: int | float) -> str:
    """`number` as a message quotes it: an integer of many digits by its size."""
    if isinstance(number, int) and abs(number) > 10**20:
        return f"an integer of {len(str(abs(number)))} digits"
    return repr(number)


def _span(source: SourceFile, offset: int, width: int) -> Span:
    line = source.text.count("\n", 0, offset) + 1
    col = offset - (source.text.rfind("\n", 0, offset) + 1) + 1
    return Span(source.name, line, col, line, col + width, source)
