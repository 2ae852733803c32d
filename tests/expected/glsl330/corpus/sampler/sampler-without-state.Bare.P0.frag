#version 330 core

uniform sampler2D BaseSampler;
uniform sampler2D OverlaySampler;
uniform sampler2D PlainSampler;

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 12 0
vec4 BarePS(vec2 texCoord)
{
#line 14 0
    vec4 base = texture(BaseSampler, texCoord);
#line 15 0
    vec4 overlay = texture(OverlaySampler, texCoord);
#line 16 0
    vec4 plain = texture(PlainSampler, texCoord);
#line 17 0
    return mix(base, overlay, vec4(overlay.a)) * plain;
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = BarePS(fx_arg0);
    o_COLOR0 = fx_result;
}
