#version 330 core

uniform mat4 WorldRows;
uniform mat4 ViewProjectionColumns;
uniform mat3x4 Skin;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec3 a_NORMAL0;
out vec3 v_TEXCOORD0;

#line 6 0
vec4 MajorVS(vec4 position, vec3 normal, out vec3 outNormal)
{
#line 9 0
    mat3 rotation = mat3(WorldRows);
#line 10 0
    outNormal = rotation * normal + (position * Skin).xyz * vec3(0.0);
#line 11 0
    return ViewProjectionColumns * (WorldRows * position);
}

void main()
{
    vec4 fx_arg0;
    vec3 fx_arg1;
    vec3 fx_arg2;
    fx_arg0 = a_POSITION0;
    fx_arg1 = a_NORMAL0;
    vec4 fx_result = MajorVS(fx_arg0, fx_arg1, fx_arg2);
    vec4 fx_position = fx_result;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_TEXCOORD0 = fx_arg2;
}
