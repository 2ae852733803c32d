#version 330 core

float fx_saturate(float x) { return x > 0.0 ? min(x, 1.0) : 0.0; }
vec2 fx_saturate(vec2 x) { return mix(vec2(0.0), min(x, vec2(1.0)), greaterThan(x, vec2(0.0))); }
vec3 fx_saturate(vec3 x) { return mix(vec3(0.0), min(x, vec3(1.0)), greaterThan(x, vec3(0.0))); }
vec4 fx_saturate(vec4 x) { return mix(vec4(0.0), min(x, vec4(1.0)), greaterThan(x, vec4(0.0))); }

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 8 0
vec4 MacroPS(vec2 texCoord)
{
#line 10 0
    vec2 centred = texCoord * vec2(2.0) + vec2(-1.0);
#line 11 0
    float falloff = 1.0 - fx_saturate(centred.x * centred.x + centred.y * centred.y);
#line 12 0
    return vec4(centred * vec2(0.5) + vec2(0.5), falloff, 1.0);
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = MacroPS(fx_arg0);
    o_COLOR0 = fx_result;
}
