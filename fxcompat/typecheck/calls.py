"""Call typing: matching intrinsic calls against `intrinsics.INTRINSICS`, HLSL's `mul` rule,
and overload resolution for user functions.

Everything here is pure: it takes argument types and returns the parameter types each argument
must be converted to plus the result type, or a sentence saying why nothing matches. The
checker turns that into `Convert` nodes and diagnostics.
"""

from __future__ import annotations

import functools
from collections.abc import Sequence

from fxcompat.records import record
from fxcompat.typecheck.convert import Loss, assign_conversion, dims, float_kind, unify
from fxcompat.typecheck.intrinsics import Intrinsic, Overload
from fxcompat.types import (
    BOOL,
    FLOAT,
    Kind,
    Matrix,
    Numeric,
    Scalar,
    Type,
    Vector,
    is_numeric,
    numeric,
    parse_builtin,
    with_kind,
)


@record(frozen=True, slots=True)
class Match:
    # params: the type each argument converts to; result: the call's type; cost: number of
    # inexact conversions (for overload ranking); truncated: some argument loses components.
    params: tuple[Type, ...]
    result: Type
    cost: int = 0
    truncated: bool = False
    glsl: str | None = None  # the matched overload's own template, if it has one
    stages: tuple[str, ...] | None = None  # the matched overload's own stages, if it has them


class NoMatch(Exception):
    """No overload fits; the message is the sentence for the diagnostic."""


def match_intrinsic(intrinsic: Intrinsic, args: Sequence[Type]) -> Match:
    """Pick the first overload of `intrinsic` that the argument types fit."""
    return _match_known(intrinsic, tuple(args))


@functools.lru_cache(maxsize=4096)
def _match_known(intrinsic: Intrinsic, args: tuple[Type, ...]) -> Match:
    # Types and the table are immutable, and an effect calls few distinct overloads many
    # times: resolving each once takes a quarter off type checking. (NoMatch is not cached.)
    if intrinsic.special == "mul":
        return match_mul(args)
    if intrinsic.special in ("transpose", "determinant"):
        return _match_matrix_rule(intrinsic.special, args)
    reasons = []
    for overload in intrinsic.overloads:
        try:
            return _match_overload(overload, args)
        except NoMatch as exc:
            reasons.append(str(exc))
    raise NoMatch(reasons[0] if reasons else f"no overload of {intrinsic.name!r}")


def _match_overload(overload: Overload, args: Sequence[Type]) -> Match:
    if len(args) != len(overload.params):
        raise NoMatch(f"takes {len(overload.params)} arguments, not {len(args)}")
    unified = _unify_generic(overload, args)
    params = tuple(_param_type(p, a, unified) for p, a in zip(overload.params, args, strict=True))
    truncated = False
    cost = 0
    for param, arg in zip(params, args, strict=True):
        conversion = assign_conversion(arg, param)
        if conversion is None:
            raise NoMatch(f"cannot convert argument of type '{arg}' to '{param}'")
        truncated |= conversion.loss is Loss.TRUNCATE
        cost += conversion.loss is not Loss.NONE
    result = _result_type(overload.returns, unified)
    return Match(params, result, cost, truncated, overload.glsl, overload.stages)


def _unify_generic(overload: Overload, args: Sequence[Type]) -> dict[str, Numeric]:
    """The unified type of each generic letter (T, N, V) across the arguments that use it."""
    unified: dict[str, Numeric] = {}
    for letter, arg in zip(overload.params, args, strict=True):
        if letter not in ("T", "N", "V"):
            continue
        if not is_numeric(arg):
            raise NoMatch(f"expects a numeric argument, not '{arg}'")
        assert isinstance(arg, Scalar | Vector | Matrix)
        if letter == "V" and isinstance(arg, Matrix):
            raise NoMatch(f"expects a vector, not the matrix type '{arg}'")
        if letter not in unified:
            unified[letter] = arg
            continue
        common = unify(unified[letter], arg)
        if common is None:
            raise NoMatch(f"has no common type for '{unified[letter]}' and '{arg}'")
        unified[letter] = common[0]
    return {k: _generic_kind(k, v, overload.returns) for k, v in unified.items()}


def _generic_kind(letter: str, t: Numeric, returns: str) -> Numeric:
    """T and V compute in float; N keeps ints, and makes bools ints (fxc: `abs(true)` is the
    int 1), except where the call only asks for truth values (any, all)."""
    if letter != "N":
        return float_kind(t)
    if t.kind is Kind.BOOL and returns != "SB":
        return with_kind(t, Kind.INT)
    return t


def _param_type(pattern: str, arg: Type, unified: dict[str, Numeric]) -> Type:
    if pattern in unified:
        return unified[pattern]
    if pattern == "S":
        return FLOAT
    named = parse_builtin(pattern)
    if named is None:
        raise NoMatch(f"unknown parameter pattern {pattern!r}")
    return named


def _result_type(pattern: str, unified: dict[str, Numeric]) -> Type:
    if pattern in unified:
        return unified[pattern]
    base = next(iter(unified.values()), FLOAT)
    if pattern == "S":
        return Scalar(base.kind if base.kind.is_float else Kind.FLOAT)
    if pattern == "B":
        return with_kind(base, Kind.BOOL)
    if pattern == "SB":
        return BOOL
    named = parse_builtin(pattern)
    assert named is not None, pattern
    return named


def match_mul(args: Sequence[Type]) -> Match:
    """HLSL `mul(a, b)`: row vector times matrix, matrix times column vector, matrix product.

    When inner dimensions differ, the larger operand is truncated (fxc warns X3206):
    `mul(float3, float4x4)` uses the upper three rows and yields a float4.
    """
    if len(args) != 2:
        raise NoMatch(f"takes 2 arguments, not {len(args)}")
    a, b = args
    if not (is_numeric(a) and is_numeric(b)):
        raise NoMatch(f"cannot multiply '{a}' by '{b}'")
    assert isinstance(a, Scalar | Vector | Matrix) and isinstance(b, Scalar | Vector | Matrix)
    kind = (
        max(a.kind, b.kind, Kind.FLOAT)
        if a.kind.is_float or b.kind.is_float
        else max(a.kind, b.kind)
    )
    if isinstance(a, Scalar) or isinstance(b, Scalar):
        shaped = b if isinstance(a, Scalar) else a
        return Match((with_kind(a, kind), with_kind(b, kind)), with_kind(shaped, kind))
    # A vector is a row on the left of mul and a column on the right.
    ar, ac = dims(a)
    br, bc = (b.size, 1) if isinstance(b, Vector) else dims(b)
    inner = min(ac, br)
    left = numeric(kind, ar, inner) if isinstance(a, Matrix) else numeric(kind, inner)
    right = numeric(kind, inner, bc) if isinstance(b, Matrix) else numeric(kind, inner)
    if isinstance(a, Vector) and isinstance(b, Vector):
        result: Type = Scalar(kind)
    elif isinstance(a, Vector):
        result = numeric(kind, bc)
    elif isinstance(b, Vector):
        result = numeric(kind, ar)
    else:
        result = numeric(kind, ar, bc)
    truncated = ac != br
    return Match((left, right), result, int(truncated), truncated)


def _match_matrix_rule(rule: str, args: Sequence[Type]) -> Match:
    if len(args) != 1 or not isinstance(args[0], Matrix):
        raise NoMatch("expects one matrix argument")
    m = float_kind(args[0])
    assert isinstance(m, Matrix)
    if rule == "transpose":
        return Match((m,), Matrix(m.kind, m.cols, m.rows))
    if m.rows != m.cols:
        raise NoMatch(f"needs a square matrix, not '{m}'")
    return Match((m,), Scalar(m.kind))


def rank_user_overloads(
    candidates: Sequence[tuple[Sequence[Type], int]], args: Sequence[Type]
) -> int | None:
    """Index of the best user-function overload for `args`, None if none fits.

    Each candidate is (parameter types, number of parameters with defaults). Fewer inexact
    conversions wins; ties keep the first declaration (fxc reports ambiguity; we accept).
    """
    best: tuple[int, int] | None = None
    for index, (params, defaults) in enumerate(candidates):
        if not len(params) - defaults <= len(args) <= len(params):
            continue
        cost = _conversion_cost(params, args)
        if cost is not None and (best is None or cost < best[0]):
            best = (cost, index)
    return None if best is None else best[1]


def _conversion_cost(params: Sequence[Type], args: Sequence[Type]) -> int | None:
    cost = 0
    for param, arg in zip(params, args, strict=False):
        conversion = assign_conversion(arg, param)
        if conversion is None:
            return None
        cost += {Loss.NONE: 0, Loss.EXACT: 1, Loss.TRUNCATE: 4}[conversion.loss]
    return cost
