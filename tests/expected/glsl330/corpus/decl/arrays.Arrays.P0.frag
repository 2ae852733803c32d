#version 330 core

int fx_idiv(int a, int b) { int z = int(b == 0); return (abs(a) / (abs(b) + z)) * sign(a) * sign(b) - z; }
ivec2 fx_idiv(ivec2 a, ivec2 b) { ivec2 z = ivec2(equal(b, ivec2(0))); return (abs(a) / (abs(b) + z)) * sign(a) * sign(b) - z; }
ivec3 fx_idiv(ivec3 a, ivec3 b) { ivec3 z = ivec3(equal(b, ivec3(0))); return (abs(a) / (abs(b) + z)) * sign(a) * sign(b) - z; }
ivec4 fx_idiv(ivec4 a, ivec4 b) { ivec4 z = ivec4(equal(b, ivec4(0))); return (abs(a) / (abs(b) + z)) * sign(a) * sign(b) - z; }
int fx_imod(int a, int b) { int z = int(b == 0); return (abs(a) % (abs(b) + z)) * sign(a) - z; }
ivec2 fx_imod(ivec2 a, ivec2 b) { ivec2 z = ivec2(equal(b, ivec2(0))); return (abs(a) % (abs(b) + z)) * sign(a) - z; }
ivec3 fx_imod(ivec3 a, ivec3 b) { ivec3 z = ivec3(equal(b, ivec3(0))); return (abs(a) % (abs(b) + z)) * sign(a) - z; }
ivec4 fx_imod(ivec4 a, ivec4 b) { ivec4 z = ivec4(equal(b, ivec4(0))); return (abs(a) % (abs(b) + z)) * sign(a) - z; }

vec2 Taps[4] = vec2[4](vec2(0.0, 0.0), vec2(1.0, 0.0), vec2(0.0, 1.0), vec2(1.0, 1.0));

in vec4 v_COLOR0;
layout(location = 0) out vec4 o_COLOR0;

#line 8 0
float Average(float values[4])
{
#line 10 0
    float sum = 0.0;
#line 11 0
    for (int i = 0; i < 4; i++)
    {
#line 13 0
        sum += values[i];
    }
#line 15 0
    return sum * 0.25;
}
#line 33 0
vec4 ArrayPS(vec4 color)
{
#line 35 0
    float weights[4];
#line 36 0
    float grid[4] = float[4](0.1, 0.2, 0.3, 0.4);
#line 37 0
    for (int i = 0; i < 4; i++)
    {
#line 39 0
        weights[i] = dot(Taps[i], color.rg) + grid[fx_idiv(i, 2) * 2 + fx_imod(i, 2)];
    }
#line 41 0
    return color * vec4(Average(weights));
}

void main()
{
    vec4 fx_arg0;
    fx_arg0 = v_COLOR0;
    vec4 fx_result = ArrayPS(fx_arg0);
    o_COLOR0 = fx_result;
}
