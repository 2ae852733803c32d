// glsl-port-phong.fx
//
// Week 4 of a graphics course whose labs were first written in GLSL and then
// ported to XNA for the games module. The port kept the OpenGL names: one
// uniform per matrix (model, view, projection), the lamp and the viewer in
// world space, the object's colour as a uniform. Only the mul() order and
// the semantics are new.

uniform float4x4 model;
uniform float4x4 view;
uniform float4x4 projection;

uniform float3 lightPos;
uniform float3 viewPos;
uniform float3 lightColor;
uniform float3 objectColor;

static const float ambientStrength = 0.1;
static const float specularStrength = 0.5;

struct VertexIn
{
    float3 aPos : POSITION;
    float3 aNormal : NORMAL;
};

struct VertexOut
{
    float4 Position : POSITION;
    float3 FragPos : TEXCOORD0;
    float3 Normal : TEXCOORD1;
};

VertexOut vert(VertexIn v)
{
    VertexOut o;
    float4 world = mul(float4(v.aPos, 1.0), model);
    o.FragPos = world.xyz;
    // The port's shortcut: no uniform scale in the labs, so the model matrix
    // turns normals correctly without its inverse transpose.
    o.Normal = mul(v.aNormal, (float3x3)model);
    o.Position = mul(mul(world, view), projection);
    return o;
}

float4 frag(VertexOut i) : COLOR0
{
    float3 ambient = ambientStrength * lightColor;

    float3 norm = normalize(i.Normal);
    float3 lightDir = normalize(lightPos - i.FragPos);
    float diff = max(dot(norm, lightDir), 0.0);
    float3 diffuse = diff * lightColor;

    float3 viewDir = normalize(viewPos - i.FragPos);
    float3 reflectDir = reflect(-lightDir, norm);
    float spec = pow(max(dot(viewDir, reflectDir), 0.0), 32);
    float3 specular = specularStrength * spec * lightColor;

    return float4((ambient + diffuse + specular) * objectColor, 1.0);
}

technique Phong
{
    pass P0
    {
        VertexShader = compile vs_2_0 vert();
        PixelShader = compile ps_2_0 frag();
    }
}
