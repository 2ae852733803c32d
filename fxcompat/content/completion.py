"""Completing a mesh for an effect: the vertex channels its vertex shader reads and the mesh
lacks, filled with values that draw the model as it is, each said in a note.

A dropped-in effect often reads more than a plain model carries: a second UV set, a second
colour, a morph target, skinning indices and weights, a point size, hardware instancing's
per-instance transform. `complete_inputs` fills each of those with the value that changes
nothing about the model: copies of the first UV set and colour, the morph target at rest (the
index-0 channel), the bind pose (bone 0, weight 1), one identity instance. What the draw makes
itself (generated normals, tangent frames, white vertex colour) is left to
`build_vertex_channels` and only noted. A channel no rule fills (FOG, DEPTH, TESSFACTOR,
SAMPLE, POSITIONT) stays missing, and the draw reports it as ever: a located E0100. The preview
rig calls this only when not strict; `build_vertex_channels` itself never guesses.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import Protocol

import numpy as np
from numpy.typing import NDArray

from fxcompat.content.mesh import MeshData, build_vertex_channels
from fxcompat.diagnostics import FxError
from fxcompat.records import record
from fxcompat.semantics import VERTEX_SYSTEM_VALUES, split_semantic, vertex_channel

F32 = NDArray[np.float32]

__all__ = ["POINT_SIZE", "InputLike", "VertexInput", "complete_inputs", "planar_uvs"]

POINT_SIZE = 8.0  # pixels: a PSIZE the mesh lacks (large enough to see a point list by)
# Usages whose inputs, four floats each at consecutive indices, are read as the rows of a
# per-instance transform (XNA's instancing sample: float4 rows at TEXCOORD1-4 or BLENDWEIGHT).
_ROW_USAGES = ("TEXCOORD", "BLENDWEIGHT")
_ROW_RUNS = (3, 4)  # a 4x3 affine transform or a full 4x4
_MORPH_USAGES = ("POSITION", "NORMAL", "TANGENT", "BINORMAL")
_MEANING_AT_REST = {
    "POSITION": "the morph target at rest",
    "NORMAL": "the morph target's normals at rest",
    "TANGENT": "the morph target's tangents at rest",
    "BINORMAL": "the morph target's binormals at rest",
}


class InputLike(Protocol):
    # What a vertex input is, as `glsl.interface.Attribute` has it: its semantic, the floats
    # it reads in all, and the vertex-stream elements (locations) it takes.
    @property
    def semantic(self) -> str: ...
    @property
    def components(self) -> int: ...
    @property
    def elements(self) -> int: ...


@record(frozen=True, slots=True)
class VertexInput:
    # One vertex-shader input: its semantic, the floats it reads in all (a float2 2, a
    # float4x4 16) and the vertex-stream elements it takes (a matrix: one per register, so a
    # column_major float4x4 takes 4; a vector 1). A pass's `interface.attributes` serve too.
    semantic: str
    components: int = 4
    elements: int = 1


@record(frozen=True, slots=True)
class _Wanted:
    name: str  # the channel, normalized (SV_Position is POSITION0)
    width: int  # floats per element
    elements: int

    @property
    def usage(self) -> str:
        return split_semantic(self.name)[0]

    @property
    def index(self) -> int:
        return split_semantic(self.name)[1]


def complete_inputs(
    mesh: MeshData, inputs: Iterable[str | InputLike]
) -> tuple[MeshData, list[str]]:
    """`mesh` with every channel `inputs` read and it lacks filled in, and one note per fill.

    The rules (docs/content.md has them as a table): TEXCOORD0 a planar projection when the
    mesh has no UV set (tangent frames need one too); TEXCOORD1-15 from TEXCOORD0; COLOR1-15
    from COLOR0 (white without vertex colours); POSITIONn, NORMALn, TANGENTn, BINORMALn from
    index 0; PSIZE `POINT_SIZE` pixels; BLENDINDICES bone 0 and BLENDWEIGHT (1, 0, 0, 0), the
    bind pose; a matrix input, or three or four float4 inputs at consecutive TEXCOORD or
    BLENDWEIGHT indices, the rows of one identity instance. NORMAL0, TANGENT0, BINORMAL0 and
    COLOR0 the draw makes itself are noted, not filled. Anything else stays missing.

    Args:
        mesh: the mesh to complete.
        inputs: the vertex inputs of the passes drawn: semantics ("TEXCOORD1"; read as one
            vector, so they are never taken for an instance's rows), `VertexInput`s, or a
            pass's `interface.attributes`. An input named twice counts once, at its widest.

    Returns:
        (the completed mesh, the notes): the mesh itself when nothing was filled; each note
        one sentence such as "TEXCOORD1 ← TEXCOORD0 (the mesh has one UV set)".
    """
    wanted = _wanted(inputs)
    rows = _instance_rows([w for w in wanted if not _has(mesh, w)])
    in_rows = {w.name for run in rows for w in run}
    rest = [w for w in wanted if w.name not in in_rows]
    notes: list[str] = []
    uvs = mesh.uvs
    if uvs is None and any(_needs_uvs(mesh, w) for w in rest):
        uvs = planar_uvs(mesh.positions)
        notes.append(
            "TEXCOORD0 ← a planar projection onto the model's two widest axes (the mesh has "
            "no UV set; tangent frames are built from it too)"
        )
    filled = MeshData(
        mesh.positions, mesh.faces, mesh.normals, uvs, mesh.colors, mesh.name,
        mesh.tangents, mesh.binormals, mesh.channels, mesh.primitive,
    )  # fmt: skip
    channels: dict[str, F32] = {}
    for run in rows:
        for j, w in enumerate(run):
            channels[w.name] = _identity_rows(mesh.vertex_count, 1, 4, start=j)[:, 0]
        notes.append(
            f"{run[0].name}-{run[-1].name} ← the rows of one identity instance transform "
            "(the model drawn once, where it is)"
        )
    skin: list[str] = []
    for w in rest:
        note = _made_by_the_draw(filled, w)
        if note is None and not _has(filled, w):
            value, note = _fill(filled, w, projected=uvs is not mesh.uvs)
            if value is None:
                continue  # no rule: the draw reports the missing channel
            channels[w.name] = value
            if w.usage in ("BLENDINDICES", "BLENDWEIGHT") and w.elements == 1:
                skin.append(w.name)
        if note is not None:
            notes.append(note)
    if skin:
        notes.append(_skin_note(skin))
    if not channels and uvs is mesh.uvs:
        return mesh, notes
    completed = MeshData(
        filled.positions, filled.faces, filled.normals, filled.uvs, filled.colors, filled.name,
        filled.tangents, filled.binormals, {**filled.channels, **channels}, filled.primitive,
    )  # fmt: skip
    return completed, notes


def _needs_uvs(mesh: MeshData, w: _Wanted) -> bool:
    """Whether filling `w` takes a UV set: TEXCOORD0 itself, a further set copied from it,
    and tangent frames (TANGENTn, BINORMALn, unless the mesh has index 0's) built from it."""
    if w.elements > 1 or w.usage not in ("TEXCOORD", "TANGENT", "BINORMAL") or _has(mesh, w):
        return False
    return w.usage == "TEXCOORD" or not _has(mesh, _Wanted(f"{w.usage}0", w.width, 1))


def planar_uvs(positions: F32) -> F32:
    """(n, 2) D3D UVs projecting (n, 3) positions onto their two widest axes, one scale for
    both (textures keep their aspect), u along the first axis, v down the second (so the
    top of a y-up model is the top of the image), both in [0, 1]."""
    low, high = positions.min(axis=0), positions.max(axis=0)
    extent = high - low
    axes = np.sort(np.argsort(-extent, kind="stable")[:2])
    scale = float(extent[axes].max()) or 1.0
    u = (positions[:, axes[0]] - low[axes[0]]) / scale
    v = (high[axes[1]] - positions[:, axes[1]]) / scale
    return np.stack([u, v], axis=1).astype(np.float32)


def _wanted(inputs: Iterable[str | InputLike]) -> list[_Wanted]:
    """The inputs by channel, each once at its widest, system values and POSITION0 left out
    (the draw call and every mesh give those)."""
    found: dict[str, _Wanted] = {}
    for item in inputs:
        if isinstance(item, str):
            name, width, elements = vertex_channel(item), 0, 1
        else:
            name, elements = vertex_channel(item.semantic), max(1, int(item.elements))
            width = max(1, min(4, int(item.components) // elements))
        if name in VERTEX_SYSTEM_VALUES or name == "POSITION0":
            continue
        old = found.get(name)
        if old is not None:
            width, elements = max(width, old.width), max(elements, old.elements)
        found[name] = _Wanted(name, width, elements)
    return list(found.values())


def _has(mesh: MeshData, w: _Wanted) -> bool:
    """Whether the draw can feed `w` from `mesh` without a guess of this module's."""
    own = {
        "NORMAL0": True,  # generated by the draw when the file has none
        "COLOR0": True,  # white by XNA's default
        "TEXCOORD0": mesh.uvs is not None,
        "TANGENT0": mesh.uvs is not None or mesh.tangents is not None,
        "BINORMAL0": mesh.uvs is not None or mesh.binormals is not None,
    }
    stored = mesh.channels.get(w.name)
    if w.elements > 1:
        if stored is not None and stored.ndim == 3:
            return bool(stored.shape[1] >= w.elements)
        return all(
            _has(mesh, _Wanted(f"{w.usage}{w.index + j}", w.width, 1)) for j in range(w.elements)
        )
    if stored is not None:
        return stored.ndim == 2
    return own.get(w.name, False)


def _made_by_the_draw(mesh: MeshData, w: _Wanted) -> str | None:
    """The note for a channel the draw itself makes up (not filled here), else None."""
    if w.name == "NORMAL0" and mesh.normals is None and "NORMAL0" not in mesh.channels:
        return "NORMAL0 ← normals generated from the faces (the mesh has none), as XNA does"
    if w.name == "COLOR0" and mesh.colors is None and "COLOR0" not in mesh.channels:
        return "COLOR0 ← white, XNA's default vertex colour (the mesh has none)"
    if w.name in ("TANGENT0", "BINORMAL0") and w.name not in mesh.channels:
        stored = mesh.tangents if w.name == "TANGENT0" else mesh.binormals
        if stored is None and mesh.uvs is not None:
            return f"{w.name} ← tangent frames generated from TEXCOORD0 (the mesh has none)"
    return None


def _fill(mesh: MeshData, w: _Wanted, projected: bool) -> tuple[F32 | None, str | None]:
    """The values for a channel `mesh` lacks and the note saying so (None for the skinning
    channels, noted together); (None, None) when no rule fills it. `projected`: the mesh's
    UV set is the planar projection made for it."""
    n = mesh.vertex_count
    if w.elements > 1:
        shown = f"{w.name} (a matrix over {w.name}-{w.usage}{w.index + w.elements - 1})"
        value = _identity_rows(n, w.elements, w.width)
        return value, f"{shown} ← one identity instance (the model drawn once, where it is)"
    if w.usage == "TEXCOORD":
        reason = "the planar projection" if projected else "the mesh has one UV set"
        return _copy(mesh, "TEXCOORD0"), f"{w.name} ← TEXCOORD0 ({reason})"
    if w.usage == "COLOR":
        if mesh.colors is not None:
            return mesh.colors.copy(), f"{w.name} ← COLOR0 (the mesh has one colour set)"
        white = np.ones((n, 4), np.float32)
        return white, f"{w.name} ← white (the mesh has no vertex colours)"
    if w.usage in _MORPH_USAGES:
        source = _copy(mesh, f"{w.usage}0")
        if source is None:
            return None, None
        made = w.usage == "NORMAL" and mesh.normals is None and "NORMAL0" not in mesh.channels
        shown = "NORMAL0, generated from the faces" if made else f"{w.usage}0"
        return source, f"{w.name} ← {shown} ({_MEANING_AT_REST[w.usage]})"
    if w.usage == "PSIZE":
        size = np.full((n, 1), POINT_SIZE, np.float32)
        return size, f"{w.name} ← {POINT_SIZE:g} pixels (the mesh has no point sizes)"
    if w.usage == "BLENDINDICES":
        return np.zeros((n, 4), np.float32), None
    if w.usage == "BLENDWEIGHT":
        return _identity_rows(n, 1, 4)[:, 0], None
    return None, None


def _copy(mesh: MeshData, semantic: str) -> F32 | None:
    """The index-0 channel the draw would read for `semantic` (generated normals, tangent
    frames), else None when the mesh cannot give it."""
    try:
        return build_vertex_channels(mesh, [semantic])[semantic]
    except FxError:
        return None


def _identity_rows(n: int, elements: int, width: int, start: int = 0) -> F32:
    """(n, elements, width): rows start.. of a 4x4 identity for every vertex."""
    rows = np.eye(4, dtype=np.float32)[start : start + elements, :width]
    return np.ascontiguousarray(np.broadcast_to(rows, (n, *rows.shape)))


def _instance_rows(missing: list[_Wanted]) -> list[list[_Wanted]]:
    """Runs of three or four float4 inputs at consecutive TEXCOORD (from 1) or BLENDWEIGHT
    indices that the mesh lacks: the rows of a per-instance transform."""
    candidates = sorted(
        (w for w in missing if w.usage in _ROW_USAGES and w.width == 4 and w.elements == 1
         and not (w.usage == "TEXCOORD" and w.index == 0)),
        key=lambda w: (w.usage, w.index),
    )  # fmt: skip
    runs: list[list[_Wanted]] = []
    for w in candidates:
        last = runs[-1][-1] if runs else None
        if last is not None and last.usage == w.usage and last.index + 1 == w.index:
            runs[-1].append(w)
        else:
            runs.append([w])
    return [run for run in runs if len(run) in _ROW_RUNS]


def _skin_note(names: list[str]) -> str:
    indices = [n for n in names if n.startswith("BLENDINDICES")]
    weights = [n for n in names if n.startswith("BLENDWEIGHT")]
    if indices and weights:
        return f"{'/'.join(indices + weights)} ← the bind pose (bone 0, weight 1)"
    if indices:
        return f"{'/'.join(indices)} ← bone 0 (the bind pose)"
    return f"{'/'.join(weights)} ← weight 1 on the first bone (the bind pose)"
