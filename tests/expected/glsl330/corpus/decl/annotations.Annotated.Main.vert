#version 330 core

uniform mat4 WorldViewProjection;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
layout(location = 2) in vec3 a_TEXCOORD1;
out vec2 v_TEXCOORD0;
out vec3 v_TEXCOORD1;

#line 27 0
vec4 AnnotatedVS(vec4 position, inout vec2 texCoord, inout vec3 normal)
{
#line 30 0
    return WorldViewProjection * position;
}

void main()
{
    vec4 fx_arg0;
    vec2 fx_arg1;
    vec3 fx_arg2;
    fx_arg0 = a_POSITION0;
    fx_arg1 = a_TEXCOORD0;
    fx_arg2 = a_TEXCOORD1;
    vec4 fx_result = AnnotatedVS(fx_arg0, fx_arg1, fx_arg2);
    vec4 fx_position = fx_result;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_TEXCOORD0 = fx_arg1;
    v_TEXCOORD1 = fx_arg2;
}
