#include "cycle-a.fxh"
float CycleB = 2.0;
