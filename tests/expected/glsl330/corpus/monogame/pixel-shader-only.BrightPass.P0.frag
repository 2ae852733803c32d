#version 330 core

float fx_saturate(float x) { return x > 0.0 ? min(x, 1.0) : 0.0; }
vec2 fx_saturate(vec2 x) { return mix(vec2(0.0), min(x, vec2(1.0)), greaterThan(x, vec2(0.0))); }
vec3 fx_saturate(vec3 x) { return mix(vec3(0.0), min(x, vec3(1.0)), greaterThan(x, vec3(0.0))); }
vec4 fx_saturate(vec4 x) { return mix(vec4(0.0), min(x, vec4(1.0)), greaterThan(x, vec4(0.0))); }

uniform sampler2D TextureSampler;
uniform float Threshold;

in vec4 v_COLOR0;
in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 12 0
vec4 BrightPassPS(vec4 color, vec2 texCoord)
{
#line 14 0
    vec4 source = texture(TextureSampler, texCoord) * color;
#line 15 0
    float luma = dot(source.rgb, vec3(0.2126, 0.7152, 0.0722));
#line 16 0
    return source * vec4(fx_saturate((luma - Threshold) / (1.0 - Threshold)));
}

void main()
{
    vec4 fx_arg0;
    vec2 fx_arg1;
    fx_arg0 = v_COLOR0;
    fx_arg1 = v_TEXCOORD0;
    vec4 fx_result = BrightPassPS(fx_arg0, fx_arg1);
    o_COLOR0 = fx_result;
}
