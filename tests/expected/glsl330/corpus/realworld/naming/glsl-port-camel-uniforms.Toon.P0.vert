#version 330 core

struct Attributes
{
    vec4 position;
    vec3 normal;
};
struct Varyings
{
    vec4 position;
    vec3 worldNormal;
    vec3 toCamera;
};

uniform mat4 uModelViewProjection;
uniform mat4 uModelMatrix;
uniform mat3 uNormalMatrix;
uniform vec3 uCameraPosition;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec3 a_NORMAL0;
out vec3 v_TEXCOORD0;
out vec3 v_TEXCOORD1;

#line 31 0
Varyings vertexMain(Attributes a)
{
#line 33 0
    Varyings v;
#line 34 0
    v.position = uModelViewProjection * a.position;
#line 35 0
    v.worldNormal = uNormalMatrix * a.normal;
#line 36 0
    v.toCamera = uCameraPosition - (uModelMatrix * a.position).xyz;
#line 37 0
    return v;
}

void main()
{
    Attributes fx_arg0;
    fx_arg0.position = a_POSITION0;
    fx_arg0.normal = a_NORMAL0;
    Varyings fx_result = vertexMain(fx_arg0);
    vec4 fx_position = fx_result.position;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_TEXCOORD0 = fx_result.worldNormal;
    v_TEXCOORD1 = fx_result.toCamera;
}
