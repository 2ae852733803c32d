"""Messages a hostile file cannot abuse and that do not mislead: run as a grader runs
fxcompat, each case checks what reaches the terminal.

Control characters from a file (an ANSI escape that clears the screen or retitles the window)
are shown escaped, never sent raw; a long line is cut to a window around the caret; limits are
located where they are crossed, not at line 1 of the first file; a numpy warning never shows
fxcompat's own paths; a UTF-8 BOM is read in scenes and parameter files as in effects.
"""

from __future__ import annotations

import re
from pathlib import Path

from tests.hostile.harness import handled, located, run_fxcompat

ESC = "\x1b"
TECHNIQUE = "technique T { pass P { PixelShader = compile ps_3_0 PS(); } }\n"


def _write(folder: Path, name: str, text: str) -> Path:
    path = folder / name
    path.write_text(text, encoding="utf-8", newline="")
    return path


def _snippet(stderr: str) -> tuple[str, str]:
    """The quoted source line and the caret line under the first located message."""
    lines = stderr.splitlines()
    at = next(i for i, line in enumerate(lines) if re.match(r"^.+\(\d+,\d+\): error ", line))
    return lines[at + 1], lines[at + 2]


def test_an_ansi_escape_in_a_source_line_is_shown_escaped(tmp_path: Path) -> None:
    text = f"float4 PS() : COLOR0 {{ return {ESC}[2J{ESC}]0;owned{ESC}\\ 1; }}\n" + TECHNIQUE
    _write(tmp_path, "ansi.fx", text)
    run = run_fxcompat(["translate", "ansi.fx", "-o", "out"], tmp_path)
    handled(run)
    located(run)
    assert ESC not in run.stderr
    shown, caret = _snippet(run.stderr)
    assert "\\x1b[2J\\x1b]0;owned\\x1b\\" in shown
    # The caret is under the escape the parser stopped at, counted in shown columns.
    assert shown[caret.index("^") :].startswith("\\x1b[2J")


def test_an_escape_in_a_string_or_a_file_name_is_shown_escaped(tmp_path: Path) -> None:
    _write(tmp_path, "inc.fx", f'#include "{ESC}[31mred.fxh"\nfloat x;\n')
    _write(tmp_path, "err.fx", f"#error {ESC}[2J\u202eyou lose\nfloat x;\n")
    for name, shown in (("inc.fx", "'\\x1b[31mred.fxh'"), ("err.fx", "\\x1b[2J\\u202eyou")):
        run = run_fxcompat(["translate", name, "-o", "out"], tmp_path)
        handled(run)
        located(run)
        assert ESC not in run.stderr and "\u202e" not in run.stderr
        head = next(line for line in run.stderr.splitlines() if " error X" in line)
        assert shown in head


def test_a_long_line_is_cut_around_the_caret(tmp_path: Path) -> None:
    before = "float x = " + "1+" * 20_000 + "1 "
    _write(tmp_path, "long.fx", before + "@ " + "+2" * 10_000 + ";\n")
    run = run_fxcompat(["translate", "long.fx", "-o", "out"], tmp_path)
    handled(run)
    located(run)
    assert f"long.fx(1,{len(before) + 1})" in run.stderr
    assert len(run.stderr) < 1000
    shown, caret = _snippet(run.stderr)
    assert shown.startswith("    …") and shown.endswith("…")
    assert len(shown) <= 4 + 120
    assert shown[caret.index("^")] == "@"


def test_a_4_mb_line_prints_a_short_message(tmp_path: Path) -> None:
    _write(tmp_path, "huge.fx", "float x = " + "1+" * 2_000_000 + "1;\n")
    run = run_fxcompat(["translate", "huge.fx", "-o", "out"], tmp_path)
    handled(run)
    located(run)
    assert len(run.stderr) < 1000


def test_a_message_quoting_a_huge_line_keeps_only_its_ends(tmp_path: Path) -> None:
    _write(tmp_path, "error.fx", "#error start " + "A" * 200_000 + " end\nfloat x;\n")
    run = run_fxcompat(["translate", "error.fx", "-o", "out"], tmp_path)
    handled(run)
    located(run)
    assert len(run.stderr) < 2000
    head = next(line for line in run.stderr.splitlines() if " error X1503" in line)
    assert "#error: start AAA" in head and "A…A" in head and head.endswith("AAA end")


def test_nesting_too_deep_is_located_at_the_construct_in_the_include(tmp_path: Path) -> None:
    unary = "- " * 3000
    _write(tmp_path, "deep.fxh", f"// helpers\n\nfloat Deep(float a)\n{{ return {unary}a; }}\n")
    brackets = "(" * 300 + "1" + ")" * 300
    _write(tmp_path, "brackets.fxh", f"// constants\nstatic const float K = {brackets};\n")
    for header, where in (("deep.fxh", "deep.fxh(4,"), ("brackets.fxh", "brackets.fxh(2,")):
        main = f'float4 C;\n#include "{header}"\nfloat4 PS() : COLOR0 {{ return C; }}\n'
        _write(tmp_path, "main.fx", main + TECHNIQUE)
        run = run_fxcompat(["translate", "main.fx", "-o", "out"], tmp_path)
        handled(run)
        located(run)
        assert where in run.stderr, run.stderr[-1500:]
        assert "deeper than 256 levels" in run.stderr


def test_an_oversized_effect_is_located_where_the_limit_is_crossed(tmp_path: Path) -> None:
    _write(tmp_path, "big.fxh", "".join(f"float Value{i};\n" for i in range(80_000)))
    _write(tmp_path, "main.fx", '// main\n#include "big.fxh"\n' + TECHNIQUE)
    run = run_fxcompat(["translate", "main.fx", "-o", "out"], tmp_path)
    handled(run)
    located(run)
    found = re.search(r"big\.fxh\((\d+),\d+\): error X3000: the effect is \d+ KiB", run.stderr)
    assert found is not None, run.stderr[-1500:]
    assert int(found.group(1)) > 1000  # the line that crosses 1 MiB, not the file's first


PLAIN = (
    "float4 Tint = float4(1, 0.5, 0.25, 1);\n"
    "float4 PS(float2 uv : TEXCOORD0) : COLOR0 { return Tint; }\n" + TECHNIQUE
)


def test_a_bom_in_a_scene_and_a_parameter_file_is_read(tmp_path: Path) -> None:
    _write(tmp_path, "tint.fx", PLAIN)
    scene = (
        'effect = "tint.fx"\n\n[output]\nsize = [8, 8]\n\n[[model]]\npath = "quad"\n\n'
        "[parameters]\nTint = [0, 1, 0, 1]\n"
    )
    _write(tmp_path, "tint.toml", "\ufeff" + scene)
    _write(tmp_path, "tint.json", '\ufeff{"Tint": [0, 0, 1, 1]}')
    reference = ["--renderer", "reference"]
    runs = (
        ["render", "tint.toml", *reference, "-o", "scene.png"],
        ["render", "tint.fx", "--params", "tint.json", "--size", "8x8", *reference, "-o", "p.png"],
    )
    for args in runs:
        run = run_fxcompat(args, tmp_path)
        handled(run, ok=(0,))
    assert (tmp_path / "scene.png").is_file() and (tmp_path / "p.png").is_file()


def test_overflowing_math_prints_no_python_warning(tmp_path: Path) -> None:
    _write(
        tmp_path,
        "over.fx",
        "float Big = 3e38 * 10;\n"  # folds to infinity: a literal of 1e39 is refused (X3000)
        "float4 PS(float2 uv : TEXCOORD0) : COLOR0\n"
        "{\n    float e = exp(1000 * uv.x + 1000);\n"
        "    return float4(saturate(e), e * 0, log(uv.x - 2) + Big, 1);\n}\n" + TECHNIQUE,
    )
    for renderer in ("reference", "gl"):
        args = ["render", "over.fx", "--size", "8x8", "--renderer", renderer, "-o", "o.png"]
        run = run_fxcompat(args, tmp_path)
        handled(run, ok=(0,))
        assert "RuntimeWarning" not in run.stderr and "Warning:" not in run.stderr
        assert ".py:" not in run.stderr, run.stderr


def test_a_file_named_with_an_escape_sequence_is_shown_escaped(tmp_path: Path) -> None:
    """A submission's file name reaches the terminal only escaped: check's per-file line
    and its diagnostics both."""
    name = "lab\x1b[2J.fx"
    (tmp_path / name).write_text("float4 x;\n", encoding="utf-8")
    run = run_fxcompat(["check", name], tmp_path)
    handled(run)
    assert "\x1b" not in run.stdout + run.stderr
    assert "lab\\x1b[2J.fx: 1 error" in run.stdout, run.stdout
