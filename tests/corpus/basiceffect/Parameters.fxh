// Parameters.fxh -- the parameters every member of the family shares, named as XNA names them.
#ifndef BASIC_PARAMETERS_FXH
#define BASIC_PARAMETERS_FXH

#include "Macros.fxh"

DECLARE_TEXTURE(Texture, 0);

float4 DiffuseColor = float4(1.0, 1.0, 1.0, 1.0);
float3 EmissiveColor = float3(0.0, 0.0, 0.0);
float3 SpecularColor = float3(1.0, 1.0, 1.0);
float SpecularPower = 16.0;
float3 AmbientLightColor = float3(0.05333, 0.09882, 0.18196);

float3 LightDirections[3];
float3 LightDiffuseColors[3];
float3 LightSpecularColors[3];

float3 EyePosition;
float3 FogColor PS_REGISTER(c1);
float4 FogVector VS_REGISTER(c14);

float4x4 World VS_REGISTER(c16);
float3x3 WorldInverseTranspose VS_REGISTER(c20);
float4x4 WorldViewProj VS_REGISTER(c24);

#endif // BASIC_PARAMETERS_FXH
