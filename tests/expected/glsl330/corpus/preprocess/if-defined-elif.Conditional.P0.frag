#version 330 core

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 16 0
vec4 QualityPS(vec2 texCoord)
{
#line 18 0
    return vec4(fract(texCoord * vec2(2.0)), 0.0, 1.0);
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = QualityPS(fx_arg0);
    o_COLOR0 = fx_result;
}
