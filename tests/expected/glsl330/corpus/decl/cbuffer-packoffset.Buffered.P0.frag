#version 330 core

uniform vec4 Tint;
uniform float Intensity;

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 16 0
vec4 BufferPS(vec4 position, vec2 texCoord)
{
#line 18 0
    return Tint * vec4(Intensity) * vec4(fract(texCoord), 1.0, 1.0);
}

void main()
{
    vec4 fx_arg0;
    vec2 fx_arg1;
    fx_arg0 = vec4(gl_FragCoord.xy, gl_FragCoord.z, 1.0 / gl_FragCoord.w);
    fx_arg1 = v_TEXCOORD0;
    vec4 fx_result = BufferPS(fx_arg0, fx_arg1);
    o_COLOR0 = fx_result;
}
