"""Printing GLSL 330 core: functions, statements and expressions of a checked module.

The generator decides no meaning: each HLSL node first goes through `lower.lower_node`, which
returns the GLSL-level node to print (or None to print the node as it is). Operators are printed
with the fewest parentheses C's precedence allows; `PRECEDENCE` is the twin of the one-rule-per-
level expression section of `grammar/fx.lark` (keep the two in sync). Statements carry `#line`
directives so a driver error names the `.fx` line.
"""

from __future__ import annotations

from dataclasses import field
from typing import Any, ClassVar

from fxcompat import ast
from fxcompat.glsl import lower
from fxcompat.glsl.lower import (
    GlslCall,
    GlslHelperCall,
    GlslIndex,
    GlslLiteral,
    GlslOp,
    GlslSwizzle,
    GlslTemplate,
)
from fxcompat.records import record
from fxcompat.typecheck import FunctionInfo, Symbol, TypedModule
from fxcompat.types import Array, Struct, Type, component_count

PRECEDENCE = {
    ",": 1,
    "=": 2,
    "?:": 3,
    "||": 4,
    "&&": 5,
    "|": 6,
    "^": 7,
    "&": 8,
    "==": 9,
    "!=": 9,
    "<": 10,
    ">": 10,
    "<=": 10,
    ">=": 10,
    "<<": 11,
    ">>": 11,
    "+": 12,
    "-": 12,
    "*": 13,
    "/": 13,
    "%": 13,
}
UNARY = 14
POSTFIX = 15
PRIMARY = 16


@record
class Naming:
    """GLSL names chosen for HLSL symbols, functions, structs and struct fields."""

    symbols: dict[int, str] = field(default_factory=dict)
    functions: dict[int, str] = field(default_factory=dict)
    structs: dict[str, str] = field(default_factory=dict)
    fields: dict[str, str] = field(default_factory=dict)
    renames: dict[str, str] = field(default_factory=dict)  # HLSL name -> GLSL name, for the report
    # symbol id -> the private copy that reads and writes of an assigned parameter name (the
    # uniform itself keeps its name; see program.copy_text).
    copies: dict[int, str] = field(default_factory=dict)

    def symbol(self, symbol: Symbol) -> str:
        return self.symbols.get(id(symbol), symbol.name)


class GLSL330:
    """Prints functions of one shader stage; targets differ by class attributes."""

    VERSION: ClassVar[str] = "330 core"

    def __init__(self, typed: TypedModule, naming: Naming, file_ids: dict[str, int]):
        self.typed = typed
        self.naming = naming
        self.file_ids = file_ids
        self.last_line: tuple[int, int] | None = None
        # Helper functions the printed code calls (component-wise casts), by name.
        self.helpers: dict[str, str] = {}

    # ---- declarations

    def type_name(self, t: Type) -> str:
        return lower.glsl_type(t, self.naming.structs)

    def declaration(self, t: Type, name: str) -> str:
        return f"{self.type_name(t)} {name}{lower.array_suffix(t)}"

    def function(self, info: FunctionInfo) -> str:
        decl = info.decl
        assert decl.body is not None
        params = ", ".join(
            _param_qualifier(p.modifiers) + self.declaration(s.type, self.naming.symbol(s))
            for p, s in zip(decl.params, info.params, strict=True)
        )
        name = self.naming.functions.get(id(info), decl.name)
        head = f"{self.declaration(info.return_type, name)}({params})"
        lines = [self.line_directive(decl.span), head, *self.block(decl.body, 0)]
        return "\n".join(line for line in lines if line is not None)

    def line_directive(self, span: Any) -> str | None:
        """`#line N F` before a statement whose source line is not the one the driver expects."""
        if span is None or span.line <= 0 or span.file not in self.file_ids:
            return None
        key = (span.line, self.file_ids[span.file])
        if key == self.last_line:
            return None
        self.last_line = key
        return f"#line {span.line} {key[1]}"

    # ---- statements

    def block(self, block: ast.Block, depth: int) -> list[str]:
        pad = "    " * depth
        lines = [pad + "{"]
        for stmt in block.stmts:
            lines.extend(self.stmt(stmt, depth + 1))
        lines.append(pad + "}")
        return lines

    def stmt(self, stmt: Any, depth: int) -> list[str]:
        method = getattr(self, "stmt_" + type(stmt).__name__, None)
        if method is None:
            raise TypeError(f"GLSL330 cannot print statement {type(stmt).__name__}")
        directive = self.line_directive(stmt.span) if not isinstance(stmt, ast.Block) else None
        lines: list[str] = method(stmt, depth)
        return ([directive] if directive else []) + lines

    def stmt_Block(self, stmt: ast.Block, depth: int) -> list[str]:
        return self.block(stmt, depth)

    def stmt_DeclStmt(self, stmt: ast.DeclStmt, depth: int) -> list[str]:
        return ["    " * depth + self.local(d) + ";" for d in stmt.decls]

    def local(self, decl: ast.VarDecl) -> str:
        symbol = self.typed.symbol_of(decl)
        assert symbol is not None, decl.name
        text = self.declaration(symbol.type, self.naming.symbol(symbol))
        if decl.init is not None:
            text += " = " + self.initializer(symbol.type, decl.init)
        # No `const`: GLSL demands a constant initializer for it, HLSL only forbids writes
        # (which the checker has enforced).
        return text

    def initializer(self, t: Type, init: Any) -> str:
        """An initializer; a `{...}` list becomes the GLSL constructor of `t`."""
        if not isinstance(init, ast.InitList):
            return self.wrap(init, PRECEDENCE["="])  # a comma expression keeps its parentheses
        return self._construct(t, ast.init_list_leaves(init))

    def _construct(self, t: Type, queue: list[Any]) -> str:
        """GLSL for `t` from the front of `queue`, the flattened `{...}` leaves (consumed as
        HLSL does: arrays element by element, structs member by member, then components)."""
        if isinstance(t, Array):
            elements = [self._construct(t.element, queue) for _ in range(t.length)]
            return f"{self.type_name(t)}{lower.array_suffix(t)}({', '.join(elements)})"
        if isinstance(t, Struct):
            members = [self._construct(f.type, queue) for f in t.fields]
            return f"{self.type_name(t)}({', '.join(members)})"
        taken: list[Any] = []
        need = component_count(t)
        while queue and sum(component_count(self.typed.type_of(x)) for x in taken) < need:
            taken.append(queue.pop(0))
        if len(taken) == 1:
            return self.expr(lower.lower_conversion(taken[0], self.typed.type_of(taken[0]), t))
        return f"{self.type_name(t)}({self.args(tuple(taken))})"

    def stmt_ExprStmt(self, stmt: ast.ExprStmt, depth: int) -> list[str]:
        return ["    " * depth + self.expr(stmt.expr) + ";"]

    def stmt_EmptyStmt(self, stmt: ast.EmptyStmt, depth: int) -> list[str]:
        return []

    def stmt_Return(self, stmt: ast.Return, depth: int) -> list[str]:
        value = "" if stmt.value is None else " " + self.expr(stmt.value)
        return ["    " * depth + f"return{value};"]

    def stmt_Break(self, stmt: ast.Break, depth: int) -> list[str]:
        return ["    " * depth + "break;"]

    def stmt_Continue(self, stmt: ast.Continue, depth: int) -> list[str]:
        return ["    " * depth + "continue;"]

    def stmt_Discard(self, stmt: ast.Discard, depth: int) -> list[str]:
        return ["    " * depth + "discard;"]

    def nested(self, stmt: Any, depth: int) -> list[str]:
        if isinstance(stmt, ast.Block):
            return self.block(stmt, depth)
        return self.block(ast.Block((stmt,), span=stmt.span), depth)

    def stmt_If(self, stmt: ast.If, depth: int) -> list[str]:
        lines = ["    " * depth + f"if ({self.expr(stmt.cond)})", *self.nested(stmt.then, depth)]
        if stmt.otherwise is not None:
            lines += ["    " * depth + "else", *self.nested(stmt.otherwise, depth)]
        return lines

    def stmt_For(self, stmt: ast.For, depth: int) -> list[str]:
        init = ""
        if isinstance(stmt.init, ast.DeclStmt):
            init = ", ".join(self.local(d) for d in stmt.init.decls)
        elif isinstance(stmt.init, ast.ExprStmt):
            init = self.expr(stmt.init.expr)
        cond = "" if stmt.cond is None else self.expr(stmt.cond)
        step = "" if stmt.step is None else self.expr(stmt.step)
        head = "    " * depth + f"for ({init}; {cond}; {step})"
        return [head, *self.nested(stmt.body, depth)]

    def stmt_While(self, stmt: ast.While, depth: int) -> list[str]:
        return ["    " * depth + f"while ({self.expr(stmt.cond)})", *self.nested(stmt.body, depth)]

    def stmt_Switch(self, stmt: ast.Switch, depth: int) -> list[str]:
        pad = "    " * depth
        lines = [pad + f"switch ({self.expr(stmt.cond)})", pad + "{"]
        for case in stmt.cases:
            label = "default:" if case.value is None else f"case {self.expr(case.value)}:"
            lines.append(pad + label)
            for inner in case.stmts:
                lines.extend(self.stmt(inner, depth + 1))
        return [*lines, pad + "}"]

    def stmt_DoWhile(self, stmt: ast.DoWhile, depth: int) -> list[str]:
        body = self.nested(stmt.body, depth)
        return ["    " * depth + "do", *body, "    " * depth + f"while ({self.expr(stmt.cond)});"]

    # ---- expressions

    def expr(self, node: Any) -> str:
        return self.visit(node)[0]

    def wrap(self, node: Any, minimum: int) -> str:
        text, prec = self.visit(node)
        return f"({text})" if prec < minimum else text

    def visit(self, node: Any) -> tuple[str, int]:
        # Lowering may return another HLSL node (`s.x` on a scalar is `s`): lower until fixed.
        while (lowered := lower_node(node, self.typed, self.naming)) is not None:
            node = lowered
        method = getattr(self, "visit_" + type(node).__name__, None)
        if method is None:
            raise TypeError(f"GLSL330 cannot print expression {type(node).__name__}")
        result: tuple[str, int] = method(node)
        return result

    def visit_Name(self, node: ast.Name) -> tuple[str, int]:
        symbol = self.typed.symbol_of(node)
        if symbol is not None and id(symbol) in self.naming.copies:
            return self.naming.copies[id(symbol)], PRIMARY
        return (self.naming.symbol(symbol) if symbol else node.ident), PRIMARY

    def visit_Literal(self, node: ast.Literal) -> tuple[str, int]:
        if node.kind == "float":
            return lower.float_text(float(node.value)), PRIMARY
        if node.kind == "bool":
            return ("true" if node.value else "false"), PRIMARY
        return str(int(node.value)), PRIMARY

    def visit_BinaryOp(self, node: ast.BinaryOp) -> tuple[str, int]:
        # A chain `a + b + c ...` prints in a loop from its innermost operator out, into a
        # list of parts joined once: a sum of any length stays off Python's stack and costs
        # linear time. A left operand needing parentheses encloses everything printed so
        # far, which starts at the leaf, so its "(" goes to the front as a count.
        leaf, spine = ast.left_chain(node, self._prints_as_is)
        text, current = self.visit(leaf)
        parts, opens = [text], 0
        for op in spine:
            prec = PRECEDENCE[op.op]
            if current < prec:
                opens += 1
                parts.append(")")
            parts += (" ", op.op, " ", self.wrap(op.right, prec + 1))
            current = prec
        return "(" * opens + "".join(parts), current

    def _prints_as_is(self, node: ast.BinaryOp) -> bool:
        return lower_node(node, self.typed, self.naming) is None

    def visit_UnaryOp(self, node: ast.UnaryOp) -> tuple[str, int]:
        operand = self.wrap(node.operand, UNARY)
        if operand[:1] in "+-" and node.op[-1:] in "+-":
            operand = f"({operand})"  # `-(-x)`, not the decrement `--x`
        return f"{node.op}{operand}", UNARY

    def visit_PostfixOp(self, node: ast.PostfixOp) -> tuple[str, int]:
        return f"{self.wrap(node.operand, POSTFIX)}{node.op}", POSTFIX

    def visit_Assign(self, node: ast.Assign) -> tuple[str, int]:
        target = self.wrap(node.target, UNARY)
        value = self.wrap(node.value, PRECEDENCE["="])
        return f"{target} {node.op} {value}", PRECEDENCE["="]

    def visit_Conditional(self, node: ast.Conditional) -> tuple[str, int]:
        prec = PRECEDENCE["?:"]
        cond = self.wrap(node.cond, prec + 1)
        return f"{cond} ? {self.expr(node.then)} : {self.wrap(node.otherwise, prec)}", prec

    def visit_Comma(self, node: ast.Comma) -> tuple[str, int]:
        return f"{self.expr(node.left)}, {self.wrap(node.right, 2)}", 1

    def visit_Call(self, node: ast.Call) -> tuple[str, int]:
        target = self.typed.call_target(node)
        info = getattr(target, "function", None)
        name = self.naming.functions.get(id(info), node.callee)
        return f"{name}({self.args(node.args)})", POSTFIX

    def visit_Constructor(self, node: ast.Constructor) -> tuple[str, int]:
        return f"{self.type_name(self.typed.type_of(node))}({self.args(node.args)})", POSTFIX

    def visit_Member(self, node: ast.Member) -> tuple[str, int]:
        name = self.naming.fields.get(node.name, node.name)
        return f"{self.wrap(node.obj, POSTFIX)}.{name}", POSTFIX

    def visit_Index(self, node: ast.Index) -> tuple[str, int]:
        return f"{self.wrap(node.obj, POSTFIX)}[{self.expr(node.index)}]", POSTFIX

    def visit_GlslCall(self, node: GlslCall) -> tuple[str, int]:
        return f"{node.name}({self.args(node.args)})", POSTFIX

    def visit_GlslHelperCall(self, node: GlslHelperCall) -> tuple[str, int]:
        self.helpers[node.name] = node.definition
        return f"{node.name}({self.args(node.args)})", POSTFIX

    def visit_GlslOp(self, node: GlslOp) -> tuple[str, int]:
        prec = PRECEDENCE[node.op]
        return f"{self.wrap(node.left, prec)} {node.op} {self.wrap(node.right, prec + 1)}", prec

    def visit_GlslSwizzle(self, node: GlslSwizzle) -> tuple[str, int]:
        return f"{self.wrap(node.operand, POSTFIX)}.{node.components}", POSTFIX

    def visit_GlslIndex(self, node: GlslIndex) -> tuple[str, int]:
        return f"{self.wrap(node.operand, POSTFIX)}[{node.index}]", POSTFIX

    def visit_GlslLiteral(self, node: GlslLiteral) -> tuple[str, int]:
        return node.text, PRIMARY

    def visit_GlslTemplate(self, node: GlslTemplate) -> tuple[str, int]:
        template = node.template
        # An argument followed by '.' in the template (`{1}.xy`) must bind as a postfix operand.
        args = [
            self.wrap(a, POSTFIX if f"{{{i}}}." in template else PRECEDENCE["="] + 1)
            for i, a in enumerate(node.args)
        ]
        # Every template in the table is either one call or fully parenthesized.
        return template.format(*args), POSTFIX

    def args(self, args: tuple[Any, ...]) -> str:
        return ", ".join(self.wrap(a, PRECEDENCE["="] + 1) for a in args)


def lower_node(node: Any, typed: TypedModule, naming: Naming) -> Any:
    """The GLSL-level replacement of an HLSL node, or None when it prints as it is."""
    if isinstance(node, ast.Convert):
        return lower.lower_conversion(
            node.operand, typed.type_of(node.operand), typed.type_of(node)
        )
    if isinstance(node, ast.Cast):
        return lower.lower_cast(node, typed, naming.structs, naming.fields)
    if isinstance(node, ast.Call):
        return lower.lower_call(node, typed, naming.symbols)
    if isinstance(node, ast.BinaryOp):
        return lower.lower_binary(node, typed)
    if isinstance(node, ast.UnaryOp):
        return lower.lower_unary(node, typed)
    if isinstance(node, ast.Conditional):
        return lower.lower_conditional(node, typed)
    if isinstance(node, ast.Member):
        return lower.lower_member(node, typed)
    if isinstance(node, ast.MethodCall):
        return lower.lower_method(node, typed, naming.symbols)
    if isinstance(node, ast.Assign):
        return lower.lower_assign(node, typed)
    return None


def _param_qualifier(modifiers: tuple[str, ...]) -> str:
    for qualifier in ("inout", "out"):
        if qualifier in modifiers:
            return qualifier + " "
    return ""
