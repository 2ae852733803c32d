"""fxcompat's pytest plugin: reference images and headless renders for any folder of tests.

The plugin is registered through the `pytest11` entry point, so a test folder gets it by
`pip install fxcompat` alone, with no conftest. It owns the `--update-references` option,
the `fxcompat_references` ini key (the folder of reference images; a relative path is taken
from the inifile's folder, else the rootdir; by default a `references/` folder beside each
test file) and two fixtures:

- `fxcompat_render(effect, model="sphere", textures=..., parameters=..., technique=...,
  size=(256, 256), strict=False)` draws an effect as `fxcompat render` does and returns
  (h, w, 4) uint8: the preview rig fills in what it leaves unset unless `strict=True`
  (`fxcompat render --strict`);
- `assert_matches_reference(name, image, tolerance=2/255, allow_share=0.0)` compares an
  image with `<references>/<name>.png` by `fxcompat.compare`'s metrics. A mismatch fails
  with the metrics and leaves the heat-map and the render in the test's `tmp_path`;
  `pytest --update-references` writes the reference instead, the only way one changes.

A mistake in the effect, a model or a texture fails the test with fxcompat's located message
rather than a traceback. `pytest -p no:fxcompat` turns the plugin off. Every pytest run where
fxcompat is installed loads this module, so it imports the rest of fxcompat (numpy, the
runtime) only when a fixture is used. Example, a lab's `test_lab.py` beside its `lab.fx`:

    def test_lit_sphere(fxcompat_render, assert_matches_reference):
        image = fxcompat_render("lab.fx", model="sphere", parameters={"Shininess": 20})
        assert_matches_reference("lit-sphere", image)
"""

from __future__ import annotations

import operator
import warnings
from collections.abc import Callable, Mapping, Sequence
from os import PathLike
from pathlib import Path, PurePosixPath
from typing import TYPE_CHECKING, Any, TypeVar

import pytest

from fxcompat.diagnostics import Code, FxError, Severity

if TYPE_CHECKING:
    import numpy as np
    import numpy.typing as npt

    from fxcompat.scene_file import Scene, TextureFile, Value

__all__ = [
    "FxcompatWarning",
    "check_reference",
    "lab_scene",
    "references_folder",
    "render_lab_scene",
]

T = TypeVar("T")
StrPath = str | PathLike[str]
INI_KEY = "fxcompat_references"
UPDATE_OPTION = "--update-references"


class FxcompatWarning(UserWarning):
    """A warning fxcompat reported while rendering (as `fxcompat render` prints them)."""


def pytest_addoption(parser: pytest.Parser) -> None:
    group = parser.getgroup("fxcompat", "fxcompat reference images")
    group.addoption(
        UPDATE_OPTION,
        action="store_true",
        help="write the reference image of every assert_matches_reference that runs, "
        "instead of comparing with it",
    )
    parser.addini(
        INI_KEY,
        "folder of the reference images (relative: to the inifile's folder, else the "
        "rootdir); default: references/ beside each test file",
        default="",
    )


# ---- reference images ---------------------------------------------------------------------


def check_reference(
    reference: Path,
    image: npt.ArrayLike,
    *,
    out_dir: Path,
    update: bool = False,
    tolerance: float | None = None,
    allow_share: float = 0.0,
    shown_from: Path | None = None,
) -> None:
    """Compare `image` with the PNG `reference`, or with `update` write it there.

    Args:
        reference: the reference PNG.
        image: the render, (h, w, 3|4) uint8 or 0-1 float.
        out_dir: where a failure leaves `<stem>.actual.png` and `<stem>.diff.png`.
        update: write `image` as the reference (making folders) and pass.
        tolerance: the largest channel difference (0-1) a pixel may have and match; None
            for `fxcompat.compare.DEFAULT_TOLERANCE`, 2/255.
        allow_share: the share (0-1) of pixels allowed over the tolerance.
        shown_from: messages name `reference` relative to this folder when it is inside.

    Raises:
        pytest.fail.Exception: on a mismatch, a missing reference or another size, with
            the metrics and the paths of the files written; for a bad image or setting, with
            fxcompat's message.
    """
    __tracebackhide__ = True
    problem = _fail_on_fxerror(
        _check, reference, image, out_dir, update, tolerance, allow_share, shown_from
    )
    if problem is not None:
        pytest.fail(problem)


def _check(
    reference: Path,
    image: npt.ArrayLike,
    out_dir: Path,
    update: bool,
    tolerance: float | None,
    allow_share: float,
    shown_from: Path | None,
) -> str | None:
    """What is wrong with `image` against `reference` (see `check_reference`), or None."""
    from fxcompat.compare import (
        DEFAULT_TOLERANCE,
        as_rgba,
        check_share,
        check_tolerance,
        compare_images,
        diff_heatmap,
        format_comparison,
        load_image,
        size_text,
        to_rgba8,
        verdict,
        write_png,
    )

    tolerance = DEFAULT_TOLERANCE if tolerance is None else tolerance
    check_tolerance(tolerance, "tolerance")
    check_share(allow_share)
    actual = as_rgba(image, "the render")
    if update:
        write_png(reference, to_rgba8(actual))
        return None
    shown, render = _shown(reference, shown_from), out_dir / f"{reference.stem}.actual.png"
    if not reference.exists():
        write_png(render, to_rgba8(actual))
        return (
            f"no reference image {shown}; the render is in {render}. Run pytest "
            f"{UPDATE_OPTION} to create it, look at it, and check it in."
        )
    expected = load_image(reference)
    again = f"(rerun with {UPDATE_OPTION} if the change is intended)"
    if expected.shape != actual.shape:
        write_png(render, to_rgba8(actual))
        return (
            f"the render is {size_text(actual)} but {shown} is {size_text(expected)}; "
            f"the render is in {render} {again}"
        )
    result = compare_images(expected, actual, tolerance)
    if result.within(allow_share):
        return None
    heatmap = out_dir / f"{reference.stem}.diff.png"
    write_png(heatmap, diff_heatmap(expected, actual, tolerance=tolerance))
    write_png(render, to_rgba8(actual))
    return (
        f"the render differs from {shown}: {verdict(result, allow_share)}\n"
        f"{format_comparison(result)}\n  {'heat-map':<15}{heatmap}\n  {'render':<15}{render}\n"
        f"{again}"
    )


def _shown(path: Path, base: Path | None) -> str:
    if base is not None and path.is_relative_to(base):
        return str(path.relative_to(base))
    return str(path)


def references_folder(config: pytest.Config, test_file: Path) -> Path:
    """The `fxcompat_references` ini folder, else `references/` beside `test_file`."""
    configured = str(config.getini(INI_KEY)).strip()
    if not configured:
        return test_file.parent / "references"
    base = config.inipath.parent if config.inipath is not None else config.rootpath
    return (base / Path(configured).expanduser()).resolve()


def _reference_name(name: str) -> PurePosixPath:
    path = PurePosixPath(name)
    if not name or "\\" in name or path.is_absolute() or ".." in path.parts:
        raise FxError.at(
            Code.OPTION,
            f"a reference name is a relative path with '/' between folders, like "
            f"'lab3/sphere', not {name!r}",
        )
    return path


@pytest.fixture()
def assert_matches_reference(request: pytest.FixtureRequest, tmp_path: Path) -> Callable[..., None]:
    """`assert_matches_reference(name, image, *, tolerance=2/255, allow_share=0.0)` checks
    `image` against `<references>/<name>.png`, a `/` in `name` being a subfolder."""
    update = bool(request.config.getoption(UPDATE_OPTION))
    folder = references_folder(request.config, request.path)

    def check(
        name: str,
        image: npt.ArrayLike,
        *,
        tolerance: float | None = None,
        allow_share: float = 0.0,
    ) -> None:
        __tracebackhide__ = True
        relative = _fail_on_fxerror(_reference_name, name)
        check_reference(
            folder / f"{relative}.png",
            image,
            out_dir=tmp_path / relative.parent,
            update=update,
            tolerance=tolerance,
            allow_share=allow_share,
            shown_from=request.config.rootpath,
        )

    return check


# ---- rendering -----------------------------------------------------------------------------


def lab_scene(
    effect: StrPath | None,
    *,
    base: Path,
    model: StrPath = "sphere",
    textures: Mapping[str, StrPath | Sequence[StrPath]] | None = None,
    parameters: Mapping[str, Any] | None = None,
    technique: str | None = None,
    size: tuple[int, int] = (256, 256),
    strict: bool = False,
) -> Scene:
    """The `Scene` of `fxcompat render EFFECT --model M --texture N=P --set N=V --size WxH`
    (and `--strict`): one model at the origin, the default camera (none for the clip-space
    quad), CornflowerBlue.

    Args:
        effect: the .fx file; None for BasicEffect.
        base: the folder relative paths are taken from.
        model: a model file or one of 'sphere', 'torus', 'quad', 'grid', 'particles'.
        textures: texture parameter -> image file, or a list of six for a cube texture
            (+X, -X, +Y, -Y, +Z, -Z).
        parameters: parameter -> a number, a bool, or (nested) lists, tuples or arrays of
            numbers (a matrix as its rows, or flat row after row).
        technique: the technique's name; None for the first.
        size: (width, height) in pixels.
        strict: no preview rig (`fxcompat.preview`): what is not given stays zero / black.

    Raises:
        FxError: for a parameter value that is not numbers, or a size out of range.
    """
    from fxcompat.scene_file import BUILTIN_MODELS, one_model_scene

    source: str | Path = model if model in BUILTIN_MODELS else base / model
    return one_model_scene(
        None if effect is None else base / effect,
        source,
        technique=technique,
        size=_size(size),
        values=tuple(_value(name, raw) for name, raw in (parameters or {}).items()),
        textures=tuple(_texture(name, raw, base) for name, raw in (textures or {}).items()),
        strict=bool(strict),
    )


def _size(size: tuple[int, int]) -> tuple[int, int]:
    from fxcompat.scene_file import MAX_SIDE

    try:
        width, height = (operator.index(side) for side in size if not isinstance(side, bool))
    except (TypeError, ValueError):  # not two whole numbers
        width = height = 0
    if not (0 < width <= MAX_SIDE and 0 < height <= MAX_SIDE):
        raise FxError.at(
            Code.OPTION, f"size must be (width, height), 1..{MAX_SIDE} pixels each, not {size!r}"
        )
    return width, height


def _value(name: str, raw: Any) -> Value:
    from fxcompat.scene_file import Value, numeric_value

    numbers = numeric_value(_as_lists(raw))
    if numbers is None:
        raise FxError.at(
            Code.OPTION,
            f"parameters[{name!r}] must be a number, true/false or (nested) lists of numbers, "
            f"not {raw!r}",
        )
    return Value(name, numbers)


def _as_lists(raw: Any) -> Any:
    """Tuples and numpy arrays and scalars as the nested lists `numeric_value` reads."""
    if hasattr(raw, "tolist"):  # numpy, without importing it
        return raw.tolist()
    if isinstance(raw, tuple | list):
        return [_as_lists(v) for v in raw]
    return raw


def _texture(name: str, raw: StrPath | Sequence[StrPath], base: Path) -> TextureFile:
    from fxcompat.scene_file import TextureFile

    if isinstance(raw, str | PathLike):
        return TextureFile(name, base / raw)
    faces = tuple(base / face for face in raw)
    if len(faces) != 6:
        raise FxError.at(
            Code.TEXTURE,
            f"textures[{name!r}]: a cube texture is a list of 6 face images "
            f"(+X, -X, +Y, -Y, +Z, -Z), not {len(faces)}",
        )
    return TextureFile(name, faces[0], faces=faces)


def render_lab_scene(
    scene: Scene, ctx: Any = None, *, stacklevel: int = 2
) -> npt.NDArray[np.uint8]:
    """Draw `scene` as `fxcompat render` does, as (h, w, 4) uint8 RGBA, row 0 the top row;
    its warnings are issued as `FxcompatWarning`s pointing `stacklevel` frames up."""
    from fxcompat.scene import compile_scene, draw_compiled

    compiled = compile_scene(scene)
    drawn = draw_compiled(scene, compiled, ctx)
    image: npt.NDArray[np.uint8] = drawn.image
    reported = [*compiled.warnings, *drawn.warnings(compiled)]
    lines = (w.render(snippet=False) for w in reported if w.severity is Severity.WARNING)
    for line in dict.fromkeys(lines):  # each once: the effect repeats the compiler's
        warnings.warn(line, FxcompatWarning, stacklevel=stacklevel)
    return image


@pytest.fixture()
def fxcompat_render(request: pytest.FixtureRequest) -> Callable[..., npt.NDArray[np.uint8]]:
    """`fxcompat_render(effect, *, model="sphere", textures=None, parameters=None,
    technique=None, size=(256, 256), strict=False)`: the effect drawn headlessly as `fxcompat
    render` draws it (see `lab_scene`), as (h, w, 4) uint8; paths relative to the test file's
    folder."""
    base = request.path.parent

    def render(effect: StrPath | None, **options: Any) -> npt.NDArray[np.uint8]:
        __tracebackhide__ = True
        scene = _fail_on_fxerror(lab_scene, effect, base=base, **options)
        # The warnings point at the test's line: test, render, _fail_on_fxerror, here.
        return _fail_on_fxerror(render_lab_scene, scene, stacklevel=4)

    return render


# ---- user errors ---------------------------------------------------------------------------


def _fail_on_fxerror(call: Callable[..., T], *args: Any, **kwargs: Any) -> T:
    """`call`'s result; an FxError fails the test with its rendered text (outside the
    `except`, so the report shows the message and the test's line, not fxcompat's stack)."""
    __tracebackhide__ = True
    try:
        return call(*args, **kwargs)
    except FxError as exc:
        message = str(exc)
    pytest.fail(message)
