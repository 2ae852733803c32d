"""Parameter values in Python and as uniform bytes: numbers, vectors, matrices, arrays, structs.

A scalar, vector or matrix parameter holds a float64 numpy array of its shape (a matrix as
HLSL rows, which is XNA `Matrix` memory order); an array adds a leading axis. A struct holds a
dict of its fields' values, an array of structs a tuple of such dicts, as the effect model
gives their initializers. `checked_value` turns what an application sets into that form or
says, naming the parameter, what it expected; `value_bytes` packs a value the way its GLSL
uniform reads it.
"""

from __future__ import annotations

import functools
import struct
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from fxcompat.diagnostics import Code, FxError
from fxcompat.effect import value_shape
from fxcompat.types import Array, Kind, Sampler, Struct, Texture, Type, kind_of

Path = tuple[str | int, ...]  # a leaf's place in a value: ("Lights", 2, "Color") less the name


def holds_struct(t: Type) -> bool:
    while isinstance(t, Array):
        t = t.element
    return isinstance(t, Struct)


def zero_value(t: Type) -> Any:
    """The value of a parameter of type `t` nobody set and nothing initialized: zeros."""
    if isinstance(t, Struct):
        return {f.name: zero_value(f.type) for f in t.fields}
    if isinstance(t, Array) and holds_struct(t.element):
        return tuple(zero_value(t.element) for _ in range(t.length))
    return np.zeros(value_shape(t))


def checked_value(name: str, t: Type, value: Any, current: Any) -> Any:
    """`value` in the form a parameter `name` of type `t` holds, or an FxError (E0200).

    For a struct, `value` is a mapping of some or all fields (the others keep `current`'s);
    for an array of structs, a sequence of such mappings, one per element.
    """
    if isinstance(t, Struct):
        return _checked_struct(name, t, value, current)
    if isinstance(t, Array) and holds_struct(t.element):
        if isinstance(value, Mapping | str) or not isinstance(value, Sequence):
            raise FxError.at(Code.PARAMETER, f"{name!r} is a {t}: give a list of {t.length} "
                             f"values, not {type(value).__name__}")  # fmt: skip
        if len(value) != t.length:
            raise FxError.at(Code.PARAMETER, f"{name!r} is a {t}: give {t.length} values, "
                             f"not {len(value)}")  # fmt: skip
        return tuple(
            checked_value(f"{name}[{i}]", t.element, item, current[i])
            for i, item in enumerate(value)
        )
    return checked_array(name, t, value)


def _checked_struct(name: str, t: Struct, value: Any, current: Any) -> dict[str, Any]:
    if not isinstance(value, Mapping):
        raise FxError.at(Code.PARAMETER, f"{name!r} is a struct {t.name}: give a mapping of its "
                         f"fields, not {type(value).__name__}")  # fmt: skip
    fields = {f.name: f.type for f in t.fields}
    unknown = [key for key in value if key not in fields]
    if unknown:
        raise FxError.at(Code.PARAMETER, f"struct {t.name} has no field {unknown[0]!r} "
                         f"(it has: {', '.join(fields)})")  # fmt: skip
    merged = dict(current)
    for key, item in value.items():
        merged[key] = checked_value(f"{name}.{key}", fields[key], item, current[key])
    return merged


def plain_shape(t: Type) -> tuple[int, ...] | None:
    """The shape of a value of `t` when `checked_array` checks it (a number, vector, matrix or
    array of them); None for a struct, an array of structs, a texture or a sampler."""
    if isinstance(t, Struct | Texture | Sampler) or holds_struct(t):
        return None
    return value_shape(t)


def checked_array(
    name: str, t: Type, value: Any, shape: tuple[int, ...] | None = None
) -> np.ndarray:
    """`value` as a float64 array of `t`'s shape (`shape`, when known), or an FxError."""
    if shape is None:
        shape = value_shape(t)
    try:
        # A copy, as XNA's SetValue copies: editing the caller's array later changes nothing.
        array = np.array(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise FxError.at(Code.PARAMETER, f"{name!r} expects a {t} value, not {value!r}") from None
    if array.size == 1 and shape == ():
        array = array.reshape(())
    if array.shape != shape:
        raise FxError.at(
            Code.PARAMETER, f"{name!r} is a {t}: expected shape {shape}, got {array.shape}"
        )
    return array


def value_at(value: Any, path: Path) -> Any:
    for step in path:
        value = value[step]
    return value


def value_bytes(value: Any, t: Type) -> bytes:
    """A non-struct value packed as its GLSL uniform reads it (ints as int32, floats as
    float32; row-major float32 for matrices, which GLSL reads as the columns of Mᵀ)."""
    element = t.element if isinstance(t, Array) else t
    kind = kind_of(element)
    array = np.asarray(value)
    if kind in (Kind.INT, Kind.BOOL):
        return np.ascontiguousarray(array, dtype="i4").tobytes()
    if kind is Kind.UINT:
        return np.ascontiguousarray(array, dtype="u4").tobytes()
    return float32_bytes(array)


# Up to this many floats are packed by `struct` (a matrix set before every draw is the common
# case, where numpy's call overhead and its floating-point error state cost more than the
# packing); larger arrays by numpy. Both round to nearest, as C's conversion does.
_STRUCT_FLOATS = 64


@functools.cache
def _float32_packer(count: int) -> struct.Struct:
    return struct.Struct(f"={count}f")


def float32_bytes(array: np.ndarray) -> bytes:
    """`array` as native float32 bytes in C order; a value beyond float32's range is inf
    (1e39 is inf in float32, as the GPU reads it), without numpy's overflow warning."""
    if array.size <= _STRUCT_FLOATS:
        try:
            return _float32_packer(array.size).pack(*array.ravel().tolist())
        except OverflowError:  # a finite value beyond float32: numpy makes it inf
            pass
    with np.errstate(over="ignore"):
        return np.ascontiguousarray(array, dtype="f4").tobytes()
