#version 330 core

layout(location = 0) out vec4 o_COLOR0;

#line 9 0
vec4 CasePS()
{
    return vec4(0.4, 0.1, 0.6, 1.0);
}

void main()
{
    vec4 fx_result = CasePS();
    o_COLOR0 = fx_result;
}
