"""HLSL's implicit conversion rules (DESIGN §3), as pure functions on types.

`assign_conversion(src, dst)` says whether a value of type `src` may be stored in `dst` and with
what loss (vector/matrix truncation warns X3206 as fxc does); `unify(a, b)` gives the common
type of two operands of a component-wise operation, and `operand_type(op, a, b)` the type an
operator computes in: bools take part in arithmetic as ints, as in fxc (`true + true` is the
int 2). The checker wraps every converted expression in an explicit `ast.Convert`, so later
stages never re-derive these rules.
"""

from __future__ import annotations

import enum

from fxcompat.records import record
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


@record(frozen=True, slots=True)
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
    if src in (Sampler(""), Sampler("STATE")) and isinstance(dst, Sampler):
        # D3D9's untyped `sampler` fits every tex* call, and so does a D3D10 SamplerState
        # (fxc's DX9 targets and MonoGame accept it; the checker finds the texture it reads).
        return Conversion(Loss.EXACT, dst)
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
        # fxc converts a vector and a matrix with the same component count, row by row
        # (`float2x2 m = float4(a, b, c, d)` has rows (a, b) and (c, d)); other counts fail.
        return Conversion(Loss.EXACT, dst) if sr * sc == dr * dc else None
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
        # A float4 with a float2x2 computes in the left operand's shape, as fxc does.
        return (with_kind(a, kind), False) if ar * ac == br * bc else None
    shape_a, shape_b = (ar, ac), (br, bc)
    if isinstance(a, Vector):
        size = min(ac, bc)
        return Vector(kind, size), size != max(ac, bc)
    rows, cols = min(ar, br), min(ac, bc)
    return Matrix(kind, rows, cols), shape_a != shape_b


# Operators whose bool operands are numbers 0 and 1 (fxc: `true + true` is the int 2, `-b` and
# `~b` are ints, `b1 < b2` compares 0 and 1); `&&`, `||`, `==`, `!=` and `!` keep bools.
BOOL_AS_INT_BINARY = frozenset({"+", "-", "*", "/", "%", "&", "|", "^", "<<", ">>", "<", ">",
                                "<=", ">="})  # fmt: skip
BOOL_AS_INT_UNARY = frozenset({"-", "+", "~"})


def operand_type(op: str, a: Type, b: Type) -> tuple[Numeric, bool] | None:
    """The type both operands of binary `op` are converted to, and whether one is truncated.

    As `unify`, except that two bool operands of an arithmetic, bitwise or ordering operator
    compute as ints (a bool with an int or float is promoted to that kind already), and the
    logical operators work in bools whatever their operands.
    """
    common = unify(a, b)
    if common is None:
        return None
    t, truncated = common
    if op in ("&&", "||"):
        return with_kind(t, Kind.BOOL), truncated
    if op in BOOL_AS_INT_BINARY and t.kind is Kind.BOOL:
        return with_kind(t, Kind.INT), truncated
    return t, truncated


def unary_operand_type(op: str, t: Numeric) -> Numeric:
    """The type unary `op` computes in: `-b`, `+b` and `~b` make a bool an int, as fxc does."""
    return with_kind(t, Kind.INT) if op in BOOL_AS_INT_UNARY and t.kind is Kind.BOOL else t


def float_kind(t: Numeric) -> Numeric:
    """`t` promoted to at least float (intrinsics such as sin work in float)."""
    kind = kind_of(t)
    assert kind is not None
    return with_kind(t, kind if kind.is_float else Kind.FLOAT)
