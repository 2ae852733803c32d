"""How lark runs the effect grammar: the parser objects, and nodes built while it reduces.

Owns opening `grammar/fx.lark` (LALR with the contextual lexer, compiled by lark_cython where it
is installed), the pure-Python parser that syntax-error recovery runs, and `BuildingLark`, a lark
parser whose every reduction calls a builder's method at once (no lark Tree in between), with
the rule's extent as `meta`. What each rule builds is the builder's business (`astbuild.ToAst`);
this module knows only the `Builder` protocol, so it sits below the builder in the pipeline.
"""

from __future__ import annotations

import functools
import threading
from collections.abc import Callable
from typing import Any, Protocol, TypeGuard, runtime_checkable

from lark import Lark, Token, Tree
from lark.grammar import Rule, Terminal

from fxcompat.source import LineMap

try:
    import lark_cython as _LARK_CYTHON
except ImportError:  # pure-Python lark gives the same trees, slower
    _LARK_CYTHON = None

# What a token may be: lark's (a str) or lark_cython's (not a str, but str() gives its text).
TOKEN_TYPES: tuple[type, ...] = (Token,) if _LARK_CYTHON is None else (Token, _LARK_CYTHON.Token)


def is_token(item: Any) -> TypeGuard[Token]:
    return isinstance(item, TOKEN_TYPES)


def open_grammar(cls: type[Lark], compiled: bool, **options: Any) -> Lark:
    """The effect grammar opened as `cls` (Lark or BuildingLark) with `options`."""
    # lark_cython: lark's own lexer and LALR loop, compiled, a third faster; same results.
    plugins = _LARK_CYTHON.plugins if compiled and _LARK_CYTHON is not None else {}
    return cls.open_from_package(
        "fxcompat",
        "fx.lark",
        ("grammar",),
        parser="lalr",
        lexer="contextual",
        maybe_placeholders=True,
        cache=True,
        _plugins=plugins,
        **options,
    )


@functools.cache
def trial_parser() -> Lark:
    """A pure-Python parser for what follows a syntax error: it gives the full exception
    (what was expected: lark_cython cannot say) and runs recovery's trial parses, which only
    ask how far a text parses. It builds nothing (`_Recognizer`)."""
    return open_grammar(_Recognizer, compiled=False)


class _Recognizer(Lark):
    """Lark whose reductions build nothing: a tree is not needed to find an error, and lark's
    own tree copies a repetition's children at every reduction (quadratic in a long list)."""

    def _prepare_callbacks(self) -> None:
        super()._prepare_callbacks()
        for rule in list(self._callbacks):
            self._callbacks[rule] = _nothing


def _nothing(children: list[Any]) -> None:
    return None


@runtime_checkable
class Builder(Protocol):
    """What `BuildingLark` calls: a method per grammar rule, and the line map for spans."""

    line_map: LineMap

    def builders(self) -> dict[str, Callable[[Any, list[Any]], Any]]: ...


# ---- building during the parse
#
# lark's own position tracking and its Tree-then-Transformer pass cost two thirds of a parse.
# Instead each rule gets one callback that filters its children as lark would (keywords and
# punctuation out, `_rule`s spliced in, None for a missing `[optional]`), calls the builder's
# method and returns a `_Reduced`: the value with the extent of everything the rule consumed,
# punctuation included. The method receives that extent as `meta`.


class _Reduced:
    """One reduction's value and the text it spans (line 0: it consumed nothing)."""

    __slots__ = ("column", "end_column", "end_line", "line", "value")

    def __init__(self, line: int, column: int, end_line: int, end_column: int) -> None:
        self.value: Any = None
        self.line, self.column, self.end_line, self.end_column = line, column, end_line, end_column


def unboxed(child: Any) -> Any:
    """A parse's result without its `_Reduced` box."""
    return child.value if type(child) is _Reduced else child


class BuildingLark(Lark):
    """Lark whose reductions call `builder` (passed as `transformer=`) directly; see `_Reduced`."""

    builder: Builder
    lock = threading.Lock()

    def _prepare_callbacks(self) -> None:
        super()._prepare_callbacks()
        builder = self.options.transformer
        assert isinstance(builder, Builder)
        methods = builder.builders()
        for rule in list(self._callbacks):
            if isinstance(rule, Rule):
                self._callbacks[rule] = _rule_callback(rule, methods.get(_rule_name(rule)))


def _rule_name(rule: Rule) -> str:
    return str(rule.alias or rule.options.template_source or rule.origin.name)


def _kept_children(rule: Rule) -> tuple[list[tuple[int, bool, int]], int]:
    """Which of `rule`'s symbols its builder sees, as lark decides it.

    Per kept symbol: (index, splice an inlined `_rule`'s children?, Nones to put before it,
    one per missing `[optional]`); and the Nones after the last.
    """
    expansion = rule.expansion
    flags = rule.options.empty_indices  # with maybe_placeholders: True where a None goes
    if flags:
        runs = "".join("1" if f else "0" for f in flags).split("0")
        nones_before = [len(run) for run in runs]
    else:
        nones_before = [0] * (len(expansion) + 1)
    kept, pending = [], 0
    for index, symbol in enumerate(expansion):
        pending += nones_before[index]
        if rule.options.keep_all_tokens or not (isinstance(symbol, Terminal) and symbol.filter_out):
            splice = not symbol.is_term and symbol.name.startswith("_")
            kept.append((index, splice, pending))
            pending = 0
    return kept, pending + nones_before[len(expansion)]


def _is_inlined(
    rule: Rule, passes_single: bool, kept: list[tuple[int, bool, int]], trailing_nones: int
) -> bool:
    """True when the rule needs no builder: a `_rule` (spliced into its parent) or a `?rule`
    alternative that always hands on its one child."""
    if rule.origin.name.startswith("_"):
        return True
    children = len(kept) + sum(nones for _, _, nones in kept) + trailing_nones
    return passes_single and children == 1 and not any(splice for _, splice, _ in kept)


def _rule_callback(rule: Rule, method: Callable[[Any, list[Any]], Any] | None) -> Any:
    kept, trailing_nones = _kept_children(rule)
    passes_single = bool(rule.options.expand1) and not rule.alias
    alone = kept == [(0, False, 0)] and len(rule.expansion) == 1 and not trailing_nones
    if passes_single and alone:
        # `?a: b`: the child goes on as it is. Half an expression's reductions are these
        # (assign -> conditional -> binary -> unary -> postfix -> primary).
        return lambda children: children[0]
    name = _rule_name(rule)
    if method is None and not _is_inlined(rule, passes_single, kept, trailing_nones):
        raise TypeError(f"ToAst has no builder for the grammar rule {name!r}")

    def reduce(children: list[Any]) -> _Reduced:
        # Plain loops and inlined unboxing: this runs once per reduction.
        for first in children:
            if type(first) is not _Reduced or first.line:
                for last in reversed(children):
                    if type(last) is not _Reduced or last.line:
                        break
                reduced = _Reduced(first.line, first.column, last.end_line, last.end_column)
                break
        else:
            reduced = _Reduced(0, 0, 0, 0)
        items: list[Any] = []
        for index, splice, nones in kept:
            if nones:
                items += [None] * nones
            child = children[index]
            if splice and not items:
                # A repetition is left-recursive (`_x_star: _x_star x | x`): taking over the
                # inner list, not copying it, makes a 100k-statement block linear. Safe, as
                # LALR hands each reduced value to exactly one parent.
                items = child.value.children
            elif splice:
                items += child.value.children
            else:
                items.append(child.value if type(child) is _Reduced else child)
        if trailing_nones:
            items += [None] * trailing_nones
        if passes_single and len(items) == 1:
            reduced.value = items[0]
        elif method is None:  # an inlined `_rule` or a repetition: its parent splices it
            reduced.value = Tree(name, items)
        else:
            reduced.value = method(reduced, items)
        return reduced

    return reduce


__all__ = [
    "TOKEN_TYPES",
    "Builder",
    "BuildingLark",
    "is_token",
    "open_grammar",
    "trial_parser",
    "unboxed",
]
