"""What an effect parameter's name says it is: the words of a name, and the transform or role
those words name.

Effects name one thing many ways (`matWorldViewProj`, `gWVP`, `mWorldViewProjection`, `g_mWorld`,
`WorldITXf`, `view_proj_matrix`, OGRE's `worldviewproj`, SAS's `WORLDVIEWPROJECTION`). `words`
splits a name at underscores, digits and changes of case, and cuts a run of letters that is no
word into the words it is made of (`worldviewproj` -> world, view, proj). `transform_of` reads
World / View / Projection, their products, inverses and transposes from those words;
`role_of` the other things a preview sets (the eye, the key light, colours, the specular power,
the viewport size); `texture_role_of` what a texture holds (colour, normals, heights, an
environment...). Leading Hungarian prefixes (`g_`, `m`, `mat`, `x`, `u`, `k`, `fv`, `v`...) are
dropped first. A name with a word outside its role's vocabulary names nothing here:
`WorldLightPos` is no transform (it is the light's position), `ViewportSize` no view,
`ProjectionScale` no projection, so a near miss stays unset rather than bound to a wrong value.
The preview rig (`fxcompat.preview`) reads names and SAS semantics through this module, which is
text only: it knows nothing of types or values.
"""

from __future__ import annotations

import re
from functools import cache

from fxcompat.records import record

# ---- words ------------------------------------------------------------------------------------

# An upper-case run before a capitalised word (IT in WorldITXf), a capitalised or lower-case
# word, an upper-case run, or digits.
_PIECES = re.compile(r"[A-Z]+(?=[A-Z][a-z])|[A-Z]?[a-z]+|[A-Z]+|\d+")

# Leading words that say how a name is stored, not what it is: g_ (global), m (member or
# matrix), mat/mtx, x (XNA tutorials' xWorld), u (GLSL-style uniforms), k/c (constants), f/fv/v
# (float, float vector, vector: RenderMonkey's fvEyePosition, the SDK's g_vEyePt), b (bool).
PREFIXES = frozenset({"g", "m", "mat", "mtx", "x", "u", "k", "c", "f", "fv", "v", "vec", "b"})

# Transform words: the matrices, the acronyms of their products, and what is done to them.
_FACTORS = {
    "world": ("world",),
    "model": ("world",),  # GL's model matrix is D3D's world
    "view": ("view",),
    "proj": ("projection",),
    "projection": ("projection",),
    "wvp": ("world", "view", "projection"),
    "mvp": ("world", "view", "projection"),
    "wv": ("world", "view"),
    "mv": ("world", "view"),
    "vp": ("view", "projection"),
    "pv": ("projection", "view"),
}
_ORDER = ("world", "view", "projection")
_INVERSE = frozenset({"inv", "inverse", "i"})
_TRANSPOSE = frozenset({"transpose", "transposed", "t"})
_INVERSE_TRANSPOSE = frozenset({"it"})
# Words a transform's name may carry that add nothing: matWorld, WorldMatrix, WorldXf.
_MATRIX_WORDS = frozenset({"matrix", "mat", "mtx", "mtrx", "xf", "xform", "transform"})

# Role words.
# (Plurals name a light's entry of an array of lights: LightPositions[4].)
LIGHT = frozenset(
    {"light", "lights", "lamp", "lamps", "sun", "spot", "point", "omni", "directional"}
)
DIRECTION = frozenset({"dir", "dirs", "direction", "directions", "vec", "vector"})
POSITION = frozenset({"pos", "position", "positions", "loc", "location", "pt"})
# The space a position or direction is given in: world (the default) or view. A lone W
# suffix is world space in a textbook's notation (gEyePosW, gLightVecW).
WORLD_SPACE = frozenset({"world", "ws", "w"})
VIEW_SPACE = frozenset({"view", "vs"})
_SPACE = WORLD_SPACE | VIEW_SPACE | {"space"}
COLOR = frozenset(
    {"color", "colors", "colour", "colours", "col", "clr", "rgb", "rgba", "tint", "diffuse"}
)
INTENSITY = frozenset({"intensity", "strength", "brightness", "power"})
EYE = frozenset({"eye", "camera", "cam", "viewer"})
AMBIENT = frozenset({"ambient", "ambi", "amb", "ka"})
SPECULAR = frozenset({"specular", "spec", "ks"})
POWER = frozenset(
    {"power", "exponent", "expon", "exp", "shininess", "shine", "gloss", "glossiness", "hardness"}
)
MATERIAL = frozenset({"material", "mtrl", "surface", "surf", "base", "albedo", "kd", "object"})
RANGE = frozenset({"range", "ranges", "radius", "radii", "reach"})
VIEWPORT = frozenset(
    {"viewport", "screen", "resolution", "res", "window", "backbuffer", "render", "target", "rt"}
)
SIZE = frozenset({"size", "dim", "dims", "dimension", "dimensions", "extent", "pixel", "wh"})
_TO = frozenset({"to", "toward", "towards"})
# Light a surface gives off itself: zero (XNA's default) is right when nothing sets it.
_EMITTED = frozenset({"emissive", "emission", "emit", "glow", "illum", "incandescence"})

# A filter's weights (SampleWeights, TapWeights, g_BlurKernel): the words that may go with them.
_WEIGHTS = frozenset({"weight", "weights", "kernel"})
_FILTER = frozenset({"sample", "samples", "tap", "taps", "blur", "gauss", "gaussian", "filter"})

# Texture words, by what the texture holds.
TEXTURE_ROLES: tuple[tuple[str, frozenset[str]], ...] = (
    ("normal", frozenset({"normal", "normals", "bump", "bumps", "nmap", "nrm", "norm", "dot3"})),
    ("height", frozenset({"height", "heights", "displacement", "displace", "disp", "parallax"})),
    (
        "environment",
        frozenset({"env", "environment", "cube", "cubemap", "sky", "skybox", "reflection", "refl"}),
    ),
    (
        "specular",
        frozenset({"specular", "spec", "gloss", "glossiness", "roughness", "metallic", "metal"}),
    ),
    ("ramp", frozenset({"ramp", "toon", "tone", "cel", "gradient", "lut", "lookup"})),
    (
        "color",
        frozenset({"color", "colour", "diffuse", "albedo", "base", "decal", "tex", "texture"}),
    ),
)
_TEXTURE_FILLER = frozenset({"map", "sampler", "samp", "s", "t", "tx", "image", "img"})

# Every word the segmenter may cut a run of letters into (single letters only at the end).
_VOCABULARY = frozenset(
    {*PREFIXES, *_FACTORS, *_INVERSE, *_TRANSPOSE, *_INVERSE_TRANSPOSE, *_MATRIX_WORDS}
    | LIGHT | DIRECTION | POSITION | _SPACE | COLOR | INTENSITY | EYE | AMBIENT | SPECULAR
    | POWER | MATERIAL | RANGE | VIEWPORT | SIZE | _TO | _TEXTURE_FILLER | _WEIGHTS | _FILTER
    | {"normal", "trans", "map"}
    | {word for _, group in TEXTURE_ROLES for word in group}
)  # fmt: skip


def words(name: str) -> tuple[str, ...]:
    """The lower-case words of a name, digits as words of their own.

    >>> words("g_mWorldViewProjection")
    ('g', 'm', 'world', 'view', 'projection')
    >>> words("WorldITXf")
    ('world', 'it', 'xf')
    >>> words("WORLDVIEWPROJECTION")
    ('world', 'view', 'projection')
    >>> words("Lamp0Pos")
    ('lamp', '0', 'pos')
    """
    out: list[str] = []
    for piece in _PIECES.findall(name):
        out.extend((piece,) if piece.isdigit() else _segment(piece.lower()))
    return tuple(out)


@cache
def _segment(run: str) -> tuple[str, ...]:
    """`run` cut into vocabulary words (the fewest), or `run` itself when it cannot be."""
    if run in _VOCABULARY or len(run) > 64:
        return (run,)
    # best[i]: the fewest words covering run[:i], or None
    best: list[tuple[str, ...] | None] = [()] + [None] * len(run)
    for end in range(1, len(run) + 1):
        for start in range(end):
            head = best[start]
            piece = run[start:end]
            short_ok = len(piece) >= 2 or (end == len(run) and piece in ("i", "t"))
            if head is None or piece not in _VOCABULARY or not short_ok:
                continue
            if best[end] is None or len(head) + 1 < len(best[end] or ()):
                best[end] = (*head, piece)
    found = best[len(run)]
    return found if found else (run,)


def strip_prefixes(ws: tuple[str, ...]) -> tuple[str, ...]:
    """`ws` without its leading storage prefixes (g, m, mat, x, u, fv...), keeping at least
    one word; "dir" before "light" (DirLight0, a directional light) is dropped too."""
    start = 0
    while start < len(ws) - 1 and ws[start] in PREFIXES:
        start += 1
    rest = ws[start:]
    kept = [w for i, w in enumerate(rest) if not (w == "dir" and rest[i + 1 : i + 2] == ("light",))]
    return tuple(kept)


# ---- transforms -------------------------------------------------------------------------------


@record(frozen=True, slots=True)
class Transform:
    # The product of `factors` (in order, each 'world', 'view' or 'projection'), then its
    # inverse and / or its transpose (both: the inverse transpose, which carries normals).
    factors: tuple[str, ...]
    inverse: bool = False
    transpose: bool = False

    def describe(self) -> str:
        """`World·View·Projection`, `inverse of View`, `inverse transpose of World`; a single
        matrix says whose it is (`the model's World`, `the camera's View`)."""
        product = "·".join(f.capitalize() for f in self.factors)
        if len(self.factors) == 1 and not (self.inverse or self.transpose):
            owner = "the model's" if self.factors == ("world",) else "the camera's"
            return f"{owner} {product}"
        if self.inverse and self.transpose:
            return f"inverse transpose of {product}"
        if self.inverse:
            return f"inverse of {product}"
        if self.transpose:
            return f"transpose of {product}"
        return product


def transform_of(name: str) -> Transform | None:
    """The transform a parameter's name or SAS semantic names, or None.

    >>> transform_of("matWorldViewProj")
    Transform(factors=('world', 'view', 'projection'), inverse=False, transpose=False)
    >>> transform_of("ViewI").describe(), transform_of("WorldIT").describe()
    ('inverse of View', 'inverse transpose of World')
    >>> transform_of("WorldLightPos") is None, transform_of("ProjectionScale") is None
    (True, True)
    """
    ws = strip_prefixes(words(name))
    factors: list[str] = []
    inverse = transpose = normal = trans = False
    for w in ws:
        if w in _FACTORS:
            factors.extend(_FACTORS[w])
        elif w in _INVERSE:
            inverse = True
        elif w in _TRANSPOSE:
            transpose = True
        elif w in _INVERSE_TRANSPOSE:
            inverse = transpose = True
        elif w == "trans":  # WorldInvTrans: a transpose only beside an inverse
            trans = True
        elif w == "normal":  # GL's NormalMatrix: the inverse transpose carrying normals
            normal = True
        elif w not in _MATRIX_WORDS:
            return None
    if trans:
        if not inverse:
            return None
        transpose = True
    if normal:
        if inverse or transpose or factors not in ([], ["world"], ["world", "view"]):
            return None
        return Transform(tuple(factors) or ("world",), True, True)
    ordered = _in_order(factors)
    return None if ordered is None else Transform(ordered, inverse, transpose)


def _in_order(factors: list[str]) -> tuple[str, ...] | None:
    """The factors as a product in World-View-Projection order: a run of that order, or of
    the reverse (ProjView: the same product, named in column-vector order); else None."""
    if not factors or len(set(factors)) != len(factors):
        return None
    ranks = [_ORDER.index(f) for f in factors]
    if ranks[::-1] == sorted(ranks):  # named last to first
        ranks = ranks[::-1]
    if ranks != list(range(ranks[0], ranks[0] + len(ranks))):
        return None
    return tuple(_ORDER[r] for r in ranks)


# ---- roles ------------------------------------------------------------------------------------


@record(frozen=True, slots=True)
class Role:
    # kind: one of ROLE_KINDS; index: the light or colour number in the name (Lamp0Pos: 0);
    # space: 'world' or 'view' for positions and directions; toward: a light direction the
    # name says points to the light (DirToLight), else None (the effect's code decides);
    # inverse: a viewport size asked for as 1 / size (InvScreenSize).
    kind: str
    index: int = 0
    space: str = "world"
    toward: bool | None = None
    inverse: bool = False


ROLE_KINDS = (
    "ambient",
    "specular_power",
    "light_direction",
    "light_position",
    "light_range",
    "light_color",
    "specular_color",
    "eye_position",
    "viewport_size",
    "diffuse_color",
    "color",
)


def role_of(name: str) -> Role | None:
    """What a (non-matrix) parameter's name, SAS semantic or UIName says it holds, or None.

    >>> role_of("vLightDirection").kind, role_of("g_vEyePt").kind, role_of("SpecExpon").kind
    ('light_direction', 'eye_position', 'specular_power')
    >>> role_of("WorldLightPos")
    Role(kind='light_position', index=0, space='world', toward=None, inverse=False)
    >>> role_of("LightViewProjection") is None
    True
    """
    ws = strip_prefixes(words(name))
    digits = [w for w in ws if w.isdigit()]
    rest = frozenset(w for w in ws if not w.isdigit())
    if len(digits) > 1 or not rest:
        return None
    index = int(digits[0]) if digits else 0
    kind = _kind(rest)
    if kind is None:
        return None
    space = (
        "view" if rest & VIEW_SPACE and kind in ("light_direction", "light_position") else "world"
    )
    toward = True if kind == "light_direction" and rest & _TO else None
    inverse = kind == "viewport_size" and bool(rest & _INVERSE)
    return Role(kind, index, space, toward, inverse)


def names_filter_weights(name: str) -> bool:
    """Whether `name` is a filter's weights: `SampleWeights`, `TapWeights`, `g_BlurKernel`
    (a weight or kernel word, with at most the words of a filter beside it).

    >>> names_filter_weights("SampleWeights"), names_filter_weights("BoneWeights")
    (True, False)
    """
    rest = frozenset(w for w in strip_prefixes(words(name)) if not w.isdigit())
    return bool(rest & _WEIGHTS) and rest <= _WEIGHTS | _FILTER


def _kind(rest: frozenset[str]) -> str | None:
    """The role kind of a name's words (prefixes and digits removed), first rule first."""
    if rest & AMBIENT and rest <= AMBIENT | COLOR | LIGHT | INTENSITY | MATERIAL:
        return "ambient"
    if rest & POWER and rest <= POWER | SPECULAR | MATERIAL and not rest & LIGHT:
        return "specular_power"
    if rest & LIGHT:
        return _light_kind(rest - LIGHT)
    if rest & EYE and rest - EYE <= POSITION | WORLD_SPACE | _SPACE:
        return "eye_position"
    if "view" in rest and rest & POSITION and rest - {"view"} <= POSITION:
        return "eye_position"  # ViewPos, vViewPosition: where the view is from
    if rest & SPECULAR and rest <= SPECULAR | COLOR | INTENSITY | MATERIAL:
        return "specular_color"
    sized = rest & (SIZE | {"resolution", "res"})
    if rest & VIEWPORT and sized and rest <= VIEWPORT | SIZE | _INVERSE:
        return "viewport_size"
    if rest & (MATERIAL | {"diffuse"}) and rest <= MATERIAL | COLOR:
        return "diffuse_color"  # the surface's own colour: DiffuseColor, MaterialDiffuse
    if rest & COLOR - {"diffuse"} and not rest & _EMITTED:
        return "color"  # FogColor, OutlineColor, ColorA: a colour of something
    return None


def _light_kind(others: frozenset[str]) -> str | None:
    if others & (DIRECTION | _TO):
        return "light_direction" if others <= DIRECTION | _TO | _SPACE else None
    if others & POSITION:
        return "light_position" if others <= POSITION | _SPACE else None
    if others & RANGE:
        return "light_range" if others <= RANGE else None
    if others & SPECULAR:
        return "specular_color" if others <= SPECULAR | COLOR | INTENSITY else None
    if others and others <= COLOR | INTENSITY:
        return "light_color"
    return None


def texture_role_of(name: str) -> str | None:
    """What a texture's (or its sampler's) name says it holds: 'normal', 'height',
    'environment', 'specular', 'ramp', 'color', or None when it says nothing of that.

    >>> texture_role_of("NormalMap"), texture_role_of("g_txHeight"), texture_role_of("xTexture")
    ('normal', 'height', 'color')
    """
    ws = frozenset(strip_prefixes(words(name))) - _TEXTURE_FILLER
    for role, group in TEXTURE_ROLES:
        if ws & group:
            return role
    return None
