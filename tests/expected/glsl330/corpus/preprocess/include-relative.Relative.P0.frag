#version 330 core

uniform vec4 Tint;

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 6 0
vec4 TintPS(vec2 texCoord)
{
#line 8 0
    return Tint * vec4(texCoord, 0.0, 1.0);
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = TintPS(fx_arg0);
    o_COLOR0 = fx_result;
}
