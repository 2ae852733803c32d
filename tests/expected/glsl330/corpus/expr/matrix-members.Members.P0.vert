#version 330 core

uniform mat4 World;
uniform mat4 ViewProjection;

layout(location = 0) in vec4 a_POSITION0;
out vec3 v_TEXCOORD0;

#line 5 0
vec4 MemberVS(vec4 position, out vec3 outColor)
{
#line 7 0
    mat4 world = World;
#line 8 0
    vec3 translation = vec3(world[3][0], world[3][1], world[3][2]);
#line 9 0
    vec3 translationAgain = vec3(world[3][0], world[3][1], world[3][2]);
#line 10 0
    float scaleX = world[0][0];
#line 11 0
    float scaleY = world[1][1];
#line 12 0
    world[3][0] = 0.0;
#line 13 0
    world[3][1] = vec2(0.0, 0.0).x, world[3][2] = vec2(0.0, 0.0).y;
#line 14 0
    outColor = (translation + translationAgain) * vec3(0.5) + vec3(scaleX, scaleY, world[3][3]);
#line 15 0
    return ViewProjection * (world * position);
}

void main()
{
    vec4 fx_arg0;
    vec3 fx_arg1;
    fx_arg0 = a_POSITION0;
    vec4 fx_result = MemberVS(fx_arg0, fx_arg1);
    vec4 fx_position = fx_result;
    gl_Position = vec4(fx_position.x, -fx_position.y, 2.0 * fx_position.z - fx_position.w, fx_position.w);
    v_TEXCOORD0 = fx_arg1;
}
