"""The effect-file syntax tree: one frozen dataclass per HLSL/FX construct, a `NodeVisitor`
and `dump()`.

Nodes hold no behaviour and no types: the checker keeps types in a side table
(`typecheck.TypedModule.type_of`). Every node ends with a keyword-only `span` locating it in the
original (pre-preprocessing) source. Sequences are tuples so nodes stay hashable.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from dataclasses import field
from typing import Any, ClassVar

from fxcompat.records import record
from fxcompat.source import Span

NO_SPAN = Span("<generated>", 0, 0, 0, 0)


# ---- types ---------------------------------------------------------------------------------


@record(frozen=True, slots=True)
class TypeSpec:
    # name: a built-in type keyword (float4x4, sampler2D, vector, ...) or a struct/typedef name;
    # params: template arguments of vector<T,N> / matrix<T,R,C>; modifiers: const, row_major ...
    name: str
    params: tuple[str | int, ...] = ()
    modifiers: tuple[str, ...] = ()
    span: Span = field(default=NO_SPAN, kw_only=True, compare=False)


# ---- expressions ---------------------------------------------------------------------------


@record(frozen=True, slots=True)
class Name:
    # A reference to a variable, parameter or global by identifier.
    ident: str
    span: Span = field(default=NO_SPAN, kw_only=True, compare=False)


@record(frozen=True, slots=True)
class Literal:
    # value: the number or bool; kind: 'int' | 'float' | 'bool'; text: as written (suffix kept).
    value: int | float | bool
    kind: str
    text: str
    span: Span = field(default=NO_SPAN, kw_only=True, compare=False)


@record(frozen=True, slots=True)
class UnaryOp:
    # op: '-', '+', '!', '~', '++', '--' applied before operand.
    op: str
    operand: Expr
    span: Span = field(default=NO_SPAN, kw_only=True, compare=False)


@record(frozen=True, slots=True)
class PostfixOp:
    # op: '++' or '--' applied after operand.
    op: str
    operand: Expr
    span: Span = field(default=NO_SPAN, kw_only=True, compare=False)


@record(frozen=True, slots=True)
class BinaryOp:
    # A C binary operator (arithmetic, comparison, logical, bitwise, shift) on left and right.
    op: str
    left: Expr
    right: Expr
    span: Span = field(default=NO_SPAN, kw_only=True, compare=False)


@record(frozen=True, slots=True)
class Assign:
    # target op= value; op is '=' or a compound operator such as '+='.
    op: str
    target: Expr
    value: Expr
    span: Span = field(default=NO_SPAN, kw_only=True, compare=False)


@record(frozen=True, slots=True)
class Conditional:
    # cond ? then : otherwise (component-wise in HLSL for vector conditions).
    cond: Expr
    then: Expr
    otherwise: Expr
    span: Span = field(default=NO_SPAN, kw_only=True, compare=False)


@record(frozen=True, slots=True)
class Comma:
    # left, right: evaluates both, yields right.
    left: Expr
    right: Expr
    span: Span = field(default=NO_SPAN, kw_only=True, compare=False)


@record(frozen=True, slots=True)
class Call:
    # A call of an intrinsic or user function by name.
    callee: str
    args: tuple[Expr, ...]
    span: Span = field(default=NO_SPAN, kw_only=True, compare=False)


@record(frozen=True, slots=True)
class MethodCall:
    # obj.name(args): D3D10 texture methods (`T.Sample(S, uv)`, `T.SampleLevel(...)`).
    obj: Expr
    name: str
    args: tuple[Expr, ...]
    span: Span = field(default=NO_SPAN, kw_only=True, compare=False)


@record(frozen=True, slots=True)
class Constructor:
    # type(args): float4(v, 1.0), float3x3(r0, r1, r2).
    type: TypeSpec
    args: tuple[Expr, ...]
    span: Span = field(default=NO_SPAN, kw_only=True, compare=False)


@record(frozen=True, slots=True)
class Cast:
    # (type)operand, including (Struct)0 zero-construction; array_dims: the sizes of an array
    # cast `(float[4])v`, written before the operand but kept last so plain casts omit it.
    type: TypeSpec
    operand: Expr
    array_dims: tuple[Expr, ...] = ()
    span: Span = field(default=NO_SPAN, kw_only=True, compare=False)


@record(frozen=True, slots=True)
class Member:
    # obj.name: a struct member, a swizzle (.xyz/.rgba) or a matrix element (._m01/._12).
    obj: Expr
    name: str
    span: Span = field(default=NO_SPAN, kw_only=True, compare=False)


@record(frozen=True, slots=True)
class Index:
    # obj[index]: array element, vector component or matrix row.
    obj: Expr
    index: Expr
    span: Span = field(default=NO_SPAN, kw_only=True, compare=False)


@record(frozen=True, slots=True)
class InitList:
    # { a, b, {c, d} }: a brace initializer, flattened by the checker as HLSL does.
    items: tuple[Expr, ...]
    span: Span = field(default=NO_SPAN, kw_only=True, compare=False)


@record(frozen=True, slots=True)
class StringLiteral:
    # "text" (annotations only); value is unescaped.
    value: str
    span: Span = field(default=NO_SPAN, kw_only=True, compare=False)


@record(frozen=True, slots=True)
class Convert:
    # Inserted by the checker only: an implicit conversion of operand to the type named by
    # `to` (a types.Type rendered by name; the checker's side table holds the real type).
    operand: Expr
    to: str
    span: Span = field(default=NO_SPAN, kw_only=True, compare=False)


Expr = (
    Name
    | Literal
    | UnaryOp
    | PostfixOp
    | BinaryOp
    | Assign
    | Conditional
    | Comma
    | Call
    | MethodCall
    | Constructor
    | Cast
    | Member
    | Index
    | InitList
    | StringLiteral
    | Convert
)


# ---- sampler states, annotations -----------------------------------------------------------


@record(frozen=True, slots=True)
class TextureRef:
    # <Name> on the right of `Texture =` in a sampler_state or pass; index: the element of an
    # array parameter, `<g_Lights[0]>` (fixed-function light states), else None.
    name: str
    index: int | None = None
    span: Span = field(default=NO_SPAN, kw_only=True, compare=False)


@record(frozen=True, slots=True)
class CompileShader:
    # compile profile entry(args): the shader of a pass, with compile-time uniform arguments.
    profile: str
    entry: str
    args: tuple[Expr, ...]
    span: Span = field(default=NO_SPAN, kw_only=True, compare=False)


@record(frozen=True, slots=True)
class NullValue:
    # `NULL` as a state value (no shader for this stage).
    span: Span = field(default=NO_SPAN, kw_only=True, compare=False)


StateValue = Expr | TextureRef | CompileShader | NullValue


@record(frozen=True, slots=True)
class StateAssign:
    # name[index] = value; in a sampler_state block or a pass.
    name: str
    index: int | None
    value: StateValue
    span: Span = field(default=NO_SPAN, kw_only=True, compare=False)


@record(frozen=True, slots=True)
class SamplerStateBlock:
    # sampler_state { states }
    states: tuple[StateAssign, ...]
    span: Span = field(default=NO_SPAN, kw_only=True, compare=False)


@record(frozen=True, slots=True)
class Annotation:
    # <type name = value;> attached to a parameter, technique or pass.
    type: TypeSpec
    name: str
    value: Expr
    span: Span = field(default=NO_SPAN, kw_only=True, compare=False)


@record(frozen=True, slots=True)
class Register:
    # : register(space, slot[index]) or : packoffset(c0.x): kind is 'register'/'packoffset',
    # args the names ('vs', 'c15' / 'c0', 'x'), index the optional [n]; for the effect model.
    kind: str
    args: tuple[str, ...]
    index: int | None = None
    span: Span = field(default=NO_SPAN, kw_only=True, compare=False)


# ---- declarations --------------------------------------------------------------------------


@record(frozen=True, slots=True)
class VarDecl:
    # One declared variable (global, local or struct-free): storage classes, type, name, array
    # sizes, semantic, registers (each `: register(...)` in order, one per stage as in
    # `register(vs, c4) : register(ps, c0)`), annotations and initializer (or sampler_state
    # block).
    storage: tuple[str, ...]
    type: TypeSpec
    name: str
    array_dims: tuple[Expr | None, ...]
    semantic: str | None
    registers: tuple[Register, ...]
    annotations: tuple[Annotation, ...]
    init: Expr | SamplerStateBlock | None
    span: Span = field(default=NO_SPAN, kw_only=True, compare=False)


@record(frozen=True, slots=True)
class StructField:
    # A struct member with interpolation modifiers and semantic.
    modifiers: tuple[str, ...]
    type: TypeSpec
    name: str
    array_dims: tuple[Expr | None, ...]
    semantic: str | None
    span: Span = field(default=NO_SPAN, kw_only=True, compare=False)


@record(frozen=True, slots=True)
class StructDecl:
    # struct name { fields };
    name: str
    fields: tuple[StructField, ...]
    span: Span = field(default=NO_SPAN, kw_only=True, compare=False)


@record(frozen=True, slots=True)
class TypedefDecl:
    # typedef type name[dims];
    type: TypeSpec
    name: str
    array_dims: tuple[Expr | None, ...]
    span: Span = field(default=NO_SPAN, kw_only=True, compare=False)


@record(frozen=True, slots=True)
class Param:
    # A function parameter: in/out/inout/uniform modifiers, type, name, semantic, default.
    modifiers: tuple[str, ...]
    type: TypeSpec
    name: str
    array_dims: tuple[Expr | None, ...]
    semantic: str | None
    default: Expr | None
    span: Span = field(default=NO_SPAN, kw_only=True, compare=False)


# ---- statements ----------------------------------------------------------------------------


@record(frozen=True, slots=True)
class Block:
    # { statements }; attributes: `[isolate] { ... }` (fxc ignores ones it does not know).
    stmts: tuple[Stmt, ...]
    attributes: tuple[str, ...] = ()
    span: Span = field(default=NO_SPAN, kw_only=True, compare=False)


@record(frozen=True, slots=True)
class DeclStmt:
    # One local declaration statement declaring one or more variables.
    decls: tuple[VarDecl, ...]
    span: Span = field(default=NO_SPAN, kw_only=True, compare=False)


@record(frozen=True, slots=True)
class ExprStmt:
    # expr;
    expr: Expr
    span: Span = field(default=NO_SPAN, kw_only=True, compare=False)


@record(frozen=True, slots=True)
class EmptyStmt:
    # ;
    span: Span = field(default=NO_SPAN, kw_only=True, compare=False)


@record(frozen=True, slots=True)
class Return:
    # return value;
    value: Expr | None
    span: Span = field(default=NO_SPAN, kw_only=True, compare=False)


@record(frozen=True, slots=True)
class If:
    # [attributes] if (cond) then else otherwise
    attributes: tuple[str, ...]
    cond: Expr
    then: Stmt
    otherwise: Stmt | None
    span: Span = field(default=NO_SPAN, kw_only=True, compare=False)


@record(frozen=True, slots=True)
class For:
    # [attributes] for (init; cond; step) body
    attributes: tuple[str, ...]
    init: DeclStmt | ExprStmt | None
    cond: Expr | None
    step: Expr | None
    body: Stmt
    span: Span = field(default=NO_SPAN, kw_only=True, compare=False)


@record(frozen=True, slots=True)
class While:
    # [attributes] while (cond) body
    attributes: tuple[str, ...]
    cond: Expr
    body: Stmt
    span: Span = field(default=NO_SPAN, kw_only=True, compare=False)


@record(frozen=True, slots=True)
class DoWhile:
    # [attributes] do body while (cond);
    attributes: tuple[str, ...]
    body: Stmt
    cond: Expr
    span: Span = field(default=NO_SPAN, kw_only=True, compare=False)


@record(frozen=True, slots=True)
class Case:
    # case value: stmts (value None for `default:`); falls through like C.
    value: Expr | None
    stmts: tuple[Stmt, ...]
    span: Span = field(default=NO_SPAN, kw_only=True, compare=False)


@record(frozen=True, slots=True)
class Switch:
    # [attributes] switch (cond) { cases }
    attributes: tuple[str, ...]
    cond: Expr
    cases: tuple[Case, ...]
    span: Span = field(default=NO_SPAN, kw_only=True, compare=False)


@record(frozen=True, slots=True)
class Break:
    span: Span = field(default=NO_SPAN, kw_only=True, compare=False)


@record(frozen=True, slots=True)
class Continue:
    span: Span = field(default=NO_SPAN, kw_only=True, compare=False)


@record(frozen=True, slots=True)
class Discard:
    span: Span = field(default=NO_SPAN, kw_only=True, compare=False)


Stmt = (
    Block
    | DeclStmt
    | ExprStmt
    | EmptyStmt
    | Return
    | If
    | For
    | While
    | DoWhile
    | Switch
    | Break
    | Continue
    | Discard
)


@record(frozen=True, slots=True)
class FunctionDecl:
    # A function: storage classes, return type, name, params, return semantic, body (None for a
    # forward declaration); attributes: the names of `[maxtempreg(16)]`-style prefixes.
    storage: tuple[str, ...]
    return_type: TypeSpec
    name: str
    params: tuple[Param, ...]
    semantic: str | None
    body: Block | None
    attributes: tuple[str, ...] = ()
    span: Span = field(default=NO_SPAN, kw_only=True, compare=False)


@record(frozen=True, slots=True)
class Pass:
    # pass name <annotations> { states }
    name: str | None
    annotations: tuple[Annotation, ...]
    states: tuple[StateAssign, ...]
    span: Span = field(default=NO_SPAN, kw_only=True, compare=False)


@record(frozen=True, slots=True)
class Technique:
    # technique[10] name <annotations> { passes }; keyword: the spelling used.
    keyword: str
    name: str | None
    annotations: tuple[Annotation, ...]
    passes: tuple[Pass, ...]
    span: Span = field(default=NO_SPAN, kw_only=True, compare=False)


@record(frozen=True, slots=True)
class CBufferDecl:
    # cbuffer/tbuffer name : register { declarations }: members are ordinary parameters.
    keyword: str
    name: str
    register: Register | None
    decls: tuple[DeclStmt, ...]
    span: Span = field(default=NO_SPAN, kw_only=True, compare=False)


Decl = StructDecl | TypedefDecl | DeclStmt | FunctionDecl | Technique | CBufferDecl


@record(frozen=True, slots=True)
class Module:
    # A whole effect file after preprocessing: its top-level declarations in source order.
    decls: tuple[Decl, ...]
    span: Span = field(default=NO_SPAN, kw_only=True, compare=False)


Node = (
    Expr
    | StateValue
    | Stmt
    | Decl
    | Module
    | TypeSpec
    | Annotation
    | Register
    | VarDecl
    | StructField
    | Param
    | Pass
    | StateAssign
    | SamplerStateBlock
    | Case
)


# ---- traversal -----------------------------------------------------------------------------


def children(node: Any) -> list[Any]:
    """The child nodes of `node` in field order (tuples flattened, non-nodes skipped)."""
    out: list[Any] = []
    for f in dataclasses.fields(node):
        if f.name == "span":
            continue
        value = getattr(node, f.name)
        items = value if isinstance(value, tuple) else (value,)
        out.extend(item for item in items if dataclasses.is_dataclass(item))
    return out


class NodeVisitor:
    """Dispatches `visit(node)` to `visit_<ClassName>`, falling back to `generic_visit`."""

    _cache: ClassVar[dict[tuple[type, type], str]] = {}

    def visit(self, node: Any) -> Any:
        method = getattr(self, "visit_" + type(node).__name__, None)
        if method is None:
            return self.generic_visit(node)
        return method(node)

    def generic_visit(self, node: Any) -> Any:
        for child in children(node):
            self.visit(child)
        return None


def init_list_leaves(init: InitList) -> list[Any]:
    """The values of a `{...}` list with nested lists flattened, in order (as HLSL reads them)."""
    out: list[Any] = []
    for item in init.items:
        out += init_list_leaves(item) if isinstance(item, InitList) else [item]
    return out


def walk(node: Any) -> list[Any]:
    """`node` and every node below it, depth first, in source order."""
    # A stack, not recursion: a 10,000-term sum is a tree 10,000 deep.
    out: list[Any] = []
    stack = [node]
    while stack:
        current = stack.pop()
        out.append(current)
        stack.extend(reversed(children(current)))
    return out


def deepest(node: Any, limit: int) -> Any:
    """The first node (in source order) `limit` levels below `node`, else the deepest one:
    where a tree too deep for a stage's recursion crosses the depth, to locate the error."""
    found, most = node, 0
    stack = [(node, 0)]
    while stack:
        current, depth = stack.pop()
        if depth >= limit:
            return current
        if depth > most:
            found, most = current, depth
        stack.extend((child, depth + 1) for child in reversed(children(current)))
    return found


def left_chain(
    node: BinaryOp, through: Callable[[BinaryOp], bool] | None = None
) -> tuple[Any, list[BinaryOp]]:
    """A left-associative chain `a + b - c ...` as its leftmost operand and its operators,
    innermost (`a + b`) first, so a stage can walk a sum of any length in a loop instead of
    recursing once per term. `through(op)` (all by default) says whether the chain goes on
    into a left operand that is itself a BinaryOp; where it does not, that operand is the leaf.
    """
    spine = [node]
    left = node.left
    while isinstance(left, BinaryOp) and (through is None or through(left)):
        spine.append(left)
        left = left.left
    spine.reverse()
    return left, spine


def dump(node: Any, indent: int = 0) -> str:
    """A readable, span-free rendering of the tree, one node per line (for --stage parse).

    A chain of two or more binary operators prints flat, as `BinaryOp chain` with its operands
    and operators left to right (grouped from the left), not 10,000 levels deep; the tree is
    walked with a stack, so no input is too deep to print.
    """
    lines: list[str] = []
    # (value, depth, field name): a field prints as `name: value`, or `name:` above its nodes.
    stack: list[tuple[Any, int, str | None]] = [(node, indent, None)]
    while stack:
        value, depth, name = stack.pop()
        pad = "  " * depth
        if name is not None:
            if isinstance(value, tuple) and any(dataclasses.is_dataclass(v) for v in value):
                lines.append(f"{pad}{name}:")
                stack.extend((v, depth + 1, None) for v in reversed(value))
            elif dataclasses.is_dataclass(value):
                lines.append(f"{pad}{name}:")
                stack.append((value, depth + 1, None))
            else:
                lines.append(f"{pad}{name}: {value!r}")
            continue
        if not dataclasses.is_dataclass(value):
            lines.append(pad + repr(value))
            continue
        fields: list[tuple[str, Any]]
        if isinstance(value, BinaryOp) and isinstance(value.left, BinaryOp):
            leaf, spine = left_chain(value)
            lines.append(pad + "BinaryOp chain")
            fields = [("operand", leaf)]
            for op in spine:
                fields += (("op", op.op), ("operand", op.right))
        else:
            lines.append(pad + type(value).__name__)
            fields = [
                (f.name, getattr(value, f.name))
                for f in dataclasses.fields(value)
                if f.name != "span"
            ]
        stack.extend((v, depth + 1, n) for n, v in reversed(fields))
    return "\n".join(lines)
