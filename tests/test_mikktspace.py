"""MikkTSpace mode's own behaviour: which vertices it splits (handedness, disconnected fans,
sub-groups) and welds (equal position, normal and UV), the re-indexed output, its order
independence, and how the reference's order-dependent or empty cases come out here."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pytest

from fxcompat.content import TangentFrames, tangent_frames
from tests.tangent_cases import (
    Mesh,
    assert_valid_frames,
    bumpy_mesh,
    cone_fan,
    corner_frames,
    mirrored_sheet,
    plus_z,
    torus_mesh,
    unit_quad,
    welded_pole_sphere,
)


def mikk(mesh: Mesh) -> TangentFrames:
    return tangent_frames(*mesh, mode="mikktspace")


@pytest.mark.parametrize(
    "mesh",
    [
        pytest.param(lambda: torus_mesh(16), id="torus"),
        pytest.param(mirrored_sheet, id="mirror"),
        pytest.param(welded_pole_sphere, id="welded-pole"),
        pytest.param(cone_fan, id="cone-fan"),
    ],
)
def test_every_corner_stays_on_its_input_vertex(mesh: Callable[[], Mesh]) -> None:
    positions, normals, uvs, faces = mesh()
    frames = tangent_frames(positions, normals, uvs, faces, mode="mikktspace")
    assert_valid_frames(frames)
    np.testing.assert_array_equal(frames.source[: len(positions)], np.arange(len(positions)))
    np.testing.assert_array_equal(frames.source[frames.faces], faces)
    unit = normals / np.linalg.norm(normals, axis=1, keepdims=True)
    np.testing.assert_allclose(frames.normals, unit[frames.source], atol=1e-7)
    assert frames.report["split_vertices"] == len(frames.source) - len(positions)


def test_smooth_closed_mesh_is_not_split() -> None:
    positions, normals, uvs, faces = torus_mesh(32)
    frames = tangent_frames(positions, normals, uvs, faces, mode="mikktspace")
    assert len(frames.source) == len(positions)
    np.testing.assert_array_equal(frames.faces, faces)
    assert not frames.fallback.any()


def test_shared_mirror_seam_is_split_by_handedness() -> None:
    positions, normals, uvs, faces = mirrored_sheet()
    frames = tangent_frames(positions, normals, uvs, faces, mode="mikktspace")
    seam = np.flatnonzero(positions[:, 0] == 0)
    copies = np.arange(len(positions), len(frames.source))
    np.testing.assert_array_equal(np.sort(frames.source[copies]), seam)
    assert not frames.fallback.any() and not frames.cancelled.any()
    tangents, signs = corner_frames(frames)
    left = np.repeat(positions[faces, 0].max(axis=1) <= 0, 3)
    np.testing.assert_allclose(tangents[left], np.tile([-1, 0, 0], (left.sum(), 1)), atol=1e-7)
    np.testing.assert_allclose(tangents[~left], np.tile([1, 0, 0], ((~left).sum(), 1)), atol=1e-7)
    assert np.all(signs[left] == -1.0) and np.all(signs[~left] == 1.0)


def test_triangle_soup_is_welded_like_the_indexed_mesh() -> None:
    positions, normals, uvs, faces = bumpy_mesh()
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    indexed = corner_frames(mikk((positions, normals, uvs, faces)))
    corners = faces.ravel()
    soup = (
        positions[corners],
        normals[corners],
        uvs[corners],
        np.arange(corners.size).reshape(-1, 3),
    )
    welded = corner_frames(mikk(soup))
    np.testing.assert_allclose(welded[0], indexed[0], atol=1e-7)
    np.testing.assert_array_equal(welded[1], indexed[1])


def test_corner_frames_do_not_depend_on_face_order_or_corner_rotation() -> None:
    positions, normals, uvs, faces = bumpy_mesh()
    base_t, base_w = corner_frames(mikk((positions, normals, uvs, faces)))
    rng = np.random.default_rng(3)
    order = rng.permutation(len(faces))
    shift = rng.integers(0, 3, len(faces))
    rotated = np.stack([np.roll(f, s) for f, s in zip(faces[order], shift, strict=True)])
    tangents, signs = corner_frames(mikk((positions, normals, uvs, rotated)))
    # Corner j of rotated face i is corner (j - shift) % 3 of original face order[i].
    original = 3 * order[:, None] + (np.arange(3)[None, :] - shift[:, None]) % 3
    np.testing.assert_allclose(tangents, base_t[original.ravel()], atol=1e-6)
    np.testing.assert_array_equal(signs, base_w[original.ravel()])


def test_reversed_winding_negates_w_and_keeps_t() -> None:
    positions, normals, uvs, faces = bumpy_mesh()
    base_t, base_w = corner_frames(mikk((positions, normals, uvs, faces)))
    tangents, signs = corner_frames(mikk((positions, normals, uvs, faces[:, ::-1])))
    reversed_corners = (3 * np.arange(len(faces))[:, None] + [2, 1, 0]).ravel()
    np.testing.assert_allclose(tangents, base_t[reversed_corners], atol=1e-6)
    np.testing.assert_array_equal(signs, -base_w[reversed_corners])


def test_bow_tie_vertex_is_split_into_its_two_fans() -> None:
    # Two triangles that share only vertex 0 (same position, normal and UV for both) are two
    # groups there, as in the reference: vertex 0 becomes two output vertices.
    positions = np.array([[0.0, 0, 0], [1, 1, 0], [1, -1, 0], [-1, -1, 0], [-1, 1, 0]])
    uvs = np.array([[0.5, 0.5], [1, 0], [1, 1], [0, 0], [0, 1]])  # the left one mirrored
    faces = np.array([[0, 1, 2], [0, 3, 4]])
    frames = tangent_frames(positions, plus_z(5), uvs, faces, mode="mikktspace")
    assert_valid_frames(frames)
    assert frames.source.tolist() == [0, 1, 2, 3, 4, 0]
    assert frames.faces[1, 0] == 5


def test_zero_uv_area_triangle_joins_its_neighbours_group() -> None:
    # The middle triangle of the fan around vertex 4 has zero UV area: it contributes nothing,
    # takes its neighbours' handedness and keeps the fan one group (no split, no fallback).
    positions, normals, uvs, faces = bumpy_mesh(3, 3)
    zero = int(np.flatnonzero((faces == 4).any(axis=1))[0])
    uvs = uvs.copy()
    corners = [v for v in faces[zero] if v != 4]
    uvs[corners] = uvs[corners[0]]
    frames = tangent_frames(positions, normals, uvs, faces, mode="mikktspace")
    assert_valid_frames(frames)
    assert frames.report["zero_uv_area_triangles"] >= 1
    assert len(frames.source) == len(positions)
    assert not frames.fallback[4]


@pytest.mark.parametrize("triangles", [6, 8])
def test_exactly_opposite_members_split_into_sub_groups(triangles: int) -> None:
    positions, normals, uvs, faces = cone_fan(triangles)
    frames = tangent_frames(positions, normals, uvs, faces, mode="mikktspace")
    assert_valid_frames(frames)
    centre = frames.faces[faces == 0]
    assert len(np.unique(centre)) > 1 and not frames.fallback[centre].any()


def test_welded_pole_with_even_segments_gives_corners_their_own_frames() -> None:
    frames = mikk(welded_pole_sphere(segments=16))
    pole = frames.faces[welded_pole_sphere(segments=16)[3] == 0]
    assert len(np.unique(pole)) == 16 and not frames.fallback[pole].any()


def test_welded_pole_with_odd_segments_cancels_and_is_reported() -> None:
    frames = mikk(welded_pole_sphere(segments=15))
    assert_valid_frames(frames)
    assert frames.fallback[0] and frames.cancelled[0]
    assert frames.report["cancelled"] == 1


def test_report_counts_each_fallback() -> None:
    positions, faces = unit_quad()
    positions = np.vstack([positions, [[2.0, 0.0, 0.0]]])  # an unreferenced vertex
    uvs = np.vstack([np.full((4, 2), 0.25), [[0, 0]]])
    frames = tangent_frames(positions, plus_z(5), uvs, faces, mode="mikktspace")
    assert frames.report == {
        "normals_replaced": 0,
        "unreferenced": 1,
        "zero_uv_area_triangles": 2,
        "degenerate_triangles": 0,
        "split_vertices": 0,
        "fallback_unweighted": 0,
        "fallback_binormal": 0,
        "fallback_axis": 5,
        "cancelled": 0,
    }
