#version 330 core

float SourceLine = 8.0;

layout(location = 0) out vec4 o_COLOR0;

#line 10 0
vec4 LinePS()
{
#line 12 0
    return vec4(SourceLine / 100.0, 0.0, 0.0, 1.0);
}

void main()
{
    vec4 fx_result = LinePS();
    o_COLOR0 = fx_result;
}
