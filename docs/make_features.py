"""Write docs/features.md, the feature matrix, from fxcompat's own tables.

Run from the repository root: `.venv/bin/python docs/make_features.py`. The output depends only
on the code, so it is the same on every run; `tests/test_docs.py` regenerates it in memory and
fails with a diff when docs/features.md is stale.

What comes from where:

- intrinsics: `typecheck.intrinsics.INTRINSICS` (overloads, stages, GLSL templates) and its
  `UNSUPPORTED` set; D3D10 texture methods: `typecheck.rules.TEXTURE_METHODS` with
  `glsl.lower`'s GLSL names and `glsl.program`'s pixel-only list;
- states: `effect.states` (every state and field with its value type); whether the GL runtime
  applies one is decided from `runtime.states`: `MODELLED` and the alpha-test set say which pass
  states it takes without a warning, and each of those is *applied* only if some value of it
  changes the `PassStates` that `resolve_pass_states` resolves. Sampler fields are applied when
  some value changes the `SamplerSettings` that `resolve_sampler` gives for a sampler compiled
  from source; D3D10 state-object fields when `d3d10_object_states` turns some value into a
  D3D9 state without a warning;
- HLSL types: declarations checked by the type checker, spelled by `glsl.lower.glsl_type`;
  statements: the `ast.Stmt` classes and which of them the GLSL generator and the reference
  renderer handle; keywords and operators: the terminals of `grammar/fx.lark`; preprocessor:
  its directive table and predefined macros.
"""

from __future__ import annotations

import re
import sys
import typing
from collections.abc import Callable, Iterable, Sequence
from importlib import resources
from pathlib import Path
from typing import Any

from fxcompat import ast
from fxcompat.diagnostics import Code, DiagnosticSink, FxError
from fxcompat.effect import build
from fxcompat.effect.build import _SHADER_STAGES
from fxcompat.effect.model import Color, Pass, RenderState, StateObject
from fxcompat.effect.states import (
    FILTER,
    OBJECT_FIELDS,
    RENDER_STATES,
    SAMPLER_FIELDS,
    StateSpec,
    ValueKind,
    ValueType,
    normalize,
)
from fxcompat.glsl.generator import GLSL330
from fxcompat.glsl.lower import _METHOD_GLSL, glsl_type
from fxcompat.glsl.program import _PIXEL_ONLY_METHODS
from fxcompat.parse import parse
from fxcompat.preprocess import _HANDLERS, PREDEFINED, preprocess
from fxcompat.reference.statements import StatementRunner
from fxcompat.runtime.states import (
    _IN_THE_SHADER,
    _OBJECT_KINDS,
    MODELLED,
    NO_EFFECT_WITH_SHADERS,
    d3d10_object_states,
    resolve_pass_states,
    resolve_sampler,
)
from fxcompat.source import SourceFile
from fxcompat.typecheck import check
from fxcompat.typecheck.intrinsics import INTRINSICS, UNSUPPORTED, Intrinsic
from fxcompat.typecheck.rules import KNOWN_ATTRIBUTES, TEXTURE_METHODS
from fxcompat.types import _KIND_NAMES, _SAMPLER_DIMS, _TEXTURE_DIMS, Sampler

OUTPUT = Path("docs/features.md")
WARNING = f"warning {Code.UNSUPPORTED.value}"
APPLIED = "applied"
SILENT = "not applied, no warning"
MOOT = "no effect with a vertex shader, as on D3D9 (fixed-function point scaling)"
REPORTED = f"not applied, {WARNING}"
_STAGE_WORDS = {"vs": "vertex", "ps": "pixel", "tx": "texture shader"}
# `mul` has no template: its GLSL depends on the operands (glsl.lower.lower_mul); `noise` has
# none since no vertex or pixel shader can call it.
_SPECIAL_GLSL = {
    "mul": "`b * a` (operands swapped); `dot(a, b)` for two vectors; `a * b` with a scalar",
    "noise": "none: only a texture shader (a texture's `function` annotation, which the "
    "preview rig evaluates with the reference evaluator) calls it",
}


def cell(text: object) -> str:
    """Table-cell text: pipes escaped."""
    return str(text).replace("|", "\\|")


def table(head: Sequence[str], rows: Iterable[Sequence[object]]) -> list[str]:
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    lines += ["| " + " | ".join(cell(c) for c in row) + " |" for row in rows]
    return [*lines, ""]


def code(text: str) -> str:
    return f"`{text}`"


# ---- intrinsics ------------------------------------------------------------------------------


def _template(template: str) -> str:
    """'mix({0}, {1}, {2})' -> 'mix(a, b, c)'."""
    return re.sub(r"\{(\d)\}", lambda m: "abcd"[int(m.group(1))], template)


def _stages(stages: Sequence[str]) -> str:
    return ", ".join(_STAGE_WORDS[s] for s in ("vs", "ps", "tx") if s in stages)


def intrinsic_status(entry: Intrinsic) -> str:
    if "tx" in entry.stages:
        return "texture shaders (reference evaluator)"
    templates = [o.glsl or entry.glsl for o in entry.overloads]
    return "adapted (fx_ helper)" if any("fx_" in t for t in templates) else "supported"


def _intrinsic_row(entry: Intrinsic) -> list[str]:
    signatures = "; ".join(f"({', '.join(o.params)}) → {o.returns}" for o in entry.overloads)
    stages = _stages(entry.stages)
    for number, overload in enumerate(entry.overloads, start=1):
        if overload.stages is not None and overload.stages != entry.stages:
            stages += f"; overload {number}: {_stages(overload.stages)}"
    templates = dict.fromkeys(_template(o.glsl or entry.glsl) for o in entry.overloads)
    glsl = "; ".join(code(t) for t in templates if t) or _SPECIAL_GLSL[entry.name]
    return [code(entry.name), str(len(entry.overloads)), signatures, stages, glsl]


def intrinsics_section() -> list[str]:
    entries = sorted(INTRINSICS.values(), key=lambda e: e.name.lower())
    counts: dict[str, int] = {}
    for entry in entries:
        counts[intrinsic_status(entry)] = counts.get(intrinsic_status(entry), 0) + 1
    total = len(entries) + len(UNSUPPORTED)
    lines = [
        "## Intrinsics",
        "",
        f"{total} intrinsics: {counts.get('supported', 0)} supported (a GLSL built-in, renamed "
        f"or written as an expression), {counts.get('adapted (fx_ helper)', 0)} adapted through "
        f"an `fx_` helper function that keeps HLSL's meaning, "
        f"{counts.get('texture shaders (reference evaluator)', 0)} for texture shaders only "
        f"(evaluated by the reference evaluator), {len(UNSUPPORTED)} unsupported.",
        "",
        "Patterns, as `typecheck/intrinsics.py` defines them: `T` any numeric shape with the "
        "arguments unified as HLSL unifies operands (promoted to float), `N` the same keeping "
        "int kinds (bools compute as ints, except in `any` and `all`), `V` a vector, `S` a "
        "float scalar, `B`/`SB` bool results; a type name is converted to exactly that type. "
        "`a`, `b`, `c`, `d` in the GLSL column are the arguments. Stages: where fxc allows "
        "the call; elsewhere it is error "
        f"{Code.WRONG_STAGE.value}, which names the explicit-lod form to use.",
        "",
    ]
    head = ["Intrinsic", "Overloads", "Signatures", "Stages", "GLSL 330", "Status"]
    rows = [[*_intrinsic_row(e), intrinsic_status(e)] for e in entries]
    unsupported = f"unsupported (error {Code.UNSUPPORTED.value})"
    rows += [[code(n), "", "", "", "", unsupported] for n in sorted(UNSUPPORTED)]
    lines += table(head, rows)
    lines += [
        "Intrinsics that are not in the table (the later shader models' `mad`, `rcp`, "
        "`asfloat`, `countbits`, ...) are not known at all: a call is error "
        f"{Code.UNDECLARED.value}, undeclared identifier.",
        "",
    ]
    return lines


def methods_section() -> list[str]:
    rows = []
    for name, params in TEXTURE_METHODS.items():
        stages = "pixel" if name in _PIXEL_ONLY_METHODS else "vertex, pixel"
        args = ", ".join(["S", *params])
        rows.append([code(f"T.{name}({args})"), code(_METHOD_GLSL[name]), stages])
    return [
        "### D3D10 texture methods",
        "",
        "On a `Texture1D/2D/3D/Cube` with a `SamplerState`; both must be effect parameters "
        "named directly. GLSL has only combined samplers, so each (texture, sampler) pair a "
        "stage reads becomes one sampler uniform `fx_T_S`.",
        "",
        *table(["Method", "GLSL 330", "Stages"], rows),
        "",
        "A `SamplerState` given to the D3D9 calls (`tex2D(S, uv)`, `tex2Dlod`, `texCUBE`, ...; "
        "fxc's DX9 targets and MonoGame accept it) reads the texture its block names with "
        "`Texture = <T>`, as MonoGame pairs them, through the same `fx_T_S`; without that "
        f"field the call is error {Code.UNSUPPORTED.value}, which says what to add.",
    ]


# ---- pass render states ----------------------------------------------------------------------


def _indices(spec: StateSpec) -> str:
    return "" if spec.indices is None else f"[{spec.indices[0]}-{spec.indices[-1]}]"


def _candidates(t: ValueType) -> list[tuple[str, Any]]:
    """(spelling, typed value as the effect model holds it) pairs to try on a state of type `t`."""
    kind = t.kind
    if kind is ValueKind.BOOL:
        return [("true", True), ("false", False)]
    if kind is ValueKind.ENUM:
        return [(name, name.lower()) for name, _ in t.names]
    if kind is ValueKind.FLAGS:
        return [("None", frozenset()), *((n, frozenset({n.lower()})) for n, _ in t.bits())]
    if kind is ValueKind.INT:
        return [(str(n), n) for n in (0, 1, 255, 0x7FFFFFFF)]
    if kind is ValueKind.FLOAT:
        return [(str(x), x) for x in (0.0, 0.5, 2.0)]
    if kind is ValueKind.COLOR:
        return [("0xFF336699", Color(0.4, 0.6, 0.2, 1.0))]
    return []


def _state(spec: StateSpec, value: Any, index: int | None = None) -> RenderState:
    return RenderState(spec.name, index, value, str(value), spec.type, ast.NO_SPAN)


def _outcome(t: ValueType, base: Any, results: Sequence[tuple[str, Any]]) -> str:
    """APPLIED or SILENT from what each tried value resolved to, naming the enum values that
    resolve alike (`One` = `BothSrcAlpha`: the second is read as the first)."""
    if all(result == base for _, result in results):
        return SILENT
    if t.kind is not ValueKind.ENUM or t.summary:
        return APPLIED
    alike: dict[Any, list[str]] = {}
    for spelling, result in results:
        alike.setdefault(result, []).append(spelling)
    same = [" = ".join(code(s) for s in group) for group in alike.values() if len(group) > 1]
    return f"{APPLIED}; alike: {'; '.join(same)}" if same else APPLIED


# Some states only show in combination: separate alpha blending, both stencil faces.
_PASS_CONTEXT = {
    "StencilEnable": True,
    "TwoSidedStencilMode": True,
    "CCW_StencilFunc": "never",
    "SeparateAlphaBlendEnable": True,
    "SrcBlendAlpha": "srcalpha",
}


def _resolved(extra: Sequence[RenderState]) -> Any:
    context = [_state(RENDER_STATES[normalize(k)], v) for k, v in _PASS_CONTEXT.items()]
    p = Pass("probe", None, None, (*context, *extra), {}, ast.NO_SPAN)
    return resolve_pass_states(p, DiagnosticSink())


def render_state_status(spec: StateSpec) -> str:
    key = spec.name.lower()
    if key in _IN_THE_SHADER:
        return "applied (emulated in the pixel shader)"
    if key in NO_EFFECT_WITH_SHADERS:
        return MOOT
    if key in _OBJECT_KINDS:
        return "applied (sets the D3D9 states its fields stand for, below)"
    if spec.type.kind is ValueKind.SHADER:
        if key in _SHADER_STAGES:
            return "translated: the pass's shader"
        return f"`NULL` only (a shader is error {Code.UNSUPPORTED.value})"
    if key not in MODELLED:
        return REPORTED
    tried = [(s, _resolved((_state(spec, v),))) for s, v in _candidates(spec.type)]
    return _outcome(spec.type, _resolved(()), tried)


def render_states_section() -> list[str]:
    groups: dict[str, list[StateSpec]] = {}
    for spec in RENDER_STATES.values():
        groups.setdefault(spec.group, []).append(spec)
    statuses = {spec.name: render_state_status(spec) for spec in RENDER_STATES.values()}
    applied = sum(s.startswith("applied") for s in statuses.values())
    translated = sum(s.startswith("translated") for s in statuses.values())
    reported = sum(s == REPORTED for s in statuses.values())
    silent = sum(s == SILENT for s in statuses.values())
    moot = sum(s == MOOT for s in statuses.values())
    taken = "is taken" if silent == 1 else "are taken"
    null_only = sum(s.startswith("`NULL`") for s in statuses.values())
    lines = [
        "## Pass states",
        "",
        f"Every state a pass can set ({len(RENDER_STATES)} names, `effect/states.py`): each is "
        "parsed and typed, and `fxcompat inspect` shows it. At draw time the GL runtime "
        f"(`runtime/states.py`) applies {applied} of them, and {translated} are the pass's "
        f"shaders; {reported} are reported by name "
        f'({WARNING}, "render state ... is not applied yet"; `render` prints it) and '
        f"otherwise ignored; {silent} {taken} without a warning and changes nothing; "
        f"{moot} (PointScaleEnable and PointScale_A/B/C) change nothing with a vertex shader, "
        "as on D3D9, whose distance scaling of point sizes is fixed-function; "
        f"{null_only} shader stages take only `NULL`. "
        "States return to XNA's defaults after each pass. A state bound to a parameter "
        f"(`AlphaRef = <Threshold>;`) is not applied either ({WARNING}). The value types are "
        "listed [below](#value-types).",
        "",
    ]
    for group, specs in groups.items():
        lines += [f"### {group[0].upper()}{group[1:]} states", ""]
        rows = [[code(s.name), _indices(s), s.type.name, statuses[s.name]] for s in specs]
        lines += table(["State", "Index", "Value type", "GL runtime"], rows)
    return lines


# ---- sampler_state fields --------------------------------------------------------------------

# Border addresses so BorderColor shows, an anisotropy so Anisotropic differs from Linear; the
# MaxAnisotropy probe itself also needs an anisotropic filter.
_SAMPLER_BASE = "AddressU = Border; AddressV = Border; AddressW = Border; MaxAnisotropy = 8;"
_ANISOTROPIC = "MinFilter = Anisotropic; MagFilter = Anisotropic;"


def _texts(t: ValueType) -> list[str]:
    """Source spellings to try on a sampler field of type `t`."""
    kind = t.kind
    if kind is ValueKind.BOOL:
        return ["true", "false"]
    if kind is ValueKind.ENUM:
        return [name for name, _ in t.names]
    if kind is ValueKind.INT:
        return ["0", "1", "3"]
    if kind is ValueKind.FLOAT:
        return ["-1.0", "0.5", "2.0"]
    if kind is ValueKind.COLOR:
        return ["0xFF336699"]
    return []


def compiled_sampler(fields: str) -> tuple[Any, Any]:
    """The model's sampler and the GL sampler settings of `sampler2D S = sampler_state {
    fields }`, compiled from source."""
    text = f"texture2D T;\nsampler2D S = sampler_state {{ Texture = <T>; {fields} }};\n"
    sink = DiagnosticSink()
    model = build(check(parse(preprocess(SourceFile("probe.fx", text)))), sink, name="probe")
    errors = [d for d in sink.errors if d.code is not Code.UNKNOWN_ENTRY]  # no technique: fine
    if errors:
        raise FxError(errors)
    return model.samplers["S"], resolve_sampler(model.samplers["S"])


def sampler_status(spec: StateSpec) -> str:
    if spec.type.kind is ValueKind.TEXTURE:
        return "applied (the texture parameter the sampler reads)"
    base = _SAMPLER_BASE + (f" {_ANISOTROPIC}" if spec.name == "MaxAnisotropy" else "")
    tried = [(v, compiled_sampler(f"{base} {spec.name} = {v};")[1]) for v in _texts(spec.type)]
    return _outcome(spec.type, compiled_sampler(base)[1], tried)


def _reduction_note() -> list[str]:
    name = FILTER.names[0][0]
    plain = compiled_sampler(f"Filter = {name};")[1]
    for prefix in ("COMPARISON_", "MINIMUM_", "MAXIMUM_"):
        state, settings = compiled_sampler(f"Filter = {prefix}{name};")
        if state.reduction is None or settings != plain:
            return []  # the runtime applies reductions now: no note
    return [
        "`Filter`'s `COMPARISON_`, `MINIMUM_` and `MAXIMUM_` prefixes set the sampler's "
        "`reduction` in the effect model; the GL runtime samples with the filters alone and "
        "does not apply the reduction (no warning), and the reference renderer refuses such "
        f"a sampler (error {Code.UNSUPPORTED.value}).",
        "",
    ]


def sampler_section() -> list[str]:
    rows = [[code(s.name), s.type.name, sampler_status(s)] for s in SAMPLER_FIELDS.values()]
    return [
        "## Sampler state blocks",
        "",
        "The fields of a `sampler_state { ... }` block or a D3D10 `SamplerState S { ... };` "
        "(`effect/states.py`), and whether the GL sampler object the runtime makes "
        "(`runtime/states.py`, `resolve_sampler`) follows them. Unset fields take XNA's "
        "`SamplerState` defaults. `MipLODBias` and `MipLodBias` are other spellings of "
        '`MipMapLodBias`. "Alike" lists values that give the same GL sampler. Set in a '
        "pass instead (`MinFilter[0] = Point;`), the sampler-stage states are "
        "[not applied](#sampler-states).",
        "",
        *table(["Field", "Value type", "GL runtime"], rows),
        *_reduction_note(),
    ]


# ---- D3D10 state objects ---------------------------------------------------------------------


def _object_status(kind: str, spec: StateSpec, index: int | None) -> str:
    default = d3d10_object_states(kind.lower(), None, DiagnosticSink())
    tried, warned = [], []
    for spelling, value in _candidates(spec.type):
        sink = DiagnosticSink()
        obj = StateObject("probe", kind, (_state(spec, value, index),), ast.NO_SPAN)
        values = d3d10_object_states(kind.lower(), obj, sink)
        if sink.warnings:
            warned.append(spelling)
        else:
            tried.append((spelling, tuple(sorted(values.items(), key=str))))
    base = tuple(sorted(default.items(), key=str))
    status = _outcome(spec.type, base, tried)
    if status == SILENT and warned:
        return REPORTED
    if warned:
        return f"{status}; {', '.join(code(w) for w in warned)}: {WARNING}"
    return status


def _index_runs(kind: str, spec: StateSpec) -> str:
    """'applied' or '[0]: applied; [1-7]: not applied, ...' for an indexed field."""
    if spec.indices is None:
        return _object_status(kind, spec, None)
    runs: list[tuple[int, int, str]] = []
    for index in spec.indices:
        status = _object_status(kind, spec, index)
        if runs and runs[-1][2] == status:
            runs[-1] = (runs[-1][0], index, status)
        else:
            runs.append((index, index, status))
    if len(runs) == 1:
        return runs[0][2]
    return "; ".join(f"[{a}]: {s}" if a == b else f"[{a}-{b}]: {s}" for a, b, s in runs)


def state_objects_section() -> list[str]:
    lines = [
        "## D3D10 state objects",
        "",
        "`BlendState`, `DepthStencilState` and `RasterizerState` blocks, set in a pass with "
        "`SetBlendState(B, factor, mask)`, `SetDepthStencilState(D, ref)`, "
        "`SetRasterizerState(R)`. Each field the runtime applies sets the D3D9 state it stands "
        "for; fields an object leaves out take D3D10's defaults.",
        "",
    ]
    for kind, fields in OBJECT_FIELDS.items():
        rows = [[code(s.name), _indices(s), s.type.name, _index_runs(kind, s)]
                for s in fields.values()]  # fmt: skip
        lines += [f"### {kind}", "", *table(["Field", "Index", "Value type", "GL runtime"], rows)]
    return lines


def value_types_section() -> list[str]:
    types: dict[str, ValueType] = {}
    specs = [*RENDER_STATES.values(), *SAMPLER_FIELDS.values()]
    specs += [s for fields in OBJECT_FIELDS.values() for s in fields.values()]
    for spec in specs:
        types.setdefault(spec.type.name, spec.type)
    rows = [[code(name), t.kind.value, t.allowed()] for name, t in types.items()]
    return [
        "## Value types",
        "",
        "What each state's right-hand side may be (names and values are case-insensitive, "
        "underscores ignored, so D3D10 spellings find the D3D9 values they equal).",
        "",
        *table(["Type", "Kind", "Accepts"], rows),
    ]


# ---- HLSL constructs -------------------------------------------------------------------------


def check_declarations(text: str) -> str | None:
    """None when `text` type-checks, else the first error's message."""
    try:
        check(parse(preprocess(SourceFile("probe.fx", text))))
    except FxError as exc:
        first = exc.diagnostics[0]
        return f"error {first.code.value}: {first.message}"
    return None


def _glsl_of(keyword: str) -> str:
    """The GLSL type of a global declared as `keyword`, or the checker's error."""
    error = check_declarations(f"{keyword} g;\n")
    if error is not None:
        return error
    found = check(parse(preprocess(SourceFile("probe.fx", f"{keyword} g;\n")))).globals["g"]
    return glsl_type(found.type)


def _numeric_row(kind: str) -> list[str]:
    vectors = ", ".join(f"`{kind}{n}` {code(_glsl_of(f'{kind}{n}'))}" for n in range(1, 5))
    good: list[tuple[int, int, str]] = []
    bad: list[tuple[int, int, str]] = []
    for rows in range(1, 5):
        for cols in range(1, 5):
            result = _glsl_of(f"{kind}{rows}x{cols}")
            (bad if result.startswith("error") else good).append((rows, cols, result))
    matrices = ", ".join(f"`{kind}{r}x{c}` {code(g)}" for r, c, g in good if r in (2, 4))
    shapes = sorted({f"{r}x{c}" for r, c, _ in bad})
    refused = f"; {', '.join(shapes)}: {bad[0][2]}" if bad else ""
    return [code(kind), code(_glsl_of(kind)), vectors, f"{matrices}, ...{refused}"]


def types_section() -> list[str]:
    rows = [_numeric_row(kind) for kind in _KIND_NAMES]
    samplers = [[code(k), code(glsl_type(Sampler(d)))] for k, d in _SAMPLER_DIMS.items()]
    textures = ", ".join(code(k) for k in _TEXTURE_DIMS)
    probes = {
        "`vector<int, 3> v;`": "vector<int, 3> v;\n",
        "`matrix<float, 4, 3> m;`": "matrix<float, 4, 3> m;\n",
        "`struct S { float4 c : COLOR0; }; S s;`": "struct S { float4 c : COLOR0; };\nS s;\n",
        "`typedef float3 RGB; RGB c;`": "typedef float3 RGB;\nRGB c;\n",
        "`float4 a[8];`": "float4 a[8];\n",
        "`float4 a[2][2];`": "float4 a[2][2];\n",
        "`static const int N = 3; float a[N];`": "static const int N = 3;\nfloat a[N];\n",
        "`int n = 3; float a[n * 2];`": "int n = 3;\nfloat a[n * 2];\n",
        "`cbuffer C { float4 k; };`": "cbuffer C { float4 k; };\n",
        '`string Name = "x";`': 'string Name = "x";\n',
        '`string Model : ModelData = "a" "b.x";`': 'string Model : ModelData = "a" "b.x";\n',
        "`Texture T; TEXTURE2D U; String s;`": "Texture T;\nTEXTURE2D U;\nString s;\n",
        "`Sampler S;`": "Sampler S;\n",
        "`float k < int w = 1, h = 2; > = 1;`": "float k < int w = 1, h = 2; > = 1;\n",
    }
    checked = [[shown, check_declarations(text) or "accepted"] for shown, text in probes.items()]
    return [
        "## HLSL types",
        "",
        "Each declaration below was type-checked when this page was generated, and the GLSL "
        "type is what the translator writes (`glsl/lower.py`). GLSL 330 has no half or double "
        "precision and only float matrices, so those become `float` types; every integer and "
        "bool matrix is a float matrix in GLSL.",
        "",
        *table(["Scalar", "GLSL", "Vectors", "Matrices"], rows),
        *table(["Declaration", "Result"], checked),
        "Samplers (the GLSL sampler type the translator declares; an untyped `sampler` takes "
        "the dimension its `tex*` calls read):",
        "",
        *table(["HLSL", "GLSL 330"], samplers),
        f"Textures ({textures}) have no GLSL declaration: each sampler uniform is bound to the "
        "texture its `Texture = <Name>` field names, as XNA pairs them. A 1D texture is a 2D "
        "texture one texel high.",
        "",
    ]


_STATEMENT_SYNTAX = {
    "Block": "`{ ... }`",
    "DeclStmt": "local declarations (`float3 n = ...;`, `static`, `const`)",
    "ExprStmt": "expression statements",
    "EmptyStmt": "`;`",
    "Return": "`return [expr];`",
    "If": "`if (...) ... else ...`",
    "For": "`for (init; cond; step)`",
    "While": "`while (...)`",
    "DoWhile": "`do ... while (...);`",
    "Switch": "`switch (...) { case ...: default: }` (falls through as in C)",
    "Break": "`break;`",
    "Continue": "`continue;`",
    "Discard": "`discard;`",
}


def _yes(flag: bool) -> str:
    return "yes" if flag else "no"


def statements_section() -> list[str]:
    rows = []
    for cls in typing.get_args(ast.Stmt):
        name = cls.__name__
        rows.append([
            _STATEMENT_SYNTAX.get(name, name),
            _yes(hasattr(GLSL330, f"stmt_{name}")),
            _yes(hasattr(StatementRunner, f"run_{name}")),
        ])  # fmt: skip
    return [
        "## Statements",
        "",
        "The statement kinds of the syntax tree (`ast.Stmt`), whether the GLSL 330 generator "
        "prints each, and whether the reference renderer runs it.",
        "",
        *table(["Statement", "GLSL 330", "Reference renderer"], rows),
        "Attributes before a statement or a function (`[unroll(4)]`, `[branch]`, any "
        "`[name(args)]`) are parsed and kept in the tree. They steer fxc's own code "
        "generation, which GLSL leaves to the driver, so none is written out. The ones fxc "
        "knows are taken silently; any other is fxc's warning "
        f"{Code.UNKNOWN_ATTRIBUTE.value} and ignored too (Xbox 360's `[isolate]`, "
        "`[maxtempreg(n)]`):",
        "",
        *table(["Marks", "Known attributes"], _attribute_rows()),
    ]


def _attribute_rows() -> list[list[str]]:
    by_words: dict[frozenset[str], list[str]] = {}
    for node, known in KNOWN_ATTRIBUTES.items():
        if known:
            by_words.setdefault(known, []).append(_ATTRIBUTE_HOLDERS[node.__name__])
    return [[", ".join(holders), _words(sorted(known))] for known, holders in by_words.items()]


_ATTRIBUTE_HOLDERS = {
    "If": "`if`",
    "For": "`for`",
    "While": "`while`",
    "DoWhile": "`do`",
    "Switch": "`switch`",
    "Block": "`{ ... }`",
    "FunctionDecl": "functions",
}


ANY_CASE = " (any case)"


def _grammar_words(terminal: str) -> list[str]:
    """The alternatives of a `NAME.3: /(a|b|c)(?!...)/` terminal of grammar/fx.lark; one
    written `(?i:a)` is read in any letter case and comes back as `a (any case)`."""
    text = (resources.files("fxcompat.grammar") / "fx.lark").read_text(encoding="utf-8")
    match = re.search(rf"^{terminal}(?:\.\d+)?:\s*/\(((?:\(\?i:\w+\)|[^()])*)\)", text, re.M)
    if match is None:
        raise KeyError(terminal)
    return [re.sub(r"^\(\?i:(\w+)\)$", rf"\1{ANY_CASE}", w) for w in match.group(1).split("|")]


def _grammar_tokens(terminal: str) -> list[str]:
    """The string alternatives of `NAME: "a" | "b"` (possibly over several lines)."""
    text = (resources.files("fxcompat.grammar") / "fx.lark").read_text(encoding="utf-8")
    match = re.search(rf"^{terminal}(?:\.\d+)?:(.*?)(?=^\S|\Z)", text, re.MULTILINE | re.DOTALL)
    if match is None:
        raise KeyError(terminal)
    body = re.sub(r"//[^\n]*", "", match.group(1))
    return re.findall(r'"([^"]+)"', body)


def _words(words: Iterable[str]) -> str:
    return ", ".join(code(w.removesuffix(ANY_CASE)) + w[len(w.removesuffix(ANY_CASE)) :]
                     for w in words)  # fmt: skip


def syntax_section() -> list[str]:
    operators = dict.fromkeys(
        _grammar_tokens("BINARY_OP") + _grammar_tokens("ADD_OP") + _grammar_tokens("PREFIX_OP")
    )
    rows = [
        ["storage classes", _words(_grammar_words("STORAGE_CLASS"))],
        ["type modifiers", _words(_grammar_words("TYPE_MODIFIER"))],
        ["parameter modifiers", _words(_grammar_words("PARAM_MODIFIER")) + ", and the type "
         "modifiers (`in const float k`: the body only reads k)"],
        ["interpolation modifiers", _words(_grammar_words("INTERP_MODIFIER"))],
        ["techniques", _words(_grammar_words("TECHNIQUE"))],
        ["constant buffers", _words(_grammar_words("CBUFFER"))],
        ["binary and unary operators", _words(operators)],
        ["assignment", _words(["=", *_grammar_tokens("ASSIGN_OP")])],
        ["increment", _words(_grammar_tokens("INC_OP")) + " (prefix and postfix)"],
        ["other expressions", "`?:`, `,`, casts `(float3)x` and `(S)0`, component-wise casts "
         "`(float[4])v`, `(S)v`, `(float4)a`, constructors, "
         "swizzles `.xyzw`/`.rgba`, matrix members `._m00`/`._11`, indexing, calls"],
    ]  # fmt: skip
    return [
        "## Keywords and operators",
        "",
        "As the grammar (`grammar/fx.lark`) accepts them. Accepted is not always meaningful on "
        "GLSL: a modifier with no GLSL counterpart is read and has no effect.",
        "",
        *table(["Construct", "Accepted"], rows),
    ]


def preprocessor_section() -> list[str]:
    directives = _words(f"#{name}" for name in _HANDLERS)
    macros = _words(f"{name}={value}" for name, value in PREDEFINED.items())
    (unknown_call,) = preprocess(SourceFile("probe.fx", "#if FOO(1)\n#endif\n")).warnings
    return [
        "## Preprocessor",
        "",
        f"Directives: {directives}. Predefined macros: {macros}, plus `__LINE__` and "
        "`__FILE__`; `-D` and the API's `defines` override them. Any other directive is "
        f"error {Code.PREPROCESSOR.value}. `#if FOO(1)` with no macro `FOO` is "
        f"{unknown_call.severity.value} {unknown_call.code.value}: {unknown_call.message}.",
        "",
        "`#include` takes names as Windows projects write them: `..\\Common\\Lighting.fxh` "
        "climbs into a sibling folder, backslashes are separators, and a name in another case "
        f"finds the file (warning {Code.INCLUDE_CASE.value}); only files inside the include "
        "root and the `-I` folders are read ([includes](cli.md#includes-and-the-include-root)).",
        "",
    ]


def d3d10_section() -> list[str]:
    capitalised = [k for k in (*_TEXTURE_DIMS, *_SAMPLER_DIMS) if k[0].isupper()]
    return [
        "## D3D10 syntax",
        "",
        f"- Types: {_words(capitalised)}, with the [methods above](#d3d10-texture-methods).",
        f"- Techniques: {_words(t for t in _grammar_words('TECHNIQUE') if t[-1].isdigit())}; "
        "in their passes `SetVertexShader(CompileShader(vs_4_0, VS()))` and "
        "`SetPixelShader(...)` are the D3D9 `VertexShader = compile ...` states; other shader "
        "stages take `NULL` only.",
        "- State objects and their `Set...State(...)` calls: [above](#d3d10-state-objects).",
        f"- `Filter` takes {len(FILTER.names)} names: {FILTER.allowed()}.",
        f"- {_words(_grammar_words('CBUFFER'))}: their members are ordinary effect parameters.",
        "- `switch` on an integer, `SV_Position`, `SV_Target0-7` and `SV_Depth` semantics.",
        "",
    ]


# ---- the page --------------------------------------------------------------------------------

SECTIONS: tuple[Callable[[], list[str]], ...] = (
    intrinsics_section,
    methods_section,
    types_section,
    statements_section,
    syntax_section,
    preprocessor_section,
    d3d10_section,
    render_states_section,
    sampler_section,
    state_objects_section,
    value_types_section,
)


def render() -> str:
    """The whole of docs/features.md."""
    lines = [
        "# Feature matrix",
        "",
        "<!-- Generated by docs/make_features.py from fxcompat's own tables; do not edit. "
        "Run `.venv/bin/python docs/make_features.py` from the repository root after changing "
        "them (tests/test_docs.py fails while this file is stale). -->",
        "",
        "What fxcompat reads, what it translates, and what its GL runtime applies, taken from "
        "the code's own tables rather than written by hand. [HLSL → GLSL](hlsl-to-glsl.md) "
        "says why each adaptation is made; [porting](porting.md) says what to do about what "
        "is missing.",
        "",
    ]
    for section in SECTIONS:
        lines += section()
    return "\n".join(lines).rstrip("\n") + "\n"


def main() -> int:
    OUTPUT.write_text(render(), encoding="utf-8")
    print(OUTPUT)
    return 0


if __name__ == "__main__":
    sys.exit(main())
