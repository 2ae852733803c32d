#version 330 core

layout(location = 0) out vec4 o_COLOR0;

#line 14 0
vec4 RedPS()
{
    return vec4(1.0, 0.0, 0.0, 1.0);
}

void main()
{
    vec4 fx_result = RedPS();
    o_COLOR0 = fx_result;
}
