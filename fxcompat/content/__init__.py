"""The content pipeline: models, vertex channels, tangent frames and textures, in XNA conventions.

Models load into `MeshData` (clockwise-front triangles, D3D UVs with (0, 0) top-left), an
effect's vertex inputs decide which channels `build_vertex_channels` makes (tangent frames only
when TANGENT0/BINORMAL0 are read), and images load into `TextureData` (row 0 the top row).
"""

from fxcompat.content.mesh import MeshData, build_vertex_channels, generate_normals, load_model
from fxcompat.content.primitives import torus, uv_sphere, write_obj, y_up
from fxcompat.content.tangents import TangentFrames, tangent_frames
from fxcompat.content.textures import (
    CUBE_FACES,
    TextureData,
    encode_normal_map,
    generate_mipmaps,
    height_to_normal_map,
    load_texture,
    make_texture,
)
from fxcompat.content.tol import tol

__all__ = [
    "CUBE_FACES",
    "MeshData",
    "TangentFrames",
    "TextureData",
    "build_vertex_channels",
    "encode_normal_map",
    "generate_mipmaps",
    "generate_normals",
    "height_to_normal_map",
    "load_model",
    "load_texture",
    "make_texture",
    "tangent_frames",
    "tol",
    "torus",
    "uv_sphere",
    "write_obj",
    "y_up",
]
