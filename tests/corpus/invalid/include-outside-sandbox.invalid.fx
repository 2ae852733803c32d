// Includes may not leave the effect's directory and the include directories.
#include "../../conftest.py"

float4 EscapePS() : COLOR0
{
    return float4(1.0, 1.0, 1.0, 1.0);
}
