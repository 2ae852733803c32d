#version 330 core

float fx_normalize(float x) { return abs(x) > 0.0 || isnan(x) ? x / abs(x) : 0.0; }
vec2 fx_normalize(vec2 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec2(0.0); }
vec3 fx_normalize(vec3 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec3(0.0); }
vec4 fx_normalize(vec4 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec4(0.0); }

struct VSOutput
{
    vec4 Position;
    vec3 Normal;
    vec3 WorldPosition;
};

uniform vec3 EyePosition;
uniform samplerCube fx_Environment_CubeSampler;

in vec3 v_TEXCOORD0;
in vec3 v_TEXCOORD1;
layout(location = 0) out vec4 o_COLOR0;

#line 32 0
vec4 CubePS(VSOutput input_)
{
#line 34 0
    vec3 view = fx_normalize(input_.WorldPosition - EyePosition);
#line 35 0
    vec3 direction = reflect(view, fx_normalize(input_.Normal));
#line 36 0
    return texture(fx_Environment_CubeSampler, direction);
}

void main()
{
    VSOutput fx_arg0;
    fx_arg0.Position = vec4(gl_FragCoord.xy, gl_FragCoord.z, 1.0 / gl_FragCoord.w);
    fx_arg0.Normal = v_TEXCOORD0;
    fx_arg0.WorldPosition = v_TEXCOORD1;
    vec4 fx_result = CubePS(fx_arg0);
    o_COLOR0 = fx_result;
}
