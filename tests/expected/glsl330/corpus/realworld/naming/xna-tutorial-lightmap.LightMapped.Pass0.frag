#version 330 core

float fx_saturate(float x) { return x > 0.0 ? min(x, 1.0) : 0.0; }
vec2 fx_saturate(vec2 x) { return mix(vec2(0.0), min(x, vec2(1.0)), greaterThan(x, vec2(0.0))); }
vec3 fx_saturate(vec3 x) { return mix(vec3(0.0), min(x, vec3(1.0)), greaterThan(x, vec3(0.0))); }
vec4 fx_saturate(vec4 x) { return mix(vec4(0.0), min(x, vec4(1.0)), greaterThan(x, vec4(0.0))); }

struct LMVertexToPixel
{
    vec4 Position;
    vec2 TextureCoords;
    vec2 LightMapCoords;
};
struct LMPixelToFrame
{
    vec4 Color;
};

uniform float xLightMapStrength;
uniform sampler2D TextureSampler;
uniform sampler2D LightMapSampler;

in vec2 v_TEXCOORD0;
in vec2 v_TEXCOORD1;
layout(location = 0) out vec4 o_COLOR0;

#line 46 0
LMPixelToFrame LightMappedPS(LMVertexToPixel PSIn)
{
#line 48 0
    LMPixelToFrame Output = LMPixelToFrame(vec4(float(0.0)));
#line 50 0
    vec4 baseColor = texture(TextureSampler, PSIn.TextureCoords);
#line 51 0
    vec4 lighting = texture(LightMapSampler, PSIn.LightMapCoords);
#line 52 0
    Output.Color = vec4(fx_saturate(baseColor.rgb * lighting.rgb * vec3(xLightMapStrength)), 1);
#line 54 0
    return Output;
}

void main()
{
    LMVertexToPixel fx_arg0;
    fx_arg0.Position = vec4(gl_FragCoord.xy, gl_FragCoord.z, 1.0 / gl_FragCoord.w);
    fx_arg0.TextureCoords = v_TEXCOORD0;
    fx_arg0.LightMapCoords = v_TEXCOORD1;
    LMPixelToFrame fx_result = LightMappedPS(fx_arg0);
    o_COLOR0 = fx_result.Color;
}
