// The header named here does not exist next to this file or in the include directory.
#include "NoSuchHeader.fxh"

float4 MissingPS() : COLOR0
{
    return float4(1.0, 1.0, 1.0, 1.0);
}
