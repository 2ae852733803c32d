"""Constants of the effect model: parameter defaults, annotation values, compile arguments.

HLSL flattens initializers: `{float4(1, 2, 3, 4), 5}` and `{1, 2, 3, 4, 5}` fill a declared
type alike, component by component in row-major order, through structs and arrays. So an
expression folds (`fxcompat.constfold`) to one flat vector and `shape_value` deals its
components out to the declared type, converting each to its field's scalar kind as HLSL does
(int truncates toward zero, bool is "not zero"). Names an initializer may read are the constant
or static globals declared before it; an expression that does not fold raises `NotConstant`,
which the builder reports.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from fxcompat import ast
from fxcompat import constvalue as cv
from fxcompat.constfold import Env, Floats, NotConstant, Values, constant_array, constant_value
from fxcompat.constfold import value_shape as value_shape
from fxcompat.constvalue import FLOAT, Value
from fxcompat.effect.model import AnnotationValue, CompileArgument, DefaultValue, Number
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
)

# ---- shaping to a declared type ------------------------------------------------------------


def convert_kind(values: Floats, kind: Kind) -> Floats:
    """Components converted to a scalar kind: ints truncate toward zero, bools are != 0."""
    if kind in (Kind.INT, Kind.UINT):
        return Value([cv.trunc(x) for x in values.items], FLOAT, values.shape)
    if kind is Kind.BOOL:
        return Value([float(x != 0) for x in values.items], FLOAT, values.shape)
    return values


def shape_value(values: Floats, t: Type) -> DefaultValue:
    """Deal flat component values out to type `t` (a single value splats to every component).

    >>> shape_value(Value((1.0, 2.0, 3.0, 4.0), FLOAT), Matrix(Kind.FLOAT, 2, 2)).tolist()
    [[1.0, 2.0], [3.0, 4.0]]
    """
    count = component_count(t)
    if count == 0:
        raise NotConstant(f"a {t} has no numeric value")
    if values.size == 1 and count > 1:
        values = Value(values.items * count, values.kind)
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
    chunk = Value(values.items[offset : offset + count], values.kind)
    kind = kind_of(t)
    if kind is not None:
        chunk = convert_kind(chunk, kind)
    return chunk.promoted(FLOAT).reshape(value_shape(t)), offset + count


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
    values = shape_value(constant_array(expr), t)
    assert isinstance(values, Value)  # a scalar, vector or matrix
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


def compile_argument(expr: Any, text: str, t: Type | None, env: Env) -> CompileArgument:
    """A constant `compile vs_2_0 VS(3, true, Kernel)` argument, written as `text`, for an
    entry parameter of type `t` (None when the entry has no such parameter): its value shaped
    to `t`, and the value as written."""
    values = constant_value(expr, env)
    shaped = shape_value(values.promoted(FLOAT), t) if t is not None else None
    named = expr.ident if isinstance(expr, ast.Name) else None
    return CompileArgument(text, shaped, written_value(values, expr, env), constant=named)


def written_value(values: Values, expr: Any, env: Env) -> Any:
    """A constant as plain data in the kinds it was written in: `2` an int, `true` a bool,
    `float2(1, 0)` a list of floats, a named array its nested lists."""
    plain = list(values.items)  # Python bools, ints or floats, by the kind
    if isinstance(expr, ast.Name) and expr.ident in env:
        shape = env[expr.ident].shape
        if len(shape) > 1:
            return Value(plain, values.kind, shape).tolist()
    return plain[0] if len(plain) == 1 else plain
