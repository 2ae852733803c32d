// A function-like macro invoked with the wrong number of arguments.
#define BLEND(a, b, t) lerp(a, b, t)

float4 From = float4(0.0, 0.0, 0.0, 1.0);
float4 To = float4(1.0, 1.0, 1.0, 1.0);

float4 BlendPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    return BLEND(From, To);
}
