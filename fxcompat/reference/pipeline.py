"""One draw through the reference pipeline: vertex stage, rasterizer, pixel stage, output.

This module owns how the stages meet, by D3D's rules and independently of the GLSL path's
interface: vertex inputs come from the mesh's channels by semantic (`build_vertex_channels`,
missing components read as D3D's (0, 0, 0, 1)); entry parameters and results are flattened
into semantic slots through structs; the vertex shader's POSITION/SV_Position is the clip-space
position and every other output a varying, matched to pixel-shader inputs by semantic (a
varying the pixel shader reads but nobody wrote reads 0); POSITION/SV_Position/VPOS in a pixel
shader is the pixel position (x + 0.5, y + 0.5, z, w), VFACE is +1 on clockwise (front) faces;
`nointerpolation` and integer varyings take the first vertex of the triangle (D3D's provoking
vertex), `noperspective` ones interpolate in screen space; compile-time arguments feed the
`uniform` parameters (a constant, or the current value of the parameter an argument names); a
pass whose shaders parameters pick draws with the pair the current values pick. A pass with no
vertex shader takes POSITION0 as clip space and the pixel
shader's inputs from the mesh (SpriteBatch's role); `PixelShader = NULL` writes the vertex
colour (or white). The pixel shader's COLOR0/SV_Target0 is the colour written and DEPTH its
depth; the alpha test of the pass (AlphaTestEnable, AlphaFunc, AlphaRef) is applied to it.
A "points" mesh is a point list (`points.py`): each point a square of the vertex shader's PSIZE
(else the pass's PointSize) clamped to PointSize_Min..PointSize_Max, its varyings the vertex's,
and, drawn as point sprites, TEXCOORD0 the sprite coordinate; SV_VertexID is the vertex's index.
"""

from __future__ import annotations

import warnings
from collections.abc import Callable, Iterator
from typing import Any

import numpy as np

from fxcompat import ast
from fxcompat.content import MeshData, TextureData, build_vertex_channels
from fxcompat.content.textures import black_texture, check_dimension
from fxcompat.diagnostics import Code, DiagnosticSink, FxError
from fxcompat.effect.model import Pass, Reference, ShaderRef, is_fixed_function
from fxcompat.effect.preshader import select as select_variant
from fxcompat.glsl import fixed_function_message
from fxcompat.glsl.points import PointStates
from fxcompat.records import record
from fxcompat.reference import raster
from fxcompat.reference.evaluator import Evaluator
from fxcompat.reference.output import Fragments, Framebuffer
from fxcompat.reference.points import PointBatch, point_quads, setup_points
from fxcompat.reference.sampling import TextureUnit
from fxcompat.reference.values import (
    NDArray,
    Value,
    cast_kind,
    components,
    convert,
    numeric_kind,
    parameter_value,
    shape_of,
    unsupported,
    zeros,
)
from fxcompat.runtime.states import PassStates, resolve_pass_states, resolve_sampler
from fxcompat.semantics import VERTEX_SYSTEM_VALUES, normalize_semantic, semantic_span
from fxcompat.source import Span
from fxcompat.typecheck import FunctionInfo, Symbol
from fxcompat.types import FLOAT, INT, Kind, Matrix, Scalar, Struct, Type, Vector, component_count

FLOAT4 = Vector(Kind.FLOAT, 4)
_POSITIONS = {"POSITION0", "SV_POSITION0"}
_PIXEL_BUILTINS = {"POSITION0", "SV_POSITION0", "VPOS0", "VFACE0"}
_DEFAULTS = (0.0, 0.0, 0.0, 1.0)  # what a missing vector component reads in D3D
_DEPTH_STEP = 2.0**-24  # DepthBias units: the 24-bit depth buffer's resolution
_ALPHA_TESTS: dict[str, Callable[[NDArray, float], NDArray]] = {
    "never": lambda a, r: np.zeros(a.shape, dtype=bool),
    "less": np.less,
    "equal": np.equal,
    "lessequal": np.less_equal,
    "greater": np.greater,
    "notequal": np.not_equal,
    "greaterequal": np.greater_equal,
    "always": lambda a, r: np.ones(a.shape, dtype=bool),
}


class ReferenceWarning(UserWarning):
    """Something the reference render could not draw as written (NaN positions or colours)."""


@record(frozen=True)
class Slot:
    # One semantic value an entry point reads or writes: where it sits (parameter index or
    # -1 for the result, then struct fields), its semantic, type and interpolation modifiers;
    # the semantic as written (for finding it in the source).
    root: int
    fields: tuple[str, ...]
    semantic: str
    type: Type
    modifiers: frozenset[str]
    written: str = ""


@record(frozen=True)
class Lanes:
    # L fragment lanes in 2x2 quads, from triangles or points alike: pixel column and row,
    # covered (else a helper lane), each lane's three source vertices with perspective and
    # screen-space weights (a point: its vertex three times, weight 1 on the first), depth
    # z/w, clip w, facing, draw-order key and depth bias; sprite (L, 2) the point-sprite
    # coordinate when point sprites are drawn.
    x: NDArray
    y: NDArray
    covered: NDArray
    faces: NDArray
    weights: NDArray
    screen: NDArray
    depth: NDArray
    w: NDArray
    front: NDArray
    order: NDArray
    bias: NDArray
    sprite: NDArray | None = None

    @property
    def count(self) -> int:
        return len(self.x)


@record(frozen=True)
class Varying:
    # A vertex-stage output by semantic: per-vertex values (V, *shape), HLSL type, modifiers.
    value: NDArray
    type: Type
    modifiers: frozenset[str]


def _slots(
    root: int, fields: tuple[str, ...], t: Type, semantic: str | None, modifiers: frozenset[str]
) -> list[Slot]:
    if isinstance(t, Struct):
        out = []
        for f in t.fields:
            nested = modifiers | frozenset(f.modifiers)
            out += _slots(root, (*fields, f.name), f.type, f.semantic or semantic, nested)
        return out
    if semantic is None:
        return []
    return [Slot(root, fields, normalize_semantic(semantic), t, modifiers, semantic)]


def input_slots(info: FunctionInfo) -> list[Slot]:
    """Every semantic an entry reads (parameters that are not `out` or `uniform`)."""
    out = []
    for index, p in enumerate(info.params):
        if ("out" in p.modifiers and "inout" not in p.modifiers) or "uniform" in p.modifiers:
            continue
        out += _slots(index, (), p.type, p.semantic, frozenset(p.modifiers))
    return out


def output_slots(info: FunctionInfo) -> list[Slot]:
    """Every semantic an entry writes (its result, `out` and `inout` parameters), each once."""
    found = _slots(-1, (), info.return_type, info.decl.semantic, frozenset())
    for index, p in enumerate(info.params):
        if "out" in p.modifiers or "inout" in p.modifiers:
            found += _slots(index, (), p.type, p.semantic, frozenset(p.modifiers))
    unique: dict[str, Slot] = {}
    for slot in found:
        unique.setdefault(slot.semantic, slot)
    return list(unique.values())


def widen(value: NDArray, src: Type, dst: Type, float_dtype: Any) -> NDArray:
    """A value read across an interface as another type: truncated, or widened with D3D's
    defaults (0, 0, 0, 1) for the missing components."""
    if src == dst or component_count(dst) <= component_count(src) or isinstance(dst, Matrix):
        return np.asarray(convert(value, src, dst, float_dtype))
    flat = components(np.asarray(value)).astype(np.float64)
    count = component_count(dst)
    pad = np.broadcast_to(
        np.array(_DEFAULTS[flat.shape[1] : count]), (flat.shape[0], count - flat.shape[1])
    )
    full = np.concatenate([flat, pad], axis=1)
    return cast_kind(full, numeric_kind(dst), float_dtype).reshape(full.shape[0], *shape_of(dst))


class PassRenderer:
    """Draws meshes with one pass of an effect into a Framebuffer."""

    def __init__(self, renderer: Renderer, model: Pass) -> None:
        if model.choices:  # the shaders the current parameter values pick, as D3D's preshader
            parameters = renderer.effect.parameters
            model = model.with_variant(select_variant(model, lambda name: parameters[name].value))
        self.renderer = renderer
        self.model = model
        self.typed = renderer.typed
        self.sink = renderer.sink
        self.states: PassStates = resolve_pass_states(
            model, DiagnosticSink(), renderer.effect.model.state_objects
        )
        if self.states.fill != "solid":
            raise unsupported(f"FillMode = {self.states.fill}", model.span)
        self.vertex = self._entry(model.vertex)
        self.pixel = self._entry(model.pixel)
        if self.vertex is None and self.pixel is None:
            raise FxError.at(Code.UNSUPPORTED, f"pass {model.name!r} has no shaders", model.span)

    def _entry(self, shader: ShaderRef | None) -> tuple[ShaderRef, FunctionInfo] | None:
        if shader is None:
            return None
        info = self.typed.function(shader.entry)
        if info is None:
            raise FxError.at(
                Code.UNKNOWN_ENTRY, f"entry point {shader.entry!r} not found", shader.span
            )
        return shader, info

    # ---- arguments

    def arguments(
        self, shader: ShaderRef, info: FunctionInfo, inputs: dict[str, NDArray]
    ) -> list[Value]:
        """Entry arguments: `inputs` by semantic (converted to each slot's type), compile-time
        arguments for `uniform` parameters, zeros elsewhere."""
        fdt = self.renderer.float_dtype
        args = [zeros(p.type, fdt) for p in info.params]
        uniform = [i for i, p in enumerate(info.params) if "uniform" in p.modifiers]
        for index, arg in zip(uniform, shader.args, strict=False):
            t = info.params[index].type
            if arg.parameter is not None:  # `VS(gWorldXf)`: the parameter's value
                args[index] = self.renderer.uniform(self.typed.globals[arg.parameter])
            elif arg.value is not None:
                args[index] = parameter_value(arg.value, t, fdt, "")
        for slot in input_slots(info):
            if slot.semantic in inputs:
                args[slot.root] = _put(args[slot.root], slot.fields, inputs[slot.semantic])
        return args

    # ---- vertex stage

    def vertex_stage(self, mesh: MeshData) -> tuple[NDArray, dict[str, Varying], NDArray | None]:
        """Clip-space positions (V, 4) float64, the varyings by semantic, and the PSIZE output
        (V,) float64 if the vertex shader writes one."""
        fdt = self.renderer.float_dtype
        if self.vertex is None:
            return (*self._passthrough(mesh), None)
        shader, info = self.vertex
        slots = input_slots(info)
        read = [s for s in slots if s.semantic not in VERTEX_SYSTEM_VALUES]
        spans = self._semantic_spans(info, read)
        matrices: dict[str, int] = {}
        for slot in read:  # two matrix inputs on one semantic: the channel for the wider
            if isinstance(slot.type, Matrix):
                elements = max(matrices.get(slot.semantic, 0), _stream_elements(slot))
                matrices[slot.semantic] = elements
        channels = build_vertex_channels(
            mesh, [s.semantic for s in read], spans=spans, matrices=matrices
        )
        inputs = {}
        for slot in slots:
            if slot.semantic in VERTEX_SYSTEM_VALUES:  # the vertex's index; one instance
                index = np.arange(mesh.vertex_count) * (slot.semantic == "SV_VERTEXID0")
                inputs[slot.semantic] = widen(index, INT, slot.type, fdt)
                continue
            channel = channels[normalize_semantic(slot.semantic)]
            if isinstance(slot.type, Matrix):
                row_major = "row_major" in slot.modifiers
                inputs[slot.semantic] = _matrix_from_channel(channel, slot.type, row_major, fdt)
            else:
                inputs[slot.semantic] = _from_channel(channel, slot.type, fdt)
        evaluator = self.renderer.evaluator(mesh.vertex_count, quads=False)
        result, params = evaluator.run(info, self.arguments(shader, info, inputs))
        position = sizes = None
        varyings: dict[str, Varying] = {}
        for slot in output_slots(info):
            value = _pick(result if slot.root < 0 else params[slot.root], slot.fields)
            value = np.broadcast_to(
                np.asarray(value), (mesh.vertex_count, *np.asarray(value).shape[1:])
            )
            if slot.semantic in _POSITIONS:
                position = widen(value, slot.type, FLOAT4, np.float64)
            elif slot.semantic == "PSIZE0":  # the point size, not a varying
                sizes = np.asarray(widen(value, slot.type, FLOAT, np.float64), np.float64)
            else:
                varyings[slot.semantic] = Varying(value, slot.type, slot.modifiers)
        if position is None:
            raise FxError.at(
                Code.BAD_SEMANTIC,
                f"vertex shader {info.decl.name!r} writes no POSITION output",
                shader.span,
            )
        return position, varyings, sizes

    def _semantic_spans(self, info: FunctionInfo, slots: list[Slot]) -> dict[str, Span]:
        """Where the effect names each input semantic, for a message about a mesh that
        lacks it: at the semantic of the parameter or struct member that reads it."""
        fields = {
            (decl.name, f.name): f.span
            for decl in self.typed.module.decls
            if isinstance(decl, ast.StructDecl)
            for f in decl.fields
        }
        spans: dict[str, Span] = {}
        for slot in slots:
            param = info.params[slot.root]
            where = param.span
            t = param.type
            for name in slot.fields:  # the innermost member that names a semantic
                assert isinstance(t, Struct)
                member = t.field(name)
                if member is not None and member.semantic is not None:
                    where = fields.get((t.name, name), where)
                t = member.type if member is not None else t
            spans.setdefault(slot.semantic, semantic_span(where, slot.written))
        return spans

    def _passthrough(self, mesh: MeshData) -> tuple[NDArray, dict[str, Varying]]:
        """No vertex shader: POSITION0 as given (clip space), the pixel shader's inputs from
        the mesh channels of their semantics."""
        assert self.pixel is not None
        wanted = [s for s in input_slots(self.pixel[1]) if s.semantic not in _PIXEL_BUILTINS]
        channels = build_vertex_channels(mesh, ["POSITION0", *(s.semantic for s in wanted)])
        position = _from_channel(channels["POSITION0"], FLOAT4, np.float64)
        fdt = self.renderer.float_dtype
        varyings = {
            s.semantic: Varying(
                _from_channel(channels[s.semantic], s.type, fdt), s.type, s.modifiers
            )
            for s in wanted
        }
        return position, varyings

    # ---- drawing

    def draw(self, mesh: MeshData, target: Framebuffer, point_sprites: bool | None = None) -> None:
        clip, varyings, sizes = self.vertex_stage(mesh)
        bad = ~np.all(np.isfinite(clip), axis=1)
        if bad.any():
            self.renderer.warn(
                f"{int(bad.sum())} vertices have a NaN or infinite position; "
                "their triangles are not drawn"
            )
        if mesh.primitive == "points":
            batches = self._point_lanes(clip, sizes, point_sprites, target.size)
        else:
            batches = self._triangle_lanes(clip, mesh.faces, target.size)
        nan = 0
        for lanes in batches:
            fragments = self._shade(lanes, varyings)
            nan += int(np.isnan(fragments.color).any(axis=1).sum())
            target.merge(fragments, self.states)
        if nan:
            self.renderer.warn(
                f"pass {self.model.name!r}: the pixel shader wrote NaN colour "
                f"components at {nan} fragments"
            )

    def _triangle_lanes(
        self, clip: NDArray, faces: NDArray, size: tuple[int, int]
    ) -> Iterator[Lanes]:
        positions, weights, screen, source = raster.clip_triangles(clip, faces)
        triangles = raster.setup(
            positions, weights, screen, source, size, self.states.cull, self.renderer.pixel_offset
        )
        bias = self._depth_bias(triangles)
        scissor = self.renderer.scissor if self.states.scissor else None
        for batch in raster.quads(triangles, size, scissor):
            weights, screen, depth, w = raster.interpolation(triangles, batch)
            source = triangles.source[batch.triangle]
            yield Lanes(
                batch.x, batch.y, batch.covered, faces[source], weights, screen, depth, w,
                triangles.front[batch.triangle], source, bias[batch.triangle],
            )  # fmt: skip

    def _point_lanes(
        self,
        clip: NDArray,
        sizes: NDArray | None,
        point_sprites: bool | None,
        size: tuple[int, int],
    ) -> Iterator[Lanes]:
        """A point list's lanes: squares of the PSIZE output (else PointSize), clamped."""
        states = self.states.points
        sprites = self._draws_sprites(states, sizes is not None, point_sprites)
        if sizes is None:
            sizes = np.full(len(clip), states.clamp(states.size))
        else:
            unknown = int(np.isnan(sizes).sum())
            if unknown:
                self.renderer.warn(f"{unknown} points have a NaN PSIZE; they are not drawn")
            with np.errstate(invalid="ignore"):  # NaN stays NaN: that point is not drawn
                sizes = np.minimum(np.maximum(sizes, states.size_min), states.size_max)
        points = setup_points(clip, sizes, size, self.renderer.pixel_offset)
        scissor = self.renderer.scissor if self.states.scissor else None
        one = np.array([1.0, 0.0, 0.0])
        for batch in point_quads(points, size, scissor):
            vertex = points.source[batch.point]
            yield _point_lanes(batch, points, vertex, one, sprites)

    def _draws_sprites(self, states: PointStates, sized: bool, device: bool | None) -> bool:
        """Point sprites: the pass's PointSpriteEnable, else the host's, for a pass that
        sizes its points (a PSIZE output, or a point state: the same rule as the GL path)."""
        return (sized or states.draws_points) and states.sprites(bool(device))

    def _depth_bias(self, triangles: raster.Setup) -> NDArray:
        slope, units = self.states.depth_bias
        bias = np.full(triangles.count, units * _DEPTH_STEP)
        if slope:
            bias = bias + slope * raster.depth_slope(triangles)
        return bias

    def _shade(self, lanes: Lanes, varyings: dict[str, Varying]) -> Fragments:
        fdt = self.renderer.float_dtype
        count = lanes.count
        if self.pixel is None:
            colour = varyings.get("COLOR0")
            value = (
                np.ones((count, 4), dtype=fdt)
                if colour is None
                else widen(
                    _interpolate(colour, lanes.faces, lanes.weights, lanes.screen, fdt),
                    colour.type,
                    FLOAT4,
                    fdt,
                )
            )
            killed = np.zeros(count, dtype=bool)
            shaded_depth = None
        else:
            shader, info = self.pixel
            inputs = self._pixel_inputs(info, lanes, varyings)
            evaluator = self.renderer.evaluator(count, quads=True)
            result, params = evaluator.run(info, self.arguments(shader, info, inputs))
            value, shaded_depth = self._pixel_outputs(info, result, params, count)
            killed = evaluator.killed
        # Depth bias moves the interpolated depth, not one the shader writes (as polygon offset).
        biased = lanes.depth + lanes.bias if shaded_depth is None else shaded_depth
        fragment_depth = np.clip(np.nan_to_num(biased, nan=1.0), 0.0, 1.0)
        live = lanes.covered & ~killed & self._alpha_test(value)
        pixel = lanes.y * self.renderer.size[0] + lanes.x
        return Fragments(
            pixel[live], lanes.order[live], fragment_depth[live], value[live], lanes.front[live]
        )

    def _pixel_inputs(
        self, info: FunctionInfo, lanes: Lanes, varyings: dict[str, Varying]
    ) -> dict[str, NDArray]:
        fdt = self.renderer.float_dtype
        centre = 0.5 - self.renderer.pixel_offset
        position = np.stack(
            [lanes.x + centre, lanes.y + centre, lanes.depth, lanes.w], axis=1
        ).astype(fdt)
        inputs = {}
        for slot in input_slots(info):
            if slot.semantic in ("POSITION0", "SV_POSITION0", "VPOS0"):
                inputs[slot.semantic] = widen(position, FLOAT4, slot.type, fdt)
            elif slot.semantic == "VFACE0":
                inputs[slot.semantic] = widen(
                    np.where(lanes.front, 1.0, -1.0).astype(fdt), FLOAT, slot.type, fdt
                )
            elif slot.semantic == "TEXCOORD0" and lanes.sprite is not None:
                sprite = lanes.sprite.astype(fdt)
                inputs[slot.semantic] = widen(sprite, Vector(Kind.FLOAT, 2), slot.type, fdt)
            elif slot.semantic in varyings:
                varying = varyings[slot.semantic]
                value = _interpolate(varying, lanes.faces, lanes.weights, lanes.screen, fdt)
                inputs[slot.semantic] = widen(value, varying.type, slot.type, fdt)
            else:
                self.sink.warn(
                    Code.BAD_SEMANTIC,
                    f"pixel shader reads {slot.semantic} but the "
                    "vertex shader does not write it; it reads as 0",
                )
        return inputs

    def _pixel_outputs(
        self, info: FunctionInfo, result: Value, params: list[Value], lanes: int
    ) -> tuple[NDArray, NDArray | None]:
        fdt = self.renderer.float_dtype
        colour = np.zeros((lanes, 4), dtype=fdt)
        depth = None
        for slot in output_slots(info):
            value = np.asarray(_pick(result if slot.root < 0 else params[slot.root], slot.fields))
            semantic = slot.semantic.replace("SV_TARGET", "COLOR")
            if semantic == "COLOR0":
                colour = np.broadcast_to(widen(value, slot.type, FLOAT4, fdt), (lanes, 4))
            elif semantic in ("DEPTH0", "SV_DEPTH0"):
                depth = np.broadcast_to(widen(value, slot.type, FLOAT, np.float64), (lanes,))
        return np.asarray(colour), depth

    def _alpha_test(self, colour: NDArray) -> NDArray:
        """D3D9's alpha test on COLOR0's alpha, compared as the 8-bit value AlphaRef is."""
        enable = self.model.state("AlphaTestEnable")
        if enable is None or enable.value is not True:
            return np.ones(len(colour), dtype=bool)
        function, reference = self.model.state("AlphaFunc"), self.model.state("AlphaRef")
        for state in (function, reference):
            if state is not None and isinstance(state.value, Reference):
                raise unsupported(f"render state {state.name!r} bound to a parameter", state.span)
        name = str(function.value) if function is not None else "always"
        ref = reference.value if reference is not None else 0
        alpha = np.floor(np.clip(np.nan_to_num(colour[:, 3].astype(np.float64)), 0, 1) * 255 + 0.5)
        test = _ALPHA_TESTS.get(name, _ALPHA_TESTS["always"])
        return np.asarray(test(alpha, float(ref if isinstance(ref, int | float) else 0)))


class Renderer:
    """The effect's values, textures and compiled model shared by the passes of one draw."""

    def __init__(
        self, effect: Any, size: tuple[int, int], float_dtype: Any, sink: DiagnosticSink | None
    ) -> None:
        self.effect = effect
        self.typed = effect.model.typed
        self.size = size
        self.float_dtype = float_dtype
        self.sink = sink if sink is not None else DiagnosticSink()
        self._report = sink is None
        self.scissor: tuple[int, int, int, int] | None = getattr(effect, "scissor_rectangle", None)
        self.pixel_offset = 0.5 if _half_pixel(effect) else 0.0
        self._uniforms: dict[str, Value] = {}
        self._units: dict[tuple[str, str | None, str], tuple[Any, TextureUnit]] = {}

    def warn(self, message: str) -> None:
        if self._report:
            warnings.warn(message, ReferenceWarning, stacklevel=5)
        self.sink.warn(Code.UNSUPPORTED, message)

    def passes(self) -> Iterator[PassRenderer]:
        for effect_pass in self.effect.current_technique.passes:
            if is_fixed_function(effect_pass.model):
                message = fixed_function_message(effect_pass.name)
                raise FxError.at(Code.UNSUPPORTED, message, effect_pass.model.span)
            yield PassRenderer(self, effect_pass.model)

    def evaluator(self, lanes: int, quads: bool) -> Evaluator:
        return Evaluator(self.typed, lanes, self.float_dtype, self.uniform, self.texture, quads)

    def uniform(self, symbol: Symbol) -> Value:
        if symbol.name not in self._uniforms:
            parameters = self.effect.parameters
            if symbol.name in parameters:
                raw = parameters[symbol.name].value
                value = parameter_value(raw, symbol.type, self.float_dtype, symbol.name)
            else:
                value = zeros(symbol.type, self.float_dtype)
            self._uniforms[symbol.name] = value
        return self._uniforms[symbol.name]

    def texture(self, sampler: str, texture: str | None, dimension: str) -> TextureUnit:
        """The unit a sampler reads: its texture parameter (D3D10: the texture named) with
        its states; an unset texture is one opaque black texel."""
        model = self.effect.model
        state = model.samplers.get(sampler)
        if state is not None and state.reduction is not None:
            raise unsupported(f"the {state.reduction} filter of sampler {sampler!r}", state.span)
        name = texture if texture is not None else (state.texture if state else None)
        if name is None:  # a sampler naming no texture reads the one set on it (runtime)
            name = sampler
        data = None
        if name is not None and name in self.effect.parameters:
            data = self.effect.parameters[name].value
        if data is None:
            data = black_texture(dimension)
        if not isinstance(data, TextureData):
            raise FxError.at(
                Code.PARAMETER,
                f"texture parameter {name!r} holds a GPU texture; "
                "the reference renderer reads TextureData only",
            )
        check_dimension(data, dimension, name or sampler)
        key = (sampler, name, dimension)
        cached = self._units.get(key)
        if cached is None or cached[0] is not data:
            unit = TextureUnit.make(data, dimension, resolve_sampler(state), self.float_dtype)
            cached = (data, unit)
            self._units[key] = cached
        return cached[1]


def _half_pixel(effect: Any) -> bool:
    """Whether the effect was compiled with D3D9's half-pixel offset (a compile option)."""
    translation = getattr(getattr(effect, "compiled", None), "translation", None)
    passes = getattr(translation, "passes", ())
    return any(getattr(getattr(p, "interface", None), "half_pixel_offset", False) for p in passes)


def _point_lanes(
    batch: PointBatch, points: Any, vertex: NDArray, one: NDArray, sprites: bool
) -> Lanes:
    """A point batch as shading lanes: each lane reads its point's vertex alone."""
    count = batch.lanes
    weights = np.broadcast_to(one, (count, 3))
    return Lanes(
        batch.x, batch.y, batch.covered, np.repeat(vertex[:, None], 3, axis=1), weights,
        weights, points.depth[batch.point], points.w[batch.point], np.ones(count, dtype=bool),
        vertex, np.zeros(count), batch.sprite if sprites else None,
    )  # fmt: skip


def _from_channel(channel: NDArray, t: Type, float_dtype: Any) -> NDArray:
    """A mesh channel (V, k) read as an input of type `t` (missing components: 0, 0, 0, 1)."""
    data = np.asarray(channel, dtype=np.float64)
    if not isinstance(t, Scalar | Vector):
        raise unsupported(f"a vertex input of type '{t}'")
    source = Vector(Kind.FLOAT, data.shape[1]) if data.shape[1] > 1 else FLOAT
    if isinstance(source, Scalar):
        data = data[:, 0]
    return widen(data, source, t, float_dtype)


def _stream_elements(slot: Slot) -> int:
    """How many vertex-stream elements (registers) a matrix input reads: one per column, as
    D3D packs a column_major input (HLSL's default), one per row for a row_major one."""
    assert isinstance(slot.type, Matrix)
    return slot.type.rows if "row_major" in slot.modifiers else slot.type.cols


def _matrix_from_channel(channel: NDArray, t: Matrix, row_major: bool, float_dtype: Any) -> NDArray:
    """A matrix channel (V, e, k), its elements the registers of the stream, read as the
    matrix input `t`: element j is row j of a row_major input and column j of a column_major
    one; components past the channel's read as D3D's defaults (0, 0, 0, 1)."""
    count, width = (t.rows, t.cols) if row_major else (t.cols, t.rows)
    data = np.asarray(channel, dtype=np.float64)[:, :count, :width]
    defaults = np.array(_DEFAULTS[data.shape[2] : width])
    pad = np.broadcast_to(defaults, (*data.shape[:2], len(defaults)))
    full = np.concatenate([data, pad], axis=2)
    matrix = full if row_major else np.swapaxes(full, 1, 2)
    return cast_kind(matrix, numeric_kind(t), float_dtype)


def _interpolate(
    varying: Varying, faces: NDArray, weights: NDArray, screen: NDArray, float_dtype: Any
) -> NDArray:
    """A varying at each lane: perspective-correct, screen-linear (noperspective) or the
    first vertex's value (nointerpolation and integer types)."""
    values = varying.value
    integer = isinstance(varying.type, Scalar | Vector | Matrix) and not varying.type.kind.is_float
    if "nointerpolation" in varying.modifiers or integer:
        return np.asarray(values[faces[:, 0]])
    w = screen if "noperspective" in varying.modifiers else weights
    corners = values[faces].astype(np.float64)  # (L, 3, *shape)
    shaped = w.reshape(w.shape + (1,) * (corners.ndim - 2))
    return np.asarray(np.sum(shaped * corners, axis=1), dtype=float_dtype)


def _put(value: Value, fields: tuple[str, ...], leaf: NDArray) -> Value:
    if not fields:
        return leaf
    updated = dict(value)
    updated[fields[0]] = _put(value[fields[0]], fields[1:], leaf)
    return updated


def _pick(value: Value, fields: tuple[str, ...]) -> Value:
    for name in fields:
        value = value[name]
    return value
