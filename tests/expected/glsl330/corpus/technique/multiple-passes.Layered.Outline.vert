#version 330 core

uniform mat4 WorldViewProjection;
uniform float OutlineWidth;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec3 a_NORMAL0;

#line 12 0
vec4 OutlineVS(vec4 position, vec3 normal)
{
#line 14 0
    return WorldViewProjection * vec4(position.xyz + normal * vec3(OutlineWidth), 1.0);
}

void main()
{
    vec4 fx_arg0;
    vec3 fx_arg1;
    fx_arg0 = a_POSITION0;
    fx_arg1 = a_NORMAL0;
    vec4 fx_result = OutlineVS(fx_arg0, fx_arg1);
    vec4 fx_position = fx_result;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
}
