/* lux_obj: Wavefront OBJ meshes and their MTL materials for lux (outside the core: C++ inside, a C
 * interface outside; parsing by Debian's tinyobjloader).
 *
 *   lux_obj_mesh *mesh;
 *   char err[512];
 *   if (lux_obj_load("bunny.obj", &mesh, err, sizeof err) != 0) { fprintf(stderr, "%s\n", err); ... }
 *   lux_obj_smooth_normals(mesh, 180, err, sizeof err);   // optional: faces without vn get normals
 *   lux_obj_draw(ctx, mesh, LUX_OBJ_MTL);                 // array drawing, lit once per vertex
 *   lux_obj_free(mesh);
 *
 * What is read: `v` positions (x y z; a w or vertex colours after them are ignored), `vn` normals,
 * `f` faces of 3..255 corners `v`, `v/vt`, `v/vt/vn` or `v//vn` (indices from 1, or negative:
 * relative to the last one defined), split as fans (0,1,2), (0,2,3), ...; `usemtl` with the
 * `mtllib` files beside the OBJ (Ka, Kd, Ks, Ke, Ns, d), when materials are asked for (otherwise
 * `mtllib` opens nothing). Texture coordinates, lines (`l`), points (`p`), groups and smoothing
 * groups are accepted and not drawn.
 *
 * What is refused, with "FILE:LINE: message" (or "FILE: message" when no line applies): a missing
 * or unreadable file, NUL bytes (binary data), UTF-16 text, a `v` or `vn` line without 3 numbers, a
 * number that is not decimal ("nan", "inf", "1.0+e2", hex) or does not fit a float, an index that is
 * 0, not an integer, or out of range (including negative indices reaching before the first vertex),
 * a face with fewer than 3 or more than 255 corners, more than LUX_OBJ_MAX_COUNT positions, normals,
 * triangles or vertices (distinct position and normal pairs), and a file with no face at all. In an MTL read, refused as "MTL:LINE: message" (or
 * "MTL: message"): more than LUX_OBJ_MAX_MTL_SIZE bytes, more than LUX_OBJ_MAX_MATERIALS materials
 * in the mesh, a Ka, Kd, Ks, Ke, Ns, d or Tr value that is not a decimal number within float range
 * (read as strictly as the OBJ's), and a colour of other than 1 or 3 numbers (one number is grey,
 * as the MTL format says: `Kd 0.5` is 0.5 0.5 0.5). A missing or unreadable MTL file, one that is not a regular file (a
 * directory, FIFO or device: never opened) or an unknown `usemtl` name is not an error: those faces
 * keep the current material (listed in mesh->warnings).
 */
#ifndef LUX_OBJ_H
#define LUX_OBJ_H

#include <stddef.h>
#include <stdint.h>

#include "lux/lux.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The most positions, normals, vertices or triangles a mesh may have: 2^24, so that every index
 * and every 3 * count fits an int and float positions still address vertices exactly. */
#define LUX_OBJ_MAX_COUNT (1 << 24)
/* The largest file read (bytes). */
#define LUX_OBJ_MAX_FILE_SIZE ((size_t)1 << 30)
/* The largest MTL file read (bytes). */
#define LUX_OBJ_MAX_MTL_SIZE ((size_t)64 << 20)
/* The most materials of a mesh, all its MTL files together (tinyobjloader keeps about 2 KB each). */
#define LUX_OBJ_MAX_MATERIALS 65536

/* Flags of lux_obj_load_flags and lux_obj_draw */
#define LUX_OBJ_MTL 1u  /* load: read the `mtllib` files; draw: set each face's MTL material */

typedef struct lux_obj_material {
    char name[64];          /* truncated if longer */
    float ambient[4];       /* Ka, alpha 1 (MTL default 0 0 0) */
    float diffuse[4];       /* Kd, alpha d (MTL default 0 0 0, d 1) */
    float specular[4];      /* Ks, alpha 1 */
    float emission[4];      /* Ke, alpha 1 */
    float shininess;        /* Ns clamped to GL's 0..128 (MTL allows up to 1000) */
} lux_obj_material;

/* A loaded mesh: one vertex for every distinct (position, normal) pair the faces use. */
/* Consecutive triangles of one material and one kind of normals, and the smallest and largest
 * vertex they name: what one lux_draw_range_elements draws (lux_obj_draw). */
typedef struct lux_obj_run {
    int first, count;                /* triangles first .. first + count - 1 */
    int material;                    /* as triangle_material */
    unsigned char normals;           /* as triangle_normals */
    uint32_t min_index, max_index;
} lux_obj_run;

typedef struct lux_obj_mesh {
    int vertex_count;
    float *positions;                /* 3 * vertex_count: x, y, z */
    float *normals;                  /* 3 * vertex_count, or NULL if no face has normals */
    int triangle_count;
    uint32_t *indices;               /* 3 * triangle_count, into the vertices, counter-clockwise as
                                        written */
    int *triangle_material;          /* triangle_count: index into materials, or -1 for none */
    unsigned char *triangle_normals; /* triangle_count: 1 if all three corners have normals */
    int material_count;
    lux_obj_material *materials;
    int position_count, normal_count; /* `v` and `vn` lines of the file */
    float bounds_min[3], bounds_max[3]; /* of the positions the faces use */
    char *warnings;                  /* what was not fatal (missing MTL ...), "" when none */
    int *vertex_position;            /* vertex_count: the OBJ position (0-based) of each vertex */
    int run_count;                   /* the triangles in runs, in order: made by the loader, rebuilt
                                        by lux_obj_smooth_normals (a mesh made without them has
                                        them found at each lux_obj_draw) */
    lux_obj_run *runs;
} lux_obj_mesh;

/* Load an OBJ file, and with LUX_OBJ_MTL in flags its MTL files (found beside it); without it the
 * mesh has no materials and no MTL file is opened. 0 and *mesh set, or -1, *mesh NULL and a
 * one-line message (no newline) in err (may be NULL). Never crashes on bad input. */
int lux_obj_load_flags(const char *path, unsigned flags, lux_obj_mesh **mesh, char *err,
                       size_t err_size);

/* lux_obj_load_flags(path, LUX_OBJ_MTL, ...): the OBJ and its MTL files. */
int lux_obj_load(const char *path, lux_obj_mesh **mesh, char *err, size_t err_size);

/* The same from memory: `name` is used in messages, MTL files are looked for in `mtl_dir` (NULL:
 * `mtllib` is ignored). */
int lux_obj_load_memory(const char *data, size_t size, const char *name, const char *mtl_dir,
                        lux_obj_mesh **mesh, char *err, size_t err_size);

void lux_obj_free(lux_obj_mesh *mesh);

/* Give every triangle without normals averaged smooth normals: at each corner, the sum of the
 * (unnormalised, so area-weighted) face normals of the triangles sharing that OBJ position whose
 * face normal is within crease_degrees of this triangle's own, normalised. crease_degrees >= 180
 * averages all of them; 0 gives flat facets. A corner whose sum is zero (degenerate faces) gets its
 * face normal, or (0, 0, 1). Triangles with normals from the file are not changed. 0 or -1 with a
 * message (out of memory, crease not a number, more than LUX_OBJ_MAX_COUNT vertices). Time about
 * O(n log n) in the corners, within a fixed work budget for the whole mesh (2^26 + 48 steps per
 * triangle: the same on every run). Only junk spends it (very many unrelated faces meeting at one
 * position); from then on, at positions of more than 64 distinct face normals (in position order,
 * so possibly good ones after the junk) normals may be approximate: near the crease angle, faces
 * are counted in or out a few dozen at a time. */
int lux_obj_smooth_normals(lux_obj_mesh *mesh, float crease_degrees, char *err, size_t err_size);

/* Draw the mesh with lux_draw_elements (LUX_TRIANGLES, LUX_UNSIGNED_INT), one call for each run of
 * consecutive triangles with the same material and normal kind, in file order. Triangles with
 * normals use the normal array; triangles without use the current normal (the normal array off).
 * With LUX_OBJ_MTL, faces with a material get its Ka, Kd (alpha d), Ks, Ke and Ns for LUX_FRONT_AND_BACK,
 * and the material from before the call is restored afterwards. Leaves the vertex and normal arrays
 * disabled and their pointers unspecified. The current colour and normal are those the core leaves
 * after array drawing; the scene renderer restores both. */
void lux_obj_draw(lux_context *ctx, const lux_obj_mesh *mesh, unsigned flags);

#ifdef __cplusplus
}
#endif
#endif /* LUX_OBJ_H */
