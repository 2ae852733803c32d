// clip() with a scalar and with a vector argument, as alpha-test effects use it.
float4x4 WorldViewProjection;
texture2D Foliage;
sampler2D FoliageSampler = sampler_state { Texture = <Foliage>; };
float AlphaCutoff = 0.5;
float4 ClipPlane = float4(0.0, 1.0, 0.0, 0.0);

struct VSOutput
{
    float4 Position : POSITION0;
    float2 TexCoord : TEXCOORD0;
    float PlaneDistance : TEXCOORD1;
};

VSOutput ClipVS(float4 position : POSITION0, float2 texCoord : TEXCOORD0)
{
    VSOutput output;
    output.Position = mul(position, WorldViewProjection);
    output.TexCoord = texCoord;
    output.PlaneDistance = dot(position, ClipPlane);
    return output;
}

float4 ClipPS(float2 texCoord : TEXCOORD0, float planeDistance : TEXCOORD1) : COLOR0
{
    float4 color = tex2D(FoliageSampler, texCoord);
    clip(color.a - AlphaCutoff);
    clip(float3(planeDistance, texCoord) + 0.001);
    return color;
}

technique Clipped
{
    pass P0
    {
        VertexShader = compile vs_2_0 ClipVS();
        PixelShader = compile ps_2_0 ClipPS();
    }
}
