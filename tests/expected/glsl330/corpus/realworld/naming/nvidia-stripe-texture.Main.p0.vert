#version 330 core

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
};

uniform mat4 WorldITXf;
uniform mat4 WvpXf;
uniform float Repeats;

layout(location = 0) in vec3 a_POSITION0;
layout(location = 1) in vec4 a_TEXCOORD0;
layout(location = 2) in vec4 a_NORMAL0;
out vec2 v_TEXCOORD0;
out vec3 v_TEXCOORD1;

#line 89 0
vertexOutput stripes_VS(appdata IN)
{
#line 91 0
    vertexOutput OUT = vertexOutput(vec4(float(0.0)), vec2(float(0.0)), vec3(float(0.0)));
#line 92 0
    OUT.HPosition = WvpXf * vec4(IN.Position.xyz, 1);
#line 93 0
    OUT.WorldNormal = (WorldITXf * IN.Normal).xyz;
#line 94 0
    OUT.UV = vec2((IN.UV.x + IN.UV.y) * Repeats, 0.5);
#line 95 0
    return OUT;
}

void main()
{
    appdata fx_arg0;
    fx_arg0.Position = a_POSITION0;
    fx_arg0.UV = a_TEXCOORD0;
    fx_arg0.Normal = a_NORMAL0;
    vertexOutput fx_result = stripes_VS(fx_arg0);
    vec4 fx_position = fx_result.HPosition;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_TEXCOORD0 = fx_result.UV;
    v_TEXCOORD1 = fx_result.WorldNormal;
}
