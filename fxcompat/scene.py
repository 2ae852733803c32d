"""Drawing scenes: what `fxcompat render` draws, from a scene file or built from its options.

`render_scene` compiles the scene's effect, loads the content through XNA's ModelProcessor
options (`process_model`, `process_texture`) and draws every model with every pass of the
technique, setting the XNA transform parameters (World, WorldViewProjection, ..., by semantic
or name) per model unless the scene gives them; the CLI runs the same steps one by one to time
them. A scene without an effect gets BasicEffect, whose technique is picked from
TextureEnabled and VertexColorEnabled as XNA picks BasicEffect's shaders. A model drawn as
points is its vertices as a point list, as point sprites when the model says so; the built-in
`particles` model is a cloud made for the inputs the effect's vertex shaders read
(`content.particles`), and `Content.notes` says what it filled them with. The `Scene` record
and reading it from TOML are `fxcompat.scene_file`'s.
"""

from __future__ import annotations

import time
from collections.abc import Iterator, Mapping, Sequence
from contextlib import contextmanager
from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import numpy.typing as npt

from fxcompat.compiler import CompiledEffect, compile_effect
from fxcompat.content import (
    MeshData,
    TextureData,
    grid,
    load_cube_texture,
    load_model,
    load_processed_texture,
    process_model,
    uv_sphere,
)
from fxcompat.content.completion import complete_inputs
from fxcompat.content.particles import describe_cloud, particle_cloud
from fxcompat.content.primitives import clip_quad, preview_torus, y_up
from fxcompat.content.textures import MAX_TEXTURE_PIXELS
from fxcompat.diagnostics import Code, Diagnostic, DiagnosticSink, FxError, warning
from fxcompat.includes import IncludeRoot
from fxcompat.records import record
from fxcompat.runtime import Effect, RenderTarget, xna
from fxcompat.runtime.render import check_target_size
from fxcompat.runtime.states import restore_default_states
from fxcompat.scene_file import BASIC_EFFECT, Camera, Matrix, Scene, fit_value, load_scene
from fxcompat.source import Span
from fxcompat.types import Sampler, Texture

if TYPE_CHECKING:  # the rig imports this module: fxcompat.preview is imported where it is used
    from fxcompat.preview import Binding

__all__ = [
    "BASIC_EFFECT",
    "DEFAULT_LIGHTING",
    "Content",
    "Rendered",
    "basic_effect_technique",
    "bind_effect",
    "draw_compiled",
    "draw_scene",
    "enable_default_lighting",
    "load_content",
    "load_scene",
    "render_scene",
]

# BasicEffect.EnableDefaultLighting(): XNA's key, fill and back lights and ambient colour (also
# the defaults of effects/BasicEffect.fx). Directions are the way the light travels.
DEFAULT_LIGHTING: Mapping[str, Any] = {
    "LightingEnabled": True,
    "AmbientLightColor": (0.05333332, 0.09882354, 0.1819608),
    "DirLight0Enabled": True,
    "DirLight0Direction": (-0.5265408, -0.5735765, -0.6275069),
    "DirLight0DiffuseColor": (1.0, 0.9607844, 0.8078432),
    "DirLight0SpecularColor": (1.0, 0.9607844, 0.8078432),
    "DirLight1Enabled": True,
    "DirLight1Direction": (0.7198464, 0.3420201, 0.6040227),
    "DirLight1DiffuseColor": (0.9647059, 0.7607844, 0.4078432),
    "DirLight1SpecularColor": (0.0, 0.0, 0.0),
    "DirLight2Enabled": True,
    "DirLight2Direction": (0.4545195, -0.7660444, 0.4545195),
    "DirLight2DiffuseColor": (0.3231373, 0.3607844, 0.3937255),
    "DirLight2SpecularColor": (0.3231373, 0.3607844, 0.3937255),
}

# ---- drawing ----------------------------------------------------------------------------------


@record(frozen=True, slots=True)
class Content:
    # The meshes, one per scene model (a file named twice is loaded once), and the loaded
    # textures by parameter name, both processed with the scene's processor options; warnings:
    # what processing reported (tangent frames that fell back, with GenerateTangentFrames);
    # notes: what fxcompat filled in (the particle cloud's values), one line each.
    meshes: tuple[MeshData, ...]
    textures: Mapping[str, TextureData]
    warnings: tuple[Diagnostic, ...] = ()
    notes: tuple[str, ...] = ()


@contextmanager
def located(span: Span | None) -> Iterator[None]:
    """Give `span` to the diagnostics of an FxError raised inside that have no location."""
    try:
        yield
    except FxError as exc:
        if span is None or all(d.span is not None for d in exc.diagnostics):
            raise
        raise FxError(replace(d, span=d.span or span) for d in exc.diagnostics) from exc


def compile_scene(
    scene: Scene, half_pixel_offset: bool = False, include_root: IncludeRoot | None = None
) -> CompiledEffect:
    """`compile_effect` of the scene's effect with its defines, include directories and
    include root (`include_root`, as a batch found it, replaces the scene's own)."""
    with located(scene.spans.get("effect")):
        return compile_effect(
            scene.effect,
            defines=dict(scene.defines),
            include_dirs=scene.include_dirs,
            include_root=scene.include_root if include_root is None else include_root,
            half_pixel_offset=half_pixel_offset,
        )


def load_content(scene: Scene, compiled: CompiledEffect | None = None) -> Content:
    """Load every model and texture the scene names, the models through `process_model` and
    the textures through `process_texture` with `scene.processor` (its texture options, as
    XNA's ModelProcessor hands them to a model's textures); FxError located at the naming key.
    The particle cloud is made for `compiled`'s vertex inputs (the scene's effect compiled now
    when it is not given).
    """
    sink = DiagnosticSink()
    cache: dict[str | Path, MeshData] = {}
    notes: list[str] = []

    def effect() -> CompiledEffect:  # compiled at most once, and only when a step needs it
        nonlocal compiled
        if compiled is None:
            compiled = compile_scene(scene)
        return compiled

    for model in scene.models:
        if model.source == "particles" and "particles" not in cache:
            inputs = vertex_inputs(effect())
            cache["particles"] = particle_cloud(inputs)
            notes.append(f"the particles model is made for the effect: {describe_cloud(inputs)}")
        if model.source not in cache:
            with located(model.span):
                cache[model.source] = process_model(_mesh(model.source), scene.processor, sink=sink)
    meshes = tuple(_drawn(cache[m.source], m.drawn_as) for m in scene.models)
    if not scene.strict and meshes:
        meshes = _completed(meshes, effect(), notes)
    textures = {}
    texture_options = scene.processor.texture_options()
    texels = 0
    for texture in scene.textures:
        with located(texture.span):
            if texture.faces:  # a cube: faces as they are, with their mip chains
                mips = texture_options.generate_mipmaps
                textures[texture.name] = load_cube_texture(texture.faces, generate_mipmaps=mips)
            else:
                textures[texture.name] = load_processed_texture(texture.path, texture_options)
            texels += textures[texture.name].levels[0].size // 4
            _check_texels(texture.name, texels)
    return Content(meshes, textures, tuple(sink.items), tuple(notes))


# The most texels (level 0, every face and slice) one render's textures may hold in all: four
# textures at the largest size one may have. Each is held as bytes, on the GPU and, when the
# reference renderer samples it (a render's diagnosis does), as floats: many textures at the
# limit would not fit a grader's 2 GiB address space together.
MAX_RENDER_TEXELS = 4 * MAX_TEXTURE_PIXELS


def _check_texels(name: str, texels: int) -> None:
    if texels > MAX_RENDER_TEXELS:
        raise FxError.at(
            Code.TEXTURE,
            f"with texture {name!r} the render's textures hold {texels} texels in all; "
            f"fxcompat loads at most {MAX_RENDER_TEXELS} (four of 2048x2048) for one render",
        )


def _completed(
    meshes: tuple[MeshData, ...], compiled: CompiledEffect, notes: list[str]
) -> tuple[MeshData, ...]:
    """The meshes with the vertex inputs the effect reads and they lack filled in
    (`content.completion`: extra UV and colour sets, the bind pose, one identity instance);
    each fill is a note, said once however many models share it."""
    inputs = [a for p in compiled.translation.passes for a in p.interface.attributes]
    done: dict[int, MeshData] = {}
    for mesh in meshes:
        if id(mesh) not in done:
            done[id(mesh)], filled = complete_inputs(mesh, inputs)
            notes.extend(n for n in filled if n not in notes)
    return tuple(done[id(m)] for m in meshes)


def vertex_inputs(compiled: CompiledEffect) -> dict[str, int]:
    """Every vertex-input semantic the effect's passes read, with the most components any
    of them reads it with."""
    inputs: dict[str, int] = {}
    for p in compiled.translation.passes:
        for attribute in p.interface.attributes:
            inputs[attribute.semantic] = max(
                inputs.get(attribute.semantic, 0), attribute.components
            )
    return inputs


def _drawn(mesh: MeshData, primitive: str) -> MeshData:
    """The mesh as the model draws it: its vertices as a point list for points."""
    return mesh.as_points() if primitive != "triangles" and mesh.primitive != "points" else mesh


def _mesh(source: str | Path) -> MeshData:
    if source == "sphere":
        return y_up(uv_sphere())
    if source == "torus":
        return preview_torus()
    if source == "quad":
        return clip_quad()
    if source == "grid":  # dense enough to displace
        return grid(128)
    return load_model(source)


def bind_effect(
    scene: Scene,
    compiled: CompiledEffect,
    content: Content,
    ctx: Any = None,
    *,
    bindings: list[Binding] | None = None,
) -> Effect:
    """An `Effect` with the scene's technique, textures and values set, in that order (so a
    later value for the same name wins); errors are located where the scene gives them.
    Unless the scene is strict, the preview rig then fills in what the technique reads and
    nobody gave (`fxcompat.preview.fill_unset`); a `bindings` list given gets its guesses."""
    effect = Effect(compiled, ctx)
    if scene.technique is not None:
        with located(scene.spans.get("technique")):
            effect.current_technique = effect.techniques[scene.technique]
    for texture in scene.textures:
        with located(texture.span):
            parameter = effect.parameters[texture.name]
            if not isinstance(parameter.type, Texture | Sampler):  # a sampler: its own slot
                raise FxError.at(
                    Code.PARAMETER,
                    f"{texture.name!r} is a {parameter.type}, not a texture: give it numbers "
                    "(--set, or [parameters] in a scene)",
                )
            parameter.set_value(content.textures[texture.name])
    for value in scene.values:
        with located(value.span):
            parameter = effect.parameters[value.name]
            parameter.set_value(fit_value(parameter, value.numbers))
    if _is_basic_effect(scene.effect):
        _configure_basic_effect(scene, effect)
    if not scene.strict:
        from fxcompat.preview import fill_unset

        # BasicEffect samples its Texture only when TextureEnabled: none is needed until then.
        basic = _is_basic_effect(scene.effect) and not effect.parameters["TextureEnabled"].value
        guessed = fill_unset(scene, effect, frozenset({"Texture"} if basic else ()))
        if bindings is not None:
            bindings.extend(guessed)
    return effect


def _is_basic_effect(path: Path) -> bool:
    return path.resolve() == BASIC_EFFECT


def _configure_basic_effect(scene: Scene, effect: Effect) -> None:
    """What XNA's content pipeline does for a BasicEffect material: a texture given enables
    texturing (unless TextureEnabled is given); then, unless the scene names a technique,
    the technique is the one for TextureEnabled and VertexColorEnabled."""
    given = {v.name for v in scene.values}
    if any(t.name == "Texture" for t in scene.textures) and "TextureEnabled" not in given:
        effect.parameters["TextureEnabled"].set_value(True)
    if scene.technique is None:
        effect.current_technique = effect.techniques[basic_effect_technique(effect)]


def basic_effect_technique(effect: Effect) -> str:
    """The technique of effects/BasicEffect.fx for its TextureEnabled and VertexColorEnabled
    values: "BasicEffect", plus "Texture" and / or "VertexColor" (each reads only the vertex
    channels it needs), as XNA's BasicEffect picks a shader from those properties."""
    texture = bool(effect.parameters["TextureEnabled"].value)
    color = bool(effect.parameters["VertexColorEnabled"].value)
    return "BasicEffect" + ("Texture" if texture else "") + ("VertexColor" if color else "")


def enable_default_lighting(effect: Effect) -> None:
    """XNA's `BasicEffect.EnableDefaultLighting()`: lighting on, with the key, fill and back
    lights and the ambient colour of `DEFAULT_LIGHTING`, on an effect with BasicEffect's
    parameters (effects/BasicEffect.fx starts that way; this puts it back)."""
    for name, value in DEFAULT_LIGHTING.items():
        effect.parameters[name].set_value(value)


def draw_scene(
    scene: Scene, effect: Effect, content: Content, *, float32: bool = False
) -> npt.NDArray[Any]:
    """Draw each model with every pass of the current technique, the transform parameters set
    per model; returns (h, w, 4) RGBA, row 0 the top row: uint8, or with `float32=True` the
    unclamped float32 of an RGBA32F target. Alpha is made opaque unless `scene.keep_alpha`."""
    draw = _draw_reference if scene.renderer == "reference" else _draw_gl
    image = draw(scene, effect, content, float32)
    if not scene.keep_alpha:
        image[..., 3] = 1.0 if float32 else 255
    return image


def _posed_models(
    scene: Scene, effect: Effect, content: Content
) -> Iterator[tuple[Span | None, MeshData, bool]]:
    """Each model's span, mesh and whether the device draws point sprites, with the effect's
    transform parameters set for it first (those the scene gives itself are left alone;
    unless the scene is strict, the preview rig's too: `fxcompat.preview.pose`)."""
    explicit = {v.name for v in scene.values} | {t.name for t in scene.textures}
    if not scene.strict:
        from fxcompat.preview import pose
    for model, mesh in zip(scene.models, content.meshes, strict=True):
        set_transforms(effect, transform_values(model.world, scene.camera, scene.size), explicit)
        if not scene.strict:
            pose(effect, scene, model.world)
        yield model.span, mesh, model.drawn_as == "point_sprites"


def _draw_gl(scene: Scene, effect: Effect, content: Content, float32: bool) -> npt.NDArray[Any]:
    ctx = effect.ctx
    samples = min(scene.samples, ctx.max_samples) if scene.samples > 1 else 0
    if samples < scene.samples and scene.samples > 1:
        for first in effect.current_technique.passes[:1]:  # reported with the draw's warnings
            first.warnings.add(_fewer_samples(scene, samples, ctx.max_samples))
    with located(scene.spans.get("size")):
        target = RenderTarget(ctx, scene.size, float32=float32, samples=samples)
    try:
        target.clear(scene.clear)
        ctx.viewport = (0, 0, *scene.size)
        for span, mesh, sprites in _posed_models(scene, effect, content):
            for effect_pass in effect.current_technique.passes:
                effect_pass.apply()
                with located(span):
                    effect_pass.draw(mesh, point_sprites=sprites)
                restore_default_states(ctx)
        return target.read()
    finally:
        target.release()


def _fewer_samples(scene: Scene, samples: int, most: int) -> Diagnostic:
    """The warning for an MSAA sample count the driver lacks: it renders with its most."""
    message = (
        f"{scene.samples} samples per pixel asked for; the OpenGL driver multisamples with at "
        f"most {most} (GL_MAX_SAMPLES), so the image is drawn with {samples}"
    )
    return warning(Code.OPTION, message, scene.spans.get("samples"))


def _draw_reference(
    scene: Scene, effect: Effect, content: Content, float32: bool
) -> npt.NDArray[Any]:
    """`draw_scene` through the numpy reference renderer: no GL context is made. An RGBA8
    image is quantized as the GL target would be; an npy one is its float result as float32."""
    from fxcompat.reference import draw_reference, reference_target

    if scene.samples > 1:
        raise FxError.at(
            Code.OPTION,
            "the reference renderer does not multisample; render it larger and scale it down",
            scene.spans.get("samples"),
        )
    with located(scene.spans.get("size")):
        check_target_size(scene.size, "rgba32f" if float32 else "rgba8")
    target = reference_target(scene.size, scene.clear, rgba8=not float32)
    for span, mesh, sprites in _posed_models(scene, effect, content):
        with located(span):
            draw_reference(effect, mesh, target, point_sprites=sprites)
    image = target.image()  # uint8 for the RGBA8 target
    return image.astype(np.float32) if float32 else image


@record(frozen=True, slots=True)
class Rendered:
    # One drawn scene: the image; the effect as it drew (its values set) and the content
    # drawn; every guess of the preview rig; E0004 warnings saying why nothing shows when the
    # image is blank (`diagnose.explain_empty`); and the seconds loading and drawing took.
    image: npt.NDArray[Any]
    effect: Effect
    content: Content
    bindings: tuple[Binding, ...]
    diagnosis: tuple[Diagnostic, ...]
    timings: Mapping[str, float]

    def warnings(self, compiled: CompiledEffect) -> list[Diagnostic]:
        """What loading and drawing reported beyond the warnings of `compiled`, the effect
        drawn (the caller reports those itself, once), in order: the content's, the
        runtime's, then the diagnosis."""
        return [*self.content.warnings, *self.effect.runtime_warnings, *self.diagnosis]


def draw_compiled(
    scene: Scene,
    compiled: CompiledEffect,
    ctx: Any = None,
    *,
    float32: bool = False,
    bindings: Sequence[Binding] = (),
) -> Rendered:
    """Load, bind and draw `scene` with its compiled effect, as `fxcompat render` does;
    `bindings` are guesses made before (the rig's choice of model) and lead the list, then
    the content's notes (the vertex inputs filled in, the particle cloud), then the rig's
    values and textures. A blank
    image (`diagnose.looks_empty`) is diagnosed, strict or not: it is never silent."""
    from fxcompat.diagnose import explain_empty, looks_empty
    from fxcompat.preview import content_binding

    start = time.perf_counter()
    content = load_content(scene, compiled)
    loaded = time.perf_counter()
    guessed = [*bindings, *map(content_binding, content.notes)]
    effect = bind_effect(scene, compiled, content, ctx, bindings=guessed)
    image = draw_scene(scene, effect, content, float32=float32)
    drawn = time.perf_counter()
    diagnosis: list[Diagnostic] = []
    if looks_empty(image, scene.clear):
        diagnosis = explain_empty(effect, content.meshes, image, scene.clear)
    timings = {"content": loaded - start, "render": drawn - loaded}
    if diagnosis:
        timings["diagnosis"] = time.perf_counter() - drawn
    return Rendered(image, effect, content, tuple(guessed), tuple(diagnosis), timings)


def render_scene(scene: Scene, *, ctx: Any = None, float32: bool | None = None) -> npt.NDArray[Any]:
    """Compile, load, bind and draw `scene`; float32 defaults to the scene's format being npy."""
    wide = scene.format == "npy" if float32 is None else float32
    return draw_compiled(scene, compile_scene(scene), ctx, float32=wide).image


def transform_values(
    world: Matrix, camera: Camera | None, size: tuple[int, int]
) -> dict[str, npt.NDArray[np.float64]]:
    """The values of the transform parameters for one model, by upper-case semantic or name:
    WORLD, VIEW, PROJECTION, their products, inverses and inverse transposes, and the eye
    (EYEPOSITION, CAMERAPOSITION) when there is a camera. Without one, View and Projection
    are identity, so World maps straight to clip space."""
    view = projection = xna.identity()
    if camera is not None:
        view, projection = camera.view(), camera.projection(size)
    world_view = world @ view
    values = {
        "WORLD": world,
        "VIEW": view,
        "PROJECTION": projection,
        "WORLDVIEW": world_view,
        "VIEWPROJECTION": view @ projection,
        "WORLDVIEWPROJECTION": world_view @ projection,
        "WORLDINVERSE": _inverse(world),
        "WORLDINVERSETRANSPOSE": _inverse(world).T,
        "VIEWINVERSE": _inverse(view),
        "WORLDVIEWINVERSETRANSPOSE": _inverse(world_view).T,
    }
    if camera is not None:
        values["EYEPOSITION"] = values["CAMERAPOSITION"] = np.asarray(camera.position)
    return values


def _inverse(m: Matrix) -> Matrix:
    try:
        inverse = np.linalg.inv(m)
    except np.linalg.LinAlgError:  # a flattening world (scale 0): the pseudo-inverse
        inverse = np.linalg.pinv(m)
    return np.asarray(inverse, dtype=np.float64)


def set_transforms(
    effect: Effect, values: Mapping[str, npt.NDArray[np.float64]], explicit: set[str]
) -> None:
    """Set each parameter whose semantic (else name) is a key of `values` and whose name is not
    in `explicit`. A float3x3 or float4x3 takes the matrix's upper-left part, a float4 eye
    gets w = 1; a parameter of another shape is left alone."""
    for parameter in effect.parameters:
        key = (parameter.semantic or parameter.name).upper()
        if parameter.name in explicit or key not in values:
            continue
        fitted = _fit_transform(values[key], np.shape(parameter.value))
        if fitted is not None:
            parameter.set_value(fitted)


def _fit_transform(
    value: npt.NDArray[np.float64], shape: tuple[int, ...]
) -> npt.NDArray[np.float64] | None:
    if value.shape == shape:
        return value
    if value.ndim == 2 and len(shape) == 2 and shape[0] <= 4 and shape[1] <= 4:
        return value[: shape[0], : shape[1]]
    if value.shape == (3,) and shape == (4,):
        return np.append(value, 1.0)
    return None
