#version 330 core

float fx_saturate(float x) { return x > 0.0 ? min(x, 1.0) : 0.0; }
vec2 fx_saturate(vec2 x) { return mix(vec2(0.0), min(x, vec2(1.0)), greaterThan(x, vec2(0.0))); }
vec3 fx_saturate(vec3 x) { return mix(vec3(0.0), min(x, vec3(1.0)), greaterThan(x, vec3(0.0))); }
vec4 fx_saturate(vec4 x) { return mix(vec4(0.0), min(x, vec4(1.0)), greaterThan(x, vec4(0.0))); }

uniform sampler2D TextureSampler;
uniform float Warmth;
uniform float VignetteStrength;
uniform float GrainAmount;

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 18 0
vec4 PixelShaderFunction(vec2 texCoord)
{
#line 20 0
    vec4 color = texture(TextureSampler, texCoord);
#line 23 0
    color.rgb += vec3(Warmth, Warmth * 0.4, -Warmth);
#line 25 0
    vec2 offset = texCoord - vec2(0.5);
#line 26 0
    color.rgb *= vec3(1.0 - VignetteStrength * dot(offset, offset) * 1.6);
#line 29 0
    float grain = fract(sin(dot(texCoord, vec2(57.3, 21.9))) * 731.0) - 0.5;
#line 30 0
    color.rgb += vec3(grain * GrainAmount);
#line 32 0
    return fx_saturate(color);
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = PixelShaderFunction(fx_arg0);
    o_COLOR0 = fx_result;
}
