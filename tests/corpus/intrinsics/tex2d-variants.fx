// tex2D and its proj, bias, grad and lod forms in a pixel shader.
float4x4 WorldViewProjection;
texture2D Diffuse;
sampler2D DiffuseSampler = sampler_state { Texture = <Diffuse>; MipFilter = Linear; };

struct VSOutput
{
    float4 Position : POSITION0;
    float2 TexCoord : TEXCOORD0;
    float4 Projected : TEXCOORD1;
};

VSOutput TexVS(float4 position : POSITION0, float2 texCoord : TEXCOORD0)
{
    VSOutput output;
    output.Position = mul(position, WorldViewProjection);
    output.TexCoord = texCoord;
    output.Projected = output.Position;
    return output;
}

float4 TexPS(float2 texCoord : TEXCOORD0, float4 projected : TEXCOORD1) : COLOR0
{
    float4 plain = tex2D(DiffuseSampler, texCoord);
    float4 proj = tex2Dproj(DiffuseSampler, projected);
    float4 biased = tex2Dbias(DiffuseSampler, float4(texCoord, 0.0, 1.5));
    float4 graded = tex2Dgrad(DiffuseSampler, texCoord, ddx(texCoord), ddy(texCoord));
    float4 level = tex2Dlod(DiffuseSampler, float4(texCoord, 0.0, 2.0));
    float4 derivs = tex2D(DiffuseSampler, texCoord, ddx(texCoord) * 0.5, ddy(texCoord) * 0.5);
    return (plain + proj + biased + graded + level + derivs) / 6.0;
}

technique Variants
{
    pass P0
    {
        VertexShader = compile vs_3_0 TexVS();
        PixelShader = compile ps_3_0 TexPS();
    }
}
