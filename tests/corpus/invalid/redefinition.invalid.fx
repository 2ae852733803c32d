// The same parameter declared twice.
float4x4 WorldViewProjection;
float4 Tint = float4(1.0, 0.0, 0.0, 1.0);
float4 Tint = float4(0.0, 1.0, 0.0, 1.0);

float4 RedefVS(float4 position : POSITION0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 RedefPS() : COLOR0
{
    return Tint;
}

technique Redefined
{
    pass P0
    {
        VertexShader = compile vs_2_0 RedefVS();
        PixelShader = compile ps_2_0 RedefPS();
    }
}
