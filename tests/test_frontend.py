"""Parser and type checker: the constructs effect files use, HLSL's conversion rules, and
located diagnostics."""

from __future__ import annotations

import importlib
from typing import Any

import pytest

from fxcompat import ast
from fxcompat.astbuild import ToAst
from fxcompat.diagnostics import Code, FxError
from fxcompat.lalr import BuildingLark, open_grammar
from fxcompat.parse import parse
from fxcompat.preprocess import preprocess
from fxcompat.source import SourceFile
from fxcompat.typecheck import TypedModule, check
from tests.corpus_layout import CORPUS, ROOT, area_of


def module(text: str) -> ast.Module:
    return parse(preprocess(SourceFile("t.fx", text)))


def typed(text: str) -> TypedModule:
    return check(module(text))


def body_exprs(tm: TypedModule, function: str) -> list[Any]:
    info = tm.function(function)
    assert info is not None
    return [s.expr for s in info.decl.body.stmts if isinstance(s, ast.ExprStmt)]  # type: ignore[union-attr]


def test_parser_builds_every_construct_of_an_effect_file() -> None:
    m = module(
        """
        struct VSOut { float4 p : POSITION; nointerpolation float2 t : TEXCOORD0; };
        static const float k[2] = {1, 2.5f};
        float4 g : DIFFUSE < string UIName = "Tint"; float UIMin = 0.0; > = 1;
        texture T; sampler S = sampler_state { texture = <T>; AddressU = Clamp; };
        VSOut f(in VSOut s, uniform int n = 3) {
            VSOut o = (VSOut)0;
            for (int i = 0; i < n; i++) { o.p += s.p * k[i]; if (i > 1) break; else continue; }
            [unroll] while (n > 0) n--;
            do { o.t.xy = s.t.yx; } while (false);
            return o;
        }
        technique10 Tech < int x = 1; > {
            pass { VertexShader = compile vs_3_0 f(2); PixelShader = NULL;
                   ZEnable = true; ColorWriteEnable = Red | Green; }
        }
        """
    )
    kinds = [type(d).__name__ for d in m.decls]
    assert kinds == [
        "StructDecl",
        "DeclStmt",
        "DeclStmt",
        "DeclStmt",
        "DeclStmt",
        "FunctionDecl",
        "Technique",
    ]
    struct = m.decls[0]
    assert isinstance(struct, ast.StructDecl)
    assert struct.fields[1].modifiers == ("nointerpolation",)
    g = m.decls[2].decls[0]  # type: ignore[union-attr]
    assert g.semantic == "DIFFUSE" and [a.name for a in g.annotations] == ["UIName", "UIMin"]
    technique = m.decls[-1]
    assert isinstance(technique, ast.Technique) and technique.keyword == "technique10"
    compile_ = technique.passes[0].states[0].value
    assert isinstance(compile_, ast.CompileShader) and compile_.profile == "vs_3_0"


def test_struct_cast_needs_the_struct_to_be_a_type_name() -> None:
    m = module("struct S { float a; }; float f() { S s = (S)0; return s.a; }")
    decl = m.decls[1].body.stmts[0].decls[0]  # type: ignore[union-attr]
    assert isinstance(decl.init, ast.Cast) and decl.init.type.name == "S"


def test_spans_point_into_the_original_file() -> None:
    m = module("\n\nfloat4 PS() : COLOR0\n{\n    return 1;\n}\n")
    function = m.decls[0]
    assert isinstance(function, ast.FunctionDecl)
    ret = function.body.stmts[0]  # type: ignore[union-attr]
    assert (ret.span.file, ret.span.line, ret.span.col) == ("t.fx", 5, 5)


@pytest.mark.parametrize(
    "source, line, col, text",
    [
        ("float4 x = 1\nfloat y;", 2, 1, "unexpected 'float'"),
        ("float f() { return 1; ", 1, 22, "unexpected end of file"),
        ("float f() { return @; }", 1, 20, "unexpected character '@'"),
    ],
)
def test_syntax_errors_are_x3000_at_the_offending_token(
    source: str, line: int, col: int, text: str
) -> None:
    with pytest.raises(FxError) as info:
        module(source)
    (diagnostic,) = info.value.diagnostics
    assert diagnostic.code is Code.SYNTAX
    assert (diagnostic.span.line, diagnostic.span.col) == (line, col)  # type: ignore[union-attr]
    assert text in diagnostic.message


# ---- implicit conversions, as DESIGN §3 states them -----------------------------------------

CONVERSION_CASES = [
    # (statement inside a function with locals v4, v3, m44, m33, s, i), expected warnings
    ("v3 = v4;", ["X3206"]),
    ("v4 = s;", []),
    ("s = dot(v4, v3);", ["X3206"]),
    ("v4 = mul(v3, m44);", ["X3206"]),
    ("v3 = mul(v3, m33);", []),
    ("v4 = mul(m44, v4);", []),
    ("m33 = (float3x3)m44;", []),
    ("m33 = m44;", ["X3206"]),
    ("s = i;", []),
    ("v4 = saturate(dot(v3, v3));", []),
    ("i = s;", ["X3205"]),
    ("i = 2.0;", []),
    ("i = 2.5;", ["X3205"]),
    ("s = d;", ["X3205"]),
    ("d = s;", []),
    ("i = v4;", ["X3206", "X3205"]),
]

PRELUDE = "float4 v4; float3 v3; float4x4 m44; float3x3 m33; float s; int i; double d;"


@pytest.mark.parametrize("statement, warnings", CONVERSION_CASES)
def test_implicit_conversions_warn_as_fxc_does(statement: str, warnings: list[str]) -> None:
    tm = typed(f"void f() {{ {PRELUDE} {statement} }}")
    assert [w.code.value for w in tm.warnings] == warnings


def test_checker_makes_conversions_explicit() -> None:
    tm = typed(f"void f() {{ {PRELUDE} v3 = v4; v4 = s; }}")
    first, second = body_exprs(tm, "f")
    assert isinstance(first.value, ast.Convert) and first.value.to == "float3"
    assert isinstance(second.value, ast.Convert) and second.value.to == "float4"


def test_mul_result_shapes() -> None:
    tm = typed(f"void f() {{ {PRELUDE} mul(v3, m44); mul(m44, v4); mul(m44, m44); mul(v4, v4); }}")
    types = [str(tm.type_of(e)) for e in body_exprs(tm, "f")]
    assert types == ["float4", "float4", "float4x4", "float"]


@pytest.mark.parametrize(
    "statement, code, message",
    [
        ("x = 1;", Code.UNDECLARED, "undeclared identifier 'x'"),
        ("m44 = v3;", Code.TYPE_MISMATCH, "cannot implicitly convert from 'float3' to 'float4x4'"),
        ("v4.xq = 1;", Code.BAD_SWIZZLE, "invalid subscript 'xq'"),
        ("s = frobnicate(s);", Code.UNDECLARED, "undeclared identifier 'frobnicate'"),
        ("abort();", Code.UNSUPPORTED, "'abort' is not supported"),
        ("s = dot(m44, v4);", Code.NO_MATCHING_OVERLOAD, "dot: expects a vector"),
    ],
)
def test_semantic_errors_are_located_and_plain(statement: str, code: Code, message: str) -> None:
    with pytest.raises(FxError) as info:
        typed(f"void f() {{ {PRELUDE}\n {statement} }}")
    (diagnostic,) = info.value.diagnostics
    assert diagnostic.code is code and message in diagnostic.message
    assert diagnostic.span is not None and diagnostic.span.line == 2


def test_several_errors_are_reported_in_one_run() -> None:
    with pytest.raises(FxError) as info:
        typed("void f() { a = 1; b = 2; float c = d; }")
    assert [d.message for d in info.value.diagnostics] == [
        "undeclared identifier 'a'",
        "undeclared identifier 'b'",
        "undeclared identifier 'd'",
    ]


@pytest.mark.parametrize(
    "source, message",
    [
        (  # a global, by prefix
            "float3 CameraPosition;\nfloat4 f() { return float4(CameraPos, 1); }",
            "undeclared identifier 'CameraPos' (did you mean 'CameraPosition'?)",
        ),
        (  # a parameter, differing only in case
            "float f(float lightAmount) { return lightamount; }",
            "undeclared identifier 'lightamount' (did you mean 'lightAmount'?)",
        ),
        (  # a local, one letter off
            "float f() { float shininess = 2; return shinyness; }",
            "undeclared identifier 'shinyness' (did you mean 'shininess'?)",
        ),
        (  # a user function
            "float Tone(float x) { return x * x; }\nfloat f() { return Tne(0.5); }",
            "undeclared identifier 'Tne' (did you mean 'Tone'?)",
        ),
        (  # an intrinsic
            "float3 f(float3 v) { return normalise(v); }",
            "undeclared identifier 'normalise' (did you mean 'normalize'?)",
        ),
        (  # a struct member
            "struct VSIn { float2 TexCoord : TEXCOORD0; };\n"
            "float2 f(VSIn input) { return input.Texcoord; }",
            "'VSIn' has no member 'Texcoord' (did you mean 'TexCoord'?)",
        ),
        (  # a local of another function is not visible, so not suggested
            "float f() { float total = 1; return total; }\nfloat g() { return totl; }",
            "undeclared identifier 'totl'",
        ),
    ],
)
def test_a_misspelt_name_gets_a_did_you_mean_hint(source: str, message: str) -> None:
    with pytest.raises(FxError) as info:
        typed(source)
    assert [d.message for d in info.value.diagnostics] == [message]


def test_assigning_a_uniform_warns_and_assigning_a_constant_is_an_error() -> None:
    # fxc's backwards-compatibility mode (/Gec): the function works on a copy.
    tm = typed("float4x4 World; void f() { World[0] = 1; World[1] = 2; }")
    (warning,) = tm.warnings
    assert (warning.code.value, warning.span.col) == ("X3025", 28)
    assert "'World' is assigned to" in warning.message
    f = tm.function("f")
    assert f is not None and [s.name for s in tm.globals_written(f)] == ["World"]
    with pytest.raises(FxError, match="cannot assign to 'World': it is const"):
        typed("const float4x4 World; void f() { World[0] = 1; }")


def test_locals_shadow_globals_of_the_same_name() -> None:
    tm = typed("float4x4 View; float3 f() { float3 View = 1; return View; }")
    (ret,) = [s for s in tm.function("f").decl.body.stmts if isinstance(s, ast.Return)]  # type: ignore[union-attr]
    assert str(tm.type_of(ret.value)) == "float3"


def test_grammar_has_no_conflicts_or_terminal_collisions() -> None:
    from lark import Lark

    # strict=True (with interegular installed) refuses shift/reduce conflicts and regex
    # collisions that lark would otherwise resolve silently.
    Lark.open_from_package(
        "fxcompat", "fx.lark", ("grammar",), parser="lalr", lexer="contextual", strict=True
    )


def test_dangling_else_binds_to_the_nearest_if() -> None:
    m = module(
        "float f(float a, float b) { if (a > 0) if (b > 0) return 1; else return 2; return 3; }"
    )
    outer = m.decls[0].body.stmts[0]  # type: ignore[union-attr]
    assert isinstance(outer, ast.If) and outer.otherwise is None
    assert isinstance(outer.then, ast.If) and isinstance(outer.then.otherwise, ast.Return)


def test_binary_operators_follow_c_precedence_and_associativity() -> None:
    m = module(
        "float f(int a, int b, int c) {"
        " return a + b * c << 1 < a == b & c ^ a | b && c || a - b - c; }"
    )
    ret = m.decls[0].body.stmts[0].value  # type: ignore[union-attr]

    def shape(e: Any) -> Any:
        if isinstance(e, ast.BinaryOp):
            return (e.op, shape(e.left), shape(e.right))
        return e.ident if isinstance(e, ast.Name) else e.value

    assert shape(ret) == (
        "||",
        (
            "&&",
            (
                "|",
                (
                    "^",
                    ("&", ("==", ("<", ("<<", ("+", "a", ("*", "b", "c")), 1), "a"), "b"), "c"),
                    "a",
                ),
                "b",
            ),
            "c",
        ),
        ("-", ("-", "a", "b"), "c"),
    )


def test_increment_compound_assignment_and_casts_lex_apart_from_binary_operators() -> None:
    m = module(
        "struct S { float a; }; float f(float x) {"
        " int i = 0; i++; i <<= 2; x += 1; S s = (S)0; return (float)i - x; }"
    )
    stmts = m.decls[1].body.stmts  # type: ignore[union-attr]
    assert isinstance(stmts[1].expr, ast.PostfixOp)
    assert (stmts[2].expr.op, stmts[3].expr.op) == ("<<=", "+=")
    assert isinstance(stmts[4].decls[0].init, ast.Cast)
    ret = stmts[5].value
    assert isinstance(ret, ast.BinaryOp) and isinstance(ret.left, ast.Cast)


def test_several_syntax_errors_are_reported_in_one_run() -> None:
    source = (
        "float4 PS() : COLOR0\n{\n    float4 c = float4(1, 0, 0, 1)\n    return c;\n}\n"
        "float g() { return 1 }\n"
        "float h() { float x = ; return x; }\n"
    )
    with pytest.raises(FxError) as info:
        module(source)
    where = [(d.span.line, d.span.col) for d in info.value.diagnostics]  # type: ignore[union-attr]
    assert where == [(4, 5), (6, 22), (7, 23)]
    assert all(d.code is Code.SYNTAX for d in info.value.diagnostics)


def test_recovery_does_not_invent_errors_after_a_bad_character() -> None:
    with pytest.raises(FxError) as info:
        module("float f() { return @; }\nfloat g() { return 2; }\n")
    assert len(info.value.diagnostics) == 1


def test_ten_thousand_nested_parentheses_are_a_located_error_quickly() -> None:
    from tests.timing import within

    source = "float4 x = " + "(" * 10_000 + "1" + ")" * 10_000 + ";\n"
    normal_map = (ROOT / "effects" / "NormalMap.fx").read_text(encoding="utf-8")
    # Less than parsing the lecture's effect 20 times (measured: a fifth of one parse).
    with within(20, lambda: module(normal_map)):
        with pytest.raises(FxError, match="nested deeper than 256 levels") as info:
            module(source)
    assert info.value.diagnostics[0].span.col == 12 + 256  # type: ignore[union-attr]


def test_a_very_long_operator_chain_type_checks_as_fxc_takes_it() -> None:
    # The stages walk a chain in a loop: its length is no nesting.
    source = "float f(float a) { return " + " + ".join(["a"] * 30_000) + "; }\n"
    tm = typed(source)
    value = tm.module.decls[0].body.stmts[0].value
    assert str(tm.type_of(value)) == "float"
    leaf, operators = ast.left_chain(value)
    assert isinstance(leaf, ast.Name) and len(operators) == 29_999


def test_an_oversized_effect_is_refused() -> None:
    with pytest.raises(FxError, match="fxcompat reads at most 1024 KiB"):
        module("float x;\n" * 150_000)


def _outcome(parser: Any, path: Any) -> Any:
    """The module with every node's span, or the error text, of one corpus case."""
    parsing = importlib.import_module("fxcompat.parse")
    try:
        pre = preprocess(path, include_dirs=[area_of(path)])
        built = parsing._parse_with(parser, pre)
    except FxError as exc:
        return str(exc)
    return built, [(type(n).__name__, n.span) for n in ast.walk(built)]


def test_compiled_parser_builds_exactly_what_pure_lark_builds() -> None:
    pytest.importorskip("lark_cython")
    parsing = importlib.import_module("fxcompat.parse")
    compiled, pure = parsing._parser(compiled=True), parsing._parser(compiled=False)
    cases = sorted(CORPUS.rglob("*.fx"))
    assert len(cases) > 100
    for path in cases:
        assert _outcome(compiled, path) == _outcome(pure, path), path


def test_a_statement_span_covers_its_keyword_and_semicolon() -> None:
    # lark drops keywords and punctuation before a rule's builder runs; spans still hold them.
    m = module("float f(float a)\n{\n    if (a > 0) return (a + 1) * 2;\n    return a;\n}\n")
    if_, ret = m.decls[0].body.stmts  # type: ignore[attr-defined]
    assert (if_.span.line, if_.span.col, if_.span.end_col) == (3, 5, 35)
    assert (ret.span.line, ret.span.col, ret.span.end_col) == (4, 5, 14)
    assert (if_.then.span.col, if_.then.span.end_col) == (16, 35)


def test_a_grammar_rule_without_a_builder_is_caught_when_the_parser_is_made() -> None:
    class Incomplete(ToAst):
        def builders(self) -> dict[str, Any]:
            return {k: v for k, v in super().builders().items() if k != "int_literal"}

    with pytest.raises(TypeError, match="'int_literal'"):
        open_grammar(BuildingLark, False, transformer=Incomplete())


# ---- fxc's letter-case rules ---------------------------------------------------------------

CASED_EFFECT = (
    "{type} Tint;\nfloat4 PS() : COLOR0 {{ return 1; }}\n{technique} T {{ {pass} P {{}} }}"
)
SPELLINGS = {
    "technique": ("Technique", "TECHNIQUE", "tEchnique"),
    "pass": ("Pass", "PASS", "pAsS"),
    "type": ("Texture", "TEXTURE", "Texture2D", "TEXTURE2D", "textureCube", "String", "STRING"),
}


@pytest.mark.parametrize(
    ("word", "spelling"), [(word, s) for word, spellings in SPELLINGS.items() for s in spellings]
)
def test_the_effect_frameworks_words_take_any_case(word: str, spelling: str) -> None:
    words = {"type": "texture", "technique": "technique", "pass": "pass", word: spelling}
    tm = typed(CASED_EFFECT.format(**words))
    assert "Tint" in tm.globals and len(tm.module.decls) == 3


@pytest.mark.parametrize(
    ("source", "message"),
    [
        ("Sampler S;", "undeclared type 'Sampler' (did you mean 'sampler'?)"),
        ("Float4 V;", "undeclared type 'Float4' (did you mean 'float4'?)"),
        (
            "sampler S = Sampler_State { };",
            "syntax error: unexpected '{', expected '(' or ',' or ';' or '=' (did you mean "
            "'sampler_state'? this keyword is case-sensitive)",
        ),
        (
            "float4 f() { Return float4(1, 1, 1, 1); }",
            "syntax error: unexpected '(', expected ',' or ':' or ';' or '=' (did you mean "
            "'return'? this keyword is case-sensitive)",
        ),
        (  # `Return x;` declares a local x of type Return
            "float f() { Return x; return 1; }",
            "undeclared type 'Return' (did you mean 'return'? this keyword is case-sensitive)",
        ),
    ],
)
def test_hlsl_words_keep_their_case_and_the_error_names_the_keyword(
    source: str, message: str
) -> None:
    with pytest.raises(FxError) as info:
        typed(source)
    assert [d.message for d in info.value.diagnostics][:1] == [message]
