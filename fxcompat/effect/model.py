"""The effect model: what an `.fx` file declares for the runtime, independent of any GPU.

Parameters (with type, storage class, semantic, typed annotations and the default their
initializer gives; fxcompat keeps defaults, which MonoGame's GL path loses), sampler states with
the texture parameter each one samples, techniques and passes with their shaders and typed
render states. `effect.build` makes it from a `TypedModule`; the runtime and the GLSL
translator both read it. Which parameters a pass actually uses is a property of its
translation, not of the model (see `glsl.Interface`).
"""

from __future__ import annotations

from dataclasses import field, replace
from typing import Any, NamedTuple, TypeAlias

from fxcompat.constvalue import Value
from fxcompat.effect.states import ValueType, normalize
from fxcompat.records import record
from fxcompat.source import Span
from fxcompat.types import Sampler, Texture, Type

Number = bool | int | float
# An annotation's value converted to its declared type: str for `string`, a Python scalar for
# bool/int/float, a tuple for a vector, a tuple of row tuples for a matrix.
AnnotationValue: TypeAlias = str | Number | tuple[Number, ...] | tuple[tuple[Number, ...], ...]
# A parameter default: a float `Value` for numeric types (shape () scalar, (n,) vector, (r, c)
# matrix in HLSL row order, (k, ...) arrays; `np.asarray` makes it the float64 array), a dict
# by field for a struct, a tuple of those for an array of structs, str for a `string` global.
DefaultValue: TypeAlias = "Value | dict[str, DefaultValue] | tuple[DefaultValue, ...] | str"


class Color(NamedTuple):
    """An RGBA colour in [0, 1], from a D3DCOLOR (0xAARRGGBB) or a float4."""

    r: float
    g: float
    b: float
    a: float

    @classmethod
    def from_argb(cls, argb: int) -> Color:
        """The colour of a D3DCOLOR, whose bytes are alpha, red, green, blue.

        >>> Color.from_argb(0x80FF0000)
        Color(r=1.0, g=0.0, b=0.0, a=0.5019607843137255)
        """
        a, r, g, b = ((argb >> shift) & 0xFF for shift in (24, 16, 8, 0))
        return cls(r / 255.0, g / 255.0, b / 255.0, a / 255.0)


@record(frozen=True, slots=True)
class Reference:
    # A state bound to a declaration by name; kind: 'texture', 'sampler' or 'parameter' (a
    # D3D9 state expression such as `AlphaRef = <Threshold>`, read when the pass is applied);
    # index: the element of an array parameter (`LightPosition[0] = <g_Lights[0]>`), or None.
    name: str
    kind: str
    index: int | None = None

    def __str__(self) -> str:
        """As written in a pass: `<Threshold>`, `<g_Lights[0]>`."""
        return f"<{self.name}>" if self.index is None else f"<{self.name}[{self.index}]>"


# A typed state value: bool, an integer (DWORD), a float, a lower-case enum name ('srcalpha'),
# a set of lower-case flag names ({'red', 'green'}), a Color, a tuple of floats (vectors,
# matrices, shader constants), a Reference, or None for NULL.
StateValue: TypeAlias = (
    bool | int | float | str | frozenset[str] | Color | tuple[float, ...] | Reference | None
)


@record(frozen=True, slots=True)
class Annotation:
    # <type name = value;> on a parameter, technique or pass, its value in the declared type.
    name: str
    type: Type
    value: AnnotationValue
    span: Span


@record(frozen=True, slots=True)
class Parameter:
    # A global: name, type, semantic (upper case), annotations by name, the initializer's
    # value or None, location; storage: storage classes with the implicit 'uniform' spelled out
    # ('uniform', 'const'), modifiers: row_major/column_major, registers: each `register(...)`
    # or `packoffset(...)` as written, in order (`register(vs, c4)`, `register(ps, c8)`).
    name: str
    type: Type
    semantic: str | None
    annotations: dict[str, Annotation]
    default: DefaultValue | None
    span: Span
    storage: tuple[str, ...] = ("uniform",)
    modifiers: tuple[str, ...] = ()
    registers: tuple[str, ...] = ()

    @property
    def register(self) -> str | None:
        """The first binding written (what a single-register declaration has), or None."""
        return self.registers[0] if self.registers else None

    @property
    def is_texture(self) -> bool:
        return isinstance(self.type, Texture)

    @property
    def is_sampler(self) -> bool:
        return isinstance(self.type, Sampler)


@record(frozen=True, slots=True)
class RenderState:
    # One `Name[index] = value;` of a pass or sampler_state block: the canonical D3D name (as
    # written when the state is unknown), its stage index, the typed value, the value as
    # written, the value type from `effect.states` (None when unknown), its location, and the
    # name as written ('' when it is the canonical one: D3D10's `MipLODBias` is written for
    # `MipMapLodBias`, `zenable` for `ZEnable`).
    name: str
    index: int | None
    value: StateValue
    text: str
    type: ValueType | None
    span: Span
    written_name: str = ""

    @property
    def known(self) -> bool:
        return self.type is not None


@record(frozen=True, slots=True)
class SamplerState:
    # A sampler: its name, the texture parameter it reads (XNA pairs them by `Texture = <T>`),
    # the effective value of each field by canonical D3D name (a D3D10 `Filter` also sets
    # MinFilter/MagFilter/MipFilter), the fields as written, and the D3D10/11 filter
    # reduction the Filter names ('comparison', 'minimum', 'maximum'; None for plain filtering).
    name: str
    texture: str | None
    states: dict[str, StateValue]
    fields: tuple[RenderState, ...]
    span: Span
    reduction: str | None = None


@record(frozen=True, slots=True)
class StateObject:
    # A D3D10 state object (`BlendState NoBlend { BlendEnable[0] = FALSE; };`): its name, type
    # ('BlendState', 'DepthStencilState' or 'RasterizerState') and fields as written.
    name: str
    kind: str
    fields: tuple[RenderState, ...]
    span: Span


@record(frozen=True, slots=True)
class CompileArgument:
    # One argument of `compile vs_2_0 VS(...)`, for the entry's `uniform` parameter in the same
    # place: the text as written; its value shaped to that parameter's type (None when it
    # names a uniform effect parameter, whose value the shader reads when drawn, or when the
    # entry has no such parameter); the constant as plain data in the kinds it was written in
    # (`2` an int, `true` a bool, lists for several components; None for a parameter); the
    # effect parameter it names, if it names one; the constant (a `static const` global) it
    # names, if it names one.
    text: str
    value: DefaultValue | None
    written: Any
    parameter: str | None = None
    constant: str | None = None


@record(frozen=True, slots=True)
class ShaderRef:
    # `compile profile entry(args)`: stage 'vs' or 'ps'; args: the compile-time arguments.
    stage: str
    profile: str
    entry: str
    args: tuple[CompileArgument, ...]
    span: Span


@record(frozen=True, slots=True)
class ShaderChoice:
    # `VertexShader = (VSArray[VSIndices[ShaderIndex]]);`: the stage's shader is element
    # `selector` of the shader array `array`, picked when the pass is drawn from the current
    # parameter values (D3D evaluates this on the CPU, as a preshader). shaders: the array's
    # elements; selector: the index expression (syntax tree, not type-checked); parameters:
    # the effect parameters it reads; constants: the values of the constants it reads; text:
    # the value as written.
    stage: str
    array: str
    shaders: tuple[ShaderRef, ...]
    selector: Any
    parameters: tuple[str, ...]
    constants: dict[str, Any]
    text: str
    span: Span


# Which element of its shader array each stage draws with: (vertex, pixel), None for a stage
# that has no choice.
VariantKey: TypeAlias = tuple[int | None, int | None]


@record(frozen=True, slots=True)
class PassVariant:
    # One pair of shaders a pass with shader choices draws with: key, the shaders, and each
    # assignment of the selecting parameters (the scalar ones the choices read; the others at
    # their defaults) that picks it, as ((name, value), ...) tuples.
    key: VariantKey
    vertex: ShaderRef | None
    pixel: ShaderRef | None
    selected_by: tuple[tuple[tuple[str, int], ...], ...]
    arrays: tuple[str | None, str | None] = (None, None)

    @property
    def label(self) -> str:
        """`VSArray[1], PSArray[0]`: the element of each shader array drawn with."""
        parts = [f"{a}[{i}]" for a, i in zip(self.arrays, self.key, strict=True) if a]
        return ", ".join(parts)

    @property
    def file_label(self) -> str:
        """`VSArray1-PSArray0`: the label as a file name part."""
        return "-".join(f"{a}{i}" for a, i in zip(self.arrays, self.key, strict=True) if a)


@record(frozen=True, slots=True)
class Pass:
    # vertex / pixel: the shaders (for a pass with shader choices, the pair the parameters'
    # defaults pick); choices: the stages whose shader is picked when drawn, with variants the
    # pairs the choices can pick (the default pair first).
    name: str
    vertex: ShaderRef | None
    pixel: ShaderRef | None
    states: tuple[RenderState, ...]
    annotations: dict[str, Annotation]
    span: Span
    choices: tuple[ShaderChoice, ...] = ()
    variants: tuple[PassVariant, ...] = ()

    def with_variant(self, variant: PassVariant) -> Pass:
        """This pass drawing with the shaders of `variant`."""
        return replace(self, vertex=variant.vertex, pixel=variant.pixel)

    def state(self, name: str, index: int | None = None) -> RenderState | None:
        """The last assignment of state `name` (any case, as D3D reads them) at `index`."""
        wanted = normalize(name)
        found = [s for s in self.states if normalize(s.name) == wanted and s.index == index]
        return found[-1] if found else None


@record(frozen=True, slots=True)
class Technique:
    name: str
    passes: tuple[Pass, ...]
    annotations: dict[str, Annotation]
    span: Span


@record(frozen=True)
class EffectModel:
    # Everything the effect file declares: settable parameters (textures and samplers
    # included, as XNA lists them), every sampler with its state, techniques; `typed` is the
    # checked module it came from; statics: `static` globals, shader-private but with values;
    # state_objects: D3D10 BlendState / DepthStencilState / RasterizerState declarations.
    parameters: dict[str, Parameter]
    samplers: dict[str, SamplerState]
    techniques: tuple[Technique, ...]
    typed: Any = field(repr=False)
    name: str = "effect"
    statics: dict[str, Parameter] = field(default_factory=dict)
    state_objects: dict[str, StateObject] = field(default_factory=dict)

    @property
    def textures(self) -> dict[str, Parameter]:
        """The texture parameters, in declaration order."""
        return {n: p for n, p in self.parameters.items() if p.is_texture}

    def technique(self, name: str | None) -> Technique:
        """The technique called `name`, or the first one when `name` is None."""
        if name is None:
            return self.techniques[0]
        for technique in self.techniques:
            if technique.name == name:
                return technique
        raise KeyError(name)


def is_fixed_function(p: Pass) -> bool:
    """Whether `p` has neither shader nor a choice of them (D3D9's fixed-function pipeline)."""
    return p.vertex is None and p.pixel is None and not p.choices
