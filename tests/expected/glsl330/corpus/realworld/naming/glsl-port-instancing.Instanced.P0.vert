#version 330 core

float fx_saturate(float x) { return x > 0.0 ? min(x, 1.0) : 0.0; }
vec2 fx_saturate(vec2 x) { return mix(vec2(0.0), min(x, vec2(1.0)), greaterThan(x, vec2(0.0))); }
vec3 fx_saturate(vec3 x) { return mix(vec3(0.0), min(x, vec3(1.0)), greaterThan(x, vec3(0.0))); }
vec4 fx_saturate(vec4 x) { return mix(vec4(0.0), min(x, vec4(1.0)), greaterThan(x, vec4(0.0))); }

struct VertexIn
{
    vec3 aPos;
    vec3 aNormal;
    vec2 aTexCoords;
    mat4 aInstanceMatrix;
};
struct VertexOut
{
    vec4 Position;
    vec2 TexCoords;
    vec3 Normal;
    float Dust;
};

uniform mat4 view;
uniform mat4 projection;

layout(location = 0) in vec3 a_POSITION0;
layout(location = 1) in vec3 a_NORMAL0;
layout(location = 2) in vec2 a_TEXCOORD0;
layout(location = 3) in mat4 a_TEXCOORD1;
out vec2 v_TEXCOORD0;
out vec3 v_TEXCOORD1;
out float v_TEXCOORD2;

#line 41 0
VertexOut vert(VertexIn v)
{
#line 43 0
    VertexOut o;
#line 44 0
    vec4 world = v.aInstanceMatrix * vec4(v.aPos, 1.0);
#line 45 0
    vec4 eye = view * world;
#line 46 0
    o.Position = projection * eye;
#line 47 0
    o.Normal = mat3(v.aInstanceMatrix) * v.aNormal;
#line 48 0
    o.TexCoords = v.aTexCoords;
#line 50 0
    o.Dust = fx_saturate(-eye.z / 30.0);
#line 51 0
    return o;
}

void main()
{
    VertexIn fx_arg0;
    fx_arg0.aPos = a_POSITION0;
    fx_arg0.aNormal = a_NORMAL0;
    fx_arg0.aTexCoords = a_TEXCOORD0;
    fx_arg0.aInstanceMatrix = transpose(a_TEXCOORD1);
    VertexOut fx_result = vert(fx_arg0);
    vec4 fx_position = fx_result.Position;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_TEXCOORD0 = fx_result.TexCoords;
    v_TEXCOORD1 = fx_result.Normal;
    v_TEXCOORD2 = fx_result.Dust;
}
