"""Constant evaluation: parameter defaults, annotation values, compile-time arguments.

HLSL flattens initializers: `{float4(1, 2, 3, 4), 5}` and `{1, 2, 3, 4, 5}` fill a declared
type alike, component by component in row-major order, through structs and arrays. So an
expression evaluates to one flat float64 vector (`constant_array`) and `shape_value` deals its
components out to the declared type, converting each to its field's scalar kind as HLSL does
(int truncates toward zero, bool is "not zero"). What evaluates: literals, constructors, `{}`
lists, unary and binary operators, casts, swizzles, `?:`, the math intrinsics a default
plausibly calls (`normalize(float3(1, 1, 1))`, `radians(45)`), and other constant or static
globals declared before. Anything else raises `NotConstant`, which the builder reports.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any

import numpy as np
import numpy.typing as npt

from fxcompat import ast
from fxcompat.effect.model import AnnotationValue, DefaultValue, Number
from fxcompat.types import (
    STRING,
    Array,
    Kind,
    Matrix,
    Scalar,
    Struct,
    Type,
    Vector,
    component_count,
    kind_of,
    parse_builtin,
)

Floats = npt.NDArray[np.float64]
# Constant globals already evaluated, by name, as flat component vectors.
Env = Mapping[str, Floats]


class NotConstant(Exception):
    """An expression fxcompat cannot evaluate without running a shader."""


def constant_array(expr: Any, env: Env | None = None) -> Floats:
    """The scalar components of a constant expression, flat, in HLSL (row-major) order.

    >>> constant_array(ast.UnaryOp("-", ast.Literal(2, "int", "2"))).tolist()
    [-2.0]
    """
    with np.errstate(all="ignore"):  # IEEE results (inf, nan) as the GPU would give them
        return _evaluate(expr, env or {})


def _evaluate(expr: Any, env: Env) -> Floats:
    evaluate = _EVALUATORS.get(type(expr))
    if evaluate is None:
        raise NotConstant(f"{_describe(expr)} is not a constant expression")
    return evaluate(expr, env)


def _describe(expr: Any) -> str:
    if isinstance(expr, ast.Name):
        return f"{expr.ident!r}"
    if isinstance(expr, ast.Call):
        return f"a call of {expr.callee!r}"
    return f"a {type(expr).__name__}"


def _literal(expr: ast.Literal, env: Env) -> Floats:
    return np.array([float(expr.value)], dtype=np.float64)


def _name(expr: ast.Name, env: Env) -> Floats:
    if expr.ident in env:
        return env[expr.ident]
    raise NotConstant(f"{expr.ident!r} is not a constant")


def _items(expr: ast.Constructor | ast.InitList, env: Env) -> Floats:
    items = expr.args if isinstance(expr, ast.Constructor) else expr.items
    parts = [_evaluate(item, env) for item in items]
    return np.concatenate(parts) if parts else np.zeros(0)


def _unary(expr: ast.UnaryOp, env: Env) -> Floats:
    value = _evaluate(expr.operand, env)
    if expr.op == "-":
        return np.negative(value)
    if expr.op == "+":
        return value
    if expr.op == "!":
        return np.asarray(value == 0, dtype=np.float64)
    raise NotConstant(f"operator {expr.op!r} in a constant")


def _pair(left: Floats, right: Floats) -> tuple[Floats, Floats]:
    # A scalar splats; two vectors of different sizes truncate to the shorter, as HLSL does.
    if left.size == 1 or right.size == 1:
        return np.broadcast_arrays(left, right)  # type: ignore[return-value]
    size = min(left.size, right.size)
    return left[:size], right[:size]


def _as_int(value: Floats) -> npt.NDArray[np.int64]:
    return np.trunc(value).astype(np.int64)


_BINARY: dict[str, Callable[[Floats, Floats], Any]] = {
    "+": np.add,
    "-": np.subtract,
    "*": np.multiply,
    "/": np.divide,
    "%": np.fmod,  # C's remainder (sign of the dividend), as HLSL's %
    "<": np.less,
    ">": np.greater,
    "<=": np.less_equal,
    ">=": np.greater_equal,
    "==": np.equal,
    "!=": np.not_equal,
    "&&": lambda a, b: (a != 0) & (b != 0),
    "||": lambda a, b: (a != 0) | (b != 0),
    "|": lambda a, b: _as_int(a) | _as_int(b),
    "&": lambda a, b: _as_int(a) & _as_int(b),
    "^": lambda a, b: _as_int(a) ^ _as_int(b),
    "<<": lambda a, b: _as_int(a) << _as_int(b),
    ">>": lambda a, b: _as_int(a) >> _as_int(b),
}


def _binary(expr: ast.BinaryOp, env: Env) -> Floats:
    apply = _BINARY.get(expr.op)
    if apply is None:
        raise NotConstant(f"operator {expr.op!r} in a constant")
    left, right = _pair(_evaluate(expr.left, env), _evaluate(expr.right, env))
    return np.asarray(apply(left, right), dtype=np.float64)


def _conditional(expr: ast.Conditional, env: Env) -> Floats:
    cond = _evaluate(expr.cond, env)
    then, otherwise = _pair(_evaluate(expr.then, env), _evaluate(expr.otherwise, env))
    return np.where(cond != 0, then, otherwise)


def _convert(expr: ast.Convert, env: Env) -> Floats:
    return _evaluate(expr.operand, env)


def _cast(expr: ast.Cast, env: Env) -> Floats:
    value = _evaluate(expr.operand, env)
    target = parse_builtin(expr.type.name, expr.type.params)
    kind = kind_of(target) if target is not None else None
    return value if kind is None else convert_kind(value, kind)


_SWIZZLE = ("xyzw", "rgba")


def _member(expr: ast.Member, env: Env) -> Floats:
    value = _evaluate(expr.obj, env)
    for letters in _SWIZZLE:
        if all(c in letters[: value.size] for c in expr.name):
            return value[[letters.index(c) for c in expr.name]]
    raise NotConstant(f"member {expr.name!r} of a constant")


def _saturate(x: Floats) -> Floats:
    # saturate(NaN) is 0, as on D3D10-class hardware.
    return np.where(np.isnan(x), 0.0, np.clip(x, 0.0, 1.0))


_UNARY_CALLS: dict[str, Callable[[Floats], Any]] = {
    "abs": np.abs,
    "sqrt": np.sqrt,
    "rsqrt": lambda x: 1.0 / np.sqrt(x),
    "sin": np.sin,
    "cos": np.cos,
    "tan": np.tan,
    "asin": np.arcsin,
    "acos": np.arccos,
    "atan": np.arctan,
    "sinh": np.sinh,
    "cosh": np.cosh,
    "tanh": np.tanh,
    "exp": np.exp,
    "exp2": np.exp2,
    "log": np.log,
    "log2": np.log2,
    "log10": np.log10,
    "floor": np.floor,
    "ceil": np.ceil,
    "trunc": np.trunc,
    "round": np.rint,
    "frac": lambda x: x - np.floor(x),
    "sign": np.sign,
    "radians": np.radians,
    "degrees": np.degrees,
    "saturate": _saturate,
    "normalize": lambda x: x / np.sqrt(np.sum(x * x)),
    "length": lambda x: np.array([np.sqrt(np.sum(x * x))]),
}
_BINARY_CALLS: dict[str, Callable[[Floats, Floats], Any]] = {
    "min": np.minimum,
    "max": np.maximum,
    "pow": np.power,
    "atan2": np.arctan2,
    "fmod": np.fmod,
    "step": lambda edge, x: (x >= edge).astype(np.float64),
    "dot": lambda a, b: np.array([np.sum(a * b)]),
    "distance": lambda a, b: np.array([np.sqrt(np.sum((a - b) ** 2))]),
}


def _call(expr: ast.Call, env: Env) -> Floats:
    args = [_evaluate(a, env) for a in expr.args]
    name = expr.callee
    if name in _UNARY_CALLS and len(args) == 1:
        return np.asarray(_UNARY_CALLS[name](args[0]), dtype=np.float64)
    if name in _BINARY_CALLS and len(args) == 2:
        return np.asarray(_BINARY_CALLS[name](*_pair(*args)), dtype=np.float64)
    if name == "cross" and len(args) == 2 and args[0].size == args[1].size == 3:
        return np.cross(args[0], args[1])
    if name in ("lerp", "clamp") and len(args) == 3:
        a, b = _pair(args[0], args[1])
        c = np.broadcast_to(args[2], a.shape) if args[2].size == 1 else args[2][: a.size]
        return a + c * (b - a) if name == "lerp" else np.minimum(np.maximum(a, b), c)
    raise NotConstant(f"a call of {name!r} is not a constant expression")


_EVALUATORS: dict[type, Callable[[Any, Env], Floats]] = {
    ast.Literal: _literal,
    ast.Name: _name,
    ast.Constructor: _items,
    ast.InitList: _items,
    ast.UnaryOp: _unary,
    ast.BinaryOp: _binary,
    ast.Conditional: _conditional,
    ast.Convert: _convert,
    ast.Cast: _cast,
    ast.Member: _member,
    ast.Call: _call,
}


# ---- shaping to a declared type ------------------------------------------------------------


def convert_kind(values: Floats, kind: Kind) -> Floats:
    """Components converted to a scalar kind: ints truncate toward zero, bools are != 0."""
    if kind in (Kind.INT, Kind.UINT):
        return np.asarray(np.trunc(values), dtype=np.float64)
    if kind is Kind.BOOL:
        return np.asarray(values != 0, dtype=np.float64)
    return values


def value_shape(t: Type) -> tuple[int, ...]:
    """numpy shape of a parameter value: () scalar, (n,) vector, (r, c) matrix, arrays prefix."""
    if isinstance(t, Vector):
        return (t.size,)
    if isinstance(t, Matrix):
        return (t.rows, t.cols)
    if isinstance(t, Array):
        return (t.length, *value_shape(t.element))
    return ()


def shape_value(values: Floats, t: Type) -> DefaultValue:
    """Deal flat component values out to type `t` (a single value splats to every component).

    >>> shape_value(np.array([1.0, 2.0, 3.0, 4.0]), Matrix(Kind.FLOAT, 2, 2)).tolist()
    [[1.0, 2.0], [3.0, 4.0]]
    """
    count = component_count(t)
    if count == 0:
        raise NotConstant(f"a {t} has no numeric value")
    if values.size == 1 and count > 1:
        values = np.full(count, values[0])
    if values.size < count:
        raise NotConstant(f"a {t} needs {count} values, the initializer gives {values.size}")
    return _deal(values, 0, t)[0]


def _holds_struct(t: Type) -> bool:
    return isinstance(t, Struct) or (isinstance(t, Array) and _holds_struct(t.element))


def _deal(values: Floats, offset: int, t: Type) -> tuple[DefaultValue, int]:
    if isinstance(t, Struct):
        fields: dict[str, DefaultValue] = {}
        for f in t.fields:
            fields[f.name], offset = _deal(values, offset, f.type)
        return fields, offset
    if isinstance(t, Array) and _holds_struct(t.element):
        items: list[DefaultValue] = []
        for _ in range(t.length):
            item, offset = _deal(values, offset, t.element)
            items.append(item)
        return tuple(items), offset
    count = component_count(t)
    chunk = values[offset : offset + count]
    kind = kind_of(t)
    if kind is not None:
        chunk = convert_kind(chunk, kind)
    return chunk.reshape(value_shape(t)).astype(np.float64), offset + count


# ---- annotations and compile arguments -----------------------------------------------------


def annotation_value(t: Type | None, expr: Any) -> AnnotationValue:
    """An annotation's value in its declared type (str, bool/int/float, tuples of them)."""
    if t == STRING:
        if isinstance(expr, ast.StringLiteral):
            return expr.value
        raise NotConstant("a string annotation needs a string literal")
    if not isinstance(t, Scalar | Vector | Matrix):
        raise NotConstant(f"annotations of type {t or 'unknown'} are not supported")
    if isinstance(expr, ast.StringLiteral):
        raise NotConstant(f"a {t} annotation cannot hold a string")
    values = np.asarray(shape_value(constant_array(expr), t))
    python = _PYTHON_SCALAR[t.kind]
    if isinstance(t, Scalar):
        return python(values.item())
    if isinstance(t, Vector):
        return tuple(python(v) for v in values.tolist())
    return tuple(tuple(python(v) for v in row) for row in values.tolist())


def _to_bool(v: float) -> Number:
    return bool(v)


def _to_int(v: float) -> Number:
    return int(v)


def _to_float(v: float) -> Number:
    return float(v)


_PYTHON_SCALAR: dict[Kind, Callable[[float], Number]] = {
    Kind.BOOL: _to_bool,
    Kind.INT: _to_int,
    Kind.UINT: _to_int,
    Kind.HALF: _to_float,
    Kind.FLOAT: _to_float,
    Kind.DOUBLE: _to_float,
}


def compile_argument(expr: Any) -> float | tuple[float, ...]:
    """A `compile vs_2_0 VS(3, float2(1, 0))` argument: a float, or a tuple for a vector."""
    values = constant_array(expr).tolist()
    return values[0] if len(values) == 1 else tuple(values)
