"""Hostile inputs that asked for unbounded work, or numbers and nesting Python's parsers fail on:
each ends in time in a located error, as a grader running fxcompat over submissions needs.

Each reproduction runs as the grader does (`tests.hostile.harness`); the bounds themselves are
module constants, read from the modules rather than repeated, and checked in-process too where
that is quicker.
"""

from __future__ import annotations

import importlib
import re
from pathlib import Path

import numpy as np
import pytest

from fxcompat.data_bounds import FLOAT_MAX, MAX_DIGITS, MAX_NESTING
from fxcompat.diagnostics import Code, FxError
from fxcompat.parse import parse
from fxcompat.preprocess import preprocess
from fxcompat.reference import evaluate_function
from fxcompat.source import SourceFile
from fxcompat.typecheck import check
from tests.hostile.harness import Run, digests, handled, located, run_fxcompat, unchanged

pp_module = importlib.import_module("fxcompat.preprocess")
statements = importlib.import_module("fxcompat.reference.statements")

PIXEL_ONLY = """\
float4 Tint = float4(1, 0.5, 0.25, 1);
float4 PS() : COLOR0 { return Tint; }
technique T { pass P { PixelShader = compile ps_2_0 PS(); } }
"""

QUAD_SCENE = 'effect = "effect.fx"\n\n[[model]]\npath = "quad"\n'


def error_line(run: Run) -> str:
    """The first located error line of a run's output (`check` reports on stdout)."""
    return next(line for line in (run.stdout + run.stderr).splitlines() if ": error " in line)


def check_one(folder: Path, name: str, *args: str) -> Run:
    """`fxcompat check NAME`, which must fail cleanly with a located error in its report,
    leaving every input as it was."""
    before = digests(folder)
    run = run_fxcompat(["check", name, *args], folder)
    handled(run)
    located(Run(run.status, "", run.stdout))
    unchanged(before, folder)
    return run


def render_one(folder: Path, *args: str, timeout: float | None = None) -> Run:
    """`fxcompat render ARGS -o out.png`: it must fail cleanly, located, writing nothing."""
    before = digests(folder)
    extra = {} if timeout is None else {"timeout": timeout}
    run = run_fxcompat(["render", *args, "-o", "out.png"], folder, **extra)  # type: ignore[arg-type]
    handled(run)
    located(run)
    unchanged(before, folder, allow_new=False)
    return run


# --- bounded work: includes -------------------------------------------------------------------


def fan_out(folder: Path, headers: int = 10, times: int = 10) -> None:
    """`main.fx` includes h0.fxh; each header includes the next `times` times, no guard."""
    for i in range(headers):
        body = f'#include "h{i + 1}.fxh"\n' * times if i + 1 < headers else "// the last\n"
        (folder / f"h{i}.fxh").write_text(body, encoding="utf-8")
    (folder / "effect.fx").write_text('#include "h0.fxh"\n' + PIXEL_ONLY, encoding="utf-8")


def test_an_unguarded_include_fan_out_stops_at_the_include_budget(tmp_path: Path) -> None:
    fan_out(tmp_path)  # 10**10 inclusions, none of which writes a line
    line = error_line(check_one(tmp_path, "effect.fx"))
    at_include = rf"h\d\.fxh\(\d+,10\): error X1000: more than {pp_module.MAX_INCLUDES} files"
    assert re.search(at_include, line), line  # at the name in the #include that crossed it


def test_the_include_budget_counts_every_inclusion(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    fan_out(tmp_path, headers=3, times=4)  # h0 once, h1 4 times, h2 16 times: 21 inclusions
    monkeypatch.setattr(pp_module, "MAX_INCLUDES", 21)
    out = preprocess(tmp_path / "effect.fx")
    assert out.text.count("float4 PS()") == 1 and len(out.files) == 4
    monkeypatch.setattr(pp_module, "MAX_INCLUDES", 20)
    with pytest.raises(FxError) as info:
        preprocess(tmp_path / "effect.fx")
    diag = info.value.diagnostics[0]
    assert diag.code is Code.PREPROCESSOR and "more than 20 files are included" in diag.message
    assert diag.span is not None and diag.span.file.endswith("h1.fxh")
    assert (diag.span.line, diag.span.col) == (4, 10)  # the 21st: the last h1's last #include


def test_the_included_text_is_bounded_in_all(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    (tmp_path / "big.fxh").write_text("#if 0\n" + "x" * 1000 + "\n#endif\n", encoding="utf-8")
    (tmp_path / "effect.fx").write_text('#include "big.fxh"\n' * 5, encoding="utf-8")
    monkeypatch.setattr(pp_module, "MAX_INCLUDED_CHARS", 4500)  # four copies fit, five do not
    with pytest.raises(FxError) as info:
        preprocess(tmp_path / "effect.fx")
    diag = info.value.diagnostics[0]
    assert "the included files hold more than 4500 characters" in diag.message
    assert diag.span is not None and (diag.span.file, diag.span.line) == (
        str(tmp_path / "effect.fx"),
        5,
    )


# --- bounded work: loops in the reference renderer --------------------------------------------

NESTED_LOOPS = """\
float4 PS() : COLOR0
{
    float s = 0;
    for (int i = 0; i < 60000; i++)
    {
        for (int j = 0; j < 60000; j++)
        {
            s += 1;
        }
    }
    return float4(s / 3.6e9, 0, 0, 1);
}
technique T { pass P { PixelShader = compile ps_3_0 PS(); } }
"""


@pytest.mark.slow
def test_nested_loops_stop_at_the_iteration_budget_of_the_reference_renderer(
    tmp_path: Path,
) -> None:
    (tmp_path / "effect.fx").write_text(NESTED_LOOPS, encoding="utf-8")
    # 65,536 iterations of Python take seconds on a busy machine; 3.6 billion never end.
    args = ("effect.fx", "--renderer", "reference", "--size", "2x2")
    line = error_line(render_one(tmp_path, *args, timeout=180))
    says = f"the loops of this shader ran more than {statements.MAX_ITERATIONS} iterations in all"
    assert line.startswith(f"effect.fx(6,9): error E0001: {says}")  # the inner loop


LOOPS = """\
float Nested(float n)
{
    float s = 0;
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++)
            s += 1;
    return s;
}
"""


def test_the_iteration_budget_is_on_all_loops_together(monkeypatch: pytest.MonkeyPatch) -> None:
    typed = check(parse(preprocess(SourceFile("loops.fx", LOOPS))))
    monkeypatch.setattr(statements, "MAX_ITERATIONS", 110)  # 10 outer + 100 inner iterations
    result = evaluate_function(typed, "Nested", [np.array([10.0, 3.0])])[0]
    np.testing.assert_array_equal(result, [100, 9])
    with pytest.raises(FxError) as info:
        evaluate_function(typed, "Nested", [np.array([11.0])])  # 11 + 121: each under 110
    diag = info.value.diagnostics[0]
    assert diag.code is Code.UNSUPPORTED and "more than 110 iterations in all" in diag.message
    assert diag.span is not None and (diag.span.line, diag.span.col) == (5, 9)


# --- numbers in effects -----------------------------------------------------------------------


@pytest.mark.parametrize(
    ("literal", "says"),
    [
        ("9" * 4301, "integer literal '99999999999999999999...' (4301 characters) is too large"),
        ("0x1" + "0" * 16, "integer literal '0x10000000000000000' is too large"),
        ("1" + "0" * 400 + ".0", "floating-point literal '10000000000000000000...' (403 charac"),
        ("1e39", "floating-point literal '1e39' is out of range (largest 3.4e38 for a float)"),
        ("1e309L", "floating-point literal '1e309L' is out of range (largest 1.8e308 for a doub"),
    ],
    ids=["int-4301-digits", "hex-65-bits", "float-400-digits", "float-1e39", "double-1e309"],
)
def test_a_literal_out_of_range_is_an_error_at_the_literal(
    tmp_path: Path, literal: str, says: str
) -> None:
    text = PIXEL_ONLY.replace("float4(1, 0.5", f"float4({literal}, 0.5")
    (tmp_path / "effect.fx").write_text(text, encoding="utf-8")
    line = error_line(check_one(tmp_path, "effect.fx"))
    assert line.startswith("effect.fx(1,22): error X3000: " + says)


@pytest.mark.parametrize(
    "state", ["AlphaRef = 1e39;", "SrcBlend = 1e39;", "PointSize = 1e39;", "FogEnd = -1e39;"]
)
def test_a_state_of_1e39_is_an_error_at_the_literal(tmp_path: Path, state: str) -> None:
    text = PIXEL_ONLY.replace("pass P { ", f"pass P {{ {state} ")
    (tmp_path / "effect.fx").write_text(text, encoding="utf-8")
    line = error_line(check_one(tmp_path, "effect.fx"))
    col = text.splitlines()[2].index("1e39") + 1
    assert line.startswith(f"effect.fx(3,{col}): error X3000: floating-point literal '1e39'")


def test_literals_at_the_edge_of_their_types_are_accepted() -> None:
    source = "float a = 3.4028235e38; float b = 3.402823466e+38f; double c = 1.7e308L;\n"
    source += "uint d = 18446744073709551615; uint e = 0xFFFFFFFFFFFFFFFF; int f = 00017;\n"
    module = parse(preprocess(SourceFile("edge.fx", source)))
    values = [stmt.decls[0].init.value for stmt in module.decls]
    assert values == [3.4028235e38, 3.402823466e38, 1.7e308, 2**64 - 1, 2**64 - 1, 15]


# --- numbers and nesting in scenes and parameter files ----------------------------------------


def scene_folder(folder: Path, scene: str) -> None:
    (folder / "effect.fx").write_text(PIXEL_ONLY, encoding="utf-8")
    (folder / "scene.toml").write_text(scene, encoding="utf-8")


DEEP = 5000


@pytest.mark.parametrize(
    ("value", "col", "says"),
    [
        (
            "[" * DEEP + "1" + "]" * DEEP,
            8 + MAX_NESTING,
            f"nests lists or tables more than {MAX_NESTING} deep",
        ),
        ("{ a = " * DEEP + "1" + " }" * DEEP, 8 + 6 * MAX_NESTING, "nests lists or tables"),
        ("1" + "0" * 400, 8, f"a number in the scene has more than {MAX_DIGITS} digits (401)"),
        ("1" + "0" * 400 + ".5", 8, "has more than 100 digits (401)"),
        ("0x" + "F" * 5000, 10, "has more than 100 digits (5000)"),
        (
            "[1e39, 0, 0, 1]",
            1,
            "[parameters] Tint: 1e+39 is out of range: an effect parameter is a 32-bit float",
        ),
        ("1e400", 1, "[parameters] Tint: inf is out of range"),
        ("-" + "9" * 90, 1, "[parameters] Tint: an integer of 90 digits is out of range"),
    ],
    ids=[
        "arrays-5000",
        "tables-5000",
        "int-400-digits",
        "float-400-digits",
        "hex-5000-digits",
        "1e39",
        "1e400",
        "int-90-digits",
    ],
)
def test_a_scene_value_out_of_bounds_is_an_error_at_its_place(
    tmp_path: Path, value: str, col: int, says: str
) -> None:
    scene_folder(tmp_path, f"{QUAD_SCENE}\n[parameters]\nTint = {value}\n")
    line = error_line(render_one(tmp_path, "scene.toml"))
    assert line.startswith(f"scene.toml(7,{col}): error E0300: ") and says in line


def test_a_400_digit_number_elsewhere_in_a_scene_is_an_error(tmp_path: Path) -> None:
    scene_folder(tmp_path, QUAD_SCENE + "\n[output]\nsize = [1" + "0" * 400 + ", 4]\n")
    line = error_line(render_one(tmp_path, "scene.toml"))
    assert line.startswith("scene.toml(7,9): error E0300: a number in the scene has more than")


def test_brackets_in_strings_and_comments_do_not_count_as_nesting(tmp_path: Path) -> None:
    deep = "[" * 100
    scene = f'# {deep}\neffect = "effect.fx" # {deep}\n\n[[model]]\npath = "quad"\n'
    scene += f"[output]\nsize = [4, 4]\n[parameters]\nTint = [[1, 0, 0, 1]] # '{deep}\n"
    scene_folder(tmp_path, scene)
    run = run_fxcompat(["render", "scene.toml", "-o", "out.png"], tmp_path)
    handled(run, ok=(0,))


@pytest.mark.parametrize(
    ("value", "col", "says"),
    [
        (
            "[" * DEEP + "1" + "]" * DEEP,
            9 + MAX_NESTING,
            f"file nests lists or tables more than {MAX_NESTING}",
        ),
        ('{"a": ' * DEEP + "1" + "}" * DEEP, 10 + 6 * (MAX_NESTING - 1), "nests lists or tables"),
        ("1" + "0" * 400, 10, "a number in the parameter file has more than 100 digits (401)"),
        ("1" + "0" * 400 + ".0", 10, "has more than 100 digits (401)"),
        ("1" + "0" * 4301, 10, "has more than 100 digits (4302)"),
        (
            "[1e39, 0, 0, 1]",
            2,
            "'Tint': 1e+39 is out of range: an effect parameter is a 32-bit float",
        ),
        ("1" + "0" * 99, 2, "'Tint': an integer of 100 digits is out of range"),
    ],
    ids=[
        "arrays-5000",
        "objects-5000",
        "int-400-digits",
        "float-400-digits",
        "int-4302-digits",
        "1e39",
        "int-100-digits",
    ],
)
def test_a_params_value_out_of_bounds_is_an_error_at_its_place(
    tmp_path: Path, value: str, col: int, says: str
) -> None:
    (tmp_path / "effect.fx").write_text(PIXEL_ONLY, encoding="utf-8")
    (tmp_path / "params.json").write_text(f'{{"Tint": {value}}}\n', encoding="utf-8")
    line = error_line(render_one(tmp_path, "effect.fx", "--params", "params.json"))
    assert line.startswith(f"params.json(1,{col}): error E0300: ") and says in line


def test_set_out_of_float_range_is_an_option_error(tmp_path: Path) -> None:
    (tmp_path / "effect.fx").write_text(PIXEL_ONLY, encoding="utf-8")
    run = run_fxcompat(["render", "effect.fx", "--set", "Tint=1e39,0,0,1", "-o", "o.png"], tmp_path)
    handled(run)
    assert (
        f"error E0300: --set Tint: 1e+39 is out of range for a parameter (at most {FLOAT_MAX:.7g})"
        in run.stderr
    )
    assert not (tmp_path / "o.png").exists()
