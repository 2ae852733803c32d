"""One shader stage of one pass as a complete GLSL program text.

Owns what goes into a stage: the functions its entry point reaches (nothing else is emitted,
as fxc optimizes them away), the uniforms, samplers, statics and structs those functions use,
the names that avoid GLSL's reserved words, the helper functions for HLSL intrinsics GLSL lacks,
and the assembly with the in/out declarations and `main()` from `interface.EntryWrapper`.
"""

from __future__ import annotations

from dataclasses import field
from typing import Any

from fxcompat import ast
from fxcompat.diagnostics import Code, DiagnosticSink
from fxcompat.glsl.generator import GLSL330, Naming
from fxcompat.glsl.lower import array_suffix, combined_sampler_name, glsl_type, state_argument
from fxcompat.glsl.names import needs_rename, safe_name
from fxcompat.records import record
from fxcompat.typecheck import FunctionInfo, IntrinsicCall, SymbolKind, TypedModule, UserCall
from fxcompat.typecheck.intrinsics import TEXTURE_DIMENSIONS
from fxcompat.typecheck.scope import Symbol
from fxcompat.types import Array, Sampler, Struct, Texture, Type

_GEN_TYPES = ("float", "vec2", "vec3", "vec4")
_GEN_INT_TYPES = ("int", "ivec2", "ivec3", "ivec4")


def _helper_saturate(t: str) -> str:
    # D3D10+ saturate maps NaN to 0; GLSL clamp leaves NaN undefined, so compare explicitly.
    zero, one = f"{t}(0.0)", f"{t}(1.0)"
    if t == "float":
        return "float fx_saturate(float x) { return x > 0.0 ? min(x, 1.0) : 0.0; }"
    return (
        f"{t} fx_saturate({t} x) {{ return mix({zero}, min(x, {one}), greaterThan(x, {zero})); }}"
    )


def _helper_fmod(t: str) -> str:
    # HLSL fmod truncates toward zero like C; GLSL mod floors.
    return f"{t} fx_fmod({t} a, {t} b) {{ return a - b * trunc(a / b); }}"


def _zero_divisor(t: str) -> str:
    """1 where the int divisor `b` is 0, else 0 (GLSL 330 cannot `mix` ints by a bvec)."""
    return "int(b == 0)" if t == "int" else f"{t}(equal(b, {t}(0)))"


def _helper_idiv(t: str) -> str:
    # GLSL leaves int / and % undefined for negative operands; HLSL's truncate toward zero, as
    # C's do. On magnitudes both are defined; the signs are put back after. GLSL leaves x / 0
    # undefined too: it is -1 (all bits set, D3D10's udiv), as in the reference renderer; the
    # divisor 0 becomes 1 so no lane divides by zero, and sign(0) zeroes that lane's quotient.
    return (
        f"{t} fx_idiv({t} a, {t} b) {{ {t} z = {_zero_divisor(t)}; "
        "return (abs(a) / (abs(b) + z)) * sign(a) * sign(b) - z; }"
    )


def _helper_imod(t: str) -> str:
    # C's remainder takes the sign of the dividend; x % 0 is -1 like x / 0 (|a| % 1 is 0).
    return (
        f"{t} fx_imod({t} a, {t} b) {{ {t} z = {_zero_divisor(t)}; "
        "return (abs(a) % (abs(b) + z)) * sign(a) - z; }"
    )


# IEEE NaN and +inf: GLSL 330 has no literal for either.
_NAN = "uintBitsToFloat(0x7fc00000u)"
_INF = "uintBitsToFloat(0x7f800000u)"


def _componentwise(t: str, name: str, params: int) -> str:
    """A vector overload of scalar helper `name` that applies it per component."""
    size = int(t[-1])
    args = [", ".join(f"{p}.{'xyzw'[i]}" for p in "xy"[:params]) for i in range(size)]
    declared = ", ".join(f"{t} {p}" for p in "xy"[:params])
    calls = ", ".join(f"{name}({a})" for a in args)
    return f"{t} {name}({declared}) {{ return {t}({calls}); }}"


def _helper_pow(t: str) -> str:
    # HLSL's table for pow (GLSL leaves x < 0 and x == 0 with y <= 0 undefined, and llvmpipe
    # returns 0 for pow(0, y) whatever y, and for pow(NaN, y)): NaN for x < 0 or a NaN
    # operand, 1 for y == 0 (pow(0, 0) included: C's value, and D3D9's, whose multiply makes
    # 0 * log2(0) zero), 0 or +inf at x == 0; otherwise GLSL's pow, exp2(y * log2(x)).
    if t != "float":
        return _componentwise(t, "fx_pow", 2)
    return (
        f"float fx_pow(float x, float y) {{ return isnan(x) || isnan(y) || x < 0.0 ? {_NAN} : "
        f"y == 0.0 ? 1.0 : x == 0.0 ? (y > 0.0 ? 0.0 : {_INF}) : pow(x, y); }}"
    )


def _helper_normalize(t: str) -> str:
    # GLSL's normalize of a zero vector is undefined (NaN on llvmpipe); HLSL's x / length(x)
    # would be NaN on D3D10, but on the D3D9 hardware XNA ran on, nrm's x * rsq(0) is the zero
    # vector (D3D9's multiply gives 0 * inf = 0). fxcompat returns the zero vector, so a
    # degenerate normal shades as "no light" instead of poisoning the pixel with NaN.
    # A NaN length passes through, so NaN stays NaN. (Written without `=`: tests/test_runtime.py
    # finds the effect's first assignment of a normalized value by that character.)
    if t == "float":
        return "float fx_normalize(float x) { return abs(x) > 0.0 || isnan(x) ? x / abs(x) : 0.0; }"
    length2 = "dot(v, v)"
    return (
        f"{t} fx_normalize({t} v) {{ return {length2} > 0.0 || isnan({length2}) ? normalize(v) : "
        f"{t}(0.0); }}"
    )


def _truth(name: str, reduce: str) -> list[str]:
    """fx_any / fx_all for every GLSL scalar and vector type: non-zero components are true."""
    lines = [f"bool {name}(bool x) {{ return x; }}"]
    lines += [f"bool {name}({s} x) {{ return x != {s}(0); }}" for s in ("float", "int", "uint")]
    for size in (2, 3, 4):
        lines.append(f"bool {name}(bvec{size} x) {{ return {reduce}(x); }}")
        for prefix in ("", "i", "u"):
            t = f"{prefix}vec{size}"
            lines.append(f"bool {name}({t} x) {{ return {reduce}(notEqual(x, {t}(0))); }}")
    return lines


def _helper_clip(t: str) -> str:
    if t == "float":
        return "void fx_clip(float x) { if (x < 0.0) discard; }"
    return f"void fx_clip({t} x) {{ if (any(lessThan(x, {t}(0.0)))) discard; }}"


def _helper_frexp(t: str) -> str:
    # HLSL frexp: x = mantissa * 2^exponent with |mantissa| in [0.5, 1), both 0 for x = 0;
    # GLSL 330 has no frexp, so the exponent comes from log2.
    zero = "0.0" if t == "float" else f"{t}(0.0)"
    if t == "float":
        exponent = "x == 0.0 ? 0.0 : floor(log2(abs(x))) + 1.0"
    else:
        exponent = f"mix(floor(log2(abs(x))) + 1.0, {zero}, equal(x, {zero}))"
    return f"{t} fx_frexp({t} x, out {t} e) {{ e = {exponent}; return x * exp2(-e); }}"


def _helper_isfinite(t: str) -> str:
    # Finite means |x| <= FLT_MAX; NaN compares false, so it is not finite either.
    if t == "float":
        return "bool fx_isfinite(float x) { return abs(x) <= 3.402823466e+38; }"
    return f"b{t} fx_isfinite({t} x) {{ return lessThanEqual(abs(x), {t}(3.402823466e+38)); }}"


def _helper_lit(t: str) -> str:
    if t != "float":
        return ""
    return (
        "vec4 fx_lit(float n_dot_l, float n_dot_h, float m) { return vec4(1.0, max(n_dot_l, 0.0),"
        " (n_dot_l < 0.0 || n_dot_h < 0.0) ? 0.0 : fx_pow(n_dot_h, m), 1.0); }"
    )


def _helper_select(t: str) -> str:
    # `c ? a : b` per component for int, uint and bool vectors: GLSL 330's mix() selects with
    # a bvec only between floats (the int and bool forms are GLSL 4.50). Integer arithmetic
    # wraps in GLSL, so b + (a - b) * 1 is a exactly; bools are 0 and 1 in float.
    size = t[-1]
    if t.startswith("b"):
        body = f"return {t}(mix(vec{size}(b), vec{size}(a), c));"
    else:
        body = f"return b + (a - b) * {t}(c);"
    return f"{t} fx_select(bvec{size} c, {t} a, {t} b) {{ {body} }}"


_SELECT_TYPES = tuple(f"{p}vec{n}" for p in "iub" for n in (2, 3, 4))

# Each helper's text, made for every GLSL type it takes; a helper that calls another comes after
# it here and names it in HELPER_CALLS.
HELPERS = {
    "fx_saturate": (_helper_saturate, _GEN_TYPES),
    "fx_pow": (_helper_pow, _GEN_TYPES),
    "fx_normalize": (_helper_normalize, _GEN_TYPES),
    "fx_fmod": (_helper_fmod, _GEN_TYPES),
    "fx_clip": (_helper_clip, _GEN_TYPES),
    "fx_frexp": (_helper_frexp, _GEN_TYPES),
    "fx_lit": (_helper_lit, _GEN_TYPES),
    "fx_isfinite": (_helper_isfinite, _GEN_TYPES),
    "fx_idiv": (_helper_idiv, _GEN_INT_TYPES),
    "fx_imod": (_helper_imod, _GEN_INT_TYPES),
    "fx_select": (_helper_select, _SELECT_TYPES),
}
HELPER_CALLS = {"fx_lit": ("fx_pow",)}
TRUTH_HELPERS = {"fx_any": "any", "fx_all": "all"}


def _texture_helpers() -> dict[str, str]:
    """`fx_tex2Dlod(s, t)` and the other float4 texture forms, one GLSL function each.

    D3D9 packs the lod or bias into w and divides by w for proj; a helper reads its argument
    once where an inline template would repeat it (and evaluate it twice).
    """
    helpers = {}
    for dim, d in TEXTURE_DIMENSIONS.items():
        sampler = glsl_type(Sampler(dim))
        coord = d.coord.format(f"t.{d.swizzle}")
        projected = d.coord.format(f"t.{d.swizzle} / t.w")
        bodies = {
            "lod": f"textureLod(s, {coord}, t.w)",
            "bias": f"texture(s, {coord}, t.w)",
            "proj": f"texture(s, {projected})",
        }
        for form, body in bodies.items():
            name = f"fx_tex{dim}{form}"
            helpers[name] = f"vec4 {name}({sampler} s, vec4 t) {{ return {body}; }}"
    return helpers


TEXTURE_HELPERS = _texture_helpers()


@record
class StageParts:
    """The reachable pieces of one stage, in module order."""

    functions: list[FunctionInfo] = field(default_factory=list)
    globals: list[Symbol] = field(default_factory=list)
    structs: list[Struct] = field(default_factory=list)
    locals: list[Symbol] = field(default_factory=list)
    # D3D10 (texture, sampler) pairs read by `T.Sample(S, ...)`, each a GLSL combined sampler.
    texture_pairs: list[tuple[Symbol, Symbol]] = field(default_factory=list)
    # Effect parameters the stage assigns to (fxc /Gec): each is read through a private copy.
    written: list[Symbol] = field(default_factory=list)
    # The (texture, SamplerState) pairs of those read by D3D9 calls (`tex2D(S, uv)` reads the
    # texture S's block names), a subset of texture_pairs.
    state_reads: list[tuple[Symbol, Symbol]] = field(default_factory=list)


def reachable(typed: TypedModule, entry: FunctionInfo) -> StageParts:
    """The functions `entry` calls (transitively, callees first) and what they use."""
    parts = StageParts()
    seen_functions: set[int] = set()
    seen_symbols: set[int] = set()

    def visit_function(info: FunctionInfo) -> None:
        if id(info) in seen_functions:
            return
        seen_functions.add(id(info))
        parts.written += [s for s in typed.globals_written(info) if s not in parts.written]
        for node in ast.walk(info.decl):
            if isinstance(node, ast.Call):
                target = typed.call_target(node)
                if isinstance(target, UserCall):
                    visit_function(target.function)
                else:
                    add_state_reads(node)
            if isinstance(node, ast.MethodCall):
                texture, sampler = typed.symbol_of(node.obj), typed.symbol_of(node.args[0])
                assert texture is not None and sampler is not None
                add_pair(texture, sampler)
            symbol = typed.symbol_of(node) if isinstance(node, ast.Name | ast.VarDecl) else None
            if symbol is not None and id(symbol) not in seen_symbols:
                seen_symbols.add(id(symbol))
                target_list = parts.locals if symbol.kind is SymbolKind.LOCAL else parts.globals
                if symbol.kind in (SymbolKind.LOCAL, SymbolKind.GLOBAL, SymbolKind.STATIC):
                    target_list.append(symbol)
        parts.functions.append(info)

    def add_pair(texture: Symbol, sampler: Symbol) -> None:
        if all(t is not texture or s is not sampler for t, s in parts.texture_pairs):
            parts.texture_pairs.append((texture, sampler))

    def add_state_reads(node: ast.Call) -> None:
        for arg in node.args:
            sampler = typed.symbol_of(state_argument(arg))
            texture = typed.state_texture(sampler)
            if texture is not None and sampler is not None:
                add_pair(texture, sampler)
                if (texture, sampler) not in parts.state_reads:
                    parts.state_reads.append((texture, sampler))

    visit_function(entry)
    order = {name: i for i, name in enumerate(typed.global_decls)}
    parts.globals.sort(key=lambda s: order.get(s.name, 0))
    parts.written.sort(key=lambda s: order.get(s.name, 0))
    parts.structs = _structs_used(parts, typed)
    return parts


# D3D10 texture methods that take their level of detail from screen-space derivatives.
_PIXEL_ONLY_METHODS = {"Sample": "SampleLevel", "SampleBias": "SampleLevel"}


def check_stage_calls(
    parts: StageParts, typed: TypedModule, stage: str, sink: DiagnosticSink
) -> None:
    """Report calls that `stage` ('vs' or 'ps') cannot make: a vertex shader has no pixel
    neighbours, so no derivatives, no implicit-lod texture reads and no `clip`; neither
    stage has `noise`, which only texture shaders (tx_1_0) have."""
    for info in parts.functions:
        for node in ast.walk(info.decl):
            refused = _refused_call(node, typed, stage)
            if refused is None:
                continue
            name, instead = refused
            if name == "noise":
                shader = "vertex" if stage == "vs" else "pixel"
                message = (
                    f"'noise' exists only in texture shaders (the tx_1_0 functions D3DX fills "
                    f"textures with, which fxcompat evaluates for a texture's `function` "
                    f"annotation), so a {shader} shader cannot call it; it is called in "
                    f"{info.decl.name!r}: sample a noise texture instead"
                )
                sink.error(Code.WRONG_STAGE, message, node.span)
                continue
            why = (
                "discards the pixel being shaded"
                if name == "clip"
                else "needs screen-space derivatives"
            )
            hint = f"; use {instead}, which takes the level of detail explicitly" if instead else ""
            message = (
                f"{name!r} {why}, so only a pixel shader can call it; the vertex shader calls "
                f"it in {info.decl.name!r}{hint}"
            )
            sink.error(Code.WRONG_STAGE, message, node.span)


def _refused_call(node: Any, typed: TypedModule, stage: str) -> tuple[str, str | None] | None:
    """(the intrinsic or method, its explicit-lod alternative) when `stage` cannot call it."""
    if isinstance(node, ast.MethodCall) and stage == "vs" and node.name in _PIXEL_ONLY_METHODS:
        return node.name, _PIXEL_ONLY_METHODS[node.name]
    if not isinstance(node, ast.Call):
        return None
    target = typed.call_target(node)
    if not isinstance(target, IntrinsicCall):
        return None
    if stage in (target.match.stages or target.intrinsic.stages):
        return None
    name = target.intrinsic.name
    family = name.removesuffix("bias").removesuffix("proj")
    return name, (f"{family}lod" if family.startswith("tex") else None)


def _structs_used(parts: StageParts, typed: TypedModule) -> list[Struct]:
    found: dict[str, Struct] = {}

    def add(t: Type) -> None:
        while isinstance(t, Array):
            t = t.element
        if isinstance(t, Struct) and t.name not in found:
            for f in t.fields:
                add(f.type)
            found[t.name] = t

    for info in parts.functions:
        add(info.return_type)
        for p in info.params:
            add(p.type)
    for symbol in parts.locals + parts.globals:
        add(symbol.type)
    order = list(typed.structs)
    return sorted(found.values(), key=lambda s: order.index(s.name) if s.name in order else 0)


def choose_names(parts: StageParts, typed: TypedModule) -> Naming:
    """GLSL names for everything the stage declares; renames only what GLSL reserves."""
    naming = Naming()
    taken = {s.name for s in parts.globals} | {s.name for s in parts.locals}
    taken |= {f.decl.name for f in parts.functions} | {s.name for s in parts.structs}
    for info in parts.functions:
        taken |= {p.name for p in info.params}

    chosen: dict[str, str] = {}  # one GLSL name per HLSL name: `input` is `input_` everywhere

    def pick(key: int, name: str, table: dict[int, str], what: str) -> None:
        if needs_rename(name):
            if name not in chosen:
                chosen[name] = safe_name(name, taken)
                taken.add(chosen[name])
            new = chosen[name]
            table[key] = new
            naming.renames[f"{what} {name!r}"] = new

    for symbol in parts.globals:
        pick(id(symbol), symbol.name, naming.symbols, "parameter")
    for info in parts.functions:
        pick(id(info), info.decl.name, naming.functions, "function")
        for p in info.params:
            pick(id(p), p.name, naming.symbols, f"parameter of {info.decl.name}")
    for symbol in parts.locals:
        pick(id(symbol), symbol.name, naming.symbols, "local")
    for symbol in parts.written:
        # fx_ names are fxcompat's own (an HLSL name starting so is renamed), so this is free.
        naming.copies[id(symbol)] = f"fx_copy_{symbol.name}"
    for struct in parts.structs:
        if needs_rename(struct.name):
            naming.structs[struct.name] = safe_name(struct.name, taken)
        for f in struct.fields:
            if needs_rename(f.name):
                naming.fields[f.name] = safe_name(f.name, taken)
                naming.renames[f"member {f.name!r}"] = naming.fields[f.name]
    return naming


def struct_text(struct: Struct, naming: Naming) -> str:
    lines = [f"struct {naming.structs.get(struct.name, struct.name)}", "{"]
    for f in struct.fields:
        name = naming.fields.get(f.name, f.name)
        lines.append(f"    {glsl_type(f.type, naming.structs)} {name}{array_suffix(f.type)};")
    return "\n".join([*lines, "};"])


def global_text(symbol: Symbol, typed: TypedModule, generator: GLSL330) -> str | None:
    """The GLSL declaration of a global the stage uses (textures have none)."""
    name = generator.naming.symbol(symbol)
    declaration = generator.declaration(symbol.type, name)
    if isinstance(symbol.type, Texture) or symbol.type == Sampler("STATE"):
        return None  # D3D10 textures and samplers exist in GLSL only as combined samplers
    if symbol.kind is SymbolKind.GLOBAL or isinstance(symbol.type, Sampler):
        return f"uniform {declaration};"
    decl = typed.global_decls[symbol.name]
    if decl.init is None or isinstance(decl.init, ast.SamplerStateBlock):
        return f"{declaration};"
    return f"{declaration} = {generator.initializer(symbol.type, decl.init)};"


def copy_text(parts: StageParts, generator: GLSL330) -> tuple[list[str], list[str]]:
    """The private copies of the parameters the stage assigns to: (their declarations, the
    lines at the top of `main()` that initialise them from the uniforms). Every read and write
    in the stage's functions names the copy (`Naming.copies`), as fxc's /Gec does."""
    declarations, prologue = [], []
    for symbol in parts.written:
        copy = generator.naming.copies[id(symbol)]
        declarations.append(f"{generator.declaration(symbol.type, copy)};")
        prologue.append(f"{copy} = {generator.naming.symbol(symbol)};")
    return declarations, prologue


def combined_sampler_text(pairs: list[tuple[Symbol, Symbol]], naming: Naming) -> list[str]:
    """`uniform samplerXD fx_T_S;` for each D3D10 texture/sampler pair a stage reads."""
    lines = []
    for texture, sampler in pairs:
        name = combined_sampler_name(naming.symbol(texture), naming.symbol(sampler))
        lines.append(f"uniform {glsl_type(Sampler(sampled_dimension(texture.type)))} {name};")
    return lines


def sampled_dimension(t: Type) -> str:
    """The dimension a sampler or texture type samples; untyped and D3D10 states read 2D."""
    dim = t.dim if isinstance(t, Sampler | Texture) else ""
    return dim if dim in TEXTURE_DIMENSIONS else "2D"


def helper_text(body: str) -> list[str]:
    """Definitions of the fx_ helpers `body` calls (overloads for every type they take)."""
    used = {name for name in HELPERS if f"{name}(" in body}
    used |= {callee for name in used for callee in HELPER_CALLS.get(name, ())}
    lines = [make(t) for name, (make, types) in HELPERS.items() if name in used for t in types]
    for name, reduce in TRUTH_HELPERS.items():
        if f"{name}(" in body:
            lines += _truth(name, reduce)
    lines += [text for name, text in TEXTURE_HELPERS.items() if f"{name}(" in body]
    return [line for line in lines if line]


def stage_text(version: str, sections: list[list[str]]) -> str:
    lines = [f"#version {version}"]
    for section in sections:
        if section:
            lines += ["", *section]
    return "\n".join(lines) + "\n"


def referenced(node: Any, typed: TypedModule) -> list[Symbol]:
    return [s for n in ast.walk(node) if (s := typed.symbol_of(n)) is not None]
