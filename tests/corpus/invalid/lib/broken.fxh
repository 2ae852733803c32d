// Included by error-in-header.invalid.fx.
float4 Shade(float3 normal)
{
    return float4(normal * Intensty, 1.0);
}
