#version 330 core

uniform float Split;

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 10 0
vec4 TernaryPS(vec2 texCoord)
{
#line 12 0
    float band = texCoord.x < 0.25 ? 0.0 : texCoord.x < 0.5 ? 0.33 : texCoord.x < 0.75 ? 0.66 : 1.0;
#line 13 0
    vec3 side = texCoord.y > Split ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 0.0, 1.0);
#line 14 0
    vec2 folded = mix(texCoord, vec2(1.0) - texCoord, greaterThan(texCoord, vec2(0.5)));
#line 15 0
    return vec4(side * vec3(band) + vec3(folded, 0.0), band > 0.5 ? 1.0 : 0.5);
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = TernaryPS(fx_arg0);
    o_COLOR0 = fx_result;
}
