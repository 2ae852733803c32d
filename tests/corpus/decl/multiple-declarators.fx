// Several variables in one declaration, globals and locals, with and without initializers.
float4x4 World, View, Projection;
float FogStart = 10.0, FogEnd = 100.0;
float4 FogColor = float4(0.5, 0.5, 0.5, 1.0), ClearColor;

struct VSOutput
{
    float4 Position : POSITION0;
    float Depth : TEXCOORD0;
};

VSOutput MultiVS(float4 position : POSITION0)
{
    VSOutput output;
    float4 world = mul(position, World), view = mul(world, View);
    output.Position = mul(view, Projection);
    output.Depth = view.z;
    return output;
}

float4 MultiPS(float depth : TEXCOORD0) : COLOR0
{
    float near = FogStart, far = FogEnd, amount;
    amount = saturate((depth - near) / (far - near));
    return lerp(ClearColor, FogColor, amount);
}

technique Multi
{
    pass P0
    {
        VertexShader = compile vs_2_0 MultiVS();
        PixelShader = compile ps_2_0 MultiPS();
    }
}
