#version 330 core

vec4 fx_tex1Dlod(sampler2D s, vec4 t) { return textureLod(s, vec2(t.x, 0.5), t.w); }
vec4 fx_tex1Dproj(sampler2D s, vec4 t) { return texture(s, vec2(t.x / t.w, 0.5)); }
vec4 fx_tex3Dlod(sampler3D s, vec4 t) { return textureLod(s, t.xyz, t.w); }
vec4 fx_tex3Dproj(sampler3D s, vec4 t) { return texture(s, t.xyz / t.w); }
vec4 fx_texCUBEproj(samplerCube s, vec4 t) { return texture(s, t.xyz / t.w); }

uniform sampler2D GradientSampler;
uniform sampler3D NoiseSampler;
uniform samplerCube SkySampler;

in vec3 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 15 0
vec4 VolumePS(vec3 texCoord)
{
#line 17 0
    vec4 g = texture(GradientSampler, vec2(texCoord.x, 0.5)) + fx_tex1Dlod(GradientSampler, vec4(texCoord.x, 0.0, 0.0, 1.0));
#line 18 0
    vec4 n = texture(NoiseSampler, texCoord) + fx_tex3Dlod(NoiseSampler, vec4(texCoord, 2.0));
#line 19 0
    vec4 p = fx_tex3Dproj(NoiseSampler, vec4(texCoord, 2.0)) + fx_texCUBEproj(SkySampler, vec4(texCoord, 1.0));
#line 20 0
    vec4 gp = fx_tex1Dproj(GradientSampler, vec4(texCoord.x, 0.0, 0.0, 2.0));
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
