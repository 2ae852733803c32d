#version 330 core

struct VSOutput
{
    vec4 Position;
    vec4 Color;
};

uniform mat4 WorldViewProjection;
uniform vec4 DiffuseColor;

layout(location = 0) in vec4 a_POSITION0;
out vec4 v_COLOR0;

#line 24 0
VSOutput PlainVS(vec4 position)
{
#line 26 0
    VSOutput output_;
#line 27 0
    output_.Position = WorldViewProjection * position;
#line 28 0
    output_.Color = DiffuseColor;
#line 29 0
    return output_;
}

void main()
{
    vec4 fx_arg0;
    fx_arg0 = a_POSITION0;
    VSOutput fx_result = PlainVS(fx_arg0);
    vec4 fx_position = fx_result.Position;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_COLOR0 = fx_result.Color;
}
