"""Name resolution for the checker: `Symbol`s and nested `Scope`s.

A symbol is created once per declaration and shared by every `Name` that resolves to it, so
later stages (renaming for GLSL, the list of parameters a pass uses) work on symbols, never on
spellings. HLSL lets a local shadow a global (`View` the matrix and a local `View`); scopes
model that exactly.
"""

from __future__ import annotations

import enum
from dataclasses import field

from fxcompat.records import record
from fxcompat.source import Span
from fxcompat.types import Type


class SymbolKind(enum.Enum):
    GLOBAL = "global"  # a uniform parameter (or sampler/texture) of the effect
    STATIC = "static"  # a static global: a shader-private variable with an initializer
    LOCAL = "local"
    PARAM = "param"


@record(eq=False, slots=True)
class Symbol:
    # Compared by identity: two locals named `i` in different blocks are different symbols.
    name: str
    kind: SymbolKind
    type: Type
    span: Span
    const: bool = False
    semantic: str | None = None
    modifiers: tuple[str, ...] = ()


@record(slots=True)
class Scope:
    parent: Scope | None = None
    names: dict[str, Symbol] = field(default_factory=dict)

    def lookup(self, name: str) -> Symbol | None:
        scope: Scope | None = self
        while scope is not None:
            if name in scope.names:
                return scope.names[name]
            scope = scope.parent
        return None

    def visible(self) -> list[str]:
        """Every name `lookup` can find from here, the innermost scope's first."""
        names: list[str] = []
        scope: Scope | None = self
        while scope is not None:
            names += scope.names
            scope = scope.parent
        return names

    def declare(self, symbol: Symbol) -> Symbol | None:
        """Add `symbol`; returns the symbol it clashes with in this same scope, if any."""
        previous = self.names.get(symbol.name)
        if previous is None:
            self.names[symbol.name] = symbol
        return previous

    def child(self) -> Scope:
        return Scope(self)
