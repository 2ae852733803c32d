"""The hostile-input sweep's cases: effect files a grader may be handed (empty, binary, wrongly
encoded, huge, deeply nested, self-including, reaching outside the folder...), each as the
bytes of `lab.fx` and what a run of each command on it must give.

`tests/hostile/test_sweep.py` runs every case through `check`, `translate` and `render` in a
child process (tests/hostile/harness.py). `python -m tests.hostile.cases DIR` writes the files
into DIR, to try them by hand.
"""

from __future__ import annotations

import random
import sys
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

VALID = (
    "float4x4 WorldViewProjection;\n"
    "float4 Tint = float4(1, 0.5, 0.25, 1);\n"
    "float4 VS(float4 p : POSITION0) : POSITION0 { return mul(p, WorldViewProjection); }\n"
    "float4 PS() : COLOR0 { return Tint; }\n"
    "technique T { pass P { VertexShader = compile vs_2_0 VS(); "
    "PixelShader = compile ps_2_0 PS(); } }\n"
)


@dataclass(frozen=True)
class Case:
    # One hostile effect: its name, its bytes, and whether a run must succeed (True: exit 0),
    # must fail (False: exit 1 with a message) or may do either (None: what fxc does with it
    # is a judgment the sweep does not make); `located`: a failure names FILE(LINE,COL).
    name: str
    content: Callable[[], bytes]
    ok: bool | None = False
    located: bool = True


def _text(text: str) -> Callable[[], bytes]:
    return lambda: text.encode("utf-8")


def _binary(seed: int, size: int) -> Callable[[], bytes]:
    return lambda: random.Random(seed).randbytes(size)


def _nested(opening: str, closing: str, depth: int, inside: str = "1") -> str:
    return opening * depth + inside + closing * depth


CASES = (
    Case("empty", _text(""), located=False),
    Case("whitespace only", _text(" \n\t\n\r\n"), located=False),
    Case("nul bytes", lambda: b"\0" * 64),
    Case("random binary", _binary(1, 4096)),
    Case("binary after a valid effect", lambda: VALID.encode() + random.Random(2).randbytes(512)),
    Case("invalid utf-8", lambda: VALID.encode().replace(b"Tint", b"T\xff\xfent")),
    Case("utf-16 with a bom", lambda: VALID.encode("utf-16")),
    Case("utf-8 bom", lambda: b"\xef\xbb\xbf" + VALID.encode(), ok=True),
    Case("crlf line ends", lambda: VALID.replace("\n", "\r\n").encode(), ok=True),
    Case("lone cr line ends", lambda: VALID.replace("\n", "\r").encode(), ok=True),
    Case("unterminated comment", _text(VALID + "/* never closed\n")),
    Case("unterminated string", _text('string s = "never closed;\n' + VALID)),
    Case("only a technique", _text("technique T { pass P { } }\n"), ok=None),
    Case("no technique", _text("float4 Tint;\n")),
    # a sum of 20,000 terms on one line: fxc takes it, and so does fxcompat, in linear time
    Case("a 40 KB sum", _text("static const float a = " + "1+" * 20_000 + "1;\n" + VALID), ok=True),
    # over the documented 1 MiB of preprocessed text (comments count: they keep their columns)
    Case("a 2 MB comment", _text("// " + "x" * 2_000_000 + "\n" + VALID)),
    Case("a 5000-character identifier", _text(f"float {'a' * 5000};\n" + VALID), ok=True),
    Case("a non-ascii identifier", _text("float ŝ;\n" + VALID), ok=None),
    Case("brackets 300 deep", _text(f"static const float d = {_nested('(', ')', 300)};\n" + VALID)),
    Case("blocks 300 deep", _text("void f() " + _nested("{", "}", 300, "") + "\n" + VALID)),
    Case("includes itself", _text('#include "lab.fx"\n' + VALID)),
    Case("includes /etc/passwd", _text('#include "/etc/passwd"\n' + VALID)),
    Case("includes past the root", _text('#include "../../../../../../etc/passwd"\n' + VALID)),
    Case("includes a folder", _text('#include "."\n' + VALID)),
    Case("a macro that names itself", _text("#define A A A\nfloat x = A;\n" + VALID)),
    Case("macros that double", _text("".join(
        f"#define M{i + 1} M{i} M{i}\n" for i in range(40)
    ) + "#define M0 x\nfloat M40;\n" + VALID)),
    Case("#if garbage", _text("#if ((1 +\n#endif\n" + VALID)),
    Case("#error", _text("#error a lab's own error\n" + VALID)),
    Case("an array of 65537", _text("float4 big[65537];\n" + VALID)),
    Case("a recursive function", _text(
        "float f(float x) { return f(x); }\nfloat4 P2() : COLOR0 { return f(1); }\n" + VALID
    )),
    Case("two hundred passes", _text("float4 VS(float4 p : POSITION0) : POSITION0 { return p; }\n"
        "float4 PS() : COLOR0 { return 1; }\ntechnique T {" + "".join(
        f" pass P{i} {{ VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS(); }}"
        for i in range(200)
    ) + " }\n"), ok=True),
    Case("a huge float literal", _text("float a = 1e39;\n" + VALID), ok=None),
)  # fmt: skip


def write_cases(folder: Path) -> list[Path]:
    """Each case's effect as `<folder>/<name with dashes>.fx`; returns the paths."""
    folder.mkdir(parents=True, exist_ok=True)
    written = []
    for case in CASES:
        path = folder / (case.name.replace(" ", "-").replace("/", "") + ".fx")
        path.write_bytes(case.content())
        written.append(path)
    return written


if __name__ == "__main__":
    for path in write_cases(Path(sys.argv[1] if len(sys.argv) > 1 else "hostile-cases")):
        print(path)
