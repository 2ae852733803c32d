#version 330 core

float fx_saturate(float x) { return x > 0.0 ? min(x, 1.0) : 0.0; }
vec2 fx_saturate(vec2 x) { return mix(vec2(0.0), min(x, vec2(1.0)), greaterThan(x, vec2(0.0))); }
vec3 fx_saturate(vec3 x) { return mix(vec3(0.0), min(x, vec3(1.0)), greaterThan(x, vec3(0.0))); }
vec4 fx_saturate(vec4 x) { return mix(vec4(0.0), min(x, vec4(1.0)), greaterThan(x, vec4(0.0))); }
float fx_normalize(float x) { return abs(x) > 0.0 || isnan(x) ? x / abs(x) : 0.0; }
vec2 fx_normalize(vec2 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec2(0.0); }
vec3 fx_normalize(vec3 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec3(0.0); }
vec4 fx_normalize(vec4 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec4(0.0); }

struct VertexShaderInput
{
    vec4 Position;
    vec3 Normal;
    vec4 Color;
    vec2 TextureCoordinates;
};
struct VertexShaderOutput
{
    vec4 Position;
    vec4 Color;
    vec2 TextureCoordinates;
};

uniform mat4 WorldViewProjection;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec3 a_NORMAL0;
layout(location = 2) in vec4 a_COLOR0;
layout(location = 3) in vec2 a_TEXCOORD0;
out vec4 v_COLOR0;
out vec2 v_TEXCOORD0;

#line 43 0
VertexShaderOutput MainVS(VertexShaderInput input_)
{
#line 45 0
    VertexShaderOutput output_ = VertexShaderOutput(vec4(float(0.0)), vec4(float(0.0)), vec2(float(0.0)));
#line 47 0
    output_.Position = WorldViewProjection * input_.Position;
#line 49 0
    vec3 clipNormal = fx_normalize((WorldViewProjection * vec4(input_.Normal, 0)).xyz);
#line 50 0
    float shade = 0.45 + 0.55 * fx_saturate(-clipNormal.z);
#line 51 0
    output_.Color = vec4(input_.Color.rgb * vec3(shade), input_.Color.a);
#line 52 0
    output_.TextureCoordinates = input_.TextureCoordinates;
#line 54 0
    return output_;
}

void main()
{
    VertexShaderInput fx_arg0;
    fx_arg0.Position = a_POSITION0;
    fx_arg0.Normal = a_NORMAL0;
    fx_arg0.Color = a_COLOR0;
    fx_arg0.TextureCoordinates = a_TEXCOORD0;
    VertexShaderOutput fx_result = MainVS(fx_arg0);
    vec4 fx_position = fx_result.Position;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_COLOR0 = fx_result.Color;
    v_TEXCOORD0 = fx_result.TextureCoordinates;
}
