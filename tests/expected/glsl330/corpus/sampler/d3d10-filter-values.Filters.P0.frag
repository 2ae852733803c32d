#version 330 core

uniform sampler2D fx_Detail_PointSampler;
uniform sampler2D fx_Detail_MixedSampler;
uniform sampler2D fx_Detail_AnisoSampler;

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 23 0
vec4 FilterPS(vec4 position, vec2 texCoord)
{
#line 25 0
    return texture(fx_Detail_PointSampler, texCoord) * vec4(0.25) + texture(fx_Detail_MixedSampler, texCoord) * vec4(0.25) + texture(fx_Detail_AnisoSampler, texCoord * vec2(1.2) - vec2(0.1)) * vec4(0.5);
}

void main()
{
    vec4 fx_arg0;
    vec2 fx_arg1;
    fx_arg0 = vec4(gl_FragCoord.xy, gl_FragCoord.z, 1.0 / gl_FragCoord.w);
    fx_arg1 = v_TEXCOORD0;
    vec4 fx_result = FilterPS(fx_arg0, fx_arg1);
    o_COLOR0 = fx_result;
}
