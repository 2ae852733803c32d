#version 330 core

struct Material
{
    vec3 Diffuse;
    float Shininess;
};

uniform vec4 Tint;
uniform mat3 ColorMatrix;
uniform float Kernel[3];
uniform vec2 Offsets[2];
Material DefaultMaterial = Material(vec3(0.8, 0.8, 0.8), 16.0);

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 24 0
vec4 ListPS(vec2 texCoord)
{
#line 26 0
    vec3 color = Tint.rgb * DefaultMaterial.Diffuse;
#line 27 0
    float blur = Kernel[0] * texCoord.x + Kernel[1] + Kernel[2] * texCoord.y;
#line 28 0
    vec2 shifted = texCoord + Offsets[0] * vec2(0.01) + Offsets[1] * vec2(0.02);
#line 29 0
    return vec4(ColorMatrix * (color * vec3(blur)) + shifted.xyx * vec3(0.0), 1.0);
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = ListPS(fx_arg0);
    o_COLOR0 = fx_result;
}
