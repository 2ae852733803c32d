// SampleLevel in a vertex shader, SampleBias and SampleGrad in a pixel shader.
float4x4 WorldViewProjection;
float Displacement = 0.1;

Texture2D HeightMap;
Texture2D ColorMap;
SamplerState PointClamp
{
    Filter = MIN_MAG_MIP_POINT;
    AddressU = Clamp;
    AddressV = Clamp;
};
SamplerState Trilinear
{
    Filter = MIN_MAG_MIP_LINEAR;
};

struct VSOutput
{
    float4 Position : SV_Position;
    float2 TexCoord : TEXCOORD0;
};

VSOutput MethodsVS(float4 position : POSITION0, float3 normal : NORMAL0, float2 texCoord : TEXCOORD0)
{
    VSOutput output;
    float height = HeightMap.SampleLevel(PointClamp, texCoord, 0).r;
    float4 displaced = float4(position.xyz + normal * height * Displacement, 1.0);
    output.Position = mul(displaced, WorldViewProjection);
    output.TexCoord = texCoord;
    return output;
}

float4 MethodsPS(VSOutput input) : SV_Target
{
    float4 biased = ColorMap.SampleBias(Trilinear, input.TexCoord, -1.0);
    float4 graded = ColorMap.SampleGrad(Trilinear, input.TexCoord,
                                        ddx(input.TexCoord) * 2.0, ddy(input.TexCoord) * 2.0);
    return lerp(biased, graded, 0.5);
}

technique10 Methods
{
    pass P0
    {
        VertexShader = compile vs_4_0 MethodsVS();
        PixelShader = compile ps_4_0 MethodsPS();
    }
}
