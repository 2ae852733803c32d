"""PNG encoding, the one place an image becomes PNG bytes: a render (`fxcompat.outputs`, and
through it a batch), a heat-map and the images of an HTML report (`fxcompat.compare`).

The compression level is zlib's, 0 (stored, no compression) to 9 (smallest, slowest). The
default is chosen for speed: encoding dominated a large render (at 2048x2048 Pillow's default
level 6 took longer than drawing), while level 1 encodes 2.7 to 3 times faster for files 1.3
to 1.45 times larger, and level 0 saves only another third of the time for files 7 to 13 times
larger (`docs/benchmarks.md` has the measurements). `--png-compression N` and a scene's
`[output] png_compression` choose another level; the pixels are the same at every level.
"""

from __future__ import annotations

import io
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    import numpy as np
    import numpy.typing as npt

PNG_COMPRESSION_LEVELS = range(10)
DEFAULT_PNG_COMPRESSION = 1


def png_bytes(rgba8: npt.NDArray[np.uint8], compression: int = DEFAULT_PNG_COMPRESSION) -> bytes:
    """An (h, w, 4) uint8 image encoded as PNG at zlib `compression` level 0-9."""
    from PIL import Image

    if compression not in PNG_COMPRESSION_LEVELS:
        raise ValueError(f"PNG compression must be 0-9, not {compression!r}")
    buffer = io.BytesIO()
    Image.fromarray(rgba8, "RGBA").save(buffer, format="PNG", compress_level=compression)
    return buffer.getvalue()
