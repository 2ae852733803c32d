"""Model importers: `load_model`, from a model file of any format fxcompat reads to `MeshData`.

Owns the file formats: DirectX `.x` text files go to `xfile.load_x`; OBJ, glTF/GLB, PLY, STL,
OFF (whatever trimesh reads) are read by trimesh here, each mesh instance of the file moved to
its node transform and converted to XNA's conventions (clockwise-front triangles, D3D UVs with
(0, 0) at the top-left) as a `MeshPart`, and the parts joined by `mesh.concatenate_parts`.
Every failure a user can cause (a missing file, an unreadable or empty one, NaN positions) is
an `FxError` (E0100) in fxcompat's own words, never trimesh's or numpy's: an OBJ file is checked
first (`objtext.check_obj`: its size, numbers and face indices, each mistake located) and handed
to trimesh as that text, so trimesh reads no other file (no material library, no image).
"""

from __future__ import annotations

import io
import re
from os import PathLike
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from fxcompat.content.mesh import MeshData, MeshPart, concatenate_parts, require_finite
from fxcompat.content.objtext import check_obj, check_obj_size
from fxcompat.content.xfile import load_x
from fxcompat.diagnostics import Code, FxError
from fxcompat.files import InputFileError, check_input, load_check
from fxcompat.source import SourceFile

MAX_MODEL_BYTES = 256 << 20  # a model file (OBJ, glTF/GLB, PLY, ...); .x files have their own

__all__ = ["load_model"]

# The formats fxcompat hands trimesh: its meshes, not its archives (zip, tar.gz, bz2 would be
# unpacked unchecked) nor its point and drawing formats.
TRIMESH_FORMATS = ("obj", "gltf", "glb", "ply", "stl", "off")
_OBJ_COMMENT = re.compile(r"#[^\r\n]*")


def load_model(path: str | PathLike[str]) -> MeshData:
    """Load a model file (OBJ, glTF/GLB, PLY, STL, OFF, ...) into one XNA-convention `MeshData`.

    DirectX `.x` text files are read by `fxcompat.content.xfile.load_x` (its mesh is returned,
    its materials and warnings are not); everything else as follows.

    The file is read with `trimesh.load_scene(path, process=False, maintain_order=True)`, so
    vertices are neither merged nor split nor reordered beyond what the format needs. Every mesh
    instance of the scene is moved to its node transform and the instances are concatenated
    here rather than by `trimesh.load(force="mesh")`, whose concatenation copies the meshes
    without their caches and so forgets which normals came from the file.

    - **Winding.** Files use the counter-clockwise-front convention; XNA content is
      clockwise-front, so each face's winding is reversed (`faces[:, ::-1]`). (An instance whose
      node transform mirrors it already has its winding flipped and is left as it is.)
    - **UVs.** trimesh hands out UVs with the GL origin (v up; its glTF loader flips glTF's
      top-left UVs to match OBJ's). D3D UVs have (0, 0) at the top-left, so v_d3d = 1 - v.
    - **Normals** are kept only if the file provided them. trimesh computes normals lazily and
      stores those a file provides in the mesh's cache, so a normal present in the cache before
      anything asked for one came from the file (trimesh's own OBJ and PLY exporters use the same
      test). If only some instances have normals, UVs or colours, normals and UVs are dropped for
      the whole mesh and missing colours become white.
    - **Colours** are per-vertex RGBA from the file, scaled to [0, 1].

    Args:
        path: the model file.

    Returns:
        The concatenated mesh, named after the file.

    Raises:
        FxError: (code E0100) if the file is missing or unreadable, has no triangles, or holds
            NaN/Inf positions or UVs.
    """
    file = Path(path)
    shown = str(path)
    # trimesh opens the file itself: only a regular file, checked before it does
    load_check(file, shown, MAX_MODEL_BYTES, "a model file", Code.CONTENT, "model")
    if file.suffix.lower() == ".x":
        return load_x(path).mesh
    parts = _load_parts(file, shown)
    if not parts or sum(len(p.faces) for p in parts) == 0:
        raise FxError.at(Code.CONTENT, f"cannot load model {shown!r}: it contains no triangles")
    mesh = concatenate_parts(parts, file.name)
    require_finite(mesh.positions, "positions", shown)
    if mesh.uvs is not None:
        require_finite(mesh.uvs, "texture coordinates", shown)
    return mesh


def _load_parts(file: Path, shown: str) -> list[MeshPart]:
    """The scene's mesh instances as `MeshPart`s; any trimesh failure becomes one FxError line."""
    import trimesh  # imported here: only model loading needs it, and it is slow to import

    kind = file.suffix.lower().lstrip(".")
    if kind not in TRIMESH_FORMATS:
        raise FxError.at(
            Code.CONTENT,
            f"cannot load model {shown!r}: fxcompat does not read .{kind} models (it reads OBJ, "
            "glTF/GLB, PLY, STL, OFF and text .x)",
        )
    source: Any = str(file)
    if kind == "obj":
        source = io.BytesIO(_checked_obj(file, shown).encode("utf-8"))
    try:
        resolver = _checked_resolver(file)  # an OBJ's .mtl, a glTF's buffers: read as inputs
        scene = trimesh.load_scene(
            source, file_type=kind, process=False, maintain_order=True, resolver=resolver
        )
        parts = []
        for node in scene.graph.nodes_geometry:
            transform, geometry_name = scene.graph[node]
            geometry = scene.geometry[geometry_name]
            if isinstance(geometry, trimesh.Trimesh) and len(geometry.faces):
                parts.append(_part_from_trimesh(geometry, np.asarray(transform, np.float64)))
    except Exception as exc:  # trimesh raises anything from KeyError to struct.error
        # Its words are numpy's and its own internals': not a sentence for a student.
        message = (
            f"cannot load model {shown!r}: it cannot be read as a .{kind} file (it is damaged, "
            "cut short, or another format under this name)"
        )
        raise FxError.at(Code.CONTENT, message) from exc
    return parts


def _checked_resolver(file: Path) -> Any:
    """trimesh's resolver for the files a model names beside it (an OBJ's `mtllib`, its
    textures, a glTF's buffers), which takes each only as fxcompat takes an input: a regular
    file of at most MAX_MODEL_BYTES (a FIFO named `m.mtl` would hang the loader)."""
    from trimesh.resolvers import FilePathResolver

    class CheckedResolver(FilePathResolver):
        def absolute(self, name: str) -> Path:
            path: Path = super().absolute(name)
            if path.exists():
                try:
                    check_input(path, MAX_MODEL_BYTES, "a file a model names")
                except InputFileError as exc:
                    reason = f"{name.strip()!r}, which it names: {exc.strerror}"
                    raise InputFileError(reason, path) from None
            return path

    return CheckedResolver(str(file))


def _checked_obj(file: Path, shown: str) -> str:
    """The text of an OBJ file, within the byte limit and checked line by line (UTF-8, or
    Latin-1 for names in a Windows code page); FxError (E0100) located at a mistake."""
    try:
        check_obj_size(shown, file.stat().st_size)
        data = file.read_bytes()
    except OSError as exc:
        reason = exc.strerror or type(exc).__name__
        raise FxError.at(Code.CONTENT, f"cannot load model {shown!r}: {reason}") from exc
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError:
        text = data.decode("latin-1")
    check_obj(SourceFile(shown, text))
    # Comments dropped (the line breaks kept): trimesh fails on one after a face's corners.
    return _OBJ_COMMENT.sub("", text)


def _part_from_trimesh(geometry: Any, transform: NDArray[np.float64]) -> MeshPart:
    """One trimesh mesh moved by its 4x4 node `transform`, in XNA winding and D3D UVs."""
    # Checked first: asking for any derived property could make trimesh fill the cache.
    has_normals = "vertex_normals" in geometry._cache
    linear = transform[:3, :3]
    positions = np.asarray(geometry.vertices, np.float64) @ linear.T + transform[:3, 3]
    faces = np.asarray(geometry.faces, np.int64)
    if np.linalg.det(linear) >= 0:
        faces = faces[:, ::-1]  # counter-clockwise-front (file) to clockwise-front (XNA)
    normals = None
    if has_normals:
        # Normals transform by the inverse transpose; they are renormalized on use.
        normals = np.asarray(geometry.vertex_normals, np.float64) @ np.linalg.inv(linear)
    return MeshPart(positions, faces, normals, _d3d_uvs(geometry), _vertex_colors(geometry))


def _d3d_uvs(geometry: Any) -> NDArray[np.float64] | None:
    """(n, 2) D3D UVs of a trimesh mesh (v flipped from the GL origin), or None."""
    uv = getattr(geometry.visual, "uv", None)
    if uv is None or len(uv) != len(geometry.vertices):
        return None
    d3d = np.array(uv, dtype=np.float64)[:, :2]
    d3d[:, 1] = 1.0 - d3d[:, 1]
    return d3d


def _vertex_colors(geometry: Any) -> NDArray[np.float64] | None:
    """(n, 4) RGBA colours in [0, 1] if the file gave per-vertex colours, else None."""
    # ColorVisuals report kind "vertex" only for colours from the file; otherwise trimesh
    # would hand out its default grey.
    if getattr(geometry.visual, "kind", None) != "vertex":
        return None
    colors = np.asarray(geometry.visual.vertex_colors, dtype=np.float64)
    if colors.shape != (len(geometry.vertices), 4):
        return None
    return colors / 255.0
