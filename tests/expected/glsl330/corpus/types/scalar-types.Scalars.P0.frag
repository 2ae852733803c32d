#version 330 core

uniform bool UseTint;
uniform int Steps;
uniform uint Seed;
uniform uint Mask;
uniform float Softness;
uniform float Strength;
uniform float Precise;

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 16 0
vec4 ScalarPS(vec2 texCoord)
{
#line 18 0
    float steps = float(Steps);
#line 19 0
    float quantized = floor(texCoord.x * steps) / steps;
#line 20 0
    float seed = float(Seed) / 16.0 + float(Mask) / 255.0;
#line 21 0
    float soft = Softness * quantized;
#line 22 0
    float value = UseTint ? Strength * soft : seed;
#line 23 0
    return vec4(value, Precise * quantized, seed, 1.0);
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = ScalarPS(fx_arg0);
    o_COLOR0 = fx_result;
}
