/* The float pipeline: the pipeline templates instantiated over float (lib/math/scalar_float.h). */
#include "lux_internal.h"
#ifndef LUX_NO_FLOAT
#include "math/scalar_float.h"
#include "pipeline/state.inc"
#include "pipeline/light.inc"
#include "pipeline/primitive.inc"
#else
typedef int lux__no_float_pipeline; /* ISO C wants a declaration in every file */
#endif
