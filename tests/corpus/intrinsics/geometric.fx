// dot, cross, normalize, length, distance, reflect, refract and faceforward.
float4x4 WorldViewProjection;
float3 LightPosition = float3(2.0, 4.0, -3.0);
float RefractionIndex = 0.66;

struct VSOutput
{
    float4 Position : POSITION0;
    float3 Normal : TEXCOORD0;
    float3 Tangent : TEXCOORD1;
    float3 WorldPosition : TEXCOORD2;
};

VSOutput GeoVS(float4 position : POSITION0, float3 normal : NORMAL0, float3 tangent : TANGENT0)
{
    VSOutput output;
    output.Position = mul(position, WorldViewProjection);
    output.Normal = normal;
    output.Tangent = tangent;
    output.WorldPosition = position.xyz;
    return output;
}

float4 GeoPS(VSOutput input) : COLOR0
{
    float3 n = normalize(input.Normal);
    float3 t = normalize(input.Tangent);
    float3 b = cross(n, t);
    float3 toLight = LightPosition - input.WorldPosition;
    float attenuation = 1.0 / (1.0 + length(toLight) + distance(LightPosition, input.WorldPosition));
    float3 l = normalize(toLight);
    float3 r = reflect(-l, n);
    float3 refracted = refract(-l, n, RefractionIndex);
    float3 facing = faceforward(n, -l, n);
    float lit = saturate(dot(n, l)) * attenuation;
    return float4(lit + abs(b) * 0.1 + r * 0.1 + refracted * 0.1 + facing * 0.1, 1.0);
}

technique Geometric
{
    pass P0
    {
        VertexShader = compile vs_3_0 GeoVS();
        PixelShader = compile ps_3_0 GeoPS();
    }
}
