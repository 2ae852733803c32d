#version 330 core

uniform vec4 BaseColor;

layout(location = 0) out vec4 o_COLOR0;

#line 17 0
vec4 BasePS()
{
    return BaseColor;
}

void main()
{
    vec4 fx_result = BasePS();
    o_COLOR0 = fx_result;
}
