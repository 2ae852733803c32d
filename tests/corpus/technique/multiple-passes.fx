// A technique of three passes: a base pass, an additive glow and an outline.
float4x4 WorldViewProjection;
float4 BaseColor = float4(0.3, 0.3, 0.35, 1.0);
float4 GlowColor = float4(0.2, 0.6, 1.0, 1.0);
float OutlineWidth = 0.02;

float4 BaseVS(float4 position : POSITION0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 OutlineVS(float4 position : POSITION0, float3 normal : NORMAL0) : POSITION0
{
    return mul(float4(position.xyz + normal * OutlineWidth, 1.0), WorldViewProjection);
}

float4 BasePS() : COLOR0 { return BaseColor; }
float4 GlowPS() : COLOR0 { return GlowColor * 0.5; }
float4 OutlinePS() : COLOR0 { return float4(0.0, 0.0, 0.0, 1.0); }

technique Layered
{
    pass Base
    {
        VertexShader = compile vs_2_0 BaseVS();
        PixelShader = compile ps_2_0 BasePS();
    }
    pass Glow
    {
        AlphaBlendEnable = true;
        SrcBlend = One;
        DestBlend = One;
        ZWriteEnable = false;
        VertexShader = compile vs_2_0 BaseVS();
        PixelShader = compile ps_2_0 GlowPS();
    }
    pass Outline
    {
        CullMode = CW;
        VertexShader = compile vs_2_0 OutlineVS();
        PixelShader = compile ps_2_0 OutlinePS();
    }
}
