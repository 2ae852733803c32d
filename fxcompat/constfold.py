"""Constant folding: the value of an HLSL expression fxc would compute at compile time.

One evaluator serves the checker (array sizes such as `float4 Lights[MAX_LIGHTS * 2]`), the
effect builder (parameter defaults, annotation values, `compile` arguments) and the preshader
(`VSArray[VSIndices[ShaderIndex]]`, evaluated from the parameters' current values at draw
time). An expression folds to one flat `Value` (`fxcompat.constvalue`) of its scalar
components in HLSL (row-major) order, whose kind is HLSL's: bool for bool, int for int and
uint (64 bits, so `0xFFFFFFFF` keeps its value, as a DWORD state needs), float (float64) for
the floating kinds. So `7 / 2` is 3 and `7 / 2.0` is 3.5, `true` stays a bool, and `-true` is
the int -1, as in HLSL. Plain Python numbers, computed as numpy computes on int64 and float64
(see `constvalue`): these are a handful of components, and the commands that only compile
never load numpy.

What folds: literals, constructors and casts (which set the kind), `{}` lists, unary and binary
operators, `?:`, swizzles, indexing (`Kernel[2]`, `VSIndices[ShaderIndex]`, a vector's or a
matrix row's element), the math intrinsics a constant plausibly calls (`normalize(float3(1, 1,
1))`, `radians(45)`), and names the caller's `env` holds (constants declared before, or the
parameters' values). Anything else raises `NotConstant`; an index outside its array raises
`IndexOutOfRange`, which says which array and which index.
"""

from __future__ import annotations

import math
import operator
from collections.abc import Callable, Mapping
from typing import Any

from fxcompat import ast
from fxcompat import constvalue as cv
from fxcompat.constvalue import BOOL, FLOAT, INT, Value
from fxcompat.types import Array, Kind, Matrix, Type, Vector, kind_of, parse_builtin

Values = Value  # of kind bool, int or float
Floats = Value  # of kind float
# Names a constant expression may read, each a Value in its value shape (see `value_shape`)
# and of its kind, as above.
Env = Mapping[str, Value]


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
    """The scalar components of a constant expression, flat, in the kind of its type.

    >>> constant_value(ast.BinaryOp("/", ast.Literal(7, "int", "7"), ast.Literal(2, "int", "2")))
    Value([3], kind='i')
    """
    return _evaluate(expr, env or {})


def constant_array(expr: Any, env: Env | None = None) -> Floats:
    """The scalar components of a constant expression as floats, flat, in HLSL order.

    >>> constant_array(ast.UnaryOp("-", ast.Literal(2, "int", "2"))).tolist()
    [-2.0]
    """
    return constant_value(expr, env).promoted(FLOAT)


def constant_int(expr: Any, env: Env | None = None) -> int:
    """A constant that must be one integer (an array size, an index), truncated toward zero."""
    values = constant_value(expr, env)
    if values.size != 1:
        raise NotConstant(f"{_describe(expr)} has {values.size} components, not one")
    value = float(values.items[0])
    if not math.isfinite(value):
        raise NotConstant(f"{_describe(expr)} is {value}, not an integer")
    return int(value)


def value_shape(t: Type) -> tuple[int, ...]:
    """Shape of a value of `t`: () scalar, (n,) vector, (r, c) matrix, arrays prefix."""
    if isinstance(t, Vector):
        return (t.size,)
    if isinstance(t, Matrix):
        return (t.rows, t.cols)
    if isinstance(t, Array):
        return (t.length, *value_shape(t.element))
    return ()


def value_kind(kind: Kind | None) -> str:
    """The Value kind that holds values of `kind` here: bool, int (int and uint) or float."""
    if kind is Kind.BOOL:
        return BOOL
    if kind in (Kind.INT, Kind.UINT):
        return INT
    return FLOAT


def as_kind(values: Values, kind: Kind | None) -> Values:
    """Values converted to a kind as HLSL converts: toward zero for ints, "not zero" for
    bool (a float NaN or infinity made an int is 0, where HLSL leaves it undefined)."""
    if kind is Kind.BOOL:
        return Value([x != 0 for x in values.items], BOOL, values.shape)
    if kind in (Kind.INT, Kind.UINT):
        if values.kind == FLOAT:
            return Value([_float_to_int(x) for x in values.items], INT, values.shape)
        return values.promoted(INT)
    if kind is None:
        return values
    return values.promoted(FLOAT)


def _float_to_int(x: float) -> int:
    if not math.isfinite(x):
        return 0
    return min(max(math.trunc(x), -(2**62)), 2**62)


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
        return Value((bool(expr.value),), BOOL)
    if expr.kind == "int":
        return Value((min(int(expr.value), 2**62),), INT)
    return Value((float(expr.value),), FLOAT)


def _name(expr: ast.Name, env: Env) -> Values:
    if expr.ident in env:
        return env[expr.ident].flat()
    raise NotConstant(f"{expr.ident!r} is not a constant")


def _shaped(expr: Any, env: Env) -> tuple[Values, str]:
    """The value of an indexable expression in its shape, and how to name it in a message."""
    if isinstance(expr, ast.Name) and expr.ident in env:
        return env[expr.ident], expr.ident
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
    return base.element(position), f"{name}[{position}]"


def _index(expr: ast.Index, env: Env) -> Values:
    return _shaped(expr, env)[0].flat()


def _items(expr: ast.Constructor | ast.InitList, env: Env) -> Values:
    items = expr.args if isinstance(expr, ast.Constructor) else expr.items
    parts = [_evaluate(item, env) for item in items]
    if isinstance(expr, ast.Constructor):
        target = parse_builtin(expr.type.name, expr.type.params)
        kind = kind_of(target) if target is not None else None
        parts = [as_kind(p, kind) for p in parts]
    if not parts:
        return Value((), FLOAT)
    promoted = _promoted(*parts)
    return Value([x for p in promoted for x in p.items], promoted[0].kind)


def _promoted(*parts: Values) -> list[Values]:
    """Operands in their common kind: bool < int < float, as HLSL promotes."""
    kind = cv.common_kind(*parts)
    return [p.promoted(kind) for p in parts]


def _arithmetic(*parts: Values) -> list[Values]:
    """Operands of + - * / %: bools count as ints, as in HLSL (`true + true` is 2)."""
    return _promoted(*(p.promoted(INT) if p.kind == BOOL else p for p in parts))


def _unary(expr: ast.UnaryOp, env: Env) -> Values:
    value = _evaluate(expr.operand, env)
    if expr.op == "!":
        return Value([x == 0 for x in value.items], BOOL)
    if expr.op == "~":
        return Value([~_as_int64(x) for x in value.items], INT)
    (value,) = _arithmetic(value)
    if expr.op == "-":
        negate = (lambda x: cv.wrap(-x)) if value.kind == INT else operator.neg
        return Value([negate(x) for x in value.items], value.kind)
    if expr.op == "+":
        return value
    raise NotConstant(f"operator {expr.op!r} in a constant")


def _as_int64(x: bool | int | float) -> int:
    # A plain cast (numpy's astype), not HLSL's conversion: what `~` of any value computed.
    return cv.int64_cast(x) if isinstance(x, float) else int(x)


def _pair(left: Values, right: Values) -> tuple[Values, Values]:
    # A scalar splats; two vectors of different sizes truncate to the shorter, as HLSL does.
    if left.size == 1 or right.size == 1:
        size = right.size if left.size == 1 else left.size
        return _splat(left, size), _splat(right, size)
    size = min(left.size, right.size)
    return Value(left.items[:size], left.kind), Value(right.items[:size], right.kind)


def _splat(value: Values, size: int) -> Values:
    return Value(value.items * size if value.size == 1 else value.items, value.kind)


def _as_int(value: Values) -> Values:
    return as_kind(value, Kind.INT)


def _apply(function: Callable[[Any, Any], Any], a: Values, b: Values, kind: str) -> Values:
    """`function` of each pair of components (the operands have one size), as `kind`."""
    return Value([function(x, y) for x, y in zip(a.items, b.items, strict=True)], kind)


def _by_kind(
    ints: Callable[[int, int], int], floats: Callable[[float, float], float]
) -> Callable[[Values, Values], Values]:
    """An arithmetic operator on two operands of one kind, int or float."""
    return lambda a, b: _apply(ints if a.kind == INT else floats, a, b, a.kind)


def _divide(a: Values, b: Values) -> Values:
    if a.kind != INT:
        return _apply(cv.divide, a, b, FLOAT)
    if any(y == 0 for y in b.items):
        raise NotConstant("an integer division by zero")
    return _apply(cv.int_divide, a, b, INT)  # toward zero, as in C


def _remainder(a: Values, b: Values) -> Values:
    if a.kind == INT and any(y == 0 for y in b.items):
        raise NotConstant("an integer division by zero")
    # C's remainder (the sign of the dividend), as HLSL's %
    return _by_kind(cv.int_remainder, cv.fmod)(a, b)


def _bitwise(function: Callable[[int, int], int]) -> Callable[[Values, Values], Values]:
    return lambda a, b: _apply(function, _as_int(a), _as_int(b), INT)


_ARITHMETIC: dict[str, Callable[[Values, Values], Values]] = {
    "+": _by_kind(lambda x, y: cv.wrap(x + y), operator.add),
    "-": _by_kind(lambda x, y: cv.wrap(x - y), operator.sub),
    "*": _by_kind(lambda x, y: cv.wrap(x * y), operator.mul),
    "/": _divide,
    "%": _remainder,
}
_COMPARISONS: dict[str, Callable[[Any, Any], bool]] = {
    "<": operator.lt,
    ">": operator.gt,
    "<=": operator.le,
    ">=": operator.ge,
    "==": operator.eq,
    "!=": operator.ne,
    "&&": lambda a, b: (a != 0) & (b != 0),
    "||": lambda a, b: (a != 0) | (b != 0),
}
_BITWISE: dict[str, Callable[[Values, Values], Values]] = {
    "|": _bitwise(operator.or_),
    "&": _bitwise(operator.and_),
    "^": _bitwise(operator.xor),
    "<<": _bitwise(lambda x, y: cv.wrap(x << (y & 31))),
    ">>": _bitwise(lambda x, y: x >> (y & 31)),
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
        return _ARITHMETIC[expr.op](*_arithmetic(left, right))
    if expr.op in _COMPARISONS:
        a, b = _promoted(left, right)
        return _apply(_COMPARISONS[expr.op], a, b, BOOL)
    if expr.op in _BITWISE:
        return _BITWISE[expr.op](left, right)
    raise NotConstant(f"operator {expr.op!r} in a constant")


def _conditional(expr: ast.Conditional, env: Env) -> Values:
    cond = _evaluate(expr.cond, env)
    then, otherwise = _pair(*_promoted(_evaluate(expr.then, env), _evaluate(expr.otherwise, env)))
    # The condition picks per component; one of a single component picks for all.
    size = _common_size(cond.size, then.size, "the condition and the values of ?:")
    picks = _splat(cond, size).items
    then, otherwise = _splat(then, size), _splat(otherwise, size)
    chosen = zip(picks, then.items, otherwise.items, strict=True)
    return Value([t if p != 0 else o for p, t, o in chosen], then.kind)


def _common_size(n: int, m: int, what: str) -> int:
    """The size two operands broadcast to (one component splats), as numpy's; `what` names
    them in the message when they do not fit."""
    if n == m or m == 1:
        return n
    if n == 1:
        return m
    raise NotConstant(f"{what} have {n} and {m} components")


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
            return Value([value.items[letters.index(c)] for c in expr.name], value.kind)
    raise NotConstant(f"member {expr.name!r} of a constant")


def _saturate(x: float) -> float:
    # saturate(NaN) is 0, as on D3D10-class hardware.
    return 0.0 if x != x else cv.clip(x, 0.0, 1.0)


def _length(x: list[float]) -> float:
    return cv.sqrt(cv.total([v * v for v in x]))


def _scaled(x: list[float], length: float) -> list[float]:
    return [cv.divide(v, length) for v in x]


# The math intrinsics, component by component; then those of whole vectors.
_UNARY_CALLS: dict[str, Callable[[float], float]] = {
    "abs": math.fabs,
    "sqrt": cv.sqrt,
    "rsqrt": lambda x: cv.divide(1.0, cv.sqrt(x)),
    "sin": cv.sin,
    "cos": cv.cos,
    "tan": cv.tan,
    "asin": cv.asin,
    "acos": cv.acos,
    "atan": cv.atan,
    "sinh": cv.sinh,
    "cosh": cv.cosh,
    "tanh": cv.tanh,
    "exp": cv.exp,
    "exp2": cv.exp2,
    "log": cv.log,
    "log2": cv.log2,
    "log10": cv.log10,
    "floor": cv.floor,
    "ceil": cv.ceil,
    "trunc": cv.trunc,
    "round": cv.rint,
    "frac": lambda x: x - cv.floor(x),
    "sign": cv.sign,
    "radians": cv.radians,
    "degrees": cv.degrees,
    "saturate": _saturate,
}
_VECTOR_CALLS: dict[str, Callable[[list[float]], list[float]]] = {
    "normalize": lambda x: _scaled(x, _length(x)),
    "length": lambda x: [_length(x)],
}
_BINARY_CALLS: dict[str, Callable[[float, float], float]] = {
    "min": cv.minimum,
    "max": cv.maximum,
    "pow": cv.power,
    "atan2": cv.atan2,
    "fmod": cv.fmod,
    "step": lambda edge, x: 1.0 if x >= edge else 0.0,
}
_VECTOR_PAIR_CALLS: dict[str, Callable[[list[float], list[float]], list[float]]] = {
    "dot": lambda a, b: [cv.total([x * y for x, y in zip(a, b, strict=True)])],
    "distance": lambda a, b: [_length([x - y for x, y in zip(a, b, strict=True)])],
}


def _call(expr: ast.Call, env: Env) -> Values:
    # The math intrinsics work in float, as they do on D3D9 hardware.
    args = [_evaluate(a, env).promoted(FLOAT) for a in expr.args]
    name = expr.callee
    if len(args) == 1 and (name in _UNARY_CALLS or name in _VECTOR_CALLS):
        x = list(args[0].items)
        one = _UNARY_CALLS.get(name)
        return Value([one(v) for v in x] if one else _VECTOR_CALLS[name](x), FLOAT)
    if len(args) == 2 and (name in _BINARY_CALLS or name in _VECTOR_PAIR_CALLS):
        a, b = _pair(*args)
        if name in _BINARY_CALLS:
            return _apply(_BINARY_CALLS[name], a, b, FLOAT)
        return Value(_VECTOR_PAIR_CALLS[name](list(a.items), list(b.items)), FLOAT)
    if name == "cross" and len(args) == 2 and args[0].size == args[1].size == 3:
        return Value(_cross(args[0].items, args[1].items), FLOAT)
    if name in ("lerp", "clamp") and len(args) == 3:
        return _three(name, *args)
    raise NotConstant(f"a call of {name!r} is not a constant expression")


def _cross(a: tuple[Any, ...], b: tuple[Any, ...]) -> list[float]:
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def _three(name: str, x: Floats, y: Floats, t: Floats) -> Floats:
    """lerp(a, b, t) and clamp(x, low, high): the first two paired, the third splatted or cut
    to their size."""
    a, b = _pair(x, y)
    c = _splat(t, a.size) if t.size == 1 else Value(t.items[: a.size], FLOAT)
    size = _common_size(a.size, c.size, f"the arguments of {name!r}")
    triples = zip(_splat(a, size).items, _splat(b, size).items, _splat(c, size).items, strict=True)
    if name == "lerp":
        return Value([p + s * (q - p) for p, q, s in triples], FLOAT)
    return Value([cv.minimum(cv.maximum(p, q), s) for p, q, s in triples], FLOAT)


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
