"""Typing the right-hand side of a state assignment against its `effect.states` value type.

`state_value(t, expr, names)` gives the typed `StateValue` or raises `BadValue` with the
diagnostic code to use; the builder adds the state's name and the allowed values to the
message. Names are matched as D3D matches them: case-insensitively (`cullmode = none`), and
enums also by their D3D number (`CullMode = 1`). A bare name that is not a value of the type
but names a numeric parameter binds the state to that parameter (D3D9's state expressions,
`AlphaRef = <Threshold>;`). `value_text` renders the right-hand side back as source text.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any

from fxcompat import ast
from fxcompat.constfold import Env, NotConstant, constant_array
from fxcompat.diagnostics import Code
from fxcompat.effect.model import Color, Reference, StateValue
from fxcompat.effect.states import ValueKind, ValueType
from fxcompat.records import record


@record(frozen=True)
class Names:
    # kinds: what each global declares: 'texture', 'sampler', 'value' (any other parameter),
    # or a D3D10 state object's type ('BlendState', ...); constants: the values of const and
    # static globals, so `AlphaRef = REF;` reads REF's value.
    kinds: Mapping[str, str]
    constants: Env


class BadValue(Exception):
    """A state value that does not fit its type; `code` is the diagnostic code to report."""

    def __init__(self, message: str = "", code: Code = Code.TYPE_MISMATCH):
        super().__init__(message)
        self.code = code


def state_value(t: ValueType, expr: Any, names: Names) -> StateValue:
    """The typed value of `expr` for a state of type `t`; raises BadValue if it does not fit."""
    if t.kind in (ValueKind.TEXTURE, ValueKind.SAMPLER):
        return _binding(t.kind.value, expr, names.kinds)
    if t.kind is ValueKind.OBJECT:
        return _binding(t.name, expr, names.kinds)
    try:
        return _TYPERS[t.kind](t, expr, names.constants)
    except (BadValue, NotConstant) as exc:
        bound = _parameter(expr, names.kinds)
        if bound is not None:
            return bound
        if isinstance(exc, BadValue):
            raise
        name = _referenced_name(expr)
        if name is not None and name in names.kinds:
            raise BadValue(f"{name!r} is a {names.kinds[name]}") from None
        if name is not None and name not in names.constants:
            raise BadValue("undeclared identifier", Code.UNDECLARED) from None
        raise BadValue(str(exc)) from None


def _parameter(expr: Any, refs: Mapping[str, str]) -> Reference | None:
    name = _referenced_name(expr)
    if name is not None and refs.get(name) == "value":
        return Reference(name, "parameter", _element(expr))
    return None


def _referenced_name(expr: Any) -> str | None:
    """The declaration `<T>`, `(T)`, `<T[1]>` or `(T[1])` names, if it names one."""
    if isinstance(expr, ast.TextureRef):
        return expr.name
    if isinstance(expr, ast.Name):
        return expr.ident
    if isinstance(expr, ast.Index) and _element(expr) is not None:
        return _referenced_name(expr.obj)
    return None


def _element(expr: Any) -> int | None:
    """The constant element index of `<T[1]>` / `(T[1])`, else None."""
    if isinstance(expr, ast.TextureRef):
        return expr.index
    if isinstance(expr, ast.Index) and isinstance(expr.obj, ast.Name):
        index = expr.index.operand if isinstance(expr.index, ast.Convert) else expr.index
        if isinstance(index, ast.Literal) and index.kind == "int":
            return int(index.value)
    return None


def _binding(kind: str, expr: Any, refs: Mapping[str, str]) -> Reference | None:
    """`<T>` / `(T)` naming a texture, sampler or state object of the `kind` wanted, or NULL."""
    if isinstance(expr, ast.NullValue):
        return None
    name = _referenced_name(expr)
    if name is None:
        raise BadValue()
    if name not in refs:
        raise BadValue("undeclared identifier", Code.UNDECLARED)
    if refs[name] != kind:
        raise BadValue(f"not a {kind}")
    return Reference(name, kind, _element(expr))


def _bool(t: ValueType, expr: Any, env: Env) -> bool:
    if isinstance(expr, ast.Literal) and expr.value in (0, 1):
        return bool(expr.value)
    if isinstance(expr, ast.Name) and expr.ident.lower() in ("true", "false"):
        return expr.ident.lower() == "true"
    if _number(expr, env) in (0.0, 1.0):  # a constant global or expression
        return _number(expr, env) == 1.0
    raise BadValue()


def _number(expr: Any, env: Env) -> float:
    values = constant_array(expr, env)
    if values.size != 1:
        raise BadValue(f"expected one number, not {values.size}")
    return float(values.items[0])


def _integer(t: ValueType, expr: Any, env: Env) -> int:
    """A DWORD: a constant, or named values of the type OR'd together (`Texture | Complement`)."""
    if isinstance(expr, ast.BinaryOp) and expr.op == "|":
        return _integer(t, expr.left, env) | _integer(t, expr.right, env)
    if isinstance(expr, ast.Name) and t.names:
        entry = t.lookup(expr.ident)
        if entry is None or entry[1] is None:
            raise BadValue("undeclared identifier", Code.UNDECLARED)
        return entry[1]
    value = _number(expr, env)
    if not value.is_integer():
        raise BadValue("not an integer")
    return int(value)


def _float(t: ValueType, expr: Any, env: Env) -> float:
    return _number(expr, env)


def _enum(t: ValueType, expr: Any, env: Env) -> str:
    if isinstance(expr, ast.Name):
        entry = t.lookup(expr.ident)
        if entry is None:
            raise BadValue("undeclared identifier", Code.UNDECLARED)
        return entry[0].lower()
    if isinstance(expr, ast.Literal) and expr.kind == "bool":
        raise BadValue()
    number = _number(expr, env)
    name = t.by_number(int(number)) if number.is_integer() else None
    if name is None:
        raise BadValue(f"not a {t.name} number")
    return name.lower()


def _mask(t: ValueType, expr: Any, env: Env) -> int:
    if isinstance(expr, ast.BinaryOp) and expr.op == "|":
        return _mask(t, expr.left, env) | _mask(t, expr.right, env)
    if isinstance(expr, ast.Name):
        word = expr.ident.lower()
        if word in ("true", "false"):  # MonoGame's ColorWriteEnable = true / false
            return _all_bits(t) if word == "true" else 0
        entry = t.lookup(expr.ident)
        if entry is None or entry[1] is None:
            raise BadValue("undeclared identifier", Code.UNDECLARED)
        return entry[1]
    if isinstance(expr, ast.Literal) and expr.kind == "bool":
        return _all_bits(t) if expr.value else 0
    return _integer(ValueType(ValueKind.INT, t.name), expr, env)


def _all_bits(t: ValueType) -> int:
    mask = 0
    for _, bit in t.bits():
        mask |= bit  # aliases (U and Coord0) share a bit, so OR rather than add
    return mask


def _flags(t: ValueType, expr: Any, env: Env) -> frozenset[str]:
    mask = _mask(t, expr, env)
    bits = t.bits()
    known = _all_bits(t)
    if mask & ~known:
        raise BadValue(f"bits 0x{mask & ~known:X} are not {t.name} flags")
    # Aliases (U and Coord0 are one bit) name the bit once, by its first spelling.
    names: dict[int, str] = {}
    for name, bit in bits:
        if mask & bit:
            names.setdefault(bit, name.lower())
    return frozenset(names.values())


def _color(t: ValueType, expr: Any, env: Env) -> Color:
    if isinstance(expr, ast.Literal) and expr.kind == "int":
        return Color.from_argb(int(expr.value) & 0xFFFFFFFF)
    values = constant_array(expr, env).items
    if len(values) == 3:
        values = (*values, 1.0)
    if len(values) != 4:
        raise BadValue(f"a colour needs 3 or 4 components, not {len(values)}")
    r, g, b, a = (float(v) for v in values)
    return Color(r, g, b, a)


def _floats(t: ValueType, expr: Any, env: Env) -> tuple[float, ...]:
    values = constant_array(expr, env).items
    wanted = {ValueKind.VECTOR: t.size, ValueKind.MATRIX: 16}.get(t.kind, len(values))
    if len(values) == 1 and wanted > 1:
        values = values * wanted
    if len(values) != wanted or wanted == 0:
        raise BadValue(f"expected {wanted} components, not {len(values)}")
    return tuple(float(v) for v in values)


def _shader(t: ValueType, expr: Any, env: Env) -> StateValue:
    raise BadValue("shaders are read by the builder")


_TYPERS: dict[ValueKind, Callable[[ValueType, Any, Env], StateValue]] = {
    ValueKind.BOOL: _bool,
    ValueKind.INT: _integer,
    ValueKind.FLOAT: _float,
    ValueKind.ENUM: _enum,
    ValueKind.FLAGS: _flags,
    ValueKind.COLOR: _color,
    ValueKind.VECTOR: _floats,
    ValueKind.MATRIX: _floats,
    ValueKind.CONSTANT: _floats,
    ValueKind.SHADER: _shader,
}


def loose_value(expr: Any, names: Names) -> StateValue:
    """A best-effort value for a state fxcompat does not know (kept, with a warning)."""
    refs = names.kinds
    if isinstance(expr, ast.Literal):
        return expr.value
    if isinstance(expr, ast.NullValue):
        return None
    name = _referenced_name(expr)
    if name is not None:
        if name in refs:
            kind = refs[name]
            return Reference(name, "parameter" if kind == "value" else kind, _element(expr))
        return name.lower()
    try:
        values = constant_array(expr, names.constants).tolist()
    except NotConstant:
        return value_text(expr)
    return values[0] if len(values) == 1 else tuple(values)


# ---- source text ---------------------------------------------------------------------------


def value_text(expr: Any) -> str:
    """A state value as source text: `Red | Green`, `<ColorMap>`, `float4(1, 0, 0, 1)`."""
    render = _TEXT.get(type(expr))
    return render(expr) if render is not None else type(expr).__name__


def _binary_text(expr: ast.BinaryOp) -> str:
    def side(e: Any) -> str:
        text = value_text(e)
        nested = isinstance(e, ast.BinaryOp | ast.Conditional) and getattr(e, "op", "") != expr.op
        return f"({text})" if nested else text

    return f"{side(expr.left)} {expr.op} {side(expr.right)}"


def _args(items: tuple[Any, ...]) -> str:
    return ", ".join(value_text(i) for i in items)


_TEXT: dict[type, Callable[[Any], str]] = {
    ast.Name: lambda e: e.ident,
    ast.Literal: lambda e: e.text,
    ast.StringLiteral: lambda e: '"' + e.value.replace("\\", "\\\\").replace('"', '\\"') + '"',
    ast.TextureRef: lambda e: f"<{e.name}>" if e.index is None else f"<{e.name}[{e.index}]>",
    ast.NullValue: lambda e: "NULL",
    ast.UnaryOp: lambda e: f"{e.op}{value_text(e.operand)}",
    ast.BinaryOp: _binary_text,
    ast.Conditional: lambda e: (
        f"{value_text(e.cond)} ? {value_text(e.then)} : {value_text(e.otherwise)}"
    ),
    ast.Constructor: lambda e: f"{e.type.name}({_args(e.args)})",
    ast.InitList: lambda e: "{" + _args(e.items) + "}",
    ast.Cast: lambda e: f"({e.type.name}){value_text(e.operand)}",
    ast.Call: lambda e: f"{e.callee}({_args(e.args)})",
    ast.Member: lambda e: f"{value_text(e.obj)}.{e.name}",
    ast.Index: lambda e: f"{value_text(e.obj)}[{value_text(e.index)}]",
    ast.Convert: lambda e: value_text(e.operand),
    ast.CompileShader: lambda e: f"compile {e.profile} {e.entry}({_args(e.args)})",
}
