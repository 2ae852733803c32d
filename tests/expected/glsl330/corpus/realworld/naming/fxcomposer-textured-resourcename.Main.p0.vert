#version 330 core

float fx_normalize(float x) { return abs(x) > 0.0 || isnan(x) ? x / abs(x) : 0.0; }
vec2 fx_normalize(vec2 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec2(0.0); }
vec3 fx_normalize(vec3 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec3(0.0); }
vec4 fx_normalize(vec4 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec4(0.0); }

struct appdata
{
    vec3 Position;
    vec4 UV;
    vec4 Normal;
};
struct vertexOutput
{
    vec4 HPosition;
    vec2 UV;
    vec3 WorldNormal;
    vec3 WorldView;
};

uniform mat4 WorldITXf;
uniform mat4 WvpXf;
uniform mat4 WorldXf;
uniform mat4 ViewIXf;

layout(location = 0) in vec3 a_POSITION0;
layout(location = 1) in vec4 a_TEXCOORD0;
layout(location = 2) in vec4 a_NORMAL0;
out vec2 v_TEXCOORD0;
out vec3 v_TEXCOORD1;
out vec3 v_TEXCOORD2;

#line 71 0
vertexOutput std_VS(appdata IN)
{
#line 73 0
    vertexOutput OUT = vertexOutput(vec4(float(0.0)), vec2(float(0.0)), vec3(float(0.0)), vec3(float(0.0)));
#line 74 0
    vec4 Po = vec4(IN.Position.xyz, 1);
#line 75 0
    OUT.HPosition = WvpXf * Po;
#line 76 0
    OUT.WorldNormal = (WorldITXf * IN.Normal).xyz;
#line 77 0
    OUT.WorldView = fx_normalize(ViewIXf[3].xyz - (WorldXf * Po).xyz);
#line 78 0
    OUT.UV = IN.UV.xy;
#line 79 0
    return OUT;
}

void main()
{
    appdata fx_arg0;
    fx_arg0.Position = a_POSITION0;
    fx_arg0.UV = a_TEXCOORD0;
    fx_arg0.Normal = a_NORMAL0;
    vertexOutput fx_result = std_VS(fx_arg0);
    vec4 fx_position = fx_result.HPosition;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_TEXCOORD0 = fx_result.UV;
    v_TEXCOORD1 = fx_result.WorldNormal;
    v_TEXCOORD2 = fx_result.WorldView;
}
