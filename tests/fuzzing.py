"""Token-level mutation fuzzing of effect files: every mutant must either compile to GLSL the
driver accepts or fail with an FxError, never a Python exception.

`make test` runs a small fixed-seed slice (tests/test_fuzz.py); `make fuzz` runs many more:
`python -m tests.fuzzing --seed 1 --count 3000`.
"""

from __future__ import annotations

import argparse
import random
import re
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from fxcompat.compiler import compile_effect
from fxcompat.diagnostics import FxError

ROOT = Path(__file__).resolve().parent.parent
TOKEN = re.compile(r"\w+|[^\w\s]|\s+")


@dataclass
class FuzzResult:
    rejected: int = 0  # mutants that ended in an FxError
    accepted: int = 0  # mutants that compiled, and whose GLSL the driver accepted
    crashes: list[str] = field(default_factory=list)  # Python exceptions: bugs
    driver_rejects: list[str] = field(default_factory=list)  # checked HLSL, bad GLSL: bugs


def mutants(source: str, seed: int, count: int) -> list[str]:
    """`count` copies of `source`, each with 1-3 tokens deleted, inserted or replaced."""
    tokens = TOKEN.findall(source)
    rng = random.Random(seed)
    out = []
    for _ in range(count):
        mutated = list(tokens)
        for _ in range(rng.randint(1, 3)):
            k = rng.randrange(len(mutated))
            roll = rng.random()
            if roll < 0.4:
                del mutated[k]
            elif roll < 0.7:
                mutated.insert(k, rng.choice(tokens))
            else:
                mutated[k] = rng.choice(tokens)
        out.append("".join(mutated))
    return out


def fuzz(source: str, seed: int, count: int, ctx: Any = None) -> FuzzResult:
    result = FuzzResult()
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "mutant.fx"
        for text in mutants(source, seed, count):
            path.write_text(text, encoding="utf-8")
            try:
                compiled = compile_effect(path)
            except FxError:
                result.rejected += 1
                continue
            except Exception as exc:  # a crash is what this harness exists to find
                result.crashes.append(f"{exc!r}\n{text}")
                continue
            if ctx is not None:
                _check_driver(ctx, compiled, text, result)
            result.accepted += 1
    return result


def _check_driver(ctx: Any, compiled: Any, text: str, result: FuzzResult) -> None:
    for p in compiled.translation.passes:
        try:
            ctx.program(vertex_shader=p.vertex, fragment_shader=p.fragment).release()
        except Exception as exc:  # the driver's compile error: our GLSL was wrong
            result.driver_rejects.append(f"{exc}\n{text}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--count", type=int, default=3000)
    parser.add_argument("--effect", type=Path, default=ROOT / "effects" / "NormalMap.fx")
    args = parser.parse_args()
    from fxcompat.runtime import shared_context

    result = fuzz(args.effect.read_text(encoding="utf-8"), args.seed, args.count, shared_context())
    print(
        f"{args.count} mutants: {result.rejected} rejected with FxError, {result.accepted} "
        f"compiled, {len(result.crashes)} crashes, {len(result.driver_rejects)} driver rejects"
    )
    for report in result.crashes[:5] + result.driver_rejects[:5]:
        print("----\n" + report[:2000])
    raise SystemExit(1 if result.crashes or result.driver_rejects else 0)


if __name__ == "__main__":
    main()
