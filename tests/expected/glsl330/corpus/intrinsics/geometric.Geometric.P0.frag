#version 330 core

float fx_saturate(float x) { return x > 0.0 ? min(x, 1.0) : 0.0; }
vec2 fx_saturate(vec2 x) { return mix(vec2(0.0), min(x, vec2(1.0)), greaterThan(x, vec2(0.0))); }
vec3 fx_saturate(vec3 x) { return mix(vec3(0.0), min(x, vec3(1.0)), greaterThan(x, vec3(0.0))); }
vec4 fx_saturate(vec4 x) { return mix(vec4(0.0), min(x, vec4(1.0)), greaterThan(x, vec4(0.0))); }
float fx_normalize(float x) { return abs(x) > 0.0 || isnan(x) ? x / abs(x) : 0.0; }
vec2 fx_normalize(vec2 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec2(0.0); }
vec3 fx_normalize(vec3 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec3(0.0); }
vec4 fx_normalize(vec4 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec4(0.0); }

struct VSOutput
{
    vec4 Position;
    vec3 Normal;
    vec3 Tangent;
    vec3 WorldPosition;
};

uniform vec3 LightPosition;
uniform float RefractionIndex;

in vec3 v_TEXCOORD0;
in vec3 v_TEXCOORD1;
in vec3 v_TEXCOORD2;
layout(location = 0) out vec4 o_COLOR0;

#line 24 0
vec4 GeoPS(VSOutput input_)
{
#line 26 0
    vec3 n = fx_normalize(input_.Normal);
#line 27 0
    vec3 t = fx_normalize(input_.Tangent);
#line 28 0
    vec3 b = cross(n, t);
#line 29 0
    vec3 toLight = LightPosition - input_.WorldPosition;
#line 30 0
    float attenuation = 1.0 / (1.0 + length(toLight) + distance(LightPosition, input_.WorldPosition));
#line 31 0
    vec3 l = fx_normalize(toLight);
#line 32 0
    vec3 r = reflect(-l, n);
#line 33 0
    vec3 refracted = refract(-l, n, RefractionIndex);
#line 34 0
    vec3 facing = faceforward(n, -l, n);
#line 35 0
    float lit = fx_saturate(dot(n, l)) * attenuation;
#line 36 0
    return vec4(vec3(lit) + abs(b) * vec3(0.1) + r * vec3(0.1) + refracted * vec3(0.1) + facing * vec3(0.1), 1.0);
}

void main()
{
    VSOutput fx_arg0;
    fx_arg0.Position = vec4(gl_FragCoord.xy, gl_FragCoord.z, 1.0 / gl_FragCoord.w);
    fx_arg0.Normal = v_TEXCOORD0;
    fx_arg0.Tangent = v_TEXCOORD1;
    fx_arg0.WorldPosition = v_TEXCOORD2;
    vec4 fx_result = GeoPS(fx_arg0);
    o_COLOR0 = fx_result;
}
