#version 330 core

uniform float Amount;
uniform sampler2D SpriteTextureSampler;

in vec4 v_COLOR0;
in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 28 0
vec4 SepiaPS(vec4 color, vec2 texCoord)
{
#line 30 0
    vec4 source = texture(SpriteTextureSampler, texCoord) * color;
#line 31 0
    vec3 sepia = vec3(dot(source.rgb, vec3(0.393, 0.769, 0.189)), dot(source.rgb, vec3(0.349, 0.686, 0.168)), dot(source.rgb, vec3(0.272, 0.534, 0.131)));
#line 34 0
    return vec4(mix(source.rgb, sepia, vec3(Amount)), source.a);
}

void main()
{
    vec4 fx_arg0;
    vec2 fx_arg1;
    fx_arg0 = v_COLOR0;
    fx_arg1 = v_TEXCOORD0;
    vec4 fx_result = SepiaPS(fx_arg0, fx_arg1);
    o_COLOR0 = fx_result;
}
