// Colour helpers; included from lib/outer.fxh by a path relative to this folder.
float3 Desaturate(float3 color, float amount)
{
    float luma = dot(color, float3(0.299, 0.587, 0.114));
    return lerp(color, luma.xxx, amount);
}
