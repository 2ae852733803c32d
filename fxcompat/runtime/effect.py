"""The XNA-shaped `Effect`: parameters by name, techniques, passes, `apply()` and drawing.

`effect.parameters["World"].set_value(m)`, `effect.current_technique = effect.techniques[...]`,
`for p in effect.current_technique.passes: p.apply(); p.draw(mesh)`. Values live in Python until
a pass is applied; GL programs, textures, samplers and vertex arrays are made on first use on
the effect's context and cached. A mesh whose primitive is "points" is drawn as a point
list (`runtime.points`: sizes, sprites and clipping as D3D9's). Matrices are numpy 4x4 in XNA
`Matrix` memory order and upload unchanged (see the convention in `glsl/lower.py`).
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

import numpy as np

from fxcompat.compiler import CompiledEffect
from fxcompat.constvalue import to_numpy
from fxcompat.content import MeshData, TextureData, build_vertex_channels
from fxcompat.content.mesh import require_something_to_draw
from fxcompat.diagnostics import Code, DiagnosticSink, FxError
from fxcompat.effect import Parameter, Pass, is_fixed_function
from fxcompat.effect.preshader import select as select_variant
from fxcompat.glsl import PassGLSL, fixed_function_message
from fxcompat.glsl.interface import (
    HALF_PIXEL_UNIFORM,
    POINT_CLIP_UNIFORM,
    POINT_SPRITE_UNIFORM,
    SPRITE_TEXCOORD,
    UniformLeaf,
)
from fxcompat.runtime import states as st
from fxcompat.runtime.context import driver_error, shared_context
from fxcompat.runtime.points import draws_sprites, point_draw, triangle_draw
from fxcompat.runtime.textures import GpuTexture, check_dimension, make_sampler, upload_texture
from fxcompat.runtime.values import (
    checked_array,
    checked_value,
    plain_shape,
    value_at,
    value_bytes,
    zero_value,
)
from fxcompat.source import Span
from fxcompat.suggest import did_you_mean
from fxcompat.types import Array, Sampler, Texture


class EffectParameter:
    """One effect parameter: its declaration and the value the application set."""

    def __init__(self, declaration: Parameter, sampler_texture: str | None = None):
        self.declaration = declaration
        # For a sampler: the texture parameter its state names (`Texture = <T>`), if any.
        self.sampler_texture = sampler_texture
        self._value: Any = None
        # The initializer's value as the runtime holds values: numpy arrays (the model keeps
        # it as plain `constvalue.Value`s, which compiling needs no numpy for).
        self._default: Any = to_numpy(declaration.default)
        self.version = 0  # bumped on every set, so cached GL textures know when to re-upload
        self._shape = plain_shape(declaration.type)  # numbers: set_value's one check
        self._bytes: tuple[int, dict[tuple[Any, ...], bytes]] | None = None  # version, by leaf
        self._plain: tuple[int, bytes] | None = None  # version, the whole value's bytes

    name = property(lambda self: self.declaration.name)
    semantic = property(lambda self: self.declaration.semantic)
    annotations = property(lambda self: self.declaration.annotations)
    type = property(lambda self: self.declaration.type)

    @property
    def value(self) -> Any:
        """The value set, else the initializer's default, else zeros (textures: None)."""
        if self._value is not None:
            return self._value
        if self._default is not None:
            return self._default
        if isinstance(self.type, Texture | Sampler):
            return None
        return zero_value(self.type)

    def set_value(self, value: Any) -> None:
        """Set a number/array of the parameter's shape, or a TextureData for a texture, or
        for a sampler that names no texture (`sampler S : register(s0);`), the texture it
        reads, as XNA's SpriteBatch binds one to the sampler's register."""
        if self._shape is not None:  # a number, vector, matrix or array of them
            declaration = self.declaration
            self._value = checked_array(declaration.name, declaration.type, value, self._shape)
            self.version += 1
            return
        t = self.type
        if isinstance(t, Sampler) and (self.sampler_texture is not None or t.dim == "STATE"):
            what = f"texture {self.sampler_texture!r}" if self.sampler_texture else "textures"
            raise FxError.at(
                Code.PARAMETER, f"{self.name!r} is a sampler of {what}; set the texture instead"
            )
        if isinstance(t, Texture | Sampler):
            if value is not None and not isinstance(value, TextureData | GpuTexture):
                raise FxError.at(
                    Code.PARAMETER, f"{self.name!r} expects a texture, not {type(value).__name__}"
                )
            if value is not None and t.dim:  # texture2D, textureCUBE...: checked now
                check_dimension(value, t.dim, self.name)
            self._value = value
        else:
            self._value = checked_value(self.name, t, value, self.value)
        self.version += 1

    def uniform_bytes(self, leaf: UniformLeaf | None = None) -> bytes:
        """The value (or, for a struct, one leaf of it) as its GLSL uniform reads it, packed
        once per value set."""
        if leaf is None:  # the common case, without the dictionary of a struct's leaves
            if self._plain is None or self._plain[0] != self.version:
                self._plain = (self.version, value_bytes(self.value, self.type))
            return self._plain[1]
        if self._bytes is None or self._bytes[0] != self.version:
            self._bytes = (self.version, {})
        packed = self._bytes[1]
        if leaf.path not in packed:
            packed[leaf.path] = value_bytes(value_at(self.value, leaf.path), leaf.type)
        return packed[leaf.path]

    def __repr__(self) -> str:
        return f"EffectParameter({self.name!r}, {self.type})"


class EffectParameterCollection:
    """Parameters by name (`KeyError` becomes an FxError naming the known ones)."""

    def __init__(self, parameters: list[EffectParameter]):
        self._by_name = {p.name: p for p in parameters}

    def __getitem__(self, name: str) -> EffectParameter:
        try:
            return self._by_name[name]
        except KeyError:
            known = ", ".join(sorted(self._by_name)) or "none"
            hint = did_you_mean(name, self._by_name)
            raise FxError.at(
                Code.PARAMETER, f"the effect has no parameter {name!r}{hint} (it has: {known})"
            ) from None

    def __contains__(self, name: object) -> bool:
        return name in self._by_name

    def get(self, name: str) -> EffectParameter | None:
        """The parameter `name`, or None when the effect has none of that name."""
        return self._by_name.get(name)

    def __iter__(self) -> Iterator[EffectParameter]:
        return iter(self._by_name.values())

    def __len__(self) -> int:
        return len(self._by_name)

    def by_semantic(self, semantic: str) -> EffectParameter | None:
        wanted = semantic.upper()
        return next((p for p in self if (p.semantic or "").upper() == wanted), None)


class PassProgram:
    """One pair of shaders of a pass as a GL program (made on first use), with the uniforms,
    samplers and vertex arrays it is fed through."""

    def __init__(self, effect: Effect, model: Pass, glsl: PassGLSL):
        self.effect = effect
        self.model = model
        self.glsl = glsl
        self._program: Any = None
        # (GL uniform, parameter, struct leaf or None, bytes the driver keeps of it)
        self._uniforms: list[tuple[Any, EffectParameter, UniformLeaf | None, int | None]] = []
        # The parameter version each of `_uniforms` last wrote into this program (-1: none):
        # a GL program keeps its uniforms, so a value not set again is not written again.
        self._written: list[int] = []
        self._half_pixel: Any = None
        self.point_uniforms: dict[str, Any] = {}  # "clip", "sprite": those the driver kept
        # id(mesh) -> (mesh, vertex array); the mesh is held so its id cannot be reused by
        # another mesh while the entry exists.
        self._vaos: dict[int, tuple[MeshData, Any]] = {}
        self._samplers: list[Any] = []
        # (texture parameter, dimension, unit, sampler) of each sampler the program reads,
        # resolved on the first feed.
        self._units: list[tuple[str, str, int, Any]] | None = None

    @property
    def program(self) -> Any:
        if self._program is None:
            self._program = self._compile()
        return self._program

    def _compile(self) -> Any:
        ctx = self.effect.ctx
        try:
            program = ctx.program(
                vertex_shader=self.glsl.vertex, fragment_shader=self.glsl.fragment
            )
        except Exception as exc:  # moderngl reports driver compile/link errors as Exception
            raise self.effect.driver_error(str(exc), self.model.span) from None
        # What apply() feeds, resolved once: the driver may have optimized members away, and
        # moderngl's `name in program` walks every member.
        members = set(program)
        self._uniforms = []
        for u in self.glsl.interface.uniforms:
            parameter = self.effect.parameters[u.name]
            for name, leaf in (
                [(u.glsl_name, None)]
                if not u.leaves
                else [(leaf.glsl_name, leaf) for leaf in u.leaves]
            ):
                if name in members:
                    uniform = program[name]
                    limit = _active_bytes(uniform, leaf.type if leaf else u.type)
                    self._uniforms.append((uniform, parameter, leaf, limit))
        self._written = [-1] * len(self._uniforms)
        for binding in self.glsl.interface.samplers:
            if binding.glsl_name in members:
                program[binding.glsl_name].value = binding.unit  # units never change
        half_pixel = self.glsl.interface.half_pixel_offset and HALF_PIXEL_UNIFORM in members
        self._half_pixel = program[HALF_PIXEL_UNIFORM] if half_pixel else None
        self.point_uniforms = {
            key: program[name]
            for key, name in (("clip", POINT_CLIP_UNIFORM), ("sprite", POINT_SPRITE_UNIFORM))
            if name in members
        }
        return program

    def feed(self) -> None:
        """Upload the parameters set since this program last drew and bind the textures and
        samplers it reads. Only fxcompat writes the program's uniforms: a value written to it
        directly (`EffectPass.program`) stands until its parameter is set again."""
        if self._program is None:
            self._program = self._compile()  # also resolves what is fed below
        written = self._written
        for index, (uniform, parameter, leaf, limit) in enumerate(self._uniforms):
            if written[index] != parameter.version:
                uniform.write(parameter.uniform_bytes(leaf)[:limit])
                written[index] = parameter.version
        if self._units is None:
            # A sampler naming no texture reads the one set on the sampler itself.
            self._units = [
                (b.texture or b.sampler, b.dimension, b.unit, self._sampler(b))
                for b in self.glsl.interface.samplers
            ]
        gl_texture = self.effect.gl_texture
        for name, dimension, unit, sampler in self._units:
            gl_texture(name, dimension).use(location=unit)
            sampler.use(location=unit)
        if self._half_pixel is not None:
            _, _, width, height = self.effect.ctx.viewport
            self._half_pixel.value = (1.0 / width, 1.0 / height)

    def _sampler(self, binding: Any) -> Any:
        while len(self._samplers) <= binding.unit:
            self._samplers.append(None)
        if self._samplers[binding.unit] is None:
            settings = st.resolve_sampler(self.effect.model.samplers.get(binding.sampler))
            sampler = make_sampler(self.effect.ctx, settings)
            self._samplers[binding.unit] = sampler
        return self._samplers[binding.unit]

    def vertex_array(self, mesh: MeshData) -> Any:
        """The vertex array that feeds this program from `mesh`, made on first use."""
        cached = self._vaos.get(id(mesh))
        if cached is None or cached[0] is not mesh:
            cached = (mesh, self._vertex_array(mesh))
            self._vaos[id(mesh)] = cached
        return cached[1]

    def _vertex_array(self, mesh: MeshData) -> Any:
        ctx, program = self.effect.ctx, self.program
        require_something_to_draw(mesh)
        attributes = self.glsl.interface.attributes
        spans = {a.semantic: a.span for a in attributes if a.span is not None}
        matrices = {a.semantic: a.elements for a in attributes if a.glsl_type.startswith("mat")}
        channels = build_vertex_channels(
            mesh, [a.semantic for a in attributes], spans=spans, matrices=matrices
        )
        content = []
        for attribute in attributes:
            if attribute.name not in program:
                continue  # the driver optimized the input away
            data = _attribute_data(channels[attribute.semantic], attribute)
            content.append((ctx.buffer(data.tobytes()), f"{data.shape[1]}f", attribute.name))
        if mesh.primitive == "points":
            return ctx.vertex_array(program, content)
        indices = ctx.buffer(np.ascontiguousarray(mesh.faces, dtype="u4").tobytes())
        return ctx.vertex_array(program, content, index_buffer=indices, index_element_size=4)


class EffectPass:
    """One pass: its render states, draw call and GL program. A pass whose shaders parameters
    pick (`VSArray[VSIndices[ShaderIndex]]`) picks them at each `apply()` from the current
    values, as D3D's preshader does, each pair translated and compiled once, on first use."""

    def __init__(self, effect: Effect, model: Pass, technique: str, glsl: PassGLSL):
        self.effect = effect
        self.model = model
        self.technique = technique
        self.name = model.name
        self.annotations = model.annotations
        self.warnings = DiagnosticSink()
        self.states = st.resolve_pass_states(model, self.warnings, effect.model.state_objects)
        self._current = PassProgram(effect, model, glsl)
        self._programs = {glsl.variant.key if glsl.variant else None: self._current}

    @property
    def glsl(self) -> PassGLSL:
        """The GLSL drawn with: for a pass with shader choices, what the last apply() picked
        (before any, what the defaults pick)."""
        return self._current.glsl

    @glsl.setter
    def glsl(self, glsl: PassGLSL) -> None:
        """Draw with other GLSL (its program made on next use) for the variant it is of."""
        self._current = PassProgram(self.effect, self.model, glsl)
        self._programs[glsl.variant.key if glsl.variant else None] = self._current

    @property
    def program(self) -> Any:
        return self._current.program

    def apply(self) -> None:
        """Pick the shaders (a pass with choices), upload parameters, bind textures and
        samplers, set the pass's render states."""
        if self.model.choices:
            self._current = self._pick()
        self._current.feed()
        st.apply_pass_states(self.effect.ctx, self.states, self.effect.scissor_rectangle)

    def _pick(self) -> PassProgram:
        parameters = self.effect.parameters
        variant = select_variant(self.model, lambda name: parameters[name].value)
        if variant.key not in self._programs:
            translation = self.effect.compiled.translation
            glsl = translation.variant(self.technique, self.model, variant)
            self._programs[variant.key] = PassProgram(self.effect, self.model, glsl)
        return self._programs[variant.key]

    def draw(self, mesh: MeshData, *, point_sprites: bool | None = None) -> None:
        """Draw `mesh` with this pass (call `apply()` first, as in XNA): its triangles, or for
        a "points" mesh its vertices as a point list, as sprites when the pass's
        PointSpriteEnable says so, else when `point_sprites` does (the device state a host
        program sets, as XNA's particle systems do; None: off, XNA's default)."""
        program = self._current
        vao = program.vertex_array(mesh)
        if mesh.primitive != "points":
            triangle_draw(program.point_uniforms)
            vao.render()
            return
        import moderngl

        interface, points = program.glsl.interface, self.states.points
        sprites = draws_sprites(interface, points, point_sprites)
        self._check_sprite_coordinate(sprites)
        ctx = self.effect.ctx
        with point_draw(
            ctx,
            interface,
            points,
            program.point_uniforms,
            sprites,
            self.warnings,
            self.states.scissor,
        ):
            vao.render(moderngl.POINTS, vertices=mesh.vertex_count)

    def _check_sprite_coordinate(self, sprites: bool) -> None:
        """Warn when points without sprites read a TEXCOORD0 that nothing writes."""
        interface = self.glsl.interface
        written = any(v.semantic == SPRITE_TEXCOORD for v in interface.varyings)
        if interface.reads_sprite_coord and not sprites and not written:
            self.warnings.warn(
                Code.BAD_SEMANTIC,
                f"pass {self.name!r} draws points without point sprites (PointSpriteEnable is "
                "off), so the pixel shader's TEXCOORD0, which the vertex shader does not "
                "write, reads 0",
                self.model.span,
            )


class FixedFunctionPass:
    """A pass with neither shader (`pass P0 {}`, as fallback techniques have): D3D9 draws it with
    the fixed-function pipeline, which fxcompat does not emulate. It is there, with its name,
    annotations and states, so the effect loads; applying or drawing it is an error."""

    def __init__(self, effect: Effect, model: Pass, technique: str):
        self.effect = effect
        self.model = model
        self.technique = technique
        self.name = model.name
        self.annotations = model.annotations
        self.warnings = DiagnosticSink()

    def _refuse(self) -> FxError:
        return FxError.at(Code.UNSUPPORTED, fixed_function_message(self.name), self.model.span)

    @property
    def glsl(self) -> PassGLSL:
        raise self._refuse()

    def apply(self) -> None:
        raise self._refuse()

    def draw(self, mesh: MeshData, *, point_sprites: bool | None = None) -> None:
        raise self._refuse()


class EffectTechnique:
    def __init__(
        self,
        name: str,
        passes: list[EffectPass | FixedFunctionPass],
        annotations: dict[str, Any],
    ):
        self.name = name
        self.passes = passes
        self.annotations = annotations

    def __repr__(self) -> str:
        return f"EffectTechnique({self.name!r}, {len(self.passes)} passes)"


class TechniqueCollection:
    def __init__(self, techniques: list[EffectTechnique]):
        self._items = techniques

    def __getitem__(self, key: str | int) -> EffectTechnique:
        if isinstance(key, int):
            return self._items[key]
        for technique in self._items:
            if technique.name == key:
                return technique
        names = [t.name for t in self._items]
        hint = did_you_mean(key, names)
        raise FxError.at(
            Code.PARAMETER,
            f"the effect has no technique {key!r}{hint} (it has: {', '.join(names)})",
        )

    def __iter__(self) -> Iterator[EffectTechnique]:
        return iter(self._items)

    def __len__(self) -> int:
        return len(self._items)


class Effect:
    """A compiled effect bound to a GL context (the shared EGL one unless given)."""

    def __init__(self, compiled: CompiledEffect, ctx: Any = None):
        self.compiled = compiled
        self.model = compiled.model
        self._ctx = ctx
        samplers = self.model.samplers
        self.parameters = EffectParameterCollection(
            [
                EffectParameter(p, samplers[p.name].texture if p.name in samplers else None)
                for p in self.model.parameters.values()
            ]
        )
        self.techniques = TechniqueCollection([self._technique(t) for t in self.model.techniques])
        self.current_technique = self.techniques[0]
        # XNA's GraphicsDevice.ScissorRectangle: (x, y from the top, width, height) that a pass
        # with ScissorTestEnable = true clips to; None is the whole viewport.
        self.scissor_rectangle: tuple[int, int, int, int] | None = None
        self._textures: dict[tuple[str, str], tuple[int, Any]] = {}

    def _technique(self, technique: Any) -> EffectTechnique:
        translation = self.compiled.translation
        passes: list[EffectPass | FixedFunctionPass] = [
            FixedFunctionPass(self, p, technique.name)
            if is_fixed_function(p)
            else EffectPass(self, p, technique.name, translation.pass_(technique.name, p.name))
            for p in technique.passes
        ]
        return EffectTechnique(technique.name, passes, technique.annotations)

    @property
    def ctx(self) -> Any:
        if self._ctx is None:
            self._ctx = shared_context()
        return self._ctx

    @property
    def warnings(self) -> list[Any]:
        """The compiler's warnings, then the runtime's (`runtime_warnings`)."""
        return [*self.compiled.warnings, *self.runtime_warnings]

    @property
    def runtime_warnings(self) -> list[Any]:
        """What the runtime reported itself (render states it does not apply, points it
        cannot draw as D3D9 would), each once: a command that printed the compiler's
        warnings already prints these beside them, not `warnings`, which repeats those."""
        found: list[Any] = []
        for technique in self.techniques:
            for p in technique.passes:
                found += p.warnings.items
        return found

    def gl_texture(self, name: str | None, dimension: str = "2D") -> Any:
        """The GL texture of texture parameter `name` for a sampler of `dimension` ("1D",
        "2D", "3D", "CUBE"); unset textures sample opaque black."""
        parameter = self.parameters.get(name) if name else None
        data = parameter.value if parameter else None
        # set_value admitted only TextureData or a GpuTexture (the Protocol check is slow)
        if data is not None and not isinstance(data, TextureData):
            check_dimension(data, dimension, name or "")
            if getattr(data, "framebuffer", None) is self.ctx.fbo:
                raise FxError.at(
                    Code.PARAMETER,
                    f"texture parameter {name!r} is the render target being drawn into; "
                    "draw into another target and sample this one in a later pass",
                )
            return data.texture
        version = parameter.version if parameter else -1
        key = (name or "", dimension)
        cached = self._textures.get(key)
        if cached is not None and cached[0] == version:
            return cached[1]
        if data is not None:
            check_dimension(data, dimension, name or "")
        texture = upload_texture(self.ctx, data, dimension)
        if cached is not None:
            cached[1].release()
        self._textures[key] = (version, texture)
        return texture

    def driver_error(self, message: str, fallback: Span | None = None) -> FxError:
        """A driver compile/link error located in the .fx file (see `context.driver_error`);
        one with no line (a link error) is placed at `fallback`, the pass."""
        return driver_error(self.compiled.preprocessed.files, message, fallback)

    def clone(self) -> Effect:
        twin = Effect(self.compiled, self._ctx)
        for parameter in self.parameters:
            twin.parameters[parameter.name]._value = parameter._value
        return twin


def _attribute_data(channel: np.ndarray, attribute: Any) -> np.ndarray:
    """A channel as the buffer that feeds `attribute`, one row per vertex: a vector as it is
    (GL fills missing components with D3D's defaults, 0, 0, 0, 1); a matrix's elements, one
    per location, each widened to the attribute's column with those defaults."""
    if attribute.elements == 1 and channel.ndim == 2:
        return np.ascontiguousarray(channel, dtype="f4")
    width = attribute.components // attribute.elements
    elements = np.asarray(channel, np.float32)[:, : attribute.elements, :width]
    defaults = np.array([0.0, 0.0, 0.0, 1.0], np.float32)[elements.shape[2] : width]
    pad = np.broadcast_to(defaults, (*elements.shape[:2], len(defaults)))
    full = np.concatenate([elements, pad], axis=2)
    return np.ascontiguousarray(full.reshape(len(full), -1), dtype="f4")


def _active_bytes(uniform: Any, t: Any) -> int | None:
    """How many bytes of an array uniform the driver kept: it may drop the elements past the
    last one the shaders read, and moderngl refuses a write of the whole declared array."""
    if not isinstance(t, Array) or uniform.array_length >= t.length:
        return None
    element = len(value_bytes(zero_value(t.element), t.element))
    return int(uniform.array_length) * element
