"""The effect grammar's tables: what lark works out for `grammar/fx.lark`, worked out once.

Making a parser, lark analyses the grammar (or loads its analysis from its cache and builds
thousands of objects from it) and makes every parser state's lexer; that cost more than parsing
a lecture's effect. `Tables` is all of it as plain data: the terminals and rules, the LALR table
in a compact form, each state's lexer (`lexer.plan`, with the regex engine's code) and which
symbols of each rule its builder sees (`kept_children`). `tables()` loads them from fxcompat's
cache folder (`usercache`) or, the first time for this grammar, lark, interpreter and code, has
lark make a parser to take them from (about a second) and stores them; `rules()` and
`parse_table()` are lark's objects made from them, once per process.
"""

from __future__ import annotations

import contextlib
import functools
import gc
import importlib.util
import os
import sys
from collections.abc import Iterator
from typing import Any, NamedTuple

from lark import Lark
from lark import __version__ as lark_version
from lark.grammar import NonTerminal, Rule, RuleOptions, Terminal
from lark.lexer import TerminalDef
from lark.parsers.lalr_analysis import IntParseTable, Reduce, Shift

from fxcompat import lexer, usercache

# Per kept symbol of a rule: (its index, splice an inlined `_rule`'s children?, Nones to put
# before it, one per missing `[optional]`); and the Nones after the last.
KeptChildren = tuple[tuple[tuple[int, bool, int], ...], int]
Symbol = tuple[str, bool, bool]  # name, is a terminal?, filtered out of the children?
# A rule: its origin and expansion (indexes of `Tables.symbols`), order, alias and options
# (keep_all_tokens, expand1, priority, template_source, empty_indices), as lark's Rule has them.
RuleData = tuple[int, tuple[int, ...], int, str | None, tuple[Any, ...]]


class Tables(NamedTuple):
    terminals: list[TerminalDef]
    ignore: tuple[str, ...]
    symbols: list[Symbol]
    rules: list[RuleData]  # lark's Rule objects: `rules()`
    kept: list[KeptChildren]  # by rule
    actions: list[tuple[bool, int]]  # (shift?, the state shifted to or the rule's index)
    rows: list[tuple[tuple[str, ...], tuple[int, ...]]]  # by state: its symbols, their actions
    start_states: dict[str, int]
    end_states: dict[str, int]
    lexer: lexer.LexerPlan


@functools.cache
def tables() -> Tables:
    """The tables: from the cache folder, else made (and stored there)."""
    digest = _digest()
    if digest is not None:
        with _no_collection():
            found = usercache.load("parser", digest)
        if isinstance(found, Tables):
            return found
    made = _made()
    if digest is not None:
        usercache.store("parser", digest, made)
    return made


@functools.cache
def rules() -> list[Rule]:
    """lark's Rule objects of `tables()`, shared by every parser made from them."""
    made = tables()
    with _no_collection():
        symbols: list[Any] = [
            Terminal(name, out) if term else NonTerminal(name) for name, term, out in made.symbols
        ]
        options: dict[tuple[Any, ...], RuleOptions] = {}  # equal options shared (none changes)
        return [
            Rule(symbols[origin], [symbols[s] for s in expansion], order, alias,
                 options.get(o) or options.setdefault(o, RuleOptions(*o)))
            for origin, expansion, order, alias, o in made.rules
        ]  # fmt: skip


@functools.cache
def kept_by_rule() -> dict[Rule, KeptChildren]:
    return dict(zip(rules(), tables().kept, strict=True))


@functools.cache
def parse_table() -> IntParseTable:
    """The LALR table, shared by every parser made from `tables()` (none changes it)."""
    made, by_index = tables(), rules()
    actions = [(Shift, arg) if shift else (Reduce, by_index[arg]) for shift, arg in made.actions]
    with _no_collection():
        states = {state: _Row.unread(row, actions) for state, row in enumerate(made.rows)}
    return IntParseTable(states, made.start_states, made.end_states)  # type: ignore[no-untyped-call]


class _Row(dict[str, tuple[Any, Any]]):
    """One state's actions by symbol, filled from the tables when first read: a parse reads
    a fraction of the states, and making every row costs as much as parsing an effect."""

    __slots__ = ("_source",)
    _source: tuple[tuple[str, ...], tuple[int, ...], list[tuple[Any, Any]]] | None

    @classmethod
    def unread(
        cls, row: tuple[tuple[str, ...], tuple[int, ...]], actions: list[tuple[Any, Any]]
    ) -> _Row:
        made = cls.__new__(cls)  # no __init__: this runs for every state
        made._source = (*row, actions)
        return made

    def _fill(self) -> None:
        if self._source is not None:
            symbols, chosen, actions = self._source
            self._source = None
            self.update(zip(symbols, map(actions.__getitem__, chosen), strict=False))

    def __missing__(self, symbol: str) -> tuple[Any, Any]:
        # Only a symbol not in the row gets here once the row is filled: lark's KeyError.
        if self._source is None:
            raise KeyError(symbol)
        self._fill()
        return self[symbol]

    # Everything else that reads the row fills it first (lark reads `keys()` after an error).
    def __iter__(self) -> Iterator[str]:
        self._fill()
        return super().__iter__()

    def __len__(self) -> int:
        self._fill()
        return super().__len__()

    def __contains__(self, symbol: object) -> bool:
        self._fill()
        return super().__contains__(symbol)

    def __eq__(self, other: object) -> bool:
        self._fill()
        return super().__eq__(other)

    def __repr__(self) -> str:
        self._fill()
        return super().__repr__()

    def keys(self) -> Any:
        self._fill()
        return super().keys()

    def values(self) -> Any:
        self._fill()
        return super().values()

    def items(self) -> Any:
        self._fill()
        return super().items()

    def get(self, symbol: str, default: Any = None) -> Any:
        self._fill()
        return super().get(symbol, default)

    def copy(self) -> dict[str, tuple[Any, Any]]:
        self._fill()
        return dict(super().items())


@contextlib.contextmanager
def _no_collection() -> Iterator[None]:
    """No garbage collection meanwhile: the tables are tens of thousands of small objects
    that live as long as the process, and collecting while they are made costs more than
    making them (a full collection walks every object of the process)."""
    enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if enabled:
            gc.enable()


def kept_children(rule: Rule) -> KeptChildren:
    """Which of `rule`'s symbols its builder sees, as lark decides it (see `KeptChildren`)."""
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
    return tuple(kept), pending + nones_before[len(expansion)]


def lark_parser() -> Lark:
    """The grammar as lark opens it (cached by lark): what `Tables` are taken from."""
    return Lark.open_from_package(
        "fxcompat",
        "fx.lark",
        ("grammar",),
        parser="lalr",
        lexer="contextual",
        maybe_placeholders=True,
        cache=True,
    )


def _made() -> Tables:
    source = lark_parser()
    table = source.parser.parser._parse_table
    lark_rules = list(source.rules)
    index = {id(rule): i for i, rule in enumerate(lark_rules)}
    symbols: dict[Symbol, int] = {}

    def symbol(s: Any) -> int:
        return symbols.setdefault((s.name, s.is_term, bool(getattr(s, "filter_out", False))),
                                  len(symbols))  # fmt: skip

    rule_data = [
        (symbol(r.origin), tuple(symbol(s) for s in r.expansion), r.order, r.alias,
         (r.options.keep_all_tokens, r.options.expand1, r.options.priority,
          r.options.template_source, tuple(r.options.empty_indices)))
        for r in lark_rules
    ]  # fmt: skip
    actions: dict[tuple[bool, int], int] = {}
    shared: dict[Any, Any] = {}  # one object per distinct tuple: fewer to load
    rows = []
    for state in range(len(table.states)):
        row = table.states[state]
        chosen = []
        for action, arg in row.values():
            key = (True, arg) if action is Shift else (False, index[id(arg)])
            chosen.append(actions.setdefault(key, len(actions)))
        keys, picks = tuple(row), tuple(chosen)
        rows.append((shared.setdefault(keys, keys), shared.setdefault(picks, picks)))
    conf = source.lexer_conf
    accepts = [list(table.states[state]) for state in range(len(table.states))]
    return Tables(
        terminals=list(conf.terminals),
        ignore=tuple(conf.ignore),
        symbols=list(symbols),
        rules=rule_data,
        kept=[shared.setdefault(kept, kept) for kept in map(kept_children, lark_rules)],
        actions=list(actions),
        rows=rows,
        start_states=dict(table.start_states),
        end_states=dict(table.end_states),
        lexer=lexer.plan(conf.terminals, conf.ignore, accepts, conf.g_regex_flags),
    )


def _digest() -> str | None:
    """What the tables are made from: the grammar, lark, the interpreter (its regex engine's
    code) and the code that makes them, hashed as Python hashes the source of a hash-checked
    `.pyc`; None where that cannot be read (no cache then)."""
    here = os.path.dirname(os.path.abspath(__file__))
    try:
        engine = importlib.import_module("_sre").MAGIC  # the version of its regex code
    except (ImportError, AttributeError):  # not CPython's `re`: no code is stored
        engine = ""
    parts = [f"{lark_version}\0{sys.version}\0{engine}\0".encode()]
    try:
        for name in ("grammar/fx.lark", "tables.py", "lexer.py", "usercache.py"):
            with open(os.path.join(here, name), "rb") as file:
                parts.append(file.read())
    except OSError:
        return None
    return importlib.util.source_hash(b"\0".join(parts)).hex()


__all__ = [
    "KeptChildren",
    "Tables",
    "kept_by_rule",
    "kept_children",
    "lark_parser",
    "parse_table",
    "rules",
    "tables",
]
