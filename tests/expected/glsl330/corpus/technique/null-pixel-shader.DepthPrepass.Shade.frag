#version 330 core

uniform vec4 Color;

layout(location = 0) out vec4 o_COLOR0;

#line 10 0
vec4 ShadePS()
{
    return Color;
}

void main()
{
    vec4 fx_result = ShadePS();
    o_COLOR0 = fx_result;
}
