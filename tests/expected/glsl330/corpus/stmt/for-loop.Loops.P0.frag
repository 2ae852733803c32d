#version 330 core

uniform sampler2D SourceSampler;
uniform vec2 TexelSize;

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 12 0
vec4 ForPS(vec2 texCoord)
{
#line 14 0
    vec4 sum = vec4(0);
#line 15 0
    for (int x = -2; x <= 2; x++)
    {
#line 17 0
        for (int y = 2; y >= -2; --y)
        {
#line 19 0
            sum += texture(SourceSampler, texCoord + vec2(x, y) * TexelSize);
        }
    }
#line 22 0
    int k = 0;
#line 23 0
    for (; k < 3; )
    {
#line 25 0
        sum *= vec4(0.99);
#line 26 0
        k += 1;
    }
#line 28 0
    return sum / vec4(25.0);
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = ForPS(fx_arg0);
    o_COLOR0 = fx_result;
}
