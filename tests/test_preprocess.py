"""Tests for the preprocessor stage (`fxcompat.preprocess`)."""

from __future__ import annotations

import importlib
import time
from pathlib import Path

import pytest

from fxcompat.diagnostics import Code, Diagnostic, FxError
from fxcompat.preprocess import Preprocessed, preprocess
from fxcompat.source import SourceFile

# The package exports a function named like this module, so fetch the module itself.
pp_module = importlib.import_module("fxcompat.preprocess")


def run(text: str, **options: object) -> Preprocessed:
    return preprocess(SourceFile("main.fx", text), **options)  # type: ignore[arg-type]


def lines(text: str, **options: object) -> list[str]:
    return run(text, **options).text.split("\n")[:-1]


def failure(source: SourceFile | str | Path, **options: object) -> Diagnostic:
    if isinstance(source, str) and "\n" in source:
        source = SourceFile("main.fx", source)
    with pytest.raises(FxError) as info:
        preprocess(source, **options)  # type: ignore[arg-type]
    return info.value.diagnostics[0]


def write(root: Path, files: dict[str, str]) -> None:
    for name, text in files.items():
        path = root / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)


# --- comments, splicing, output shape ---


def test_comments_become_spaces_keeping_columns_and_line_count() -> None:
    text = 'float a; // note\nfloat /* x */ b;\nint c; /* start\n   still */ int d;\ns = "//no";\n'
    out = run(text)
    assert out.text.split("\n")[:-1] == [
        "float a;        ",
        "float         b;",
        "int c;         ",
        " " * len("   still */") + " int d;",
        's = "//no";',
    ]
    assert [o.line for o in out.line_map.origins] == [1, 2, 3, 4, 5]
    assert not any(o.expanded for o in out.line_map.origins)


def test_unchanged_lines_keep_tabs_and_spacing_exactly() -> None:
    text = "\tfloat4  x\t= 1;   \n"
    assert run(text).text == text


def test_line_continuation_joins_lines_and_pads_with_blank_lines() -> None:
    out = run("#define LONG 1 + \\\n  2\nint x = LONG;\n")
    assert out.text == "\n\nint x = 1 + 2;\n"
    assert [o.line for o in out.line_map.origins] == [1, 2, 3]


def test_unclosed_block_comment_is_an_error_at_its_start() -> None:
    diag = failure("int a;\n  /* never closed\nint b;\n")
    assert diag.span is not None and (diag.span.line, diag.span.col) == (2, 3)
    assert "never closed" in diag.message


# --- object-like macros ---


def test_object_macros_expand_on_identifier_boundaries_only() -> None:
    text = '#define N 4\n#define f 9\nfloat v[N]; int NN = N; s = "N"; x = 1.0f;\n'
    assert lines(text)[2] == 'float v[4]; int NN = 4; s = "N"; x = 1.0f;'
    assert run(text).line_map.origin(3).expanded


def test_macro_is_not_reexpanded_inside_its_own_expansion() -> None:
    text = "#define X Y + 1\n#define Y X * 2\n#define SELF SELF SELF\nX; SELF;\n"
    assert lines(text)[3] == "X * 2 + 1; SELF SELF;"


def test_expansion_never_pastes_tokens_together() -> None:
    text = "#define NEG -1\n#define EMPTY\nint y = -NEG; a-EMPTY-b;\n"
    assert lines(text)[2] == "int y = - -1; a- -b;"


def test_undef_removes_a_macro_and_empty_defines_expand_to_nothing() -> None:
    text = "#define A 1\n#undef A\nA\n#define E\n[E]\n"
    assert lines(text)[2:] == ["A", "", "[]"]


def test_predefined_macros_and_user_defines_override_them() -> None:
    assert lines("FXCOMPAT OPENGL GLSL MGFX\n") == ["1 1 1 1"]
    assert lines("MGFX EXTRA [EMPTY]\n", defines={"MGFX": "0", "EXTRA": "x+1", "EMPTY": ""}) == [
        "0 x+1 []"
    ]


def test_invalid_define_name_from_the_api_is_an_error() -> None:
    diag = failure("x\n", defines={"A B": "1"})
    assert diag.code is Code.OPTION and "'A B'" in diag.message


def test_line_and_file_macros_give_the_original_position() -> None:
    out = lines("\n\nint l = __LINE__;\nstring f = __FILE__;\n")
    assert out[2:] == ["int l = 3;", 'string f = "main.fx";']


def test_function_like_macro_is_reported_unsupported_at_its_name() -> None:
    diag = failure("float a;\n#define SQR(x) ((x) * (x))\n")
    assert diag.code is Code.UNSUPPORTED
    assert "function-like macro 'SQR'" in diag.message and "not supported yet" in diag.message
    assert diag.span is not None and (diag.span.file, diag.span.line, diag.span.col) == (
        "main.fx",
        2,
        9,
    )


def test_macro_with_space_before_paren_is_object_like() -> None:
    assert lines("#define P (1)\nP\n")[1] == "(1)"


def test_doubling_macro_bomb_is_an_error_and_fast() -> None:
    defs = ["#define A0 x"] + [f"#define A{i} A{i - 1} A{i - 1}" for i in range(1, 41)]
    start = time.perf_counter()
    diag = failure("\n".join([*defs, "A40;", ""]))
    assert time.perf_counter() - start < 3
    assert diag.code is Code.PREPROCESSOR and "'A40'" in diag.message
    assert diag.span is not None and diag.span.line == 42


# --- conditionals ---


def test_ifdef_and_ifndef_pick_the_right_branch() -> None:
    text = "#ifdef GLSL\nyes\n#else\nno\n#endif\n#ifndef GLSL\nno2\n#else\nyes2\n#endif\n"
    assert [line for line in lines(text) if line] == ["yes", "yes2"]
    assert len(lines(text)) == 10


def test_if_with_defined_and_comparison() -> None:
    text = "#if defined(A) && B > 2\nbig\n#else\nsmall\n#endif\n"
    assert "big" in lines(text, defines={"A": "", "B": "3"})
    assert "small" in lines(text, defines={"A": "", "B": "2"})
    assert "small" in lines(text, defines={"B": "5"})
    assert "big" in lines("#if defined A\nbig\n#endif\n", defines={"A": "0"})


def test_elif_takes_the_first_true_branch_only() -> None:
    text = "#if V == 1\none\n#elif V == 2\ntwo\n#elif V >= 2\nmore\n#else\nother\n#endif\n"
    picked = {v: [s for s in lines(text, defines={"V": v}) if s] for v in ("1", "2", "3", "0")}
    assert picked == {"1": ["one"], "2": ["two"], "3": ["more"], "0": ["other"]}


def test_inactive_branches_skip_nested_groups_and_other_directives() -> None:
    text = "#if 0\n#if 1\n#error no\n#endif\n#bogus\n#elif 1/0\n#endif\nend\n"
    with pytest.raises(FxError):
        run(text)  # the #elif is evaluated, since no branch was taken
    text = "#if 0\n#if 1\n#error no\n#endif\n#bogus\n#else\nend\n#endif\n"
    assert [s for s in lines(text) if s] == ["end"]


@pytest.mark.parametrize(
    ("expression", "value"),
    [
        ("1 + 2 * 3 == 7", 1),
        ("(1 + 2) * 3", 9),
        ("-7 / 2 == -3 && -7 % 2 == -1", 1),
        ("0x10 == 16 && 010 == 8 && 10u == 10", 1),
        ("1 << 4 >> 2", 4),
        ("~0 == -1 && !0 && !5 == 0", 1),
        ("3 > 2 ? 5 : 1/0", 5),
        ("0 && 1/0", 0),
        ("1 || 1 % 0", 1),
        ("UNKNOWN_NAME == 0", 1),
        ("(6 & 3) | (1 ^ 3)", 2 | 2),
        ("1 < 2 && 2 <= 2 && 3 >= 4 - 1 && 2 != 3", 1),
        ("__LINE__ == 1", 1),
    ],
)
def test_if_expression_values(expression: str, value: int) -> None:
    out = lines(f"#if ({expression}) == {value}\nyes\n#endif\n")
    assert out[1] == "yes"


@pytest.mark.parametrize(
    ("expression", "words"),
    [
        ("1 / 0", "division by zero"),
        ("1 +", "ends where a value"),
        ("(1", "expected ')'"),
        ("1.5", "integers only"),
        ("1 2", "unexpected '2'"),
        ('"s"', "unexpected"),
        ("defined", "needs a macro name"),
        ("1 << 99", "shift count"),
        ("", "needs an expression"),
    ],
)
def test_bad_if_expressions_are_located_errors(expression: str, words: str) -> None:
    diag = failure(f"int a;\n#if {expression}\n#endif\n")
    assert diag.code is Code.PREPROCESSOR and words in diag.message
    assert diag.span is not None and diag.span.line == 2


def test_deeply_nested_if_expression_is_an_error_not_a_crash() -> None:
    diag = failure("#if " + "(" * 5000 + "1" + ")" * 5000 + "\n#endif\n")
    assert "nested too deeply" in diag.message


def test_unbalanced_endif_is_an_error() -> None:
    diag = failure("int a;\n  #endif\n")
    assert "'#endif' without a matching '#if'" in diag.message
    assert diag.span is not None and (diag.span.line, diag.span.col) == (2, 3)


def test_missing_endif_points_at_the_open_if() -> None:
    diag = failure("#ifdef A\n#endif\n#if 1\nint a;\n")
    assert "'#if' has no matching '#endif'" in diag.message
    assert diag.span is not None and diag.span.line == 3


def test_else_after_else_and_elif_after_else_are_errors() -> None:
    assert "after the '#else'" in failure("#if 1\n#else\n#else\n#endif\n").message
    assert "after the '#else'" in failure("#if 1\n#else\n#elif 1\n#endif\n").message


# --- other directives ---


def test_error_directive_reports_its_text() -> None:
    diag = failure("#ifndef SHADER_MODEL\n#error SHADER_MODEL must be set\n#endif\n")
    assert diag.code is Code.USER_ERROR_DIRECTIVE
    assert "SHADER_MODEL must be set" in diag.message
    assert diag.span is not None and diag.span.line == 2


def test_pragma_lines_are_kept_verbatim() -> None:
    assert lines("#pragma pack_matrix(row_major) // c\n") == ["#pragma pack_matrix(row_major)     "]


def test_line_directive_renames_and_renumbers_following_lines() -> None:
    out = run('a\n#line 100 "gen.fx"\nb\nc\n#line 7\nd\n')
    origins = out.line_map.origins
    assert [(o.source.name, o.line) for o in (origins[2], origins[3], origins[5])] == [
        ("gen.fx", 100),
        ("gen.fx", 101),
        ("gen.fx", 7),
    ]
    assert lines('#line 50 "x.fx"\n__LINE__ __FILE__\n') == ["", '50 "x.fx"']


def test_unknown_directive_is_a_located_error() -> None:
    diag = failure("int a;\n#warning careful\n")
    assert "unknown preprocessor directive '#warning'" in diag.message
    assert diag.span is not None and diag.span.line == 2


# --- files and includes ---


def test_path_input_reads_the_file(tmp_path: Path) -> None:
    write(tmp_path, {"a.fx": "float x;\n"})
    out = preprocess(tmp_path / "a.fx")
    assert out.text == "float x;\n"
    assert out.files[0].name == str(tmp_path / "a.fx")


def test_missing_main_file_is_an_error_naming_it(tmp_path: Path) -> None:
    diag = failure(str(tmp_path / "nope.fx"))
    assert diag.code is Code.INCLUDE_NOT_FOUND and "nope.fx" in diag.message


def test_include_relative_to_including_file_maps_lines_back(tmp_path: Path) -> None:
    write(
        tmp_path,
        {
            "main.fx": 'int a;\n#include "sub/common.fxh"\nint b;\n',
            "sub/common.fxh": '#define K 3\nfloat k = K;\n#include "more.fxh"\n',
            "sub/more.fxh": "float m;\n",
        },
    )
    out = preprocess(tmp_path / "main.fx")
    assert out.text == "int a;\n\nfloat k = 3;\nfloat m;\nint b;\n"
    names = [Path(o.source.name).name for o in out.line_map.origins]
    assert names == ["main.fx", "common.fxh", "common.fxh", "more.fxh", "main.fx"]
    assert [o.line for o in out.line_map.origins] == [1, 1, 2, 1, 3]
    assert [Path(f.name).name for f in out.files] == ["main.fx", "common.fxh", "more.fxh"]
    span = out.line_map.span(3, 7)
    assert (Path(span.file).name, span.line, span.col) == ("common.fxh", 2, 7)


def test_include_found_through_include_dirs_in_order(tmp_path: Path) -> None:
    write(
        tmp_path,
        {
            "fx/main.fx": "#include <lib.fxh>\nend\n",
            "inc1/other.fxh": "",
            "inc2/lib.fxh": "from_inc2\n",
            "inc3/lib.fxh": "from_inc3\n",
        },
    )
    dirs = [tmp_path / "inc1", tmp_path / "inc2", tmp_path / "inc3"]
    out = preprocess(tmp_path / "fx" / "main.fx", include_dirs=dirs)
    assert out.text == "from_inc2\nend\n"
    assert out.line_map.origin(1).source.name.endswith("lib.fxh")
    assert out.line_map.origin(2).source.name.endswith("main.fx")


def test_missing_include_says_where_it_looked(tmp_path: Path) -> None:
    write(tmp_path, {"main.fx": 'int a;\n  #include "x.fxh"\n'})
    diag = failure(tmp_path / "main.fx", include_dirs=[tmp_path / "inc"])
    assert diag.code is Code.INCLUDE_NOT_FOUND
    assert "cannot open include file 'x.fxh'" in diag.message and "inc" in diag.message
    assert diag.span is not None and (diag.span.line, diag.span.col) == (2, 12)
    assert diag.span.file.endswith("main.fx")


def test_absolute_include_is_refused(tmp_path: Path) -> None:
    write(tmp_path, {"lib.fxh": "x\n", "main.fx": f'#include "{tmp_path / "lib.fxh"}"\n'})
    diag = failure(tmp_path / "main.fx")
    assert "absolute include path" in diag.message and "not allowed" in diag.message


def test_include_escaping_the_sandbox_is_refused(tmp_path: Path) -> None:
    write(tmp_path, {"secret.fxh": "x\n", "fx/main.fx": '#include "../secret.fxh"\n'})
    diag = failure(tmp_path / "fx" / "main.fx")
    assert "'../secret.fxh' leads outside" in diag.message
    assert diag.span is not None and diag.span.line == 1


def test_dotdot_that_stays_inside_an_include_dir_is_allowed(tmp_path: Path) -> None:
    write(tmp_path, {"fx/main.fx": '#include "..\\\\inc\\\\a.fxh"\n', "inc/a.fxh": "ok\n"})
    out = preprocess(tmp_path / "fx" / "main.fx", include_dirs=[tmp_path / "inc"])
    assert out.text == "ok\n"


def test_include_cycle_is_an_error(tmp_path: Path) -> None:
    write(tmp_path, {"main.fx": '#include "a.fxh"\n', "a.fxh": '#include "b.fxh"\n'})
    write(tmp_path, {"b.fxh": '\n#include "a.fxh"\n'})
    diag = failure(tmp_path / "main.fx")
    assert "include cycle" in diag.message and "a.fxh" in diag.message
    assert diag.span is not None and diag.span.file.endswith("b.fxh") and diag.span.line == 2


def test_include_guards_and_pragma_once_stop_repeats(tmp_path: Path) -> None:
    write(
        tmp_path,
        {
            "main.fx": '#include "g.fxh"\n#include "g.fxh"\n#include "o.fxh"\n#include "o.fxh"\n',
            "g.fxh": "#ifndef G\n#define G\nguarded\n#endif\n",
            "o.fxh": "#pragma once\nonce\n",
        },
    )
    out = preprocess(tmp_path / "main.fx")
    assert [s for s in out.text.split("\n") if s and not s.startswith("#")] == ["guarded", "once"]


def test_include_depth_is_bounded(tmp_path: Path) -> None:
    write(tmp_path, {f"f{i}.fxh": f'#include "f{i + 1}.fxh"\n' for i in range(40)})
    diag = failure(tmp_path / "f0.fxh")
    assert "nested more than 32 deep" in diag.message


def test_repeated_includes_are_bounded_by_output_size(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setattr(pp_module, "MAX_OUTPUT_LINES", 1000)
    files = {f"f{i}.fxh": f'#include "f{i + 1}.fxh"\n#include "f{i + 1}.fxh"\n' for i in range(30)}
    write(tmp_path, {**files, "f30.fxh": "x\n"})
    diag = failure(tmp_path / "f0.fxh")
    assert "grows past 1000 lines" in diag.message


def test_include_name_may_come_from_a_macro(tmp_path: Path) -> None:
    write(tmp_path, {"main.fx": '#define HEADER "h.fxh"\n#include HEADER\n', "h.fxh": "h\n"})
    assert preprocess(tmp_path / "main.fx").text == "\nh\n"


def test_source_file_includes_resolve_from_its_name(tmp_path: Path) -> None:
    write(tmp_path, {"h.fxh": "from_h\n"})
    source = SourceFile(str(tmp_path / "virtual.fx"), '#include "h.fxh"\n')
    assert preprocess(source).text == "from_h\n"


def test_include_through_a_symlink_leaving_the_sandbox_is_refused(tmp_path: Path) -> None:
    write(tmp_path, {"outside/secret.fxh": "x\n", "fx/main.fx": '#include "link.fxh"\n'})
    try:
        (tmp_path / "fx" / "link.fxh").symlink_to(tmp_path / "outside" / "secret.fxh")
    except OSError:
        pytest.skip("symlinks are not available here")
    assert "leads outside" in failure(tmp_path / "fx" / "main.fx").message


def test_directives_in_inactive_branches_do_nothing(tmp_path: Path) -> None:
    write(tmp_path, {"main.fx": '#if 0\n#include "missing.fxh"\n#define X 1\n#endif\nX\n'})
    assert preprocess(tmp_path / "main.fx").text == "\n\n\n\nX\n"


def test_file_macro_names_the_included_file(tmp_path: Path) -> None:
    write(tmp_path, {"main.fx": '#include "h.fxh"\n__FILE__\n', "h.fxh": "__FILE__ __LINE__\n"})
    out = preprocess(tmp_path / "main.fx").text.split("\n")
    assert out[0].endswith('h.fxh" 1') and out[1].endswith('main.fx"')


def test_windows_line_endings_count_as_one_line_each() -> None:
    out = run("#define A 1\r\nA\r\n// c\r\nB\r\n")
    assert out.text == "\n1\n    \nB\n"
    assert [o.line for o in out.line_map.origins] == [1, 2, 3, 4]


def test_empty_input_still_has_a_line_origin() -> None:
    out = run("")
    assert out.text == "" and out.line_map.origin(1).line == 1


def test_error_renders_with_location_and_caret(tmp_path: Path) -> None:
    write(tmp_path, {"main.fx": 'int a;\n  #include "x.fxh"\n'})
    with pytest.raises(FxError) as info:
        preprocess(tmp_path / "main.fx")
    first, source_line, caret = str(info.value).split("\n")
    assert first.endswith("main.fx(2,12): error X1507: " + info.value.diagnostics[0].message)
    assert source_line.strip() == '#include "x.fxh"' and caret.strip() == "^"


@pytest.mark.parametrize(
    ("line", "words"),
    [
        ("#define", "needs a name"),
        ("#define 3x 1", "must be an identifier, not '3x'"),
        ("#define defined 1", "'defined' cannot be a macro name"),
        ("#define CAT a ## b", "token pasting"),
        ("#undef", "needs a macro name"),
        ("#ifdef\n#endif", "needs a macro name"),
        ("#include", "expects a file name"),
        ('#include "a.fxh" junk', "unexpected 'junk'"),
        ('#include ""', "is empty"),
        ('#include "a\0b"', "NUL character"),
        ("#line x", "needs a line number"),
        ("# 12", "expected a directive name"),
    ],
)
def test_malformed_directives_are_located_errors(line: str, words: str) -> None:
    diag = failure(f"int a;\n{line}\n")
    assert words in diag.message
    assert diag.span is not None and diag.span.line == 2


def test_main_path_with_nul_is_an_error_not_a_crash() -> None:
    assert failure("bad\0name.fx").code is Code.INCLUDE_NOT_FOUND
