#version 330 core

float FirstStrength = 0.25;
float SecondStrength = 0.75;

layout(location = 0) out vec4 o_COLOR0;

#line 11 0
vec4 StrengthPS()
{
#line 13 0
    return vec4(FirstStrength, SecondStrength, 0.0, 1.0);
}

void main()
{
    vec4 fx_result = StrengthPS();
    o_COLOR0 = fx_result;
}
