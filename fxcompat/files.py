"""Atomic output: every file fxcompat writes appears whole or not at all.

A temporary file beside the destination is written, given the mode a plain `open()` would
give, and renamed over the destination; a failure removes the temporary file. A folder of
files (`write_tree_atomically`) is written as a temporary folder and renamed into place.
Temporary names are `.<name>.<random>.tmp`: hidden, and what `remove_temporaries` sweeps up
after a process was killed before it could clean up.
"""

from __future__ import annotations

import os
import re
import shutil
import tempfile
import uuid
from collections.abc import Mapping
from os import PathLike
from pathlib import Path

_TEMPORARY_RE = re.compile(r"^\..+\.[a-z0-9_]{6,}\.tmp$")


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
        os.chmod(temporary, 0o666 & ~_umask())
        os.replace(temporary, target)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise


def write_text_atomically(path: str | PathLike[str], text: str) -> None:
    """`write_bytes_atomically` of UTF-8 text with LF line ends."""
    write_bytes_atomically(path, text.encode("utf-8"))


def write_tree_atomically(path: str | PathLike[str], files: Mapping[str, bytes]) -> None:
    """Make `path` a folder holding exactly `files` (name -> contents), replacing what was
    there: readers see the old folder, then briefly none, then the new one, never a mix."""
    target = Path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    temporary = Path(tempfile.mkdtemp(dir=target.parent, prefix=f".{target.name}.", suffix=".tmp"))
    try:
        os.chmod(temporary, 0o777 & ~_umask())  # mkdtemp makes it private (0700)
        for name, data in files.items():
            write_bytes_atomically(temporary / name, data)
        if target.exists() or target.is_symlink():
            remove_output(target)
        os.replace(temporary, target)
    except BaseException:
        shutil.rmtree(temporary, ignore_errors=True)
        raise


def remove_output(path: str | PathLike[str]) -> None:
    """Remove a file or folder fxcompat wrote, if it is there: renamed out of the way first,
    so that it is gone at once even while the folder's files are still being deleted."""
    target = Path(path)
    if not (target.exists() or target.is_symlink()):
        return
    if target.is_dir() and not target.is_symlink():
        doomed = target.with_name(f".{target.name}.{uuid.uuid4().hex[:12]}.tmp")
        os.replace(target, doomed)
        shutil.rmtree(doomed, ignore_errors=True)
    else:
        target.unlink()


def remove_temporaries(folder: str | PathLike[str]) -> int:
    """Delete the temporary files and folders left under `folder` by a process that was killed
    while writing; returns how many were removed. Run it only when nothing writes there."""
    removed = 0
    for parent, names, files in os.walk(folder):
        for name in [*names, *files]:
            if _TEMPORARY_RE.match(name):
                entry = Path(parent, name)
                if entry.is_dir() and not entry.is_symlink():
                    shutil.rmtree(entry, ignore_errors=True)
                    names.remove(name)
                else:
                    entry.unlink(missing_ok=True)
                removed += 1
    return removed


def _umask() -> int:
    umask = os.umask(0)
    os.umask(umask)
    return umask
