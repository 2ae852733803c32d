"""Pass render states and sampler states, D3D9 names to GL.

Render states: cull mode, depth test/write/function and bias, blending (separate alpha, blend
factor colour, every blend op), colour write masks per render target, fill mode, scissor test,
stencil (two-sided too), with XNA's defaults where a pass says nothing (cull counter-clockwise
faces, depth on with LessEqual, blending off, all channels written). Alpha test is emulated in
the pixel shader (`glsl.interface.alpha_test_condition`); the point states are read by
`glsl.points` and applied when a point list is drawn (`runtime.points`). A state fxcompat does
not model is reported by name rather than ignored silently. `apply_pass_states` sets a pass's
state and `restore_default_states` puts the device back afterwards; GL calls moderngl lacks go
through `runtime.gl`. Sampler states: filters, address modes, lod bias and clamps, anisotropy.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from fxcompat.diagnostics import Code, DiagnosticSink, FxError
from fxcompat.effect.model import Color, Pass, Reference, SamplerState, StateObject
from fxcompat.glsl.interface import D3D_COMPARE_OPERATORS
from fxcompat.glsl.points import PointStates, point_states
from fxcompat.records import record

GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL = 0x0200, 0x0201, 0x0202, 0x0203
GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS = 0x0204, 0x0205, 0x0206, 0x0207
GL_NEAREST, GL_LINEAR = 0x2600, 0x2601
GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST = 0x2700, 0x2701
GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR = 0x2702, 0x2703
GL_REPEAT, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER = 0x2901, 0x812F, 0x812D
GL_MIRRORED_REPEAT, GL_MIRROR_CLAMP_TO_EDGE = 0x8370, 0x8743

# moderngl spells depth functions as comparison operators, with "0" and "1" for never/always.
_DEPTH_FUNCS = {
    name: op or ("0" if name == "never" else "1") for name, op in D3D_COMPARE_OPERATORS.items()
}
_BLEND_FACTORS = {
    "zero": 0,
    "one": 1,
    "srccolor": 0x0300,
    "invsrccolor": 0x0301,
    "srcalpha": 0x0302,
    "invsrcalpha": 0x0303,
    "destalpha": 0x0304,
    "invdestalpha": 0x0305,
    "destcolor": 0x0306,
    "invdestcolor": 0x0307,
    "srcalphasat": 0x0308,
}
_BLEND_OPS = {
    "add": 0x8006,
    "subtract": 0x800A,
    "revsubtract": 0x800B,
    "min": 0x8007,
    "max": 0x8008,
}
_BLEND_FACTORS.update(blendfactor=0x8001, invblendfactor=0x8002)  # constant colour factors
_STENCIL_OPS = {
    "keep": 0x1E00,
    "zero": 0,
    "replace": 0x1E01,
    "incrsat": 0x1E02,
    "decrsat": 0x1E03,
    "invert": 0x150A,
    "incr": 0x8507,  # D3D's Incr and Decr wrap around
    "decr": 0x8508,
}
_COMPARE = {
    "never": GL_NEVER,
    "less": GL_LESS,
    "equal": GL_EQUAL,
    "lessequal": GL_LEQUAL,
    "greater": GL_GREATER,
    "notequal": GL_NOTEQUAL,
    "greaterequal": GL_GEQUAL,
    "always": GL_ALWAYS,
}
_COLOR_CHANNELS = ("red", "green", "blue", "alpha")
# D3D9's DepthBias is in depth units; GL's polygon offset counts units of the depth buffer's
# resolution, 2^-24 for the 24-bit depth buffer of every RenderTarget.
_DEPTH_UNITS = float(1 << 24)
# Applied in the pixel shader (glsl.interface.alpha_test_condition), so nothing to set here.
_IN_THE_SHADER = {"alphatestenable", "alphafunc", "alpharef"}
# D3D9 scales point sizes by distance only in its fixed-function vertex processing; with a
# vertex shader (every fxcompat pass) these change nothing, on D3D9 and here (glsl.points).
NO_EFFECT_WITH_SHADERS = {"pointscaleenable", "pointscale_a", "pointscale_b", "pointscale_c"}
MODELLED = {
    "cullmode",
    "zenable",
    "zwriteenable",
    "zfunc",
    "alphablendenable",
    "srcblend",
    "destblend",
    "blendop",
    "separatealphablendenable",
    "srcblendalpha",
    "destblendalpha",
    "blendopalpha",
    "blendfactor",
    "colorwriteenable",
    "colorwriteenable1",
    "colorwriteenable2",
    "colorwriteenable3",
    "fillmode",
    "depthbias",
    "slopescaledepthbias",
    "scissortestenable",
    "multisamplemask",
    "stencilenable",
    "stencilfunc",
    "stencilref",
    "stencilmask",
    "stencilwritemask",
    "stencilfail",
    "stencilzfail",
    "stencilpass",
    "twosidedstencilmode",
    "ccw_stencilfunc",
    "ccw_stencilfail",
    "ccw_stencilzfail",
    "ccw_stencilpass",
    "pointspriteenable",
    "pointsize",
    "pointsize_min",
    "pointsize_max",
    *NO_EFFECT_WITH_SHADERS,
    *_IN_THE_SHADER,
}


@record(frozen=True, slots=True)
class StencilSide:
    # One face's stencil test: compare function, and the ops on stencil fail, depth fail, pass.
    func: int
    fail: int
    zfail: int
    zpass: int


@record(frozen=True, slots=True)
class Stencil:
    # D3D's front (clockwise) faces are GL's front after the y flip; CCW_* are GL's back.
    front: StencilSide
    back: StencilSide
    ref: int
    mask: int
    write_mask: int


NO_POINT_STATES = PointStates()  # D3D9's defaults


@record(frozen=True, slots=True)
class PassStates:
    # The GL state one pass needs, resolved from its D3D states and XNA's defaults.
    cull: str | None  # 'front' / 'back' in GL terms after the y flip, None = no culling
    depth_test: bool
    depth_write: bool
    depth_func: str
    blend: bool
    blend_func: tuple[int, int, int, int]  # source, destination colour; source, destination alpha
    blend_op: tuple[int, int]  # colour, alpha
    blend_color: tuple[float, float, float, float] = (1.0, 1.0, 1.0, 1.0)
    color_masks: tuple[tuple[bool, bool, bool, bool], ...] = ((True,) * 4,) * 4
    fill: str = "solid"  # 'solid', 'wireframe', 'point'
    depth_bias: tuple[float, float] = (0.0, 0.0)  # GL polygon offset (factor, units)
    scissor: bool = False
    stencil: Stencil | None = None
    points: PointStates = NO_POINT_STATES  # sizes and sprites of a point list (glsl.points)


# What D3D9 does with a pass's `Texture[i] = <T>` and `Sampler[i] = (S)`, said when they are
# reported: they fill sampler stage i, which fixed-function texturing and shaders sampling
# register si read by number; fxcompat's samplers take their texture from their own state.
_STAGE_BINDINGS = {
    "texture": "sets the texture of sampler stage {i}",
    "sampler": "copies the sampler's states and texture to sampler stage {i}",
}


def _stage_binding_note(kind: str, index: int | None) -> str:
    what = _STAGE_BINDINGS.get(kind)
    if what is None:
        return ""
    stage = index or 0
    return (
        f" (in D3D9 it {what.format(i=stage)}, what fixed-function texturing and a shader "
        f"sampling register s{stage} read; fxcompat's samplers take their states and texture "
        "from their own declarations)"
    )


def resolve_pass_states(
    p: Pass, sink: DiagnosticSink, objects: Mapping[str, StateObject] | None = None
) -> PassStates:
    """PassStates for `p`; states not yet modelled are reported to `sink` as warnings.

    Values come typed from the effect model (bools, lower-case enum names); the builder has
    already warned about unknown states, so only known ones are reported here. `objects` are
    the effect's D3D10 state objects, which `SetBlendState(...)` and its kin name: each sets
    the D3D9 states it stands for (`d3d10_object_states`), with D3D10's defaults for the
    fields it leaves out.
    """
    values: dict[str, Any] = {}
    for state in p.states:
        kind = state.name.lower()
        if kind in _OBJECT_KINDS and state.known:
            reference = state.value
            found = (
                (objects or {}).get(reference.name) if isinstance(reference, Reference) else None
            )
            values.update(d3d10_object_states(kind, found, sink))
        elif state.name.lower() not in MODELLED:
            if state.known:
                message = f"render state {state.name!r} is not applied yet"
                message += _stage_binding_note(kind, state.index)
                sink.warn(Code.UNSUPPORTED, message, state.span)
        elif isinstance(state.value, Reference):
            message = (
                f"render state {state.name!r} bound to {state.value.name!r} is not applied yet"
            )
            sink.warn(Code.UNSUPPORTED, message, state.span)
        else:
            values[state.name.lower()] = state.value
    colour = _colour_factors(values, sink, p)
    colour_op = _BLEND_OPS.get(str(values.get("blendop", "add")), 0x8006)
    separate = _flag(values.get("separatealphablendenable", False))
    alpha = (
        (_factor(values.get("srcblendalpha", "one")), _factor(values.get("destblendalpha", "zero")))
        if separate
        else colour
    )
    alpha_op = _BLEND_OPS.get(str(values.get("blendopalpha", "add")), 0x8006)
    slope = float(values.get("slopescaledepthbias", 0.0))
    return PassStates(
        cull=_cull(values.get("cullmode", "ccw")),
        depth_test=_flag(values.get("zenable", True)),
        depth_write=_flag(values.get("zwriteenable", True)),
        depth_func=_DEPTH_FUNCS.get(str(values.get("zfunc", "lessequal")), "<="),
        blend=_flag(values.get("alphablendenable", False)),
        blend_func=(*colour, *alpha),
        blend_op=(colour_op, alpha_op if separate else colour_op),
        blend_color=_rgba(values.get("blendfactor"), (1.0, 1.0, 1.0, 1.0)),
        color_masks=tuple(
            _color_mask(values.get("colorwriteenable" + ("" if i == 0 else str(i))))
            for i in range(4)
        ),
        fill=str(values.get("fillmode", "solid")),
        depth_bias=(slope, _depth_bias_units(values)),
        scissor=_flag(values.get("scissortestenable", False)),
        stencil=_stencil(values) if _flag(values.get("stencilenable", False)) else None,
        points=_points(point_states(p)),
    )


def _points(states: PointStates) -> PointStates:
    """The point states that change what is drawn: the scale states change nothing with a
    vertex shader, so they are not kept (two passes that differ only there draw alike)."""
    return PointStates(
        states.sprite,
        states.size,
        states.size_min,
        states.size_max,
        draws_points=states.draws_points,
    )


def _depth_bias_units(values: dict[str, Any]) -> float:
    """GL polygon-offset units: D3D10's DepthBias counts them already, D3D9's is a depth."""
    if "depthbias10" in values:
        return float(values["depthbias10"])
    return float(values.get("depthbias", 0.0)) * _DEPTH_UNITS


# ---- D3D10 state objects -------------------------------------------------------------------

_OBJECT_KINDS = {"blendstate", "depthstencilstate", "rasterizerstate"}
# Each D3D10 field as the D3D9 state it is (indexed fields: "{i}" is the render target).
_OBJECT_FIELDS = {
    "blendenable0": "alphablendenable",
    "srcblend": "srcblend",
    "destblend": "destblend",
    "blendop": "blendop",
    "srcblendalpha": "srcblendalpha",
    "destblendalpha": "destblendalpha",
    "blendopalpha": "blendopalpha",
    "rendertargetwritemask0": "colorwriteenable",
    "rendertargetwritemask1": "colorwriteenable1",
    "rendertargetwritemask2": "colorwriteenable2",
    "rendertargetwritemask3": "colorwriteenable3",
    "depthenable": "zenable",
    "depthfunc": "zfunc",
    "stencilenable": "stencilenable",
    "stencilreadmask": "stencilmask",
    "stencilwritemask": "stencilwritemask",
    "frontfacestencilfunc": "stencilfunc",
    "frontfacestencilfail": "stencilfail",
    "frontfacestencildepthfail": "stencilzfail",
    "frontfacestencilpass": "stencilpass",
    "backfacestencilfunc": "ccw_stencilfunc",
    "backfacestencilfail": "ccw_stencilfail",
    "backfacestencildepthfail": "ccw_stencilzfail",
    "backfacestencilpass": "ccw_stencilpass",
    "fillmode": "fillmode",
    "slopescaleddepthbias": "slopescaledepthbias",
    "depthbias": "depthbias10",
    "scissorenable": "scissortestenable",
}
# D3D10's defaults for the fields an object leaves out (they differ from D3D9's in places:
# DepthFunc is Less, stencil masks are 8 bits, both stencil faces are separate).
_OBJECT_DEFAULTS: dict[str, dict[str, Any]] = {
    "blendstate": {"alphablendenable": False, "separatealphablendenable": True},
    "depthstencilstate": {
        "zenable": True,
        "zwriteenable": True,
        "zfunc": "less",
        "stencilenable": False,
        "stencilmask": 0xFF,
        "stencilwritemask": 0xFF,
        "twosidedstencilmode": True,
    },
    "rasterizerstate": {"fillmode": "solid", "cullmode": "ccw", "scissortestenable": False},
}
# Fields that change nothing here: defaults of a single-sampled, clipped, single-target draw.
_NO_EFFECT = {
    "depthclipenable": True,
    "multisampleenable": None,
    "antialiasedlineenable": False,
    "alphatocoverageenable": False,
    "depthbiasclamp": 0.0,
}


def d3d10_object_states(
    kind: str, found: StateObject | None, sink: DiagnosticSink
) -> dict[str, Any]:
    """The D3D9 state values a D3D10 state object sets (NULL or unknown: its defaults)."""
    values: dict[str, Any] = dict(_OBJECT_DEFAULTS[kind])
    if found is None:
        return values
    fields = {f"{f.name.lower()}{'' if f.index is None else f.index}": f for f in found.fields}
    for key, field in fields.items():
        if key in _OBJECT_FIELDS:
            values[_OBJECT_FIELDS[key]] = field.value
        elif key == "depthwritemask":
            values["zwriteenable"] = field.value == "all"
        elif key not in ("cullmode", "frontcounterclockwise") and key not in _NO_EFFECT:
            message = f"{found.kind} field {field.name!r} is not applied yet"
            sink.warn(Code.UNSUPPORTED, message, field.span)
    if kind == "rasterizerstate":
        values["cullmode"] = _d3d10_cull(fields)
    for name in ("srcblend", "destblend", "srcblendalpha", "destblendalpha"):
        if name in values and values[name] in (
            "src1color",
            "invsrc1color",
            "src1alpha",
            "invsrc1alpha",
        ):
            sink.warn(
                Code.UNSUPPORTED,
                f"dual-source blend factor {values[name]!r} is not applied",
                found.span,
            )
    return values


def _d3d10_cull(fields: Mapping[str, Any]) -> str:
    """D3D10 culls Front or Back faces, front being clockwise unless FrontCounterClockwise:
    as D3D9's CullMode, which names the winding culled."""
    cull = str(fields["cullmode"].value) if "cullmode" in fields else "back"
    ccw_front = "frontcounterclockwise" in fields and fields["frontcounterclockwise"].value is True
    if cull == "none":
        return "none"
    culled_is_front = cull == "front"
    # The winding of the culled faces: front faces are CW (or CCW when ccw_front).
    return "cw" if culled_is_front != ccw_front else "ccw"


def _stencil(values: dict[str, Any]) -> Stencil:
    def side(prefix: str, fallback: StencilSide | None) -> StencilSide:
        if fallback is not None and not _flag(values.get("twosidedstencilmode", False)):
            return fallback
        return StencilSide(
            func=_COMPARE.get(str(values.get(f"{prefix}stencilfunc", "always")), GL_ALWAYS),
            fail=_STENCIL_OPS.get(str(values.get(f"{prefix}stencilfail", "keep")), 0x1E00),
            zfail=_STENCIL_OPS.get(str(values.get(f"{prefix}stencilzfail", "keep")), 0x1E00),
            zpass=_STENCIL_OPS.get(str(values.get(f"{prefix}stencilpass", "keep")), 0x1E00),
        )

    front = side("", None)
    return Stencil(
        front=front,
        back=side("ccw_", front),
        ref=int(values.get("stencilref", 0)),
        mask=int(values.get("stencilmask", 0xFFFFFFFF)) & 0xFFFFFFFF,
        write_mask=int(values.get("stencilwritemask", 0xFFFFFFFF)) & 0xFFFFFFFF,
    )


def _color_mask(value: Any) -> tuple[bool, bool, bool, bool]:
    """ColorWriteEnable: the model gives the set of channel names (default: all four)."""
    if not isinstance(value, frozenset | set):
        return (True, True, True, True)
    return (
        "red" in value,
        "green" in value,
        "blue" in value,
        "alpha" in value,
    )


def _rgba(
    value: Any, default: tuple[float, float, float, float]
) -> tuple[float, float, float, float]:
    return (value.r, value.g, value.b, value.a) if isinstance(value, Color) else default


def _flag(value: Any) -> bool:
    return value is True


def _cull(value: Any) -> str | None:
    # D3D culls by on-screen winding; the y flip reverses winding in GL window space, so with
    # GL's front face left CCW, D3D's CCW culling is GL's back-face culling.
    return {"none": None, "ccw": "back", "cw": "front"}.get(str(value), "back")


def _factor(value: Any) -> int:
    return _BLEND_FACTORS.get(str(value), 1)


# D3D9's obsolete pairs set both factors from SrcBlend; the dual-source factors need a second
# pixel-shader colour that GL 3.3 core cannot blend with.
_BOTH = {
    "bothsrcalpha": ("srcalpha", "invsrcalpha"),
    "bothinvsrcalpha": ("invsrcalpha", "srcalpha"),
}
_DUAL_SOURCE = {"srccolor2", "invsrccolor2"}


def _colour_factors(values: dict[str, Any], sink: DiagnosticSink, p: Pass) -> tuple[int, int]:
    source, dest = str(values.get("srcblend", "one")), str(values.get("destblend", "zero"))
    if source in _BOTH:
        source, dest = _BOTH[source]
    for name, state in ((source, "SrcBlend"), (dest, "DestBlend")):
        if name in _DUAL_SOURCE:
            found = p.state(state)
            message = f"{state} = {name}: dual-source blending is not applied (One is used)"
            sink.warn(Code.UNSUPPORTED, message, found.span if found else p.span)
    return _factor(source), _factor(dest)


GL_STENCIL_TEST, GL_SCISSOR_TEST, GL_FRONT, GL_BACK = 0x0B90, 0x0C11, 0x0404, 0x0405
GL_FRONT_AND_BACK, GL_POINT, GL_LINE, GL_FILL = 0x0408, 0x1B00, 0x1B01, 0x1B02
# D3D takes flat (nointerpolation, integer) varyings from a triangle's first vertex; GL's
# default is the last.
GL_FIRST_VERTEX_CONVENTION = 0x8E4D
_POLYGON_MODES = {"point": GL_POINT, "wireframe": GL_LINE, "solid": GL_FILL}


# id(context) -> the pass states last applied there and the scissor rectangle (the states are
# held, so identity compares cannot be fooled by a reused id).
_APPLIED: dict[int, tuple[PassStates, tuple[int, int, int, int] | None]] = {}


def apply_pass_states(
    ctx: Any, states: PassStates, scissor: tuple[int, int, int, int] | None = None
) -> None:
    """Set `states` on a moderngl context; `scissor` is the rectangle (x, y from the top, w,
    h) a ScissorTestEnable pass clips to (None: the whole viewport, XNA's default)."""
    # Drawing many times with one pass sets its state once, until something else is applied
    # or the defaults are restored (as XNA's device skips redundant state changes).
    last = _APPLIED.get(id(ctx))
    if last is not None and last[0] is states and last[1] == scissor:
        return
    import moderngl

    from fxcompat.runtime.gl import gl

    _APPLIED[id(ctx)] = (states, scissor)
    runtime_gl = gl()
    flags = 0
    if states.cull is not None:
        flags |= moderngl.CULL_FACE
        ctx.front_face = "ccw"
        ctx.cull_face = states.cull
    if states.depth_test:
        flags |= moderngl.DEPTH_TEST
        ctx.depth_func = states.depth_func
    if states.blend:
        flags |= moderngl.BLEND
        ctx.blend_func = states.blend_func
        ctx.blend_equation = states.blend_op
        runtime_gl.glBlendColor(*states.blend_color)
    ctx.enable_only(flags)
    # moderngl's Context has no depth mask (assigning one only sets a Python attribute).
    runtime_gl.glDepthMask(states.depth_write)
    for index, mask in enumerate(states.color_masks):
        runtime_gl.glColorMaski(index, *mask)
    runtime_gl.glPolygonMode(GL_FRONT_AND_BACK, _POLYGON_MODES.get(states.fill, GL_FILL))
    runtime_gl.glProvokingVertex(GL_FIRST_VERTEX_CONVENTION)
    ctx.polygon_offset = states.depth_bias
    if states.scissor:
        # Image row 0 is GL window row 0 (the y flip), so D3D's top-left rectangle is GL's.
        ctx.scissor = scissor if scissor is not None else ctx.viewport
    if states.stencil is not None:
        _apply_stencil(runtime_gl, states.stencil)


def _apply_stencil(runtime_gl: Any, stencil: Stencil) -> None:
    runtime_gl.glEnable(GL_STENCIL_TEST)
    for face, side in ((GL_FRONT, stencil.front), (GL_BACK, stencil.back)):
        runtime_gl.glStencilFuncSeparate(face, side.func, stencil.ref, stencil.mask)
        runtime_gl.glStencilOpSeparate(face, side.fail, side.zfail, side.zpass)
        runtime_gl.glStencilMaskSeparate(face, stencil.write_mask)


def restore_default_states(ctx: Any) -> None:
    """Back to XNA's device defaults after a pass."""
    import moderngl

    _APPLIED.pop(id(ctx), None)
    from fxcompat.runtime.gl import gl

    runtime_gl = gl()
    ctx.enable_only(moderngl.DEPTH_TEST | moderngl.CULL_FACE)
    ctx.front_face = "ccw"
    ctx.cull_face = "back"
    ctx.depth_func = "<="
    runtime_gl.glDepthMask(True)
    ctx.blend_func = (1, 0)
    ctx.blend_equation = 0x8006
    ctx.polygon_offset = (0.0, 0.0)
    ctx.scissor = None
    for index in range(4):
        runtime_gl.glColorMaski(index, 1, 1, 1, 1)
    runtime_gl.glPolygonMode(GL_FRONT_AND_BACK, GL_FILL)
    runtime_gl.glDisable(GL_STENCIL_TEST)
    runtime_gl.glStencilMaskSeparate(GL_FRONT_AND_BACK, 0xFFFFFFFF)


# ---- samplers ----------------------------------------------------------------------------------

_MIN_FILTERS = {
    ("point", "none"): GL_NEAREST,
    ("linear", "none"): GL_LINEAR,
    ("point", "point"): GL_NEAREST_MIPMAP_NEAREST,
    ("linear", "point"): GL_LINEAR_MIPMAP_NEAREST,
    ("point", "linear"): GL_NEAREST_MIPMAP_LINEAR,
    ("linear", "linear"): GL_LINEAR_MIPMAP_LINEAR,
}


@record(frozen=True, slots=True)
class SamplerSettings:
    min_filter: int
    mag_filter: int
    address: tuple[int, int, int]  # AddressU, V, W as GL wrap modes (GL_REPEAT ...)
    border: tuple[float, float, float, float] | None
    anisotropy: float
    # Added to every lod (MipMapLodBias); the lod range (MaxMipLevel, D3D10's MinLOD/MaxLOD).
    lod_bias: float = 0.0
    min_lod: float = -1000.0
    max_lod: float = 1000.0


def resolve_sampler(state: SamplerState | None) -> SamplerSettings:
    """GL sampler settings for a sampler_state block, with XNA's SamplerState defaults."""
    fields: dict[str, Any] = dict(state.states) if state else {}
    min_f = _filter(fields.get("MinFilter", "linear"))
    mag_f = _filter(fields.get("MagFilter", "linear"))
    mip_f = str(fields.get("MipFilter", "linear")).lower()
    mip_f = "none" if mip_f == "none" else _filter(mip_f)
    address = [_address(fields.get(f"Address{axis}", "wrap"), state, axis) for axis in "UVW"]
    border = _border(fields.get("BorderColor")) if "border" in address else None
    anisotropy = (
        float(fields.get("MaxAnisotropy", 1.0))
        if "anisotropic"
        in (str(fields.get("MinFilter", "")).lower(), str(fields.get("MagFilter", "")).lower())
        else 1.0
    )
    # D3D9's MaxMipLevel names the largest level used: lods below it are clamped up to it.
    limits = [float(fields[name]) for name in ("MaxMipLevel", "MinLOD") if name in fields]
    min_lod = max(limits) if limits else -1000.0
    return SamplerSettings(
        lod_bias=float(fields.get("MipMapLodBias", 0.0)),
        min_lod=min_lod,
        max_lod=float(fields.get("MaxLOD", 1000.0)),
        min_filter=_MIN_FILTERS[(min_f, mip_f)],
        mag_filter=GL_NEAREST if mag_f == "point" else GL_LINEAR,
        address=(_ADDRESS[address[0]], _ADDRESS[address[1]], _ADDRESS[address[2]]),
        border=border,
        anisotropy=anisotropy,
    )


def _filter(value: Any) -> str:
    name = str(value).lower()
    # Anisotropic filtering is linear filtering plus the anisotropy setting; None magnifies as
    # Point (D3D9 treats it so for min/mag).
    return "point" if name in ("point", "none") else "linear"


# D3D9's texture address modes. MirrorOnce mirrors once about 0 and then clamps: GL 4.4's
# mirror-clamp-to-edge.
_ADDRESS = {
    "wrap": GL_REPEAT,
    "clamp": GL_CLAMP_TO_EDGE,
    "border": GL_CLAMP_TO_BORDER,
    "mirror": GL_MIRRORED_REPEAT,
    "mirroronce": GL_MIRROR_CLAMP_TO_EDGE,
}


def _address(value: Any, state: SamplerState | None, axis: str) -> str:
    name = str(value).lower()
    if name in _ADDRESS:
        return name
    span = state.span if state else None
    raise FxError.at(
        Code.UNSUPPORTED,
        f"Address{axis} = {name} is not a texture address mode (use Wrap, Mirror, Clamp, "
        "Border or MirrorOnce)",
        span,
    )


def _border(value: Any) -> tuple[float, float, float, float]:
    """The model gives BorderColor as an RGBA Color (from a D3DCOLOR or a float4)."""
    if not isinstance(value, Color):
        return (0.0, 0.0, 0.0, 0.0)
    return (value.r, value.g, value.b, value.a)
