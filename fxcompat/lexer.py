"""The effect grammar's contextual lexer: lark's, made ready per state when first needed.

lark's contextual lexer gives every parser state its own lexer: one regex, the alternation of
the terminals the state accepts and the ignored ones, in lark's order (priority, longest
possible match, longest pattern, name), of which the first alternative that matches is the
token; a keyword that a regex terminal of its priority matches whole (`if` for IDENT) is no
alternative of its own but the type of such a match, where the state accepts it (lark's
`unless`). lark builds the lexers of all 722 states when the parser is made and compiles each
regex when first used (about 70 for a lecture's effect), which costs more than the parse.

`plan` works out each state's regex (the very string lark compiles), keywords and ignored
terminals once, as data the parser's tables store; `PlannedLexer` lexes with them, compiling
a state's regex when the state first lexes, from the regex engine's code stored with the
tables (`precompiled`: what `re.compile` makes, without parsing the pattern again) where the
interpreter allows it. Where no alternative matches, lark's own lexer for the state is built to
raise lark's error, so errors and tokens are lark's own.
"""

from __future__ import annotations

import importlib
import re
from collections.abc import Collection, Iterator, Mapping, Sequence
from copy import copy
from typing import Any, NamedTuple

from lark.exceptions import UnexpectedCharacters, UnexpectedToken
from lark.lexer import BasicLexer, Lexer, PatternRE, PatternStr, TerminalDef, Token
from lark.lexer import _regexp_has_newline as _may_hold_newline

# What the regex engine is given for a pattern: flags, code (machine words as bytes), the
# number of groups, and the group names both ways.
RegexCode = tuple[int, bytes, int, dict[str, int], tuple[str | None, ...]]


class StatePlan(NamedTuple):
    """What the lexer of one parser state does."""

    names: frozenset[str]  # its terminals: those the state accepts and the ignored ones
    pattern: str  # its regex: `(?P<NAME>regexp)|...` over its alternatives, in lark's order
    keywords: Mapping[str, Mapping[str, str]]  # regex terminal -> {text: keyword it becomes}
    code: RegexCode | None  # the regex engine's code for `pattern`, where `precompiled` gave it


class LexerPlan(NamedTuple):
    """Every parser state's plan (`plans[state]`), and what all states share; plain data."""

    plans: Sequence[StatePlan]  # by parser state (states are 0..n-1); equal plans shared
    flags: int  # lark's g_regex_flags
    newline_kinds: frozenset[str]  # terminals whose text may hold a newline
    ignored: frozenset[str]


def lark_order(terminals: Collection[TerminalDef]) -> list[TerminalDef]:
    """The terminals as lark's BasicLexer sorts them (its alternation order)."""
    return sorted(
        terminals,
        key=lambda t: (-t.priority, -t.pattern.max_width, -len(t.pattern.value), t.name),
    )


def plan(
    terminals: Collection[TerminalDef],
    ignore: Collection[str],
    accepts: Sequence[Collection[str]],
    flags: int = 0,
) -> LexerPlan:
    """The plan of each state (`accepts[state]`: the terminals its parser state accepts)."""
    flagged = [t.name for t in terminals if isinstance(t.pattern, PatternStr) and t.pattern.flags]
    if flagged:  # such a keyword would be recognized by a regex, not by its text
        raise ValueError(f"string terminals with flags are not supported: {flagged}")
    order = lark_order(terminals)
    defined = {t.name for t in order}
    shared: dict[frozenset[str], StatePlan] = {}  # lark too shares a lexer per accepted set
    plans = []
    for names in accepts:
        key = (frozenset(names) | frozenset(ignore)) & defined
        if key not in shared:
            shared[key] = _state_plan(key, [t for t in order if t.name in key], flags)
        plans.append(shared[key])
    return LexerPlan(
        plans=plans,
        flags=flags,
        newline_kinds=frozenset(t.name for t in order if _may_hold_newline(t.pattern.to_regexp())),
        ignored=frozenset(ignore),
    )


def _state_plan(names: frozenset[str], terminals: list[TerminalDef], flags: int) -> StatePlan:
    """lark's BasicLexer over `terminals` (sorted): its alternation, and its `unless`."""
    strings = [t for t in terminals if isinstance(t.pattern, PatternStr)]
    keywords: dict[str, dict[str, str]] = {}
    folded = set()  # keywords that are no alternative of their own
    for regex in terminals:
        if not isinstance(regex.pattern, PatternRE):
            continue
        compiled = re.compile(regex.pattern.to_regexp(), flags)
        for string in strings:
            text = string.pattern.value
            match = compiled.match(text)
            if string.priority == regex.priority and match and match.group(0) == text:
                keywords.setdefault(regex.name, {})[text] = string.name
                if frozenset(string.pattern.flags) <= frozenset(regex.pattern.flags):
                    folded.add(string.name)
    alternatives = [t for t in terminals if t.name not in folded]
    pattern = "|".join(f"(?P<{t.name}>{t.pattern.to_regexp()})" for t in alternatives)
    return StatePlan(names, pattern, keywords, precompiled(pattern, flags))


def precompiled(pattern: str, flags: int) -> RegexCode | None:
    """What `re.compile(pattern, flags)` hands the regex engine, to make the same regex again
    without parsing the pattern (`compiled`). None where the interpreter's `re` is not
    CPython's or the code does not make the very same regex (compared as `re` compares them:
    flags, pattern and code)."""
    try:
        from array import array

        parser = importlib.import_module("re._parser")
        compiler = importlib.import_module("re._compiler")
        engine = importlib.import_module("_sre")
        parsed = parser.parse(pattern, flags)
        words = array("I", compiler._code(parsed, flags))
        if words.itemsize != engine.CODESIZE:
            return None
        names = dict(parsed.state.groupdict)
        by_index: list[str | None] = [None] * parsed.state.groups
        for name, index in names.items():
            by_index[index] = name
        code = (flags | parsed.state.flags, words.tobytes(), parsed.state.groups - 1, names,
                tuple(by_index))  # fmt: skip
        return code if compiled(pattern, flags, code) == re.compile(pattern, flags) else None
    except Exception:  # any change of these internals: compile as usual
        return None


def compiled(pattern: str, flags: int, code: RegexCode | None) -> re.Pattern[str]:
    """`re.compile(pattern, flags)`, from `code` (`precompiled`) where given and accepted."""
    if code is not None:
        try:
            engine = importlib.import_module("_sre")
            all_flags, words, groups, names, by_index = code
            code_words = memoryview(words).cast("I").tolist()  # as `precompiled` stored them
            made: re.Pattern[str] = engine.compile(
                pattern, all_flags, code_words, groups, dict(names), by_index
            )
            return made
        except Exception:  # an interpreter whose engine takes other code
            pass
    return re.compile(pattern, flags)


class PlannedRegexes:
    """The `re` module as lark's own lexers use it (`compile`, `match`, `error`), making each
    state's regex from its stored code: lark's contextual lexer, made with it, compiles only
    its keyword regexes and the single terminals it tests keywords with."""

    error = re.error

    def __init__(self, lexer_plan: LexerPlan) -> None:
        self._code = {(p.pattern, lexer_plan.flags): p.code for p in lexer_plan.plans}
        self._made: dict[tuple[str, int], re.Pattern[str]] = {}

    def compile(self, pattern: str, flags: int = 0) -> re.Pattern[str]:
        if (pattern, flags) not in self._made:
            code = self._code.get((pattern, flags))
            self._made[pattern, flags] = compiled(pattern, flags, code)
        return self._made[pattern, flags]

    def match(self, pattern: str, string: str, flags: int = 0) -> re.Match[str] | None:
        return re.match(pattern, string, flags)


class PlannedLexer(Lexer):
    """lark's contextual lexer for the states of `lexer_plan` (see the module docstring).

    `conf` is lark's lexer configuration, from which lark's own lexer of a state is built
    where no alternative matches, to raise lark's error. `regexes` (pattern -> compiled
    `match`) may be shared by lexers of one plan.
    """

    token_class: Any = Token
    basic_lexer_class: Any = BasicLexer

    def __init__(self, conf: Any, lexer_plan: LexerPlan, regexes: dict[str, Any]) -> None:
        self.conf = conf
        self.lexer_plan = lexer_plan
        self._regexes = regexes
        # By state: its regex's `match` and its keywords, once the state has lexed.
        self._states: list[tuple[Any, Mapping[str, Mapping[str, str]]] | None]
        self._states = [None] * len(lexer_plan.plans)
        self._lark_lexers: dict[frozenset[str] | None, Any] = {}
        self._newline_kinds, self._ignored = lexer_plan.newline_kinds, lexer_plan.ignored
        self._token = self.token_class

    def prepare(self) -> None:
        """Compiles every state's regex now (what lexing does state by state)."""
        for state in range(len(self._states)):
            self._ready(state)

    def lex(self, lexer_state: Any, parser_state: Any) -> Iterator[Token]:
        """lark's interface: the tokens, each lexed in the parser's state at that point."""
        try:
            while True:
                yield self.next_token(lexer_state, parser_state)
        except EOFError:
            return

    def next_token(self, lexer_state: Any, parser_state: Any) -> Any:
        """The next token from `lexer_state` on, in the parser's state, as lark's
        BasicLexer.next_token gives it, and the line counter where it leaves it; EOFError at
        the end. (It runs per token: everything is inlined.)"""
        text = lexer_state.text
        if type(text) is str:  # lark_cython's state holds the text, lark's a TextSlice
            end = len(text)
        else:
            text, end = text.text, text.end
        state = parser_state.position
        match, keywords = self._states[state] or self._ready(state)
        newline_kinds, ignored = self._newline_kinds, self._ignored
        counter = lexer_state.line_ctr
        pos, line, line_start = counter.char_pos, counter.line, counter.line_start_pos
        while pos < end:
            m = match(text, pos, end)
            if m is None:
                counter.char_pos, counter.line, counter.line_start_pos = pos, line, line_start
                counter.column = pos - line_start + 1
                return self._lark_error(lexer_state, parser_state)
            kind = m.lastgroup
            value = m.group()
            start, start_line, start_column = pos, line, pos - line_start + 1
            pos = m.end()
            if kind in newline_kinds and "\n" in value:
                line += value.count("\n")
                line_start = start + value.rindex("\n") + 1
            if kind in ignored:
                continue
            if kind in keywords:
                kind = keywords[kind].get(value, kind)
            column = pos - line_start + 1
            token = self._token(kind, value, start, start_line, start_column, line, column, pos)
            counter.char_pos, counter.line, counter.line_start_pos = pos, line, line_start
            counter.column = column
            lexer_state.last_token = token
            return token
        counter.char_pos, counter.line, counter.line_start_pos = pos, line, line_start
        counter.column = pos - line_start + 1
        raise EOFError(self)

    def _ready(self, state: int) -> tuple[Any, Mapping[str, Mapping[str, str]]]:
        """The state's regex (compiled now if no state of its plan has lexed) and keywords."""
        state_plan = self.lexer_plan.plans[state]
        pattern = state_plan.pattern
        if pattern not in self._regexes:
            made = compiled(pattern, self.lexer_plan.flags, state_plan.code)
            self._regexes[pattern] = made.match
        ready = self._states[state] = (self._regexes[pattern], state_plan.keywords)
        return ready

    def _lark_error(self, lexer_state: Any, parser_state: Any) -> Any:
        """No alternative matches: lark's lexer for the state raises lark's error, turned
        into an unexpected token where lark's contextual lexer turns it (a terminal this state
        does not accept)."""
        names = self.lexer_plan.plans[parser_state.position].names
        try:
            return self._lark_lexer(names).next_token(lexer_state, parser_state)
        except UnexpectedCharacters as error:
            last_token = lexer_state.last_token  # the try with every terminal changes it
            try:
                token = self._lark_lexer(None).next_token(lexer_state, parser_state)
            except UnexpectedCharacters:
                raise error from None
            raise UnexpectedToken(  # type: ignore[no-untyped-call]
                token,
                error.allowed,
                state=parser_state,
                token_history=[last_token],
                terminals_by_name=self.conf.terminals_by_name,
            ) from None

    def _lark_lexer(self, names: frozenset[str] | None) -> Any:
        """lark's BasicLexer over `names` (None: every terminal), as its contextual lexer
        makes them."""
        if names not in self._lark_lexers:
            conf = copy(self.conf)
            conf.skip_validation = True
            if names is not None:
                conf.terminals = [t for t in self.conf.terminals if t.name in names]
            self._lark_lexers[names] = self.basic_lexer_class(conf)
        return self._lark_lexers[names]


def compiled_lexer_class(cython: Any) -> type[PlannedLexer]:
    """`PlannedLexer` for lark_cython's parser (module `cython`): its lexer base class, its
    tokens and its lexer state (lark_cython's parser calls `next_token` per token)."""

    class CompiledPlannedLexer(PlannedLexer, cython.Lexer):  # type: ignore[misc]
        token_class = cython.Token
        basic_lexer_class = cython.BasicLexer

        def make_lexer_state(self, text: str) -> Any:
            return cython.LexerState(text, cython.LineCounter("\n"))

    return CompiledPlannedLexer


__all__ = [
    "LexerPlan",
    "PlannedLexer",
    "PlannedRegexes",
    "StatePlan",
    "compiled",
    "compiled_lexer_class",
    "lark_order",
    "plan",
    "precompiled",
]
