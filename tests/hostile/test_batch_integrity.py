"""Hostile batches: the cache is data, not instructions; a killed batch leaves no process; one
batch at a time in an output folder; an output folder that cannot be written is an error, not
a traceback; a file past `--timeout` fails alone.

Each case runs `fxcompat translate DIR -o OUT` (or `render`, `check`) as a grader would, in a
child process under the harness's limits, and checks that no file outside what the batch may
write was lost or rewritten (`digests`, `unchanged`).
"""

from __future__ import annotations

import hashlib
import json
import os
import resource
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import pytest

from fxcompat import batch
from fxcompat.batch import Options, Task
from fxcompat.cache import CACHE_DIR, lock
from fxcompat.checking import check_paths
from tests.conftest import ROOT
from tests.hostile.harness import MEMORY_LIMIT, TIME_LIMIT, Run, digests, handled, run_fxcompat
from tests.hostile.harness import unchanged as unchanged_under

FLAT = """float4x4 WorldViewProjection;
float4 Tint = float4(1, 0.5, 0.25, 1);

float4 VS(float4 position : POSITION0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 PS() : COLOR0
{
    return Tint;
}

technique Flat
{
    pass P0
    {
        VertexShader = compile vs_2_0 VS();
        PixelShader = compile ps_2_0 PS();
    }
}
"""
BROKEN = FLAT.replace("return Tint;", "return Tnit;")


@pytest.fixture()
def grader(tmp_path: Path) -> Path:
    """A grader's folder: the submissions under `course/` (a good and a broken effect), a
    folder `victim/` beside them that no batch may touch, and `grader/out`, the output."""
    (tmp_path / "course").mkdir()
    (tmp_path / "course" / "good.fx").write_text(FLAT, encoding="utf-8")
    (tmp_path / "course" / "broken.fx").write_text(BROKEN, encoding="utf-8")
    (tmp_path / "victim").mkdir()
    (tmp_path / "victim" / "x").write_text("precious\n", encoding="utf-8")
    (tmp_path / "victim" / "notes.txt").write_text("also precious\n", encoding="utf-8")
    (tmp_path / "grader").mkdir()
    (tmp_path / "grader" / "grades.csv").write_text("name,grade\n", encoding="utf-8")
    return tmp_path


def translate(folder: Path, *extra: str) -> Run:
    return run_fxcompat(["translate", "course", "-o", "grader/out", *extra], folder)


def summary(folder: Path) -> dict[str, dict[str, Any]]:
    data = json.loads((folder / "grader" / "out" / "summary.json").read_text(encoding="utf-8"))
    return {row["file"]: row for row in data["files"]}


def key_of(folder: Path, file: str) -> str:
    """The cache key a batch computes for `file` (what a planted entry needs to match)."""
    task = batch.prepare(
        Task("translate", folder / "course", file, folder / "grader" / "out", Options())
    )
    assert isinstance(task, Task)
    return task.key


def plant(folder: Path, file: str, entry: dict[str, Any]) -> None:
    path = folder / "grader" / "out" / CACHE_DIR / f"{file}.json"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(entry), encoding="utf-8")


def entry(folder: Path, file: str, outputs: dict[str, Any], ok: bool = True) -> dict[str, Any]:
    """An entry of the form a batch writes, with the right key, claiming `outputs`."""
    row = {
        "file": file,
        "ok": ok,
        "cached": False,
        "result": "ok" if ok else "error",
        "techniques": 1,
        "passes": 1,
        "first_error": None,
        "seconds": 0.1,
        "outputs": list(outputs),
        "diagnostics": [],
    }
    return {"version": 2, "key": key_of(folder, file), "row": row, "outputs": outputs}


def outside_of_out(folder: Path) -> dict[str, str]:
    """The digests of every file the batch may not touch: all but what is under OUT."""
    return {k: v for k, v in digests(folder).items() if not k.startswith("grader/out/")}


# ---- the cache is data, not instructions -------------------------------------------------------

# The old batch removed an output's first N parts for a file N folders deep: for `a/b/x.fx`,
# `../../victim/x` meant the folder `OUT/../../victim`.
ESCAPES = ["../../victim/x", "../../victim", "../..", "a/b/good.fx/../../../../../victim"]
ESCAPES += ["..\\..\\victim\\x", "./../../victim"]


@pytest.mark.parametrize("name", ESCAPES)
@pytest.mark.parametrize("version", [pytest.param(1, marks=pytest.mark.slow), 2])  # 1: old form
def test_a_planted_entry_naming_outputs_outside_out_removes_nothing(
    grader: Path, name: str, version: int
) -> None:
    (grader / "course" / "a" / "b").mkdir(parents=True)
    (grader / "course" / "a" / "b" / "good.fx").write_text(FLAT, encoding="utf-8")
    (grader / "course" / "a" / "b" / "broken.fx").write_text(BROKEN, encoding="utf-8")
    for file in ("good.fx", "broken.fx", "a/b/good.fx", "a/b/broken.fx"):  # ok and failing
        if version == 1:  # the reproduction, in the entry form of the time
            planted: dict[str, Any] = {"version": 1, "key": "k", "row": {}, "outputs": {name: "0"}}
        else:
            planted = entry(grader, file, {name: {"sha256": "0" * 64, "bytes": 9}})
        plant(grader, file, planted)
    before = outside_of_out(grader)
    run = translate(grader)
    handled(run)
    unchanged_under(before, grader)
    rows = summary(grader)
    assert [rows[f]["result"] for f in ("good.fx", "a/b/good.fx")] == ["ok", "ok"]
    assert [rows[f]["result"] for f in ("broken.fx", "a/b/broken.fx")] == ["error", "error"]


@pytest.mark.skipif(os.name == "nt", reason="there `c:` is a drive, and no file name")
def test_a_name_that_only_looks_like_a_drive_is_written_as_any_other(grader: Path) -> None:
    (grader / "course" / "c:olon.fx").write_text(FLAT, encoding="utf-8")
    handled(translate(grader))  # (broken.fx fails)
    assert summary(grader)["c:olon.fx"]["result"] == "ok"
    assert (grader / "grader" / "out" / "c:olon.fx" / "Flat.P0.vert").is_file()


@pytest.mark.parametrize("target", ["victim/x", "/dev/zero"])
def test_a_planted_entry_naming_absolute_outputs_is_not_read_or_trusted(
    grader: Path, target: str
) -> None:
    # With the digest of what is there (the victim's bytes; /dev/zero read whole would be
    # never-ending), the old batch read it and took the entry as a cached "ok".
    path = grader / target if target.startswith("victim") else Path(target)
    data = path.read_bytes() if path.is_file() else b""
    record = {"sha256": hashlib.sha256(data).hexdigest(), "bytes": len(data)}
    for file in ("good.fx", "broken.fx"):
        plant(grader, file, entry(grader, file, {str(path.resolve()): record}))
    before = outside_of_out(grader)
    handled(translate(grader))
    unchanged_under(before, grader)
    rows = summary(grader)
    assert rows["good.fx"]["result"] == "ok" and rows["broken.fx"]["result"] == "error"


def test_an_entry_with_the_right_key_and_no_outputs_is_redone_not_a_fake_ok(
    grader: Path,
) -> None:
    (grader / "course" / "broken.fx").unlink()
    plant(grader, "good.fx", entry(grader, "good.fx", {}))
    handled(translate(grader), ok=(0,))
    row = summary(grader)["good.fx"]
    assert row["result"] == "ok" and not row["cached"]
    assert (grader / "grader" / "out" / "good.fx" / "Flat.P0.frag").is_file()


def test_an_entry_claiming_another_files_outputs_is_redone(grader: Path) -> None:
    (grader / "course" / "other.fx").write_text(FLAT, encoding="utf-8")
    (grader / "course" / "broken.fx").unlink()
    handled(translate(grader), ok=(0,))
    out = grader / "grader" / "out"
    theirs = json.loads((out / CACHE_DIR / "other.fx.json").read_text(encoding="utf-8"))
    shutil.rmtree(out / "good.fx")  # good.fx's entry now claims other.fx's outputs, all there
    plant(grader, "good.fx", entry(grader, "good.fx", theirs["outputs"]))
    handled(translate(grader), ok=(0,))
    assert summary(grader)["good.fx"]["result"] == "ok"  # redone, not "cached"
    assert (out / "good.fx" / "Flat.P0.frag").is_file()


@pytest.mark.parametrize("edit", ["same size", "a link to the same bytes"])
def test_a_recorded_output_edited_by_hand_is_redone(grader: Path, edit: str) -> None:
    handled(translate(grader))
    output = grader / "grader" / "out" / "good.fx" / "Flat.P0.frag"
    original = output.read_bytes()
    if edit == "same size":  # a digest, not only a size, tells it apart
        output.write_bytes(original.replace(b"void main", b"void mian"))
    else:  # the same content, but not a file fxcompat wrote
        (grader / "victim" / "frag").write_bytes(original)
        output.unlink()
        output.symlink_to(grader / "victim" / "frag")
    before = outside_of_out(grader)
    handled(translate(grader))
    assert summary(grader)["good.fx"]["result"] == "ok"
    assert output.read_bytes() == original and not output.is_symlink()
    unchanged_under(before, grader)


@pytest.mark.parametrize("kind", ["fifo", "link to a device", "nested too deeply", "huge"])
def test_an_entry_that_is_not_a_small_regular_json_file_is_ignored(grader: Path, kind: str) -> None:
    path = grader / "grader" / "out" / CACHE_DIR / "good.fx.json"
    path.parent.mkdir(parents=True)
    if kind == "fifo":  # reading it would wait for a writer for ever
        os.mkfifo(path)
    elif kind == "link to a device":  # reading it would never end
        path.symlink_to("/dev/zero")
    elif kind == "nested too deeply":
        path.write_text("[" * 100_000 + "]" * 100_000, encoding="utf-8")
    else:
        with path.open("wb") as file:  # sparse: 20 MB that take no room
            file.truncate(20 << 20)
    handled(translate(grader))
    assert summary(grader)["good.fx"]["result"] == "ok"


def test_writes_never_follow_a_symbolic_link_out_of_out(grader: Path) -> None:
    (grader / "course" / "lab3").mkdir()
    (grader / "course" / "lab3" / "water.fx").write_text(FLAT, encoding="utf-8")
    out = grader / "grader" / "out"
    out.mkdir()
    (out / "lab3").symlink_to(grader / "victim", target_is_directory=True)
    before = digests(grader / "victim")
    run = translate(grader)
    handled(run)
    unchanged_under(before, grader / "victim", allow_new=False)
    row = summary(grader)["lab3/water.fx"]
    assert row["result"] == "error" and "is a symbolic link" in row["first_error"]
    assert summary(grader)["good.fx"]["result"] == "ok"


def test_a_cache_folder_that_is_a_link_out_of_out_is_refused(grader: Path) -> None:
    out = grader / "grader" / "out"
    out.mkdir()
    (out / CACHE_DIR).symlink_to(grader / "victim", target_is_directory=True)
    before = digests(grader / "victim")
    run = translate(grader)
    handled(run)
    assert "is a symbolic link" in run.stderr
    unchanged_under(before, grader / "victim", allow_new=False)


# ---- a killed batch, two batches, an output folder that cannot be written ---------------------


def _group(pgid: int) -> list[int]:
    """The live processes (not zombies) of process group `pgid`, from /proc."""
    found = []
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            text = (entry / "stat").read_text()
        except OSError:
            continue
        fields = text[text.rindex(")") + 2 :].split()  # after the command's name
        if int(fields[2]) == pgid and fields[0] not in "ZX":
            found.append(int(entry.name))
    return found


def _until(condition: Any, limit: float = TIME_LIMIT) -> bool:
    """Poll `condition()` until it is true or `limit` seconds passed; its last value."""
    end = time.monotonic() + limit
    while not condition() and time.monotonic() < end:
        time.sleep(0.1)
    return bool(condition())


@pytest.mark.slow
@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="needs /proc")
def test_killing_the_batch_leaves_no_process_of_it_behind(tmp_path: Path) -> None:
    course = tmp_path / "course"
    course.mkdir()
    for n in range(40):  # enough work that the batch is still running when it is killed
        shutil.copy(ROOT / "effects" / "BasicEffect.fx", course / f"e{n:02}.fx")
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    parent = subprocess.Popen(
        [sys.executable, "-m", "fxcompat", "translate", "course", "-o", "out", "--jobs", "2"],
        cwd=tmp_path,
        env=env,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        start_new_session=True,  # its own process group: every process it starts is in it
    )
    try:
        working = _until(
            lambda: any((tmp_path / "out").glob("e*.fx")) and len(_group(parent.pid)) >= 4
        )
        assert working, "the batch never got its workers going"
        assert parent.poll() is None, "the batch finished before it could be killed"
        os.kill(parent.pid, signal.SIGKILL)
        parent.wait()
        assert _until(lambda: not _group(parent.pid)), f"left running: {_group(parent.pid)}"
    finally:
        for pid in _group(parent.pid):  # only if the test failed: do not leave them either
            os.kill(pid, signal.SIGKILL)
    rerun = run_fxcompat(["translate", "course", "-o", "out", "--jobs", "2"], tmp_path)
    handled(rerun, ok=(0,))  # the lock died with it; the rerun finishes the work
    assert not [p for p in (tmp_path / "out").rglob("*.tmp")]


def test_a_second_batch_into_the_same_out_is_refused_and_sweeps_nothing(grader: Path) -> None:
    out = grader / "grader" / "out"
    (out / "good.fx").mkdir(parents=True)
    writing = out / ".good.fx.k2j4h6g8.tmp"  # what the first batch is writing right now
    writing.mkdir()
    (writing / "Flat.P0.vert").write_text("half", encoding="utf-8")
    with lock(out):  # the first batch, as every batch takes it
        before = digests(grader)
        run = translate(grader)
        handled(run)
        assert f"another fxcompat batch (process {os.getpid()}) is working in" in run.stderr
        unchanged_under(before, grader, allow_new=False)
    handled(translate(grader))  # once the first is done, the next one runs, and sweeps
    assert not writing.exists() and summary(grader)["good.fx"]["result"] == "ok"


def test_a_summary_that_cannot_be_written_is_an_error_and_nothing_is_done(grader: Path) -> None:
    # As root no mode bit makes a folder read-only; a folder where the summary goes does it.
    (grader / "grader" / "out" / "summary.json").mkdir(parents=True)
    before = digests(grader)
    run = translate(grader)
    handled(run)
    assert "error E0300: cannot write the batch summary" in run.stderr
    assert "nothing was done" in run.stderr
    unchanged_under(before, grader, allow_new=False)


def _full_disk(limit: int) -> None:
    """A child whose files cannot grow past `limit` bytes: writes fail as on a full disk
    (EFBIG; Python ignores SIGXFSZ), whoever runs it, root included."""
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT, MEMORY_LIMIT))
    resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))


def test_a_full_output_folder_is_an_error_and_leaves_nothing_partial(grader: Path) -> None:
    for n in range(30):  # a summary larger than the limit
        (grader / "course" / f"copy{n:02}.fx").write_text(FLAT, encoding="utf-8")
    done = subprocess.run(
        [
            sys.executable,
            "-m",
            "fxcompat",
            "translate",
            "course",
            "-o",
            "grader/out",
            "--jobs",
            "1",
        ],
        cwd=grader,
        env={**os.environ, "PYTHONPATH": str(ROOT)},
        capture_output=True,
        text=True,
        timeout=TIME_LIMIT,
        preexec_fn=lambda: _full_disk(3000),
        check=False,
    )
    run = Run(done.returncode, done.stdout, done.stderr)
    handled(run)
    assert "error E0300: cannot write the batch summary" in run.stderr
    out = grader / "grader" / "out"
    assert not (out / "summary.json").exists() and not (out / "summary.md").exists()
    assert not [p for p in out.rglob("*") if p.name.endswith(".tmp")]
    for folder in out.glob("*.fx"):  # every output there is whole: as a rerun writes it
        assert json.loads((folder / "interface.json").read_text(encoding="utf-8"))


# ---- --timeout ----------------------------------------------------------------------------------


def nap(n: int) -> int:
    """A pool task: 0 and 1 never finish (as a worker stuck in a driver call), others do."""
    if n in (0, 1):
        time.sleep(3600)
    return n * n


@pytest.mark.parametrize("jobs", [1, 2])
def test_a_task_past_its_time_limit_fails_alone_and_its_worker_is_replaced(jobs: int) -> None:
    tasks = [0, 1, 2, 3, 4, 5] if jobs == 2 else [0, 2, 3]
    results = batch.run_tasks(
        nap, tasks, jobs, crashed=lambda n: -1, timeout=2.0, timed_out=lambda n: -2
    )
    # With two jobs both workers get stuck and are killed; fresh ones do the rest.
    assert results == [-2 if n in (0, 1) else n * n for n in tasks]


def die_once(marker: Path) -> str:
    """A pool task whose first worker is killed from outside (as by the out-of-memory killer
    under another program's pressure); done again, it succeeds."""
    if not marker.exists():
        marker.touch()
        os.kill(os.getpid(), signal.SIGKILL)
    return marker.name


def test_a_file_whose_worker_is_killed_once_is_done_again_on_a_fresh_one(tmp_path: Path) -> None:
    tasks = [tmp_path / "a", tmp_path / "b", tmp_path / "c"]
    tasks[1].touch()  # b's worker is not killed
    results = batch.run_tasks(die_once, tasks, 2, crashed=lambda marker: "crashed")
    assert results == ["a", "b", "c"]


SLOW_PS = """float4x4 WorldViewProjection;
float Scale = 1.0;

struct VSOut { float4 Position : POSITION0; float2 UV : TEXCOORD0; };

VSOut VS(float4 position : POSITION0, float2 uv : TEXCOORD0)
{
    VSOut output;
    output.Position = mul(position, WorldViewProjection);
    output.UV = uv;
    return output;
}

float4 PS(float2 uv : TEXCOORD0) : COLOR0
{
    float sum = 0;
    for (int i = 0; i < 20000; i++)
    {
        sum += sin(uv.x * i + sum) * cos(uv.y * Scale + i);
    }
    return float4(frac(sum), uv, 1);
}

technique Slow
{
    pass P0 { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); }
}
"""


@pytest.mark.slow
def test_a_render_past_the_timeout_fails_alone_and_the_batch_goes_on(
    tmp_path: Path, gl_ctx: Any, monkeypatch: pytest.MonkeyPatch
) -> None:
    scenes = tmp_path / "scenes"
    scenes.mkdir()
    (scenes / "slow.fx").write_text(SLOW_PS, encoding="utf-8")
    (scenes / "flat.fx").write_text(FLAT, encoding="utf-8")
    # 20000 iterations for each of 4 million pixels: hours on a CPU driver.
    (scenes / "a-slow.toml").write_text(
        'effect = "slow.fx"\n[[model]]\npath = "quad"\n[output]\nsize = [2048, 2048]\n'
    )
    for name in ("b-flat", "c-flat", "d-flat"):
        (scenes / f"{name}.toml").write_text(
            'effect = "flat.fx"\n[[model]]\npath = "quad"\n[output]\nsize = [8, 6]\n'
        )
    args = ["render", "scenes", "-o", "out", "--jobs", "2", "--timeout", "15"]
    monkeypatch.setenv("LP_NUM_THREADS", "1")  # the slow render leaves the flat ones a core
    run = run_fxcompat(args, tmp_path)
    handled(run)
    rows = {
        r["file"]: r for r in json.loads((tmp_path / "out" / "summary.json").read_text())["files"]
    }
    assert "timed out" in rows["a-slow.toml"]["first_error"]
    assert "--timeout" in rows["a-slow.toml"]["first_error"]
    assert [rows[f"{n}.toml"]["result"] for n in ("b-flat", "c-flat", "d-flat")] == ["ok"] * 3
    assert sorted(p.name for p in (tmp_path / "out").iterdir() if p.suffix == ".png") == [
        "b-flat.png",
        "c-flat.png",
        "d-flat.png",
    ]
    assert not [p for p in (tmp_path / "out").rglob("*.tmp")]


def test_check_fails_a_file_past_the_timeout_and_checks_the_rest(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from fxcompat import checking

    (tmp_path / "a.fx").write_text(FLAT, encoding="utf-8")
    (tmp_path / "b.fx").write_text(FLAT, encoding="utf-8")
    real = checking.check_file

    def stuck_on_a(task: checking.CheckTask) -> checking.FileCheck:
        while task.path.name == "a.fx":  # in this process (one job), stopped by the alarm
            time.sleep(0.05)
        return real(task)

    monkeypatch.setattr(checking, "check_file", stuck_on_a)
    first, second = check_paths([tmp_path / "a.fx", tmp_path / "b.fx"], jobs=1, timeout=1.0)
    assert not first.ok and "timed out" in first.diagnostics[0]["message"]
    assert first.diagnostics[0]["code"] == "E0300"
    assert second.ok


def test_timeout_is_a_positive_number_of_seconds_and_only_for_a_folder(grader: Path) -> None:
    for value in ("0", "-1", "nan", "inf", "soon"):
        run = translate(grader, "--timeout", value)
        handled(run, ok=(2,))
        assert "expected a number of seconds above 0" in run.stderr
    single = run_fxcompat(["translate", "course/good.fx", "-o", "one", "--timeout", "5"], grader)
    handled(single)
    assert "--timeout applies only to a folder" in single.stderr
