"""Printing the syntax tree back as effect-file source: `to_source(module) -> str`.

The output parses to an equal tree (spans aside), which is how the parser is tested: parse,
print, parse again, compare. Expressions are fully parenthesized below the statement level, so
the printer needs no precedence table of its own; literals keep their spelling (`1.0f`, `0x1F`).
D3D10 pass calls (`SetPixelShader(CompileShader(...))`) print in the D3D9 form they parse to.
"""

from __future__ import annotations

from typing import Any

from fxcompat import ast

INDENT = "    "


def to_source(module: ast.Module) -> str:
    """Effect-file text for `module`."""
    return "\n".join(_decl(d) for d in module.decls) + "\n"


# ---- declarations ----------------------------------------------------------------------------


def _decl(decl: Any) -> str:
    if isinstance(decl, ast.DeclStmt):
        return _decl_stmt(decl) + ";"
    if isinstance(decl, ast.StructDecl):
        fields = "".join(f"{INDENT}{_field(f)};\n" for f in decl.fields)
        return f"struct {decl.name}\n{{\n{fields}}};"
    if isinstance(decl, ast.TypedefDecl):
        return f"typedef {_type(decl.type)} {decl.name}{_dims(decl.array_dims)};"
    if isinstance(decl, ast.FunctionDecl):
        return _function(decl)
    if isinstance(decl, ast.Technique):
        return _technique(decl)
    if isinstance(decl, ast.CBufferDecl):
        members = "".join(f"{INDENT}{_decl_stmt(d)};\n" for d in decl.decls)
        return f"{decl.keyword} {decl.name}{_register(decl.register)}\n{{\n{members}}}"
    raise TypeError(f"cannot print declaration {type(decl).__name__}")


def _type(spec: ast.TypeSpec) -> str:
    modifiers = "".join(m + " " for m in spec.modifiers)
    if spec.params:
        return f"{modifiers}{spec.name}<{', '.join(str(p) for p in spec.params)}>"
    return modifiers + spec.name


def _dims(dims: tuple[Any, ...]) -> str:
    return "".join(f"[{'' if d is None else _expr(d)}]" for d in dims)


def _semantic(semantic: str | None) -> str:
    return f" : {semantic}" if semantic else ""


def _register(register: ast.Register | None) -> str:
    if register is None:
        return ""
    if register.kind == "packoffset":
        return f" : packoffset({'.'.join(register.args)})"
    index = "" if register.index is None else f"[{register.index}]"
    return f" : {register.kind}({', '.join(register.args)}{index})"


def _annotations(annotations: tuple[ast.Annotation, ...]) -> str:
    if not annotations:
        return ""
    body = " ".join(f"{_type(a.type)} {a.name} = {_expr(a.value)};" for a in annotations)
    return f" < {body} >"


def _decl_stmt(stmt: ast.DeclStmt) -> str:
    first = stmt.decls[0]
    storage = "".join(s + " " for s in first.storage)
    return storage + _type(first.type) + " " + ", ".join(_declarator(d) for d in stmt.decls)


def _declarator(decl: ast.VarDecl) -> str:
    text = decl.name + _dims(decl.array_dims) + _semantic(decl.semantic)
    text += "".join(_register(r) for r in decl.registers) + _annotations(decl.annotations)
    if isinstance(decl.init, ast.SamplerStateBlock):
        return text + " = sampler_state " + _state_block(decl.init.states, 0)
    return text if decl.init is None else f"{text} = {_expr(decl.init)}"


def _field(f: ast.StructField) -> str:
    modifiers = "".join(m + " " for m in f.modifiers)
    return f"{modifiers}{_type(f.type)} {f.name}{_dims(f.array_dims)}{_semantic(f.semantic)}"


def _function(decl: ast.FunctionDecl) -> str:
    storage = _attributes(decl.attributes) + "".join(s + " " for s in decl.storage)
    params = ", ".join(_param(p) for p in decl.params)
    head = f"{storage}{_type(decl.return_type)} {decl.name}({params}){_semantic(decl.semantic)}"
    return head + ";" if decl.body is None else head + "\n" + _block(decl.body, 0)


def _param(p: ast.Param) -> str:
    modifiers = "".join(m + " " for m in p.modifiers)
    default = "" if p.default is None else f" = {_expr(p.default)}"
    return (
        f"{modifiers}{_type(p.type)} {p.name}{_dims(p.array_dims)}{_semantic(p.semantic)}{default}"
    )


def _technique(t: ast.Technique) -> str:
    name = f" {t.name}" if t.name else ""
    passes = "".join(_pass(p) for p in t.passes)
    return f"{t.keyword}{name}{_annotations(t.annotations)}\n{{\n{passes}}}"


def _pass(p: ast.Pass) -> str:
    name = f" {p.name}" if p.name else ""
    return f"{INDENT}pass{name}{_annotations(p.annotations)}\n{_state_block(p.states, 1)}\n"


def _state_block(states: tuple[ast.StateAssign, ...], depth: int) -> str:
    pad = INDENT * depth
    lines = "".join(f"{pad}{INDENT}{_state(s)}\n" for s in states)
    return f"{pad}{{\n{lines}{pad}}}"


def _state(s: ast.StateAssign) -> str:
    index = "" if s.index is None else f"[{s.index}]"
    return f"{s.name}{index} = {_state_value(s.value)};"


def _state_value(value: Any) -> str:
    if isinstance(value, ast.TextureRef):
        index = "" if value.index is None else f"[{value.index}]"
        return f"<{value.name}{index}>"
    if isinstance(value, ast.CompileShader):
        return f"compile {value.profile} {value.entry}({', '.join(_expr(a) for a in value.args)})"
    if isinstance(value, ast.NullValue):
        return "NULL"
    return _expr(value)


# ---- statements ------------------------------------------------------------------------------


def _block(block: ast.Block, depth: int) -> str:
    pad = INDENT * depth
    body = "".join(_stmt(s, depth + 1) for s in block.stmts)
    return f"{pad}{_attributes(block.attributes)}{{\n{body}{pad}}}"


def _attributes(attributes: tuple[str, ...]) -> str:
    return "".join(f"[{a}] " for a in attributes)


def _stmt(stmt: Any, depth: int) -> str:
    pad = INDENT * depth
    if isinstance(stmt, ast.Block):
        return _block(stmt, depth) + "\n"
    simple = _simple_stmt(stmt)
    if simple is not None:
        return pad + simple + "\n"
    if isinstance(stmt, ast.If):
        text = f"{pad}{_attributes(stmt.attributes)}if ({_expr(stmt.cond)})\n" + _nested(
            stmt.then, depth
        )
        if stmt.otherwise is not None:
            text += f"{pad}else\n" + _nested(stmt.otherwise, depth)
        return text
    return _loop(stmt, depth)


def _simple_stmt(stmt: Any) -> str | None:
    if isinstance(stmt, ast.DeclStmt):
        return _decl_stmt(stmt) + ";"
    if isinstance(stmt, ast.ExprStmt):
        return _expr(stmt.expr) + ";"
    if isinstance(stmt, ast.Return):
        return "return;" if stmt.value is None else f"return {_expr(stmt.value)};"
    keywords = {ast.Break: "break;", ast.Continue: "continue;", ast.Discard: "discard;",
                ast.EmptyStmt: ";"}  # fmt: skip
    return keywords.get(type(stmt))


def _nested(stmt: Any, depth: int) -> str:
    if isinstance(stmt, ast.Block):
        return _block(stmt, depth) + "\n"
    return _stmt(stmt, depth + 1)


def _loop(stmt: Any, depth: int) -> str:
    pad = INDENT * depth
    attributes = _attributes(stmt.attributes)
    if isinstance(stmt, ast.For):
        init = "" if stmt.init is None else _simple_stmt(stmt.init) or ""
        cond = "" if stmt.cond is None else _expr(stmt.cond)
        step = "" if stmt.step is None else _expr(stmt.step)
        head = f"for ({init.rstrip(';')}; {cond}; {step})"
        return f"{pad}{attributes}{head}\n" + _nested(stmt.body, depth)
    if isinstance(stmt, ast.While):
        return f"{pad}{attributes}while ({_expr(stmt.cond)})\n" + _nested(stmt.body, depth)
    if isinstance(stmt, ast.DoWhile):
        body = _nested(stmt.body, depth)
        return f"{pad}{attributes}do\n{body}{pad}while ({_expr(stmt.cond)});\n"
    if isinstance(stmt, ast.Switch):
        return _switch(stmt, depth)
    raise TypeError(f"cannot print statement {type(stmt).__name__}")


def _switch(stmt: ast.Switch, depth: int) -> str:
    pad = INDENT * depth
    text = f"{pad}{_attributes(stmt.attributes)}switch ({_expr(stmt.cond)})\n{pad}{{\n"
    for case in stmt.cases:
        label = "default:" if case.value is None else f"case {_expr(case.value)}:"
        text += f"{pad}{label}\n" + "".join(_stmt(s, depth + 1) for s in case.stmts)
    return text + f"{pad}}}\n"


# ---- expressions -----------------------------------------------------------------------------


def _expr(e: Any) -> str:
    """Source of an expression, every compound operand in parentheses."""
    if isinstance(e, ast.Name):
        return e.ident
    if isinstance(e, ast.Literal):
        return e.text
    if isinstance(e, ast.StringLiteral):
        return '"' + e.value.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(e, ast.BinaryOp):
        return _chain(e)
    if isinstance(e, ast.UnaryOp):
        return f"{e.op}({_expr(e.operand)})"
    if isinstance(e, ast.PostfixOp):
        return f"({_expr(e.operand)}){e.op}"
    if isinstance(e, ast.Assign):
        return f"({_expr(e.target)} {e.op} {_expr(e.value)})"
    if isinstance(e, ast.Conditional):
        return f"(({_expr(e.cond)}) ? ({_expr(e.then)}) : ({_expr(e.otherwise)}))"
    if isinstance(e, ast.Comma):
        return f"({_expr(e.left)}, {_expr(e.right)})"
    return _postfix(e)


def _chain(e: ast.BinaryOp) -> str:
    """`((a + b) + c)`: a left-associative chain in a loop, not a recursion per term."""
    leaf, spine = ast.left_chain(e)
    parts = [_expr(leaf)]
    for op in spine:
        parts += (" ", op.op, " ", _expr(op.right), ")")
    return "(" * len(spine) + "".join(parts)


def _postfix(e: Any) -> str:
    if isinstance(e, ast.Call):
        return f"{e.callee}({_args(e.args)})"
    if isinstance(e, ast.MethodCall):
        return f"({_expr(e.obj)}).{e.name}({_args(e.args)})"
    if isinstance(e, ast.Constructor):
        return f"{_type(e.type)}({_args(e.args)})"
    if isinstance(e, ast.Cast):
        return f"(({_type(e.type)}{_dims(e.array_dims)})({_expr(e.operand)}))"
    if isinstance(e, ast.Member):
        return f"({_expr(e.obj)}).{e.name}"
    if isinstance(e, ast.Index):
        return f"({_expr(e.obj)})[{_expr(e.index)}]"
    if isinstance(e, ast.InitList):
        return "{" + ", ".join(_expr(i) for i in e.items) + "}"
    if isinstance(e, ast.CompileShader):  # a shader variable's initializer
        return _state_value(e)
    raise TypeError(f"cannot print expression {type(e).__name__}")


def _args(args: tuple[Any, ...]) -> str:
    return ", ".join(_expr(a) for a in args)
