#version 330 core

struct QuadVertexOutput
{
    vec4 Position;
    vec2 UV;
};

layout(location = 0) in vec3 a_POSITION0;
layout(location = 1) in vec3 a_TEXCOORD0;
out vec2 v_TEXCOORD0;

#line 68 0
QuadVertexOutput ScreenQuadVS(vec3 Position, vec3 TexCoord)
{
#line 70 0
    QuadVertexOutput OUT;
#line 71 0
    OUT.Position = vec4(Position, 1);
#line 72 0
    OUT.UV = TexCoord.xy;
#line 73 0
    return OUT;
}

void main()
{
    vec3 fx_arg0;
    vec3 fx_arg1;
    fx_arg0 = a_POSITION0;
    fx_arg1 = a_TEXCOORD0;
    QuadVertexOutput fx_result = ScreenQuadVS(fx_arg0, fx_arg1);
    vec4 fx_position = fx_result.Position;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_TEXCOORD0 = fx_result.UV;
}
