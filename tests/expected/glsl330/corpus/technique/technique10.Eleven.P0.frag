#version 330 core

layout(location = 0) out vec4 o_COLOR0;

#line 9 0
vec4 ModernPS()
{
#line 11 0
    return vec4(0.1, 0.8, 0.3, 1.0);
}

void main()
{
    vec4 fx_result = ModernPS();
    o_COLOR0 = fx_result;
}
