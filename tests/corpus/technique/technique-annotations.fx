// Annotations on techniques and passes, as tools of the era read them.
float4x4 WorldViewProjection;

float4 AnnotVS(float4 position : POSITION0) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 AnnotPS() : COLOR0 { return float4(0.9, 0.9, 0.2, 1.0); }

technique Highlight
<
    string Script = "Pass=P0;";
    string Group = "Debug";
    int Priority = 2;
    float Version = 1.1;
    bool Visible = true;
>
{
    pass P0 < string Script = "Draw=geometry;"; float4 Clear = { 0.0, 0.0, 0.0, 1.0 }; >
    {
        VertexShader = compile vs_2_0 AnnotVS();
        PixelShader = compile ps_2_0 AnnotPS();
    }
}
