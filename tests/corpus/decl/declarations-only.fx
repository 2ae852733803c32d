// A parameter library with no technique: declarations and helper functions only.
float4x4 World : WORLD;
float4x4 View : VIEW;
float4x4 Projection : PROJECTION;
float3 EyePosition;
float SpecularPower = 16.0;

struct DirectionalLight
{
    float3 Direction;
    float3 DiffuseColor;
    float3 SpecularColor;
};

float3 BlinnPhong(DirectionalLight light, float3 normal, float3 toEye)
{
    float3 halfVector = normalize(toEye - light.Direction);
    float diffuse = saturate(dot(normal, -light.Direction));
    float specular = pow(saturate(dot(normal, halfVector)), SpecularPower);
    return light.DiffuseColor * diffuse + light.SpecularColor * specular * (diffuse > 0);
}
