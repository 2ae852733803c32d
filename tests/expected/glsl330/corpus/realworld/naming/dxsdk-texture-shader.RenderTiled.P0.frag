#version 330 core

float fx_saturate(float x) { return x > 0.0 ? min(x, 1.0) : 0.0; }
vec2 fx_saturate(vec2 x) { return mix(vec2(0.0), min(x, vec2(1.0)), greaterThan(x, vec2(0.0))); }
vec3 fx_saturate(vec3 x) { return mix(vec3(0.0), min(x, vec3(1.0)), greaterThan(x, vec3(0.0))); }
vec4 fx_saturate(vec4 x) { return mix(vec4(0.0), min(x, vec4(1.0)), greaterThan(x, vec4(0.0))); }
float fx_normalize(float x) { return abs(x) > 0.0 || isnan(x) ? x / abs(x) : 0.0; }
vec2 fx_normalize(vec2 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec2(0.0); }
vec3 fx_normalize(vec3 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec3(0.0); }
vec4 fx_normalize(vec4 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec4(0.0); }

struct VS_OUTPUT
{
    vec4 Position;
    vec2 Tex;
    vec3 Normal;
};

uniform vec3 g_LightDir;
uniform sampler2D g_samTiles;

in vec2 v_TEXCOORD0;
in vec3 v_TEXCOORD1;
layout(location = 0) out vec4 o_COLOR0;

#line 76 0
vec4 TiledPS(VS_OUTPUT In)
{
#line 78 0
    float fLight = fx_saturate(dot(fx_normalize(In.Normal), g_LightDir)) * 0.75 + 0.25;
#line 79 0
    return vec4(texture(g_samTiles, In.Tex).rgb * vec3(fLight), 1);
}

void main()
{
    VS_OUTPUT fx_arg0;
    fx_arg0.Position = vec4(gl_FragCoord.xy, gl_FragCoord.z, 1.0 / gl_FragCoord.w);
    fx_arg0.Tex = v_TEXCOORD0;
    fx_arg0.Normal = v_TEXCOORD1;
    vec4 fx_result = TiledPS(fx_arg0);
    o_COLOR0 = fx_result;
}
