"""Texture fetches checked against numbers: every tex1D/tex2D/tex3D/texCUBE form (plain,
explicit gradients, lod, bias, grad, proj) is evaluated on the GPU through fxcompat's GLSL and
runtime, and compared with numpy sampling the same mip chain by D3D9's definition.

The textures are random texels with the content pipeline's box-filtered mip chain; samplers
are Point min/mag with a Linear mip filter, so a fetch is one texel of each of two levels
blended by the fraction of the level of detail, which numpy computes exactly. Coordinates lie
on level-0 texel centres (never on a texel edge of any level) and the lods are chosen through
the coordinates, gradients, w or bias. Forms with an explicit lod or gradients run in both
stages (the point harness of `tests/conformance.py`); forms that take the lod from screen
derivatives run in the pixel shader of a full-screen quad whose coordinates change by a known
amount per pixel. The harness is `tests/conformance.py`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
import pytest

from fxcompat.compiler import compile_effect
from fxcompat.content import TextureData
from fxcompat.diagnostics import Code, FxError
from fxcompat.source import SourceFile
from tests.conformance import SIDE, STAGES, Inputs, effect_text, evaluate, evaluate_quad
from tests.texture_reference import (
    BLEND,
    PIXEL_ONLY,
    SIZES,
    TEXEL,
    Array,
    F,
    declarations,
    float4,
    gradients,
    random_texture,
    sample,
    texel_centres,
)

# ---- point cases: explicit lod and gradients in both stages, level 0 in the pixel stage ----


@dataclass(frozen=True)
class Form:
    name: str
    hlsl: str  # {n}: the dimension name (2D); {s}: the coordinate swizzle of a float4
    stages: tuple[str, ...]
    lod: str  # how the inputs set the level: "explicit" (a.w), "gradients" (b, c), "none"


POINT_FORMS = (
    Form("lod", "tex{n}lod(S, a)", STAGES, "explicit"),
    Form("grad", "tex{n}grad(S, a{s}, b{s}, c{s})", STAGES, "gradients"),
    Form("gradients", "tex{n}(S, a{s}, b{s}, c{s})", STAGES, "gradients"),
    # At a point primitive nothing varies, so screen derivatives are 0 and the lod is level 0.
    Form("implicit", "tex{n}(S, a{s})", PIXEL_ONLY, "none"),
    Form("proj", "tex{n}proj(S, a)", PIXEL_ONLY, "none"),
    Form("SampleLevel", "Tex.SampleLevel(S, a{s}, a.w)", STAGES, "explicit"),
    Form("SampleGrad", "Tex.SampleGrad(S, a{s}, b{s}, c{s})", STAGES, "gradients"),
)
SWIZZLES = {"1D": ".x", "2D": ".xy", "3D": ".xyz", "CUBE": ".xyz"}
POINT_PARAMS = [
    pytest.param(dim, form, stage, id=f"tex{dim}-{form.name}-{stage}")
    for dim in SIZES
    for form in POINT_FORMS
    for stage in form.stages
]


def point_inputs(dim: str, form: Form, texture: TextureData, seed: int) -> tuple[Inputs, Array]:
    """The a, b, c inputs of `form` and the expected results."""
    rng = np.random.default_rng(seed)
    count = SIDE * SIDE
    coords = texel_centres(dim, rng, count)
    last = len(texture.levels) - 1
    lod = rng.uniform(-1.0, last + 1.0, count)
    zeros = np.zeros(count)
    if form.lod == "explicit":
        return Inputs(float4(coords, lod), float4(coords, zeros), float4(coords, zeros)), sample(
            texture, coords, lod
        )
    if form.lod == "gradients":
        # Whole lods: the driver computes log2 of the footprint approximately (llvmpipe to
        # about 0.05 of a level, as D3D9 hardware was allowed to), which is exact on powers
        # of 2; fractional lods are checked through the lod and bias forms instead.
        lod = rng.integers(0, last + 1, count).astype(F)
        ddx, ddy = gradients(dim, coords, lod)
        return Inputs(float4(coords, zeros), float4(ddx, zeros), float4(ddy, zeros)), sample(
            texture, coords, lod
        )
    w = rng.uniform(0.5, 2.0, count) if form.name == "proj" else np.ones(count)
    projected = (
        coords * w[:, None] if dim != "1D" else np.column_stack([coords[:, 0] * w, zeros, zeros])
    )
    a = float4(projected, w)
    return Inputs(a, a, a), sample(texture, coords, zeros)


@pytest.mark.parametrize(("dim", "form", "stage"), POINT_PARAMS)
def test_texture_fetch_matches_numpy(ctx: Any, dim: str, form: Form, stage: str) -> None:
    texture = random_texture(dim, seed=len(dim))
    inputs, expected = point_inputs(dim, form, texture, seed=7)
    body = f"    return {form.hlsl.format(n=dim, s=SWIZZLES[dim])};"
    got = evaluate(ctx, body, stage, inputs, declarations(dim, body), {"Tex": texture})
    tolerance = BLEND if form.lod == "explicit" else TEXEL
    np.testing.assert_allclose(got, expected, atol=tolerance, rtol=0)


# ---- a chain that stops early: the texture has the levels given, and no others ------------------

HALF_SIZES = {"1D": (1, 8), "2D": (4, 4), "3D": (4, 4, 4), "CUBE": (6, 4, 4)}
LEVEL_COLOURS = ((200, 40, 10, 255), (20, 90, 240, 128))


def short_chain(dim: str, count: int) -> TextureData:
    """`count` (1 or 2) levels of a texture whose full chain has more, each level one colour."""
    shapes = (SIZES[dim], HALF_SIZES[dim])[:count]
    levels = tuple(
        np.broadcast_to(np.array(colour, np.uint8), (*shape, 4)).copy()
        for shape, colour in zip(shapes, LEVEL_COLOURS, strict=False)
    )
    return TextureData(levels, f"short {dim}", dim)


@pytest.mark.parametrize("count", [1, 2], ids=["one-level", "two-levels"])
@pytest.mark.parametrize("dim", list(SIZES))
def test_a_short_chain_reads_its_own_levels(ctx: Any, dim: str, count: int) -> None:
    # GL calls a texture with fewer levels than a full chain incomplete and samples it black,
    # unless told its level range; D3D reads the levels there are, clamping the lod to the last.
    texture = short_chain(dim, count)
    lod = np.resize([0.0, 0.5, 1.0, 3.0], SIDE * SIDE)
    coords = texel_centres(dim, np.random.default_rng(3), SIDE * SIDE)
    inputs = Inputs(float4(coords, lod), float4(coords, lod), float4(coords, lod))
    body = f"    return tex{dim}lod(S, a);"
    got = evaluate(ctx, body, "pixel", inputs, declarations(dim, body), {"Tex": texture})
    colours = np.array(LEVEL_COLOURS[:count], float) / 255.0
    weight = np.clip(lod, 0.0, count - 1.0)[:, None]  # MipFilter = Linear between the two
    expected = colours[0] * (1 - weight) + colours[-1] * weight
    np.testing.assert_allclose(got, expected, atol=BLEND, rtol=0)


# ---- quad cases: the lod from screen derivatives, in the pixel shader -------------------------


def quad_coordinates(dim: str, k: int) -> tuple[str, Array]:
    """HLSL coordinates from the pixel position `input.P` changing 2^k level-0 texels per
    pixel (a lod of k), and the same coordinates at the SIDE x SIDE pixel centres in numpy."""
    centres = (np.indices((SIDE, SIDE))[::-1].reshape(2, -1).T + 0.5).astype(F)  # (x, y)
    coords = np.zeros((SIDE * SIDE, 3))
    if dim == "CUBE":  # the +Z face, s = x / SIDE and t = y / SIDE; one texel per pixel
        assert k == 0
        coords[:, 0] = centres[:, 0] / (SIDE / 2) - 1
        coords[:, 1] = 1 - centres[:, 1] / (SIDE / 2)
        coords[:, 2] = 1
        return (
            f"float3(input.P.x / {SIDE / 2}, -input.P.y / {SIDE / 2}, 0) + float3(-1, 1, 1)",
            coords,
        )
    width = SIZES[dim][-1]
    scale = 2.0**k / width
    if dim == "1D":
        coords[:, 0] = centres[:, 0] * scale
        return f"(input.P.x * {scale})", coords
    coords[:, :2] = centres * scale
    if dim == "2D":
        return f"(input.P.xy * {scale})", coords
    slice_centre = 3.5 / SIZES["3D"][0]
    coords[:, 2] = slice_centre
    return f"float3(input.P.xy * {scale}, {slice_centre})", coords


PADDING = {"1D": ", 0, 0", "2D": ", 0", "3D": "", "CUBE": ""}
BIAS_HLSL = f"((vpos.x + {SIDE} * vpos.y) / {SIDE * SIDE} * 1.5)"


def bias_values() -> Array:
    x, y = (np.indices((SIDE, SIDE))[::-1].reshape(2, -1) + 0.5).astype(F)
    return (x + SIDE * y) / (SIDE * SIDE) * 1.5


# Each form, and whether its lod has the per-pixel bias added.
QUAD_FORMS = {
    "implicit": ("tex{n}(S, {c})", 0.0),
    "bias": ("tex{n}bias(S, float4({c}{pad}, {bias}))", 1.0),
    "proj": ("tex{n}proj(S, float4({c}{pad}, 1) * 2)", 0.0),
    "Sample": ("Tex.Sample(S, {c})", 0.0),
    "SampleBias": ("Tex.SampleBias(S, {c}, {bias})", 1.0),
}
# The lods the quad's coordinates give: every level but the last (1D: 16 texels, 5 levels);
# a cube's +Z face is covered once, at lod 0.
QUAD_LODS = {"1D": 4, "2D": 3, "3D": 3, "CUBE": 1}
QUAD_PARAMS = [
    pytest.param(dim, form, k, id=f"tex{dim}-{form}-lod{k}")
    for dim in SIZES
    for form in QUAD_FORMS
    for k in range(QUAD_LODS[dim])
]


@pytest.mark.parametrize(("dim", "form", "k"), QUAD_PARAMS)
def test_implicit_lod_fetch_matches_numpy(ctx: Any, dim: str, form: str, k: int) -> None:
    texture = random_texture(dim, seed=len(dim))
    hlsl, biased = QUAD_FORMS[form]
    coords_hlsl, coords = quad_coordinates(dim, k)
    result = hlsl.format(n=dim, c=coords_hlsl, pad=PADDING[dim], bias=BIAS_HLSL)
    got = evaluate_quad(ctx, result, helpers=declarations(dim, result), values={"Tex": texture})
    lod = k + biased * bias_values()
    expected = sample(texture, coords, lod)
    np.testing.assert_allclose(
        got.reshape(-1, 4), expected, atol=BLEND if biased else TEXEL, rtol=0
    )


# ---- what a vertex shader cannot call -------------------------------------------------------

VERTEX_REFUSED = [
    ("tex2D(S, a.xy)", "2D", "'tex2D' needs screen-space derivatives", "use tex2Dlod"),
    ("tex1Dbias(S, a)", "1D", "'tex1Dbias' needs screen-space derivatives", "use tex1Dlod"),
    ("tex3Dproj(S, a)", "3D", "'tex3Dproj' needs screen-space derivatives", "use tex3Dlod"),
    ("texCUBE(S, a.xyz)", "CUBE", "'texCUBE' needs", "use texCUBElod"),
    ("Tex.Sample(S, a.xy)", "2D", "'Sample' needs screen-space derivatives", "use SampleLevel"),
    ("Tex.SampleBias(S, a.xy, 1)", "2D", "'SampleBias' needs", "use SampleLevel"),
    ("ddx(a)", "2D", "'ddx' needs screen-space derivatives", ""),
    ("fwidth(a)", "2D", "'fwidth' needs screen-space derivatives", ""),
]


@pytest.mark.parametrize(("hlsl", "dim", "message", "hint"), VERTEX_REFUSED)
def test_vertex_shader_cannot_read_screen_derivatives(
    hlsl: str, dim: str, message: str, hint: str
) -> None:
    text = effect_text(f"    return {hlsl};", "vertex", declarations(dim, hlsl))
    with pytest.raises(FxError) as raised:
        compile_effect(SourceFile("vs.fx", text))
    (error,) = raised.value.diagnostics
    assert error.code is Code.WRONG_STAGE
    assert message in error.message and hint in error.message
    assert "the vertex shader calls it in 'Eval'" in error.message
    line = text.splitlines()[error.span.line - 1]
    assert line[error.span.col - 1 :].startswith(hlsl.split("(")[0])


def test_vertex_shader_cannot_clip() -> None:
    text = effect_text("    clip(a);\n    return a;", "vertex")
    with pytest.raises(FxError, match="'clip' discards the pixel being shaded"):
        compile_effect(SourceFile("vs.fx", text))


def test_the_same_calls_compile_in_the_pixel_shader() -> None:
    for hlsl, dim, _, _ in VERTEX_REFUSED:
        text = effect_text(f"    return {hlsl};", "pixel", declarations(dim, hlsl))
        compile_effect(SourceFile("ps.fx", text))
