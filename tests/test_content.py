"""Content pipeline: model import (winding, UV origin, normals only from the file, errors),
vertex channels built from an effect's semantics, the shipped models and textures, mipmaps and
height-to-normal maps."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import trimesh
from PIL import Image

import fxcompat.content.mesh as mesh_module
from fxcompat.content import (
    MeshData,
    TextureData,
    build_vertex_channels,
    encode_normal_map,
    generate_mipmaps,
    generate_normals,
    height_to_normal_map,
    load_model,
    load_texture,
    make_texture,
    torus,
    uv_sphere,
    write_obj,
    y_up,
)
from fxcompat.diagnostics import Code, DiagnosticSink, FxError

ROOT = Path(__file__).resolve().parent.parent

QUAD_OBJ = """\
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
vt 0 0
vt 1 0
vt 1 1
vt 0.25 0.75
f 1/1 2/2 3/3
f 1/1 3/3 4/4
"""


def assert_same_mesh(a: MeshData, b: MeshData) -> None:
    for name in ("positions", "faces", "normals", "uvs", "colors"):
        left, right = getattr(a, name), getattr(b, name)
        assert (left is None) == (right is None), name
        if left is not None:
            np.testing.assert_array_equal(left, right, err_msg=name)


def only_fx_error(exc: FxError, code: Code) -> str:
    """The single diagnostic's message, after checking its code and that it is one line."""
    (diagnostic,) = exc.diagnostics
    assert diagnostic.code is code
    assert "\n" not in diagnostic.message
    return diagnostic.message


# --- load_model --------------------------------------------------------------------------------


def test_load_model_of_missing_file_is_fx_error_naming_the_path(tmp_path: Path) -> None:
    missing = tmp_path / "nowhere" / "teapot.obj"
    with pytest.raises(FxError) as caught:
        load_model(missing)
    assert str(missing) in only_fx_error(caught.value, Code.CONTENT)


def test_load_model_of_unreadable_file_is_fx_error(tmp_path: Path) -> None:
    broken = tmp_path / "broken.glb"
    broken.write_bytes(b"glTF\x02\x00\x00\x00 this is not a binary glTF")
    with pytest.raises(FxError) as caught:
        load_model(broken)
    assert str(broken) in only_fx_error(caught.value, Code.CONTENT)


def test_load_model_of_file_without_triangles_is_fx_error(tmp_path: Path) -> None:
    empty = tmp_path / "empty.obj"
    empty.write_text("# nothing here\nv 0 0 0\n")
    with pytest.raises(FxError) as caught:
        load_model(empty)
    assert "no triangles" in only_fx_error(caught.value, Code.CONTENT)


def test_load_model_with_nan_position_is_fx_error_at_its_line(tmp_path: Path) -> None:
    path = tmp_path / "nan.obj"
    path.write_text("v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n")
    with pytest.raises(FxError) as caught:
        load_model(path)
    assert "'nan' is not a finite number" in only_fx_error(caught.value, Code.CONTENT)
    (diagnostic,) = caught.value.diagnostics
    assert diagnostic.span is not None and (diagnostic.span.line, diagnostic.span.col) == (3, 3)


def test_load_model_reverses_winding_and_flips_v_to_d3d(tmp_path: Path) -> None:
    path = tmp_path / "quad.obj"
    path.write_text(QUAD_OBJ)
    mesh = load_model(path)
    assert mesh.uvs is not None
    np.testing.assert_array_equal(mesh.faces, [[2, 1, 0], [3, 2, 0]])
    np.testing.assert_allclose(mesh.uvs, [[0.0, 1.0], [1.0, 1.0], [1.0, 0.0], [0.25, 0.25]])
    # The counter-clockwise file quad faces +z; after reversal XNA's clockwise rule agrees.
    np.testing.assert_allclose(generate_normals(mesh.positions, mesh.faces)[0], [0, 0, 1])
    assert mesh.normals is None and mesh.colors is None
    assert mesh.name == "quad.obj"


def test_load_model_keeps_normals_only_when_the_file_has_them(tmp_path: Path) -> None:
    path = tmp_path / "with_normals.obj"
    path.write_text(
        QUAD_OBJ.replace("f 1/1 2/2 3/3\nf 1/1 3/3 4/4\n", "")
        + "vn 0 0.6 0.8\n" * 4
        + "f 1/1/1 2/2/2 3/3/3\nf 1/1/1 3/3/3 4/4/4\n"
    )
    loaded = load_model(path)
    assert loaded.normals is not None
    np.testing.assert_allclose(loaded.normals, np.tile([0, 0.6, 0.8], (4, 1)), rtol=1e-6)


@pytest.mark.parametrize("make", [lambda: torus(segments=12, rings=6), lambda: uv_sphere(8, 4)])
def test_load_model_round_trips_write_obj(tmp_path: Path, make: object) -> None:
    mesh = make()  # type: ignore[operator]
    path = tmp_path / "shape.obj"
    write_obj(mesh, path)
    assert_same_mesh(load_model(path), mesh)


def test_write_obj_round_trips_a_mesh_without_uvs_or_normals(tmp_path: Path) -> None:
    mesh = MeshData(
        positions=[[0.0, 0.0, 0.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.5]], faces=[[0, 1, 2]]
    )
    write_obj(mesh, tmp_path / "tri.obj")
    assert_same_mesh(load_model(tmp_path / "tri.obj"), mesh)


def test_write_obj_round_trips_vertex_colours_to_eight_bits(tmp_path: Path) -> None:
    colors = [[1.0, 0.0, 0.0, 1.0], [0.0, 0.5, 0.0, 1.0], [0.2, 0.4, 1.0, 1.0]]
    mesh = MeshData(positions=[[0, 0, 0], [0, 1, 0], [1, 0, 0]], faces=[[0, 1, 2]], colors=colors)
    write_obj(mesh, tmp_path / "colored.obj")
    loaded = load_model(tmp_path / "colored.obj")
    assert loaded.colors is not None
    np.testing.assert_allclose(loaded.colors, colors, atol=1 / 255)


def test_load_model_reads_ply_normals_and_colours(tmp_path: Path) -> None:
    source = trimesh.Trimesh(
        vertices=[[0, 0, 0], [1, 0, 0], [0, 1, 0]],
        faces=[[0, 1, 2]],
        vertex_normals=[[0, 0, 1]] * 3,
        vertex_colors=[[255, 0, 0, 255], [0, 255, 0, 255], [0, 0, 255, 128]],
        process=False,
    )
    source.export(tmp_path / "tri.ply")
    mesh = load_model(tmp_path / "tri.ply")
    np.testing.assert_array_equal(mesh.faces, [[2, 1, 0]])
    assert mesh.normals is not None and mesh.colors is not None
    np.testing.assert_allclose(mesh.normals, np.tile([0, 0, 1], (3, 1)))
    np.testing.assert_allclose(mesh.colors[2], [0, 0, 1, 128 / 255], atol=1e-6)


def test_load_model_reads_glb_uvs_in_d3d_orientation(tmp_path: Path) -> None:
    gl_uv = np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 0.75]])
    source = trimesh.Trimesh(
        vertices=[[0, 0, 0], [1, 0, 0], [0, 1, 0]],
        faces=[[0, 1, 2]],
        visual=trimesh.visual.TextureVisuals(uv=gl_uv),  # type: ignore[no-untyped-call]
        process=False,
    )
    source.export(tmp_path / "tri.glb")
    mesh = load_model(tmp_path / "tri.glb")
    assert mesh.uvs is not None
    np.testing.assert_allclose(mesh.uvs, np.stack([gl_uv[:, 0], 1 - gl_uv[:, 1]], 1))
    assert mesh.normals is None


@pytest.mark.parametrize("name, make", [("sphere", uv_sphere), ("torus", torus)])
def test_shipped_models_are_the_64x32_primitives_standing_y_up(name: str, make: object) -> None:
    expected = y_up(make())  # type: ignore[operator]
    assert_same_mesh(load_model(ROOT / "models" / f"{name}.obj"), expected)


# --- build_vertex_channels ---------------------------------------------------------------------


def test_build_vertex_channels_builds_only_the_requested_semantics(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    def no_tangents(*args: object, **kwargs: object) -> None:
        raise AssertionError("tangent frames were built but not requested")

    monkeypatch.setattr(mesh_module, "tangent_frames", no_tangents)
    mesh = torus(segments=8, rings=4)
    channels = build_vertex_channels(mesh, ["POSITION0", "TEXCOORD0"])
    assert list(channels) == ["POSITION0", "TEXCOORD0"]
    assert channels["POSITION0"].shape == (mesh.vertex_count, 3)
    assert channels["TEXCOORD0"].shape == (mesh.vertex_count, 2)


def test_build_vertex_channels_returns_float32_contiguous_arrays() -> None:
    mesh = uv_sphere(8, 4)
    semantics = ["POSITION0", "NORMAL0", "TANGENT0", "BINORMAL0", "TEXCOORD0", "COLOR0"]
    channels = build_vertex_channels(mesh, semantics)
    widths = {"POSITION0": 3, "NORMAL0": 3, "TANGENT0": 3, "BINORMAL0": 3, "TEXCOORD0": 2}
    for semantic, array in channels.items():
        assert array.dtype == np.float32 and array.flags.c_contiguous, semantic
        assert array.shape == (mesh.vertex_count, widths.get(semantic, 4)), semantic
    np.testing.assert_array_equal(channels["COLOR0"], 1.0)  # no colours in the mesh: white


def test_build_vertex_channels_normalizes_semantic_names() -> None:
    channels = build_vertex_channels(uv_sphere(8, 4), ["position", "Normal0"])
    assert list(channels) == ["POSITION0", "NORMAL0"]


def test_build_vertex_channels_generates_missing_normals() -> None:
    sphere = uv_sphere(8, 4)
    bare = MeshData(positions=sphere.positions, faces=sphere.faces, uvs=sphere.uvs)
    channels = build_vertex_channels(bare, ["NORMAL0", "TANGENT0"])
    np.testing.assert_array_equal(
        channels["NORMAL0"], generate_normals(sphere.positions, sphere.faces)
    )
    assert np.isfinite(channels["TANGENT0"]).all()


@pytest.mark.parametrize("semantic", ["TANGENT0", "BINORMAL0", "TEXCOORD0"])
def test_build_vertex_channels_without_uvs_names_the_semantic(semantic: str) -> None:
    mesh = MeshData(positions=[[0, 0, 0], [0, 1, 0], [1, 0, 0]], faces=[[0, 1, 2]], name="tri")
    with pytest.raises(FxError) as caught:
        build_vertex_channels(mesh, ["POSITION0", semantic])
    message = only_fx_error(caught.value, Code.CONTENT)
    assert repr(semantic) in message and "texture coordinates" in message


@pytest.mark.parametrize("semantic", ["BLENDWEIGHT0", "PSIZE0", "TEXCOORD1", "COLOR1"])
def test_build_vertex_channels_rejects_semantics_it_cannot_build(semantic: str) -> None:
    with pytest.raises(FxError) as caught:
        build_vertex_channels(uv_sphere(8, 4), [semantic])
    assert repr(semantic) in only_fx_error(caught.value, Code.CONTENT)


def test_a_misspelt_vertex_input_semantic_gets_the_closest_one() -> None:
    with pytest.raises(FxError) as caught:
        build_vertex_channels(uv_sphere(8, 4), ["TEXCORD0"])
    message = only_fx_error(caught.value, Code.CONTENT)
    assert "input semantic 'TEXCORD0' (did you mean 'TEXCOORD0'?)" in message


def test_build_vertex_channels_rejects_an_unimplemented_tangent_mode() -> None:
    with pytest.raises(FxError) as caught:
        build_vertex_channels(uv_sphere(8, 4), ["TANGENT0"], tangent_mode="mikktspace")
    assert "not implemented yet" in only_fx_error(caught.value, Code.OPTION)


def test_build_vertex_channels_warns_about_fallback_and_mirror_seam_vertices() -> None:
    positions = [[-1, 0, 0], [0, 0, 0], [1, 0, 0], [-1, 1, 0], [0, 1, 0], [1, 1, 0], [5, 5, 5]]
    uvs = [[1, 0], [0, 0], [1, 0], [1, 1], [0, 1], [1, 1], [0, 0]]  # u = |x|, mirrored at x = 0
    faces = [[0, 4, 1], [0, 3, 4], [1, 5, 2], [1, 4, 5]]
    mesh = MeshData(positions=positions, faces=faces, uvs=uvs, name="mirror")
    sink = DiagnosticSink()
    build_vertex_channels(mesh, ["TANGENT0"], sink=sink)
    messages = [w.message for w in sink.warnings]
    assert len(messages) == 2
    assert "1 vertices have no usable UV gradient" in messages[0]  # the unreferenced vertex
    assert "2 vertices are shared by mirrored UV regions" in messages[1]


# --- textures ----------------------------------------------------------------------------------


def test_mipmap_chain_of_a_5x3_image_halves_down_to_1x1() -> None:
    levels = generate_mipmaps(np.zeros((3, 5, 4), dtype=np.uint8))
    assert [level.shape for level in levels] == [(3, 5, 4), (1, 2, 4), (1, 1, 4)]
    assert all(level.dtype == np.uint8 for level in levels)


def test_mipmap_box_filter_averages_covered_area_for_odd_sizes() -> None:
    row = np.array([0, 0, 255, 255, 255], dtype=np.uint8)
    image = np.repeat(np.repeat(row[None, :, None], 2, axis=0), 4, axis=2)  # (2, 5, 4)
    level = generate_mipmaps(image)[1]
    # New pixel 0 covers source pixels 0, 1 and half of 2: 127.5 / 2.5 = 51.
    np.testing.assert_array_equal(level[0, :, 0], [51, 255])


def area_average_reference(image: np.ndarray, new_h: int, new_w: int) -> np.ndarray:
    """Each new pixel as the exact area average of the source rectangle it covers (loops)."""
    h, w = image.shape[:2]
    fy, fx = h / new_h, w / new_w
    result = np.zeros((new_h, new_w, image.shape[2]))
    for k in range(new_h):
        for m in range(new_w):
            total = np.zeros(image.shape[2])
            for i in range(h):
                oy = max(0.0, min(i + 1, (k + 1) * fy) - max(i, k * fy))
                for j in range(w):
                    ox = max(0.0, min(j + 1, (m + 1) * fx) - max(j, m * fx))
                    total += oy * ox * image[i, j]
            result[k, m] = total / (fy * fx)
    return result


@pytest.mark.parametrize("shape", [(7, 5), (1, 9), (6, 3), (3, 1)])
def test_mipmap_levels_are_exact_area_averages(shape: tuple[int, int]) -> None:
    image = np.random.default_rng(5).integers(0, 256, (*shape, 4), dtype=np.uint8)
    level = generate_mipmaps(image)[1]
    expected = area_average_reference(image.astype(np.float64), *level.shape[:2])
    assert level.shape[:2] == (max(1, shape[0] // 2), max(1, shape[1] // 2))
    np.testing.assert_array_equal(level, np.rint(expected))


def test_mipmaps_of_even_image_are_two_by_two_averages() -> None:
    rng = np.random.default_rng(1)
    image = rng.integers(0, 256, (8, 4, 4), dtype=np.uint8)
    level = generate_mipmaps(image)[1].astype(np.float64)
    expected = image.astype(np.float64).reshape(4, 2, 2, 2, 4).mean(axis=(1, 3))
    np.testing.assert_array_equal(level, np.rint(expected))


def test_height_ramp_rising_toward_plus_u_tilts_normals_toward_minus_u() -> None:
    ramp = np.tile(np.linspace(0, 1, 16), (8, 1))  # rises to the right
    normals = height_to_normal_map(ramp, strength=4.0, wrap=False)
    assert np.all(normals[..., 0] < 0)
    np.testing.assert_allclose(normals[..., 1], 0.0, atol=1e-12)
    assert np.all(normals[..., 2] > 0)
    np.testing.assert_allclose(np.linalg.norm(normals, axis=-1), 1.0)


def test_height_ramp_rising_down_the_image_sets_green_by_convention() -> None:
    ramp = np.tile(np.linspace(0, 1, 16)[:, None], (1, 8))  # rises toward +v (down)
    directx = height_to_normal_map(ramp, green="directx", wrap=False)
    opengl = height_to_normal_map(ramp, green="opengl", wrap=False)
    assert np.all(directx[..., 1] < 0)  # stored y is along +v: the normal tilts to -v
    np.testing.assert_allclose(opengl[..., 1], -directx[..., 1])


def test_flat_height_map_gives_flat_normals_that_encode_like_flat_normal_png() -> None:
    normals = height_to_normal_map(np.full((8, 8), 0.4))
    np.testing.assert_array_equal(normals, np.tile([0.0, 0.0, 1.0], (8, 8, 1)))
    encoded = encode_normal_map(normals)
    np.testing.assert_array_equal(encoded, np.tile([128, 128, 255, 255], (8, 8, 1)))
    shipped = load_texture(ROOT / "textures" / "flat_normal.png", generate_mipmaps=False)
    np.testing.assert_array_equal(shipped.levels[0], np.tile([128, 128, 255, 255], (256, 256, 1)))


def test_shipped_brick_normal_map_is_derived_from_the_shipped_height_map() -> None:
    height = load_texture(ROOT / "textures" / "brick_height.png", generate_mipmaps=False)
    normal = load_texture(ROOT / "textures" / "brick_normal.png")
    derived = encode_normal_map(height_to_normal_map(height.levels[0][..., 0] / 255.0, 2.0))
    np.testing.assert_array_equal(normal.levels[0], derived)
    assert (normal.width, normal.height, len(normal.levels)) == (256, 256, 9)


def test_load_texture_keeps_the_top_row_first(tmp_path: Path) -> None:
    pixels = np.zeros((4, 2, 3), dtype=np.uint8)
    pixels[0] = (255, 0, 0)  # top row red
    pixels[-1] = (0, 0, 255)  # bottom row blue
    Image.fromarray(pixels, "RGB").save(tmp_path / "rows.png")
    texture = load_texture(tmp_path / "rows.png")
    np.testing.assert_array_equal(texture.levels[0][0, 0], [255, 0, 0, 255])
    np.testing.assert_array_equal(texture.levels[0][-1, 0], [0, 0, 255, 255])
    assert [level.shape[:2] for level in texture.levels] == [(4, 2), (2, 1), (1, 1)]


def test_load_texture_scales_sixteen_bit_greyscale(tmp_path: Path) -> None:
    Image.fromarray(np.full((2, 2), 65535, dtype=np.uint16)).save(tmp_path / "h16.png")
    texture = load_texture(tmp_path / "h16.png", generate_mipmaps=False)
    np.testing.assert_array_equal(texture.levels[0], 255)


def test_load_texture_of_missing_file_is_fx_error_naming_the_path(tmp_path: Path) -> None:
    missing = tmp_path / "bricks.png"
    with pytest.raises(FxError) as caught:
        load_texture(missing)
    assert str(missing) in only_fx_error(caught.value, Code.TEXTURE)


def test_load_texture_of_non_image_is_fx_error(tmp_path: Path) -> None:
    fake = tmp_path / "fake.png"
    fake.write_text("not an image")
    with pytest.raises(FxError) as caught:
        load_texture(fake)
    assert str(fake) in only_fx_error(caught.value, Code.TEXTURE)


@pytest.mark.parametrize(
    ("dimension", "shape", "level_shapes"),
    [
        ("1D", (5, 4), [(1, 5, 4), (1, 2, 4), (1, 1, 4)]),
        ("3D", (4, 2, 8, 4), [(4, 2, 8, 4), (2, 1, 4, 4), (1, 1, 2, 4), (1, 1, 1, 4)]),
        ("CUBE", (6, 4, 4, 4), [(6, 4, 4, 4), (6, 2, 2, 4), (6, 1, 1, 4)]),
    ],
)
def test_mip_chains_halve_the_image_axes_of_each_dimension(
    dimension: str, shape: tuple[int, ...], level_shapes: list[tuple[int, ...]]
) -> None:
    rng = np.random.default_rng(3)
    texels = rng.integers(0, 256, shape, dtype=np.uint8)
    texture = make_texture(texels, dimension)
    assert [level.shape for level in texture.levels] == level_shapes
    # Each texel of the last level is the mean of everything it covers (a box filter); a
    # cube's faces are filtered each on its own, never mixed.
    axes = {"1D": (0, 1), "3D": (0, 1, 2), "CUBE": (1, 2)}[dimension]
    mean = texture.levels[0].astype(np.float64).mean(axis=axes, keepdims=True)
    np.testing.assert_allclose(texture.levels[-1], np.rint(mean).reshape(level_shapes[-1]), atol=1)


@pytest.mark.parametrize(
    ("dimension", "levels", "message"),
    [
        ("CUBE", (np.zeros((5, 4, 4, 4), np.uint8),), "six square faces"),
        ("CUBE", (np.zeros((6, 4, 2, 4), np.uint8),), "six square faces"),
        ("3D", (np.zeros((4, 4, 4), np.uint8),), r"\(d, h, w, 4\)"),
        ("1D", (np.zeros((2, 4, 4), np.uint8),), r"\(1, w, 4\)"),
        ("2D", (np.zeros((4, 4, 4), np.uint8), np.zeros((3, 2, 4), np.uint8)), "not half of"),
        ("4D", (np.zeros((4, 4, 4), np.uint8),), "dimension must be one of"),
    ],
)
def test_texture_data_refuses_levels_that_do_not_fit(
    dimension: str, levels: tuple[np.ndarray, ...], message: str
) -> None:
    with pytest.raises(ValueError, match=message):
        TextureData(levels, dimension=dimension)


def test_grid_is_a_flat_clockwise_front_plane_facing_up() -> None:
    from fxcompat.content import grid

    mesh = grid(4, size=2.0)
    assert len(mesh.positions) == 25 and len(mesh.faces) == 32
    np.testing.assert_allclose(
        generate_normals(mesh.positions, mesh.faces), np.tile([0, 1, 0], (25, 1)), atol=1e-6
    )
    corner = np.argmin(mesh.uvs.sum(axis=1))  # UV (0, 0)
    np.testing.assert_allclose(mesh.positions[corner], [-1, 0, -1])
    np.testing.assert_allclose(
        mesh.uvs[np.argmax(mesh.positions[:, 0] + mesh.positions[:, 2])], [1, 1]
    )


def test_offset_map_is_the_negated_height_slope() -> None:
    from fxcompat.content import encode_offset_map, height_to_offset_map

    height = np.add.outer(np.zeros(4), np.arange(4.0)) / 10  # rises to the right (+u), 0.1 a texel
    offsets = height_to_offset_map(height, strength=2.0, wrap=False)
    np.testing.assert_allclose(offsets[..., 0], -0.2)  # b_u = -s h_u
    np.testing.assert_allclose(offsets[..., 1], 0.0)
    normals = height_to_normal_map(height, strength=2.0, green="directx", wrap=False)
    np.testing.assert_allclose(normals[..., :2] / normals[..., 2:], offsets)  # the same direction
    encoded = encode_offset_map(offsets)
    assert encoded.shape == (4, 4, 4) and tuple(encoded[0, 0]) == (102, 128, 128, 255)


def test_cube_textures_load_from_six_square_faces(tmp_path: Path) -> None:
    from PIL import Image

    from fxcompat.content import load_cube_texture

    paths = []
    for face in range(6):
        paths.append(tmp_path / f"face{face}.png")
        Image.fromarray(np.full((4, 4, 3), face * 40, np.uint8), "RGB").save(paths[-1])
    cube = load_cube_texture(paths)
    assert cube.dimension == "CUBE" and cube.levels[0].shape == (6, 4, 4, 4)
    assert [int(cube.levels[0][f, 0, 0, 0]) for f in range(6)] == [0, 40, 80, 120, 160, 200]
    assert len(cube.levels) == 3
    Image.fromarray(np.zeros((4, 2, 3), np.uint8), "RGB").save(paths[5])
    with pytest.raises(FxError, match="must be square"):
        load_cube_texture(paths)
    with pytest.raises(FxError, match="needs 6 face images"):
        load_cube_texture(paths[:5])
