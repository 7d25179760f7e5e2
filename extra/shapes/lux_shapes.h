/* lux_shapes: glut's solids (sphere, cube, cone, cylinder, torus, Utah teapot) with analytic normals.
 *
 * Outside the core: the shapes know nothing of lux and send their geometry to a sink of GL-like
 * callbacks, so they can feed a lux context (lux_shape_sink_lux), a mesh collector or a file writer.
 *
 *   lux_shape_sink s = lux_shape_sink_lux(ctx);
 *   if (lux_shape_sphere(&s, 1.0f, 32, 16) != 0) ...   // bad arguments: nothing was emitted
 *
 * CONVENTIONS
 *   - Faces are counter-clockwise seen from outside (GL's default front face, LUX_CCW).
 *   - Normals are unit length and point outwards; they are those of the true surface (by inspection
 *     or from analytic derivatives), not of the polygons (the course notes: "use normals of actual
 *     surface, not polygons used to approximate the surface").
 *   - Each primitive is begin, then (normal, vertex) pairs, then end: a normal precedes every vertex.
 *   - Curved bands are quad strips and caps triangle fans, so each vertex of a strip is sent once.
 *   - Arguments: sizes must be finite and > 0; slices (sides) 3..LUX_SHAPE_MAX_DIVISIONS, stacks
 *     (rings) 1..LUX_SHAPE_MAX_DIVISIONS (the sphere needs stacks >= 2: one stack has no area, the
 *     torus rings >= 3). A bad argument, a NULL sink or a sink with a NULL callback returns -1 and
 *     emits nothing; success returns 0.
 *
 * TRIANGLES EMITTED (counting each quad as two)
 *   sphere    2 * slices * (stacks - 1)      (fans at the poles, quad strips between)
 *   cube      12                             (6 quads)
 *   cone      2 * slices * stacks            (base fan; quad strips; top band as triangles)
 *   cylinder  2 * slices * (stacks + 1)      (two cap fans, quad strips)
 *   torus     2 * sides * rings              (one quad strip per ring)
 *   teapot    32 * 2 * grid * grid           (32 patches, a quad strip per row; the poles of lid and
 *                                             bottom give 2 * 4 * grid zero-area triangles)
 */
#ifndef LUX_SHAPES_H
#define LUX_SHAPES_H

#include "lux/lux.h" /* lux_context and the LUX_* primitive values (header only) */

#ifdef __cplusplus
extern "C" {
#endif

/* Largest number of slices, stacks, sides, rings or teapot grid steps (4096^2 quads is already
 * 32 million triangles: anything larger is a mistake, and the counts stay far from INT_MAX). */
#define LUX_SHAPE_MAX_DIVISIONS 4096

/* Where shapes send their geometry: GL-like callbacks. mode is a lux primitive (LUX_TRIANGLES,
 * LUX_TRIANGLE_STRIP, LUX_QUAD_STRIP, LUX_QUADS, LUX_TRIANGLE_FAN, LUX_POLYGON), the same values as
 * GL. */
typedef struct lux_shape_sink {
    void *user;
    void (*begin)(void *user, unsigned mode);
    void (*normal)(void *user, float x, float y, float z);
    void (*vertex)(void *user, float x, float y, float z);
    void (*end)(void *user);
} lux_shape_sink;

/* A sink that emits through lux_begin/lux_normal3f/lux_vertex3f/lux_end (in lux_shapes_lux.c: the
 * only part of the library that needs liblux). */
lux_shape_sink lux_shape_sink_lux(lux_context *ctx);

/* A sink that collects whole shapes (vertices shared by strips are merged) and draws them with one
 * lux_multi_draw_elements per primitive type, so every vertex is transformed and lit once and the
 * work is split over the context's job runner. Same bytes as lux_shape_sink_lux. Draws leave the
 * vertex and normal arrays disabled and the colour array disabled; buffers come from malloc. */
typedef struct lux_shape_batch lux_shape_batch;
lux_shape_batch *lux_shape_batch_create(lux_context *ctx);   /* NULL when out of memory */
lux_shape_sink lux_shape_sink_batch(lux_shape_batch *b);
/* Draw what was collected and empty the batch: 0, or -1 when memory ran out while collecting
 * (then nothing was drawn). */
int lux_shape_batch_draw(lux_shape_batch *b);
void lux_shape_batch_destroy(lux_shape_batch *b);
/* Draw what was collected into ctx and keep it, so a shape built once draws every frame (its
 * tessellation and merging are half the cost of a dense shape): 0, or -1 as lux_shape_batch_draw. */
int lux_shape_batch_draw_kept(lux_shape_batch *b, lux_context *ctx);
/* The last normal the collected shape sent (what the current normal is after it in immediate mode). */
void lux_shape_batch_last_normal(const lux_shape_batch *b, float normal[3]);

/* Sphere centred at the origin; slices around the z axis, stacks from +z to -z; normals radial. */
int lux_shape_sphere(const lux_shape_sink *s, float radius, int slices, int stacks);
/* Cube centred at the origin, edge `size`, faces parallel to the axes. */
int lux_shape_cube(const lux_shape_sink *s, float size);
/* Cone along +z, base of radius `base` at z = 0 closed by a disc, apex at z = height. Side normals
 * point radially out and up; the apex is one vertex per slice with the normal of the slice middle. */
int lux_shape_cone(const lux_shape_sink *s, float base, float height, int slices, int stacks);
/* Cylinder along +z, z from 0 to height, closed by discs. */
int lux_shape_cylinder(const lux_shape_sink *s, float radius, float height, int slices, int stacks);
/* glutSolidTorus: inner = tube radius, outer = centre-circle radius, in the xy plane; normals radial
 * from the tube's centre circle. `sides` around the tube, `rings` around the z axis. */
int lux_shape_torus(const lux_shape_sink *s, float inner, float outer, int sides, int rings);
/* The Utah teapot from Newell's 32 bicubic Bezier patches, as glutSolidTeapot(size): the data scaled
 * by size / 2, turned so that the lid points to +y and the spout to +x, centred on the origin in y
 * (rim at y = 0.45 size). grid = subdivisions per patch edge (1..LUX_SHAPE_MAX_DIVISIONS). Normals
 * from the analytic patch derivatives; at the poles of lid and bottom, where one derivative
 * vanishes, from the limit (the cross product with the mixed derivative). Unlike glut's, faces are
 * counter-clockwise from outside. */
int lux_shape_teapot(const lux_shape_sink *s, float size, int grid);

#ifdef __cplusplus
}
#endif
#endif /* LUX_SHAPES_H */
