/* lux_gl: the current context of <lux/gl.h>, the only global state in lux (see that header). */
#include "lux/gl.h"

/* One per program, not per thread: GL-style calls belong to one thread (documented in gl.h). */
static lux_context *luxgl_current_context;

void luxgl_make_current(lux_context *ctx)
{
    luxgl_current_context = ctx;
}

lux_context *luxgl_current(void)
{
    return luxgl_current_context;
}
