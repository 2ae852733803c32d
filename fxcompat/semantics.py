"""HLSL semantic names in one spelling, shared by the GLSL interface and the content pipeline.

D3D reads `NORMAL` as `NORMAL0` and is case-insensitive about semantics; fxcompat compares them
only after `normalize_semantic`, so a vertex channel built for `Normal` feeds `NORMAL0`.
"""

from __future__ import annotations


def normalize_semantic(semantic: str) -> str:
    """Upper-case with an explicit index: `Normal` -> `NORMAL0`, `sv_target` -> `SV_TARGET0`.

    >>> normalize_semantic("TexCoord1")
    'TEXCOORD1'
    """
    name = semantic.strip().upper()
    return name if name[-1:].isdigit() else f"{name}0"
