"""The HLSL intrinsic table: every intrinsic fxcompat knows, as data.

Each entry lists its overloads as parameter patterns and a return pattern; the checker
(`typecheck.calls`) matches a call against them and the GLSL lowering (`glsl.lower`) reads the
`glsl` template. Patterns:

- ``T``  any numeric shape (scalar, vector, matrix); all ``T`` arguments of one call are unified
  the way HLSL unifies binary operands (scalars splat, larger vectors are truncated with X3206),
  and the kind is promoted to float.
- ``N``  like ``T`` but the scalar kind is kept (abs, min, max, clamp, sign work on ints too);
  bools compute as ints (fxc: `abs(true)` is 1), except in any and all, which read truth values.
- ``V``  a vector (a scalar counts as a 1-vector), unified like ``T``; float.
- ``S``  a float scalar.
- a type keyword (``float2``, ``sampler2D``): the argument is converted to exactly that type.

Return patterns are the same letters, ``B`` (bool with the unified shape), ``SB`` (bool scalar)
or a keyword. ``mul`` has a rule of its own (``special="mul"``) since its result shape depends on
which operand is a matrix.
"""

from __future__ import annotations

from fxcompat.records import record

# Where an intrinsic may be called. Those that read screen-space derivatives (ddx, clip, a
# texture read with an implicit lod) exist in pixel shaders only, as in fxc: a vertex shader
# has no neighbouring pixels. Explicit lods and gradients work in both stages.
PIXEL_ONLY = ("ps",)
BOTH_STAGES = ("vs", "ps")
# `noise` exists only in texture shaders (tx_1_0), the functions D3DX fills textures with: no
# vertex or pixel shader can call it, and the preview rig evaluates them with the reference
# evaluator (fxcompat.preview_textures).
TEXTURE_SHADERS = ("tx",)


@record(frozen=True, slots=True)
class Overload:
    # glsl: this overload's own template, where it differs from the intrinsic's.
    # stages: where this overload may be called, where it differs from the intrinsic's.
    params: tuple[str, ...]
    returns: str
    glsl: str | None = None
    stages: tuple[str, ...] | None = None


@record(frozen=True, slots=True)
class Intrinsic:
    # name: HLSL spelling; overloads: candidate signatures; glsl: a template where {0}, {1}...
    # are the lowered arguments; special: a rule name for shape logic the patterns cannot say;
    # stages: which shader stages may call it ('vs', 'ps').
    name: str
    overloads: tuple[Overload, ...]
    glsl: str
    special: str | None = None
    stages: tuple[str, ...] = BOTH_STAGES


def _one(name: str, params: str, returns: str, glsl: str, **extra: object) -> Intrinsic:
    overload = Overload(tuple(params.split()) if params else (), returns)
    return Intrinsic(name, (overload,), glsl, **extra)  # type: ignore[arg-type]


def _many(name: str, *overloads: tuple[str, str, str], **extra: object) -> Intrinsic:
    """An intrinsic with several overloads, each (params, returns, glsl template)."""
    table = tuple(Overload(tuple(p.split()), r, g) for p, r, g in overloads)
    return Intrinsic(name, table, table[0].glsl or "", **extra)  # type: ignore[arg-type]


def _unary(name: str, glsl: str | None = None) -> Intrinsic:
    return _one(name, "T", "T", f"{glsl or name}({{0}})")


_ENTRIES = [
    # ---- component-wise math
    *(
        _unary(n)
        for n in (
            "sin cos tan asin acos atan sinh cosh tanh exp exp2 log log2 sqrt floor ceil "
            "radians degrees"
        ).split()
    ),
    _unary("rsqrt", "inversesqrt"),
    _unary("frac", "fract"),
    _unary("round", "roundEven"),
    _unary("trunc"),
    _one("log10", "T", "T", "(log2({0}) * 0.30102999566398120)"),
    _one("saturate", "T", "T", "fx_saturate({0})"),
    _one("abs", "N", "N", "abs({0})"),
    _one("sign", "N", "N", "sign({0})"),
    _one("min", "N N", "N", "min({0}, {1})"),
    _one("max", "N N", "N", "max({0}, {1})"),
    _one("clamp", "N N N", "N", "clamp({0}, {1}, {2})"),
    # HLSL's pow and normalize define what GLSL leaves undefined (x < 0, pow(0, 0), a zero
    # vector): helpers in glsl/program.py give fxcompat's values, as docs/reference.md lists.
    _one("pow", "T T", "T", "fx_pow({0}, {1})"),
    _one("fmod", "T T", "T", "fx_fmod({0}, {1})"),
    _one("atan2", "T T", "T", "atan({0}, {1})"),
    _one("step", "T T", "T", "step({0}, {1})"),
    _one("lerp", "T T T", "T", "mix({0}, {1}, {2})"),
    _one("smoothstep", "T T T", "T", "smoothstep({0}, {1}, {2})"),
    _one("ldexp", "T T", "T", "({0} * exp2({1}))"),
    _one("isnan", "T", "B", "isnan({0})"),
    _one("modf", "T T", "T", "modf({0}, {1})"),
    _one("frexp", "T T", "T", "fx_frexp({0}, {1})"),
    _one("sincos", "T T T", "void", "({1} = sin({0}), {2} = cos({0}))"),
    _one("lit", "float float float", "float4", "fx_lit({0}, {1}, {2})"),
    _one("dst", "float4 float4", "float4", "vec4(1.0, {0}.y * {1}.y, {0}.z, {1}.w)"),
    # fxc's own scaling: a colour's bytes, swizzled from D3DCOLOR's BGRA order.
    _one("D3DCOLORtoUBYTE4", "float4", "int4", "ivec4({0}.zyxw * 255.001953)"),
    _one("isinf", "T", "B", "isinf({0})"),
    _one("isfinite", "T", "B", "fx_isfinite({0})"),
    _one("any", "N", "SB", "fx_any({0})"),
    _one("all", "N", "SB", "fx_all({0})"),
    # ---- geometry
    _one("dot", "V V", "S", "dot({0}, {1})"),
    _one("cross", "float3 float3", "float3", "cross({0}, {1})"),
    _one("length", "V", "S", "length({0})"),
    _one("distance", "V V", "S", "distance({0}, {1})"),
    _one("normalize", "V", "V", "fx_normalize({0})"),
    _one("reflect", "V V", "V", "reflect({0}, {1})"),
    _one("refract", "V V S", "V", "refract({0}, {1}, {2})"),
    _one("faceforward", "V V V", "V", "faceforward({0}, {1}, {2})"),
    _one("mul", "T T", "T", "", special="mul"),
    _one("transpose", "T", "T", "transpose({0})", special="transpose"),
    _one("determinant", "T", "S", "determinant({0})", special="determinant"),
    # ---- derivatives and fragment control
    _one("ddx", "T", "T", "dFdx({0})", stages=PIXEL_ONLY),
    # The vertex shader flips y so image row 0 is the top row; GL window y then runs down
    # the image like D3D screen y, so dFdy has ddy's sign.
    _one("ddy", "T", "T", "dFdy({0})", stages=PIXEL_ONLY),
    _one("fwidth", "T", "T", "fwidth({0})", stages=PIXEL_ONLY),
    _one("clip", "T", "void", "fx_clip({0})", stages=PIXEL_ONLY),
    # ---- texture shaders
    _one("noise", "V", "S", "", stages=TEXTURE_SHADERS),
]


# ---- textures (D3D9 combined samplers)
#
# Per dimension: the HLSL sampler, its coordinate type, the components of a float4 argument
# that are coordinates, and how a coordinate and a gradient reach GLSL. A 1D texture is a 2D
# texture one texel high (the runtime has no 1D textures): it is read at v = 0.5 with no v
# gradient, which samples and filters exactly as a 1D texture does.
@record(frozen=True, slots=True)
class TextureDimension:
    sampler: str
    coords: str
    swizzle: str
    coord: str  # a GLSL format with one {} for the coordinate
    gradient: str


TEXTURE_DIMENSIONS = {
    "1D": TextureDimension("sampler1D", "float", "x", "vec2({}, 0.5)", "vec2({}, 0.0)"),
    "2D": TextureDimension("sampler2D", "float2", "xy", "{}", "{}"),
    "3D": TextureDimension("sampler3D", "float3", "xyz", "{}", "{}"),
    "CUBE": TextureDimension("samplerCUBE", "float3", "xyz", "{}", "{}"),
}


def _texture_family(dim: str, d: TextureDimension) -> list[Intrinsic]:
    """tex{dim} (implicit lod, or explicit gradients), and its lod, bias, grad and proj forms."""
    name = f"tex{dim}"
    read = d.coord.format("{1}")
    dx, dy = d.gradient.format("{2}"), d.gradient.format("{3}")
    gradients = f"textureGrad({{0}}, {read}, {dx}, {dy})"
    with_gradients = (d.sampler, d.coords, d.coords, d.coords)
    plain = Intrinsic(
        name,
        (
            Overload((d.sampler, d.coords), "float4", f"texture({{0}}, {read})"),
            Overload(with_gradients, "float4", gradients, BOTH_STAGES),
        ),
        f"texture({{0}}, {read})",
        stages=PIXEL_ONLY,
    )
    # The float4 forms use the argument twice (coordinates and w); they call helpers
    # (`glsl.program.texture_helpers`) so the argument is evaluated once.
    float4 = f"{d.sampler} float4"
    return [
        plain,
        Intrinsic(f"{name}grad", (Overload(with_gradients, "float4"),), gradients),
        _one(f"{name}lod", float4, "float4", f"fx_{name}lod({{0}}, {{1}})"),
        _one(f"{name}bias", float4, "float4", f"fx_{name}bias({{0}}, {{1}})", stages=PIXEL_ONLY),
        _one(f"{name}proj", float4, "float4", f"fx_{name}proj({{0}}, {{1}})", stages=PIXEL_ONLY),
    ]


_ENTRIES += [e for dim, d in TEXTURE_DIMENSIONS.items() for e in _texture_family(dim, d)]

INTRINSICS: dict[str, Intrinsic] = {entry.name: entry for entry in _ENTRIES}

# The arguments an intrinsic writes (`out` parameters): they must be l-values.
OUT_ARGUMENTS: dict[str, tuple[int, ...]] = {"sincos": (1, 2), "modf": (1,), "frexp": (1,)}

# Intrinsics fxcompat knows but cannot lower; a call names them in an "unsupported" error.
UNSUPPORTED = frozenset({"abort", "errorf"})
