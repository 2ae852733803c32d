#version 330 core

struct appdata
{
    vec3 Position;
    vec4 UV;
    vec4 Normal;
    vec4 Tangent;
    vec4 Binormal;
};
struct vertexOutput
{
    vec4 HPosition;
    vec2 UV;
    vec3 WorldNormal;
    vec3 WorldTangent;
    vec3 WorldBinormal;
    vec3 WorldView;
};

uniform mat4 WorldITXf;
uniform mat4 WvpXf;
uniform mat4 WorldXf;
uniform mat4 ViewIXf;

layout(location = 0) in vec3 a_POSITION0;
layout(location = 1) in vec4 a_TEXCOORD0;
layout(location = 2) in vec4 a_NORMAL0;
layout(location = 3) in vec4 a_TANGENT0;
layout(location = 4) in vec4 a_BINORMAL0;
out vec2 v_TEXCOORD0;
out vec3 v_TEXCOORD1;
out vec3 v_TEXCOORD2;
out vec3 v_TEXCOORD3;
out vec3 v_TEXCOORD4;

#line 100 0
vertexOutput bumpReflect_VS(appdata IN)
{
#line 102 0
    vertexOutput OUT = vertexOutput(vec4(float(0.0)), vec2(float(0.0)), vec3(float(0.0)), vec3(float(0.0)), vec3(float(0.0)), vec3(float(0.0)));
#line 103 0
    vec4 Po = vec4(IN.Position.xyz, 1);
#line 104 0
    OUT.WorldNormal = (WorldITXf * IN.Normal).xyz;
#line 105 0
    OUT.WorldTangent = (WorldITXf * IN.Tangent).xyz;
#line 106 0
    OUT.WorldBinormal = (WorldITXf * IN.Binormal).xyz;
#line 107 0
    OUT.WorldView = ViewIXf[3].xyz - (WorldXf * Po).xyz;
#line 108 0
    OUT.UV = IN.UV.xy * vec2(2);
#line 109 0
    OUT.HPosition = WvpXf * Po;
#line 110 0
    return OUT;
}

void main()
{
    appdata fx_arg0;
    fx_arg0.Position = a_POSITION0;
    fx_arg0.UV = a_TEXCOORD0;
    fx_arg0.Normal = a_NORMAL0;
    fx_arg0.Tangent = a_TANGENT0;
    fx_arg0.Binormal = a_BINORMAL0;
    vertexOutput fx_result = bumpReflect_VS(fx_arg0);
    vec4 fx_position = fx_result.HPosition;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_TEXCOORD0 = fx_result.UV;
    v_TEXCOORD1 = fx_result.WorldNormal;
    v_TEXCOORD2 = fx_result.WorldTangent;
    v_TEXCOORD3 = fx_result.WorldBinormal;
    v_TEXCOORD4 = fx_result.WorldView;
}
