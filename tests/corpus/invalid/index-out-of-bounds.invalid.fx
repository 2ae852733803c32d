// A constant index past the end of a three-element array.
float4x4 WorldViewProjection;
float Weights[3] = { 0.25, 0.5, 0.25 };

float4 BoundsVS(float4 position : POSITION0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 BoundsPS() : COLOR0
{
    float w = Weights[0] + Weights[1] + Weights[3];
    return float4(w, w, w, 1.0);
}

technique Bounds
{
    pass P0
    {
        VertexShader = compile vs_2_0 BoundsVS();
        PixelShader = compile ps_2_0 BoundsPS();
    }
}
