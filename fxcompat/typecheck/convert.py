"""HLSL's implicit conversion rules (DESIGN §3), as pure functions on types.

`assign_conversion(src, dst)` says whether a value of type `src` may be stored in `dst` and with
what loss (vector/matrix truncation warns X3206 as fxc does); `unify(a, b)` gives the common
type of two operands of a component-wise operation. The checker wraps every converted
expression in an explicit `ast.Convert`, so later stages never re-derive these rules.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass

from fxcompat.types import (
    Array,
    Kind,
    Matrix,
    Numeric,
    Sampler,
    Scalar,
    Struct,
    Type,
    Vector,
    is_numeric,
    kind_of,
    with_kind,
)


class Loss(enum.Enum):
    NONE = "none"  # identical types
    EXACT = "exact"  # representable change: splat, int -> float, float1 <-> float
    TRUNCATE = "truncate"  # components dropped: float4 -> float3, float4x4 -> float3x4


@dataclass(frozen=True, slots=True)
class Conversion:
    loss: Loss
    target: Type


def dims(t: Numeric) -> tuple[int, int]:
    """(rows, cols) of a numeric type: scalar (1, 1), vector N (1, N), matrix (R, C)."""
    if isinstance(t, Scalar):
        return 1, 1
    if isinstance(t, Vector):
        return 1, t.size
    return t.rows, t.cols


def assign_conversion(src: Type, dst: Type) -> Conversion | None:
    """How `src` converts implicitly to `dst` (assignment, argument, return), or None."""
    if src == dst:
        return Conversion(Loss.NONE, dst)
    if src == Sampler("") and isinstance(dst, Sampler):
        return Conversion(Loss.EXACT, dst)  # D3D9's untyped `sampler` fits every tex* call
    if isinstance(src, Struct | Array) or isinstance(dst, Struct | Array):
        return None
    if not (is_numeric(src) and is_numeric(dst)):
        return None
    assert isinstance(src, Scalar | Vector | Matrix) and isinstance(dst, Scalar | Vector | Matrix)
    return _numeric_conversion(src, dst)


def _numeric_conversion(src: Numeric, dst: Numeric) -> Conversion | None:
    (sr, sc), (dr, dc) = dims(src), dims(dst)
    if (sr, sc) == (1, 1):
        return Conversion(Loss.EXACT, dst)  # a scalar splats to any shape
    if (dr, dc) == (1, 1):
        return Conversion(Loss.TRUNCATE if sr * sc > 1 else Loss.EXACT, dst)
    if isinstance(src, Matrix) != isinstance(dst, Matrix):
        # HLSL converts a vector and a matrix with the same component count; fxcompat does
        # not yet, so the checker reports it instead of guessing.
        return None
    if dr <= sr and dc <= sc:
        return Conversion(Loss.TRUNCATE if (dr, dc) != (sr, sc) else Loss.EXACT, dst)
    return None


def promote(a: Kind, b: Kind) -> Kind:
    """The kind of a binary operation on kinds `a` and `b`."""
    return max(a, b)


def unify(a: Type, b: Type) -> tuple[Numeric, bool] | None:
    """The common operand type of a component-wise operation on `a` and `b`.

    Returns (type, truncated) where `truncated` says one operand loses components (X3206), or
    None when HLSL has no common type (e.g. a float3 with a float4x4).
    """
    if not (is_numeric(a) and is_numeric(b)):
        return None
    assert isinstance(a, Scalar | Vector | Matrix) and isinstance(b, Scalar | Vector | Matrix)
    kind = promote(a.kind, b.kind)
    (ar, ac), (br, bc) = dims(a), dims(b)
    if (ar, ac) == (1, 1):
        return with_kind(b, kind), False
    if (br, bc) == (1, 1):
        return with_kind(a, kind), False
    if isinstance(a, Matrix) != isinstance(b, Matrix):
        return None
    shape_a, shape_b = (ar, ac), (br, bc)
    if isinstance(a, Vector):
        size = min(ac, bc)
        return Vector(kind, size), size != max(ac, bc)
    rows, cols = min(ar, br), min(ac, bc)
    return Matrix(kind, rows, cols), shape_a != shape_b


def float_kind(t: Numeric) -> Numeric:
    """`t` promoted to at least float (intrinsics such as sin work in float)."""
    kind = kind_of(t)
    assert kind is not None
    return with_kind(t, kind if kind.is_float else Kind.FLOAT)
