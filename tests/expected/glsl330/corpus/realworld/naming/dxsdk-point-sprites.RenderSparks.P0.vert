#version 330 core

float fx_saturate(float x) { return x > 0.0 ? min(x, 1.0) : 0.0; }
vec2 fx_saturate(vec2 x) { return mix(vec2(0.0), min(x, vec2(1.0)), greaterThan(x, vec2(0.0))); }
vec3 fx_saturate(vec3 x) { return mix(vec3(0.0), min(x, vec3(1.0)), greaterThan(x, vec3(0.0))); }
vec4 fx_saturate(vec4 x) { return mix(vec4(0.0), min(x, vec4(1.0)), greaterThan(x, vec4(0.0))); }

struct VS_OUTPUT
{
    vec4 Position;
    vec4 Color;
    float Size;
};

uniform mat4 g_mWorldViewProj;
uniform float g_fTime;
uniform float g_fPointSize;
uniform float g_fViewportHeight;

layout(location = 0) in vec3 a_POSITION0;
layout(location = 1) in vec3 a_NORMAL0;
layout(location = 2) in vec4 a_COLOR0;
uniform vec2 fx_point_clip;
out vec4 v_COLOR0;

#line 35 0
VS_OUTPUT SparkVS(vec3 vPos, vec3 vVelocity, vec4 vRandom)
{
#line 37 0
    VS_OUTPUT Output;
#line 40 0
    float fAge = fract(g_fTime * 0.5 + vRandom.x) * 2.0;
#line 41 0
    vec3 vWorld = vPos + vVelocity * vec3(fAge) + vec3(0, -0.35, 0) * vec3(fAge) * vec3(fAge);
#line 43 0
    Output.Position = g_mWorldViewProj * vec4(vWorld, 1);
#line 44 0
    Output.Size = g_fPointSize * g_fViewportHeight / max(Output.Position.w, 0.1);
#line 46 0
    float fFade = fx_saturate(1.0 - fAge * 0.5);
#line 47 0
    Output.Color = vec4(mix(vec3(1.0, 0.9, 0.4), vec3(1.0, 0.3, 0.1), vec3(vRandom.y)), fFade);
#line 48 0
    return Output;
}

void main()
{
    vec3 fx_arg0;
    vec3 fx_arg1;
    vec4 fx_arg2;
    fx_arg0 = a_POSITION0;
    fx_arg1 = a_NORMAL0;
    fx_arg2 = a_COLOR0;
    VS_OUTPUT fx_result = SparkVS(fx_arg0, fx_arg1, fx_arg2);
    vec4 fx_position = fx_result.Position;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    gl_Position.xy *= fx_point_clip;
    v_COLOR0 = fx_result.Color;
    gl_PointSize = min(max(fx_result.Size, 1.0), 64.0);
}
