#version 330 core

float fx_saturate(float x) { return x > 0.0 ? min(x, 1.0) : 0.0; }
vec2 fx_saturate(vec2 x) { return mix(vec2(0.0), min(x, vec2(1.0)), greaterThan(x, vec2(0.0))); }
vec3 fx_saturate(vec3 x) { return mix(vec3(0.0), min(x, vec3(1.0)), greaterThan(x, vec3(0.0))); }
vec4 fx_saturate(vec4 x) { return mix(vec4(0.0), min(x, vec4(1.0)), greaterThan(x, vec4(0.0))); }
float fx_normalize(float x) { return abs(x) > 0.0 || isnan(x) ? x / abs(x) : 0.0; }
vec2 fx_normalize(vec2 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec2(0.0); }
vec3 fx_normalize(vec3 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec3(0.0); }
vec4 fx_normalize(vec4 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec4(0.0); }

struct PlanetVertexToPixel
{
    vec4 Position;
    vec2 TexCoords;
    vec3 Normal;
    vec3 ToCamera;
    float Sunlight;
};

uniform mat4 xWorld;
uniform mat4 xView;
uniform mat4 xProjection;
uniform vec3 xLightDirection;
uniform vec3 xCamPos;
uniform bool xEnableLighting;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec3 a_NORMAL0;
layout(location = 2) in vec2 a_TEXCOORD0;
out vec2 v_TEXCOORD0;
out vec3 v_TEXCOORD1;
out vec3 v_TEXCOORD2;
out float v_TEXCOORD3;

#line 42 0
PlanetVertexToPixel PlanetVS(vec4 inPos, vec3 inNormal, vec2 inTexCoords)
{
#line 44 0
    PlanetVertexToPixel Output = PlanetVertexToPixel(vec4(float(0.0)), vec2(float(0.0)), vec3(float(0.0)), vec3(float(0.0)), float(float(0.0)));
#line 46 0
    vec4 worldPos = xWorld * inPos;
#line 47 0
    Output.Position = xProjection * (xView * worldPos);
#line 48 0
    Output.Normal = mat3(xWorld) * inNormal;
#line 49 0
    Output.ToCamera = xCamPos - worldPos.xyz;
#line 50 0
    Output.TexCoords = inTexCoords;
#line 53 0
    Output.Sunlight = 1.0;
#line 54 0
    if (xEnableLighting)
    {
#line 55 0
        Output.Sunlight = fx_saturate(dot(fx_normalize(Output.Normal), -fx_normalize(xLightDirection)) * 1.5);
    }
#line 57 0
    return Output;
}

void main()
{
    vec4 fx_arg0;
    vec3 fx_arg1;
    vec2 fx_arg2;
    fx_arg0 = a_POSITION0;
    fx_arg1 = a_NORMAL0;
    fx_arg2 = a_TEXCOORD0;
    PlanetVertexToPixel fx_result = PlanetVS(fx_arg0, fx_arg1, fx_arg2);
    vec4 fx_position = fx_result.Position;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_TEXCOORD0 = fx_result.TexCoords;
    v_TEXCOORD1 = fx_result.Normal;
    v_TEXCOORD2 = fx_result.ToCamera;
    v_TEXCOORD3 = fx_result.Sunlight;
}
