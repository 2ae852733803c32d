"""Image comparison: loading renders, the metrics, the diff heat-map, the HTML report and the
`fxcompat compare` command.

This module owns how two images of the same size are judged against each other, on one 0-1
float64 scale whatever the files held: PNG (any mode) or `.npy` renders from
`fxcompat render --format npy`. The metrics are over every channel, alpha included; a pixel
is "over the tolerance" when its largest channel difference exceeds the tolerance. The
silhouette rule (which pixels an image "covers") is in `coverage`. Every file written here
appears whole or not at all (`fxcompat.files`).
"""

from __future__ import annotations

import argparse
import base64
import html
import math
import sys
from os import PathLike
from pathlib import Path

import numpy as np
from numpy.typing import ArrayLike, NDArray

from fxcompat.diagnostics import Code, FxError
from fxcompat.files import load_check, write_bytes_atomically
from fxcompat.png import DEFAULT_PNG_COMPRESSION, png_bytes
from fxcompat.records import record

F64 = NDArray[np.float64]
U8 = NDArray[np.uint8]

# Two 8-bit steps: what rounding and filtering differ by between drivers and GPUs.
DEFAULT_TOLERANCE = 2 / 255
# The error the heat-map shows as white: a quarter of the range, 64 steps.
DEFAULT_SCALE = 64 / 255
IMAGE_SUFFIXES = (".png", ".npy")
MAX_IMAGE_BYTES = (16384 * 16384 * 16) + (1 << 20)  # the largest render: 16384² RGBA32F .npy
# Pixels an image compared may have, judged from its header before anything is decoded: a
# few KiB of PNG can claim gigabytes. 4096² is beyond the largest render the default render
# budget writes, and keeps two images, their difference and the heat-map within 2 GiB.
MAX_COMPARE_PIXELS = 4096 * 4096
# Differences within this of the tolerance count as within it, so that 8-bit steps (k/255,
# not exact in binary) compare as the integers they are.
_SLACK = 1e-9
_WIDE_GREY = ("I;16", "I;16B", "I;16L", "I")  # Pillow's modes for 16-bit greyscale PNGs


@record(frozen=True, slots=True)
class Comparison:
    # The metrics of image B against image A, all on the 0-1 scale: the largest and mean
    # absolute channel difference, the root of the mean squared difference, PSNR in dB with
    # peak 1 (inf when identical), the pixels whose largest channel difference exceeds
    # `tolerance`, and the pixels covered in exactly one image (see `coverage`).
    width: int
    height: int
    tolerance: float
    max_error: float
    mean_error: float
    rmse: float
    psnr: float
    over_tolerance: int
    silhouette_mismatch: int

    @property
    def pixels(self) -> int:
        return self.width * self.height

    @property
    def over_share(self) -> float:
        """The share (0-1) of pixels over the tolerance."""
        return self.over_tolerance / self.pixels

    @property
    def silhouette_share(self) -> float:
        """The share (0-1) of pixels covered in exactly one image."""
        return self.silhouette_mismatch / self.pixels

    def within(self, allow_share: float = 0.0) -> bool:
        """True when at most `allow_share` (0-1) of the pixels are over the tolerance."""
        return self.over_share <= allow_share


# ---- loading ---------------------------------------------------------------------------------


def load_image(path: str | PathLike[str]) -> F64:
    """Load a PNG (or any image Pillow reads) or a `.npy` render as RGBA.

    A PNG of any mode (greyscale, greyscale + alpha, palette, RGB, RGBA, 16-bit greyscale) is
    converted to RGBA, opaque where it has no alpha. A `.npy` file holds an (h, w, 4) or
    (h, w, 3) array, float (as `fxcompat render --format npy` writes: values as the shader
    returned them, not clamped) or uint8; three channels get an opaque alpha.

    Args:
        path: the file; `.npy` by its suffix, anything else is read by Pillow.

    Returns:
        (h, w, 4) float64, 0-1 for 8- and 16-bit files, row 0 the top row.

    Raises:
        FxError: (code E0101) naming the file, if it is missing, unreadable, not an image,
            of another shape, or holds values that are not finite.
    """
    file, shown = Path(path), str(path)
    # only a regular file; and `--diff` may then not replace it
    load_check(file, shown, MAX_IMAGE_BYTES, "an image", Code.TEXTURE, "image")
    if file.suffix.lower() == ".npy":
        return _read_npy(file, shown)
    return _read_picture(file, shown)


def _too_large(shown: str, width: int, height: int) -> FxError | None:
    if width * height <= MAX_COMPARE_PIXELS:
        return None
    return FxError.at(
        Code.TEXTURE,
        f"cannot load image {shown!r}: its header says {width}x{height} pixels; fxcompat "
        f"compares images of at most {MAX_COMPARE_PIXELS} pixels (4096x4096), so it is not read",
    )


def _npy_shape(file: Path) -> tuple[int, ...] | None:
    """The array shape a `.npy` header declares, or None when it has no readable header."""
    try:
        with file.open("rb") as stream:
            version = np.lib.format.read_magic(stream)
            if version == (1, 0):
                shape, _, _ = np.lib.format.read_array_header_1_0(stream)
            elif version == (2, 0):
                shape, _, _ = np.lib.format.read_array_header_2_0(stream)
            else:  # a later format: np.load judges it
                return None
    except (OSError, ValueError, SyntaxError, EOFError):
        return None
    return tuple(int(n) for n in shape)


def _read_npy(file: Path, shown: str) -> F64:
    shape = _npy_shape(file)
    if shape is not None and len(shape) >= 2:
        refused = _too_large(shown, shape[1], shape[0])
        if refused is not None:
            raise refused
    try:
        data = np.load(file, allow_pickle=False)
    except (OSError, ValueError, EOFError) as exc:
        raise _unreadable(shown, exc) from exc
    if not isinstance(data, np.ndarray):  # an .npz archive under a .npy name
        data.close()
        raise FxError.at(Code.TEXTURE, f"cannot load image {shown!r}: not a single .npy array")
    return _rgba_from_array(data, f"cannot load image {shown!r}")


def _read_picture(file: Path, shown: str) -> F64:
    from PIL import Image  # imported here: only loading pictures needs Pillow

    try:
        with Image.open(file) as image:
            refused = _too_large(shown, *image.size)  # before decoding: a bomb stays unread
            if refused is not None:
                raise refused
            image.load()
            if image.mode in _WIDE_GREY:  # keep all 16 bits rather than Pillow's 8-bit clip
                grey = np.clip(np.asarray(image, dtype=np.float64) / 65535.0, 0.0, 1.0)
                return _with_alpha(np.repeat(grey[..., None], 3, axis=-1))
            return np.asarray(image.convert("RGBA"), dtype=np.float64) / 255.0
    except (OSError, ValueError, SyntaxError, Image.DecompressionBombError) as exc:
        raise _unreadable(shown, exc) from exc


def _unreadable(shown: str, exc: BaseException) -> FxError:
    text = str(exc).strip()
    reason = text.splitlines()[0] if text else type(exc).__name__
    return FxError.at(Code.TEXTURE, f"cannot load image {shown!r}: {reason}")


def as_rgba(image: ArrayLike, what: str = "image") -> F64:
    """An image array as (h, w, 4) float64: uint8 is divided by 255, float kept as it is,
    three channels get an opaque alpha. FxError (E0101) for another shape or dtype."""
    return _rgba_from_array(np.asarray(image), what)


def _rgba_from_array(data: NDArray[np.generic], what: str) -> F64:
    if data.ndim != 3 or data.shape[2] not in (3, 4) or 0 in data.shape:
        raise FxError.at(
            Code.TEXTURE,
            f"{what}: an array of shape {data.shape}; expected (height, width, 4) or "
            "(height, width, 3)",
        )
    if data.dtype == np.uint8:
        values = data.astype(np.float64) / 255.0
    elif np.issubdtype(data.dtype, np.floating):
        values = data.astype(np.float64)
    else:
        raise FxError.at(
            Code.TEXTURE, f"{what}: values of type {data.dtype}; expected float or uint8"
        )
    bad = int(np.count_nonzero(~np.isfinite(values)))
    if bad:
        raise FxError.at(Code.TEXTURE, f"{what}: {bad} values are not finite (NaN or infinity)")
    return _with_alpha(values)


def _with_alpha(values: F64) -> F64:
    if values.shape[2] == 4:
        return values
    return np.concatenate([values, np.ones((*values.shape[:2], 1))], axis=-1)


# ---- metrics ---------------------------------------------------------------------------------


def compare_images(
    a: ArrayLike,
    b: ArrayLike,
    tolerance: float = DEFAULT_TOLERANCE,
    *,
    names: tuple[str, str] = ("the first image", "the second image"),
) -> Comparison:
    """The metrics of `b` against `a`.

    Args:
        a, b: (h, w, 4) or (h, w, 3) images, float 0-1 (as `load_image` gives) or uint8.
        tolerance: the largest channel difference (0-1) a pixel may have and still match.
        names: how an error message calls the two images.

    Returns:
        The `Comparison`.

    Raises:
        FxError: (E0300) if the sizes differ, saying both, or the tolerance is not >= 0.

    >>> c = compare_images([[[0, 0, 0, 1.0]]], [[[0.5, 0, 0, 1.0]]], tolerance=0.1)
    >>> c.max_error, c.mean_error, c.rmse, c.over_tolerance
    (0.5, 0.125, 0.25, 1)
    """
    first, second = as_rgba(a, names[0]), as_rgba(b, names[1])
    check_tolerance(tolerance, "tolerance")
    _check_same_size(first, second, names)
    diff = np.abs(first - second)
    mse = float(np.mean(diff**2))
    silhouette = coverage(first, tolerance) != coverage(second, tolerance)
    height, width = first.shape[:2]
    return Comparison(
        width=width,
        height=height,
        tolerance=tolerance,
        max_error=float(diff.max()),
        mean_error=float(diff.mean()),
        rmse=math.sqrt(mse),
        psnr=math.inf if mse == 0.0 else 10.0 * math.log10(1.0 / mse),
        over_tolerance=int(np.count_nonzero(pixel_error(first, second) > tolerance + _SLACK)),
        silhouette_mismatch=int(np.count_nonzero(silhouette)),
    )


def check_tolerance(value: float, what: str) -> None:
    if not (math.isfinite(value) and value >= 0.0):
        raise FxError.at(Code.OPTION, f"{what} must be a number >= 0, not {value!r}")


def _check_same_size(a: F64, b: F64, names: tuple[str, str]) -> None:
    if a.shape[:2] != b.shape[:2]:
        raise FxError.at(
            Code.OPTION,
            f"cannot compare {names[0]} ({size_text(a)}) with {names[1]} ({size_text(b)}): "
            "the sizes differ",
        )


def size_text(image: F64) -> str:
    """'WIDTHxHEIGHT', as `--size` spells it."""
    return f"{image.shape[1]}x{image.shape[0]}"


def pixel_error(a: F64, b: F64) -> F64:
    """(h, w): each pixel's largest absolute channel difference, alpha included."""
    diff: F64 = np.abs(a - b).max(axis=-1)
    return diff


def coverage(image: F64, tolerance: float = DEFAULT_TOLERANCE) -> NDArray[np.bool_]:
    """(h, w): the pixels an (h, w, 4) image covers, for the silhouette metric.

    The rule, per image: if any pixel's alpha is below 1, the image has a meaningful alpha
    (a render with `--keep-alpha`, or the tests' transparent clear) and a pixel is covered
    where its alpha is above 0. If every pixel is opaque, the background is the colour that
    most of the four corner pixels share (ties: top-left, top-right, bottom-left,
    bottom-right first), and a pixel is covered where some RGB channel differs from it by more
    than the tolerance. An image whose object reaches every corner has no background to find.
    """
    alpha = image[..., 3]
    if np.any(alpha < 1.0):
        return alpha > 0.0
    rgb = image[..., :3]
    distance = np.abs(rgb - corner_background(rgb)).max(axis=-1)
    covered: NDArray[np.bool_] = distance > tolerance + _SLACK
    return covered


def corner_background(rgb: F64) -> F64:
    """(3,): the colour most of the four corners of an (h, w, 3) image share."""
    corners = rgb[[0, 0, -1, -1], [0, -1, 0, -1]]
    agree = np.all(corners[:, None, :] == corners[None, :, :], axis=-1).sum(axis=1)
    background: F64 = corners[int(np.argmax(agree))]  # argmax: the first of the most agreed
    return background


# ---- heat-map --------------------------------------------------------------------------------

# The colour ramp: positions 0-1 and their colours, black -> blue -> red -> yellow -> white.
_RAMP_AT = np.array([0.0, 0.25, 0.5, 0.75, 1.0])
_RAMP_RGB = np.array([[0, 0, 0], [0, 0, 1], [1, 0, 0], [1, 1, 0], [1, 1, 1]], dtype=np.float64)
# Errors within the tolerance stay in the ramp's first sixteenth (black to dark navy); errors
# over it start at full blue, so a pixel that fails is never dark.
_WITHIN_TOP = 1 / 16
_OVER_FROM = 0.25


def diff_heatmap(
    a: ArrayLike,
    b: ArrayLike,
    scale: float = DEFAULT_SCALE,
    *,
    tolerance: float = DEFAULT_TOLERANCE,
) -> U8:
    """The diff heat-map: each pixel's largest channel error through the colour ramp.

    Equal pixels are black; errors up to the tolerance go from black to dark navy
    (0, 0, 64); errors over it go from blue (0, 0, 255) just over the tolerance, through red
    (a third of the way from the tolerance to `scale`) and yellow (two thirds) to white, at
    `scale` and beyond.

    Args:
        a, b: images of one size, as `compare_images` takes them.
        scale: the error (0-1) shown as white; must be > 0.
        tolerance: the error (0-1) up to which a pixel matches.

    Returns:
        (h, w, 4) uint8 RGBA, opaque.

    Raises:
        FxError: (E0300) if the sizes differ or `scale`/`tolerance` is out of range.
    """
    first, second = as_rgba(a, "the first image"), as_rgba(b, "the second image")
    _check_same_size(first, second, ("the first image", "the second image"))
    check_tolerance(tolerance, "tolerance")
    check_scale(scale)
    at = ramp_position(pixel_error(first, second), tolerance, scale)
    rgb = np.stack([np.interp(at, _RAMP_AT, _RAMP_RGB[:, c]) for c in range(3)], axis=-1)
    alpha = np.ones((*at.shape, 1))
    return to_rgba8(np.concatenate([rgb, alpha], axis=-1))


def check_scale(value: float) -> None:
    if not (math.isfinite(value) and value > 0.0):
        raise FxError.at(Code.OPTION, f"the heat-map scale must be a number > 0, not {value!r}")


def ramp_position(error: F64, tolerance: float, scale: float) -> F64:
    """Where each error lies on the ramp (0-1); see `diff_heatmap`."""
    within = error <= tolerance + _SLACK
    below = _WITHIN_TOP * np.minimum(error / max(tolerance, _SLACK), 1.0)
    span = scale - tolerance
    over = np.clip((error - tolerance) / span, 0.0, 1.0) if span > 0 else np.ones_like(error)
    above = _OVER_FROM + (1.0 - _OVER_FROM) * over
    position: F64 = np.where(within, below, above)
    return position


def to_rgba8(image: F64) -> U8:
    """An (h, w, 4) 0-1 image as uint8, clamped and rounded."""
    return np.rint(np.clip(image, 0.0, 1.0) * 255.0).astype(np.uint8)


def write_png(
    path: str | PathLike[str], rgba8: U8, compression: int = DEFAULT_PNG_COMPRESSION
) -> None:
    """Write an (h, w, 4) uint8 image as PNG (zlib level `compression`, 0-9), atomically,
    making missing folders."""
    write_file(Path(path), png_bytes(rgba8, compression))


def write_file(path: Path, data: bytes) -> None:
    """Write `data` atomically; FxError (E0300) naming the file if it cannot be written."""
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        write_bytes_atomically(path, data)
    except OSError as exc:
        reason = exc.strerror or type(exc).__name__
        raise FxError.at(Code.OPTION, f"cannot write {str(path)!r}: {reason}") from exc


# ---- the HTML report -------------------------------------------------------------------------


@record(frozen=True, slots=True)
class PairResult:
    # One image name found in both directories: its comparison, or why none was possible
    # (an unreadable file, different sizes), which counts as a difference.
    name: str
    comparison: Comparison | None
    problem: str | None = None

    def within(self, allow_share: float) -> bool:
        return self.comparison is not None and self.comparison.within(allow_share)


@record(frozen=True, slots=True)
class Report:
    # What `html_report` found: the pairs in name order, the names on one side only, and the
    # settings it judged by (tolerance and heat-map scale 0-1, allowed share of pixels 0-1).
    pairs: tuple[PairResult, ...]
    only_a: tuple[str, ...]
    only_b: tuple[str, ...]
    tolerance: float
    allow_share: float
    scale: float

    @property
    def matches(self) -> bool:
        """Every pair within the tolerance and no image on one side only."""
        pairs_match = all(p.within(self.allow_share) for p in self.pairs)
        return pairs_match and not self.only_a and not self.only_b


def html_report(
    dir_a: str | PathLike[str],
    dir_b: str | PathLike[str],
    out_html: str | PathLike[str],
    tolerance: float = DEFAULT_TOLERANCE,
    *,
    allow_share: float = 0.0,
    scale: float = DEFAULT_SCALE,
    png_compression: int = DEFAULT_PNG_COMPRESSION,
) -> Report:
    """Compare every image (PNG, `.npy`, in subfolders too) of `dir_a` with the one of the
    same relative name in `dir_b` and write a static HTML page: per pair A, B, the heat-map
    and the metrics; then the names found on one side only.

    The images are embedded as base64 PNG data URIs (at zlib level `png_compression`, 0-9),
    so the page is one self-contained file
    that can be mailed or uploaded and still shows everything (a `.npy` render could not be
    linked anyway: browsers do not show it). The page is written atomically, after every
    pair has been compared.

    Returns:
        The `Report`.

    Raises:
        FxError: if a directory is missing or holds no images, an option is out of range, or
            the page cannot be written. A pair that cannot be compared is reported in the page.
    """
    check_tolerance(tolerance, "tolerance")
    check_share(allow_share)
    check_scale(scale)
    files_a, files_b = image_files(dir_a), image_files(dir_b)
    if not files_a and not files_b:
        raise FxError.at(Code.OPTION, f"no PNG or .npy images in {str(dir_a)!r} or {str(dir_b)!r}")
    names = sorted(files_a.keys() & files_b.keys())
    sections = [
        _pair_section(
            name, files_a[name], files_b[name], tolerance, scale, allow_share, png_compression
        )
        for name in names
    ]
    report = Report(
        pairs=tuple(result for result, _ in sections),
        only_a=tuple(sorted(files_a.keys() - files_b.keys())),
        only_b=tuple(sorted(files_b.keys() - files_a.keys())),
        tolerance=tolerance,
        allow_share=allow_share,
        scale=scale,
    )
    page = _page(report, [text for _, text in sections], (str(dir_a), str(dir_b)))
    write_file(Path(out_html), page.encode("utf-8"))
    return report


def check_share(value: float) -> None:
    if not (math.isfinite(value) and 0.0 <= value <= 1.0):
        raise FxError.at(Code.OPTION, f"the allowed share must be 0-1, not {value!r}")


def image_files(directory: str | PathLike[str]) -> dict[str, Path]:
    """Relative POSIX name -> path of every PNG and `.npy` file under `directory`, skipping
    hidden files and folders (`.ipynb_checkpoints` holds stale copies, `.git` history)."""
    root = Path(directory)
    if not root.is_dir():
        reason = "no such directory" if not root.exists() else "it is not a directory"
        raise FxError.at(Code.OPTION, f"cannot compare {str(directory)!r}: {reason}")
    found = {p.relative_to(root): p for p in root.rglob("*") if _is_image_file(p)}
    shown = (r for r in sorted(found) if not any(part.startswith(".") for part in r.parts))
    return {r.as_posix(): found[r] for r in shown}


def _is_image_file(path: Path) -> bool:
    return path.suffix.lower() in IMAGE_SUFFIXES and path.is_file()


def _pair_section(
    name: str, a: Path, b: Path, tolerance: float, scale: float, allow_share: float, png_level: int
) -> tuple[PairResult, str]:
    try:
        first, second = load_image(a), load_image(b)
        comparison = compare_images(first, second, tolerance, names=(str(a), str(b)))
    except FxError as exc:
        problem = exc.diagnostics[0].message
        return PairResult(name, None, problem), _problem_html(name, problem)
    heatmap = diff_heatmap(first, second, scale, tolerance=tolerance)
    images = [to_rgba8(first), to_rgba8(second), heatmap]
    result = PairResult(name, comparison)
    uris = [_data_uri(image, png_level) for image in images]
    return result, _section_html(result, uris, allow_share)


def _data_uri(rgba8: U8, png_level: int) -> str:
    encoded = base64.b64encode(png_bytes(rgba8, png_level)).decode("ascii")
    return "data:image/png;base64," + encoded


def _anchor(name: str) -> str:
    return "pair-" + name.encode("utf-8").hex()  # unique per name, and safe in a URL


def _section_html(result: PairResult, uris: list[str], allow_share: float) -> str:
    assert result.comparison is not None
    c = result.comparison
    figures = "".join(
        f'<figure><img src="{uri}" alt="{label}: {html.escape(result.name)}">'
        f"<figcaption>{label}</figcaption></figure>"
        for label, uri in zip(("A", "B", "difference"), uris, strict=True)
    )
    rows = "".join(
        f"<tr><th>{label}</th><td>{html.escape(value)}</td></tr>" for label, value in metric_rows(c)
    )
    return (
        f'<section id="{_anchor(result.name)}"><h2>{html.escape(result.name)} '
        f"{_badge(result.within(allow_share))}</h2>"
        f'<div class="images">{figures}</div><table class="metrics">{rows}</table></section>'
    )


def _problem_html(name: str, problem: str) -> str:
    return (
        f'<section id="{_anchor(name)}"><h2>{html.escape(name)} {_badge(False)}</h2>'
        f'<p class="problem">Not compared: {html.escape(problem)}</p></section>'
    )


def _badge(ok: bool) -> str:
    return '<span class="ok">match</span>' if ok else '<span class="bad">differs</span>'


def _summary_row(result: PairResult, allow_share: float) -> str:
    c = result.comparison
    link = f'<a href="#{_anchor(result.name)}">{html.escape(result.name)}</a>'
    if c is None:
        cells = '<td colspan="3">not compared</td>'
    else:
        cells = (
            f"<td>{steps(c.max_error)}</td><td>{c.over_tolerance}</td>"
            f"<td>{c.silhouette_mismatch}</td>"
        )
    return f"<tr><td>{link}</td><td>{_badge(result.within(allow_share))}</td>{cells}</tr>"


def _one_sided_html(title: str, names: tuple[str, ...]) -> str:
    if not names:
        return ""
    items = "".join(f"<li>{html.escape(n)}</li>" for n in names)
    return f'<section class="one-sided"><h2>{html.escape(title)}</h2><ul>{items}</ul></section>'


_CSS = """
body { font: 15px/1.4 system-ui, sans-serif; margin: 2em auto; max-width: 1100px;
  padding: 0 1em; color: #1d1d1f; background: #fafafa; }
h1 { font-size: 1.5em; } h2 { font-size: 1.15em; margin: 0 0 .6em; }
section { background: #fff; border: 1px solid #ddd; border-radius: 6px; padding: 1em;
  margin: 1em 0; }
.images { display: grid; grid-template-columns: repeat(3, minmax(0, 1fr)); gap: 1em; }
figure { margin: 0; text-align: center; }
figure img { width: 100%; image-rendering: pixelated; background:
  repeating-conic-gradient(#ccc 0 25%, #fff 0 50%) 0 0 / 16px 16px; }
figcaption { color: #555; font-size: .9em; }
table { border-collapse: collapse; margin-top: .8em; }
th, td { text-align: left; padding: .2em .8em .2em 0; border-bottom: 1px solid #eee; }
.ok, .bad { font-size: .8em; padding: .1em .5em; border-radius: 3px; color: #fff; }
.ok { background: #2e7d32; } .bad { background: #c62828; }
.problem { color: #c62828; }
.legend span { display: inline-block; width: 1em; height: 1em; vertical-align: middle;
  border: 1px solid #999; margin: 0 .2em 0 .8em; }
"""


def _legend(scale: float) -> str:
    swatches = (
        ("#000", "equal"),
        ("#000040", "within the tolerance"),
        ("#00f", "just over it"),
        ("#f00", f"a third of the way from there to {steps(scale)}"),
        ("#ff0", "two thirds"),
        ("#fff", f"{steps(scale)} or more"),
    )
    spans = "".join(f'<span style="background:{c}"></span>{t}' for c, t in swatches)
    return f'<p class="legend">Difference colours:{spans}</p>'


def _page(report: Report, sections: list[str], dirs: tuple[str, str]) -> str:
    a, b = (html.escape(d) for d in dirs)
    summary = "".join(_summary_row(p, report.allow_share) for p in report.pairs)
    return (
        '<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8">'
        f"<title>fxcompat compare: {a} and {b}</title><style>{_CSS}</style></head><body>"
        f"<h1>fxcompat compare</h1><p>A: <code>{a}</code><br>B: <code>{b}</code></p>"
        f"{_counts_html(report)}{_legend(report.scale)}"
        "<table><tr><th>image</th><th>result</th><th>max error</th>"
        f"<th>pixels over</th><th>silhouette</th></tr>{summary}</table>"
        f"{''.join(sections)}"
        f"{_one_sided_html('Only in A', report.only_a)}"
        f"{_one_sided_html('Only in B', report.only_b)}"
        "</body></html>\n"
    )


def _counts_html(report: Report) -> str:
    matched = sum(p.within(report.allow_share) for p in report.pairs)
    return (
        f"<p>{len(report.pairs)} pairs, {matched} matching; tolerance "
        f"{steps(report.tolerance)} per channel, {report.allow_share:.4g} of the pixels allowed "
        f"over it; {len(report.only_a)} only in A, {len(report.only_b)} only in B.</p>"
    )


# ---- text and the command --------------------------------------------------------------------


def steps(value: float) -> str:
    """A 0-1 value in 8-bit steps: 0.0392... -> '10/255'."""
    return f"{value * 255:.4g}/255"


def _share(count: int, share: float) -> str:
    return f"{count} pixels ({share * 100:.3g}%)"


def metric_rows(c: Comparison) -> list[tuple[str, str]]:
    """(label, value) per metric, as the command prints them and the report shows them."""
    psnr = "inf (identical)" if math.isinf(c.psnr) else f"{c.psnr:.2f} dB"
    return [
        ("size", f"{c.width}x{c.height} ({c.pixels} pixels)"),
        ("max error", f"{c.max_error:.6f} ({steps(c.max_error)})"),
        ("mean error", f"{c.mean_error:.6f} ({steps(c.mean_error)})"),
        ("RMSE", f"{c.rmse:.6f} ({steps(c.rmse)})"),
        ("PSNR", psnr),
        ("over tolerance", f"{_share(c.over_tolerance, c.over_share)} > {steps(c.tolerance)}"),
        ("silhouette", f"{_share(c.silhouette_mismatch, c.silhouette_share)} in one only"),
    ]


def format_comparison(c: Comparison) -> str:
    """The metrics, one per line."""
    return "\n".join(f"  {label:<15}{value}" for label, value in metric_rows(c))


def verdict(c: Comparison, allow_share: float) -> str:
    """One line: whether the images match, and by which criterion."""
    if c.within(allow_share):
        return f"match: {_share(c.over_tolerance, c.over_share)} over {steps(c.tolerance)}"
    allowed = f"{allow_share * 100:.3g}% allowed" if allow_share else "none allowed"
    return f"differ: {_share(c.over_tolerance, c.over_share)} over {steps(c.tolerance)} ({allowed})"


def run_compare(args: argparse.Namespace) -> int:
    """`fxcompat compare` on parsed arguments: 0 match, 1 differ, 2 user error (printed)."""
    try:
        return _run(args)
    except FxError as exc:
        print(str(exc), file=sys.stderr)
        return 2


def _run(args: argparse.Namespace) -> int:
    # The command line leaves out what it was not given; the defaults are this module's.
    steps = DEFAULT_TOLERANCE * 255 if args.tolerance is None else args.tolerance
    check_tolerance(steps, "--tolerance")
    check_share(args.allow_share)
    tolerance = steps / 255.0
    scale = DEFAULT_SCALE if args.scale is None else args.scale / 255.0
    check_scale(scale)
    level = DEFAULT_PNG_COMPRESSION if args.png_compression is None else args.png_compression
    if args.html is not None:
        if args.diff is not None:
            raise FxError.at(
                Code.OPTION, "--diff compares two images; with --html it cannot be used"
            )
        report = html_report(
            args.a,
            args.b,
            args.html,
            tolerance,
            allow_share=args.allow_share,
            scale=scale,
            png_compression=level,
        )
        _print_report(report, args.html)
        return 0 if report.matches else 1
    for path in (args.a, args.b):
        if path.is_dir():
            raise FxError.at(
                Code.OPTION, f"{str(path)!r} is a directory; compare directories with --html"
            )
    first, second = load_image(args.a), load_image(args.b)
    comparison = compare_images(first, second, tolerance, names=(str(args.a), str(args.b)))
    if args.diff is not None:
        heatmap = diff_heatmap(first, second, scale, tolerance=tolerance)
        write_png(args.diff, heatmap, level)
    print(f"A: {args.a}\nB: {args.b}\n{format_comparison(comparison)}")
    if args.diff is not None:
        print(f"  {'heat-map':<15}{args.diff}")
    print(verdict(comparison, args.allow_share))
    return 0 if comparison.within(args.allow_share) else 1


def _print_report(report: Report, page: Path) -> None:
    for pair in report.pairs:
        if pair.comparison is None:
            print(f"{pair.name}: not compared: {pair.problem}")
        else:
            print(f"{pair.name}: {verdict(pair.comparison, report.allow_share)}")
    for side, names in (("A", report.only_a), ("B", report.only_b)):
        for name in names:
            print(f"{name}: only in {side}")
    matched = sum(p.within(report.allow_share) for p in report.pairs)
    print(f"{matched} of {len(report.pairs)} pairs match; report: {page}")
