"""Semantic analysis: `check(module) -> TypedModule`.

The typed module is the hand-off to everything after the front end (effect building, GLSL,
the reference renderer): the module with every implicit conversion made explicit, and side
tables from node to type, resolved symbol and call target (nodes are frozen, so types live
beside them rather than on them).
"""

from __future__ import annotations

from dataclasses import field
from typing import Any

from fxcompat import ast
from fxcompat.diagnostics import Diagnostic, FxError, Severity
from fxcompat.parse import too_deep
from fxcompat.records import record
from fxcompat.typecheck.checker import Checker
from fxcompat.typecheck.rules import matrix_elements
from fxcompat.typecheck.scope import Symbol, SymbolKind
from fxcompat.typecheck.state import ERROR, FunctionInfo, IntrinsicCall, UserCall
from fxcompat.types import Struct, Type


@record(frozen=True, eq=False)
class TypedModule:
    # module: the rewritten tree; structs/globals/functions: what the module declares;
    # warnings: non-fatal diagnostics (X3206 ...). The private tables are keyed by node id and
    # stay valid because `_keep` holds every node they mention.
    module: ast.Module
    structs: dict[str, Struct]
    globals: dict[str, Symbol]
    global_decls: dict[str, ast.VarDecl]
    functions: dict[str, list[FunctionInfo]]
    warnings: tuple[Diagnostic, ...]
    _types: dict[int, Type]
    _symbols: dict[int, Symbol]
    _calls: dict[int, IntrinsicCall | UserCall]
    _keep: tuple[Any, ...]
    _global_writes: dict[int, tuple[Symbol, ...]] = field(default_factory=dict)
    _state_textures: dict[int, Symbol] = field(default_factory=dict)

    def type_of(self, node: Any) -> Type:
        """The type of an expression node of this module (KeyError for foreign nodes)."""
        return self._types[id(node)]

    def symbol_of(self, node: Any) -> Symbol | None:
        """The symbol a Name (or a local VarDecl) resolves to."""
        return self._symbols.get(id(node))

    def call_target(self, call: ast.Call) -> IntrinsicCall | UserCall:
        return self._calls[id(call)]

    def globals_written(self, info: FunctionInfo) -> tuple[Symbol, ...]:
        """The effect parameters `info`'s own body assigns to (fxc's /Gec: each shader then
        works on a copy initialised from the parameter), in the order first written."""
        return self._global_writes.get(id(info), ())

    def state_texture(self, sampler: Symbol | None) -> Symbol | None:
        """The texture a D3D10 SamplerState read by tex2D & co. samples (its `Texture = <T>`
        field), or None for any other symbol."""
        return self._state_textures.get(id(sampler)) if sampler is not None else None

    def function(self, name: str) -> FunctionInfo | None:
        """The first function with a body called `name` (entry points are not overloaded)."""
        candidates = [f for f in self.functions.get(name, []) if f.decl.body is not None]
        return candidates[0] if candidates else None


def check(module: ast.Module) -> TypedModule:
    """Type-check `module`; raises FxError carrying every error found (warnings kept)."""
    checker = Checker()
    try:
        rewritten = checker.check_module(module)
    except RecursionError:
        # Thousands of nested calls or unary operators nest deeper than Python's stack.
        raise too_deep(module) from None
    errors = [d for d in checker.sink.items if d.severity is Severity.ERROR]
    if errors:
        raise FxError(errors)
    return TypedModule(
        module=rewritten,
        structs=checker.structs,
        globals=dict(checker.globals.names),
        global_decls=checker.global_decls,
        functions=checker.functions,
        warnings=tuple(checker.sink.warnings),
        _types=checker.types,
        _symbols=checker.symbols,
        _calls=checker.calls,
        _keep=tuple(checker.keep),
        _global_writes={k: tuple(v) for k, v in checker.global_writes.items()},
        _state_textures=dict(checker.state_textures),
    )


__all__ = [
    "ERROR",
    "FunctionInfo",
    "IntrinsicCall",
    "Symbol",
    "SymbolKind",
    "TypedModule",
    "UserCall",
    "check",
    "matrix_elements",
]
