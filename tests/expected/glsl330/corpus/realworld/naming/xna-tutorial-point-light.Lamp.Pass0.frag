#version 330 core

float fx_saturate(float x) { return x > 0.0 ? min(x, 1.0) : 0.0; }
vec2 fx_saturate(vec2 x) { return mix(vec2(0.0), min(x, vec2(1.0)), greaterThan(x, vec2(0.0))); }
vec3 fx_saturate(vec3 x) { return mix(vec3(0.0), min(x, vec3(1.0)), greaterThan(x, vec3(0.0))); }
vec4 fx_saturate(vec4 x) { return mix(vec4(0.0), min(x, vec4(1.0)), greaterThan(x, vec4(0.0))); }
float fx_normalize(float x) { return abs(x) > 0.0 || isnan(x) ? x / abs(x) : 0.0; }
vec2 fx_normalize(vec2 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec2(0.0); }
vec3 fx_normalize(vec3 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec3(0.0); }
vec4 fx_normalize(vec4 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec4(0.0); }

struct LampVertexToPixel
{
    vec4 Position;
    vec2 TexCoords;
    vec3 Normal;
    vec3 WorldPos;
};
struct LampPixelToFrame
{
    vec4 Color;
};

uniform vec3 xLightPos;
uniform float xLightPower;
uniform float xAmbient;
uniform float xLightRange;
uniform sampler2D TextureSampler;

in vec2 v_TEXCOORD0;
in vec3 v_TEXCOORD1;
in vec3 v_TEXCOORD2;
layout(location = 0) out vec4 o_COLOR0;

#line 49 0
LampPixelToFrame LampPS(LampVertexToPixel PSIn)
{
#line 51 0
    LampPixelToFrame Output = LampPixelToFrame(vec4(float(0.0)));
#line 53 0
    vec3 toLight = xLightPos - PSIn.WorldPos;
#line 54 0
    float distance_ = length(toLight);
#line 55 0
    float facing = fx_saturate(dot(fx_normalize(PSIn.Normal), toLight / vec3(distance_)));
#line 56 0
    float falloff = fx_saturate(1.0 - distance_ / xLightRange);
#line 58 0
    vec4 baseColor = texture(TextureSampler, PSIn.TexCoords);
#line 59 0
    Output.Color = vec4(baseColor.rgb * vec3(facing * falloff * xLightPower + xAmbient), 1);
#line 61 0
    return Output;
}

void main()
{
    LampVertexToPixel fx_arg0;
    fx_arg0.Position = vec4(gl_FragCoord.xy, gl_FragCoord.z, 1.0 / gl_FragCoord.w);
    fx_arg0.TexCoords = v_TEXCOORD0;
    fx_arg0.Normal = v_TEXCOORD1;
    fx_arg0.WorldPos = v_TEXCOORD2;
    LampPixelToFrame fx_result = LampPS(fx_arg0);
    o_COLOR0 = fx_result.Color;
}
