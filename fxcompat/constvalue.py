"""A constant's value in plain Python: what constant folding computes and the effect model keeps.

A `Value` holds the scalar components of a constant flat in HLSL (row-major) order, their kind
(`'b'` bool, `'i'` int, `'f'` float, held as Python bool, int and float) and the shape they
fill: `()` a scalar, `(n,)` a vector, `(r, c)` a matrix, an array adding its length in front.
So `float2x2 M = {1, 2, 3, 4};` has the default `Value((1.0, 2.0, 3.0, 4.0), 'f', (2, 2))`.

The arithmetic below is what numpy computes on int64 and float64 arrays, one component at a
time: ints wrap at 64 bits; floats follow IEEE 754 and never raise (`1 / 0.0` is inf,
`sqrt(-1)` is nan, an overflow is inf) where Python's `/` and `math` raise; floor, ceil, trunc
and rint keep the sign of a zero; min and max propagate nan; a sum adds in numpy's pairwise
order. A constant folds to the value it gave on numpy arrays, except `tanh`, which is the C
library's here and numpy's own SIMD code there (they can differ in the last bit).

The commands that only compile (`check`, `translate`, `inspect`) never import numpy. Code that
computes with arrays (the runtime, the reference renderer) converts at its door:
`np.asarray(value)` gives the array of the value's shape and kind (`Value.__array__`), and
`to_numpy` turns a default holding structs (dicts and tuples of Values) into arrays.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Iterator
from typing import Any

Number = bool | int | float

BOOL, INT, FLOAT = "b", "i", "f"  # the kinds: numpy's dtype.kind letters for bool, int, float
_PYTHON: dict[str, Callable[[Any], Number]] = {BOOL: bool, INT: int, FLOAT: float}
_DTYPES = {BOOL: "bool", INT: "int64", FLOAT: "float64"}
_ORDER = {BOOL: 0, INT: 1, FLOAT: 2}  # promotion, as HLSL and numpy promote: bool < int < float


class Value:
    """The components of a constant, flat in HLSL order, with their kind and the shape they
    fill (see the module docstring). Immutable; `np.asarray(value)` is its numpy array.

    >>> Value((1.0, 2.0, 3.0, 4.0), FLOAT, (2, 2)).tolist()
    [[1.0, 2.0], [3.0, 4.0]]
    """

    __slots__ = ("items", "kind", "shape")
    items: tuple[Number, ...]
    kind: str
    shape: tuple[int, ...]

    def __init__(
        self, items: Iterable[Number], kind: str, shape: tuple[int, ...] | None = None
    ) -> None:
        items = tuple(items)
        if shape is not None and math.prod(shape) != len(items):
            raise ValueError(f"{len(items)} components do not fill the shape {shape}")
        object.__setattr__(self, "items", items)
        object.__setattr__(self, "kind", kind)
        object.__setattr__(self, "shape", (len(items),) if shape is None else shape)

    def __setattr__(self, name: str, value: Any) -> None:
        raise AttributeError(f"a Value is immutable (cannot set {name!r})")

    def __reduce__(self) -> tuple[Any, ...]:
        # pickle and copy rebuild it through __init__ (setting its slots is refused)
        return (Value, (self.items, self.kind, self.shape))

    @classmethod
    def scalar(cls, item: Number) -> Value:
        """A one-component value of shape (), its kind that of the Python number."""
        return cls((item,), kind_of_number(item), ())

    @classmethod
    def zeros(cls, shape: tuple[int, ...]) -> Value:
        """Float zeros filling `shape` (what a parameter without an initializer holds)."""
        return cls((0.0,) * math.prod(shape), FLOAT, shape)

    @property
    def size(self) -> int:
        return len(self.items)

    @property
    def ndim(self) -> int:
        return len(self.shape)

    def reshape(self, shape: tuple[int, ...]) -> Value:
        """The same components filling another shape of as many."""
        return Value(self.items, self.kind, shape)

    def flat(self) -> Value:
        """The components as a vector of shape (size,)."""
        return self if self.shape == (self.size,) else Value(self.items, self.kind)

    def promoted(self, kind: str) -> Value:
        """The components in a larger kind (bool to int or float, int to float), as numpy
        converts them when an operation mixes kinds."""
        if kind == self.kind:
            return self
        if _ORDER[kind] < _ORDER[self.kind]:
            raise TypeError(f"{self.kind!r} components are not promoted to {kind!r}")
        convert = _PYTHON[kind]
        return Value([convert(x) for x in self.items], kind, self.shape)

    def element(self, index: int) -> Value:
        """Element `index` along the first axis: an array's element, a matrix's row, a vector's
        component (shape ())."""
        if not self.shape:
            raise TypeError("a scalar Value has no elements")
        length = self.shape[0]
        if index < 0:
            index += length
        if not 0 <= index < length:
            raise IndexError(f"index {index} is outside a Value of {length} elements")
        step = math.prod(self.shape[1:])
        return Value(self.items[index * step : (index + 1) * step], self.kind, self.shape[1:])

    def __getitem__(self, index: int) -> Value:
        return self.element(index)

    def __len__(self) -> int:
        if not self.shape:
            raise TypeError("len() of a scalar Value")
        return self.shape[0]

    def __iter__(self) -> Iterator[Value]:
        return (self.element(i) for i in range(len(self)))

    def item(self) -> Number:
        """The one component of a one-component value."""
        if self.size != 1:
            raise ValueError(f"a Value of {self.size} components is not one number")
        return self.items[0]

    def __float__(self) -> float:
        return float(self.item())

    def tolist(self) -> Any:
        """As numpy's `tolist`: the number for shape (), else nested lists by the shape."""
        if not self.shape:
            return self.items[0]
        return _nest(list(self.items), self.shape)

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Value):
            return NotImplemented
        return (self.items, self.kind, self.shape) == (other.items, other.kind, other.shape)

    def __hash__(self) -> int:
        return hash((self.items, self.kind, self.shape))

    def __repr__(self) -> str:
        kind = "" if self.kind == FLOAT else f", kind={self.kind!r}"
        return f"Value({self.tolist()!r}{kind})"

    def __array__(self, dtype: Any = None, copy: Any = None) -> Any:
        """The numpy array of the value's shape (bool, int64 or float64 by its kind)."""
        import numpy as np  # only code that computes with arrays asks for one

        array = np.array(self.items, dtype=_DTYPES[self.kind]).reshape(self.shape)
        return array if dtype is None else array.astype(dtype, copy=False)


def _nest(items: list[Number], shape: tuple[int, ...]) -> list[Any]:
    if len(shape) == 1:
        return items
    step = math.prod(shape[1:])
    return [_nest(items[i * step : (i + 1) * step], shape[1:]) for i in range(shape[0])]


def kind_of_number(item: Number) -> str:
    """The kind a Python number has: bool, int or float."""
    return BOOL if isinstance(item, bool) else INT if isinstance(item, int) else FLOAT


def common_kind(*values: Value) -> str:
    """The kind an operation of these values computes in: the largest of bool < int < float."""
    return max((v.kind for v in values), key=_ORDER.__getitem__)


def as_value(data: Any) -> Value:
    """A Value from what the runtime holds: a numpy array or scalar of any dtype (without
    importing numpy here), or Python numbers and nested lists of them; kinds as numpy infers
    them (a bool array is bool, integer dtypes are int, the rest float)."""
    if isinstance(data, Value):
        return data
    dtype = getattr(data, "dtype", None)
    if dtype is not None:
        kind = {"b": BOOL, "i": INT, "u": INT}.get(dtype.kind, FLOAT)
        convert = _PYTHON[kind]
        items = data.reshape(-1).tolist()
        return Value([convert(x) for x in items], kind, tuple(data.shape))
    shape, items = _flattened(data)
    kind = common_kind(*(Value.scalar(x) for x in items)) if items else FLOAT
    return Value([_PYTHON[kind](x) for x in items], kind, shape)


def _flattened(data: Any) -> tuple[tuple[int, ...], list[Number]]:
    if isinstance(data, bool | int | float):
        return (), [data]
    parts = [_flattened(item) for item in data]
    shapes = {shape for shape, _ in parts}
    if len(shapes) > 1:
        raise ValueError("nested lists of different lengths are not a value")
    inner = shapes.pop() if shapes else ()
    return (len(parts), *inner), [x for _, items in parts for x in items]


def to_numpy(value: Any) -> Any:
    """A model value with numpy arrays for its Values: a Value becomes its array, a struct's
    dict and an array of structs' tuple keep their form, anything else is returned as is."""
    if isinstance(value, Value):
        return value.__array__()
    if isinstance(value, dict):
        return {key: to_numpy(item) for key, item in value.items()}
    if isinstance(value, tuple):
        return tuple(to_numpy(item) for item in value)
    return value


# ---- numpy's int64 arithmetic on Python ints -------------------------------------------------

INT64_MIN = -(2**63)


def wrap(n: int) -> int:
    """`n` as an int64 holds it: numpy's integer arithmetic wraps around at 64 bits."""
    if INT64_MIN <= n < 2**63:
        return n
    return (n - INT64_MIN) % 2**64 + INT64_MIN


def int_divide(a: int, b: int) -> int:
    """a / b toward zero, as C divides (b is not 0), computed as numpy computes
    `abs(a) // abs(b) * sign(a) * sign(b)` on int64."""
    quotient = wrap(abs(a)) // wrap(abs(b))
    return wrap(wrap(quotient * _int_sign(a)) * _int_sign(b))


def int_remainder(a: int, b: int) -> int:
    """C's remainder, with the sign of the dividend (b is not 0), as numpy's int64 fmod."""
    remainder = abs(a) % abs(b)
    return -remainder if a < 0 else remainder


def _int_sign(n: int) -> int:
    return (n > 0) - (n < 0)


def int64_cast(x: float) -> int:
    """numpy's `astype(int64)` of a float on x86: toward zero; nan, infinities and values
    outside int64 all give INT64_MIN (HLSL's conversion is `constfold.as_kind`, not this)."""
    if not math.isfinite(x) or not -(2.0**63) <= x < 2.0**63:
        return INT64_MIN
    return int(x)


# ---- numpy's float64 arithmetic on Python floats ---------------------------------------------

_NAN = math.nan
_INF = math.inf


def divide(a: float, b: float) -> float:
    """a / b in IEEE arithmetic: a division by zero is ±inf (nan for 0 / 0), not an error."""
    try:
        return a / b
    except ZeroDivisionError:
        if a != a or a == 0:
            return _NAN
        return math.copysign(_INF, a) * math.copysign(1.0, b)


def fmod(a: float, b: float) -> float:
    """C's fmod (the sign of the dividend); nan where C gives nan (b = 0, an infinite a)."""
    if b == 0 or math.isinf(a):
        return _NAN
    return math.fmod(a, b)


def power(a: float, b: float) -> float:
    """C's pow: inf on overflow, nan for a negative base and a fraction, ±inf for 0 to a
    negative power."""
    try:
        return math.pow(a, b)
    except OverflowError:
        return -_INF if a < 0 and _is_odd(b) else _INF
    except ValueError:
        if a == 0:  # a negative power of zero
            return math.copysign(_INF, a) if _is_odd(b) else _INF
        return _NAN


def _is_odd(x: float) -> bool:
    return math.isfinite(x) and x.is_integer() and x % 2 == 1


def _keep_zero_sign(result: float, x: float) -> float:
    # numpy's floor/ceil/trunc/rint return -0.0 for a negative input that rounds to zero.
    return math.copysign(result, x) if result == 0 else result


def floor(x: float) -> float:
    return _keep_zero_sign(float(math.floor(x)), x) if math.isfinite(x) else x


def ceil(x: float) -> float:
    return _keep_zero_sign(float(math.ceil(x)), x) if math.isfinite(x) else x


def trunc(x: float) -> float:
    return _keep_zero_sign(float(math.trunc(x)), x) if math.isfinite(x) else x


def rint(x: float) -> float:
    """Round half to even, as numpy's rint (and HLSL's round on D3D10-class hardware)."""
    return _keep_zero_sign(float(round(x)), x) if math.isfinite(x) else x


def sign(x: float) -> float:
    if x != x:
        return x
    return 1.0 if x > 0 else -1.0 if x < 0 else 0.0


def minimum(a: float, b: float) -> float:
    """numpy's minimum: nan if either is nan; of two equal values (0.0, -0.0), the second."""
    return a if a < b or a != a else b


def maximum(a: float, b: float) -> float:
    return a if a > b or a != a else b


def clip(x: float, low: float, high: float) -> float:
    """numpy's clip: `x` itself when inside (nan and -0.0 included)."""
    x = low if x < low else x
    return high if x > high else x


def total(items: list[float]) -> float:
    """The sum of float64 components in numpy's order (`np.sum`: pairwise, in blocks of 8)."""
    return 0.0 + _pairwise(items)


def _pairwise(items: list[float]) -> float:
    n = len(items)
    if n < 8:
        result = -0.0
        for x in items:
            result += x
        return result
    if n > 128:
        half = n // 2
        half -= half % 8
        return _pairwise(items[:half]) + _pairwise(items[half:])
    lanes = items[:8]
    end = n - n % 8
    for start in range(8, end, 8):
        lanes = [lane + x for lane, x in zip(lanes, items[start : start + 8], strict=True)]
    result = ((lanes[0] + lanes[1]) + (lanes[2] + lanes[3])) + (
        (lanes[4] + lanes[5]) + (lanes[6] + lanes[7])
    )
    for x in items[end:]:
        result += x
    return result


def _ieee(
    function: Callable[[float], float], error: Callable[[float], float]
) -> Callable[[float], float]:
    """`function` (a `math` one) with `error(x)` as its value where `math` raises (domain
    errors and overflow), as the IEEE result numpy gives."""

    def computed(x: float) -> float:
        try:
            return function(x)
        except (ValueError, OverflowError):
            return error(x)

    return computed


def _nan(x: float) -> float:
    return _NAN


def _log_error(x: float) -> float:
    return -_INF if x == 0 else _NAN  # log(0) is -inf, log of a negative number nan


def _overflow(x: float) -> float:
    return _INF


sqrt = _ieee(math.sqrt, _nan)
sin = _ieee(math.sin, _nan)  # of an infinity
cos = _ieee(math.cos, _nan)
tan = _ieee(math.tan, _nan)
asin = _ieee(math.asin, _nan)  # outside [-1, 1]
acos = _ieee(math.acos, _nan)
atan = math.atan
atan2 = math.atan2
sinh = _ieee(math.sinh, lambda x: math.copysign(_INF, x))
cosh = _ieee(math.cosh, _overflow)
tanh = math.tanh
exp = _ieee(math.exp, _overflow)
exp2 = _ieee(math.exp2, _overflow)
log = _ieee(math.log, _log_error)
log2 = _ieee(math.log2, _log_error)
log10 = _ieee(math.log10, _log_error)
radians = math.radians
degrees = math.degrees
