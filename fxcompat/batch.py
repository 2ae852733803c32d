"""Batch work over a folder: `fxcompat translate DIR -o OUT` and `fxcompat render SCENES_DIR
-o OUT`, and the process pool `fxcompat check` shares.

Every `.fx` file (translate) or `.toml` scene (render) under the folder is one task; hidden
files and folders and the output folder are skipped. This process prepares each task (finds
its includes, hashes its inputs, reads its cache entry: `prepare`) and hands what is not
cached to `--jobs` worker processes (`run_tasks`, `fxcompat.pool`; with one job it works
itself), each resolving includes from the file's own folder and the `-I` directories, inside
the include root (the folder given, unless `--include-root` or a scene's `include_root` names
another; see `fxcompat.includes`). Workers come from a fork server started before any GL
context exists, so each worker makes its own context on its first scene; none is ever shared
across a fork. A worker writes its task's outputs, each whole or not at all and only through
real folders under `OUT` (never a symbolic link): a translation as the folder `OUT/<path>/`
(the files of `fxcompat translate FX -o`), a render as `OUT/<path>.png` (or `.npy`). A file
that fails gets no output (what its last recorded run wrote is removed) and its summary row
names the first error; it never stops the batch, and neither does a worker that dies or runs
past the time limit (`--timeout`, `Options.timeout`).

One batch works in an `OUT` at a time (`fxcompat.cache.lock`; a second is refused). Results
are cached in `OUT/.fxcompat-cache` (see `fxcompat.cache`): a rerun redoes only what changed
or is missing, and `force` ignores the cache. Progress is a bar on a terminal and one
line per file otherwise; the summary table (file, techniques, passes, result, first error,
time) is printed and written as `OUT/summary.json` and `OUT/summary.md`.
"""

from __future__ import annotations

import json
import os
import signal
import sys
import time
from collections.abc import Callable, Iterable, Iterator, Mapping, Sequence
from dataclasses import asdict, field, replace
from pathlib import Path
from typing import IO, Any, TypeVar

from fxcompat import pool
from fxcompat.cache import (
    Inputs,
    OutputCache,
    cache_key,
    effect_inputs,
    lock,
    output_parts,
    output_path,
    scene_inputs,
)
from fxcompat.compiler import CompiledEffect, compile_effect
from fxcompat.diagnostics import Code, Diagnostic, FxError, Severity, WarningPolicy
from fxcompat.files import (
    file_kind,
    guarding_inputs,
    remove_temporaries,
    write_bytes_atomically,
    write_text_atomically,
    write_tree_atomically,
)
from fxcompat.includes import IncludeRoot, find_include_root, inside
from fxcompat.outputs import image_bytes, output_format, translation_files
from fxcompat.records import record

T = TypeVar("T")
R = TypeVar("R")

ERROR_WIDTH = 72  # first-error column of the printed table; the files keep the whole line
TIMEOUT = 300.0  # seconds a file may take by default: generous, for a slow render on a busy machine

# ---- tasks and their results ------------------------------------------------------------------


@record(frozen=True, slots=True)
class Options:
    # What every task of a batch shares: preprocessor defines, include directories and the
    # include root (-D, -I, --include-root; scenes bring their own; no root: the folder given),
    # the D3D9 half-pixel offset, whether to ignore the cache, the seconds a file may take
    # (--timeout; None: no limit), and the zlib level of every PNG a render writes
    # (--png-compression; None: each scene's own [output] png_compression).
    defines: Mapping[str, str] = field(default_factory=dict)
    include_dirs: tuple[Path, ...] = ()
    include_root: Path | None = None
    allow_outside: tuple[Path, ...] = ()  # folders outside its root a scene may read
    half_pixel_offset: bool = False
    force: bool = False
    warnings: WarningPolicy = field(default_factory=WarningPolicy)  # -W: which fail a file
    timeout: float | None = TIMEOUT
    png_compression: int | None = None

    def key_options(self, command: str) -> dict[str, Any]:
        """The options that change a task's output, as the cache key holds them."""
        common = {
            "half_pixel_offset": self.half_pixel_offset,
            "warnings": [self.warnings.default, [list(c) for c in self.warnings.codes]],
        }
        if command == "render":  # a scene gives its own defines and include directories
            allowed = {"allow_outside": [str(d) for d in self.allow_outside]}
            level = {"png_compression": self.png_compression}
            return {
                **common,
                **(allowed if self.allow_outside else {}),
                **(level if self.png_compression is not None else {}),
            }
        return {
            "defines": sorted(self.defines.items()),
            "include_dirs": [str(d) for d in self.include_dirs],
            **common,
        }


@record(frozen=True, slots=True)
class Task:
    # One file of a batch: `command` ("translate" or "render") on root / file (a POSIX path
    # under root), writing under `out`. `prepare` fills in the cache key, the output (for a
    # translation the folder OUT/<file>, for a render the image OUT/<file stem>.png|.npy)
    # and the include root of the file's effect.
    command: str
    root: Path
    file: str
    out: Path
    options: Options
    key: str = ""
    output: str = ""
    include_root: IncludeRoot | None = None


@record(frozen=True, slots=True)
class FileResult:
    # One summary row. ok: the file translated or rendered (now or in the cached run);
    # first_error: the first error's line (file(line,col): error CODE: message); outputs:
    # what it wrote, under the output folder; diagnostics: errors then warnings, as
    # `Diagnostic.record()` gives them; seconds: this run's time for the file.
    file: str
    ok: bool
    cached: bool = False
    techniques: int = 0
    passes: int = 0
    first_error: str | None = None
    seconds: float = 0.0
    outputs: tuple[str, ...] = ()
    diagnostics: tuple[dict[str, Any], ...] = ()

    @property
    def result(self) -> str:
        """'ok', 'cached' (ok in the cached run) or 'error' (now or cached)."""
        if not self.ok:
            return "error"
        return "cached" if self.cached else "ok"

    def row(self) -> dict[str, Any]:
        """The row as summary.json holds it."""
        data = asdict(self)
        data["result"] = self.result
        data["seconds"] = round(self.seconds, 4)
        data["outputs"] = list(self.outputs)
        data["diagnostics"] = list(self.diagnostics)
        return data


def prepare(task: Task) -> Task | FileResult:
    """In the batch process: the task with its cache key, or its row if there is nothing to
    do (cached, or a scene file that cannot be read). Cheap: it preprocesses, hashes inputs
    and reads one cache entry, so a folder that has not changed never starts a pool."""
    return _timed(_PREPARE[task.command], task)


def run_task(task: Task) -> FileResult:
    """In a worker: translate or render a prepared task, write its outputs and cache entry;
    no output replaces a file the task read (`guarding_inputs`)."""
    with guarding_inputs():
        return _timed(_RUN[task.command], task)


def _timed(step: Callable[[Task], T], task: Task) -> T | FileResult:
    """`step(task)`, timed if it gives a row; the file's own errors and fxcompat's bugs
    become a failed row (this file fails, the batch goes on), never an exception."""
    start = time.perf_counter()
    try:
        done: T | FileResult = step(task)
    except FxError as exc:
        done = _failed(task.file, exc.diagnostics)
    except OSError as exc:  # a file that vanished while the batch ran, a full disk, ...
        where = f" {exc.filename!r}" if exc.filename else ""
        message = f"cannot read or write{where}: {exc.strerror or exc}"
        done = FileResult(task.file, ok=False, first_error=message)
    except Exception as exc:
        message = f"internal error in fxcompat ({type(exc).__name__}: {exc}); please report it"
        done = FileResult(task.file, ok=False, first_error=f"error {Code.INTERNAL}: {message}")
    if isinstance(done, FileResult):
        return replace(done, seconds=time.perf_counter() - start)
    return done


def _prepare_translate(task: Task) -> Task | FileResult:
    options, path = task.options, task.root / task.file
    root = _include_root(task, path, options.include_root)
    inputs = effect_inputs(path, options.defines, options.include_dirs, root)
    return _cached(replace(task, key=_key(task, root, inputs), output=task.file, include_root=root))


def _include_root(task: Task, effect: Path, given: Path | None) -> IncludeRoot:
    """The include root of a task's effect: `given`, else the batch's folder (or the default
    when the effect lies outside it). A file whose root is wrong keeps no old output."""
    try:
        return find_include_root(effect, given, task.root)
    except FxError:  # not cached: nothing was read to key it on
        _remove_outputs(task)
        raise


def _key(task: Task, root: IncludeRoot, inputs: Inputs) -> str:
    """The cache key: the options, the include root (an error's message names it) and inputs."""
    where = [root.real, root.shown, root.why]
    options = {**task.options.key_options(task.command), "include_root": where}
    return cache_key(task.command, options, inputs)


def _prepare_render(task: Task) -> Task | FileResult:
    from fxcompat.scene_file import load_scene

    path = task.root / task.file
    try:
        scene = load_scene(path, folder=task.root, allow_outside=task.options.allow_outside)
    except FxError:  # not cached (there is nothing to key it on); it takes no time
        _remove_outputs(task)
        raise
    output = Path(task.file).with_suffix(f".{output_format(scene.format, path)}").as_posix()
    root = _include_root(task, scene.effect, scene.include_root)
    key = _key(task, root, scene_inputs(path, scene, root))
    return _cached(replace(task, key=key, output=output, include_root=root))


def _cached(task: Task) -> Task | FileResult:
    if task.options.force:
        return task
    row = OutputCache(task.out).lookup(task.file, task.key, lambda name: _owns(task, name))
    return task if row is None else _from_cache(row)


def _translate(task: Task) -> FileResult:
    path, options = task.root / task.file, task.options
    warnings: list[Diagnostic] = []
    try:
        compiled = compile_effect(
            path,
            defines=options.defines,
            include_dirs=options.include_dirs,
            include_root=task.include_root or _include_root(task, path, options.include_root),
            half_pixel_offset=options.half_pixel_offset,
            warnings=warnings,
            all_variants=True,
        )
    except FxError as exc:
        _remove_outputs(task)
        return _store(task, _failed(task.file, (*exc.diagnostics, *warnings)))
    kept = options.warnings.apply(compiled.warnings)
    if _has_errors(kept):  # -W error: a warning fails the file, which then writes nothing
        _remove_outputs(task)
        return _store(task, _failed(task.file, kept))
    files = {name: text.encode("utf-8") for name, text in translation_files(compiled).items()}
    write_tree_atomically(output_path(task.out, task.output, make_folders=True), files)
    outputs = tuple(f"{task.output}/{name}" for name in files)
    _remove_outputs(task, keep=outputs)
    return _store(task, _succeeded(task.file, compiled, kept, outputs))


def _render(task: Task) -> FileResult:
    from fxcompat.scene import compile_scene, draw_compiled
    from fxcompat.scene_file import load_scene

    scene = load_scene(
        task.root / task.file, folder=task.root, allow_outside=task.options.allow_outside
    )
    npy = task.output.endswith(".npy")
    try:
        root = task.include_root or _include_root(task, scene.effect, scene.include_root)
        compiled = compile_scene(scene, task.options.half_pixel_offset, root)
        drawn = draw_compiled(scene, compiled, _worker_context(), float32=npy)
    except FxError as exc:
        _remove_outputs(task)
        return _store(task, _failed(task.file, exc.diagnostics))
    image = drawn.image
    reported = [*compiled.warnings, *drawn.warnings(compiled)]  # each once, as render prints
    warnings = task.options.warnings.apply(_unique(reported))
    if _has_errors(warnings):  # -W error
        _remove_outputs(task)
        return _store(task, _failed(task.file, warnings))
    target = output_path(task.out, task.output, make_folders=True)
    level = task.options.png_compression
    png_compression = scene.png_compression if level is None else level
    write_bytes_atomically(target, image_bytes(image, "npy" if npy else "png", png_compression))
    _remove_outputs(task, keep=(task.output,))  # an image of the format the scene had before
    return _store(task, _succeeded(task.file, compiled, warnings, (task.output,)))


def _has_errors(diagnostics: Sequence[Diagnostic]) -> bool:
    return any(d.severity is Severity.ERROR for d in diagnostics)


_PREPARE: dict[str, Callable[[Task], Task | FileResult]] = {
    "translate": _prepare_translate,
    "render": _prepare_render,
}
_RUN: dict[str, Callable[[Task], FileResult]] = {"translate": _translate, "render": _render}


def _store(task: Task, result: FileResult) -> FileResult:
    """Record the result in the cache, after its outputs are whole."""
    OutputCache(task.out).store(task.file, task.key, result.row(), result.outputs)
    return result


def _remove_outputs(task: Task, keep: Sequence[str] = ()) -> None:
    """Remove what this file's last recorded run wrote, but for `keep` (what this run wrote):
    a file that fails leaves no output, not an old one. Only what a valid cache entry records
    as this file's own output goes (`_owns`), and only as `OutputCache.remove` removes (a
    regular file, or recorded files in a real folder, reached through real folders)."""
    kept = {_top(task, name) for name in keep}
    recorded = [n for n in OutputCache(task.out).previous_outputs(task.file) if _owns(task, n)]
    for top in {_top(task, name) for name in recorded}:
        if top not in kept:
            inside = {name.rsplit("/", 1)[1] for name in recorded if name.startswith(f"{top}/")}
            OutputCache(task.out).remove(top, inside)


def _top(task: Task, name: str) -> str:
    """The output an output file belongs to: a translation's folder, or the image itself."""
    depth = len(Path(task.file).parts)
    return "/".join(name.split("/")[:depth]) if task.command == "translate" else name


def _owns(task: Task, name: str) -> bool:
    """Whether `name` is one of the outputs this task's file gets: for a translation a file
    directly in `OUT/<file>/`, for a render `OUT/<file stem>.png` or `.npy`."""
    parts = output_parts(name)
    if parts is None:
        return False
    if task.command == "translate":
        return "/".join(parts[:-1]) == task.file
    stem = Path(task.file).with_suffix("").as_posix()
    return name in (f"{stem}.png", f"{stem}.npy")


def _without_output(task: Task, message: str) -> FileResult:
    """The row of a file whose worker was stopped or died: what it had written is removed
    (its recorded outputs, and its output if the worker had put one in place already), and
    nothing is cached (the next run does it again)."""
    _remove_outputs(task)
    if task.output:
        OutputCache(task.out).remove(_top(task, task.output), None)
    return FileResult(task.file, ok=False, first_error=message)


def _succeeded(
    file: str, compiled: CompiledEffect, warnings: Sequence[Diagnostic], outputs: tuple[str, ...]
) -> FileResult:
    techniques = compiled.model.techniques
    return FileResult(
        file,
        ok=True,
        techniques=len(techniques),
        passes=sum(len(t.passes) for t in techniques),
        outputs=outputs,
        diagnostics=tuple(d.record() for d in warnings if d.severity is Severity.WARNING),
    )


def _failed(file: str, diagnostics: Sequence[Diagnostic]) -> FileResult:
    errors = [d for d in diagnostics if d.severity is Severity.ERROR]
    first = (errors or list(diagnostics))[0].render(snippet=False) if diagnostics else None
    ordered = [*errors, *(d for d in diagnostics if d.severity is not Severity.ERROR)]
    return FileResult(
        file, ok=False, first_error=first, diagnostics=tuple(d.record() for d in ordered)
    )


def _from_cache(row: Mapping[str, Any]) -> FileResult:
    return FileResult(
        file=row["file"],
        ok=bool(row["ok"]),
        cached=True,
        techniques=int(row["techniques"]),
        passes=int(row["passes"]),
        first_error=row["first_error"],
        outputs=tuple(row["outputs"]),
        diagnostics=tuple(row["diagnostics"]),
    )


def _unique(diagnostics: Sequence[Diagnostic]) -> list[Diagnostic]:
    return list(dict.fromkeys(diagnostics))


# ---- the process pool -------------------------------------------------------------------------

_IN_WORKER = False


def _start_worker() -> None:
    """Pool worker set-up: Ctrl-C goes to the batch process, which stops handing out files
    while the workers finish the one each has (whole); the GL context is made here, later."""
    global _IN_WORKER
    _IN_WORKER = True
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def _worker_context() -> Any:
    """The context a scene draws on: the worker's own (made on its first scene), with GL
    objects freed as the scene's effect goes; in this process, the shared one as it is."""
    from fxcompat.runtime import shared_context

    ctx = shared_context()
    if _IN_WORKER:
        ctx.gc_mode = "auto"
    return ctx


# The fewest files for which a pool of workers beats working in this process, by command:
# the pool's fixed cost (a fork server that imports the stages and readies the parser before
# the first worker forks, ~0.3 s of one core) against a file's time (translating or checking
# a corpus effect ~10-20 ms; rendering a scene ~0.2 s). Measured by `bench/batch.py`, whose
# table shows the default never slower than one job.
POOL_PAYS_FROM = {"translate": 64, "check": 64, "render": 4}


def usable_cores() -> int:
    """The number of cores this process may run on."""
    if hasattr(os, "sched_getaffinity"):
        return max(1, len(os.sched_getaffinity(0)))
    return max(1, os.cpu_count() or 1)


def default_jobs(command: str, files: int) -> int:
    """`--jobs` when none is given: one (this process) until the batch has files enough to pay
    for the pool's start (`POOL_PAYS_FROM`), then one worker per usable core."""
    if files < POOL_PAYS_FROM[command]:
        return 1
    return usable_cores()


def run_tasks(
    function: Callable[[T], R],
    tasks: Iterable[T],
    jobs: int,
    crashed: Callable[[T], R],
    on_result: Callable[[int, R], None] | None = None,
    *,
    timeout: float | None = None,
    timed_out: Callable[[T], R] | None = None,
    preload: Sequence[str] = (),
) -> list[R]:
    """`fxcompat.pool.run_tasks` on workers set up for batch work (`_start_worker`): Ctrl-C
    goes to this process alone, and a scene's GL context is the worker's own. The workers'
    fork server imports `preload` besides the front end.

    Raises:
        FxError: if no worker process can be started at all.
    """
    return pool.run_tasks(
        function,
        tasks,
        jobs,
        crashed,
        on_result,
        initializer=_start_worker,
        timeout=timeout,
        timed_out=timed_out,
        preload=preload,
    )


def _crashed(task: Task) -> FileResult:
    return _without_output(
        task,
        "the worker process died while working on this file (a crash in the OpenGL driver, "
        "or it was killed); the rest of the batch went on",
    )


def _timed_out(task: Task) -> FileResult:
    return _without_output(
        task,
        f"error {Code.OPTION}: timed out: the file was still being worked on after "
        f"{task.options.timeout:g} s (--timeout), so its worker was stopped; the rest of the "
        "batch went on",
    )


# ---- discovery --------------------------------------------------------------------------------


def find_files(root: Path, suffix: str, skip: Path | None = None) -> list[str]:
    """The files under `root` whose name ends in `suffix` (any case), as sorted POSIX paths
    relative to it; hidden files and folders and the folder `skip` (the output) are left out.

    Only regular files are taken (a FIFO named `x.fx` would hang its reader), and a symbolic
    link only when it leads to one inside `root`; linked folders are not walked into. What is
    left out for those reasons is said once, in a note on stderr."""
    skipped = skip.resolve() if skip is not None else None
    real_root = os.path.realpath(root)
    found: list[str] = []
    left_out: list[str] = []
    for parent, folders, names in os.walk(root):
        here = Path(parent)
        for f in [f for f in folders if not f.startswith(".") and (here / f).is_symlink()]:
            if not inside(os.path.realpath(here / f), real_root):
                left_out.append(f"{(here / f).relative_to(root).as_posix()!r} (a link out of it)")
        folders[:] = [
            f for f in folders if not f.startswith(".") and (here / f).resolve() != skipped
        ]
        for name in names:
            if name.lower().endswith(suffix) and not name.startswith("."):
                relative = (here / name).relative_to(root).as_posix()
                why = _not_walked(here / name, real_root)
                if why is None:
                    found.append(relative)
                else:
                    left_out.append(f"{relative!r} ({why})")
    if left_out:
        more = f" and {len(left_out) - 5} more" if len(left_out) > 5 else ""
        print(
            f"note: skipped under {str(root)!r}, as fxcompat reads only regular files inside "
            f"the folder: {', '.join(sorted(left_out)[:5])}{more}",
            file=sys.stderr,
        )
    return sorted(found)


def _not_walked(path: Path, real_root: str) -> str | None:
    """Why a folder walk leaves out `path`, a name it found; None when it takes it."""
    kind = file_kind(path)
    if kind is None:
        return "a link to nothing"
    if path.is_symlink() and not inside(os.path.realpath(path), real_root):
        return "a link out of it"
    return None if kind == "a regular file" else kind


# ---- a batch ----------------------------------------------------------------------------------


@record(frozen=True, slots=True)
class Batch:
    # A finished batch: its command, folders, worker count, one row per file (in file order)
    # and its wall time in seconds.
    command: str
    root: Path
    out: Path
    jobs: int
    rows: tuple[FileResult, ...]
    seconds: float

    @property
    def ok(self) -> bool:
        return all(r.ok for r in self.rows)


def batch_files(command: str, root: Path, out: Path) -> list[str]:
    """The files a batch of `command` does under `root`: `.fx` for translate, `.toml` for
    render; FxError if `root` is not a folder or holds none."""
    suffix = ".fx" if command == "translate" else ".toml"
    if not root.is_dir():
        raise FxError.at(Code.OPTION, f"{str(root)!r} is not a folder")
    files = find_files(root, suffix, skip=out)
    if not files:
        raise FxError.at(Code.OPTION, f"there is no {suffix} file under {str(root)!r}")
    return files


def run_batch(
    command: str,
    root: Path,
    out: Path,
    options: Options,
    jobs: int,
    on_result: Callable[[int, FileResult], None] | None = None,
    files: Sequence[str] | None = None,
) -> Batch:
    """Translate every `.fx` (command "translate") or render every `.toml` scene ("render")
    under `root` (or the `files` of `batch_files`) into `out`, and write `out/summary.json`
    and `out/summary.md`.

    Raises:
        FxError: if `root` is not a folder or holds no such file, `out` cannot be made or
            written to, another batch works in `out` (`fxcompat.cache.lock`), or the summary
            cannot be written.
        KeyboardInterrupt: when interrupted; what was finished stays finished and cached.
    """
    files = batch_files(command, root, out) if files is None else files
    if out.resolve() == root.resolve() or out.resolve() in root.resolve().parents:
        raise FxError.at(
            Code.OPTION,
            f"the output folder {str(out)!r} holds the input folder {str(root)!r}: the outputs "
            "would land among the inputs; give a folder of its own (inside it is fine)",
        )
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        reason = exc.strerror or type(exc).__name__
        raise FxError.at(
            Code.OPTION, f"cannot make the output folder {str(out)!r}: {reason}"
        ) from None
    _summaries_can_go(out, "nothing was done")  # said now, not after all the work
    with lock(out):  # no other batch writes here now: what is half-written was a killed one's
        return _run_locked(command, root, out, options, jobs, on_result or _ignore, files)


def _ignore(index: int, row: FileResult) -> None:
    pass


def _run_locked(
    command: str,
    root: Path,
    out: Path,
    options: Options,
    jobs: int,
    report: Callable[[int, FileResult], None],
    files: Sequence[str],
) -> Batch:
    remove_temporaries(out)  # what a killed run was writing
    start = time.perf_counter()
    rows: dict[int, FileResult] = {}
    todo: list[int] = []  # the index in `files` of each task handed to the pool

    def prepared() -> Iterator[Task]:
        for index, file in enumerate(files):
            task = prepare(Task(command, root, file, out, options))
            if isinstance(task, FileResult):
                rows[index] = task
                report(index, task)
            else:
                todo.append(index)
                yield task

    def done(position: int, row: FileResult) -> None:
        report(todo[position], row)

    workers = min(jobs, len(files))
    results = run_tasks(
        run_task,
        prepared(),
        workers,
        _crashed,
        done,
        timeout=options.timeout,
        timed_out=_timed_out,
        preload=_preload(command),
    )
    rows.update(zip(todo, results, strict=True))
    remove_temporaries(out)  # what workers killed with a dead one were writing
    ordered = tuple(rows[i] for i in range(len(files)))
    batch = Batch(command, root, out, jobs, ordered, time.perf_counter() - start)
    write_summaries(batch)
    return batch


# What a render batch's fork server imports besides the front end (`fxcompat.preload`):
# imported only, as a GL context is never made before a fork.
PRELOAD_RENDER = ("fxcompat.scene", "fxcompat.runtime", "fxcompat.content", "fxcompat.reference")


def _preload(command: str) -> tuple[str, ...]:
    return PRELOAD_RENDER if command == "render" else ()


SUMMARIES = ("summary.json", "summary.md")


def write_summaries(batch: Batch) -> None:
    """Write `OUT/summary.json` and `OUT/summary.md`, both or neither (each whole).

    Raises:
        FxError: (E0300) if either cannot be written (a read-only or full folder, a folder of
            that name), saying that the files' outputs are written and cached all the same.
    """
    texts = [json.dumps(summary_json(batch), indent=2) + "\n", summary_markdown(batch)]
    written: list[Path] = []
    _summaries_can_go(batch.out, _DONE)
    try:
        for name, text in zip(SUMMARIES, texts, strict=True):
            write_text_atomically(batch.out / name, text)
            written.append(batch.out / name)
    except OSError as exc:
        for path in written:  # the pair is whole or not there
            path.unlink(missing_ok=True)
        raise FxError.at(
            Code.OPTION, _unwritten(batch.out / SUMMARIES[len(written)], exc.strerror or str(exc))
        ) from None


_DONE = "the files' outputs that were written are whole and cached; the summary is not written"


def _summaries_can_go(out: Path, then: str) -> None:
    """FxError unless each summary's place is free or a regular file (a folder or a link
    there is not a summary to replace); `then` says what that leaves."""
    for name in SUMMARIES:
        path = out / name
        if path.is_symlink() or (path.exists() and not path.is_file()):
            raise FxError.at(Code.OPTION, _unwritten(path, "it is not a regular file", then))


def _unwritten(path: Path, reason: str, then: str = _DONE) -> str:
    return f"cannot write the batch summary {str(path)!r}: {reason}; {then}"


def totals(batch: Batch) -> dict[str, int]:
    rows = batch.rows
    return {
        "files": len(rows),
        "ok": sum(r.ok for r in rows),
        "failed": sum(not r.ok for r in rows),
        "cached": sum(r.cached for r in rows),
    }


def summary_json(batch: Batch) -> dict[str, Any]:
    from fxcompat import __version__

    return {
        "fxcompat": __version__,
        "command": batch.command,
        "input": str(batch.root),
        "output": str(batch.out),
        "jobs": batch.jobs,
        "seconds": round(batch.seconds, 4),
        "totals": totals(batch),
        "files": [r.row() for r in batch.rows],
    }


def _columns(row: FileResult, root: Path) -> list[str]:
    """A row of the tables, the first error's paths made relative to the input folder."""
    error = _relative(row.first_error or "", root)
    return [
        row.file,
        str(row.techniques),
        str(row.passes),
        row.result + (" (cached)" if row.cached and not row.ok else ""),
        error,
        _duration(row.seconds),
    ]


HEADER = ["file", "techniques", "passes", "result", "first error", "time"]
_RIGHT = {1, 2, 5}  # the columns of numbers


def summary_markdown(batch: Batch) -> str:
    def cell(text: str) -> str:
        return text.replace("|", "\\|")

    count = totals(batch)
    lines = [
        f"# fxcompat {batch.command}: {batch.root}",
        "",
        f"{_totals_line(batch, count)}",
        "",
        "| " + " | ".join(HEADER) + " |",
        "|" + "|".join("---:" if i in _RIGHT else "---" for i in range(len(HEADER))) + "|",
    ]
    for row in batch.rows:
        lines.append("| " + " | ".join(cell(c) for c in _columns(row, batch.root)) + " |")
    return "\n".join(lines) + "\n"


def summary_table(batch: Batch) -> str:
    """The summary as aligned text, with long first errors cut to `ERROR_WIDTH`."""
    table = [HEADER] + [_columns(r, batch.root) for r in batch.rows]
    for cells in table[1:]:
        if len(cells[4]) > ERROR_WIDTH:
            cells[4] = cells[4][: ERROR_WIDTH - 3] + "..."
    widths = [max(len(cells[i]) for cells in table) for i in range(len(HEADER))]
    lines = [
        "  ".join(
            c.rjust(widths[i]) if i in _RIGHT else c.ljust(widths[i]) for i, c in enumerate(cells)
        ).rstrip()
        for cells in table
    ]
    return "\n".join(lines) + "\n\n" + _totals_line(batch, totals(batch)) + "\n"


def _totals_line(batch: Batch, count: Mapping[str, int]) -> str:
    verb = "translated" if batch.command == "translate" else "rendered"
    jobs = f"{batch.jobs} {'job' if batch.jobs == 1 else 'jobs'}"
    return (
        f"{count['files']} files: {count['ok']} {verb}, {count['failed']} failed; "
        f"{count['cached']} from the cache; {batch.seconds:.2f} s with {jobs}"
    )


def _relative(text: str, root: Path) -> str:
    """`text` with the paths under `root` made relative to it, for the tables."""
    return text.replace(f"{root}{os.sep}", "")


def _duration(seconds: float) -> str:
    return f"{seconds * 1000:.0f} ms" if seconds < 10 else f"{seconds:.1f} s"


# ---- progress ---------------------------------------------------------------------------------


class Progress:
    """Progress on `stream`: a tqdm bar when it is a terminal (failures printed above it),
    else one line per finished file, `[ 3/40] ok     lab3/water.fx  12 ms`."""

    def __init__(
        self,
        total: int,
        root: Path,
        stream: IO[str] | None = None,
        label: str = "",
        quiet: bool = False,
    ) -> None:
        self.total, self.done, self.root = total, 0, root
        self.stream = stream or sys.stdout
        self.quiet = quiet  # only the files that failed, and no bar
        self.bar: Any = None
        if self.stream.isatty() and not quiet:
            from tqdm import tqdm

            self.bar = tqdm(total=total, file=self.stream, unit="file", desc=label, leave=False)

    def __call__(self, index: int, row: FileResult) -> None:
        self.done += 1
        width, error = len(str(self.total)), row.first_error or ""
        line = f"[{self.done:>{width}}/{self.total}] {row.result:<6} {row.file}"
        line += f"  {_duration(row.seconds)}" if row.ok else f": {_relative(error, self.root)}"
        if self.bar is None:
            if row.ok and self.quiet:
                return
            print(line, file=self.stream, flush=True)
            return
        if not row.ok:
            self.bar.write(line, file=self.stream)
        self.bar.update(1)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


def run_folder(
    command: str, root: Path, out: Path, options: Options, jobs: int | None, quiet: bool = False
) -> int:
    """What the CLI runs for a folder: the batch with progress, then the summary table (with
    `quiet`, only the lines of files that failed); exit status 0 if every file succeeded, 1 if
    any failed, 130 when interrupted."""
    files = batch_files(command, root, out)
    progress = Progress(len(files), root, label=command, quiet=quiet)
    try:
        batch = run_batch(
            command, root, out, options, jobs or default_jobs(command, len(files)), progress, files
        )
    except KeyboardInterrupt:
        progress.close()
        print(
            "interrupted: the files finished are written and cached; run the same command "
            "again to do the rest",
            file=sys.stderr,
        )
        return 130
    progress.close()
    if not quiet:
        print(summary_table(batch), end="")
        print(f"summary: {out / 'summary.md'}, {out / 'summary.json'}")
    return 0 if batch.ok else 1
