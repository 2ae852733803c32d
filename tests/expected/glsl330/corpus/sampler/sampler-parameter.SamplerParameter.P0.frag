#version 330 core

uniform sampler2D SourceSampler;
uniform vec2 TexelSize;

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 7 0
vec4 Box4(sampler2D s, vec2 uv, vec2 texel)
{
#line 9 0
    return (texture(s, uv + vec2(-0.5, -0.5) * texel) + texture(s, uv + vec2(0.5, -0.5) * texel) + texture(s, uv + vec2(-0.5, 0.5) * texel) + texture(s, uv + vec2(0.5, 0.5) * texel)) * vec4(0.25);
}
#line 18 0
vec4 ParamPS(vec2 texCoord)
{
#line 20 0
    return Box4(SourceSampler, texCoord, TexelSize);
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = ParamPS(fx_arg0);
    o_COLOR0 = fx_result;
}
