#version 330 core

uniform sampler2D HeightSampler;

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 17 0
vec4 ParenPS(vec2 texCoord)
{
#line 19 0
    float h = texture(HeightSampler, texCoord).r;
#line 20 0
    return vec4(h, h, h, 1.0);
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = ParenPS(fx_arg0);
    o_COLOR0 = fx_result;
}
