"""Image comparison: metrics against hand-computed numbers, the silhouette rule, the heat-map
ramp, loading PNG and .npy files, the HTML report, `fxcompat compare`'s exit codes, and the
reference-image fixture with its one real use, the lecture's NormalMap on the sphere."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from PIL import Image

import fxcompat
from fxcompat.cli import main
from fxcompat.compare import (
    DEFAULT_TOLERANCE,
    compare_images,
    corner_background,
    coverage,
    diff_heatmap,
    html_report,
    image_files,
    load_image,
)
from fxcompat.content import load_model, load_texture
from fxcompat.diagnostics import Code, FxError
from fxcompat.runtime import TRANSPARENT, render_effect, xna
from tests.conftest import ROOT
from tests.references import REFERENCES, check_reference


def opaque(rgb: list[list[list[float]]]) -> np.ndarray:
    """(h, w, 3) nested lists -> (h, w, 4) float64 with alpha 1."""
    values = np.asarray(rgb, dtype=np.float64)
    return np.concatenate([values, np.ones((*values.shape[:2], 1))], axis=-1)


def save_png(path: Path, pixels: np.ndarray, mode: str | None = None) -> Path:
    Image.fromarray(pixels, mode).save(path)
    return path


# ---- metrics ---------------------------------------------------------------------------------


def test_metrics_match_the_numbers_worked_by_hand() -> None:
    a = opaque([[[0, 0, 0], [0, 0, 0]], [[0, 0, 0], [0, 0, 0]]])
    b = a.copy()
    b[0, 0, 0] = 0.5  # one red channel off by 0.5
    b[0, 1, 1] = 0.1  # one green channel off by 0.1
    c = compare_images(a, b, tolerance=0.2)
    # 16 channel values: differences 0.5, 0.1 and 14 zeros.
    assert (c.width, c.height, c.pixels) == (2, 2, 4)
    assert c.max_error == 0.5
    assert c.mean_error == pytest.approx(0.6 / 16, abs=1e-15)
    mse = (0.25 + 0.01) / 16  # 0.01625
    assert c.rmse == pytest.approx(math.sqrt(mse), abs=1e-15)
    assert c.psnr == pytest.approx(10 * math.log10(1 / mse), abs=1e-12)  # 17.8915 dB
    assert c.psnr == pytest.approx(17.891466, abs=1e-6)
    assert (c.over_tolerance, c.over_share) == (1, 0.25)  # only 0.5 exceeds 0.2
    assert not c.within() and c.within(allow_share=0.25) and not c.within(allow_share=0.2)


def test_identical_images_have_infinite_psnr_and_no_error() -> None:
    a = np.random.default_rng(1).random((5, 7, 4))
    c = compare_images(a, a.copy())
    assert (c.max_error, c.mean_error, c.rmse, c.over_tolerance) == (0.0, 0.0, 0.0, 0)
    assert c.psnr == math.inf and c.within()


def test_uint8_images_are_on_the_0_1_scale_and_alpha_counts() -> None:
    a = np.zeros((1, 1, 4), dtype=np.uint8)
    b = np.array([[[0, 0, 0, 51]]], dtype=np.uint8)  # alpha off by 51/255 = 0.2
    c = compare_images(a, b, tolerance=0.1)
    assert c.max_error == pytest.approx(0.2, abs=1e-15)
    assert c.mean_error == pytest.approx(0.05, abs=1e-15)
    assert c.rmse == pytest.approx(0.1, abs=1e-15)  # sqrt(0.04 / 4)
    assert c.psnr == pytest.approx(20.0, abs=1e-12)
    assert c.over_tolerance == 1


def test_a_difference_of_exactly_the_tolerance_is_within_it() -> None:
    levels = np.arange(0, 250, dtype=np.uint8)
    a = np.stack([levels] * 4, axis=-1)[None]  # (1, 250, 4)
    assert compare_images(a, a + 2, tolerance=2 / 255).over_tolerance == 0
    assert compare_images(a, a + 3, tolerance=2 / 255).over_tolerance == 250
    assert compare_images(a, a + 1, tolerance=0.0).over_tolerance == 250


def test_different_sizes_are_an_error_giving_both() -> None:
    with pytest.raises(FxError, match=r"'a\.png' \(64x48\) with 'b\.png' \(32x32\)") as info:
        compare_images(np.zeros((48, 64, 4)), np.zeros((32, 32, 4)), names=("'a.png'", "'b.png'"))
    assert info.value.diagnostics[0].code is Code.OPTION
    with pytest.raises(FxError, match="sizes differ"):
        diff_heatmap(np.zeros((2, 2, 4)), np.zeros((2, 3, 4)))


@pytest.mark.parametrize("tolerance", [-0.1, math.nan, math.inf])
def test_a_tolerance_below_zero_or_not_finite_is_an_error(tolerance: float) -> None:
    with pytest.raises(FxError, match="tolerance must be a number >= 0"):
        compare_images(np.zeros((1, 1, 4)), np.zeros((1, 1, 4)), tolerance=tolerance)


def test_image_arrays_of_another_shape_or_type_are_errors() -> None:
    with pytest.raises(FxError, match=r"shape \(4, 4\)"):
        compare_images(np.zeros((4, 4)), np.zeros((4, 4)))
    with pytest.raises(FxError, match="values of type int64"):
        compare_images(np.zeros((1, 1, 4), dtype=np.int64), np.zeros((1, 1, 4)))


# ---- silhouette ------------------------------------------------------------------------------


def square(size: int, top: int, left: int, side: int, *, alpha: bool) -> np.ndarray:
    """A grey square on a background: transparent black (alpha) or opaque CornflowerBlue."""
    background = [0.0, 0.0, 0.0, 0.0] if alpha else [100 / 255, 149 / 255, 237 / 255, 1.0]
    image = np.tile(np.array(background), (size, size, 1))
    image[top : top + side, left : left + side] = [0.5, 0.5, 0.5, 1.0]
    return image


def test_silhouette_from_alpha_counts_pixels_covered_in_one_image_only() -> None:
    a = square(8, 2, 2, 3, alpha=True)
    b = square(8, 2, 3, 3, alpha=True)  # moved right by one: one column gained, one lost
    c = compare_images(a, b)
    assert c.silhouette_mismatch == 6 and c.silhouette_share == 6 / 64
    assert coverage(a).sum() == 9


def test_silhouette_of_opaque_images_uses_the_corner_background() -> None:
    a = square(8, 0, 0, 3, alpha=False)  # the object covers the top-left corner
    b = square(8, 1, 0, 3, alpha=False)  # moved down by one
    np.testing.assert_allclose(corner_background(a[..., :3]), [100 / 255, 149 / 255, 237 / 255])
    assert coverage(a).sum() == 9
    assert compare_images(a, b).silhouette_mismatch == 6


def test_silhouette_ignores_colour_changes_inside_the_shape() -> None:
    a = square(8, 2, 2, 3, alpha=False)
    b = a.copy()
    b[3, 3, :3] = [1.0, 0.0, 0.0]
    c = compare_images(a, b)
    assert (c.silhouette_mismatch, c.over_tolerance) == (0, 1)


def test_each_image_takes_its_own_coverage_rule() -> None:
    transparent = square(8, 2, 2, 3, alpha=True)
    on_blue = square(8, 2, 2, 3, alpha=False)
    assert compare_images(transparent, on_blue).silhouette_mismatch == 0


# ---- heat-map --------------------------------------------------------------------------------


def test_heatmap_colours_at_known_errors() -> None:
    tolerance, scale = 2 / 255, 0.3
    third = (scale - tolerance) / 3
    errors = [0.0, tolerance, tolerance + 1e-6, tolerance + third, scale - third, scale, 0.9]
    a = np.zeros((1, len(errors), 4))
    b = a.copy()
    b[0, :, 1] = errors  # the green channel carries each error
    heat = diff_heatmap(a, b, scale, tolerance=tolerance)
    assert heat.dtype == np.uint8 and heat.shape == (1, len(errors), 4)
    expected = [
        (0, 0, 0),  # equal: black
        (0, 0, 64),  # at the tolerance: dark navy, the top of the within range
        (0, 0, 255),  # just over: full blue, never dark
        (255, 0, 0),  # a third of the way from the tolerance to the scale: red
        (255, 255, 0),  # two thirds: yellow
        (255, 255, 255),  # the scale: white
        (255, 255, 255),  # beyond it: still white
    ]
    assert [tuple(p) for p in heat[0, :, :3]] == expected
    assert (heat[..., 3] == 255).all()


def test_heatmap_scale_must_be_positive() -> None:
    with pytest.raises(FxError, match="scale must be a number > 0"):
        diff_heatmap(np.zeros((1, 1, 4)), np.zeros((1, 1, 4)), 0.0)


# ---- loading ---------------------------------------------------------------------------------


def test_npy_renders_load_as_float_rgba(tmp_path: Path) -> None:
    render = np.array([[[0.25, 1.5, -0.5, 1.0], [0.1, 0.2, 0.3, 0.0]]], dtype=np.float32)
    np.save(tmp_path / "four.npy", render)
    loaded = load_image(tmp_path / "four.npy")
    assert loaded.dtype == np.float64 and loaded.shape == (1, 2, 4)
    np.testing.assert_array_equal(loaded, render.astype(np.float64))  # not clamped
    np.save(tmp_path / "three.npy", render[..., :3])
    np.testing.assert_array_equal(load_image(tmp_path / "three.npy")[..., 3], [[1.0, 1.0]])
    np.save(tmp_path / "bytes.npy", np.full((2, 2, 4), 51, dtype=np.uint8))
    np.testing.assert_allclose(load_image(tmp_path / "bytes.npy"), 0.2)


@pytest.mark.parametrize(
    ("array", "message"),
    [
        (np.zeros((4, 4), dtype=np.float32), r"shape \(4, 4\)"),
        (np.zeros((2, 2, 2), dtype=np.float32), r"shape \(2, 2, 2\)"),
        (np.zeros((0, 2, 4), dtype=np.float32), r"shape \(0, 2, 4\)"),
        (np.full((1, 1, 4), np.nan, dtype=np.float32), "4 values are not finite"),
        (np.zeros((1, 1, 4), dtype=np.int32), "values of type int32"),
    ],
)
def test_npy_files_of_another_shape_or_content_are_errors_naming_the_file(
    tmp_path: Path, array: np.ndarray, message: str
) -> None:
    path = tmp_path / "odd.npy"
    np.save(path, array)
    with pytest.raises(FxError, match=message) as info:
        load_image(path)
    assert str(path) in str(info.value)
    assert info.value.diagnostics[0].code is Code.TEXTURE


def test_png_of_every_mode_loads_as_rgba(tmp_path: Path) -> None:
    grey = save_png(tmp_path / "l.png", np.array([[0, 51, 255]], dtype=np.uint8))
    np.testing.assert_allclose(load_image(grey)[0, 1], [0.2, 0.2, 0.2, 1.0])
    la = np.array([[[51, 102]]], dtype=np.uint8)
    np.testing.assert_allclose(
        load_image(save_png(tmp_path / "la.png", la, "LA"))[0, 0], [0.2, 0.2, 0.2, 0.4]
    )
    rgb = np.array([[[255, 0, 51]]], dtype=np.uint8)
    np.testing.assert_allclose(
        load_image(save_png(tmp_path / "rgb.png", rgb))[0, 0], [1, 0, 0.2, 1]
    )
    rgba = np.array([[[255, 0, 51, 0]]], dtype=np.uint8)
    np.testing.assert_allclose(
        load_image(save_png(tmp_path / "rgba.png", rgba))[0, 0], [1, 0, 0.2, 0]
    )
    wide = save_png(tmp_path / "i16.png", np.array([[0, 13107, 65535]], dtype=np.uint16))
    np.testing.assert_allclose(load_image(wide)[0, :, 0], [0.0, 0.2, 1.0])  # all 16 bits kept


def test_palette_png_loads_with_its_colours(tmp_path: Path) -> None:
    image = Image.new("P", (2, 1))
    image.putpalette([255, 0, 0, 0, 0, 255])
    image.putpixel((1, 0), 1)
    image.save(tmp_path / "p.png")
    np.testing.assert_allclose(load_image(tmp_path / "p.png")[0], [[1, 0, 0, 1], [0, 0, 1, 1]])


def test_missing_unreadable_and_folder_paths_are_errors_naming_them(tmp_path: Path) -> None:
    (tmp_path / "broken.png").write_bytes(b"\x89PNG\r\n\x1a\nnot really")
    (tmp_path / "broken.npy").write_bytes(b"not an array")
    cases = {
        tmp_path / "missing.png": "no such file",
        tmp_path: "it is a folder, not a regular file",
        tmp_path / "broken.png": "cannot load image",
        tmp_path / "broken.npy": "cannot load image",
    }
    for path, message in cases.items():
        with pytest.raises(FxError, match=message) as info:
            load_image(path)
        assert f"{str(path)!r}" in str(info.value)
        assert info.value.diagnostics[0].code is Code.TEXTURE


def test_npz_archive_under_an_npy_name_is_an_error(tmp_path: Path) -> None:
    with (tmp_path / "two.npy").open("wb") as file:
        np.savez(file, a=np.zeros((1, 1, 4)))
    with pytest.raises(FxError, match=r"not a single \.npy array"):
        load_image(tmp_path / "two.npy")


# ---- HTML report -----------------------------------------------------------------------------


@pytest.fixture()
def two_dirs(tmp_path: Path) -> tuple[Path, Path]:
    a, b = tmp_path / "a", tmp_path / "b"
    for d in (a, b, a / "sub", b / "sub"):
        d.mkdir()
    same = np.full((4, 4, 4), 200, dtype=np.uint8)
    changed = same.copy()
    changed[1, 1] = [0, 0, 0, 255]
    save_png(a / "same.png", same)
    save_png(b / "same.png", same)
    np.save(a / "sub" / "moved.npy", same / 255.0)
    save_png(b / "sub" / "moved.npy.png", same)  # another name: one-sided on both sides
    save_png(a / "x&y.png", same)
    save_png(b / "x&y.png", changed)
    save_png(a / "small.png", same)
    save_png(b / "small.png", same[:2])
    (a / "notes.txt").write_text("not an image")
    (a / ".ipynb_checkpoints").mkdir()
    save_png(a / ".ipynb_checkpoints" / "same.png", same)  # hidden: not compared
    return a, b


def test_html_report_shows_every_pair_and_the_one_sided_files(
    two_dirs: tuple[Path, Path], tmp_path: Path
) -> None:
    a, b = two_dirs
    page = tmp_path / "out" / "report.html"
    report = html_report(a, b, page, DEFAULT_TOLERANCE)
    assert [p.name for p in report.pairs] == ["same.png", "small.png", "x&y.png"]
    assert (report.only_a, report.only_b) == (("sub/moved.npy",), ("sub/moved.npy.png",))
    same, small, changed = report.pairs
    assert same.within(0.0) and not changed.within(0.0)
    assert changed.comparison is not None and changed.comparison.over_tolerance == 1
    assert small.comparison is None and small.problem is not None and "4x2" in small.problem
    assert not report.matches
    text = page.read_text(encoding="utf-8")
    assert text.startswith("<!DOCTYPE html>")
    assert "x&amp;y.png" in text and "x&y.png" not in text  # names are escaped
    assert text.count('src="data:image/png;base64,') == 2 * 3  # A, B, diff of two pairs
    assert "Only in A" in text and "sub/moved.npy" in text and "Only in B" in text
    assert "Not compared" in text and "the sizes differ" in text
    assert "<style>" in text and "http" not in text  # self-contained: nothing to fetch
    assert [p.name for p in page.parent.iterdir()] == ["report.html"]


def test_html_report_of_matching_dirs_matches(tmp_path: Path) -> None:
    for side in ("a", "b"):
        (tmp_path / side).mkdir()
        save_png(tmp_path / side / "one.png", np.zeros((2, 2, 4), dtype=np.uint8))
    report = html_report(tmp_path / "a", tmp_path / "b", tmp_path / "r.html")
    assert report.matches and len(report.pairs) == 1


def test_html_report_refuses_missing_or_empty_dirs_and_writes_nothing(tmp_path: Path) -> None:
    (tmp_path / "empty").mkdir()
    page = tmp_path / "r.html"
    with pytest.raises(FxError, match="no such directory"):
        html_report(tmp_path / "nope", tmp_path / "empty", page)
    with pytest.raises(FxError, match=r"no PNG or \.npy images"):
        html_report(tmp_path / "empty", tmp_path / "empty", page)
    assert not page.exists()


def test_image_files_finds_pngs_and_npys_in_subfolders(two_dirs: tuple[Path, Path]) -> None:
    assert sorted(image_files(two_dirs[0])) == [
        "same.png",
        "small.png",
        "sub/moved.npy",
        "x&y.png",
    ]


# ---- the command -----------------------------------------------------------------------------


@pytest.fixture()
def pair(tmp_path: Path) -> tuple[Path, Path, Path]:
    base = np.zeros((4, 6, 4), dtype=np.uint8)
    base[..., 3] = 255
    other = base.copy()
    other[0, 0, 0] = 3  # one pixel three steps off
    return (
        save_png(tmp_path / "a.png", base),
        save_png(tmp_path / "same.png", base),
        save_png(tmp_path / "b.png", other),
    )


def test_compare_exits_0_when_the_images_match(pair: Any, capsys: Any) -> None:
    a, same, _ = pair
    assert main(["compare", str(a), str(same)]) == 0
    out = capsys.readouterr().out
    assert "PSNR           inf (identical)" in out and out.rstrip().splitlines()[-1].startswith(
        "match"
    )


def test_compare_exits_1_when_they_differ_and_writes_the_diff(
    pair: Any, tmp_path: Path, capsys: Any
) -> None:
    a, _, b = pair
    diff = tmp_path / "diffs" / "d.png"
    assert main(["compare", str(a), str(b), "--diff", str(diff)]) == 1
    out = capsys.readouterr().out
    assert "differ: 1 pixels" in out and "max error      0.011765 (3/255)" in out
    heat = np.asarray(Image.open(diff))
    assert heat.shape == (4, 6, 4) and tuple(heat[0, 0, :3]) != (0, 0, 0)
    assert (heat[1:, :, :3] == 0).all()


def test_png_compression_sets_the_heat_maps_level(pair: Any, tmp_path: Path) -> None:
    a, _, b = pair
    stored, smallest = tmp_path / "d0.png", tmp_path / "d9.png"
    for level, diff in (("0", stored), ("9", smallest)):
        command = ["compare", str(a), str(b), "--png-compression", level]
        assert main([*command, "--diff", str(diff)]) == 1
    assert stored.stat().st_size > smallest.stat().st_size  # 0 stores the pixels as they are
    np.testing.assert_array_equal(np.asarray(Image.open(stored)), np.asarray(Image.open(smallest)))
    with pytest.raises(SystemExit) as info:
        main(["compare", str(a), str(b), "--diff", str(stored), "--png-compression", "10"])
    assert info.value.code == 2
    pages = [tmp_path / f"report{level}.html" for level in (0, 9)]
    for level, page in zip((0, 9), pages, strict=True):  # the report's images too
        html_report(tmp_path, tmp_path, page, png_compression=level)
    assert pages[0].stat().st_size > pages[1].stat().st_size


def test_tolerance_is_in_8_bit_steps_and_a_share_may_be_allowed(pair: Any) -> None:
    a, _, b = pair
    assert main(["compare", str(a), str(b), "--tolerance", "3"]) == 0
    assert main(["compare", str(a), str(b), "--tolerance", "2.9"]) == 1
    assert main(["compare", str(a), str(b), "--allow-share", str(1 / 24)]) == 0
    assert main(["compare", str(a), str(b), "--allow-share", "0.04"]) == 1


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        (["missing.png"], "no such file"),
        (["small.png"], "the sizes differ"),
        (["a.png", "--tolerance", "-1"], "--tolerance must be a number >= 0"),
        (["a.png", "--allow-share", "2"], "allowed share must be 0-1"),
        (["a.png", "--scale", "0"], "scale must be a number > 0"),
        ([".", "--tolerance", "1"], "is a directory; compare directories with --html"),
    ],
)
def test_compare_exits_2_on_a_user_error_and_writes_nothing(
    pair: Any, tmp_path: Path, capsys: Any, extra: list[str], message: str
) -> None:
    a = pair[0]
    save_png(tmp_path / "small.png", np.zeros((2, 2, 4), dtype=np.uint8))
    before = sorted(tmp_path.iterdir())
    second, *options = extra
    diff = tmp_path / "out" / "d.png"
    args = [str(a), str(tmp_path / second), "--diff", str(diff), *options]
    assert main(["compare", *args]) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err
    assert sorted(tmp_path.iterdir()) == before  # no diff, no folder, no temporary file


def test_compare_with_html_compares_directories(
    two_dirs: tuple[Path, Path], tmp_path: Path, capsys: Any
) -> None:
    a, b = two_dirs
    page = tmp_path / "r.html"
    assert main(["compare", str(a), str(b), "--html", str(page)]) == 1
    out = capsys.readouterr().out
    assert "sub/moved.npy: only in A" in out and "small.png: not compared" in out
    assert "1 of 3 pairs match" in out and page.exists()


def test_compare_refuses_diff_with_html(two_dirs: tuple[Path, Path], tmp_path: Path) -> None:
    a, b = two_dirs
    page = tmp_path / "r.html"
    assert main(["compare", str(a), str(b), "--html", str(page), "--diff", "d.png"]) == 2
    assert not page.exists()


def test_usage_errors_exit_2_as_argparse_does(capsys: Any) -> None:
    with pytest.raises(SystemExit) as info:
        main(["compare", "only-one.png"])
    assert info.value.code == 2
    with pytest.raises(SystemExit) as info:
        main(["compare", "a.png", "b.png", "--tolerance", "lots"])
    assert info.value.code == 2


# ---- the reference fixture -------------------------------------------------------------------


def test_check_reference_passes_fails_and_updates_only_when_told(tmp_path: Path) -> None:
    reference, out = tmp_path / "refs" / "thing.png", tmp_path / "out"
    image = np.full((3, 3, 4), 128, dtype=np.uint8)
    with pytest.raises(pytest.fail.Exception, match="no reference image"):
        check_reference(reference, image, out_dir=out)
    assert not reference.exists() and (out / "thing.actual.png").exists()
    check_reference(reference, image, out_dir=out, update=True)
    check_reference(reference, image, out_dir=out)  # now it matches
    changed = image.copy()
    changed[1, 1, 0] = 140
    with pytest.raises(pytest.fail.Exception, match=r"differs from .*1 pixels") as info:
        check_reference(reference, changed, out_dir=out)
    assert "max error" in str(info.value) and "--update-references" in str(info.value)
    assert (out / "thing.diff.png").exists()
    np.testing.assert_array_equal(np.asarray(Image.open(reference)), image)  # left alone
    check_reference(reference, changed, out_dir=out, tolerance=12 / 255)
    with pytest.raises(pytest.fail.Exception, match="the render is 2x3 but"):
        check_reference(reference, image[:, :2], out_dir=out)


EFFECT = ROOT / "effects" / "NormalMap.fx"
SPHERE_SIZE = (64, 64)


@pytest.fixture(scope="module")
def brick_sphere() -> tuple[Any, Any, Any]:
    textures = ROOT / "textures"
    return (
        load_model(ROOT / "models" / "sphere.obj"),
        load_texture(textures / "brick_color.png"),
        load_texture(textures / "brick_normal.png"),
    )


def render_brick_sphere(ctx: Any, brick_sphere: Any, **values: Any) -> np.ndarray:
    """NormalMap.fx on the shipped sphere with the brick textures, seen from (0, 0, 3)."""
    mesh, color, normal = brick_sphere
    effect = fxcompat.load_effect(EFFECT, ctx=ctx)
    effect.parameters["World"].set_value(xna.identity())
    effect.parameters["View"].set_value(xna.create_look_at((0, 0, 3), (0, 0, 0), (0, 1, 0)))
    effect.parameters["Projection"].set_value(
        xna.create_perspective_field_of_view(np.pi / 4, 1.0, 0.1, 100.0)
    )
    effect.parameters["ColorMap"].set_value(color)
    effect.parameters["NormalMap"].set_value(normal)
    for name, value in values.items():
        effect.parameters[name].set_value(value)
    # The reference keeps the shader's alpha over transparent black: the silhouette shows.
    return render_effect(effect, mesh, SPHERE_SIZE, TRANSPARENT, keep_alpha=True)


def test_normalmap_sphere_matches_its_reference(
    ctx: Any, brick_sphere: Any, assert_matches_reference: Any
) -> None:
    assert_matches_reference("normalmap/brick-sphere", render_brick_sphere(ctx, brick_sphere))


@pytest.mark.parametrize(
    "change",
    [
        {"AmbientIntensity": 0.2},
        {"LightDirection": [0.577, 0.577, -0.577]},
        {"World": xna.create_rotation_y(0.3)},
    ],
)
def test_the_reference_catches_a_changed_render(
    ctx: Any, brick_sphere: Any, tmp_path: Path, change: dict[str, Any]
) -> None:
    reference = REFERENCES / "normalmap" / "brick-sphere.png"
    if not reference.exists():
        pytest.skip("no reference yet: run pytest --update-references")
    changed = render_brick_sphere(ctx, brick_sphere, **change)
    # Never with update=True: this render must not become the reference.
    with pytest.raises(pytest.fail.Exception, match="the render differs"):
        check_reference(reference, changed, out_dir=tmp_path)
