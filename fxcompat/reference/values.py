"""Shader values as numpy arrays over lanes, and HLSL's conversions between them.

This module owns the reference evaluator's data layout. A numeric value of HLSL type `t` is an
array of shape `(n, *shape_of(t))`: axis 0 runs over the lanes (vertices or fragments) and is
either the full lane count or 1, for a value every lane shares (a uniform, a literal), which
numpy broadcasts. A scalar is `(n,)`, a `floatN` is `(n, N)`, a `floatRxC` is `(n, R, C)` held
as HLSL rows (`M[i]` is row i), and an array of numeric elements adds an axis after the lanes,
`(n, L, ...)`. A struct is a dict of its fields' values; an array of structs is a list of
element values. Samplers and textures are `ObjectRef`s naming the effect parameter.

Kinds map to dtypes: bool to `bool`, int to `int32`, uint to `uint32` (wrapping like the GPU),
and half, float and double all to the evaluator's float dtype (float64 by default, float32 on
request), as the GLSL path maps them all to `float`.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any, TypeAlias

import numpy as np
import numpy.typing as npt

from fxcompat.diagnostics import Code, FxError
from fxcompat.records import record
from fxcompat.source import Span
from fxcompat.types import (
    Array,
    Kind,
    Matrix,
    Sampler,
    Scalar,
    Struct,
    Texture,
    Type,
    Vector,
    component_count,
)

NDArray: TypeAlias = npt.NDArray[Any]
Mask: TypeAlias = npt.NDArray[np.bool_]
Value: TypeAlias = Any  # NDArray | dict[str, Value] | list[Value] | ObjectRef


@record(frozen=True, slots=True)
class ObjectRef:
    # A sampler or texture global, by the effect parameter's name; kind: 'sampler'/'texture'.
    name: str
    kind: str


def unsupported(what: str, span: Span | None = None) -> FxError:
    """The error for an HLSL construct the reference renderer does not evaluate."""
    return FxError.at(Code.UNSUPPORTED, f"the reference renderer does not evaluate {what}", span)


def dtype_of(kind: Kind, float_dtype: type[np.floating[Any]]) -> Any:
    """The numpy dtype a scalar kind is held in."""
    if kind is Kind.BOOL:
        return np.bool_
    if kind is Kind.INT:
        return np.int32
    if kind is Kind.UINT:
        return np.uint32
    return float_dtype


def shape_of(t: Type) -> tuple[int, ...]:
    """The per-lane shape of a numeric type (an array of numerics adds its length first)."""
    if isinstance(t, Scalar):
        return ()
    if isinstance(t, Vector):
        return (t.size,)
    if isinstance(t, Matrix):
        return (t.rows, t.cols)
    if isinstance(t, Array) and is_numeric_array(t):
        return (t.length, *shape_of(t.element))
    raise TypeError(f"{t} has no numeric shape")


def is_numeric_array(t: Type) -> bool:
    """An array whose elements are numeric (held as one stacked array)."""
    return isinstance(t, Array) and isinstance(t.element, Scalar | Vector | Matrix)


def numeric_kind(t: Type) -> Kind:
    element = t.element if isinstance(t, Array) else t
    if not isinstance(element, Scalar | Vector | Matrix):
        raise TypeError(f"{t} is not numeric")
    return element.kind


def lanes_of(value: Value) -> int:
    """The lane count of a value (1 when every lane shares it)."""
    if isinstance(value, np.ndarray):
        return int(value.shape[0])
    if isinstance(value, dict):
        return max((lanes_of(v) for v in value.values()), default=1)
    if isinstance(value, list):
        return max((lanes_of(v) for v in value), default=1)
    return 1


def zeros(t: Type, float_dtype: type[np.floating[Any]], lanes: int = 1) -> Value:
    """A value of type `t` with every component 0 (HLSL's `(T)0`)."""
    return filled(t, 0, float_dtype, lanes)


def filled(t: Type, scalar: Any, float_dtype: type[np.floating[Any]], lanes: int = 1) -> Value:
    """A value of type `t` with every numeric component set to `scalar` (lanes (n,) or 1)."""
    if isinstance(t, Struct):
        return {f.name: filled(f.type, scalar, float_dtype, lanes) for f in t.fields}
    if isinstance(t, Array) and not is_numeric_array(t):
        return [filled(t.element, scalar, float_dtype, lanes) for _ in range(t.length)]
    if isinstance(t, Sampler):
        return ObjectRef("", "sampler")
    if isinstance(t, Texture):
        return ObjectRef("", "texture")
    kind = numeric_kind(t)
    source = np.asarray(scalar)
    count = max(lanes, source.shape[0] if source.ndim else 1)
    column = cast_kind(source.reshape(-1), kind, float_dtype)
    shape = shape_of(t)
    out = np.broadcast_to(column.reshape((-1,) + (1,) * len(shape)), (count, *shape))
    return np.array(out)


# ---- kinds ---------------------------------------------------------------------------------

_INT_RANGE = {Kind.INT: (-(2.0**31), 2.0**31 - 1), Kind.UINT: (0.0, 2.0**32 - 1)}


def cast_kind(values: NDArray, kind: Kind, float_dtype: type[np.floating[Any]]) -> NDArray:
    """Components converted to `kind`: bools are `!= 0`; floats become integers by truncation
    toward zero, NaN becoming 0 and out-of-range values clamped (D3D10's ftoi/ftou); ints
    change kind by bits (two's complement), as GLSL's int()/uint() do."""
    target = dtype_of(kind, float_dtype)
    if values.dtype == target:
        return values
    if kind is Kind.BOOL:
        return np.asarray(values != 0)
    if kind in _INT_RANGE and np.issubdtype(values.dtype, np.floating):
        low, high = _INT_RANGE[kind]
        safe = np.where(np.isnan(values), 0.0, values)
        return np.asarray(np.clip(np.trunc(safe), low, high).astype(np.int64).astype(target))
    if kind in _INT_RANGE:
        return np.asarray(values.astype(np.int64).astype(target))
    return np.asarray(values.astype(target))


# ---- conversions ---------------------------------------------------------------------------


def _is_scalar_like(t: Type) -> bool:
    return isinstance(t, Scalar) or (isinstance(t, Vector) and t.size == 1)


def convert(value: Value, src: Type, dst: Type, float_dtype: type[np.floating[Any]]) -> Value:
    """`value` of type `src` as a `dst`: the conversions the checker marks (`ast.Convert`) and
    numeric casts. A scalar splats (to every matrix element too), a scalar target takes the
    first component, vectors and matrices keep their leading components / upper-left part,
    and a vector and a matrix with one component count convert row by row."""
    if src == dst:
        return value
    if not (
        isinstance(src, Scalar | Vector | Matrix) and isinstance(dst, Scalar | Vector | Matrix)
    ):
        raise unsupported(f"a conversion from '{src}' to '{dst}'")
    arr = np.asarray(value)
    lanes = arr.shape[0]
    flat = arr.reshape(lanes, -1)
    if _is_scalar_like(src):
        return filled(dst, flat[:, 0], float_dtype, lanes)
    kind_changed = cast_kind(flat, dst.kind, float_dtype)
    if _is_scalar_like(dst):
        first = kind_changed[:, 0]
        return first if isinstance(dst, Scalar) else first[:, None]
    if isinstance(src, Vector) and isinstance(dst, Vector) and dst.size <= src.size:
        return kind_changed[:, : dst.size]
    if isinstance(src, Matrix) and isinstance(dst, Matrix):
        if dst.rows <= src.rows and dst.cols <= src.cols:
            grid = kind_changed.reshape(lanes, src.rows, src.cols)
            return np.ascontiguousarray(grid[:, : dst.rows, : dst.cols])
    if component_count(src) == component_count(dst):
        return kind_changed.reshape(lanes, *shape_of(dst))
    raise unsupported(f"a conversion from '{src}' to '{dst}'")


def components(value: NDArray) -> NDArray:
    """(n, k) components of a numeric value, a matrix row by row (as HLSL lists them)."""
    arr = np.asarray(value)
    return arr.reshape(arr.shape[0], -1)


def from_components(
    parts: Sequence[NDArray], t: Type, float_dtype: type[np.floating[Any]]
) -> Value:
    """A value of `t` dealt from the concatenated components of `parts` (constructors and
    `{...}` lists): arrays element by element, structs member by member, each numeric part
    taking as many components as it has. One scalar part splats."""
    lanes = max(p.shape[0] for p in parts)
    wide = [
        np.broadcast_to(components(p).astype(np.float64), (lanes, components(p).shape[1]))
        for p in parts
    ]
    flat = np.concatenate(wide, axis=1)
    if flat.shape[1] == 1 and component_count(t) > 1:
        flat = np.repeat(flat, component_count(t), axis=1)
    value, used = _deal(flat, 0, t, float_dtype)
    if used != flat.shape[1]:
        raise unsupported(f"an initializer with {flat.shape[1]} values for '{t}'")
    return value


def reinterpret(value: Value, src: Type, dst: Type, float_dtype: type[np.floating[Any]]) -> Value:
    """fxc's component-wise cast `(dst)value`: the components of `src` in HLSL order (arrays
    element by element, structs member by member, matrices row by row), converted to `dst`'s
    kinds, the surplus dropped; a scalar fills every component."""
    flat = _flat(value, src)
    if flat.shape[1] == 1:
        flat = np.repeat(flat, component_count(dst), axis=1)
    result, _ = _deal(flat, 0, dst, float_dtype)
    return result


def _flat(value: Value, t: Type) -> NDArray:
    """(n, k) float64 components of a value of any numeric, array or struct type."""
    if isinstance(t, Struct):
        parts = [_flat(value[f.name], f.type) for f in t.fields]
    elif isinstance(t, Array) and not is_numeric_array(t):
        parts = [_flat(item, t.element) for item in value]
    else:
        return components(value).astype(np.float64)
    lanes = max(p.shape[0] for p in parts)
    return np.concatenate([np.broadcast_to(p, (lanes, p.shape[1])) for p in parts], axis=1)


def _deal(
    flat: NDArray, offset: int, t: Type, float_dtype: type[np.floating[Any]]
) -> tuple[Value, int]:
    if isinstance(t, Struct):
        fields = {}
        for f in t.fields:
            fields[f.name], offset = _deal(flat, offset, f.type, float_dtype)
        return fields, offset
    if isinstance(t, Array) and not is_numeric_array(t):
        items = []
        for _ in range(t.length):
            item, offset = _deal(flat, offset, t.element, float_dtype)
            items.append(item)
        return items, offset
    count = component_count(t)
    if offset + count > flat.shape[1]:
        raise unsupported(f"an initializer too short for '{t}'")
    chunk = flat[:, offset : offset + count]
    value = cast_kind(chunk, numeric_kind(t), float_dtype).reshape(flat.shape[0], *shape_of(t))
    return value, offset + count


def parameter_value(raw: Any, t: Type, float_dtype: type[np.floating[Any]], name: str) -> Value:
    """An effect parameter's value (float64 arrays in HLSL shape, dicts for structs, tuples for
    arrays of structs) as a one-lane shader value; samplers and textures become ObjectRefs."""
    if isinstance(t, Sampler):
        return ObjectRef(name, "sampler")
    if isinstance(t, Texture):
        return ObjectRef(name, "texture")
    if isinstance(t, Struct):
        return {f.name: parameter_value(raw[f.name], f.type, float_dtype, name) for f in t.fields}
    if isinstance(t, Array) and not is_numeric_array(t):
        return [parameter_value(item, t.element, float_dtype, name) for item in raw]
    array = np.asarray(raw, dtype=np.float64).reshape(1, *shape_of(t))
    return cast_kind(array, numeric_kind(t), float_dtype)


# ---- masks ---------------------------------------------------------------------------------


def select(mask: Mask, a: Value, b: Value) -> Value:
    """Per lane: `a` where `mask`, else `b` (structs and arrays member by member)."""
    if isinstance(a, dict):
        return {key: select(mask, a[key], b[key]) for key in a}
    if isinstance(a, list):
        return [select(mask, x, y) for x, y in zip(a, b, strict=True)]
    if isinstance(a, ObjectRef):
        return a
    if mask.all():
        return a
    if not mask.any():
        return b
    a, b = np.asarray(a), np.asarray(b)
    shaped = mask.reshape((-1,) + (1,) * (max(a.ndim, b.ndim) - 1))
    return np.where(shaped, a, b)


def broadcast_lanes(value: NDArray, lanes: int) -> NDArray:
    """A writable copy of `value` with `lanes` lanes."""
    arr = np.asarray(value)
    return np.array(np.broadcast_to(arr, (lanes, *arr.shape[1:])))


def truth(value: NDArray, lanes: int) -> Mask:
    """A scalar condition as a (lanes,) bool mask."""
    arr = np.asarray(value).reshape(np.asarray(value).shape[0], -1)[:, 0]
    return np.asarray(np.broadcast_to(arr != 0, (lanes,)))
