#version 330 core

struct VSOutput
{
    vec4 Position;
    vec2 TexCoord;
};

uniform sampler2D fx_ColorMap_Trilinear;

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 34 0
vec4 MethodsPS(VSOutput input_)
{
#line 36 0
    vec4 biased = texture(fx_ColorMap_Trilinear, input_.TexCoord, -1.0);
#line 37 0
    vec4 graded = textureGrad(fx_ColorMap_Trilinear, input_.TexCoord, dFdx(input_.TexCoord) * vec2(2.0), dFdy(input_.TexCoord) * vec2(2.0));
#line 39 0
    return mix(biased, graded, vec4(0.5));
}

void main()
{
    VSOutput fx_arg0;
    fx_arg0.Position = vec4(gl_FragCoord.xy, gl_FragCoord.z, 1.0 / gl_FragCoord.w);
    fx_arg0.TexCoord = v_TEXCOORD0;
    vec4 fx_result = MethodsPS(fx_arg0);
    o_COLOR0 = fx_result;
}
