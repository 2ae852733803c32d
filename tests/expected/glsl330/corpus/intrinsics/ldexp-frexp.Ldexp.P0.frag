#version 330 core

float fx_frexp(float x, out float e) { e = x == 0.0 ? 0.0 : floor(log2(abs(x))) + 1.0; return x * exp2(-e); }
vec2 fx_frexp(vec2 x, out vec2 e) { e = mix(floor(log2(abs(x))) + 1.0, vec2(0.0), equal(x, vec2(0.0))); return x * exp2(-e); }
vec3 fx_frexp(vec3 x, out vec3 e) { e = mix(floor(log2(abs(x))) + 1.0, vec3(0.0), equal(x, vec3(0.0))); return x * exp2(-e); }
vec4 fx_frexp(vec4 x, out vec4 e) { e = mix(floor(log2(abs(x))) + 1.0, vec4(0.0), equal(x, vec4(0.0))); return x * exp2(-e); }

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 9 0
vec4 LdexpPS(vec2 texCoord)
{
#line 11 0
    float value = texCoord.x * 100.0 + 1.0;
#line 12 0
    float exponent;
#line 13 0
    float mantissa = fx_frexp(value, exponent);
#line 14 0
    float rebuilt = (mantissa * exp2(exponent));
#line 15 0
    return vec4(mantissa, exponent / 8.0, rebuilt / 101.0, 1.0);
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = LdexpPS(fx_arg0);
    o_COLOR0 = fx_result;
}
