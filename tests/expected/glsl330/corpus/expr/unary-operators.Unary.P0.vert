#version 330 core

uniform mat4 WorldViewProjection;
uniform mat3 NormalMatrix;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec3 a_NORMAL0;
out vec3 v_TEXCOORD0;

#line 6 0
vec4 UnaryVS(vec4 position, vec3 normal, out vec3 outNormal)
{
#line 9 0
    outNormal = -normal * -NormalMatrix;
#line 10 0
    return WorldViewProjection * position;
}

void main()
{
    vec4 fx_arg0;
    vec3 fx_arg1;
    vec3 fx_arg2;
    fx_arg0 = a_POSITION0;
    fx_arg1 = a_NORMAL0;
    vec4 fx_result = UnaryVS(fx_arg0, fx_arg1, fx_arg2);
    vec4 fx_position = fx_result;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_TEXCOORD0 = fx_arg2;
}
