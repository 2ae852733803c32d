#version 330 core

bool fx_isfinite(float x) { return abs(x) <= 3.402823466e+38; }
bvec2 fx_isfinite(vec2 x) { return lessThanEqual(abs(x), vec2(3.402823466e+38)); }
bvec3 fx_isfinite(vec3 x) { return lessThanEqual(abs(x), vec3(3.402823466e+38)); }
bvec4 fx_isfinite(vec4 x) { return lessThanEqual(abs(x), vec4(3.402823466e+38)); }
bool fx_any(bool x) { return x; }
bool fx_any(float x) { return x != float(0); }
bool fx_any(int x) { return x != int(0); }
bool fx_any(uint x) { return x != uint(0); }
bool fx_any(bvec2 x) { return any(x); }
bool fx_any(vec2 x) { return any(notEqual(x, vec2(0))); }
bool fx_any(ivec2 x) { return any(notEqual(x, ivec2(0))); }
bool fx_any(uvec2 x) { return any(notEqual(x, uvec2(0))); }
bool fx_any(bvec3 x) { return any(x); }
bool fx_any(vec3 x) { return any(notEqual(x, vec3(0))); }
bool fx_any(ivec3 x) { return any(notEqual(x, ivec3(0))); }
bool fx_any(uvec3 x) { return any(notEqual(x, uvec3(0))); }
bool fx_any(bvec4 x) { return any(x); }
bool fx_any(vec4 x) { return any(notEqual(x, vec4(0))); }
bool fx_any(ivec4 x) { return any(notEqual(x, ivec4(0))); }
bool fx_any(uvec4 x) { return any(notEqual(x, uvec4(0))); }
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

uniform vec4 Divisor;

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 10 0
vec4 PredPS(vec2 texCoord)
{
#line 12 0
    vec4 q = vec4(texCoord, 1.0, 1.0) / Divisor;
#line 13 0
    bvec4 bad = bvec4(uvec4(isnan(q)) | uvec4(isinf(q)));
#line 14 0
    vec4 safe = mix(q, vec4(0.0), bad);
#line 15 0
    bool finite = fx_all(fx_isfinite(q));
#line 16 0
    bool anyLarge = fx_any(greaterThan(safe, vec4(0.75)));
#line 17 0
    return vec4(safe.rgb, finite ? 1.0 : anyLarge ? 0.5 : 0.25);
}

void main()
{
    vec2 fx_arg0;
    fx_arg0 = v_TEXCOORD0;
    vec4 fx_result = PredPS(fx_arg0);
    o_COLOR0 = fx_result;
}
