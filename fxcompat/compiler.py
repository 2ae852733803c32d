"""The front half composed: `.fx` file -> preprocessed text -> AST -> typed module -> effect
model -> GLSL per pass, with each stage timed (the demo prints the times).

`compile_effect` is what the API, the CLI and the runtime call; every stage raises `FxError`
on the user's mistakes, so nothing here catches anything.
"""

from __future__ import annotations

import os
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import field
from pathlib import Path

from fxcompat import ast
from fxcompat.diagnostics import Code, Diagnostic, DiagnosticSink, FxError
from fxcompat.effect import EffectModel, build
from fxcompat.glsl import Translation, translate_effect
from fxcompat.includes import IncludeRootArg
from fxcompat.parse import parse, too_deep
from fxcompat.preprocess import Preprocessed, preprocess
from fxcompat.records import record
from fxcompat.source import SourceFile
from fxcompat.typecheck import TypedModule, check


@record(frozen=True)
class CompiledEffect:
    # Every stage's output for one effect file, and how long each stage took (seconds).
    preprocessed: Preprocessed
    typed: TypedModule
    model: EffectModel
    translation: Translation
    warnings: tuple[Diagnostic, ...]
    timings: dict[str, float] = field(default_factory=dict)


def compile_effect(
    path: SourceFile | str | os.PathLike[str],
    *,
    defines: Mapping[str, str] | None = None,
    include_dirs: Sequence[str | os.PathLike[str]] = (),
    include_root: IncludeRootArg = None,
    half_pixel_offset: bool = False,
    warnings: list[Diagnostic] | None = None,
    all_variants: bool = False,
) -> CompiledEffect:
    """Run every front-end stage on the effect at `path` (or held in a `SourceFile`, whose
    includes resolve from the directory of its name); raises FxError on errors.

    `include_root` is the folder includes are confined to (see `fxcompat.preprocess`).

    `half_pixel_offset=True` emulates D3D9's pixel centres (off, as in D3D10+ and MonoGame).
    A `warnings` list given gets every warning of the stages that ran, also when a later
    stage fails (the FxError carries only that stage's errors); `fxcompat check` shows both.
    `all_variants=True` translates every variant of a pass whose shaders parameters pick
    (`translate`, `check` and `inspect` do); otherwise each is translated when first drawn.
    """
    found: list[Diagnostic] = [] if warnings is None else warnings
    try:
        return _compile(
            path, defines, include_dirs, include_root, half_pixel_offset, found, all_variants
        )
    except RecursionError:
        # Backstop for every stage: a tree too deep for Python's stack is the input's fault.
        message = "the effect nests expressions or statements too deeply to process"
        raise FxError.at(Code.SYNTAX, message) from None


def _compile(
    path: SourceFile | str | os.PathLike[str],
    defines: Mapping[str, str] | None,
    include_dirs: Sequence[str | os.PathLike[str]],
    include_root: IncludeRootArg,
    half_pixel_offset: bool,
    found: list[Diagnostic],
    all_variants: bool = False,
) -> CompiledEffect:
    timings: dict[str, float] = {}
    start = time.perf_counter()

    def lap(stage: str) -> None:
        nonlocal start
        now = time.perf_counter()
        timings[stage] = now - start
        start = now

    pre = preprocess(path, defines=defines, include_dirs=include_dirs, include_root=include_root)
    found.extend(pre.warnings)
    lap("preprocess")
    module = parse(pre)
    lap("parse")
    try:
        return _compile_module(
            pre, module, path, half_pixel_offset, found, all_variants, lap, timings
        )
    except RecursionError:
        raise too_deep(module) from None


def _compile_module(
    pre: Preprocessed,
    module: ast.Module,
    path: SourceFile | str | os.PathLike[str],
    half_pixel_offset: bool,
    found: list[Diagnostic],
    all_variants: bool,
    lap: Callable[[str], None],
    timings: dict[str, float],
) -> CompiledEffect:
    """The stages after parsing; `lap` times each into `timings`."""
    typed = check(module)
    lap("typecheck")
    sink = DiagnosticSink()
    name = path.name if isinstance(path, SourceFile) else path
    try:
        model = build(typed, sink, name=Path(name).stem)
        sink.raise_if_errors()
        lap("effect")
        file_ids = {f.name: i for i, f in enumerate(pre.files)}
        translation = translate_effect(model, sink, file_ids, half_pixel_offset, all_variants)
        sink.raise_if_errors()
        lap("glsl")
    finally:
        found.extend((*typed.warnings, *sink.warnings))
    warnings = (*pre.warnings, *typed.warnings, *sink.warnings)
    return CompiledEffect(pre, typed, model, translation, warnings, timings)
