#version 330 core

in vec4 v_COLOR0;
in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 14 0
float Hash(vec2 p)
{
#line 16 0
    return fract(sin(dot(p, vec2(12.9898, 78.233))) * 43758.5453);
}
#line 19 0
vec4 MiscPS(vec4 color, vec2 texCoord)
{
#line 21 0
    float h = Hash(floor(texCoord * vec2(64.0)));
#line 22 0
    return color * vec4(0.75 + 0.25 * h);
}

void main()
{
    vec4 fx_arg0;
    vec2 fx_arg1;
    fx_arg0 = v_COLOR0;
    fx_arg1 = v_TEXCOORD0;
    vec4 fx_result = MiscPS(fx_arg0, fx_arg1);
    o_COLOR0 = fx_result;
}
