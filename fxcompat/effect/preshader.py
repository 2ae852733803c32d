"""Shaders picked by a parameter: `VertexShader = (VSArray[VSIndices[ShaderIndex]]);`.

XNA's stock effects (BasicEffect, SkinnedEffect, EnvironmentMapEffect, ...) declare arrays of
compiled shaders and let a pass index them with an expression of parameters; D3D evaluates
that expression on the CPU each time the pass is applied (a "preshader"), so setting
`ShaderIndex` between draws switches shaders. This module owns that: reading such a state
into a `ShaderChoice`, listing the `PassVariant`s (pairs of shaders) the choices of a pass can
pick, and picking one from the current parameter values, as the GL runtime and the reference
renderer both do when a pass is applied. The index is evaluated by `fxcompat.constfold`, with
the parameters' values in place of constants; a value that is not an integer is truncated
toward zero, as HLSL converts a float to an int.

Variants are listed by trying every value of the scalar parameters the choices read (from 0
to the length of the longest array they index, or false/true for a bool), with every other
parameter at its default: for `VSArray[VSIndices[ShaderIndex]]` that is ShaderIndex over the
indices of VSIndices. A pair of shaders no such value picks (after the application changed
VSIndices, say) is still drawn, made when first picked.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable, Mapping
from typing import Any

from fxcompat import ast
from fxcompat.constfold import (
    IndexOutOfRange,
    NotConstant,
    Values,
    as_kind,
    constant_int,
    value_shape,
)
from fxcompat.constvalue import Value, as_value
from fxcompat.diagnostics import Code, FxError
from fxcompat.effect.model import (
    Parameter,
    Pass,
    PassVariant,
    ShaderChoice,
    ShaderRef,
    VariantKey,
)
from fxcompat.types import BOOL, Scalar, Vector, kind_of

MAX_COMBINATIONS = 4096  # assignments tried when listing the variants of one pass
STAGE_STATES = {"vs": "VertexShader", "ps": "PixelShader"}

ValueOf = Callable[[str], Any]


class BadChoice(Exception):
    """A shader choice whose index reads something that is not a parameter or a constant, or
    that picks no shader with the parameters' defaults."""


def choice_parameters(
    selector: Any, parameters: Mapping[str, Parameter], constants: Mapping[str, Values]
) -> tuple[tuple[str, ...], dict[str, Values]]:
    """The parameters and the constants (with their values) that `selector` reads; a name
    that is neither, or a parameter that holds no number, raises BadChoice."""
    read: dict[str, None] = {}
    values: dict[str, Values] = {}
    for node in ast.walk(selector):
        if not isinstance(node, ast.Name):
            continue
        if node.ident in constants:
            values[node.ident] = constants[node.ident]
        elif node.ident in parameters and kind_of(parameters[node.ident].type) is not None:
            read[node.ident] = None
        else:
            raise BadChoice(f"{node.ident!r} is neither a numeric parameter nor a constant")
    return tuple(read), values


def list_variants(
    choices: tuple[ShaderChoice, ...],
    fixed: tuple[ShaderRef | None, ShaderRef | None],
    parameters: Mapping[str, Parameter],
    warn: Callable[[str], None] = lambda message: None,
) -> tuple[PassVariant, ...]:
    """Every pair of shaders the choices pick over the values of their scalar parameters,
    the pair the defaults pick first; `fixed` are the stages' shaders where there is no
    choice. Raises BadChoice, saying why, when the defaults pick no shader; `warn` hears of
    more than MAX_COMBINATIONS assignments to try (only the defaults' pair is listed then)."""
    defaults = {name: default_value(parameters[name]) for c in choices for name in c.parameters}
    try:
        first = _key(choices, defaults)
    except _Unpicked as exc:
        if isinstance(exc.reason, IndexOutOfRange):
            raise BadChoice(f"with the parameters' defaults it picks no shader: {exc}") from None
        raise BadChoice(f"the index is not an expression of parameters: {exc}") from None
    free = _free_parameters(choices, parameters, defaults)
    if math.prod(len(values) for _, values in free) > MAX_COMBINATIONS:
        names = ", ".join(name for name, _ in free)
        warn(
            f"{names} can take more than {MAX_COMBINATIONS} combinations of values: only the "
            "shaders their defaults pick are listed; others are translated when first drawn"
        )
    found: dict[VariantKey, list[tuple[tuple[str, int], ...]]] = {first: []}
    arrays = _arrays(choices)
    for assignment in _assignments(free):
        env = {**defaults, **{name: _scalar(parameters[name], v) for name, v in assignment}}
        try:
            found.setdefault(_key(choices, env), []).append(assignment)
        except _Unpicked:
            continue  # an index out of its array: this value picks nothing
    return tuple(
        PassVariant(key, *_shaders(choices, key, fixed), tuple(found[key]), arrays) for key in found
    )


def select(p: Pass, value_of: ValueOf) -> PassVariant:
    """The variant of `p` the current parameter values pick (`value_of(name)` gives one, a
    numpy array as the runtime holds it, or Python numbers); an index outside its array is an
    FxError naming the selecting parameters' values."""
    names = {name for c in p.choices for name in c.parameters}
    env = {name: as_value(value_of(name)) for name in names}
    fixed = (p.vertex if not _chosen(p, "vs") else None, p.pixel if not _chosen(p, "ps") else None)
    try:
        key = _key(p.choices, env)
    except _Unpicked as exc:
        raise _draw_error(p, exc, env) from None
    for variant in p.variants:
        if variant.key == key:
            return variant
    return PassVariant(key, *_shaders(p.choices, key, fixed), (), _arrays(p.choices))


def default_value(parameter: Parameter) -> Values:
    """A parameter's default in its value shape and kind (zeros without an initializer)."""
    default = parameter.default
    if not isinstance(default, Value):
        default = Value.zeros(value_shape(parameter.type))
    return as_kind(default, kind_of(parameter.type))


# ---- evaluation ---------------------------------------------------------------------------


class _Unpicked(Exception):
    def __init__(self, choice: ShaderChoice, reason: NotConstant):
        super().__init__(str(reason))
        self.choice = choice
        self.reason = reason


def _key(choices: tuple[ShaderChoice, ...], env: Mapping[str, Values]) -> VariantKey:
    """The array element each choice picks with the parameter values `env`."""
    picked: dict[str, int] = {}
    for choice in choices:
        try:
            picked[choice.stage] = _index(choice, {**choice.constants, **env})
        except NotConstant as exc:
            raise _Unpicked(choice, exc) from None
    return picked.get("vs"), picked.get("ps")


def _index(choice: ShaderChoice, env: Mapping[str, Values]) -> int:
    index = constant_int(choice.selector, env)
    if not 0 <= index < len(choice.shaders):
        raise IndexOutOfRange(choice.array, index, len(choice.shaders))
    return index


def _chosen(p: Pass, stage: str) -> bool:
    return any(c.stage == stage for c in p.choices)


def _shaders(
    choices: tuple[ShaderChoice, ...],
    key: VariantKey,
    fixed: tuple[ShaderRef | None, ShaderRef | None],
) -> tuple[ShaderRef | None, ShaderRef | None]:
    by_stage = {c.stage: c for c in choices}
    vertex, pixel = fixed
    if "vs" in by_stage and key[0] is not None:
        vertex = by_stage["vs"].shaders[key[0]]
    if "ps" in by_stage and key[1] is not None:
        pixel = by_stage["ps"].shaders[key[1]]
    return vertex, pixel


def _arrays(choices: tuple[ShaderChoice, ...]) -> tuple[str | None, str | None]:
    by_stage = {c.stage: c.array for c in choices}
    return by_stage.get("vs"), by_stage.get("ps")


def _draw_error(p: Pass, exc: _Unpicked, env: Mapping[str, Values]) -> FxError:
    choice = exc.choice
    scalars = [
        f"{name} = {_number_text(env[name])}" for name in choice.parameters if env[name].size == 1
    ]
    values = f" with {', '.join(scalars)}" if scalars else ""
    message = (
        f"pass {p.name!r}: {STAGE_STATES[choice.stage]} = ({choice.text}) picks no shader"
        f"{values}: {exc.reason}"
    )
    return FxError.at(Code.PARAMETER, message, choice.span)


def _number_text(value: Values) -> str:
    item = value.items[0]
    if isinstance(item, bool):
        return "true" if item else "false"
    return str(int(item)) if float(item).is_integer() else str(item)


# ---- listing ----------------------------------------------------------------------------------


def _free_parameters(
    choices: tuple[ShaderChoice, ...],
    parameters: Mapping[str, Parameter],
    defaults: Mapping[str, Values],
) -> list[tuple[str, list[int]]]:
    """The scalar parameters the choices read, each with the values to try (a bool's are
    False and True)."""
    lengths: dict[str, int] = {}
    for choice in choices:
        for name, length in _index_lengths(choice, defaults):
            lengths[name] = max(lengths.get(name, 0), length)
    free = []
    for name in dict.fromkeys(n for c in choices for n in c.parameters):
        t = parameters[name].type
        if not (isinstance(t, Scalar) or (isinstance(t, Vector) and t.size == 1)):
            continue  # an index table (VSIndices): read at its default
        tried: list[int] = (
            [False, True] if kind_of(t) == BOOL.kind else list(range(lengths.get(name, 1)))
        )
        free.append((name, tried))
    return free


def _index_lengths(choice: ShaderChoice, values: Mapping[str, Values]) -> list[tuple[str, int]]:
    """(parameter, length of an array it helps index) for every index in the selector."""
    found = [(n.ident, len(choice.shaders)) for n in _names(choice.selector)]
    env = {**choice.constants, **values}
    for node in ast.walk(choice.selector):
        if isinstance(node, ast.Index) and isinstance(node.obj, ast.Name):
            shape = env[node.obj.ident].shape if node.obj.ident in env else ()
            if shape:
                found += [(n.ident, shape[0]) for n in _names(node.index)]
    return found


def _names(expr: Any) -> list[ast.Name]:
    return [n for n in ast.walk(expr) if isinstance(n, ast.Name)]


def _assignments(free: list[tuple[str, list[int]]]) -> list[tuple[tuple[str, int], ...]]:
    if not free or math.prod(len(values) for _, values in free) > MAX_COMBINATIONS:
        return []
    names = [name for name, _ in free]
    combos = itertools.product(*(values for _, values in free))
    return [tuple(zip(names, combo, strict=True)) for combo in combos]


def _scalar(parameter: Parameter, value: int) -> Values:
    return as_kind(Value.scalar(value), kind_of(parameter.type))


__all__ = [
    "MAX_COMBINATIONS",
    "BadChoice",
    "choice_parameters",
    "default_value",
    "list_variants",
    "select",
]
