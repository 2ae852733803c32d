#version 330 core

uniform vec4 Solid;

layout(location = 0) out vec4 o_COLOR0;

#line 7 0
vec4 SolidPS()
{
#line 9 0
    return Solid;
}

void main()
{
    vec4 fx_result = SolidPS();
    o_COLOR0 = fx_result;
}
