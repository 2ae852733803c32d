// An #ifdef without its #endif.
#ifdef OPENGL
float4 Tint = float4(1.0, 1.0, 1.0, 1.0);

float4 TintPS() : COLOR0
{
    return Tint;
}
