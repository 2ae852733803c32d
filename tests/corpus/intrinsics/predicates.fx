// any, all, isnan, isinf and isfinite guarding a division.
float4x4 WorldViewProjection;
float4 Divisor = float4(1.0, 0.0, 2.0, 4.0);

float4 PredVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 PredPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    float4 q = float4(texCoord, 1.0, 1.0) / Divisor;
    bool4 bad = isnan(q) || isinf(q);
    float4 safe = bad ? 0.0 : q;
    bool finite = all(isfinite(q));
    bool anyLarge = any(safe > 0.75);
    return float4(safe.rgb, finite ? 1.0 : (anyLarge ? 0.5 : 0.25));
}

technique Predicates
{
    pass P0
    {
        VertexShader = compile vs_3_0 PredVS();
        PixelShader = compile ps_3_0 PredPS();
    }
}
