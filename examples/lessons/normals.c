/* Lesson: surface normals, "required for lighting".
 *
 *   1. A low-polygon lumpy ball (10 slices, 6 stacks), each triangle lit with its facet normal: the
 *      cross product of two edges, (b - a) x (c - a), normalised. Every vertex of a triangle gets
 *      the same normal, so even Gouraud shading shows the facets.
 *   2. The same mesh with averaged vertex normals: the sum of the facet cross products around each
 *      vertex (each weighted by its triangle's area, twice the cross product's length), normalised:
 *      "true Gouraud shading calculates vertex normal as the average of the normals of adjoining
 *      polygons".
 *   3. A cone whose apex is one vertex with the average of its neighbours' normals, straight up:
 *      the tip is lit as if it were flat, one colour all round.
 *   4. lux_shape_cone: the apex is "a singularity", so it is sent once per slice, each time with
 *      the normal of that slice (radially out and up, by inspection): the tip keeps its light and
 *      dark sides.
 */
#include <math.h>

#include "lesson.h"
#include "shapes/lux_shapes.h"

#define SLICES 10
#define STACKS 6
#define NV (2 + (STACKS - 1) * SLICES)
#define NT (2 * SLICES * (STACKS - 1))
#define PI_F 3.14159265f

#define CONE_SLICES 16
#define CONE_R 0.8f
#define CONE_H 1.6f

typedef struct mesh {
    float v[NV][3];
    float n[NV][3];      /* averaged vertex normals */
    float fn[NT][3];     /* facet normals */
    int t[NT][3];
} mesh;

static void sub(const float a[3], const float b[3], float out[3])
{
    out[0] = a[0] - b[0];
    out[1] = a[1] - b[1];
    out[2] = a[2] - b[2];
}

static void cross(const float a[3], const float b[3], float out[3])
{
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

static void normalise(float v[3])
{
    const float len = sqrtf(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (len > 0.0f) {
        v[0] /= len;
        v[1] /= len;
        v[2] /= len;
    }
}

/* A ball with lumps: vertex 0 the north pole (+y), then STACKS - 1 rings of SLICES, then the south
 * pole; triangles counter-clockwise seen from outside. */
static void build(mesh *m)
{
    int i, j, k, nt = 0;
    const int south = NV - 1;
    m->v[0][0] = 0.0f, m->v[0][1] = 1.0f, m->v[0][2] = 0.0f;
    m->v[south][0] = 0.0f, m->v[south][1] = -1.0f, m->v[south][2] = 0.0f;
    for (j = 1; j < STACKS; j++)
        for (i = 0; i < SLICES; i++) {
            const float th = PI_F * (float)j / STACKS, ph = 2.0f * PI_F * (float)i / SLICES;
            const float r = 1.0f + 0.12f * sinf(3.0f * ph) * sinf(2.0f * th);
            float *v = m->v[1 + (j - 1) * SLICES + i];
            v[0] = r * sinf(th) * cosf(ph);
            v[1] = r * cosf(th);
            v[2] = -r * sinf(th) * sinf(ph);
        }
    for (i = 0; i < SLICES; i++) {
        const int i1 = (i + 1) % SLICES;
        m->t[nt][0] = 0, m->t[nt][1] = 1 + i, m->t[nt][2] = 1 + i1, nt++;
        for (j = 1; j < STACKS - 1; j++) {
            const int a = 1 + (j - 1) * SLICES + i, b = 1 + (j - 1) * SLICES + i1;
            const int c = a + SLICES, d = b + SLICES;
            m->t[nt][0] = a, m->t[nt][1] = c, m->t[nt][2] = d, nt++;
            m->t[nt][0] = a, m->t[nt][1] = d, m->t[nt][2] = b, nt++;
        }
        m->t[nt][0] = south, m->t[nt][1] = 1 + (STACKS - 2) * SLICES + i1;
        m->t[nt][2] = 1 + (STACKS - 2) * SLICES + i, nt++;
    }
    for (k = 0; k < NV; k++)
        m->n[k][0] = m->n[k][1] = m->n[k][2] = 0.0f;
    for (k = 0; k < NT; k++) {
        float e1[3], e2[3], c[3];
        sub(m->v[m->t[k][1]], m->v[m->t[k][0]], e1);
        sub(m->v[m->t[k][2]], m->v[m->t[k][0]], e2);
        cross(e1, e2, c); /* length = twice the area: an area-weighted sum below */
        for (i = 0; i < 3; i++) {
            float *n = m->n[m->t[k][i]];
            n[0] += c[0], n[1] += c[1], n[2] += c[2];
        }
        normalise(c);
        m->fn[k][0] = c[0], m->fn[k][1] = c[1], m->fn[k][2] = c[2];
    }
    for (k = 0; k < NV; k++)
        normalise(m->n[k]);
}

static void draw_mesh(lux_context *ctx, const mesh *m, int averaged)
{
    int k, i;
    lux_begin(ctx, LUX_TRIANGLES);
    for (k = 0; k < NT; k++)
        for (i = 0; i < 3; i++) {
            lux_normal3fv(ctx, averaged ? m->n[m->t[k][i]] : m->fn[k]);
            lux_vertex3fv(ctx, m->v[m->t[k][i]]);
        }
    lux_end(ctx);
}

/* The cone of lux_shape_cone's orientation (+z up) with one shared apex normal, (0, 0, 1). */
static void naive_cone(lux_context *ctx)
{
    const float s = sqrtf(CONE_H * CONE_H + CONE_R * CONE_R);
    int i;
    lux_begin(ctx, LUX_TRIANGLES);
    for (i = 0; i < CONE_SLICES; i++) {
        const float a0 = 2.0f * PI_F * (float)i / CONE_SLICES;
        const float a1 = 2.0f * PI_F * (float)(i + 1) / CONE_SLICES;
        lux_normal3f(ctx, CONE_H * cosf(a0) / s, CONE_H * sinf(a0) / s, CONE_R / s);
        lux_vertex3f(ctx, CONE_R * cosf(a0), CONE_R * sinf(a0), 0.0f);
        lux_normal3f(ctx, CONE_H * cosf(a1) / s, CONE_H * sinf(a1) / s, CONE_R / s);
        lux_vertex3f(ctx, CONE_R * cosf(a1), CONE_R * sinf(a1), 0.0f);
        lux_normal3f(ctx, 0.0f, 0.0f, 1.0f);
        lux_vertex3f(ctx, 0.0f, 0.0f, CONE_H);
    }
    lux_end(ctx);
}

static int panel(lesson_image *img, const mesh *m, int which)
{
    lesson_panel p;
    lux_context *ctx = lesson_panel_begin(&p, NORMALS_PANEL, NORMALS_PANEL, LUX_NUMERIC_DEFAULT);
    const float key[4] = {-1.0f, 0.15f, 0.4f, 0.0f};
    lux_shape_sink sink;
    int rc = 0;
    if (!ctx)
        return -1;
    sink = lux_shape_sink_lux(ctx);
    lux_matrix_mode(ctx, LUX_PROJECTION);
    lux_orthof(ctx, -1.3f, 1.3f, -1.3f, 1.3f, -3, 3);
    lux_matrix_mode(ctx, LUX_MODELVIEW);
    lux_enable(ctx, LUX_LIGHTING);
    lux_enable(ctx, LUX_CULL_FACE);
    lesson_ambient(ctx, 0.15f);
    lesson_light(ctx, 0, key, 1.0f, 1.0f, 1.0f, 0.5f);
    lux_rotatef(ctx, 20.0f, 1.0f, 0.0f, 0.0f); /* seen from a little above */
    if (which < 2) {
        lesson_material(ctx, 0.3f, 0.75f, 0.45f, 0.3f, 16.0f);
        lux_rotatef(ctx, 15.0f, 0.0f, 1.0f, 0.0f);
        draw_mesh(ctx, m, which == 1);
    } else {
        lesson_material(ctx, 0.9f, 0.6f, 0.2f, 0.3f, 16.0f);
        lux_translatef(ctx, 0.0f, -CONE_H / 2, 0.0f);
        lux_rotatef(ctx, -90.0f, 1.0f, 0.0f, 0.0f); /* the cone's +z up the screen */
        if (which == 2)
            naive_cone(ctx);
        else
            rc = lux_shape_cone(&sink, CONE_R, CONE_H, CONE_SLICES, 1);
    }
    if (rc != 0) {
        lesson_panel_free(&p);
        return -1;
    }
    return lesson_panel_end(&p, img, which * NORMALS_PANEL, 0);
}

static int render(lesson_image *img)
{
    static const char *const CAPTIONS[4] = {"FACET NORMALS", "AVERAGED NORMALS",
                                            "ONE APEX NORMAL", "APEX NORMAL PER SLICE"};
    static mesh m;
    int i;
    build(&m);
    for (i = 0; i < 4; i++) {
        if (panel(img, &m, i) != 0)
            return -1;
        lesson_caption(img, i * NORMALS_PANEL, NORMALS_PANEL, NORMALS_PANEL, CAPTIONS[i]);
    }
    return 0;
}

int main(int argc, char **argv)
{
    return lesson_main(argc, argv, "normals", "facet and averaged normals, and the cone's apex",
                       4 * NORMALS_PANEL, NORMALS_PANEL + LESSON_CAPTION_H, render);
}
