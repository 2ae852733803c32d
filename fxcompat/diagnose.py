"""Why a render shows nothing: the likely cause of an empty or one-colour image, in words.

`meaningful(image, clear)` is the one definition of an image worth looking at: it covers at
least 1 % of the pixels (a pixel is covered when its colour is not the clear colour) and its
covered pixels have at least 8 distinct colours. For an image that is not, `explain_empty`
finds what stopped it, drawing the scene again with the reference renderer at a small size
with one thing changed at a time and keeping each change that draws more: a zero matrix the
vertex shader's POSITION depends on (found by setting it to the identity), every primitive
outside the view (from the clip-space positions: behind the camera, to one side, nearer than
the near plane or beyond the far one), every triangle culled by the pass's CullMode, colour
writes off, a depth or stencil test that rejects every pixel, blending with alpha 0, every
texture sampled unset or black, a zero parameter that leaves the shading flat (a light's
direction or colour), and last a pixel shader whose colour is the same everywhere. Each cause
is a warning E0004 located at what to change. It never touches GL: the reference renderer
is the oracle, so it runs where the image came from either renderer.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Sequence
from dataclasses import replace
from typing import Any

import numpy as np
import numpy.typing as npt

from fxcompat.content import MeshData, TextureData
from fxcompat.content.textures import make_texture
from fxcompat.diagnostics import Code, Diagnostic, DiagnosticSink, warning
from fxcompat.effect.model import Pass
from fxcompat.records import record
from fxcompat.reference import raster, reference_target
from fxcompat.reference.pipeline import PassRenderer, Renderer
from fxcompat.runtime.effect import Effect, EffectParameter, EffectPass
from fxcompat.runtime.states import PassStates
from fxcompat.source import Span
from fxcompat.types import Array, Matrix, Scalar, Texture, Vector

__all__ = [
    "MIN_COLOURS",
    "MIN_COVERAGE",
    "explain_empty",
    "image_score",
    "looks_empty",
    "meaningful",
]

MIN_COVERAGE = 0.01  # share of pixels not the clear colour
MIN_COLOURS = 8  # distinct colours among them
PROBE_SIDE = 96  # the longer side of the reference images drawn to test a cause
SENTINEL = -1234.5  # what a probe target clears to: a pixel still holding it was not drawn
MAX_TRIED_PARAMETERS = 16  # zero parameters tried, the light-like ones first
ALL_CHANNELS = ((True,) * 4,) * 4
Image = npt.NDArray[Any]
RGBA = tuple[float, float, float, float]


# ---- what counts as drawn ---------------------------------------------------------------------


def image_score(image: Image, clear: Sequence[float]) -> tuple[float, int]:
    """(share of pixels covered, distinct colours among them) of an (h, w, 4) RGBA image,
    uint8 or float (clamped to [0, 1] and rounded to 8 bits, as an RGBA8 target stores it);
    covered means a colour (RGB, alpha aside) other than `clear`'s."""
    rgb = _rgb8(np.asarray(image))
    covered = _covered(rgb, clear)
    shown = rgb[covered].astype(np.int64)
    packed = (shown[:, 0] << 16) | (shown[:, 1] << 8) | shown[:, 2]
    return float(covered.mean()), int(np.unique(packed).size)


def _covered(rgb: npt.NDArray[np.uint8], clear: Sequence[float]) -> npt.NDArray[np.bool_]:
    """Where an 8-bit RGB image differs from the clear colour."""
    background = np.rint(np.clip(np.asarray(clear[:3], np.float64), 0, 1) * 255)
    covered: npt.NDArray[np.bool_] = np.any(rgb != background.astype(np.uint8), axis=2)
    return covered


def meaningful(image: Image, clear: Sequence[float]) -> bool:
    """Whether `image` shows something: covers MIN_COVERAGE of the pixels with MIN_COLOURS
    distinct colours (see `image_score`).

    >>> blank = np.zeros((10, 10, 4), np.uint8)
    >>> meaningful(blank, (0, 0, 0, 1))
    False
    """
    coverage, colours = image_score(image, clear)
    return coverage >= MIN_COVERAGE and colours >= MIN_COLOURS


def looks_empty(image: Image, clear: Sequence[float]) -> bool:
    """Whether `image` shows next to nothing: under MIN_COVERAGE of its pixels covered, or
    every covered pixel one flat colour. (An image between that and `meaningful`, a few
    colours, is a real if plain result and is not diagnosed.)"""
    # Run after every render: two linear passes, where `image_score`'s count of colours
    # sorts every covered pixel (most of a 2048² render's own time).
    rgb = _rgb8(np.asarray(image))
    covered = _covered(rgb, clear)
    if covered.mean() < MIN_COVERAGE:
        return True
    shown = rgb[covered]
    return bool(np.all(shown == shown[0]))


def _rgb8(image: Image) -> npt.NDArray[np.uint8]:
    rgb = image[..., :3]
    if rgb.dtype == np.uint8:
        return rgb
    return np.rint(np.clip(np.nan_to_num(rgb.astype(np.float64)), 0, 1) * 255).astype(np.uint8)


# ---- the probe: the scene drawn again by the reference renderer with changes ----------------


@record
class _Changes:
    # What the probe draws differently from the scene: states turned off for every pass.
    cull: bool = False
    colour_writes: bool = False
    depth: bool = False
    stencil: bool = False
    blend: bool = False

    def states(self, states: PassStates, raw: bool) -> PassStates:
        """The pass's states with the changes; `raw`: also unblended with every channel
        written, so the target holds the pixel shader's colours."""
        changes: dict[str, Any] = {}
        if self.cull:
            changes["cull"] = None
        if self.colour_writes or raw:
            changes["color_masks"] = ALL_CHANNELS
        if self.depth:
            changes["depth_test"] = False
        if self.stencil:
            changes["stencil"] = None
        if self.blend or raw:
            changes["blend"] = False
        return replace(states, **changes)


class _Probe:
    """The scene, drawn again small by the reference renderer: a copy of the effect whose
    values may be changed, the meshes, the clear colour and the state changes so far."""

    def __init__(self, effect: Effect, meshes: Sequence[MeshData], image: Image, clear: RGBA):
        self.effect = _copy(effect)
        self.meshes = list(meshes)
        height, width = np.asarray(image).shape[:2]
        scale = min(1.0, PROBE_SIDE / max(width, height))
        self.size = (max(1, round(width * scale)), max(1, round(height * scale)))
        self.clear = clear
        self.changes = _Changes()

    def passes(self) -> Iterator[tuple[EffectPass, PassRenderer]]:
        renderer = Renderer(self.effect, self.size, np.float64, DiagnosticSink())
        for effect_pass, drawn in zip(
            self.effect.current_technique.passes, renderer.passes(), strict=False
        ):
            assert isinstance(effect_pass, EffectPass)
            yield effect_pass, drawn

    def image(self, changes: _Changes | None = None, *, raw: bool = False) -> Image:
        """The probe's RGBA8 image (`raw`: float, unblended, cleared to SENTINEL)."""
        changes = changes or self.changes
        clear = (SENTINEL,) * 4 if raw else self.clear
        target = reference_target(self.size, clear, rgba8=not raw)
        with np.errstate(all="ignore"):
            for mesh in self.meshes:
                for _, drawn in self.passes():
                    drawn.states = changes.states(drawn.states, raw)
                    drawn.draw(mesh, target)
        return target.image()

    def colours(self) -> Image:
        """(k, 4) the colours the pixel shaders write at the pixels they reach."""
        image = self.image(raw=True)
        drawn: Image = image[image[..., 0] != SENTINEL]
        return drawn

    def score(self, changes: _Changes | None = None) -> tuple[float, int]:
        return image_score(self.image(changes), self.clear)

    def helps(self, before: tuple[float, int], changes: _Changes | None = None) -> bool:
        """Whether the probe with `changes` (else as it is now) draws more than `before`."""
        after = self.score(changes)
        return after[0] > before[0] or after[1] > before[1]


def _copy(effect: Effect) -> Effect:
    twin = effect.clone()
    twin.current_technique = twin.techniques[effect.current_technique.name]
    twin.scissor_rectangle = effect.scissor_rectangle
    return twin


# ---- the explanation --------------------------------------------------------------------------


def explain_empty(
    effect: Effect, meshes: Sequence[MeshData], image: Image, clear: Sequence[float]
) -> list[Diagnostic]:
    """Why `image` (the meshes drawn with the effect's current technique and values onto
    `clear`) shows nothing, as warnings E0004; none when it is `meaningful`.

    Args:
        effect: the effect as it drew (its values are read, not changed).
        meshes: the meshes drawn, as drawn (the effect's transforms are the last one's).
        image: (h, w, 4) RGBA, uint8 or float, row 0 the top.
        clear: the RGBA the target was cleared to, in [0, 1].

    Returns:
        The causes found, in the order to fix them; one saying no cause was found when none
        was, and one saying the reference renderer draws the scene when it does.
    """
    if meaningful(image, clear):
        return []
    probe = _Probe(effect, meshes, image, _rgba(clear))
    if meaningful(probe.image(), probe.clear):
        coverage, colours = image_score(image, clear)
        return [
            warning(
                Code.NOTHING_DRAWN,
                f"the image covers {coverage:.1%} of the pixels with {colours} colours, but "
                "the reference renderer draws the same scene: the two renderers disagree "
                "here (please report it)",
            )
        ]
    found = _transform_causes(probe)
    clipped, everything = _clipping_causes(probe)
    found += clipped
    if everything:
        return found  # nothing later can draw what lies outside the view
    found += _culling_causes(probe)
    for step in (_state_causes, _texture_causes, _parameter_causes, _constant_colour):
        if meaningful(probe.image(), probe.clear):
            break
        found += step(probe)
    return found or [_no_cause(image, clear)]


def _rgba(clear: Sequence[float]) -> RGBA:
    """The clear colour as four floats (alpha 1 when only RGB is given)."""
    values = [float(c) for c in clear[:4]]
    values += [1.0] * (4 - len(values))
    return (values[0], values[1], values[2], values[3])


def _no_cause(image: Image, clear: Sequence[float]) -> Diagnostic:
    coverage, colours = image_score(image, clear)
    return warning(
        Code.NOTHING_DRAWN,
        f"nothing meaningful was drawn ({coverage:.1%} of the pixels covered, {colours} "
        "colours) and no single cause was found: check the transforms, the camera and the "
        "parameters the shaders read",
    )


# ---- the position transform -------------------------------------------------------------------


def _transform_causes(probe: _Probe) -> list[Diagnostic]:
    """Zero matrices the vertex shaders' POSITION depends on: each set to the identity (in
    the probe, so the search goes on) where that moves the clip-space positions."""
    found = []
    for parameter in _zero(probe.effect, lambda t: _matrix_of(t) is not None):
        before = _positions(probe)
        value = parameter.value
        parameter.set_value(_identity(parameter.type))
        after = _positions(probe)
        if all(np.array_equal(a, b, equal_nan=True) for a, b in zip(before, after, strict=True)):
            parameter.set_value(value)
            continue
        found.append(
            warning(
                Code.NOTHING_DRAWN,
                f"the position transform is zero: {parameter.name!r} ({parameter.type}) is all "
                "zeros, and the vertex shader's POSITION depends on it, so every vertex lands "
                "on one point; set it (World, View and Projection, or their product)",
                parameter.declaration.span,
            )
        )
    return found


def _positions(probe: _Probe) -> list[npt.NDArray[np.float64]]:
    """The clip-space positions (V, 4) of every mesh in every pass."""
    found = []
    with np.errstate(all="ignore"):
        for mesh in probe.meshes:
            for _, drawn in probe.passes():
                found.append(drawn.vertex_stage(mesh)[0])
    return found


def _matrix_of(t: Any) -> Matrix | None:
    element = t.element if isinstance(t, Array) else t
    return element if isinstance(element, Matrix) else None


def _identity(t: Any) -> npt.NDArray[np.float64]:
    matrix = _matrix_of(t)
    assert matrix is not None
    one = np.eye(matrix.rows, matrix.cols)
    return np.tile(one, (t.length, 1, 1)) if isinstance(t, Array) else one


def _zero(effect: Effect, kind: Callable[[Any], bool]) -> list[EffectParameter]:
    """The float parameters of `kind` whose value is all zeros."""
    found = []
    for parameter in effect.parameters:
        t = parameter.type
        if isinstance(t, Texture) or not kind(t):
            continue
        value = np.asarray(parameter.value, dtype=object)
        try:
            zero = not np.any(np.asarray(value, np.float64))
        except (TypeError, ValueError):  # a struct: not tried
            continue
        if zero:
            found.append(parameter)
    return found


# ---- clipping and culling ---------------------------------------------------------------------

# How a primitive is wholly outside the view, tested in this order on clip-space (x, y, z, w):
# the reason, then a test true at a vertex outside that way.
_OUTSIDE: tuple[tuple[str, Callable[[npt.NDArray[np.float64]], npt.NDArray[np.bool_]]], ...] = (
    ("not finite", lambda c: ~np.all(np.isfinite(c), axis=-1)),
    ("behind", lambda c: c[..., 3] <= 0),
    ("left", lambda c: c[..., 0] < -c[..., 3]),
    ("right", lambda c: c[..., 0] > c[..., 3]),
    ("above", lambda c: c[..., 1] > c[..., 3]),
    ("below", lambda c: c[..., 1] < -c[..., 3]),
    ("near", lambda c: c[..., 2] < 0),
    ("far", lambda c: c[..., 2] > c[..., 3]),
)
_SAID = {
    "not finite": "have a NaN or infinite position",
    "behind": "are behind the camera (clip-space w <= 0)",
    "left": "are left of the view (x < -w)",
    "right": "are right of the view (x > w)",
    "above": "are above the view (y > w)",
    "below": "are below the view (y < -w)",
    "near": "are nearer than the near plane (depth z/w < 0)",
    "far": "are beyond the far plane (depth z/w > 1)",
}
_FIX = {
    "not finite": "a parameter the position depends on is NaN or infinite",
    "behind": "the camera looks away from the model, or View and Projection are swapped",
    "left": "aim the camera at the model, or move the model into view",
    "near": "move the camera back, or bring the near plane closer",
    "far": "move the camera closer, or push the far plane out",
}


def _clipping_causes(probe: _Probe) -> tuple[list[Diagnostic], bool]:
    """Each mesh whose every primitive a pass puts wholly outside the view, and why (from the
    clip-space positions); and whether that is so for every mesh in every pass."""
    found = []
    draws = 0
    with np.errstate(all="ignore"):
        for mesh in probe.meshes:
            for effect_pass, drawn in probe.passes():
                draws += 1
                clip = drawn.vertex_stage(mesh)[0]
                corners = clip[:, None] if mesh.primitive == "points" else clip[mesh.faces]
                reasons = _outside(corners)
                if reasons is not None:
                    found.append(_clipped(effect_pass, reasons, mesh))
    return found, len(found) == draws


def _outside(corners: npt.NDArray[np.float64]) -> dict[str, int] | None:
    """For (P, k, 4) primitives, how many are outside each way (the first way each is), or
    None when some primitive is not wholly outside."""
    left = np.ones(len(corners), dtype=bool)
    counts: dict[str, int] = {}
    for reason, test in _OUTSIDE:
        out = left & np.all(test(corners), axis=1)
        if out.any():
            counts[reason] = int(out.sum())
        left &= ~out
    return None if left.any() or not counts else counts


def _clipped(effect_pass: EffectPass, reasons: dict[str, int], mesh: MeshData) -> Diagnostic:
    what = "points" if mesh.primitive == "points" else "triangles"
    total = sum(reasons.values())
    if len(reasons) == 1:
        (reason,) = reasons
        fix = _FIX.get(reason, _FIX["left"])
        head = f"all {total} {what} of {mesh.name!r} {_SAID[reason]}"
        message = f"every vertex is clipped: {head}, so nothing is drawn; {fix}"
    else:
        parts = ", ".join(f"{n} {_SAID[r]}" for r, n in reasons.items())
        message = f"every vertex is clipped: of the {total} {what} of {mesh.name!r}, {parts}"
    shader = effect_pass.model.vertex
    return warning(Code.NOTHING_DRAWN, message, shader.span if shader else effect_pass.model.span)


def _culling_causes(probe: _Probe) -> list[Diagnostic]:
    """Passes whose CullMode culls every triangle that would otherwise be drawn."""
    found: list[tuple[Pass, Diagnostic]] = []
    with np.errstate(all="ignore"):
        for mesh in probe.meshes:
            if mesh.primitive == "points":
                continue
            for effect_pass, drawn in probe.passes():
                if drawn.states.cull is None or effect_pass.model in [p for p, _ in found]:
                    continue
                clip = drawn.vertex_stage(mesh)[0]
                left = raster.clip_triangles(clip, mesh.faces)
                offset = drawn.renderer.pixel_offset
                kept = raster.setup(*left, probe.size, drawn.states.cull, offset)
                if len(kept.source) == 0 and len(raster.setup(*left, probe.size, None).source):
                    found.append((effect_pass.model, _culled(effect_pass.model)))
    if found:
        probe.changes.cull = True
    return [d for _, d in found]


def _culled(model: Pass) -> Diagnostic:
    state = model.state("CullMode")
    written = state.text if state is not None else "CCW"
    shown = written if state is not None else "CCW (D3D's default: the pass does not set it)"
    other = "CW" if written.strip().upper() != "CW" else "CCW"
    return warning(
        Code.NOTHING_DRAWN,
        f"CullMode = {shown} culled every triangle in pass {model.name!r}; the mesh winds "
        f"the other way: set CullMode = {other} (or None), or reverse the mesh's faces",
        state.span if state is not None else model.span,
    )


# ---- render states ----------------------------------------------------------------------------


def _state_causes(probe: _Probe) -> list[Diagnostic]:
    """Colour writes off, depth or stencil tests that reject every pixel, and blending with
    alpha 0: with no pixel covered, each turned off in the probe where that covers some,
    and named."""
    if probe.score()[0] > 0:
        return []  # these stop every pixel; some are drawn
    found = []
    checks: list[tuple[str, list[Pass], Callable[[Pass], Diagnostic]]] = [
        (
            "colour_writes",
            _passes_with(probe, lambda s: not any(s.color_masks[0])),
            _colour_writes_off,
        ),
        ("depth", _passes_with(probe, lambda s: s.depth_test), _depth_rejects),
        ("stencil", _passes_with(probe, lambda s: s.stencil is not None), _stencil_rejects),
    ]
    for field, passes, explain in checks:
        if passes and _try(probe, field):
            found += [explain(m) for m in passes]
    blended = _passes_with(probe, lambda s: s.blend)
    if blended and _transparent(probe) and _try(probe, "blend"):
        found += [_blended_away(m) for m in blended]
    return found


def _passes_with(probe: _Probe, test: Callable[[PassStates], bool]) -> list[Pass]:
    return [p.model for p, drawn in probe.passes() if test(drawn.states)]


def _try(probe: _Probe, field: str) -> bool:
    """Whether turning `field` off covers pixels where none are; if so it stays off."""
    changed = replace(probe.changes, **{field: True})
    if probe.score()[0] > 0 or probe.score(changed)[0] == 0:
        return False
    probe.changes = changed
    return True


def _transparent(probe: _Probe) -> bool:
    colours = probe.colours()
    return bool(len(colours)) and not np.any(colours[:, 3] > 0)


def _state_span(model: Pass, *names: str) -> Span:
    for name in names:
        state = model.state(name)
        if state is not None:
            return state.span
    return model.span


def _written(model: Pass, name: str, default: str) -> str:
    state = model.state(name)
    return state.text if state is not None else default


def _colour_writes_off(model: Pass) -> Diagnostic:
    value = _written(model, "ColorWriteEnable", "0")
    return warning(
        Code.NOTHING_DRAWN,
        f"ColorWriteEnable = {value} in pass {model.name!r}: it writes no colour channel; "
        "set ColorWriteEnable = Red | Green | Blue | Alpha (or remove it)",
        _state_span(model, "ColorWriteEnable"),
    )


def _depth_rejects(model: Pass) -> Diagnostic:
    func = _written(model, "ZFunc", "LessEqual")
    return warning(
        Code.NOTHING_DRAWN,
        f"the depth test rejects every pixel in pass {model.name!r} (ZFunc = {func}; the "
        "depth buffer clears to 1, the far plane): use ZFunc = LessEqual, or ZEnable = false",
        _state_span(model, "ZFunc", "ZEnable"),
    )


def _stencil_rejects(model: Pass) -> Diagnostic:
    func = _written(model, "StencilFunc", "Always")
    ref = _written(model, "StencilRef", "0")
    return warning(
        Code.NOTHING_DRAWN,
        f"the stencil test rejects every pixel in pass {model.name!r} (StencilFunc = {func}, "
        f"StencilRef = {ref}; the stencil buffer clears to 0 and no earlier pass wrote it)",
        _state_span(model, "StencilFunc", "StencilEnable"),
    )


def _blended_away(model: Pass) -> Diagnostic:
    source = _written(model, "SrcBlend", "One")
    return warning(
        Code.NOTHING_DRAWN,
        f"fully transparent: the pixel shader writes alpha 0 at every pixel and pass "
        f"{model.name!r} blends (AlphaBlendEnable = true, SrcBlend = {source}), so nothing "
        "shows; check the alpha the shader outputs (a texture's alpha, an Alpha parameter)",
        _state_span(model, "AlphaBlendEnable", "SrcBlend"),
    )


# ---- textures and parameters ------------------------------------------------------------------


def _texture_causes(probe: _Probe) -> list[Diagnostic]:
    """Every texture the passes sample unset or black: each given a placeholder in the
    probe, named if that draws more."""
    sampled: dict[str, str] = {}
    for effect_pass, _ in probe.passes():
        for binding in effect_pass.glsl.interface.samplers:
            sampled.setdefault(binding.texture or binding.sampler, binding.dimension)
    states = {name: _texture_state(probe.effect.parameters[name]) for name in sampled
              if name in probe.effect.parameters}  # fmt: skip
    if not states or any(state is None for state in states.values()):
        return []
    before = probe.score()
    for name, dimension in sampled.items():
        if name in probe.effect.parameters:
            probe.effect.parameters[name].set_value(_placeholder(dimension))
    if not probe.helps(before):
        return []
    names = ", ".join(f"{name!r} ({state})" for name, state in states.items())
    first = probe.effect.parameters[next(iter(states))]
    return [
        warning(
            Code.NOTHING_DRAWN,
            f"every texture the pass samples is unset or black, so each reads black: {names}; "
            "set them (--texture NAME=PATH, or [textures] in a scene)",
            first.declaration.span,
        )
    ]


def _texture_state(parameter: EffectParameter) -> str | None:
    """'unset' or 'all black' for a texture that samples black, else None."""
    value = parameter.value
    if value is None:
        return "unset"
    if isinstance(value, TextureData) and not np.any(value.levels[0][..., :3]):
        return "all black"
    return None


def _placeholder(dimension: str) -> TextureData:
    """A texture with a colour gradient and a checker, so whatever reads it varies."""
    side = 16
    y, x = np.mgrid[0:side, 0:side]
    checker = ((x // 4 + y // 4) % 2) * 64
    rgba = np.stack([x * 12 + checker, y * 12 + checker, 255 - x * 8, np.full_like(x, 255)], -1)
    face = np.clip(rgba, 0, 255).astype(np.uint8)
    pixels = {"1D": face[:1], "2D": face, "3D": np.stack([face] * 4), "CUBE": np.stack([face] * 6)}
    return make_texture(pixels[dimension], dimension, name="placeholder")


_LIGHT_WORDS = ("light", "dir", "diffuse", "color", "colour", "intensity", "ambient")


def _parameter_causes(probe: _Probe) -> list[Diagnostic]:
    """Zero scalar and vector parameters that leave the image flat: each set to a unit value
    in the probe, named if that gives more colours (a light's direction or colour first)."""
    candidates = _zero(probe.effect, lambda t: isinstance(t, Scalar | Vector) and t.kind.is_float)
    candidates.sort(key=lambda p: not any(w in p.name.lower() for w in _LIGHT_WORDS))
    found = []
    for parameter in candidates[:MAX_TRIED_PARAMETERS]:
        before = probe.score()
        if before[0] >= MIN_COVERAGE and before[1] >= MIN_COLOURS:
            break  # meaningful now: the rest are not needed
        value = parameter.value
        parameter.set_value(_unit(parameter.type))
        if probe.helps(before):
            found.append(_zero_parameter(parameter))
        else:
            parameter.set_value(value)
    return found


def _unit(t: Scalar | Vector) -> Any:
    """A value that lights: 1 for a scalar, a unit diagonal direction (alpha 1) for a vector."""
    if isinstance(t, Scalar):
        return 1.0
    diagonal = np.full(min(t.size, 3), 1 / np.sqrt(min(t.size, 3)))
    return np.concatenate([diagonal, np.ones(t.size - len(diagonal))])


def _zero_parameter(parameter: EffectParameter) -> Diagnostic:
    name = parameter.name
    lowered = name.lower()
    if "light" in lowered or "dir" in lowered:
        role = "a direction" if "dir" in lowered else "a colour"
        message = (
            f"unlit: the light parameter {name!r} is zero, so every pixel gets one colour; "
            f"set it ({role})"
        )
    else:
        message = (
            f"{name!r} is zero and the image is one flat colour; with it set the shading varies"
        )
    return warning(Code.NOTHING_DRAWN, message, parameter.declaration.span)


def _constant_colour(probe: _Probe) -> list[Diagnostic]:
    """A pixel shader that writes one colour at every pixel it reaches."""
    colours = probe.colours()
    if not len(colours) or len(np.unique(np.round(colours, 3), axis=0)) != 1:
        return []
    rgba = ", ".join(f"{c:.3g}" for c in colours[0])
    same = np.allclose(np.clip(colours[0, :3], 0, 1), probe.clear[:3], atol=0.5 / 255)
    tail = " — the clear colour, so nothing shows" if same else ""
    first = next(iter(probe.passes()))[0].model
    shader = first.pixel
    return [
        warning(
            Code.NOTHING_DRAWN,
            f"the colour output is constant: every pixel drawn is ({rgba}){tail}; the pixel "
            "shader's colour depends on nothing that varies across the model",
            shader.span if shader else first.span,
        )
    ]
