#version 330 core

float fx_normalize(float x) { return abs(x) > 0.0 || isnan(x) ? x / abs(x) : 0.0; }
vec2 fx_normalize(vec2 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec2(0.0); }
vec3 fx_normalize(vec3 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec3(0.0); }
vec4 fx_normalize(vec4 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec4(0.0); }

uniform vec4 Weights[3];

in vec3 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 18 0
vec4 IndexPS(vec3 normal)
{
#line 20 0
    vec3 n = fx_normalize(normal);
#line 21 0
    vec4 color = vec4(0);
#line 22 0
    for (int i = 0; i < 3; i++)
    {
#line 24 0
        color[i] = n[i] * Weights[i][i] + Weights[i].w;
    }
#line 26 0
    color[3] = 1.0;
#line 27 0
    return color;
}

void main()
{
    vec3 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = IndexPS(fx_arg0);
    o_COLOR0 = fx_result;
}
