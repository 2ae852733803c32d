"""Typing expressions: names, operators, constructors, casts, members, swizzles, indexing
and calls, each rewritten with its implicit conversions made explicit.

`ExpressionChecker` adds one `expr_<Node>` method per expression node to the checker's state;
`expr` dispatches to them and records the type. Calls resolve here too: user functions by
overload ranking (`calls.rank_user_overloads`), intrinsics by the table
(`calls.match_intrinsic`), D3D10 texture methods by `rules.TEXTURE_METHODS`. Assignments check
their target is an l-value. Statements are the layer above (`statements.py`).
"""

from __future__ import annotations

import dataclasses
from typing import Any

from fxcompat import ast
from fxcompat.diagnostics import Code
from fxcompat.suggest import did_you_mean
from fxcompat.typecheck.calls import NoMatch, match_intrinsic, rank_user_overloads
from fxcompat.typecheck.convert import operand_type, unary_operand_type, unify
from fxcompat.typecheck.intrinsics import INTRINSICS, OUT_ARGUMENTS, UNSUPPORTED, Intrinsic
from fxcompat.typecheck.rules import (
    TEXTURE_METHODS,
    component_total,
    constant_index,
    is_reinterpretation,
    reinterpretation_problem,
    selected_size,
    swizzle_type,
    texture_coordinates,
    vector_or_scalar,
)
from fxcompat.typecheck.samplers import SamplerStateReads
from fxcompat.typecheck.scope import Symbol, SymbolKind
from fxcompat.typecheck.state import ERROR, FunctionInfo, IntrinsicCall, UserCall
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
    Texture,
    Type,
    Vector,
    component_count,
    is_numeric,
    with_kind,
)

_ARITHMETIC = {"+", "-", "*", "/", "%"}
_COMPARISON = {"<", ">", "<=", ">=", "==", "!="}
_BITWISE = {"&", "|", "^", "<<", ">>"}


def _repeated_swizzle(expr: Any, types: dict[int, Type]) -> str | None:
    """The first swizzle on the way to an assignment target that repeats a component."""
    while isinstance(expr, ast.Member | ast.Index):
        owner = types.get(id(expr.obj))
        if isinstance(expr, ast.Member) and isinstance(owner, Scalar | Vector):
            if len(set(expr.name)) != len(expr.name):
                return expr.name
        expr = expr.obj
    return None


def _has_side_effects(expr: Any) -> bool:
    """Whether evaluating `expr` twice could differ from once (a call, `++`, an assignment)."""
    return any(
        isinstance(n, ast.Call | ast.Assign | ast.PostfixOp)
        or (isinstance(n, ast.UnaryOp) and n.op in ("++", "--"))
        for n in ast.walk(expr)
    )


class ExpressionChecker(SamplerStateReads):
    """Types expressions; each method returns the rewritten expression and its type."""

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
            # Locals, parameters and globals innermost first, then the functions.
            hint = did_you_mean(expr.ident, [*self.scope.visible(), *self.functions])
            message = f"undeclared identifier {expr.ident!r}{hint}"
            self.sink.error(Code.UNDECLARED, message, expr.span)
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
            # `!i` on an int or float is `i == 0`: the operand becomes a bool first (GLSL's
            # `!` and not() take bools only).
            truth = with_kind(t, Kind.BOOL)
            if not isinstance(t, Matrix):
                operand = self.convert(operand, t, truth, "operator '!'")
            return dataclasses.replace(new, operand=operand), truth
        if expr.op in ("++", "--"):
            self.require_lvalue(operand)
            self.refuse_bool_target(operand, t, expr.op)
            return new, t
        if expr.op == "~" and t.kind not in (Kind.INT, Kind.UINT, Kind.BOOL):
            message = f"operator '~' needs int or uint operands, not '{t}'"
            self.sink.error(Code.INTEGER_REQUIRED, message, expr.span)
            return new, ERROR
        computed = unary_operand_type(expr.op, t)
        operand = self.convert(operand, t, computed, f"operator {expr.op!r}")
        return dataclasses.replace(new, operand=operand), computed

    def expr_PostfixOp(self, expr: ast.PostfixOp) -> tuple[Any, Type]:
        operand, t = self.expr(expr.operand)
        self.require_lvalue(operand)
        self.refuse_bool_target(operand, t, expr.op)
        return dataclasses.replace(expr, operand=operand), t

    def refuse_bool_target(self, target: Any, t: Type, op: str) -> None:
        """`++`, `--` and arithmetic compound assignments cannot change a bool (fxc X3020)."""
        if isinstance(t, Scalar | Vector | Matrix) and t.kind is Kind.BOOL:
            message = f"operator {op!r} cannot be used with a bool l-value"
            self.sink.error(Code.BOOL_LVALUE, message, target.span)

    def expr_BinaryOp(self, expr: ast.BinaryOp) -> tuple[Any, Type]:
        # A chain `a + b + c ...` is checked in a loop from its innermost operator out (in
        # the order recursion would take), so a sum of any length stays off Python's stack.
        leaf, spine = ast.left_chain(expr)
        left, lt = self.expr(leaf)
        for node in spine[:-1]:
            right, rt = self.expr(node.right)
            new, t = self.binary(node, left, lt, right, rt)
            left, lt = self.typed(new, t), t
        right, rt = self.expr(expr.right)
        return self.binary(expr, left, lt, right, rt)

    def binary(
        self, expr: ast.BinaryOp, left: Any, lt: Type, right: Any, rt: Type
    ) -> tuple[Any, Type]:
        """`expr` with its operands checked: `left` of type `lt`, `right` of type `rt`."""
        if ERROR in (lt, rt):
            return dataclasses.replace(expr, left=left, right=right), ERROR
        common = operand_type(expr.op, lt, rt)
        if common is None:
            self.sink.error(
                Code.TYPE_MISMATCH,
                f"operator {expr.op!r} cannot combine '{lt}' and '{rt}'",
                expr.span,
            )
            return dataclasses.replace(expr, left=left, right=right), ERROR
        computed, _ = common
        if expr.op in _BITWISE and computed.kind not in (Kind.INT, Kind.UINT):
            message = f"operator {expr.op!r} needs int or uint operands, not '{computed}'"
            self.sink.error(Code.INTEGER_REQUIRED, message, expr.span)
            return dataclasses.replace(expr, left=left, right=right), ERROR
        what = f"operator {expr.op!r}"
        left = self.convert(left, lt, computed, what)
        right = self.convert(right, rt, computed, what)
        result: Type = computed
        if expr.op in _COMPARISON:
            result = with_kind(computed, Kind.BOOL)
        return dataclasses.replace(expr, left=left, right=right), result

    def expr_Assign(self, expr: ast.Assign) -> tuple[Any, Type]:
        target, tt = self.expr(expr.target)
        value, vt = self.expr(expr.value)
        self.require_lvalue(target)
        if expr.op != "=" and ERROR not in (tt, vt) and is_numeric(tt):
            return self.compound_assign(expr, target, tt, value, vt)
        value = self.convert(value, vt, tt, "assignment")
        return dataclasses.replace(expr, target=target, value=value), tt

    def compound_assign(
        self, expr: ast.Assign, target: Any, tt: Type, value: Any, vt: Type
    ) -> tuple[Any, Type]:
        """`t op= v` computes in the target's shape with the operands' promoted kind, as fxc
        does: `int i; i *= 0.5` is `i = (int)(i * 0.5)`, `bool b; b |= c` is
        `b = (bool)((int)b | (int)c)`. Where that kind is the target's, the assignment stays
        compound; otherwise it is spelled out, so the target must be free of side effects."""
        op = expr.op[:-1]
        common = operand_type(op, tt, vt)
        assert isinstance(tt, Scalar | Vector | Matrix)
        if tt.kind is Kind.BOOL and op not in ("&", "|", "^"):
            self.refuse_bool_target(target, tt, expr.op)
            return dataclasses.replace(expr, target=target, value=value), ERROR
        if common is None or (op in _BITWISE and common[0].kind not in (Kind.INT, Kind.UINT)):
            spelled = f"operator {expr.op!r} cannot combine '{tt}' and '{vt}'"
            code = Code.TYPE_MISMATCH if common is None else Code.INTEGER_REQUIRED
            self.sink.error(code, spelled, expr.span)
            return dataclasses.replace(expr, target=target, value=value), ERROR
        computed = with_kind(tt, common[0].kind)
        what = f"operator {expr.op!r}"
        if computed == tt:
            value = self.convert(value, vt, tt, what)
            return dataclasses.replace(expr, target=target, value=value), tt
        if _has_side_effects(target):
            message = (
                f"{expr.op!r} converts '{tt}' to '{computed}' and back, which reads its target "
                "twice; write the target without side effects (a call, ++ or an assignment)"
            )
            self.sink.error(Code.UNSUPPORTED, message, target.span)
            return dataclasses.replace(expr, target=target, value=value), ERROR
        left = self.convert(target, tt, computed, what)
        right = self.convert(value, vt, computed, what)
        result = self.typed(ast.BinaryOp(op, left, right, span=expr.span), computed)
        stored = self.convert(result, computed, tt, "assignment")
        return ast.Assign("=", target, stored, span=expr.span), tt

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
        t = self.with_dims(self.resolve_type(expr.type), expr.array_dims)
        operand, ot = self.expr(expr.operand)
        new = dataclasses.replace(expr, operand=operand)
        if ERROR in (t, ot):
            return new, t
        scalar = is_numeric(ot) and component_total(ot) == 1
        if isinstance(t, Struct | Array) and scalar and component_total(t) > 0:
            return new, t  # (Struct)0, (float[4])0: every member set to the scalar
        if is_reinterpretation(ot, t):
            problem = reinterpretation_problem(ot, t)
            if problem:
                self.sink.error(Code.TYPE_MISMATCH, f"cannot cast '{ot}' to '{t}': {problem}",
                                expr.span)  # fmt: skip
            return new, t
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
                hint = did_you_mean(expr.name, [f.name for f in t.fields])
                message = f"'{t}' has no member {expr.name!r}{hint}"
                self.sink.error(Code.UNDECLARED, message, expr.span)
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
            callable_names = [*self.functions, *self.typedefs, *INTRINSICS]
            hint = did_you_mean(expr.callee, callable_names)
            message = f"undeclared identifier {expr.callee!r}{hint}"
            self.sink.error(Code.UNDECLARED, message, expr.span)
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
        call = dataclasses.replace(new, args=tuple(args))
        return self._texture_element(call, t)

    def _texture_element(self, call: ast.MethodCall, t: Texture) -> tuple[Any, Type]:
        """A texture method's result: float4, or for `Texture2D<float2>` and the like the
        element's components of it (the read itself is always four, as GL's is)."""
        read = Vector(Kind.FLOAT, 4)
        element = t.element
        if element is None or element == read:
            return call, read
        typed_call = self.typed(call, read)
        components = "xyzw"[: component_count(element)]
        return ast.Member(typed_call, components, span=call.span), element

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
        if not self.settle_state_textures(intrinsic.name, args, types, match.params):
            return dataclasses.replace(expr, args=tuple(args)), ERROR
        args = [
            self.convert(a, t, p, what) for a, t, p in zip(args, types, match.params, strict=True)
        ]
        for index in OUT_ARGUMENTS.get(intrinsic.name, ()):
            self.require_lvalue(args[index])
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
        for arg, param in zip(args, info.params, strict=False):
            if "out" in param.modifiers or "inout" in param.modifiers:
                self.require_lvalue(arg)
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
        while isinstance(base, ast.Member | ast.Index | ast.Convert):
            base = base.operand if isinstance(base, ast.Convert) else base.obj
        symbol = self.symbols.get(id(base)) if isinstance(base, ast.Name) else None
        if symbol is None and isinstance(base, ast.Name):
            return  # undeclared: already reported
        if symbol is not None and symbol.const:
            message = (
                f"cannot assign to {symbol.name!r}: it is const (l-value specifies const object)"
            )
            self.sink.error(Code.NOT_LVALUE, message, expr.span)
            return
        if symbol is None:
            self.sink.error(Code.NOT_LVALUE, "cannot assign to this (not an l-value)", expr.span)
            return
        if symbol.kind is SymbolKind.GLOBAL:
            self.write_global(symbol, expr)
        repeated = _repeated_swizzle(expr, self.types)
        if repeated is not None:
            message = f"cannot assign to swizzle {repeated!r}: it names a component twice"
            self.sink.error(Code.NOT_LVALUE, message, expr.span)

    def write_global(self, symbol: Symbol, target: Any) -> None:
        """A write to a (non-const) effect parameter, which fxc's backwards-compatibility mode
        (/Gec) and the XNA 2.0-era compilers accepted: the shader then works on its own copy,
        initialised from the parameter. Recorded per function for the GLSL and the reference
        renderer, and warned about once per parameter."""
        if not is_numeric(symbol.type) and not isinstance(symbol.type, Struct | Array):
            message = f"cannot assign to {symbol.name!r}: a '{symbol.type}' is not a value"
            self.sink.error(Code.NOT_LVALUE, message, target.span)
            return
        if self.current is not None:
            written = self.global_writes.setdefault(id(self.current), [])
            if all(s is not symbol for s in written):
                written.append(symbol)
        if id(symbol) not in self.warned_globals:
            self.warned_globals.add(id(symbol))
            message = (
                f"global variable {symbol.name!r} is assigned to; as in fxc's "
                "backwards-compatibility mode (/Gec), each shader invocation works on its own "
                "copy, initialised from the parameter's value"
            )
            self.sink.warn(Code.NOT_LVALUE, message, target.span)


__all__ = ["ExpressionChecker"]
