"""Point lists and point sprites, as D3D9 draws them, on the GL path and in the reference renderer.

Each case draws points into an RGBA32F target on both paths and checks the pixels against
numbers worked out here (a sprite's texture coordinates from its top-left, sizes clamped by
PointSize_Min/Max, the visible part of a sprite whose centre is off-screen), and that the two
renderers agree exactly; the built-in particle cloud is checked for agreement over a whole
scene, and for being the same cloud every time.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from fxcompat.compiler import compile_effect
from fxcompat.content import MeshData, make_texture
from fxcompat.content.particles import describe_cloud, particle_cloud
from fxcompat.diagnostics import DiagnosticSink
from fxcompat.reference import render_reference
from fxcompat.runtime.effect import Effect
from fxcompat.runtime.render import RenderTarget
from fxcompat.runtime.states import restore_default_states
from fxcompat.scene import render_scene
from fxcompat.scene_file import load_scene
from fxcompat.source import SourceFile
from tests.conftest import ROOT
from tests.test_cli import run

SIZE = (64, 64)

# Points in clip space with a size each; the pixel shader shows its TEXCOORD0 (the sprite
# coordinate, or the vertex's without sprites) in red and green, with alpha 1.
SPRITE_FX = """\
struct SpriteOut {{ float4 Position : POSITION0; float Size : PSIZE0; float2 UV : TEXCOORD0; }};
SpriteOut SpriteVS(float4 p : POSITION0, float size : PSIZE0, float2 uv : TEXCOORD0)
{{
    SpriteOut o; o.Position = p; o.Size = size; o.UV = uv; return o;
}}
float4 SpritePS(float2 uv : TEXCOORD0) : COLOR0 {{ return float4(uv, 0.5, 1); }}
technique Sprites {{ pass P0 {{ {states}
    VertexShader = compile vs_2_0 SpriteVS(); PixelShader = compile ps_2_0 SpritePS(); }} }}
"""


def sprite_effect(ctx: Any, states: str = "PointSpriteEnable = true;") -> Effect:
    return Effect(compile_effect(SourceFile("sprites.fx", SPRITE_FX.format(states=states))), ctx)


def clip_points(
    pixels: list[tuple[float, float]],
    sizes: list[float],
    uvs: list[tuple[float, float]] | None = None,
) -> MeshData:
    """Points at pixel positions (x right, y down) of a SIZE target, in clip space."""
    width, height = SIZE
    clip = [(2 * x / width - 1, 1 - 2 * y / height, 0.5) for x, y in pixels]
    channels = {"PSIZE0": [[s] for s in sizes]}
    return MeshData(
        clip, np.zeros((0, 3), np.int32), uvs=uvs if uvs is not None else [(0.25, 0.75)] * len(
            pixels
        ), name="points", channels=channels, primitive="points",
    )  # fmt: skip


def gl_draw(ctx: Any, effect: Effect, mesh: MeshData, sprites: bool | None = None) -> np.ndarray:
    target = RenderTarget(ctx, SIZE, format="rgba32f")
    try:
        target.clear((0.0, 0.0, 0.0, 0.0))
        ctx.viewport = (0, 0, *SIZE)
        for effect_pass in effect.current_technique.passes:
            effect_pass.apply()
            effect_pass.draw(mesh, point_sprites=sprites)
            restore_default_states(ctx)
        return target.read().astype(np.float64)
    finally:
        target.release()


def both(ctx: Any, effect: Effect, mesh: MeshData, sprites: bool | None = None) -> np.ndarray:
    """The GL image, after checking the reference renderer draws the same pixels."""
    gl = gl_draw(ctx, effect, mesh, sprites)
    reference = render_reference(effect, mesh, SIZE, point_sprites=sprites)
    np.testing.assert_allclose(gl, reference, atol=1e-6, err_msg="GL and reference differ")
    return gl


def squares(image: np.ndarray) -> tuple[list[int], list[int]]:
    """The columns and rows the drawn pixels span."""
    rows, columns = np.nonzero(image[..., 3] != 0)
    return sorted(set(columns.tolist())), sorted(set(rows.tolist()))


def test_a_sprite_reads_its_texture_coordinates_from_its_top_left(ctx: Any) -> None:
    image = both(ctx, sprite_effect(ctx), clip_points([(32, 32)], [32]))
    columns, rows = squares(image)
    assert columns == list(range(16, 48)) and rows == list(range(16, 48))
    centres = (np.arange(16, 48) + 0.5 - 16) / 32  # (0, 0) at the square's top-left corner
    np.testing.assert_allclose(image[16:48, 16:48, 0], np.tile(centres, (32, 1)), atol=1e-6)
    np.testing.assert_allclose(
        image[16:48, 16:48, 1], np.tile(centres[:, None], (1, 32)), atol=1e-6
    )


CHECKER_FX = """\
texture Texture;
sampler Checker = sampler_state { Texture = (Texture); MinFilter = Point; MagFilter = Point;
    MipFilter = None; AddressU = Clamp; AddressV = Clamp; };
float4 CheckerVS(float4 p : POSITION0, out float size : PSIZE0) : POSITION0 { size = 40; return p; }
float4 CheckerPS(float2 uv : TEXCOORD0) : COLOR0 { return tex2D(Checker, uv); }
technique T { pass P { PointSpriteEnable = true;
    VertexShader = compile vs_2_0 CheckerVS(); PixelShader = compile ps_2_0 CheckerPS(); } }
"""


def test_a_checker_texture_on_one_big_sprite_has_texel_0_0_at_the_top_left(ctx: Any) -> None:
    effect = Effect(compile_effect(SourceFile("checker.fx", CHECKER_FX)), ctx)
    texels = np.zeros((2, 2, 4), np.uint8)
    texels[0, 0] = (255, 0, 0, 255)  # top-left red, top-right green, bottom-left blue
    texels[0, 1] = (0, 255, 0, 255)
    texels[1, 0] = (0, 0, 255, 255)
    texels[1, 1] = (255, 255, 255, 255)
    effect.parameters["Texture"].set_value(make_texture(texels))
    image = both(ctx, effect, clip_points([(32, 32)], [0]))
    quarter = {"top-left": image[14, 14], "top-right": image[14, 49], "bottom-left": image[49, 14]}
    assert quarter["top-left"].tolist() == [1.0, 0.0, 0.0, 1.0]
    assert quarter["top-right"].tolist() == [0.0, 1.0, 0.0, 1.0]
    assert quarter["bottom-left"].tolist() == [0.0, 0.0, 1.0, 1.0]
    assert squares(image) == (list(range(12, 52)), list(range(12, 52)))


def test_sizes_are_clamped_by_point_size_min_and_max(ctx: Any) -> None:
    effect = sprite_effect(ctx, "PointSpriteEnable = true; PointSize_Min = 4; PointSize_Max = 24;")
    for size, drawn in ((1.0, 4), (10.0, 10), (100.0, 24)):
        image = both(ctx, effect, clip_points([(32, 32)], [size]))
        columns, rows = squares(image)
        assert len(columns) == len(rows) == drawn, size


def test_the_pass_point_size_sizes_points_whose_shader_writes_none(ctx: Any) -> None:
    source = SourceFile("fixed.fx", (ROOT / "tests/corpus/points/point-states.fx").read_text())
    effect = Effect(compile_effect(source), ctx)
    effect.parameters["WorldViewProjection"].set_value(np.eye(4))
    mesh = clip_points([(20.5, 20.5), (40.5, 40.5)], [1, 1])
    image = both(ctx, effect, mesh)
    # PointSize = 6 clamped to PointSize_Max = 4 around pixel centres: [18.5, 22.5) covers the
    # centres of pixels 18-21 (the left edge is in, the right one out)
    assert squares(image) == ([18, 19, 20, 21, 38, 39, 40, 41], [18, 19, 20, 21, 38, 39, 40, 41])


def test_a_sprite_whose_centre_is_off_screen_draws_its_visible_part(ctx: Any) -> None:
    effect = sprite_effect(ctx, "PointSpriteEnable = true; PointSize_Max = 64;")
    image = both(ctx, effect, clip_points([(-4.0, 32.0), (32.0, 66.0)], [20, 12]))
    rows, columns = np.nonzero(image[..., 3] != 0)
    left = rows < 50
    assert sorted(set(columns[left].tolist())) == list(range(6))  # [-14, 6) on a 0.. target
    assert sorted(set(rows[~left].tolist())) == [60, 61, 62, 63]  # [60, 72), cut at 64
    # the left sprite's visible texture coordinates start 14 pixels into it
    np.testing.assert_allclose(image[32, 0, 0], (14.5) / 20, atol=1e-6)


def test_pixel_edges_follow_the_top_left_rule(ctx: Any) -> None:
    # a 4-pixel square centred on a pixel centre has its edges on pixel centres: the left and
    # top ones are in, the right and bottom ones out, as for triangles
    image = both(ctx, sprite_effect(ctx), clip_points([(16.5, 16.5)], [4]))
    assert squares(image) == ([14, 15, 16, 17], [14, 15, 16, 17])


def test_points_without_sprites_read_the_vertex_texture_coordinates(ctx: Any) -> None:
    effect = sprite_effect(ctx, "PointSize_Max = 64;")
    mesh = clip_points([(32, 32)], [8], uvs=[(0.25, 0.75)])
    flat = both(ctx, effect, mesh)  # no PointSpriteEnable, none from the host: XNA's default
    drawn = flat[..., 3] != 0
    assert drawn.sum() == 64
    assert np.all(flat[drawn] == [0.25, 0.75, 0.5, 1.0])
    sprites = both(ctx, effect, mesh, sprites=True)  # the host turns point sprites on
    assert np.ptp(sprites[sprites[..., 3] != 0][:, 0]) > 0.5


def test_the_pass_point_sprite_state_wins_over_the_host(ctx: Any) -> None:
    effect = sprite_effect(ctx, "PointSpriteEnable = false;")
    image = both(ctx, effect, clip_points([(32, 32)], [8]), sprites=True)
    assert np.all(image[image[..., 3] != 0][:, 0] == 0.25)


def test_triangles_after_points_draw_in_the_viewport_they_had(ctx: Any) -> None:
    """Drawing points widens the viewport for that draw only."""
    effect = sprite_effect(ctx)
    left_half = MeshData(
        [(-1, 1, 0.5), (0, 1, 0.5), (0, -1, 0.5), (-1, -1, 0.5)], [(0, 1, 2), (0, 2, 3)],
        uvs=[(1, 1)] * 4, channels={"PSIZE0": [[1]] * 4},
    )  # fmt: skip
    target = RenderTarget(ctx, SIZE, format="rgba32f")
    try:
        target.clear((0.0, 0.0, 0.0, 0.0))
        ctx.viewport = (0, 0, *SIZE)
        effect_pass = effect.current_technique.passes[0]
        effect_pass.apply()
        effect_pass.draw(clip_points([(48, 32)], [8]))
        effect_pass.draw(left_half)
        restore_default_states(ctx)
        image = target.read()
        assert ctx.viewport == (0, 0, *SIZE)
    finally:
        target.release()
    quad = np.all(image == [1.0, 1.0, 0.5, 1.0], axis=2)
    assert np.array_equal(np.nonzero(quad.any(axis=0))[0], np.arange(32))
    assert quad[:, :32].all()
    assert (image[28:36, 44:52, 3] > 0).all()  # the sprite, at (48, 32)


NO_TEXCOORD_FX = """\
float4 BareVS(float4 p : POSITION0, out float size : PSIZE0) : POSITION0 { size = 4; return p; }
float4 BarePS(float2 uv : TEXCOORD0) : COLOR0 { return float4(uv, 0, 1); }
technique T { pass P {
    VertexShader = compile vs_2_0 BareVS(); PixelShader = compile ps_2_0 BarePS(); } }
"""


def test_points_without_sprites_say_that_an_unwritten_texcoord_reads_zero(ctx: Any) -> None:
    effect = Effect(compile_effect(SourceFile("bare.fx", NO_TEXCOORD_FX)), ctx)
    gl_draw(ctx, effect, clip_points([(32, 32)], [4]))
    messages = [w.message for w in effect.warnings]
    assert any("draws points without point sprites" in m and "reads 0" in m for m in messages)
    assert not any("TEXCOORD0" in w.message for w in effect.compiled.warnings)


def test_a_nan_point_size_is_not_drawn_and_is_reported() -> None:
    effect = Effect(compile_effect(SourceFile("sprites.fx", SPRITE_FX.format(states=""))))
    sink = DiagnosticSink()
    image = render_reference(effect, clip_points([(32, 32)], [float("nan")]), SIZE, sink=sink)
    assert not image[..., 3].any()
    assert any("NaN PSIZE" in w.message for w in sink.warnings)


# ---- the particle cloud -----------------------------------------------------------------------

INPUTS = {"POSITION0": 3, "NORMAL0": 3, "COLOR0": 4, "TEXCOORD0": 1}


def test_the_particle_cloud_fills_every_input_and_is_the_same_every_time() -> None:
    cloud = particle_cloud(INPUTS)
    assert cloud.primitive == "points" and cloud.vertex_count == 256
    assert set(cloud.channels) == {"NORMAL0", "COLOR0", "TEXCOORD0"}
    assert cloud.channels["TEXCOORD0"].shape == (256, 1)
    assert np.linalg.norm(cloud.positions, axis=1).max() <= 0.8 + 1e-6
    speeds = np.linalg.norm(cloud.channels["NORMAL0"], axis=1)
    assert 0.2 - 1e-6 <= speeds.min() and speeds.max() <= 1.0 + 1e-6
    again = particle_cloud(INPUTS)
    for name in cloud.channels:
        np.testing.assert_array_equal(cloud.channels[name], again.channels[name])
    wider = particle_cloud({**INPUTS, "TEXCOORD1": 2, "PSIZE0": 1})
    np.testing.assert_array_equal(wider.channels["COLOR0"], cloud.channels["COLOR0"])
    assert 4 <= wider.channels["PSIZE0"].min() and wider.channels["PSIZE0"].max() <= 32
    assert describe_cloud(INPUTS).startswith("256 particles: POSITION0 positions in a ball")


def particle_scene(tmp_path: Path, renderer: str) -> Path:
    scene = tmp_path / f"particles-{renderer}.toml"
    scene.write_text(
        f'effect = "{(ROOT / "tests/corpus/points/particle-effect.fx").as_posix()}"\n'
        'technique = "TurningParticles"\n'
        f'[output]\nsize = [96, 96]\nrenderer = "{renderer}"\nformat = "npy"\n'
        "clear = [0, 0, 0, 1]\n"
        '[[model]]\npath = "particles"\n'
        "[parameters]\nViewportHeight = 48\n"
        "[textures]\n"
        f'Texture = "{(ROOT / "textures/brick_color.png").as_posix()}"\n',
        encoding="utf-8",
    )
    return scene


def test_the_particle_cloud_scene_agrees_on_gl_and_the_reference(ctx: Any, tmp_path: Path) -> None:
    # The scene names the repository's files by absolute path: outside its root (tmp_path).
    gl = render_scene(load_scene(particle_scene(tmp_path, "gl"), allow_outside=[ROOT]), ctx=ctx)
    reference = render_scene(
        load_scene(particle_scene(tmp_path, "reference"), allow_outside=[ROOT])
    )
    drawn = np.any(gl[..., :3] > 0.01, axis=2)
    assert 0.05 < drawn.mean() < 0.9, "the cloud should cover part of the image"
    difference = np.abs(gl.astype(np.float64) - reference)
    assert difference.mean() <= 0.5 / 255
    assert (difference.max(axis=2) > 4 / 255).mean() <= 0.01


def test_render_without_a_model_draws_the_particle_cloud_and_says_so(tmp_path: Path) -> None:
    out = tmp_path / "particles.png"
    effect = ROOT / "tests/corpus/points/particle-effect.fx"
    result = run("render", effect, "--size", "48x48", "-o", out)
    assert result.returncode == 0, result.stderr
    assert "no --model: the vertex shader writes PSIZE" in result.stderr
    assert "256 particles: POSITION0 positions in a ball" in result.stderr
    assert out.exists()


SCENE_FX = """\
float4x4 WorldViewProjection;
float4 DotVS(float4 position : POSITION0, inout float2 uv : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}
float4 DotPS(float2 uv : TEXCOORD0) : COLOR0 { return float4(uv, 0.5, 1); }
technique Dots { pass P { PointSize = 4;
    VertexShader = compile vs_2_0 DotVS(); PixelShader = compile ps_2_0 DotPS(); } }
"""


# Four vertices at (+-0.5, +-0.5) in clip space (the scene sets WorldViewProjection to the
# identity), so on a 64x64 target the points sit on pixel corners 16 and 48.
QUAD_OBJ = """\
v -0.5 0.5 0.5
v 0.5 0.5 0.5
v 0.5 -0.5 0.5
v -0.5 -0.5 0.5
vt 0 1
vt 1 1
vt 1 0
vt 0 0
f 1/1 2/2 3/3
f 1/1 3/3 4/4
"""


@pytest.mark.parametrize("primitive", ["points", "point_sprites"])
def test_a_scene_draws_a_model_as_points(ctx: Any, tmp_path: Path, primitive: str) -> None:
    (tmp_path / "dots.fx").write_text(SCENE_FX, encoding="utf-8")
    (tmp_path / "corners.obj").write_text(QUAD_OBJ, encoding="utf-8")
    scene = tmp_path / "points.toml"
    scene.write_text(
        'effect = "dots.fx"\n'
        '[output]\nsize = [64, 64]\nformat = "npy"\nclear = [0, 0, 0, 0]\nkeep_alpha = true\n'
        "[parameters]\nWorldViewProjection = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], "
        "[0, 0, 0, 1]]\n"
        f'[[model]]\npath = "corners.obj"\nprimitive = "{primitive}"\n',
        encoding="utf-8",
    )
    loaded = load_scene(scene)
    image = render_scene(loaded, ctx=ctx)
    reference = render_scene(dataclasses.replace(loaded, renderer="reference"))
    np.testing.assert_allclose(image, reference, atol=1e-6)
    # PointSize = 4 squares at the four corners, nothing else
    assert squares(image) == ([14, 15, 16, 17, 46, 47, 48, 49], [14, 15, 16, 17, 46, 47, 48, 49])
    red = image[14:18, 14:18, 0]
    if primitive == "point_sprites":  # the sprite's u across the square
        np.testing.assert_allclose(red, np.tile([0.125, 0.375, 0.625, 0.875], (4, 1)))
    else:  # the top-left vertex's own u
        assert np.all(red == 0.0) and np.all(image[14:18, 46:50, 0] == 1.0)
