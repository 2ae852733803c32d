"""Record classes benchmark: what it costs to create the syntax tree's kind of classes, and
to make and compare their instances, per way of writing them.

`fxcompat.records.record` was chosen by this table. Each option defines CLASSES classes shaped
like `fxcompat.ast`'s nodes (two to five fields, a keyword-only `span` left out of equality,
frozen, slotted), in a fresh interpreter as a command would, with `.pyc` files present:

- `dataclasses.dataclass(frozen=True, slots=True)`, what fxcompat used;
- `fxcompat.records.record`, its methods' code read from the cache beside the `.pyc` files;
- hand-written classes with `__slots__`, `__init__`, `__eq__`, `__hash__` and `__repr__` in
  the module's source (compiled once into its `.pyc`, like any module);
- lazy dataclasses: `dataclass` applied on first instantiation (no slots possible then);
- `attrs.frozen` and `msgspec.Struct(frozen=True)` where installed (`make bench` installs them
  with the bench extras). msgspec has no per-field `compare=False`, so its span is compared:
  it would change what equal nodes are.

Figures: class creation (ms for all, median of ROUNDS fresh processes), then per instance:
making one with keywords, and comparing two equal ones (ns, in process).
"""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
import tempfile
import textwrap
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from bench.report_sections import write_section  # noqa: E402

CLASSES = 60
ROUNDS = 7
ENV = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}


def _fields(index: int) -> list[str]:
    return [f"f{index}_{k}" for k in range(2 + index % 4)]


def _declared(decorator: str, span: str, bases: str = "") -> str:
    out = []
    for index in range(CLASSES):
        body = "".join(f"    {name}: object\n" for name in _fields(index))
        out.append(f"{decorator}\nclass Node{index}{bases}:\n{body}    span: object = {span}\n")
    return "\n".join(out)


def _hand_written() -> str:
    out = []
    for index in range(CLASSES):
        names = _fields(index)
        params = ", ".join(names)
        sets = "".join(f"        object.__setattr__(self, {n!r}, {n})\n" for n in names)
        mine = ", ".join(f"self.{n}" for n in names)
        theirs = ", ".join(f"other.{n}" for n in names)
        shown = ", ".join(f"{n}={{self.{n}!r}}" for n in names)
        out.append(
            f"class Node{index}:\n"
            f"    __slots__ = ({', '.join(repr(n) for n in [*names, 'span'])},)\n"
            f"    def __init__(self, {params}, *, span=None):\n{sets}"
            "        object.__setattr__(self, 'span', span)\n"
            "    def __eq__(self, other):\n"
            "        if other.__class__ is self.__class__:\n"
            f"            return ({mine},) == ({theirs},)\n"
            "        return NotImplemented\n"
            f"    def __hash__(self):\n        return hash(({mine},))\n"
            f"    def __repr__(self):\n        return f'Node{index}({shown})'\n"
            "    def __setattr__(self, name, value):\n"
            "        raise AttributeError(name)\n"
        )
    return "\n".join(out)


_LAZY = '''
import dataclasses

def lazy(cls):
    """dataclass(frozen=True) applied when the class is first instantiated."""
    def first(self, *args, **kwargs):
        del cls.__init__
        dataclasses.dataclass(frozen=True)(cls)
        cls.__init__(self, *args, **kwargs)
    cls.__init__ = first
    return cls
'''

OPTIONS = {
    "dataclasses.dataclass": (
        "from dataclasses import dataclass, field\n",
        "@dataclass(frozen=True, slots=True)",
        "field(default=None, kw_only=True, compare=False)",
    ),
    "fxcompat.records.record": (
        "from dataclasses import field\nfrom fxcompat.records import record\n",
        "@record(frozen=True, slots=True)",
        "field(default=None, kw_only=True, compare=False)",
    ),
    "lazy dataclass": (_LAZY + "from dataclasses import field\n", "@lazy", "None"),
    "attrs.frozen": (
        "import attrs\n",
        "@attrs.frozen(slots=True)",
        "attrs.field(default=None, kw_only=True, eq=False)",
    ),
    "msgspec.Struct": ("import msgspec\n", "", "None"),
}


def module_text(option: str) -> str:
    if option == "hand-written":
        return _hand_written()
    _, decorator, span = OPTIONS[option]
    if option == "msgspec.Struct":
        return _declared("", span, "(msgspec.Struct, frozen=True)")
    return _declared(decorator, span)


def _library(option: str) -> str:
    """The option's imports (and the lazy decorator), as a module of their own."""
    return "" if option == "hand-written" else OPTIONS[option][0]


def _measure_script(module: str) -> str:
    return textwrap.dedent(f"""
        import sys, time, timeit
        sys.path.insert(0, {str(ROOT)!r})
        import {module}_lib  # the library itself, imported by the program anyway
        start = time.perf_counter()
        import {module} as m
        made = time.perf_counter() - start
        for index in range({CLASSES}):  # one instance of each: a lazy option pays here
            cls = getattr(m, f"Node{{index}}")
            cls(*range(len(cls.__match_args__)) if hasattr(cls, "__match_args__") else
                range(2 + index % 4))
        used = time.perf_counter() - start
        cls = m.Node3  # five fields and the span
        args = dict.fromkeys(["f3_0", "f3_1", "f3_2", "f3_3", "f3_4"], 1)
        new = min(timeit.repeat(lambda: cls(**args), number=20000, repeat=5)) / 20000
        a, b = cls(**args), cls(**args)
        equal = min(timeit.repeat(lambda: a == b, number=20000, repeat=5)) / 20000
        print(made, used, new, equal)
    """)


def available(option: str) -> bool:
    package = {"attrs.frozen": "attrs", "msgspec.Struct": "msgspec"}.get(option)
    if package is None:
        return True
    try:
        __import__(package)
    except ImportError:
        return False
    return True


def measure(option: str, folder: Path) -> tuple[float, float, float, float]:
    name = "records_" + "".join(c if c.isalnum() else "_" for c in option)
    text = module_text(option)
    (folder / f"{name}.py").write_text(f"from {name}_lib import *\n" + text, encoding="utf-8")
    (folder / f"{name}_lib.py").write_text(_library(option), encoding="utf-8")
    script = _measure_script(name)
    command = [sys.executable, "-c", script]
    subprocess.run(command, cwd=folder, env=ENV, check=True, capture_output=True)  # .pyc, cache
    runs = []
    for _ in range(ROUNDS):
        done = subprocess.run(
            command, cwd=folder, env=ENV, check=True, capture_output=True, text=True
        )
        runs.append(tuple(float(x) for x in done.stdout.split()))
    return tuple(statistics.median(r[i] for r in runs) for i in range(4))  # type: ignore[return-value]


def main() -> None:
    lines = [
        "# Record classes: creating the syntax tree's kind of classes",
        "",
        f"{CLASSES} frozen, slotted classes of 2-5 fields and a span; creation in a fresh "
        f"process (median of {ROUNDS}), per-instance costs in process.",
        "",
        "| option | create all, ms | create and use each once, ms | make one, ns | "
        "compare two, ns |",
        "|---|---:|---:|---:|---:|",
    ]
    with tempfile.TemporaryDirectory() as temporary:
        folder = Path(temporary)
        for option in [*OPTIONS, "hand-written"]:
            if not available(option):
                lines.append(f"| {option} | not installed | | | |")
                continue
            made, used, new, equal = measure(option, folder)
            lines.append(
                f"| {option} | {made * 1000:.1f} | {used * 1000:.1f} | {new * 1e9:.0f} | "
                f"{equal * 1e9:.0f} |"
            )
    text = "\n".join(lines) + "\n"
    print(text, end="")
    write_section("bench/records.py", text)


if __name__ == "__main__":
    main()
