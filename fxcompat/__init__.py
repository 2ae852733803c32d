"""fxcompat: XNA-era DirectX 9 effect files (.fx) on OpenGL, headlessly.

The public API, one function per pipeline stage plus the two that most users want:

>>> import fxcompat
>>> translation = fxcompat.translate("effects/NormalMap.fx")      # doctest: +SKIP
>>> effect = fxcompat.load_effect("effects/NormalMap.fx")         # doctest: +SKIP
>>> effect.parameters["World"].set_value(numpy.eye(4))            # doctest: +SKIP
"""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from typing import Any

from fxcompat.ast import Module
from fxcompat.compiler import CompiledEffect, compile_effect
from fxcompat.diagnostics import Diagnostic, FxError
from fxcompat.glsl import PassGLSL, Translation
from fxcompat.parse import parse as _parse
from fxcompat.preprocess import Preprocessed
from fxcompat.preprocess import preprocess as _preprocess
from fxcompat.runtime import Effect
from fxcompat.typecheck import TypedModule
from fxcompat.typecheck import check as _check

__version__ = "0.1.0"

PathArg = str | os.PathLike[str]


def preprocess(
    path: PathArg, defines: Mapping[str, str] | None = None, include_dirs: Sequence[PathArg] = ()
) -> Preprocessed:
    """Expanded text of the effect at `path` and the map of its lines back to the files."""
    return _preprocess(path, defines=defines, include_dirs=include_dirs)


def parse(
    path: PathArg, defines: Mapping[str, str] | None = None, include_dirs: Sequence[PathArg] = ()
) -> Module:
    """The syntax tree of the effect at `path`."""
    return _parse(preprocess(path, defines, include_dirs))


def check(
    path: PathArg, defines: Mapping[str, str] | None = None, include_dirs: Sequence[PathArg] = ()
) -> TypedModule:
    """The type-checked module (implicit conversions explicit, types in a side table)."""
    return _check(parse(path, defines, include_dirs))


def translate(
    path_or_effect: PathArg | Effect | CompiledEffect,
    defines: Mapping[str, str] | None = None,
    include_dirs: Sequence[PathArg] = (),
) -> Translation:
    """GLSL 330 per technique and pass, with each pass's interface and adaptations."""
    if isinstance(path_or_effect, Effect):
        return path_or_effect.compiled.translation
    if isinstance(path_or_effect, CompiledEffect):
        return path_or_effect.translation
    return compile_effect(path_or_effect, defines=defines, include_dirs=include_dirs).translation


def load_effect(
    path: PathArg,
    defines: Mapping[str, str] | None = None,
    include_dirs: Sequence[PathArg] = (),
    ctx: Any = None,
) -> Effect:
    """An XNA-shaped Effect; GL resources are made on first use (on `ctx` or the shared one)."""
    return Effect(compile_effect(path, defines=defines, include_dirs=include_dirs), ctx)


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
