#version 330 core

uniform vec4 DiffuseColor;

in vec4 v_COLOR0;
layout(location = 0) out vec4 o_COLOR0;

#line 11 0
vec4 StagePS(vec4 color)
{
#line 13 0
    return color * vec4(DiffuseColor.a);
}

void main()
{
    vec4 fx_arg0;
    fx_arg0 = v_COLOR0;
    vec4 fx_result = StagePS(fx_arg0);
    o_COLOR0 = fx_result;
}
