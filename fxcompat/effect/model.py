"""The effect model: what an `.fx` file declares for the runtime, independent of any GPU.

Parameters (with type, semantic, annotations and the default their initializer gives; fxcompat
keeps defaults, which MonoGame's GL path loses), sampler states with the texture parameter each
one samples, techniques and passes with their shaders and render states. `effect.build` makes
it from a `TypedModule`; the runtime and the GLSL translator both read it.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
import numpy.typing as npt

from fxcompat.source import Span
from fxcompat.types import Sampler, Texture, Type

AnnotationValue = str | float | int | bool | tuple[float, ...]


@dataclass(frozen=True, slots=True)
class Parameter:
    # A global the application can set. default: the initializer's value as float64 (shape ()
    # for scalars, (n,) vectors, (r, c) matrices in HLSL row order, (k, ...) arrays) or None.
    name: str
    type: Type
    semantic: str | None
    annotations: dict[str, AnnotationValue]
    default: npt.NDArray[np.float64] | None
    span: Span

    @property
    def is_texture(self) -> bool:
        return isinstance(self.type, Texture)

    @property
    def is_sampler(self) -> bool:
        return isinstance(self.type, Sampler)


@dataclass(frozen=True, slots=True)
class SamplerState:
    # The sampler variable `name`, the texture parameter it reads (XNA pairs them by the
    # `Texture = <Name>` field), and every other field by its D3D name, values lower-cased.
    name: str
    texture: str | None
    states: dict[str, str | float]
    span: Span


@dataclass(frozen=True, slots=True)
class ShaderRef:
    # `compile profile entry(args)`: stage 'vs' or 'ps'; args are compile-time constants.
    stage: str
    profile: str
    entry: str
    args: tuple[Any, ...]
    span: Span


@dataclass(frozen=True, slots=True)
class RenderState:
    # A pass render state: D3D name as written, value lower-cased (numbers as float).
    name: str
    value: str | float | bool
    span: Span


@dataclass(frozen=True, slots=True)
class Pass:
    name: str
    vertex: ShaderRef | None
    pixel: ShaderRef | None
    states: tuple[RenderState, ...]
    annotations: dict[str, AnnotationValue]
    span: Span

    def state(self, name: str) -> RenderState | None:
        """The render state called `name` (case-insensitive, as D3D reads them)."""
        wanted = name.lower()
        return next((s for s in self.states if s.name.lower() == wanted), None)


@dataclass(frozen=True, slots=True)
class Technique:
    name: str
    passes: tuple[Pass, ...]
    annotations: dict[str, AnnotationValue]
    span: Span


@dataclass(frozen=True)
class EffectModel:
    # Everything the effect file declares; `typed` is the checked module it came from.
    parameters: dict[str, Parameter]
    samplers: dict[str, SamplerState]
    techniques: tuple[Technique, ...]
    typed: Any = field(repr=False)
    name: str = "effect"

    def technique(self, name: str | None) -> Technique:
        """The technique called `name`, or the first one when `name` is None."""
        if name is None:
            return self.techniques[0]
        for technique in self.techniques:
            if technique.name == name:
                return technique
        raise KeyError(name)
