#version 330 core

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
out vec2 v_TEXCOORD0;

void main()
{
    vec4 fx_position = a_POSITION0;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_TEXCOORD0 = a_TEXCOORD0;
}
