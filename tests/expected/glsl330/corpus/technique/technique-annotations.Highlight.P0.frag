#version 330 core

layout(location = 0) out vec4 o_COLOR0;

#line 9 0
vec4 AnnotPS()
{
    return vec4(0.9, 0.9, 0.2, 1.0);
}

void main()
{
    vec4 fx_result = AnnotPS();
    o_COLOR0 = fx_result;
}
