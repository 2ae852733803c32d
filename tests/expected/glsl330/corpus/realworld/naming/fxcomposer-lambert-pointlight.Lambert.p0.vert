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
    vec3 LightVec;
    vec3 WorldView;
};

uniform mat4 WorldViewProj;
uniform mat4 WorldIT;
uniform mat4 World;
uniform mat4 ViewInverse;
uniform vec3 LightPos;

layout(location = 0) in vec3 a_POSITION0;
layout(location = 1) in vec4 a_NORMAL0;
out vec3 v_TEXCOORD0;
out vec3 v_TEXCOORD1;
out vec3 v_TEXCOORD2;

#line 74 0
vertexOutput lambertVS(appdata IN)
{
#line 76 0
    vertexOutput OUT;
#line 77 0
    vec4 Po = vec4(IN.Position.xyz, 1.0);
#line 78 0
    vec3 Pw = (World * Po).xyz;
#line 79 0
    OUT.HPosition = WorldViewProj * Po;
#line 80 0
    OUT.WorldNormal = (WorldIT * IN.Normal).xyz;
#line 81 0
    OUT.LightVec = LightPos - Pw;
#line 82 0
    OUT.WorldView = ViewInverse[3].xyz - Pw;
#line 83 0
    return OUT;
}

void main()
{
    appdata fx_arg0;
    fx_arg0.Position = a_POSITION0;
    fx_arg0.Normal = a_NORMAL0;
    vertexOutput fx_result = lambertVS(fx_arg0);
    vec4 fx_position = fx_result.HPosition;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_TEXCOORD0 = fx_result.WorldNormal;
    v_TEXCOORD1 = fx_result.LightVec;
    v_TEXCOORD2 = fx_result.WorldView;
}
