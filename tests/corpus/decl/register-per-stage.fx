// One parameter bound to different registers for the vertex and the pixel stage.
float4x4 WorldViewProjection : register(vs, c0);
float4 DiffuseColor : register(vs, c4) : register(ps, c0);

float4 StageVS(float4 position : POSITION0, out float4 color : COLOR0) : POSITION0
{
    color = DiffuseColor;
    return mul(position, WorldViewProjection);
}

float4 StagePS(float4 color : COLOR0) : COLOR0
{
    return color * DiffuseColor.a;
}

technique PerStage
{
    pass P0
    {
        VertexShader = compile vs_2_0 StageVS();
        PixelShader = compile ps_2_0 StagePS();
    }
}
