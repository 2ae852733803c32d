"""What a command loads: `fxcompat --version` nothing of the pipeline, `translate` no GL
runtime, content pipeline or image library. Start-up time itself is measured by
`bench/startup.py`, never asserted here; these are the import sets that time comes from."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

from tests.conftest import ROOT


def loaded_after(*args: str) -> set[str]:
    """The modules a fresh interpreter has loaded after running `fxcompat ARGS` as the console
    script does (`fxcompat.__main__.command`); a name blocked from import is not loaded."""
    script = (
        "import json, sys\n"
        "from fxcompat.__main__ import command\n"
        f"sys.argv = ['fxcompat', *{list(args)!r}]\n"
        "status = command()\n"
        "loaded = sorted(name for name, module in sys.modules.items() if module is not None)\n"
        "print(json.dumps(loaded), file=sys.stderr)\n"
    )
    done = subprocess.run(
        [sys.executable, "-c", script], cwd=ROOT, capture_output=True, text=True, check=True
    )
    return set(json.loads(done.stderr.strip().splitlines()[-1]))


def test_version_loads_nothing_of_the_pipeline() -> None:
    loaded = loaded_after("--version")
    assert not {m for m in loaded if m.startswith(("fxcompat.", "lark", "numpy", "argparse"))} - {
        "fxcompat.__main__"
    }


def test_translate_loads_no_runtime_content_or_images(tmp_path: Path) -> None:
    loaded = loaded_after("translate", "effects/NormalMap.fx", "-o", str(tmp_path))
    assert "fxcompat.parse" in loaded  # it did translate
    unwanted = ("fxcompat.runtime", "fxcompat.content", "fxcompat.reference", "moderngl", "PIL")
    assert not {m for m in loaded if m.startswith(unwanted)}
    assert "interegular" not in loaded  # lark's optional grammar checker: the command needs none
