"""Source text as fxc reads it: lines end at LF, CR LF or a lone CR and nowhere else, so a
backslash continuation from a Windows (CR LF) or classic Mac (CR) editor splices, and the other
characters Python's `str.splitlines` breaks at (form feed, vertical tab, NEL, U+2028, U+2029,
and the file separators) stay inside their line: every later error keeps its line number.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from fxcompat.preprocess import preprocess
from fxcompat.source import SourceFile, split_lines
from tests.hostile.harness import Run, handled, located, run_fxcompat

# A multi-line macro, as a lab's shared header spells it, and an effect that uses it.
EFFECT = """\
#define TINTED(c) \\
    float4((c).rgb * Tint, (c).a)
float3 Tint = float3(1, 0.5, 0.25);
float4 PS(float4 c : COLOR0) : COLOR0
{
    return TINTED(c);
}
technique T { pass P { PixelShader = compile ps_2_0 PS(); } }
"""


def check_run(folder: Path, data: bytes) -> Run:
    (folder / "effect.fx").write_bytes(data)
    return run_fxcompat(["check", "effect.fx"], folder)


@pytest.mark.parametrize("newline", ["\r\n", "\r"], ids=["crlf", "lone-cr"])
def test_a_backslash_continued_define_compiles_with_any_line_end(
    tmp_path: Path, newline: str
) -> None:
    run = check_run(tmp_path, EFFECT.replace("\n", newline).encode("utf-8"))
    handled(run, ok=(0,))
    assert "effect.fx: ok, 1 technique, 1 pass" in run.stdout


@pytest.mark.parametrize(
    "char",
    ["\f", "\v", "\x1c", "\x1d", "\x1e", "\x85", "\u2028", "\u2029"],
    ids=["form-feed", "vertical-tab", "fs", "gs", "rs", "nel", "line-separator", "par-separator"],
)
@pytest.mark.parametrize("encoding", ["utf-8", "latin-1"])
def test_a_comment_with_a_splitlines_break_keeps_later_line_numbers(
    tmp_path: Path, char: str, encoding: str
) -> None:
    if encoding == "latin-1" and ord(char) > 0xFF:
        pytest.skip("not a Latin-1 character")
    text = f"// lighting{char}shading notes\nfloat4 Tint;\nfloat4 Wrong = Missing;\n"
    run = check_run(tmp_path, text.encode(encoding))
    handled(run)
    located(Run(run.status, "", run.stdout))  # check reports on stdout
    assert "effect.fx(3,16): error X3004: undeclared identifier 'Missing'" in run.stdout
    assert "    float4 Wrong = Missing;\n" in run.stdout  # the snippet is that line


@pytest.mark.parametrize("char", ["\f", "\v"], ids=["form-feed", "vertical-tab"])
def test_form_feed_and_vertical_tab_are_whitespace_between_tokens(
    tmp_path: Path, char: str
) -> None:
    text = EFFECT.replace("float3 Tint", f"float3{char}Tint").replace("return", f"{char}return")
    run = check_run(tmp_path, text.encode("utf-8"))
    handled(run, ok=(0,))


def test_a_line_separator_between_tokens_is_an_error_on_its_own_line(tmp_path: Path) -> None:
    run = check_run(tmp_path, "float4 A;\nfloat4\u2028B;\nfloat4 C = Missing;\n".encode())
    handled(run)
    assert "effect.fx(2,7): error X3000: syntax error: unexpected character '\\u2028'" in run.stdout


# --- in-process: the preprocessor and the line splitting it shares ---------------------------


@pytest.mark.parametrize("newline", ["\n", "\r\n", "\r"], ids=["lf", "crlf", "lone-cr"])
def test_splicing_joins_lines_and_keeps_the_line_count(newline: str) -> None:
    text = newline.join(
        ["#define SUM(a, b) \\", "  ((a) + \\ ", "  (b))", "float x = SUM(1, 2);", ""]
    )
    out = preprocess(SourceFile("main.fx", text))
    assert out.text.split("\n")[:-1] == ["", "", "", "float x = ((1) + (2));"]
    assert [origin.line for origin in out.line_map.origins] == [1, 2, 3, 4]


def test_split_lines_breaks_only_at_lf_crlf_and_cr() -> None:
    text = "a\r\nb\rc\nd\fe\vf\x85g\u2028h\u2029i\x1cj\n\n"
    assert split_lines(text) == ["a", "b", "c", "d\fe\vf\x85g\u2028h\u2029i\x1cj", ""]
    assert split_lines("") == [] and split_lines("x") == ["x"] and split_lines("\r") == [""]
    source = SourceFile("s.fx", "one\u2028still one\r\ntwo\rthree")
    assert [source.line(n) for n in (1, 2, 3, 4)] == ["one\u2028still one", "two", "three", ""]
