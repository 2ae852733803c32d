"""Preprocessor benchmark: fxcompat's own preprocessor against pcpp (a C99 preprocessor in pure
Python), on the effects the project has.

Inputs, found when it runs: every `.fx` and `.fxh` under `tests/corpus/`, `effects/*.fx`, and
one generated MonoGame-style effect (a header with profile `#if`/`#elif`, `TECHNIQUE` and
`DECLARE_TEXTURE` macros built with `##` and `\\` continuation, and an effect using them 32
times), and six generated inputs near or past the bounds (a macro doubling 13 and 18 times
(8,192 and 262,144 tokens), 10,000
nested `#if 1`, 200 nested macro calls, an argument of 5,000 nested parentheses, a chain of
3,000 macros). Both get the same predefined macros (`FXCOMPAT`, `OPENGL`, `GLSL`, `MGFX`, all 1) and
resolve includes from the including file's directory, then, for a corpus file, from its
category folder (`tests/corpus/<category>`), as the corpus tests do.

For each input it prints the median warm time of each (pcpp's includes building its lexer, as
each run needs a fresh preprocessor), their ratio, whether both give the same token stream
(whitespace and pcpp's line directives ignored) and which one reported an error, with its
first message. Then totals. It writes no files: the generated effect lives in a temporary
directory that is removed afterwards.

Run with:  .venv/bin/pip install -e '.[bench]'  and then  .venv/bin/python bench/preprocess.py
"""

from __future__ import annotations

import argparse
import contextlib
import io
import math
import re
import signal
import statistics
import sys
import tempfile
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from importlib.metadata import version
from pathlib import Path
from types import FrameType
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from fxcompat.diagnostics import FxError  # noqa: E402
from fxcompat.preprocess import PREDEFINED, preprocess  # noqa: E402
from tests.corpus_layout import CORPUS, area_of  # noqa: E402

try:
    import pcpp  # type: ignore[import-untyped,import-not-found,unused-ignore]
except ImportError:
    pcpp = None

REPEATS = 5
TIMEOUT_S = 20  # a run taking longer counts as a hang
# Tokens for comparing the two outputs; deliberately not fxcompat's own tokenizer.
_TOKEN_RE = re.compile(
    r"""\"(?:\\.|[^"\\\n])*"|'(?:\\.|[^'\\\n])*'|\.?\d(?:[eEpP][+-]|[\w.])*|[A-Za-z_]\w*
      |<<=|>>=|\.\.\.|->|\+\+|--|<<|>>|<=|>=|==|!=|&&|\|\||[-+*/%&|^]=|\#\#|::|\S""",
    re.VERBOSE,
)

MONOGAME_HEADER = """\
// A header in the style of MonoGame's Macros.fxh, written for this benchmark.
#if OPENGL
    #define SV_POSITION POSITION
    #define VS_SHADERMODEL vs_3_0
    #define PS_SHADERMODEL ps_3_0
#elif defined(SM4)
    #define VS_SHADERMODEL vs_4_0_level_9_1
    #define PS_SHADERMODEL ps_4_0_level_9_1
#else
    #define VS_SHADERMODEL vs_2_0
    #define PS_SHADERMODEL ps_2_0
#endif

#define TECHNIQUE(name, vsname, psname) \\
    technique name { pass { \\
        VertexShader = compile VS_SHADERMODEL vsname(); \\
        PixelShader = compile PS_SHADERMODEL psname(); } }

#if defined(SM4)
    #define BEGIN_CONSTANTS cbuffer Parameters : register(b0) {
    #define END_CONSTANTS };
    #define _vs(r)
    #define _ps(r)
#else
    #define BEGIN_CONSTANTS
    #define END_CONSTANTS
    #define _vs(r) : register(vs, r)
    #define _ps(r) : register(ps, r)
#endif

#define DECLARE_TEXTURE(Name, index) texture2D Name; \\
    sampler Name##Sampler : register(s##index) = sampler_state { Texture = (Name); };
#define SAMPLE_TEXTURE(Name, uv) tex2D(Name##Sampler, uv)
#define SET_COMMON(out, pos) \\
    out.Position = mul(pos, WorldViewProj); \\
    out.Fog = saturate(dot(pos, FogVector))
"""


def monogame_effect(count: int = 32) -> str:
    """An effect over `MONOGAME_HEADER`, with `count` shader pairs and techniques."""
    parts = [
        '#include "Macros.fxh"',
        "DECLARE_TEXTURE(Texture, 0)",
        "DECLARE_TEXTURE(Normal, 1)",
        "BEGIN_CONSTANTS",
        "    float4 DiffuseColor _vs(c0) _ps(c1);",
        "    float4 FogVector _vs(c5);",
        "    float4x4 WorldViewProj _vs(c15);",
        "END_CONSTANTS",
        "struct VSOut { float4 Position : SV_POSITION; float2 UV : TEXCOORD0; float Fog : FOG; };",
    ]
    for i in range(count):
        parts += [
            f"VSOut VS{i}(float4 p : POSITION, float2 uv : TEXCOORD0)",
            "{",
            "    VSOut o;",
            "    SET_COMMON(o, p);",
            f"    o.UV = uv * {i + 1}.0;",
            "    return o;",
            "}",
            f"float4 PS{i}(VSOut v) : COLOR0",
            "{",
            "    float4 n = SAMPLE_TEXTURE(Normal, v.UV);",
            "    return SAMPLE_TEXTURE(Texture, v.UV) * n * DiffuseColor;",
            "}",
            f"TECHNIQUE(Technique{i}, VS{i},",
            f"          PS{i})",
        ]
    return "\n".join(parts) + "\n"


# --- one run of each ---------------------------------------------------------------------------


@dataclass(frozen=True)
class Outcome:
    # What one preprocessor made of one input: its output text (None after an error), its
    # first error message (None when none was reported), and the median time of the runs.
    text: str | None
    error: str | None
    seconds: float


class _Timeout(Exception):
    pass


@contextlib.contextmanager
def deadline(seconds: float) -> Iterator[None]:
    """Raise `_Timeout` in the running code after `seconds` (a hang must not stop the bench)."""

    def expire(signum: int, frame: FrameType | None) -> None:
        raise _Timeout

    previous = signal.signal(signal.SIGALRM, expire)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def include_dirs(path: Path) -> list[Path]:
    """The corpus convention: a corpus file may include from its category folder."""
    return [area_of(path)] if CORPUS in path.parents else []


def run_ours(path: Path) -> tuple[str | None, str | None]:
    try:
        return preprocess(path, include_dirs=include_dirs(path)).text, None
    except FxError as exc:
        first = exc.diagnostics[0]
        where = f"{Path(first.span.file).name}:{first.span.line}: " if first.span else ""
        return None, where + first.message


def run_pcpp(path: Path) -> tuple[str | None, str | None]:
    assert pcpp is not None
    errors: list[str] = []
    pre: Any = pcpp.Preprocessor()
    pre.line_directive = None  # no '#line' lines in the output to strip

    def on_error(file: str, line: int, message: str) -> None:
        errors.append(f"{Path(file or '?').name}:{line}: {message}")

    def on_directive_unknown(directive: Any, toks: Any, ifpassthru: Any, preceding: Any) -> Any:
        if directive.value == "error":
            text = "".join(tok.value for tok in toks).strip()
            on_error(directive.source, directive.lineno, f"#error {text}")
            return True
        return None  # pass the directive (e.g. #pragma) through

    pre.on_error = on_error
    pre.on_directive_unknown = on_directive_unknown
    for name, value in PREDEFINED.items():
        pre.define(f"{name} {value}")
    for folder in include_dirs(path):
        pre.add_path(str(folder))
    out = io.StringIO()
    pre.parse(path.read_text(encoding="utf-8-sig", errors="replace"), source=str(path))
    pre.write(out)
    return (None, errors[0]) if errors else (out.getvalue(), None)


def measure(
    run: Callable[[Path], tuple[str | None, str | None]], path: Path, repeats: int
) -> Outcome:
    """Run once to warm up, then `repeats` more times (once more only, when a run takes over a
    second); a crash or hang is an error outcome."""
    times: list[float] = []
    result: tuple[str | None, str | None] = (None, None)
    for index in range(repeats + 1):
        if index > 1 and times[0] > 1.0:
            break
        start = time.perf_counter()
        try:
            with deadline(TIMEOUT_S):
                result = run(path)
        except _Timeout:
            return Outcome(None, f"hung: no result after {TIMEOUT_S} s", float(TIMEOUT_S))
        except RecursionError:
            return Outcome(None, "crashed: RecursionError", time.perf_counter() - start)
        except Exception as exc:  # the peer's failures are data here, not bench bugs
            return Outcome(None, f"crashed: {type(exc).__name__}: {exc}"[:120], 0.0)
        if index:
            times.append(time.perf_counter() - start)
    return Outcome(result[0], result[1], statistics.median(times))


# --- comparison and report ---------------------------------------------------------------------


def tokens(text: str) -> list[str]:
    return _TOKEN_RE.findall(text)


def compare(ours: Outcome, peer: Outcome) -> str:
    """A word on how the outputs relate: same tokens, where they first differ, or who erred."""
    if ours.error and peer.error:
        return "both report an error"
    if ours.error:
        return "only ours reports an error"
    if peer.error:
        return "only pcpp reports an error"
    a, b = tokens(ours.text or ""), tokens(peer.text or "")
    if a == b:
        return f"same {len(a)} tokens"
    at = next(
        (i for i, (x, y) in enumerate(zip(a, b, strict=False)) if x != y), min(len(a), len(b))
    )

    def show(toks: list[str]) -> str:
        return " ".join(toks[max(at - 3, 0) : at + 4])

    return f"differ at token {at}: ours '{show(a)}' / pcpp '{show(b)}'"


def hostile() -> dict[str, str]:
    """Generated inputs near or past the preprocessor's bounds, to see which one copes."""
    doubling = ["#define A0 x"] + [f"#define A{i} A{i - 1} A{i - 1}" for i in range(1, 19)]
    return {
        "doubling-macro-13.fx": "\n".join([*doubling[:14], "A13;", ""]),
        "doubling-macro-18.fx": "\n".join([*doubling, "A18;", ""]),
        "nested-if-10000.fx": "#if 1\n" * 10_000 + "x\n" + "#endif\n" * 10_000,
        "nested-calls-200.fx": "#define F(a) a\n" + "F(" * 200 + "1" + ")" * 200 + "\n",
        "nested-parens-5000.fx": "#define F(a) [a]\nF(" + "(" * 5000 + "x" + ")" * 5000 + ")\n",
        "macro-chain-3000.fx": "#define M0 end\n"
        + "".join(f"#define M{i} M{i - 1}\n" for i in range(1, 3000))
        + "M2999\n",
    }


def inputs(scratch: Path) -> list[Path]:
    corpus = sorted(p for p in CORPUS.rglob("*") if p.suffix in (".fx", ".fxh"))
    effects = sorted((ROOT / "effects").glob("*.fx"))
    (scratch / "Macros.fxh").write_text(MONOGAME_HEADER)
    generated = [scratch / "monogame-style.fx"]
    generated[0].write_text(monogame_effect())
    for name, text in hostile().items():
        generated.append(scratch / name)
        generated[-1].write_text(text)
    return [*corpus, *effects, *generated]


def label(path: Path, scratch: Path) -> str:
    if path.is_relative_to(scratch):
        return f"(generated) {path.name}"
    return str(path.relative_to(ROOT))


def construction_seconds(repeats: int) -> float:
    """The median time pcpp takes to build a `Preprocessor` (its lexer), included above."""
    assert pcpp is not None
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        pcpp.Preprocessor()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeats", type=int, default=REPEATS, help="timed runs per input")
    args = parser.parse_args()
    if pcpp is None:
        print("pcpp is not installed; run  .venv/bin/pip install -e '.[bench]'  first")
        return 2
    sys.setrecursionlimit(max(sys.getrecursionlimit(), 1000))
    with tempfile.TemporaryDirectory() as scratch_name:
        scratch = Path(scratch_name)
        rows = []
        for path in inputs(scratch):
            ours = measure(run_ours, path, args.repeats)
            peer = measure(run_pcpp, path, args.repeats)
            rows.append((label(path, scratch), ours, peer, compare(ours, peer)))
        report(rows, args.repeats)
    print(f"pcpp's Preprocessor() alone: {construction_seconds(args.repeats) * 1e3:.2f} ms a run")
    return 0


def report(rows: list[tuple[str, Outcome, Outcome, str]], repeats: int) -> None:
    width = max(len(name) for name, *_ in rows)
    print(f"pcpp {version('pcpp')} vs fxcompat, median of {repeats} warm runs")
    print(f"{'input':<{width}}  {'ours ms':>8}  {'pcpp ms':>8}  {'pcpp/ours':>9}  result")
    ratios, both_ok_ours, both_ok_peer = [], 0.0, 0.0
    for name, ours, peer, verdict in rows:
        ratio = peer.seconds / ours.seconds if ours.seconds > 0 and peer.seconds > 0 else math.nan
        if not (ours.error or peer.error):
            ratios.append(ratio)
            both_ok_ours += ours.seconds
            both_ok_peer += peer.seconds
        line = (
            f"{name:<{width}}  {ours.seconds * 1e3:8.2f}  {peer.seconds * 1e3:8.2f}  {ratio:9.1f}"
        )
        print(f"{line}  {verdict}")
        for who, outcome in (("ours", ours), ("pcpp", peer)):
            if outcome.error:
                print(f"{'':<{width}}    {who} error: {outcome.error}")
    verdicts = [verdict for *_, verdict in rows]
    same = sum(v.startswith("same") for v in verdicts)
    print()
    print(f"inputs: {len(rows)}; same token stream: {same}; differ: ", end="")
    print(f"{sum(v.startswith('differ') for v in verdicts)}; ", end="")
    print(f"only ours errs: {verdicts.count('only ours reports an error')}; ", end="")
    print(f"only pcpp errs: {verdicts.count('only pcpp reports an error')}; ", end="")
    print(f"both err: {verdicts.count('both report an error')}")
    crashed = [
        name for name, _, peer, _ in rows if peer.error and peer.error[:5] in ("crash", "hung:")
    ]
    print(f"pcpp crashed or hung on: {', '.join(crashed) or 'none'}")
    if ratios:
        mean = math.exp(statistics.fmean(math.log(r) for r in ratios))
        total = f"ours {both_ok_ours * 1e3:.1f} ms, pcpp {both_ok_peer * 1e3:.1f} ms"
        print(f"where both succeed: {total} in all ({both_ok_peer / both_ok_ours:.1f}x);", end="")
        print(f" geometric mean of pcpp/ours {mean:.1f}x")


if __name__ == "__main__":
    sys.exit(main())
