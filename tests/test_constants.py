"""Compile-time constants, folded where fxc folds them: array sizes of globals, locals, struct
members, parameters and typedefs, case labels, initializers in the kinds HLSL computes in (an
int division is an int), and `compile` arguments (arrays, named constants, expressions of them,
and the uniform parameters a pass names, which the shader then reads when drawn)."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

import fxcompat
from fxcompat import ast
from fxcompat.compiler import compile_effect
from fxcompat.constfold import IndexOutOfRange, NotConstant, constant_int, constant_value
from fxcompat.constvalue import BOOL, INT, Value, as_value
from fxcompat.content import TextureData
from fxcompat.content.primitives import clip_quad
from fxcompat.diagnostics import Code, FxError
from fxcompat.reference import render_reference
from fxcompat.runtime.render import RenderTarget
from fxcompat.runtime.states import restore_default_states
from fxcompat.source import SourceFile
from fxcompat.types import Array, Kind, Scalar, Vector
from tests.conftest import ROOT

FLOAT4 = Vector(Kind.FLOAT, 4)
ARGUMENTS = ROOT / "tests" / "corpus" / "technique" / "compile-array-arguments.fx"


def checked(text: str) -> Any:
    return fxcompat.check(SourceFile("constants.fx", text))


def literal(value: int | float | bool) -> ast.Literal:
    kind = "bool" if isinstance(value, bool) else "int" if isinstance(value, int) else "float"
    return ast.Literal(value, kind, str(value))


# ---- folding -------------------------------------------------------------------------------


def test_folding_keeps_hlsl_kinds() -> None:
    div = ast.BinaryOp("/", literal(7), literal(2))
    assert constant_value(div).tolist() == [3] and constant_value(div).kind == INT
    assert constant_value(ast.BinaryOp("/", literal(7), literal(2.0))).tolist() == [3.5]
    assert constant_value(ast.BinaryOp("/", literal(-7), literal(2))).tolist() == [-3]  # as C
    assert constant_value(ast.BinaryOp("%", literal(-7), literal(2))).tolist() == [-1]
    assert constant_value(ast.UnaryOp("-", literal(True))).tolist() == [-1]
    assert constant_value(ast.BinaryOp("+", literal(True), literal(True))).tolist() == [2]
    assert constant_value(ast.BinaryOp("<", literal(1), literal(2))).kind == BOOL
    with pytest.raises(NotConstant, match="integer division by zero"):
        constant_value(ast.BinaryOp("/", literal(1), literal(0)))


def test_indexing_reads_the_element_and_says_which_array_is_too_short() -> None:
    env = {"Table": Value((4, 5, 6), INT), "Rows": as_value(np.arange(6.0).reshape(3, 2))}
    index = ast.Index(ast.Name("Table"), ast.BinaryOp("-", literal(3), literal(1)))
    assert constant_int(index, env) == 6
    row = ast.Index(ast.Index(ast.Name("Rows"), literal(2)), literal(1))
    assert constant_value(row, env).tolist() == [5.0]
    with pytest.raises(IndexOutOfRange) as info:
        constant_value(ast.Index(ast.Name("Table"), literal(3)), env)
    assert (info.value.array, info.value.index, info.value.length) == ("Table", 3, 3)


# ---- array sizes and case labels -----------------------------------------------------------


def test_array_sizes_fold_from_constants_wherever_an_array_is_declared() -> None:
    typed = checked(
        """
        static const int N = 3;
        static const int M = N * 2 - 1;
        typedef float3 Directions[N];
        struct Rig { float4 Colors[N + 1]; };
        float4 Lights[N * 2];
        Directions Dirs;
        Rig TheRig;
        float Sum(float values[M]) { return values[0]; }
        float4 PS() : COLOR0
        {
            const int count = N + M;
            float weights[count];
            float five[M];
            five[0] = 2;
            weights[0] = Sum(five);
            static const int N = 1;  // shadows the global from here on
            float local[N];
            local[0] = 1;
            return Lights[0] * weights[0] * local[0];
        }
        """
    )
    assert typed.globals["Lights"].type == Array(FLOAT4, 6)
    assert typed.globals["Dirs"].type == Array(Vector(Kind.FLOAT, 3), 3)
    assert typed.structs["Rig"].fields[0].type == Array(FLOAT4, 4)
    (sum_,) = typed.functions["Sum"]
    assert sum_.params[0].type == Array(Scalar(Kind.FLOAT), 5)
    body = typed.function("PS").decl.body  # type: ignore[union-attr]
    locals_ = {
        d.name: typed.symbol_of(d).type for d in ast.walk(body) if isinstance(d, ast.VarDecl)
    }
    assert locals_["weights"] == Array(Scalar(Kind.FLOAT), 8)
    assert locals_["local"] == Array(Scalar(Kind.FLOAT), 1)


def test_an_array_size_that_does_not_fold_is_x3058_and_one_out_of_range_x3059() -> None:
    with pytest.raises(FxError) as info:
        checked("int Count = 2;\nfloat4 A[Count];\nstatic const int Z = 0;\nfloat B[Z - 1];\n")
    messages = [(d.code, d.message) for d in info.value.diagnostics]
    assert messages == [
        (
            Code.ARRAY_SIZE,
            "array dimensions must be constant integer expressions ('Count' is not a constant)",
        ),
        (Code.ARRAY_SIZE_RANGE, "array dimension must be between 1 and 65536, not -1"),
    ]


def test_case_labels_fold_to_integer_literals() -> None:
    typed = checked(
        """
        static const int FOG = 2;
        int Mode;
        float4 PS() : COLOR0
        {
            switch (Mode) { case FOG: return 1; case FOG * 2 + 1: return 2; }
            return 0;
        }
        """
    )
    switch = next(n for n in ast.walk(typed.function("PS").decl) if isinstance(n, ast.Switch))  # type: ignore[union-attr]
    assert [c.value.value for c in switch.cases if c.value is not None] == [2, 5]


def test_defaults_are_computed_in_the_kinds_hlsl_uses() -> None:
    model = compile_effect(
        SourceFile(
            "defaults.fx",
            "static const int HALF = 7 / 2;\nfloat Third = 1 / 3;\nfloat Ratio = 7 / 2.0;\n"
            "int Table[HALF] = { HALF, HALF * 2, HALF / 2 };\n"
            "float4 PS() : COLOR0 { return Third + Ratio + Table[0]; }\n"
            "technique T { pass P { PixelShader = compile ps_2_0 PS(); } }\n",
        )
    ).model
    assert model.statics["HALF"].default.tolist() == 3  # type: ignore[union-attr]
    assert model.parameters["Third"].default.tolist() == 0.0  # type: ignore[union-attr]
    assert model.parameters["Ratio"].default.tolist() == 3.5  # type: ignore[union-attr]
    assert model.parameters["Table"].default.tolist() == [3.0, 6.0, 1.0]  # type: ignore[union-attr]


# ---- compile arguments ---------------------------------------------------------------------


def test_compile_arguments_take_arrays_named_constants_and_parameters() -> None:
    model = compile_effect(ARGUMENTS).model
    horizontal, half = model.techniques[0].passes
    kernel, weights, count, tints, warm = half.pixel.args  # type: ignore[union-attr]
    assert kernel.constant == "Kernel" and kernel.value.shape == (6, 2)  # type: ignore[union-attr]
    assert kernel.written[0] == [-2.5, 0.0]
    assert weights.value.tolist() == [0.05, 0.15, 0.3, 0.3, 0.15, 0.05]  # type: ignore[union-attr]
    assert (count.text, count.written, count.value.tolist()) == ("TAPS / 2", 3, 3.0)  # type: ignore[union-attr]
    assert (tints.parameter, tints.value) == ("Tints", None)
    assert (warm.written, horizontal.pixel.args[4].written) == (True, False)  # type: ignore[union-attr]


def _texture() -> TextureData:
    rng = np.random.default_rng(3)
    return TextureData((rng.integers(0, 256, (8, 8, 4), dtype=np.uint8),), name="noise")


def _draw(ctx: Any, effect: Any, size: tuple[int, int]) -> np.ndarray:
    target = RenderTarget(ctx, size, format="rgba32f")
    try:
        target.clear((0.0, 0.0, 0.0, 0.0))
        ctx.viewport = (0, 0, *size)
        effect_pass = effect.current_technique.passes[1]  # HalfKernel: the first 3 taps, warm
        effect_pass.apply()
        effect_pass.draw(clip_quad())
        return target.read().astype(np.float64)
    finally:
        restore_default_states(ctx)
        target.release()


@pytest.mark.gl
def test_a_kernel_array_argument_and_a_named_uniform_reach_the_shader(ctx: Any) -> None:
    effect = fxcompat.load_effect(ARGUMENTS, ctx=ctx)
    effect.parameters["SceneTexture"].set_value(_texture())
    effect.parameters["TexelSize"].set_value((1 / 8, 1 / 8))
    size = (8, 8)
    gl = _draw(ctx, effect, size)
    # The reference draws both passes; the second covers every pixel, as in _draw.
    np.testing.assert_allclose(gl, render_reference(effect, clip_quad(), size), atol=2e-3)
    # Tints is read when drawn: the application's value reaches the shader.
    effect.parameters["Tints"].set_value([(1, 1, 1, 1), (0, 0.5, 1, 1)])
    tinted = _draw(ctx, effect, size)
    np.testing.assert_allclose(tinted[..., 0], 0.0, atol=1e-6)
    np.testing.assert_allclose(tinted[..., 1], gl[..., 1] / 0.9 * 0.5, atol=1e-5)
    np.testing.assert_allclose(tinted, render_reference(effect, clip_quad(), size), atol=2e-3)
