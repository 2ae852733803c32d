"""Atomic output: every file fxcompat writes appears whole or not at all.

A temporary file beside the destination is written, given the mode a plain `open()` would
give, and renamed over the destination; a failure removes the temporary file.
"""

from __future__ import annotations

import os
import tempfile
from os import PathLike
from pathlib import Path


def write_bytes_atomically(path: str | PathLike[str], data: bytes) -> None:
    """Write `data` to `path` so that readers never see a partial file."""
    target = Path(path)
    handle, temporary = tempfile.mkstemp(
        dir=target.parent, prefix=f".{target.name}.", suffix=".tmp"
    )
    try:
        with os.fdopen(handle, "wb") as file:
            file.write(data)
        # mkstemp makes the file private (0600); give it the mode a plain open() would.
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(temporary, 0o666 & ~umask)
        os.replace(temporary, target)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise


def write_text_atomically(path: str | PathLike[str], text: str) -> None:
    """`write_bytes_atomically` of UTF-8 text with LF line ends."""
    write_bytes_atomically(path, text.encode("utf-8"))
