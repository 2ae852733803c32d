// glsl-port-normal-map.fx
//
// Normal mapping from a course's GLSL lab, ported with its snake-case
// "u_" uniforms kept: u_mvpMatrix, u_modelMatrix, u_lightPos, u_eyePos,
// and the two maps u_diffuseMap and u_normalMap. The tangent frame is
// built in the vertex shader and the light is taken into tangent space.

float4x4 u_mvpMatrix;
float4x4 u_modelMatrix;
float3 u_lightPos;
float3 u_eyePos;

float u_bumpiness = 1.0;

texture u_diffuseMap;
texture u_normalMap;

sampler2D s_diffuse = sampler_state
{
    Texture = <u_diffuseMap>;
    MinFilter = Linear;
    MagFilter = Linear;
    MipFilter = Linear;
    AddressU = Wrap;
    AddressV = Wrap;
};

sampler2D s_normal = sampler_state
{
    Texture = <u_normalMap>;
    MinFilter = Linear;
    MagFilter = Linear;
    MipFilter = Linear;
    AddressU = Wrap;
    AddressV = Wrap;
};

struct a_vertex
{
    float4 a_position : POSITION;
    float3 a_normal : NORMAL;
    float4 a_tangent : TANGENT;
    float2 a_texcoord : TEXCOORD0;
};

struct v_varyings
{
    float4 position : POSITION;
    float2 v_texcoord : TEXCOORD0;
    float3 v_lightTS : TEXCOORD1;
    float3 v_eyeTS : TEXCOORD2;
};

v_varyings vs_main(a_vertex IN)
{
    v_varyings OUT;
    float3 worldPos = mul(IN.a_position, u_modelMatrix).xyz;
    float3 n = normalize(mul(IN.a_normal, (float3x3)u_modelMatrix));
    float3 t = normalize(mul(IN.a_tangent.xyz, (float3x3)u_modelMatrix));
    float3 b = cross(n, t) * IN.a_tangent.w;
    float3x3 toTangent = float3x3(t, b, n);

    OUT.position = mul(IN.a_position, u_mvpMatrix);
    OUT.v_texcoord = IN.a_texcoord * float2(2, 1);
    OUT.v_lightTS = mul(toTangent, u_lightPos - worldPos);
    OUT.v_eyeTS = mul(toTangent, u_eyePos - worldPos);
    return OUT;
}

float4 ps_main(v_varyings IN) : COLOR0
{
    float3 n = tex2D(s_normal, IN.v_texcoord).xyz * 2 - 1;
    n = normalize(float3(n.xy * u_bumpiness, n.z));
    float3 l = normalize(IN.v_lightTS);
    float3 h = normalize(l + normalize(IN.v_eyeTS));

    float3 albedo = tex2D(s_diffuse, IN.v_texcoord).rgb;
    float diffuse = saturate(dot(n, l));
    float specular = pow(saturate(dot(n, h)), 24) * 0.4;
    return float4(albedo * (0.15 + diffuse) + specular, 1);
}

technique NormalMapped
{
    pass P0
    {
        VertexShader = compile vs_2_0 vs_main();
        PixelShader = compile ps_2_0 ps_main();
    }
}
