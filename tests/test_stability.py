"""Numerical stability of shading, on both renderers: the values fxcompat defines where HLSL,
GLSL or IEEE leave them open, and the rasterizer's edge cases.

Each value case is an HLSL expression evaluated on the GL path (tests/conformance.py: one point
per sample into an RGBA32F target, in the pixel and the vertex shader) and by the reference
renderer (`evaluate_function`, float64 and float32), and both must give the value the table in
docs/reference.md ("Numerical stability") states. The geometric cases (two surfaces close
together near the far plane, triangles crossing the near and far planes, slivers) are drawn by
both renderers, which must cover the same pixels and interpolate the same values.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
import pytest

import fxcompat
from fxcompat.content import MeshData
from fxcompat.parse import parse
from fxcompat.preprocess import preprocess
from fxcompat.reference import evaluate_function, render_reference
from fxcompat.runtime import Effect, xna
from fxcompat.runtime.render import RenderTarget
from fxcompat.runtime.states import restore_default_states
from fxcompat.source import SourceFile
from fxcompat.typecheck import check
from tests.conformance import SIDE, STAGES, Inputs, evaluate

NAN, INF = float("nan"), float("inf")
ALL_BITS = 0xFFFFFFFF
# Special values are compared exactly (NaN equal to NaN, infinities by sign); ordinary results
# within a float32 rounding, which the GPU and the float32 reference both round to.
RTOL = 2e-7

Row = tuple[Any, Any, Any]  # (a, b, expected); a scalar stands for all four components


@dataclass(frozen=True)
class Values:
    name: str
    hlsl: str  # a float4 expression of the float4 inputs a and b
    rows: tuple[Row, ...]
    stages: tuple[str, ...] = STAGES


def _float4(value: Any) -> np.ndarray:
    return np.broadcast_to(np.asarray(value, dtype=np.float64), (4,))


VALUES = [
    # The zero vector stays zero (D3D9's nrm: 0 * rsq(0) is 0 there; GLSL: undefined, NaN on
    # llvmpipe); any other vector is x / length(x), NaN where a component is NaN or infinite.
    Values(
        "normalize-float4",
        "normalize(a)",
        (
            (0.0, 0, 0.0),
            (-0.0, 0, 0.0),
            ((3, 4, 0, 0), 0, (0.6, 0.8, 0, 0)),
            ((NAN, 1, 0, 0), 0, NAN),
            ((INF, 0, 0, 0), 0, (NAN, 0, 0, 0)),
        ),
    ),
    Values(
        "normalize-float3",
        "float4(normalize(a.xyz), 7)",
        (
            (0.0, 0, (0, 0, 0, 7)),
            ((0, -2, 0, 5), 0, (0, -1, 0, 7)),
            ((0, NAN, 0, 0), 0, (NAN, NAN, NAN, 7)),
        ),
    ),
    Values(
        "normalize-float2",
        "float4(normalize(a.xy), normalize(b.zw))",
        (((0, 0, 1, 1), (1, 1, 0, 0), (0, 0, 0, 0)), ((0, 3, 0, 0), (0, 0, 0, -5), (0, 1, 0, -1))),
    ),
    # A float normalizes to its sign, 0 staying 0; NaN and +-inf give NaN (inf / inf).
    Values(
        "normalize-float",
        "normalize(a.x).xxxx",
        ((0.0, 0, 0), (-0.0, 0, 0), (-3.0, 0, -1), (0.25, 0, 1), (NAN, 0, NAN), (INF, 0, NAN)),
    ),
    # HLSL's table: x < 0 is NaN, y == 0 is 1 (pow(0, 0) included), x == 0 gives 0 for y > 0 and
    # +inf for y < 0; a NaN operand gives NaN; the rest is exp2(y * log2(x)) in IEEE arithmetic.
    Values(
        "pow",
        "pow(a, b)",
        (
            (0.0, 0.0, 1.0),
            (0.0, 2.0, 0.0),
            (0.0, 0.5, 0.0),
            (0.0, -1.0, INF),
            (0.0, -0.5, INF),
            (-2.0, 2.0, NAN),
            (-2.0, 0.0, NAN),
            (-8.0, 1 / 3, NAN),
            (-INF, 2.0, NAN),
            (2.0, 0.0, 1.0),
            (INF, 0.0, 1.0),
            (INF, 2.0, INF),
            (INF, -2.0, 0.0),
            (2.0, INF, INF),
            (0.5, INF, 0.0),
            (2.0, -INF, 0.0),
            (1.0, INF, NAN),
            (NAN, 0.0, NAN),
            (NAN, 2.0, NAN),
            (2.0, NAN, NAN),
            (0.0, NAN, NAN),
            (1.0, NAN, NAN),
            (2.0, 3.0, 8.0),
            (9.0, 0.5, 3.0),
            (0.5, -2.0, 4.0),
        ),
    ),
    # `lit` raises n.h to the power m with pow's rules: lit(1, 0, 0) has specular pow(0, 0) = 1.
    Values(
        "lit-at-zero",
        "lit(a.x, a.y, b.x)",
        (
            ((1, 0, 0, 0), 0.0, (1, 1, 1, 1)),
            ((1, 0, 0, 0), 2.0, (1, 1, 0, 1)),
            ((-1, 0.5, 0, 0), 2.0, (1, 0, 0, 1)),
            ((0.5, 0.5, 0, 0), 2.0, (1, 0.5, 0.25, 1)),
        ),
    ),
    # D3D10's saturate: NaN is 0 (GLSL's clamp leaves NaN undefined; fx_saturate compares).
    Values(
        "saturate",
        "saturate(a)",
        (
            (NAN, 0, 0.0),
            (-NAN, 0, 0.0),
            (INF, 0, 1.0),
            (-INF, 0, 0.0),
            (-0.5, 0, 0.0),
            (0.25, 0, 0.25),
        ),
    ),
    # D3D10's min/max (IEEE minNum/maxNum): a NaN operand gives the other one, so clamp(NaN) is
    # the lower bound; sign(NaN) is 0. GLSL does not define these; llvmpipe computes D3D10's.
    Values(
        "min-max-clamp-sign-nan",
        "float4(min(a.x, b.x), max(a.x, b.x), clamp(a.x, -1, 1), sign(a.x))",
        (
            (NAN, 2.0, (2, 2, -1, 0)),
            (2.0, NAN, (2, 2, 1, 1)),
            (-3.0, NAN, (-3, -3, -1, -1)),
            (NAN, NAN, (NAN, NAN, -1, 0)),
        ),
    ),
    # IEEE division: x / 0 is +-inf by the sign of x, 0 / 0 and inf / inf are NaN; fmod(x, 0)
    # is NaN. (A varying's -0 reaches the pixel shader as +0, so zeros here are +0.)
    Values(
        "float-division",
        "float4(a.x / b.x, a.y / b.y, fmod(a.z, b.z), 1 / b.w)",
        (
            ((1, 0, 1, 0), (0, 0, 0, 0), (INF, NAN, NAN, INF)),
            ((-1, INF, INF, 0), (0, INF, 1, INF), (-INF, NAN, NAN, 0)),
            ((0, NAN, -7, 0), (3, 1, 2, -2), (0, NAN, -1, -0.5)),
        ),
    ),
    # int / 0 and int % 0 are -1 (all bits set, D3D10's udiv result), as fx_idiv/fx_imod make
    # them on the GL path; other quotients truncate toward zero.
    Values(
        "int-division",
        "float4((int)a.x / (int)b.x, (int)a.x % (int)b.x, (int2)a.zw / (int2)b.zw)",
        (
            ((7, 0, 7, -7), (0, 0, 0, 0), (-1, -1, -1, -1)),
            ((-7, 0, 0, 9), (0, 0, 0, 2), (-1, -1, -1, 4)),
            ((-7, 0, -7, 7), (2, 0, 2, -2), (-3, -1, -3, -3)),
        ),
    ),
    # uint / 0 and uint % 0 are 0xFFFFFFFF (D3D10's udiv); the GL path emits GLSL's `/` and `%`,
    # whose result GLSL does not define and llvmpipe computes as D3D10 does.
    Values(
        "uint-division",
        f"float4((uint)a.x / (uint)b.x == {ALL_BITS}, (uint)a.x % (uint)b.x == {ALL_BITS}, "
        "(uint)a.y / (uint)b.y, (uint)a.y % (uint)b.y)",
        (((7, 9, 0, 0), (0, 4, 0, 0), (1, 1, 2, 1)), ((0, 3, 0, 0), (0, 5, 0, 0), (1, 1, 0, 3))),
    ),
    # IEEE for the rest: sqrt and log of negatives are NaN, log(0) is -inf, rsqrt(0) is +inf.
    Values(
        "ieee-functions",
        "float4(sqrt(a.x), log(a.y), log2(a.z), rsqrt(a.w))",
        (((-1, 0, -1, 0), 0, (NAN, -INF, NAN, INF)), ((4, 1, 8, INF), 0, (2, 0, 3, 0))),
    ),
]


def _inputs(case: Values) -> tuple[Inputs, np.ndarray]:
    """The case's rows repeated to fill the harness's SIDE² samples, and the expected values."""
    count = SIDE * SIDE
    a, b, expected = (np.array([_float4(row[i]) for row in case.rows]) for i in range(3))
    take = np.arange(count) % len(case.rows)
    c = np.zeros((count, 4), np.float32)
    return Inputs(a[take].astype(np.float32), b[take].astype(np.float32), c), expected[take]


def _reference(case: Values, inputs: Inputs, float32: bool) -> np.ndarray:
    source = f"float4 Eval(float4 a, float4 b, float4 c) {{ return {case.hlsl}; }}"
    typed = check(parse(preprocess(SourceFile("stability.fx", source))))
    with np.errstate(all="ignore"):
        args = [np.asarray(x, dtype=np.float64) for x in (inputs.a, inputs.b, inputs.c)]
        result, _, _ = evaluate_function(typed, "Eval", list(args), float32=float32)
    return np.asarray(result, dtype=np.float64)


def _assert_values(got: np.ndarray, expected: np.ndarray, what: str) -> None:
    np.testing.assert_allclose(got, expected, rtol=RTOL, atol=0, equal_nan=True, err_msg=what)


@pytest.mark.parametrize(
    ("case", "stage"),
    [pytest.param(c, s, id=f"{c.name}-{s}") for c in VALUES for s in c.stages],
)
def test_gl_path_gives_the_defined_values(ctx: Any, case: Values, stage: str) -> None:
    inputs, expected = _inputs(case)
    got = evaluate(ctx, f"    return pack({case.hlsl});", stage, inputs)
    _assert_values(got.astype(np.float64), expected, f"{case.name} in the {stage} shader (GL)")


@pytest.mark.parametrize("float32", [False, True], ids=["float64", "float32"])
@pytest.mark.parametrize("case", VALUES, ids=[c.name for c in VALUES])
def test_reference_gives_the_defined_values(case: Values, float32: bool) -> None:
    inputs, expected = _inputs(case)
    _assert_values(_reference(case, inputs, float32), expected, f"{case.name} (reference)")


def test_a_vector_too_small_to_square_in_float32_normalizes_to_zero(ctx: Any) -> None:
    # |v|^2 underflows float32 below about 1e-19: zero on the GL path and in the float32
    # reference, while float64 still finds the direction.
    case = Values("tiny", "normalize(a)", (((1e-30, 0, 0, 0), 0, 0.0),))
    inputs, expected = _inputs(case)
    _assert_values(evaluate(ctx, "    return pack(normalize(a));", "pixel", inputs), expected, "GL")
    _assert_values(_reference(case, inputs, float32=True), expected, "float32 reference")
    np.testing.assert_allclose(_reference(case, inputs, float32=False)[:, 0], 1.0)


# ---- the rasterizer: both renderers draw the same meshes ----------------------------------

SHADERS = """
float4x4 WorldViewProjection;
struct VSOut { float4 Position : POSITION0; float4 Color : COLOR0; float3 World : TEXCOORD0; };
VSOut VS(float4 p : POSITION0, float4 color : COLOR0)
{
    VSOut o;
    o.Position = mul(p, WorldViewProjection);
    o.Color = color;
    o.World = p.xyz;
    return o;
}
float4 Colour(VSOut i) : COLOR0 { return i.Color; }
float4 World(VSOut i) : COLOR0 { return float4(i.World, 1); }
technique LessEqual { pass P { CullMode = None; VertexShader = compile vs_3_0 VS();
                               PixelShader = compile ps_3_0 Colour(); } }
technique Less { pass P { CullMode = None; ZFunc = Less; VertexShader = compile vs_3_0 VS();
                          PixelShader = compile ps_3_0 Colour(); } }
technique Count { pass P { CullMode = None; ZEnable = false; AlphaBlendEnable = true;
                           SrcBlend = One; DestBlend = One; VertexShader = compile vs_3_0 VS();
                           PixelShader = compile ps_3_0 Colour(); } }
technique Positions { pass P { CullMode = None; VertexShader = compile vs_3_0 VS();
                               PixelShader = compile ps_3_0 World(); } }
"""
NEAR, FAR = 0.1, 100.0
DEPTH_STEP = 1 / ((1 << 24) - 1)  # one step of the 24-bit depth buffer both renderers keep
SIZE = (64, 64)


def _perspective() -> np.ndarray:
    """The eye at the origin looking down -z, 90 degrees, near 0.1 and far 100 (XNA's)."""
    view = xna.create_look_at((0, 0, 0), (0, 0, -1), (0, 1, 0))
    return np.asarray(view @ xna.create_perspective_field_of_view(np.pi / 2, 1.0, NEAR, FAR))


def _effect(ctx: Any, technique: str, transform: np.ndarray) -> Effect:
    effect = Effect(fxcompat.compile_effect(SourceFile("stability.fx", SHADERS)), ctx)
    effect.current_technique = effect.techniques[technique]
    effect.parameters["WorldViewProjection"].set_value(transform)
    return effect


def _render_both(
    ctx: Any,
    technique: str,
    mesh: MeshData,
    transform: np.ndarray | None = None,
    size: tuple[int, int] = SIZE,
) -> tuple[np.ndarray, np.ndarray]:
    """(GL, float64 reference) images of `mesh`, each into a cleared RGBA32F target."""
    effect = _effect(ctx, technique, _perspective() if transform is None else transform)
    target = RenderTarget(ctx, size, format="rgba32f")
    try:
        target.clear((0.0, 0.0, 0.0, 0.0))
        ctx.viewport = (0, 0, *size)
        for effect_pass in effect.current_technique.passes:
            effect_pass.apply()
            effect_pass.draw(mesh)
            restore_default_states(ctx)
        gl = target.read().astype(np.float64)
    finally:
        target.release()
    return gl, render_reference(effect, mesh, size)


def _coloured(*parts: tuple[list[Any], Any]) -> MeshData:
    """One mesh of triangle lists (3 corners each), each list in one RGBA colour, in order."""
    positions = [p for corners, _ in parts for p in corners]
    colours = [colour for corners, colour in parts for _ in corners]
    return MeshData(positions, np.arange(len(positions)).reshape(-1, 3), colors=colours)


def _facing_quad(distance: float) -> list[Any]:
    """Two triangles facing the eye at `distance`, wider than the view there."""
    h = 1.3 * distance
    a, b, c, d = (-h, h, -distance), (h, h, -distance), (h, -h, -distance), (-h, -h, -distance)
    return [a, b, c, a, c, d]


def depth_step_distance(distance: float) -> float:
    """How far apart two surfaces at `distance` are when their depths z/w differ by one step
    of the 24-bit buffer: d(z/w)/dd = f n / ((f - n) d^2) for D3D's [0, 1] depth."""
    return DEPTH_STEP * (FAR - NEAR) * distance**2 / (FAR * NEAR)


RED, BLUE = (1.0, 0.0, 0.0, 1.0), (0.0, 0.0, 1.0, 1.0)
DISTANCES = (20.0, 61.7, 95.0, 99.3)  # view units, 0.1-100 depth range: the far end


def _near_wins(
    ctx: Any, technique: str, distance: float, steps: float, near_first: bool
) -> tuple[np.ndarray, np.ndarray]:
    """Per pixel, whether the nearer of two facing quads `steps` depth steps apart shows."""
    near = distance - steps * depth_step_distance(distance)
    parts = [(_facing_quad(near), RED), (_facing_quad(distance), BLUE)]
    gl, reference = _render_both(ctx, technique, _coloured(*(parts if near_first else parts[::-1])))
    assert (gl[..., 3] > 0.999).all() and (reference[..., 3] > 0.999).all()
    return gl[..., 0] > 0.5, reference[..., 0] > 0.5


@pytest.mark.parametrize("distance", DISTANCES)
@pytest.mark.parametrize("technique", ["LessEqual", "Less"])
def test_surfaces_three_depth_steps_apart_resolve_on_both(
    ctx: Any, technique: str, distance: float
) -> None:
    # llvmpipe's float32 transform and D3D-to-GL depth remap cost about one step, so the GL
    # path resolves from 3 steps; the reference (float64, rounded once) from just over 1.
    for near_first in (True, False):
        gl, reference = _near_wins(ctx, technique, distance, 3.0, near_first)
        assert gl.all() and reference.all(), f"near first: {near_first}"
        _, reference = _near_wins(ctx, technique, distance, 1.1, near_first)
        assert reference.all(), f"reference at 1.1 steps, near first: {near_first}"


@pytest.mark.parametrize("distance", DISTANCES)
def test_coplanar_surfaces_resolve_by_the_depth_function(ctx: Any, distance: float) -> None:
    # Equal depths: LessEqual (XNA's default) lets the later draw win, Less the earlier one.
    for near_first in (True, False):
        later_wins = _near_wins(ctx, "LessEqual", distance, 0.0, near_first)
        earlier_wins = _near_wins(ctx, "Less", distance, 0.0, near_first)
        for shown in later_wins:
            assert (~shown).all() if near_first else shown.all()
        for shown in earlier_wins:
            assert shown.all() if near_first else (~shown).all()


WHITE = np.ones(4)
# Triangles crossing the clip volume's planes, in view space (the eye at the origin, -z ahead).
CROSSING: dict[str, list[Any]] = {
    "floor-from-behind-the-eye": [(-30, -1, 6), (30, -1, 6), (0, -1, -60)],
    "vertex-on-the-eye-plane": [(0, -1, 0), (5, -1, -5), (-5, -1, -5)],
    "vertex-behind-above": [(2, 2, 5), (1, -1, -3), (-1, -1, -3)],
    "two-vertices-behind": [(-3, 1, 4), (3, 1, 4), (0, -1, -2)],
    "all-behind": [(0, 0, 5), (5, -1, 5), (-5, -1, 5)],
    "crossing-the-far-plane": [(-50, -10, -50), (50, -10, -50), (0, -10, -200)],
    "just-inside-the-far-plane": [(-300, -300, -99.5), (300, -300, -99.5), (0, 300, -99.5)],
    "just-beyond-the-far-plane": [(-300, -300, -100.5), (300, -300, -100.5), (0, 300, -100.5)],
}
# Interpolated view-space positions: float32 on the GL path (positions up to 60 units).
POSITION_RTOL, POSITION_ATOL = 1e-5, 1e-4


@pytest.mark.parametrize("name", list(CROSSING))
def test_triangles_crossing_the_clip_planes_are_clipped_alike(ctx: Any, name: str) -> None:
    corners = CROSSING[name]
    gl, reference = _render_both(ctx, "Positions", _coloured((corners, WHITE)))
    covered = gl[..., 3] > 0
    np.testing.assert_array_equal(covered, reference[..., 3] > 0)
    expect_pixels = {"all-behind": 0, "just-beyond-the-far-plane": 0}.get(name)
    if expect_pixels is None:
        assert covered.sum() > 50
    else:
        assert covered.sum() == expect_pixels
    np.testing.assert_allclose(
        gl[covered], reference[covered], rtol=POSITION_RTOL, atol=POSITION_ATOL
    )
    # Every interpolated point lies in front of the near plane.
    assert (gl[covered][:, 2] <= -NEAR * (1 - 1e-4)).all()


def _fan(count: int) -> list[Any]:
    """`count` slivers around a point off the pixel grid, reaching 0.9 of the way out (NDC)."""
    angles = np.linspace(0, 2 * np.pi, count + 1)
    centre = np.array([0.013, -0.021, 0.5])
    ring = np.stack([centre[0] + 0.9 * np.cos(angles), centre[1] + 0.9 * np.sin(angles)], 1)
    ring = np.column_stack([ring, np.full(count + 1, 0.5)])
    return [p for i in range(count) for p in (centre, ring[i], ring[i + 1])]


def _needles(count: int, seed: int) -> list[Any]:
    """Random triangles 0.2-1 long and 0.001-0.03 wide (NDC: 6-32 pixels by 0.03-1)."""
    rng = np.random.default_rng(seed)
    start = rng.uniform(-0.9, 0.9, (count, 2))
    direction = rng.normal(size=(count, 2))
    direction /= np.linalg.norm(direction, axis=1, keepdims=True)
    length = rng.uniform(0.2, 1.0, (count, 1))
    width = rng.uniform(0.001, 0.03, (count, 1))
    across = np.stack([-direction[:, 1], direction[:, 0]], 1)
    corners = np.stack(
        [start, start + direction * length, start + direction * length / 2 + across * width], 1
    )
    flat = corners.reshape(-1, 2)
    return list(np.column_stack([flat, np.full(len(flat), 0.5)]))


def _counts(image: np.ndarray, unit: float) -> np.ndarray:
    return np.rint(image[..., 0] / unit).astype(int)


@pytest.mark.parametrize("name", ["fan", "needles"])
def test_slivers_cover_the_same_pixels_on_both(ctx: Any, name: str) -> None:
    # Clip-space positions (identity transform); each triangle adds `unit` where it covers.
    # Both snap vertices to 1/256 pixel and apply the top-left rule at pixel centres, so the
    # fan's 200 slivers cover each pixel once and the needles count the same everywhere.
    unit = 1 / 64
    corners = _fan(200) if name == "fan" else _needles(300, seed=3)
    gl, reference = _render_both(ctx, "Count", _coloured((corners, (unit, 0, 0, unit))), np.eye(4))
    np.testing.assert_array_equal(_counts(gl, unit), _counts(reference, unit))
    if name == "fan":
        assert set(np.unique(_counts(gl, unit))) == {0, 1}
        assert (_counts(gl, unit) == 1).sum() > 2000
    else:
        assert (_counts(gl, unit) > 0).sum() > 1000


def test_degenerate_triangles_cover_nothing_on_both(ctx: Any) -> None:
    collinear = [(-0.5, -0.5, 0.5), (0.0, 0.0, 0.5), (0.5, 0.5, 0.5)]
    repeated = [(0.2, 0.3, 0.5), (0.2, 0.3, 0.5), (0.6, -0.2, 0.5)]
    gl, reference = _render_both(ctx, "Count", _coloured((collinear + repeated, WHITE)), np.eye(4))
    assert not gl.any() and not reference.any()


def test_a_perspective_sliver_interpolates_alike(ctx: Any) -> None:
    # A needle from 2 to 40 units away, under a pixel wide at its far end. Its barycentrics are
    # ill-conditioned: llvmpipe's float32 plane equations lose digits (4.5e-5 relative at most
    # here, 30 times its error on the wide triangles above); the float64 reference does not.
    corners = [(-1.5, -1, -2), (8, -1, -40), (8, -0.2, -40)]
    gl, reference = _render_both(ctx, "Positions", _coloured((corners, WHITE)), size=(256, 256))
    covered = gl[..., 3] > 0
    np.testing.assert_array_equal(covered, reference[..., 3] > 0)
    assert covered.sum() > 20
    np.testing.assert_allclose(gl[covered], reference[covered], rtol=2e-4, atol=1e-4)
