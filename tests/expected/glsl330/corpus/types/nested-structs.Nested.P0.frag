#version 330 core

float fx_saturate(float x) { return x > 0.0 ? min(x, 1.0) : 0.0; }
vec2 fx_saturate(vec2 x) { return mix(vec2(0.0), min(x, vec2(1.0)), greaterThan(x, vec2(0.0))); }
vec3 fx_saturate(vec3 x) { return mix(vec3(0.0), min(x, vec3(1.0)), greaterThan(x, vec3(0.0))); }
vec4 fx_saturate(vec4 x) { return mix(vec4(0.0), min(x, vec4(1.0)), greaterThan(x, vec4(0.0))); }
float fx_normalize(float x) { return abs(x) > 0.0 || isnan(x) ? x / abs(x) : 0.0; }
vec2 fx_normalize(vec2 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec2(0.0); }
vec3 fx_normalize(vec3 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec3(0.0); }
vec4 fx_normalize(vec4 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec4(0.0); }

struct Surface
{
    vec3 Albedo;
    float Roughness;
};
struct LightSample
{
    vec3 Direction;
    vec3 Radiance;
};
struct ShadingInput
{
    Surface Material;
    LightSample Lights[2];
    vec3 Normal;
};

in vec3 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 23 0
vec3 ShadeAll(ShadingInput input_)
{
#line 25 0
    vec3 sum = vec3(0);
#line 26 0
    for (int i = 0; i < 2; i++)
    {
#line 28 0
        float ndotl = fx_saturate(dot(input_.Normal, -input_.Lights[i].Direction));
#line 29 0
        sum += input_.Material.Albedo * input_.Lights[i].Radiance * vec3(ndotl);
    }
#line 31 0
    return sum * vec3(1.0 - 0.5 * input_.Material.Roughness);
}
#line 39 0
vec4 NestedPS(vec3 normal)
{
#line 41 0
    ShadingInput input_;
#line 42 0
    input_.Material.Albedo = vec3(0.8, 0.6, 0.4);
#line 43 0
    input_.Material.Roughness = 0.3;
#line 44 0
    input_.Lights[0].Direction = vec3(0.0, -1.0, 0.0);
#line 45 0
    input_.Lights[0].Radiance = vec3(1.0, 1.0, 1.0);
#line 46 0
    input_.Lights[1].Direction = fx_normalize(vec3(1.0, 0.0, -1.0));
#line 47 0
    input_.Lights[1].Radiance = vec3(0.2, 0.2, 0.4);
#line 48 0
    input_.Normal = fx_normalize(normal);
#line 49 0
    return vec4(ShadeAll(input_), 1.0);
}

void main()
{
    vec3 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = NestedPS(fx_arg0);
    o_COLOR0 = fx_result;
}
