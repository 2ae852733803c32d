"""Where `#include` finds its files: the include root, names written as Windows projects write
them, and the confinement that keeps an effect from reading anything else.

An effect's includes resolve inside one *include root*, a folder that contains the effect
(`find_include_root`): the one given (`--include-root`, a scene's `include_root`, the API's
`include_root=`); else the folder a batch command was given (`check DIR`, `translate DIR`,
`render DIR`), when the effect is under it; else the current folder, when the effect is under
it (and it is not the file system's root); else the effect's own folder. The `-I` folders are
given by the user too, so they are trusted as they are: they may lie outside the root. A file
is read only if its real path (symlinks resolved) lies inside the root or an `-I` folder.

`IncludeFinder.find` looks for a name in the including file's folder, then in each `-I`
folder, as fxc does. Windows projects (XNA, FX Composer, the DirectX SDK samples) write
`#include "..\\Common\\Lighting.fxh"`, so backslashes are separators and `..` climbs, judged
lexically as Windows judges it; and a name whose case differs from the file's (`lighting.fxh`
for `Lighting.fxh`, folders too) finds it when the exact spelling is missing. Two names that
differ only by case, neither spelt exactly, are an error naming both: picking one would be a
guess. The check comes before the disk is touched: a path whose normalised form lies outside
every allowed folder is refused unread, and the search walks down from an allowed folder one
name at a time, so no folder outside them is listed; a symlink met on the way must point back
inside one. Absolute paths are refused outright (they name another machine's disk).
"""

from __future__ import annotations

import os
import re
from collections.abc import Sequence
from dataclasses import field
from pathlib import PurePath
from typing import NamedTuple

from fxcompat.diagnostics import Code, Diagnostic, FxError, warning
from fxcompat.records import record
from fxcompat.source import Span

__all__ = [
    "Found",
    "IncludeFinder",
    "IncludeProblem",
    "IncludeRoot",
    "IncludeRootArg",
    "find_include_root",
    "inside",
    "quoted",
    "respelt_warning",
]

_DRIVE_RE = re.compile(r"[A-Za-z]:")

# Why a folder is the include root, as messages say it.
GIVEN = "as given"
FOLDER = "the folder the command was given"
CURRENT = "the current folder"
EFFECT = "the effect's folder"


@record(frozen=True, slots=True)
class IncludeRoot:
    # The folder includes are confined to: its real path (symlinks resolved), the name
    # messages give it (as the user wrote it), and why it is the root (GIVEN, FOLDER, ...).
    real: str
    shown: str
    why: str


# What the API takes for a root: a folder the user names, one `find_include_root` found, or
# None for the default rule.
IncludeRootArg = str | os.PathLike[str] | IncludeRoot | None


def find_include_root(
    effect: str | os.PathLike[str],
    given: str | os.PathLike[str] | None = None,
    folder: str | os.PathLike[str] | None = None,
) -> IncludeRoot:
    """The include root of the effect at `effect` (see the module docstring for the rule).

    Args:
        effect: the effect's path (a `SourceFile`'s name: it need not exist).
        given: the root the user named, relative to the current folder; it must be a folder
            that contains the effect.
        folder: the folder a batch command was given, used when it contains the effect.

    Raises:
        FxError: (E0300) when `given` is not a folder or does not contain the effect.
    """
    real_effect = os.path.realpath(effect)
    if given is not None:
        return _given_root(real_effect, os.fspath(effect), os.fspath(given))
    if folder is not None and inside(real_effect, os.path.realpath(folder)):
        return IncludeRoot(os.path.realpath(folder), os.fspath(folder), FOLDER)
    here = os.path.realpath(os.getcwd())
    if os.path.dirname(here) != here and inside(real_effect, here):  # never the disk's root
        return IncludeRoot(here, os.getcwd(), CURRENT)
    shown = os.path.dirname(os.fspath(effect)) or "."
    return IncludeRoot(os.path.dirname(real_effect), shown, EFFECT)


def _given_root(real_effect: str, effect: str, given: str) -> IncludeRoot:
    if not os.path.isdir(given):
        what = "is not a folder" if os.path.exists(given) else "does not exist"
        raise FxError.at(Code.OPTION, f"the include root {given!r} {what}")
    real = os.path.realpath(given)
    if not inside(real_effect, real):
        shown = effect if os.path.realpath(effect) == os.path.abspath(effect) else real_effect
        raise FxError.at(
            Code.OPTION,
            f"the include root {given!r} does not contain the effect {shown!r}; give a "
            "folder the effect lies in",
        )
    return IncludeRoot(real, given, GIVEN)


def inside(path: str, folder: str) -> bool:
    """Whether `path` is `folder` or lies under it (both absolute and normalised)."""
    try:
        return os.path.commonpath([path, folder]) == folder
    except ValueError:  # different drives
        return False


class IncludeProblem(Exception):
    """An include that cannot be read: the message and code of the error the preprocessor
    raises at the `#include` line."""

    def __init__(self, message: str, code: Code = Code.INCLUDE_NOT_FOUND):
        super().__init__(message)
        self.message = message
        self.code = code


class Found(NamedTuple):
    # An include found: the name to show for it (as written, but spelt as on disk), its real
    # path, and whether its name was written in another case than the file's (respelt).
    display: str
    real: str
    respelt: bool


@record(slots=True)
class _Area:
    # A folder includes may be read from: its real path and the name messages give it.
    real: str
    shown: str


@record(slots=True)
class IncludeFinder:
    """The include search of one preprocessor run: the root, the `-I` folders (as given), and
    the folder listings read for names in the wrong case (each folder is listed once)."""

    root: IncludeRoot
    include_dirs: list[str]
    areas: list[_Area] = field(init=False)
    listings: dict[str, list[str]] = field(init=False, default_factory=dict)

    def __post_init__(self) -> None:
        self.areas = [_Area(self.root.real, self.root.shown)]
        self.areas += [_Area(os.path.realpath(d), d) for d in self.include_dirs]

    @classmethod
    def of(
        cls,
        effect: str,
        include_dirs: Sequence[str | os.PathLike[str]],
        include_root: IncludeRootArg,
    ) -> IncludeFinder:
        """The search for the effect named `effect`, with the preprocessor's arguments (one
        folder may be given as `include_dirs`; a root not found yet is found here)."""
        if isinstance(include_dirs, str | os.PathLike):
            include_dirs = (include_dirs,)
        root = include_root
        if not isinstance(root, IncludeRoot):
            root = find_include_root(effect, root)
        return cls(root, [os.fspath(d) for d in include_dirs])

    def find(self, name: str, including: str, including_real: str) -> Found:
        """Find include `name` written in the file shown as `including` (real path
        `including_real`).

        Raises:
            IncludeProblem: the file is not there, lies outside the root and the `-I`
                folders, or its name matches two files that differ only by case.
        """
        path = name.replace("\\", "/")
        if "\0" in path:
            message = f"include file name {name!r} contains a NUL character"
            raise IncludeProblem(message, Code.PREPROCESSOR)
        if path.startswith("/") or _DRIVE_RE.match(path):
            raise IncludeProblem(
                f"absolute include path {quoted(name)} is not allowed: includes are read only "
                f"inside {self._confinement()}; name the file relative to the including file"
            )
        bases = [(os.path.dirname(including) or ".", os.path.dirname(including_real))]
        bases += [(area.shown, area.real) for area in self.areas[1:]]
        looked: list[str] = []
        escape: str | None = None
        for shown, real in bases:
            try:
                found = self._look(path, shown, real)
            except _Escape as exc:
                escape = escape or exc.through
                continue
            if found is not None:
                return found
            if quoted(shown) not in looked:  # the file's folder may also be an include dir
                looked.append(quoted(shown))
        if escape is not None:
            through = f" through the symbolic link {quoted(escape)}" if escape else ""
            raise IncludeProblem(
                f"include path {quoted(name)} leads outside {self._confinement()}{through}, "
                "so it is not read (--include-root or -I can name a folder that holds it)"
            )
        raise IncludeProblem(
            f"cannot open include file {quoted(name)}; looked in {', '.join(looked)}"
        )

    def _confinement(self) -> str:
        """Where includes may be read from, as a message says it (the same words with or
        without -I folders, so a batch and a single file give the same message)."""
        return f"the include root {quoted(self.root.shown)} ({self.root.why}) and any -I folder"

    def _look(self, path: str, shown: str, base: str) -> Found | None:
        """`path` relative to the folder `base` (real) shown as `shown`, if it is a file there
        (else None). Raises `_Escape` if it leads outside every allowed folder, before
        anything outside is touched."""
        ups, names = _split(path)
        rest = names
        candidate = os.path.normpath(os.path.join(base, path))
        area = next((a for a in self.areas if inside(candidate, a.real)), None)
        if area is None:
            raise _Escape("")
        start, start_shown = base, os.path.join(shown, *[os.pardir] * ups)
        for _ in range(ups):
            start = os.path.dirname(start)
        if not inside(start, area.real):  # climbed above the area, and back down into it
            below = os.path.relpath(candidate, area.real)
            start, start_shown = area.real, area.shown
            rest = [] if below == os.curdir else list(PurePath(below).parts)
        walked = self._walk(start, start_shown, rest)
        # Anything but a folder is found, and its reader says what it is (a FIFO, a device).
        if walked is None or not os.path.exists(walked[0]) or os.path.isdir(walked[0]):
            return None
        real, spelt = walked
        # The name as written, with the names walked spelt as on disk (they end the path).
        written = [*[os.pardir] * ups, *names]
        respelt = written[len(written) - len(spelt) :] != spelt
        written[len(written) - len(spelt) :] = spelt
        display = os.path.normpath(os.path.join(shown, *written))
        if os.path.realpath(display) != real:  # a symlink in the shown path leads elsewhere
            display = real
        return Found(display, real, respelt)

    def _walk(self, start: str, shown: str, names: list[str]) -> tuple[str, list[str]] | None:
        """Follow `names` down from the real folder `start` (shown as `shown`), each found as
        spelt or else in another case: (the real path reached, the names as spelt on disk),
        or None where one is missing. A symlink on the way must lead inside an allowed folder
        (else `_Escape`)."""
        here = start
        spelt: list[str] = []
        for name in names:
            entry = os.path.join(here, name)
            if not os.path.lexists(entry):
                match = self._other_case(here, os.path.join(shown, *spelt), name)
                if match is None:
                    return None
                entry, name = os.path.join(here, match), match
            spelt.append(name)
            if os.path.islink(entry):
                entry = os.path.realpath(entry)
                if not any(inside(entry, area.real) for area in self.areas):
                    raise _Escape(os.path.normpath(os.path.join(shown, *spelt)))
            here = entry
        return here, spelt

    def _other_case(self, folder: str, shown: str, name: str) -> str | None:
        """The one entry of the real `folder` (shown as `shown`) whose name is `name` in
        another case; None if there is none; IncludeProblem if there are two or more (they
        differ only by case, and neither is the one written)."""
        if folder not in self.listings:
            try:
                self.listings[folder] = sorted(os.listdir(folder))
            except OSError:  # not a folder, or unreadable: nothing is found in it
                self.listings[folder] = []
        wanted = name.lower()  # character by character, as NTFS compares names
        matches = [entry for entry in self.listings[folder] if entry.lower() == wanted]
        if len(matches) > 1:
            names = [quoted(os.path.normpath(os.path.join(shown, m))) for m in matches]
            listed = f"{', '.join(names[:-1])} and {names[-1]}"
            raise IncludeProblem(
                f"include name {quoted(name)} matches {'both ' if len(names) == 2 else ''}"
                f"{listed}, which differ only by case, and none is spelt as written; write "
                "the name as the file you mean is spelt"
            )
        return matches[0] if matches else None


def respelt_warning(name: str, display: str, span: Span) -> Diagnostic:
    """The warning for an include written `name` that found the file `display` by another
    case: Windows finds it, and so does fxcompat, but a case-sensitive file system would not."""
    message = f"include name {quoted(name)} names {quoted(display)} in another case: found, "
    message += "as Windows finds it (a case-sensitive file system would not)"
    return warning(Code.INCLUDE_CASE, message, span)


class _Escape(Exception):
    """A path that leads outside every allowed folder; `through` names the symlink that led
    out ('' when the path itself climbs out)."""

    def __init__(self, through: str):
        super().__init__(through)
        self.through = through


def quoted(name: str) -> str:
    r"""A file name in quotes with its backslashes as written: `repr` would double them, and
    Windows names are full of them (a NUL is refused first, and a directive holds no line
    break, so nothing in a name needs escaping).

    >>> print(quoted("..\\Common\\Lighting.fxh"))
    '..\Common\Lighting.fxh'
    """
    return f"'{name}'"


def _split(path: str) -> tuple[int, list[str]]:
    """A relative path, normalised, as the number of `..` it starts with and the names after.

    >>> _split("../../Common/./Lighting.fxh")
    (2, ['Common', 'Lighting.fxh'])
    """
    parts = list(PurePath(os.path.normpath(path)).parts)
    ups = 0
    while ups < len(parts) and parts[ups] == os.pardir:
        ups += 1
    rest = parts[ups:]
    return ups, [] if rest == [os.curdir] else rest
