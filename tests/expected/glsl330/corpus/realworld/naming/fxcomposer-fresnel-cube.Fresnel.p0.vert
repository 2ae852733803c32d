#version 330 core

struct appdata
{
    vec3 Position;
    vec4 Normal;
};
struct vertexOutput
{
    vec4 HPosition;
    vec3 WorldNormal;
    vec3 WorldView;
};

uniform mat4 WorldITXf;
uniform mat4 WvpXf;
uniform mat4 WorldXf;
uniform mat4 ViewIXf;

layout(location = 0) in vec3 a_POSITION0;
layout(location = 1) in vec4 a_NORMAL0;
out vec3 v_TEXCOORD0;
out vec3 v_TEXCOORD1;

#line 64 0
vertexOutput fresnelVS(appdata IN)
{
#line 66 0
    vertexOutput OUT;
#line 67 0
    vec4 Po = vec4(IN.Position.xyz, 1);
#line 68 0
    OUT.HPosition = WvpXf * Po;
#line 69 0
    OUT.WorldNormal = (WorldITXf * IN.Normal).xyz;
#line 70 0
    OUT.WorldView = ViewIXf[3].xyz - (WorldXf * Po).xyz;
#line 71 0
    return OUT;
}

void main()
{
    appdata fx_arg0;
    fx_arg0.Position = a_POSITION0;
    fx_arg0.Normal = a_NORMAL0;
    vertexOutput fx_result = fresnelVS(fx_arg0);
    vec4 fx_position = fx_result.HPosition;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_TEXCOORD0 = fx_result.WorldNormal;
    v_TEXCOORD1 = fx_result.WorldView;
}
