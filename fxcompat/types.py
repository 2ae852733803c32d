"""The HLSL type model: scalars, vectors, matrices, arrays, structs, samplers and textures.

Types are frozen values compared by structure. `parse_builtin` turns a type keyword
(`float4x4`, `half3`, `sampler2D`, `vector<float,3>`) into a type; `str(t)` gives back the HLSL
spelling, which diagnostics quote.
"""

from __future__ import annotations

import enum
import re
from dataclasses import field

from fxcompat.records import record


class Kind(enum.IntEnum):
    """Scalar kinds in HLSL's promotion order (a binary operation takes the larger)."""

    BOOL = 0
    INT = 1
    UINT = 2
    HALF = 3
    FLOAT = 4
    DOUBLE = 5

    @property
    def hlsl(self) -> str:
        return self.name.lower()

    @property
    def is_float(self) -> bool:
        return self >= Kind.HALF


_KIND_NAMES = {
    "bool": Kind.BOOL,
    "int": Kind.INT,
    "uint": Kind.UINT,
    "dword": Kind.UINT,
    "half": Kind.HALF,
    "float": Kind.FLOAT,
    "double": Kind.DOUBLE,
    "min16float": Kind.HALF,
    "min10float": Kind.HALF,
    "min16int": Kind.INT,
    "min12int": Kind.INT,
    "min16uint": Kind.UINT,
}


@record(frozen=True, slots=True)
class Scalar:
    kind: Kind

    def __str__(self) -> str:
        return self.kind.hlsl


@record(frozen=True, slots=True)
class Vector:
    # size 1..4; float1 is a Vector of size 1 (GLSL has none, it becomes a scalar there).
    kind: Kind
    size: int

    def __str__(self) -> str:
        return f"{self.kind.hlsl}{self.size}"


@record(frozen=True, slots=True)
class Matrix:
    # rows x cols as HLSL counts them: float4x3 has 4 rows of 3 columns.
    kind: Kind
    rows: int
    cols: int

    def __str__(self) -> str:
        return f"{self.kind.hlsl}{self.rows}x{self.cols}"


@record(frozen=True, slots=True)
class Array:
    element: Type
    length: int

    def __str__(self) -> str:
        return f"{self.element}[{self.length}]"


@record(frozen=True, slots=True)
class StructField:
    name: str
    type: Type
    semantic: str | None
    modifiers: tuple[str, ...] = ()


@record(frozen=True, slots=True)
class Struct:
    name: str
    fields: tuple[StructField, ...]

    def field(self, name: str) -> StructField | None:
        return next((f for f in self.fields if f.name == name), None)

    def __str__(self) -> str:
        return self.name


@record(frozen=True, slots=True)
class Sampler:
    # dim: '1D', '2D', '3D', 'CUBE' or '' for the untyped `sampler`; state: D3D10 SamplerState.
    dim: str

    def __str__(self) -> str:
        return f"sampler{self.dim}" if self.dim != "STATE" else "SamplerState"


@record(frozen=True, slots=True)
class Texture:
    # dim: '1D', '2D', '3D', 'CUBE' or '' for the untyped `texture`; element: the type its
    # D3D10 methods return, from `Texture2D<float2>` (float4 otherwise). The element is not
    # part of the type's identity: a templated texture binds wherever its plain form does.
    dim: str
    element: Type | None = field(default=None, compare=False)

    def __str__(self) -> str:
        return f"texture{self.dim}"


@record(frozen=True, slots=True)
class Other:
    # void, string: types that carry no shader data.
    name: str

    def __str__(self) -> str:
        return self.name


Type = Scalar | Vector | Matrix | Array | Struct | Sampler | Texture | Other
Numeric = Scalar | Vector | Matrix

VOID = Other("void")
STRING = Other("string")
BOOL = Scalar(Kind.BOOL)
INT = Scalar(Kind.INT)
FLOAT = Scalar(Kind.FLOAT)

# D3D10 state objects: declared with a `{ ... }` block, set by SetBlendState(...) in passes.
STATE_OBJECTS = frozenset({"BlendState", "DepthStencilState", "RasterizerState"})
# `VertexShader vs = compile vs_2_0 VS();`: a shader variable, named by passes.
SHADER_VARIABLES = {"vertexshader": "VertexShader", "pixelshader": "PixelShader"}
_NUMERIC_NAME = re.compile(r"^([a-z0-9]+?)([1-4])?(?:x([1-4]))?$")
_SAMPLER_DIMS = {
    "sampler": "",
    "sampler1D": "1D",
    "sampler2D": "2D",
    "sampler3D": "3D",
    "samplerCUBE": "CUBE",
    "SamplerState": "STATE",
    "SamplerComparisonState": "STATE",
}
_TEXTURE_DIMS = {
    "texture": "",
    "texture1D": "1D",
    "texture2D": "2D",
    "texture3D": "3D",
    "textureCUBE": "CUBE",
    "Texture1D": "1D",
    "Texture2D": "2D",
    "Texture3D": "3D",
    "TextureCube": "CUBE",
}
# fxc reads the effect framework's own words in any letter case (`Texture xTexture;`,
# `TEXTURE2D`, `String`), unlike HLSL's (`float4`, `sampler`): see docs/hlsl-to-glsl.md.
_ANY_CASE = {name.lower(): name for name in ("texture", "texture1D", "texture2D", "texture3D",
                                             "textureCUBE", "string")}  # fmt: skip


def numeric(kind: Kind, rows: int = 1, cols: int = 0) -> Numeric:
    """Build a scalar (rows=1, cols=0), vector (cols=0, rows=size) or matrix type."""
    if cols:
        return Matrix(kind, rows, cols)
    return Vector(kind, rows) if rows > 1 else Scalar(kind)


def parse_builtin(name: str, params: tuple[str | int, ...] = ()) -> Type | None:
    """The type named by a built-in keyword, or None if `name` is not one."""
    name = _ANY_CASE.get(name.lower(), name)
    if name in ("vector", "matrix"):
        return _template(name, params)
    if name in _SAMPLER_DIMS:
        return Sampler(_SAMPLER_DIMS[name])
    if name in _TEXTURE_DIMS:
        element = parse_builtin(str(params[0])) if params else None
        return Texture(_TEXTURE_DIMS[name], element)
    if name in ("void", "string"):
        return VOID if name == "void" else STRING
    if name in STATE_OBJECTS:
        return Other(name)
    if name.lower() in SHADER_VARIABLES:
        return Other(SHADER_VARIABLES[name.lower()])
    match = _NUMERIC_NAME.match(name)
    if not match or match.group(1) not in _KIND_NAMES:
        return None
    kind = _KIND_NAMES[match.group(1)]
    size, cols = match.group(2), match.group(3)
    if cols:
        return Matrix(kind, int(size), int(cols))
    return Vector(kind, int(size)) if size else Scalar(kind)


def builtin_names() -> list[str]:
    """The usual spellings of the built-in type names (for did-you-mean hints)."""
    numeric = [f"{k}{n}" for k in ("bool", "int", "uint", "half", "float", "double")
               for n in ("", "2", "3", "4", "2x2", "3x3", "4x4", "3x4", "4x3")]  # fmt: skip
    return [*numeric, "vector", "matrix", *_SAMPLER_DIMS, *_TEXTURE_DIMS, "void", "string",
            *STATE_OBJECTS, *SHADER_VARIABLES.values()]  # fmt: skip


def _template(name: str, params: tuple[str | int, ...]) -> Type:
    if not params:
        return Vector(Kind.FLOAT, 4) if name == "vector" else Matrix(Kind.FLOAT, 4, 4)
    kind = _KIND_NAMES.get(str(params[0]), Kind.FLOAT)
    if name == "vector":
        return Vector(kind, int(params[1]))
    return Matrix(kind, int(params[1]), int(params[2]))


def kind_of(t: Type) -> Kind | None:
    """The scalar kind of a numeric type (or of an array's elements), else None."""
    if isinstance(t, Scalar | Vector | Matrix):
        return t.kind
    if isinstance(t, Array):
        return kind_of(t.element)
    return None


def with_kind(t: Numeric, kind: Kind) -> Numeric:
    """`t` with its scalar kind replaced."""
    if isinstance(t, Scalar):
        return Scalar(kind)
    if isinstance(t, Vector):
        return Vector(kind, t.size)
    return Matrix(kind, t.rows, t.cols)


def component_count(t: Type) -> int:
    """Number of scalar components (struct and array totals included)."""
    if isinstance(t, Scalar):
        return 1
    if isinstance(t, Vector):
        return t.size
    if isinstance(t, Matrix):
        return t.rows * t.cols
    if isinstance(t, Array):
        return t.length * component_count(t.element)
    if isinstance(t, Struct):
        return sum(component_count(f.type) for f in t.fields)
    return 0


def is_numeric(t: Type) -> bool:
    return isinstance(t, Scalar | Vector | Matrix)


def is_scalar_like(t: Type) -> bool:
    """A scalar or a 1-component vector (HLSL converts between them freely)."""
    return isinstance(t, Scalar) or (isinstance(t, Vector) and t.size == 1)
