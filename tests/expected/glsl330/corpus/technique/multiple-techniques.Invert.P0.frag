#version 330 core

uniform vec4 Color;

layout(location = 0) out vec4 o_COLOR0;

#line 12 0
vec4 InvertPS()
{
    return vec4(vec3(1.0) - Color.rgb, Color.a);
}

void main()
{
    vec4 fx_result = InvertPS();
    o_COLOR0 = fx_result;
}
