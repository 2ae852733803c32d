"""The worker processes of batch work (`translate DIR`, `render DIR`, `check`): `run_tasks`
runs a function over tasks on up to `jobs` workers, one task per worker at a time, each task
under a time limit, and gives the results in task order.

Its own small pool rather than `concurrent.futures.ProcessPoolExecutor`, because that one
cannot lose a single worker: one killed (past its time limit, or by a crash in the driver)
breaks the whole pool and fails every task in flight with it. Here each worker has its own
pipe and the batch process knows which task each one runs, so a worker that dies takes only
its own task with it (tried once more, then `crashed`), one that runs past the limit is
killed and fails its own task (`timed_out`), and either is replaced by a fresh worker for the
tasks still to do.

Workers come from a fork server where there is one (forked from a clean process that has
imported fxcompat and made no GL context), else they are spawned; never a fork of the batch
process. Workers end with the batch process, however it ends: each one watches a pipe whose
writing end only the batch process holds, and when that process dies, even by SIGKILL, the
pipe reads end-of-file and the worker exits at once. (Neither `os.getppid()` nor Linux's
PR_SET_PDEATHSIG would do: a fork-server worker's parent is the fork server, which lives as
long as its workers do.) With the workers gone, the fork server and multiprocessing's
resource tracker see their own pipes close and exit as well.

With one job (or one task) the tasks run in this process; the time limit is then an alarm
(SIGALRM, in the main thread of a POSIX process only), which stops a task at its next Python
step: a long call into the driver finishes first.
"""

from __future__ import annotations

import contextlib
import math
import os
import signal
import threading
import time
from collections.abc import Callable, Iterable, Iterator, Sequence, Sized
from typing import TYPE_CHECKING, Any, TypeVar

from fxcompat.diagnostics import Code, FxError
from fxcompat.records import record

if TYPE_CHECKING:  # multiprocessing itself is imported when a pool starts: `check FILE` never
    from multiprocessing.connection import Connection

T = TypeVar("T")
R = TypeVar("R")

# What the fork server imports before it forks a worker: the modules whose functions workers
# run, with the parser and the stages' caches made ready (`fxcompat.preload`); callers add more.
PRELOAD = ("fxcompat.preload",)
_READY = "ready"  # a worker's first message: it started and is waiting for a task
_STOP_WAIT = 5.0  # seconds a worker told to stop may take before it is killed

_LIFELINE: tuple[Connection, Connection] | None = None  # (read end, write end) of this process


def run_tasks(
    function: Callable[[T], R],
    tasks: Iterable[T],
    jobs: int,
    crashed: Callable[[T], R],
    on_result: Callable[[int, R], None] | None = None,
    *,
    initializer: Callable[[], None] | None = None,
    timeout: float | None = None,
    timed_out: Callable[[T], R] | None = None,
    preload: Sequence[str] = (),
) -> list[R]:
    """`function` of every task, in task order, on `jobs` worker processes (in this process
    for one job or one task). `on_result(index, result)` is called as each one finishes.
    `tasks` is consumed lazily: a task is taken when a worker is free for it, so the caller
    can still be preparing the next ones, and no worker starts if there is none.

    A task whose worker dies is tried once more on a fresh worker, and gets `crashed(task)`
    if that one dies too; one still running `timeout` seconds after it started gets
    `timed_out(task)` (default: `crashed`), its worker killed. Either way the
    other tasks go on, on a fresh worker where needed. On Ctrl-C (KeyboardInterrupt), or
    an exception from `function` or `on_result`, no new task starts, the running ones finish
    (within their time limit), and it is re-raised. `function` and `initializer` must be
    module-level functions and tasks and results picklable; as with any pool that does not
    fork, a script that calls this must guard its entry point with `if __name__ == "__main__":`.

    Raises:
        FxError: if a worker process dies as it starts (a broken environment).
    """
    report = on_result or (lambda index, result: None)
    expired = timed_out or crashed
    if jobs <= 1 or (isinstance(tasks, Sized) and len(tasks) <= 1):
        return _in_process(function, tasks, report, timeout, expired)
    pool = _Pool(function, jobs, initializer, timeout, (*PRELOAD, *preload))
    try:
        return pool.run(_numbered(tasks), report, crashed, expired)
    finally:
        pool.close()


def _numbered(tasks: Iterable[T]) -> Iterator[tuple[int, T]]:
    yield from enumerate(tasks)


# ---- in this process ------------------------------------------------------------------------


class _Expired(BaseException):
    # Raised by the time limit's alarm in the task running in this process: a BaseException,
    # so that no `except Exception` on the way takes it for the task's own error.
    pass


def _in_process(
    function: Callable[[T], R],
    tasks: Iterable[T],
    report: Callable[[int, R], None],
    timeout: float | None,
    timed_out: Callable[[T], R],
) -> list[R]:
    done = []
    for index, task in enumerate(tasks):
        try:
            with _alarm(timeout):
                result = function(task)
        except _Expired:
            result = timed_out(task)
        done.append(result)
        report(index, result)
    return done


@contextlib.contextmanager
def _alarm(seconds: float | None) -> Iterator[None]:
    """Raise `_Expired` in the body after `seconds`, where an alarm can be had (the main
    thread of a POSIX process); the alarm and handler that were there are put back."""
    usable = hasattr(signal, "setitimer") and threading.current_thread() is threading.main_thread()
    if seconds is None or not usable:
        yield
        return
    armed = [True]

    def expire(signum: int, frame: Any) -> None:
        if armed[0]:
            raise _Expired

    start = time.monotonic()
    previous = signal.signal(signal.SIGALRM, expire)
    earlier, _ = signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        armed[0] = False
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)
        if earlier > 0:  # someone else's alarm: it goes on as it would have
            left = earlier - (time.monotonic() - start)
            signal.setitimer(signal.ITIMER_REAL, max(left, 1e-3))


# ---- workers ----------------------------------------------------------------------------------


def _lifeline() -> Connection:
    """The read end of this process's lifeline, a pipe made once whose write end only this
    process holds (pipes are not inherited, and no worker is given it): it reads end-of-file
    exactly when this process is gone."""
    global _LIFELINE
    if _LIFELINE is None:
        import multiprocessing

        _LIFELINE = multiprocessing.Pipe(duplex=False)
    return _LIFELINE[0]


def _context(preload: Sequence[str]) -> Any:
    """A fork server where there is one (workers fork from a clean process that has imported
    `preload` and made no GL context), else spawn; never a fork of this process."""
    import multiprocessing

    if "forkserver" in multiprocessing.get_all_start_methods():
        context = multiprocessing.get_context("forkserver")
        context.set_forkserver_preload(list(preload))
        return context
    return multiprocessing.get_context("spawn")


def _worker(conn: Connection, lifeline: Connection, initializer: Callable[[], None] | None) -> None:
    """A worker's life: watch the batch process, set up, say so, then run the tasks sent
    until told to stop (None) or the batch process is gone."""
    threading.Thread(target=_exit_with_batch, args=(lifeline,), daemon=True).start()
    if initializer is not None:
        initializer()
    conn.send(_READY)
    while True:
        try:
            job = conn.recv()
        except (EOFError, OSError):
            return
        if job is None:
            return
        function, task = job
        try:
            outcome: tuple[str, Any] = ("result", function(task))
        except Exception as exc:
            outcome = ("raised", exc)
        try:
            conn.send(outcome)
        except Exception as exc:  # a result or exception that cannot be pickled
            conn.send(("raised", RuntimeError(f"{type(exc).__name__}: {exc}")))


def _exit_with_batch(lifeline: Connection) -> None:
    """Wait for the lifeline's end-of-file (nothing is ever written to it), then exit at
    once: the batch process is gone and nobody waits for this worker's results."""
    with contextlib.suppress(EOFError, OSError):
        lifeline.recv_bytes()
    os._exit(1)


@record(eq=False)  # workers are told apart by identity
class _Worker:
    # One worker process, the batch side of its pipe, and the task it runs (its index, the
    # task and when its time is up), if any.
    process: Any
    conn: Connection
    ready: bool = False
    index: int | None = None
    task: Any = None
    deadline: float = math.inf


class _Pool:
    """The workers of one `run_tasks`: started as tasks need them, up to `jobs`."""

    def __init__(
        self,
        function: Callable[[Any], Any],
        jobs: int,
        initializer: Callable[[], None] | None,
        timeout: float | None,
        preload: Sequence[str],
    ) -> None:
        self.function, self.jobs, self.initializer = function, jobs, initializer
        self.timeout = math.inf if timeout is None else timeout
        self.context = _context(preload)
        self.workers: list[_Worker] = []
        self.again: list[tuple[int, Any]] = []  # tasks whose worker died, to try once more
        self.retried: set[int] = set()  # the indices of those
        self.failed_starts = 0  # workers in a row that died before they were ready

    def start(self) -> None:
        ours, theirs = self.context.Pipe()
        process = self.context.Process(
            target=_worker, args=(theirs, _lifeline(), self.initializer), daemon=True
        )
        process.start()
        theirs.close()  # the worker has its own copy: its end closes when it dies
        self.workers.append(_Worker(process, ours))

    def run(
        self,
        numbered: Iterator[tuple[int, Any]],
        report: Callable[[int, Any], None],
        crashed: Callable[[Any], Any],
        timed_out: Callable[[Any], Any],
    ) -> list[Any]:
        results: dict[int, Any] = {}
        taken = 0

        def finish(worker: _Worker, result: Any) -> None:
            index = worker.index
            assert index is not None
            worker.index, worker.task, worker.deadline = None, None, math.inf
            results[index] = result
            report(index, result)

        following = next(numbered, None)
        try:
            while following is not None or self.again or self.busy():
                pending = self.again[0] if self.again else following
                idle = [w for w in self.workers if w.ready and w.index is None]
                if pending is not None and idle:
                    if self.give(idle[0], *pending):
                        if self.again:
                            self.again.pop(0)
                        else:
                            taken += 1
                            following = next(numbered, None)
                    continue
                if pending is not None and len(self.workers) < self.jobs:
                    if not any(not w.ready for w in self.workers):
                        self.start()
                self.wait(finish, crashed, timed_out)
        except BaseException:
            self.drain()
            raise
        return [results[i] for i in range(taken)]

    def busy(self) -> bool:
        return any(w.index is not None for w in self.workers)

    def give(self, worker: _Worker, index: int, task: Any) -> bool:
        """Hand `task` to an idle worker; False if the worker had died meanwhile (it is gone
        now, and the task waits for another)."""
        try:
            worker.conn.send((self.function, task))
        except OSError:
            self.remove(worker)
            return False
        worker.index, worker.task = index, task
        worker.deadline = time.monotonic() + self.timeout
        return True

    def wait(
        self,
        finish: Callable[[_Worker, Any], None],
        crashed: Callable[[Any], Any],
        timed_out: Callable[[Any], Any],
    ) -> None:
        """Wait for a message, a worker's death or the next deadline, and act on it."""
        deadline = min((w.deadline for w in self.workers), default=math.inf)
        left = None if deadline == math.inf else max(0.0, deadline - time.monotonic())
        watched: dict[Any, _Worker] = {}
        for w in self.workers:
            watched[w.conn] = w
            watched[w.process.sentinel] = w
        handled: set[int] = set()
        from multiprocessing.connection import wait

        for ready in wait(list(watched), left):
            worker = watched[ready]
            if id(worker) not in handled:
                handled.add(id(worker))
                self.hear(worker, finish, crashed)
        now = time.monotonic()
        for w in list(self.workers):
            if w.index is not None and w.deadline <= now and not w.conn.poll(0):
                task = w.task  # (a worker whose result came just now is heard next round)
                self.remove(w)
                finish(w, timed_out(task))

    def hear(
        self, worker: _Worker, finish: Callable[[_Worker, Any], None], crashed: Callable[[Any], Any]
    ) -> None:
        """Take what `worker` sent. If it died, its task is tried once more on a fresh worker
        and fails (`crashed`) when that one dies too (a worker killed by memory pressure from
        elsewhere is not the file's fault); two workers in a row that die before they are
        ready fail the whole pool: workers that cannot start are the environment's fault."""
        try:
            while worker.conn.poll(0):
                message = worker.conn.recv()
                if message == _READY:
                    worker.ready = True
                    self.failed_starts = 0
                    continue
                kind, value = message
                if kind == "raised":
                    worker.index, worker.task = None, None
                    raise value
                finish(worker, value)
            if worker.process.is_alive():
                return
        except (EOFError, OSError):
            pass
        index, task = worker.index, worker.task
        self.remove(worker)
        if not worker.ready:
            self.failed_starts += 1
            if self.failed_starts >= 2:
                raise FxError.at(
                    Code.OPTION,
                    "the worker processes die as they start (see the messages above); "
                    "run with --jobs 1 to work in this process",
                )
        elif index is not None and index not in self.retried:
            self.retried.add(index)
            self.again.append((index, task))
        elif index is not None:
            finish(worker, crashed(task))

    def remove(self, worker: _Worker) -> None:
        """Kill `worker` if it is still there, and forget it."""
        if worker.process.is_alive():
            worker.process.kill()
        worker.process.join(_STOP_WAIT)
        worker.conn.close()
        self.workers.remove(worker)

    def drain(self) -> None:
        """After an interruption or error: let the running tasks finish (their outputs
        whole), within their time limits, discarding what they give; a second interruption
        stops them at once (`close`)."""
        while self.busy():
            running = [w for w in self.workers if w.index is not None]
            left = max(0.0, min(w.deadline for w in running) - time.monotonic())
            watched: dict[Any, _Worker] = {w.conn: w for w in running}
            watched.update({w.process.sentinel: w for w in running})
            from multiprocessing.connection import wait

            for ready in wait(list(watched), None if left == math.inf else left):
                worker = watched[ready]
                if worker not in self.workers or worker.index is None:
                    continue
                try:
                    worker.conn.recv()  # its result, whatever it is: the task is done
                    worker.index = None
                except (EOFError, OSError):
                    self.remove(worker)
            now = time.monotonic()
            for w in [w for w in self.workers if w.index is not None and w.deadline <= now]:
                self.remove(w)

    def close(self) -> None:
        """Stop every worker: an idle one is told to and given a moment, a busy one killed."""
        for w in self.workers:
            if w.index is None:
                with contextlib.suppress(OSError):
                    w.conn.send(None)
        for w in list(self.workers):
            if w.index is None:
                w.process.join(_STOP_WAIT)
            self.remove(w)
