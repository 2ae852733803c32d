"""XNA `Matrix` helpers in float64 numpy, with XNA's conventions: row vectors (`v * M`),
right-handed view space, D3D clip depth in [0, 1], and the 4x4 array laid out as XNA's memory
(`m[0] = (M11, M12, M13, M14)`), which is what `EffectParameter.set_value` expects.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

Matrix = npt.NDArray[np.float64]


def identity() -> Matrix:
    return np.eye(4)


def create_look_at(eye: npt.ArrayLike, target: npt.ArrayLike, up: npt.ArrayLike) -> Matrix:
    """`Matrix.CreateLookAt`: the view matrix of a camera at `eye` looking at `target`."""
    eye_v = np.asarray(eye, dtype=np.float64)
    z = eye_v - np.asarray(target, dtype=np.float64)
    z /= np.linalg.norm(z)
    x = np.cross(np.asarray(up, dtype=np.float64), z)
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    m = np.eye(4)
    m[:3, 0], m[:3, 1], m[:3, 2] = x, y, z
    m[3, :3] = -np.array([x @ eye_v, y @ eye_v, z @ eye_v])
    return m


def create_perspective_field_of_view(
    fov_y: float, aspect: float, near: float, far: float
) -> Matrix:
    """`Matrix.CreatePerspectiveFieldOfView` (radians): right-handed, depth 0 at near, 1 at far."""
    if not (0 < fov_y < np.pi and aspect > 0 and 0 < near < far):
        raise ValueError("need 0 < fov < pi, aspect > 0 and 0 < near < far")
    y_scale = 1.0 / np.tan(fov_y / 2.0)
    m = np.zeros((4, 4))
    m[0, 0] = y_scale / aspect
    m[1, 1] = y_scale
    m[2, 2] = far / (near - far)
    m[2, 3] = -1.0
    m[3, 2] = near * far / (near - far)
    return m


def create_rotation_y(radians: float) -> Matrix:
    """`Matrix.CreateRotationY`."""
    c, s = np.cos(radians), np.sin(radians)
    m = np.eye(4)
    m[0, 0], m[0, 2], m[2, 0], m[2, 2] = c, -s, s, c
    return m


def create_rotation_x(radians: float) -> Matrix:
    """`Matrix.CreateRotationX`."""
    c, s = np.cos(radians), np.sin(radians)
    m = np.eye(4)
    m[1, 1], m[1, 2], m[2, 1], m[2, 2] = c, s, -s, c
    return m


def create_rotation_z(radians: float) -> Matrix:
    """`Matrix.CreateRotationZ`."""
    c, s = np.cos(radians), np.sin(radians)
    m = np.eye(4)
    m[0, 0], m[0, 1], m[1, 0], m[1, 1] = c, s, -s, c
    return m


def create_scale(scale: float) -> Matrix:
    m = np.eye(4) * scale
    m[3, 3] = 1.0
    return m


def transform(points: npt.ArrayLike, m: Matrix) -> npt.NDArray[np.float64]:
    """Row vectors (n, 3) or (n, 4) times `m` as XNA does (w = 1 for 3-vectors)."""
    p = np.asarray(points, dtype=np.float64)
    if p.shape[-1] == 3:
        p = np.concatenate([p, np.ones((*p.shape[:-1], 1))], axis=-1)
    result: npt.NDArray[np.float64] = p @ m
    return result
