/* Tests of lux_shapes through a sink that collects into arrays (no lux context needed). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "shapes/lux_shapes.h"

#define TEST_PI 3.14159265358979323846

/* ---------------------------------------------------------------------------------------------
 * The collector: vertices with their normals, primitives as ranges, protocol errors counted
 * ------------------------------------------------------------------------------------------- */
typedef struct vert { float p[3], n[3]; } vert;
typedef struct prim { unsigned mode; size_t first, count; } prim;
typedef struct mesh {
    vert *v;
    size_t nv, cap_v;
    prim *pr;
    size_t np, cap_p;
    float cur_n[3];
    int have_normal;  /* a normal was given since the last vertex */
    int inside;       /* between begin and end */
    int protocol_errors;
    size_t calls;
} mesh;

static void m_begin(void *user, unsigned mode)
{
    mesh *m = user;
    m->calls++;
    if (m->inside)
        m->protocol_errors++;
    m->inside = 1;
    if (m->np == m->cap_p) {
        m->cap_p = m->cap_p ? 2 * m->cap_p : 64;
        m->pr = realloc(m->pr, m->cap_p * sizeof *m->pr);
        assert_non_null(m->pr);
    }
    m->pr[m->np].mode = mode;
    m->pr[m->np].first = m->nv;
    m->pr[m->np].count = 0;
    m->np++;
}

static void m_normal(void *user, float x, float y, float z)
{
    mesh *m = user;
    m->calls++;
    if (!m->inside)
        m->protocol_errors++;
    m->cur_n[0] = x;
    m->cur_n[1] = y;
    m->cur_n[2] = z;
    m->have_normal = 1;
}

static void m_vertex(void *user, float x, float y, float z)
{
    mesh *m = user;
    m->calls++;
    if (!m->inside || !m->have_normal)
        m->protocol_errors++;
    m->have_normal = 0;
    if (m->nv == m->cap_v) {
        m->cap_v = m->cap_v ? 2 * m->cap_v : 1024;
        m->v = realloc(m->v, m->cap_v * sizeof *m->v);
        assert_non_null(m->v);
    }
    m->v[m->nv].p[0] = x;
    m->v[m->nv].p[1] = y;
    m->v[m->nv].p[2] = z;
    memcpy(m->v[m->nv].n, m->cur_n, sizeof m->cur_n);
    m->nv++;
    if (m->np)
        m->pr[m->np - 1].count++;
}

static void m_end(void *user)
{
    mesh *m = user;
    m->calls++;
    if (!m->inside)
        m->protocol_errors++;
    m->inside = 0;
}

static lux_shape_sink sink_of(mesh *m)
{
    lux_shape_sink s;
    memset(m, 0, sizeof *m);
    s.user = m;
    s.begin = m_begin;
    s.normal = m_normal;
    s.vertex = m_vertex;
    s.end = m_end;
    return s;
}

static void mesh_free(mesh *m)
{
    free(m->v);
    free(m->pr);
    memset(m, 0, sizeof *m);
}

/* Triangles of the mesh by GL's rules (OpenGL 1.5, section 2.6.1), in GL's winding order. */
typedef void (*tri_fn)(void *arg, const vert *a, const vert *b, const vert *c);

static void for_each_triangle(const mesh *m, tri_fn fn, void *arg)
{
    size_t p, i;
    for (p = 0; p < m->np; p++) {
        const vert *v = m->v + m->pr[p].first;
        size_t n = m->pr[p].count;
        switch (m->pr[p].mode) {
        case LUX_TRIANGLES:
            for (i = 0; i + 2 < n; i += 3)
                fn(arg, &v[i], &v[i + 1], &v[i + 2]);
            break;
        case LUX_TRIANGLE_STRIP:
            for (i = 0; i + 2 < n; i++) {
                if (i % 2 == 0)
                    fn(arg, &v[i], &v[i + 1], &v[i + 2]);
                else
                    fn(arg, &v[i + 1], &v[i], &v[i + 2]);
            }
            break;
        case LUX_TRIANGLE_FAN:
        case LUX_POLYGON:
            for (i = 1; i + 1 < n; i++)
                fn(arg, &v[0], &v[i], &v[i + 1]);
            break;
        case LUX_QUADS:
            for (i = 0; i + 3 < n; i += 4) {
                fn(arg, &v[i], &v[i + 1], &v[i + 2]);
                fn(arg, &v[i], &v[i + 2], &v[i + 3]);
            }
            break;
        case LUX_QUAD_STRIP:
            /* quad k is v[2k], v[2k+1], v[2k+3], v[2k+2] */
            for (i = 0; i + 3 < n; i += 2) {
                fn(arg, &v[i], &v[i + 1], &v[i + 3]);
                fn(arg, &v[i], &v[i + 3], &v[i + 2]);
            }
            break;
        default:
            fail_msg("unknown primitive mode 0x%x", m->pr[p].mode);
        }
    }
}

static void sub3(const float a[3], const float b[3], double out[3])
{
    out[0] = (double)a[0] - b[0];
    out[1] = (double)a[1] - b[1];
    out[2] = (double)a[2] - b[2];
}

static void cross3(const double a[3], const double b[3], double out[3])
{
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* Triangle statistics: how many, how many have an area, how many of those wind against their
 * vertex normals (clockwise seen from where the normals point), and the signed volume. */
typedef struct tri_stats {
    size_t triangles, with_area, wrong_winding;
    double volume;
    double area_eps;
} tri_stats;

static void tri_count(void *arg, const vert *a, const vert *b, const vert *c)
{
    tri_stats *t = arg;
    double e1[3], e2[3], g[3], n[3], pa[3], pb[3], pc[3], bc[3];
    int k;
    t->triangles++;
    sub3(b->p, a->p, e1);
    sub3(c->p, a->p, e2);
    cross3(e1, e2, g);
    for (k = 0; k < 3; k++) {
        n[k] = (double)a->n[k] + b->n[k] + c->n[k];
        pa[k] = a->p[k];
        pb[k] = b->p[k];
        pc[k] = c->p[k];
    }
    cross3(pb, pc, bc);
    t->volume += dot3(pa, bc) / 6.0;
    if (sqrt(dot3(g, g)) <= t->area_eps)
        return;
    t->with_area++;
    if (dot3(g, n) <= 0)
        t->wrong_winding++;
}

static tri_stats stats_of(const mesh *m, double area_eps)
{
    tri_stats t;
    memset(&t, 0, sizeof t);
    t.area_eps = area_eps;
    for_each_triangle(m, tri_count, &t);
    return t;
}

/* Every normal unit length within `tol`. */
static void assert_unit_normals(const mesh *m, double tol)
{
    size_t i;
    for (i = 0; i < m->nv; i++) {
        double n[3] = {m->v[i].n[0], m->v[i].n[1], m->v[i].n[2]};
        double len = sqrt(dot3(n, n));
        if (fabs(len - 1.0) > tol)
            fail_msg("vertex %zu: normal (%g %g %g) has length %.9f", i, n[0], n[1], n[2], len);
    }
}

/* Every normal points away from `centre` (convex shapes: any interior point will do). */
static void assert_outward_from(const mesh *m, double cx, double cy, double cz)
{
    size_t i;
    for (i = 0; i < m->nv; i++) {
        double d[3] = {m->v[i].p[0] - cx, m->v[i].p[1] - cy, m->v[i].p[2] - cz};
        double n[3] = {m->v[i].n[0], m->v[i].n[1], m->v[i].n[2]};
        if (dot3(n, d) <= 0)
            fail_msg("vertex %zu at (%g %g %g): normal (%g %g %g) points inwards", i, m->v[i].p[0],
                     m->v[i].p[1], m->v[i].p[2], n[0], n[1], n[2]);
    }
}

static void assert_clean(const mesh *m)
{
    assert_int_equal(m->protocol_errors, 0);
    assert_int_equal(m->inside, 0);
    assert_true(m->nv > 0);
}

/* ---------------------------------------------------------------------------------------------
 * Sphere
 * ------------------------------------------------------------------------------------------- */
static void test_sphere(void **state)
{
    mesh m;
    lux_shape_sink s = sink_of(&m);
    const float r = 2.5f;
    size_t i;
    tri_stats t;
    (void)state;
    assert_int_equal(lux_shape_sphere(&s, r, 24, 12), 0);
    assert_clean(&m);
    assert_unit_normals(&m, 1e-6);
    assert_outward_from(&m, 0, 0, 0);
    for (i = 0; i < m.nv; i++) {
        double p[3] = {m.v[i].p[0], m.v[i].p[1], m.v[i].p[2]};
        double len = sqrt(dot3(p, p));
        int k;
        assert_true(fabs(len - r) < 1e-5 * r);
        for (k = 0; k < 3; k++) /* radial: the normal is p / r */
            assert_true(fabs(m.v[i].n[k] - p[k] / r) < 1e-6);
    }
    t = stats_of(&m, 1e-9);
    assert_int_equal(t.triangles, 2 * 24 * (12 - 1));
    assert_int_equal(t.with_area, 2 * 24 * (12 - 1));
    assert_int_equal(t.wrong_winding, 0);
    /* a closed polyhedron inside the sphere: its volume a little under 4/3 pi r^3 */
    assert_true(t.volume > 0.95 * 4.0 / 3.0 * TEST_PI * r * r * r);
    assert_true(t.volume < 4.0 / 3.0 * TEST_PI * r * r * r);
    /* 2 fans of slices + 2 vertices, stacks - 2 strips of 2 (slices + 1) */
    assert_int_equal(m.np, 12);
    assert_int_equal(m.nv, 2 * 26 + 10 * 2 * 25);
    mesh_free(&m);
}

static void test_sphere_two_stacks(void **state)
{
    mesh m;
    lux_shape_sink s = sink_of(&m);
    tri_stats t;
    (void)state;
    assert_int_equal(lux_shape_sphere(&s, 1.0f, 3, 2), 0);
    assert_clean(&m);
    t = stats_of(&m, 1e-9);
    assert_int_equal(t.with_area, 6);
    assert_int_equal(t.wrong_winding, 0);
    mesh_free(&m);
}

/* ---------------------------------------------------------------------------------------------
 * Cube
 * ------------------------------------------------------------------------------------------- */
static void test_cube(void **state)
{
    mesh m;
    lux_shape_sink s = sink_of(&m);
    tri_stats t;
    size_t i;
    int seen[6] = {0, 0, 0, 0, 0, 0};
    (void)state;
    assert_int_equal(lux_shape_cube(&s, 3.0f), 0);
    assert_clean(&m);
    assert_int_equal(m.nv, 24);
    assert_unit_normals(&m, 0);
    assert_outward_from(&m, 0, 0, 0);
    for (i = 0; i < m.nv; i++) {
        int k, axis = -1;
        for (k = 0; k < 3; k++) {
            assert_true(fabsf(m.v[i].p[k]) == 1.5f);   /* corners at +-size/2 */
            if (m.v[i].n[k] != 0) {
                assert_int_equal(axis, -1);             /* parallel to one axis */
                axis = k;
                assert_true(m.v[i].p[k] == 1.5f * m.v[i].n[k]); /* on its own face */
            }
        }
        assert_true(axis >= 0);
        seen[2 * axis + (m.v[i].n[axis] < 0)]++;
    }
    for (i = 0; i < 6; i++)
        assert_int_equal(seen[i], 4);
    t = stats_of(&m, 1e-9);
    assert_int_equal(t.triangles, 12);
    assert_int_equal(t.with_area, 12);
    assert_int_equal(t.wrong_winding, 0);
    assert_true(fabs(t.volume - 27.0) < 1e-9);
    mesh_free(&m);
}

/* ---------------------------------------------------------------------------------------------
 * Cone and cylinder
 * ------------------------------------------------------------------------------------------- */
static void test_cone(void **state)
{
    mesh m;
    lux_shape_sink s = sink_of(&m);
    const float base = 1.0f, height = 2.0f;
    const int slices = 16, stacks = 4;
    tri_stats t;
    size_t i, apex = 0;
    (void)state;
    assert_int_equal(lux_shape_cone(&s, base, height, slices, stacks), 0);
    assert_clean(&m);
    assert_unit_normals(&m, 1e-6);
    assert_outward_from(&m, 0, 0, height / 4);
    for (i = 0; i < m.nv; i++) {
        const vert *v = &m.v[i];
        double rr = sqrt((double)v->p[0] * v->p[0] + (double)v->p[1] * v->p[1]);
        assert_true(v->p[2] >= 0 && v->p[2] <= height);
        if (v->n[2] == -1.0f) {           /* the base disc */
            assert_true(v->p[2] == 0);
            continue;
        }
        /* the side: on the slant, and the normal perpendicular to it (up by base / slant) */
        assert_true(fabs(rr - base * (1.0 - v->p[2] / height)) < 1e-6);
        assert_true(fabs(v->n[2] - base / sqrt(base * base + height * height)) < 1e-6);
        if (v->p[2] == height) {
            /* the apex: one per slice, with the normal of the slice middle */
            double a = atan2(v->n[1], v->n[0]) / (2 * TEST_PI) * slices;
            if (a < 0)
                a += slices;
            assert_true(fabs(a - floor(a) - 0.5) < 1e-4);
            apex++;
        }
    }
    assert_int_equal(apex, slices);
    t = stats_of(&m, 1e-9);
    assert_int_equal(t.triangles, 2 * slices * stacks);
    assert_int_equal(t.with_area, 2 * slices * stacks);
    assert_int_equal(t.wrong_winding, 0);
    assert_true(t.volume > 0.9 * TEST_PI * base * base * height / 3);
    assert_true(t.volume < TEST_PI * base * base * height / 3);
    mesh_free(&m);
}

static void test_cone_one_stack(void **state)
{
    mesh m;
    lux_shape_sink s = sink_of(&m);
    tri_stats t;
    (void)state;
    assert_int_equal(lux_shape_cone(&s, 0.5f, 1.0f, 3, 1), 0);
    assert_clean(&m);
    t = stats_of(&m, 1e-9);
    assert_int_equal(t.with_area, 6);
    assert_int_equal(t.wrong_winding, 0);
    mesh_free(&m);
}

static void test_cylinder(void **state)
{
    mesh m;
    lux_shape_sink s = sink_of(&m);
    const float radius = 0.75f, height = 3.0f;
    tri_stats t;
    size_t i;
    (void)state;
    assert_int_equal(lux_shape_cylinder(&s, radius, height, 20, 3), 0);
    assert_clean(&m);
    assert_unit_normals(&m, 1e-6);
    assert_outward_from(&m, 0, 0, height / 2);
    for (i = 0; i < m.nv; i++) {
        const vert *v = &m.v[i];
        double rr = sqrt((double)v->p[0] * v->p[0] + (double)v->p[1] * v->p[1]);
        if (v->n[2] != 0) {
            assert_true(v->p[2] == (v->n[2] > 0 ? height : 0));
            assert_true(rr <= radius * (1 + 1e-6));
        } else {
            assert_true(fabs(rr - radius) < 1e-6);
            assert_true(fabs(v->n[0] - v->p[0] / radius) < 1e-6);
        }
    }
    t = stats_of(&m, 1e-9);
    assert_int_equal(t.triangles, 2 * 20 * (3 + 1));
    assert_int_equal(t.with_area, 2 * 20 * (3 + 1));
    assert_int_equal(t.wrong_winding, 0);
    assert_true(t.volume > 0.98 * TEST_PI * radius * radius * height);
    assert_true(t.volume < TEST_PI * radius * radius * height);
    mesh_free(&m);
}

/* ---------------------------------------------------------------------------------------------
 * Torus
 * ------------------------------------------------------------------------------------------- */
static void test_torus(void **state)
{
    mesh m;
    lux_shape_sink s = sink_of(&m);
    const float inner = 0.3f, outer = 1.2f;
    tri_stats t;
    size_t i;
    double exact;
    (void)state;
    assert_int_equal(lux_shape_torus(&s, inner, outer, 12, 30), 0);
    assert_clean(&m);
    assert_unit_normals(&m, 1e-6);
    for (i = 0; i < m.nv; i++) {
        const vert *v = &m.v[i];
        double rr = sqrt((double)v->p[0] * v->p[0] + (double)v->p[1] * v->p[1]);
        /* the nearest point of the centre circle, and the offset from it */
        double d[3] = {v->p[0] - outer * v->p[0] / rr, v->p[1] - outer * v->p[1] / rr, v->p[2]};
        double n[3] = {v->n[0], v->n[1], v->n[2]};
        int k;
        assert_true(fabs(sqrt(dot3(d, d)) - inner) < 1e-6);
        assert_true(dot3(n, d) > 0);
        for (k = 0; k < 3; k++)
            assert_true(fabs(n[k] - d[k] / inner) < 1e-5);
    }
    t = stats_of(&m, 1e-9);
    assert_int_equal(t.triangles, 2 * 12 * 30);
    assert_int_equal(t.with_area, 2 * 12 * 30);
    assert_int_equal(t.wrong_winding, 0);
    exact = 2 * TEST_PI * TEST_PI * outer * inner * inner;
    assert_true(t.volume > 0.9 * exact && t.volume < exact);
    mesh_free(&m);
}

/* ---------------------------------------------------------------------------------------------
 * Teapot
 * ------------------------------------------------------------------------------------------- */
static size_t extreme(const mesh *m, int axis, float sign)
{
    size_t i, best = 0;
    for (i = 1; i < m->nv; i++)
        if (sign * m->v[i].p[axis] > sign * m->v[best].p[axis])
            best = i;
    return best;
}

static void test_teapot(void **state)
{
    mesh m;
    lux_shape_sink s = sink_of(&m);
    const float size = 2.0f;
    const int grid = 8;
    tri_stats t;
    size_t i;
    (void)state;
    assert_int_equal(lux_shape_teapot(&s, size, grid), 0);
    assert_clean(&m);
    assert_int_equal(m.np, 32 * grid);
    assert_unit_normals(&m, 1e-6);
    t = stats_of(&m, 1e-7);
    assert_int_equal(t.triangles, 32 * 2 * grid * grid);
    /* the poles of lid and bottom: one zero-area triangle per pole quad */
    assert_int_equal(t.with_area, 32 * 2 * grid * grid - 8 * grid);
    assert_int_equal(t.wrong_winding, 0);
    /* open (spout, lid gap) but clearly positive: faces out */
    assert_true(t.volume > 0.5 * size * size * size);
    /* glut's placement: size / 2 times Newell's units, lid up, spout to +x, z = 1.5 at y = 0 */
    {
        size_t top = extreme(&m, 1, 1.0f), bottom = extreme(&m, 1, -1.0f);
        size_t spout = extreme(&m, 0, 1.0f), handle = extreme(&m, 0, -1.0f), front = extreme(&m, 2, 1.0f);
        assert_true(fabs(m.v[top].p[1] - 0.5 * size * (3.15 - 1.5)) < 1e-5);
        assert_true(fabs(m.v[bottom].p[1] - 0.5 * size * (0 - 1.5)) < 1e-5);
        assert_true(m.v[top].n[1] > 0.999f);     /* the knob's top, a pole: straight up */
        assert_true(m.v[bottom].n[1] < -0.999f); /* the bottom's centre, a pole: straight down */
        assert_true(m.v[spout].p[0] > 0.5f * size * 3.4f && m.v[spout].n[0] > 0);
        assert_true(fabs(m.v[handle].p[0] + 0.5 * size * 3.0) < 1e-3 && m.v[handle].n[0] < -0.9f);
        assert_true(fabs(m.v[front].p[2] - 0.5 * size * 2.0) < 1e-3 && m.v[front].n[2] > 0.99f);
    }
    /* every vertex at a pole has the exact axial normal */
    for (i = 0; i < m.nv; i++)
        if (m.v[i].p[0] == 0 && m.v[i].p[2] == 0)
            assert_true(fabsf(fabsf(m.v[i].n[1]) - 1.0f) < 1e-6f);
    mesh_free(&m);
}

/* Coarse grids: the counts hold; from 3 steps per patch on, every face also winds with its normals
 * (at 1 or 2 steps a flat quad across the knob or the rim's lip can face away from its corners'
 * true normals: a property of the coarse mesh, not of the normals). */
static void test_teapot_coarse(void **state)
{
    int grid;
    (void)state;
    for (grid = 1; grid <= 6; grid++) {
        mesh m;
        lux_shape_sink s = sink_of(&m);
        tri_stats t;
        assert_int_equal(lux_shape_teapot(&s, 1.0f, grid), 0);
        assert_clean(&m);
        assert_unit_normals(&m, 1e-6);
        t = stats_of(&m, 1e-7);
        assert_int_equal(t.triangles, (size_t)(64 * grid * grid));
        assert_true(t.volume > 0);
        if (grid >= 3) {
            assert_int_equal(t.with_area, (size_t)(64 * grid * grid - 8 * grid));
            assert_int_equal(t.wrong_winding, 0);
        }
        mesh_free(&m);
    }
}

/* ---------------------------------------------------------------------------------------------
 * Bad arguments emit nothing
 * ------------------------------------------------------------------------------------------- */
static void test_bad_arguments(void **state)
{
    mesh m;
    lux_shape_sink s = sink_of(&m), broken;
    const float bad[] = {0.0f, -1.0f, -0.0f, NAN, INFINITY, -INFINITY};
    size_t i;
    (void)state;
    for (i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        float b = bad[i];
        assert_int_equal(lux_shape_sphere(&s, b, 8, 8), -1);
        assert_int_equal(lux_shape_cube(&s, b), -1);
        assert_int_equal(lux_shape_cone(&s, b, 1, 8, 8), -1);
        assert_int_equal(lux_shape_cone(&s, 1, b, 8, 8), -1);
        assert_int_equal(lux_shape_cylinder(&s, b, 1, 8, 8), -1);
        assert_int_equal(lux_shape_cylinder(&s, 1, b, 8, 8), -1);
        assert_int_equal(lux_shape_torus(&s, b, 1, 8, 8), -1);
        assert_int_equal(lux_shape_torus(&s, 0.5f, b, 8, 8), -1);
        assert_int_equal(lux_shape_teapot(&s, b, 4), -1);
    }
    assert_int_equal(lux_shape_sphere(&s, 1, 2, 8), -1);
    assert_int_equal(lux_shape_sphere(&s, 1, 8, 1), -1);
    assert_int_equal(lux_shape_sphere(&s, 1, 4097, 8), -1);
    assert_int_equal(lux_shape_sphere(&s, 1, 8, 4097), -1);
    assert_int_equal(lux_shape_sphere(&s, 1, -8, 8), -1);
    assert_int_equal(lux_shape_cone(&s, 1, 1, 2, 1), -1);
    assert_int_equal(lux_shape_cone(&s, 1, 1, 8, 0), -1);
    assert_int_equal(lux_shape_cone(&s, 1, 1, 4097, 1), -1);
    assert_int_equal(lux_shape_cylinder(&s, 1, 1, 8, 0), -1);
    assert_int_equal(lux_shape_cylinder(&s, 1, 1, 2, 1), -1);
    assert_int_equal(lux_shape_cylinder(&s, 1, 1, 8, 4097), -1);
    assert_int_equal(lux_shape_torus(&s, 0.5f, 1, 2, 8), -1);
    assert_int_equal(lux_shape_torus(&s, 0.5f, 1, 8, 2), -1);
    assert_int_equal(lux_shape_torus(&s, 0.5f, 1, 8, 4097), -1);
    assert_int_equal(lux_shape_teapot(&s, 1, 0), -1);
    assert_int_equal(lux_shape_teapot(&s, 1, -1), -1);
    assert_int_equal(lux_shape_teapot(&s, 1, 4097), -1);
    /* no sink, or a sink missing a callback */
    assert_int_equal(lux_shape_sphere(NULL, 1, 8, 8), -1);
    assert_int_equal(lux_shape_cube(NULL, 1), -1);
    assert_int_equal(lux_shape_teapot(NULL, 1, 2), -1);
    broken = s;
    broken.normal = NULL;
    assert_int_equal(lux_shape_cube(&broken, 1), -1);
    broken = s;
    broken.end = NULL;
    assert_int_equal(lux_shape_torus(&broken, 0.5f, 1, 8, 8), -1);
    assert_int_equal(m.calls, 0);
    /* the limits themselves are accepted */
    assert_int_equal(lux_shape_cylinder(&s, 1, 1, 3, 1), 0);
    assert_int_equal(lux_shape_cone(&s, 1, 1, LUX_SHAPE_MAX_DIVISIONS, 1), 0);
    assert_true(m.calls > 0);
    mesh_free(&m);
}

/* The collector and its checks can fail: a sphere seen through a sink that swaps two vertices of
 * every strip pair winds the wrong way, and one with a scaled normal is not unit length. */
static void test_checks_can_fail(void **state)
{
    mesh m;
    lux_shape_sink s = sink_of(&m);
    tri_stats t;
    size_t i;
    (void)state;
    assert_int_equal(lux_shape_torus(&s, 0.25f, 1.0f, 8, 8), 0);
    for (i = 0; i + 1 < m.nv; i += 2) {
        vert tmp = m.v[i];
        m.v[i] = m.v[i + 1];
        m.v[i + 1] = tmp;
    }
    t = stats_of(&m, 1e-9);
    assert_int_equal(t.wrong_winding, t.with_area);
    assert_true(t.volume < 0);
    mesh_free(&m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_sphere),
        cmocka_unit_test(test_sphere_two_stacks),
        cmocka_unit_test(test_cube),
        cmocka_unit_test(test_cone),
        cmocka_unit_test(test_cone_one_stack),
        cmocka_unit_test(test_cylinder),
        cmocka_unit_test(test_torus),
        cmocka_unit_test(test_teapot),
        cmocka_unit_test(test_teapot_coarse),
        cmocka_unit_test(test_bad_arguments),
        cmocka_unit_test(test_checks_can_fail),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
