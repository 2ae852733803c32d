// Common.fxh -- fog and the per-vertex bookkeeping every vertex shader of the family does.
#ifndef BASIC_COMMON_FXH
#define BASIC_COMMON_FXH

#include "Parameters.fxh"

// FogVector holds the fog plane in object space, pre-scaled so that the dot product with the
// position is 0 at FogStart and 1 at FogEnd (all zero when fog is off).
float ComputeFogFactor(float4 position)
{
    return saturate(dot(position, FogVector));
}

void ApplyFog(inout float4 color, float fogFactor)
{
    color.rgb = lerp(color.rgb, FogColor * color.a, fogFactor);
}

void AddSpecular(inout float4 color, float3 specular)
{
    color.rgb += specular * color.a;
}

// Copies the position, fog and default colours into any VSOutput-like `output`.
#define SET_COMMON_OUTPUT(output, position)                       \
    output.PositionPS = mul(position, WorldViewProj);             \
    output.FogFactor = ComputeFogFactor(position);                \
    output.Diffuse = DiffuseColor

#endif // BASIC_COMMON_FXH
