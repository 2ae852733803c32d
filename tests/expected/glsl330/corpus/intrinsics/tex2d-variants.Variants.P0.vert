#version 330 core

struct VSOutput
{
    vec4 Position;
    vec2 TexCoord;
    vec4 Projected;
};

uniform mat4 WorldViewProjection;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
out vec2 v_TEXCOORD0;
out vec4 v_TEXCOORD1;

#line 13 0
VSOutput TexVS(vec4 position, vec2 texCoord)
{
#line 15 0
    VSOutput output_;
#line 16 0
    output_.Position = WorldViewProjection * position;
#line 17 0
    output_.TexCoord = texCoord;
#line 18 0
    output_.Projected = output_.Position;
#line 19 0
    return output_;
}

void main()
{
    vec4 fx_arg0;
    vec2 fx_arg1;
    fx_arg0 = a_POSITION0;
    fx_arg1 = a_TEXCOORD0;
    VSOutput fx_result = TexVS(fx_arg0, fx_arg1);
    vec4 fx_position = fx_result.Position;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_TEXCOORD0 = fx_result.TexCoord;
    v_TEXCOORD1 = fx_result.Projected;
}
