#version 330 core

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

struct VSOutput
{
    vec4 Position;
    vec4 Color;
    vec2 TexCoord;
};

vec4 Stripes[3] = vec4[3](vec4(1.0, 0.2, 0.2, 1.0), vec4(0.2, 1.0, 0.2, 1.0), vec4(0.2, 0.2, 1.0, 1.0));
float StripeWidth = 1.0 / 3.0;

in vec4 v_COLOR0;
in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 36 0
vec4 StripePS(VSOutput input_)
{
#line 38 0
    int index = int(input_.TexCoord.x / StripeWidth);
#line 39 0
    vec4 stripe = Stripes[2];
#line 40 0
    for (int i = 0; i < 2; i++)
    {
#line 42 0
        if (index == i)
        {
#line 43 0
            stripe = Stripes[i];
        }
    }
#line 45 0
    if (fx_any(lessThan(input_.Color.rgb, vec3(0.01))))
    {
#line 46 0
        stripe.rgb *= vec3(0.5);
    }
#line 47 0
    return stripe * input_.Color;
}

void main()
{
    VSOutput fx_arg0;
    fx_arg0.Position = vec4(gl_FragCoord.xy, gl_FragCoord.z, 1.0 / gl_FragCoord.w);
    fx_arg0.Color = v_COLOR0;
    fx_arg0.TexCoord = v_TEXCOORD0;
    vec4 fx_result = StripePS(fx_arg0);
    o_COLOR0 = fx_result;
}
