"""D3D9's point states, read once for the GLSL, the GL runtime and the reference renderer.

A pass's PointSpriteEnable, PointSize, PointSize_Min, PointSize_Max, PointScaleEnable and
PointScale_A/B/C become one `PointStates` with D3D9's defaults (sprites off, size 1, clamped to
[1, 64], scaling off). A point's size in pixels is the vertex shader's PSIZE output, or PointSize
when it writes none, clamped to [PointSize_Min, PointSize_Max], as D3D9 sizes a point a vertex
shader made. D3D9's distance scaling (size * sqrt(1 / (A + B d + C d^2)) times the viewport
height) belongs to its fixed-function vertex processing, which no fxcompat pass runs: a pass has
a vertex shader, or none, and then its positions are already in clip space, which D3D9 never
scales either. So the scale states change nothing, as on D3D9, and the translation says so.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from fxcompat.diagnostics import Code, DiagnosticSink
from fxcompat.effect.model import Pass, Reference
from fxcompat.records import record

if TYPE_CHECKING:
    from fxcompat.glsl.interface import Interface

# D3D9's defaults: D3DRS_POINTSIZE, _POINTSIZE_MIN, _POINTSIZE_MAX (XNA's RenderState too).
DEFAULT_SIZE, DEFAULT_MIN, DEFAULT_MAX = 1.0, 1.0, 64.0
_FLOAT_STATES = {"PointSize": DEFAULT_SIZE, "PointSize_Min": DEFAULT_MIN,
                 "PointSize_Max": DEFAULT_MAX, "PointScale_A": 1.0, "PointScale_B": 0.0,
                 "PointScale_C": 0.0}  # fmt: skip


@record(frozen=True, slots=True)
class PointStates:
    # One pass's point states. sprite: PointSpriteEnable as the pass sets it, None when it
    # leaves it to the device (the host program: XNA's particle systems set it in C#); size:
    # PointSize, the size of a point whose vertex shader writes no PSIZE; size_min, size_max:
    # the clamp; scale: PointScaleEnable and PointScale_A/B/C, which change nothing here.
    sprite: bool | None = None
    size: float = DEFAULT_SIZE
    size_min: float = DEFAULT_MIN
    size_max: float = DEFAULT_MAX
    scale: bool = False
    scale_abc: tuple[float, float, float] = (1.0, 0.0, 0.0)
    # Whether the pass names a state that only points use (sprites on, or a size).
    draws_points: bool = False

    def clamp(self, size: float) -> float:
        """A size clamped as D3D9 clamps it: at least size_min, then at most size_max."""
        return min(max(size, self.size_min), self.size_max)

    def sprites(self, device: bool) -> bool:
        """Whether points are drawn as sprites: the pass's PointSpriteEnable, else `device`'s."""
        return device if self.sprite is None else self.sprite


def point_states(p: Pass, sink: DiagnosticSink | None = None) -> PointStates:
    """The pass's point states; a value bound to a parameter keeps the default (warned)."""
    values: dict[str, float] = dict(_FLOAT_STATES)
    flags: dict[str, bool | None] = {"PointSpriteEnable": None, "PointScaleEnable": False}
    for name in [*values, *flags]:
        state = p.state(name)
        if state is None:
            continue
        if isinstance(state.value, Reference):
            if sink is not None:
                message = f"render state {state.name!r} bound to a parameter is not applied yet"
                sink.warn(Code.UNSUPPORTED, message, state.span)
            continue
        if name in flags:
            flags[name] = state.value is True
        elif isinstance(state.value, int | float):
            values[name] = float(state.value)
    sprite = flags["PointSpriteEnable"]
    return PointStates(
        sprite=sprite,
        size=values["PointSize"],
        size_min=values["PointSize_Min"],
        size_max=values["PointSize_Max"],
        scale=flags["PointScaleEnable"] is True,
        scale_abc=(values["PointScale_A"], values["PointScale_B"], values["PointScale_C"]),
        draws_points=sprite is True or p.state("PointSize") is not None,
    )


def point_notes(interface: Interface, p: Pass) -> list[str]:
    """The adaptations a pass that draws points gets, in the translation's report."""
    if not interface.point_pass:
        return []
    low, high = interface.point_size_range
    notes = []
    if interface.writes_point_size:
        notes.append(
            f"the vertex shader's PSIZE is gl_PointSize (GL_PROGRAM_POINT_SIZE), clamped to "
            f"PointSize_Min..PointSize_Max = {low:g}..{high:g} pixels as D3D9 clamps it"
        )
    if interface.reads_sprite_coord:
        notes.append(
            "the pixel shader's TEXCOORD0 is gl_PointCoord while point sprites are drawn "
            "(uniform fx_point_sprite), with (0, 0) the sprite's top-left as in D3D"
        )
    notes.append(
        "points are clipped against a view widened by the largest point's half size "
        "(uniform fx_point_clip), so a sprite whose centre is off-screen draws its visible "
        "part as in D3D9 (GL would drop it)"
    )
    if point_states(p).scale:
        notes.append(
            "PointScaleEnable = true changes nothing: D3D9 scales point sizes by distance in "
            "its fixed-function vertex processing only, and this pass has a vertex shader "
            "(or none: clip-space positions, which D3D9 does not scale either)"
        )
    return notes
