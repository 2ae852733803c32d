"""The type checker's state: the side tables, scopes and declarations, and the bookkeeping
every rule uses (recording a node's type, inserting an implicit conversion, resolving a type).

`CheckerState` is the bottom of the checker's layers: `expressions.ExpressionChecker` types
expressions on it, `statements.StatementChecker` walks statements and initializers, and
`checker.Checker` walks the module's declarations and functions. It also owns the records the
tables hold: `FunctionInfo` per user function, `IntrinsicCall`/`UserCall` per call, and `ERROR`,
the type of an expression that already produced a diagnostic.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from typing import Any

from fxcompat import ast, constfold
from fxcompat.constfold import NotConstant, Values, as_kind, value_shape
from fxcompat.constvalue import Value
from fxcompat.diagnostics import Code, DiagnosticSink
from fxcompat.records import record
from fxcompat.suggest import did_you_mean, keyword_hint
from fxcompat.typecheck.calls import Match
from fxcompat.typecheck.convert import Loss, assign_conversion
from fxcompat.typecheck.intrinsics import Intrinsic
from fxcompat.typecheck.scope import Scope, Symbol
from fxcompat.types import (
    Array,
    Kind,
    Matrix,
    Other,
    Scalar,
    Struct,
    Texture,
    Type,
    Vector,
    builtin_names,
    component_count,
    kind_of,
    parse_builtin,
)

ERROR = Other("<error>")  # the type of an expression that already produced a diagnostic
MAX_ARRAY_LENGTH = 65536  # fxc's bound on an array dimension (X3059)
# The most scalar components one array or struct may hold in all: 65536 float4 registers,
# the largest single array X3059 lets through. A struct of arrays made an array multiplies
# past what any shader stage holds (and what a renderer can allocate); it is refused here.
MAX_COMPONENTS = MAX_ARRAY_LENGTH * 4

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


class Constants(Mapping[str, Values]):
    """The values of the constants visible from a scope, by name, for `constfold`: a local
    shadows a global of the same name, and a name that is not a constant is not found."""

    def __init__(self, scope: Scope, known: dict[int, Values]):
        self.scope = scope
        self.known = known

    def __getitem__(self, name: str) -> Values:
        symbol = self.scope.lookup(name)
        if symbol is None or id(symbol) not in self.known:
            raise KeyError(name)
        return self.known[id(symbol)]

    def __iter__(self) -> Iterator[str]:
        return (name for name in dict.fromkeys(self.scope.visible()) if name in self)

    def __len__(self) -> int:
        return sum(1 for _ in self)


@record(frozen=True, slots=True)
class IntrinsicCall:
    intrinsic: Intrinsic
    match: Match


@record(frozen=True, slots=True)
class UserCall:
    function: FunctionInfo


@record(slots=True)
class FunctionInfo:
    # One user function: its (rewritten) declaration, parameter symbols and return type.
    decl: ast.FunctionDecl
    params: tuple[Symbol, ...]
    return_type: Type
    # Default arguments, which HLSL lets a prototype give and the definition omit.
    defaults: tuple[Any, ...] = ()


class CheckerState:
    """What the walk knows so far; see `check()` in the package for the entry point."""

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
        # FunctionInfo id -> the effect parameters that function assigns to (fxc /Gec), and
        # the parameters already warned about.
        self.global_writes: dict[int, list[Symbol]] = {}
        self.warned_globals: set[int] = set()
        # SamplerState symbol id -> the texture its block names, for tex2D(S, ...) (samplers.py)
        self.state_textures: dict[int, Symbol] = {}
        # Values of `const` globals and locals with constant initializers, by id(symbol): what
        # array sizes and case labels may name (`static const int N = 4; float4 L[N * 2];`).
        self.constants: dict[int, Values] = {}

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
        if isinstance(builtin, Texture) and spec.params and not _float_element(builtin.element):
            # Texture2D<int4> holds integers, which GL reads through isampler*: not done here.
            message = f"texture element type {spec.params[0]!r}: only float elements are supported"
            self.sink.error(Code.UNSUPPORTED, message, spec.span)
            return ERROR
        if builtin is not None:
            return builtin
        if spec.name in self.structs:
            return self.structs[spec.name]
        if spec.name in self.typedefs:
            return self.typedefs[spec.name]
        known = [*builtin_names(), *self.structs, *self.typedefs]
        hint = keyword_hint(spec.name) or did_you_mean(spec.name, known)
        self.sink.error(Code.UNDECLARED, f"undeclared type {spec.name!r}{hint}", spec.span)
        return ERROR

    def with_dims(self, t: Type, dims: tuple[Any, ...]) -> Type:
        if len(dims) > 1:
            span = dims[0].span if dims[0] is not None else ast.NO_SPAN
            self.sink.error(Code.UNSUPPORTED, "arrays of arrays are not supported on GLSL 330",
                            span)  # fmt: skip
            return ERROR
        for dim in reversed(dims):
            length = self.constant_int(dim)
            if dim is not None and length is None:
                return ERROR  # already reported; the error type silences follow-on errors
            t = Array(t, length if length is not None else 0)
            if not self.fits(t, dim.span if dim is not None else ast.NO_SPAN):
                return ERROR
        return t

    def fits(self, t: Type, span: Any) -> bool:
        """Whether `t` holds at most MAX_COMPONENTS scalars in all; else an error (X3059)."""
        count = component_count(t)
        if count <= MAX_COMPONENTS:
            return True
        message = (
            f"'{t}' holds {count} components in all; one array or struct may hold at most "
            f"{MAX_COMPONENTS} ({MAX_ARRAY_LENGTH} float4), more than any shader stage has "
            "registers for"
        )
        self.sink.error(Code.ARRAY_SIZE_RANGE, message, span)
        return False

    def constant_int(self, expr: Any) -> int | None:
        """An array size: a constant integer expression of literals and earlier constants,
        1 to 65536 (fxc's X3058 and X3059); None (after an error) when it is not one."""
        if expr is None:
            return None
        try:
            length = constfold.constant_int(expr, self.constant_env())
        except NotConstant as exc:
            message = f"array dimensions must be constant integer expressions ({exc})"
            self.sink.error(Code.ARRAY_SIZE, message, expr.span)
            return None
        if not 1 <= length <= MAX_ARRAY_LENGTH:
            message = f"array dimension must be between 1 and {MAX_ARRAY_LENGTH}, not {length}"
            self.sink.error(Code.ARRAY_SIZE_RANGE, message, expr.span)
            return None
        return length

    def constant_env(self) -> Constants:
        """The constants visible where the checker is: a function's scope while it checks a
        body, else the globals (declarations, structs, function parameters)."""
        return Constants(self.scope if self.current is not None else self.globals, self.constants)

    def remember_constant(self, symbol: Symbol, init: Any) -> None:
        """Record the value of a `const` declaration whose initializer folds (silently keep
        nothing otherwise: a use that needs the value reports it)."""
        count = component_count(symbol.type)
        if not symbol.const or init is None or count == 0 or _holds_struct(symbol.type):
            return
        try:
            values = constfold.constant_value(init, self.constant_env())
        except NotConstant:
            return
        if values.size == 1 and count > 1:
            values = Value(values.items * count, values.kind)
        if values.size != count:
            return
        shaped = as_kind(values, kind_of(symbol.type)).reshape(value_shape(symbol.type))
        self.constants[id(symbol)] = shaped


def _holds_struct(t: Type) -> bool:
    while isinstance(t, Array):
        t = t.element
    return isinstance(t, Struct)


__all__ = ["ERROR", "CheckerState", "FunctionInfo", "IntrinsicCall", "UserCall"]


def _float_element(element: Type | None) -> bool:
    """Whether a templated texture's element (`Texture2D<float2>`) is float components."""
    return isinstance(element, Scalar | Vector) and element.kind.is_float
