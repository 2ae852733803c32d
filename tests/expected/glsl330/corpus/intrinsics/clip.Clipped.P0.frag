#version 330 core

void fx_clip(float x) { if (x < 0.0) discard; }
void fx_clip(vec2 x) { if (any(lessThan(x, vec2(0.0)))) discard; }
void fx_clip(vec3 x) { if (any(lessThan(x, vec3(0.0)))) discard; }
void fx_clip(vec4 x) { if (any(lessThan(x, vec4(0.0)))) discard; }

uniform sampler2D FoliageSampler;
uniform float AlphaCutoff;

in vec2 v_TEXCOORD0;
in float v_TEXCOORD1;
layout(location = 0) out vec4 o_COLOR0;

#line 24 0
vec4 ClipPS(vec2 texCoord, float planeDistance)
{
#line 26 0
    vec4 color = texture(FoliageSampler, texCoord);
#line 27 0
    fx_clip(color.a - AlphaCutoff);
#line 28 0
    fx_clip(vec3(planeDistance, texCoord) + vec3(0.001));
#line 29 0
    return color;
}

void main()
{
    vec2 fx_arg0;
    float fx_arg1;
    fx_arg0 = v_TEXCOORD0;
    fx_arg1 = v_TEXCOORD1;
    vec4 fx_result = ClipPS(fx_arg0, fx_arg1);
    o_COLOR0 = fx_result;
}
