"""fxcompat's own cache folder: data worked out once per user and code, kept between runs.

The parser's tables (`tables`) are worth keeping: working them out from the grammar takes
longer than a run. Each entry is a pickle named after what it is and a digest of everything it
is made from (`name-<digest>.pickle`), so a changed grammar, interpreter or fxcompat makes a new
one; writing one removes all but the newest `KEPT` entries of its name (several checkouts or
interpreters can take turns without making their entries again).

The folder is `$XDG_CACHE_HOME/fxcompat`, or `~/.cache/fxcompat`. A pickle can run code when
loaded, so an entry is read only from a folder and file of this user that no one else may
write to (on systems with owners); anything else, or an unreadable entry, is as if there were
none: the caller works the data out again, and writing is best effort.
"""

from __future__ import annotations

import contextlib
import os
import pickle
import stat
from typing import Any

ENTRY_LIMIT = 64 << 20  # bytes: no entry comes near it
KEPT = 8  # entries of one name

Folder = str | os.PathLike[str]


def folder() -> str | None:
    """The cache folder; None where there is none to use (no home: never the current one)."""
    base = os.environ.get("XDG_CACHE_HOME", "")
    if not os.path.isabs(base):  # unset, or relative (which the XDG rules say to ignore)
        base = os.path.join(os.path.expanduser("~"), ".cache")
    return os.path.join(base, "fxcompat") if os.path.isabs(base) else None


def load(name: str, digest: str, where: Folder | None = None) -> Any | None:
    """The entry `name` of `digest`, or None (none, or not one to trust)."""
    place = folder() if where is None else os.fspath(where)
    if place is None:
        return None
    path = os.path.join(place, f"{name}-{digest}.pickle")
    try:
        if not (_ours(os.lstat(place)) and _ours(info := os.lstat(path))):
            return None
        if not stat.S_ISREG(info.st_mode) or info.st_size > ENTRY_LIMIT:
            return None
        with open(path, "rb") as file:
            return pickle.load(file)
    except Exception:  # missing, unreadable or broken: as if there were none
        return None


def store(name: str, digest: str, value: Any, where: Folder | None = None) -> None:
    """Writes the entry (whole or not at all); of `name`'s entries, the newest `KEPT` stay."""
    place = folder() if where is None else os.fspath(where)
    if place is None:
        return
    try:
        os.makedirs(place, mode=0o700, exist_ok=True)
        if not _ours(os.lstat(place)):
            return
        data = pickle.dumps(value, protocol=pickle.HIGHEST_PROTOCOL)
        import tempfile  # only here: a run that stores nothing does without its imports

        handle, temporary = tempfile.mkstemp(dir=place, prefix=f".{name}-", suffix=".tmp")
        try:
            with os.fdopen(handle, "wb") as file:
                file.write(data)
            os.replace(temporary, os.path.join(place, f"{name}-{digest}.pickle"))
        finally:
            with contextlib.suppress(FileNotFoundError):
                os.unlink(temporary)
        _prune(place, name)
    except OSError:  # a read-only or full disk: the next run works it out again
        return


def _prune(where: str, name: str) -> None:
    """Removes all but the newest `KEPT` entries of `name`."""
    entries = []
    for entry in os.scandir(where):
        if entry.name.startswith(f"{name}-") and entry.name.endswith(".pickle"):
            with contextlib.suppress(OSError):
                entries.append((entry.stat(follow_symlinks=False).st_mtime, entry.path))
    for _, path in sorted(entries, reverse=True)[KEPT:]:
        with contextlib.suppress(OSError):
            os.unlink(path)


def _ours(info: os.stat_result) -> bool:
    """Owned by this user and writable by no one else (where the system has owners)."""
    if not hasattr(os, "getuid"):
        return True
    return info.st_uid == os.getuid() and not info.st_mode & (stat.S_IWGRP | stat.S_IWOTH)


__all__ = ["ENTRY_LIMIT", "KEPT", "folder", "load", "store"]
