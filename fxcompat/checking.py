"""`fxcompat check FX...|DIR`: what a student runs before handing an effect in. Every effect
(a folder stands for the `.fx` files under it) goes through the front end, the semantic
checks and the translation, and the GLSL of every pass of every technique is compiled and
linked by the OpenGL driver; nothing is rendered or written.

Every diagnostic is shown fxc-style, `file.fx(12,9): error X3004: ...`, with the source line and
a caret; the errors of the stage that failed come first, then the warnings of the stages that
ran. When no GL context can be made, that is said once and the rest is still checked (the
passes are then "not compiled"). The exit status is 0 when no file has an error (warnings are
allowed) and 1 otherwise. `--json` prints one object instead (see docs/batch.md).
Files are checked in the pool of `fxcompat.batch`, one file per task, in input order.
"""

from __future__ import annotations

import functools
import json
import sys
from collections.abc import Mapping, Sequence
from dataclasses import field
from pathlib import Path
from typing import Any

from fxcompat.batch import TIMEOUT, default_jobs, find_files, run_tasks
from fxcompat.compiler import CompiledEffect, compile_effect
from fxcompat.diagnostics import (
    Code,
    Diagnostic,
    DiagnosticSink,
    FxError,
    Severity,
    WarningPolicy,
    escaped,
)
from fxcompat.effect import is_fixed_function
from fxcompat.includes import IncludeRoot, find_include_root
from fxcompat.records import record

COMPILED, REJECTED, NOT_COMPILED = "compiled", "rejected", "not compiled"
FIXED_FUNCTION = "fixed function"  # a pass with neither shader: not translated


@record(frozen=True, slots=True)
class CheckTask:
    # One effect to check: its path as the user should see it, and the preprocessor options.
    # include_root: found in the checking process (workers may have another current folder),
    # or None with root_error saying why there is none (a root given that does not hold it).
    path: Path
    defines: Mapping[str, str] = field(default_factory=dict)
    include_dirs: tuple[Path, ...] = ()
    warnings: WarningPolicy = field(default_factory=WarningPolicy)  # -W: which are errors
    include_root: IncludeRoot | None = None
    root_error: tuple[Diagnostic, ...] = ()


@record(frozen=True, slots=True)
class FileCheck:
    # What checking one effect found. techniques: (name, ((pass, glsl status), ...)) for an
    # effect that got as far as its effect model (empty otherwise); diagnostics: errors first,
    # as `Diagnostic.record()` gives them, and `rendered` the same with source line and caret;
    # gl: the driver's name, or why there was no GL context (gl_error).
    file: str
    ok: bool
    techniques: tuple[tuple[str, tuple[tuple[str, str], ...]], ...] = ()
    diagnostics: tuple[dict[str, Any], ...] = ()
    rendered: tuple[str, ...] = ()
    gl: str | None = None
    gl_error: str | None = None

    def count(self, severity: Severity) -> int:
        return sum(d["severity"] == severity.value for d in self.diagnostics)


_GL: tuple[Any, str | None, str | None] | None = None  # (context, renderer, why none)


def gl_context() -> tuple[Any, str | None, str | None]:
    """This process's GL context, the driver's name, and why there is none (tried once)."""
    global _GL
    if _GL is None:
        from fxcompat.runtime import renderer_name, shared_context

        try:
            ctx = shared_context()
            _GL = (ctx, renderer_name(ctx), None)
        except FxError as exc:
            _GL = (None, None, exc.diagnostics[0].message)
    return _GL


def check_file(task: CheckTask) -> FileCheck:
    """Check one effect: every stage, then each pass's GLSL in the driver."""
    if task.root_error:
        return _result(task, task.root_error)
    warnings: list[Diagnostic] = []
    try:
        compiled = compile_effect(
            task.path,
            defines=task.defines,
            include_dirs=task.include_dirs,
            include_root=task.include_root,
            warnings=warnings,
            all_variants=True,
        )
    except FxError as exc:
        return _result(task, (*exc.diagnostics, *warnings))
    except Exception as exc:  # a bug in fxcompat: this file is reported, the rest go on
        message = f"internal error in fxcompat ({type(exc).__name__}: {exc}); please report it"
        return _result(task, [Diagnostic(Severity.ERROR, Code.INTERNAL, message)])
    from fxcompat.runtime.states import resolve_pass_states

    ctx, renderer, why = gl_context()
    model = compiled.model
    sink = DiagnosticSink()
    states = DiagnosticSink()  # what the runtime says of the passes' render states
    techniques = []
    for technique in model.techniques:
        passes = []
        for p in technique.passes:
            if is_fixed_function(p):  # warned about when translated; nothing to link
                passes.append((p.name, FIXED_FUNCTION))
                continue
            resolve_pass_states(p, states, model.state_objects)
            # A pass whose shaders parameters pick has a program per variant: each is linked.
            for glsl in compiled.translation.variants_of(technique.name, p.name):
                status = NOT_COMPILED if ctx is None else _link(ctx, compiled, glsl, p.span, sink)
                label = f"{p.name} [{glsl.variant.label}]" if glsl.variant else p.name
                passes.append((label, status))
        techniques.append((technique.name, tuple(passes)))
    found = [*sink.items, *compiled.warnings, *states.items]
    return _result(task, found, tuple(techniques), renderer, why)


def _link(ctx: Any, compiled: CompiledEffect, glsl: Any, span: Any, sink: DiagnosticSink) -> str:
    """Compile and link one pass's GLSL in the driver; its errors go to `sink`."""
    from fxcompat.runtime.context import driver_error

    try:
        program = ctx.program(vertex_shader=glsl.vertex, fragment_shader=glsl.fragment)
    except Exception as exc:  # moderngl reports the driver's compile and link logs so
        files = compiled.preprocessed.files
        for d in driver_error(files, str(exc), span).diagnostics:
            sink.add(d)
        return REJECTED
    program.release()
    return COMPILED


def _result(
    task: CheckTask,
    diagnostics: Sequence[Diagnostic],
    techniques: tuple[tuple[str, tuple[tuple[str, str], ...]], ...] = (),
    gl: str | None = None,
    gl_error: str | None = None,
) -> FileCheck:
    unique = task.warnings.apply(dict.fromkeys(diagnostics))
    ordered = [d for d in unique if d.severity is Severity.ERROR]
    ordered += [d for d in unique if d.severity is not Severity.ERROR]
    return FileCheck(
        file=str(task.path),
        ok=not any(d.severity is Severity.ERROR for d in ordered),
        techniques=techniques,
        diagnostics=tuple(d.record() for d in ordered),
        rendered=tuple(d.render() for d in ordered),
        gl=gl,
        gl_error=gl_error,
    )


def _crashed(task: CheckTask) -> FileCheck:
    message = "the worker process died while checking this file (a crash in the OpenGL driver?)"
    return _result(task, [Diagnostic(Severity.ERROR, Code.DRIVER, message)])


def _timed_out(task: CheckTask, seconds: float) -> FileCheck:
    message = (
        f"timed out: the file was still being checked after {seconds:g} s (--timeout), so "
        "its worker was stopped; the other files were checked"
    )
    return _result(task, [Diagnostic(Severity.ERROR, Code.OPTION, message)])


def effect_paths(paths: Sequence[Path]) -> list[Path]:
    """The effects `check` is given: each file as it is, each folder's `.fx` files."""
    return [effect for effect, _ in _effects_and_folders(paths)]


def _effects_and_folders(paths: Sequence[Path]) -> list[tuple[Path, Path | None]]:
    """Each effect of `effect_paths` with the folder it was found in (None: given itself)."""
    found: list[tuple[Path, Path | None]] = []
    for path in paths:
        if path.is_dir():
            files = find_files(path, ".fx")
            if not files:
                raise FxError.at(Code.OPTION, f"there is no .fx file under {str(path)!r}")
            found += [(path / file, path) for file in files]
        else:
            found.append((path, None))
    return found


def _root(
    effect: Path, given: Path | None, folder: Path | None
) -> tuple[IncludeRoot | None, tuple[Diagnostic, ...]]:
    """The effect's include root, or the error that says why it has none."""
    try:
        return find_include_root(effect, given, folder), ()
    except FxError as exc:
        return None, exc.diagnostics


def check_paths(
    paths: Sequence[Path],
    defines: Mapping[str, str] | None = None,
    include_dirs: Sequence[Path] = (),
    jobs: int | None = None,
    warnings: WarningPolicy | None = None,
    include_root: Path | None = None,
    timeout: float | None = TIMEOUT,
) -> list[FileCheck]:
    """Check every effect of `paths` (files, or folders of `.fx` files), in order; `warnings`
    says which warnings are dropped or count as errors (`-W`); a file still being checked
    after `timeout` seconds (None: no limit) fails, the others go on. Each effect's includes are
    confined to `include_root`, else to the folder it was found in, else to the current folder
    when it is under it, else to its own folder (`fxcompat.includes.find_include_root`)."""
    policy = warnings or WarningPolicy()
    options = (dict(defines or {}), tuple(include_dirs), policy)
    tasks = [
        CheckTask(effect, *options, *_root(effect, include_root, folder))
        for effect, folder in _effects_and_folders(paths)
    ]
    return run_tasks(
        check_file,
        tasks,
        jobs or default_jobs("check", len(tasks)),
        _crashed,
        timeout=timeout,
        timed_out=functools.partial(_timed_out, seconds=timeout or 0.0),
    )


# ---- what the command prints ------------------------------------------------------------------


def report_json(checks: Sequence[FileCheck]) -> dict[str, Any]:
    """The `--json` object: fxcompat's version, the GL driver (or why none), every file with
    its techniques, passes and diagnostics, and the totals."""
    from fxcompat import __version__

    renderer = next((c.gl for c in checks if c.gl), None)
    why = next((c.gl_error for c in checks if c.gl_error), None)
    return {
        "fxcompat": __version__,
        "gl": {"available": why is None, "renderer": renderer, "error": why},
        "files": [
            {
                "file": c.file,
                "result": "ok" if c.ok else "error",
                "techniques": [
                    {"name": name, "passes": [{"name": p, "glsl": s} for p, s in passes]}
                    for name, passes in c.techniques
                ],
                "diagnostics": list(c.diagnostics),
            }
            for c in checks
        ],
        "totals": _totals(checks),
    }


def _totals(checks: Sequence[FileCheck]) -> dict[str, int]:
    return {
        "files": len(checks),
        "clean": sum(c.ok for c in checks),
        "failed": sum(not c.ok for c in checks),
        "errors": sum(c.count(Severity.ERROR) for c in checks),
        "warnings": sum(c.count(Severity.WARNING) for c in checks),
    }


def report_text(check: FileCheck, with_warnings: bool = True) -> str:
    """One file: a line saying how it went, then each diagnostic with its caret (the errors
    only, without `with_warnings`)."""
    errors, warnings = check.count(Severity.ERROR), check.count(Severity.WARNING)
    file = escaped(check.file)  # a submission's name may hold an escape sequence
    if check.ok:
        passes = [s for _, ps in check.techniques for _, s in ps]
        # A pass with shader variants is listed once per variant, as `P0 [VSArray[1], ...]`.
        names = {(t, name.split(" [")[0]) for t, ps in check.techniques for name, _ in ps}
        head = f"{file}: ok, {_plural(len(check.techniques), 'technique')}, "
        head += _plural(len(names), "pass")
        if len(names) != len(passes):
            head += f" in {_plural(len(passes), 'variant')}"
        if passes and all(s == COMPILED for s in passes):
            head += " (GLSL compiled and linked)"
        if warnings:
            head += f"; {_plural(warnings, 'warning')}"
    else:
        head = f"{file}: {_plural(errors, 'error')}"
        head += f", {_plural(warnings, 'warning')}" if warnings else ""
    shown = [
        text
        for text, record in zip(check.rendered, check.diagnostics, strict=True)
        if with_warnings or record["severity"] == Severity.ERROR.value
    ]
    return "\n".join([head, *shown]) + "\n"


def _plural(count: int, noun: str) -> str:
    suffix = "" if count == 1 else ("es" if noun.endswith("s") else "s")
    return f"{count} {noun}{suffix}"


def run_check(
    paths: Sequence[Path],
    defines: Mapping[str, str],
    include_dirs: Sequence[Path],
    jobs: int | None,
    as_json: bool,
    warnings: WarningPolicy | None = None,
    quiet: bool = False,
    include_root: Path | None = None,
    timeout: float | None = TIMEOUT,
) -> int:
    """The `check` command: the report on stdout, the GL note on stderr; 0 if clean, else 1.
    With `quiet` only the files with errors are reported, and no totals."""
    checks = check_paths(paths, defines, include_dirs, jobs, warnings, include_root, timeout)
    why = next((c.gl_error for c in checks if c.gl_error), None)
    if why is not None and not quiet:
        print(
            f"note: no OpenGL context ({why}); the GLSL was not compiled by a driver, "
            "everything else was checked",
            file=sys.stderr,
        )
    if as_json:
        print(json.dumps(report_json(checks), indent=2))
    else:
        for check in checks:
            if not (quiet and check.ok):
                print(report_text(check, with_warnings=not quiet), end="")
        if quiet:
            return 0 if all(c.ok for c in checks) else 1
        count = _totals(checks)
        print(
            f"checked {_plural(count['files'], 'file')}: {count['clean']} clean, "
            f"{count['failed']} with errors; {_plural(count['errors'], 'error')} and "
            f"{_plural(count['warnings'], 'warning')} in all"
        )
    return 0 if all(c.ok for c in checks) else 1
