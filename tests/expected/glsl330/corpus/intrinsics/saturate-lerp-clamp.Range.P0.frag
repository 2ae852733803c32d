#version 330 core

float fx_saturate(float x) { return x > 0.0 ? min(x, 1.0) : 0.0; }
vec2 fx_saturate(vec2 x) { return mix(vec2(0.0), min(x, vec2(1.0)), greaterThan(x, vec2(0.0))); }
vec3 fx_saturate(vec3 x) { return mix(vec3(0.0), min(x, vec3(1.0)), greaterThan(x, vec3(0.0))); }
vec4 fx_saturate(vec4 x) { return mix(vec4(0.0), min(x, vec4(1.0)), greaterThan(x, vec4(0.0))); }

uniform vec4 Low;
uniform vec4 High;

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 11 0
vec4 RangePS(vec2 texCoord)
{
#line 13 0
    float t = fx_saturate(texCoord.x * 1.5 - 0.25);
#line 14 0
    vec4 blend = mix(Low, High, vec4(t));
#line 15 0
    vec4 perChannel = mix(Low, High, vec4(texCoord, t, 1.0));
#line 16 0
    vec2 limited = clamp(texCoord * vec2(2.0), vec2(0.25), vec2(0.75, 1.0));
#line 17 0
    float edge = step(0.5, texCoord.y);
#line 18 0
    float soft = smoothstep(0.2, 0.8, texCoord.x);
#line 19 0
    vec3 extremes = max(min(blend.rgb, perChannel.rgb), vec3(limited, edge));
#line 20 0
    return vec4(fx_saturate(extremes * vec3(soft)), 1.0);
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = RangePS(fx_arg0);
    o_COLOR0 = fx_result;
}
