#version 330 core

float fx_saturate(float x) { return x > 0.0 ? min(x, 1.0) : 0.0; }
vec2 fx_saturate(vec2 x) { return mix(vec2(0.0), min(x, vec2(1.0)), greaterThan(x, vec2(0.0))); }
vec3 fx_saturate(vec3 x) { return mix(vec3(0.0), min(x, vec3(1.0)), greaterThan(x, vec3(0.0))); }
vec4 fx_saturate(vec4 x) { return mix(vec4(0.0), min(x, vec4(1.0)), greaterThan(x, vec4(0.0))); }

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 9 0
vec4 ConstPS(vec2 texCoord)
{
#line 11 0
    float gamma = 2.2;
#line 12 0
    vec3 ramp[3] = vec3[3](vec3(0.1, 0.1, 0.3), vec3(0.8, 0.4, 0.1), vec3(1.0, 1.0, 0.9));
#line 13 0
    int index = int(fx_saturate(texCoord.x) * 2.0);
#line 14 0
    vec3 color = ramp[index];
#line 15 0
    return vec4(pow(color, vec3(1.0 / gamma)), 1.0);
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = ConstPS(fx_arg0);
    o_COLOR0 = fx_result;
}
