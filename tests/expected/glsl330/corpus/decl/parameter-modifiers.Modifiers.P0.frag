#version 330 core

float fx_saturate(float x) { return x > 0.0 ? min(x, 1.0) : 0.0; }
vec2 fx_saturate(vec2 x) { return mix(vec2(0.0), min(x, vec2(1.0)), greaterThan(x, vec2(0.0))); }
vec3 fx_saturate(vec3 x) { return mix(vec3(0.0), min(x, vec3(1.0)), greaterThan(x, vec3(0.0))); }
vec4 fx_saturate(vec4 x) { return mix(vec4(0.0), min(x, vec4(1.0)), greaterThan(x, vec4(0.0))); }
float fx_pow(float x, float y) { return isnan(x) || isnan(y) || x < 0.0 ? uintBitsToFloat(0x7fc00000u) : y == 0.0 ? 1.0 : x == 0.0 ? (y > 0.0 ? 0.0 : uintBitsToFloat(0x7f800000u)) : pow(x, y); }
vec2 fx_pow(vec2 x, vec2 y) { return vec2(fx_pow(x.x, y.x), fx_pow(x.y, y.y)); }
vec3 fx_pow(vec3 x, vec3 y) { return vec3(fx_pow(x.x, y.x), fx_pow(x.y, y.y), fx_pow(x.z, y.z)); }
vec4 fx_pow(vec4 x, vec4 y) { return vec4(fx_pow(x.x, y.x), fx_pow(x.y, y.y), fx_pow(x.z, y.z), fx_pow(x.w, y.w)); }

uniform vec4 BaseColor;

layout(location = 0) out vec4 o_COLOR0;

#line 12 0
void Split(vec4 color, out vec3 rgb, out float alpha)
{
#line 14 0
    rgb = color.rgb;
#line 15 0
    alpha = color.a;
}
#line 7 0
void Darken(inout vec3 rgb, float amount)
{
#line 9 0
    rgb *= vec3(1.0 - amount);
}
#line 18 0
float Tone(float x, float exponent)
{
#line 20 0
    return fx_pow(fx_saturate(x), exponent);
}
#line 28 0
vec4 ModifierPS(vec2 texCoord, float darkening)
{
#line 30 0
    vec3 rgb;
#line 31 0
    float alpha;
#line 32 0
    Split(BaseColor, rgb, alpha);
#line 33 0
    Darken(rgb, darkening * Tone(texCoord.x, 2.0));
#line 34 0
    return vec4(rgb * vec3(Tone(texCoord.y, 0.5)), alpha);
}

void main()
{
    vec2 fx_arg0;
    float fx_arg1;
    fx_arg1 = 0.3;
    fx_arg0 = vec2(0);
    vec4 fx_result = ModifierPS(fx_arg0, fx_arg1);
    o_COLOR0 = fx_result;
}
