"""Meshes: the `MeshData` record, the parts importers assemble it from, and vertex channels.

`MeshData` holds one triangle mesh in XNA's conventions: clockwise-front triangles and D3D
texture coordinates with (0, 0) at the top-left of the image. Importers (`importers.py`, and
`xfile.py` for DirectX `.x` files) turn each mesh instance of a file into a `MeshPart` and join
them with `concatenate_parts`; this module knows no file format. `build_vertex_channels` then
builds exactly the channels named by an effect's vertex-shader input semantics (POSITION0,
NORMAL0, TANGENT0, ...), generating normals and tangent frames only when a scene needs them, as
XNA's ModelProcessor does. Channels beyond the core ones (a second UV set, skinning weights,
point sizes) are `MeshData.channels`, by semantic, as the file gave them. Every failure a user
can cause (a broken mesh, a channel the mesh does not have) is an `FxError`, located at the
semantic in the effect when the caller says where that is.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from dataclasses import field
from types import MappingProxyType

import numpy as np
from numpy.typing import ArrayLike, NDArray

from fxcompat.content.tangents import (
    TANGENT_MODES,
    TangentFrames,
    format_indices,
    generate_normals,
    tangent_frames,
)
from fxcompat.diagnostics import Code, DiagnosticSink, FxError
from fxcompat.records import record
from fxcompat.semantics import (
    normalize_semantic,
    split_semantic,
    vertex_channel,
    vertex_input_problem,
)
from fxcompat.source import Span

F32 = NDArray[np.float32]
I32 = NDArray[np.int32]

__all__ = [
    "PRIMITIVES",
    "SUPPORTED_SEMANTICS",
    "MeshData",
    "MeshPart",
    "build_vertex_channels",
    "concatenate_parts",
    "generate_normals",
    "mesh_semantics",
    "normalize_semantic",
    "require_finite",
]

# How a mesh is drawn: its faces as a triangle list, or its vertices as a point list (D3D's
# D3DPT_POINTLIST; point sprites are a render state on top of that).
PRIMITIVES = ("triangles", "points")


@record(frozen=True, slots=True, eq=False, init=False)
class MeshData:
    # One triangle mesh in XNA conventions. positions (n, 3) float32; faces (m, 3) int32 vertex
    # indices, clockwise-front; normals (n, 3) float32 or None when the file had none; uvs (n, 2)
    # float32 D3D texture coordinates ((0, 0) top-left) or None; colors (n, 4) float32 RGBA in
    # [0, 1] or None; name: what messages call the mesh (the file name for a loaded model);
    # tangents, binormals (n, 3) float32: tangent frames the content processor built (with
    # GenerateTangentFrames) or the file had, drawn as TANGENT0/BINORMAL0 instead of frames made
    # at draw time; channels: further vertex channels by normalized semantic ("TEXCOORD1",
    # "COLOR1", "BLENDWEIGHT0", "PSIZE0", ...), each (n, k) float32 with k in 1..4, or for a
    # matrix vertex input (hardware instancing's per-instance transform) (n, e, k): the e
    # elements (1..4) a D3D vertex stream gives it from that semantic on, k floats each (an
    # XNA Matrix per vertex is (n, 4, 4), its rows the elements), read-only; primitive: one of
    # PRIMITIVES, how the mesh is drawn.
    positions: F32
    faces: I32
    normals: F32 | None
    uvs: F32 | None
    colors: F32 | None
    name: str
    tangents: F32 | None
    binormals: F32 | None
    channels: Mapping[str, F32]
    primitive: str

    def __init__(
        self,
        positions: ArrayLike,
        faces: ArrayLike,
        normals: ArrayLike | None = None,
        uvs: ArrayLike | None = None,
        colors: ArrayLike | None = None,
        name: str = "mesh",
        tangents: ArrayLike | None = None,
        binormals: ArrayLike | None = None,
        channels: Mapping[str, ArrayLike] | None = None,
        primitive: str = "triangles",
    ) -> None:
        """Copy every array to a C-contiguous, read-only array of the field's dtype and shape.

        Raises:
            ValueError: if a shape does not match, a face index is out of range, a channel is
                not named by a vertex semantic or is not 1 to 4 floats (or 1 to 4 elements of
                1 to 4 floats) per vertex, or the primitive is not one of PRIMITIVES.
        """
        frozen_positions = _frozen(positions, 3, "positions")
        n = len(frozen_positions)
        object.__setattr__(self, "positions", frozen_positions)
        object.__setattr__(self, "faces", _frozen_faces(faces, n))
        for field_name, value, width in (
            ("normals", normals, 3),
            ("uvs", uvs, 2),
            ("colors", colors, 4),
            ("tangents", tangents, 3),
            ("binormals", binormals, 3),
        ):
            frozen = None if value is None else _frozen(value, width, field_name, n)
            object.__setattr__(self, field_name, frozen)
        object.__setattr__(self, "name", name)
        object.__setattr__(self, "channels", _frozen_channels(channels or {}, n))
        if primitive not in PRIMITIVES:
            raise ValueError(f"MeshData.primitive must be one of {PRIMITIVES}, not {primitive!r}")
        object.__setattr__(self, "primitive", primitive)

    @property
    def vertex_count(self) -> int:
        return len(self.positions)

    @property
    def face_count(self) -> int:
        return len(self.faces)

    def as_points(self) -> MeshData:
        """The same vertices (and channels) drawn as a point list, one point per vertex."""
        return MeshData(
            self.positions, self.faces, self.normals, self.uvs, self.colors, self.name,
            self.tangents, self.binormals, self.channels, primitive="points",
        )  # fmt: skip


def _frozen(values: ArrayLike, width: int, name: str, count: int | None = None) -> F32:
    """A read-only C-contiguous float32 copy of `values`, shape (k, width), k == count if given."""
    array = np.array(values, dtype=np.float32, order="C", copy=True)
    if array.ndim != 2 or array.shape[1] != width:
        raise ValueError(f"MeshData.{name} must have shape (n, {width}), got {array.shape}")
    if count is not None and len(array) != count:
        raise ValueError(f"MeshData.{name} has {len(array)} rows for {count} positions")
    array.setflags(write=False)
    return array


def _frozen_channels(channels: Mapping[str, ArrayLike], count: int) -> Mapping[str, F32]:
    """Read-only (count, k) or (count, e, k) float32 copies by normalized semantic, e and k
    in 1..4."""
    frozen = {}
    for semantic, values in channels.items():
        name = normalize_semantic(semantic)
        if vertex_input_problem(semantic) is not None:
            raise ValueError(f"MeshData.channels: {semantic!r} is not a vertex semantic")
        array = np.array(values, dtype=np.float32, order="C", copy=True)
        if array.ndim == 1:
            array = array.reshape(-1, 1)
        shape = array.shape[1:]
        if not (len(shape) in (1, 2) and all(1 <= size <= 4 for size in shape)):
            raise ValueError(
                f"MeshData.channels[{name!r}] must be (n, 1..4), or (n, 1..4, 1..4) for a "
                f"matrix input, got {array.shape}"
            )
        if len(array) != count:
            raise ValueError(
                f"MeshData.channels[{name!r}] has {len(array)} rows for {count} positions"
            )
        array.setflags(write=False)
        frozen[name] = array
    return MappingProxyType(frozen)


def _frozen_faces(values: ArrayLike, vertex_count: int) -> I32:
    """A read-only int32 (m, 3) copy of `values`, every index in [0, vertex_count)."""
    raw = np.asarray(values)
    if raw.size == 0:
        raw = np.zeros((0, 3), dtype=np.int32)
    if raw.ndim != 2 or raw.shape[1] != 3 or not np.issubdtype(raw.dtype, np.integer):
        raise ValueError(f"MeshData.faces must be (m, 3) integers, got {raw.shape} {raw.dtype}")
    if raw.size and (raw.min() < 0 or raw.max() >= vertex_count):
        raise ValueError(f"MeshData.faces index outside the {vertex_count} vertices")
    faces = np.array(raw, dtype=np.int32, order="C", copy=True)
    faces.setflags(write=False)
    return faces


# --- parts -------------------------------------------------------------------------------------


@record(frozen=True, slots=True)
class MeshPart:
    # One mesh instance of a loaded scene, already in world space and XNA conventions:
    # positions (n, 3), faces (m, 3) clockwise-front, normals (n, 3), uvs (n, 2) D3D UVs and
    # colors (n, 4) RGBA in [0, 1], each float64 (faces int64) or None where the file has none;
    # tangents, binormals (n, 3) from the file or None; channels: further vertex channels by
    # normalized semantic, (n, k) float64.
    positions: NDArray[np.float64]
    faces: NDArray[np.int64]
    normals: NDArray[np.float64] | None
    uvs: NDArray[np.float64] | None
    colors: NDArray[np.float64] | None
    tangents: NDArray[np.float64] | None = None
    binormals: NDArray[np.float64] | None = None
    channels: Mapping[str, NDArray[np.float64]] = field(default_factory=dict)


def concatenate_parts(parts: list[MeshPart], name: str) -> MeshData:
    """One `MeshData` from the parts, offsetting each part's face indices."""
    offsets = np.cumsum([0] + [len(p.positions) for p in parts])
    faces = np.concatenate([p.faces + o for p, o in zip(parts, offsets[:-1], strict=True)])

    def joined(get: Callable[[MeshPart], NDArray[np.float64] | None]) -> NDArray[np.float64] | None:
        values = [get(p) for p in parts]
        if any(v is None for v in values):
            return None
        return np.concatenate([v for v in values if v is not None])

    colors = None
    if any(p.colors is not None for p in parts):
        white = [np.ones((len(p.positions), 4)) if p.colors is None else p.colors for p in parts]
        colors = np.concatenate(white)
    # A channel every part has (as wide as its widest); one some parts lack is dropped, as
    # normals and UVs are, rather than filled with a guess.
    shared = set.intersection(*(set(p.channels) for p in parts)) if parts else set()
    channels = {}
    for semantic in sorted(shared):
        width = max(p.channels[semantic].shape[1] for p in parts)
        channels[semantic] = np.concatenate([_widened(p.channels[semantic], width) for p in parts])
    return MeshData(
        positions=np.concatenate([p.positions for p in parts]).astype(np.float32),
        faces=faces.astype(np.int32),
        normals=_as_f32(joined(lambda p: p.normals)),
        uvs=_as_f32(joined(lambda p: p.uvs)),
        colors=_as_f32(colors),
        name=name,
        tangents=_as_f32(joined(lambda p: p.tangents)),
        binormals=_as_f32(joined(lambda p: p.binormals)),
        channels=channels,
    )


def _widened(values: NDArray[np.float64], width: int) -> NDArray[np.float64]:
    """(n, k) values padded to `width` columns with D3D's defaults (0, 0, 0, 1)."""
    if values.shape[1] >= width:
        return values
    pad = np.tile([0.0, 0.0, 0.0, 1.0][values.shape[1] : width], (len(values), 1))
    return np.concatenate([values, pad], axis=1)


def _widened_f32(values: F32, width: int) -> F32:
    """(n, k) float32 values padded to `width` columns with D3D's defaults (0, 0, 0, 1)."""
    return _widened(values.astype(np.float64), width).astype(np.float32)


def _as_f32(values: NDArray[np.float64] | None) -> F32 | None:
    return None if values is None else values.astype(np.float32)


def require_finite(values: F32, what: str, shown: str) -> None:
    """FxError naming the model and the first vertices whose `values` are NaN or Inf."""
    bad = np.flatnonzero(~np.isfinite(values).all(axis=1))
    if bad.size:
        raise FxError.at(
            Code.CONTENT,
            f"model {shown!r} has NaN or Inf {what} at vertices {format_indices(bad)}",
        )


# --- vertex channels ---------------------------------------------------------------------------

# What every mesh gives, built from its own fields: POSITION0 (also read as SV_Position), NORMAL0
# (generated where the file has none), TANGENT0 / BINORMAL0 (generated from TEXCOORD0),
# TEXCOORD0 (the UV set, if any) and COLOR0 (white where the file has none). Anything else is one
# of `MeshData.channels`, or the mesh lacks it.
SUPPORTED_SEMANTICS = ("POSITION0", "NORMAL0", "TANGENT0", "BINORMAL0", "TEXCOORD0", "COLOR0")


def mesh_semantics(mesh: MeshData) -> list[str]:
    """The vertex-input semantics `mesh` can feed, as a message lists them."""
    found = ["POSITION0", "NORMAL0"]
    if mesh.uvs is not None:
        found.append("TEXCOORD0")
    if mesh.uvs is not None or mesh.tangents is not None:
        found += ["TANGENT0", "BINORMAL0"]
    found.append("COLOR0")
    return found + [c for c in mesh.channels if c not in found]


class _ChannelBuilder:
    """Builds channels of one mesh on demand, sharing generated normals and tangent frames;
    `spans` say where the effect names each semantic, for the errors."""

    def __init__(
        self,
        mesh: MeshData,
        tangent_mode: str,
        sink: DiagnosticSink | None,
        spans: Mapping[str, Span] | None = None,
    ) -> None:
        self.mesh = mesh
        self.tangent_mode = tangent_mode
        self.sink = sink
        self.spans = spans or {}
        self._normals: F32 | None = None
        self._frames: TangentFrames | None = None

    def error(self, semantic: str, message: str) -> FxError:
        return FxError.at(Code.CONTENT, message, self.spans.get(semantic))

    def build(self, semantic: str) -> F32:
        channel = vertex_channel(semantic)
        builders: dict[str, Callable[[], F32]] = {
            "POSITION0": lambda: self.mesh.positions,
            "NORMAL0": self.normals,
            "TANGENT0": lambda: self.stored_frame("tangents", semantic),
            "BINORMAL0": lambda: self.stored_frame("binormals", semantic),
            "TEXCOORD0": lambda: self.uvs(semantic),
            "COLOR0": self.colors,
        }
        builder = builders.get(channel)
        if channel in self.mesh.channels:
            builder = lambda: self.mesh.channels[channel]  # noqa: E731
        if builder is None:
            raise self.error(semantic, self._missing(semantic))
        values = builder()
        if values.ndim != 2:
            raise self.error(
                semantic,
                f"vertex input {semantic!r} reads one vector per vertex, but mesh "
                f"{self.mesh.name!r} holds a matrix channel ({values.shape[1]} elements) "
                "under that semantic",
            )
        # A fresh writable copy: callers may transform channels, and MeshData arrays are read-only.
        return np.array(values, dtype=np.float32, order="C", copy=True)

    def build_matrix(self, semantic: str, elements: int) -> F32:
        """(n, elements, k) for a matrix input reading `elements` consecutive elements from
        `semantic` on: the mesh's matrix channel under `semantic`, else its vector channels
        of the consecutive semantics, stacked (narrower ones widened with D3D's defaults)."""
        name = vertex_channel(semantic)
        usage, index = split_semantic(name)
        stored = self.mesh.channels.get(name)
        if stored is not None and stored.ndim == 3 and stored.shape[1] >= elements:
            return np.array(stored[:, :elements], dtype=np.float32, order="C", copy=True)
        names = [f"{usage}{index + j}" for j in range(elements)]
        if stored is None or stored.ndim == 2:
            try:
                rows = [self.build(n) for n in names]
            except FxError:
                rows = []
            if rows:
                width = max(r.shape[1] for r in rows)
                return np.stack([_widened_f32(r, width) for r in rows], axis=1)
        span = f"{names[0]}-{names[-1]}" if elements > 1 else names[0]
        held = "" if stored is None else f" (its {name} holds {stored.shape[1]})"
        raise self.error(
            semantic,
            f"matrix vertex input {semantic!r} reads {elements} elements ({span}) per vertex, "
            f"which mesh {self.mesh.name!r} does not have{held}: give it a channel "
            f"{name} of shape (n, {elements}, 4), e.g. one XNA Matrix per vertex (it has "
            f"{', '.join(mesh_semantics(self.mesh))})",
        )

    def stored_frame(self, which: str, semantic: str) -> F32:
        """The mesh's own tangents or binormals (built by the content processor), else the
        frames built now."""
        stored: F32 | None = getattr(self.mesh, which)
        if stored is not None:
            return stored
        frames: F32 = getattr(self.frames(semantic), which)
        return frames

    def _missing(self, semantic: str) -> str:
        """Why `semantic` cannot be fed: not a vertex semantic at all, or one this mesh lacks."""
        problem = vertex_input_problem(semantic)
        if problem is not None:
            return problem
        has = ", ".join(mesh_semantics(self.mesh))
        return (
            f"vertex input {semantic!r} reads a channel mesh {self.mesh.name!r} does not have "
            f"(it has {has})"
        )

    def normals(self) -> F32:
        if self._normals is None:
            given = self.mesh.normals
            if given is None:
                given = generate_normals(self.mesh.positions, self.mesh.faces)
            self._normals = given
        return self._normals

    def uvs(self, semantic: str) -> F32:
        if self.mesh.uvs is None:
            raise self.error(
                semantic,
                f"mesh {self.mesh.name!r} cannot provide vertex input {semantic!r}: "
                "it has no texture coordinates",
            )
        return self.mesh.uvs

    def colors(self) -> F32:
        if self.mesh.colors is not None:
            return self.mesh.colors
        return np.ones((self.mesh.vertex_count, 4), dtype=np.float32)  # XNA's default: white

    def frames(self, semantic: str) -> TangentFrames:
        if self._frames is None:
            if self.mesh.uvs is None:
                raise self.error(
                    semantic,
                    f"mesh {self.mesh.name!r} cannot provide vertex input {semantic!r}: "
                    "tangent frames need texture coordinates (TEXCOORD0) and it has none",
                )
            try:
                self._frames = tangent_frames(
                    self.mesh.positions,
                    self.normals(),
                    self.mesh.uvs,
                    self.mesh.faces,
                    mode=self.tangent_mode,
                )
            except ValueError as exc:
                raise self.error(semantic, f"mesh {self.mesh.name!r}: {exc}") from exc
            self._report(self._frames)
        return self._frames

    def _report(self, frames: TangentFrames) -> None:
        """Warn about vertices whose frames are fallbacks or sit on shared mirror seams."""
        if self.sink is None:
            return
        name = self.mesh.name
        fallback = int(frames.fallback.sum())
        cancelled = int(frames.cancelled.sum())
        if fallback:
            self.sink.warn(
                Code.CONTENT,
                f"mesh {name!r}: {fallback} vertices have no usable UV gradient and got the "
                "fallback tangent frame",
            )
        if cancelled:
            self.sink.warn(
                Code.CONTENT,
                f"mesh {name!r}: {cancelled} vertices are shared by mirrored UV regions, so "
                "their tangents cancel; split them in the model for correct normal mapping",
            )


def mesh_tangent_frames(mesh: MeshData, mode: str, sink: DiagnosticSink | None) -> TangentFrames:
    """`tangent_frames` of `mesh` in `mode` ("xna", or "mikktspace", which splits vertices)
    against its normals (generated where it has none); bad input is an FxError (E0100) naming
    the mesh, and fallback frames and shared mirror seams are reported to `sink`."""
    return _ChannelBuilder(mesh, mode, sink).frames("TANGENT0")


def build_vertex_channels(
    mesh: MeshData,
    semantics: Iterable[str],
    *,
    tangent_mode: str = "xna",
    sink: DiagnosticSink | None = None,
    spans: Mapping[str, Span] | None = None,
    matrices: Mapping[str, int] | None = None,
) -> dict[str, F32]:
    """The vertex channels an effect's vertex-shader inputs read, and no others.

    POSITION0 (n, 3) from the mesh (SV_POSITION0 reads it too); NORMAL0 (n, 3) from the file
    or generated (`generate_normals`); TANGENT0 / BINORMAL0 (n, 3) from the file or the
    content processor, else `tangent_frames` against those normals, which needs TEXCOORD0;
    TEXCOORD0 (n, 2) D3D UVs; COLOR0 (n, 4) from the file or white; any other semantic from
    `mesh.channels` (n, k), else an error: nothing is guessed. A matrix input (named in
    `matrices`) reads (n, e, k): the mesh's matrix channel under its semantic, else the
    vector channels of the e semantics from it on (TEXCOORD1-TEXCOORD4), stacked.
    Semantics are case-insensitive and an index-less name means index 0 ('Normal' is
    NORMAL0); the returned keys are the normalized names.

    Args:
        mesh: the mesh.
        semantics: vertex-input semantic names, e.g. ("POSITION0", "TEXCOORD0", "TANGENT0").
        tangent_mode: "xna" (the only mode implemented now).
        sink: if given, receives warnings about fallback tangent frames and shared mirror seams.
        spans: where the effect names each normalized semantic; an error about one is located
            there.
        matrices: normalized semantic -> how many elements (vertex-stream registers, 1-4)
            the matrix input of that semantic reads.

    Returns:
        Semantic name -> float32 C-contiguous array with one row per vertex: (n, k), or
        (n, e, k) for a matrix input.

    Raises:
        FxError: (E0100) naming the semantic, the mesh and what it has when the mesh lacks what
            a channel needs, or when the name is not a vertex semantic; (E0300) for a tangent
            mode that does not exist yet.
    """
    if tangent_mode not in TANGENT_MODES:
        raise FxError.at(
            Code.OPTION,
            f"tangent mode {tangent_mode!r} is not implemented yet; available: "
            + ", ".join(repr(m) for m in TANGENT_MODES),
        )
    builder = _ChannelBuilder(mesh, tangent_mode, sink, spans)
    elements = {vertex_channel(k): v for k, v in (matrices or {}).items()}
    channels: dict[str, F32] = {}
    for semantic in semantics:
        name = normalize_semantic(semantic)
        if name in channels:
            continue
        if vertex_channel(name) in elements:
            channels[name] = builder.build_matrix(name, elements[vertex_channel(name)])
        else:
            channels[name] = builder.build(name)
    return channels


def require_something_to_draw(mesh: MeshData) -> None:
    """Raise the content error for a mesh with no triangles (or, drawn as points, no
    vertices): both renderers refuse it alike, GL because its buffers cannot be empty."""
    drawn = mesh.vertex_count if mesh.primitive == "points" else len(mesh.faces)
    if drawn == 0:
        what = "vertices" if mesh.primitive == "points" else "triangles"
        raise FxError.at(Code.CONTENT, f"mesh {mesh.name!r} has no {what} to draw")
