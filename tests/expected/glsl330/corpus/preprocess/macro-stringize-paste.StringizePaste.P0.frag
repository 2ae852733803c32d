#version 330 core

float fx_saturate(float x) { return x > 0.0 ? min(x, 1.0) : 0.0; }
vec2 fx_saturate(vec2 x) { return mix(vec2(0.0), min(x, vec2(1.0)), greaterThan(x, vec2(0.0))); }
vec3 fx_saturate(vec3 x) { return mix(vec3(0.0), min(x, vec3(1.0)), greaterThan(x, vec3(0.0))); }
vec4 fx_saturate(vec4 x) { return mix(vec4(0.0), min(x, vec4(1.0)), greaterThan(x, vec4(0.0))); }
float fx_normalize(float x) { return abs(x) > 0.0 || isnan(x) ? x / abs(x) : 0.0; }
vec2 fx_normalize(vec2 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec2(0.0); }
vec3 fx_normalize(vec3 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec3(0.0); }
vec4 fx_normalize(vec4 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec4(0.0); }

uniform vec3 LightDirection0;
uniform vec4 LightColor0;
uniform vec3 LightDirection1;
uniform vec4 LightColor1;

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 12 0
vec4 TwoLightsPS(vec2 texCoord)
{
#line 14 0
    vec3 normal = fx_normalize(vec3(texCoord * vec2(2.0) - vec2(1.0), 1.0));
#line 15 0
    vec3 color = LightColor0.rgb * vec3(fx_saturate(dot(normal, -LightDirection0))) + LightColor1.rgb * vec3(fx_saturate(dot(normal, -LightDirection1)));
#line 17 0
    return vec4(color, 1.0);
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = TwoLightsPS(fx_arg0);
    o_COLOR0 = fx_result;
}
