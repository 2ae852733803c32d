#version 330 core

float fx_saturate(float x) { return x > 0.0 ? min(x, 1.0) : 0.0; }
vec2 fx_saturate(vec2 x) { return mix(vec2(0.0), min(x, vec2(1.0)), greaterThan(x, vec2(0.0))); }
vec3 fx_saturate(vec3 x) { return mix(vec3(0.0), min(x, vec3(1.0)), greaterThan(x, vec3(0.0))); }
vec4 fx_saturate(vec4 x) { return mix(vec4(0.0), min(x, vec4(1.0)), greaterThan(x, vec4(0.0))); }

uniform sampler2D Scene;
uniform float fTime0_X;
uniform float fWaveCount;
uniform float fStrength;

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 71 0
vec4 Screen_Ripple_Ripple_Pixel_Shader_main(vec2 texCoord)
{
#line 73 0
    vec2 vFromCentre = texCoord - vec2(0.5);
#line 74 0
    float fDistance = length(vFromCentre);
#line 75 0
    float fWave = sin(fDistance * fWaveCount * 6.2832 - fTime0_X * 4.0);
#line 78 0
    vec2 vOffset = vFromCentre / vec2(max(fDistance, 0.001)) * vec2(fWave) * vec2(fStrength) * vec2(fx_saturate(1.0 - fDistance * 1.4));
#line 79 0
    vec4 vScene = texture(Scene, texCoord + vOffset);
#line 81 0
    return vec4(vScene.rgb * vec3(0.9 + 0.1 * fWave), 1);
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = Screen_Ripple_Ripple_Pixel_Shader_main(fx_arg0);
    o_COLOR0 = fx_result;
}
