"""The type checker's walk: resolves names, types every expression, and rewrites the tree so
that every implicit HLSL conversion is an explicit `ast.Convert` node.

The result is a `TypedModule` (see `typecheck/__init__.py`) holding the rewritten module and
side tables from node to type, symbol and call target. Errors are collected (several per run)
and raised together; warnings such as X3206 travel with the result.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Any

from fxcompat import ast
from fxcompat.diagnostics import Code, DiagnosticSink
from fxcompat.typecheck.calls import Match, NoMatch, match_intrinsic, rank_user_overloads
from fxcompat.typecheck.convert import Loss, assign_conversion, unify
from fxcompat.typecheck.intrinsics import INTRINSICS, UNSUPPORTED, Intrinsic
from fxcompat.typecheck.rules import (
    TEXTURE_METHODS,
    always_returns,
    component_total,
    constant_index,
    selected_size,
    swizzle_type,
    texture_coordinates,
    vector_or_scalar,
)
from fxcompat.typecheck.scope import Scope, Symbol, SymbolKind
from fxcompat.types import (
    BOOL,
    FLOAT,
    INT,
    Array,
    Kind,
    Matrix,
    Other,
    Sampler,
    Scalar,
    Struct,
    StructField,
    Texture,
    Type,
    Vector,
    is_numeric,
    parse_builtin,
    with_kind,
)

ERROR = Other("<error>")  # the type of an expression that already produced a diagnostic

_FLOATING = (Kind.HALF, Kind.FLOAT, Kind.DOUBLE)


def _loses_precision(expr: Any, src: Type, dst: Type) -> bool:
    """fxc's X3205: a floating value made an integer, or a double made a float, implicitly.
    A literal with an integral value (`int i = 2.0;`) loses nothing and is not warned about."""
    numeric = Scalar | Vector | Matrix
    if not (isinstance(src, numeric) and isinstance(dst, numeric)):
        return False
    to_integer = src.kind in _FLOATING and dst.kind in (Kind.INT, Kind.UINT)
    narrowed = src.kind is Kind.DOUBLE and dst.kind in (Kind.FLOAT, Kind.HALF)
    if isinstance(expr, ast.Literal) and float(expr.value).is_integer():
        return False
    return to_integer or narrowed


_ARITHMETIC = {"+", "-", "*", "/", "%"}
_COMPARISON = {"<", ">", "<=", ">=", "==", "!="}
_LOGICAL = {"&&", "||"}
_BITWISE = {"&", "|", "^", "<<", ">>"}


@dataclass(frozen=True, slots=True)
class IntrinsicCall:
    intrinsic: Intrinsic
    match: Match


@dataclass(frozen=True, slots=True)
class UserCall:
    function: FunctionInfo


@dataclass(slots=True)
class FunctionInfo:
    # One user function: its (rewritten) declaration, parameter symbols and return type.
    decl: ast.FunctionDecl
    params: tuple[Symbol, ...]
    return_type: Type
    # Default arguments, which HLSL lets a prototype give and the definition omit.
    defaults: tuple[Any, ...] = ()


def _repeated_swizzle(expr: Any, types: dict[int, Type]) -> str | None:
    """The first swizzle on the way to an assignment target that repeats a component."""
    while isinstance(expr, ast.Member | ast.Index):
        owner = types.get(id(expr.obj))
        if isinstance(expr, ast.Member) and isinstance(owner, Scalar | Vector):
            if len(set(expr.name)) != len(expr.name):
                return expr.name
        expr = expr.obj
    return None


def _is_shader_list(init: Any) -> bool:
    return isinstance(init, ast.InitList) and all(
        isinstance(i, ast.CompileShader) for i in init.items
    )


class Checker:
    """Walks a module once; see `check()` in the package for the entry point."""

    def __init__(self) -> None:
        self.sink = DiagnosticSink()
        self.types: dict[int, Type] = {}
        self.symbols: dict[int, Symbol] = {}
        self.calls: dict[int, IntrinsicCall | UserCall] = {}
        self.keep: list[Any] = []  # every typed node, so ids in the tables stay unique
        self.structs: dict[str, Struct] = {}
        self.typedefs: dict[str, Type] = {}
        self.globals = Scope()
        self.global_decls: dict[str, ast.VarDecl] = {}
        self.functions: dict[str, list[FunctionInfo]] = {}
        self.function_of_decl: dict[int, FunctionInfo] = {}
        self.current: FunctionInfo | None = None
        self.scope = self.globals  # where names resolve now; statements move it
        self.texture_allowed = False  # set while checking the object of `T.Sample(...)`
        self.loop_depth = 0  # loops (and switches, for break) around the current statement
        self.switch_depth = 0
        self.call_edges: dict[int, set[int]] = {}  # caller id -> callee ids, for recursion

    # ---- bookkeeping

    def typed(self, node: Any, t: Type) -> Any:
        self.types[id(node)] = t
        self.keep.append(node)
        return node

    def convert(self, expr: Any, src: Type, dst: Type, what: str) -> Any:
        """`expr` converted to `dst` with a Convert node, or a diagnostic if HLSL forbids it."""
        if src == dst or ERROR in (src, dst):
            return expr
        conversion = assign_conversion(src, dst)
        if conversion is None:
            self.sink.error(
                Code.TYPE_MISMATCH, f"cannot implicitly convert from '{src}' to '{dst}'", expr.span
            )
            return expr
        if conversion.loss is Loss.TRUNCATE:
            noun = "matrix" if isinstance(src, Matrix) else "vector"
            self.sink.warn(
                Code.IMPLICIT_TRUNCATION,
                f"implicit truncation of {noun} type ('{src}' to '{dst}' in {what})",
                expr.span,
            )
        if _loses_precision(expr, src, dst):
            self.sink.warn(
                Code.PRECISION_LOSS,
                f"conversion from larger type to smaller, possible loss of data ('{src}' to "
                f"'{dst}' in {what})",
                expr.span,
            )
        return self.typed(ast.Convert(expr, str(dst), span=expr.span), dst)

    def resolve_type(self, spec: ast.TypeSpec) -> Type:
        builtin = parse_builtin(spec.name, spec.params)
        sizes = [builtin.size] if isinstance(builtin, Vector) else []
        sizes += [builtin.rows, builtin.cols] if isinstance(builtin, Matrix) else []
        if any(not 1 <= n <= 4 for n in sizes):
            message = f"'{builtin}': vector and matrix dimensions must be between 1 and 4"
            self.sink.error(Code.BAD_DIMENSION, message, spec.span)
            return ERROR
        if isinstance(builtin, Matrix) and 1 in (builtin.rows, builtin.cols):
            # GLSL has no 1xN matrices; HLSL code rarely needs them.
            self.sink.error(Code.UNSUPPORTED, f"'{builtin}' matrices are not supported yet",
                            spec.span)  # fmt: skip
            return ERROR
        if builtin is not None:
            return builtin
        if spec.name in self.structs:
            return self.structs[spec.name]
        if spec.name in self.typedefs:
            return self.typedefs[spec.name]
        self.sink.error(Code.UNDECLARED, f"undeclared type {spec.name!r}", spec.span)
        return ERROR

    def with_dims(self, t: Type, dims: tuple[Any, ...]) -> Type:
        if len(dims) > 1:
            span = dims[0].span if dims[0] is not None else ast.NO_SPAN
            self.sink.error(Code.UNSUPPORTED, "arrays of arrays are not supported on GLSL 330",
                            span)  # fmt: skip
            return ERROR
        for dim in reversed(dims):
            length = self.constant_int(dim)
            t = Array(t, length if length is not None else 0)
        return t

    def constant_int(self, expr: Any) -> int | None:
        if isinstance(expr, ast.Literal) and expr.kind == "int":
            return int(expr.value)
        if expr is not None:
            self.sink.error(Code.UNSUPPORTED, "array size must be an integer literal", expr.span)
        return None

    # ---- module level

    def check_module(self, module: ast.Module) -> ast.Module:
        decls = [self.check_decl(d) for d in module.decls]
        self.report_undefined_calls()
        self.report_recursion()
        return dataclasses.replace(module, decls=tuple(d for d in decls if d is not None))

    def check_decl(self, decl: Any) -> Any:
        if isinstance(decl, ast.StructDecl):
            self.declare_struct(decl)
        elif isinstance(decl, ast.TypedefDecl):
            self.typedefs[decl.name] = self.with_dims(self.resolve_type(decl.type), decl.array_dims)
        elif isinstance(decl, ast.DeclStmt):
            return dataclasses.replace(decl, decls=tuple(self.check_global(d) for d in decl.decls))
        elif isinstance(decl, ast.FunctionDecl):
            return self.check_function(decl)
        elif isinstance(decl, ast.CBufferDecl):
            members = tuple(self.check_decl(d) for d in decl.decls)
            return dataclasses.replace(decl, decls=members)
        return decl

    def declare_struct(self, decl: ast.StructDecl) -> None:
        fields = []
        for f in decl.fields:
            t = self.with_dims(self.resolve_type(f.type), f.array_dims)
            fields.append(StructField(f.name, t, f.semantic, f.modifiers))
        self.structs[decl.name] = Struct(decl.name, tuple(fields))

    def check_global(self, decl: ast.VarDecl) -> ast.VarDecl:
        t = self.with_dims(self.resolve_type(decl.type), decl.array_dims)
        kind = SymbolKind.STATIC if "static" in decl.storage else SymbolKind.GLOBAL
        const = "const" in decl.storage or "const" in decl.type.modifiers
        symbol = Symbol(decl.name, kind, t, decl.span, const, decl.semantic)
        if self.globals.declare(symbol) is not None:
            self.sink.error(Code.REDEFINITION, f"redefinition of {decl.name!r}", decl.span)
        self.scope = self.globals
        init = decl.init
        if init is not None and not isinstance(init, ast.SamplerStateBlock):
            init = self.initializer(init, t)
        checked = dataclasses.replace(decl, init=init)
        self.global_decls[decl.name] = checked  # the typed initializer, for GLSL and defaults
        return checked

    def initializer(self, init: Any, t: Type) -> Any:
        if isinstance(init, ast.CompileShader) or _is_shader_list(init):
            return init  # a shader variable: the effect builder resolves it for passes
        if isinstance(init, ast.InitList):
            checked = self.init_list(init, t)
            self.check_list_size(checked, t)
            return checked
        value, vt = self.expr(init)
        return self.convert(value, vt, t, "initialization")

    def init_list(self, init: ast.InitList, t: Type) -> ast.InitList:
        items = []
        for item in init.items:
            if isinstance(item, ast.InitList):
                items.append(self.init_list(item, t))
                continue
            value, vt = self.expr(item)
            items.append(value)
            if not is_numeric(vt) and vt != ERROR:
                self.sink.error(Code.TYPE_MISMATCH, f"cannot initialize from '{vt}'", item.span)
        return self.typed(dataclasses.replace(init, items=tuple(items)), t)  # type: ignore[no-any-return]

    def check_list_size(self, init: ast.InitList, t: Type) -> None:
        """A `{...}` list must give exactly the components of `t`, as fxc requires."""
        given = sum(
            component_total(self.types.get(id(leaf), ERROR)) for leaf in ast.init_list_leaves(init)
        )
        damaged = any(self.types.get(id(leaf)) == ERROR for leaf in ast.init_list_leaves(init))
        needed = component_total(t)
        if t != ERROR and not damaged and given != needed:
            message = f"the initializer gives {given} values, '{t}' needs {needed}"
            self.sink.error(Code.TYPE_MISMATCH, message, init.span)

    # ---- functions

    def check_function(self, decl: ast.FunctionDecl) -> ast.FunctionDecl:
        scope = self.globals.child()
        params = []
        for p in decl.params:
            t = self.with_dims(self.resolve_type(p.type), p.array_dims)
            symbol = Symbol(
                p.name, SymbolKind.PARAM, t, p.span, semantic=p.semantic, modifiers=p.modifiers
            )
            if scope.declare(symbol) is not None:
                self.sink.error(Code.REDEFINITION, f"redefinition of parameter {p.name!r}", p.span)
            params.append(symbol)
        info = self.declare_function(decl, tuple(params))
        if decl.body is None:
            return decl
        self.current = info
        body = self.block(decl.body, scope)
        self.current = None
        if info.return_type not in (Other("void"), ERROR) and not always_returns(body):
            message = f"{decl.name!r}: not all control paths return a value"
            self.sink.error(Code.NOT_ALL_PATHS_RETURN, message, decl.span)
        info.decl = dataclasses.replace(decl, body=body)
        self.function_of_decl[id(info.decl)] = info
        self.keep.append(info.decl)
        return info.decl

    def declare_function(self, decl: ast.FunctionDecl, params: tuple[Symbol, ...]) -> FunctionInfo:
        """The FunctionInfo for `decl`: a definition completes its earlier prototype (the same
        object, so calls checked before the body was seen reach the body)."""
        types = [p.type for p in params]
        defaults = tuple(p.default for p in decl.params)
        for info in self.functions.get(decl.name, []):
            if info.decl.body is None and [p.type for p in info.params] == types:
                if decl.body is not None:
                    info.decl, info.params = decl, params
                if any(d is not None for d in defaults):
                    info.defaults = defaults
                return info
        info = FunctionInfo(decl, params, self.resolve_type(decl.return_type), defaults)
        self.functions.setdefault(decl.name, []).append(info)
        return info

    def report_undefined_calls(self) -> None:
        """A function that is called but only ever declared is an error, as in fxc."""
        undefined = {
            id(call.function): call.function
            for call in self.calls.values()
            if isinstance(call, UserCall) and call.function.decl.body is None
        }
        for info in undefined.values():
            message = f"function {info.decl.name!r} is called but never defined"
            self.sink.error(Code.UNKNOWN_ENTRY, message, info.decl.span)

    def report_recursion(self) -> None:
        """Shaders cannot recurse (fxc X3500): a call cycle is an error at a function in it."""
        infos = {id(f): f for overloads in self.functions.values() for f in overloads}
        state: dict[int, int] = {}  # 1 = on the current path, 2 = finished

        def visit(node: int) -> bool:
            state[node] = 1
            for callee in self.call_edges.get(node, ()):
                if state.get(callee) == 1 or (callee not in state and visit(callee)):
                    return True
            state[node] = 2
            return False

        for key, info in infos.items():
            if key not in state and visit(key):
                message = (
                    f"{info.decl.name!r} calls itself (directly or not); shaders cannot recurse"
                )
                self.sink.error(Code.RECURSION, message, info.decl.span)
                return

    # ---- statements

    def block(self, block: ast.Block, scope: Scope) -> ast.Block:
        inner = scope.child()
        return dataclasses.replace(block, stmts=tuple(self.stmt(s, inner) for s in block.stmts))

    def stmt(self, stmt: Any, scope: Scope) -> Any:
        method = getattr(self, "stmt_" + type(stmt).__name__, None)
        if method is None:
            return stmt  # EmptyStmt, Break, Continue, Discard carry nothing to check
        self.scope = scope
        return method(stmt, scope)

    def stmt_Block(self, stmt: ast.Block, scope: Scope) -> ast.Block:
        return self.block(stmt, scope)

    def stmt_DeclStmt(self, stmt: ast.DeclStmt, scope: Scope) -> ast.DeclStmt:
        return dataclasses.replace(stmt, decls=tuple(self.local(d, scope) for d in stmt.decls))

    def local(self, decl: ast.VarDecl, scope: Scope) -> ast.VarDecl:
        t = self.with_dims(self.resolve_type(decl.type), decl.array_dims)
        self.scope = scope
        init = None if decl.init is None else self.initializer(decl.init, t)
        const = "const" in decl.storage or "const" in decl.type.modifiers
        symbol = Symbol(decl.name, SymbolKind.LOCAL, t, decl.span, const)
        if scope.declare(symbol) is not None:
            self.sink.error(Code.REDEFINITION, f"redefinition of {decl.name!r}", decl.span)
        new = dataclasses.replace(decl, init=init)
        self.symbols[id(new)] = symbol
        self.keep.append(new)
        return new

    def stmt_ExprStmt(self, stmt: ast.ExprStmt, scope: Scope) -> ast.ExprStmt:
        return dataclasses.replace(stmt, expr=self.expr(stmt.expr)[0])

    def stmt_Return(self, stmt: ast.Return, scope: Scope) -> ast.Return:
        assert self.current is not None
        expected = self.current.return_type
        if stmt.value is None:
            if expected != Other("void"):
                self.sink.error(Code.MISSING_RETURN, "function must return a value", stmt.span)
            return stmt
        value, t = self.expr(stmt.value)
        return dataclasses.replace(stmt, value=self.convert(value, t, expected, "return"))

    def condition(self, expr: Any) -> Any:
        value, t = self.expr(expr)
        if t == ERROR:
            return value
        if not (isinstance(t, Scalar) or (isinstance(t, Vector) and t.size == 1)):
            self.sink.error(Code.TYPE_MISMATCH, f"condition must be a scalar, not '{t}'", expr.span)
            return value
        return self.convert(value, t, BOOL, "condition")

    def stmt_If(self, stmt: ast.If, scope: Scope) -> ast.If:
        cond = self.condition(stmt.cond)
        then = self.stmt(stmt.then, scope.child())
        otherwise = None if stmt.otherwise is None else self.stmt(stmt.otherwise, scope.child())
        return dataclasses.replace(stmt, cond=cond, then=then, otherwise=otherwise)

    def loop_body(self, body: Any, scope: Scope) -> Any:
        self.loop_depth += 1
        try:
            return self.stmt(body, scope)
        finally:
            self.loop_depth -= 1

    def stmt_Break(self, stmt: ast.Break, scope: Scope) -> ast.Break:
        if self.loop_depth == 0 and self.switch_depth == 0:
            self.sink.error(Code.BAD_JUMP, "break must be inside a loop or switch", stmt.span)
        return stmt

    def stmt_Continue(self, stmt: ast.Continue, scope: Scope) -> ast.Continue:
        if self.loop_depth == 0:
            self.sink.error(Code.BAD_JUMP, "continue must be inside a loop", stmt.span)
        return stmt

    def stmt_For(self, stmt: ast.For, scope: Scope) -> ast.For:
        inner = scope.child()
        init = None if stmt.init is None else self.stmt(stmt.init, inner)
        self.scope = inner
        cond = None if stmt.cond is None else self.condition(stmt.cond)
        step = None if stmt.step is None else self.expr(stmt.step)[0]
        body = self.loop_body(stmt.body, inner.child())
        return dataclasses.replace(stmt, init=init, cond=cond, step=step, body=body)

    def stmt_While(self, stmt: ast.While, scope: Scope) -> ast.While:
        cond = self.condition(stmt.cond)
        return dataclasses.replace(stmt, cond=cond, body=self.loop_body(stmt.body, scope.child()))

    def stmt_Switch(self, stmt: ast.Switch, scope: Scope) -> ast.Switch:
        cond, t = self.expr(stmt.cond)
        if t != ERROR and not (
            isinstance(t, Scalar) and t.kind in (Kind.INT, Kind.UINT, Kind.BOOL)
        ):
            self.sink.error(
                Code.TYPE_MISMATCH, f"switch needs an integer, not '{t}'", stmt.cond.span
            )
        elif t != ERROR and t != INT:
            cond = self.convert(cond, t, INT, "switch")
        inner = scope.child()
        cases = []
        for case in stmt.cases:
            if case.value is not None and constant_index(case.value) is None:
                self.sink.error(Code.TYPE_MISMATCH, "a case label must be an integer constant",
                                case.value.span)  # fmt: skip
            self.switch_depth += 1
            stmts = tuple(self.stmt(s, inner) for s in case.stmts)
            self.switch_depth -= 1
            cases.append(dataclasses.replace(case, stmts=stmts))
        return dataclasses.replace(stmt, cond=cond, cases=tuple(cases))

    def stmt_DoWhile(self, stmt: ast.DoWhile, scope: Scope) -> ast.DoWhile:
        body = self.loop_body(stmt.body, scope.child())
        self.scope = scope
        return dataclasses.replace(stmt, body=body, cond=self.condition(stmt.cond))

    # ---- expressions

    def expr(self, expr: Any) -> tuple[Any, Type]:
        """Check `expr`; returns the rewritten expression and its type."""
        method = getattr(self, "expr_" + type(expr).__name__, None)
        if method is None:
            self.sink.error(
                Code.UNSUPPORTED, f"unsupported expression {type(expr).__name__}", expr.span
            )
            return expr, ERROR
        new, t = method(expr)
        return self.typed(new, t), t

    def expr_Literal(self, expr: ast.Literal) -> tuple[Any, Type]:
        return expr, {"int": INT, "float": FLOAT, "bool": BOOL}[expr.kind]

    def expr_Name(self, expr: ast.Name) -> tuple[Any, Type]:
        symbol = self.scope.lookup(expr.ident)
        if symbol is None:
            self.sink.error(Code.UNDECLARED, f"undeclared identifier {expr.ident!r}", expr.span)
            return expr, ERROR
        self.symbols[id(expr)] = symbol
        if isinstance(symbol.type, Texture) and not self.texture_allowed:
            message = f"texture {expr.ident!r} can only be read through a sampler"
            self.sink.error(Code.TYPE_MISMATCH, message, expr.span)
            return expr, ERROR
        return expr, symbol.type

    def expr_UnaryOp(self, expr: ast.UnaryOp) -> tuple[Any, Type]:
        operand, t = self.expr(expr.operand)
        new = dataclasses.replace(expr, operand=operand)
        if t == ERROR:
            return new, ERROR
        if not is_numeric(t):
            self.sink.error(Code.TYPE_MISMATCH, f"operator {expr.op!r} on '{t}'", expr.span)
            return new, ERROR
        assert isinstance(t, Scalar | Vector | Matrix)
        if expr.op == "!":
            return new, with_kind(t, Kind.BOOL)
        if expr.op in ("++", "--"):
            self.require_lvalue(operand)
        return new, t

    def expr_PostfixOp(self, expr: ast.PostfixOp) -> tuple[Any, Type]:
        operand, t = self.expr(expr.operand)
        self.require_lvalue(operand)
        return dataclasses.replace(expr, operand=operand), t

    def expr_BinaryOp(self, expr: ast.BinaryOp) -> tuple[Any, Type]:
        left, lt = self.expr(expr.left)
        right, rt = self.expr(expr.right)
        if ERROR in (lt, rt):
            return dataclasses.replace(expr, left=left, right=right), ERROR
        common = unify(lt, rt)
        if common is None:
            self.sink.error(
                Code.TYPE_MISMATCH,
                f"operator {expr.op!r} cannot combine '{lt}' and '{rt}'",
                expr.span,
            )
            return dataclasses.replace(expr, left=left, right=right), ERROR
        operand_type, _ = common
        if expr.op in _LOGICAL:
            operand_type = with_kind(operand_type, Kind.BOOL)
        if expr.op in _BITWISE and operand_type.kind not in (Kind.INT, Kind.UINT):
            message = f"operator {expr.op!r} needs int or uint operands, not '{operand_type}'"
            self.sink.error(Code.INTEGER_REQUIRED, message, expr.span)
            return dataclasses.replace(expr, left=left, right=right), ERROR
        what = f"operator {expr.op!r}"
        left = self.convert(left, lt, operand_type, what)
        right = self.convert(right, rt, operand_type, what)
        result: Type = operand_type
        if expr.op in _COMPARISON:
            result = with_kind(operand_type, Kind.BOOL)
        return dataclasses.replace(expr, left=left, right=right), result

    def expr_Assign(self, expr: ast.Assign) -> tuple[Any, Type]:
        target, tt = self.expr(expr.target)
        value, vt = self.expr(expr.value)
        self.require_lvalue(target)
        value = self.convert(value, vt, tt, "assignment")
        return dataclasses.replace(expr, target=target, value=value), tt

    def expr_Conditional(self, expr: ast.Conditional) -> tuple[Any, Type]:
        """`c ? a : b`; a vector condition selects per component (HLSL evaluates both)."""
        cond, ct = self.expr(expr.cond)
        then, a = self.expr(expr.then)
        otherwise, b = self.expr(expr.otherwise)
        if ERROR in (a, b, ct):
            return dataclasses.replace(expr, cond=cond, then=then, otherwise=otherwise), ERROR
        common = unify(a, b)
        t: Type = a if a == b else (common[0] if common else ERROR)
        if t == ERROR or not is_numeric(ct):
            self.sink.error(Code.TYPE_MISMATCH, f"'?:' cannot select between '{a}' and '{b}' "
                            f"with a '{ct}' condition", expr.span)  # fmt: skip
            return dataclasses.replace(expr, cond=cond, then=then, otherwise=otherwise), ERROR
        size = max(selected_size(ct), selected_size(t))
        if size > 1 and isinstance(t, Scalar | Vector):
            t = Vector(t.kind, size)
        cond_size = size if selected_size(ct) > 1 else 1
        cond_type = vector_or_scalar(Kind.BOOL, cond_size)
        cond = self.convert(cond, ct, cond_type, "'?:' condition")
        then = self.convert(then, a, t, "'?:'")
        otherwise = self.convert(otherwise, b, t, "'?:'")
        return dataclasses.replace(expr, cond=cond, then=then, otherwise=otherwise), t

    def expr_Comma(self, expr: ast.Comma) -> tuple[Any, Type]:
        left, _ = self.expr(expr.left)
        right, t = self.expr(expr.right)
        return dataclasses.replace(expr, left=left, right=right), t

    def expr_Constructor(self, expr: ast.Constructor) -> tuple[Any, Type]:
        t = self.resolve_type(expr.type)
        args = []
        total = 0
        for a in expr.args:
            value, at = self.expr(a)
            args.append(value)
            if at != ERROR and not is_numeric(at):
                self.sink.error(Code.TYPE_MISMATCH, f"cannot build '{t}' from '{at}'", a.span)
            total += component_total(at)
        new = dataclasses.replace(expr, args=tuple(args))
        expected = component_total(t)
        damaged = any(self.types.get(id(a)) == ERROR for a in args)  # reported already
        if t != ERROR and not damaged and total != expected and not (total == 1 and len(args) == 1):
            self.sink.error(
                Code.TYPE_MISMATCH,
                f"'{t}' needs {expected} components, the arguments give {total}",
                expr.span,
            )
        return new, t

    def expr_Cast(self, expr: ast.Cast) -> tuple[Any, Type]:
        t = self.resolve_type(expr.type)
        operand, ot = self.expr(expr.operand)
        new = dataclasses.replace(expr, operand=operand)
        if ERROR in (t, ot):
            return new, t
        if isinstance(t, Struct) and is_numeric(ot) and component_total(ot) == 1:
            return new, t  # (Struct)0: every member set to the scalar
        if not (is_numeric(t) and is_numeric(ot)) and t != ot:
            self.sink.error(Code.TYPE_MISMATCH, f"cannot cast '{ot}' to '{t}'", expr.span)
        return new, t

    def expr_Member(self, expr: ast.Member) -> tuple[Any, Type]:
        obj, t = self.expr(expr.obj)
        new = dataclasses.replace(expr, obj=obj)
        if t == ERROR:
            return new, ERROR
        if isinstance(t, Struct):
            member = t.field(expr.name)
            if member is None:
                self.sink.error(Code.UNDECLARED, f"'{t}' has no member {expr.name!r}", expr.span)
                return new, ERROR
            return new, member.type
        result = swizzle_type(t, expr.name)
        if result is None:
            self.sink.error(
                Code.BAD_SWIZZLE, f"invalid subscript {expr.name!r} on '{t}'", expr.span
            )
            return new, ERROR
        return new, result

    def expr_Index(self, expr: ast.Index) -> tuple[Any, Type]:
        obj, t = self.expr(expr.obj)
        index, it = self.expr(expr.index)
        if isinstance(it, Scalar | Vector) and (isinstance(it, Scalar) or it.size == 1):
            index = self.convert(index, it, INT, "index")
        elif it != ERROR:
            self.sink.error(
                Code.BAD_INDEX, f"an index must be a scalar, not '{it}'", expr.index.span
            )
        new = dataclasses.replace(expr, obj=obj, index=index)
        self.check_bounds(expr.index, t)
        if isinstance(t, Array):
            return new, t.element
        if isinstance(t, Matrix):
            return new, vector_or_scalar(t.kind, t.cols)
        if isinstance(t, Vector):
            return new, Scalar(t.kind)
        if t != ERROR:
            self.sink.error(Code.BAD_INDEX, f"cannot index '{t}'", expr.span)
        return new, ERROR

    def check_bounds(self, index: Any, t: Type) -> None:
        """A constant index outside the array, matrix or vector is an error, as in fxc."""
        value = constant_index(index)
        length = {Array: "length", Matrix: "rows", Vector: "size"}.get(type(t))
        if value is None or length is None:
            return
        limit = getattr(t, length)
        if not 0 <= value < limit:
            message = f"index {value} is out of bounds for '{t}' (0 to {limit - 1})"
            self.sink.error(Code.INDEX_OUT_OF_BOUNDS, message, index.span)

    def expr_InitList(self, expr: ast.InitList) -> tuple[Any, Type]:
        self.sink.error(Code.SYNTAX, "a '{...}' list is only allowed in an initializer", expr.span)
        return expr, ERROR

    def expr_StringLiteral(self, expr: ast.StringLiteral) -> tuple[Any, Type]:
        return expr, Other("string")

    def expr_Call(self, expr: ast.Call) -> tuple[Any, Type]:
        checked = [self.expr(a) for a in expr.args]
        args = [a for a, _ in checked]
        types = [t for _, t in checked]
        if ERROR in types:
            return dataclasses.replace(expr, args=tuple(args)), ERROR
        if expr.callee in self.functions:
            return self.user_call(expr, args, types)
        if expr.callee in self.typedefs:  # `T(...)` of a typedef'd type is a constructor
            spec = ast.TypeSpec(expr.callee, span=expr.span)
            return self.expr_Constructor(ast.Constructor(spec, tuple(expr.args), span=expr.span))
        if expr.callee in INTRINSICS:
            return self.intrinsic_call(expr, INTRINSICS[expr.callee], args, types)
        if expr.callee in UNSUPPORTED:
            self.sink.error(
                Code.UNSUPPORTED,
                f"intrinsic {expr.callee!r} is not supported on GLSL 330",
                expr.span,
            )
        else:
            self.sink.error(Code.UNDECLARED, f"undeclared identifier {expr.callee!r}", expr.span)
        return dataclasses.replace(expr, args=tuple(args)), ERROR

    def expr_MethodCall(self, expr: ast.MethodCall) -> tuple[Any, Type]:
        """D3D10 texture methods: T.Sample(S, uv), SampleLevel, SampleBias, SampleGrad."""
        self.texture_allowed = True  # the one place a texture is an expression
        try:
            obj, t = self.expr(expr.obj)
        finally:
            self.texture_allowed = False
        checked = [self.expr(a) for a in expr.args]
        new = dataclasses.replace(expr, obj=obj, args=tuple(a for a, _ in checked))
        if t == ERROR or ERROR in (at for _, at in checked):
            return new, ERROR
        method = TEXTURE_METHODS.get(expr.name)
        if not isinstance(t, Texture) or method is None:
            self.sink.error(Code.UNSUPPORTED, f"method {expr.name!r} on '{t}' is not supported",
                            expr.span)  # fmt: skip
            return new, ERROR
        coords = texture_coordinates(t)
        params = [Sampler("STATE"), *(coords if p == "uv" else FLOAT for p in method)]
        if len(checked) != len(params):
            self.sink.error(Code.NO_MATCHING_OVERLOAD,
                            f"{expr.name} takes {len(params)} arguments, not {len(checked)}",
                            expr.span)  # fmt: skip
            return new, ERROR
        sampler_type = checked[0][1]
        if not (isinstance(expr.obj, ast.Name) and isinstance(expr.args[0], ast.Name)):
            self.sink.error(Code.UNSUPPORTED, f"{expr.name}: the texture and the sampler must be "
                            "effect parameters named directly", expr.span)  # fmt: skip
            return new, ERROR
        if not isinstance(sampler_type, Sampler):
            self.sink.error(Code.TYPE_MISMATCH, f"{expr.name} needs a SamplerState first, not "
                            f"'{sampler_type}'", expr.args[0].span)  # fmt: skip
            return new, ERROR
        args = [checked[0][0]] + [
            self.convert(a, at, p, f"argument of {expr.name!r}")
            for (a, at), p in zip(checked[1:], params[1:], strict=True)
        ]
        return dataclasses.replace(new, args=tuple(args)), Vector(Kind.FLOAT, 4)

    def intrinsic_call(
        self, expr: ast.Call, intrinsic: Intrinsic, args: list[Any], types: list[Type]
    ) -> tuple[Any, Type]:
        try:
            match = match_intrinsic(intrinsic, types)
        except NoMatch as exc:
            self.sink.error(Code.NO_MATCHING_OVERLOAD, f"{intrinsic.name}: {exc}", expr.span)
            return dataclasses.replace(expr, args=tuple(args)), ERROR
        what = f"argument of {intrinsic.name!r}"
        self.settle_untyped_samplers(args, types, match.params)
        args = [
            self.convert(a, t, p, what) for a, t, p in zip(args, types, match.params, strict=True)
        ]
        new = dataclasses.replace(expr, args=tuple(args))
        self.calls[id(new)] = IntrinsicCall(intrinsic, match)
        return new, match.result

    def settle_untyped_samplers(self, args: list[Any], types: list[Type],
                                params: tuple[Type, ...]) -> None:  # fmt: skip
        """A D3D9 `sampler` takes the dimension of the first tex* call that reads it (GLSL
        needs sampler2D or samplerCube)."""
        for index, (arg, t, p) in enumerate(zip(args, types, params, strict=True)):
            symbol = self.symbols.get(id(arg)) if isinstance(arg, ast.Name) else None
            if t == Sampler("") and isinstance(p, Sampler) and symbol is not None:
                symbol.type = p
                types[index] = p

    def user_call(self, expr: ast.Call, args: list[Any], types: list[Type]) -> tuple[Any, Type]:
        overloads = self.functions[expr.callee]
        candidates = [
            ([p.type for p in f.params], sum(d is not None for d in f.defaults)) for f in overloads
        ]
        best = rank_user_overloads(candidates, types)
        if best is None:
            spelled = ", ".join(str(t) for t in types)
            self.sink.error(
                Code.NO_MATCHING_OVERLOAD,
                f"no overload of {expr.callee!r} takes ({spelled})",
                expr.span,
            )
            return dataclasses.replace(expr, args=tuple(args)), ERROR
        info = overloads[best]
        what = f"argument of {expr.callee!r}"
        args = [
            self.convert(a, t, p.type, what)
            for a, t, p in zip(args, types, info.params, strict=False)
        ]
        args += self.default_arguments(info, len(args))
        new = dataclasses.replace(expr, args=tuple(args))
        self.calls[id(new)] = UserCall(info)
        if self.current is not None:
            self.call_edges.setdefault(id(self.current), set()).add(id(info))
        return new, info.return_type

    def default_arguments(self, info: FunctionInfo, given: int) -> list[Any]:
        """The checked default values of the parameters a call leaves out."""
        filled = []
        saved, self.scope = self.scope, self.globals  # defaults see only globals
        for param, default in zip(info.params[given:], info.defaults[given:], strict=False):
            value, t = self.expr(default)
            filled.append(self.convert(value, t, param.type, "default argument"))
        self.scope = saved
        return filled

    def require_lvalue(self, expr: Any) -> None:
        base = expr
        while isinstance(base, ast.Member | ast.Index):
            base = base.obj
        symbol = self.symbols.get(id(base)) if isinstance(base, ast.Name) else None
        if symbol is None and isinstance(base, ast.Name):
            return  # undeclared: already reported
        if symbol is None or symbol.const or symbol.kind is SymbolKind.GLOBAL:
            what = "a uniform parameter" if symbol and symbol.kind is SymbolKind.GLOBAL else "this"
            self.sink.error(Code.NOT_LVALUE, f"cannot assign to {what} (not an l-value)", expr.span)
            return
        repeated = _repeated_swizzle(expr, self.types)
        if repeated is not None:
            message = f"cannot assign to swizzle {repeated!r}: it names a component twice"
            self.sink.error(Code.NOT_LVALUE, message, expr.span)
