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
struct PlanetPixelToFrame
{
    vec4 Color;
};

uniform float xAmbient;
uniform vec4 xHazeColor;
uniform sampler2D TextureSampler;

in vec2 v_TEXCOORD0;
in vec3 v_TEXCOORD1;
in vec3 v_TEXCOORD2;
in float v_TEXCOORD3;
layout(location = 0) out vec4 o_COLOR0;

#line 60 0
PlanetPixelToFrame PlanetPS(PlanetVertexToPixel PSIn)
{
#line 62 0
    PlanetPixelToFrame Output = PlanetPixelToFrame(vec4(float(0.0)));
#line 64 0
    vec3 normal = fx_normalize(PSIn.Normal);
#line 65 0
    float sunlight = PSIn.Sunlight;
#line 68 0
    vec4 ground = texture(TextureSampler, PSIn.TexCoords);
#line 69 0
    vec3 night = ground.rgb * vec3(1.0, 0.8, 0.4) * vec3(0.15);
#line 70 0
    vec3 day = ground.rgb * vec3(fx_saturate(sunlight + xAmbient));
#line 72 0
    float edge = 1.0 - fx_saturate(dot(normal, fx_normalize(PSIn.ToCamera)));
#line 73 0
    float haze = edge * edge * edge * (0.3 + 0.7 * sunlight);
#line 75 0
    Output.Color = vec4(mix(night, day, vec3(sunlight)) + xHazeColor.rgb * vec3(haze), 1);
#line 76 0
    return Output;
}

void main()
{
    PlanetVertexToPixel fx_arg0;
    fx_arg0.Position = vec4(gl_FragCoord.xy, gl_FragCoord.z, 1.0 / gl_FragCoord.w);
    fx_arg0.TexCoords = v_TEXCOORD0;
    fx_arg0.Normal = v_TEXCOORD1;
    fx_arg0.ToCamera = v_TEXCOORD2;
    fx_arg0.Sunlight = v_TEXCOORD3;
    PlanetPixelToFrame fx_result = PlanetPS(fx_arg0);
    o_COLOR0 = fx_result.Color;
}
