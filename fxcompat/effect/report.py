"""An effect model as plain data and as text: what `fxcompat inspect` prints.

`describe(model, uses)` gives JSON-ready data (dicts in a fixed key order, lists, numbers,
strings); `render_text(model, uses)` the same content for people. `uses` says which parameters
and samplers each pass reads. That comes from the pass's translation, which `effect/` does not
import (the pipeline points the other way), so the caller passes it in as `PassUse`s keyed by
(technique, pass).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from fxcompat.constvalue import BOOL, INT, Value, int64_cast
from fxcompat.effect.model import (
    Annotation,
    Color,
    CompileArgument,
    DefaultValue,
    EffectModel,
    Parameter,
    Pass,
    PassVariant,
    Reference,
    RenderState,
    SamplerState,
    ShaderChoice,
    ShaderRef,
    StateValue,
)
from fxcompat.effect.preshader import STAGE_STATES
from fxcompat.effect.states import TEXFILTER, ValueKind, ValueType
from fxcompat.effect.values import value_text
from fxcompat.records import record
from fxcompat.types import Array, Kind, Struct, Type, kind_of


@record(frozen=True, slots=True)
class PassUse:
    # What one pass's shaders read: parameter names (uniforms), and (sampler, texture) pairs;
    # variant: the label of the variant it is for; variants: for a pass with shader choices,
    # the use of each variant (the pass's own fields then hold what any of them reads).
    parameters: tuple[str, ...]
    samplers: tuple[tuple[str, str | None], ...]
    variant: str | None = None
    variants: tuple[PassUse, ...] = ()


Uses = Mapping[tuple[str, str], PassUse]


def merge_uses(uses: list[PassUse]) -> PassUse:
    """One pass's use from its translations: itself, or the union over its variants."""
    if len(uses) == 1 and uses[0].variant is None:
        return uses[0]
    parameters = tuple(dict.fromkeys(n for u in uses for n in u.parameters))
    samplers = tuple(dict.fromkeys(s for u in uses for s in u.samplers))
    return PassUse(parameters, samplers, None, tuple(uses))


# ---- plain data ----------------------------------------------------------------------------


def describe(model: EffectModel, uses: Uses | None = None) -> dict[str, Any]:
    """The model as JSON-ready data; `uses` adds each pass's `uses` entry."""
    values = [p for p in model.parameters.values() if not (p.is_texture or p.is_sampler)]
    return {
        "effect": model.name,
        "parameters": [_parameter(p) for p in values],
        "statics": [_parameter(p) for p in model.statics.values()],
        "textures": [_texture(model, p) for p in model.textures.values()],
        "samplers": [_sampler(model, s) for s in model.samplers.values()],
        "state_objects": [
            {"name": o.name, "kind": o.kind, "fields": [_state(f) for f in o.fields]}
            for o in model.state_objects.values()
        ],
        "techniques": [
            {
                "name": t.name,
                "annotations": _annotations(t.annotations),
                "passes": [_pass(p, (uses or {}).get((t.name, p.name))) for p in t.passes],
            }
            for t in model.techniques
        ],
    }


def _parameter(p: Parameter) -> dict[str, Any]:
    return {
        "name": p.name,
        "type": str(p.type),
        "storage": list(p.storage),
        "modifiers": list(p.modifiers),
        "semantic": p.semantic,
        "registers": list(p.registers),
        "default": None if p.default is None else _default_data(p.default, p.type),
        "annotations": _annotations(p.annotations),
    }


def _texture(model: EffectModel, p: Parameter) -> dict[str, Any]:
    readers = [s.name for s in model.samplers.values() if s.texture == p.name]
    return {
        "name": p.name,
        "type": str(p.type),
        "semantic": p.semantic,
        "annotations": _annotations(p.annotations),
        "read_by": readers,
    }


def _sampler(model: EffectModel, s: SamplerState) -> dict[str, Any]:
    declared = model.parameters.get(s.name) or model.statics.get(s.name)
    return {
        "name": s.name,
        "type": str(declared.type) if declared else "sampler",
        "registers": list(declared.registers) if declared else [],
        "texture": s.texture,
        "states": {name: _value_data(value) for name, value in s.states.items()},
        "reduction": s.reduction,
        "fields": [_state(f) for f in s.fields],
        "annotations": _annotations(declared.annotations) if declared else [],
    }


def _pass(p: Pass, use: PassUse | None) -> dict[str, Any]:
    by_label = {u.variant: u for u in use.variants} if use is not None else {}
    return {
        "name": p.name,
        "annotations": _annotations(p.annotations),
        "vertex_shader": _shader(p.vertex),
        "pixel_shader": _shader(p.pixel),
        "shader_choices": [_choice(c) for c in p.choices],
        "variants": [_variant(v, by_label.get(v.label)) for v in p.variants],
        "render_states": [_state(s) for s in p.states],
        "uses": _use(use),
    }


def _use(use: PassUse | None) -> dict[str, Any] | None:
    if use is None:
        return None
    return {
        "parameters": list(use.parameters),
        "samplers": [{"sampler": s, "texture": t} for s, t in use.samplers],
    }


def _choice(c: ShaderChoice) -> dict[str, Any]:
    return {
        "state": STAGE_STATES[c.stage],
        "text": c.text,
        "array": c.array,
        "index": value_text(c.selector),
        "parameters": list(c.parameters),
        "shaders": [_shader(s) for s in c.shaders],
    }


def _variant(v: PassVariant, use: PassUse | None) -> dict[str, Any]:
    return {
        "label": v.label,
        "vertex_shader": _shader(v.vertex),
        "pixel_shader": _shader(v.pixel),
        "selected_by": [dict(assignment) for assignment in v.selected_by],
        "uses": _use(use),
    }


def _shader(shader: ShaderRef | None) -> dict[str, Any] | None:
    if shader is None:
        return None
    args = [_argument(a) for a in shader.args]
    return {"profile": shader.profile, "entry": shader.entry, "args": args}


def _argument(a: CompileArgument) -> Any:
    """A compile argument as written: a literal's value in its own kind (`2`, `true`,
    `[1.0, 0.5]`), a named constant as its name and value, a parameter as its name."""
    if a.parameter is not None:
        return {"parameter": a.parameter}
    if a.constant is not None:
        return {"name": a.constant, "value": _plain(a.written)}
    return _plain(a.written)


def _state(s: RenderState) -> dict[str, Any]:
    return {
        "name": s.name,
        "written_name": s.written_name or s.name,
        "index": s.index,
        "type": s.type.name if s.type else None,
        "value": _value_data(s.value, s.type),
        "text": s.text,
    }


def _annotations(annotations: Mapping[str, Annotation]) -> list[dict[str, Any]]:
    return [
        {"name": a.name, "type": str(a.type), "value": _plain(a.value)}
        for a in annotations.values()
    ]


def _number_data(v: Any) -> Any:
    # JSON has no inf or nan; they are written as the strings Python reads back with float().
    if isinstance(v, float) and not math.isfinite(v):
        return str(v)
    return v


def _plain(value: Any) -> Any:
    if isinstance(value, tuple | list):
        return [_plain(v) for v in value]
    return _number_data(value)


def _default_data(value: DefaultValue, t: Type) -> Any:
    """A default as plain data in its declared kinds (bools and ints, not float64)."""
    if isinstance(value, dict) and isinstance(t, Struct):
        return {f.name: _default_data(value[f.name], f.type) for f in t.fields}
    if isinstance(value, tuple) and isinstance(t, Array):
        return [_default_data(v, t.element) for v in value]
    if isinstance(value, Value):
        kind = kind_of(t)
        if kind is Kind.BOOL:
            return Value([x != 0 for x in value.items], BOOL, value.shape).tolist()
        if kind in (Kind.INT, Kind.UINT):  # the floats a default holds, cast as numpy casts
            return Value([int64_cast(x) for x in value.items], INT, value.shape).tolist()
        return _plain(value.tolist())
    return value


def _value_data(value: StateValue, t: ValueType | None = None) -> Any:
    if isinstance(value, Reference):
        element = {} if value.index is None else {"index": value.index}
        return {"ref": value.name, "kind": value.kind, **element}
    if isinstance(value, frozenset):
        return _ordered_flags(value, t)
    return _plain(value)


def _ordered_flags(flags: frozenset[str], t: ValueType | None) -> list[str]:
    order = [n.lower() for n, _ in t.bits()] if t else []
    return sorted(flags, key=lambda f: (order.index(f) if f in order else len(order), f))


# ---- text ----------------------------------------------------------------------------------


def render_text(model: EffectModel, uses: Uses | None = None, source: str = "") -> str:
    """The model for people: parameters, textures, samplers, techniques, passes, states."""
    lines = [f"effect {model.name}" + (f" ({source})" if source else "")]
    values = [p for p in model.parameters.values() if not (p.is_texture or p.is_sampler)]
    _section(lines, "parameters", [_parameter_lines(p) for p in values])
    _section(lines, "static globals", [_parameter_lines(p) for p in model.statics.values()])
    _section(lines, "textures", [_texture_lines(model, p) for p in model.textures.values()])
    _section(lines, "samplers", [_sampler_lines(model, s) for s in model.samplers.values()])
    objects = [
        [f"  {o.kind} {o.name}", *(_state_line(f, "    ") for f in o.fields)]
        for o in model.state_objects.values()
    ]
    _section(lines, "state objects", objects)
    lines.append(f"techniques ({len(model.techniques)})")
    for t in model.techniques:
        lines.append(f"  technique {t.name}")
        lines += _annotation_lines(t.annotations, "    ")
        for p in t.passes:
            lines += _pass_lines(p, (uses or {}).get((t.name, p.name)))
    return "\n".join(lines) + "\n"


def _section(lines: list[str], title: str, entries: list[list[str]]) -> None:
    if not entries and title in ("static globals", "state objects"):
        return  # sections most effects do not have
    lines.append(f"{title} ({len(entries)})")
    for entry in entries:
        lines += entry


def _parameter_lines(p: Parameter) -> list[str]:
    head = f"  {p.type} {p.name}"
    if p.semantic:
        head += f" : {p.semantic}"
    if p.default is not None:
        head += f" = {_plain_text(_default_data(p.default, p.type))}"
    extras = [s for s in p.storage if s != "uniform"] + list(p.modifiers) + list(p.registers)
    if extras:
        head += f"  [{', '.join(extras)}]"
    return [head, *_annotation_lines(p.annotations, "    ")]


def _texture_lines(model: EffectModel, p: Parameter) -> list[str]:
    readers = [s.name for s in model.samplers.values() if s.texture == p.name]
    head = f"  {p.type} {p.name}" + (f" : {p.semantic}" if p.semantic else "")
    if readers:
        head += f"  (read by {', '.join(readers)})"
    return [head, *_annotation_lines(p.annotations, "    ")]


def _sampler_lines(model: EffectModel, s: SamplerState) -> list[str]:
    declared = model.parameters.get(s.name) or model.statics.get(s.name)
    head = f"  {declared.type if declared else 'sampler'} {s.name}"
    if declared and declared.registers:
        head += " : " + " : ".join(declared.registers)
    head += f" -> texture {s.texture}" if s.texture else " (no texture named)"
    if s.reduction:
        head += f"  ({s.reduction} filter)"
    lines = [head, *_annotation_lines(declared.annotations if declared else {}, "    ")]
    lines += [_state_line(f, "    ") for f in s.fields if f.name != "Texture"]
    derived = [n for n in ("MinFilter", "MagFilter", "MipFilter") if "Filter" in s.states]
    if derived:
        filters = ", ".join(f"{n} = {state_text(s.states[n], TEXFILTER)}" for n in derived)
        lines.append(f"    (Filter sets {filters})")
    return lines


def _pass_lines(p: Pass, use: PassUse | None) -> list[str]:
    lines = [f"    pass {p.name}", *_annotation_lines(p.annotations, "      ")]
    chosen = {c.stage: c for c in p.choices}
    stages = (("vs", "vertex shader", p.vertex), ("ps", "pixel shader", p.pixel))
    for stage, label, shader in stages:
        choice = chosen.get(stage)
        if choice is None:
            lines.append(f"      {label}: {_shader_text(shader)}")
            continue
        lines.append(f"      {label}: ({choice.text}), picked when drawn from {choice.array}:")
        lines += [f"        [{i}] {_shader_text(s)}" for i, s in enumerate(choice.shaders)]
    if p.variants:
        lines += _variant_lines(p, use)
    lines.append(f"      render states ({len(p.states)})")
    lines += [_state_line(s, "        ") for s in p.states]
    if use is not None:
        lines += _use_lines(use, "      ")
    return lines


def _variant_lines(p: Pass, use: PassUse | None) -> list[str]:
    by_label = {u.variant: u for u in use.variants} if use is not None else {}
    read = dict.fromkeys(n for c in p.choices for n in c.parameters)
    scalars = {name for v in p.variants for a in v.selected_by for name, _ in a}
    picked = ", ".join(n for n in read if n in scalars) or ", ".join(read)
    tables = ", ".join(n for n in read if n not in scalars)
    reading = f" (reading {tables})" if tables and scalars else ""
    lines = [f"      variants ({len(p.variants)}), picked by {picked}{reading}:"]
    for index, v in enumerate(p.variants):
        picks = "; ".join(
            ", ".join(f"{name} = {_annotation_text(value)}" for name, value in assignment)
            for assignment in v.selected_by
        )
        notes = [n for n in (picks, "the defaults" if index == 0 else "") if n]
        shaders = f"{_shader_text(v.vertex)} + {_shader_text(v.pixel)}"
        lines.append(f"        {v.label}: {shaders}  ({'; '.join(notes)})")
        if v.label in by_label:
            lines += _use_lines(by_label[v.label], "          ")
    return lines


def _use_lines(use: PassUse, pad: str) -> list[str]:
    samplers = [f"{s} (texture {t})" if t else s for s, t in use.samplers]
    return [
        f"{pad}uses parameters: {', '.join(use.parameters) or '(none)'}",
        f"{pad}uses samplers: {', '.join(samplers) or '(none)'}",
    ]


def _shader_text(shader: ShaderRef | None) -> str:
    """`ps_2_0 Tone(256, true, Kernel)`: the arguments as written."""
    if shader is None:
        return "NULL"
    return f"{shader.profile} {shader.entry}({', '.join(a.text for a in shader.args)})"


def _annotation_lines(annotations: Mapping[str, Annotation], pad: str) -> list[str]:
    return [f"{pad}<{a.type} {a.name} = {_annotation_text(a.value)}>" for a in annotations.values()]


def _annotation_text(value: Any) -> str:
    if isinstance(value, str):
        return '"' + value.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, tuple):
        return "{" + ", ".join(_annotation_text(v) for v in value) + "}"
    return _number_text(value)


def _state_line(s: RenderState, pad: str) -> str:
    index = f"[{s.index}]" if s.index is not None else ""
    shown = state_text(s.value, s.type)
    line = f"{pad}{s.name}{index} = {shown}"
    kind = s.type.name if s.type else "unknown state"
    renamed = bool(s.written_name) and s.written_name.lower() != s.name.lower()
    if renamed:  # another spelling of the state: D3D10's MipLODBias for MipMapLodBias
        return f"{line}  ({kind}; written {s.written_name}{index} = {s.text})"
    if _bare(s.text) != _bare(shown):
        return f"{line}  ({kind}; written {s.text})"
    return f"{line}  ({kind})"


def _bare(text: str) -> str:
    # Spelling aside, `(S)`, `<S>` and `s` say the same thing.
    return "".join(c for c in text.lower() if c not in " <>()")


def state_text(value: StateValue, t: ValueType | None = None) -> str:
    """A typed state value in D3D spelling: `InvSrcAlpha`, `Red | Green`, `<ColorMap>`."""
    if value is None:
        return "NULL"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, Reference):
        return str(value)
    if isinstance(value, frozenset):
        names = [_spelling(f, t) for f in _ordered_flags(value, t)]
        return " | ".join(names) if names else "0"
    if isinstance(value, str):
        return _spelling(value, t) if t and t.kind is ValueKind.ENUM else value
    if isinstance(value, Color):
        return "float4(" + ", ".join(_number_text(c) for c in value) + ")"
    if isinstance(value, tuple):
        return "{" + ", ".join(_number_text(v) for v in value) + "}"
    return _number_text(value)


def _spelling(name: str, t: ValueType | None) -> str:
    entry = t.lookup(name) if t else None
    return entry[0] if entry else name


def _number_text(v: float) -> str:
    if isinstance(v, float) and v.is_integer() and abs(v) < 1e16:
        return str(int(v))
    return repr(v) if isinstance(v, float) else str(v)


def _plain_text(value: Any) -> str:
    """Plain data (from `_default_data`) as HLSL-like text: `{1, 0.5}`, `{Dir: {0, 1, 0}}`."""
    if isinstance(value, str | bool):
        return _annotation_text(value)
    if isinstance(value, dict):
        return "{" + ", ".join(f"{k}: {_plain_text(v)}" for k, v in value.items()) + "}"
    if isinstance(value, list):
        return "{" + ", ".join(_plain_text(v) for v in value) + "}"
    return _number_text(value)
