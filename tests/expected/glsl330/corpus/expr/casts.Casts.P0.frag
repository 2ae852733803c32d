#version 330 core

float fx_normalize(float x) { return abs(x) > 0.0 || isnan(x) ? x / abs(x) : 0.0; }
vec2 fx_normalize(vec2 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec2(0.0); }
vec3 fx_normalize(vec3 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec3(0.0); }
vec4 fx_normalize(vec4 v) { return dot(v, v) > 0.0 || isnan(dot(v, v)) ? normalize(v) : vec4(0.0); }
int fx_imod(int a, int b) { int z = int(b == 0); return (abs(a) % (abs(b) + z)) * sign(a) - z; }
ivec2 fx_imod(ivec2 a, ivec2 b) { ivec2 z = ivec2(equal(b, ivec2(0))); return (abs(a) % (abs(b) + z)) * sign(a) - z; }
ivec3 fx_imod(ivec3 a, ivec3 b) { ivec3 z = ivec3(equal(b, ivec3(0))); return (abs(a) % (abs(b) + z)) * sign(a) - z; }
ivec4 fx_imod(ivec4 a, ivec4 b) { ivec4 z = ivec4(equal(b, ivec4(0))); return (abs(a) % (abs(b) + z)) * sign(a) - z; }

in vec3 v_TEXCOORD0;
in vec2 v_TEXCOORD1;
layout(location = 0) out vec4 o_COLOR0;

#line 22 0
vec4 CastPS(vec3 normal, vec2 texCoord)
{
#line 24 0
    int cell = int(texCoord.x * 8.0);
#line 25 0
    float shade = float(cell) / 8.0;
#line 26 0
    bool odd = bool(fx_imod(cell, 2));
#line 27 0
    vec3 n = fx_normalize(normal);
#line 28 0
    vec4 color = vec4(n * vec3(0.5) + vec3(0.5), 1.0);
#line 29 0
    return color * vec4(odd ? shade : 1.0 - shade);
}

void main()
{
    vec3 fx_arg0;
    vec2 fx_arg1;
    fx_arg0 = v_TEXCOORD0;
    fx_arg1 = v_TEXCOORD1;
    vec4 fx_result = CastPS(fx_arg0, fx_arg1);
    o_COLOR0 = fx_result;
}
