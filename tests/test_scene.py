"""Scene files: what a lab's TOML file renders, and how each mistake in one is reported."""

from __future__ import annotations

import re
import shutil
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from PIL import Image

from fxcompat.cli import main
from fxcompat.content import ModelProcessorOptions
from fxcompat.diagnostics import FxError
from fxcompat.png import DEFAULT_PNG_COMPRESSION, png_bytes
from fxcompat.runtime import CORNFLOWER_BLUE, xna
from fxcompat.scene import load_content, render_scene, transform_values
from fxcompat.scene_file import BASIC_EFFECT, compose_world, load_scene, numeric_value
from tests.conftest import ROOT

SIDE = 32

# Draws each model with its own transform and shows its UVs; `Offset` and `Flag` are extra
# parameters for value tests.
UV_FX = """\
float4x4 WorldViewProjection;
float4 Offset = float4(0, 0, 0, 0);
bool Flag = false;
struct VSOut { float4 Position : POSITION0; float2 UV : TEXCOORD0; };
VSOut VS(float4 position : POSITION0, float2 uv : TEXCOORD0)
{
    VSOut output;
    output.Position = mul(position, WorldViewProjection);
    output.UV = uv;
    return output;
}
float4 PS(VSOut input) : COLOR0
{
    if (Flag) return float4(1, 0, 1, 1);
    return float4(input.UV, 0, 1) + Offset;
}
technique Show
{
    pass P0 { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS(); }
}
"""

NORMAL_MAP_SCENE = f"""\
effect = "effects/NormalMap.fx"

[output]
size = [{SIDE}, 24]

[[model]]
path = "sphere"

[parameters]
AmbientIntensity = 0.2

[textures]
ColorMap = "textures/brick_color.png"
NormalMap = "textures/brick_normal.png"
"""


@pytest.fixture()
def lab(tmp_path: Path) -> Path:
    """A lab directory: copies of the repository's effects, textures and models (a scene
    reads only inside its root: links out of it are refused), and uv.fx."""
    for name in ("effects", "textures", "models"):
        shutil.copytree(ROOT / name, tmp_path / name)
    (tmp_path / "uv.fx").write_text(UV_FX)
    return tmp_path


def write(lab: Path, text: str, name: str = "scene.toml") -> Path:
    path = lab / name
    path.write_text(text)
    return path


def uv_scene(models: str, extra: str = "") -> str:
    return f'effect = "uv.fx"\n[output]\nsize = [{SIDE}, {SIDE}]\nformat = "npy"\n{extra}{models}'


def pixel_centres(side: int = SIDE) -> np.ndarray:
    """(side, side, 2): the D3D UV of each pixel's centre, row 0 the top."""
    centre = (np.arange(side) + 0.5) / side
    u, v = np.meshgrid(centre, centre)
    return np.stack([u, v], axis=-1)


# ---- what a scene renders ----------------------------------------------------------------------


def test_a_scene_renders_the_same_pixels_as_the_equivalent_options(
    ctx: Any, lab: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    scene = write(lab, NORMAL_MAP_SCENE)
    assert main(["render", str(scene), "-o", str(lab / "scene.png")]) == 0
    options = [
        *("render", str(lab / "effects" / "NormalMap.fx"), "--model", "sphere"),
        *("--texture", f"ColorMap={lab / 'textures' / 'brick_color.png'}"),
        *("--texture", f"NormalMap={lab / 'textures' / 'brick_normal.png'}"),
        *("--set", "AmbientIntensity=0.2", "--size", f"{SIDE}x24"),
        *("-o", str(lab / "options.png")),
    ]
    assert main(options) == 0
    from_scene = np.asarray(Image.open(lab / "scene.png"))
    from_options = np.asarray(Image.open(lab / "options.png"))
    assert from_scene.shape == (24, SIDE, 4)
    np.testing.assert_array_equal(from_scene, from_options)
    assert tuple(from_scene[0, 0]) == (100, 149, 237, 255)  # CornflowerBlue, made opaque
    assert np.abs(from_scene[12, 16, :3].astype(int) - [100, 149, 237]).sum() > 60  # the sphere


def test_quads_cover_the_target_with_uv_origin_top_left(ctx: Any, lab: Path) -> None:
    image = render_scene(load_scene(write(lab, uv_scene('[[model]]\npath = "quad"\n'))), ctx=ctx)
    assert image.shape == (SIDE, SIDE, 4) and image.dtype == np.float32
    np.testing.assert_allclose(image[..., :2], pixel_centres(), atol=1e-5)
    np.testing.assert_array_equal(image[..., 2:], np.broadcast_to([0, 1], (SIDE, SIDE, 2)))


def test_two_models_appear_where_their_transforms_put_them(ctx: Any, lab: Path) -> None:
    # Without a camera the quads are in clip space: the first fills the top-left quarter, the
    # second (the same transform written as a world matrix, moved right and down) the
    # bottom-right one; the other quarters keep the clear colour.
    models = """\
[[model]]
path = "quad"
scale = 0.5
translation = [-0.5, 0.5, 0]
[[model]]
path = "quad"
world = [[0.5, 0, 0, 0], [0, 0.5, 0, 0], [0, 0, 1, 0], [0.5, -0.5, 0, 1]]
"""
    clear = "clear = [0.25, 0.25, 0.25, 0.25]\nkeep_alpha = true\n"
    image = render_scene(load_scene(write(lab, uv_scene(models, clear))), ctx=ctx)
    half = SIDE // 2
    quarter_uvs = pixel_centres(half)
    np.testing.assert_allclose(image[:half, :half, :2], quarter_uvs, atol=1e-5)
    np.testing.assert_allclose(image[half:, half:, :2], quarter_uvs, atol=1e-5)
    for rows, columns in ((slice(0, half), slice(half, None)), (slice(half, None), slice(0, half))):
        np.testing.assert_array_equal(image[rows, columns], 0.25)


def test_each_model_gets_its_world_seen_through_the_camera(ctx: Any, lab: Path) -> None:
    # Two small spheres left and right of the origin, seen by a camera up and back: each
    # covers the pixel its centre projects to, and the middle of the image stays clear.
    text = uv_scene(
        '[[model]]\npath = "sphere"\nscale = 0.3\ntranslation = [-1, 0, 0]\n'
        '[[model]]\npath = "sphere"\nscale = 0.3\ntranslation = [1, 0.5, 0]\n',
        "clear = [0, 0, 1, 1]\n[camera]\nposition = [0, 1, 4]\nfov_degrees = 60\n",
    )
    image = render_scene(load_scene(write(lab, text)), ctx=ctx)
    view = xna.create_look_at((0, 1, 4), (0, 0, 0), (0, 1, 0))
    projection = xna.create_perspective_field_of_view(np.radians(60), 1.0, 0.1, 100.0)
    for centre in ([-1, 0, 0], [1, 0.5, 0]):
        x, y, _, w = xna.transform([centre], view @ projection)[0]
        column, row = int((x / w + 1) / 2 * SIDE), int((1 - y / w) / 2 * SIDE)
        assert image[row, column, 2] == 0, (centre, row, column)  # drawn (blue is 0 there)
    np.testing.assert_array_equal(image[SIDE // 2, SIDE // 2], [0, 0, 1, 1])


def test_parameters_in_the_scene_win_over_the_transforms(ctx: Any, lab: Path) -> None:
    extra = (
        "[parameters]\nWorldViewProjection = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], "
        "[0, 0, 0, 1]]\nOffset = [0, 0, 2.5, 0]\n"
    )
    models = '[[model]]\npath = "quad"\nscale = 0.25\n'
    image = render_scene(load_scene(write(lab, uv_scene(models, extra))), ctx=ctx)
    np.testing.assert_allclose(image[..., :2], pixel_centres(), atol=1e-5)  # full target
    np.testing.assert_array_equal(image[..., 2], 2.5)  # unclamped in npy


def test_the_documented_example_renders(ctx: Any, lab: Path) -> None:
    docs = (ROOT / "docs" / "scenes.md").read_text()
    example = re.search(r"```toml\n(.*?)```", docs, re.S)
    assert example is not None
    scene = load_scene(write(lab, example.group(1), "lab.toml"))
    assert [str(m.source) for m in scene.models] == [str(lab / "models" / "sphere.obj"), "torus"]
    image = render_scene(scene, ctx=ctx)
    height, width = image.shape[:2]
    background = np.array([100, 149, 237, 255])
    row = image[height // 2]
    drawn = (row != background).any(axis=1)
    assert drawn[width // 4]  # the sphere's middle, on the left
    assert drawn[width // 2 + 16 :].any() and not drawn[width // 2]  # the torus, right


# ---- the transform parameters --------------------------------------------------------------------


def test_compose_world_scales_then_turns_about_x_y_z_then_moves() -> None:
    expected = (
        np.diag([2.0, 3.0, 4.0, 1.0])
        @ xna.create_rotation_x(np.radians(30))
        @ xna.create_rotation_y(np.radians(45))
    )
    expected[3, :3] = [1, 2, 3]
    np.testing.assert_allclose(compose_world((2, 3, 4), (30, 45, 0), (1, 2, 3)), expected)
    turned = compose_world((1, 1, 1), (0, 0, 90), (0, 0, 0))
    np.testing.assert_allclose(xna.transform([[1, 0, 0]], turned)[0], [0, 1, 0, 1], atol=1e-12)


def test_transform_values_follow_xna_products_and_inverses() -> None:
    world = compose_world((1, 2, 1), (0, 0, 30), (0.5, 0, 0))
    values = transform_values(world, load_camera_defaults(), (64, 32))
    view, projection = values["VIEW"], values["PROJECTION"]
    np.testing.assert_allclose(values["WORLDVIEWPROJECTION"], world @ view @ projection)
    np.testing.assert_allclose(values["WORLDINVERSE"] @ world, np.eye(4), atol=1e-12)
    # Normals under the non-uniform scale: n * (W^-1)^T stays perpendicular to the surface.
    tangent, normal = np.array([1.0, 0, 0, 0]), np.array([0, 1.0, 0, 0])
    moved = tangent @ world, normal @ values["WORLDINVERSETRANSPOSE"]
    assert abs(moved[0] @ moved[1]) < 1e-12
    np.testing.assert_allclose(projection[1, 1] / projection[0, 0], 2.0)  # aspect 64 / 32
    np.testing.assert_array_equal(values["EYEPOSITION"], [0, 0, 3])
    clip = transform_values(world, None, (64, 32))
    np.testing.assert_array_equal(clip["WORLDVIEWPROJECTION"], world)
    assert "EYEPOSITION" not in clip


SEMANTICS_FX = """\
float4x4 Transform : WORLDVIEWPROJECTION;
float3x3 NormalMatrix : WORLDINVERSETRANSPOSE;
float4 Eye : CAMERAPOSITION;
float4 VS(float4 position : POSITION0) : POSITION0 { return mul(position, Transform); }
float4 PS() : COLOR0 { return float4(mul(float3(0, 1, 0), NormalMatrix).y, Eye.z, Eye.w, 1); }
technique T { pass P0 { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS(); } }
"""


def test_transform_parameters_are_found_by_semantic_and_fitted_to_their_type(
    ctx: Any, lab: Path
) -> None:
    # A float3x3 takes the upper-left of the inverse transpose (y scaled by 2 -> 1/2), a
    # float4 camera position gets w = 1.
    (lab / "semantics.fx").write_text(SEMANTICS_FX)
    text = 'effect = "semantics.fx"\n[output]\nsize = [8, 8]\nformat = "npy"\n'
    text += '[camera]\nposition = [0, 0, 4]\n[[model]]\npath = "quad"\nscale = [1, 2, 1]\n'
    image = render_scene(load_scene(write(lab, text)), ctx=ctx)
    np.testing.assert_allclose(image[4, 4], [0.5, 4, 1, 1])


def load_camera_defaults() -> Any:
    from fxcompat.scene_file import Camera

    return Camera()


def test_numeric_values_keep_the_shape_they_were_written_in() -> None:
    assert numeric_value(True).shape == ()  # type: ignore[union-attr]
    assert numeric_value([[1, 2], [3, 4]]).tolist() == [[1, 2], [3, 4]]  # type: ignore[union-attr]
    for bad in ("1", [], [1, [2]], [[1, 2], [3]], float("inf"), {"a": 1}, None):
        assert numeric_value(bad) is None, bad


# ---- mistakes ----------------------------------------------------------------------------------

GOOD_HEAD = 'effect = "uv.fx"\n'
QUAD = '[[model]]\npath = "quad"\n'

# (scene text, line, column, a phrase of the message): each is found by load_scene.
LOAD_ERRORS = [
    (GOOD_HEAD + QUAD + 'scale = "big\n', 4, 13, "not valid TOML: illegal character"),
    (GOOD_HEAD + GOOD_HEAD + QUAD, 2, 17, "not valid TOML: cannot overwrite a value"),
    (GOOD_HEAD + QUAD + "[modle]\n", 4, 2, "unknown key 'modle' at the top of the scene"),
    (GOOD_HEAD + "[output]\nsise = [1, 1]\n" + QUAD, 3, 1, "(did you mean 'size'?)"),
    (GOOD_HEAD + QUAD + QUAD + "  turn = 1\n", 6, 3, "unknown key 'turn' in [[model]] #2"),
    (GOOD_HEAD + "camera = { position = [0, 0, 2], fov = 1 }\n" + QUAD, 2, 34, "'fov'"),
    (GOOD_HEAD + QUAD + "[camera]\nfov_degrees = 180\n", 5, 1, "fov_degrees must be in (0, 180)"),
    (GOOD_HEAD + QUAD + "[camera]\nnear = 2\nfar = 1\n", 6, 1, "far must be greater than near"),
    (GOOD_HEAD + QUAD + "[camera]\nup = [0, 0, 3]\n", 5, 1, "up must not be zero or point"),
    (GOOD_HEAD + QUAD + "[camera]\nposition = [1, 2]\n", 5, 1, "must be a list of 3 numbers"),
    (GOOD_HEAD + "[output]\nsize = [32, 0]\n" + QUAD, 3, 1, "size must be [width, height]"),
    (GOOD_HEAD + '[output]\nformat = "jpg"\n' + QUAD, 3, 1, "must be 'png' or 'npy', not \"jpg\""),
    (GOOD_HEAD + "[output]\nkeep_alpha = 1\n" + QUAD, 3, 1, "must be true or false, not 1"),
    (GOOD_HEAD + "[output]\nclear = [1, 1, 1]\n" + QUAD, 3, 1, "must be a list of 4 numbers"),
    (
        GOOD_HEAD + QUAD + "[processor]\ngenerate_tangent_frames = true\n",
        5,
        1,
        "unknown key 'generate_tangent_frames' in [processor] (did you mean "
        "'GenerateTangentFrames'",
    ),
    (
        GOOD_HEAD + QUAD + '[processor]\n"Premultiply Vertex" = false\n',
        5,
        1,
        "(did you mean 'PremultiplyVertexColors'?)",
    ),
    (
        GOOD_HEAD + QUAD + "[processor]\nColorKeyColor = [255, 0, 255]\n",
        5,
        1,
        "[processor] ColorKeyColor must be [r, g, b, a], four whole numbers from 0 to 255, not "
        "[255, 0, 255]",
    ),
    (GOOD_HEAD + QUAD + "[processor]\nScale = 0\n", 5, 1, "Scale must be a finite number other"),
    (
        GOOD_HEAD + QUAD + "[processor]\nSwapWindingOrder = 1\n",
        5,
        1,
        "must be true or false, not 1",
    ),
    (GOOD_HEAD + QUAD + '[processor]\nTextureFormat = "DxtCompressed"\n', 5, 1, "not DXT-compress"),
    (GOOD_HEAD + "processor = 3\n" + QUAD, 2, 1, "must be a table of XNA ModelProcessor"),
    (GOOD_HEAD, 1, 1, "the scene has no model"),
    ('effect = "gone.fx"\n' + QUAD, 1, 1, "'effect': no such file"),
    (GOOD_HEAD + '[[model]]\npath = "gone.obj"\n', 3, 1, "[[model]] #1 path: no such file"),
    (GOOD_HEAD + "[[model]]\nscale = 2\n", 2, 3, "[[model]] #1 has no 'path'"),
    (GOOD_HEAD + '[model]\npath = "quad"\n', 2, 2, "'model' must be an array of tables"),
    (GOOD_HEAD + QUAD + "scale = 2\nworld = [[1]]\n", 4, 1, "has both 'world' and 'scale'"),
    (GOOD_HEAD + QUAD + "world = [[1, 0], [0, 1]]\n", 4, 1, "must be a 4x4 matrix"),
    (GOOD_HEAD + QUAD + "rotation_degrees = 90\n", 4, 1, "must be a list of 3 numbers"),
    (GOOD_HEAD + QUAD + 'primitive = "lines"\n', 4, 1, "must be 'triangles' or 'points' or"),
    (
        GOOD_HEAD + '[[model]]\npath = "particles"\nprimitive = "triangles"\n',
        4,
        1,
        "the particles model is a point list; it has no triangles",
    ),
    (GOOD_HEAD + QUAD + '[textures]\nMap = "gone.png"\n', 5, 1, "[textures] Map: no such file"),
    (GOOD_HEAD + QUAD + '[parameters]\nMap = "a.png"\n', 5, 1, "a texture's image goes in"),
    (GOOD_HEAD + QUAD + "[parameters]\nM = [[1, 2], [3]]\n", 5, 1, "or a list of rows for"),
    (GOOD_HEAD + QUAD + "[defines]\nFAST = true\n", 5, 1, "must be a string or a number"),
    (GOOD_HEAD + 'include_dirs = ["nowhere"]\n' + QUAD, 2, 1, "no such directory"),
    (GOOD_HEAD + "technique = 3\n" + QUAD, 2, 1, "'technique' must be a string, not 3"),
]


@pytest.mark.parametrize("text, line, col, phrase", LOAD_ERRORS)
def test_each_mistake_is_located_in_the_scene_file(
    lab: Path, text: str, line: int, col: int, phrase: str
) -> None:
    scene = write(lab, text)
    with pytest.raises(FxError) as raised:
        load_scene(scene)
    message = str(raised.value)
    assert message.startswith(f"{scene}({line},{col}): error "), message
    assert phrase in message.splitlines()[0], message


def test_an_unknown_key_lists_the_keys_allowed_and_shows_the_line(lab: Path) -> None:
    scene = write(lab, GOOD_HEAD + QUAD + "[output]\nsize = [8, 8]\nalpha = true\n")
    with pytest.raises(FxError) as raised:
        load_scene(scene)
    first, source, caret = str(raised.value).splitlines()
    assert first.endswith(
        "unknown key 'alpha' in [output] (did you mean 'keep_alpha'?); "
        "the keys allowed there are size, format, clear, keep_alpha, samples, renderer, "
        "png_compression"
    )
    assert (source.strip(), caret.strip()) == ("alpha = true", "^~~~~")


def test_an_unknown_processor_key_lists_xnas_property_names(lab: Path) -> None:
    scene = write(lab, GOOD_HEAD + QUAD + "[processor]\nScael = 2\n")
    with pytest.raises(FxError) as raised:
        load_scene(scene)
    first, source, caret = str(raised.value).splitlines()
    assert first.endswith(
        "unknown key 'Scael' in [processor] (did you mean 'Scale'?); its keys are XNA's "
        "ModelProcessor property names: ColorKeyColor, ColorKeyEnabled, DefaultEffect, "
        "GenerateMipmaps, GenerateTangentFrames, PremultiplyTextureAlpha, "
        "PremultiplyVertexColors, ResizeTexturesToPowerOfTwo, RotationX, RotationY, RotationZ, "
        "Scale, SwapWindingOrder, TextureFormat, GenerateNormals, TangentFrameMode"
    )
    assert (source.strip(), caret.strip()) == ("Scael = 2", "^~~~~")


# (scene text, line, a phrase): errors only the effect or the content can reveal, from
# `render`, which then writes nothing.
RENDER_ERRORS = [
    (QUAD + "[parameters]\nOfset = [1, 0, 0, 0]\n", 4, "the effect has no parameter 'Ofset'"),
    (
        QUAD + "[parameters]\nOffset = [1, 0]\n",
        4,
        "'Offset' is a float4: it takes 4 numbers, not 2",
    ),
    (QUAD + '[textures]\nOffset = "textures/brick_color.png"\n', 4, "not a texture"),
    ('technique = "Hide"\n' + QUAD, 1, "the effect has no technique 'Hide' (it has: Show)"),
    ('[[model]]\npath = "broken.obj"\n', 2, "cannot load model"),
    (
        '[[model]]\npath = "no_uvs.obj"\n[processor]\nGenerateTangentFrames = true\n',
        2,
        "GenerateTangentFrames is on, but mesh 'no_uvs.obj' has no texture coordinates",
    ),
    (QUAD + '[textures]\nOffset = "broken.png"\n', 4, "cannot load texture"),
]


@pytest.mark.parametrize("text, line, phrase", RENDER_ERRORS)
def test_render_reports_effect_and_content_mistakes_at_the_scene_line(
    ctx: Any, lab: Path, capsys: pytest.CaptureFixture[str], text: str, line: int, phrase: str
) -> None:
    (lab / "broken.obj").write_text("v 0 0 0\n")  # no faces (a bad index is located in it)
    (lab / "no_uvs.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    (lab / "broken.png").write_text("not an image")
    scene = write(lab, GOOD_HEAD + text)
    out = lab / "out.png"
    assert main(["render", str(scene), "-o", str(out)]) == 1
    error = capsys.readouterr().err.splitlines()[0]
    assert error.startswith(f"{scene}({line + 1},"), error
    assert phrase in error
    assert not out.exists()


def test_a_missing_or_unreadable_scene_file_is_named(lab: Path) -> None:
    with pytest.raises(FxError, match=r"cannot read scene '.*nothing\.toml': no such file"):
        load_scene(lab / "nothing.toml")
    (lab / "latin1.toml").write_bytes(b'effect = "\xe9.fx"\n')
    with pytest.raises(FxError, match="it is not UTF-8 text"):
        load_scene(lab / "latin1.toml")


def test_options_that_the_scene_gives_are_refused(
    lab: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    scene = write(lab, GOOD_HEAD + QUAD)
    out = lab / "out.png"
    command = ["render", str(scene), "--size", "8x8", "--set", "Flag=true", "-D", "A", "-o"]
    assert main([*command, str(out)]) == 1
    assert "--set, -D cannot be used with a scene file" in capsys.readouterr().err
    assert not out.exists()


def test_output_options_override_the_scene_files_output(ctx: Any, lab: Path) -> None:
    scene = write(lab, GOOD_HEAD + "[output]\nsize = [16, 16]\nkeep_alpha = true\n" + QUAD)
    plain, bigger = lab / "plain.png", lab / "bigger.npy"
    assert main(["render", str(scene), "-o", str(plain)]) == 0
    assert np.asarray(Image.open(plain)).shape == (16, 16, 4)
    command = ["render", str(scene), "--size", "24x8", "--no-keep-alpha", "--clear", "1,0,0,1"]
    assert main([*command, "--format", "npy", "--msaa", "4", "-o", str(bigger)]) == 0
    image = np.load(bigger)
    assert image.shape == (8, 24, 4)
    assert np.all(image[..., 3] == 1.0)  # made opaque although the scene kept its alpha
    assert main(["render", str(scene), "--renderer", "reference", "-o", str(plain)]) == 0


def test_output_options_are_refused_with_a_folder_of_scenes(
    lab: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    write(lab, GOOD_HEAD + QUAD)
    assert main(["render", str(lab), "--size", "8x8", "-o", str(lab / "out")]) == 1
    assert "--size cannot be used with a folder of scene files" in capsys.readouterr().err


def test_paths_are_relative_to_the_scene_file(
    ctx: Any, lab: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(lab)  # the scene's root: the current folder, which holds models/
    nested = lab / "labs" / "one"
    nested.mkdir(parents=True)
    shutil.copy(lab / "uv.fx", nested / "local.fx")
    scene = load_scene(
        write(nested, 'effect = "local.fx"\n[[model]]\npath = "../../models/sphere.obj"\n')
    )
    assert scene.effect == nested / "local.fx"
    assert scene.models[0].source == nested / "../../models/sphere.obj"
    assert scene.camera is not None  # a mesh, so the default camera


def test_png_compression_of_a_scene_and_of_the_command_line(ctx: Any, lab: Path) -> None:
    # The level changes the file, never the pixels; the command line's replaces the scene's,
    # and with a folder of scenes (where the drawing options are refused) it applies to each.
    scene = write(lab, GOOD_HEAD + QUAD + "[output]\nsize = [32, 32]\npng_compression = 9\n")
    small, stored, default = lab / "nine.png", lab / "zero.png", lab / "default.png"
    assert main(["render", str(scene), "-o", str(small)]) == 0
    assert main(["render", str(scene), "--png-compression", "0", "-o", str(stored)]) == 0
    assert stored.stat().st_size > 2 * small.stat().st_size
    pixels = np.asarray(Image.open(small))
    np.testing.assert_array_equal(np.asarray(Image.open(stored)), pixels)
    # Without the key, the default level: the bytes Pillow writes at level 1.
    plain = write(lab, GOOD_HEAD + QUAD + "[output]\nsize = [32, 32]\n", "plain.toml")
    assert main(["render", str(plain), "-o", str(default)]) == 0
    assert DEFAULT_PNG_COMPRESSION == 1 and default.read_bytes() == png_bytes(pixels, 1)
    folder = lab / "scenes"
    folder.mkdir()
    shutil.move(scene, folder / "nine.toml")
    (lab / "uv.fx").rename(folder / "uv.fx")
    out = lab / "out"
    assert main(["render", str(folder), "--png-compression", "0", "-o", str(out)]) == 0
    assert (out / "nine.png").read_bytes() == stored.read_bytes()


@pytest.mark.parametrize("value", ["10", "-1", "true", "1.0", '"9"'])
def test_png_compression_must_be_a_level_0_to_9(lab: Path, value: str) -> None:
    scene = write(lab, GOOD_HEAD + QUAD + f"[output]\npng_compression = {value}\n")
    with pytest.raises(FxError) as raised:
        load_scene(scene)
    first = str(raised.value).splitlines()[0]
    assert first.startswith(f"{scene}(5,1): error E0300: [output] png_compression must be a "
                            "whole number 0-9"), first  # fmt: skip


def test_msaa_smooths_the_edges_of_a_scene(lab: Path) -> None:
    # A sphere's silhouette: without multisampling its edge pixels are background or sphere;
    # with 4 samples some are in between.
    images = {}
    for samples in (0, 4):
        text = NORMAL_MAP_SCENE.replace("[output]\n", f"[output]\nsamples = {samples}\n")
        scene = write(lab, text, f"msaa{samples}.toml")
        images[samples] = render_scene(load_scene(scene))[..., :3].astype(int)

    def levels(image: np.ndarray) -> int:
        return len({tuple(p) for p in image.reshape(-1, 3)})

    assert levels(images[4]) > levels(images[0])
    np.testing.assert_array_equal(images[4][12, 16], images[0][12, 16])  # the middle agrees


def test_msaa_must_be_a_sample_count(lab: Path) -> None:
    scene = write(lab, GOOD_HEAD + QUAD + "[output]\nsamples = 3\n")
    with pytest.raises(FxError, match=r"\[output\] samples must be one of 0, 1, 2, 4, 8, 16"):
        load_scene(scene)


# ---- processor options and the default effect -------------------------------------------------


def test_processor_options_are_read_by_their_xna_names(lab: Path) -> None:
    text = (
        GOOD_HEAD
        + QUAD
        + (
            "[processor]\nColorKeyColor = [0, 0, 0, 255]\nGenerateTangentFrames = true\n"
            "RotationX = 90\nScale = 0.5\nSwapWindingOrder = false\n"
        )
    )
    options = load_scene(write(lab, text)).processor
    assert options.color_key_color == (0, 0, 0, 255) and options.generate_tangent_frames
    assert (options.rotation_x, options.scale, options.swap_winding_order) == (90.0, 0.5, False)
    assert load_scene(write(lab, GOOD_HEAD + QUAD)).processor == ModelProcessorOptions()


def test_the_processor_scales_and_turns_the_model(ctx: Any, lab: Path) -> None:
    # Scale 0.5 on the clip-space quad: it covers the middle half, its UVs stretched over it.
    text = uv_scene(QUAD, "[processor]\nScale = 0.5\n")
    image = render_scene(load_scene(write(lab, text)), ctx=ctx)
    quarter = SIDE // 4
    np.testing.assert_allclose(
        image[quarter:-quarter, quarter:-quarter, :2], pixel_centres(SIDE // 2), atol=1e-5
    )
    np.testing.assert_allclose(
        image[:quarter, :, :3], np.broadcast_to(CORNFLOWER_BLUE[:3], (quarter, SIDE, 3))
    )
    # RotationZ = 90 as well: XNA's CreateRotationZ takes (x, y) to (-y, x), so the pixel at
    # clip (x, y) shows the corner at (y, -x): u = (y + 1) / 2 = 1 - v_pixel, v = u_pixel.
    text = uv_scene(QUAD, "[processor]\nScale = 0.5\nRotationZ = 90\n")
    turned = render_scene(load_scene(write(lab, text)), ctx=ctx)
    centres = pixel_centres(SIDE // 2)
    expected = np.stack([1 - centres[..., 1], centres[..., 0]], axis=-1)
    np.testing.assert_allclose(turned[quarter:-quarter, quarter:-quarter, :2], expected, atol=1e-5)


def test_scene_textures_go_through_the_texture_processor(lab: Path) -> None:
    pixels = np.array([[[255, 0, 255, 255], [200, 100, 50, 128], [9, 9, 9, 255]]], np.uint8)
    Image.fromarray(pixels, "RGBA").save(lab / "keyed.png")
    head = GOOD_HEAD + QUAD + '[textures]\nMap = "keyed.png"\n'
    content = load_content(load_scene(write(lab, head)))
    levels = content.textures["Map"].levels
    assert levels[0].tolist() == [[[0, 0, 0, 0], [100, 50, 25, 128], [9, 9, 9, 255]]]
    assert len(levels) == 2  # the ModelProcessor's GenerateMipmaps = true
    off = "[processor]\nColorKeyEnabled = false\nPremultiplyTextureAlpha = false\n"
    off += "GenerateMipmaps = false\nResizeTexturesToPowerOfTwo = true\n"
    plain = load_content(load_scene(write(lab, head + off))).textures["Map"].levels
    assert len(plain) == 1 and plain[0].shape == (1, 4, 4)
    assert plain[0][0, 0].tolist() == [255, 0, 255, 255]


def test_a_scene_without_an_effect_draws_basic_effect(ctx: Any, lab: Path) -> None:
    scene = load_scene(
        write(lab, f'[output]\nsize = [{SIDE}, {SIDE}]\n[[model]]\npath = "sphere"\n')
    )
    assert scene.effect == BASIC_EFFECT
    image = render_scene(scene, ctx=ctx)
    middle, corner = image[SIDE // 2, SIDE // 2, :3].astype(int), image[0, 0, :3].astype(int)
    assert tuple(corner) == (100, 149, 237)
    assert middle.min() > 150  # lit white by the default lighting rig


def test_basic_effect_picks_its_technique_from_the_texture_and_colour_switches(
    ctx: Any, lab: Path
) -> None:
    from fxcompat.scene import bind_effect, compile_scene

    base = '[[model]]\npath = "sphere"\n'
    cases = [
        ("", "BasicEffect"),
        ('[textures]\nTexture = "textures/brick_color.png"\n', "BasicEffectTexture"),
        (
            '[textures]\nTexture = "textures/brick_color.png"\n'
            "[parameters]\nTextureEnabled = false\n",
            "BasicEffect",
        ),
        ("[parameters]\nVertexColorEnabled = true\n", "BasicEffectVertexColor"),
        (
            "[parameters]\nVertexColorEnabled = true\nTextureEnabled = true\n",
            "BasicEffectTextureVertexColor",
        ),
        ('technique = "BasicEffectVertexColor"\n', "BasicEffectVertexColor"),
    ]
    for extra, technique in cases:
        top, _, rest = extra.partition("[")
        scene = load_scene(write(lab, top + base + ("[" + rest if rest else "")))
        effect = bind_effect(scene, compile_scene(scene), load_content(scene), ctx)
        assert effect.current_technique.name == technique, extra


def test_the_documented_processor_table_loads(lab: Path) -> None:
    docs = (ROOT / "docs" / "scenes.md").read_text()
    example = re.search(r"```toml\n(\[processor\]\n.*?)```", docs, re.S)
    assert example is not None
    options = load_scene(write(lab, GOOD_HEAD + QUAD + example.group(1))).processor
    assert options.generate_tangent_frames and options.rotation_x == 90 and options.scale == 0.5
