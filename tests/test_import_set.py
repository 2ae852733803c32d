"""The commands that only compile load no array, image or mesh library: `translate`, `inspect`
and `check` of the lecture's effect, each run in a fresh process, never import numpy, Pillow or
trimesh, nor moderngl, except `check`, which links the GLSL in the OpenGL driver.

This checks which modules a run loads, not how long it takes: numpy alone is a large part of a
short command's start-up, and constant folding and the effect model need none of it.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path
from typing import Any

from tests.conftest import ROOT

EFFECT = ROOT / "effects" / "NormalMap.fx"
WATCHED = ("numpy", "PIL", "trimesh", "moderngl")

# Runs the command as `fxcompat` does, then prints its status and the watched libraries loaded.
PROBE = f"""
import json, sys
from fxcompat.cli import main
status = main(sys.argv[1:])
loaded = sorted({{name.split(".")[0] for name in sys.modules}} & set({WATCHED!r}))
print(json.dumps({{"status": status, "loaded": loaded}}))
"""


def run_probe(*argv: str | Path) -> tuple[dict[str, Any], str]:
    """(the probe's report, the command's output) of one command in a fresh interpreter."""
    result = subprocess.run(
        [sys.executable, "-c", PROBE, *map(str, argv)],
        capture_output=True,
        text=True,
        cwd=ROOT,
        check=False,
        timeout=120,
    )
    assert result.returncode == 0, result.stderr
    *output, report = result.stdout.splitlines()
    return json.loads(report), "\n".join(output)


def test_translate_writes_the_glsl_without_numpy_or_gl(tmp_path: Path) -> None:
    out = tmp_path / "out"
    report, _ = run_probe("translate", EFFECT, "-o", out)
    assert report == {"status": 0, "loaded": []}
    assert sorted(p.name for p in out.iterdir()) == [
        "NormalMapping.Pass0.frag",
        "NormalMapping.Pass0.vert",
        "adaptations.txt",
        "interface.json",
    ]
    interface = json.loads((out / "interface.json").read_text())
    assert "AmbientIntensity" in [u["name"] for u in interface["NormalMapping.Pass0"]["uniforms"]]


def test_inspect_prints_the_defaults_without_numpy_or_gl() -> None:
    report, output = run_probe("inspect", EFFECT)
    assert report == {"status": 0, "loaded": []}
    assert "float AmbientIntensity = 0.1" in output
    assert "technique NormalMapping" in output


def test_check_links_with_the_driver_alone() -> None:
    report, output = run_probe("check", EFFECT)
    assert report["status"] == 0
    assert set(report["loaded"]) <= {"moderngl"}  # check links each pass in the driver
    assert "checked 1 file: 1 clean, 0 with errors; 0 errors and 10 warnings in all" in output
