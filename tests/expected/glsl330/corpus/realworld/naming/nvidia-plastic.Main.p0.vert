#version 330 core

struct appdata
{
    vec3 Position;
    vec4 Normal;
};
struct vertexOutput
{
    vec4 HPosition;
    vec3 LightVec;
    vec3 WorldNormal;
    vec3 WorldView;
};

uniform mat4 WorldITXf;
uniform mat4 WvpXf;
uniform mat4 WorldXf;
uniform mat4 ViewIXf;
uniform vec3 Lamp0Pos;

layout(location = 0) in vec3 a_POSITION0;
layout(location = 1) in vec4 a_NORMAL0;
out vec3 v_TEXCOORD0;
out vec3 v_TEXCOORD1;
out vec3 v_TEXCOORD2;

#line 83 0
vertexOutput plastic_VS(appdata IN)
{
#line 85 0
    vertexOutput OUT = vertexOutput(vec4(float(0.0)), vec3(float(0.0)), vec3(float(0.0)), vec3(float(0.0)));
#line 86 0
    vec4 Po = vec4(IN.Position.xyz, 1);
#line 87 0
    vec3 Pw = (WorldXf * Po).xyz;
#line 88 0
    OUT.WorldNormal = (WorldITXf * IN.Normal).xyz;
#line 89 0
    OUT.LightVec = Lamp0Pos - Pw;
#line 90 0
    OUT.WorldView = ViewIXf[3].xyz - Pw;
#line 91 0
    OUT.HPosition = WvpXf * Po;
#line 92 0
    return OUT;
}

void main()
{
    appdata fx_arg0;
    fx_arg0.Position = a_POSITION0;
    fx_arg0.Normal = a_NORMAL0;
    vertexOutput fx_result = plastic_VS(fx_arg0);
    vec4 fx_position = fx_result.HPosition;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_TEXCOORD0 = fx_result.LightVec;
    v_TEXCOORD1 = fx_result.WorldNormal;
    v_TEXCOORD2 = fx_result.WorldView;
}
