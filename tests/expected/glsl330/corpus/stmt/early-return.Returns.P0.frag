#version 330 core

float fx_saturate(float x) { return x > 0.0 ? min(x, 1.0) : 0.0; }
vec2 fx_saturate(vec2 x) { return mix(vec2(0.0), min(x, vec2(1.0)), greaterThan(x, vec2(0.0))); }
vec3 fx_saturate(vec3 x) { return mix(vec3(0.0), min(x, vec3(1.0)), greaterThan(x, vec3(0.0))); }
vec4 fx_saturate(vec4 x) { return mix(vec4(0.0), min(x, vec4(1.0)), greaterThan(x, vec4(0.0))); }
bool fx_all(bool x) { return x; }
bool fx_all(float x) { return x != float(0); }
bool fx_all(int x) { return x != int(0); }
bool fx_all(uint x) { return x != uint(0); }
bool fx_all(bvec2 x) { return all(x); }
bool fx_all(vec2 x) { return all(notEqual(x, vec2(0))); }
bool fx_all(ivec2 x) { return all(notEqual(x, ivec2(0))); }
bool fx_all(uvec2 x) { return all(notEqual(x, uvec2(0))); }
bool fx_all(bvec3 x) { return all(x); }
bool fx_all(vec3 x) { return all(notEqual(x, vec3(0))); }
bool fx_all(ivec3 x) { return all(notEqual(x, ivec3(0))); }
bool fx_all(uvec3 x) { return all(notEqual(x, uvec3(0))); }
bool fx_all(bvec4 x) { return all(x); }
bool fx_all(vec4 x) { return all(notEqual(x, vec4(0))); }
bool fx_all(ivec4 x) { return all(notEqual(x, ivec4(0))); }
bool fx_all(uvec4 x) { return all(notEqual(x, uvec4(0))); }

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 4 0
float Band(float x)
{
#line 6 0
    if (x < 0.33)
    {
#line 7 0
        return 0.0;
    }
#line 8 0
    if (x < 0.66)
    {
#line 9 0
        return 0.5;
    }
#line 10 0
    return 1.0;
}
#line 13 0
void Clamp01(inout vec3 color)
{
#line 15 0
    if (fx_all(lessThanEqual(color, vec3(1.0))))
    {
#line 16 0
        return;
    }
#line 17 0
    color = fx_saturate(color);
}
#line 25 0
vec4 ReturnPS(vec2 texCoord)
{
#line 27 0
    vec3 color = vec3(Band(texCoord.x), Band(texCoord.y), 1.5);
#line 28 0
    Clamp01(color);
#line 29 0
    return vec4(color, 1.0);
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = ReturnPS(fx_arg0);
    o_COLOR0 = fx_result;
}
