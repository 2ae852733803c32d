#version 330 core

uniform sampler2D PointSampler;
uniform sampler2D NoneSampler;

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 30 0
vec4 ValuesPS(vec2 texCoord)
{
#line 32 0
    vec2 outside = texCoord * vec2(1.5) - vec2(0.25);
#line 33 0
    return mix(texture(PointSampler, outside), texture(NoneSampler, texCoord), vec4(0.5));
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = ValuesPS(fx_arg0);
    o_COLOR0 = fx_result;
}
