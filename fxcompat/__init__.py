"""fxcompat: XNA-era DirectX 9 effect files (.fx) on OpenGL, headlessly.

The public API, one function per pipeline stage plus the two that most users want:

>>> import fxcompat
>>> translation = fxcompat.translate("effects/NormalMap.fx")      # doctest: +SKIP
>>> effect = fxcompat.load_effect("effects/NormalMap.fx")         # doctest: +SKIP
>>> effect.parameters["World"].set_value(numpy.eye(4))            # doctest: +SKIP

Importing the package loads nothing else: each function imports its stages when it is called,
and the classes below are loaded on first use, so `fxcompat --version` or a translation never
pays for the GL runtime, the content pipeline or numpy before it needs them.
"""

from __future__ import annotations

import importlib
import os
import sys
from collections.abc import Mapping, Sequence
from types import ModuleType  # a name `types` would be replaced by fxcompat.types
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from fxcompat.ast import Module
    from fxcompat.compiler import CompiledEffect, compile_effect
    from fxcompat.diagnostics import Diagnostic, FxError
    from fxcompat.glsl import PassGLSL, Translation
    from fxcompat.includes import IncludeRoot
    from fxcompat.preprocess import Preprocessed
    from fxcompat.runtime import Effect
    from fxcompat.typecheck import TypedModule

__version__ = "0.1.0"

PathArg = str | os.PathLike[str]

# The names this package exports, by the module that defines them (loaded on first access).
_LAZY = {
    "CompiledEffect": "fxcompat.compiler",
    "compile_effect": "fxcompat.compiler",
    "Diagnostic": "fxcompat.diagnostics",
    "FxError": "fxcompat.diagnostics",
    "PassGLSL": "fxcompat.glsl",
    "Translation": "fxcompat.glsl",
    "Effect": "fxcompat.runtime",
}


class _Package(ModuleType):
    """This package's module type: importing the submodule `fxcompat.preprocess` or
    `fxcompat.parse` would set the package attribute of that name to the module, replacing
    the function of the same name below; the function stays."""

    def __setattr__(self, name: str, value: Any) -> None:
        if name in _STAGE_FUNCTIONS and isinstance(value, ModuleType):
            return
        super().__setattr__(name, value)


_STAGE_FUNCTIONS = ("preprocess", "parse")
sys.modules[__name__].__class__ = _Package


def __getattr__(name: str) -> Any:
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module 'fxcompat' has no attribute {name!r}")
    value = getattr(importlib.import_module(module), name)
    globals()[name] = value
    return value


def preprocess(
    path: PathArg,
    defines: Mapping[str, str] | None = None,
    include_dirs: Sequence[PathArg] = (),
    *,
    include_root: PathArg | IncludeRoot | None = None,
) -> Preprocessed:
    """Expanded text of the effect at `path` and the map of its lines back to the files.

    Includes are read only inside `include_root` (a folder holding the effect; default: the
    current folder when the effect is under it, else the effect's folder) and `include_dirs`;
    the other functions take the same arguments.
    """
    from fxcompat.preprocess import preprocess as run

    return run(path, defines=defines, include_dirs=include_dirs, include_root=include_root)


def parse(
    path: PathArg,
    defines: Mapping[str, str] | None = None,
    include_dirs: Sequence[PathArg] = (),
    *,
    include_root: PathArg | IncludeRoot | None = None,
) -> Module:
    """The syntax tree of the effect at `path`."""
    from fxcompat.parse import parse as run

    return run(preprocess(path, defines, include_dirs, include_root=include_root))


def check(
    path: PathArg,
    defines: Mapping[str, str] | None = None,
    include_dirs: Sequence[PathArg] = (),
    *,
    include_root: PathArg | IncludeRoot | None = None,
) -> TypedModule:
    """The type-checked module (implicit conversions explicit, types in a side table)."""
    from fxcompat.typecheck import check as run

    return run(parse(path, defines, include_dirs, include_root=include_root))


def translate(
    path_or_effect: PathArg | Effect | CompiledEffect,
    defines: Mapping[str, str] | None = None,
    include_dirs: Sequence[PathArg] = (),
    *,
    include_root: PathArg | IncludeRoot | None = None,
) -> Translation:
    """GLSL 330 per technique and pass (every variant of a pass whose shaders parameters
    pick), with each pass's interface and adaptations."""
    from fxcompat.compiler import CompiledEffect, compile_effect

    if isinstance(path_or_effect, CompiledEffect):
        return path_or_effect.translation
    if not isinstance(path_or_effect, str | os.PathLike):  # an Effect: its compiled form
        return path_or_effect.compiled.translation
    compiled = compile_effect(
        path_or_effect,
        defines=defines,
        include_dirs=include_dirs,
        include_root=include_root,
        all_variants=True,
    )
    return compiled.translation


def load_effect(
    path: PathArg,
    defines: Mapping[str, str] | None = None,
    include_dirs: Sequence[PathArg] = (),
    ctx: Any = None,
    *,
    include_root: PathArg | IncludeRoot | None = None,
) -> Effect:
    """An XNA-shaped Effect; GL resources are made on first use (on `ctx` or the shared one)."""
    from fxcompat.compiler import compile_effect
    from fxcompat.runtime import Effect

    compiled = compile_effect(
        path, defines=defines, include_dirs=include_dirs, include_root=include_root
    )
    return Effect(compiled, ctx)


__all__ = [
    "CompiledEffect",
    "Diagnostic",
    "Effect",
    "FxError",
    "PassGLSL",
    "Translation",
    "check",
    "compile_effect",
    "load_effect",
    "parse",
    "preprocess",
    "translate",
]
