"""Write the shipped test models: `sphere.obj` and `torus.obj` (64 x 32 each) next to this file.

Run from the repository root as `python models/make_models.py`. The files are standard OBJ
(counter-clockwise-front, GL-origin UVs); `fxcompat.content.load_model` converts them back to
XNA conventions. The shipped models are the meshes `uv_sphere()` and `torus()` build, turned
-90 degrees about x so that their axis is +y, as XNA models stand (y up): the sphere's north pole
is at the top of a default view.
"""

from __future__ import annotations

import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))  # run as a script: make the checkout's package importable

from fxcompat.content.primitives import torus, uv_sphere, write_obj, y_up  # noqa: E402


def main() -> None:
    write_obj(y_up(uv_sphere(segments=64, rings=32)), HERE / "sphere.obj")
    write_obj(y_up(torus(segments=64, rings=32)), HERE / "torus.obj")


if __name__ == "__main__":
    main()
