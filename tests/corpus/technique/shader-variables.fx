// Shader variables: a VertexShader and an array of PixelShaders, named by the passes as (v), <v> and (a[i]).
float4x4 WVP;
float4 VS(float4 p : POSITION0, uniform float s) : POSITION0 { return mul(p, WVP) * s; }
float4 PS(uniform float4 c) : COLOR0 { return c; }
VertexShader MainVS = compile vs_2_0 VS(1.0);
PixelShader Shaders[2] = { compile ps_2_0 PS(float4(1, 0, 0, 1)), compile ps_2_0 PS(float4(0, 1, 0, 1)) };
technique T
{
    pass P0 { VertexShader = (MainVS); PixelShader = (Shaders[1]); }
    pass P1 { VertexShader = <MainVS>; PixelShader = (Shaders[0]); }
}
