"""GLSL identifiers an HLSL program may not keep: keywords, reserved words and built-in
function names, and the renaming that avoids them.

HLSL code freely names locals `input`, `output`, `sample`, `texture` or `reflect`; in GLSL the
first are reserved words and the last are built-in functions that a variable would hide. Every
such name gets a `_` suffix (more if that is taken), and the rename is listed in the Interface.
"""

from __future__ import annotations

GLSL_KEYWORDS = frozenset(
    """
    attribute const uniform varying layout centroid flat smooth noperspective break continue
    do for while switch case default if else in out inout float int void bool true false
    invariant discard return mat2 mat3 mat4 mat2x2 mat2x3 mat2x4 mat3x2 mat3x3 mat3x4 mat4x2
    mat4x3 mat4x4 vec2 vec3 vec4 ivec2 ivec3 ivec4 bvec2 bvec3 bvec4 uint uvec2 uvec3 uvec4
    lowp mediump highp precision sampler1D sampler2D sampler3D samplerCube sampler1DShadow
    sampler2DShadow samplerCubeShadow sampler1DArray sampler2DArray sampler1DArrayShadow
    sampler2DArrayShadow isampler1D isampler2D isampler3D isamplerCube isampler1DArray
    isampler2DArray usampler1D usampler2D usampler3D usamplerCube usampler1DArray
    usampler2DArray sampler2DRect sampler2DRectShadow isampler2DRect usampler2DRect
    samplerBuffer isamplerBuffer usamplerBuffer sampler2DMS isampler2DMS usampler2DMS
    sampler2DMSArray isampler2DMSArray usampler2DMSArray struct
    common partition active asm class union enum typedef template this packed goto inline
    noinline volatile public static extern external interface long short double half fixed
    unsigned superp input output hvec2 hvec3 hvec4 dvec2 dvec3 dvec4 fvec2 fvec3 fvec4
    sampler3DRect filter image1D image2D image3D imageCube iimage1D iimage2D iimage3D
    iimageCube uimage1D uimage2D uimage3D uimageCube image1DArray image2DArray iimage1DArray
    iimage2DArray uimage1DArray uimage2DArray image1DShadow image2DShadow image1DArrayShadow
    image2DArrayShadow imageBuffer iimageBuffer uimageBuffer sizeof cast namespace using
    row_major sample patch subroutine resource buffer shared coherent restrict readonly
    writeonly atomic_uint main
    """.split()
)

GLSL_BUILTIN_FUNCTIONS = frozenset(
    """
    radians degrees sin cos tan asin acos atan sinh cosh tanh asinh acosh atanh pow exp log
    exp2 log2 sqrt inversesqrt abs sign floor trunc round roundEven ceil fract mod modf min
    max clamp mix step smoothstep isnan isinf floatBitsToInt floatBitsToUint intBitsToFloat
    uintBitsToFloat length distance dot cross normalize faceforward reflect refract
    matrixCompMult outerProduct transpose determinant inverse lessThan lessThanEqual
    greaterThan greaterThanEqual equal notEqual any all not textureSize texture textureProj
    textureLod textureOffset texelFetch texelFetchOffset textureProjOffset textureLodOffset
    textureProjLod textureProjLodOffset textureGrad textureGradOffset textureProjGrad
    textureProjGradOffset dFdx dFdy fwidth noise1 noise2 noise3 noise4 EmitVertex
    EndPrimitive
    """.split()
)

RESERVED = GLSL_KEYWORDS | GLSL_BUILTIN_FUNCTIONS


def needs_rename(name: str) -> bool:
    """True when `name` cannot be used as a GLSL identifier as it is."""
    return name in RESERVED or name.startswith("gl_") or "__" in name or name.startswith("fx_")


def safe_name(name: str, taken: set[str]) -> str:
    """`name`, or `name_` (with more underscores as needed) when GLSL reserves it."""
    if not needs_rename(name):
        return name
    base = name.replace("__", "_u_") if "__" in name else name
    base = "h" + base if base.startswith(("gl_", "fx_")) else base
    candidate, number = base + "_", 1
    while candidate in taken or needs_rename(candidate):
        # A numbered suffix: more underscores would contain "__", which GLSL reserves too.
        candidate, number = f"{base}_{number}", number + 1
    return candidate
