"""Reading inputs and writing outputs safely: nothing fxcompat reads can hang it or exhaust
its memory, and nothing it writes destroys an input or a special file.

Input: `read_input` opens without blocking (a FIFO never waits for a writer), reads only a
regular file (after following links), and only up to a byte limit each reader gives for its
kind of file (checked before reading, then while reading); `check_input` is the same check for
a reader that opens the file itself (trimesh). Inside `guarding_inputs()` (a command, a batch
task) every file read so is remembered, and no writer replaces one of them.

Output: every file fxcompat writes appears whole or not at all. A temporary file beside the
destination is written, given the mode a plain `open()` would give, and renamed over the
destination; a failure removes the temporary file. Only a regular file (or nothing) is
replaced: a folder, a symbolic link, a block device or a socket at the destination is refused,
and `write_output` writes to a character device or a FIFO (`-o /dev/stdout`) as a stream. A
folder of files (`write_tree_atomically`) is written as a temporary folder and renamed into
place. Temporary names are `.<name>.<random>.tmp`: hidden, and what `remove_temporaries` sweeps
up after a process was killed before it could clean up. Refusals are `FxError`s (E0300).
"""

from __future__ import annotations

import errno
import os
import re
import shutil
import stat
import tempfile
from collections.abc import Iterator, Mapping
from contextlib import contextmanager
from os import PathLike
from pathlib import Path

from fxcompat.diagnostics import Code, FxError
from fxcompat.records import record

_TEMPORARY_RE = re.compile(r"^\..+\.[a-z0-9_]{6,}\.tmp$")
_OPEN_FLAGS = os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_BINARY", 0)
_CHUNK = 1 << 20

# ---- input ------------------------------------------------------------------------------------


class InputFileError(OSError):
    """An input fxcompat will not read: not a regular file, or over its kind's byte limit.
    `strerror` says which as a phrase ("it is a FIFO, not a regular file"), as the readers'
    messages quote an OSError's."""

    def __init__(self, reason: str, path: str | PathLike[str], code: int = errno.EINVAL):
        super().__init__(code, reason, str(path))


@record(frozen=True, slots=True)
class _Read:
    # A file read inside `guarding_inputs`: what it was read as, the path given, where it is.
    what: str
    shown: str
    real: str


_guard: dict[tuple[int, int], _Read] | None = None


@contextmanager
def guarding_inputs() -> Iterator[None]:
    """Within: the files read through `read_input` and `check_input` are remembered, and the
    writers refuse to replace or write into one (`render a.fx -o a.fx`). Nested: one guard."""
    global _guard
    if _guard is not None:
        yield
        return
    _guard = {}
    try:
        yield
    finally:
        _guard = None


def read_input(path: str | PathLike[str], limit: int, what: str) -> bytes:
    """The bytes of the regular file at `path` (links followed), at most `limit` of them.

    `what` names the kind of file in the message ("a scene file"). Checked before it is
    opened (opening a device can do something: /dev/watchdog), opened with O_NONBLOCK (a
    FIFO put there meanwhile is refused at once rather than waiting for a writer) and checked
    again; its size is checked before reading and while reading (a file that grows).

    Raises:
        InputFileError: a folder, FIFO, device or socket, or a file over `limit` bytes.
        OSError: the file cannot be opened (missing, no permission, ...).
    """
    _require_regular(os.stat(path), path, limit, what)
    handle = os.open(path, _OPEN_FLAGS)
    try:
        info = os.fstat(handle)
        _require_regular(info, path, limit, what)
        chunks, size = [], 0
        while size <= limit:
            chunk = os.read(handle, min(_CHUNK, limit + 1 - size))
            if not chunk:
                break
            chunks.append(chunk)
            size += len(chunk)
    finally:
        os.close(handle)
    if size > limit:
        raise _too_big(path, None, limit, what)
    _remember(info, path, what)
    return b"".join(chunks)


def check_input(path: str | PathLike[str], limit: int, what: str) -> None:
    """`read_input`'s checks for a reader that opens `path` itself: FileNotFoundError if it is
    not there, InputFileError unless it is a regular file of at most `limit` bytes."""
    info = os.stat(path)
    _require_regular(info, path, limit, what)
    _remember(info, path, what)


def load_check(path: Path, shown: str, limit: int, what: str, code: Code, noun: str) -> None:
    """`check_input` as a loader reports it: FxError `code`, "cannot load NOUN 'SHOWN': no
    such file" (or the reason it is not read: a FIFO, over `limit` bytes...)."""
    try:
        check_input(path, limit, what)
    except FileNotFoundError:
        raise FxError.at(code, f"cannot load {noun} {shown!r}: no such file") from None
    except (OSError, ValueError) as exc:  # InputFileError among them; ValueError: a NUL byte
        reason = getattr(exc, "strerror", None) or str(exc)
        raise FxError.at(code, f"cannot load {noun} {shown!r}: {reason}") from None


def file_kind(path: str | PathLike[str]) -> str | None:
    """What `path` is, links followed, in words ("a regular file", "a folder", "a FIFO",
    ...); None if nothing is there (or a link points nowhere)."""
    try:
        return _kind(os.stat(path).st_mode)
    except (OSError, ValueError):
        return None


def _require_regular(
    info: os.stat_result, path: str | PathLike[str], limit: int, what: str
) -> None:
    if not stat.S_ISREG(info.st_mode):
        kind = _kind(info.st_mode)
        raise InputFileError(f"it is {kind}, not a regular file", path)
    if info.st_size > limit:
        raise _too_big(path, info.st_size, limit, what)


def _too_big(path: str | PathLike[str], size: int | None, limit: int, what: str) -> InputFileError:
    shown = f"{_bytes(size)}, " if size is not None else ""
    most = f"{limit} bytes ({_bytes(limit)}), the most fxcompat reads of {what}"
    reason = f"it is {shown}larger than {most}"
    return InputFileError(reason, path, errno.EFBIG)


def _remember(info: os.stat_result, path: str | PathLike[str], what: str) -> None:
    if _guard is not None:
        _guard[(info.st_dev, info.st_ino)] = _Read(what, str(path), os.path.realpath(path))


def _kind(mode: int) -> str:
    kinds = (
        (stat.S_ISREG, "a regular file"),
        (stat.S_ISDIR, "a folder"),
        (stat.S_ISFIFO, "a FIFO"),
        (stat.S_ISCHR, "a character device"),
        (stat.S_ISBLK, "a block device"),
        (stat.S_ISSOCK, "a socket"),
    )
    return next((name for test, name in kinds if test(mode)), "not a file")


def _bytes(size: int) -> str:
    for unit, shift in (("GiB", 30), ("MiB", 20), ("KiB", 10)):
        if size >= 1 << shift:
            return f"{size / (1 << shift):.4g} {unit}"
    return f"{size} bytes"


# ---- output -----------------------------------------------------------------------------------


def check_output(path: str | PathLike[str], *, streams: bool = False) -> bool:
    """Whether `path` may be written: True for a stream (a character device or a FIFO, if
    `streams`), False for a file to write atomically (nothing there, or a regular file).

    Raises:
        FxError: (E0300) for one of the inputs `guarding_inputs` remembers, a folder, a
            symbolic link (not to a stream), a block device, a socket, or a special file when
            not `streams`.
    """
    target = Path(path)
    try:
        link = target.lstat()
    except FileNotFoundError:
        return False
    except OSError as exc:
        raise _refused(target, exc.strerror or type(exc).__name__) from None
    try:
        info = target.stat()
    except OSError:  # a link that points nowhere
        raise _refused(target, _link_text(target)) from None
    _refuse_input(target, info)
    if stat.S_ISREG(link.st_mode):
        return False
    if stat.S_ISDIR(info.st_mode):
        raise _refused(target, "it is a folder, not a file (name a file in it)")
    stream = stat.S_ISCHR(info.st_mode) or stat.S_ISFIFO(info.st_mode)
    if stream and streams:
        return True
    if stat.S_ISLNK(link.st_mode) and not stream:
        raise _refused(target, _link_text(target))
    kind = _kind(info.st_mode)
    if stream:
        raise _refused(target, f"it is {kind}; fxcompat replaces only regular files here")
    raise _refused(target, f"it is {kind}; fxcompat writes regular files, devices and FIFOs")


def write_output(path: str | PathLike[str], data: bytes) -> None:
    """Write a file the user named: atomically as `write_bytes_atomically`, or, for a
    character device or a FIFO (`-o /dev/stdout`, a pipe), as a stream into it; a FIFO no
    process reads is refused at once (E0300) rather than waited on."""
    target = Path(path)
    if not check_output(target, streams=True):
        write_bytes_atomically(target, data)
        return
    try:
        handle = os.open(target, os.O_WRONLY | getattr(os, "O_NONBLOCK", 0))
    except OSError as exc:
        if exc.errno == errno.ENXIO:  # a FIFO with no reader
            raise _refused(target, "it is a FIFO that no process reads") from None
        raise
    try:
        os.set_blocking(handle, True)  # from here on, wait for the reader as a pipe does
        with os.fdopen(handle, "wb", closefd=False) as stream:
            stream.write(data)
    finally:
        os.close(handle)


def write_bytes_atomically(path: str | PathLike[str], data: bytes) -> None:
    """Write `data` to `path` so that readers never see a partial file; only a regular file
    (or nothing) at `path` is replaced (`check_output`)."""
    target = Path(path)
    check_output(target)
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


def check_output_folder(path: str | PathLike[str], *, replaced: bool = False) -> None:
    """A folder fxcompat writes files into: nothing there, or a folder (followed if a link to
    one); if it is `replaced` whole, one holding none of the inputs `guarding_inputs` remembers.

    Raises:
        FxError: (E0300) if something else is there, or a folder `replaced` holds an input.
    """
    target = Path(path)
    kind = file_kind(target)
    if kind is None and target.is_symlink():
        raise _refused(target, _link_text(target))
    if kind not in (None, "a folder"):
        if kind == "a regular file":
            _refuse_input(target, target.stat())
        raise _refused(target, f"it is {kind}, not a folder")
    if replaced and kind is not None and _guard:
        real = os.path.realpath(target)
        for read in _guard.values():
            if read.real.startswith(real.rstrip(os.sep) + os.sep):
                raise _refused(
                    target, f"it holds an input of this run ({read.what}, {read.shown!r})"
                )


def write_text_atomically(path: str | PathLike[str], text: str) -> None:
    """`write_bytes_atomically` of UTF-8 text with LF line ends."""
    write_bytes_atomically(path, text.encode("utf-8"))


def write_tree_atomically(path: str | PathLike[str], files: Mapping[str, bytes]) -> None:
    """Make `path` a folder holding exactly `files` (name -> contents), replacing what was
    there: readers see the old folder, then briefly none, then the new one, never a mix."""
    target = Path(path)
    if target.is_symlink():
        raise _refused(target, _link_text(target))
    check_output_folder(target, replaced=True)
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
        doomed = target.with_name(f".{target.name}.{os.urandom(6).hex()}.tmp")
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


def _refuse_input(target: Path, info: os.stat_result) -> None:
    """FxError if `target` (whose `os.stat` is `info`) is a file this run read."""
    if not _guard:
        return
    read = _guard.get((info.st_dev, info.st_ino))
    if read is None:
        real = os.path.realpath(target)
        read = next((r for r in _guard.values() if r.real == real), None)
    if read is not None:
        raise _refused(
            target, f"it is an input of this run ({read.what}, {read.shown!r}); name another file"
        )


def _refused(target: Path, reason: str) -> FxError:
    return FxError.at(Code.OPTION, f"cannot write {str(target)!r}: {reason}")


def _link_text(target: Path) -> str:
    try:
        pointed = f" to {os.readlink(target)!r}"
    except OSError:
        pointed = ""
    return (
        f"it is a symbolic link{pointed}; fxcompat neither writes through a link nor replaces "
        "one (remove it, or name another file)"
    )


def _umask() -> int:
    umask = os.umask(0)
    os.umask(umask)
    return umask
