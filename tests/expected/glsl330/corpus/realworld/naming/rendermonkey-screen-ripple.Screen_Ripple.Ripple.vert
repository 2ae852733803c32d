#version 330 core

struct VS_OUTPUT
{
    vec4 Pos;
    vec2 texCoord;
};

layout(location = 0) in vec4 a_POSITION0;
out vec2 v_TEXCOORD0;

#line 24 0
VS_OUTPUT Screen_Ripple_Ripple_Vertex_Shader_main(vec4 Pos)
{
#line 26 0
    VS_OUTPUT Out;
#line 29 0
    Out.Pos = vec4(Pos.xy, 0, 1);
#line 30 0
    Out.texCoord = Pos.xy * vec2(0.5, -0.5) + vec2(0.5);
#line 32 0
    return Out;
}

void main()
{
    vec4 fx_arg0;
    fx_arg0 = a_POSITION0;
    VS_OUTPUT fx_result = Screen_Ripple_Ripple_Vertex_Shader_main(fx_arg0);
    vec4 fx_position = fx_result.Pos;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_TEXCOORD0 = fx_result.texCoord;
}
