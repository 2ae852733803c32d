#version 330 core

struct VertexShaderInput
{
    vec4 Position;
    vec4 Color;
};
struct VertexShaderOutput
{
    vec4 Position;
    vec4 Color;
};

uniform mat4 WorldViewProjection;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec4 a_COLOR0;
out vec4 v_COLOR0;

#line 26 0
VertexShaderOutput MainVS(VertexShaderInput input_)
{
#line 28 0
    VertexShaderOutput output_ = VertexShaderOutput(vec4(float(0.0)), vec4(float(0.0)));
#line 30 0
    output_.Position = WorldViewProjection * input_.Position;
#line 31 0
    output_.Color = input_.Color;
#line 33 0
    return output_;
}

void main()
{
    VertexShaderInput fx_arg0;
    fx_arg0.Position = a_POSITION0;
    fx_arg0.Color = a_COLOR0;
    VertexShaderOutput fx_result = MainVS(fx_arg0);
    vec4 fx_position = fx_result.Position;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_COLOR0 = fx_result.Color;
}
