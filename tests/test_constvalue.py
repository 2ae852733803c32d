"""Constant folding in plain Python computes what numpy computes on float64 and int64: the
math intrinsics and operators at their edges (zeros of either sign, infinities, nan, overflow,
the int64 limits), compared bit for bit with numpy's ufuncs; and a folded default reaches the
runtime as the numpy array it always was."""

from __future__ import annotations

import math
import pickle
from collections.abc import Callable
from typing import Any

import numpy as np
import pytest

from fxcompat import ast
from fxcompat.compiler import compile_effect
from fxcompat.constfold import constant_value
from fxcompat.constvalue import BOOL, FLOAT, INT, Value, as_value, to_numpy, total
from fxcompat.runtime import Effect
from tests.conftest import ROOT

SPECIAL = [0.0, -0.0, 0.5, -0.5, 1.0, -1.0, 2.5, -2.5, 3.0, 1e-310, 1e300, -1e300, 709.8, -745.2]
SPECIAL += [math.inf, -math.inf, math.nan, 2.0**62, -(2.0**63), 1e19]
FLOATS = SPECIAL + np.random.default_rng(11).normal(0, 30, 200).tolist()
INTS = [0, 1, -1, 2, -7, 31, 32, 33, 2**31, 2**62, -(2**62), 2**63 - 1, -(2**63)]

# The numpy each intrinsic used to be folded with: the definition the Python folding keeps.
UNARY: dict[str, Callable[[Any], Any]] = {
    "abs": np.abs, "sqrt": np.sqrt, "rsqrt": lambda x: 1.0 / np.sqrt(x), "sin": np.sin,
    "cos": np.cos, "tan": np.tan, "asin": np.arcsin, "acos": np.arccos, "atan": np.arctan,
    "sinh": np.sinh, "cosh": np.cosh, "exp": np.exp, "exp2": np.exp2, "log": np.log,
    "log2": np.log2, "log10": np.log10, "floor": np.floor, "ceil": np.ceil, "trunc": np.trunc,
    "round": np.rint, "frac": lambda x: x - np.floor(x), "sign": np.sign,
    "radians": np.radians, "degrees": np.degrees,
    "saturate": lambda x: np.where(np.isnan(x), 0.0, np.clip(x, 0.0, 1.0)),
}  # fmt: skip
BINARY: dict[str, Callable[[Any, Any], Any]] = {
    "min": np.minimum, "max": np.maximum, "pow": np.power, "atan2": np.arctan2,
    "fmod": np.fmod, "step": lambda edge, x: (x >= edge).astype(np.float64),
}  # fmt: skip
INT_OPERATORS: dict[str, Callable[[Any, Any], Any]] = {
    "+": np.add, "-": np.subtract, "*": np.multiply, "%": np.fmod,
    "/": lambda a, b: np.abs(a) // np.abs(b) * np.sign(a) * np.sign(b),
    "<<": lambda a, b: np.left_shift(a, b & 31), ">>": lambda a, b: np.right_shift(a, b & 31),
    "&": np.bitwise_and, "|": np.bitwise_or, "^": np.bitwise_xor,
}  # fmt: skip


def number(value: float | int) -> ast.Literal:
    return ast.Literal(value, "float" if isinstance(value, float) else "int", repr(value))


def same_bits(folded: list[Any], expected: list[Any]) -> bool:
    """Equal, nan for nan, and a zero's sign too."""
    return len(folded) == len(expected) and all(
        (a != a and b != b) or (a == b and math.copysign(1, a) == math.copysign(1, b))
        for a, b in zip(folded, expected, strict=True)
    )


def fold(expr: Any) -> list[Any]:
    return list(constant_value(expr).items)


@pytest.mark.parametrize("name", UNARY)
def test_a_math_intrinsic_folds_to_numpys_float64_result(name: str) -> None:
    with np.errstate(all="ignore"):
        expected = UNARY[name](np.array(FLOATS)).tolist()
    folded = [fold(ast.Call(name, (number(x),)))[0] for x in FLOATS]
    assert same_bits(folded, expected)


def test_tanh_is_the_c_librarys_a_few_ulps_from_numpys() -> None:
    # numpy has its own SIMD tanh on x86 (not the C library's, which the folding calls); the
    # two differ in the last bits of some results, as numpy's own differs between CPUs.
    expected = np.tanh(np.array(FLOATS)).tolist()
    folded = [fold(ast.Call("tanh", (number(x),)))[0] for x in FLOATS]
    assert all(
        (a != a and b != b) or abs(a - b) <= 4 * math.ulp(b)
        for a, b in zip(folded, expected, strict=True)
    )


@pytest.mark.parametrize("name", BINARY)
def test_a_two_argument_intrinsic_folds_to_numpys_float64_result(name: str) -> None:
    pairs = [(x, y) for x in SPECIAL for y in SPECIAL]
    with np.errstate(all="ignore"):
        expected = BINARY[name](*np.array(pairs).T).tolist()
    folded = [fold(ast.Call(name, (number(x), number(y))))[0] for x, y in pairs]
    assert same_bits(folded, expected)


@pytest.mark.parametrize("op", ["+", "-", "*", "/"])
def test_float_operators_give_ieee_results_where_python_raises(op: str) -> None:
    pairs = [(x, y) for x in SPECIAL for y in SPECIAL]
    ufunc = {"+": np.add, "-": np.subtract, "*": np.multiply, "/": np.divide}[op]
    with np.errstate(all="ignore"):
        expected = ufunc(*np.array(pairs).T).tolist()
    folded = [fold(ast.BinaryOp(op, number(x), number(y)))[0] for x, y in pairs]
    assert same_bits(folded, expected)


@pytest.mark.parametrize("op", INT_OPERATORS)
def test_int_operators_wrap_at_64_bits_as_numpys_int64(op: str) -> None:
    pairs = [(a, b) for a in INTS for b in INTS if b != 0 or op not in "/%"]
    a, b = np.array(pairs, dtype=np.int64).T
    with np.errstate(all="ignore"):
        expected = INT_OPERATORS[op](a, b).tolist()
    # A literal is at most 2**62 (larger ones are clipped), so the edges come from an env.
    env = {name: Value((value,), INT, ()) for name, value in (("A", 0), ("B", 0))}
    folded = []
    for x, y in pairs:
        env["A"], env["B"] = Value((x,), INT, ()), Value((y,), INT, ())
        (value,) = constant_value(ast.BinaryOp(op, ast.Name("A"), ast.Name("B")), env).items
        folded.append(value)
    assert folded == expected


def test_sums_add_in_numpys_pairwise_order() -> None:
    rng = np.random.default_rng(5)
    for length in [*range(20), 64, 127, 128, 129, 300]:
        values = rng.standard_normal(length) * np.exp(rng.uniform(-30, 30, length))
        assert same_bits([total(values.tolist())], [np.sum(values).item()])
    assert same_bits([total([-0.0, -0.0])], [0.0])


def test_a_value_is_its_numpy_array_in_shape_and_kind() -> None:
    matrix = Value((1.0, 2.0, 3.0, 4.0, 5.0, 6.0), FLOAT, (2, 3))
    array = np.asarray(matrix)
    assert array.dtype == np.float64 and array.shape == (2, 3)
    assert matrix.tolist() == array.tolist() == [[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]]
    assert matrix[1].tolist() == [4.0, 5.0, 6.0] and [row.shape for row in matrix] == [(3,)] * 2
    assert np.asarray(Value((True, False), BOOL)).dtype == np.bool_
    assert as_value(np.array([[1, 2]], dtype=np.int32)) == Value((1, 2), INT, (1, 2))
    assert as_value([[True], [False]]) == Value((True, False), BOOL, (2, 1))
    with pytest.raises(AttributeError):
        matrix.items = ()
    assert pickle.loads(pickle.dumps(matrix)) == matrix  # as results cross worker processes
    struct = to_numpy({"Dir": Value((0.0, 1.0), FLOAT), "On": Value.scalar(1.0)})
    assert isinstance(struct["Dir"], np.ndarray) and struct["On"].shape == ()


def test_the_runtime_holds_a_default_as_a_float64_array() -> None:
    compiled = compile_effect(ROOT / "effects" / "NormalMap.fx")
    default = compiled.model.parameters["LightDirection"].default
    assert isinstance(default, Value) and default.shape == (3,)
    parameter = Effect(compiled).parameters["LightDirection"]  # no GL until something draws
    value = parameter.value
    assert isinstance(value, np.ndarray) and value.dtype == np.float64
    assert value.tolist() == [0.577, -0.577, -0.577]
    assert parameter.value is value  # one array, as the model's default was one
