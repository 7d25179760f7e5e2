/* The fixed-point pipeline: the same templates instantiated over S15.16 (lib/math/scalar_fixed.h). */
#include "lux_internal.h"
#include "math/scalar_fixed.h"
#include "pipeline/state.inc"
#include "pipeline/light.inc"
#include "pipeline/primitive.inc"
