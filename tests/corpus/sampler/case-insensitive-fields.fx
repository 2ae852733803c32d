// Sampler field names and values in any letter case, as D3D9 accepted them.
float4x4 WorldViewProjection;
texture2D Diffuse;

sampler2D DiffuseSampler = sampler_state
{
    texture = <Diffuse>;
    minfilter = LINEAR;
    MAGFILTER = linear;
    mipFilter = POINT;
    addressu = CLAMP;
    ADDRESSV = wrap;
};

float4 CaseVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 CasePS(float2 texCoord : TEXCOORD0) : COLOR0
{
    return tex2D(DiffuseSampler, texCoord);
}

technique Case
{
    pass P0
    {
        VertexShader = compile vs_2_0 CaseVS();
        PixelShader = compile ps_2_0 CasePS();
    }
}
