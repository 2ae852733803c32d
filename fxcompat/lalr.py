"""How lark runs the effect grammar: the parser objects, and nodes built while it reduces.

Owns opening `grammar/fx.lark` (LALR with lark's contextual lexer, compiled by lark_cython where
it is installed): the parser is put together from `tables.tables()` (what lark works out for
the grammar, stored once) and `lexer.PlannedLexer` (lark's contextual lexer, each state ready
when first used), as lark would put it together from its own cache, without its cost. Also the
pure-Python parser that syntax-error recovery runs, and `BuildingLark`, a lark parser whose every
reduction calls a builder's method at once (no lark Tree in between), with the rule's extent as
`meta`. What each rule builds is the builder's business (`astbuild.ToAst`); this module knows
only the `Builder` protocol, so it sits below the builder in the pipeline.
"""

from __future__ import annotations

import contextlib
import functools
import re
import threading
from collections.abc import Callable
from copy import copy
from typing import Any, Protocol, TypeGuard, runtime_checkable

from lark import Lark, Token, Tree
from lark.common import LexerConf, ParserConf
from lark.grammar import Rule
from lark.lark import LarkOptions
from lark.parser_frontends import (
    ParsingFrontend,
    _get_lexer_callbacks,
    create_contextual_lexer,
)
from lark.parsers import lalr_parser

from fxcompat.lexer import PlannedLexer, PlannedRegexes, compiled_lexer_class
from fxcompat.source import LineMap
from fxcompat.tables import (
    KeptChildren,
    Tables,
    kept_by_rule,
    kept_children,
    parse_table,
    rules,
    tables,
)

try:
    import lark_cython as _LARK_CYTHON
except ImportError:  # pure-Python lark gives the same trees, slower
    _LARK_CYTHON = None

# What a token may be: lark's (a str) or lark_cython's (not a str, but str() gives its text).
TOKEN_TYPES: tuple[type, ...] = (Token,) if _LARK_CYTHON is None else (Token, _LARK_CYTHON.Token)


def is_token(item: Any) -> TypeGuard[Token]:
    return isinstance(item, TOKEN_TYPES)


def open_grammar(cls: type[Lark], compiled: bool, **options: Any) -> Lark:
    """The effect grammar opened as `cls` (Lark or BuildingLark) with `options`.

    Put together as lark's `Lark._load` puts a parser together from its cache, from
    `tables()` instead: the same rules, terminals, LALR table and lexer, in lark's own classes
    (lark_cython's parser and tokens where `compiled`).
    """
    made = tables()
    # lark_cython: lark's LALR loop and tokens compiled (its lexer too, once made ready).
    plugins = _LARK_CYTHON.plugins if compiled and _LARK_CYTHON is not None else {}
    parser = cls.__new__(cls)
    parser.options = LarkOptions(
        {"parser": "lalr", "lexer": "contextual", "maybe_placeholders": True,
         "_plugins": plugins, **options}
    )  # fmt: skip
    parser.source_path = "fx.lark"
    parser.rules, parser.terminals = rules(), made.terminals
    parser._terminals_dict = {t.name: t for t in made.terminals}
    parser.lexer_conf = LexerConf(made.terminals, re, made.ignore, skip_validation=True)
    parser.lexer_conf.lexer_type = "contextual"
    parser._prepare_callbacks()
    parser.parser = _frontend(parser, made, plugins)
    return parser


def _frontend(parser: Lark, made: Tables, plugins: dict[str, Any]) -> ParsingFrontend:
    """lark's parsing front end (its LALR parser over the shared table, and the lexer)."""
    table = parse_table()
    callbacks = parser._callbacks
    parser_conf = ParserConf(parser.rules, callbacks, parser.options.start)
    parser_conf.parser_type = "lalr"
    lalr_class = plugins.get("LALR_Parser", lalr_parser.LALR_Parser)
    lalr = lalr_class.__new__(lalr_class)
    lalr._parse_table = table
    lalr.parser = plugins.get("_Parser", lalr_parser._Parser)(table, callbacks, False)
    frontend = ParsingFrontend.__new__(ParsingFrontend)
    frontend.lexer_conf, frontend.parser_conf = parser.lexer_conf, parser_conf
    frontend.options, frontend.parser, frontend.skip_lexer = parser.options, lalr, False
    lexer_class = _compiled_lexer_class() if plugins else PlannedLexer
    frontend.lexer = lexer_class(parser.lexer_conf, made.lexer, _REGEXES)
    return frontend


# Each state's compiled regex `match`, by pattern: shared by every parser of the process.
_REGEXES: dict[str, Any] = {}


@functools.cache
def _compiled_lexer_class() -> type[PlannedLexer]:
    return compiled_lexer_class(_LARK_CYTHON.lark_cython)


def make_ready(parser: Lark) -> None:
    """Readies all of `parser` that parsing readies as it goes: every row of the LALR table,
    and a lexer with every state's regex compiled. For lark_cython's parser that lexer is
    lark_cython's own, faster per token than `PlannedLexer` but slower to make (it makes
    every state's lexer at once): worth it in a process that parses many files, such as the
    workers of a batch."""
    for row in parse_table().states.values():
        row.keys()
    frontend = parser.parser
    planned = frontend.lexer
    if not isinstance(planned, PlannedLexer):
        return  # made ready before
    if not frontend.options._plugins:
        planned.prepare()
        return
    conf = copy(parser.lexer_conf)
    conf.re_module = PlannedRegexes(planned.lexer_plan)  # type: ignore[assignment]
    ready: Any = create_contextual_lexer(conf, frontend.parser, None, frontend.options)
    # lark_cython's lexers compile their regexes when first used: lexing a space (ignored
    # in every state) in each state uses them all.
    cython = _LARK_CYTHON.lark_cython
    parse_conf = cython.ParseConf(parse_table(), parser._callbacks, parser.options.start[0])
    for state in range(len(parse_table().states)):
        thread = cython.LexerThread.from_text(ready, " ")
        with contextlib.suppress(EOFError):
            ready.next_token(thread.state, cython.ParserState(parse_conf, thread, [state]))
    frontend.lexer = ready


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
        self._callbacks = dict.fromkeys(self.rules, _nothing)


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
        # lark's own callbacks (the tree builder) would all be replaced: none are made.
        builder = self.options.transformer
        assert isinstance(builder, Builder)
        methods = builder.builders()
        kept = kept_by_rule()
        self._callbacks = {
            rule: _rule_callback(rule, methods.get(_rule_name(rule)), kept.get(rule))
            for rule in self.rules
        }
        # A builder method named after a terminal converts its tokens, as in lark.
        self._callbacks.update(_get_lexer_callbacks(builder, self.terminals))


def _rule_name(rule: Rule) -> str:
    return str(rule.alias or rule.options.template_source or rule.origin.name)


def _is_inlined(
    rule: Rule, passes_single: bool, kept: tuple[tuple[int, bool, int], ...], trailing_nones: int
) -> bool:
    """True when the rule needs no builder: a `_rule` (spliced into its parent) or a `?rule`
    alternative that always hands on its one child."""
    if rule.origin.name.startswith("_"):
        return True
    children = len(kept) + sum(nones for _, _, nones in kept) + trailing_nones
    return passes_single and children == 1 and not any(splice for _, splice, _ in kept)


def _rule_callback(
    rule: Rule, method: Callable[[Any, list[Any]], Any] | None, plan: KeptChildren | None
) -> Any:
    kept, trailing_nones = plan if plan is not None else kept_children(rule)
    passes_single = bool(rule.options.expand1) and not rule.alias
    alone = kept == ((0, False, 0),) and len(rule.expansion) == 1 and not trailing_nones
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
    "make_ready",
    "open_grammar",
    "trial_parser",
    "unboxed",
]
