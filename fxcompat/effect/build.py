"""Building the effect model from a checked module: parameters with evaluated defaults,
sampler states, techniques, passes, shaders and render states.

Defaults are evaluated here as constants (literals, constructors, `{...}` lists, unary minus,
the checker's conversions, simple arithmetic); an initializer that is not constant leaves the
parameter without a default and says so in a warning.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import numpy.typing as npt

from fxcompat import ast
from fxcompat.diagnostics import Code, DiagnosticSink
from fxcompat.effect.model import (
    AnnotationValue,
    EffectModel,
    Parameter,
    Pass,
    RenderState,
    SamplerState,
    ShaderRef,
    Technique,
)
from fxcompat.typecheck import SymbolKind, TypedModule
from fxcompat.types import Array, Matrix, Type, Vector, component_count

_SHADER_STATES = {"vertexshader": "vs", "pixelshader": "ps"}
_PROFILE_STAGE = {"vs": "vs", "ps": "ps"}


class NotConstant(Exception):
    """An initializer that fxcompat cannot evaluate without running a shader."""


def build(typed: TypedModule, sink: DiagnosticSink, name: str = "effect") -> EffectModel:
    """The EffectModel of `typed`; problems go to `sink` (the caller raises on errors)."""
    parameters: dict[str, Parameter] = {}
    samplers: dict[str, SamplerState] = {}
    for decl_name, decl in typed.global_decls.items():
        symbol = typed.globals[decl_name]
        if isinstance(decl.init, ast.SamplerStateBlock):
            samplers[decl_name] = _sampler_state(decl, decl.init)
        if symbol.kind is SymbolKind.GLOBAL:
            parameters[decl_name] = _parameter(typed, decl, symbol.type, sink)
    nodes = [t for t in typed.module.decls if isinstance(t, ast.Technique)]
    techniques = tuple(_technique(typed, t, i, sink) for i, t in enumerate(nodes))
    if not techniques:
        sink.error(Code.UNKNOWN_ENTRY, "the effect declares no technique", typed.module.span)
    return EffectModel(parameters, samplers, techniques, typed, name)


# ---- parameters ------------------------------------------------------------------------------


def _parameter(typed: TypedModule, decl: ast.VarDecl, t: Type, sink: DiagnosticSink) -> Parameter:
    default = None
    if decl.init is not None and not isinstance(decl.init, ast.SamplerStateBlock):
        try:
            default = shape_default(constant_values(decl.init), t)
        except NotConstant as exc:
            sink.warn(
                Code.UNSUPPORTED, f"default of {decl.name!r} is not constant: {exc}", decl.span
            )
    annotations = {a.name: _annotation_value(a.value) for a in decl.annotations}
    return Parameter(decl.name, t, decl.semantic, annotations, default, decl.span)


def constant_values(expr: Any) -> list[float]:
    """The scalar components of a constant expression, in HLSL (row-major) order."""
    if isinstance(expr, ast.Literal):
        return [float(expr.value)]
    if isinstance(expr, ast.Constructor | ast.InitList):
        items = expr.args if isinstance(expr, ast.Constructor) else expr.items
        return [v for item in items for v in constant_values(item)]
    if isinstance(expr, ast.UnaryOp) and expr.op in "-+":
        sign = -1.0 if expr.op == "-" else 1.0
        return [sign * v for v in constant_values(expr.operand)]
    if isinstance(expr, ast.Convert | ast.Cast):
        return constant_values(expr.operand)
    if isinstance(expr, ast.BinaryOp) and expr.op in "+-*/":
        return _constant_binary(expr)
    raise NotConstant(f"{type(expr).__name__} is not a constant expression")


def _constant_binary(expr: ast.BinaryOp) -> list[float]:
    left, right = constant_values(expr.left), constant_values(expr.right)
    if len(left) == 1:
        left = left * len(right)
    if len(right) == 1:
        right = right * len(left)
    return [_apply(expr.op, a, b) for a, b in zip(left, right, strict=False)]


def _apply(op: str, a: float, b: float) -> float:
    if op == "+":
        return a + b
    if op == "-":
        return a - b
    if op == "*":
        return a * b
    # Division by zero in a default follows IEEE arithmetic, as the GPU's would.
    return a / b if b else float("nan") if a == 0 else float("inf") if a > 0 else float("-inf")


def shape_default(values: list[float], t: Type) -> npt.NDArray[np.float64]:
    """Arrange flat component values as the parameter's numpy shape (scalars splat)."""
    count = component_count(t)
    if len(values) == 1 and count > 1:
        values = values * count
    if len(values) < count:
        raise NotConstant(f"needs {count} values, the initializer gives {len(values)}")
    array = np.asarray(values[:count], dtype=np.float64)
    return array.reshape(value_shape(t))


def value_shape(t: Type) -> tuple[int, ...]:
    """numpy shape of a parameter value: () scalar, (n,) vector, (r, c) matrix, arrays prefix."""
    if isinstance(t, Vector):
        return (t.size,)
    if isinstance(t, Matrix):
        return (t.rows, t.cols)
    if isinstance(t, Array):
        return (t.length, *value_shape(t.element))
    return ()


def _annotation_value(expr: Any) -> AnnotationValue:
    if isinstance(expr, ast.StringLiteral):
        return expr.value
    if isinstance(expr, ast.Name):
        return expr.ident
    try:
        values = constant_values(expr)
    except NotConstant:
        return "<expression>"
    return values[0] if len(values) == 1 else tuple(values)


# ---- samplers --------------------------------------------------------------------------------


def _sampler_state(decl: ast.VarDecl, block: ast.SamplerStateBlock) -> SamplerState:
    texture = None
    states: dict[str, str | float] = {}
    for state in block.states:
        if state.name.lower() == "texture":
            texture = _texture_name(state.value)
        else:
            states[_canonical_state(state.name)] = state_value(state.value)
    return SamplerState(decl.name, texture, states, block.span)


def _texture_name(value: Any) -> str | None:
    if isinstance(value, ast.TextureRef):
        return value.name
    if isinstance(value, ast.Name):  # Texture = (Name), MonoGame's other spelling
        return value.ident
    return None


_CANONICAL = {
    n.lower(): n
    for n in (
        "MinFilter MagFilter MipFilter Filter AddressU AddressV AddressW BorderColor "
        "MaxAnisotropy MaxMipLevel MipLodBias MaxLod MinLod"
    ).split()
}


def _canonical_state(name: str) -> str:
    return _CANONICAL.get(name.lower(), name)


def state_value(value: Any) -> str | float:
    """A state's right-hand side as a lower-cased word, a number, or 'a|b' for flag sets."""
    if isinstance(value, ast.Name):
        return value.ident.lower()
    if isinstance(value, ast.Literal):
        return float(value.value) if value.kind != "bool" else str(value.text).lower()
    if isinstance(value, ast.BinaryOp) and value.op == "|":
        return f"{state_value(value.left)}|{state_value(value.right)}"
    if isinstance(value, ast.NullValue):
        return "null"
    if isinstance(value, ast.UnaryOp) and value.op == "-":
        inner = state_value(value.operand)
        return -inner if isinstance(inner, float) else f"-{inner}"
    if isinstance(value, ast.Convert):
        return state_value(value.operand)
    try:
        values = constant_values(value)
    except NotConstant:
        return "<expression>"
    return values[0]


# ---- techniques ------------------------------------------------------------------------------


def _technique(
    typed: TypedModule, node: ast.Technique, index: int, sink: DiagnosticSink
) -> Technique:
    passes = tuple(_pass(typed, p, index, sink) for index, p in enumerate(node.passes))
    annotations = {a.name: _annotation_value(a.value) for a in node.annotations}
    name = node.name or f"Technique{index}"
    return Technique(name, passes, annotations, node.span)


def _pass(typed: TypedModule, node: ast.Pass, index: int, sink: DiagnosticSink) -> Pass:
    shaders: dict[str, ShaderRef | None] = {"vs": None, "ps": None}
    states = []
    for state in node.states:
        stage = _SHADER_STATES.get(state.name.lower())
        if stage is None:
            states.append(RenderState(state.name, _render_value(state.value), state.span))
        elif isinstance(state.value, ast.CompileShader):
            shaders[stage] = _shader(typed, stage, state.value, sink)
    annotations = {a.name: _annotation_value(a.value) for a in node.annotations}
    return Pass(
        node.name or f"P{index}",
        shaders["vs"],
        shaders["ps"],
        tuple(states),
        annotations,
        node.span,
    )


def _render_value(value: Any) -> str | float | bool:
    result = state_value(value)
    if result in ("true", "false"):
        return result == "true"
    return result


def _shader(
    typed: TypedModule, stage: str, node: ast.CompileShader, sink: DiagnosticSink
) -> ShaderRef:
    profile_stage = node.profile[:2].lower()
    if _PROFILE_STAGE.get(profile_stage) != stage:
        sink.error(
            Code.UNKNOWN_ENTRY,
            f"profile {node.profile!r} does not compile a {stage.upper()} shader",
            node.span,
        )
    if typed.function(node.entry) is None:
        sink.error(Code.UNKNOWN_ENTRY, f"entry point {node.entry!r} not found", node.span)
    args = []
    for arg in node.args:
        try:
            values = constant_values(arg)
        except NotConstant:
            sink.error(Code.UNSUPPORTED, "compile-time arguments must be constants", arg.span)
            continue
        args.append(values[0] if len(values) == 1 else tuple(values))
    return ShaderRef(stage, node.profile, node.entry, tuple(args), node.span)
