"""Every state a D3D9 effect pass or `sampler_state` block can set, as data.

Each state has a canonical D3D spelling, a value type and, for the per-stage states
(`MinFilter[0]`, `Texture[1]`, `LightEnable[2]` ...), the range of stage indices it accepts. The
value types are the D3D9 ones: bool, DWORD, float, D3DCOLOR, enums with their D3D names and
numbers (`D3DCULL`: None = 1, CW = 2, CCW = 3), flag sets (`D3DCOLORWRITEENABLE`:
`Red | Green`), vectors and matrices (fixed-function lights, materials and transforms), and
references to textures and samplers. D3D reads state names and enum values case-insensitively;
lookups here also ignore underscores, so D3D10 spellings (`MIRROR_ONCE`, `LESS_EQUAL`) find the
D3D9 values they equal. `effect.values` turns an assignment's right-hand side into a typed value
against these tables; `docs/effect-model.md` summarises them.
"""

from __future__ import annotations

import enum
from collections.abc import Iterable

from fxcompat.records import record


class ValueKind(enum.Enum):
    """What a state's right-hand side must be."""

    BOOL = "bool"
    INT = "int"  # a DWORD; named integers (D3DTA_*) may be OR'd
    FLOAT = "float"
    ENUM = "enum"  # one name of the type, or its D3D number
    FLAGS = "flags"  # names OR'd with `|`, or their D3D bit mask
    COLOR = "color"  # D3DCOLOR 0xAARRGGBB, or float3/float4 RGBA
    VECTOR = "vector"  # `size` floats (D3DCOLORVALUE, D3DVECTOR)
    MATRIX = "matrix"  # a float4x4: sixteen constants or a parameter
    CONSTANT = "constant"  # shader constants: any constant list or a parameter
    TEXTURE = "texture"  # <T> or (T) naming a texture parameter, or NULL
    SAMPLER = "sampler"  # <S> or (S) naming a sampler, or NULL
    SHADER = "shader"  # compile profile entry(args), or NULL
    OBJECT = "object"  # a D3D10 state object (BlendState ...) by name, or NULL


def normalize(word: str) -> str:
    """The lookup key of a state or value name: lower case, underscores dropped."""
    return word.lower().replace("_", "")


@record(frozen=True, slots=True)
class ValueType:
    # kind: see ValueKind; name: the D3D type shown in messages and `inspect` ('D3DBLEND');
    # names: (D3D spelling, D3D number or None) in the order messages list them; for FLAGS the
    # numbers are bit masks (several bits for aliases such as All); size: VECTOR components;
    # summary: what messages say instead of listing every name (for very long lists).
    kind: ValueKind
    name: str
    names: tuple[tuple[str, int | None], ...] = ()
    size: int = 0
    summary: str = ""

    def lookup(self, word: str) -> tuple[str, int | None] | None:
        """The (spelling, number) called `word`, case- and underscore-insensitively."""
        key = normalize(word)
        return next((entry for entry in self.names if normalize(entry[0]) == key), None)

    def by_number(self, number: int) -> str | None:
        """The first name whose D3D number is `number` (enum integer spellings)."""
        return next((n for n, value in self.names if value == number), None)

    def bits(self) -> tuple[tuple[str, int], ...]:
        """The single-bit flags of a FLAGS type (aliases such as All and None left out)."""
        return tuple((n, v) for n, v in self.names if v is not None and v > 0 and v & (v - 1) == 0)

    def allowed(self) -> str:
        """The allowed values as a message says them: 'None, CW or CCW (D3D numbers 1-3)'."""
        if self.summary:
            return self.summary
        if self.kind is ValueKind.BOOL:
            return "true or false"
        if self.kind in (ValueKind.INT, ValueKind.FLOAT):
            named = f", or {_listing(n for n, _ in self.names)}" if self.names else ""
            return f"a {self.kind.value} constant{named}"
        if self.kind is ValueKind.FLAGS:
            return f"{_listing(n for n, _ in self.names)}, OR'd with '|', or a bit mask"
        if self.kind is ValueKind.ENUM:
            numbers = sorted({v for _, v in self.names if v is not None})
            span = f" (D3D numbers {numbers[0]}-{numbers[-1]})" if numbers else ""
            return f"{_listing(n for n, _ in self.names)}{span}"
        return _DESCRIPTIONS[self.kind].format(size=self.size)


_DESCRIPTIONS = {
    ValueKind.COLOR: "a D3DCOLOR 0xAARRGGBB or a float4/float3 colour",
    ValueKind.VECTOR: "{size} float constants",
    ValueKind.MATRIX: "a float4x4 parameter or sixteen constants",
    ValueKind.CONSTANT: "constants or a parameter",
    ValueKind.TEXTURE: "<TextureName>, (TextureName) or NULL",
    ValueKind.SAMPLER: "<SamplerName>, (SamplerName) or NULL",
    ValueKind.SHADER: "compile <profile> <entry>(...) or NULL",
    ValueKind.OBJECT: "the name of a declared state object or NULL",
}


def _listing(names: Iterable[str]) -> str:
    items = list(names)
    if len(items) <= 1:
        return "".join(items)
    return ", ".join(items[:-1]) + " or " + items[-1]


def _numbered(spec: str) -> tuple[tuple[str, int | None], ...]:
    """'Never=1 Less Equal' -> (('Never', 1), ('Less', 2), ('Equal', 3)): each name without
    '=n' takes the previous number plus one, as C enums do; '=-' marks a name with no number."""
    out: list[tuple[str, int | None]] = []
    number: int | None = 0
    for word in spec.split():
        name, _, given = word.partition("=")
        if given == "-":
            out.append((name, None))
            continue
        number = int(given, 0) if given else (number or 0) + 1
        out.append((name, number))
    return tuple(out)


def _enum(name: str, spec: str) -> ValueType:
    return ValueType(ValueKind.ENUM, name, _numbered(spec))


def _flags(name: str, spec: str) -> ValueType:
    return ValueType(ValueKind.FLAGS, name, _numbered(spec))


def _named_int(name: str, spec: str) -> ValueType:
    return ValueType(ValueKind.INT, name, _numbered(spec))


# ---- value types ---------------------------------------------------------------------------

BOOL = ValueType(ValueKind.BOOL, "bool")
DWORD = ValueType(ValueKind.INT, "DWORD")
FLOAT = ValueType(ValueKind.FLOAT, "float")
COLOR = ValueType(ValueKind.COLOR, "D3DCOLOR")
FLOAT3 = ValueType(ValueKind.VECTOR, "float3", size=3)
FLOAT4 = ValueType(ValueKind.VECTOR, "float4", size=4)
MATRIX = ValueType(ValueKind.MATRIX, "float4x4")
CONSTANT = ValueType(ValueKind.CONSTANT, "constant")
TEXTURE = ValueType(ValueKind.TEXTURE, "texture")
SAMPLER = ValueType(ValueKind.SAMPLER, "sampler")
SHADER = ValueType(ValueKind.SHADER, "shader")

CMPFUNC = _enum("D3DCMPFUNC", "Never=1 Less Equal LessEqual Greater NotEqual GreaterEqual Always")
BLEND = _enum(
    "D3DBLEND",
    "Zero=1 One SrcColor InvSrcColor SrcAlpha InvSrcAlpha DestAlpha InvDestAlpha DestColor "
    "InvDestColor SrcAlphaSat BothSrcAlpha BothInvSrcAlpha BlendFactor InvBlendFactor "
    "SrcColor2 InvSrcColor2",
)
BLENDOP = _enum("D3DBLENDOP", "Add=1 Subtract RevSubtract Min Max")
CULL = _enum("D3DCULL", "None=1 CW CCW")
FILL = _enum("D3DFILLMODE", "Point=1 Wireframe Solid")
SHADE = _enum("D3DSHADEMODE", "Flat=1 Gouraud Phong")
STENCILOP = _enum("D3DSTENCILOP", "Keep=1 Zero Replace IncrSat DecrSat Invert Incr Decr")
FOGMODE = _enum("D3DFOGMODE", "None=0 Exp Exp2 Linear")
MATERIALSOURCE = _enum("D3DMATERIALCOLORSOURCE", "Material=0 Color1 Color2")
VERTEXBLEND = _enum(
    "D3DVERTEXBLENDFLAGS", "Disable=0 1Weights 2Weights 3Weights Tweening=255 0Weights=256"
)
PATCHEDGE = _enum("D3DPATCHEDGESTYLE", "Discrete=0 Continuous")
DEBUGMONITOR = _enum("D3DDEBUGMONITORTOKENS", "Enable=0 Disable")
DEGREE = _enum("D3DDEGREETYPE", "Linear=1 Quadratic Cubic Quintic=5")
COLORWRITE = _flags("D3DCOLORWRITEENABLE", "Red=1 Green=2 Blue=4 Alpha=8 All=15 None=0")
WRAP = _flags("D3DWRAP", "U=1 V=2 W=4 Coord3=8 Coord0=1 Coord1=2 Coord2=4 None=0")
TEXTUREOP = _enum(
    "D3DTEXTUREOP",
    "Disable=1 SelectArg1 SelectArg2 Modulate Modulate2X Modulate4X Add AddSigned AddSigned2X "
    "Subtract AddSmooth BlendDiffuseAlpha BlendTextureAlpha BlendFactorAlpha "
    "BlendTextureAlphaPM BlendCurrentAlpha PreModulate ModulateAlpha_AddColor "
    "ModulateColor_AddAlpha ModulateInvAlpha_AddColor ModulateInvColor_AddAlpha BumpEnvMap "
    "BumpEnvMapLuminance DotProduct3 MultiplyAdd Lerp",
)
TEXTUREARG = _named_int(
    "D3DTA",
    "Diffuse=0 Current Texture TFactor Specular Temp Constant Complement=16 AlphaReplicate=32",
)
TEXTURETRANSFORM = _named_int(
    "D3DTEXTURETRANSFORMFLAGS", "Disable=0 Count1 Count2 Count3 Count4 Projected=256"
)
TEXCOORDINDEX = _named_int(
    "D3DTSS_TCI",
    "PassThru=0 CameraSpaceNormal=0x10000 CameraSpacePosition=0x20000 "
    "CameraSpaceReflectionVector=0x30000 SphereMap=0x40000",
)
ADDRESS = _enum("D3DTEXTUREADDRESS", "Wrap=1 Mirror Clamp Border MirrorOnce")
TEXFILTER = _enum(
    "D3DTEXTUREFILTERTYPE",
    "None=0 Point Linear Anisotropic PyramidalQuad=6 GaussianQuad ConvolutionMono",
)
LIGHTTYPE = _enum("D3DLIGHTTYPE", "Point=1 Spot Directional")

# D3D10 state-object values; most enums equal the D3D9 ones once underscores are dropped
# (SRC_ALPHA is SrcAlpha, LESS_EQUAL is LessEqual), these differ.
BLEND10 = _enum(
    "D3D10_BLEND",
    "Zero=1 One SrcColor InvSrcColor SrcAlpha InvSrcAlpha DestAlpha InvDestAlpha DestColor "
    "InvDestColor SrcAlphaSat BlendFactor=14 InvBlendFactor Src1Color InvSrc1Color Src1Alpha "
    "InvSrc1Alpha",
)
DEPTHWRITEMASK = _enum("D3D10_DEPTH_WRITE_MASK", "Zero=0 All")
CULL10 = _enum("D3D10_CULL_MODE", "None=1 Front Back")
FILL10 = _enum("D3D10_FILL_MODE", "Wireframe=2 Solid")
STATE_OBJECT_TYPES = ("BlendState", "DepthStencilState", "RasterizerState")
BLEND_STATE, DEPTH_STENCIL_STATE, RASTERIZER_STATE = (
    ValueType(ValueKind.OBJECT, name) for name in STATE_OBJECT_TYPES
)


# ---- D3D10 filters -------------------------------------------------------------------------
# A D3D10/11 filter number packs the mip (bit 0), mag (bit 2) and min (bit 4) filters, 1 for
# linear; 0x55 is anisotropic; bits 7-8 pick the reduction (comparison, minimum, maximum).
# Names are built from those bits the way D3D names them (runs of equal filters share a word).

_REDUCTIONS = (("", 0), ("COMPARISON_", 0x80), ("MINIMUM_", 0x100), ("MAXIMUM_", 0x180))


def _filter_word(min_: str, mag: str, mip: str) -> str:
    if min_ == mag == mip:
        return f"MIN_MAG_MIP_{min_}"
    if min_ == mag:
        return f"MIN_MAG_{min_}_MIP_{mip}"
    if mag == mip:
        return f"MIN_{min_}_MAG_MIP_{mag}"
    return f"MIN_{min_}_MAG_{mag}_MIP_{mip}"


def _d3d10_filters() -> tuple[tuple[str, int | None], ...]:
    words = ("POINT", "LINEAR")
    base = [
        (_filter_word(words[min_], words[mag], words[mip]), min_ << 4 | mag << 2 | mip)
        for min_ in (0, 1)
        for mag in (0, 1)
        for mip in (0, 1)
    ]
    base.append(("ANISOTROPIC", 0x55))
    names: list[tuple[str, int | None]] = [
        (prefix + name, value | bits) for prefix, bits in _REDUCTIONS for name, value in base
    ]
    # MonoGame's `Filter = Linear` (D3D9 names, all three filters at once) has no D3D number.
    names += [(n, None) for n, _ in TEXFILTER.names[:4]]
    return tuple(names)


FILTER = ValueType(
    ValueKind.ENUM,
    "D3D10_FILTER",
    _d3d10_filters(),
    summary="a D3D10 filter (MIN_MAG_MIP_POINT ... MIN_MAG_MIP_LINEAR, ANISOTROPIC, each also "
    "with a COMPARISON_, MINIMUM_ or MAXIMUM_ prefix) or None, Point, Linear or Anisotropic",
)
REDUCTIONS = {0: None, 1: "comparison", 2: "minimum", 3: "maximum"}


def filter_parts(name: str) -> tuple[str, str, str, str | None]:
    """(min, mag, mip, reduction) of a `Filter` value, each a lower-case D3D9 filter name.

    >>> filter_parts("MIN_POINT_MAG_MIP_LINEAR")
    ('point', 'linear', 'linear', None)
    >>> filter_parts("comparison_anisotropic")
    ('anisotropic', 'anisotropic', 'linear', 'comparison')
    """
    entry = FILTER.lookup(name)
    if entry is None:
        raise KeyError(name)
    spelling, number = entry
    if number is None:  # a D3D9 name: one filter for all three, anisotropic mips linearly
        word = spelling.lower()
        return word, word, "linear" if word == "anisotropic" else word, None
    reduction = REDUCTIONS[number >> 7 & 3]
    if number & 0x40:
        return "anisotropic", "anisotropic", "linear", reduction
    min_, mag, mip = ("linear" if number >> bit & 1 else "point" for bit in (4, 2, 0))
    return min_, mag, mip, reduction


# ---- the states ----------------------------------------------------------------------------

# Stage indices D3D9 accepts: 16 pixel samplers, the displacement-map sampler (256) and the four
# vertex-texture samplers (257-260); 8 texture stages; lights, world matrices and shader
# constant registers are only bounded by the device, so a generous range is allowed.
SAMPLER_STAGES = range(261)
TEXTURE_STAGES = range(8)
ANY_INDEX = range(1 << 16)


@record(frozen=True, slots=True)
class StateSpec:
    # name: canonical D3D spelling; type: what its value must be; group: where D3D documents
    # it ('render', 'sampler', 'texture stage', 'light', ...); indices: the `[n]` it accepts,
    # None for a state that takes no index.
    name: str
    type: ValueType
    group: str
    indices: range | None = None


def _specs(group: str, t: ValueType, names: str, indices: range | None = None) -> list[StateSpec]:
    return [StateSpec(n, t, group, indices) for n in names.split()]


_RENDER = [
    *_specs(
        "render",
        BOOL,
        "ZEnable ZWriteEnable AlphaTestEnable LastPixel DitherEnable AlphaBlendEnable FogEnable "
        "SpecularEnable RangeFogEnable StencilEnable Clipping Lighting ColorVertex LocalViewer "
        "NormalizeNormals PointSpriteEnable PointScaleEnable MultiSampleAntiAlias "
        "IndexedVertexBlendEnable ScissorTestEnable AntiAliasedLineEnable "
        "EnableAdaptiveTessellation TwoSidedStencilMode SRGBWriteEnable SeparateAlphaBlendEnable",
    ),
    *_specs(
        "render",
        DWORD,
        "AlphaRef StencilRef StencilMask StencilWriteMask MultiSampleMask ClipPlaneEnable FVF",
    ),
    *_specs(
        "render",
        FLOAT,
        "FogStart FogEnd FogDensity PointSize PointSize_Min PointSize_Max PointScale_A "
        "PointScale_B PointScale_C TweenFactor DepthBias SlopeScaleDepthBias "
        "MinTessellationLevel MaxTessellationLevel AdaptiveTess_X AdaptiveTess_Y "
        "AdaptiveTess_Z AdaptiveTess_W NPatchMode",
    ),
    *_specs("render", COLOR, "FogColor TextureFactor Ambient BlendFactor"),
    *_specs("render", FILL, "FillMode"),
    *_specs("render", SHADE, "ShadeMode"),
    *_specs("render", CULL, "CullMode"),
    *_specs("render", BLEND, "SrcBlend DestBlend SrcBlendAlpha DestBlendAlpha"),
    *_specs("render", BLENDOP, "BlendOp BlendOpAlpha"),
    *_specs("render", CMPFUNC, "ZFunc AlphaFunc StencilFunc CCW_StencilFunc"),
    *_specs(
        "render",
        STENCILOP,
        "StencilFail StencilZFail StencilPass CCW_StencilFail CCW_StencilZFail CCW_StencilPass",
    ),
    *_specs("render", FOGMODE, "FogTableMode FogVertexMode"),
    *_specs(
        "render",
        MATERIALSOURCE,
        "DiffuseMaterialSource SpecularMaterialSource AmbientMaterialSource EmissiveMaterialSource",
    ),
    *_specs("render", VERTEXBLEND, "VertexBlend"),
    *_specs("render", PATCHEDGE, "PatchEdgeStyle"),
    *_specs("render", DEBUGMONITOR, "DebugMonitorToken"),
    *_specs("render", DEGREE, "PositionDegree NormalDegree"),
    *_specs(
        "render",
        COLORWRITE,
        "ColorWriteEnable ColorWriteEnable1 ColorWriteEnable2 ColorWriteEnable3",
    ),
    *_specs("render", WRAP, " ".join(f"Wrap{i}" for i in range(16))),
]

# Sampler-stage states: indexed in a pass (`MinFilter[0]`), bare in a sampler_state block.
_SAMPLER = [
    *_specs("sampler", ADDRESS, "AddressU AddressV AddressW"),
    *_specs("sampler", COLOR, "BorderColor"),
    *_specs("sampler", TEXFILTER, "MagFilter MinFilter MipFilter"),
    *_specs("sampler", FLOAT, "MipMapLodBias"),
    *_specs("sampler", DWORD, "MaxMipLevel MaxAnisotropy ElementIndex DMapOffset"),
    *_specs("sampler", BOOL, "SRGBTexture"),
]

_PASS_ONLY = [
    *_specs("texture", TEXTURE, "Texture", SAMPLER_STAGES),
    *_specs("sampler binding", SAMPLER, "Sampler", SAMPLER_STAGES),
    *_specs("texture stage", TEXTUREOP, "ColorOp AlphaOp", TEXTURE_STAGES),
    *_specs(
        "texture stage",
        TEXTUREARG,
        "ColorArg0 ColorArg1 ColorArg2 AlphaArg0 AlphaArg1 AlphaArg2 ResultArg",
        TEXTURE_STAGES,
    ),
    *_specs(
        "texture stage",
        FLOAT,
        "BumpEnvMat00 BumpEnvMat01 BumpEnvMat10 BumpEnvMat11 BumpEnvLScale BumpEnvLOffset",
        TEXTURE_STAGES,
    ),
    *_specs("texture stage", TEXCOORDINDEX, "TexCoordIndex", TEXTURE_STAGES),
    *_specs("texture stage", TEXTURETRANSFORM, "TextureTransformFlags", TEXTURE_STAGES),
    *_specs("texture stage", COLOR, "Constant", TEXTURE_STAGES),
    *_specs("light", LIGHTTYPE, "LightType", ANY_INDEX),
    *_specs("light", FLOAT4, "LightDiffuse LightSpecular LightAmbient", ANY_INDEX),
    *_specs("light", FLOAT3, "LightPosition LightDirection", ANY_INDEX),
    *_specs(
        "light",
        FLOAT,
        "LightRange LightFalloff LightAttenuation0 LightAttenuation1 LightAttenuation2 "
        "LightTheta LightPhi",
        ANY_INDEX,
    ),
    *_specs("light", BOOL, "LightEnable", ANY_INDEX),
    *_specs(
        "material", FLOAT4, "MaterialDiffuse MaterialAmbient MaterialSpecular MaterialEmissive"
    ),
    *_specs("material", FLOAT, "MaterialPower"),
    *_specs("transform", MATRIX, "ProjectionTransform ViewTransform"),
    *_specs("transform", MATRIX, "WorldTransform", range(256)),
    *_specs("transform", MATRIX, "TextureTransform", TEXTURE_STAGES),
    *_specs("shader", SHADER, "VertexShader PixelShader"),
    # D3D10 passes: SetGeometryShader(...) and friends (parsed as `GeometryShader = ...`).
    *_specs("shader", SHADER, "GeometryShader HullShader DomainShader ComputeShader"),
    *_specs("state object", BLEND_STATE, "BlendState"),
    *_specs("state object", DEPTH_STENCIL_STATE, "DepthStencilState"),
    *_specs("state object", RASTERIZER_STATE, "RasterizerState"),
    *_specs(
        "shader constant",
        CONSTANT,
        " ".join(
            f"{stage}ShaderConstant{suffix}"
            for stage in ("Vertex", "Pixel")
            for suffix in ("", "1", "2", "3", "4", "B", "F", "I")
        ),
        ANY_INDEX,
    ),
]

# Fields only a sampler_state block has: its texture, and the D3D10 sampler description.
_BLOCK_ONLY = [
    StateSpec("Texture", TEXTURE, "sampler"),
    StateSpec("Filter", FILTER, "sampler"),
    StateSpec("ComparisonFunc", CMPFUNC, "sampler"),
    *_specs("sampler", FLOAT, "MinLOD MaxLOD"),
]

# Other spellings of a state: D3D10's MipLODBias and MonoGame's MipLodBias.
_ALIASES = {"miplodbias": "MipMapLodBias"}


def _table(specs: list[StateSpec]) -> dict[str, StateSpec]:
    return {normalize(s.name): s for s in specs}


RENDER_STATES = _table(
    [*_RENDER, *(StateSpec(s.name, s.type, s.group, SAMPLER_STAGES) for s in _SAMPLER), *_PASS_ONLY]
)
SAMPLER_FIELDS = _table([*_SAMPLER, *_BLOCK_ONLY])


def render_state(name: str) -> StateSpec | None:
    """The pass state called `name` (any case; `MinFilter` etc. are per sampler stage)."""
    key = normalize(name)
    return RENDER_STATES.get(normalize(_ALIASES.get(key, key)))


# The fields of D3D10 state objects (`BlendState B { BlendEnable[0] = TRUE; ... };`).
_BLEND_FIELDS = [
    *_specs("blend", BOOL, "AlphaToCoverageEnable"),
    *_specs("blend", BOOL, "BlendEnable", range(8)),
    *_specs("blend", BLEND10, "SrcBlend DestBlend SrcBlendAlpha DestBlendAlpha"),
    *_specs("blend", BLENDOP, "BlendOp BlendOpAlpha"),
    *_specs("blend", COLORWRITE, "RenderTargetWriteMask", range(8)),
]
_DEPTH_STENCIL_FIELDS = [
    *_specs("depth stencil", BOOL, "DepthEnable StencilEnable"),
    *_specs("depth stencil", DEPTHWRITEMASK, "DepthWriteMask"),
    *_specs("depth stencil", CMPFUNC, "DepthFunc FrontFaceStencilFunc BackFaceStencilFunc"),
    *_specs("depth stencil", DWORD, "StencilReadMask StencilWriteMask"),
    *_specs(
        "depth stencil",
        STENCILOP,
        "FrontFaceStencilFail FrontFaceStencilDepthFail FrontFaceStencilPass "
        "BackFaceStencilFail BackFaceStencilDepthFail BackFaceStencilPass",
    ),
]
_RASTERIZER_FIELDS = [
    *_specs("rasterizer", FILL10, "FillMode"),
    *_specs("rasterizer", CULL10, "CullMode"),
    *_specs("rasterizer", DWORD, "DepthBias"),
    *_specs("rasterizer", FLOAT, "DepthBiasClamp SlopeScaledDepthBias"),
    *_specs(
        "rasterizer",
        BOOL,
        "FrontCounterClockwise DepthClipEnable ScissorEnable MultisampleEnable "
        "AntialiasedLineEnable",
    ),
]
OBJECT_FIELDS = {
    "BlendState": _table(_BLEND_FIELDS),
    "DepthStencilState": _table(_DEPTH_STENCIL_FIELDS),
    "RasterizerState": _table(_RASTERIZER_FIELDS),
}


def object_field(kind: str, name: str) -> StateSpec | None:
    """The field `name` of a D3D10 state object of type `kind` ('BlendState' ...)."""
    return OBJECT_FIELDS[kind].get(normalize(name))


def sampler_field(name: str) -> StateSpec | None:
    """The `sampler_state { ... }` field called `name` (D3D9 and D3D10 spellings)."""
    key = normalize(name)
    return SAMPLER_FIELDS.get(normalize(_ALIASES.get(key, key)))
