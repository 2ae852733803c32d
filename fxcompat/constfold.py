"""Constant folding: the value of an HLSL expression fxc would compute at compile time.

One evaluator serves the checker (array sizes such as `float4 Lights[MAX_LIGHTS * 2]`), the
effect builder (parameter defaults, annotation values, `compile` arguments) and the preshader
(`VSArray[VSIndices[ShaderIndex]]`, evaluated from the parameters' current values at draw
time). An expression folds to one flat numpy vector of its scalar components in HLSL
(row-major) order, and the dtype carries the kind: `bool` for bool, `int64` for int and uint
(so `0xFFFFFFFF` keeps its value, as a DWORD state needs), `float64` for the floating kinds.
So `7 / 2` is 3 and `7 / 2.0` is 3.5, `true` stays a bool, and `-true` is the int -1, as in
HLSL.

What folds: literals, constructors and casts (which set the kind), `{}` lists, unary and binary
operators, `?:`, swizzles, indexing (`Kernel[2]`, `VSIndices[ShaderIndex]`, a vector's or a
matrix row's element), the math intrinsics a constant plausibly calls (`normalize(float3(1, 1,
1))`, `radians(45)`), and names the caller's `env` holds (constants declared before, or the
parameters' values). Anything else raises `NotConstant`; an index outside its array raises
`IndexOutOfRange`, which says which array and which index.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any

import numpy as np
import numpy.typing as npt

from fxcompat import ast
from fxcompat.types import Array, Kind, Matrix, Type, Vector, kind_of, parse_builtin

Values = npt.NDArray[Any]  # dtype bool, int64 or float64
Floats = npt.NDArray[np.float64]
# Names a constant expression may read, each a numpy array in its value shape (see
# `value_shape`) whose dtype is its kind as above.
Env = Mapping[str, Values]


class NotConstant(Exception):
    """An expression fxcompat cannot evaluate without running a shader."""


class IndexOutOfRange(NotConstant):
    """`array[index]` with the index outside the array; says which, for the message."""

    def __init__(self, array: str, index: int, length: int):
        super().__init__(f"index {index} is outside {array} ({length} elements)")
        self.array = array
        self.index = index
        self.length = length


def constant_value(expr: Any, env: Env | None = None) -> Values:
    """The scalar components of a constant expression, flat, with the dtype of its kind.

    >>> constant_value(ast.BinaryOp("/", ast.Literal(7, "int", "7"), ast.Literal(2, "int", "2")))
    array([3])
    """
    with np.errstate(all="ignore"):  # IEEE results (inf, nan) as the GPU would give them
        return _evaluate(expr, env or {})


def constant_array(expr: Any, env: Env | None = None) -> Floats:
    """The scalar components of a constant expression as float64, flat, in HLSL order.

    >>> constant_array(ast.UnaryOp("-", ast.Literal(2, "int", "2"))).tolist()
    [-2.0]
    """
    return np.asarray(constant_value(expr, env), dtype=np.float64)


def constant_int(expr: Any, env: Env | None = None) -> int:
    """A constant that must be one integer (an array size, an index), truncated toward zero."""
    values = constant_value(expr, env)
    if values.size != 1:
        raise NotConstant(f"{_describe(expr)} has {values.size} components, not one")
    value = float(values[0])
    if not np.isfinite(value):
        raise NotConstant(f"{_describe(expr)} is {value}, not an integer")
    return int(value)


def value_shape(t: Type) -> tuple[int, ...]:
    """numpy shape of a value of `t`: () scalar, (n,) vector, (r, c) matrix, arrays prefix."""
    if isinstance(t, Vector):
        return (t.size,)
    if isinstance(t, Matrix):
        return (t.rows, t.cols)
    if isinstance(t, Array):
        return (t.length, *value_shape(t.element))
    return ()


def dtype_of(kind: Kind | None) -> type[np.generic]:
    """The numpy dtype that holds values of `kind` here."""
    if kind is Kind.BOOL:
        return np.bool_
    if kind in (Kind.INT, Kind.UINT):
        return np.int64
    return np.float64


def as_kind(values: Values, kind: Kind | None) -> Values:
    """Values converted to a kind as HLSL converts: toward zero for ints, "not zero" for
    bool (a float NaN or infinity made an int is 0, where HLSL leaves it undefined)."""
    if kind is Kind.BOOL:
        return np.asarray(values != 0)
    if kind in (Kind.INT, Kind.UINT):
        if values.dtype == np.float64:
            finite = np.where(np.isfinite(values), np.trunc(values), 0.0)
            return np.clip(finite, -(2.0**62), 2.0**62).astype(np.int64)
        return values.astype(np.int64)
    if kind is None:
        return values
    return np.asarray(values, dtype=np.float64)


def _evaluate(expr: Any, env: Env) -> Values:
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


def _literal(expr: ast.Literal, env: Env) -> Values:
    if expr.kind == "bool":
        return np.array([bool(expr.value)])
    if expr.kind == "int":
        return np.array([min(int(expr.value), 2**62)], dtype=np.int64)
    return np.array([float(expr.value)], dtype=np.float64)


def _name(expr: ast.Name, env: Env) -> Values:
    if expr.ident in env:
        return np.asarray(env[expr.ident]).reshape(-1)
    raise NotConstant(f"{expr.ident!r} is not a constant")


def _shaped(expr: Any, env: Env) -> tuple[Values, str]:
    """The value of an indexable expression in its shape, and how to name it in a message."""
    if isinstance(expr, ast.Name) and expr.ident in env:
        return np.asarray(env[expr.ident]), expr.ident
    if isinstance(expr, ast.Index):
        base, name = _shaped(expr.obj, env)
        return _element(base, name, expr.index, env)
    return _evaluate(expr, env), "the vector"


def _element(base: Values, name: str, index: Any, env: Env) -> tuple[Values, str]:
    if base.ndim == 0:
        raise NotConstant(f"{name} is a scalar and cannot be indexed")
    position = constant_int(index, env)
    if not 0 <= position < base.shape[0]:
        raise IndexOutOfRange(name, position, base.shape[0])
    return base[position], f"{name}[{position}]"


def _index(expr: ast.Index, env: Env) -> Values:
    return np.asarray(_shaped(expr, env)[0]).reshape(-1)


def _items(expr: ast.Constructor | ast.InitList, env: Env) -> Values:
    items = expr.args if isinstance(expr, ast.Constructor) else expr.items
    parts = [_evaluate(item, env) for item in items]
    if isinstance(expr, ast.Constructor):
        target = parse_builtin(expr.type.name, expr.type.params)
        kind = kind_of(target) if target is not None else None
        parts = [as_kind(p, kind) for p in parts]
    if not parts:
        return np.zeros(0)
    return np.concatenate(_promoted(*parts))


def _promoted(*parts: Values) -> list[Values]:
    """Operands in their common kind: bool < int < float, as HLSL promotes."""
    if any(p.dtype == np.float64 for p in parts):
        return [np.asarray(p, dtype=np.float64) for p in parts]
    if any(p.dtype == np.int64 for p in parts):
        return [np.asarray(p, dtype=np.int64) for p in parts]
    return list(parts)


def _arithmetic(*parts: Values) -> list[Values]:
    """Operands of + - * / %: bools count as ints, as in HLSL (`true + true` is 2)."""
    return _promoted(*(p.astype(np.int64) if p.dtype == np.bool_ else p for p in parts))


def _unary(expr: ast.UnaryOp, env: Env) -> Values:
    value = _evaluate(expr.operand, env)
    if expr.op == "!":
        return np.asarray(value == 0)
    if expr.op == "~":
        return np.asarray(~value.astype(np.int64))
    (value,) = _arithmetic(value)
    if expr.op == "-":
        return np.negative(value)
    if expr.op == "+":
        return value
    raise NotConstant(f"operator {expr.op!r} in a constant")


def _pair(left: Values, right: Values) -> tuple[Values, Values]:
    # A scalar splats; two vectors of different sizes truncate to the shorter, as HLSL does.
    if left.size == 1 or right.size == 1:
        return np.broadcast_arrays(left, right)  # type: ignore[return-value]
    size = min(left.size, right.size)
    return left[:size], right[:size]


def _as_int(value: Values) -> npt.NDArray[np.int64]:
    return as_kind(value, Kind.INT)


def _divide(a: Values, b: Values) -> Values:
    if a.dtype != np.int64:
        return np.divide(a, b)
    if np.any(b == 0):
        raise NotConstant("an integer division by zero")
    return np.abs(a) // np.abs(b) * np.sign(a) * np.sign(b)  # toward zero, as in C


def _remainder(a: Values, b: Values) -> Values:
    if a.dtype == np.int64 and np.any(b == 0):
        raise NotConstant("an integer division by zero")
    return np.fmod(a, b)  # C's remainder (the sign of the dividend), as HLSL's %


def _shift(op: Callable[[Any, Any], Any]) -> Callable[[Values, Values], Values]:
    return lambda a, b: np.asarray(op(_as_int(a), _as_int(b) & 31))


_ARITHMETIC: dict[str, Callable[[Values, Values], Any]] = {
    "+": np.add,
    "-": np.subtract,
    "*": np.multiply,
    "/": _divide,
    "%": _remainder,
}
_COMPARISONS: dict[str, Callable[[Values, Values], Any]] = {
    "<": np.less,
    ">": np.greater,
    "<=": np.less_equal,
    ">=": np.greater_equal,
    "==": np.equal,
    "!=": np.not_equal,
    "&&": lambda a, b: (a != 0) & (b != 0),
    "||": lambda a, b: (a != 0) | (b != 0),
}
_BITWISE: dict[str, Callable[[Values, Values], Any]] = {
    "|": lambda a, b: _as_int(a) | _as_int(b),
    "&": lambda a, b: _as_int(a) & _as_int(b),
    "^": lambda a, b: _as_int(a) ^ _as_int(b),
    "<<": _shift(np.left_shift),
    ">>": _shift(np.right_shift),
}


def _binary(expr: ast.BinaryOp, env: Env) -> Values:
    # A chain `a + b + c ...` folds in a loop from its innermost operator out, so a sum of
    # any length stays off Python's stack.
    leaf, spine = ast.left_chain(expr)
    value = _evaluate(leaf, env)
    for op in spine:
        value = _operator(op, value, _evaluate(op.right, env))
    return value


def _operator(expr: ast.BinaryOp, left_value: Values, right_value: Values) -> Values:
    left, right = _pair(left_value, right_value)
    if expr.op in _ARITHMETIC:
        a, b = _arithmetic(left, right)
        return np.asarray(_ARITHMETIC[expr.op](a, b))
    if expr.op in _COMPARISONS:
        a, b = _promoted(left, right)
        return np.asarray(_COMPARISONS[expr.op](a, b), dtype=np.bool_)
    if expr.op in _BITWISE:
        return np.asarray(_BITWISE[expr.op](left, right), dtype=np.int64)
    raise NotConstant(f"operator {expr.op!r} in a constant")


def _conditional(expr: ast.Conditional, env: Env) -> Values:
    cond = _evaluate(expr.cond, env)
    then, otherwise = _pair(*_promoted(_evaluate(expr.then, env), _evaluate(expr.otherwise, env)))
    return np.where(cond != 0, then, otherwise)


def _convert(expr: ast.Convert, env: Env) -> Values:
    value = _evaluate(expr.operand, env)
    target = parse_builtin(expr.to)
    return as_kind(value, kind_of(target)) if target is not None else value


def _cast(expr: ast.Cast, env: Env) -> Values:
    value = _evaluate(expr.operand, env)
    target = parse_builtin(expr.type.name, expr.type.params)
    return as_kind(value, kind_of(target)) if target is not None else value


_SWIZZLE = ("xyzw", "rgba")


def _member(expr: ast.Member, env: Env) -> Values:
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


def _call(expr: ast.Call, env: Env) -> Values:
    # The math intrinsics work in float, as they do on D3D9 hardware.
    args = [np.asarray(_evaluate(a, env), dtype=np.float64) for a in expr.args]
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


_EVALUATORS: dict[type, Callable[[Any, Env], Values]] = {
    ast.Literal: _literal,
    ast.Name: _name,
    ast.Index: _index,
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
