"""Mutation fuzzing of the other files a student hands in: scene TOML, `--params` JSON and OBJ
models. Every mutant, drawn small with `fxcompat render`, must end in an image or a located
`FxError` (exit status 0 or 1): never a Python exception (a traceback), never a hang.

Each run counts its cases, the tracebacks and the hangs (a case still running after
`HANG_SECONDS` of wall clock, stopped by SIGALRM), and the process's peak resident memory.
The run maps at most `--memory-gib` of address space (4 by default), so a mutant that would
take the machine's memory is a MemoryError, counted with the tracebacks. `make test` runs a
small fixed-seed slice in a child process (tests/test_input_fuzz.py); `make fuzz` runs more:
`python -m tests.input_fuzzing --seed 1 --count 600`.
"""

from __future__ import annotations

import argparse
import contextlib
import io
import random
import re
import resource
import signal
import tempfile
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from pathlib import Path

from tests.corpus_layout import ROOT

HANG_SECONDS = 20  # far beyond a 32x32 render; only a case that never ends reaches it
SIZE = "32x32"

# Pieces a mutation splices in: what hostile or mistaken files hold.
_HOSTILE_TOML = [
    "9" * 400, "1e39", "-0", "nan", "inf", '"/etc/passwd"', '"../../x"', "[[", "]]", "{", "}",
    "=", '"\\u0000"', "true", "[1, [2, [3]]]", '"sphere"', "0x7fffffffffffffff", "\ufeff",
]  # fmt: skip
_HOSTILE_JSON = [
    "9" * 400, "1e999", "-1e999", "NaN", "null", "[]", "{}", '"x"', "[[[[[[", "]]]]]]", ",",
    ":", "true", '"\\ud800"', "1" * 30,
]  # fmt: skip
_HOSTILE_OBJ = [
    "0", "-1", "99999999", "nan", "inf", "1e39", "v", "vt", "vn", "f", "//", "/", "\n", "#",
    "mtllib x.mtl", "o", "g", "s off", "-0", "9" * 400,
]  # fmt: skip
TOKEN = re.compile(r"\w+|\s+|.", re.S)


@dataclass
class InputFuzzResult:
    cases: int = 0
    drawn: int = 0  # exit status 0: an image was written
    refused: int = 0  # exit status 1: an FxError, reported located
    tracebacks: list[str] = field(default_factory=list)  # a Python exception: a bug
    hangs: list[str] = field(default_factory=list)  # still running after HANG_SECONDS
    unlocated: list[str] = field(default_factory=list)  # a refusal naming no place: a bug
    peak_mib: float = 0.0  # the process's peak resident memory after the run

    def summary(self) -> str:
        return (
            f"{self.cases} cases: {self.drawn} drawn, {self.refused} refused, "
            f"{len(self.tracebacks)} tracebacks, {len(self.hangs)} hangs, "
            f"{len(self.unlocated)} refusals without a place, peak {self.peak_mib:.0f} MiB"
        )


def mutants(text: str, pool: list[str], seed: int, count: int) -> Iterator[str]:
    """`count` copies of `text`, each with 1-3 edits: a token deleted, repeated, swapped with
    its neighbour, replaced by a token of the file or a hostile piece, or the rest cut off."""
    tokens = TOKEN.findall(text)
    rng = random.Random(seed)
    for _ in range(count):
        mutated = list(tokens)
        for _ in range(rng.randint(1, 3)):
            if len(mutated) < 2:
                break
            k = rng.randrange(len(mutated) - 1)
            roll = rng.random()
            if roll < 0.25:
                del mutated[k]
            elif roll < 0.4:
                mutated.insert(k, mutated[k] * rng.choice((1, 2, 50)))
            elif roll < 0.55:
                mutated[k], mutated[k + 1] = mutated[k + 1], mutated[k]
            elif roll < 0.7:
                mutated[k] = rng.choice(tokens)
            elif roll < 0.95:
                mutated[k] = rng.choice(pool)
            else:
                del mutated[k:]
        yield "".join(mutated)


class _Hang(BaseException):
    # Raised by SIGALRM inside a case; a BaseException, so no `except Exception` swallows it.
    pass


def _alarm(signum: int, frame: object) -> None:
    raise _Hang


def _run_case(argv: list[str], label: str, result: InputFuzzResult) -> None:
    """`fxcompat ARGV` in this process: sorted into drawn, refused, traceback or hang."""
    from fxcompat.cli import main

    result.cases += 1
    err = io.StringIO()
    previous = signal.signal(signal.SIGALRM, _alarm)
    signal.alarm(HANG_SECONDS)
    try:
        with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
            status = main(argv)
    except _Hang:
        result.hangs.append(label)
        return
    except SystemExit as exc:  # argparse's usage errors: exit status 2, no traceback
        status = exc.code if isinstance(exc.code, int) else 2
    except Exception as exc:  # the bug this harness exists to find
        result.tracebacks.append(f"{label}: {exc!r}")
        return
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)
    if status == 0:
        result.drawn += 1
    else:
        result.refused += 1
        if status == 1 and not re.search(r"\(\d+,\d+\): error|error [A-Z]\d{4}", err.getvalue()):
            result.unlocated.append(f"{label}: {err.getvalue()[-300:]}")


@dataclass(frozen=True)
class Target:
    # One kind of file: its seed text, the hostile pieces, the file's name and the command
    # line that draws a mutant (given the folder and the mutant's path).
    name: str
    seed_text: Callable[[], str]
    pool: list[str]
    file_name: str
    argv: Callable[[Path, Path], list[str]]


def _scene_text() -> str:
    text = (ROOT / "scenes" / "NormalMap.toml").read_text(encoding="utf-8")
    return text.replace("../effects/", "effects/").replace("../textures/", "textures/")


def _params_text() -> str:
    return (
        '{"AmbientIntensity": 0.2, "LightDirection": [-0.5, -0.6, -0.6], '
        '"World": [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], '
        '"SpecularColor": [1, 0.9, 0.8, 1], "DiffuseIntensity": 0.8}'
    )


def _obj_text() -> str:
    return (
        "# a small quad\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n"
        "vt 0 1\nvt 1 1\nvt 1 0\nvt 0 0\nvn 0 0 1\n"
        "f 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n"
    )


def _render(folder: Path, *extra: str) -> list[str]:
    return ["render", *extra, "--size", SIZE, "-o", str(folder / "out.png")]


TARGETS = {
    "scene": Target(
        "scene", _scene_text, _HOSTILE_TOML, "lab.toml", lambda d, f: _render(d, str(f)),
    ),
    "params": Target(
        "params", _params_text, _HOSTILE_JSON, "params.json",
        lambda d, f: _render(d, str(d / "effects" / "NormalMap.fx"), "--model", "sphere",
                             "--params", str(f)),
    ),
    "obj": Target(
        "obj", _obj_text, _HOSTILE_OBJ, "model.obj",
        lambda d, f: _render(d, str(d / "effects" / "NormalMap.fx"), "--model", str(f)),
    ),
}  # fmt: skip


def fuzz_inputs(kind: str, seed: int, count: int) -> InputFuzzResult:
    """`count` mutants of `kind` ("scene", "params" or "obj"), each drawn in a scratch folder
    holding the shipped examples (so a mutant's relative paths resolve as a lab's would)."""
    from fxcompat.assets import copy_examples

    target = TARGETS[kind]
    result = InputFuzzResult()
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        copy_examples(folder, overwrite=True)
        path = folder / target.file_name
        for index, text in enumerate(mutants(target.seed_text(), target.pool, seed, count)):
            path.write_text(text, encoding="utf-8", errors="surrogatepass")
            _run_case(target.argv(folder, path), f"{kind} #{index} (seed {seed})", result)
    result.peak_mib = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    return result


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--count", type=int, default=600, help="mutants of each kind")
    parser.add_argument("--kind", choices=sorted(TARGETS), action="append")
    parser.add_argument(
        "--memory-gib", type=float, default=4.0, help="address space the run may map (RLIMIT_AS)"
    )
    args = parser.parse_args()
    # A mutant that asks for the moon (a face index of two billion) must fail as a MemoryError
    # here, counted as a traceback, rather than take the machine's memory.
    limit = int(args.memory_gib * (1 << 30))
    resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
    failed = False
    for kind in args.kind or sorted(TARGETS):
        result = fuzz_inputs(kind, args.seed, args.count)
        print(f"{kind}: {result.summary()}")
        for report in result.tracebacks[:5] + result.hangs[:5] + result.unlocated[:5]:
            print("----\n" + report[:2000])
        failed |= bool(result.tracebacks or result.hangs or result.unlocated)
    raise SystemExit(1 if failed else 0)


if __name__ == "__main__":
    main()
