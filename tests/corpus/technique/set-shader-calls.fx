// The fx_4_0 way of binding shaders: SetVertexShader(CompileShader(...)) and SetGeometryShader(NULL).
float4x4 WorldViewProjection;

float4 CallVS(float4 position : POSITION0) : SV_Position
{
    return mul(position, WorldViewProjection);
}

float4 CallPS() : SV_Target
{
    return float4(1.0, 0.5, 0.0, 1.0);
}

technique10 Calls
{
    pass P0
    {
        SetVertexShader(CompileShader(vs_4_0, CallVS()));
        SetGeometryShader(NULL);
        SetPixelShader(CompileShader(ps_4_0, CallPS()));
    }
}
