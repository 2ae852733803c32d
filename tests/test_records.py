"""`fxcompat.records.record` makes the classes `dataclasses.dataclass` makes, and its code
cache is only ever a speed-up: a missing, damaged or unwritable cache changes nothing."""

from __future__ import annotations

import copy
import dataclasses
import os
import pickle
import subprocess
import sys
from dataclasses import field
from pathlib import Path
from typing import Any, ClassVar

import pytest

from fxcompat import records
from fxcompat.records import record

ROOT = Path(__file__).resolve().parent.parent


def _twins(options: dict[str, Any]) -> tuple[type, type]:
    """One class body decorated both ways."""

    def body() -> dict[str, Any]:
        return {
            "__annotations__": {
                "op": "str",
                "left": "object",
                "right": "object",
                "tags": "tuple[str, ...]",
                "notes": "list[str]",
                "span": "int",
                "LIMIT": "ClassVar[int]",
            },
            "right": None,
            "tags": (),
            "notes": field(default_factory=list, compare=False),
            "span": field(default=0, kw_only=True, compare=False, repr=False),
            "LIMIT": 3,
            "__module__": __name__,
        }

    ours = record(**options)(type("Node", (), body()))
    theirs = dataclasses.dataclass(**options)(type("Node", (), body()))
    return ours, theirs


OPTIONS = [
    {},
    {"frozen": True},
    {"frozen": True, "slots": True},
    {"slots": True},
    {"eq": False},
    {"frozen": True, "slots": True, "eq": False},
]


@pytest.mark.parametrize("options", OPTIONS, ids=lambda o: ",".join(o) or "plain")
def test_records_behave_as_dataclasses(options: dict[str, Any]) -> None:
    ours, theirs = _twins(options)
    for cls in (ours, theirs):
        assert dataclasses.is_dataclass(cls)
        assert [f.name for f in dataclasses.fields(cls)] == [
            "op",
            "left",
            "right",
            "tags",
            "notes",
            "span",
        ]
        assert cls.LIMIT == 3
    a, b = ours("+", 1, 2, span=7), theirs("+", 1, 2, span=7)
    assert repr(a) == repr(b)
    assert dataclasses.asdict(a) == dataclasses.asdict(b)
    assert ours.__match_args__ == theirs.__match_args__
    assert (a == ours("+", 1, 2, span=9)) == (b == theirs("+", 1, 2, span=9))
    assert (a == ours("-", 1, 2)) == (b == theirs("-", 1, 2))
    assert (ours.__hash__ is None) == (theirs.__hash__ is None)
    if ours.__hash__ is not None and options.get("eq", True):
        assert hash(a) == hash(ours("+", 1, 2, span=9))
    assert hasattr(a, "__dict__") == hasattr(b, "__dict__")
    changed = dataclasses.replace(a, op="-")
    assert (changed.op, changed.left, changed.span) == ("-", 1, 7)
    assert a.notes is not ours("+", 1).notes  # a fresh list each
    with pytest.raises(TypeError):
        ours("+")  # as the dataclass: `left` has no default


@pytest.mark.parametrize("options", OPTIONS, ids=lambda o: ",".join(o) or "plain")
def test_records_freeze_pickle_and_copy_as_dataclasses(options: dict[str, Any]) -> None:
    ours, _ = _twins(options)
    a = ours("+", 1, (2, 3), span=4)
    if options.get("frozen"):
        with pytest.raises(dataclasses.FrozenInstanceError, match="cannot assign to field 'op'"):
            a.op = "-"
        with pytest.raises(dataclasses.FrozenInstanceError):
            del a.left
    else:
        a.op = "-"
        assert a.op == "-"
    globals()["Node"] = ours  # pickle finds classes by module and name
    try:
        again = pickle.loads(pickle.dumps(a))
    finally:
        del globals()["Node"]
    assert dataclasses.astuple(again) == dataclasses.astuple(a)
    assert dataclasses.astuple(copy.deepcopy(a)) == dataclasses.astuple(a)


def test_post_init_and_init_false_fields() -> None:
    @record(slots=True)
    class Counter:
        start: int
        seen: list[int] = field(init=False, default_factory=list)
        limit: int = field(init=False, default=10)

        def __post_init__(self) -> None:
            self.seen.append(self.start)

    counter = Counter(5)
    assert (counter.seen, counter.limit) == ([5], 10)
    assert "seen" not in Counter.__match_args__


def test_refuses_what_it_does_not_support() -> None:
    with pytest.raises(TypeError, match="non-default argument"):

        @record
        class Bad:
            a: int = 1
            b: int

    with pytest.raises(ValueError, match="mutable default"):

        @record
        class Mutable:
            a: list[int] = []  # noqa: RUF012

    @record
    class Base:
        a: int

    with pytest.raises(TypeError, match="cannot inherit"):

        @record
        class Derived(Base):
            b: int


def test_a_class_var_is_not_a_field() -> None:
    @record(frozen=True, slots=True)
    class Holder:
        value: int
        DEFAULT: ClassVar[int] = 4

    assert [f.name for f in dataclasses.fields(Holder)] == ["value"]
    assert Holder.DEFAULT == 4


def _fresh(env: dict[str, str], cache_dir: Path) -> str:
    """In a fresh interpreter with the cache under `cache_dir`: how many class shapes it had to
    compile while importing the translate path."""
    script = (
        "import fxcompat.records as r, fxcompat.compiler, fxcompat.glsl;"
        "print(sum(1 for _ in r._CACHE.codes) if r._CACHE else 0, r._CACHE.added)"
    )
    done = subprocess.run(
        [sys.executable, "-c", script],
        cwd=ROOT,
        env={**env, "PYTHONPYCACHEPREFIX": str(cache_dir)},
        capture_output=True,
        text=True,
        check=True,
    )
    return done.stdout.strip()


def test_the_cache_is_written_once_and_then_only_read(tmp_path: Path) -> None:
    env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
    first = _fresh(env, tmp_path)
    assert first.endswith("True")  # compiled and wrote the cache
    (written,) = list(tmp_path.rglob("records.*.methods"))
    assert _fresh(env, tmp_path).endswith("False")  # compiled nothing
    written.write_bytes(written.read_bytes()[:100])  # damaged: ignored, written anew
    assert _fresh(env, tmp_path).endswith("True")
    assert _fresh(env, tmp_path).endswith("False")
    no_bytecode = {**env, "PYTHONDONTWRITEBYTECODE": "1"}
    written.unlink()
    assert _fresh(no_bytecode, tmp_path).endswith("True")
    assert not written.exists()  # as Python writes no .pyc, no cache either


def test_the_cache_key_is_the_class_shape_not_its_defaults() -> None:
    @record(frozen=True)
    class One:
        a: int = 1

    @record(frozen=True)
    class Two:
        a: int = 2

    assert (One(), Two()) == (One(1), Two(2))
    assert One.__init__.__code__ is Two.__init__.__code__  # one compiled text for the shape
    assert records._CACHE is not None
