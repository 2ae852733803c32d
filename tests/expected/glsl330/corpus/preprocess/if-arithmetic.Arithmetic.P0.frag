#version 330 core

layout(location = 0) out vec4 o_COLOR0;

#line 8 0
vec4 CountPS()
{
    return vec4(1.0, 0.0, 0.0, 1.0);
}

void main()
{
    vec4 fx_result = CountPS();
    o_COLOR0 = fx_result;
}
