#version 330 core

uniform sampler2D BaseSampler;
uniform vec4 Tint;
uniform float Exposure;

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 13 0
vec4 HalfPS(vec2 texCoord)
{
#line 15 0
    vec4 color = texture(BaseSampler, texCoord) * Tint;
#line 16 0
    vec3 mapped = color.rgb * vec3(Exposure) / (vec3(1.0) + color.rgb * vec3(Exposure));
#line 17 0
    return vec4(mapped, color.a);
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = HalfPS(fx_arg0);
    o_COLOR0 = vec4(fx_result);
}
