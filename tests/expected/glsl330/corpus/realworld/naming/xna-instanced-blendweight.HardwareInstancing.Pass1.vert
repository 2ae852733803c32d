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
    vec2 TextureCoordinate;
};
struct VertexShaderOutput
{
    vec4 Position;
    vec4 Color;
    vec2 TextureCoordinate;
};

uniform mat4 View;
uniform mat4 Projection;
uniform vec3 LightDirection;
uniform vec3 DiffuseLight;
uniform vec3 AmbientLight;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec3 a_NORMAL0;
layout(location = 2) in vec2 a_TEXCOORD0;
layout(location = 3) in mat4 a_BLENDWEIGHT0;
out vec4 v_COLOR0;
out vec2 v_TEXCOORD0;

#line 44 0
VertexShaderOutput InstancedVS(VertexShaderInput input_, mat4 instanceTransform)
{
#line 46 0
    VertexShaderOutput output_;
#line 48 0
    mat4 world = transpose(instanceTransform);
#line 49 0
    vec4 worldPosition = world * input_.Position;
#line 50 0
    output_.Position = Projection * (View * worldPosition);
#line 52 0
    vec3 worldNormal = fx_normalize(mat3(world) * input_.Normal);
#line 53 0
    float light = max(-dot(worldNormal, fx_normalize(LightDirection)), 0.0);
#line 54 0
    output_.Color = vec4(fx_saturate(AmbientLight + vec3(light) * DiffuseLight), 1);
#line 55 0
    output_.TextureCoordinate = input_.TextureCoordinate;
#line 57 0
    return output_;
}

void main()
{
    VertexShaderInput fx_arg0;
    mat4 fx_arg1;
    fx_arg0.Position = a_POSITION0;
    fx_arg0.Normal = a_NORMAL0;
    fx_arg0.TextureCoordinate = a_TEXCOORD0;
    fx_arg1 = transpose(a_BLENDWEIGHT0);
    VertexShaderOutput fx_result = InstancedVS(fx_arg0, fx_arg1);
    vec4 fx_position = fx_result.Position;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_COLOR0 = fx_result.Color;
    v_TEXCOORD0 = fx_result.TextureCoordinate;
}
