#version 330 core

struct VSOutput
{
    vec4 Position;
    vec4 Color;
};

uniform mat4 WorldViewProjection;
uniform vec4 DiffuseColor;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec4 a_COLOR0;
out vec4 v_COLOR0;

#line 32 0
VSOutput VertexColorVS(vec4 position, vec4 color)
{
#line 34 0
    VSOutput output_;
#line 35 0
    output_.Position = WorldViewProjection * position;
#line 36 0
    output_.Color = DiffuseColor * color;
#line 37 0
    return output_;
}

void main()
{
    vec4 fx_arg0;
    vec4 fx_arg1;
    fx_arg0 = a_POSITION0;
    fx_arg1 = a_COLOR0;
    VSOutput fx_result = VertexColorVS(fx_arg0, fx_arg1);
    vec4 fx_position = fx_result.Position;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_COLOR0 = fx_result.Color;
}
