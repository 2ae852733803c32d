// Annotations of every value type on parameters, a texture, a technique and a pass.
float4x4 WorldViewProjection < string UIWidget = "None"; >;

float Exposure
<
    string UIName = "Exposure";
    string UIWidget = "Slider";
    float UIMin = 0.0;
    float UIMax = 4.0;
    float UIStep = 0.05;
    int Precision = 2;
    bool Hidden = false;
> = 1.0;

float3 LightDirection
<
    string Space = "World";
    float3 Default = { 0.0, -1.0, 0.0 };
    float4 Swatch = float4(1.0, 1.0, 1.0, 1.0);
    half Weight = 0.5;
    uint Slot = 3;
> = { 0.577, -0.577, -0.577 };

texture2D Albedo < string ResourceName = "albedo.png"; string ResourceType = "2D"; >;
sampler2D AlbedoSampler = sampler_state { Texture = <Albedo>; };

float4 AnnotatedVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0,
                   inout float3 normal : TEXCOORD1) : POSITION0
{
    return mul(position, WorldViewProjection);
}

float4 AnnotatedPS(float2 texCoord : TEXCOORD0, float3 normal : TEXCOORD1) : COLOR0
{
    float diffuse = saturate(dot(normalize(normal), -LightDirection));
    return tex2D(AlbedoSampler, texCoord) * diffuse * Exposure;
}

technique Annotated < string Description = "Lit and exposed"; int Order = 1; bool Default = true; >
{
    pass Main < string Purpose = "colour"; float Weight = 1.0; >
    {
        VertexShader = compile vs_2_0 AnnotatedVS();
        PixelShader = compile ps_2_0 AnnotatedPS();
    }
}
