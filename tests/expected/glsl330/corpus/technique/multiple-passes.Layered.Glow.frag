#version 330 core

uniform vec4 GlowColor;

layout(location = 0) out vec4 o_COLOR0;

#line 18 0
vec4 GlowPS()
{
    return GlowColor * vec4(0.5);
}

void main()
{
    vec4 fx_result = GlowPS();
    o_COLOR0 = fx_result;
}
