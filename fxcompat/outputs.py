"""What fxcompat writes for an effect or a scene: a translation's files (`translation_files`)
and a rendered image (`write_image`), shared by the single-file commands and `fxcompat.batch`.

Every file is written whole or not at all, and never over one of the run's inputs, a folder
or a special file (`fxcompat.files`); an image named on the command line may be a device or a
FIFO (`-o /dev/stdout`), written as a stream. What cannot be written is an E0300 error.
"""

from __future__ import annotations

import io
import json
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import TYPE_CHECKING, Any

from fxcompat.compiler import CompiledEffect
from fxcompat.diagnostics import Code, FxError
from fxcompat.files import (
    check_output,
    check_output_folder,
    write_bytes_atomically,
    write_output,
)
from fxcompat.glsl import PassGLSL
from fxcompat.glsl.interface import POINT_CLIP_UNIFORM, POINT_SPRITE_UNIFORM
from fxcompat.png import DEFAULT_PNG_COMPRESSION, png_bytes

if TYPE_CHECKING:  # images come from a render; writing a translation needs no numpy
    import numpy as np
    import numpy.typing as npt


def translation_files(compiled: CompiledEffect) -> dict[str, str]:
    """File name -> text: `<technique>.<pass>.vert/.frag` (a pass whose shaders parameters
    pick: `<technique>.<pass>.<variant>.vert/.frag` for each variant, such as
    `Basic.P0.VSArray1-PSArray0.vert`), `adaptations.txt`, `interface.json`."""
    files: dict[str, str] = {}
    for p in compiled.translation.passes:
        files[f"{p.stem}.vert"] = p.vertex
        files[f"{p.stem}.frag"] = p.fragment
    adaptations = compiled.translation.adaptations
    files["adaptations.txt"] = "".join(f"- {line}\n" for line in adaptations)
    interfaces = {p.stem: interface_json(p) for p in compiled.translation.passes}
    files["interface.json"] = json.dumps(interfaces, indent=2) + "\n"
    return files


def interface_json(p: PassGLSL) -> dict[str, Any]:
    """A pass's interface as plain JSON data."""
    i = p.interface
    data = {
        "attributes": [{k: v for k, v in vars_of(a).items() if k != "span"} for a in i.attributes],
        "varyings": [{**vars_of(v), "type": str(v.type)} for v in i.varyings],
        "outputs": [vars_of(o) for o in i.outputs],
        "uniforms": [
            {"name": u.name, "glsl_name": u.glsl_name, "type": str(u.type)} for u in i.uniforms
        ],
        "samplers": [vars_of(s) for s in i.samplers],
        "renames": i.renames,
    }
    if i.point_pass:  # what a host sets to draw this pass's points as fxcompat does
        data["points"] = {
            "point_size_range": list(i.point_size_range),
            "program_point_size": i.writes_point_size,
            "sprite_uniform": POINT_SPRITE_UNIFORM if i.reads_sprite_coord else None,
            "clip_uniform": POINT_CLIP_UNIFORM,
        }
    return data


def vars_of(record: Any) -> dict[str, Any]:
    return {name: getattr(record, name) for name in record.__slots__}


def output_format(chosen: str | None, path: Path) -> str:
    """The format asked for, else npy for a `.npy` output and png for anything else."""
    if chosen is not None:
        return chosen
    return "npy" if path.suffix.lower() == ".npy" else "png"


def image_bytes(
    image: npt.NDArray[Any], fmt: str, png_compression: int = DEFAULT_PNG_COMPRESSION
) -> bytes:
    """An (h, w, 4) image encoded: uint8 as PNG at zlib level `png_compression` (0-9), or any
    dtype as a .npy array."""
    if fmt != "npy":
        return png_bytes(image, png_compression)
    import numpy as np

    buffer = io.BytesIO()
    np.save(buffer, image, allow_pickle=False)
    return buffer.getvalue()


def check_image_output(path: Path) -> None:
    """Before any work: FxError (E0300) if an image cannot go to `path` (a folder is there, a
    block device, a link; see `fxcompat.files.check_output`). The inputs are checked again when
    the image is written, once the run has read them all."""
    check_output(path, streams=True)


def write_image(
    path: Path, image: npt.NDArray[Any], fmt: str, png_compression: int = DEFAULT_PNG_COMPRESSION
) -> None:
    """Write an (h, w, 4) image: uint8 as PNG (zlib level `png_compression`), or any dtype as
    a .npy array; atomically, or as a stream to a device or a FIFO."""
    with _writing(path):
        _make_parent(path)
        write_output(path, image_bytes(image, fmt, png_compression))


def write_png(
    path: Path, image: npt.NDArray[np.uint8], png_compression: int = DEFAULT_PNG_COMPRESSION
) -> None:
    """Write an (h, w, 4) uint8 image as PNG (zlib level `png_compression`), atomically."""
    with _writing(path):
        _make_parent(path)
        write_bytes_atomically(path, image_bytes(image, "png", png_compression))


def write_translation(folder: Path, files: dict[str, str]) -> list[Path]:
    """Write `translation_files` into `folder` (made if missing), each file atomically; every
    destination is checked before the first is written, so a refusal writes nothing."""
    paths = [folder / name for name in files]
    with _writing(folder):
        check_output_folder(folder)
        for path in paths:
            check_output(path)
        folder.mkdir(parents=True, exist_ok=True)
    for path, text in zip(paths, files.values(), strict=True):
        with _writing(path):
            write_bytes_atomically(path, text.encode("utf-8"))
    return paths


def _make_parent(path: Path) -> None:
    if path.parent and not path.parent.exists():
        path.parent.mkdir(parents=True, exist_ok=True)


@contextmanager
def _writing(path: Path) -> Iterator[None]:
    """An OSError while writing `path` (no permission, a full disk) as an E0300 error."""
    try:
        yield
    except OSError as exc:
        reason = exc.strerror or type(exc).__name__
        raise FxError.at(Code.OPTION, f"cannot write {str(path)!r}: {reason}") from None
