#version 330 core

struct VSOutput
{
    vec4 Position;
    float Depth;
};

uniform mat4 World;
uniform mat4 View;
uniform mat4 Projection;

layout(location = 0) in vec4 a_POSITION0;
out float v_TEXCOORD0;

#line 12 0
VSOutput MultiVS(vec4 position)
{
#line 14 0
    VSOutput output_;
#line 15 0
    vec4 world = World * position;
    vec4 view = View * world;
#line 16 0
    output_.Position = Projection * view;
#line 17 0
    output_.Depth = view.z;
#line 18 0
    return output_;
}

void main()
{
    vec4 fx_arg0;
    fx_arg0 = a_POSITION0;
    VSOutput fx_result = MultiVS(fx_arg0);
    vec4 fx_position = fx_result.Position;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_TEXCOORD0 = fx_result.Depth;
}
