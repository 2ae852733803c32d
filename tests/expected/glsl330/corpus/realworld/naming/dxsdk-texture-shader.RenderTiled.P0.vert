#version 330 core

struct VS_OUTPUT
{
    vec4 Position;
    vec2 Tex;
    vec3 Normal;
};

uniform mat4 g_mWorld;
uniform mat4 g_mWorldViewProjection;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec3 a_NORMAL0;
layout(location = 2) in vec2 a_TEXCOORD0;
out vec2 v_TEXCOORD0;
out vec3 v_TEXCOORD1;

#line 67 0
VS_OUTPUT TiledVS(vec4 vPos, vec3 vNormal, vec2 vTex)
{
#line 69 0
    VS_OUTPUT Output;
#line 70 0
    Output.Position = g_mWorldViewProjection * vPos;
#line 71 0
    Output.Normal = mat3(g_mWorld) * vNormal;
#line 72 0
    Output.Tex = vTex * vec2(2, 1);
#line 73 0
    return Output;
}

void main()
{
    vec4 fx_arg0;
    vec3 fx_arg1;
    vec2 fx_arg2;
    fx_arg0 = a_POSITION0;
    fx_arg1 = a_NORMAL0;
    fx_arg2 = a_TEXCOORD0;
    VS_OUTPUT fx_result = TiledVS(fx_arg0, fx_arg1, fx_arg2);
    vec4 fx_position = fx_result.Position;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_TEXCOORD0 = fx_result.Tex;
    v_TEXCOORD1 = fx_result.Normal;
}
