"""Semantics to GLSL in/out variables, and the `main()` that wraps each HLSL entry point.

The HLSL entry function is emitted as an ordinary GLSL function; `main()` fills its parameters
from attributes (VS) or varyings (PS), calls it, and stores the results. Vertex inputs are
matched by semantic, so two inputs naming one semantic (the lecture's `input.Normal : NORMAL0`
and `float3 Normal : NORMAL`) read one attribute. Varyings are named by semantic
(`v_TEXCOORD1`), so the stages meet by semantic rather than by struct; every semantic is carried
(NORMAL and TANGENT outputs too), and matrices take consecutive locations as GLSL gives them.
The VS output position goes through the one D3D -> GL clip-space fix-up (`POSITION_FIXUP`).

Vertex inputs are checked here, at the semantic that names them (`semantics.vertex_input_problem`):
a name no mesh channel can ever be is an error when the effect is translated, not when it is
drawn. Points: a PSIZE output is `gl_PointSize`, clamped as D3D9 clamps point sizes; a pass that
can draw point sprites (`Interface.point_pass`) reads the pixel shader's TEXCOORD0 from
`gl_PointCoord` in D3D's top-left origin while the runtime draws sprites (`fx_point_sprite`), and
scales its clip-space xy by `fx_point_clip` so that a sprite whose centre is off-screen keeps its
visible part (GL clips a point by its centre; D3D9 by its square).
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import field

from fxcompat import ast
from fxcompat.constvalue import Value
from fxcompat.diagnostics import Code, DiagnosticSink
from fxcompat.effect.model import CompileArgument
from fxcompat.glsl.lower import array_suffix, float_text, glsl_type
from fxcompat.records import record
from fxcompat.semantics import (
    VERTEX_SYSTEM_VALUES,
    normalize_semantic,
    semantic_span,
    vertex_input_problem,
)
from fxcompat.source import Span
from fxcompat.suggest import did_you_mean
from fxcompat.typecheck import FunctionInfo
from fxcompat.types import (
    FLOAT,
    INT,
    VOID,
    Array,
    Kind,
    Matrix,
    Scalar,
    Struct,
    Type,
    Vector,
    component_count,
)

# D3D clip space has z in [0, w]; GL wants [-w, w]. Rendering goes to a framebuffer whose row 0
# must be the image's top row (D3D's), so y is negated and the runtime swaps the front face.
POSITION_FIXUP = (
    "vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w)"
)
# D3D9 puts pixel centres on integer coordinates, half a pixel before GL's (and D3D10's). To see
# what D3D9 sees, geometry moves half a pixel right and down: (1/width, 1/height) in GL's NDC
# after the flip, times w. The runtime sets this uniform from the viewport at every apply().
HALF_PIXEL_UNIFORM = "fx_half_pixel"
HALF_PIXEL_FIXUP = f" + vec4({HALF_PIXEL_UNIFORM} * fx_position.w, 0.0, 0.0)"


# Points. GL clips a point by its centre, D3D9 keeps every point whose square reaches the
# viewport: while drawing points the runtime widens the viewport by the largest point's half
# size and sets this uniform to the view's share of it, so clip space reaches that far out.
POINT_CLIP_UNIFORM = "fx_point_clip"
# True while the runtime draws a point list as point sprites (PointSpriteEnable).
POINT_SPRITE_UNIFORM = "fx_point_sprite"
# gl_PointCoord's t runs up the window (GL_POINT_SPRITE_COORD_ORIGIN's default, upper left,
# is the window's top; our framebuffer keeps the image's top row at window row 0), so the
# sprite's top-left in D3D terms is (s, 1 - t).
SPRITE_COORD = "vec2(gl_PointCoord.x, 1.0 - gl_PointCoord.y)"
SPRITE_TEXCOORD = "TEXCOORD0"
FLOAT2 = Vector(Kind.FLOAT, 2)


def position_fixup(interface: Interface, decls: list[str]) -> list[str]:
    """`gl_Position = ...;` for the vertex stage, with the D3D9 offset when the pass wants it
    and the point clip scale in a pass that draws points."""
    fixup = POSITION_FIXUP
    if interface.half_pixel_offset:
        decls.append(f"uniform vec2 {HALF_PIXEL_UNIFORM};")
        fixup += HALF_PIXEL_FIXUP
    lines = [f"gl_Position = {fixup};"]
    if interface.point_pass:
        decls.append(f"uniform vec2 {POINT_CLIP_UNIFORM};")
        lines.append(f"gl_Position.xy *= {POINT_CLIP_UNIFORM};")
    return lines


FLOAT4 = Vector(Kind.FLOAT, 4)
_COLOR_OUTPUT = re.compile(r"^COLOR(\d+)$")
_POSITION_SEMANTICS = {"POSITION0", "SV_POSITION0"}


def output_semantic(semantic: str) -> str:
    """Pixel-shader output semantic in D3D9 terms: SV_TARGETn is COLORn, SV_DEPTH is DEPTH."""
    sem = normalize_semantic(semantic)
    if sem.startswith("SV_TARGET"):
        return "COLOR" + sem[len("SV_TARGET") :]
    return "DEPTH0" if sem in ("SV_DEPTH0", "DEPTH0") else sem


@record(frozen=True, slots=True)
class Attribute:
    # A vertex input: its semantic, GLSL name, GLSL type as declared, floats it reads and
    # explicit location; span: where the effect names the semantic (for a message about a
    # mesh that lacks it); elements: the locations it takes, one per vertex-stream element
    # (a matrix input's registers: a column_major float4x3 takes 3 of 4 floats each).
    semantic: str
    name: str
    glsl_type: str
    components: int
    location: int
    span: Span | None = field(default=None, compare=False)
    elements: int = 1


@record(frozen=True, slots=True)
class Varying:
    # A vertex-shader output carried to the pixel shader: semantic, GLSL name and type,
    # how it is interpolated, and the HLSL type the vertex shader wrote.
    semantic: str
    name: str
    glsl_type: str
    qualifiers: str  # GLSL interpolation qualifiers with a trailing space ('flat '), or ''
    type: Type


@record(frozen=True, slots=True)
class FragmentOutput:
    semantic: str
    name: str
    location: int


@record(frozen=True, slots=True)
class UniformLeaf:
    # One non-struct member of a struct-typed uniform: its GLSL name as the driver lists it
    # (`Sun.Color`, `Lights[1].Power`), its place in the parameter's value (("Color",),
    # (1, "Power")), and its HLSL type.
    glsl_name: str
    path: tuple[str | int, ...]
    type: Type


@record(frozen=True, slots=True)
class Uniform:
    # An effect parameter as the shaders see it: HLSL name, GLSL name, HLSL type; a struct
    # (or array of structs) also lists its leaves, which GL sets one by one.
    name: str
    glsl_name: str
    type: Type
    leaves: tuple[UniformLeaf, ...] = ()


@record(frozen=True, slots=True)
class SamplerBinding:
    # A sampler uniform: the HLSL sampler, its GLSL name, the texture parameter it reads
    # (from `Texture = <Name>`), the texture unit the runtime binds, and the dimension it
    # samples ("1D", "2D", "3D", "CUBE"; an untyped `sampler` is settled by its tex* calls).
    sampler: str
    glsl_name: str
    texture: str | None
    unit: int
    dimension: str = "2D"


@record
class Interface:
    """Everything the runtime needs to feed one pass's program."""

    attributes: list[Attribute] = field(default_factory=list)
    varyings: list[Varying] = field(default_factory=list)
    outputs: list[FragmentOutput] = field(default_factory=list)
    uniforms: list[Uniform] = field(default_factory=list)
    samplers: list[SamplerBinding] = field(default_factory=list)
    renames: dict[str, str] = field(default_factory=dict)
    # D3D9's half-pixel offset emulated (`fx_half_pixel`, set by the runtime per viewport).
    half_pixel_offset: bool = False
    # Whether the pass can draw point sprites: its vertex shader writes PSIZE, or it sets
    # PointSpriteEnable = true or a PointSize (the uniforms fx_point_clip, fx_point_sprite).
    point_pass: bool = False
    # (PointSize_Min, PointSize_Max) a PSIZE output is clamped to; whether the vertex shader
    # writes PSIZE (gl_PointSize) and whether the pixel shader reads the sprite coordinate.
    point_size_range: tuple[float, float] = (1.0, 64.0)
    writes_point_size: bool = False
    reads_sprite_coord: bool = False

    def attribute(self, semantic: str) -> Attribute | None:
        return next((a for a in self.attributes if a.semantic == semantic), None)


@record
class _Slot:
    # One scalar/vector/matrix value an entry point reads or writes: where it lives in the
    # HLSL call (`access`, e.g. 'a0.TexCoord'), its semantic and type; the semantic as written
    # and the declaration that writes it (for messages about it).
    access: str
    semantic: str
    type: Type
    modifiers: frozenset[str] = frozenset()  # HLSL interpolation modifiers
    written: str = ""
    span: Span | None = None


# Where each struct member is declared, by (struct, member): typed structs keep no spans.
FieldSpans = dict[tuple[str, str], Span]


def struct_field_spans(module: ast.Module) -> FieldSpans:
    """The declaration span of every struct member of `module`."""
    return {
        (decl.name, f.name): f.span
        for decl in module.decls
        if isinstance(decl, ast.StructDecl)
        for f in decl.fields
    }


def _slots(
    root: str,
    t: Type,
    semantic: str | None,
    modifiers: frozenset[str] = frozenset(),
    span: Span | None = None,
    field_spans: FieldSpans | None = None,
) -> list[_Slot]:
    """Flatten a parameter or return value into per-semantic slots (structs recursively)."""
    if isinstance(t, Struct):
        out = []
        for f in t.fields:
            nested = modifiers | frozenset(f.modifiers)
            where = (field_spans or {}).get((t.name, f.name), span) if f.semantic else span
            out += _slots(
                f"{root}.{f.name}", f.type, f.semantic or semantic, nested, where, field_spans
            )
        return out
    if semantic is None:
        return []
    return [_Slot(root, normalize_semantic(semantic), t, modifiers, semantic, span)]


def _qualifiers(slot: _Slot) -> str:
    """GLSL interpolation qualifiers for a varying. `linear` is GLSL's default; `sample` (per
    sample) is the pixel centre on the single-sampled targets fxcompat renders."""
    if "nointerpolation" in slot.modifiers or _is_integer(slot.type):
        return "flat "
    words = [w for w in ("noperspective", "centroid") if w in slot.modifiers]
    return "".join(f"{w} " for w in words)


def _converted(source: str, src: Type, dst: Type) -> str:
    """GLSL reading `source` (of `src`) as `dst`: truncation, widening with D3D's defaults."""
    if src == dst:
        return source
    src_n, dst_n = component_count(src), component_count(dst)
    dst_name = glsl_type(dst)
    if isinstance(dst, Matrix) or isinstance(src, Matrix):
        return f"{dst_name}({source})"
    if dst_n == src_n:
        return f"{dst_name}({source})"
    if dst_n < src_n:
        picked = source + "." + "xyzw"[:dst_n] if src_n > 1 else source
        return picked if dst_n > 1 else f"{dst_name}({picked})"
    # Missing components read as D3D's defaults (0, 0, 0, 1).
    fill = ", ".join(float_text(0.0 if i < 3 else 1.0) for i in range(src_n, dst_n))
    return f"{dst_name}({source}, {fill})"


def stream_matrix(t: Matrix, row_major: bool) -> Matrix:
    """The matrix a vertex stream holds for a matrix input `t`, one element (location) per
    row: D3D feeds an input register by register, and a column_major input (HLSL's default,
    why XNA's instancing shaders transpose their per-instance matrix) takes one register per
    column. Its GLSL type, `glsl_type` of the result, has one column per location; by the
    matrix convention in `lower.py` it reads a row_major input as it is and a column_major
    one transposed."""
    return t if row_major else Matrix(t.kind, t.cols, t.rows)


def _largest(types: list[Type]) -> Type:
    return max(types, key=component_count)


def _float_type(t: Type) -> Type:
    """`t` with float components (an int4 input's attribute is a vec4; half stays half)."""
    if isinstance(t, Vector) and not t.kind.is_float:
        return Vector(Kind.FLOAT, t.size)
    if isinstance(t, Scalar) and not t.kind.is_float:
        return FLOAT
    return t


class EntryWrapper:
    """Builds the in/out declarations and `main()` for one entry point."""

    def __init__(
        self,
        info: FunctionInfo,
        function_name: str,
        struct_names: dict[str, str],
        args: tuple[CompileArgument, ...],
        sink: DiagnosticSink,
        span: Span,
        prologue: Sequence[str] = (),
        profile: str = "",
        field_spans: FieldSpans | None = None,
        uniform_names: dict[str, str] | None = None,
    ):
        self.info = info
        self.prologue = list(prologue)  # lines main() runs first (program.copy_text)
        self.function_name = function_name
        self.struct_names = struct_names
        self.sink = sink
        self.span = span
        self.profile = profile
        self.field_spans = field_spans
        self.locals = [f"fx_arg{i}" for i in range(len(info.params))]
        self.compile_args = list(args)
        # GLSL names of the uniforms that compile arguments name (`compile ps_2_0 PS(Kernel)`)
        self.uniform_names = uniform_names or {}

    def _inputs(self) -> list[_Slot]:
        """Every semantic slot the entry reads (parameters that are not `out`)."""
        out = []
        for param, local in zip(self.info.params, self.locals, strict=True):
            if "out" in param.modifiers and "inout" not in param.modifiers:
                continue
            modifiers = frozenset(param.modifiers)
            out += _slots(
                local, param.type, param.semantic, modifiers, param.span, self.field_spans
            )
        return out

    def _semantic_span(self, slot: _Slot) -> Span:
        """Where the effect writes a slot's semantic (else the declaration, else the pass)."""
        if slot.span is None:
            return self.span
        return semantic_span(slot.span, slot.written) if slot.written else slot.span

    def _vertex_inputs(self) -> list[_Slot]:
        """The vertex shader's inputs, each semantic checked: one that no mesh channel can
        ever be is an error here (fxc's X4502), located at the semantic."""
        inputs = []
        for slot in self._inputs():
            problem = vertex_input_problem(slot.written, self.profile)
            if problem is not None:
                self.sink.error(Code.BAD_SEMANTIC, problem, self._semantic_span(slot))
            else:
                inputs.append(slot)
        return inputs

    def _outputs(self) -> list[_Slot]:
        """Every semantic slot the entry writes (its result and `out` parameters), each
        semantic once: two outputs on one semantic is an error, as in fxc."""
        slots = _slots("fx_result", self.info.return_type, self.info.decl.semantic)
        for param, local in zip(self.info.params, self.locals, strict=True):
            if "out" in param.modifiers or "inout" in param.modifiers:
                slots += _slots(local, param.type, param.semantic, frozenset(param.modifiers))
        unique: dict[str, _Slot] = {}
        for slot in slots:
            if slot.semantic in unique:
                first, second = self._hlsl_name(unique[slot.semantic]), self._hlsl_name(slot)
                message = (
                    f"{self.info.decl.name!r} writes semantic {slot.semantic} twice "
                    f"({first} and {second})"
                )
                self.sink.error(Code.BAD_SEMANTIC, message, self.span)
                continue
            unique[slot.semantic] = slot
        return list(unique.values())

    def _hlsl_name(self, slot: _Slot) -> str:
        """How the source names a slot: 'result.Color', 'output.Position'."""
        root, _, rest = slot.access.partition(".")
        names = {local: p.name for local, p in zip(self.locals, self.info.params, strict=True)}
        base = names.get(root, "result")
        return f"{base}.{rest}" if rest else base

    def _main(self, fills: list[str], stores: list[str]) -> list[str]:
        """`main()`: declare the arguments, fill them, call the entry, store the results."""
        params = list(zip(self.info.params, self.locals, strict=True))
        uniforms = [(p, n) for p, n in params if "uniform" in p.modifiers]
        pairs = list(zip(uniforms, self.compile_args, strict=False))
        # An argument naming an effect parameter goes into the call as that uniform itself
        # (a sampler cannot be a local; the types are the same, build.py checked).
        passed = {
            name: self.uniform_names[arg.parameter]
            for (_, name), arg in pairs
            if arg.parameter is not None
        }
        lines = [f"    {line}" for line in self.prologue]  # the copies of assigned parameters
        lines += [
            f"    {glsl_type(p.type, self.struct_names)} {n}{array_suffix(p.type)};"
            for p, n in params
            if n not in passed
        ]
        for (param, name), arg in pairs:
            if name not in passed:
                lines.append(f"    {name} = {self._argument(arg, param.type)};")
        lines += [f"    {line}" for line in fills]
        call = f"{self.function_name}({', '.join(passed.get(n, n) for n in self.locals)})"
        if self.info.return_type == VOID:
            lines.append(f"    {call};")
        else:
            ret = glsl_type(self.info.return_type, self.struct_names)
            lines.append(f"    {ret} fx_result = {call};")
        lines += [f"    {line}" for line in stores]
        return ["void main()", "{", *lines, "}"]

    def _argument(self, arg: CompileArgument, t: Type) -> str:
        """A compile argument as GLSL: the uniform it names, or its constant."""
        if arg.parameter is not None:
            return self.uniform_names[arg.parameter]
        if _has_struct(t):
            self.sink.error(Code.UNSUPPORTED, f"a compile argument of struct type '{t}'",
                            self.span)  # fmt: skip
            return glsl_type(t, self.struct_names) + "(0)"
        assert isinstance(arg.value, Value)  # the builder folded it to the entry's type
        return _constant(arg.value, t)

    def vertex_main(self, interface: Interface) -> tuple[list[str], list[str]]:
        """(declarations, main lines) for a vertex shader entry."""
        inputs = self._vertex_inputs()
        types: dict[str, list[Type]] = {}
        spans: dict[str, Span] = {}
        for slot in inputs:
            if slot.semantic not in VERTEX_SYSTEM_VALUES:
                types.setdefault(slot.semantic, []).append(slot.type)
                spans.setdefault(slot.semantic, self._semantic_span(slot))
        # Two inputs naming one semantic read one attribute, declared as the larger type, in
        # floats: mesh channels are floats, and D3D9 reads BLENDINDICES' bytes as floats too
        # (an `int4` input converts them, exactly).
        attribute_types = {
            semantic: _float_type(_largest(found)) for semantic, found in types.items()
        }
        row_major = {s.semantic for s in inputs if "row_major" in s.modifiers}
        decls = []
        location = 0
        for semantic, t in attribute_types.items():
            name = f"a_{semantic}"
            declared = stream_matrix(t, semantic in row_major) if isinstance(t, Matrix) else t
            elements = declared.rows if isinstance(declared, Matrix) else 1
            count = component_count(t)
            interface.attributes.append(
                Attribute(
                    semantic, name, glsl_type(declared), count, location, spans[semantic], elements
                )
            )
            decls.append(f"layout(location = {location}) in {glsl_type(declared)} {name};")
            location += elements
        fills = []
        for slot in inputs:
            if slot.semantic in VERTEX_SYSTEM_VALUES:
                built_in = "gl_VertexID" if slot.semantic == "SV_VERTEXID0" else "gl_InstanceID"
                source = _converted(built_in, INT, slot.type)
            else:
                t = attribute_types[slot.semantic]
                if isinstance(t, Matrix) != isinstance(slot.type, Matrix):
                    self.sink.error(
                        Code.UNSUPPORTED,
                        f"vertex input semantic {slot.semantic} read both as a matrix and "
                        "as a vector",
                        self._semantic_span(slot),
                    )
                attribute = f"a_{slot.semantic}"
                if isinstance(t, Matrix) and slot.semantic not in row_major:
                    attribute = f"transpose({attribute})"
                source = _converted(attribute, t, slot.type)
            fills.append(f"{slot.access} = {source};")
        stores = self._vertex_outputs(interface, decls)
        return decls, self._main(fills, stores)

    def _vertex_outputs(self, interface: Interface, decls: list[str]) -> list[str]:
        lines = []
        wrote_position = False
        outputs = self._outputs()
        if any(slot.semantic == "PSIZE0" for slot in outputs):
            interface.point_pass = interface.writes_point_size = True
        for slot in outputs:
            if slot.semantic in _POSITION_SEMANTICS:
                lines.append(f"vec4 fx_position = {_converted(slot.access, slot.type, FLOAT4)};")
                lines += position_fixup(interface, decls)
                wrote_position = True
                continue
            if slot.semantic == "PSIZE0":
                lines.append(point_size_line(slot.access, slot.type, interface.point_size_range))
                continue
            name = f"v_{slot.semantic}"
            qualifiers = _qualifiers(slot)
            decls.append(f"{qualifiers}out {glsl_type(slot.type)} {name};")
            interface.varyings.append(
                Varying(slot.semantic, name, glsl_type(slot.type), qualifiers, slot.type)
            )
            lines.append(f"{name} = {slot.access};")
        if not wrote_position:
            message = f"vertex shader {self.info.decl.name!r} writes no POSITION output"
            self.sink.error(Code.BAD_SEMANTIC, message, self.span)
        return lines

    def pixel_main(
        self, interface: Interface, varyings: dict[str, Varying], alpha_test: str | None = None
    ) -> tuple[list[str], list[str]]:
        """(declarations, main lines) for a pixel shader entry reading the VS varyings;
        `alpha_test` is a condition on `o_COLOR0.a` (see `alpha_test_condition`) that a pixel
        must pass or be discarded."""
        decls: list[str] = []
        declared: set[str] = set()
        fills = []
        for slot in self._inputs():
            source = self._pixel_input(slot, varyings, interface)
            if slot.semantic in varyings and slot.semantic not in declared:
                declared.add(slot.semantic)
                varying = varyings[slot.semantic]
                decls.append(f"{varying.qualifiers}in {varying.glsl_type} {varying.name};")
            fills.append(f"{slot.access} = {source};")
        if interface.reads_sprite_coord:
            decls.append(f"uniform bool {POINT_SPRITE_UNIFORM};")
        stores = [
            line for slot in self._outputs() if (line := self._pixel_output(slot, interface, decls))
        ]
        if alpha_test is not None and any(o.semantic == "COLOR0" for o in interface.outputs):
            stores.append(f"if (!({alpha_test})) discard;")
        return decls, self._main(fills, stores)

    def _pixel_output(self, slot: _Slot, interface: Interface, decls: list[str]) -> str | None:
        semantic = output_semantic(slot.semantic)
        if semantic == "DEPTH0":
            return f"gl_FragDepth = {_converted(slot.access, slot.type, FLOAT)};"
        colour = _COLOR_OUTPUT.match(semantic)
        if colour is None or int(colour.group(1)) > 7:
            outputs = [*(f"COLOR{i}" for i in range(8)), "DEPTH", "SV_TARGET", "SV_DEPTH"]
            message = (
                f"pixel shader output semantic {slot.semantic!r} is not COLOR0-7 or DEPTH"
                + did_you_mean(slot.semantic.upper(), outputs)
            )
            self.sink.error(Code.BAD_SEMANTIC, message, self.span)
            return None
        location = int(colour.group(1))
        name = f"o_{semantic}"
        decls.append(f"layout(location = {location}) out vec4 {name};")
        interface.outputs.append(FragmentOutput(semantic, name, location))
        return f"{name} = {_converted(slot.access, slot.type, FLOAT4)};"

    def _pixel_input(self, slot: _Slot, varyings: dict[str, Varying], interface: Interface) -> str:
        if slot.semantic in _POSITION_SEMANTICS or slot.semantic == "VPOS0":
            # D3D pixel coordinates: row 0 is the top row, which our flipped framebuffer keeps;
            # D3D9's pixel centres are integers (x + 0.5 in GL and D3D10).
            xy = "gl_FragCoord.xy - vec2(0.5)" if interface.half_pixel_offset else "gl_FragCoord.xy"
            position = f"vec4({xy}, gl_FragCoord.z, 1.0 / gl_FragCoord.w)"
            return _converted(position, FLOAT4, slot.type)
        if slot.semantic == "VFACE0":
            return _converted("(gl_FrontFacing ? 1.0 : -1.0)", FLOAT, slot.type)
        varying = varyings.get(slot.semantic)
        if slot.semantic == SPRITE_TEXCOORD and interface.point_pass:
            # The sprite's coordinate while drawing point sprites, else the vertex's (which
            # reads 0 if the vertex shader writes none: the runtime says so when it draws).
            interface.reads_sprite_coord = True
            vertex = _converted(varying.name, varying.type, slot.type) if varying else None
            sprite = _converted(SPRITE_COORD, FLOAT2, slot.type)
            return f"({POINT_SPRITE_UNIFORM} ? {sprite} : {vertex or glsl_type(slot.type) + '(0)'})"
        if varying is None:
            message = (
                f"pixel shader reads {slot.semantic} but the vertex shader does not write it"
                f"{did_you_mean(slot.semantic, varyings)}; it reads as 0"
            )
            self.sink.warn(Code.BAD_SEMANTIC, message, self.span)
            return f"{glsl_type(slot.type)}(0)"
        return _converted(varying.name, varying.type, slot.type)


def point_size_line(access: str, t: Type, limits: tuple[float, float]) -> str:
    """`gl_PointSize = ...;` from a PSIZE output, clamped to (PointSize_Min, PointSize_Max)
    as D3D9 clamps a vertex shader's point sizes (max of min, then min of max: D3D leaves
    min > max undefined, and this order is the one the reference renderer uses)."""
    low, high = (float_text(v) for v in limits)
    return f"gl_PointSize = min(max({_converted(access, t, FLOAT)}, {low}), {high});"


# D3D9's compare functions (D3DCMP_*: alpha, depth, stencil tests) as GLSL comparison
# operators; never and always compare nothing.
D3D_COMPARE_OPERATORS: dict[str, str | None] = {
    "never": None,
    "less": "<",
    "equal": "==",
    "lessequal": "<=",
    "greater": ">",
    "notequal": "!=",
    "greaterequal": ">=",
    "always": None,
}


def alpha_test_condition(function: str, reference: int) -> str:
    """The GLSL condition a pixel passes D3D9's alpha test by (AlphaTestEnable, AlphaFunc,
    AlphaRef), emulated in the pixel shader as GL 3.3 core has no alpha test.

    D3D9 compares the alpha as the 8-bit value the reference is (0-255), so the alpha written
    is clamped and rounded to 8 bits first: `AlphaRef = 128` with `Greater` keeps 0.5022 and
    discards 0.5 (which rounds to 128).
    """
    if function == "never":
        return "false"
    op = D3D_COMPARE_OPERATORS.get(function)
    if op is None:
        return "true"
    alpha = "floor(clamp(o_COLOR0.a, 0.0, 1.0) * 255.0 + 0.5)"
    return f"{alpha} {op} {float_text(float(reference))}"


def _constant(value: Value, t: Type) -> str:
    """A constant of type `t` in GLSL: `vec2(1.0, 0.5)`, `vec2[2](vec2(...), vec2(...))`."""
    if isinstance(t, Array):
        items = [_constant(v, t.element) for v in value]
        return f"{glsl_type(t.element)}{array_suffix(t)}({', '.join(items)})"
    values = value.items
    kind = t.kind if isinstance(t, Scalar | Vector | Matrix) else Kind.FLOAT
    if kind is Kind.BOOL:
        parts = ["true" if float(v) else "false" for v in values]
    elif kind.is_float or isinstance(t, Matrix):
        parts = [float_text(float(v)) for v in values]
    else:
        parts = [str(int(v)) for v in values]
    if len(parts) == 1:
        return parts[0] if not isinstance(t, Vector | Matrix) else f"{glsl_type(t)}({parts[0]})"
    return f"{glsl_type(t)}({', '.join(parts)})"


def _has_struct(t: Type) -> bool:
    while isinstance(t, Array):
        t = t.element
    return isinstance(t, Struct)


def _is_integer(t: Type) -> bool:
    return isinstance(t, Scalar | Vector) and not t.kind.is_float


# ---- passes with one shader ------------------------------------------------------------------

PASSTHROUGH_NOTE = (
    "the pass has no vertex shader: SpriteBatch's role is taken by a pass-through vertex shader "
    "(POSITION0 as given, in clip space; COLOR/TEXCOORD inputs carried to the pixel shader)"
)
FIXED_FUNCTION_NOTE = (
    "the pass has no pixel shader: D3D9's fixed-function default is emulated (the vertex "
    "shader's COLOR0, or opaque white)"
)


def passthrough_vertex(pixel: FunctionInfo, interface: Interface) -> str:
    """GLSL for the vertex stage a pixel-shader-only pass gets (the way SpriteBatch feeds a
    post-process effect): every varying the pixel shader reads comes from an attribute."""
    slots = [s for p in pixel.params if "out" not in p.modifiers
             for s in _slots(p.name, p.type, p.semantic, frozenset(p.modifiers))]  # fmt: skip
    wanted = {s.semantic: s for s in slots if s.semantic not in _PIXEL_BUILTINS}
    decls = ["layout(location = 0) in vec4 a_POSITION0;"]
    interface.attributes.append(Attribute("POSITION0", "a_POSITION0", "vec4", 4, 0))
    body = ["    vec4 fx_position = a_POSITION0;"]
    body += [f"    {line}" for line in position_fixup(interface, decls)]
    for location, (semantic, slot) in enumerate(wanted.items(), start=1):
        t, qualifiers = slot.type, _qualifiers(slot)
        glsl = glsl_type(t)
        decls.append(f"layout(location = {location}) in {glsl} a_{semantic};")
        decls.append(f"{qualifiers}out {glsl} v_{semantic};")
        interface.attributes.append(
            Attribute(semantic, f"a_{semantic}", glsl, component_count(t), location)
        )
        interface.varyings.append(Varying(semantic, f"v_{semantic}", glsl, qualifiers, t))
        body.append(f"    v_{semantic} = a_{semantic};")
    return "\n".join(["#version 330 core", "", *decls, "", "void main()", "{", *body, "}", ""])


def fixed_function_pixel(varyings: dict[str, Varying], interface: Interface) -> str:
    """GLSL for the pixel stage of a pass with `PixelShader = NULL`: the diffuse colour."""
    colour = varyings.get("COLOR0")
    decls = ["layout(location = 0) out vec4 o_COLOR0;"]
    value = "vec4(1.0)"
    if colour is not None:
        decls.insert(0, f"{colour.qualifiers}in {colour.glsl_type} {colour.name};")
        value = _converted(colour.name, colour.type, FLOAT4)
    interface.outputs.append(FragmentOutput("COLOR0", "o_COLOR0", 0))
    lines = [
        "#version 330 core",
        "",
        *decls,
        "",
        "void main()",
        "{",
        f"    o_COLOR0 = {value};",
        "}",
    ]
    return "\n".join(lines) + "\n"


_PIXEL_BUILTINS = {"POSITION0", "SV_POSITION0", "VPOS0", "VFACE0"}
