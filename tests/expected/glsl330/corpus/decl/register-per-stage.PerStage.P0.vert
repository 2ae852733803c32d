#version 330 core

uniform mat4 WorldViewProjection;
uniform vec4 DiffuseColor;

layout(location = 0) in vec4 a_POSITION0;
out vec4 v_COLOR0;

#line 5 0
vec4 StageVS(vec4 position, out vec4 color)
{
#line 7 0
    color = DiffuseColor;
#line 8 0
    return WorldViewProjection * position;
}

void main()
{
    vec4 fx_arg0;
    vec4 fx_arg1;
    fx_arg0 = a_POSITION0;
    vec4 fx_result = StageVS(fx_arg0, fx_arg1);
    vec4 fx_position = fx_result;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_COLOR0 = fx_arg1;
}
