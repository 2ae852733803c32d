"""What an effect's code says about the values it expects: how it multiplies its matrices, which
way its light direction points, and whether its vertex shaders draw in clip space.

The preview rig (`fxcompat.preview`) fills in what a dropped-in effect leaves unset, and some
of those values depend on conventions only the code shows:

- an effect that writes `mul(M, v)` (column vectors, as OGRE's and GL-minded effects do) was
  fed the transpose of XNA's matrices by its host (D3DX's SetMatrixTranspose); one that writes
  `mul(v, M)` takes them as they are (`matrix_orientations`);
- a light direction read as `dot(N, L)` points towards the light (the DirectX SDK's
  `g_LightDir`), one read as `dot(N, -L)` or `dot(N, L * -1)` the way the light travels (XNA's
  BasicEffect, Riemer's `xLightDirection`) (`light_senses`, which follows the sign through
  locals, swizzles, `normalize`, `mul` and the varyings a vertex shader hands on);
- a pass with no vertex shader, or one whose vertex shader hands POSITION on unchanged, draws
  in clip space, so the full-screen quad is its model (`draws_in_clip_space`, which evaluates
  each vertex shader with the reference evaluator on the quad's corners, every matrix set to a
  probe matrix, so no form of writing it is missed).

An answer the code does not settle is absent (or None), and the rig says what it assumed.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from typing import Any

import numpy as np

from fxcompat import ast
from fxcompat.content import clip_quad
from fxcompat.diagnostics import DiagnosticSink, FxError
from fxcompat.effect import is_fixed_function
from fxcompat.semantics import normalize_semantic
from fxcompat.typecheck import FunctionInfo, SymbolKind, TypedModule
from fxcompat.types import Array, Matrix, Scalar, Struct, Type, Vector

# ---- matrices ---------------------------------------------------------------------------------


def matrix_orientations(typed: TypedModule) -> dict[str, str]:
    """Per global matrix the code multiplies a vector by: 'row' (`mul(v, M)`, XNA's way),
    'column' (`mul(M, v)`) or 'both'. A matrix reaching the product through locals
    (`float4x4 wvp = mul(World, ViewProj); mul(pos, wvp)`) counts for each global in it."""
    uses: dict[str, set[str]] = {}
    for info in _functions(typed):
        sources: dict[int, set[str]] = {}
        for node in ast.walk(info.decl.body):
            _track_matrix_local(typed, node, sources)
            if not (isinstance(node, ast.Call) and node.callee == "mul" and len(node.args) == 2):
                continue
            left, right = node.args
            left_type, right_type = _type(typed, left), _type(typed, right)
            if isinstance(left_type, Matrix) and isinstance(right_type, Vector | Scalar):
                side, matrix = "column", left
            elif isinstance(left_type, Vector) and isinstance(right_type, Matrix):
                side, matrix = "row", right
            else:
                continue
            for name in _matrix_globals(typed, matrix, sources):
                uses.setdefault(name, set()).add(side)
    return {name: sides.pop() if len(sides) == 1 else "both" for name, sides in uses.items()}


def _track_matrix_local(typed: TypedModule, node: Any, sources: dict[int, set[str]]) -> None:
    """Record which globals a local matrix is made of, at its declaration or assignment."""
    if isinstance(node, ast.VarDecl) and isinstance(node.init, ast.Expr):
        symbol = typed.symbol_of(node)
        if symbol is not None:
            sources[id(symbol)] = _matrix_globals(typed, node.init, sources)
    elif isinstance(node, ast.Assign) and isinstance(node.target, ast.Name):
        symbol = typed.symbol_of(node.target)
        if symbol is not None and symbol.kind is SymbolKind.LOCAL:
            found = _matrix_globals(typed, node.value, sources)
            sources[id(symbol)] = found | (
                sources.get(id(symbol), set()) if node.op != "=" else set()
            )


def _matrix_globals(typed: TypedModule, expr: Any, sources: dict[int, set[str]]) -> set[str]:
    found: set[str] = set()
    for node in ast.walk(expr):
        if not isinstance(node, ast.Name):
            continue
        symbol = typed.symbol_of(node)
        if symbol is None:
            continue
        if symbol.kind is SymbolKind.GLOBAL and isinstance(symbol.type, Matrix):
            found.add(symbol.name)
        elif id(symbol) in sources:
            found |= sources[id(symbol)]
    return found


# ---- light directions -------------------------------------------------------------------------


def light_senses(typed: TypedModule, names: Iterable[str]) -> dict[str, str]:
    """Per light-direction parameter whose sense the code settles: 'toward' when every
    `dot` it reaches takes it as it is (`dot(N, L)`: it points to the light), 'travel' when
    every one takes it negated (`dot(N, -L)`: the way the light travels)."""
    senses = {}
    for name in names:
        votes = _SignWalk(typed, name).votes()
        if votes == {1}:
            senses[name] = "toward"
        elif votes == {-1}:
            senses[name] = "travel"
    return senses


class _SignWalk:
    """Follows a global vector's sign through one effect's functions: which locals, struct
    members and varyings (by semantic) hold it or its negation, and with which sign each
    `dot` reads it. Two rounds, so a pixel shader written before its vertex shader still
    finds the varyings the vertex shader wrote."""

    def __init__(self, typed: TypedModule, target: str):
        self.typed = typed
        self.target = target
        self.locals: dict[int, int] = {}
        self.fields: dict[tuple[str, str], int] = {}
        self.semantics: dict[str, int] = {}

    def votes(self) -> set[int]:
        found: set[int] = set()
        for round_ in range(2):
            for info in _functions(self.typed):
                for node in ast.walk(info.decl.body):
                    self.record(node)
                    if round_ and isinstance(node, ast.Call) and node.callee == "dot":
                        signs = [self.sign(arg) for arg in node.args]
                        found.update(s for s in signs if s)
        return found

    def record(self, node: Any) -> None:
        """A declaration or assignment: remember the sign its target now holds."""
        if isinstance(node, ast.VarDecl) and isinstance(node.init, ast.Expr):
            symbol = self.typed.symbol_of(node)
            if symbol is not None:
                self.locals[id(symbol)] = self.sign(node.init)
        elif isinstance(node, ast.Assign) and node.op == "=":
            self.store(node.target, self.sign(node.value))

    def store(self, target: Any, sign: int) -> None:
        if isinstance(target, ast.Name):
            symbol = self.typed.symbol_of(target)
            if symbol is None:
                return
            self.locals[id(symbol)] = sign
            if symbol.kind is SymbolKind.PARAM and symbol.semantic:
                self.semantics[normalize_semantic(symbol.semantic)] = sign
        elif isinstance(target, ast.Member):
            key = self.field(target)
            if key is not None:
                self.fields[key[0]] = sign
                if key[1]:
                    self.semantics[key[1]] = sign

    def field(self, member: ast.Member) -> tuple[tuple[str, str], str | None] | None:
        """((struct, member), its semantic) of a struct member access, else None."""
        owner = _type(self.typed, member.obj)
        if not isinstance(owner, Struct):
            return None
        declared = owner.field(member.name)
        semantic = declared.semantic if declared is not None else None
        return (owner.name, member.name), normalize_semantic(semantic) if semantic else None

    def sign(self, expr: Any) -> int:
        """+1 if `expr` is a positive multiple of the target, -1 of its negation, else 0."""
        if isinstance(expr, ast.Name):
            return self.name_sign(expr)
        if isinstance(expr, ast.UnaryOp) and expr.op in "+-":
            return self.sign(expr.operand) * (-1 if expr.op == "-" else 1)
        if isinstance(expr, ast.Convert | ast.Cast):
            return self.sign(expr.operand)
        if isinstance(expr, ast.Index):  # one light of an array: g_vLightDir[i]
            return self.sign(expr.obj)
        if isinstance(expr, ast.Member):
            key = self.field(expr)
            if key is None:  # a swizzle: L.xyz
                return self.sign(expr.obj)
            found = self.fields.get(key[0])
            return found if found is not None else self.semantics.get(key[1] or "", 0)
        if isinstance(expr, ast.Call):
            if expr.callee == "normalize" and expr.args:
                return self.sign(expr.args[0])
            if expr.callee == "mul" and len(expr.args) == 2:  # into another space
                vectors = [a for a in expr.args if isinstance(_type(self.typed, a), Vector)]
                return self.sign(vectors[0]) if len(vectors) == 1 else 0
            return 0
        if isinstance(expr, ast.BinaryOp) and expr.op in "*/":
            left, right = self.sign(expr.left), self.sign(expr.right)
            if left and not right:
                return left * _literal_sign(expr.right)
            if right and not left and expr.op == "*":
                return right * _literal_sign(expr.left)
        return 0

    def name_sign(self, name: ast.Name) -> int:
        symbol = self.typed.symbol_of(name)
        if symbol is None:
            return 0
        if symbol.kind is SymbolKind.GLOBAL:
            return 1 if symbol.name == self.target else 0
        if id(symbol) in self.locals:
            return self.locals[id(symbol)]
        if symbol.kind is SymbolKind.PARAM and symbol.semantic:
            return self.semantics.get(normalize_semantic(symbol.semantic), 0)
        return 0


def _literal_sign(expr: Any) -> int:
    """-1 for a negative number literal (`L * -1.f`), else +1 (a scale taken as positive)."""
    while isinstance(expr, ast.Convert | ast.Cast):
        expr = expr.operand
    if isinstance(expr, ast.UnaryOp) and expr.op == "-":
        return -_literal_sign(expr.operand) if isinstance(expr.operand, ast.Literal) else 1
    if isinstance(expr, ast.Literal) and not isinstance(expr.value, bool):
        return -1 if expr.value < 0 else 1
    return 1


# ---- vertex shaders ---------------------------------------------------------------------------

# A matrix no effect leaves a position unchanged through: each matrix parameter is set to it
# (its upper-left part) while the vertex shaders are probed.
_PROBE = np.array(
    [
        [0.9, 0.2, -0.3, 0.1],
        [-0.1, 1.1, 0.4, 0.2],
        [0.3, -0.2, 0.8, 0.3],
        [0.5, 0.7, -0.4, 1.2],
    ]
)


def draws_in_clip_space(effect: Any, probed: Iterable[str] = ()) -> bool:
    """Whether every pass of `effect`'s current technique draws its positions in clip space
    as they come: it has no vertex shader, or its vertex shader's POSITION output (divided by
    w) is the input's x and y on the corners of the full-screen quad, with the matrices named
    in `probed` (the transforms, which the camera sets) at a probe matrix and the other
    unset ones at identity (what the rig gives them: SpriteBatch's MatrixTransform left
    unset passes positions on). A shader that cannot run on the quad (it reads a channel the
    quad lacks, or a texture) does not draw in clip space."""
    from fxcompat.reference.pipeline import PassRenderer, Renderer

    twin = effect.clone()
    wanted = set(probed)
    for parameter in twin.parameters:
        t = parameter.type
        if not isinstance(t, Matrix):
            continue
        if parameter.name in wanted:
            parameter.set_value(_PROBE[: t.rows, : t.cols])
        elif parameter.declaration.default is None:
            parameter.set_value(np.eye(4)[: t.rows, : t.cols])
    quad = clip_quad()
    renderer = Renderer(twin, (8, 8), np.float64, DiagnosticSink())
    for effect_pass in twin.current_technique.passes:
        if is_fixed_function(effect_pass.model):
            return False
        if effect_pass.model.vertex is None:
            continue
        try:
            with np.errstate(all="ignore"):
                clip, _, _ = PassRenderer(renderer, effect_pass.model).vertex_stage(quad)
                xy = clip[:, :2] / clip[:, 3:4]
        except FxError:
            return False
        if not np.allclose(xy, quad.positions[:, :2], atol=1e-6):
            return False
    return True


# ---- helpers ----------------------------------------------------------------------------------


def _functions(typed: TypedModule) -> Iterator[FunctionInfo]:
    for overloads in typed.functions.values():
        for info in overloads:
            if info.decl.body is not None:
                yield info


def _type(typed: TypedModule, node: Any) -> Type | None:
    try:
        t = typed.type_of(node)
    except KeyError:
        return None
    return None if isinstance(t, Array) else t
