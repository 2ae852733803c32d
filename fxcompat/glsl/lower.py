"""HLSL -> GLSL meaning: every rewrite that changes how an expression is spelled, and the
matrix convention, stated once here.

**Matrix convention.** An HLSL `floatRxC M` (R rows, C columns, `M[i]` = row i, `mul(v, M)` =
row vector times matrix) is held in GLSL as `matRxC G` whose column i is HLSL row i, i.e.
G = Mᵀ. The type names coincide (`float4x3` -> `mat4x3`: 4 columns of vec3), `M[i]` is `G[i]`,
`M._m12` is `G[1][2]`, HLSL constructors list rows exactly where GLSL lists columns, and every
`mul` swaps its operands: `mul(v, M)` -> `G * v`, `mul(M, v)` -> `v * G`, `mul(A, B)` ->
`G_B * G_A`. Truncating a matrix keeps the upper-left part in both languages (`mat3x4(G)` is
HLSL's upper three rows). The runtime uploads an XNA `Matrix` (row-major memory, row vectors)
as is: GLSL reads it column by column, which is row by row of M. `runtime/effect.py` relies on
this paragraph.

Each `lower_<what>` takes a checked HLSL node (types known through the `TypedModule`) and
returns GLSL-level nodes (`GlslCall`, `GlslOp`, `GlslSwizzle`, `GlslLiteral`, `GlslTemplate`)
whose operands are still HLSL nodes; the generator prints them and lowers the operands in turn.
"""

from __future__ import annotations

import re
from dataclasses import field
from typing import Any

from fxcompat import ast
from fxcompat.records import record
from fxcompat.typecheck import IntrinsicCall, TypedModule, UserCall, matrix_elements
from fxcompat.typecheck.rules import is_reinterpretation
from fxcompat.types import (
    Array,
    Kind,
    Matrix,
    Other,
    Sampler,
    Scalar,
    Struct,
    Texture,
    Type,
    Vector,
    component_count,
    is_numeric,
)

NO_SPAN = ast.NO_SPAN


@record(frozen=True, slots=True)
class GlslCall:
    # name(args): a GLSL constructor or built-in function, printed verbatim.
    name: str
    args: tuple[Any, ...]
    span: Any = field(default=NO_SPAN, kw_only=True, compare=False)


@record(frozen=True, slots=True)
class GlslOp:
    # left op right with GLSL's meaning of op.
    op: str
    left: Any
    right: Any
    span: Any = field(default=NO_SPAN, kw_only=True, compare=False)


@record(frozen=True, slots=True)
class GlslSwizzle:
    # operand.components (xyzw letters).
    operand: Any
    components: str
    span: Any = field(default=NO_SPAN, kw_only=True, compare=False)


@record(frozen=True, slots=True)
class GlslIndex:
    # operand[index] with a constant index.
    operand: Any
    index: int
    span: Any = field(default=NO_SPAN, kw_only=True, compare=False)


@record(frozen=True, slots=True)
class GlslLiteral:
    # A literal already spelled in GLSL.
    text: str
    span: Any = field(default=NO_SPAN, kw_only=True, compare=False)


@record(frozen=True, slots=True)
class GlslHelperCall:
    # name(args) of a helper function made for this program; definition: its GLSL text, which
    # the generator collects so the stage declares it once.
    name: str
    definition: str
    args: tuple[Any, ...]
    span: Any = field(default=NO_SPAN, kw_only=True, compare=False)


@record(frozen=True, slots=True)
class GlslTemplate:
    # An intrinsic's GLSL template from the table, '{0}'... replaced by the printed args.
    template: str
    args: tuple[Any, ...]
    span: Any = field(default=NO_SPAN, kw_only=True, compare=False)


# ---- types -----------------------------------------------------------------------------------

_SCALAR_GLSL = {
    Kind.BOOL: "bool",
    Kind.INT: "int",
    Kind.UINT: "uint",
    Kind.HALF: "float",
    Kind.FLOAT: "float",
    Kind.DOUBLE: "float",
}
_VECTOR_PREFIX = {Kind.BOOL: "b", Kind.INT: "i", Kind.UINT: "u"}
_SAMPLER_GLSL = {
    "": "sampler2D",
    "1D": "sampler2D",  # one texel high: see typecheck.intrinsics.TEXTURE_DIMENSIONS
    "2D": "sampler2D",
    "3D": "sampler3D",
    "CUBE": "samplerCube",
    "STATE": "sampler2D",
}


def glsl_type(t: Type, struct_names: dict[str, str] | None = None) -> str:
    """The GLSL spelling of an HLSL type (arrays give the element type; see array_suffix)."""
    if isinstance(t, Scalar) or (isinstance(t, Vector) and t.size == 1):
        return _SCALAR_GLSL[t.kind]
    if isinstance(t, Vector):
        return f"{_VECTOR_PREFIX.get(t.kind, '')}vec{t.size}"
    if isinstance(t, Matrix):
        # GLSL has float matrices only; int/bool matrices become float (an adaptation).
        return f"mat{t.rows}" if t.rows == t.cols else f"mat{t.rows}x{t.cols}"
    if isinstance(t, Array):
        return glsl_type(t.element, struct_names)
    if isinstance(t, Struct):
        return (struct_names or {}).get(t.name, t.name)
    if isinstance(t, Sampler | Texture):
        return _SAMPLER_GLSL[t.dim]
    assert isinstance(t, Other)
    return t.name


def array_suffix(t: Type) -> str:
    """'[N]' per array dimension of `t` (GLSL puts sizes after the name)."""
    suffix = ""
    while isinstance(t, Array):
        suffix += f"[{t.length}]"
        t = t.element
    return suffix


def float_text(value: float) -> str:
    """A float literal GLSL reads back exactly (repr round-trips; always has '.' or 'e')."""
    if value != value or value in (float("inf"), float("-inf")):
        return {"nan": "(0.0 / 0.0)", "inf": "(1.0 / 0.0)", "-inf": "(-1.0 / 0.0)"}[repr(value)]
    text = repr(float(value))
    return text if ("." in text or "e" in text) else text + ".0"


def zero_of(t: Type, struct_names: dict[str, str] | None = None, value: str = "0.0") -> Any:
    """A GLSL expression filling every component of `t` with `value` (`(T)0` in HLSL)."""
    if isinstance(t, Struct):
        fields = tuple(zero_of(f.type, struct_names, value) for f in t.fields)
        return GlslCall(glsl_type(t, struct_names), fields)
    if isinstance(t, Array):
        element = zero_of(t.element, struct_names, value)
        return GlslCall(glsl_type(t, struct_names) + "[]", (element,) * t.length)
    if not isinstance(t, Scalar | Vector | Matrix):
        raise TypeError(f"no zero value for {t}")
    return splat(GlslCall(_SCALAR_GLSL[t.kind], (GlslLiteral(value),)), t)


# ---- conversions -----------------------------------------------------------------------------


def splat(expr: Any, t: Scalar | Vector | Matrix) -> Any:
    """A scalar expression repeated over every component of `t` (HLSL's scalar promotion)."""
    if isinstance(t, Scalar) or (isinstance(t, Vector) and t.size == 1):
        return GlslCall(glsl_type(t), (expr,))
    if isinstance(t, Vector):
        return GlslCall(glsl_type(t), (expr,))
    # GLSL matN(x) puts x on the diagonal only; HLSL fills every element.
    column = GlslCall(f"vec{t.cols}", (expr,))
    return GlslCall(glsl_type(t), (column,) * t.rows)


def lower_conversion(expr: Any, src: Type, dst: Type) -> Any:
    """`expr` of type `src` as a value of `dst`: truncation, splat, kind change.

    Before: `float3 n = tex2D(s, uv);`   After: `vec3 n = texture(s, uv).xyz;`
    """
    if not (is_numeric(src) and is_numeric(dst)):
        return expr
    assert isinstance(src, Scalar | Vector | Matrix) and isinstance(dst, Scalar | Vector | Matrix)
    if isinstance(expr, ast.Literal) and _is_scalar(src) and _is_scalar(dst):
        return _convert_literal(expr, dst.kind)
    if _is_scalar(src):
        return splat(expr, dst) if not _is_scalar(dst) else _kind_cast(expr, src, dst)
    if _is_scalar(dst):
        first = (
            GlslIndex(GlslIndex(expr, 0), 0) if isinstance(src, Matrix) else GlslSwizzle(expr, "x")
        )
        return _kind_cast(first, Scalar(src.kind), dst)
    if isinstance(src, Vector) and isinstance(dst, Vector):
        narrowed = expr if src.size == dst.size else GlslSwizzle(expr, "xyzw"[: dst.size])
        return _kind_cast(narrowed, Vector(src.kind, dst.size), dst)
    return GlslCall(glsl_type(dst), (expr,))


def _is_scalar(t: Type) -> bool:
    return isinstance(t, Scalar) or (isinstance(t, Vector) and t.size == 1)


def _kind_cast(expr: Any, src: Scalar | Vector | Matrix, dst: Scalar | Vector | Matrix) -> Any:
    if glsl_type(src) == glsl_type(dst):
        return expr
    return GlslCall(glsl_type(dst), (expr,))


def _convert_literal(literal: ast.Literal, kind: Kind) -> GlslLiteral:
    value = literal.value
    if kind is Kind.BOOL:
        return GlslLiteral("true" if value else "false")
    if kind.is_float:
        return GlslLiteral(float_text(float(value)))
    number = int(value)
    return GlslLiteral(f"{number}u" if kind is Kind.UINT else str(number))


def lower_cast(
    expr: ast.Cast,
    typed: TypedModule,
    struct_names: dict[str, str],
    field_names: dict[str, str] | None = None,
) -> Any:
    """`(T)x`: a numeric conversion without the warning, `(Struct)0` and `(float[4])0`
    construction, or a component-wise reinterpretation (`lower_reinterpretation`)."""
    dst = typed.type_of(expr)
    src = typed.type_of(expr.operand)
    if isinstance(dst, Struct | Array) and isinstance(expr.operand, ast.Literal):
        return zero_of(dst, struct_names, float_text(float(expr.operand.value)))
    if is_reinterpretation(src, dst) or isinstance(dst, Struct | Array):
        return lower_reinterpretation(expr, src, dst, struct_names, field_names or {})
    return lower_conversion(expr.operand, src, dst)


# ---- component-wise casts --------------------------------------------------------------------


def lower_reinterpretation(
    expr: ast.Cast, src: Type, dst: Type, struct_names: dict[str, str], field_names: dict[str, str]
) -> Any:
    """fxc's component-wise cast: `src`'s components in order (arrays element by element,
    structs member by member, matrices row by row, a scalar repeated), converted to `dst`'s
    kinds, the surplus dropped. GLSL has no such cast, so it is spelled out; a named operand is
    read in place, anything else through a helper function so it is evaluated once.

    Before: `float a[4] = (float[4])v;`
    After: `float a[4] = float[4](float(v.x), float(v.y), float(v.z), float(v.w));`
    """
    if isinstance(expr.operand, ast.Name):
        reads = _component_reads(src, "{0}", field_names)
        return GlslTemplate(_rebuilt(dst, reads, struct_names), (expr.operand,), span=expr.span)
    reads = _component_reads(src, "v", field_names)
    name = f"fx_cast_{_type_word(src)}_to_{_type_word(dst)}"
    returns = glsl_type(dst, struct_names) + array_suffix(dst)
    param = glsl_type(src, struct_names) + " v" + array_suffix(src)
    body = _rebuilt(dst, reads, struct_names)
    definition = f"{returns} {name}({param}) {{ return {body}; }}"
    return GlslHelperCall(name, definition, (expr.operand,), span=expr.span)


def _type_word(t: Type) -> str:
    """`float[4]` -> `float_4`: a type as part of a helper's name."""
    return re.sub(r"\W+", "_", str(t)).strip("_")


def _component_reads(t: Type, root: str, field_names: dict[str, str]) -> list[str]:
    """GLSL reads of every scalar component of a `t` held in `root`, in HLSL order."""
    if isinstance(t, Array):
        items = [(t.element, f"{root}[{i}]") for i in range(t.length)]
        return [r for item, path in items for r in _component_reads(item, path, field_names)]
    if isinstance(t, Struct):
        members = [(f.type, f"{root}.{field_names.get(f.name, f.name)}") for f in t.fields]
        return [r for item, path in members for r in _component_reads(item, path, field_names)]
    if isinstance(t, Matrix):  # G = Mᵀ, so G[r][c] is HLSL's M[r][c]: row by row
        return [f"{root}[{r}][{c}]" for r in range(t.rows) for c in range(t.cols)]
    if isinstance(t, Vector) and t.size > 1:
        return [f"{root}.{letter}" for letter in "xyzw"[: t.size]]
    return [root]


def _rebuilt(t: Type, reads: list[str], struct_names: dict[str, str]) -> str:
    """GLSL building a `t` from the front of `reads` (a single read is repeated: a scalar)."""
    queue = reads * component_count(t) if len(reads) == 1 else list(reads)
    return _build(t, queue, struct_names)


def _build(t: Type, queue: list[str], struct_names: dict[str, str]) -> str:
    if isinstance(t, Array):
        elements = [_build(t.element, queue, struct_names) for _ in range(t.length)]
        return f"{glsl_type(t, struct_names)}{array_suffix(t)}({', '.join(elements)})"
    if isinstance(t, Struct):
        members = [_build(f.type, queue, struct_names) for f in t.fields]
        return f"{glsl_type(t, struct_names)}({', '.join(members)})"
    parts = [queue.pop(0) for _ in range(component_count(t))]
    return f"{glsl_type(t)}({', '.join(parts)})"  # GLSL constructors convert each scalar


# ---- calls -----------------------------------------------------------------------------------


def lower_call(expr: ast.Call, typed: TypedModule, names: dict[int, str]) -> Any:
    """An intrinsic call as its table template, `mul` by the matrix convention above; a D3D10
    SamplerState given to a D3D9 texture read is the combined sampler of it and its texture.

    Before: `tex2D(Linear, uv)` (`SamplerState Linear { Texture = <Tex>; }`)
    After: `texture(fx_Tex_Linear, uv)`

    `names` maps symbol ids to their GLSL names.
    """
    target = typed.call_target(expr)
    if isinstance(target, UserCall):
        return None
    assert isinstance(target, IntrinsicCall)
    if target.intrinsic.special == "mul":
        return lower_mul(expr, typed)
    template = target.match.glsl or target.intrinsic.glsl
    args = tuple(_combined_argument(a, typed, names) for a in expr.args)
    return GlslTemplate(template, args, span=expr.span)


def state_argument(arg: Any) -> Any:
    """A sampler argument without the Convert the checker put around a SamplerState."""
    return arg.operand if isinstance(arg, ast.Convert) else arg


def _combined_argument(arg: Any, typed: TypedModule, names: dict[int, str]) -> Any:
    sampler = typed.symbol_of(state_argument(arg))
    texture = typed.state_texture(sampler)
    if texture is None or sampler is None:
        return arg
    name = combined_sampler_name(
        names.get(id(texture), texture.name), names.get(id(sampler), sampler.name)
    )
    return GlslLiteral(name)


def lower_mul(expr: ast.Call, typed: TypedModule) -> Any:
    """`mul(a, b)` -> GLSL with the operands swapped (G = Mᵀ); vector·vector is `dot`.

    Before: `mul(worldPosition, View)`   After: `View * worldPosition`
    """
    a, b = expr.args
    ta, tb = typed.type_of(a), typed.type_of(b)
    if _is_scalar(ta) or _is_scalar(tb):
        return GlslOp("*", a, b, span=expr.span)
    if isinstance(ta, Vector) and isinstance(tb, Vector):
        return GlslCall("dot", (a, b), span=expr.span)
    return GlslOp("*", b, a, span=expr.span)


# ---- D3D10 texture methods

_METHOD_GLSL = {
    "Sample": "texture",
    "SampleLevel": "textureLod",
    "SampleBias": "texture",
    "SampleGrad": "textureGrad",
}


def combined_sampler_name(texture: str, sampler: str) -> str:
    """GLSL has combined samplers only: D3D10's `T.Sample(S, ...)` reads `fx_T_S`."""
    return f"fx_{texture}_{sampler}"


def lower_method(expr: ast.MethodCall, typed: TypedModule, names: dict[int, str]) -> Any:
    """`T.Sample(S, uv)` -> `texture(fx_T_S, uv)` (the checker made T and S plain names).

    `names` maps symbol ids to their GLSL names.
    """
    texture, sampler = typed.symbol_of(expr.obj), typed.symbol_of(expr.args[0])
    assert texture is not None and sampler is not None
    combined = combined_sampler_name(
        names.get(id(texture), texture.name), names.get(id(sampler), sampler.name)
    )
    args: list[Any] = list(expr.args[1:])
    if isinstance(texture.type, Texture) and texture.type.dim == "1D":
        # A 1D texture is one texel high (typecheck.intrinsics.TEXTURE_DIMENSIONS).
        args[0] = GlslTemplate("vec2({0}, 0.5)", (args[0],))
        if expr.name == "SampleGrad":
            args[1:] = [GlslTemplate("vec2({0}, 0.0)", (g,)) for g in args[1:]]
    return GlslCall(_METHOD_GLSL[expr.name], (GlslLiteral(combined), *args), span=expr.span)


# ---- operators and members -------------------------------------------------------------------

_VECTOR_COMPARE = {
    "<": "lessThan",
    ">": "greaterThan",
    "<=": "lessThanEqual",
    ">=": "greaterThanEqual",
    "==": "equal",
    "!=": "notEqual",
}


def lower_binary(expr: ast.BinaryOp, typed: TypedModule) -> Any:
    """Operators whose GLSL spelling differs: vector comparisons, matrix `*`, `%` and `/`."""
    operand = typed.type_of(expr.left)
    if isinstance(operand, Vector) and operand.size > 1 and expr.op in _VECTOR_COMPARE:
        return GlslCall(_VECTOR_COMPARE[expr.op], (expr.left, expr.right), span=expr.span)
    if isinstance(operand, Vector) and operand.size > 1 and expr.op in ("||", "&&"):
        # Component-wise in HLSL; GLSL's || and && take scalars only.
        n = operand.size
        bits = "|" if expr.op == "||" else "&"
        left, right = GlslCall(f"uvec{n}", (expr.left,)), GlslCall(f"uvec{n}", (expr.right,))
        return GlslCall(f"bvec{n}", (GlslOp(bits, left, right),), span=expr.span)
    if isinstance(operand, Matrix) and expr.op == "*":
        return GlslCall("matrixCompMult", (expr.left, expr.right), span=expr.span)
    helper = _division_helper(expr.op, operand)
    if helper is not None:
        return GlslCall(helper, (expr.left, expr.right), span=expr.span)
    return None


# HLSL's `/` and `%` (and `/=`, `%=`) truncate toward zero, as C's do: GLSL's float `mod` floors,
# and its int `/` and `%` are undefined for negative operands.
_FLOAT_DIVISION = {"%": "fx_fmod", "%=": "fx_fmod"}
_SIGNED_INT_DIVISION = {"/": "fx_idiv", "%": "fx_imod", "/=": "fx_idiv", "%=": "fx_imod"}


def _division_helper(op: str, operand: Type) -> str | None:
    """The fx_ helper that spells `op` on `operand` with HLSL's meaning, if GLSL's differs."""
    if not isinstance(operand, Scalar | Vector):
        return None
    if operand.kind.is_float:
        return _FLOAT_DIVISION.get(op)
    return _SIGNED_INT_DIVISION.get(op) if operand.kind is Kind.INT else None


def lower_assign(expr: ast.Assign, typed: TypedModule) -> Any:
    """Assignments GLSL spells differently.

    - `m *= n` on matrices is component-wise in HLSL: `m = matrixCompMult(m, n)`;
    - `f %= g` on floats is C's fmod: `f = fx_fmod(f, g)`;
    - `i /= j`, `i %= j` on signed ints truncate toward zero: `i = fx_idiv(i, j)`;
    - `m._m30_m31 = v` writes several matrix elements: `(m[3][0] = v.x, m[3][1] = v.y)`.
    """
    target = typed.type_of(expr.target)
    if expr.op == "*=" and isinstance(target, Matrix):
        return GlslOp("=", expr.target, GlslCall("matrixCompMult", (expr.target, expr.value)))
    helper = _division_helper(expr.op, target)
    if helper is not None:
        return GlslOp("=", expr.target, GlslCall(helper, (expr.target, expr.value)))
    if expr.op == "=" and isinstance(expr.target, ast.Member):
        return _lower_element_writes(expr, typed)
    return None


def _lower_element_writes(expr: ast.Assign, typed: TypedModule) -> Any:
    assert isinstance(expr.target, ast.Member)
    owner = typed.type_of(expr.target.obj)
    elements = matrix_elements(expr.target.name) if isinstance(owner, Matrix) else []
    if len(elements) < 2:
        return None
    writes = [
        GlslOp("=", GlslIndex(GlslIndex(expr.target.obj, r), c), GlslSwizzle(expr.value, "xyzw"[i]))
        for i, (r, c) in enumerate(elements)
    ]
    result: Any = writes[0]
    for write in writes[1:]:
        result = ast.Comma(result, write, span=expr.span)  # type: ignore[arg-type]
    return result


def lower_unary(expr: ast.UnaryOp, typed: TypedModule) -> Any:
    """`!v` on a bool vector is GLSL's `not(v)`."""
    t = typed.type_of(expr.operand)
    if expr.op == "!" and isinstance(t, Vector) and t.size > 1:
        return GlslCall("not", (expr.operand,), span=expr.span)
    return None


def lower_conditional(expr: ast.Conditional, typed: TypedModule) -> Any:
    """A vector condition selects per component: `mix` with a bool vector between floats,
    the `fx_select` helper between ints, uints and bools (GLSL 330's mix takes floats only)."""
    t = typed.type_of(expr.cond)
    if isinstance(t, Vector) and t.size > 1:
        result = typed.type_of(expr)
        floating = isinstance(result, Scalar | Vector) and result.kind.is_float
        if floating:
            return GlslCall("mix", (expr.otherwise, expr.then, expr.cond), span=expr.span)
        return GlslCall("fx_select", (expr.cond, expr.then, expr.otherwise), span=expr.span)
    return None


def lower_member(expr: ast.Member, typed: TypedModule) -> Any:
    """Matrix elements `._m12`/`._23` and swizzles of scalars, which GLSL 330 lacks."""
    t = typed.type_of(expr.obj)
    if isinstance(t, Matrix):
        picks = [GlslIndex(GlslIndex(expr.obj, r), c) for r, c in matrix_elements(expr.name)]
        if len(picks) == 1:
            return picks[0]
        return GlslCall(glsl_type(typed.type_of(expr)), tuple(picks), span=expr.span)
    if _is_scalar(t) and not isinstance(t, Struct):
        result = typed.type_of(expr)
        return expr.obj if _is_scalar(result) else GlslCall(glsl_type(result), (expr.obj,))
    return None
