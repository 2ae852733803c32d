#version 330 core

struct VSOutput
{
    vec4 Position;
    vec4 Color;
};

in vec4 v_COLOR0;
layout(location = 0) out vec4 o_COLOR0;

#line 40 0
vec4 ColorPS(VSOutput input_)
{
#line 42 0
    return input_.Color;
}

void main()
{
    VSOutput fx_arg0;
    fx_arg0.Position = vec4(gl_FragCoord.xy, gl_FragCoord.z, 1.0 / gl_FragCoord.w);
    fx_arg0.Color = v_COLOR0;
    vec4 fx_result = ColorPS(fx_arg0);
    o_COLOR0 = fx_result;
}
