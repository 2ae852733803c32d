#version 330 core

uniform vec4 DiffuseColor;
uniform vec3 FogColor;
uniform sampler2D DiffuseSampler;
uniform sampler2D DetailSampler;

in vec2 v_TEXCOORD0;
in float v_TEXCOORD1;
layout(location = 0) out vec4 o_COLOR0;

#line 33 0
vec4 RegisterPS(vec2 texCoord, float fog)
{
#line 35 0
    vec4 color = texture(DiffuseSampler, texCoord) * texture(DetailSampler, texCoord * vec2(8.0));
#line 36 0
    color *= DiffuseColor;
#line 37 0
    color.rgb = mix(color.rgb, FogColor, vec3(fog));
#line 38 0
    return color;
}

void main()
{
    vec2 fx_arg0;
    float fx_arg1;
    fx_arg0 = v_TEXCOORD0;
    fx_arg1 = v_TEXCOORD1;
    vec4 fx_result = RegisterPS(fx_arg0, fx_arg1);
    o_COLOR0 = fx_result;
}
