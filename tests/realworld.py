"""The real-world corpus (`tests/corpus/realworld/`): effects in the styles of course labs,
XNA samples, MonoGame templates, FX Composer, RenderMonkey and DirectX SDK samples, and what
it takes to draw each of them.

`realworld_cases.py` is the table (one `Effect` per file, one `Shot` per technique drawn: the
model, textures and parameter values); this module is the machinery the tests and
`bench/corpus.py` share. Every stage of an effect has an *outcome*: `None` when it worked,
else one line saying why not (fxcompat's first error message, or what was wrong with the
image). A `Refusal` in the table records the outcome a stage has today, so a test can tell
"still refused the same way" (expected) from "refused differently" or "works now" (both
failures that ask for the table to be updated).

Stages, in order: preprocess, parse, check, translate (the effect model and GLSL), link (each
pass's GLSL in the driver, as `fxcompat check` does), render (every pass of the technique
drawn on the shot's model, and the image is not the bare background nor one flat colour),
reference (the numpy reference renderer draws the same image, by `tests/test_reference.py`'s
`agreement` limits).
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from fxcompat.content import (
    MeshData,
    TextureData,
    load_cube_texture,
    load_model,
    load_texture,
    make_texture,
)
from fxcompat.content.primitives import clip_quad, grid
from fxcompat.diagnostics import FxError
from fxcompat.runtime import xna
from tests.corpus_layout import CORPUS, ROOT

REALWORLD = CORPUS / "realworld"
STAGES = ("preprocess", "parse", "check", "translate", "link", "render", "reference")
SIZE = (128, 128)
CLEAR = (0.0, 0.0, 0.0, 0.0)


class Refused(Exception):
    """A stage refused an effect the way the table says it does today (an expected failure)."""


@dataclass(frozen=True)
class Refusal:
    # What a stage does with an effect today: the stage that fails, its outcome (the first
    # error's message, exactly), and the form it stumbles on, in words.
    stage: str
    message: str
    form: str

    def reason(self) -> str:
        return f"{self.form}: {self.stage}: {self.message}"

    def applies_to(self, stage: str) -> bool:
        """Whether `stage` cannot pass while this refusal stands (it or a later stage)."""
        return STAGES.index(stage) >= STAGES.index(self.stage)


@dataclass(frozen=True)
class Shot:
    # One technique drawn: the model (a MESHES key), the view (a VIEWS key), textures by
    # parameter (TEXTURES keys), values by parameter (numbers, arrays or a Role), and the
    # refusal of its render or reference stage. Every shot is in the reference renderer's
    # scope (it draws everything the GL path draws), so every one is compared.
    technique: str
    model: str = "sphere"
    view: str = "front"
    textures: Mapping[str, str] = field(default_factory=dict)
    values: Mapping[str, Any] = field(default_factory=dict)
    refusal: Refusal | None = None


@dataclass(frozen=True)
class Effect:
    # One realworld file (path under tests/corpus/realworld/), its shots, and the refusal of
    # its preprocess..link stages, if any.
    path: str
    shots: tuple[Shot, ...]
    refusal: Refusal | None = None

    @property
    def file(self) -> Path:
        return REALWORLD / self.path

    def refusal_at(self, stage: str, shot: Shot | None = None) -> Refusal | None:
        """The refusal that stands in the way of `stage` (of `shot`), if any."""
        for refusal in (self.refusal, shot.refusal if shot else None):
            if refusal is not None and refusal.applies_to(stage):
                return refusal
        return None


@dataclass(frozen=True)
class Role:
    # A value the scene computes: a transform of the shot's camera and model, or a palette.
    name: str


# ---- scenes: models, views, textures --------------------------------------------------------


def _coloured(mesh: MeshData) -> MeshData:
    """`mesh` with vertex colours from its normals (so vertex-colour effects show shading)."""
    normals = mesh.normals if mesh.normals is not None else np.zeros_like(mesh.positions)
    rgb = 0.5 + 0.5 * normals
    colours = np.column_stack([rgb, np.ones(len(rgb))])
    return MeshData(mesh.positions, mesh.faces, mesh.normals, mesh.uvs, colours, mesh.name)


MESHES: dict[str, Callable[[], MeshData]] = {
    "sphere": lambda: load_model(ROOT / "models" / "sphere.obj"),
    "torus": lambda: load_model(ROOT / "models" / "torus.obj"),
    "cube": lambda: load_model(ROOT / "models" / "cube.x"),
    "quad": clip_quad,
    "grid": lambda: grid(32, 2.0),
    "coloured-sphere": lambda: _coloured(load_model(ROOT / "models" / "sphere.obj")),
    "coloured-quad": lambda: _coloured_quad(),
    "billboards": lambda: _billboards(),
    "particles": lambda: _particles(),
    "point-particles": lambda: _particles("points"),
    "corner-particles": lambda: _corner_particles(),
    "skinned-sphere": lambda: _skinned(load_model(ROOT / "models" / "sphere.obj"), 1.0),
    "skinned-sphere-d3dcolor": lambda: _skinned(load_model(ROOT / "models" / "sphere.obj"), 255),
    "layered-grid": lambda: _layered(grid(32, 2.0)),
    "lightmapped-sphere": lambda: _lightmapped(load_model(ROOT / "models" / "sphere.obj")),
    # Hardware instancing's second stream, one instance: its XNA world matrix per vertex, as
    # four float4 rows (XNA 3.1's sample) or one matrix input (XNA 4.0's, a GLSL port).
    "instanced-cube": lambda: _instanced(load_model(ROOT / "models" / "cube.x"), "rows"),
    "instanced-sphere": lambda: _instanced(load_model(ROOT / "models" / "sphere.obj"), "TEXCOORD1"),
    "instanced-sphere-blendweight": lambda: _instanced(
        load_model(ROOT / "models" / "sphere.obj"), "BLENDWEIGHT0"
    ),
}
# The one instance's world: turned about y and scaled, so a stream read the wrong way shows.
INSTANCE_WORLD = xna.create_scale(0.9) @ xna.create_rotation_y(0.6)


def _instanced(mesh: MeshData, semantic: str) -> MeshData:
    """`mesh` with the per-instance stream of one instance at INSTANCE_WORLD: the matrix
    itself in `semantic` (a (n, 4, 4) channel for a matrix input), or with "rows" its rows in
    TEXCOORD1-4."""
    count = len(mesh.positions)
    world = np.broadcast_to(INSTANCE_WORLD, (count, 4, 4))
    if semantic == "rows":
        channels = {f"TEXCOORD{k + 1}": np.ascontiguousarray(world[:, k]) for k in range(4)}
    else:
        channels = {semantic: np.ascontiguousarray(world)}
    return MeshData(
        mesh.positions, mesh.faces, mesh.normals, mesh.uvs, mesh.colors, mesh.name,
        channels=channels,
    )  # fmt: skip


def _coloured_quad() -> MeshData:
    quad = clip_quad()
    colours = [(1, 0.2, 0.2, 1), (0.2, 1, 0.2, 1), (0.2, 0.2, 1, 1), (1, 1, 0.2, 1)]
    return MeshData(quad.positions, quad.faces, quad.normals, quad.uvs, colours, "quad")


def _billboards() -> MeshData:
    """Nine camera-facing billboards on a 3x3 grid: each quad's four vertices share its
    centre and differ in their UV, the corner they are pushed to."""
    centres = np.array([(x, y, 0.0) for y in (-0.8, 0.0, 0.8) for x in (-0.8, 0.0, 0.8)])
    corners = np.array([(0, 0), (1, 0), (1, 1), (0, 1)], dtype=np.float64)
    positions = np.repeat(centres, 4, axis=0)
    base = np.arange(len(centres))[:, None] * 4
    faces = np.concatenate([base + np.array([0, 1, 2]), base + np.array([0, 2, 3])])
    return MeshData(positions, faces, None, np.tile(corners, (len(centres), 1)), None, "billboards")


def _particles(primitive: str = "triangles") -> MeshData:
    """A burst of 64 particles, each one vertex (velocity in the normal, four random numbers
    in the colour, the birth time in u) and one degenerate triangle (i, i, i): drawn as
    triangles nothing shows; as a point list (`primitive="points"`, what XNA 3's particle
    systems draw) each vertex is a sprite."""
    rng = np.random.default_rng(8)
    velocity = rng.normal(0, 1, (64, 3)) * (0.4, 0.6, 0.4) + (0, 0.5, 0)
    times = rng.uniform(0, 0.8, 64)
    return MeshData(
        np.zeros((64, 3)),
        np.repeat(np.arange(64)[:, None], 3, axis=1),
        velocity,
        np.column_stack([times, np.zeros(64)]),
        rng.uniform(0, 1, (64, 4)),
        "particles",
        primitive=primitive,
    )


def _corner_particles() -> MeshData:
    """XNA 4.0's particle vertices: 64 particles, each a quad of four vertices that share the
    particle's position (POSITION1), velocity, random numbers and birth time and differ in
    the corner (POSITION0, -1..1), which the vertex shader pushes out on screen."""
    burst = _particles()
    corners = np.array([(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0)], dtype=np.float64)
    count = len(burst.positions)
    base = np.arange(count)[:, None] * 4
    # Clockwise on screen (corner y up), so the default CullMode = CCW keeps them.
    faces = np.concatenate([base + np.array([0, 2, 1]), base + np.array([0, 3, 2])])
    four = functools.partial(np.repeat, repeats=4, axis=0)
    assert burst.normals is not None and burst.uvs is not None and burst.colors is not None
    return MeshData(
        np.tile(corners, (count, 1)),
        faces,
        four(burst.normals),
        four(burst.uvs),
        four(burst.colors),
        "corner-particles",
        channels={"POSITION1": four(np.asarray(burst.positions) + np.array([0, 0.2, 0]))},
    )


def _skinned(mesh: MeshData, index_scale: float) -> MeshData:
    """`mesh` skinned to two bones, as a skinned model's vertices carry them: BLENDINDICES0
    (bones 0 and 1, over `index_scale`: 1 for float indices, 255 for a D3DCOLOR the shader
    turns back with D3DCOLORtoUBYTE4) and BLENDWEIGHT0 (weights from the height, summing
    to 1)."""
    count = len(mesh.positions)
    indices = np.tile(np.array([0.0, 1.0, 0.0, 0.0]) / index_scale, (count, 1))
    upper = np.clip(0.5 + 0.5 * np.asarray(mesh.positions)[:, 1], 0, 1)
    weights = np.column_stack([1 - upper, upper, np.zeros(count), np.zeros(count)])
    channels = {"BLENDINDICES0": indices, "BLENDWEIGHT0": weights}
    return MeshData(
        mesh.positions, mesh.faces, mesh.normals, mesh.uvs, mesh.colors, mesh.name,
        channels=channels,
    )  # fmt: skip


def _layered(mesh: MeshData) -> MeshData:
    """A terrain grid with its layer weights in TEXCOORD1: four materials blended by where a
    vertex lies (sand near the middle, grass, rock and snow outwards)."""
    x, z = np.asarray(mesh.positions)[:, 0], np.asarray(mesh.positions)[:, 2]
    distance = np.hypot(x, z) / np.sqrt(2)
    layers = np.stack([np.clip(1 - abs(distance * 4 - k), 0, 1) for k in range(4)], axis=1)
    weights = layers / np.maximum(layers.sum(axis=1, keepdims=True), 1e-6)
    return MeshData(
        mesh.positions, mesh.faces, mesh.normals, mesh.uvs, mesh.colors, "layered-grid",
        channels={"TEXCOORD1": weights},
    )  # fmt: skip


def _lightmapped(mesh: MeshData) -> MeshData:
    """`mesh` with a second UV set in TEXCOORD1, as a light-map baker lays one out: here the
    front view's projection of the model onto the unit square, so each point has its own
    texel of the light map."""
    positions = np.asarray(mesh.positions)
    uv2 = np.column_stack([0.5 + 0.5 * positions[:, 0], 0.5 - 0.5 * positions[:, 1]])
    return MeshData(
        mesh.positions, mesh.faces, mesh.normals, mesh.uvs, mesh.colors, mesh.name,
        channels={"TEXCOORD1": np.clip(uv2, 0, 1)},
    )  # fmt: skip


@functools.cache
def mesh(name: str) -> MeshData:
    return MESHES[name]()


# (eye, world rotation about y in radians): "front" looks at the model a little from above,
# "close" at a small one (the unit cube) from its corner, "above" down at a grid in the xz
# plane.
VIEWS = {
    "front": ((0.0, 0.8, 3.2), 0.5),
    "close": ((1.2, 1.1, 1.6), 0.5),
    "above": ((0.0, 2.2, 2.0), 0.3),
}
LIGHT_EYE = (2.0, 4.0, 2.0)


def _texture_file(name: str) -> TextureData:
    return load_texture(ROOT / "textures" / name)


def _sky() -> TextureData:
    faces = ("px", "nx", "py", "ny", "pz", "nz")
    return load_cube_texture([ROOT / "textures" / f"sky_{f}.png" for f in faces])


def _normal_height() -> TextureData:
    """brick_normal.png with brick_height.png in alpha (parallax occlusion's one map)."""
    normal = _texture_file("brick_normal.png").levels[0]
    height = _texture_file("brick_height.png").levels[0]
    return make_texture(np.dstack([normal[..., :3], height[..., :1]]), name="normal_height")


def _noise_volume() -> TextureData:
    """16^3 smooth value noise in rgb (a fixed seed), alpha 1."""
    rng = np.random.default_rng(3)
    coarse = rng.uniform(0, 1, (4, 4, 4, 3))
    fine = np.kron(coarse, np.ones((4, 4, 4, 1)))
    for axis in range(3):  # a box blur along each axis makes the cells blend
        fine = (fine + np.roll(fine, 1, axis) + np.roll(fine, -1, axis)) / 3
    texels = np.concatenate([fine, np.ones((16, 16, 16, 1))], axis=3)
    return make_texture((texels * 255).round().astype(np.uint8), "3D", name="noise")


def _sprite() -> TextureData:
    """A soft round particle: white, alpha falling from the centre to the edge."""
    y, x = np.mgrid[0:32, 0:32] / 31.0 * 2 - 1
    alpha = np.clip(1 - np.hypot(x, y), 0, 1) ** 1.5
    texels = np.dstack([np.ones((32, 32, 3)), alpha[..., None]])
    return make_texture((texels * 255).round().astype(np.uint8), name="sprite")


def _shadow_disc() -> TextureData:
    """A shadow map holding an occluder (depth 0.2) in a disc in the middle, far (1) around."""
    y, x = np.mgrid[0:64, 0:64] / 63.0 * 2 - 1
    depth = np.where(np.hypot(x, y) < 0.45, 0.2, 1.0)
    texels = np.dstack([depth, np.zeros((64, 64, 2)), np.ones((64, 64))])
    return make_texture(
        (texels * 255).round().astype(np.uint8), name="shadow", generate_mipmaps=False
    )


def _stripes() -> TextureData:
    """128x1 texels: dark (0) for the first 40% of u, light (1) after, the edge a texel wide:
    what nvidia-stripe-texture.fx's texture shader fills its stripe texture with."""
    centres = (np.arange(128) + 0.5) / 128
    value = np.clip((centres - 0.4) * 128 + 0.5, 0, 1)
    texels = np.column_stack([value, value, value, np.ones(128)])[None]
    return make_texture((texels * 255).round().astype(np.uint8), name="stripes")


TEXTURES: dict[str, Callable[[], TextureData]] = {
    "brick": lambda: _texture_file("brick_color.png"),
    "brick-normal": lambda: _texture_file("brick_normal.png"),
    "brick-height": lambda: _texture_file("brick_height.png"),
    "dome-normal": lambda: _texture_file("dome_normal.png"),
    "canyon-height": lambda: _texture_file("canyon_height.png"),
    "reflective": lambda: _texture_file("reflective_color.png"),
    "sky": _sky,
    "normal-height": _normal_height,
    "noise": _noise_volume,
    "sprite": _sprite,
    "shadow-disc": _shadow_disc,
    "stripes": _stripes,
}


@functools.cache
def texture(name: str) -> TextureData:
    return TEXTURES[name]()


# ---- parameter values -----------------------------------------------------------------------

WORLD, VIEW, PROJECTION = Role("world"), Role("view"), Role("projection")
VIEW_PROJECTION, WORLD_VIEW_PROJECTION = Role("view_projection"), Role("world_view_projection")
WORLD_INVERSE_TRANSPOSE, VIEW_INVERSE = Role("world_inverse_transpose"), Role("view_inverse")
VIEW_PROJECTION_T = Role("view_projection_transposed")  # for mul(M, v) column-vector code
NORMAL_MATRIX = Role("normal_matrix")  # the world's inverse transpose, its upper 3x3
SKY_INVERSE = Role("sky_inverse_view_projection")
LIGHT_VIEW_PROJECTION = Role("light_view_projection")
EYE, EYE4 = Role("eye"), Role("eye4")
IDENTITY_PALETTE = Role("identity_palette")  # every bone matrix the identity


def transforms(view: str) -> dict[str, Any]:
    """Every Role's value for a view of VIEWS."""
    eye, turn = VIEWS[view]
    world = xna.create_rotation_y(turn)
    view_m = xna.create_look_at(eye, (0, 0, 0), (0, 1, 0))
    projection = xna.create_perspective_field_of_view(np.pi / 4, SIZE[0] / SIZE[1], 0.1, 100)
    light_view = xna.create_look_at(LIGHT_EYE, (0, 0, 0), (0, 1, 0))
    light_projection = xna.create_perspective_field_of_view(np.pi / 5, 1, 3, 7)
    rotation_only = view_m.copy()
    rotation_only[3, :3] = 0
    return {
        "world": world,
        "view": view_m,
        "projection": projection,
        "view_projection": view_m @ projection,
        "world_view_projection": world @ view_m @ projection,
        "world_inverse_transpose": np.linalg.inv(world).T,
        "normal_matrix": np.linalg.inv(world).T[:3, :3],
        "view_inverse": np.linalg.inv(view_m),
        "view_projection_transposed": (view_m @ projection).T,
        "sky_inverse_view_projection": np.linalg.inv(rotation_only @ projection),
        "light_view_projection": light_view @ light_projection,
        "eye": np.array(eye),
        "eye4": np.array([*eye, 1.0]),
    }


def parameter_value(role: Role, current: Any, view: str) -> Any:
    if role is IDENTITY_PALETTE:
        shape = np.shape(current)
        return np.broadcast_to(np.eye(shape[-2], shape[-1]), shape).copy()
    return transforms(view)[role.name]


# ---- outcomes -------------------------------------------------------------------------------


def first_error(exc: FxError) -> str:
    return exc.diagnostics[0].message


def compiled(effect: Effect) -> Any:
    return _compiled(effect.file)


@functools.cache
def _compiled(file: Path) -> Any:
    """The compiled effect (nothing in it changes when it is drawn; runtime Effects are made
    anew from it), compiled once a run."""
    from fxcompat.compiler import compile_effect

    return compile_effect(file, include_dirs=[REALWORLD])


def translate_outcome(effect: Effect) -> str | None:
    """Every stage up to the GLSL of every pass, in order; the first that fails names it."""
    return _translate_outcome(effect.file)


@functools.cache
def _translate_outcome(file: Path) -> str | None:
    from fxcompat.parse import parse
    from fxcompat.preprocess import preprocess
    from fxcompat.typecheck import check

    try:
        check(parse(preprocess(file, include_dirs=[REALWORLD])))
        result = _compiled(file)
    except FxError as exc:
        return first_error(exc)
    if not result.translation.passes:
        return "no pass was translated"
    return None


def link_outcome(effect: Effect) -> str | None:
    """`fxcompat check` of the file: each pass's GLSL compiled and linked by the driver."""
    from fxcompat.checking import COMPILED, FIXED_FUNCTION, CheckTask, check_file

    result = check_file(CheckTask(effect.file, include_dirs=(REALWORLD,)))
    if not result.ok:
        errors = [d for d in result.diagnostics if d["severity"] == "error"]
        return str(errors[0]["message"])
    statuses = [status for _, passes in result.techniques for _, status in passes]
    # A fallback pass with no shaders is warned about and not translated; the others link.
    if not statuses or any(status not in (COMPILED, FIXED_FUNCTION) for status in statuses):
        return f"passes not linked: {statuses}"
    return None


def prepared(effect: Effect, shot: Shot, ctx: Any) -> Any:
    """The runtime Effect on `ctx` with the shot's technique, textures and values set."""
    from fxcompat.runtime import Effect as RuntimeEffect

    runtime = RuntimeEffect(compiled(effect), ctx)
    runtime.current_technique = runtime.techniques[shot.technique]
    for name, key in shot.textures.items():
        runtime.parameters[name].set_value(texture(key))
    for name, value in shot.values.items():
        parameter = runtime.parameters[name]
        if isinstance(value, Role):
            value = parameter_value(value, parameter.value, shot.view)
        parameter.set_value(value)
    return runtime


def image_outcome(image: np.ndarray) -> str | None:
    """Why an (h, w, 4) uint8 image over CLEAR shows nothing meaningful, or None."""
    drawn = (image != np.array(CLEAR) * 255).any(axis=2)
    if drawn.mean() < 0.05:
        return "the image is the bare background"
    spread = np.ptp(image[drawn][:, :3].astype(np.int64), axis=0).max()
    if spread < 16:
        return "the image is one flat colour"
    return None


def gl_image(effect: Effect, shot: Shot, ctx: Any) -> tuple[Any, np.ndarray]:
    """The prepared effect and its GL image (FxError if a stage refuses)."""
    from fxcompat.runtime import render_effect

    runtime = prepared(effect, shot, ctx)
    image = render_effect(runtime, mesh(shot.model), SIZE, clear=CLEAR, keep_alpha=True)
    return runtime, image


def render_outcome(effect: Effect, shot: Shot, ctx: Any) -> str | None:
    try:
        _, image = gl_image(effect, shot, ctx)
    except FxError as exc:
        return first_error(exc)
    return image_outcome(image)


DISAGREE = "the GL and reference images disagree"


def reference_outcome(effect: Effect, shot: Shot, ctx: Any) -> str | None:
    """The reference renderer's RGBA8 image against the GL one: the first line says whether
    they agree, the second by how much."""
    from fxcompat.reference import render_reference_rgba8
    from tests.test_reference import MEAN_LIMIT, OUTLIER_SHARE, agreement

    try:
        runtime, gl = gl_image(effect, shot, ctx)
        reference = render_reference_rgba8(runtime, mesh(shot.model), SIZE, clear=CLEAR)
    except FxError as exc:
        return first_error(exc)
    mean, share = agreement(gl / 255.0, reference / 255.0)
    if mean <= MEAN_LIMIT and share <= OUTLIER_SHARE:
        return None
    return f"{DISAGREE}\nmean {mean * 255:.3f}/255, {share:.2%} of pixels off by over 4/255"


def settle(outcome: str | None, refusal: Refusal | None) -> None:
    """Pass when the stage worked and nothing was expected to fail; raise `Refused` when it
    failed exactly as `refusal` says (the test is marked xfail for that); fail otherwise."""
    headline = None if outcome is None else outcome.splitlines()[0]
    if refusal is None:
        assert outcome is None, outcome
    elif headline == refusal.message:
        raise Refused(outcome)
    else:
        assert outcome is None, f"refused differently now (update the table):\n{outcome}"


def refused_before(stage: str, effects: tuple[Effect, ...]) -> dict[str, Refusal]:
    """The refusals that stop an effect at or before `stage`, by the effect's path under
    tests/corpus/ (`realworld/<path>`), for the corpus-wide tests (goldens, round trip)."""
    return {
        f"realworld/{e.path}": e.refusal
        for e in effects
        if e.refusal is not None and STAGES.index(e.refusal.stage) <= STAGES.index(stage)
    }


def shots(effects: tuple[Effect, ...]) -> Iterator[tuple[Effect, Shot]]:
    for effect in effects:
        for shot in effect.shots:
            yield effect, shot
