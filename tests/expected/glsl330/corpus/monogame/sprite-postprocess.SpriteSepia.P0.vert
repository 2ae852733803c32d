#version 330 core

uniform mat4 MatrixTransform;

layout(location = 0) in vec4 a_COLOR0;
layout(location = 1) in vec2 a_TEXCOORD0;
layout(location = 2) in vec4 a_POSITION0;
out vec4 v_COLOR0;
out vec2 v_TEXCOORD0;

#line 21 0
void SpriteVertexShader(inout vec4 color, inout vec2 texCoord, inout vec4 position)
{
#line 25 0
    position = MatrixTransform * position;
}

void main()
{
    vec4 fx_arg0;
    vec2 fx_arg1;
    vec4 fx_arg2;
    fx_arg0 = a_COLOR0;
    fx_arg1 = a_TEXCOORD0;
    fx_arg2 = a_POSITION0;
    SpriteVertexShader(fx_arg0, fx_arg1, fx_arg2);
    v_COLOR0 = fx_arg0;
    v_TEXCOORD0 = fx_arg1;
    vec4 fx_position = fx_arg2;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
}
