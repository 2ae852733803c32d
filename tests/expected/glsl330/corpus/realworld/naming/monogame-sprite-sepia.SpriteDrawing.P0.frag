#version 330 core

float fx_saturate(float x) { return x > 0.0 ? min(x, 1.0) : 0.0; }
vec2 fx_saturate(vec2 x) { return mix(vec2(0.0), min(x, vec2(1.0)), greaterThan(x, vec2(0.0))); }
vec3 fx_saturate(vec3 x) { return mix(vec3(0.0), min(x, vec3(1.0)), greaterThan(x, vec3(0.0))); }
vec4 fx_saturate(vec4 x) { return mix(vec4(0.0), min(x, vec4(1.0)), greaterThan(x, vec4(0.0))); }

struct VertexShaderOutput
{
    vec4 Position;
    vec4 Color;
    vec2 TextureCoordinates;
};

uniform sampler2D SpriteTextureSampler;
uniform float Vignette;

in vec4 v_COLOR0;
in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 30 0
vec4 MainPS(VertexShaderOutput input_)
{
#line 32 0
    vec4 color = texture(SpriteTextureSampler, input_.TextureCoordinates) * input_.Color;
#line 33 0
    float luminance = dot(color.rgb, vec3(0.299, 0.587, 0.114));
#line 34 0
    vec3 sepia = vec3(luminance) * vec3(1.2, 1.0, 0.75);
#line 36 0
    vec2 fromCentre = input_.TextureCoordinates - vec2(0.5);
#line 37 0
    float darken = 1.0 - Vignette * dot(fromCentre, fromCentre) * 2.0;
#line 39 0
    return vec4(fx_saturate(sepia * vec3(darken)), color.a);
}

void main()
{
    VertexShaderOutput fx_arg0;
    fx_arg0.Position = vec4(gl_FragCoord.xy, gl_FragCoord.z, 1.0 / gl_FragCoord.w);
    fx_arg0.Color = v_COLOR0;
    fx_arg0.TextureCoordinates = v_TEXCOORD0;
    vec4 fx_result = MainPS(fx_arg0);
    o_COLOR0 = fx_result;
}
