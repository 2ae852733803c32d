#version 330 core

struct VertexShaderOutput
{
    vec4 Position;
    vec4 Color;
    vec2 TextureCoordinates;
};

uniform sampler2D TextureSampler;

in vec4 v_COLOR0;
in vec2 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

#line 57 0
vec4 MainPS(VertexShaderOutput input_)
{
#line 59 0
    return texture(TextureSampler, input_.TextureCoordinates) * input_.Color;
}

void main()
{
    VertexShaderOutput fx_arg0;
    fx_arg0.Position = vec4(gl_FragCoord.xy, gl_FragCoord.z, 1.0 / gl_FragCoord.w);
    fx_arg0.Color = v_COLOR0;
    fx_arg0.TextureCoordinates = v_TEXCOORD0;
    vec4 fx_result = MainPS(fx_arg0);
    o_COLOR0 = fx_result;
}
