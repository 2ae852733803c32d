"""The one place an OpenGL context is made: a headless EGL context (Mesa llvmpipe on a CPU
machine, the GPU's EGL where there is one), created lazily and shared by the process; and what
its driver says when it rejects a shader, located in the effect (`driver_error`).

moderngl is imported here and only when a context is first needed, so translating effects works
on a machine without EGL, and a missing driver is a plain `FxError`, not an ImportError.
"""

from __future__ import annotations

import functools
import re
from collections.abc import Sequence
from typing import Any

from fxcompat.diagnostics import Code, FxError
from fxcompat.source import SourceFile, Span

REQUIRED_VERSION = 330


def create_context() -> Any:
    """A new standalone OpenGL ≥ 3.3 core context through EGL (a `moderngl.Context`)."""
    try:
        import moderngl
    except ImportError as exc:  # pragma: no cover - moderngl is a dependency
        raise FxError.at(Code.DRIVER, f"moderngl is not installed ({exc})") from None
    try:
        options: dict[str, Any] = {"require": REQUIRED_VERSION, "backend": "egl"}
        ctx = moderngl.create_standalone_context(**options)
    except Exception as exc:  # the EGL loader raises plain Exceptions with the driver's text
        raise FxError.at(
            Code.DRIVER,
            f"cannot create an OpenGL {REQUIRED_VERSION // 100}.{REQUIRED_VERSION % 100 // 10} "
            f"context through EGL ({exc}); install Mesa's EGL (libegl1, libgl1-mesa-dri)",
        ) from None
    return ctx


@functools.cache
def shared_context() -> Any:
    """The process-wide context every Effect uses unless given another."""
    return create_context()


def renderer_name(ctx: Any) -> str:
    """'vendor renderer (version)' of a context, for reports."""
    info = ctx.info
    return f"{info['GL_RENDERER']} ({info['GL_VERSION']})"


# Where drivers put (file id, line) in a compile log: Mesa `0:12(5): error`, NVIDIA `0(12) :`.
_DRIVER_LINES = (re.compile(r"\b(\d+):(\d+)\(\d+\)"), re.compile(r"\b(\d+)\((\d+)\) :"))


def driver_error(
    files: Sequence[SourceFile], message: str, fallback: Span | None = None
) -> FxError:
    """A driver compile/link error located in the .fx file (`files`: the preprocessed
    effect's, the main file first, as the GLSL's `#line` directives number them).

    The GLSL carries `#line <fx line> <file id>` before every statement, so the driver's
    `file:line` (Mesa's `0:12(5):`, NVIDIA's `0(12) :`) is the effect's own; the column
    is the statement's first character on that line, since GLSL columns are not the
    effect's. Errors with no line (a link error) are placed at `fallback`, the pass.
    """
    span = fallback
    for pattern in _DRIVER_LINES:
        match = pattern.search(message)
        if match and int(match.group(1)) < len(files):
            source = files[int(match.group(1))]
            line = int(match.group(2))
            text = source.line(line)
            span = Span.point(source, line, len(text) - len(text.lstrip()) + 1)
            break
    lines = [line.strip() for line in message.strip().splitlines() if line.strip()]
    errors = [line for line in lines if "error" in line.lower()]
    first = errors[0] if errors else (lines[-1] if lines else "")
    return FxError.at(Code.DRIVER, f"the OpenGL driver rejected the shader: {first}", span)
