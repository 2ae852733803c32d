"""Building the effect model from a checked module: parameters with evaluated defaults and
typed annotations, sampler states, techniques, passes, shaders with their compile arguments
(or, for an array indexed by parameters, a shader choice and its variants; see
`effect.preshader`) and typed render states.

Problems go to the caller's sink, located at the offending declaration or state: an unknown
state is a warning naming it (kept, with a best-effort value), a value that does not fit its
state is an error naming the state and what it accepts, and an initializer that is not constant
leaves its parameter without a default and says why in a warning.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Any

from fxcompat import ast
from fxcompat.constfold import (
    IndexOutOfRange,
    NotConstant,
    Values,
    as_kind,
    constant_array,
    constant_int,
)
from fxcompat.constvalue import FLOAT, Value
from fxcompat.diagnostics import Code, DiagnosticSink
from fxcompat.effect.constants import annotation_value, compile_argument, shape_value
from fxcompat.effect.model import (
    Annotation,
    CompileArgument,
    DefaultValue,
    EffectModel,
    Parameter,
    Pass,
    Reference,
    RenderState,
    SamplerState,
    ShaderChoice,
    ShaderRef,
    StateObject,
    StateValue,
    Technique,
)
from fxcompat.effect.preshader import STAGE_STATES, BadChoice, choice_parameters, list_variants
from fxcompat.effect.states import (
    STATE_OBJECT_TYPES,
    StateSpec,
    ValueKind,
    filter_parts,
    object_field,
    render_state,
    sampler_field,
)
from fxcompat.effect.values import BadValue, Names, loose_value, state_value, value_text
from fxcompat.records import record
from fxcompat.typecheck import SymbolKind, TypedModule
from fxcompat.types import (
    SHADER_VARIABLES,
    STRING,
    Array,
    Other,
    Sampler,
    Texture,
    Type,
    component_count,
    is_numeric,
    kind_of,
    parse_builtin,
)

_SHADER_STAGES = {"vertexshader": "vs", "pixelshader": "ps"}
_STORAGE_CLASSES = ("uniform", "static", "extern", "shared", "volatile", "groupshared", "const")
_MODIFIERS = ("row_major", "column_major")


def build(typed: TypedModule, sink: DiagnosticSink, name: str = "effect") -> EffectModel:
    """The EffectModel of `typed`; problems go to `sink` (the caller raises on errors)."""
    env: dict[str, Values] = {}
    names = Names(_kinds(typed), env)  # env fills in as constants are declared
    parameters: dict[str, Parameter] = {}
    statics: dict[str, Parameter] = {}
    samplers: dict[str, SamplerState] = {}
    objects: dict[str, StateObject] = {}
    for decl_name, decl in typed.global_decls.items():
        symbol = typed.globals[decl_name]
        if _is_shader_variable(symbol.type):
            continue  # a shader variable: passes name it, the application never sets it
        kind = _object_kind(symbol.type)
        if kind is not None:
            objects[decl_name] = _state_object(decl, kind, names, sink)
            continue
        if isinstance(decl.init, ast.SamplerStateBlock):
            samplers[decl_name] = _sampler_state(decl.name, decl.init, names, sink)
        elif isinstance(symbol.type, Sampler):
            samplers[decl_name] = SamplerState(decl.name, None, {}, (), decl.span)
        parameter = _parameter(decl, symbol.type, env, sink)
        target = statics if symbol.kind is SymbolKind.STATIC else parameters
        target[decl_name] = parameter
        _remember_constant(parameter, env)
    nodes = [t for t in typed.module.decls if isinstance(t, ast.Technique)]
    context = _Passes(typed, names, parameters, sink)
    techniques = tuple(_technique(context, t, i) for i, t in enumerate(nodes))
    if not techniques:
        sink.error(Code.UNKNOWN_ENTRY, "the effect declares no technique", typed.module.span)
    return EffectModel(parameters, samplers, techniques, typed, name, statics, objects)


def _object_kind(t: Type) -> str | None:
    """'BlendState' etc. for a D3D10 state object's type, else None."""
    return t.name if isinstance(t, Other) and t.name in STATE_OBJECT_TYPES else None


def _kinds(typed: TypedModule) -> dict[str, str]:
    """What each global declares, for `<T>` / `(S)` and parameter-bound states."""
    kinds: dict[str, str] = {}
    for name, symbol in typed.globals.items():
        if symbol.kind not in (SymbolKind.GLOBAL, SymbolKind.STATIC):
            continue
        if isinstance(symbol.type, Texture):
            kinds[name] = "texture"
        elif isinstance(symbol.type, Sampler):
            kinds[name] = "sampler"
        elif (kind := _object_kind(symbol.type)) is not None:
            kinds[name] = kind
        elif component_count(symbol.type):
            kinds[name] = "value"
    return kinds


# ---- parameters ------------------------------------------------------------------------------


def _parameter(
    decl: ast.VarDecl, t: Type, env: dict[str, Values], sink: DiagnosticSink
) -> Parameter:
    storage, modifiers = _storage(decl)
    return Parameter(
        decl.name,
        t,
        decl.semantic,
        annotations_of(decl.annotations, sink),
        _default(decl, t, env, sink),
        decl.span,
        storage,
        modifiers,
        tuple(_register_text(r) for r in decl.registers),
    )


def _storage(decl: ast.VarDecl) -> tuple[tuple[str, ...], tuple[str, ...]]:
    """(storage classes, matrix-order modifiers) as written, without repeats."""
    written = (*decl.storage, *decl.type.modifiers)
    storage = tuple(dict.fromkeys(w for w in written if w in _STORAGE_CLASSES))
    if not {"uniform", "static", "extern", "groupshared"} & set(storage):
        storage = ("uniform", *storage)  # a global without a storage class is a uniform
    return storage, tuple(dict.fromkeys(w for w in written if w in _MODIFIERS))


def _default(
    decl: ast.VarDecl, t: Type, env: dict[str, Values], sink: DiagnosticSink
) -> DefaultValue | None:
    init = decl.init
    if init is None or isinstance(init, ast.SamplerStateBlock):
        return None
    if t == STRING and isinstance(init, ast.StringLiteral):
        return init.value
    try:
        return shape_value(constant_array(init, env), t)
    except NotConstant as exc:
        sink.warn(Code.UNSUPPORTED, f"default of {decl.name!r} is not constant: {exc}", decl.span)
        return None


def _remember_constant(parameter: Parameter, env: dict[str, Values]) -> None:
    # Later initializers, compile arguments and shader indices may use a const or static
    # global's value (`float TwoPi = PI * 2;`), in its shape and kind.
    constant = "const" in parameter.storage or "static" in parameter.storage
    if constant and isinstance(parameter.default, Value):
        env[parameter.name] = as_kind(parameter.default, kind_of(parameter.type))


def _register_text(register: ast.Register) -> str:
    """`register(vs, c4)`, `register(c0[2])` or `packoffset(c0.x)`, as written."""
    args = list(register.args)
    if register.kind == "packoffset":
        args = [".".join(args)]
    if register.index is not None and args:
        args[-1] += f"[{register.index}]"
    return f"{register.kind}({', '.join(args)})"


def annotations_of(
    nodes: tuple[ast.Annotation, ...], sink: DiagnosticSink
) -> dict[str, Annotation]:
    """Typed annotations by name; one that does not fit its type is kept as text, with a warning."""
    out: dict[str, Annotation] = {}
    for node in nodes:
        t = parse_builtin(node.type.name, node.type.params)
        try:
            value = annotation_value(t, node.value)
        except NotConstant as exc:
            sink.warn(Code.UNSUPPORTED, f"annotation {node.name!r}: {exc}", node.span)
            value = value_text(node.value)
        out[node.name] = Annotation(node.name, t or STRING, value, node.span)
    return out


# ---- states --------------------------------------------------------------------------------


def _typed_state(
    node: ast.StateAssign, spec: StateSpec | None, what: str, names: Names, sink: DiagnosticSink
) -> RenderState:
    """One assignment typed against `spec`; unknown states and bad values are reported."""
    text = value_text(node.value)
    if spec is None:
        sink.warn(Code.UNSUPPORTED, f"unknown {what} {node.name!r}", node.span)
        value = loose_value(node.value, names)
        return RenderState(node.name, node.index, value, text, None, node.span)
    written = node.name if node.name != spec.name else ""
    index = _checked_index(node, spec, what, sink)
    try:
        value = state_value(spec.type, node.value, names)
    except BadValue as exc:
        detail = f" ({exc})" if str(exc) else ""
        message = (
            f"invalid value {text!r} for {what} {spec.name!r}{detail}; "
            f"expected {spec.type.allowed()}"
        )
        sink.error(exc.code, message, node.span)
        value = None
    return RenderState(spec.name, index, value, text, spec.type, node.span, written)


def _checked_index(
    node: ast.StateAssign, spec: StateSpec, what: str, sink: DiagnosticSink
) -> int | None:
    if spec.indices is None:
        if node.index is not None:
            sink.error(Code.BAD_INDEX, f"{what} {spec.name!r} takes no index", node.span)
        return None
    index = 0 if node.index is None else node.index  # `Texture = <T>` in a pass is stage 0
    if index not in spec.indices:
        last = spec.indices[-1]
        sink.error(
            Code.INDEX_OUT_OF_BOUNDS,
            f"{what} {spec.name}[{index}]: the index must be 0-{last}",
            node.span,
        )
    return index


def _sampler_state(
    name: str, block: ast.SamplerStateBlock, names: Names, sink: DiagnosticSink
) -> SamplerState:
    fields = tuple(
        _typed_state(f, sampler_field(f.name), "sampler state", names, sink) for f in block.states
    )
    texture: str | None = None
    states: dict[str, StateValue] = {}
    reduction: str | None = None
    for field in fields:
        if field.name == "Texture":
            texture = field.value.name if isinstance(field.value, Reference) else None
            continue
        states[field.name] = field.value
        if field.name == "Filter" and isinstance(field.value, str):
            # A D3D10 Filter (or MonoGame's Filter = Linear) sets all three D3D9 filters.
            min_, mag, mip, reduction = filter_parts(field.value)
            states.update(MinFilter=min_, MagFilter=mag, MipFilter=mip)
    return SamplerState(name, texture, states, fields, block.span, reduction)


def _state_object(decl: ast.VarDecl, kind: str, names: Names, sink: DiagnosticSink) -> StateObject:
    block = decl.init if isinstance(decl.init, ast.SamplerStateBlock) else None
    what = f"{kind} state"
    fields = tuple(
        _typed_state(f, object_field(kind, f.name), what, names, sink)
        for f in (block.states if block else ())
    )
    return StateObject(decl.name, kind, fields, decl.span)


# ---- techniques ------------------------------------------------------------------------------


@record(frozen=True)
class _Passes:
    # What building passes reads: the module, the globals' kinds and constants, the uniform
    # parameters (compile arguments and shader choices may name them), where problems go.
    typed: TypedModule
    names: Names
    parameters: dict[str, Parameter]
    sink: DiagnosticSink


def _technique(context: _Passes, node: ast.Technique, index: int) -> Technique:
    passes = tuple(_pass(context, p, i) for i, p in enumerate(node.passes))
    name = node.name or f"Technique{index}"
    return Technique(name, passes, annotations_of(node.annotations, context.sink), node.span)


def _pass(context: _Passes, node: ast.Pass, index: int) -> Pass:
    shaders: dict[str, ShaderRef | None] = {"vs": None, "ps": None}
    choices: list[ShaderChoice] = []
    states = []
    sink = context.sink
    for state in node.states:
        spec = render_state(state.name)
        if spec is None or spec.type.kind is not ValueKind.SHADER:
            states.append(_typed_state(state, spec, "render state", context.names, sink))
        elif spec.name.lower() in _SHADER_STAGES:
            stage = _SHADER_STAGES[spec.name.lower()]
            shader = _shader_state(context, stage, spec, state)
            choices = [c for c in choices if c.stage != stage]  # a later assignment wins
            if isinstance(shader, ShaderChoice):
                choices.append(shader)
                shader = None
            shaders[stage] = shader
        elif not isinstance(state.value, ast.NullValue):  # `SetGeometryShader(NULL)` is fine
            message = f"{spec.name}: only vertex and pixel shaders are supported"
            sink.error(Code.UNSUPPORTED, message, state.span)
    built = Pass(
        node.name or f"P{index}",
        shaders["vs"],
        shaders["ps"],
        tuple(states),
        annotations_of(node.annotations, sink),
        node.span,
    )
    return _with_choices(context, built, tuple(choices)) if choices else built


def _with_choices(context: _Passes, p: Pass, choices: tuple[ShaderChoice, ...]) -> Pass:
    """The pass with its shader choices, its variants, and the pair the defaults pick."""

    def warn(message: str) -> None:
        context.sink.warn(Code.UNSUPPORTED, message, choices[0].span)

    try:
        variants = list_variants(choices, (p.vertex, p.pixel), context.parameters, warn)
    except BadChoice as exc:
        choice = choices[0]
        message = f"{STAGE_STATES[choice.stage]} = ({choice.text}): {exc}"
        context.sink.error(Code.PARAMETER, message, choice.span)
        return p
    chosen = replace(p, choices=choices, variants=variants)
    return chosen.with_variant(variants[0])


def _shader_state(
    context: _Passes, stage: str, spec: StateSpec, state: ast.StateAssign
) -> ShaderRef | ShaderChoice | None:
    """`VertexShader = compile vs_2_0 VS();`, `= NULL`, a shader variable (`(vs)`, `<vs>`,
    `(shaders[1])`), or a shader array indexed by parameters (a ShaderChoice)."""
    if isinstance(state.value, ast.CompileShader):
        return _shader(context, stage, state.value)
    if isinstance(state.value, ast.NullValue):
        return None
    try:
        variable = _shader_variable(context, state.value)
    except IndexOutOfRange as exc:
        message = f"{spec.name} = ({value_text(state.value)}): {exc}"
        context.sink.error(Code.INDEX_OUT_OF_BOUNDS, message, state.span)
        return None
    if isinstance(variable, ast.CompileShader):
        return _shader(context, stage, variable)
    if isinstance(variable, tuple):
        return _shader_choice(context, stage, state, *variable)
    message = f"{spec.name} = {value_text(state.value)}: only `compile` or NULL is supported"
    context.sink.error(Code.UNSUPPORTED, message, state.span)
    return None


def _is_shader_variable(t: Type) -> bool:
    while isinstance(t, Array):
        t = t.element
    return isinstance(t, Other) and t.name in SHADER_VARIABLES.values()


def _shader_variable(
    context: _Passes, value: Any
) -> ast.CompileShader | tuple[str, ast.InitList, Any] | None:
    """The `compile` a pass names through a shader variable: `(vs)`, `<vs>` or `(shaders[1])`
    (a constant index, IndexOutOfRange outside the array); for an array indexed by something
    else, (array, its list, index)."""
    index = None
    if isinstance(value, ast.Index):
        value, index = value.obj, value.index
    name = value.ident if isinstance(value, ast.Name) else getattr(value, "name", None)
    decl = context.typed.global_decls.get(name) if isinstance(name, str) else None
    init = decl.init if decl is not None else None
    if isinstance(init, ast.InitList) and index is not None:
        try:
            position = constant_int(index, context.names.constants)
        except NotConstant:
            return (str(name), init, index)
        if not 0 <= position < len(init.items):
            raise IndexOutOfRange(str(name), position, len(init.items))
        init = init.items[position]
    return init if isinstance(init, ast.CompileShader) else None


def _shader_choice(
    context: _Passes, stage: str, state: ast.StateAssign, array: str, init: ast.InitList, index: Any
) -> ShaderChoice | None:
    """`VertexShader = (VSArray[VSIndices[ShaderIndex]]);`: every element compiled, and what
    the index reads; an index reading something other than parameters and constants is an
    error."""
    items: tuple[Any, ...] = init.items  # the checker let only `compile`s into the list
    shaders = tuple(_shader(context, stage, item) for item in items)
    text = value_text(state.value)
    try:
        read, constants = choice_parameters(index, context.parameters, context.names.constants)
    except BadChoice as exc:
        message = f"{STAGE_STATES[stage]} = ({text}): the index {exc}"
        context.sink.error(Code.PARAMETER, message, state.span)
        return None
    return ShaderChoice(stage, array, shaders, index, read, constants, text, state.span)


def _shader(context: _Passes, stage: str, node: ast.CompileShader) -> ShaderRef:
    sink = context.sink
    if node.profile[:2].lower() != stage:
        sink.error(
            Code.UNKNOWN_ENTRY,
            f"profile {node.profile!r} does not compile a {stage.upper()} shader",
            node.span,
        )
    info = context.typed.function(node.entry)
    if info is None:
        sink.error(Code.UNKNOWN_ENTRY, f"entry point {node.entry!r} not found", node.span)
    uniforms = [p for p in info.params if "uniform" in p.modifiers] if info else []
    if info is not None and len(node.args) > len(uniforms):
        message = (
            f"{node.entry!r} has {len(uniforms)} uniform parameters; "
            f"the compile gives {len(node.args)} arguments"
        )
        sink.error(Code.BAD_CALL, message, node.span)
    args = []
    for i, arg in enumerate(node.args):
        t = uniforms[i].type if i < len(uniforms) else None
        argument = _compile_argument(context, arg, t)
        if argument is not None:
            args.append(argument)
    if info is not None and len(args) == len(node.args):
        args += _missing_arguments(context, info, len(args), node)
    return ShaderRef(stage, node.profile, node.entry, tuple(args), node.span)


def _compile_argument(context: _Passes, arg: Any, t: Type | None) -> CompileArgument | None:
    """A compile argument: a constant (folded, in the parameter's type), or a uniform
    parameter of the same type named by itself (FX Composer's `std_VS(gWorldXf)`), which the
    shader then reads when drawn."""
    text = value_text(arg)
    env = context.names.constants
    parameter = context.parameters.get(arg.ident) if isinstance(arg, ast.Name) else None
    if parameter is not None and arg.ident not in env:
        if t is not None and parameter.type != t:
            message = f"compile argument {text!r} is a '{parameter.type}'; the entry takes a '{t}'"
            context.sink.error(Code.TYPE_MISMATCH, message, arg.span)
            return None
        return CompileArgument(text, None, None, parameter.name)
    try:
        return compile_argument(arg, text, t, env)
    except NotConstant as exc:
        message = f"compile-time arguments must be constants or parameters ({exc})"
        context.sink.error(Code.UNSUPPORTED, message, arg.span)
        return None


def _missing_arguments(
    context: _Passes, info: Any, given: int, node: ast.CompileShader
) -> list[CompileArgument]:
    """Arguments for the `uniform` parameters `compile` leaves out: their defaults
    (`uniform float k = 0.5`); without one, 0, said in a warning (a sampler or a struct must
    be given)."""
    uniforms = [(p, s) for p, s in zip(info.decl.params, info.params, strict=True)
                if "uniform" in p.modifiers]  # fmt: skip
    env = context.names.constants
    values: list[CompileArgument] = []
    for param, symbol in uniforms[given:]:
        if param.default is not None:
            try:
                text = value_text(param.default)
                values.append(compile_argument(param.default, text, symbol.type, env))
                continue
            except NotConstant:
                pass
        if not is_numeric(symbol.type):  # a sampler, a struct: nothing to stand in for it
            message = f"uniform parameter {param.name!r} of {node.entry!r} needs a compile argument"
            context.sink.error(Code.UNSUPPORTED, message, node.span)
            return values
        message = (
            f"uniform parameter {param.name!r} of {node.entry!r} gets no compile argument; "
            "it reads 0"
        )
        context.sink.warn(Code.UNSUPPORTED, message, node.span)
        zero = shape_value(Value((0.0,), FLOAT), symbol.type)
        values.append(CompileArgument("0", zero, 0))
    return values
