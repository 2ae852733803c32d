"""The parser made from stored tables (`tables`, `lexer`, `usercache`, `lalr.open_grammar`):
the very parser lark makes from the grammar, token for token, tree for tree, error for error."""

from __future__ import annotations

import importlib
import os
import pickle
import re
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest
from lark import Lark
from lark.exceptions import UnexpectedInput
from lark.parser_frontends import create_contextual_lexer

from fxcompat import lalr, lexer, tables, usercache
from fxcompat.astbuild import ToAst
from fxcompat.diagnostics import FxError
from fxcompat.lalr import BuildingLark, make_ready, open_grammar
from fxcompat.preprocess import preprocess
from tests.corpus_layout import CORPUS, ROOT, area_of

CASES = sorted([*CORPUS.rglob("*.fx"), *(ROOT / "effects").glob("*.fx")])


def texts() -> dict[str, str]:
    """Every corpus effect and lecture effect, preprocessed (those that preprocess)."""
    found = {}
    for path in CASES:
        try:
            found[str(path)] = preprocess(path, include_dirs=[area_of(path)]).text
        except FxError:
            continue
    return found


def broken(text: str) -> list[str]:
    """`text` with a mistake in the middle: a stray character, one no rule takes there, a
    keyword out of place; and cut short."""
    half = len(text) // 2
    return [text[:half] + bad + text[half:] for bad in ("@", "?", " struct ", "}")] + [text[:half]]


def lark_made(cls: type[Lark], compiled: bool, **options: Any) -> Any:
    """The parser as lark makes it itself from the grammar (from its own cache)."""
    plugins = lalr._LARK_CYTHON.plugins if compiled and lalr._LARK_CYTHON else {}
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


def building(made_by_lark: bool, compiled: bool) -> BuildingLark:
    builder = ToAst()
    make = lark_made if made_by_lark else open_grammar
    parser = make(BuildingLark, compiled, transformer=builder)
    parser.builder = builder
    return parser  # type: ignore[no-any-return]


def outcome(parser: BuildingLark, text: str) -> Any:
    """The module with every node's span, or the diagnostics, of one text."""
    from fxcompat import ast
    from fxcompat.source import SourceFile

    parsing = importlib.import_module("fxcompat.parse")
    try:
        built = parsing._parse_with(parser, preprocess(SourceFile("t.fx", text)))
    except FxError as exc:
        return str(exc)
    return built, [(type(n).__name__, n.span) for n in ast.walk(built)]


def error_of(parser: Lark, text: str) -> Any:
    """What lark raises for `text`, in every detail a syntax error's message uses."""
    try:
        parser.parse(text)
    except UnexpectedInput as exc:
        token = getattr(exc, "token", None)
        token_fields = None if token is None else (token.type, str(token), token.start_pos)
        expected = getattr(exc, "expected", None) or getattr(exc, "allowed", None)
        accepts = getattr(exc, "accepts", None)
        return (
            type(exc).__name__,
            str(exc),
            exc.line,
            exc.column,
            token_fields,
            sorted(expected or ()),
            sorted(accepts or ()),
        )
    return None


@pytest.mark.parametrize("compiled", [True, False], ids=["lark_cython", "pure"])
def test_the_parser_builds_what_the_parser_lark_makes_builds(compiled: bool) -> None:
    if compiled and lalr._LARK_CYTHON is None:
        pytest.skip("lark_cython is not installed")
    ours, larks = building(False, compiled), building(True, compiled)
    cases = texts()
    assert len(cases) > 250
    for name, text in list(cases.items())[:: 1 if compiled else 3]:  # pure lark: slower
        assert outcome(ours, text) == outcome(larks, text), name


def test_syntax_errors_are_those_of_the_parser_lark_makes() -> None:
    ours, larks = lalr.trial_parser(), lark_made(lalr._Recognizer, False)
    kinds = set()
    for name, text in list(texts().items())[::4]:
        for wrong in broken(text):
            error = error_of(ours, wrong)
            assert error == error_of(larks, wrong), name
            if error is not None:
                at_end = error[4] is not None and error[4][0] == "$END"
                kinds.add("end of file" if at_end else error[0])
    assert {"UnexpectedCharacters", "UnexpectedToken", "end of file"} <= kinds


def recorded_tokens(parser: Lark, text: str) -> list[Any]:
    """Every token the parser's lexer gives for `text` (with its place), and how it ended."""
    tokens: list[Any] = []
    inner = parser.parser.lexer

    class Recording:
        def lex(self, lexer_state: Any, parser_state: Any) -> Any:
            for t in inner.lex(lexer_state, parser_state):
                where = (t.start_pos, t.line, t.column, t.end_line, t.end_column, t.end_pos)
                tokens.append((t.type, str(t), where))
                yield t

    parser.parser.lexer = Recording()
    try:
        tokens.append(error_of(parser, text))
    finally:
        parser.parser.lexer = inner
    return tokens


def test_each_token_is_the_one_larks_contextual_lexer_gives() -> None:
    planned = open_grammar(lalr._Recognizer, False)
    larks = open_grammar(lalr._Recognizer, False)
    frontend = larks.parser
    frontend.lexer = create_contextual_lexer(
        frontend.lexer_conf, frontend.parser, None, frontend.options
    )
    for index, (name, text) in enumerate(texts().items()):
        for variant in (text, *(broken(text)[:2] if index % 3 == 0 else ())):
            assert recorded_tokens(planned, variant) == recorded_tokens(larks, variant), name


def test_the_lexer_without_stored_regex_code_gives_the_same_tokens() -> None:
    # Where the interpreter takes no stored code (another `re`), each regex is compiled.
    stored = open_grammar(lalr._Recognizer, False)
    bare = open_grammar(lalr._Recognizer, False)
    plan = bare.parser.lexer.lexer_plan
    uncoded = plan._replace(plans=[p._replace(code=None) for p in plan.plans])
    bare.parser.lexer = lexer.PlannedLexer(bare.lexer_conf, uncoded, {})
    for name, text in list(texts().items())[::10]:
        assert recorded_tokens(bare, text) == recorded_tokens(stored, text), name


def test_stored_regex_code_makes_the_regex_re_compiles() -> None:
    plan = tables.tables().lexer
    for state_plan in {id(p): p for p in plan.plans}.values():
        assert state_plan.code is not None  # CPython: every state's regex is stored
        made = lexer.compiled(state_plan.pattern, plan.flags, state_plan.code)
        assert made == re.compile(state_plan.pattern, plan.flags)
    pattern, code = plan.plans[0].pattern, plan.plans[0].code
    assert code is not None
    broken_code = (code[0], b"\xff" * 16, *code[2:])
    assert lexer.compiled(pattern, plan.flags, broken_code) == re.compile(pattern, plan.flags)


def test_each_state_regex_is_the_one_lark_compiles() -> None:
    parser = open_grammar(Lark, False)
    frontend = parser.parser
    larks = create_contextual_lexer(frontend.lexer_conf, frontend.parser, None, frontend.options)
    plans = frontend.lexer.lexer_plan.plans
    for state, state_lexer in larks.lexers.items():
        assert [mre.pattern for mre in state_lexer.scanner._mres] == [plans[state].pattern]


def test_the_tables_come_back_from_the_cache_folder_as_they_were_stored(tmp_path: Path) -> None:
    made = tables._made()  # lark numbers the states afresh in each analysis: these are one
    usercache.store("parser", "digest", made, tmp_path)
    stored = usercache.load("parser", "digest", tmp_path)
    assert isinstance(stored, tables.Tables)
    for field in ("ignore", "symbols", "rules", "kept", "actions", "rows", "lexer"):
        assert getattr(stored, field) == getattr(made, field), field
    assert (stored.start_states, stored.end_states) == (made.start_states, made.end_states)
    assert [(t.name, t.pattern, t.priority) for t in stored.terminals] == [
        (t.name, t.pattern, t.priority) for t in made.terminals
    ]


def test_a_row_unread_reads_as_the_actions_it_stands_for() -> None:
    made = tables.tables()
    actions = [("shift" if shift else "reduce", arg) for shift, arg in made.actions]
    symbols, chosen = made.rows[0]
    expected = {s: actions[c] for s, c in zip(symbols, chosen, strict=True)}
    reads = [
        lambda r: dict(r.items()),
        lambda r: set(r.keys()),
        lambda r: list(r.values()),
        len,
        bool,
        lambda r: symbols[0] in r,
        lambda r: r.get(symbols[0]),
        lambda r: r == expected,
        sorted,
        lambda r: r[symbols[-1]],
        lambda r: dict(r),
        lambda r: r.copy(),
    ]
    for read in reads:
        assert read(tables._Row.unread(made.rows[0], actions)) == read(expected)
    with pytest.raises(KeyError):
        tables._Row.unread(made.rows[0], actions)["NO_SUCH_SYMBOL"]


# ---- the cache folder ------------------------------------------------------------------------


def test_an_entry_stored_is_loaded_by_its_digest_only(tmp_path: Path) -> None:
    usercache.store("thing", "d1", {"a": [1, 2]}, tmp_path / "cache")
    assert usercache.load("thing", "d1", tmp_path / "cache") == {"a": [1, 2]}
    assert usercache.load("thing", "d2", tmp_path / "cache") is None
    assert usercache.load("other", "d1", tmp_path / "cache") is None


def test_storing_an_entry_keeps_the_newest_of_its_name(tmp_path: Path) -> None:
    where = tmp_path / "cache"
    usercache.store("other", "x", 0, where)
    for n in range(usercache.KEPT + 2):
        usercache.store("thing", f"d{n}", n, where)
        os.utime(where / f"thing-d{n}.pickle", (n, n))  # written in this order
    kept = sorted(p.name for p in where.glob("thing-*.pickle"))
    assert kept == sorted(f"thing-d{n}.pickle" for n in range(2, usercache.KEPT + 2))
    assert usercache.load("other", "x", where) == 0


@pytest.mark.skipif(not hasattr(os, "getuid"), reason="no file owners here")
def test_an_entry_others_could_have_written_is_not_loaded(tmp_path: Path) -> None:
    where = tmp_path / "cache"
    usercache.store("thing", "d", 1, where)
    entry = where / "thing-d.pickle"
    entry.chmod(0o666)
    assert usercache.load("thing", "d", where) is None
    entry.chmod(0o600)
    where.chmod(0o777)
    assert usercache.load("thing", "d", where) is None
    where.chmod(0o700)
    assert usercache.load("thing", "d", where) == 1


def test_a_link_or_a_broken_entry_is_as_if_there_were_none(tmp_path: Path) -> None:
    where = tmp_path / "cache"
    usercache.store("thing", "d", 1, where)
    elsewhere = tmp_path / "planted.pickle"
    elsewhere.write_bytes(pickle.dumps(2))
    elsewhere.chmod(0o600)
    (where / "link-d.pickle").symlink_to(elsewhere)
    assert usercache.load("link", "d", where) is None
    (where / "bad-d.pickle").write_bytes(b"not a pickle")
    (where / "bad-d.pickle").chmod(0o600)
    assert usercache.load("bad", "d", where) is None


def test_a_cache_folder_that_cannot_be_made_stores_nothing_and_raises_nothing(
    tmp_path: Path,
) -> None:
    blocked = tmp_path / "a-file"
    blocked.write_text("")
    usercache.store("thing", "d", 1, blocked / "cache")
    assert usercache.load("thing", "d", blocked / "cache") is None


def test_without_a_home_there_is_no_cache_folder(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("XDG_CACHE_HOME", "relative/cache")  # not a place to use: ignored
    monkeypatch.setenv("HOME", "/home/someone")
    assert usercache.folder() == os.path.join("/home/someone", ".cache", "fxcompat")
    monkeypatch.setenv("XDG_CACHE_HOME", "/elsewhere")
    assert usercache.folder() == os.path.join("/elsewhere", "fxcompat")
    monkeypatch.delenv("XDG_CACHE_HOME")
    monkeypatch.setattr(os.path, "expanduser", lambda path: path)  # no home to expand to
    assert usercache.folder() is None
    usercache.store("thing", "d", 1)  # nothing is written into the current folder
    assert usercache.load("thing", "d") is None


def test_the_parser_is_made_without_a_usable_cache_folder(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    blocked = tmp_path / "a-file"
    blocked.write_text("")
    monkeypatch.setattr(usercache, "folder", lambda: str(blocked / "fxcompat"))
    made = tables.tables.__wrapped__()
    assert made.rows == tables.tables().rows


# ---- readiness ---------------------------------------------------------------------------------


@pytest.mark.parametrize("compiled", [True, False], ids=["lark_cython", "pure"])
def test_a_parser_made_ready_builds_what_it_built(compiled: bool) -> None:
    if compiled and lalr._LARK_CYTHON is None:
        pytest.skip("lark_cython is not installed")
    ready, lazy = building(False, compiled), building(False, compiled)
    make_ready(ready)
    if compiled:  # lark_cython's own lexer, every state's regex compiled
        assert type(ready.parser.lexer).__name__ == "ContextualLexer"
    else:
        assert all(ready.parser.lexer._states)
    for name, text in list(texts().items())[::8]:
        for variant in (text, broken(text)[0]):
            assert outcome(ready, variant) == outcome(lazy, variant), name


def test_warm_readies_the_parsers_parse_uses() -> None:
    script = (
        "import sys, fxcompat.parse\n"
        "parsing = sys.modules['fxcompat.parse']\n"
        "parsing.warm()\n"
        "print(type(parsing._parser().parser.lexer).__name__, all(\n"
        "    parsing.trial_parser().parser.lexer._states))\n"
    )
    done = subprocess.run(
        [sys.executable, "-c", script],
        env={**os.environ, "PYTHONPATH": str(ROOT)},
        capture_output=True,
        text=True,
        check=True,
        timeout=120,
    )
    lexer_name = "ContextualLexer" if lalr._LARK_CYTHON else "PlannedLexer"
    assert done.stdout.split() == [lexer_name, "True"]
