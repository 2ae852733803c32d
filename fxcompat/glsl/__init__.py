"""GLSL 330 core from a checked effect: `translate_effect(model) -> Translation`.

One vertex and one fragment shader per pass, each holding only what its entry point reaches,
plus the pass's `Interface` (attributes by semantic, uniforms, samplers and texture units,
renames) and the list of adaptations made (truncations, renames, convention fixes) that the
CLI reports. A pass whose shaders are picked by parameters (`VSArray[VSIndices[ShaderIndex]]`)
has one translation per variant: the one its defaults pick is made with the others when
`all_variants` is asked for (`translate`, `check`, `inspect`), and otherwise when first drawn
(`Translation.variant`), since a stock effect has up to 32 and a draw needs one.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import field

from fxcompat.diagnostics import Code, Diagnostic, DiagnosticSink
from fxcompat.effect.model import EffectModel, Pass, PassVariant, Reference, ShaderRef, VariantKey
from fxcompat.glsl.generator import GLSL330, Naming
from fxcompat.glsl.interface import (
    FIXED_FUNCTION_NOTE,
    PASSTHROUGH_NOTE,
    EntryWrapper,
    Interface,
    SamplerBinding,
    Uniform,
    UniformLeaf,
    Varying,
    alpha_test_condition,
    fixed_function_pixel,
    passthrough_vertex,
    struct_field_spans,
)
from fxcompat.glsl.lower import combined_sampler_name
from fxcompat.glsl.points import point_notes, point_states
from fxcompat.glsl.program import (
    StageParts,
    check_stage_calls,
    choose_names,
    combined_sampler_text,
    copy_text,
    global_text,
    helper_text,
    reachable,
    sampled_dimension,
    stage_text,
    struct_text,
)
from fxcompat.records import record
from fxcompat.typecheck import FunctionInfo, Symbol, SymbolKind, TypedModule
from fxcompat.types import Array, Sampler, Struct, Texture, Type

CONVENTIONS = (
    "HLSL row-major matrices are held transposed in GLSL (column i = row i); every mul() "
    "swaps its operands and matrices upload in XNA memory order",
    "clip-space z is remapped from D3D's [0,1] to GL's [-1,1]",
    "y is flipped in the vertex shader and the front face swapped, so image row 0 is the top "
    "row and texture coordinate (0,0) is the top-left texel, as in D3D",
)


@record(frozen=True)
class PassGLSL:
    # The two shaders of one pass and the interface the runtime binds them through; variant:
    # which shaders of the pass's shader arrays these are (None for a pass without choices).
    technique: str
    name: str
    vertex: str
    fragment: str
    interface: Interface
    adaptations: tuple[str, ...]
    variant: PassVariant | None = None

    @property
    def stem(self) -> str:
        """`Technique.Pass`, or `Technique.Pass.VSArray1-PSArray0` for a variant: the name
        its files have."""
        base = f"{self.technique}.{self.name}"
        return f"{base}.{self.variant.file_label}" if self.variant is not None else base


@record(frozen=True)
class Translation:
    # Every pass of every technique (for a pass with shader choices: its default variant
    # first, then the others translated so far), the file-level warnings, and what
    # translating another variant later needs (the file ids of `#line`, the pixel offset).
    effect: EffectModel
    passes: tuple[PassGLSL, ...]
    warnings: tuple[Diagnostic, ...] = field(default=())
    file_ids: dict[str, int] = field(default_factory=dict, repr=False)
    half_pixel_offset: bool = False
    _later: dict[tuple[str, str, VariantKey], PassGLSL] = field(
        default_factory=dict, repr=False, compare=False
    )

    def pass_(self, technique: str, name: str) -> PassGLSL:
        """A pass's translation (a pass with shader choices: the variant its defaults pick)."""
        for p in self.passes:
            if p.technique == technique and p.name == name:
                return p
        raise KeyError(f"{technique}/{name}")

    def variants_of(self, technique: str, name: str) -> tuple[PassGLSL, ...]:
        """Every translation of one pass held: one, or a variant each."""
        return tuple(p for p in self.passes if p.technique == technique and p.name == name)

    def variant(self, technique: str, p: Pass, variant: PassVariant) -> PassGLSL:
        """The translation of `variant` of pass `p`, made on first use and kept; a problem
        with it raises FxError."""
        for held in self.variants_of(technique, p.name):
            if held.variant is not None and held.variant.key == variant.key:
                return held
        key = (technique, p.name, variant.key)
        if key not in self._later:
            sink = DiagnosticSink()
            translated = translate_pass(
                self.effect, technique, p, sink, self.file_ids, self.half_pixel_offset, variant
            )
            sink.raise_if_errors()
            assert translated is not None
            self._later[key] = translated
        return self._later[key]

    @property
    def adaptations(self) -> tuple[str, ...]:
        seen: dict[str, None] = {}
        for p in self.passes:
            seen.update(dict.fromkeys(p.adaptations))
        return tuple(seen)


def fixed_function_message(name: str) -> str:
    """What fxcompat says of a pass with neither shader (`pass P0 {}`, a fallback technique's):
    fxc accepts it and D3D9 draws it with the fixed-function pipeline."""
    return (
        f"pass {name!r} has no shaders: D3D9 draws it with the fixed-function pipeline, which "
        "fxcompat does not emulate, so it is not translated and drawing it is an error"
    )


def translate_effect(
    model: EffectModel,
    sink: DiagnosticSink,
    file_ids: dict[str, int],
    half_pixel_offset: bool = False,
    all_variants: bool = False,
) -> Translation:
    """Translate every pass of `model`; errors and warnings go to `sink`.

    `half_pixel_offset` emulates D3D9's pixel centres (see `interface.HALF_PIXEL_UNIFORM`).
    A pass with shader choices gives the variant its defaults pick, and with `all_variants`
    every variant its choices list.
    """
    passes = []
    for technique in model.techniques:
        for p in technique.passes:
            variants: tuple[PassVariant | None, ...] = (None,)
            if p.variants:
                variants = p.variants if all_variants else p.variants[:1]
            for variant in variants:
                translated = translate_pass(
                    model, technique.name, p, sink, file_ids, half_pixel_offset, variant
                )
                if translated is not None:
                    passes.append(translated)
    warnings = tuple(sink.warnings)
    return Translation(model, tuple(passes), warnings, file_ids, half_pixel_offset)


def translate_pass(
    model: EffectModel,
    technique: str,
    p: Pass,
    sink: DiagnosticSink,
    file_ids: dict[str, int],
    half_pixel_offset: bool = False,
    variant: PassVariant | None = None,
) -> PassGLSL | None:
    """One pass (with the shaders of `variant`, for a pass with shader choices)."""
    if variant is not None:
        p = p.with_variant(variant)
    typed: TypedModule = model.typed
    if p.vertex is None and p.pixel is None:
        sink.warn(Code.UNSUPPORTED, fixed_function_message(p.name), p.span)
        return None
    vs_info = typed.function(p.vertex.entry) if p.vertex else None
    ps_info = typed.function(p.pixel.entry) if p.pixel else None
    if (p.vertex and vs_info is None) or (p.pixel and ps_info is None):
        return None  # the effect builder already reported the missing entry point
    interface = Interface(half_pixel_offset=half_pixel_offset)
    _point_states(p, interface, sink)
    notes: list[str] = []
    renames: dict[str, str] = {}
    if p.vertex and vs_info:
        vertex, vs_naming, vs_parts = _stage(
            model, p.vertex, vs_info, interface, sink, file_ids, None
        )
        renames.update(vs_naming.renames)
        notes += _stage_notes("vertex", vs_parts, vs_naming)
    else:
        assert ps_info is not None
        vertex = passthrough_vertex(ps_info, interface)
        notes.append(PASSTHROUGH_NOTE)
    varyings = {v.semantic: v for v in interface.varyings}
    if p.pixel and ps_info:
        alpha_test = _alpha_test(p, sink)
        fragment, ps_naming, ps_parts = _stage(
            model, p.pixel, ps_info, interface, sink, file_ids, varyings, alpha_test
        )
        renames.update(ps_naming.renames)
        notes += _stage_notes("pixel", ps_parts, ps_naming)
    else:
        fragment = fixed_function_pixel(varyings, interface)
        notes.append(FIXED_FUNCTION_NOTE)
    interface.renames = renames
    adaptations = (*_adaptations(typed, interface, p), *notes)
    return PassGLSL(technique, p.name, vertex, fragment, interface, adaptations, variant)


def _stage(
    model: EffectModel,
    shader: ShaderRef,
    info: FunctionInfo,
    interface: Interface,
    sink: DiagnosticSink,
    file_ids: dict[str, int],
    varyings: dict[str, Varying] | None,
    alpha_test: str | None = None,
) -> tuple[str, Naming, StageParts]:
    typed: TypedModule = model.typed
    parts = reachable(typed, info)
    _add_argument_uniforms(parts.globals, shader, typed)
    check_stage_calls(parts, typed, "vs" if varyings is None else "ps", sink)
    naming = choose_names(parts, typed)
    generator = GLSL330(typed, naming, file_ids)
    functions = [generator.function(f) for f in parts.functions]
    globals_ = [g for s in parts.globals if (g := global_text(s, typed, generator))]
    globals_ += combined_sampler_text(parts.texture_pairs, naming)
    copies, prologue = copy_text(parts, generator)
    globals_ += copies
    _record_uniforms(model, parts.globals, naming, interface, sink)
    _record_texture_pairs(parts.texture_pairs, naming, interface)
    wrapper = EntryWrapper(
        info,
        naming.functions.get(id(info), info.decl.name),
        naming.structs,
        shader.args,
        sink,
        shader.span,
        prologue=prologue,
        profile=shader.profile,
        field_spans=struct_field_spans(typed.module),
        uniform_names=_argument_names(shader, typed, naming),
    )
    if varyings is None:
        decls, main = wrapper.vertex_main(interface)
    else:
        decls, main = wrapper.pixel_main(interface, varyings, alpha_test)
    body = "\n".join(functions)
    structs = [struct_text(s, naming) for s in parts.structs]
    casts = list(generator.helpers.values())  # after the structs they may name
    sections = [helper_text(body), structs, casts, globals_, decls, functions, main]
    return stage_text(generator.VERSION, sections), naming, parts


def _stage_notes(stage: str, parts: StageParts, naming: Naming) -> list[str]:
    """What one stage adapts beyond the whole pass: parameters it assigns to, and D3D10
    SamplerStates it reads with D3D9 calls."""
    notes = [
        f"the {stage} shader assigns to parameter {s.name!r}: it works on the copy "
        f"{naming.copies[id(s)]!r}, set from the uniform when the shader starts (fxc /Gec)"
        for s in parts.written
    ]
    for texture, sampler in parts.state_reads:
        combined = combined_sampler_name(naming.symbol(texture), naming.symbol(sampler))
        notes.append(
            f"the {stage} shader reads SamplerState {sampler.name!r} with D3D9 texture calls: "
            f"it samples {texture.name!r}, the texture its block names, through the combined "
            f"sampler {combined!r}"
        )
    return notes


def _point_states(p: Pass, interface: Interface, sink: DiagnosticSink) -> None:
    """What the pass's point states decide before its shaders are made: whether it draws
    points, and the range a PSIZE output is clamped to."""
    states = point_states(p, sink)
    interface.point_pass = states.draws_points
    interface.point_size_range = (states.size_min, states.size_max)


def _argument_names(shader: ShaderRef, typed: TypedModule, naming: Naming) -> dict[str, str]:
    """The GLSL names of the uniforms the compile arguments name."""
    named = [a.parameter for a in shader.args if a.parameter]
    return {name: naming.symbol(typed.globals[name]) for name in named}


def _add_argument_uniforms(used: list[Symbol], shader: ShaderRef, typed: TypedModule) -> None:
    """The uniforms that compile arguments name (`compile ps_2_0 Blur(Kernel)`) are read by the
    stage like any other, in declaration order."""
    for arg in shader.args:
        symbol = typed.globals[arg.parameter] if arg.parameter else None
        if symbol is not None and all(s is not symbol for s in used):
            used.append(symbol)
    order = {name: i for i, name in enumerate(typed.global_decls)}
    used.sort(key=lambda s: order.get(s.name, 0))


def _alpha_test(p: Pass, sink: DiagnosticSink) -> str | None:
    """The pass's alpha test as a GLSL condition, or None when AlphaTestEnable is off."""
    enable = p.state("AlphaTestEnable")
    if enable is None or enable.value is not True:
        return None
    function, reference = p.state("AlphaFunc"), p.state("AlphaRef")
    for state in (function, reference):
        if state is not None and isinstance(state.value, Reference):
            message = f"render state {state.name!r} bound to a parameter is not applied yet"
            sink.warn(Code.UNSUPPORTED, message, state.span)
            return None
    ref = reference.value if reference is not None else 0
    return alpha_test_condition(
        str(function.value) if function else "always", int(ref) if isinstance(ref, int) else 0
    )


def _record_uniforms(
    model: EffectModel,
    used: list[Symbol],
    naming: Naming,
    interface: Interface,
    sink: DiagnosticSink,
) -> None:
    known = {u.name for u in interface.uniforms} | {s.sampler for s in interface.samplers}
    for symbol in used:
        if symbol.kind is not SymbolKind.GLOBAL or symbol.name in known:
            continue
        if isinstance(symbol.type, Texture):
            continue
        glsl_name = naming.symbol(symbol)
        if symbol.type == Sampler("STATE"):
            continue  # a D3D10 SamplerState: bound through its texture pairs
        if _holds_struct(symbol.type):
            leaves = tuple(_struct_leaves(glsl_name, symbol.type, naming, ()))
            interface.uniforms.append(Uniform(symbol.name, glsl_name, symbol.type, leaves))
        elif isinstance(symbol.type, Sampler):
            state = model.samplers.get(symbol.name)
            texture = state.texture if state else None
            unit = len(interface.samplers)
            binding = SamplerBinding(
                symbol.name, glsl_name, texture, unit, sampled_dimension(symbol.type)
            )
            interface.samplers.append(binding)
        else:
            interface.uniforms.append(Uniform(symbol.name, glsl_name, symbol.type))


def _record_texture_pairs(
    pairs: list[tuple[Symbol, Symbol]], naming: Naming, interface: Interface
) -> None:
    known = {(s.texture, s.sampler) for s in interface.samplers}
    for texture, sampler in pairs:
        if (texture.name, sampler.name) in known:
            continue
        glsl_name = combined_sampler_name(naming.symbol(texture), naming.symbol(sampler))
        unit = len(interface.samplers)
        binding = SamplerBinding(
            sampler.name, glsl_name, texture.name, unit, sampled_dimension(texture.type)
        )
        interface.samplers.append(binding)


def _struct_leaves(
    prefix: str, t: Type, naming: Naming, path: tuple[str | int, ...]
) -> Iterator[UniformLeaf]:
    """The non-struct members of a struct-typed uniform, as GL names them."""
    if isinstance(t, Struct):
        for f in t.fields:
            name = naming.fields.get(f.name, f.name)
            yield from _struct_leaves(f"{prefix}.{name}", f.type, naming, (*path, f.name))
    elif isinstance(t, Array) and _holds_struct(t.element):
        for index in range(t.length):
            yield from _struct_leaves(f"{prefix}[{index}]", t.element, naming, (*path, index))
    else:
        yield UniformLeaf(prefix, path, t)


def _holds_struct(t: Type) -> bool:
    while isinstance(t, Array):
        t = t.element
    return isinstance(t, Struct)


def _adaptations(typed: TypedModule, interface: Interface, p: Pass) -> tuple[str, ...]:
    notes = [w.render(snippet=False) for w in typed.warnings]
    notes += [
        f"{what} renamed to {new!r} (reserved in GLSL)" for what, new in interface.renames.items()
    ]
    notes += list(CONVENTIONS)
    if interface.half_pixel_offset:
        notes.append(
            "D3D9's half-pixel offset emulated: geometry moves half a pixel right and down "
            "(uniform fx_half_pixel, set from the viewport) and VPOS reads integer centres"
        )
    notes += point_notes(interface, p)
    for binding in interface.samplers:
        source = (
            f"texture parameter {binding.texture!r}"
            if binding.texture is not None
            # As XNA's SpriteBatch binds its texture to register s0 and MonoGame makes the
            # sampler a texture parameter of its own name.
            else "the texture set on the sampler itself (it names none: set_value on the "
            "sampler, as SpriteBatch binds its register)"
        )
        notes.append(
            f"sampler {binding.sampler!r} reads {source} on unit {binding.unit}"
            + (" as a 2D texture one texel high (1D)" if binding.dimension == "1D" else "")
        )
    return tuple(notes)


__all__ = [
    "CONVENTIONS",
    "PassGLSL",
    "Translation",
    "fixed_function_message",
    "translate_effect",
    "translate_pass",
]
