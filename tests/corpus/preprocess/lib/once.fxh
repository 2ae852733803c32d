#pragma once
// Without the pragma, a second include would redefine Brighten.
float4 Brighten(float4 color)
{
    return float4(color.rgb * 1.25, color.a);
}
