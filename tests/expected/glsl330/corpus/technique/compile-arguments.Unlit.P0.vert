#version 330 core

float fx_saturate(float x) { return x > 0.0 ? min(x, 1.0) : 0.0; }
vec2 fx_saturate(vec2 x) { return mix(vec2(0.0), min(x, vec2(1.0)), greaterThan(x, vec2(0.0))); }
vec3 fx_saturate(vec3 x) { return mix(vec3(0.0), min(x, vec3(1.0)), greaterThan(x, vec3(0.0))); }
vec4 fx_saturate(vec4 x) { return mix(vec4(0.0), min(x, vec4(1.0)), greaterThan(x, vec4(0.0))); }

struct VSOutput
{
    vec4 Position;
    vec4 Color;
};

uniform mat4 WorldViewProjection;
uniform vec3 LightDirection;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec3 a_NORMAL0;
out vec4 v_COLOR0;

#line 11 0
VSOutput LitVS(vec4 position, vec3 normal, bool lit)
{
#line 13 0
    VSOutput output_;
#line 14 0
    output_.Position = WorldViewProjection * position;
#line 15 0
    float shade = lit ? fx_saturate(dot(normal, -LightDirection)) : 1.0;
#line 16 0
    output_.Color = vec4(shade, shade, shade, 1.0);
#line 17 0
    return output_;
}

void main()
{
    vec4 fx_arg0;
    vec3 fx_arg1;
    bool fx_arg2;
    fx_arg2 = false;
    fx_arg0 = a_POSITION0;
    fx_arg1 = a_NORMAL0;
    VSOutput fx_result = LitVS(fx_arg0, fx_arg1, fx_arg2);
    vec4 fx_position = fx_result.Position;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_COLOR0 = fx_result.Color;
}
