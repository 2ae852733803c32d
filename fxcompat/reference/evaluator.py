"""The typed-AST evaluator: HLSL expressions, assignments and calls over lanes with numpy.

`Evaluator(typed, lanes, ...)` runs one shader stage for `lanes` lanes (vertices, or fragments
in 2x2 quads) at once; `run(info, args)` calls an entry point and returns its result and the
final value of every parameter (for `out` ones). It reads the checker's side tables only:
`type_of` for every operand, `symbol_of` for names, `call_target` for calls, and the `Convert`
nodes the checker inserted for every implicit conversion, so no HLSL rule is re-derived here.
Values are laid out as `values.py` says (HLSL rows for matrices, `mul` by HLSL's rule);
integer `/` and `%` truncate toward zero as in C; HLSL evaluates both sides of `&&`, `||` and
`?:`, and so does this. Statements and their masks are `statements.py`; math intrinsics
`intrinsics.py`; texture reads go to the `TextureUnit`s the pipeline hands in.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from fxcompat import ast
from fxcompat.content.textures import DIMENSIONS
from fxcompat.diagnostics import Code, FxError
from fxcompat.reference.intrinsics import MATH, Operands
from fxcompat.reference.sampling import TextureUnit
from fxcompat.reference.statements import StatementRunner
from fxcompat.reference.values import (
    Mask,
    NDArray,
    ObjectRef,
    Value,
    broadcast_lanes,
    cast_kind,
    convert,
    dtype_of,
    from_components,
    is_numeric_array,
    numeric_kind,
    parameter_value,
    reinterpret,
    select,
    shape_of,
    truth,
    unsupported,
    zeros,
)
from fxcompat.typecheck import (
    FunctionInfo,
    IntrinsicCall,
    Symbol,
    SymbolKind,
    TypedModule,
    UserCall,
    matrix_elements,
)
from fxcompat.typecheck.rules import is_reinterpretation
from fxcompat.types import VOID, Array, Kind, Matrix, Sampler, Scalar, Struct, Texture, Type, Vector

# (sampler name, texture name or None for the sampler's own, dimension) -> the unit to read
TextureLookup = Callable[[str, str | None, str], TextureUnit]
UniformLookup = Callable[[Symbol], Value]

_SWIZZLE = {c: i for letters in ("xyzw", "rgba") for i, c in enumerate(letters)}
_COMPARE: dict[str, Callable[[Any, Any], Any]] = {
    "<": np.less,
    ">": np.greater,
    "<=": np.less_equal,
    ">=": np.greater_equal,
    "==": np.equal,
    "!=": np.not_equal,
}
_LITERAL_KINDS = {"int": Kind.INT, "float": Kind.FLOAT, "bool": Kind.BOOL}  # as the checker types
Step = tuple[str, Any]  # ('field', name) | ('swizzle', idx) | ('elements', pairs) | ('index', i)


def _divide(a: NDArray, b: NDArray, remainder: bool) -> NDArray:
    """C's truncating integer `/` and `%`; by zero both give all bits set (-1, 0xFFFFFFFF),
    as D3D10's udiv defines."""
    wide_a, wide_b = a.astype(np.int64), b.astype(np.int64)
    zero = wide_b == 0
    safe = np.where(zero, 1, wide_b)
    quotient = np.abs(wide_a) // np.abs(safe) * np.sign(wide_a) * np.sign(safe)
    out = wide_a - quotient * safe if remainder else quotient
    out = np.where(zero, -1, out)
    return np.asarray(out.astype(a.dtype) if a.dtype != np.uint32 else out.astype(np.uint32))


def binary(op: str, a: NDArray, b: NDArray, operand: Type) -> NDArray:
    """HLSL binary operator `op` on operands already converted to `operand`'s type."""
    is_int = isinstance(operand, Scalar | Vector | Matrix) and operand.kind in (Kind.INT, Kind.UINT)
    if op in _COMPARE:
        return np.asarray(_COMPARE[op](a, b))
    if op == "+":
        return np.asarray(a + b)
    if op == "-":
        return np.asarray(a - b)
    if op == "*":
        return np.asarray(a * b)  # component-wise, matrices too
    if op == "/":
        return _divide(a, b, False) if is_int else np.asarray(a / b)
    if op == "%":
        return _divide(a, b, True) if is_int else np.asarray(np.fmod(a, b))
    if op == "&&":
        return np.asarray(np.logical_and(a, b))
    if op == "||":
        return np.asarray(np.logical_or(a, b))
    if op in ("&", "|", "^"):
        fn = {"&": np.bitwise_and, "|": np.bitwise_or, "^": np.bitwise_xor}[op]
        return np.asarray(fn(a, b))
    if op in ("<<", ">>"):
        shift = (b & 31).astype(a.dtype)  # D3D10 uses the low five bits of the shift count
        return np.asarray(np.left_shift(a, shift) if op == "<<" else np.right_shift(a, shift))
    raise unsupported(f"the operator {op!r}")


class Evaluator(StatementRunner):
    """Evaluates one shader stage of `typed` over `lanes` lanes.

    Args:
        typed: the checked module.
        lanes: how many lanes run (vertices, or 4 per fragment quad).
        float_dtype: np.float64 or np.float32.
        uniforms: the value of a global (uniform) parameter symbol.
        textures: the TextureUnit for a (sampler, texture, dimension).
        quads: lanes are 2x2 fragment quads in the order top-left, top-right, bottom-left,
            bottom-right (derivatives and implicit texture lods are then defined).
    """

    def __init__(
        self,
        typed: TypedModule,
        lanes: int,
        float_dtype: Any,
        uniforms: UniformLookup,
        textures: TextureLookup,
        quads: bool,
    ) -> None:
        self.typed = typed
        self.lanes = lanes
        self.float_dtype = float_dtype
        self.uniforms = uniforms
        self.textures = textures
        self.quads = quads
        self.mask: Mask = np.ones(lanes, dtype=bool)
        self.killed: Mask = np.zeros(lanes, dtype=bool)
        self.frame = self.new_frame(None)
        self.statics: dict[int, Value] = {}
        # Effect parameters the stage has assigned to (fxc /Gec): its own copies, per lane.
        self.copies: dict[int, Value] = {}
        self._visitors: dict[type, Callable[[Any], Value]] = {}

    # ---- entry

    def run(self, info: FunctionInfo, args: list[Value]) -> tuple[Value | None, list[Value]]:
        """Call `info` with `args` on every lane; (its result, each parameter's final value)."""
        if info.decl.body is None:
            raise FxError.at(Code.UNKNOWN_ENTRY, f"{info.decl.name!r} has no body", info.decl.span)
        frame = self.new_frame(None if info.return_type == VOID else info.return_type)
        frame.env = {id(p): v for p, v in zip(info.params, args, strict=True)}
        saved = self.frame
        self.frame = frame
        with np.errstate(all="ignore"):
            self.run_block(info.decl.body.stmts)
        self.frame = saved
        return frame.result, [frame.env[id(p)] for p in info.params]

    # ---- dispatch

    def eval(self, node: Any) -> Value:
        visitor = self._visitors.get(type(node))
        if visitor is None:
            visitor = getattr(self, "visit_" + type(node).__name__, None)
            if visitor is None:
                raise unsupported(f"{type(node).__name__} expressions", node.span)
            self._visitors[type(node)] = visitor
        return visitor(node)

    def type_of(self, node: Any) -> Type:
        return self.typed.type_of(node)

    def initial_value(self, t: Type, init: Any) -> Value:
        """A declared variable's first value: its initializer, or zeros."""
        if init is None or isinstance(init, ast.SamplerStateBlock):
            return zeros(t, self.float_dtype)
        if isinstance(init, ast.InitList):
            leaves = [np.asarray(self.eval(leaf)) for leaf in ast.init_list_leaves(init)]
            return from_components(leaves, t, self.float_dtype)
        return self.eval(init)

    # ---- names and values

    def read_symbol(self, symbol: Symbol) -> Value:
        if symbol.kind in (SymbolKind.LOCAL, SymbolKind.PARAM):
            return self.frame.env[id(symbol)]
        if symbol.kind is SymbolKind.STATIC:
            if id(symbol) not in self.statics:
                decl = self.typed.global_decls.get(symbol.name)
                init = decl.init if decl is not None else None
                self.statics[id(symbol)] = self.initial_value(symbol.type, init)
            return self.statics[id(symbol)]
        if isinstance(symbol.type, Sampler):
            return ObjectRef(symbol.name, "sampler")
        if isinstance(symbol.type, Texture):
            return ObjectRef(symbol.name, "texture")
        if id(symbol) in self.copies:
            return self.copies[id(symbol)]
        return self.uniforms(symbol)

    def write_symbol(self, symbol: Symbol, value: Value) -> None:
        if symbol.kind is SymbolKind.STATIC:
            self.statics[id(symbol)] = value
        elif symbol.kind in (SymbolKind.LOCAL, SymbolKind.PARAM):
            self.frame.env[id(symbol)] = value
        elif symbol.kind is SymbolKind.GLOBAL and not symbol.const:
            # The checker allowed the write (fxc's /Gec): the rest of this stage reads the
            # copy; the parameter, and the other stage, keep the value set on the effect.
            self.copies[id(symbol)] = value
        else:
            raise FxError.at(Code.NOT_LVALUE, f"cannot assign to {symbol.name!r}", symbol.span)

    def visit_Name(self, node: ast.Name) -> Value:
        symbol = self.typed.symbol_of(node)
        assert symbol is not None, node.ident
        return self.read_symbol(symbol)

    def visit_Literal(self, node: ast.Literal) -> Value:
        kind = _LITERAL_KINDS[node.kind]
        if kind is Kind.INT:
            bits = np.array([int(node.value) & 0xFFFFFFFF], dtype=np.uint32)
            return bits.astype(np.int32)
        return np.array([node.value], dtype=dtype_of(kind, self.float_dtype))

    def visit_StringLiteral(self, node: ast.StringLiteral) -> Value:
        raise unsupported("strings in shader code", node.span)

    def visit_InitList(self, node: ast.InitList) -> Value:
        return self.initial_value(self.type_of(node), node)

    def visit_Convert(self, node: ast.Convert) -> Value:
        value = self.eval(node.operand)
        src, dst = self.type_of(node.operand), self.type_of(node)
        if isinstance(src, Sampler | Texture) or isinstance(dst, Sampler | Texture) or src == dst:
            return value
        return convert(value, src, dst, self.float_dtype)

    def visit_Cast(self, node: ast.Cast) -> Value:
        value = self.eval(node.operand)
        src, dst = self.type_of(node.operand), self.type_of(node)
        if is_reinterpretation(src, dst):  # (float[4])v, (S)v, (float[4])0 ...
            return reinterpret(value, src, dst, self.float_dtype)
        if src == dst or not isinstance(dst, Scalar | Vector | Matrix):
            return value
        return convert(value, src, dst, self.float_dtype)

    def visit_Constructor(self, node: ast.Constructor) -> Value:
        t = self.type_of(node)
        if not isinstance(t, Scalar | Vector | Matrix):
            raise unsupported(f"a constructor of '{t}'", node.span)
        parts = [np.asarray(self.eval(a)) for a in node.args]
        return from_components(parts, t, self.float_dtype)

    # ---- operators

    def visit_UnaryOp(self, node: ast.UnaryOp) -> Value:
        if node.op in ("++", "--"):
            return self._increment(node.operand, node.op, prefix=True)
        value = np.asarray(self.eval(node.operand))
        if node.op == "-":
            return np.negative(value)
        if node.op == "!":
            return value == 0
        if node.op == "~":
            return np.invert(value)
        return value

    def visit_PostfixOp(self, node: ast.PostfixOp) -> Value:
        return self._increment(node.operand, node.op, prefix=False)

    def _increment(self, target: Any, op: str, prefix: bool) -> Value:
        path = self.lvalue(target)
        old = np.asarray(self.load(path))
        one = np.ones(1, dtype=old.dtype)
        new = old + one if op == "++" else old - one
        self.store(path, new)
        return new if prefix else old

    def visit_BinaryOp(self, node: ast.BinaryOp) -> Value:
        # A chain `a + b + c ...` runs in a loop from its innermost operator out, so a sum of
        # any length stays off Python's stack.
        leaf, spine = ast.left_chain(node)
        value = np.asarray(self.eval(leaf))
        for op in spine:
            right = np.asarray(self.eval(op.right))
            value = binary(op.op, value, right, self.type_of(op.left))
        return value

    def visit_Assign(self, node: ast.Assign) -> Value:
        path = self.lvalue(node.target)
        value = self.eval(node.value)
        if node.op != "=":
            current = np.asarray(self.load(path))
            value = binary(node.op[:-1], current, np.asarray(value), self.type_of(node.target))
        self.store(path, value)
        return value

    def visit_Conditional(self, node: ast.Conditional) -> Value:
        cond = np.asarray(self.eval(node.cond))
        then, otherwise = self.eval(node.then), self.eval(node.otherwise)
        if not isinstance(then, np.ndarray):  # a struct: one condition per lane
            return select(truth(cond, self.lanes), then, otherwise)
        a, b = np.asarray(then), np.asarray(otherwise)
        shaped = cond.reshape(cond.shape + (1,) * (max(a.ndim, b.ndim) - cond.ndim))
        return np.where(shaped, a, b)

    def visit_Comma(self, node: ast.Comma) -> Value:
        self.eval(node.left)
        return self.eval(node.right)

    # ---- members and indexing

    def visit_Member(self, node: ast.Member) -> Value:
        return self.read_step(self.eval(node.obj), self.member_step(node))

    def member_step(self, node: ast.Member) -> Step:
        owner = self.type_of(node.obj)
        if isinstance(owner, Struct):
            return ("field", node.name)
        if isinstance(owner, Matrix):
            return ("elements", tuple(matrix_elements(node.name)))
        return ("swizzle", tuple(_SWIZZLE[c] for c in node.name))

    def visit_Index(self, node: ast.Index) -> Value:
        container = self.eval(node.obj)
        return self.read_step(container, ("index", np.asarray(self.eval(node.index))))

    def read_step(self, value: Value, step: Step) -> Value:
        kind, key = step
        if kind == "field":
            return value[key]
        if isinstance(value, list):
            return self._gather(value, key)
        arr = np.asarray(value)
        if kind == "swizzle":
            vector = arr[:, None] if arr.ndim == 1 else arr
            picked = vector[:, list(key)]
            return picked[:, 0] if len(key) == 1 else picked
        if kind == "elements":
            rows, cols = [r for r, _ in key], [c for _, c in key]
            picked = arr[:, rows, cols]
            return picked[:, 0] if len(key) == 1 else picked
        return self._gather(arr, key)

    def _gather(self, container: Any, index: NDArray) -> Value:
        """container[index] per lane; an index outside the container reads 0 (D3D10)."""
        index = index.reshape(-1).astype(np.int64)
        if isinstance(container, list):
            length = len(container)
            if index.shape[0] == 1:
                k = int(index[0])
                return container[k] if 0 <= k < length else _zero_like(container[0])
            out = _zero_like(container[0])
            for k in range(length):
                out = select(np.broadcast_to(index == k, (self.lanes,)), container[k], out)
            return out
        length = container.shape[1]
        if index.shape[0] == 1:
            k = int(index[0])
            return container[:, k] if 0 <= k < length else np.zeros_like(container[:, 0])
        lanes = max(container.shape[0], index.shape[0])
        wide = np.broadcast_to(container, (lanes, *container.shape[1:]))
        safe = np.clip(index, 0, length - 1)
        picked = wide[np.arange(lanes), np.broadcast_to(safe, (lanes,))]
        outside = np.broadcast_to((index < 0) | (index >= length), (lanes,))
        shaped = outside.reshape((-1,) + (1,) * (picked.ndim - 1))
        return np.where(shaped, np.zeros_like(picked), picked)

    # ---- assignment targets

    def lvalue(self, node: Any) -> tuple[Symbol, list[Step]]:
        """The variable an assignment target writes and the steps into it (indices evaluated
        once, here)."""
        steps: list[Step] = []
        while isinstance(node, ast.Member | ast.Index | ast.Convert):
            if isinstance(node, ast.Member):
                steps.append(self.member_step(node))
            elif isinstance(node, ast.Index):
                steps.append(("index", np.asarray(self.eval(node.index))))
            node = node.obj if not isinstance(node, ast.Convert) else node.operand
        symbol = self.typed.symbol_of(node) if isinstance(node, ast.Name) else None
        if symbol is None:
            raise unsupported("an assignment to this expression", getattr(node, "span", None))
        return symbol, steps[::-1]

    def load(self, path: tuple[Symbol, list[Step]]) -> Value:
        symbol, steps = path
        value = self.read_symbol(symbol)
        for step in steps:
            value = self.read_step(value, step)
        return value

    def store(self, path: tuple[Symbol, list[Step]], new: Value, mask: Mask | None = None) -> None:
        """Write `new` through `path` in the lanes of `mask` (the current mask by default)."""
        symbol, steps = path
        lanes = self.mask if mask is None else mask
        self.write_symbol(symbol, self._write(self.read_symbol(symbol), steps, new, lanes))

    def _write(self, value: Value, steps: list[Step], new: Value, mask: Mask) -> Value:
        if not steps:
            return select(mask, new, value)
        (kind, key), rest = steps[0], steps[1:]
        if kind == "field":
            updated = dict(value)
            updated[key] = self._write(value[key], rest, new, mask)
            return updated
        if kind == "index":
            return self._write_index(value, key, rest, new, mask)
        part = self._write(self.read_step(value, (kind, key)), rest, new, mask)
        arr = np.asarray(value)
        part = np.asarray(part)
        if arr.ndim == 1:  # a swizzle of a scalar names its one component
            return select(mask, part if part.ndim == 1 else part[:, 0], arr)
        out = broadcast_lanes(arr, max(arr.shape[0], part.shape[0]))
        if kind == "swizzle":
            out[:, list(key)] = part if len(key) > 1 else part[:, None]
        else:
            rows, cols = [r for r, _ in key], [c for _, c in key]
            out[:, rows, cols] = part if len(key) > 1 else part[:, None]
        return out

    def _write_index(
        self, value: Value, index: NDArray, rest: list[Step], new: Value, mask: Mask
    ) -> Value:
        """value[index] = new per lane; writes outside the container are dropped (D3D10)."""
        index = index.reshape(-1).astype(np.int64)
        length = len(value) if isinstance(value, list) else np.asarray(value).shape[1]
        wanted = np.unique(index) if index.shape[0] > 1 else index
        out = list(value) if isinstance(value, list) else np.asarray(value)
        for k in (int(k) for k in wanted if 0 <= k < length):
            lanes = mask & np.broadcast_to(index == k, (self.lanes,))
            if not lanes.any():
                continue
            if isinstance(out, list):
                out[k] = self._write(out[k], rest, new, lanes)
                continue
            part = np.asarray(self._write(out[:, k], rest, new, lanes))
            out = broadcast_lanes(out, max(out.shape[0], part.shape[0]))
            out[:, k] = part
        return out

    # ---- calls

    def visit_Call(self, node: ast.Call) -> Value:
        target = self.typed.call_target(node)
        if isinstance(target, UserCall):
            return self.call_user(target.function, node.args)
        assert isinstance(target, IntrinsicCall)
        name = target.intrinsic.name
        special = getattr(self, "intrinsic_" + name, None)
        if special is not None:
            return special(node)
        if name.startswith("tex"):
            return self.texture_call(name, node)
        if name not in MATH:
            raise unsupported(f"the intrinsic {name!r}", node.span)
        args = tuple(np.asarray(self.eval(a)) for a in node.args)
        types = tuple(self.type_of(a) for a in node.args)
        return MATH[name](Operands(args, types, self.type_of(node), self.float_dtype))

    def call_user(self, info: FunctionInfo, arg_nodes: tuple[Any, ...]) -> Value:
        """A user function: `in` arguments copied in, `out`/`inout` copied back after it, in
        the lanes that called it."""
        if info.decl.body is None:
            raise FxError.at(Code.UNKNOWN_ENTRY, f"{info.decl.name!r} has no body", info.decl.span)
        env: dict[int, Value] = {}
        copy_back = []
        for param, arg in zip(info.params, arg_nodes, strict=True):
            writes = "out" in param.modifiers or "inout" in param.modifiers
            if writes:
                copy_back.append((param, self.lvalue(arg), arg))
            if "out" in param.modifiers and "inout" not in param.modifiers:
                env[id(param)] = zeros(param.type, self.float_dtype)
            else:
                env[id(param)] = self.eval(arg)
        frame = self.new_frame(None if info.return_type == VOID else info.return_type)
        frame.env = env
        saved_frame, saved_mask = self.frame, self.mask
        self.frame = frame
        self.run_block(info.decl.body.stmts)
        self.frame = saved_frame
        self.mask = saved_mask & ~self.killed
        for param, path, arg in copy_back:
            value = frame.env[id(param)]
            if isinstance(arg, ast.Convert):
                value = convert(value, param.type, self.type_of(arg.operand), self.float_dtype)
            self.store(path, value, saved_mask)
        return frame.result

    def _out_argument(self, node: Any, value: NDArray, produced: Type) -> None:
        """Store an intrinsic's out argument (sincos, modf, frexp)."""
        path = self.lvalue(node)
        target = self.type_of(node.operand) if isinstance(node, ast.Convert) else produced
        self.store(path, convert(value, produced, target, self.float_dtype))

    def intrinsic_sincos(self, node: ast.Call) -> Value:
        x = np.asarray(self.eval(node.args[0]))
        produced = self.type_of(node.args[0])
        self._out_argument(node.args[1], np.sin(x), produced)
        self._out_argument(node.args[2], np.cos(x), produced)
        return None

    def intrinsic_modf(self, node: ast.Call) -> Value:
        x = np.asarray(self.eval(node.args[0]))
        whole = np.trunc(x)
        self._out_argument(node.args[1], whole, self.type_of(node.args[0]))
        return np.asarray(x - whole)

    def intrinsic_frexp(self, node: ast.Call) -> Value:
        x = np.asarray(self.eval(node.args[0]))
        mantissa, exponent = np.frexp(x)
        self._out_argument(node.args[1], exponent.astype(x.dtype), self.type_of(node.args[0]))
        return mantissa.astype(x.dtype)

    def intrinsic_clip(self, node: ast.Call) -> Value:
        x = np.asarray(self.eval(node.args[0]))
        below = np.any(x.reshape(x.shape[0], -1) < 0, axis=1)
        self.kill(self.mask & np.broadcast_to(below, (self.lanes,)))
        return None

    def intrinsic_ddx(self, node: ast.Call) -> Value:
        return self.derivative(np.asarray(self.eval(node.args[0])), "x", node)

    def intrinsic_ddy(self, node: ast.Call) -> Value:
        return self.derivative(np.asarray(self.eval(node.args[0])), "y", node)

    def intrinsic_fwidth(self, node: ast.Call) -> Value:
        value = np.asarray(self.eval(node.args[0]))
        dx, dy = self.derivative(value, "x", node), self.derivative(value, "y", node)
        return np.abs(dx) + np.abs(dy)

    def derivative(self, value: NDArray, axis: str, node: Any) -> NDArray:
        """Fine screen-space derivatives within each 2x2 quad: ddx is right minus left in the
        lane's row, ddy the row below minus the row above in its column (D3D's y runs down)."""
        if not self.quads:
            raise FxError.at(
                Code.WRONG_STAGE,
                "screen-space derivatives exist only in a pixel shader",
                getattr(node, "span", None),
            )
        value = np.asarray(value, dtype=self.float_dtype)
        if value.shape[0] == 1:
            return np.zeros_like(value)
        quads = value.reshape(-1, 4, *value.shape[1:])
        if axis == "x":
            top, bottom = quads[:, 1] - quads[:, 0], quads[:, 3] - quads[:, 2]
            out = np.stack([top, top, bottom, bottom], axis=1)
        else:
            left, right = quads[:, 2] - quads[:, 0], quads[:, 3] - quads[:, 1]
            out = np.stack([left, right, left, right], axis=1)
        return out.reshape(value.shape)

    # ---- textures

    def texture_call(self, name: str, node: ast.Call) -> Value:
        """tex1D/2D/3D/CUBE with their grad, lod, bias and proj forms (D3D9 samplers)."""
        rest = name[3:]
        dim = next(d for d in DIMENSIONS if rest.startswith(d))
        form = rest[len(dim) :]
        sampler = self.eval(node.args[0])
        assert isinstance(sampler, ObjectRef)
        # A D3D10 SamplerState reads the texture its block names (typecheck.samplers).
        argument = node.args[0].operand if isinstance(node.args[0], ast.Convert) else node.args[0]
        texture = self.typed.state_texture(self.typed.symbol_of(argument))
        unit = self.textures(sampler.name, texture.name if texture else None, dim)
        coord = np.asarray(self.eval(node.args[1]))
        size = 1 if dim == "1D" else (2 if dim == "2D" else 3)
        if form in ("lod", "bias", "proj"):
            t = coord
            coords = t[:, :size]
            if form == "lod":
                return unit.read(coords, lod=t[:, 3])
            if form == "proj":
                coords = coords / t[:, 3:4]
                return unit.read(coords, gradients=self._gradients(coords, node))
            return unit.read(coords, bias=t[:, 3], gradients=self._gradients(coords, node))
        coords = coord.reshape(coord.shape[0], -1)
        if len(node.args) == 4:
            dx, dy = (np.asarray(self.eval(a)) for a in node.args[2:])
            return unit.read(
                coords, gradients=(dx.reshape(dx.shape[0], -1), dy.reshape(dy.shape[0], -1))
            )
        return unit.read(coords, gradients=self._gradients(coords, node))

    def _gradients(self, coords: NDArray, node: Any) -> tuple[NDArray, NDArray]:
        return self.derivative(coords, "x", node), self.derivative(coords, "y", node)

    def visit_MethodCall(self, node: ast.MethodCall) -> Value:
        """D3D10 `T.Sample(S, uv)`, `SampleLevel`, `SampleBias`, `SampleGrad`."""
        texture, sampler = self.eval(node.obj), self.eval(node.args[0])
        assert isinstance(texture, ObjectRef) and isinstance(sampler, ObjectRef)
        texture_type = self.type_of(node.obj)
        dim = texture_type.dim if isinstance(texture_type, Texture) else "2D"
        unit = self.textures(sampler.name, texture.name, dim if dim in DIMENSIONS else "2D")
        coord = np.asarray(self.eval(node.args[1]))
        coords = coord.reshape(coord.shape[0], -1)
        extra = [np.asarray(self.eval(a)) for a in node.args[2:]]
        if node.name == "SampleLevel":
            return unit.read(coords, lod=extra[0].reshape(-1))
        if node.name == "SampleGrad":
            dx, dy = (e.reshape(e.shape[0], -1) for e in extra)
            return unit.read(coords, gradients=(dx, dy))
        gradients = self._gradients(coords, node)
        bias = extra[0].reshape(-1) if node.name == "SampleBias" else None
        return unit.read(coords, bias=bias, gradients=gradients)


def _zero_like(value: Value) -> Value:
    if isinstance(value, dict):
        return {k: _zero_like(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_zero_like(v) for v in value]
    if isinstance(value, ObjectRef):
        return value
    return np.zeros_like(np.asarray(value))


def evaluate_function(
    typed: TypedModule,
    name: str,
    args: list[Value],
    *,
    uniforms: dict[str, Any] | None = None,
    textures: TextureLookup | None = None,
    float32: bool = False,
    quads: bool = False,
) -> tuple[Value | None, list[Value], Mask]:
    """Call function `name` of `typed` on lanes: (result, final parameter values, discarded
    lanes).

    `args` hold one value per parameter with the lanes first (a float4 is (n, 4), a struct a
    dict); `uniforms` give globals by name as the effect stores parameter values (arrays in
    HLSL shape), unset ones read 0. With `quads`, lanes form 2x2 quads for derivatives.
    """
    info = typed.function(name)
    if info is None:
        raise FxError.at(Code.UNKNOWN_ENTRY, f"no function {name!r} with a body")
    float_dtype = np.float32 if float32 else np.float64
    lanes = max([1] + [_lane_count(a) for a in args])
    given = uniforms or {}

    def uniform(symbol: Symbol) -> Value:
        if symbol.name in given:
            return parameter_value(given[symbol.name], symbol.type, float_dtype, symbol.name)
        return zeros(symbol.type, float_dtype)

    def no_textures(sampler: str, texture: str | None, dimension: str) -> TextureUnit:
        raise FxError.at(Code.PARAMETER, f"no texture is bound to {sampler!r}")

    evaluator = Evaluator(typed, lanes, float_dtype, uniform, textures or no_textures, quads)
    converted = [_as_value(a, p.type, float_dtype) for a, p in zip(args, info.params, strict=True)]
    result, params = evaluator.run(info, converted)
    return result, params, evaluator.killed


def _lane_count(value: Any) -> int:
    if isinstance(value, dict):
        return max([1] + [_lane_count(v) for v in value.values()])
    if isinstance(value, list):
        return max([1] + [_lane_count(v) for v in value])
    return int(np.shape(value)[0]) if np.ndim(value) else 1


def _as_value(value: Any, t: Type, float_dtype: Any) -> Value:
    """A test's argument (lanes first) in the evaluator's layout and dtypes."""
    if isinstance(t, Struct):
        return {f.name: _as_value(value[f.name], f.type, float_dtype) for f in t.fields}
    if isinstance(value, ObjectRef):
        return value
    if isinstance(t, Array) and not is_numeric_array(t):
        return [_as_value(v, t.element, float_dtype) for v in value]
    array = np.asarray(value)
    return cast_kind(array.reshape(-1, *shape_of(t)), numeric_kind(t), float_dtype)
