// sin, cos, tan, asin, acos, atan, atan2, sinh, cosh, tanh, sincos, radians and degrees.
float4x4 WorldViewProjection;
float Time;

float4 TrigVS(float4 position : POSITION0, inout float2 texCoord : TEXCOORD0) : POSITION0
{
    float s, c;
    sincos(Time, s, c);
    position.xz = float2(position.x * c - position.z * s, position.x * s + position.z * c);
    return mul(position, WorldViewProjection);
}

float4 TrigPS(float2 texCoord : TEXCOORD0) : COLOR0
{
    float2 centred = texCoord * 2.0 - 1.0;
    float angle = atan2(centred.y, centred.x);
    float turns = degrees(angle) / 360.0 + radians(90.0) * 0.0;
    float wave = sin(angle * 6.0) * cos(Time) + tan(0.25);
    float inverse = asin(centred.x * 0.5) + acos(centred.y * 0.5) + atan(centred.x);
    float hyper = sinh(0.5) + cosh(0.5) + tanh(centred.y);
    return float4(frac(turns), wave * 0.5 + 0.5, frac(inverse + hyper), 1.0);
}

technique Trig
{
    pass P0
    {
        VertexShader = compile vs_3_0 TrigVS();
        PixelShader = compile ps_3_0 TrigPS();
    }
}
