// Includes cycle-b.fxh, which includes this file again.
#include "cycle-b.fxh"
float CycleA = 1.0;
