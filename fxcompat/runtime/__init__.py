"""The GL runtime: the EGL context, the XNA-shaped Effect, render states and offscreen drawing.

The names below load on first use, so a module that needs only the context (`context`) or the
states (`states`), as `fxcompat check` and the reference renderer do, loads neither the Effect
nor numpy and the content pipeline it draws with.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from fxcompat.runtime.context import create_context, renderer_name, shared_context
    from fxcompat.runtime.effect import Effect, EffectParameter, EffectPass, EffectTechnique
    from fxcompat.runtime.render import (
        CORNFLOWER_BLUE,
        TRANSPARENT,
        RenderTarget,
        render_effect,
    )
    from fxcompat.runtime.textures import upload_texture

# The names this package exports, by the module that defines them.
_LAZY = {
    "create_context": "fxcompat.runtime.context",
    "renderer_name": "fxcompat.runtime.context",
    "shared_context": "fxcompat.runtime.context",
    "Effect": "fxcompat.runtime.effect",
    "EffectParameter": "fxcompat.runtime.effect",
    "EffectPass": "fxcompat.runtime.effect",
    "EffectTechnique": "fxcompat.runtime.effect",
    "CORNFLOWER_BLUE": "fxcompat.runtime.render",
    "TRANSPARENT": "fxcompat.runtime.render",
    "RenderTarget": "fxcompat.runtime.render",
    "render_effect": "fxcompat.runtime.render",
    "upload_texture": "fxcompat.runtime.textures",
}


def __getattr__(name: str) -> Any:
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module 'fxcompat.runtime' has no attribute {name!r}")
    value = getattr(importlib.import_module(module), name)
    globals()[name] = value
    return value


__all__ = [
    "CORNFLOWER_BLUE",
    "TRANSPARENT",
    "Effect",
    "EffectParameter",
    "EffectPass",
    "EffectTechnique",
    "RenderTarget",
    "create_context",
    "render_effect",
    "renderer_name",
    "shared_context",
    "upload_texture",
]
