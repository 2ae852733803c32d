#version 330 core

uniform mat4 g_mWorld;
uniform mat4 g_mWorldViewProjection;
uniform vec3 g_vEyePt;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec3 a_NORMAL0;
layout(location = 2) in vec2 a_TEXCOORD0;
out vec2 v_TEXCOORD0;
out vec3 v_TEXCOORD1;
out vec3 v_TEXCOORD2;

#line 43 0
void EnvMapVS(vec4 vPos, vec3 vNormal, vec2 vTex, out vec4 oPos, out vec2 oTex, out vec3 oNormal, out vec3 oToEye)
{
#line 51 0
    oPos = g_mWorldViewProjection * vPos;
#line 52 0
    oTex = vTex;
#line 53 0
    oNormal = mat3(g_mWorld) * vNormal;
#line 54 0
    oToEye = g_vEyePt - (g_mWorld * vPos).xyz;
}

void main()
{
    vec4 fx_arg0;
    vec3 fx_arg1;
    vec2 fx_arg2;
    vec4 fx_arg3;
    vec2 fx_arg4;
    vec3 fx_arg5;
    vec3 fx_arg6;
    fx_arg0 = a_POSITION0;
    fx_arg1 = a_NORMAL0;
    fx_arg2 = a_TEXCOORD0;
    EnvMapVS(fx_arg0, fx_arg1, fx_arg2, fx_arg3, fx_arg4, fx_arg5, fx_arg6);
    vec4 fx_position = fx_arg3;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_TEXCOORD0 = fx_arg4;
    v_TEXCOORD1 = fx_arg5;
    v_TEXCOORD2 = fx_arg6;
}
