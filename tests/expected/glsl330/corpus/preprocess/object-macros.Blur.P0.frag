#version 330 core

uniform sampler2D SourceSampler;
uniform float Weights[4];

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 16 0
vec4 BlurPS(vec2 texCoord)
{
#line 18 0
    vec4 sum = vec4(0);
#line 19 0
    for (int i = 0; i < 4; i++)
    {
#line 21 0
        vec2 offset = vec2(float(i) * (1.0 / 256.0), 0.0);
#line 22 0
        sum += texture(SourceSampler, texCoord + offset) * vec4(Weights[i]);
    }
#line 24 0
    return sum * vec4(0.5 + 0.5 * cos(3.14159265 * texCoord.y));
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = BlurPS(fx_arg0);
    o_COLOR0 = fx_result;
}
