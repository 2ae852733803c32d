#version 330 core

float fx_normalize(float x) { return abs(x) > 0.0 || isnan(x) ? x / abs(x) : 0.0; }
vec2 fx_normalize(vec2 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec2(0.0); }
vec3 fx_normalize(vec3 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec3(0.0); }
vec4 fx_normalize(vec4 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec4(0.0); }

struct a_vertex
{
    vec4 a_position;
    vec3 a_normal;
    vec4 a_tangent;
    vec2 a_texcoord;
};
struct v_varyings
{
    vec4 position;
    vec2 v_texcoord;
    vec3 v_lightTS;
    vec3 v_eyeTS;
};

uniform mat4 u_mvpMatrix;
uniform mat4 u_modelMatrix;
uniform vec3 u_lightPos;
uniform vec3 u_eyePos;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec3 a_NORMAL0;
layout(location = 2) in vec4 a_TANGENT0;
layout(location = 3) in vec2 a_TEXCOORD0;
out vec2 v_TEXCOORD0;
out vec3 v_TEXCOORD1;
out vec3 v_TEXCOORD2;

#line 54 0
v_varyings vs_main(a_vertex IN)
{
#line 56 0
    v_varyings OUT;
#line 57 0
    vec3 worldPos = (u_modelMatrix * IN.a_position).xyz;
#line 58 0
    vec3 n = fx_normalize(mat3(u_modelMatrix) * IN.a_normal);
#line 59 0
    vec3 t = fx_normalize(mat3(u_modelMatrix) * IN.a_tangent.xyz);
#line 60 0
    vec3 b = cross(n, t) * vec3(IN.a_tangent.w);
#line 61 0
    mat3 toTangent = mat3(t, b, n);
#line 63 0
    OUT.position = u_mvpMatrix * IN.a_position;
#line 64 0
    OUT.v_texcoord = IN.a_texcoord * vec2(2, 1);
#line 65 0
    OUT.v_lightTS = (u_lightPos - worldPos) * toTangent;
#line 66 0
    OUT.v_eyeTS = (u_eyePos - worldPos) * toTangent;
#line 67 0
    return OUT;
}

void main()
{
    a_vertex fx_arg0;
    fx_arg0.a_position = a_POSITION0;
    fx_arg0.a_normal = a_NORMAL0;
    fx_arg0.a_tangent = a_TANGENT0;
    fx_arg0.a_texcoord = a_TEXCOORD0;
    v_varyings fx_result = vs_main(fx_arg0);
    vec4 fx_position = fx_result.position;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_TEXCOORD0 = fx_result.v_texcoord;
    v_TEXCOORD1 = fx_result.v_lightTS;
    v_TEXCOORD2 = fx_result.v_eyeTS;
}
