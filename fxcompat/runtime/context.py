"""The one place an OpenGL context is made: a headless EGL context (Mesa llvmpipe on a CPU
machine, the GPU's EGL where there is one), created lazily and shared by the process.

moderngl is imported here and only when a context is first needed, so translating effects works
on a machine without EGL, and a missing driver is a plain `FxError`, not an ImportError.
"""

from __future__ import annotations

import functools
from typing import Any

from fxcompat.diagnostics import Code, FxError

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
