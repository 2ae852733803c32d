"""Course-scale batches: `translate DIR`, `render DIR` and `check` (fxcompat.batch, .checking).

The course folder is a copy of four corpus areas (technique, basiceffect, preprocess and the
invalid cases, with their headers): 76 effects, of which 41 translate and 35 fail (the 34
invalid cases, and one whose header is found only through -I). Each broken file must
name the first error its golden file (tests/expected/corpus/invalid/) names, each good file's
outputs must equal those of a single-file `fxcompat translate FX -o` (with the batch's include
root), the cache must redo exactly what changed, and an interrupted batch must leave only whole
files and finish on a rerun. At most two jobs, and a few tiny scenes for render, keep it fast.
The tests that draw or need the driver take `gl_ctx`, so they skip without EGL (unless
FXCOMPAT_REQUIRE_GL=1).
"""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from PIL import Image

from fxcompat import batch, checking
from fxcompat.batch import FileResult, Options, run_batch, run_tasks
from fxcompat.cache import CACHE_DIR
from fxcompat.cli import main
from fxcompat.diagnostics import FxError
from fxcompat.preprocess import preprocess
from tests.conftest import EXPECTED, ROOT
from tests.corpus_layout import CORPUS

AREAS = ("technique", "basiceffect", "preprocess", "invalid")
NEEDS_INCLUDE_DIR = "preprocess/nested/include-dir.fx"  # its header is under preprocess/lib


@pytest.fixture(scope="module")
def course_template(tmp_path_factory: pytest.TempPathFactory) -> Path:
    course = tmp_path_factory.mktemp("template") / "course"
    for area in AREAS:
        shutil.copytree(CORPUS / area, course / area)
    return course


@pytest.fixture()
def course(tmp_path: Path, course_template: Path) -> Path:
    """A fresh copy of the course folder (tests change its files)."""
    return Path(shutil.copytree(course_template, tmp_path / "course"))


def effects(course: Path) -> list[str]:
    return sorted(p.relative_to(course).as_posix() for p in course.rglob("*.fx"))


def expected_to_fail(file: str) -> bool:
    return ".invalid." in file or file == NEEDS_INCLUDE_DIR


def translate(course: Path, out: Path, jobs: int = 1, **options: Any) -> batch.Batch:
    return run_batch("translate", course, out, Options(**options), jobs)


def rows(result: batch.Batch) -> dict[str, FileResult]:
    return {r.file: r for r in result.rows}


def tree(folder: Path) -> dict[str, bytes]:
    """Every file under `folder` (the cache and summaries left out) by relative path."""
    return {
        p.relative_to(folder).as_posix(): p.read_bytes()
        for p in folder.rglob("*")
        if p.is_file() and CACHE_DIR not in p.parts and not p.name.startswith("summary.")
    }


def temporaries(folder: Path) -> list[Path]:
    return [p for p in folder.rglob("*") if p.name.startswith(".") and p.name.endswith(".tmp")]


# ---- translate DIR ---------------------------------------------------------------------------


def test_the_summary_lists_every_file_with_its_result_and_first_error(
    course: Path, tmp_path: Path
) -> None:
    files = effects(course)
    assert len(files) >= 30 and sum(expected_to_fail(f) for f in files) >= 20
    result = translate(course, tmp_path / "out", jobs=2)
    assert [r.file for r in result.rows] == files
    for row in result.rows:
        assert row.ok is not expected_to_fail(row.file), (row.file, row.first_error)
        assert not row.cached
        if row.ok:
            assert row.first_error is None and row.outputs
            assert (row.techniques, row.passes) != (0, 0) or "declarations" in row.file
        else:
            assert row.outputs == () and not (tmp_path / "out" / row.file).exists()
    # A broken file names the first error its golden file names (paths made the corpus's).
    for row in result.rows:
        if ".invalid." in row.file:
            golden = EXPECTED / "corpus" / row.file.replace(".invalid.fx", ".txt")
            shown = (row.first_error or "").replace(str(course), "tests/corpus")
            assert shown == golden.read_text().splitlines()[0]
    nested = rows(result)[NEEDS_INCLUDE_DIR].first_error or ""
    assert "error X1507: cannot open include file 'lib/transform.fxh'" in nested
    assert not result.ok


def test_good_files_write_what_a_single_file_translate_writes(
    course: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    result = translate(course, tmp_path / "out", jobs=2)
    written = tree(tmp_path / "out")
    good = [r.file for r in result.rows if r.ok]
    for file in good:
        single = tmp_path / "single" / file
        # The batch's include root is its folder; the single file is given the same one.
        args = ["translate", str(course / file), "-o", str(single), "--include-root", str(course)]
        assert main(args) == 0
        expected = {f"{file}/{name}": data for name, data in tree(single).items()}
        assert {k: v for k, v in written.items() if k.startswith(f"{file}/")} == expected
    assert set(written) == {name for r in result.rows for name in r.outputs}
    capsys.readouterr()


def test_include_dirs_and_defines_reach_every_file(course: Path, tmp_path: Path) -> None:
    result = translate(
        course / "preprocess", tmp_path / "out", include_dirs=(course / "preprocess",)
    )
    assert result.ok, [r.first_error for r in result.rows if not r.ok]
    with_define = translate(course / "technique", tmp_path / "d", defines={"FXCOMPAT": "0"})
    assert with_define.ok  # a define is part of the key: every file done again, not cached
    again = translate(course / "technique", tmp_path / "d", defines={"FXCOMPAT": "2"})
    assert not any(r.cached for r in again.rows)


def test_summary_files_hold_the_table_and_every_row(course: Path, tmp_path: Path) -> None:
    out = tmp_path / "out"
    result = translate(course, out)
    summary = json.loads((out / "summary.json").read_text())
    assert summary["command"] == "translate" and summary["jobs"] == 1
    assert summary["totals"] == {
        "files": len(result.rows),
        "ok": sum(r.ok for r in result.rows),
        "failed": sum(not r.ok for r in result.rows),
        "cached": 0,
    }
    first = summary["files"][0]
    assert set(first) >= {"file", "techniques", "passes", "result", "first_error", "seconds"}
    broken = next(f for f in summary["files"] if f["result"] == "error")
    assert broken["diagnostics"][0].keys() == {"code", "severity", "file", "line", "col", "message"}
    markdown = (out / "summary.md").read_text().splitlines()
    assert "| file | techniques | passes | result | first error | time |" in markdown
    assert sum(line.startswith("| ") for line in markdown) == len(result.rows) + 1
    assert any("invalid/two-errors.invalid.fx(6,26): error X3004" in line for line in markdown)


def test_one_and_two_jobs_give_the_same_results(course: Path, tmp_path: Path) -> None:
    one = translate(course, tmp_path / "one", jobs=1)
    two = translate(course, tmp_path / "two", jobs=2)

    def same(r: FileResult) -> dict[str, Any]:
        return {**r.row(), "seconds": 0}

    assert [same(r) for r in one.rows] == [same(r) for r in two.rows]
    assert tree(tmp_path / "one") == tree(tmp_path / "two")


# ---- the cache -------------------------------------------------------------------------------


def test_a_second_run_is_all_cached_and_force_redoes_all(course: Path, tmp_path: Path) -> None:
    out = tmp_path / "out"
    first = translate(course, out, jobs=2)
    outputs = tree(out)
    second = translate(course, out, jobs=2)
    assert all(r.cached for r in second.rows)
    assert [r.result for r in second.rows] == ["cached" if r.ok else "error" for r in first.rows]
    assert [r.first_error for r in second.rows] == [r.first_error for r in first.rows]
    assert tree(out) == outputs
    forced = translate(course, out, force=True)
    assert not any(r.cached for r in forced.rows) and tree(out) == outputs


def including(course: Path, header: str) -> set[str]:
    """The effects whose preprocessing reads `header`."""
    found = set()
    for file in effects(course):
        try:
            names = [f.name for f in preprocess(course / file).files]
        except Exception:
            continue
        if any(name.endswith(header) for name in names):
            found.add(file)
    return found


def test_changing_an_include_redoes_only_the_files_that_include_it(
    course: Path, tmp_path: Path
) -> None:
    out = tmp_path / "out"
    translate(course, out)
    users = including(course, "lib/color.fxh") | including(course, "Lighting.fxh")
    assert len(users) >= 3
    for header in ("preprocess/lib/color.fxh", "basiceffect/Lighting.fxh"):
        with (course / header).open("a") as file:
            file.write("\n// changed\n")
    again = translate(course, out)
    assert {r.file for r in again.rows if not r.cached} == users
    assert all(r.ok for r in again.rows if r.file in users)


def test_an_include_that_appears_redoes_the_file_that_missed_it(
    course: Path, tmp_path: Path
) -> None:
    out = tmp_path / "out"
    translate(course, out)
    (course / "invalid" / "NoSuchHeader.fxh").write_text("float4 Unused;\n")
    again = rows(translate(course, out))
    assert not again["invalid/missing-include.invalid.fx"].cached
    assert sum(not r.cached for r in again.values()) == 1


def test_an_output_changed_or_removed_by_hand_is_written_again(
    course: Path, tmp_path: Path
) -> None:
    out = tmp_path / "out"
    translate(course / "technique", out)
    shutil.rmtree(out / "nameless.fx")
    (out / "keyword-case.fx" / "adaptations.txt").write_text("edited\n")
    again = rows(translate(course / "technique", out))
    assert {f for f, r in again.items() if not r.cached} == {"nameless.fx", "keyword-case.fx"}
    assert (out / "nameless.fx" / "interface.json").is_file()


def test_a_file_that_breaks_loses_its_old_output(course: Path, tmp_path: Path) -> None:
    out = tmp_path / "out"
    translate(course / "technique", out)
    assert (out / "nameless.fx").is_dir()
    with (course / "technique" / "nameless.fx").open("a") as file:
        file.write("\nfloat4 broken(\n")
    again = rows(translate(course / "technique", out))
    assert not again["nameless.fx"].ok and not (out / "nameless.fx").exists()


# ---- interrupted batches ---------------------------------------------------------------------


class Interrupt:
    """An on_result callback that presses Ctrl-C after `after` files."""

    def __init__(self, after: int):
        self.after, self.seen = after, 0

    def __call__(self, index: int, row: FileResult) -> None:
        self.seen += 1
        if self.seen == self.after:
            raise KeyboardInterrupt


@pytest.mark.parametrize("jobs", [1, 2])
def test_an_interrupted_batch_leaves_whole_files_and_a_rerun_finishes_it(
    course: Path, tmp_path: Path, jobs: int
) -> None:
    out = tmp_path / "out"
    with pytest.raises(KeyboardInterrupt):
        run_batch("translate", course, out, Options(), jobs, Interrupt(after=10))
    assert not temporaries(out) and not (out / "summary.json").exists()
    reference = translate(course, tmp_path / "reference")
    full = tree(tmp_path / "reference")
    partial = tree(out)
    assert partial and set(partial) < set(full)
    for name, data in partial.items():  # every file there is whole ...
        assert full[name] == data
    for folder in {name.rsplit("/", 1)[0] for name in partial}:  # ... and so is every folder
        assert {n for n in partial if n.startswith(folder + "/")} == {
            n for n in full if n.startswith(folder + "/")
        }
    rerun = translate(course, out, jobs=jobs)
    done_before = sum(r.cached for r in rerun.rows)
    assert 10 <= done_before < len(rerun.rows)
    assert [r.ok for r in rerun.rows] == [r.ok for r in reference.rows]
    assert tree(out) == full


def square_or_die(n: int) -> int:
    """A pool task whose worker dies on 3, as one killed by a driver crash would."""
    if n == 3:
        os.kill(os.getpid(), signal.SIGKILL)
    return n * n


def test_a_worker_that_dies_fails_only_its_own_file() -> None:
    finished: list[int] = []
    results = run_tasks(
        square_or_die,
        list(range(8)),
        2,
        crashed=lambda n: -1,
        on_result=lambda index, result: finished.append(index),
    )
    assert results == [0, 1, 4, -1, 16, 25, 36, 49]
    assert sorted(finished) == list(range(8))


def die_at_start() -> None:
    """A worker set-up that kills its worker, as a broken environment would."""
    os._exit(3)


def test_workers_that_cannot_start_are_an_error_not_a_crash_per_file(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    monkeypatch.setattr(batch, "_start_worker", die_at_start)
    with pytest.raises(FxError, match="the worker processes die as they start"):
        run_tasks(square_or_die, [1, 2, 4], 2, crashed=lambda n: -1)


def test_a_bug_met_on_one_file_fails_that_file_only(
    course: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    real = batch._RUN["translate"]

    def buggy(task: batch.Task) -> FileResult:
        if task.file == "nameless.fx":
            raise ZeroDivisionError("division by zero")
        return real(task)

    monkeypatch.setitem(batch._RUN, "translate", buggy)
    result = rows(translate(course / "technique", tmp_path / "out"))
    assert [f for f, r in result.items() if not r.ok] == ["nameless.fx"]
    assert (result["nameless.fx"].first_error or "").startswith(
        "error E0900: internal error in fxcompat (ZeroDivisionError: division by zero)"
    )


def test_leftover_temporaries_of_a_killed_run_are_swept(course: Path, tmp_path: Path) -> None:
    out = tmp_path / "out"
    stale = out / "technique" / ".nameless.fx.k2j4h6g8.tmp"
    stale.mkdir(parents=True)
    (stale / "Technique0.P0.vert").write_text("half")
    (out / ".summary.json.abcdefgh.tmp").write_text("{")
    translate(course / "technique", out)
    assert not temporaries(out)


# ---- the command line ------------------------------------------------------------------------


def test_the_command_prints_progress_lines_and_the_table_when_not_a_terminal(
    course: Path, tmp_path: Path
) -> None:
    out = tmp_path / "out"
    command = [sys.executable, "-m", "fxcompat", "translate", str(course / "invalid"), "-o"]
    run = subprocess.run(
        [*command, str(out), "--jobs", "2"],
        capture_output=True,
        text=True,
        env={**os.environ, "PYTHONPATH": str(ROOT)},
        check=False,
        timeout=120,
    )
    assert run.returncode == 1, run.stderr
    lines = run.stdout.splitlines()
    count = len(effects(course / "invalid"))
    progress = [line for line in lines if line.startswith("[")]
    assert len(progress) == count and progress[-1].startswith(f"[{count}/{count}] error")
    header = next(line for line in lines if line.startswith("file "))
    assert header.split() == ["file", "techniques", "passes", "result", "first", "error", "time"]
    assert any(line.startswith(f"{count} files: 0 translated, {count} failed") for line in lines)
    assert "Traceback" not in run.stderr


def test_a_folder_of_valid_effects_exits_zero(
    course: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    args = ["translate", str(course / "technique"), "-o", str(tmp_path / "out"), "--jobs", "1"]
    n = len(effects(course / "technique"))
    assert main(args) == 0
    assert f"{n} files: {n} translated, 0 failed; 0 from the cache" in capsys.readouterr().out
    assert main(args) == 0
    assert f"{n} files: {n} translated, 0 failed; {n} from the cache" in capsys.readouterr().out
    assert main([*args, "--force"]) == 0
    assert f"{n} files: {n} translated, 0 failed; 0 from the cache" in capsys.readouterr().out


def test_hidden_folders_and_an_output_inside_the_folder_are_skipped(course: Path) -> None:
    folder = course / "technique"
    count = len(effects(folder))
    (folder / ".old").mkdir()
    shutil.copy(folder / "nameless.fx", folder / ".old" / "nameless.fx")
    out = folder / "out"
    for _ in range(2):  # the second run must not take OUT's folders (named *.fx) for effects
        result = translate(folder, out)
        assert len(result.rows) == count and all(
            not r.file.startswith((".", "out/")) for r in result.rows
        )


@pytest.mark.parametrize(
    "args, message",
    [
        (["translate", "{dir}"], "translate of a folder needs -o OUT"),
        (["translate", "{dir}", "--stage", "parse", "-o", "x"], "--stage prints one effect"),
        (["translate", "{fx}", "--jobs", "2"], "--jobs applies only to a folder"),
        (["render", "{dir}", "--size", "8x8", "-o", "x"], "--size cannot be used with a folder"),
        (["translate", "{empty}", "-o", "x"], "there is no .fx file under"),
        (["render", "{dir}", "-o", "{out}"], "there is no .toml file under"),
        (["check", "{empty}"], "there is no .fx file under"),
        (["translate", "{dir}", "-o", "{parent}"], "holds the input folder"),
    ],
)
def test_folder_mistakes_are_one_line_errors(
    course: Path,
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
    args: list[str],
    message: str,
) -> None:
    (tmp_path / "empty").mkdir()
    names = {
        "dir": str(course / "technique"),
        "fx": str(course / "technique" / "nameless.fx"),
        "empty": str(tmp_path / "empty"),
        "out": str(tmp_path / "out"),
        "parent": str(course),
    }
    assert main([a.format(**names) for a in args]) == 1
    assert message in capsys.readouterr().err


# ---- render DIR ------------------------------------------------------------------------------

UV_FX = """\
float4x4 WorldViewProjection;
texture Tint;
sampler TintSampler = sampler_state { Texture = <Tint>; };
float4 Offset = float4(0, 0, 0, 0);
struct VSOut { float4 Position : POSITION0; float2 UV : TEXCOORD0; };
VSOut VS(float4 position : POSITION0, float2 uv : TEXCOORD0)
{
    VSOut output;
    output.Position = mul(position, WorldViewProjection);
    output.UV = uv;
    return output;
}
float4 PS(VSOut input) : COLOR0
{
    return float4(input.UV, 0, 1) * tex2D(TintSampler, input.UV) + Offset;
}
technique Show
{
    pass P0 { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS(); }
}
"""


TRIANGLE_OBJ = "v -1 -1 0\nv 1 -1 0\nv 0 1 0\nvt 0 1\nvt 1 1\nvt 0.5 0\nf 1/1 2/2 3/3\n"


@pytest.fixture()
def scenes(tmp_path: Path) -> Path:
    """Four scenes: a PNG of a model with a texture, an npy of the quad in a subfolder, a
    broken effect and a broken scene file."""
    folder = tmp_path / "scenes"
    (folder / "lab3").mkdir(parents=True)
    (folder / "uv.fx").write_text(UV_FX)
    (folder / "broken.fx").write_text(UV_FX.replace("float4 Offset", "float4 Offset +"))
    (folder / "tri.obj").write_text(TRIANGLE_OBJ)
    Image.fromarray(np.full((2, 2, 4), 200, np.uint8), "RGBA").save(folder / "tint.png")
    quad = '[[model]]\npath = "quad"\n[output]\nsize = [8, 6]\n'
    (folder / "uv.toml").write_text(
        'effect = "uv.fx"\n[[model]]\npath = "tri.obj"\n[output]\nsize = [8, 6]\n'
        '[textures]\nTint = "tint.png"\n'
    )
    (folder / "lab3" / "water.toml").write_text(
        f'effect = "../uv.fx"\n{quad}format = "npy"\n[parameters]\nOffset = [0, 0, 2, 0]\n'
    )
    (folder / "lab3" / "broken.toml").write_text(f'effect = "../broken.fx"\n{quad}')
    (folder / "typo.toml").write_text(f'effect = "uv.fx"\n{quad}sise = [1, 1]\n')
    return folder


def render(scenes: Path, out: Path, jobs: int = 1, force: bool = False) -> dict[str, FileResult]:
    return rows(run_batch("render", scenes, out, Options(force=force), jobs))


def test_render_a_folder_of_scenes_as_single_renders_do(
    scenes: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str], gl_ctx: Any
) -> None:
    out = tmp_path / "out"
    result = render(scenes, out, jobs=2)
    assert {f: r.result for f, r in result.items()} == {
        "lab3/broken.toml": "error",
        "lab3/water.toml": "ok",
        "typo.toml": "error",
        "uv.toml": "ok",
    }
    assert "broken.fx(4,15): error X3000: syntax error" in (
        result["lab3/broken.toml"].first_error or ""
    )
    assert "unknown key 'sise'" in (result["typo.toml"].first_error or "")
    assert result["uv.toml"].outputs == ("uv.png",)
    assert sorted(tree(out)) == ["lab3/water.npy", "uv.png"]
    for scene, image in (("uv.toml", "uv.png"), ("lab3/water.toml", "lab3/water.npy")):
        single = tmp_path / "single" / image
        # Alone, a scene's root is its folder (lab3/): ../uv.fx needs --allow-outside.
        alone = ["render", str(scenes / scene), "--allow-outside", str(scenes)]
        assert main([*alone, "-o", str(single)]) == 0
        assert (out / image).read_bytes() == single.read_bytes()
    assert np.load(out / "lab3" / "water.npy")[0, 0, 2] == pytest.approx(2.0)
    capsys.readouterr()


def test_rendered_scenes_are_cached_on_their_effect_models_and_textures(
    scenes: Path, tmp_path: Path, gl_ctx: Any
) -> None:
    out = tmp_path / "out"
    first = render(scenes, out)
    again = render(scenes, out, jobs=2)
    assert {f for f, r in again.items() if r.cached} == {
        "uv.toml",
        "lab3/water.toml",
        "lab3/broken.toml",
    }  # a scene file that cannot be read is read again every run (nothing to key it on)
    assert [r.ok for r in again.values()] == [r.ok for r in first.values()]
    with (scenes / "uv.fx").open("a") as file:
        file.write("// changed\n")
    changed = render(scenes, out)
    assert not changed["uv.toml"].cached and not changed["lab3/water.toml"].cached
    assert changed["lab3/broken.toml"].cached
    render(scenes, out)
    for name, change in (("tint.png", b"\0"), ("tri.obj", b"# moved\n")):
        with (scenes / name).open("ab") as file:
            file.write(change)
        redone = render(scenes, out)
        assert {f for f, r in redone.items() if not r.cached} == {"uv.toml", "typo.toml"}
    assert not any(r.cached for r in render(scenes, out, force=True).values())
    text = (scenes / "uv.toml").read_text()
    (scenes / "uv.toml").write_text(text.replace("[output]\n", '[output]\nformat = "npy"\n'))
    assert render(scenes, out)["uv.toml"].outputs == ("uv.npy",)
    assert sorted(tree(out)) == ["lab3/water.npy", "uv.npy"]  # no stale uv.png beside it


# ---- check -----------------------------------------------------------------------------------


def test_check_exits_zero_for_clean_effects_and_one_for_any_error(
    course: Path, capsys: pytest.CaptureFixture[str], gl_ctx: Any
) -> None:
    assert main(["check", str(course / "technique"), "--jobs", "1"]) == 0
    out = capsys.readouterr().out
    assert "nameless.fx: ok, 1 technique, 2 passes (GLSL compiled and linked)" in out
    n = len(effects(course / "technique"))
    assert out.splitlines()[-1].startswith(f"checked {n} files: {n} clean, 0 with errors")
    two_errors = course / "invalid" / "two-errors.invalid.fx"
    assert main(["check", str(course / "technique" / "nameless.fx"), str(two_errors)]) == 1
    out = capsys.readouterr().out
    golden = (EXPECTED / "corpus" / "invalid" / "two-errors.txt").read_text()
    assert golden.replace("tests/corpus", str(course)).rstrip("\n") in out  # carets included
    assert f"{two_errors}: 2 errors" in out


def test_check_json_has_every_file_pass_and_diagnostic(
    course: Path, capsys: pytest.CaptureFixture[str], gl_ctx: Any
) -> None:
    paths = [str(course / "technique"), str(course / "invalid")]
    assert main(["check", "--json", "--jobs", "2", *paths]) == 1
    report = json.loads(capsys.readouterr().out)
    assert report.keys() == {"fxcompat", "gl", "files", "totals"}
    assert report["gl"]["available"] is True
    files = {f["file"]: f for f in report["files"]}
    assert len(files) == len(effects(course / "technique")) + len(effects(course / "invalid"))
    passes = files[str(course / "technique" / "multiple-passes.fx")]["techniques"][0]["passes"]
    assert [p["glsl"] for p in passes] == ["compiled"] * 3
    broken = files[str(course / "invalid" / "two-errors.invalid.fx")]
    assert broken["result"] == "error" and broken["techniques"] == []
    assert [d["code"] for d in broken["diagnostics"]] == ["X3004", "X3017"]
    assert broken["diagnostics"][0] == {
        "code": "X3004",
        "severity": "error",
        "file": str(course / "invalid" / "two-errors.invalid.fx"),
        "line": 6,
        "col": 26,
        "message": (
            "undeclared identifier 'WorldViewProjektion' (did you mean 'WorldViewProjection'?)"
        ),
    }
    assert report["totals"]["failed"] == len(effects(course / "invalid"))
    assert main(["check", "--json", "--jobs", "1", *paths]) == 1
    assert json.loads(capsys.readouterr().out) == report


def test_check_without_a_gl_context_says_so_once_and_checks_the_rest(
    course: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setattr(checking, "gl_context", lambda: (None, None, "no EGL display"))
    assert main(["check", "--json", "--jobs", "1", str(course / "technique")]) == 0
    captured = capsys.readouterr()
    assert captured.err.count("no OpenGL context (no EGL display)") == 1
    report = json.loads(captured.out)
    assert report["gl"] == {"available": False, "renderer": None, "error": "no EGL display"}
    statuses = {p["glsl"] for f in report["files"] for t in f["techniques"] for p in t["passes"]}
    # technique/fixed-function-fallback's shaderless pass is never compiled, GL or not.
    assert statuses == {"not compiled", "fixed function"}


def test_check_shows_the_warnings_of_a_file_that_fails_later(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # The truncation warning comes from type checking; the error from building the effect.
    fx = tmp_path / "late.fx"
    fx.write_text(
        "float4 PS(float2 uv : TEXCOORD0) : COLOR0 { float2 c = float4(uv, 0, 1); "
        "return float4(c, 0, 1); }\n"
        "technique T { pass P { CullMode = Sideways; PixelShader = compile ps_2_0 PS(); } }\n"
    )
    assert main(["check", str(fx)]) == 1
    out = capsys.readouterr().out
    assert "error X3004: invalid value 'Sideways' for render state 'CullMode'" in out
    assert "warning X3206: implicit truncation" in out
    assert out.index("error X3004") < out.index("warning X3206")


def preloaded(n: int) -> tuple[bool, bool]:
    """A pool task that says whether its worker started with the fork server's preload done:
    the stages imported and the shipped effect compiled (so the parser is open)."""
    return "fxcompat.preload" in sys.modules, "fxcompat.glsl" in sys.modules


def test_workers_start_with_the_stages_imported_and_the_parser_ready() -> None:
    assert (
        run_tasks(preloaded, [1, 2, 3], 2, crashed=lambda n: (False, False)) == [(True, True)] * 3
    )


def test_the_default_job_count_is_one_until_a_folder_pays_for_a_pool() -> None:
    cores = batch.usable_cores()
    for command, enough in batch.POOL_PAYS_FROM.items():
        assert batch.default_jobs(command, 1) == 1
        assert batch.default_jobs(command, enough - 1) == 1
        assert batch.default_jobs(command, enough) == cores
    assert batch.POOL_PAYS_FROM["render"] < batch.POOL_PAYS_FROM["translate"]  # a render costs more
