#version 330 core

uniform sampler1D GradientSampler;
uniform sampler3D NoiseSampler;
uniform samplerCube SkySampler;

in vec3 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 15 0
vec4 VolumePS(vec3 texCoord)
{
#line 17 0
    vec4 g = texture(GradientSampler, texCoord.x) + textureLod(GradientSampler, vec4(texCoord.x, 0.0, 0.0, 1.0).x, vec4(texCoord.x, 0.0, 0.0, 1.0).w);
#line 18 0
    vec4 n = texture(NoiseSampler, texCoord) + textureLod(NoiseSampler, vec4(texCoord, 2.0).xyz, vec4(texCoord, 2.0).w);
#line 19 0
    vec4 p = textureProj(NoiseSampler, vec4(texCoord, 2.0)) + texture(SkySampler, vec4(texCoord, 1.0).xyz);
#line 20 0
    vec4 gp = textureProj(GradientSampler, vec4(texCoord.x, 0.0, 0.0, 2.0).xw);
#line 21 0
    return (g + n + p + gp) * vec4(0.125);
}

void main()
{
    vec3 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = VolumePS(fx_arg0);
    o_COLOR0 = fx_result;
}
