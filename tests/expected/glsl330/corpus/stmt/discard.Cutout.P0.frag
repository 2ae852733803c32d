#version 330 core

uniform sampler2D MaskSampler;
uniform float Cutoff;

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 12 0
vec4 DiscardPS(vec2 texCoord)
{
#line 14 0
    vec4 color = texture(MaskSampler, texCoord);
#line 15 0
    if (color.a < Cutoff)
    {
#line 17 0
        discard;
    }
#line 19 0
    return color;
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = DiscardPS(fx_arg0);
    o_COLOR0 = fx_result;
}
