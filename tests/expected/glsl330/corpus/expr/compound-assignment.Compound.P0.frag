#version 330 core

float fx_fmod(float a, float b) { return a - b * trunc(a / b); }
vec2 fx_fmod(vec2 a, vec2 b) { return a - b * trunc(a / b); }
vec3 fx_fmod(vec3 a, vec3 b) { return a - b * trunc(a / b); }
vec4 fx_fmod(vec4 a, vec4 b) { return a - b * trunc(a / b); }

struct Accumulator
{
    vec3 Sum;
    float Count;
};

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 15 0
vec4 CompoundPS(vec2 texCoord)
{
#line 17 0
    Accumulator acc;
#line 18 0
    acc.Sum = vec3(0);
#line 19 0
    acc.Count = 0.0;
#line 20 0
    float values[2] = float[2](0.5, 0.25);
#line 21 0
    vec4 color = vec4(texCoord, 0.5, 1.0);
#line 22 0
    color += vec4(0.1);
#line 23 0
    color -= vec4(0.05, 0.05, 0.05, 0.0);
#line 24 0
    color *= vec4(1.5);
#line 25 0
    color /= vec4(2.0);
#line 26 0
    color.xy *= texCoord;
#line 27 0
    color.z = fx_fmod(color.z, 0.3);
#line 28 0
    acc.Sum += color.rgb;
#line 29 0
    acc.Count += 1.0;
#line 30 0
    values[1] *= 2.0;
#line 31 0
    return vec4(acc.Sum / vec3(acc.Count) * vec3(values[0]) * vec3(values[1]), color.a);
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = CompoundPS(fx_arg0);
    o_COLOR0 = fx_result;
}
