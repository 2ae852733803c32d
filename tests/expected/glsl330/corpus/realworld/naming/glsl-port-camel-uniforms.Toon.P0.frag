#version 330 core

float fx_saturate(float x) { return x > 0.0 ? min(x, 1.0) : 0.0; }
vec2 fx_saturate(vec2 x) { return mix(vec2(0.0), min(x, vec2(1.0)), greaterThan(x, vec2(0.0))); }
vec3 fx_saturate(vec3 x) { return mix(vec3(0.0), min(x, vec3(1.0)), greaterThan(x, vec3(0.0))); }
vec4 fx_saturate(vec4 x) { return mix(vec4(0.0), min(x, vec4(1.0)), greaterThan(x, vec4(0.0))); }
float fx_normalize(float x) { return abs(x) > 0.0 || isnan(x) ? x / abs(x) : 0.0; }
vec2 fx_normalize(vec2 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec2(0.0); }
vec3 fx_normalize(vec3 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec3(0.0); }
vec4 fx_normalize(vec4 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec4(0.0); }

struct Varyings
{
    vec4 position;
    vec3 worldNormal;
    vec3 toCamera;
};

uniform vec3 uLightDirection;
uniform vec4 uBaseColor;
uniform float uBands;

in vec3 v_TEXCOORD0;
in vec3 v_TEXCOORD1;
layout(location = 0) out vec4 o_COLOR0;

#line 40 0
vec4 fragmentMain(Varyings v)
{
#line 42 0
    vec3 n = fx_normalize(v.worldNormal);
#line 43 0
    float lambert = fx_saturate(dot(n, -fx_normalize(uLightDirection)));
#line 44 0
    float banded = floor(lambert * uBands + 0.5) / uBands;
#line 47 0
    vec3 hemisphere = mix(vec3(0.25, 0.2, 0.15), vec3(0.55, 0.65, 0.8), vec3(n.y * 0.5 + 0.5));
#line 48 0
    float edge = fx_saturate(dot(n, fx_normalize(v.toCamera)));
#line 49 0
    float outline = edge < 0.25 ? 0.15 : 1.0;
#line 51 0
    return vec4(uBaseColor.rgb * (vec3(banded * 0.8) + hemisphere * vec3(0.4)) * vec3(outline), 1.0);
}

void main()
{
    Varyings fx_arg0;
    fx_arg0.position = vec4(gl_FragCoord.xy, gl_FragCoord.z, 1.0 / gl_FragCoord.w);
    fx_arg0.worldNormal = v_TEXCOORD0;
    fx_arg0.toCamera = v_TEXCOORD1;
    vec4 fx_result = fragmentMain(fx_arg0);
    o_COLOR0 = fx_result;
}
