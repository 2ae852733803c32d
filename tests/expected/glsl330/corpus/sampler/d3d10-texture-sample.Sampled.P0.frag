#version 330 core

struct VSOutput
{
    vec4 Position;
    vec2 TexCoord;
};

uniform sampler2D fx_DiffuseTexture_LinearWrap;

in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 26 0
vec4 SamplePS(VSOutput input_)
{
#line 28 0
    return texture(fx_DiffuseTexture_LinearWrap, input_.TexCoord);
}

void main()
{
    VSOutput fx_arg0;
    fx_arg0.Position = vec4(gl_FragCoord.xy, gl_FragCoord.z, 1.0 / gl_FragCoord.w);
    fx_arg0.TexCoord = v_TEXCOORD0;
    vec4 fx_result = SamplePS(fx_arg0);
    o_COLOR0 = fx_result;
}
