/* lux_shape_sink_lux: a shape sink that draws into a lux context (the only part of lux_shapes that
 * needs liblux). */
#include "shapes/lux_shapes.h"

static void sink_begin(void *user, unsigned mode)
{
    lux_begin((lux_context *)user, mode);
}

static void sink_normal(void *user, float x, float y, float z)
{
    lux_normal3f((lux_context *)user, x, y, z);
}

static void sink_vertex(void *user, float x, float y, float z)
{
    lux_vertex3f((lux_context *)user, x, y, z);
}

static void sink_end(void *user)
{
    lux_end((lux_context *)user);
}

lux_shape_sink lux_shape_sink_lux(lux_context *ctx)
{
    lux_shape_sink s;
    s.user = ctx;
    s.begin = sink_begin;
    s.normal = sink_normal;
    s.vertex = sink_vertex;
    s.end = sink_end;
    return s;
}
