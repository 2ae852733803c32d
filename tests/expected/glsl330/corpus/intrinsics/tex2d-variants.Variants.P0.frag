#version 330 core

vec4 fx_tex2Dlod(sampler2D s, vec4 t) { return textureLod(s, t.xy, t.w); }
vec4 fx_tex2Dbias(sampler2D s, vec4 t) { return texture(s, t.xy, t.w); }
vec4 fx_tex2Dproj(sampler2D s, vec4 t) { return texture(s, t.xy / t.w); }

uniform sampler2D DiffuseSampler;

in vec2 v_TEXCOORD0;
in vec4 v_TEXCOORD1;
layout(location = 0) out vec4 o_COLOR0;

#line 22 0
vec4 TexPS(vec2 texCoord, vec4 projected)
{
#line 24 0
    vec4 plain = texture(DiffuseSampler, texCoord);
#line 25 0
    vec4 proj = fx_tex2Dproj(DiffuseSampler, projected);
#line 26 0
    vec4 biased = fx_tex2Dbias(DiffuseSampler, vec4(texCoord, 0.0, 1.5));
#line 27 0
    vec4 graded = textureGrad(DiffuseSampler, texCoord, dFdx(texCoord), dFdy(texCoord));
#line 28 0
    vec4 level = fx_tex2Dlod(DiffuseSampler, vec4(texCoord, 0.0, 2.0));
#line 29 0
    vec4 derivs = textureGrad(DiffuseSampler, texCoord, dFdx(texCoord) * vec2(0.5), dFdy(texCoord) * vec2(0.5));
#line 30 0
    return (plain + proj + biased + graded + level + derivs) / vec4(6.0);
}

void main()
{
    vec2 fx_arg0;
    vec4 fx_arg1;
    fx_arg0 = v_TEXCOORD0;
    fx_arg1 = v_TEXCOORD1;
    vec4 fx_result = TexPS(fx_arg0, fx_arg1);
    o_COLOR0 = fx_result;
}
