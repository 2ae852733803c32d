#version 330 core

uniform sampler2D LightmapSampler;

in vec2 v_TEXCOORD1;
layout(location = 0) out vec4 o_COLOR0;

#line 20 0
vec4 LightmapPS(vec2 lightmapCoord)
{
#line 22 0
    return texture(LightmapSampler, lightmapCoord) * vec4(2.0);
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD1;
    vec4 fx_result = LightmapPS(fx_arg0);
    o_COLOR0 = fx_result;
}
