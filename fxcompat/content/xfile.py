"""DirectX `.x` text files: the importer from text to `XModel` (a `MeshData` plus materials).

Owns the reading of the data objects XNA-era models use (`Frame` with `FrameTransformMatrix`,
`Mesh`, `MeshNormals`, `MeshTextureCoords`, `MeshVertexColors`, `MeshMaterialList`, `Material`,
`TextureFilename`, and `DeclData`'s further vertex channels through `xdecl.py`) from the
records `xtext.py` parses, and their conversion to XNA's
conventions: frames applied (row vectors, `v * M`, a child's world `child * parent`), polygons
fanned into triangles, vertices split where normals have their own indices, and the file's
left-handed coordinates made right-handed by negating z. Clockwise-front triangles and top-left
UVs are already both D3D's and XNA's, so winding and UVs stay as written. Anything else is
skipped whole and reported in `XModel.warnings`; every malformed file is an `FxError` (E0100) at
a line and column. Binary and compressed `.x` files are refused.
"""

from __future__ import annotations

from os import PathLike
from pathlib import Path
from typing import Any

import numpy as np
from lark import Token
from numpy.typing import NDArray

from fxcompat.content.mesh import MeshData, MeshPart, concatenate_parts, require_finite
from fxcompat.content.xdecl import read_decl_data
from fxcompat.content.xtext import (
    MAX_X_BYTES,
    DataReader,
    Polygons,
    XObject,
    XReference,
    check_size,
    content_error,
    corner_ranks,
    read_objects,
    span_at,
)
from fxcompat.diagnostics import Code, Diagnostic, FxError, warning
from fxcompat.files import read_input
from fxcompat.records import record
from fxcompat.source import SourceFile

F64 = NDArray[np.float64]
I64 = NDArray[np.int64]

__all__ = ["XMaterial", "XModel", "load_x", "read_x"]


@record(frozen=True, slots=True)
class XMaterial:
    # A `Material`: name ('' when unnamed), diffuse RGBA face colour, specular power, specular
    # RGB, emissive RGB (floats as written), and the `TextureFilename` string or None.
    name: str
    diffuse: tuple[float, float, float, float]
    power: float
    specular: tuple[float, float, float]
    emissive: tuple[float, float, float]
    texture: str | None


@record(frozen=True, slots=True, eq=False)
class XModel:
    # mesh: every mesh of the file in world space, concatenated, in MeshData's conventions;
    # materials: those the meshes' material lists use, in order of first use (a shared
    # top-level material once); face_materials: (m,) int32, per triangle of mesh.faces an index
    # into materials, -1 for a mesh without a material list; warnings: what was skipped.
    mesh: MeshData
    materials: tuple[XMaterial, ...]
    face_materials: NDArray[np.int32]
    warnings: tuple[Diagnostic, ...]


def load_x(path: str | PathLike[str]) -> XModel:
    """Load a DirectX `.x` text file (format version 03xx, 32- or 64-bit floats).

    Args:
        path: the file.

    Returns:
        The model; its mesh is named after the file.

    Raises:
        FxError: (E0100) if the file is missing, too big, binary or compressed, or malformed
            (then located at the line and column of the problem).
    """
    file, shown = Path(path), str(path)
    try:
        check_size(shown, file.stat().st_size)
        data = read_input(file, MAX_X_BYTES, "a .x model file")
    except OSError as exc:
        reason = exc.strerror or type(exc).__name__
        raise FxError.at(Code.CONTENT, f"cannot load model {shown!r}: {reason}") from exc
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError:  # binary, or strings (texture names) in a Windows code page
        text = data.decode("latin-1")
    return read_x(text, shown)


def read_x(text: str, name: str = "<string>") -> XModel:
    """Read the text of a DirectX `.x` file, header included; `name` is what messages call the
    file, and its last part names the mesh. Raises FxError (E0100) as `load_x` does."""
    source = SourceFile(name, text)
    objects = read_objects(source)
    scene = _Scene(source)
    scene.read(objects)
    return scene.model(Path(name).name)


# --- meshes as written ------------------------------------------------------------------------


@record(frozen=True, slots=True)
class _FileMesh:
    # One Mesh object as the file has it (left-handed, local): positions (n, 3), faces as
    # polygons; normals (k, 3) with one normal index per corner, or None; uvs (n, 2) and
    # colors (n, 4) or None; per face an index into the scene's materials, or None; declared:
    # DeclData's channels by semantic, (n, k) per vertex.
    positions: F64
    faces: Polygons
    normals: F64 | None
    normal_corners: I64 | None
    uvs: F64 | None
    colors: F64 | None
    face_materials: I64 | None
    declared: dict[str, F64]


class _Scene:
    """One file's reading: named objects, materials in order of use, the parts, warnings."""

    def __init__(self, source: SourceFile) -> None:
        self.source = source
        self.named: dict[tuple[str, str], XObject] = {}
        self.material_index: dict[int, int] = {}  # id of a Material object -> materials index
        self.materials: list[XMaterial] = []
        self.parts: list[tuple[MeshPart, I64]] = []
        self.skipped: dict[str, tuple[int, XObject]] = {}  # kind -> how many, the first
        self.notes: list[Diagnostic] = []
        self.meshes: dict[int, _FileMesh] = {}

    def read(self, objects: tuple[XObject, ...]) -> None:
        referenced = self._index(objects)
        for obj in objects:
            if obj.key == "frame":
                self.frame(obj, np.eye(4))
            elif obj.key == "mesh":
                if obj.name is None or obj.name not in referenced:
                    self.add_mesh(obj, np.eye(4))
            elif obj.key not in ("header", "material"):
                self.skip(obj)

    def _index(self, objects: tuple[XObject, ...]) -> set[str]:
        """Named Materials and Meshes anywhere; the names frames reference."""
        referenced: set[str] = set()
        stack: list[XObject] = list(objects)
        while stack:  # not recursive: skipped objects nest as deep as they like
            obj = stack.pop()
            if obj.name is not None and obj.key in ("material", "mesh"):
                self.named.setdefault((obj.key, obj.name), obj)
            for child in obj.children():
                if isinstance(child, XObject):
                    stack.append(child)
                elif obj.key == "frame" and child.name is not None:
                    referenced.add(child.name)
        return referenced

    def skip(self, obj: XObject) -> None:
        count, first = self.skipped.get(obj.kind, (0, obj))
        self.skipped[obj.kind] = (count + 1, first)

    def note(self, where: XReference | XObject, message: str) -> None:
        span = span_at(self.source, where.at)
        self.notes.append(warning(Code.CONTENT, message, span))

    def frame(self, frame: XObject, parent: F64) -> None:
        """Walk a Frame: its transform, meshes, mesh references and child frames."""
        DataReader(frame, self.source).done("the frame's start (a Frame holds only objects)")
        matrices = [c for c in frame.children() if isinstance(c, XObject) and c.key == _FTM]
        if len(matrices) > 1:
            raise self.error(matrices[1], f"{frame.who} has more than one FrameTransformMatrix")
        world = (_matrix(matrices[0], self.source) if matrices else np.eye(4)) @ parent
        for child in frame.children():
            if isinstance(child, XReference):
                self.instance(child, world)  # `{ MeshName }`: a mesh defined elsewhere
            elif child.key == "frame":
                self.frame(child, world)
            elif child.key == "mesh":
                self.add_mesh(child, world)
            elif child.key != _FTM:
                self.skip(child)

    def instance(self, ref: XReference, world: F64) -> None:
        target = self.named.get(("mesh", ref.name or ""))
        if target is not None:
            return self.add_mesh(target, world)
        self.note(
            ref, f"{{ {ref.name or '<GUID>'} }} in a frame names no Mesh of the file: ignored"
        )

    def add_mesh(self, obj: XObject, world: F64) -> None:
        if id(obj) not in self.meshes:
            self.meshes[id(obj)] = self.read_mesh(obj)
        mesh = self.meshes[id(obj)]
        if len(mesh.faces.sizes):  # a mesh without faces adds nothing
            self.parts.append(_part(mesh, world, obj, self.source))

    def error(self, obj: XObject, message: str) -> FxError:
        return content_error(self.source, obj.at, message, len(obj.kind))

    def model(self, name: str) -> XModel:
        if not self.parts:
            message = f"cannot load model {self.source.name!r}: it contains no triangles"
            raise FxError.at(Code.CONTENT, message)
        mesh = concatenate_parts([p for p, _ in self.parts], name)
        require_finite(mesh.positions, "positions", self.source.name)
        face_materials = np.concatenate([f for _, f in self.parts]).astype(np.int32)
        face_materials.setflags(write=False)
        return XModel(mesh, tuple(self.materials), face_materials, self._warnings())

    def _warnings(self) -> tuple[Diagnostic, ...]:
        found = list(self.notes)
        for kind, (count, first) in self.skipped.items():
            span = span_at(self.source, first.at, len(first.kind))
            named = f"{kind} {first.name!r}" if first.name else kind
            objects = f"{count} {kind} objects" if count > 1 else named
            found.append(warning(Code.CONTENT, f"skipped {objects}: {_READ}", span))
        return tuple(found)

    # ---- Mesh and its children

    def read_mesh(self, obj: XObject) -> _FileMesh:
        reader = DataReader(obj, self.source)
        vertices = reader.count("the vertex count")
        try:
            positions = reader.floats(vertices, 3, "vertices")
            faces = reader.polygons(reader.count("the face count"), vertices, "a vertex index")
            reader.done("the face list")
        except FxError:  # a wrong vertex count sends the rest awry: blame it if that is why
            fit = _vertex_count_fit(reader, vertices)
            if fit is None:
                raise
            message = (
                f"its numbers fit {fit[0]} vertices and {fit[1]} faces, not {vertices} vertices"
            )
            raise reader.error(0, message) from None
        parts: dict[str, Any] = {}
        for child in obj.children():
            if isinstance(child, XReference):
                self.note(child, f"a reference in {obj.who} is ignored")
                continue
            if child.key not in _MESH_CHILDREN:
                self.skip(child)
                continue
            if child.key in parts:
                raise self.error(child, f"{obj.who} has more than one {child.kind}")
            parts[child.key] = _MESH_CHILDREN[child.key](self, child, vertices, faces)
        normals, normal_corners = parts.get("meshnormals", (None, None))
        uvs, colors = parts.get("meshtexturecoords"), parts.get("meshvertexcolors")
        materials = parts.get("meshmateriallist")
        declared: dict[str, F64] = parts.get("decldata", {})
        # The Mesh's own templates win over DeclData for the channels both can give.
        own = {"NORMAL0": normals, "TEXCOORD0": uvs, "COLOR0": colors}
        for semantic in [s for s, given in own.items() if given is not None and s in declared]:
            self.note(obj, f"{obj.who}: DeclData's {semantic} is ignored; the mesh has its own")
            del declared[semantic]
        return _FileMesh(
            positions, faces, normals, normal_corners, uvs, colors, materials, declared
        )

    def read_decl(self, obj: XObject, vertices: int, faces: Polygons) -> dict[str, F64]:
        return read_decl_data(DataReader(obj, self.source), vertices)

    def read_normals(self, obj: XObject, vertices: int, faces: Polygons) -> tuple[F64, I64]:
        reader = DataReader(obj, self.source)
        count = reader.count("the normal count")
        normals = reader.floats(count, 3, "normals")
        at = reader.pos
        face_count = reader.count("the face count")
        if face_count != len(faces.sizes):
            message = f"{face_count} faces of normal indices for the mesh's {len(faces.sizes)}"
            raise reader.error(at, message)
        polygons = reader.polygons(face_count, count, "a normal index")
        reader.done("the face list")
        differ = np.flatnonzero(polygons.sizes != faces.sizes)
        if differ.size:
            face = int(differ[0])
            message = (
                f"face {face} has {polygons.sizes[face]} normal indices, not {faces.sizes[face]}"
            )
            raise reader.error(int(polygons.size_at[face]), message)
        return normals, polygons.corners

    def read_uvs(self, obj: XObject, vertices: int, faces: Polygons) -> F64:
        reader = DataReader(obj, self.source)
        count = reader.count("the texture coordinate count")
        if count != vertices:
            message = f"{count} texture coordinates for the mesh's {vertices} vertices"
            raise reader.error(0, message)
        uvs = reader.floats(count, 2, "texture coordinates")
        reader.done("the texture coordinates")
        return uvs

    def read_colors(self, obj: XObject, vertices: int, faces: Polygons) -> F64:
        reader = DataReader(obj, self.source)
        count = reader.count("the colour count")
        start = reader.pos
        table = reader.floats(count, 5, "colours")
        reader.done("the colours")
        at = start + 5 * np.arange(count)
        targets = reader.indices(at, vertices, "a vertex index")
        colors = np.ones((vertices, 4))  # vertices without a colour are white, as XNA's default
        colors[targets] = table[:, 1:]
        return colors

    def read_material_list(self, obj: XObject, vertices: int, faces: Polygons) -> I64:
        """Per face, an index into the scene's materials."""
        reader = DataReader(obj, self.source)
        count = reader.count("the material count")
        at = reader.pos
        listed = reader.count("the face count")
        face_count = len(faces.sizes)
        if listed > face_count or (listed == 0 and face_count):
            raise reader.error(at, f"{listed} face materials for the mesh's {face_count} faces")
        if listed > reader.left:
            raise reader.error(None, f"the data ends after {reader.left} of the {listed} faces")
        indices = reader.indices(reader.pos + np.arange(listed), count, "a material index")
        reader.pos += listed
        reader.done("the face materials")
        if listed < face_count:  # fewer indices than faces: the last one goes on
            indices = np.concatenate([indices, np.repeat(indices[-1], face_count - listed)])
        materials = [self.material(c, obj) for c in obj.children()]
        if len(materials) != count:
            message = f"{obj.who} says {count} materials but holds {len(materials)}"
            raise self.error(obj, message)
        return np.asarray(materials, np.int64)[indices]

    def material(self, child: XObject | XReference, owner: XObject) -> int:
        """The materials index of a Material child or `{ Name }` reference."""
        if isinstance(child, XReference):
            target = self.named.get(("material", child.name or ""))
            if target is None:
                what = f"{{ {child.name or '<GUID>'} }}"
                message = f"{owner.who}: {what} does not name a Material in the file"
                raise content_error(self.source, child.at, message, len(child.name or ""))
            child = target
        elif child.key != "material":
            raise self.error(child, f"{owner.who} holds {child.who}; only Materials belong there")
        if id(child) not in self.material_index:
            self.material_index[id(child)] = len(self.materials)
            self.materials.append(self.read_material(child))
        return self.material_index[id(child)]

    def read_material(self, obj: XObject) -> XMaterial:
        reader = DataReader(obj, self.source)
        values = [float(v) for v in reader.floats(1, 11, "material numbers")[0]]
        reader.done("the emissive colour")
        texture = None
        for child in obj.children():
            if isinstance(child, XReference):
                self.note(child, f"a reference in {obj.who} is ignored")
            elif child.key == "texturefilename" and texture is None:
                texture = _texture_name(child, self.source)
            else:
                self.skip(child)
        r, g, b, a, power, sr, sg, sb, er, eg, eb = values
        return XMaterial(obj.name or "", (r, g, b, a), power, (sr, sg, sb), (er, eg, eb), texture)


_FTM = "frametransformmatrix"
_READ = (
    "fxcompat reads frames, meshes with their normals, texture coordinates, vertex colours, "
    "DeclData vertex channels and materials only"
)
_MESH_CHILDREN: dict[str, Any] = {
    "meshnormals": _Scene.read_normals,
    "meshtexturecoords": _Scene.read_uvs,
    "meshvertexcolors": _Scene.read_colors,
    "meshmateriallist": _Scene.read_material_list,
    "decldata": _Scene.read_decl,
}


def _vertex_count_fit(reader: DataReader, said: int) -> tuple[int, int] | None:
    """(vertices, faces) if exactly one vertex count other than the one the Mesh says makes
    its numbers read as that many vertices and faces of one size, else None."""
    values, integral, total = reader.values, reader.integral, len(reader.values)
    at = 1 + 3 * np.arange(max(0, total - 2) // 3)  # where the face count would be
    faces, size = values[at], values[at + 1]
    with np.errstate(over="ignore"):  # 1e300 faces of 1e300 indices
        fits = (
            integral[at] & integral[at + 1] & (size >= 3) & (faces * (size + 1) == total - 1 - at)
        )
    fits &= at != 1 + 3 * said
    if np.count_nonzero(fits) != 1:
        return None
    start, k = int(at[fits][0]), int(size[fits][0])
    if not np.all(values[start + 1 :: k + 1] == k):
        return None
    return (start - 1) // 3, int(faces[fits][0])


def _matrix(obj: XObject, source: SourceFile) -> F64:
    """A FrameTransformMatrix: 16 floats, row-major, for row vectors (`v * M`)."""
    reader = DataReader(obj, source)
    matrix = reader.floats(16, 1, "matrix numbers").reshape(4, 4)
    reader.done("the 16 matrix numbers")
    return matrix


def _texture_name(obj: XObject, source: SourceFile) -> str:
    (string,) = obj.members if len(obj.members) == 1 else (None,)
    if not isinstance(string, Token) or string.type != "STRING":
        raise content_error(
            source, obj.at, f"{obj.who} should hold one file name in quotes", len(obj.kind)
        )
    return str(string)[1:-1]


# --- to XNA conventions -----------------------------------------------------------------------


def _part(mesh: _FileMesh, world: F64, obj: XObject, source: SourceFile) -> tuple[MeshPart, I64]:
    """One mesh instance in world space, right-handed, fanned and split; its face materials."""
    triangles, triangle_face = _fan(mesh.faces)
    vertex_of_corner = mesh.faces.corners
    source_vertex = np.arange(len(mesh.positions))
    normals = None
    if mesh.normals is not None and mesh.normal_corners is not None:
        source_vertex, normal_of_vertex, vertex_of_corner = _split(
            mesh.faces.corners, mesh.normal_corners, len(mesh.positions), len(mesh.normals)
        )
        normals = _transform_normals(mesh.normals, normal_of_vertex, world, obj, source)
    faces = vertex_of_corner[triangles]
    linear = world[:3, :3]
    positions = mesh.positions[source_vertex] @ linear + world[3, :3]
    if np.linalg.det(linear) < 0:
        faces = faces[:, ::-1]  # a mirroring frame reverses the winding; undo it
    positions[:, 2] *= -1.0  # left-handed (D3D, the file) to right-handed (XNA)
    if normals is not None:
        normals[:, 2] *= -1.0
        normals[~normals.any(axis=1)] = (0.0, 0.0, 1.0)  # unused or zero: +Z, as generated
    declared = {s: values[source_vertex] for s, values in mesh.declared.items()}
    uvs = mesh.uvs[source_vertex] if mesh.uvs is not None else declared.pop("TEXCOORD0", None)
    colors = mesh.colors[source_vertex] if mesh.colors is not None else None
    if colors is None and "COLOR0" in declared:
        colors = _widened_colors(declared.pop("COLOR0"))
    if normals is None and "NORMAL0" in declared:
        normals = _right_handed(_transform_normals_by(declared.pop("NORMAL0"), world, obj, source))
    frames = {s: _right_handed(declared.pop(s)[:, :3] @ linear) for s in _FRAMES if s in declared}
    channels = _declared_channels(declared, world)
    face_materials = np.full(len(triangles), -1, np.int64)
    if mesh.face_materials is not None:
        face_materials = mesh.face_materials[triangle_face]
    part = MeshPart(positions, faces, normals, uvs, colors, frames.get("TANGENT0"),
                    frames.get("BINORMAL0"), channels)  # fmt: skip
    return part, face_materials


_FRAMES = ("TANGENT0", "BINORMAL0")


def _right_handed(vectors: F64) -> F64:
    flipped = np.array(vectors[:, :3], dtype=np.float64)
    flipped[:, 2] *= -1.0
    return flipped


def _widened_colors(values: F64) -> F64:
    """A declared colour as RGBA (a missing alpha is 1, as D3D reads it)."""
    if values.shape[1] == 4:
        return values
    pad = np.tile([0.0, 0.0, 0.0, 1.0][values.shape[1] :], (len(values), 1))
    return np.concatenate([values, pad], axis=1)


def _declared_channels(declared: dict[str, F64], world: F64) -> dict[str, F64]:
    """DeclData's further channels in world space and right-handed where they are positions
    or directions (POSITIONn moved by the frame, NORMALn, TANGENTn, BINORMALn turned by it);
    the others (UV sets, colours, weights, sizes) as written."""
    linear = world[:3, :3]
    channels = {}
    for semantic, values in declared.items():
        usage = semantic.rstrip("0123456789")
        if usage == "POSITION" and values.shape[1] >= 3:
            values = _right_handed(values[:, :3] @ linear + world[3, :3])
        elif usage == "NORMAL" and values.shape[1] >= 3 and abs(np.linalg.det(linear)) > 1e-300:
            values = _right_handed(values[:, :3] @ np.linalg.inv(linear).T)
        elif usage in ("TANGENT", "BINORMAL") and values.shape[1] >= 3:
            values = _right_handed(values[:, :3] @ linear)
        channels[semantic] = values
    return channels


def _fan(faces: Polygons) -> tuple[I64, I64]:
    """Triangles (t, 3) as corner numbers, fanned from each face's first corner, and the face
    of each triangle; a fan keeps the polygon's winding."""
    per_face = faces.sizes - 2
    triangle_face = np.repeat(np.arange(len(faces.sizes)), per_face)
    first = (np.cumsum(faces.sizes) - faces.sizes)[triangle_face]
    step = corner_ranks(per_face) + 1
    triangles = np.stack([first, first + step, first + step + 1], axis=1)
    return triangles.astype(np.int64), triangle_face


def _split(
    positions: I64, normals: I64, position_count: int, normal_count: int
) -> tuple[I64, I64, I64]:
    """Vertices for (position, normal) corner pairs.

    A position keeps its index with the normal of its first corner; every further pair with
    that position becomes a new vertex appended in order of first use (originals first, then
    duplicates, the layout of D3DX's VertexDuplicationIndices). Returns, per vertex, its
    position index and normal index (-1: no corner uses it), and per corner its vertex.
    """
    keys = positions * max(normal_count, 1) + normals
    pairs, first_use, corner_pair = np.unique(keys, return_index=True, return_inverse=True)
    order = np.argsort(first_use, kind="stable")  # pairs in order of first use
    pair_position = (pairs // max(normal_count, 1))[order]
    keeps = np.zeros(len(order), dtype=bool)
    keeps[np.unique(pair_position, return_index=True)[1]] = True
    vertex_sorted = np.where(keeps, pair_position, position_count + np.cumsum(~keeps) - 1)
    vertex_of_pair = np.zeros(len(pairs), np.int64)
    vertex_of_pair[order] = vertex_sorted
    source = np.concatenate([np.arange(position_count), pair_position[~keeps]])
    normal_of_vertex = np.full(len(source), -1, np.int64)
    normal_of_vertex[vertex_sorted] = (pairs % max(normal_count, 1))[order]
    return source, normal_of_vertex, vertex_of_pair[corner_pair.reshape(-1)]


def _transform_normals_by(normals: F64, world: F64, obj: XObject, source: SourceFile) -> F64:
    """Per-vertex normals (n, k >= 3) by the inverse transpose of the world's linear part."""
    return _transform_normals(normals[:, :3], np.arange(len(normals)), world, obj, source)


def _transform_normals(
    normals: F64, normal_of_vertex: I64, world: F64, obj: XObject, source: SourceFile
) -> F64:
    """Per-vertex normals by the inverse transpose of the world's linear part (row vectors);
    zero for a vertex no corner uses."""
    linear = world[:3, :3]
    if abs(np.linalg.det(linear)) < 1e-300:
        message = f"{obj.who} sits in a frame whose transform is singular (it flattens the mesh)"
        raise content_error(source, obj.at, message, len(obj.kind))
    per_vertex = np.where(normal_of_vertex[:, None] >= 0, normals[normal_of_vertex], 0.0)
    result: F64 = per_vertex @ np.linalg.inv(linear).T
    return result
