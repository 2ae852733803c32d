// Effect keywords in other letter cases: Technique, Pass, vertexshader, PIXELSHADER.
float4x4 WorldViewProjection;

float4 CaseVS(float4 position : POSITION0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 CasePS() : COLOR0 { return float4(0.4, 0.1, 0.6, 1.0); }

Technique Mixed
{
    Pass First
    {
        vertexshader = compile vs_2_0 CaseVS();
        PIXELSHADER = compile ps_2_0 CasePS();
    }
}
