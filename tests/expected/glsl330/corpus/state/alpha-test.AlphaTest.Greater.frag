#version 330 core

uniform vec4 Color;

layout(location = 0) out vec4 o_COLOR0;

#line 10 0
vec4 StatePS()
{
#line 12 0
    return Color;
}

void main()
{
    vec4 fx_result = StatePS();
    o_COLOR0 = fx_result;
    if (!(floor(clamp(o_COLOR0.a, 0.0, 1.0) * 255.0 + 0.5) > 128.0)) discard;
}
