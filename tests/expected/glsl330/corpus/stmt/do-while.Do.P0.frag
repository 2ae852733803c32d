#version 330 core

uniform int Octaves;

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 10 0
vec4 DoPS(vec2 texCoord)
{
#line 12 0
    float value = 0.0;
#line 13 0
    float amplitude = 0.5;
#line 14 0
    float frequency = 1.0;
#line 15 0
    int octave = 0;
#line 16 0
    do
    {
#line 18 0
        value += amplitude * sin(texCoord.x * frequency * 6.28318);
#line 19 0
        amplitude *= 0.5;
#line 20 0
        frequency *= 2.0;
#line 21 0
        octave++;
    }
    while (octave < Octaves);
#line 23 0
    return vec4(vec3(value) * vec3(0.5) + vec3(0.5), 1.0);
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = DoPS(fx_arg0);
    o_COLOR0 = fx_result;
}
