// An #error in the branch taken for OpenGL stops compilation with its message.
#if OPENGL
    #error This effect needs the Direct3D 11 profile
#endif

float4 NeverPS() : COLOR0
{
    return float4(1.0, 1.0, 1.0, 1.0);
}
