"""What a batch's fork server does before it forks any worker: import the stages the workers
run and do once the work every first translation would do (open the parser, compile its
lexer, fill the checker's and translator's caches), by compiling and translating the shipped
NormalMap effect. Forked workers inherit all of it, so each starts ready instead of paying
for it again (two workers used to spend more on that than they saved on a 50-file folder).

Only `fxcompat.pool` names this module (as the fork server's preload); importing it anywhere
else just spends that time. `render` batches preload `fxcompat.batch.PRELOAD_RENDER` too.
"""

from __future__ import annotations

import fxcompat.batch  # the workers' functions (with fxcompat.checking)
import fxcompat.checking  # noqa: F401
from fxcompat.assets import asset_path
from fxcompat.compiler import compile_effect
from fxcompat.outputs import translation_files
from fxcompat.parse import warm


def _warm() -> None:
    try:
        warm()  # every parser state's lexer, not only those NormalMap meets
        compiled = compile_effect(asset_path("effects", "NormalMap.fx"), all_variants=True)
        translation_files(compiled)
    except Exception:  # only a head start: each worker then does it itself
        return


_warm()
