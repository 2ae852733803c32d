"""Where a scene file may read: its root, and the folders `--allow-outside` opens.

A scene names files (its effect, models, textures) and folders (`include_dirs`,
`include_root`). A scene is often not the user's own (a student's submission in a grader's
folder), so each path it names must lie inside the scene's *root*, the include root of the
scene file by `fxcompat.includes.find_include_root`'s rule (the folder a `render DIR` was
given, when the scene is under it; else the current folder, when the scene is under it; else
the scene's own folder), or inside a folder the command line allows with `--allow-outside`.
The test is on the real path (symlinks resolved), before anything there is opened: an absolute
path outside, a `..` that climbs out, and a symlink that leads out are refused alike, so a
scene's `effect = "/etc/passwd"` never has the file read, let alone echoed in a message.

Paths given on the command line (`render x.fx --texture T=/abs/t.png`) are the user's own
choice and are not confined; only a scene file's are.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path

from fxcompat.diagnostics import Code, FxError
from fxcompat.includes import EFFECT, IncludeRoot, find_include_root, inside, quoted
from fxcompat.records import record

__all__ = ["ScenePaths", "allowed_folders"]


@record(frozen=True, slots=True)
class ScenePaths:
    # The scene file's root, and the real paths of the folders --allow-outside names.
    root: IncludeRoot
    allowed: tuple[str, ...] = ()

    @classmethod
    def of(
        cls,
        scene_file: str | os.PathLike[str],
        folder: str | os.PathLike[str] | None = None,
        allow_outside: Sequence[str | os.PathLike[str]] = (),
    ) -> ScenePaths:
        """The confinement of the scene at `scene_file`; `folder` is a batch's folder."""
        root = find_include_root(scene_file, None, folder)
        if root.why == EFFECT:  # the rule's last case, for a scene file
            root = IncludeRoot(root.real, root.shown, "the scene's folder")
        return cls(root, allowed_folders(allow_outside))

    def problem(self, base: Path, written: str) -> str | None:
        """Why the path `written` in the scene (relative to the scene's folder `base`) may not
        be read, as the end of a sentence; None when it may."""
        if "\0" in written:
            return "it contains a NUL character"
        real = os.path.realpath(base / written)
        if inside(real, self.root.real) or any(inside(real, a) for a in self.allowed):
            return None
        written_path = os.path.normpath(os.path.abspath(base / written))
        if Path(written).is_absolute():
            how = "it is an absolute path outside"
        elif inside(written_path, self.root.real):
            how = "a symbolic link on it leads outside"
        else:
            how = "it climbs out of"
        return (
            f"{how} the scene's root {quoted(self.root.shown)} ({self.root.why}), so it is not "
            "read (a scene reads only inside its root; --allow-outside FOLDER lets a render "
            "read another folder)"
        )


def allowed_folders(folders: Sequence[str | os.PathLike[str]]) -> tuple[str, ...]:
    """The real paths of `--allow-outside` folders; FxError (E0300) for one that is not a
    folder."""
    allowed = []
    for folder in folders:
        shown = os.fspath(folder)
        if not os.path.isdir(shown):
            what = "is not a folder" if os.path.exists(shown) else "does not exist"
            raise FxError.at(Code.OPTION, f"--allow-outside {shown!r} {what}")
        allowed.append(os.path.realpath(shown))
    return tuple(allowed)
