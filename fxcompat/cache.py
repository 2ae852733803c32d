"""The batch cache: what makes a second `fxcompat translate DIR -o OUT` (or `render`) over an
unchanged folder redo nothing.

A result is keyed by a SHA-256 over everything its output depends on: fxcompat's version and
a digest of its own code (`code_digest`), the command and the options that change the output
(defines, include directories, the include root, the D3D9 half-pixel offset), and the name and
content of every input file: for an effect, the files the preprocessor reads (the effect and
its includes as it resolved them inside the include root, `fxcompat.preprocess.files_read`);
for a scene, the scene file, its effect's
files, its model files (and a glTF's external buffers) and its textures. The preprocessor runs
again to find the includes, so an include added, removed or shadowed changes the key too.

`OutputCache` keeps one entry per input file under `OUT/.fxcompat-cache/`, mirroring the input's
path (`lab3/water.fx.json`): the key, the summary row of that run and the SHA-256 and size of
every file it wrote. An entry is used only if its key matches and every output it lists is
still there unchanged; it is written after the outputs, so a run killed in between redoes that
file.

An entry is data, never instructions: whoever can write to `OUT` can plant one, so `read`
takes only an entry that is a regular file of at most `ENTRY_LIMIT` bytes and has exactly the
form `store` writes (every field of its type, an ok row with outputs and a failed row with
none, the row's outputs those the entry records), and each output name must be a plain
relative path (`output_path`: no `..`, no absolute path, no backslash, no drive) that reaches
its file through real folders, never a symbolic link. Anything else is as if there were no
entry: the file is done again. `lock` keeps a second batch out of the same `OUT`.
"""

from __future__ import annotations

import contextlib
import functools
import hashlib
import json
import os
import re
import stat
import sys
from collections.abc import Callable, Iterable, Iterator, Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from fxcompat.diagnostics import Code, FxError
from fxcompat.files import remove_output, write_text_atomically
from fxcompat.includes import IncludeRootArg
from fxcompat.preprocess import files_read

if TYPE_CHECKING:  # scenes load the GL runtime's modules; translating needs none of it
    from fxcompat.scene_file import Scene

CACHE_DIR = ".fxcompat-cache"
LOCK_FILE = "lock"  # under CACHE_DIR: held (flock) by the batch writing to OUT
ENTRY_VERSION = 2  # the entry format; an entry of another version is ignored
ENTRY_LIMIT = 16 << 20  # bytes: no entry fxcompat writes comes near it (a row and digests)
_DIGEST = re.compile(r"^[0-9a-f]{64}$")
# A drive (`C:x`) is a way out of OUT only where there are drives; elsewhere `a:b.fx` is a name.
_DRIVE = re.compile(r"^[A-Za-z]:" if os.name == "nt" else r"(?!)")

Inputs = list[tuple[str, str]]  # (name, SHA-256 of its content), in the order read


def sha256(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


@functools.cache
def code_digest() -> str:
    """fxcompat's version and a digest of its package's code and grammars: an edited checkout
    (the same version number) never reuses outputs of the code before the edit."""
    from fxcompat import __version__

    package = Path(__file__).resolve().parent
    digest = hashlib.sha256(__version__.encode())
    for path in sorted(package.rglob("*")):
        if path.suffix in (".py", ".lark") and "__pycache__" not in path.parts:
            digest.update(path.relative_to(package).as_posix().encode() + b"\0")
            digest.update(path.read_bytes() + b"\0")
    return f"{__version__}+{digest.hexdigest()[:16]}"


def cache_key(command: str, options: Mapping[str, Any], inputs: Inputs) -> str:
    """The key of one file's result: code, command, options and inputs, hashed together."""
    record = {"code": code_digest(), "command": command, "options": options, "inputs": inputs}
    return sha256(json.dumps(record, sort_keys=True).encode())


def effect_inputs(
    path: Path,
    defines: Mapping[str, str],
    include_dirs: Sequence[str | Path],
    include_root: IncludeRootArg = None,
) -> Inputs:
    """The effect and its includes, as the preprocessor resolves them with these options (the
    include root the batch found; default: the one the preprocessor finds itself)."""
    files = files_read(path, defines=defines, include_dirs=include_dirs, include_root=include_root)
    return [(f.name, sha256(f.text.encode("utf-8"))) for f in files]


def scene_inputs(path: Path, scene: Scene, include_root: IncludeRootArg = None) -> Inputs:
    """The scene file, its effect's files (includes resolved inside `include_root`, by default
    the scene's own), its model files and its texture files."""
    inputs = [(str(path), sha256(path.read_bytes()))]
    root = scene.include_root if include_root is None else include_root
    inputs += effect_inputs(scene.effect, scene.defines, scene.include_dirs, root)
    for model in scene.models:
        if isinstance(model.source, Path):
            inputs += [(str(p), sha256(p.read_bytes())) for p in model_files(model.source)]
    inputs += [(str(t.path), sha256(t.path.read_bytes())) for t in scene.textures]
    return inputs


def model_files(path: Path) -> list[Path]:
    """A model file and the files it names that a loader reads with it: a `.gltf`'s external
    buffers (`.bin`). Files that are not there are left for the loader to report."""
    files = [path]
    if path.suffix.lower() == ".gltf":
        try:
            buffers = json.loads(path.read_text(encoding="utf-8")).get("buffers", [])
        except (OSError, ValueError, AttributeError):
            return files
        for buffer in buffers if isinstance(buffers, list) else []:
            uri = buffer.get("uri") if isinstance(buffer, dict) else None
            if isinstance(uri, str) and not uri.startswith("data:"):
                extra = path.parent / uri
                if extra.is_file():
                    files.append(extra)
    return files


# ---- paths under OUT --------------------------------------------------------------------------


def output_parts(name: object) -> tuple[str, ...] | None:
    """The folders and file name of `name` if it is a name fxcompat gives a file under `OUT`:
    a POSIX path relative to it whose parts are real names (none empty, `.` or `..`), with no
    backslash (a separator on Windows) or NUL, nor a drive letter on Windows; else None."""
    if not isinstance(name, str) or not name or name.startswith("/") or _DRIVE.match(name):
        return None
    if "\\" in name or "\0" in name:
        return None
    parts = tuple(name.split("/"))
    if any(part in ("", ".", "..") for part in parts):
        return None
    return parts


def output_path(out: Path, name: object, *, make_folders: bool = False) -> Path:
    """`OUT/name`, reached only through real folders: every folder on the way that is there
    must be a folder and not a symbolic link (fxcompat makes none, so one is not fxcompat's and
    may lead out of `OUT`). With `make_folders` the missing folders are made, one by one.

    Raises:
        FxError: (E0300) if `name` is not a plain relative name or a folder on the way is a
            symbolic link or not a folder; OSError if a folder cannot be made.
    """
    parts = output_parts(name)
    if parts is None:
        raise FxError.at(Code.OPTION, f"{name!r} is not a file name under the output folder")
    folder = out
    for part in parts[:-1]:
        folder = folder / part
        try:
            mode = os.lstat(folder).st_mode
        except FileNotFoundError:
            if not make_folders:
                continue
            with contextlib.suppress(FileExistsError):  # another worker made it just now
                os.mkdir(folder)
            mode = os.lstat(folder).st_mode  # and what is there now must be a real folder
        if not stat.S_ISDIR(mode):
            what = "a symbolic link" if stat.S_ISLNK(mode) else "not a folder"
            raise FxError.at(
                Code.OPTION,
                f"{str(folder)!r} is {what}: fxcompat writes and reads under the output folder "
                "only through real folders, so nothing is written there",
            )
    return out.joinpath(*parts)


def read_regular(path: Path, limit: int) -> bytes | None:
    """The bytes of `path` if it is a regular file (not a link, a FIFO or a device) of at most
    `limit` bytes; else None. Opened without following a link and checked on the open file."""
    flags = os.O_RDONLY | getattr(os, "O_NOFOLLOW", 0) | getattr(os, "O_NONBLOCK", 0)
    try:
        handle = os.open(path, flags)
    except OSError:
        return None
    with os.fdopen(handle, "rb") as file:
        info = os.fstat(file.fileno())
        if not stat.S_ISREG(info.st_mode) or info.st_size > limit:
            return None
        data = file.read(info.st_size + 1)
    return data if len(data) == info.st_size else None  # else it changed as it was read


# ---- the entries ------------------------------------------------------------------------------

_ROW_TYPES: dict[str, tuple[type, ...]] = {
    "file": (str,),
    "ok": (bool,),
    "cached": (bool,),
    "techniques": (int,),
    "passes": (int,),
    "first_error": (str, type(None)),
    "seconds": (int, float),
    "outputs": (list,),
    "diagnostics": (list,),
    "result": (str,),
}
_DIAGNOSTIC_TYPES: dict[str, tuple[type, ...]] = {
    "code": (str,),
    "severity": (str,),
    "file": (str, type(None)),
    "line": (int, type(None)),
    "col": (int, type(None)),
    "message": (str,),
}


def _typed(data: object, types: Mapping[str, tuple[type, ...]]) -> bool:
    """`data` is a dict with exactly the fields of `types`, each of its type (a bool is no
    number here)."""
    if not isinstance(data, dict) or set(data) != set(types):
        return False
    for name, allowed in types.items():
        value = data[name]
        if isinstance(value, bool) and bool not in allowed:
            return False
        if not isinstance(value, allowed):
            return False
    return True


def _valid_outputs(outputs: object) -> bool:
    """Output name -> {"sha256": 64 hex digits, "bytes": a size}, every name plain."""
    if not isinstance(outputs, dict):
        return False
    for name, record in outputs.items():
        if output_parts(name) is None or not isinstance(record, dict):
            return False
        if set(record) != {"sha256", "bytes"} or not isinstance(record["sha256"], str):
            return False
        size = record["bytes"]
        if not _DIGEST.match(record["sha256"]) or isinstance(size, bool):
            return False
        if not isinstance(size, int) or size < 0:
            return False
    return True


def valid_entry(entry: object, file: str) -> bool:
    """`entry` has the form `OutputCache.store` writes for `file`: version, key, row and
    outputs, every field of its type; an ok row lists outputs and a failed one none, and the
    row's outputs are those the entry records."""
    if not isinstance(entry, dict) or set(entry) != {"version", "key", "row", "outputs"}:
        return False
    if entry["version"] != ENTRY_VERSION or not isinstance(entry["key"], str):
        return False
    row, outputs = entry["row"], entry["outputs"]
    if not _typed(row, _ROW_TYPES) or not _valid_outputs(outputs) or row["file"] != file:
        return False
    if row["techniques"] < 0 or row["passes"] < 0:
        return False
    if not all(_typed(d, _DIAGNOSTIC_TYPES) for d in row["diagnostics"]):
        return False
    listed = row["outputs"]
    if len(listed) != len(outputs) or set(listed) != set(outputs):
        return False
    return bool(outputs) is row["ok"]


class OutputCache:
    """The entries of one output folder, one per input file (named by its path under the
    input folder, POSIX style)."""

    def __init__(self, out: Path):
        self.out = out
        self.folder = out / CACHE_DIR

    def entry_name(self, file: str) -> str:
        return f"{CACHE_DIR}/{file}.json"

    def read(self, file: str) -> dict[str, Any] | None:
        """The entry of `file`, whatever its key; None if there is none, or it is not a regular
        file, too large, unreadable, or not of the form `store` writes (`valid_entry`)."""
        try:
            data = read_regular(output_path(self.out, self.entry_name(file)), ENTRY_LIMIT)
            entry = json.loads(data) if data is not None else None
        except (FxError, OSError, ValueError, RecursionError):  # a link on the way; not JSON
            return None
        return entry if valid_entry(entry, file) else None

    def lookup(self, file: str, key: str, owns: Callable[[str], bool]) -> dict[str, Any] | None:
        """The summary row recorded for `file` under `key`, if every output it wrote is one
        that `owns` says is this file's and is still there, a regular file with the size and
        content it had; else None (the file must be redone)."""
        entry = self.read(file)
        if entry is None or entry["key"] != key:
            return None
        for name, record in entry["outputs"].items():
            if not owns(name) or self.digest(name, record["bytes"]) != record["sha256"]:
                return None
        row: dict[str, Any] = entry["row"]
        return row

    def digest(self, name: str, size: int) -> str | None:
        """The SHA-256 of the output `name` if it is a regular file of `size` bytes reached
        through real folders; else None."""
        try:
            data = read_regular(output_path(self.out, name), size)
        except (FxError, OSError):
            return None
        return sha256(data) if data is not None and len(data) == size else None

    def store(self, file: str, key: str, row: Mapping[str, Any], outputs: Iterable[str]) -> None:
        """Record `row` for `file` under `key`, with the size and SHA-256 of `outputs` (names
        under the output folder) as they are now."""
        records = {}
        for name in outputs:
            data = output_path(self.out, name).read_bytes()
            records[name] = {"sha256": sha256(data), "bytes": len(data)}
        entry = {"version": ENTRY_VERSION, "key": key, "row": dict(row), "outputs": records}
        path = output_path(self.out, self.entry_name(file), make_folders=True)
        with contextlib.suppress(FileNotFoundError):
            mode = os.lstat(path).st_mode
            if not (stat.S_ISREG(mode) or stat.S_ISDIR(mode)):  # (a folder: E0300 below)
                # Not an entry of ours (a planted FIFO or link): the cache folder is fxcompat's
                # own, so it goes (the link itself, never what it points at) for the new entry.
                path.unlink()
        write_text_atomically(path, json.dumps(entry, indent=1, sort_keys=True) + "\n")

    def remove(self, name: str, inside: set[str] | None) -> None:
        """Remove the output `name` if it is a regular file or a real folder, reached through
        real folders. A folder goes at once (renamed away, then deleted) if it holds only
        regular files named in `inside` (None: any names); else only those of its files go,
        and what fxcompat did not write stays."""
        try:
            path = output_path(self.out, name)
            mode = os.lstat(path).st_mode
        except (FxError, OSError):  # not there, or reached through a link: not ours to touch
            return
        if stat.S_ISREG(mode):
            path.unlink()
            return
        if not stat.S_ISDIR(mode):
            return
        files = {e.name: e for e in os.scandir(path) if e.is_file(follow_symlinks=False)}
        named = set(files) if inside is None else inside & set(files)
        if len(files) == len(os.listdir(path)) and named == set(files):
            remove_output(path)
            return
        for file in named:
            os.unlink(files[file].path)

    def previous_outputs(self, file: str) -> list[str]:
        """The outputs the last recorded run of `file` wrote (to remove when it now fails):
        those of a valid entry only, every name plain."""
        entry = self.read(file)
        return list(entry["outputs"]) if entry else []


# ---- one batch at a time ----------------------------------------------------------------------


@contextlib.contextmanager
def lock(out: Path) -> Iterator[None]:
    """Hold `OUT/.fxcompat-cache/lock` while the body runs, so that no second batch works in
    `OUT` at the same time (each would sweep the other's temporary files and race on the
    same outputs). A second batch is refused at once, not queued: a grader that started two
    runs into one folder has made a mistake that waiting would hide. The lock is the
    operating system's (flock), so a killed batch holds it no longer; the file stays.

    Raises:
        FxError: (E0300) if another batch holds the lock, or the lock cannot be made (a
            read-only or full output folder).
    """
    try:
        path = output_path(out, f"{CACHE_DIR}/{LOCK_FILE}", make_folders=True)
        handle = os.open(path, os.O_RDWR | os.O_CREAT | getattr(os, "O_NOFOLLOW", 0), 0o666)
    except OSError as exc:
        raise _unwritable(out, exc) from None
    try:
        if not _try_lock(handle):
            holder = os.read(handle, 32).decode("ascii", "replace").strip()
            who = f" (process {holder})" if holder.isdigit() else ""
            raise FxError.at(
                Code.OPTION,
                f"another fxcompat batch{who} is working in the output folder {str(out)!r}; "
                "wait for it to finish, or give another -o folder",
            )
        try:
            os.ftruncate(handle, 0)
            os.write(handle, f"{os.getpid()}\n".encode("ascii"))
        except OSError as exc:
            raise _unwritable(out, exc) from None
        yield
    finally:
        os.close(handle)  # releases the lock


def _try_lock(handle: int) -> bool:
    """Take the lock on the open file `handle` without waiting; False if another holds it."""
    if sys.platform == "win32":
        import msvcrt

        try:
            msvcrt.locking(handle, msvcrt.LK_NBLCK, 1)
        except OSError:
            return False
        return True
    import fcntl

    try:
        fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        return False
    return True


def _unwritable(out: Path, exc: OSError) -> FxError:
    reason = exc.strerror or str(exc)
    return FxError.at(Code.OPTION, f"cannot write to the output folder {str(out)!r}: {reason}")
