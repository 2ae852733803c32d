"""HLSL's math intrinsics on lane arrays, by HLSL's definitions rather than GLSL's.

One function per intrinsic name in `typecheck/intrinsics.py` that computes a value from its
arguments (texture reads, derivatives, `clip` and the out-parameter forms `sincos`, `modf`,
`frexp` need the evaluator and live there). The checker has already converted every argument
to the matched overload's parameter type, so each function sees operands of one shape.

Where HLSL or IEEE leave a value undefined the reference defines it, and says so here and in
`docs/reference.md`:

- `saturate(NaN)` is 0 (D3D10's rule, which the GLSL path's `fx_saturate` also follows);
- `normalize(0)` is the zero vector (GLSL leaves it undefined; llvmpipe gives NaN), other
  vectors x / length(x), NaN where a component is NaN or infinite;
- `pow(0, 0)` is 1, `pow(0, y < 0)` is +inf, `pow(x < 0, y)` is NaN (HLSL's documented
  table; GLSL leaves them undefined), a NaN operand gives NaN, the rest is exp2(y * log2(x));
- `min`/`max`/`clamp` return the other operand when one is NaN (D3D10), `sign(NaN)` is 0;
- `refract` past the critical angle is the zero vector (as both languages define);
- `noise` (texture shaders only) is gradient noise of fxcompat's own permutation
  (`reference/noise.py`): D3DX's character, not its values;
- everything else is IEEE: `x / 0` is +-inf, `0 / 0`, `sqrt(-1)`, `log(-1)` are NaN,
  `rsqrt(0)` is +inf. The renderer reports NaN reaching a position or a colour.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from fxcompat.records import record
from fxcompat.reference.noise import noise
from fxcompat.reference.values import NDArray, cast_kind
from fxcompat.types import Kind, Scalar, Type, Vector


@record(frozen=True, slots=True)
class Operands:
    # One intrinsic call: its argument values, their (converted) types, the result type and
    # the evaluator's float dtype.
    args: tuple[NDArray, ...]
    types: tuple[Type, ...]
    result: Type
    float_dtype: type[np.floating[Any]]


Implementation = Callable[[Operands], NDArray]


def _unary(fn: Callable[[NDArray], NDArray]) -> Implementation:
    return lambda o: np.asarray(fn(o.args[0]))


def _saturate(x: NDArray) -> NDArray:
    return np.where(x > 0, np.minimum(x, 1), 0).astype(x.dtype)


def _frac(x: NDArray) -> NDArray:
    return np.asarray(x - np.floor(x))


def _sign(o: Operands) -> NDArray:
    x = o.args[0]
    if x.dtype == np.uint32:
        return np.asarray((x > 0).astype(x.dtype))
    return np.asarray(((x > 0).astype(np.int8) - (x < 0).astype(np.int8)).astype(x.dtype))


def _abs(o: Operands) -> NDArray:
    x = o.args[0]
    return x if x.dtype == np.uint32 else np.asarray(np.abs(x))


def _pow(o: Operands) -> NDArray:
    # HLSL's table: NaN for x < 0, 1 for y == 0 (x >= 0, pow(0, 0) included), 0 or +inf at
    # x == 0; elsewhere its definition exp2(y * log2(x)) in IEEE arithmetic, so a NaN operand
    # gives NaN and pow(1, +-inf) is NaN (inf * 0), as on the GLSL path.
    x, y = o.args
    regular = np.exp2(y * np.log2(np.where(x > 0, x, 1)))
    at_zero = np.where(y > 0, 0.0, np.inf)
    out = np.where(x > 0, regular, np.where(x == 0, at_zero, np.nan))
    out = np.where((y == 0) & (x >= 0), 1.0, out)
    return np.asarray(np.where(np.isnan(y), np.nan, out), x.dtype)


def _rsqrt(x: NDArray) -> NDArray:
    return np.asarray(1 / np.sqrt(x))


def _clamp(o: Operands) -> NDArray:
    x, low, high = o.args
    return np.asarray(np.fmin(np.fmax(x, low), high))


def _step(o: Operands) -> NDArray:
    edge, x = o.args
    return np.asarray((x >= edge).astype(x.dtype))


def _lerp(o: Operands) -> NDArray:
    a, b, t = o.args
    return np.asarray(a + t * (b - a))


def _smoothstep(o: Operands) -> NDArray:
    a, b, x = o.args
    t = _saturate(np.asarray((x - a) / (b - a)))
    return np.asarray(t * t * (3 - 2 * t))


def _ldexp(o: Operands) -> NDArray:
    x, e = o.args
    return np.asarray(x * np.exp2(e))


def _isfinite(o: Operands) -> NDArray:
    # GLSL's fx_isfinite compares with FLT_MAX, so a double beyond float's range is not finite.
    return np.asarray(np.abs(o.args[0]) <= np.finfo(np.float32).max)


def _truth_reduce(reduce: Callable[..., Any]) -> Implementation:
    def fn(o: Operands) -> NDArray:
        x = np.asarray(o.args[0])
        flat = x.reshape(x.shape[0], -1) != 0
        return np.asarray(reduce(flat, axis=1))

    return fn


def _lit(o: Operands) -> NDArray:
    n_dot_l, n_dot_h, m = o.args
    lanes = max(a.shape[0] for a in o.args)
    specular = np.where(
        (n_dot_l < 0) | (n_dot_h < 0),
        0.0,
        _pow(Operands((n_dot_h, m), (), o.result, o.float_dtype)),
    )
    out = np.ones((lanes, 4), dtype=o.float_dtype)
    out[:, 1] = np.maximum(n_dot_l, 0)
    out[:, 2] = specular
    return out


def _dst(o: Operands) -> NDArray:
    a, b = o.args
    lanes = max(a.shape[0], b.shape[0])
    out = np.ones((lanes, 4), dtype=o.float_dtype)
    out[:, 1] = a[:, 1] * b[:, 1]
    out[:, 2] = a[:, 2]
    out[:, 3] = b[:, 3]
    return out


def _to_ubyte4(o: Operands) -> NDArray:
    # fxc's scaling of a D3DCOLOR's BGRA bytes: (c.zyxw * 255.001953), truncated.
    c = o.args[0]
    return cast_kind(np.asarray(c[:, [2, 1, 0, 3]] * 255.001953), Kind.INT, o.float_dtype)


# ---- geometry ------------------------------------------------------------------------------


def _dot(o: Operands) -> NDArray:
    a, b = o.args
    if a.ndim == 1:
        return np.asarray(a * b)
    return np.asarray(np.sum(a * b, axis=-1))


def _length(x: NDArray) -> NDArray:
    if x.ndim == 1:
        return np.asarray(np.abs(x))
    return np.asarray(np.sqrt(np.sum(x * x, axis=-1)))


def _normalize(o: Operands) -> NDArray:
    # x / length(x), HLSL's definition, except that a zero vector stays zero (what D3D9's
    # nrm gives, 0 * rsq(0) being 0 there); NaN and infinite components give NaN.
    x = o.args[0]
    length = _length(x) if x.ndim == 1 else _length(x)[..., None]
    zero = length == 0
    return np.asarray(np.where(zero, 0, x / np.where(zero, 1, length)).astype(x.dtype))


def _cross(o: Operands) -> NDArray:
    a, b = np.broadcast_arrays(*o.args)
    return np.asarray(np.cross(a, b))


def _reflect(o: Operands) -> NDArray:
    i, n = o.args
    d = _dot(Operands((n, i), (), o.result, o.float_dtype))
    return np.asarray(i - 2 * (d[..., None] if i.ndim > 1 else d) * n)


def _refract(o: Operands) -> NDArray:
    i, n, eta = o.args
    d = _dot(Operands((n, i), (), o.result, o.float_dtype))
    k = 1 - eta * eta * (1 - d * d)

    def grow(v: NDArray) -> NDArray:
        return v[..., None] if i.ndim > 1 else v

    bent = grow(eta) * i - grow(eta * d + np.sqrt(np.maximum(k, 0))) * n
    return np.asarray(np.where(grow(k) < 0, 0, bent).astype(i.dtype))


def _faceforward(o: Operands) -> NDArray:
    n, i, ng = o.args
    d = _dot(Operands((ng, i), (), o.result, o.float_dtype))
    return np.asarray(np.where((d[..., None] if n.ndim > 1 else d) < 0, n, -n))


def _distance(o: Operands) -> NDArray:
    a, b = o.args
    return _length(np.asarray(a - b))


def mul(a: NDArray, b: NDArray, ta: Type, tb: Type) -> NDArray:
    """HLSL `mul`: a row vector on the left, a column vector on the right, matrices as rows;
    a scalar scales, two vectors give their dot product. Shapes are the checker's."""
    if isinstance(ta, Scalar) or isinstance(tb, Scalar):
        pa = a.reshape(a.shape + (1,) * (b.ndim - a.ndim)) if isinstance(ta, Scalar) else a
        pb = b.reshape(b.shape + (1,) * (a.ndim - b.ndim)) if isinstance(tb, Scalar) else b
        return np.asarray(pa * pb)
    if isinstance(ta, Vector) and isinstance(tb, Vector):
        return np.asarray(np.sum(a * b, axis=-1))
    if isinstance(ta, Vector):
        return np.asarray(np.matmul(a[:, None, :], b)[:, 0, :])
    if isinstance(tb, Vector):
        return np.asarray(np.matmul(a, b[:, :, None])[:, :, 0])
    return np.asarray(np.matmul(a, b))


def _mul(o: Operands) -> NDArray:
    return mul(o.args[0], o.args[1], o.types[0], o.types[1])


def _transpose(o: Operands) -> NDArray:
    return np.ascontiguousarray(np.swapaxes(o.args[0], 1, 2))


def _determinant(o: Operands) -> NDArray:
    m = o.args[0]
    return np.asarray(np.linalg.det(m.astype(np.float64)).astype(m.dtype))


def _binary(fn: Callable[[NDArray, NDArray], Any]) -> Implementation:
    return lambda o: np.asarray(fn(o.args[0], o.args[1]))


MATH: dict[str, Implementation] = {
    "sin": _unary(np.sin),
    "cos": _unary(np.cos),
    "tan": _unary(np.tan),
    "asin": _unary(np.arcsin),
    "acos": _unary(np.arccos),
    "atan": _unary(np.arctan),
    "sinh": _unary(np.sinh),
    "cosh": _unary(np.cosh),
    "tanh": _unary(np.tanh),
    "exp": _unary(np.exp),
    "exp2": _unary(np.exp2),
    "log": _unary(np.log),
    "log2": _unary(np.log2),
    "log10": _unary(np.log10),
    "sqrt": _unary(np.sqrt),
    "rsqrt": _unary(_rsqrt),
    "floor": _unary(np.floor),
    "ceil": _unary(np.ceil),
    "round": _unary(np.rint),  # HLSL rounds halves to even (GLSL's roundEven)
    "trunc": _unary(np.trunc),
    "frac": _unary(_frac),
    "radians": _unary(np.radians),
    "degrees": _unary(np.degrees),
    "saturate": _unary(_saturate),
    "abs": _abs,
    "sign": _sign,
    "min": _binary(np.fmin),
    "max": _binary(np.fmax),
    "clamp": _clamp,
    "pow": _pow,
    "fmod": _binary(np.fmod),  # C's: truncated, the sign of the dividend
    "atan2": _binary(np.arctan2),
    "step": _step,
    "lerp": _lerp,
    "smoothstep": _smoothstep,
    "ldexp": _ldexp,
    "isnan": _unary(np.isnan),
    "isinf": _unary(np.isinf),
    "isfinite": _isfinite,
    "any": _truth_reduce(np.any),
    "all": _truth_reduce(np.all),
    "lit": _lit,
    "dst": _dst,
    "D3DCOLORtoUBYTE4": _to_ubyte4,
    "dot": _dot,
    "cross": _cross,
    "length": lambda o: _length(o.args[0]),
    "distance": _distance,
    "normalize": _normalize,
    "reflect": _reflect,
    "refract": _refract,
    "faceforward": _faceforward,
    "mul": _mul,
    "transpose": _transpose,
    "determinant": _determinant,
    "noise": lambda o: np.asarray(noise(o.args[0]), dtype=o.float_dtype),
}
