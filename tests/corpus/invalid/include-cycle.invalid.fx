// lib/cycle-a.fxh and lib/cycle-b.fxh include each other.
#include "lib/cycle-a.fxh"

float4 CyclePS() : COLOR0
{
    return float4(CycleA, CycleB, 0.0, 1.0);
}
