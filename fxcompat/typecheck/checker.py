"""The type checker's walk: resolves names, types every expression, and rewrites the tree so
that every implicit HLSL conversion is an explicit `ast.Convert` node.

The result is a `TypedModule` (see `typecheck/__init__.py`) holding the rewritten module and
side tables from node to type, symbol and call target. Errors are collected (several per run)
and raised together; warnings such as X3206 travel with the result. `Checker` is the top of the
checker's layers and owns the module level: structs, typedefs, globals, functions (a prototype
completed by its definition), calls to functions never defined, and recursion. Statements,
expressions and the shared state are the layers below (`statements.py`, `expressions.py`,
`state.py`).
"""

from __future__ import annotations

import dataclasses
from typing import Any

from fxcompat import ast
from fxcompat.diagnostics import Code
from fxcompat.typecheck.rules import always_returns
from fxcompat.typecheck.scope import Symbol, SymbolKind
from fxcompat.typecheck.state import ERROR, FunctionInfo, UserCall
from fxcompat.typecheck.statements import StatementChecker
from fxcompat.types import Other, Struct, StructField


class Checker(StatementChecker):
    """Walks a module once; see `check()` in the package for the entry point."""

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
            if not self.fits(Struct(decl.name, tuple(fields)), f.span):
                break  # the struct's members so far already hold too much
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
        self.remember_constant(symbol, decl.init)
        checked = dataclasses.replace(decl, init=init)
        self.global_decls[decl.name] = checked  # the typed initializer, for GLSL and defaults
        return checked

    # ---- functions

    def check_function(self, decl: ast.FunctionDecl) -> ast.FunctionDecl:
        self.check_attributes(decl)
        scope = self.globals.child()
        params = []
        for p in decl.params:
            t = self.with_dims(self.resolve_type(p.type), p.array_dims)
            const = "const" in p.modifiers  # `in const float k`: the body may not write it
            symbol = Symbol(
                p.name, SymbolKind.PARAM, t, p.span, const, p.semantic, modifiers=p.modifiers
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


__all__ = ["Checker"]
