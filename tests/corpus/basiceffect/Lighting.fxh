// Lighting.fxh -- Blinn-Phong with up to three directional lights.
#ifndef BASIC_LIGHTING_FXH
#define BASIC_LIGHTING_FXH

#include "Parameters.fxh"

struct ColorPair
{
    float3 Diffuse;
    float3 Specular;
};

// `toEye` points from the surface to the eye; `numLights` is a compile-time constant.
ColorPair ComputeLights(float3 toEye, float3 worldNormal, uniform int numLights)
{
    ColorPair result;
    result.Diffuse = AmbientLightColor;
    result.Specular = 0;

    [unroll]
    for (int i = 0; i < numLights; i++)
    {
        float3 toLight = -LightDirections[i];
        float3 halfVector = normalize(toLight + toEye);
        float ndotl = dot(worldNormal, toLight);
        float ndoth = dot(worldNormal, halfVector);
        float facing = step(0.0, ndotl);
        result.Diffuse += LightDiffuseColors[i] * max(ndotl, 0.0);
        result.Specular += LightSpecularColors[i] * pow(max(ndoth, 0.0001), SpecularPower) * facing;
    }

    result.Diffuse = result.Diffuse * DiffuseColor.rgb + EmissiveColor;
    result.Specular *= SpecularColor;
    return result;
}

#endif // BASIC_LIGHTING_FXH
