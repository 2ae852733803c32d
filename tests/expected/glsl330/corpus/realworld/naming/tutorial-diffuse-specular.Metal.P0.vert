#version 330 core

struct VS_OUTPUT
{
    vec4 Pos;
    vec3 Normal;
    vec3 ToEye;
};

uniform mat4 matWorldViewProj;
uniform mat4 matWorld;
uniform vec4 vecEye;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec3 a_NORMAL0;
out vec3 v_TEXCOORD0;
out vec3 v_TEXCOORD1;

#line 26 0
VS_OUTPUT VS_Metal(vec4 Pos, vec3 Normal)
{
#line 28 0
    VS_OUTPUT Out;
#line 29 0
    vec3 WorldPos = (matWorld * Pos).xyz;
#line 30 0
    Out.Pos = matWorldViewProj * Pos;
#line 31 0
    Out.Normal = mat3(matWorld) * Normal;
#line 32 0
    Out.ToEye = vecEye.xyz - WorldPos;
#line 33 0
    return Out;
}

void main()
{
    vec4 fx_arg0;
    vec3 fx_arg1;
    fx_arg0 = a_POSITION0;
    fx_arg1 = a_NORMAL0;
    VS_OUTPUT fx_result = VS_Metal(fx_arg0, fx_arg1);
    vec4 fx_position = fx_result.Pos;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_TEXCOORD0 = fx_result.Normal;
    v_TEXCOORD1 = fx_result.ToEye;
}
