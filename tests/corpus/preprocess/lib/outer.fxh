// Includes its neighbours by names relative to lib/, not to the main file.
#include "transform.fxh"
#include "color.fxh"
