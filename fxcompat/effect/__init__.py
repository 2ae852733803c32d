"""The effect model (parameters, samplers, techniques, passes, states) and its builder."""

from fxcompat.effect.build import build, value_shape
from fxcompat.effect.model import (
    EffectModel,
    Parameter,
    Pass,
    RenderState,
    SamplerState,
    ShaderRef,
    Technique,
)

__all__ = [
    "EffectModel",
    "Parameter",
    "Pass",
    "RenderState",
    "SamplerState",
    "ShaderRef",
    "Technique",
    "build",
    "value_shape",
]
