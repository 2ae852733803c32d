"""Parsing: preprocessed effect text -> `ast.Module`, with spans in the original files.

Owns the lark parser (LALR over `grammar/fx.lark`, compiled by lark_cython where installed),
the builder (`ToAst`) that makes `ast` nodes as the parser reduces, with each rule's extent as
its span, syntax-error recovery, and the mapping of lark's errors to fxc-style `X3000`
diagnostics. A cast `(VSOut)0` parses as `paren_cast`; the checker decides it is a type.
"""

from __future__ import annotations

import functools
import re
import threading
from collections.abc import Callable
from typing import TYPE_CHECKING, Any, TypeGuard

import numpy as np
import numpy.typing as npt
from lark import Lark, Token, Tree
from lark.exceptions import (
    UnexpectedCharacters,
    UnexpectedEOF,
    UnexpectedInput,
    UnexpectedToken,
)
from lark.grammar import Rule, Terminal

from fxcompat import ast
from fxcompat.diagnostics import Code, FxError

if TYPE_CHECKING:
    from fxcompat.preprocess import Preprocessed
from fxcompat.source import LineMap, Span

try:
    import lark_cython as _LARK_CYTHON
except ImportError:  # pure-Python lark gives the same trees, slower
    _LARK_CYTHON = None

# What a token may be: lark's (a str) or lark_cython's (not a str, but str() gives its text).
TOKEN_TYPES: tuple[type, ...] = (Token,) if _LARK_CYTHON is None else (Token, _LARK_CYTHON.Token)


def _is_token(item: Any) -> TypeGuard[Token]:
    return isinstance(item, TOKEN_TYPES)


# Friendlier words for the terminals lark reports as expected.
_TERMINAL_WORDS = {
    "SEMICOLON": "';'",
    "RBRACE": "'}'",
    "LBRACE": "'{'",
    "RPAR": "')'",
    "LPAR": "'('",
    "RSQB": "']'",
    "COMMA": "','",
    "EQUAL": "'='",
    "IDENT": "an identifier",
    "COLON": "':'",
    "MORETHAN": "'>'",
}


def _open(cls: type[Lark], compiled: bool, **options: Any) -> Lark:
    # lark_cython: lark's own lexer and LALR loop, compiled, a third faster; same results.
    plugins = _LARK_CYTHON.plugins if compiled and _LARK_CYTHON is not None else {}
    return cls.open_from_package(
        "fxcompat",
        "fx.lark",
        ("grammar",),
        parser="lalr",
        lexer="contextual",
        maybe_placeholders=True,
        cache=True,
        _plugins=plugins,
        **options,
    )


@functools.cache
def _parser(compiled: bool = True) -> _BuildingLark:
    """The parser that builds the Module while it parses (no lark Tree in between)."""
    builder = ToAst()
    parser = _open(_BuildingLark, compiled, transformer=builder)
    assert isinstance(parser, _BuildingLark)
    parser.builder = builder
    return parser


@functools.cache
def _trial_parser() -> Lark:
    """A pure-Python, tree-building parser for what follows a syntax error: it gives the
    full exception (what was expected: lark_cython cannot say) and runs recovery's trial
    parses, which only ask how far a text parses."""
    return _open(Lark, compiled=False)


MAX_SOURCE_CHARS = 1 << 20  # course effects are tens of KB; a bigger input is a mistake
MAX_NESTING = 256  # brackets; deeper trees would exhaust Python's stack in later stages
MAX_SYNTAX_ERRORS = 10
MAX_RECOVERY_PARSES = 8  # trial parses spent on recovery per file: keeps bad input fast


def parse(pre: Preprocessed) -> ast.Module:
    """Parse preprocessed text into a Module; raises FxError (X3000) on syntax errors.

    After a syntax error the parser recovers where it can (a missing ';' is assumed, or the
    rest of the statement skipped) and goes on, so one run reports up to MAX_SYNTAX_ERRORS.
    """
    return _parse_with(_parser(), pre)


def _parse_with(parser: _BuildingLark, pre: Preprocessed) -> ast.Module:
    _check_size(pre)
    with parser.lock:  # the builder holds this parse's line map
        parser.builder.line_map = pre.line_map
        try:
            module, errors = _parse_recovering(parser, pre)
        except RecursionError:
            raise _too_deep(pre) from None
    if errors:
        raise FxError(d for e in errors for d in e.diagnostics)
    assert isinstance(module, ast.Module)
    return module


def _check_size(pre: Preprocessed) -> None:
    first = pre.line_map.span(1, 1)
    if len(pre.text) > MAX_SOURCE_CHARS:
        message = (
            f"the effect is {len(pre.text) // 1024} KiB after preprocessing; fxcompat reads at "
            f"most {MAX_SOURCE_CHARS // 1024} KiB"
        )
        raise FxError.at(Code.SYNTAX, message, first)
    text = pre.text
    if text.count("(") + text.count("[") + text.count("{") <= MAX_NESTING:
        return  # too few brackets to nest that deep: skip the scan
    depth = _bracket_depths(text)
    if depth.size and depth.max() > MAX_NESTING:
        offset = int(np.argmax(depth > MAX_NESTING))
        line = pre.text.count("\n", 0, offset) + 1
        col = offset - (pre.text.rfind("\n", 0, offset) + 1) + 1
        message = f"brackets nested deeper than {MAX_NESTING} levels"
        raise FxError.at(Code.SYNTAX, message, pre.line_map.span(line, col))


def _bracket_depths(text: str) -> npt.NDArray[np.int64]:
    """Running nesting depth of ( [ { at every character (vectorized; inputs can be large)."""
    codes = np.frombuffer(text.encode("latin-1", "replace"), dtype=np.uint8)
    steps = np.isin(codes, _OPENERS).astype(np.int64) - np.isin(codes, _CLOSERS)
    return np.cumsum(steps)


_OPENERS = np.frombuffer(b"([{", dtype=np.uint8)
_CLOSERS = np.frombuffer(b")]}", dtype=np.uint8)


def _too_deep(pre: Preprocessed) -> FxError:
    return FxError.at(Code.SYNTAX, "an expression is nested too deeply to process",
                      pre.line_map.span(1, 1))  # fmt: skip


def _parse_recovering(parser: Lark, pre: Preprocessed) -> tuple[Any, list[FxError]]:
    text: str | None = pre.text
    errors: list[FxError] = []
    budget = [MAX_RECOVERY_PARSES]
    while text is not None:
        try:
            return _unboxed(parser.parse(text)), errors
        except UnexpectedInput:
            exc = _trial_error(text)
            errors.append(_syntax_error(exc, pre))
            more = len(errors) < MAX_SYNTAX_ERRORS
            text = _recovered(_trial_parser(), text, exc, budget) if more else None
        except FxError as exc:  # a builder's error (a bad literal) after recovered syntax errors
            if not errors:
                raise
            errors.append(exc)
            text = None
    return None, errors


def _trial_error(text: str) -> UnexpectedInput:
    """The syntax error of `text`, as the pure-Python parser reports it."""
    try:
        _trial_parser().parse(text)
    except UnexpectedInput as exc:
        return exc
    raise AssertionError("the two parsers disagree on whether the text parses")


def _recovered(parser: Lark, text: str, exc: UnexpectedInput, budget: list[int]) -> str | None:
    """`text` repaired past the error at `exc`, or None when no repair gets further.

    Repairs keep every character offset, so later errors keep their positions: a ';' put in
    the whitespace before the offending token (a missing semicolon), the rest of the statement
    blanked, or the whole statement blanked. The first repair whose next parse gets past the
    statement wins, else the one that gets furthest; one that fails no later than this error is
    no repair. `budget` (a one-item list, shared across a file) bounds the trial parses.
    """
    pos = _error_offset(exc, text)
    if pos is None:
        return None
    end = _statement_end(text, pos)
    candidates = []
    if end is not None and text[end - 1] == ";":
        candidates.append(_blanked(text, pos, end - 1))  # keep the ';': `return @;`
    if pos > 0 and text[pos - 1] in " \t\n" and not isinstance(exc, UnexpectedCharacters):
        candidates.append(text[: pos - 1] + ";" + text[pos:])  # a missing ';'
    if end is not None:
        start = max(text.rfind(c, 0, pos) for c in ";{}") + 1
        candidates += [_blanked(text, pos, end), _blanked(text, start, end)]
    # Good enough: the parser got through the statement after the repaired one.
    enough = _statement_end(text, end) if end is not None else None
    best, best_reach = None, float(pos)
    for candidate in candidates:
        if budget[0] <= 0:
            break
        budget[0] -= 1
        reach = _reach(parser, candidate)
        if reach > best_reach:
            best, best_reach = candidate, reach
        if best_reach == float("inf") or (enough is not None and best_reach > enough):
            break
    return best


def _error_offset(exc: UnexpectedInput, text: str) -> int | None:
    if isinstance(exc, UnexpectedToken) and exc.token.type != "$END":
        return int(exc.token.start_pos or 0)
    if isinstance(exc, UnexpectedCharacters):
        return int(exc.pos_in_stream or 0)
    return None


def _statement_end(text: str, pos: int) -> int | None:
    """Offset just past the ';' ending the statement at `pos` (not crossing braces)."""
    for offset in range(pos, len(text)):
        char = text[offset]
        if char == ";":
            return offset + 1
        if char in "{}" and offset > pos:
            return offset
    return None


def _blanked(text: str, begin: int, stop: int) -> str:
    """`text` with [begin, stop) turned to spaces, newlines kept (offsets do not move)."""
    return text[:begin] + "".join(c if c == "\n" else " " for c in text[begin:stop]) + text[stop:]


def _reach(parser: Lark, text: str) -> float:
    """How far `text` parses: the offset of its first error, or infinity if it parses."""
    try:
        parser.parse(text)
    except UnexpectedInput as exc:
        offset = _error_offset(exc, text)
        return -1.0 if offset is None else float(offset)
    return float("inf")


def _syntax_error(exc: UnexpectedInput, pre: Preprocessed) -> FxError:
    line = getattr(exc, "line", None) or pre.text.count("\n") + 1
    col = getattr(exc, "column", None) or 1
    at_end = isinstance(exc, UnexpectedToken) and exc.token.type == "$END"
    if isinstance(exc, UnexpectedEOF) or at_end or line < 1:
        line, col = _last_position(pre.text)
    token = getattr(exc, "token", None)
    end = getattr(token, "end_column", None) if token is not None and token.type != "$END" else None
    span = pre.line_map.span(line, col, line, end)
    return FxError.at(Code.SYNTAX, f"syntax error: {_describe(exc)}", span)


def _last_position(text: str) -> tuple[int, int]:
    lines = text.rstrip().splitlines() or [""]
    return len(lines), len(lines[-1]) + 1


def _describe(exc: UnexpectedInput) -> str:
    if isinstance(exc, UnexpectedCharacters):
        return f"unexpected character {exc.char!r}"
    if isinstance(exc, UnexpectedEOF):
        return "unexpected end of file"
    assert isinstance(exc, UnexpectedToken)
    token = exc.token
    found = "end of file" if token.type == "$END" else repr(str(token))
    expected = sorted(_TERMINAL_WORDS.get(t, "") for t in exc.accepts or exc.expected)
    expected = [e for e in expected if e]
    hint = f", expected {' or '.join(expected[:4])}" if 0 < len(expected) <= 4 else ""
    return f"unexpected {found}{hint}"


def _tokens(items: tuple[Any, ...], *types: str) -> tuple[str, ...]:
    return tuple(str(t) for t in items if _is_token(t) and t.type in types)


def _nodes(items: tuple[Any, ...], cls: type) -> tuple[Any, ...]:
    return tuple(i for i in items if isinstance(i, cls))


def _first(items: tuple[Any, ...], cls: type) -> Any:
    found = _nodes(items, cls)
    return found[0] if found else None


# The D3D9 states the extra arguments of D3D10's Set*State calls give, in order.
_STATE_CALL_EXTRAS = {
    "blendstate": ("BlendFactor", "MultiSampleMask"),
    "depthstencilstate": ("StencilRef",),
}


class ToAst:
    """Builds ast nodes as the parser reduces; one method per grammar rule or alias.

    Each method gets the rule's extent (`meta`, a `_Reduced`) and its kept children, already
    built. `line_map` maps the parsed text back to the original files; `parse` sets it.
    """

    def __init__(self) -> None:
        self.line_map = LineMap(())

    def _span(self, meta: Any) -> Span:
        if not meta.line:  # the rule consumed no text
            return ast.NO_SPAN
        return self.line_map.span(meta.line, meta.column, meta.end_line, meta.end_column)

    def _token_span(self, token: Token) -> Span:
        return self.line_map.span(
            token.line or 1, token.column or 1, token.end_line, token.end_column
        )

    # ---- module and declarations

    def start(self, meta: Any, items: list[Any]) -> ast.Module:
        decls = tuple(i for i in items if i is not None and not _is_token(i))
        return ast.Module(decls, span=self._span(meta))

    def struct_decl(self, meta: Any, items: list[Any]) -> ast.StructDecl:
        name, *fields = items
        return ast.StructDecl(str(name), tuple(fields), span=self._span(meta))

    def struct_field(self, meta: Any, items: list[Any]) -> ast.StructField:
        modifiers, type_, name, dims, semantic = items
        return ast.StructField(
            modifiers or (), type_, str(name), dims or (), semantic, span=self._span(meta)
        )

    def interp_modifiers(self, meta: Any, items: list[Any]) -> tuple[str, ...]:
        return tuple(str(t) for t in items)

    def type_modifiers(self, meta: Any, items: list[Any]) -> tuple[str, ...]:
        return tuple(str(t) for t in items)

    def typedef_decl(self, meta: Any, items: list[Any]) -> ast.TypedefDecl:
        modifiers, type_, name, dims = items
        type_ = ast.TypeSpec(type_.name, type_.params, modifiers or (), span=type_.span)
        return ast.TypedefDecl(type_, str(name), dims or (), span=self._span(meta))

    def global_decl(self, meta: Any, items: list[Any]) -> ast.DeclStmt:
        storage = _tokens(tuple(items), "STORAGE_CLASS", "TYPE_MODIFIER")
        type_ = _first(tuple(items), ast.TypeSpec)
        declarators = [d for d in items if callable(d) and not _is_token(d)]
        decls = tuple(d(storage, type_) for d in declarators)
        return ast.DeclStmt(decls, span=self._span(meta))

    local_decl = global_decl

    def var_declarator(self, meta: Any, items: list[Any]) -> Any:
        name, dims, semantic, register, annotations, init = items
        dims = dims or ()
        span = self._span(meta)

        def make(storage: tuple[str, ...], type_: ast.TypeSpec) -> ast.VarDecl:
            return ast.VarDecl(
                storage,
                type_,
                str(name),
                dims,
                semantic,
                register,
                annotations or (),
                init,
                span=span,
            )

        return make

    def block_declarator(self, meta: Any, items: list[Any]) -> Any:
        return self.var_declarator(meta, items)

    def state_block(self, meta: Any, items: list[Any]) -> ast.SamplerStateBlock:
        return ast.SamplerStateBlock(tuple(items), span=self._span(meta))

    def cbuffer_decl(self, meta: Any, items: list[Any]) -> ast.CBufferDecl:
        keyword, name, register, *decls = items
        span = self._span(meta)
        return ast.CBufferDecl(str(keyword), str(name), register, tuple(decls), span=span)

    def local_declarator(self, meta: Any, items: list[Any]) -> Any:
        name, dims, semantic, init = items
        return self.var_declarator(meta, [name, dims, semantic, None, None, init])

    def array_dims(self, meta: Any, items: list[Any]) -> tuple[Any, ...]:
        return tuple(items)

    def semantic(self, meta: Any, items: list[Any]) -> str:
        return str(items[0]).upper()

    def registers(self, meta: Any, items: list[Any]) -> ast.Register:
        # Per-stage slots do not matter on GLSL; the first is kept for the effect model.
        first: ast.Register = items[0]
        return first

    def register(self, meta: Any, items: list[Any]) -> ast.Register:
        kind = str(items[0])
        names = tuple(str(i) for i in items[1:] if _is_token(i) and i.type == "IDENT")
        numbers = [i for i in items[1:] if _is_token(i) and i.type == "INT"]
        index = self._int_value(str(numbers[0]), meta) if numbers else None
        return ast.Register(kind, names, index, span=self._span(meta))

    def init_list(self, meta: Any, items: list[Any]) -> ast.InitList:
        return ast.InitList(tuple(i for i in items if i is not None), span=self._span(meta))

    def sampler_state_block(self, meta: Any, items: list[Any]) -> ast.SamplerStateBlock:
        return ast.SamplerStateBlock(tuple(items[1:]), span=self._span(meta))

    def annotations(self, meta: Any, items: list[Any]) -> tuple[ast.Annotation, ...]:
        return tuple(items)

    def annotation(self, meta: Any, items: list[Any]) -> ast.Annotation:
        type_, name, value = items
        return ast.Annotation(type_, str(name), value, span=self._span(meta))

    def string_value(self, meta: Any, items: list[Any]) -> ast.StringLiteral:
        raw = str(items[0])[1:-1]
        value = re.sub(r"\\(.)", r"\1", raw)
        return ast.StringLiteral(value, span=self._span(meta))

    def function_decl(self, meta: Any, items: list[Any]) -> ast.FunctionDecl:
        storage = _tokens(tuple(items), "STORAGE_CLASS", "TYPE_MODIFIER")
        rest = [i for i in items if not (_is_token(i) and i.type != "IDENT")]
        return_type, name, params, semantic, *body_or_none = rest
        body = body_or_none[0] if body_or_none else None  # a forward declaration has none
        return ast.FunctionDecl(
            storage, return_type, str(name), params or (), semantic, body, span=self._span(meta)
        )

    def params(self, meta: Any, items: list[Any]) -> tuple[ast.Param, ...]:
        return tuple(items)

    def param(self, meta: Any, items: list[Any]) -> ast.Param:
        modifiers = _tokens(tuple(items), "PARAM_MODIFIER", "INTERP_MODIFIER")
        type_, name, dims, semantic, default = items[len(modifiers) :]
        return ast.Param(
            modifiers, type_, str(name), dims or (), semantic, default, span=self._span(meta)
        )

    # ---- types

    def builtin_type(self, meta: Any, items: list[Any]) -> ast.TypeSpec:
        return ast.TypeSpec(str(items[0]), span=self._span(meta))

    def vector_template(self, meta: Any, items: list[Any]) -> ast.TypeSpec:
        _, scalar, size = items
        return ast.TypeSpec(
            "vector", (str(scalar), self._int_value(str(size), meta)), span=self._span(meta)
        )

    def matrix_template(self, meta: Any, items: list[Any]) -> ast.TypeSpec:
        _, scalar, rows, cols = items
        return ast.TypeSpec(
            "matrix",
            (str(scalar), self._int_value(str(rows), meta), self._int_value(str(cols), meta)),
            span=self._span(meta),
        )

    def void_type(self, meta: Any, items: list[Any]) -> ast.TypeSpec:
        return ast.TypeSpec("void", span=self._span(meta))

    def string_type(self, meta: Any, items: list[Any]) -> ast.TypeSpec:
        return ast.TypeSpec("string", span=self._span(meta))

    def named_type(self, meta: Any, items: list[Any]) -> ast.TypeSpec:
        return ast.TypeSpec(str(items[-1]), span=self._span(meta))

    # ---- techniques

    def technique(self, meta: Any, items: list[Any]) -> ast.Technique:
        keyword, name, annotations, *passes = items
        return ast.Technique(
            str(keyword).lower(),
            _opt_str(name),
            annotations or (),
            tuple(passes),
            span=self._span(meta),
        )

    def pass_(self, meta: Any, items: list[Any]) -> ast.Pass:
        _, name, annotations, *written = items
        # A D3D10 Set*State call can set two or three states (see state_call).
        states = [s for item in written for s in (item if isinstance(item, tuple) else (item,))]
        return ast.Pass(_opt_str(name), annotations or (), tuple(states), span=self._span(meta))

    def state_assign(self, meta: Any, items: list[Any]) -> ast.StateAssign:
        name, index, value = items
        index_value = None if index is None else self._int_value(str(index), meta)
        return ast.StateAssign(name, index_value, value, span=self._span(meta))

    def state_name(self, meta: Any, items: list[Any]) -> str:
        return str(items[0])

    def state_call(self, meta: Any, items: list[Any]) -> ast.StateAssign | tuple[Any, ...]:
        """D3D10 `SetVertexShader(CompileShader(vs_4_0, VS()))` as the D3D9 state it sets.

        `SetBlendState(B, factor, mask)` also sets BlendFactor and MultiSampleMask, and
        `SetDepthStencilState(D, ref)` StencilRef, the D3D9 states those arguments are.
        """
        name, value, *extra = items
        state = str(name)[3:] if str(name).startswith("Set") else str(name)
        span = self._span(meta)
        first = ast.StateAssign(state, None, value, span=span)
        names = _STATE_CALL_EXTRAS.get(state.lower(), ())
        if not extra or not names:
            return first
        rest = [ast.StateAssign(n, None, v, span=span) for n, v in zip(names, extra, strict=False)]
        return (first, *rest)

    def compile_shader10(self, meta: Any, items: list[Any]) -> ast.CompileShader:
        _, profile, entry, args = items
        return ast.CompileShader(str(profile), str(entry), args or (), span=self._span(meta))

    def compile_shader(self, meta: Any, items: list[Any]) -> ast.CompileShader:
        _, profile, entry, args = items
        return ast.CompileShader(str(profile), str(entry), args or (), span=self._span(meta))

    def asm_shader(self, meta: Any, items: list[Any]) -> ast.CompileShader:
        message = (
            "assembly shaders (asm { ... }) are not supported: fxcompat translates HLSL; "
            "write this shader as an HLSL function and use `compile`"
        )
        raise FxError.at(Code.UNSUPPORTED, message, self._span(meta))

    def texture_ref(self, meta: Any, items: list[Any]) -> ast.TextureRef:
        return ast.TextureRef(str(items[0]), span=self._span(meta))

    def null_value(self, meta: Any, items: list[Any]) -> ast.NullValue:
        return ast.NullValue(span=self._span(meta))

    # ---- statements

    def block(self, meta: Any, items: list[Any]) -> ast.Block:
        return ast.Block(tuple(items), span=self._span(meta))

    def expr_stmt(self, meta: Any, items: list[Any]) -> ast.ExprStmt:
        return ast.ExprStmt(items[0], span=self._span(meta))

    def empty_stmt(self, meta: Any, items: list[Any]) -> ast.EmptyStmt:
        return ast.EmptyStmt(span=self._span(meta))

    def attributes(self, meta: Any, items: list[Any]) -> tuple[str, ...]:
        return tuple(str(i) for i in items if _is_token(i) and i.type == "IDENT")

    def if_stmt(self, meta: Any, items: list[Any]) -> ast.If:
        attributes, cond, then, *otherwise = items
        other = otherwise[0] if otherwise else None
        return ast.If(attributes, cond, then, other, span=self._span(meta))

    def for_stmt(self, meta: Any, items: list[Any]) -> ast.For:
        attributes, init, cond, step, body = items
        return ast.For(attributes, init, cond, step, body, span=self._span(meta))

    def for_expr_init(self, meta: Any, items: list[Any]) -> ast.ExprStmt | None:
        return None if items[0] is None else ast.ExprStmt(items[0], span=self._span(meta))

    def switch_stmt(self, meta: Any, items: list[Any]) -> ast.Switch:
        attributes, cond, *cases = items
        return ast.Switch(attributes, cond, tuple(cases), span=self._span(meta))

    def case_clause(self, meta: Any, items: list[Any]) -> ast.Case:
        value, *stmts = items
        return ast.Case(value, tuple(stmts), span=self._span(meta))

    def default_clause(self, meta: Any, items: list[Any]) -> ast.Case:
        return ast.Case(None, tuple(items), span=self._span(meta))

    def while_stmt(self, meta: Any, items: list[Any]) -> ast.While:
        attributes, cond, body = items
        return ast.While(attributes, cond, body, span=self._span(meta))

    def do_stmt(self, meta: Any, items: list[Any]) -> ast.DoWhile:
        attributes, body, cond = items
        return ast.DoWhile(attributes, body, cond, span=self._span(meta))

    def return_stmt(self, meta: Any, items: list[Any]) -> ast.Return:
        return ast.Return(items[0], span=self._span(meta))

    def break_stmt(self, meta: Any, items: list[Any]) -> ast.Break:
        return ast.Break(span=self._span(meta))

    def continue_stmt(self, meta: Any, items: list[Any]) -> ast.Continue:
        return ast.Continue(span=self._span(meta))

    def discard_stmt(self, meta: Any, items: list[Any]) -> ast.Discard:
        return ast.Discard(span=self._span(meta))

    # ---- expressions

    def comma(self, meta: Any, items: list[Any]) -> ast.Comma:
        return ast.Comma(items[0], items[1], span=self._span(meta))

    def assign(self, meta: Any, items: list[Any]) -> ast.Assign:
        return ast.Assign("=", items[0], items[1], span=self._span(meta))

    def compound_assign(self, meta: Any, items: list[Any]) -> ast.Assign:
        target, op, value = items
        return ast.Assign(str(op), target, value, span=self._span(meta))

    def conditional(self, meta: Any, items: list[Any]) -> ast.Conditional:
        return ast.Conditional(*items, span=self._span(meta))

    def binary_chain(self, meta: Any, items: list[Any]) -> Any:
        """operand (op operand)* -> BinaryOp tree by C precedence, left-associative."""
        operands: list[Any] = [items[0]]
        operators: list[str] = []
        for op, operand in zip(items[1::2], items[2::2], strict=True):
            while operators and BINARY_PRECEDENCE[operators[-1]] >= BINARY_PRECEDENCE[str(op)]:
                _reduce_top(operands, operators)
            operators.append(str(op))
            operands.append(operand)
        while operators:
            _reduce_top(operands, operators)
        return operands[0]

    def unary_op(self, meta: Any, items: list[Any]) -> ast.UnaryOp:
        op, operand = items
        return ast.UnaryOp(str(op), operand, span=self._span(meta))

    def postfix_op(self, meta: Any, items: list[Any]) -> ast.PostfixOp:
        operand, op = items
        return ast.PostfixOp(str(op), operand, span=self._span(meta))

    def paren_cast(self, meta: Any, items: list[Any]) -> ast.Cast:
        """`(Name)x`: a cast to a struct or typedef; the checker verifies Name is a type."""
        inner, operand = items
        if not isinstance(inner, ast.Name):
            raise FxError.at(
                Code.SYNTAX,
                "syntax error: expected a type name in '(...)' before an operand",
                inner.span,
            )
        type_ = ast.TypeSpec(inner.ident, span=inner.span)
        return ast.Cast(type_, operand, span=self._span(meta))

    def cast(self, meta: Any, items: list[Any]) -> ast.Cast:
        type_, operand = items
        return ast.Cast(type_, operand, span=self._span(meta))

    def member(self, meta: Any, items: list[Any]) -> ast.Member:
        return ast.Member(items[0], str(items[1]), span=self._span(meta))

    def method_call(self, meta: Any, items: list[Any]) -> ast.MethodCall:
        obj, name, args = items
        return ast.MethodCall(obj, str(name), args or (), span=self._span(meta))

    def index(self, meta: Any, items: list[Any]) -> ast.Index:
        return ast.Index(items[0], items[1], span=self._span(meta))

    def call(self, meta: Any, items: list[Any]) -> ast.Call:
        return ast.Call(str(items[0]), items[1] or (), span=self._span(meta))

    def constructor(self, meta: Any, items: list[Any]) -> ast.Constructor:
        return ast.Constructor(items[0], items[1] or (), span=self._span(meta))

    def args(self, meta: Any, items: list[Any]) -> tuple[Any, ...]:
        return tuple(items)

    def name(self, meta: Any, items: list[Any]) -> ast.Name:
        return ast.Name(str(items[0]), span=self._span(meta))

    def int_literal(self, meta: Any, items: list[Any]) -> ast.Literal:
        text = str(items[0])
        return ast.Literal(self._int_value(text, meta), "int", text, span=self._span(meta))

    def _int_value(self, text: str, meta: Any) -> int:
        """C's rules, as HLSL's: 0x.. hexadecimal, a leading 0 octal, else decimal."""
        digits = text.rstrip("uUlL")
        if digits[:2].lower() == "0x":
            return int(digits, 16)
        if len(digits) > 1 and digits.startswith("0"):
            if not all(c in "01234567" for c in digits):
                message = f"invalid octal literal {text!r} (a leading 0 means octal)"
                raise FxError.at(Code.SYNTAX, message, self._span(meta))
            return int(digits, 8)
        return int(digits)

    def float_literal(self, meta: Any, items: list[Any]) -> ast.Literal:
        text = str(items[0])
        return ast.Literal(float(text.rstrip("fFhHlL")), "float", text, span=self._span(meta))

    def bool_literal(self, meta: Any, items: list[Any]) -> ast.Literal:
        text = str(items[0])
        return ast.Literal(text == "true", "bool", text, span=self._span(meta))

    def builders(self) -> dict[str, Callable[[Any, list[Any]], Any]]:
        """The methods by the grammar rule they build; `pass` is a keyword in Python."""
        named = {n: getattr(self, n) for n in dir(type(self)) if not n.startswith("_")}
        named.pop("builders")
        named["pass"] = named.pop("pass_")
        return named


# C's binary precedence (higher binds tighter); twin of glsl/generator.PRECEDENCE.
BINARY_PRECEDENCE = {
    "||": 4, "&&": 5, "|": 6, "^": 7, "&": 8, "==": 9, "!=": 9,
    "<": 10, ">": 10, "<=": 10, ">=": 10, "<<": 11, ">>": 11,
    "+": 12, "-": 12, "*": 13, "/": 13, "%": 13,
}  # fmt: skip


def _reduce_top(operands: list[Any], operators: list[str]) -> None:
    right, left = operands.pop(), operands.pop()
    span = _join(left.span, right.span)
    operands.append(ast.BinaryOp(operators.pop(), left, right, span=span))


def _join(first: Span, last: Span) -> Span:
    if first.file != last.file:
        return first
    return Span(first.file, first.line, first.col, last.end_line, last.end_col, first.source)


def _opt_str(token: Any) -> str | None:
    return None if token is None else str(token)


# ---- building during the parse
#
# lark's own position tracking and its Tree-then-Transformer pass cost two thirds of a parse.
# Instead each rule gets one callback that filters its children as lark would (keywords and
# punctuation out, `_rule`s spliced in, None for a missing `[optional]`), calls the builder's
# method and returns a `_Reduced`: the value with the extent of everything the rule consumed,
# punctuation included. The method receives that extent as `meta`.


class _Reduced:
    """One reduction's value and the text it spans (line 0: it consumed nothing)."""

    __slots__ = ("column", "end_column", "end_line", "line", "value")

    def __init__(self, line: int, column: int, end_line: int, end_column: int) -> None:
        self.value: Any = None
        self.line, self.column, self.end_line, self.end_column = line, column, end_line, end_column


def _unboxed(child: Any) -> Any:
    return child.value if type(child) is _Reduced else child


class _BuildingLark(Lark):
    """Lark whose reductions call `builder` directly; see `_Reduced`."""

    builder: ToAst
    lock = threading.Lock()

    def _prepare_callbacks(self) -> None:
        super()._prepare_callbacks()
        builder = self.options.transformer
        assert isinstance(builder, ToAst)
        methods = builder.builders()
        for rule in list(self._callbacks):
            if isinstance(rule, Rule):
                self._callbacks[rule] = _rule_callback(rule, methods.get(_rule_name(rule)))


def _rule_name(rule: Rule) -> str:
    return str(rule.alias or rule.options.template_source or rule.origin.name)


def _kept_children(rule: Rule) -> tuple[list[tuple[int, bool, int]], int]:
    """Which of `rule`'s symbols its builder sees, as lark decides it.

    Per kept symbol: (index, splice an inlined `_rule`'s children?, Nones to put before it,
    one per missing `[optional]`); and the Nones after the last.
    """
    expansion = rule.expansion
    flags = rule.options.empty_indices  # with maybe_placeholders: True where a None goes
    if flags:
        runs = "".join("1" if f else "0" for f in flags).split("0")
        nones_before = [len(run) for run in runs]
    else:
        nones_before = [0] * (len(expansion) + 1)
    kept, pending = [], 0
    for index, symbol in enumerate(expansion):
        pending += nones_before[index]
        if rule.options.keep_all_tokens or not (isinstance(symbol, Terminal) and symbol.filter_out):
            splice = not symbol.is_term and symbol.name.startswith("_")
            kept.append((index, splice, pending))
            pending = 0
    return kept, pending + nones_before[len(expansion)]


def _is_inlined(
    rule: Rule, passes_single: bool, kept: list[tuple[int, bool, int]], trailing_nones: int
) -> bool:
    """True when the rule needs no builder: a `_rule` (spliced into its parent) or a `?rule`
    alternative that always hands on its one child."""
    if rule.origin.name.startswith("_"):
        return True
    children = len(kept) + sum(nones for _, _, nones in kept) + trailing_nones
    return passes_single and children == 1 and not any(splice for _, splice, _ in kept)


def _rule_callback(rule: Rule, method: Callable[[Any, list[Any]], Any] | None) -> Any:
    kept, trailing_nones = _kept_children(rule)
    passes_single = bool(rule.options.expand1) and not rule.alias
    alone = kept == [(0, False, 0)] and len(rule.expansion) == 1 and not trailing_nones
    if passes_single and alone:
        # `?a: b`: the child goes on as it is. Half an expression's reductions are these
        # (assign -> conditional -> binary -> unary -> postfix -> primary).
        return lambda children: children[0]
    name = _rule_name(rule)
    if method is None and not _is_inlined(rule, passes_single, kept, trailing_nones):
        raise TypeError(f"ToAst has no builder for the grammar rule {name!r}")

    def reduce(children: list[Any]) -> _Reduced:
        # Plain loops and inlined unboxing: this runs once per reduction.
        for first in children:
            if type(first) is not _Reduced or first.line:
                for last in reversed(children):
                    if type(last) is not _Reduced or last.line:
                        break
                reduced = _Reduced(first.line, first.column, last.end_line, last.end_column)
                break
        else:
            reduced = _Reduced(0, 0, 0, 0)
        items: list[Any] = []
        for index, splice, nones in kept:
            if nones:
                items += [None] * nones
            child = children[index]
            if splice:
                items += child.value.children
            else:
                items.append(child.value if type(child) is _Reduced else child)
        if trailing_nones:
            items += [None] * trailing_nones
        if passes_single and len(items) == 1:
            reduced.value = items[0]
        elif method is None:  # an inlined `_rule` or a repetition: its parent splices it
            reduced.value = Tree(name, items)
        else:
            reduced.value = method(reduced, items)
        return reduced

    return reduce


__all__ = ["ToAst", "parse"]
