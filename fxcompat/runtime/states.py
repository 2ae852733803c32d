"""Pass render states and sampler states, D3D9 names to GL.

Covers what a pass of this issue's effects sets (cull mode, depth test and write, depth
function, alpha blending with D3D blend factors) and XNA's defaults where a pass says nothing
(cull counter-clockwise faces, depth on with LessEqual, blending off). A state fxcompat does not
model yet is reported by name rather than ignored silently. Sampler states: filters and wrap /
clamp / border addressing.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from fxcompat.diagnostics import Code, DiagnosticSink, FxError
from fxcompat.effect.model import Color, Pass, Reference, SamplerState

GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL = 0x0200, 0x0201, 0x0202, 0x0203
GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS = 0x0204, 0x0205, 0x0206, 0x0207
GL_NEAREST, GL_LINEAR = 0x2600, 0x2601
GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST = 0x2700, 0x2701
GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR = 0x2702, 0x2703
GL_REPEAT, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER = 0x2901, 0x812F, 0x812D
GL_MIRRORED_REPEAT, GL_MIRROR_CLAMP_TO_EDGE = 0x8370, 0x8743

_DEPTH_FUNCS = {
    "never": "0",
    "less": "<",
    "equal": "==",
    "lessequal": "<=",
    "greater": ">",
    "notequal": "!=",
    "greaterequal": ">=",
    "always": "1",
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
MODELLED = {
    "cullmode",
    "zenable",
    "zwriteenable",
    "zfunc",
    "alphablendenable",
    "srcblend",
    "destblend",
    "blendop",
}


@dataclass(frozen=True, slots=True)
class PassStates:
    # The GL state one pass needs, resolved from its D3D states and XNA's defaults.
    cull: str | None  # 'front' / 'back' in GL terms after the y flip, None = no culling
    depth_test: bool
    depth_write: bool
    depth_func: str
    blend: bool
    blend_func: tuple[int, int]
    blend_op: int


def resolve_pass_states(p: Pass, sink: DiagnosticSink) -> PassStates:
    """PassStates for `p`; states not yet modelled are reported to `sink` as warnings.

    Values come typed from the effect model (bools, lower-case enum names); the builder has
    already warned about unknown states, so only known ones are reported here.
    """
    values: dict[str, Any] = {}
    for state in p.states:
        if state.name.lower() not in MODELLED:
            if state.known:
                message = f"render state {state.name!r} is not applied yet"
                sink.warn(Code.UNSUPPORTED, message, state.span)
        elif isinstance(state.value, Reference):
            message = (
                f"render state {state.name!r} bound to {state.value.name!r} is not applied yet"
            )
            sink.warn(Code.UNSUPPORTED, message, state.span)
        else:
            values[state.name.lower()] = state.value
    return PassStates(
        cull=_cull(values.get("cullmode", "ccw")),
        depth_test=_flag(values.get("zenable", True)),
        depth_write=_flag(values.get("zwriteenable", True)),
        depth_func=_DEPTH_FUNCS.get(str(values.get("zfunc", "lessequal")), "<="),
        blend=_flag(values.get("alphablendenable", False)),
        blend_func=(
            _factor(values.get("srcblend", "one")),
            _factor(values.get("destblend", "zero")),
        ),
        blend_op=_BLEND_OPS.get(str(values.get("blendop", "add")), 0x8006),
    )


def _flag(value: Any) -> bool:
    return value is True


def _cull(value: Any) -> str | None:
    # D3D culls by on-screen winding; the y flip reverses winding in GL window space, so with
    # GL's front face left CCW, D3D's CCW culling is GL's back-face culling.
    return {"none": None, "ccw": "back", "cw": "front"}.get(str(value), "back")


def _factor(value: Any) -> int:
    return _BLEND_FACTORS.get(str(value), 1)


def apply_pass_states(ctx: Any, states: PassStates) -> None:
    """Set `states` on a moderngl context (culling, depth, blending)."""
    import moderngl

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
    ctx.enable_only(flags)
    ctx.depth_mask = states.depth_write


def restore_default_states(ctx: Any) -> None:
    """Back to XNA's device defaults after a pass."""
    import moderngl

    ctx.enable_only(moderngl.DEPTH_TEST | moderngl.CULL_FACE)
    ctx.front_face = "ccw"
    ctx.cull_face = "back"
    ctx.depth_func = "<="
    ctx.depth_mask = True


# ---- samplers ----------------------------------------------------------------------------------

_MIN_FILTERS = {
    ("point", "none"): GL_NEAREST,
    ("linear", "none"): GL_LINEAR,
    ("point", "point"): GL_NEAREST_MIPMAP_NEAREST,
    ("linear", "point"): GL_LINEAR_MIPMAP_NEAREST,
    ("point", "linear"): GL_NEAREST_MIPMAP_LINEAR,
    ("linear", "linear"): GL_LINEAR_MIPMAP_LINEAR,
}


@dataclass(frozen=True, slots=True)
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
