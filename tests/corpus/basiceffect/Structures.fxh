// Structures.fxh -- vertex inputs, vertex outputs and pixel inputs of the family.
#ifndef BASIC_STRUCTURES_FXH
#define BASIC_STRUCTURES_FXH

#include "Macros.fxh"

struct VSInput
{
    float4 Position : POSITION0;
};

struct VSInputVc
{
    float4 Position : POSITION0;
    float4 Color : COLOR0;
};

struct VSInputTx
{
    float4 Position : POSITION0;
    float2 TexCoord : TEXCOORD0;
};

struct VSInputNm
{
    float4 Position : POSITION0;
    float3 Normal : NORMAL0;
};

struct VSInputNmTx
{
    float4 Position : POSITION0;
    float3 Normal : NORMAL0;
    float2 TexCoord : TEXCOORD0;
};

// Vertex lighting and unlit: colours computed per vertex.
struct VSOutput
{
    float4 PositionPS : POSITION_OUT;
    float4 Diffuse : COLOR0;
    float3 Specular : COLOR1;
    float FogFactor : TEXCOORD3;
};

struct VSOutputTx
{
    float4 PositionPS : POSITION_OUT;
    float4 Diffuse : COLOR0;
    float3 Specular : COLOR1;
    float FogFactor : TEXCOORD3;
    float2 TexCoord : TEXCOORD0;
};

// Pixel lighting: world-space position and normal interpolated to the pixel shader.
struct VSOutputPixel
{
    float4 PositionPS : POSITION_OUT;
    float3 PositionWS : TEXCOORD1;
    float3 NormalWS : TEXCOORD2;
    float FogFactor : TEXCOORD3;
    float4 Diffuse : COLOR0;
};

struct VSOutputPixelTx
{
    float4 PositionPS : POSITION_OUT;
    float3 PositionWS : TEXCOORD1;
    float3 NormalWS : TEXCOORD2;
    float FogFactor : TEXCOORD3;
    float4 Diffuse : COLOR0;
    float2 TexCoord : TEXCOORD0;
};

// Pixel-shader inputs leave out the clip-space position.
struct PSInput
{
    float4 Diffuse : COLOR0;
    float3 Specular : COLOR1;
    float FogFactor : TEXCOORD3;
};

struct PSInputTx
{
    float4 Diffuse : COLOR0;
    float3 Specular : COLOR1;
    float FogFactor : TEXCOORD3;
    float2 TexCoord : TEXCOORD0;
};

struct PSInputPixel
{
    float3 PositionWS : TEXCOORD1;
    float3 NormalWS : TEXCOORD2;
    float FogFactor : TEXCOORD3;
    float4 Diffuse : COLOR0;
};

struct PSInputPixelTx
{
    float3 PositionWS : TEXCOORD1;
    float3 NormalWS : TEXCOORD2;
    float FogFactor : TEXCOORD3;
    float4 Diffuse : COLOR0;
    float2 TexCoord : TEXCOORD0;
};

#endif // BASIC_STRUCTURES_FXH
