"""Flat lists of any length: long operator chains and long blocks compile, translate and
evaluate right, in time and memory linear in their length.

fxc takes a sum of thousands of terms and a function of tens of thousands of statements
(generated code has both); fxcompat once copied a repetition's children at every reduction
(quadratic) and recursed once per term of a chain (refused as "nested too deeply" from 600
terms). Each case here asserts what the user gets: the translation, and the value computed.
"""

from __future__ import annotations

import re

import numpy as np
import pytest

from fxcompat import ast
from fxcompat.compiler import compile_effect
from fxcompat.reference import evaluate_function
from fxcompat.source import SourceFile
from fxcompat.typecheck import TypedModule
from tests.timing import within

TECHNIQUE = "technique T { pass P { PixelShader = compile ps_3_0 PS(); } }\n"


def _sum_effect(terms: int, constants: int) -> str:
    """A pixel shader summing `terms` reads of x, and a constant sum 1 + 2 + ... + constants."""
    reads = " + ".join(["x"] * terms)
    numbers = " + ".join(str(i) for i in range(1, constants + 1))
    return (
        "float Scale;\n"
        f"float Sum(float x) {{ return {reads}; }}\n"
        f"int Total() {{ return {numbers}; }}\n"
        "float4 PS(float2 uv : TEXCOORD0) : COLOR0\n"
        "{ return float4(Sum(uv.x) * Scale, Total(), 0, 1); }\n" + TECHNIQUE
    )


def _compiled(source: str, name: str) -> tuple[str, TypedModule]:
    """The pass's fragment shader and the checked module of `source`."""
    compiled = compile_effect(SourceFile(name, source), all_variants=True)
    (only,) = compiled.translation.passes
    return only.fragment, compiled.typed


def _check_sum(terms: int, constants: int) -> None:
    glsl, typed = _compiled(_sum_effect(terms, constants), f"sum{terms}.fx")
    # The chain prints flat, left to right, as HLSL groups it: no parentheses added.
    (reads,) = re.findall(r"return (x(?: \+ x)*);", glsl)
    assert reads.count("+") == terms - 1
    (numbers,) = re.findall(r"return (1 \+ 2 \+ [0-9 +]*);", glsl)
    assert numbers == " + ".join(str(i) for i in range(1, constants + 1))
    # The reference evaluator computes the same sums.
    x = np.array([0.5, 1.0, 2.0])
    value, _, _ = evaluate_function(typed, "Sum", [x])
    np.testing.assert_allclose(value, x * terms, rtol=1e-9)
    total, _, _ = evaluate_function(typed, "Total", [])
    assert int(np.asarray(total).ravel()[0]) == constants * (constants + 1) // 2
    # `--stage parse` prints each chain flat: a line per operator and operand, not a level.
    tree = ast.dump(typed.module)
    assert tree.count("BinaryOp chain") == 2
    assert tree.count("op: '+'") == terms - 1 + constants - 1
    assert max(len(line) for line in tree.splitlines()) < 100


def test_a_600_term_sum_translates_and_sums_every_term() -> None:
    _check_sum(600, 600)  # refused as "nested too deeply" before the chains were walked in loops


def test_a_10000_term_sum_translates_and_sums_every_term() -> None:
    _check_sum(10_000, 700)


def test_a_long_chain_keeps_cs_precedence_and_the_parentheses_it_needs() -> None:
    terms = 1000
    chain = " - ".join(f"(x - {i}) * 2" for i in range(terms))
    source = f"float F(float x) {{ return {chain}; }}\n"
    source += "float4 PS(float2 uv : TEXCOORD0) : COLOR0 { return F(uv.x); }\n" + TECHNIQUE
    glsl, typed = _compiled(source, "chain.fx")
    (body,) = re.findall(r"return (\(x - 0\.0\) \* 2\.0 - .*);", glsl)
    assert body.count("(x - ") == terms
    x = np.array([1.5])
    value, _, _ = evaluate_function(typed, "F", [x])
    expected = (x - 0) * 2 - sum((x - i) * 2 for i in range(1, terms))
    np.testing.assert_allclose(value, expected, rtol=1e-9)


def _statements_effect(count: int) -> str:
    body = "".join(f"    s += x * {i % 7};\n" for i in range(count))
    return (
        f"float Add(float x)\n{{\n    float s = 0;\n{body}    return s;\n}}\n"
        "float4 PS(float2 uv : TEXCOORD0) : COLOR0 { return Add(uv.x); }\n" + TECHNIQUE
    )


@pytest.mark.slow
def test_a_20000_statement_function_compiles_translates_and_runs() -> None:
    count = 20_000
    source = _statements_effect(count)
    small = _statements_effect(count // 20)
    # Linear work: twenty times the statements cost about twenty times as much (measured:
    # 15-22 times, the fixed costs shrinking in proportion); a copy of the block per
    # reduction made it several hundred times.
    with within(80, lambda: _compiled(small, "small.fx")):
        glsl, typed = _compiled(source, "block.fx")
    assert len(re.findall(r"^\s+s \+= x \* \d\.0;$", glsl, re.M)) == count
    add = typed.function("Add")
    assert add is not None and add.decl.body is not None
    assert len(add.decl.body.stmts) == count + 2
    x = np.array([1.0, 0.25])
    value, _, _ = evaluate_function(typed, "Add", [x])
    np.testing.assert_allclose(value, x * sum(i % 7 for i in range(count)))
