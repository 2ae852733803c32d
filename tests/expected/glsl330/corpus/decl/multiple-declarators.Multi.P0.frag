#version 330 core

float fx_saturate(float x) { return x > 0.0 ? min(x, 1.0) : 0.0; }
vec2 fx_saturate(vec2 x) { return mix(vec2(0.0), min(x, vec2(1.0)), greaterThan(x, vec2(0.0))); }
vec3 fx_saturate(vec3 x) { return mix(vec3(0.0), min(x, vec3(1.0)), greaterThan(x, vec3(0.0))); }
vec4 fx_saturate(vec4 x) { return mix(vec4(0.0), min(x, vec4(1.0)), greaterThan(x, vec4(0.0))); }

uniform float FogStart;
uniform float FogEnd;
uniform vec4 FogColor;
uniform vec4 ClearColor;

in float v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 21 0
vec4 MultiPS(float depth)
{
#line 23 0
    float near = FogStart;
    float far = FogEnd;
    float amount;
#line 24 0
    amount = fx_saturate((depth - near) / (far - near));
#line 25 0
    return mix(ClearColor, FogColor, vec4(amount));
}

void main()
{
    float fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = MultiPS(fx_arg0);
    o_COLOR0 = fx_result;
}
