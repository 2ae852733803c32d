#version 330 core

struct PSInput
{
    vec4 Diffuse;
    vec3 Specular;
    float FogFactor;
};

uniform vec3 FogColor;

in vec4 v_COLOR0;
in vec3 v_COLOR1;
in float v_TEXCOORD3;
layout(location = 0) out vec4 o_COLOR0;

#line 19 3
void AddSpecular(inout vec4 color, vec3 specular)
{
#line 21 3
    color.rgb += specular * vec3(color.a);
}
#line 14 3
void ApplyFog(inout vec4 color, float fogFactor)
{
#line 16 3
    color.rgb = mix(color.rgb, FogColor * vec3(color.a), vec3(fogFactor));
}
#line 60 0
vec4 BasicPS(PSInput pin)
{
#line 62 0
    vec4 color = pin.Diffuse;
#line 63 0
    AddSpecular(color, pin.Specular);
#line 64 0
    ApplyFog(color, pin.FogFactor);
#line 65 0
    return color;
}

void main()
{
    PSInput fx_arg0;
    fx_arg0.Diffuse = v_COLOR0;
    fx_arg0.Specular = v_COLOR1;
    fx_arg0.FogFactor = v_TEXCOORD3;
    vec4 fx_result = BasicPS(fx_arg0);
    o_COLOR0 = fx_result;
}
