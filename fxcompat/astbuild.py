"""Building the AST: `ToAst`, one method per grammar rule, each making the `ast` node it names.

Owns what every rule of `grammar/fx.lark` becomes: declarations, statements, expressions,
types and techniques, with each node's span taken from the rule's extent through the line map
(so spans are in the original files), literals read by C's rules, a binary chain folded into a
tree by C precedence (`BINARY_PRECEDENCE`), and D3D10's `Set*State` calls read as the D3D9
states they set. A cast `(VSOut)0` is built as `paren_cast`; the checker decides it is a type.
The parser that calls these methods is `lalr.BuildingLark`; `parse.parse` wires the two.
"""

from __future__ import annotations

import dataclasses
import math
import re
from collections.abc import Callable
from typing import Any

from lark import Token

from fxcompat import ast
from fxcompat.diagnostics import Code, FxError
from fxcompat.lalr import is_token
from fxcompat.source import LineMap, Span

# Literal bounds: an integer literal holds at most 64 bits (it is checked by its digits first:
# Python refuses to convert over 4300); a float literal at or beyond this rounds to infinity
# as a 32-bit float (the midpoint between the largest float, 3.4028235e38, and 2**128).
_MAX_INT_LITERAL = 2**64 - 1
_MAX_INT_DIGITS = 22  # octal digits of 2**64 - 1, the most of any base
_FLOAT_OVERFLOW = 2.0**128 - 2.0**103


def _shown(text: str) -> str:
    """A literal as a message quotes it: cut to its first 20 characters when longer."""
    return repr(text) if len(text) <= 24 else f"'{text[:20]}...' ({len(text)} characters)"


def _tokens(items: tuple[Any, ...], *types: str) -> tuple[str, ...]:
    return tuple(str(t) for t in items if is_token(t) and t.type in types)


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
        decls = tuple(i for i in items if i is not None and not is_token(i))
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
        declarators = [d for d in items if callable(d) and not is_token(d)]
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
                register or (),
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

    def registers(self, meta: Any, items: list[Any]) -> tuple[ast.Register, ...]:
        # Per-stage slots do not matter on GLSL; the effect model reports them all.
        return tuple(items)

    def register(self, meta: Any, items: list[Any]) -> ast.Register:
        kind = str(items[0])
        names = tuple(str(i) for i in items[1:] if is_token(i) and i.type == "IDENT")
        numbers = [i for i in items[1:] if is_token(i) and i.type == "INT"]
        index = self._int_value(str(numbers[0]), meta) if numbers else None
        return ast.Register(kind, names, index, span=self._span(meta))

    def init_list(self, meta: Any, items: list[Any]) -> ast.InitList:
        return ast.InitList(tuple(i for i in items if i is not None), span=self._span(meta))

    def sampler_state_block(self, meta: Any, items: list[Any]) -> ast.SamplerStateBlock:
        return ast.SamplerStateBlock(tuple(items[1:]), span=self._span(meta))

    def annotations(self, meta: Any, items: list[Any]) -> tuple[ast.Annotation, ...]:
        return tuple(a for line in items for a in line)

    def annotation(self, meta: Any, items: list[Any]) -> tuple[ast.Annotation, ...]:
        """One line `type a = 1, b = 2;`: an annotation per declarator, all of one type."""
        type_, *declarators = items
        return tuple(ast.Annotation(type_, n, value, span=span) for n, value, span in declarators)

    def annotation_declarator(self, meta: Any, items: list[Any]) -> tuple[str, Any, Span]:
        name, value = items
        return str(name), value, self._span(meta)

    def string_value(self, meta: Any, items: list[Any]) -> ast.StringLiteral:
        """`"a" "b"`: adjacent literals are one string, as in C; escapes are unescaped."""
        raw = "".join(str(t)[1:-1] for t in items)
        value = re.sub(r"\\(.)", r"\1", raw)
        return ast.StringLiteral(value, span=self._span(meta))

    def function_decl(self, meta: Any, items: list[Any]) -> ast.FunctionDecl:
        attributes, *items = items
        storage = _tokens(tuple(items), "STORAGE_CLASS", "TYPE_MODIFIER")
        rest = [i for i in items if not (is_token(i) and i.type != "IDENT")]
        return_type, name, params, semantic, *body_or_none = rest
        body = body_or_none[0] if body_or_none else None  # a forward declaration has none
        return ast.FunctionDecl(
            storage,
            return_type,
            str(name),
            params or (),
            semantic,
            body,
            attributes or (),
            span=self._span(meta),
        )

    def params(self, meta: Any, items: list[Any]) -> tuple[ast.Param, ...]:
        return tuple(items)

    def param(self, meta: Any, items: list[Any]) -> ast.Param:
        modifiers = _tokens(tuple(items), "PARAM_MODIFIER", "INTERP_MODIFIER", "TYPE_MODIFIER")
        type_, name, dims, semantic, default = items[len(modifiers) :]
        return ast.Param(
            modifiers, type_, str(name), dims or (), semantic, default, span=self._span(meta)
        )

    # ---- types

    def builtin_type(self, meta: Any, items: list[Any]) -> ast.TypeSpec:
        return ast.TypeSpec(str(items[0]), span=self._span(meta))

    def texture_template(self, meta: Any, items: list[Any]) -> ast.TypeSpec:
        """`Texture2D<float4>`: the element's type name rides in the params."""
        name, element = items
        return ast.TypeSpec(str(name), (element.name,), span=self._span(meta))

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
        """`<T>`, or `<g_Light[0]>`: an element of an array parameter (fixed-function states)."""
        name, index = items
        element = None if index is None else self._int_value(str(index), meta)
        return ast.TextureRef(str(name), element, span=self._span(meta))

    def null_value(self, meta: Any, items: list[Any]) -> ast.NullValue:
        return ast.NullValue(span=self._span(meta))

    # ---- statements

    def block(self, meta: Any, items: list[Any]) -> ast.Block:
        return ast.Block(tuple(items), span=self._span(meta))

    def expr_stmt(self, meta: Any, items: list[Any]) -> ast.ExprStmt:
        return ast.ExprStmt(items[0], span=self._span(meta))

    def empty_stmt(self, meta: Any, items: list[Any]) -> ast.EmptyStmt:
        return ast.EmptyStmt(span=self._span(meta))

    def attribute_list(self, meta: Any, items: list[Any]) -> tuple[str, ...]:
        return tuple(items)

    def attribute(self, meta: Any, items: list[Any]) -> str:
        """An attribute's name; its arguments change nothing fxcompat emits."""
        return str(items[0])

    def attribute_args(self, meta: Any, items: list[Any]) -> None:
        return None

    def attributed_stmt(self, meta: Any, items: list[Any]) -> Any:
        """`[unroll] for ...`, `[isolate] { ... }`: the statement holding its attributes; a
        statement that has no place for them (`[isolate] x = y;`) is wrapped in a block."""
        name, stmt = items
        attributes, span = (name,), self._span(meta)
        if isinstance(stmt, _ATTRIBUTED):
            return dataclasses.replace(stmt, attributes=attributes + stmt.attributes, span=span)
        if isinstance(stmt, ast.DeclStmt):
            message = f"attributes ({', '.join(attributes)}) on a declaration are not supported"
            raise FxError.at(Code.UNSUPPORTED, message, span)
        return ast.Block((stmt,), attributes, span=span)

    def if_stmt(self, meta: Any, items: list[Any]) -> ast.If:
        cond, then, *otherwise = items
        other = otherwise[0] if otherwise else None
        return ast.If((), cond, then, other, span=self._span(meta))

    def for_stmt(self, meta: Any, items: list[Any]) -> ast.For:
        init, cond, step, body = items
        return ast.For((), init, cond, step, body, span=self._span(meta))

    def for_expr_init(self, meta: Any, items: list[Any]) -> ast.ExprStmt | None:
        return None if items[0] is None else ast.ExprStmt(items[0], span=self._span(meta))

    def switch_stmt(self, meta: Any, items: list[Any]) -> ast.Switch:
        cond, *cases = items
        return ast.Switch((), cond, tuple(cases), span=self._span(meta))

    def case_clause(self, meta: Any, items: list[Any]) -> ast.Case:
        value, *stmts = items
        return ast.Case(value, tuple(stmts), span=self._span(meta))

    def default_clause(self, meta: Any, items: list[Any]) -> ast.Case:
        return ast.Case(None, tuple(items), span=self._span(meta))

    def while_stmt(self, meta: Any, items: list[Any]) -> ast.While:
        cond, body = items
        return ast.While((), cond, body, span=self._span(meta))

    def do_stmt(self, meta: Any, items: list[Any]) -> ast.DoWhile:
        body, cond = items
        return ast.DoWhile((), body, cond, span=self._span(meta))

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
        """`(Name)x`: a cast to a struct or typedef; the checker verifies Name is a type.
        `(Name[2])x` parses as an index in parentheses: a cast to an array of Name."""
        inner, operand = items
        if isinstance(inner, ast.Index) and isinstance(inner.obj, ast.Name):
            type_ = ast.TypeSpec(inner.obj.ident, span=inner.obj.span)
            return ast.Cast(type_, operand, (inner.index,), span=self._span(meta))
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

    def array_cast(self, meta: Any, items: list[Any]) -> ast.Cast:
        """`(float[4])v`: the operand's components read as an array (checked later)."""
        type_, size, operand = items
        return ast.Cast(type_, operand, (size,), span=self._span(meta))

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
        """C's rules, as HLSL's: 0x.. hexadecimal, a leading 0 octal, else decimal; a value
        over 64 bits is an error (before converting: Python refuses over 4300 digits)."""
        digits = text.rstrip("uUlL")
        base = 10
        if digits[:2].lower() == "0x":
            digits, base = digits[2:], 16
        elif len(digits) > 1 and digits.startswith("0"):
            if not all(c in "01234567" for c in digits):
                message = f"invalid octal literal {text!r} (a leading 0 means octal)"
                raise FxError.at(Code.SYNTAX, message, self._span(meta))
            base = 8
        significant = digits.lstrip("0")
        value = int(significant, base) if 0 < len(significant) <= _MAX_INT_DIGITS else 0
        if len(significant) > _MAX_INT_DIGITS or value > _MAX_INT_LITERAL:
            message = f"integer literal {_shown(text)} is too large: it needs more than 64 bits"
            raise FxError.at(Code.SYNTAX, message, self._span(meta))
        return value

    def float_literal(self, meta: Any, items: list[Any]) -> ast.Literal:
        """A float, half or (suffix l) double literal; one its type cannot hold (it would be
        infinite) is an error, not an infinity."""
        text = str(items[0])
        value = float(text.rstrip("fFhHlL"))  # Python has no digit limit on floats
        double = text[-1:] in ("l", "L")
        if abs(value) >= (math.inf if double else _FLOAT_OVERFLOW):
            largest = "1.8e308 for a double" if double else "3.4e38 for a float"
            message = f"floating-point literal {_shown(text)} is out of range (largest {largest})"
            raise FxError.at(Code.SYNTAX, message, self._span(meta))
        return ast.Literal(value, "float", text, span=self._span(meta))

    def bool_literal(self, meta: Any, items: list[Any]) -> ast.Literal:
        text = str(items[0])
        return ast.Literal(text == "true", "bool", text, span=self._span(meta))

    def builders(self) -> dict[str, Callable[[Any, list[Any]], Any]]:
        """The methods by the grammar rule they build; `pass` is a keyword in Python."""
        named = {n: getattr(self, n) for n in dir(type(self)) if not n.startswith("_")}
        named.pop("builders")
        named["pass"] = named.pop("pass_")
        return named


# The statements that hold attributes themselves.
_ATTRIBUTED = (ast.If, ast.For, ast.While, ast.DoWhile, ast.Switch, ast.Block)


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


__all__ = ["BINARY_PRECEDENCE", "ToAst"]
