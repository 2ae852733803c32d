#version 330 core

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 9 0
vec4 LiteralPS(vec2 texCoord)
{
#line 11 0
    float a = 1.5;
#line 12 0
    float b = 0.25;
#line 13 0
    float c = 2.0;
#line 14 0
    float d = 0.01;
#line 15 0
    float e = 30.0;
#line 16 0
    float f = 0.5;
#line 17 0
    int g = 16;
#line 18 0
    uint h = 12u;
#line 19 0
    int i = -12;
#line 20 0
    float j = 12.5;
#line 21 0
    float sum = a + b + c + d + e * 0.01 + f + float(g) / 16.0 + float(h) / 12.0 + float(i) / 24.0 + j / 25.0;
#line 22 0
    return vec4(texCoord * vec2(sum) * vec2(0.1), 0.0, 1.0);
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = LiteralPS(fx_arg0);
    o_COLOR0 = fx_result;
}
