/* Culling ahead of the transform (fixed point, lazy lighting: lib/pipeline/primitive.inc).
 *
 * A draw that lights lazily first gives every vertex a rough window position from 14-bit words and
 * a bound e on its distance from the position the exact transform snaps it to; a triangle whose
 * rough area is farther from zero than e allows is culled before its vertices are transformed.
 * That is only right if the bound holds, so:
 *   - test_bound: for random projections (frustums and orthographic boxes), modelviews (rotation,
 *     non-uniform scale, translation), viewports (1 to 8192 pixels) and positions (S15.16 and float
 *     arrays, in and around the view), every vertex the rough pass calls sure lies within e of the
 *     exact window position on both axes and is not clipped by the exact path;
 *   - test_same_bytes: meshes of small triangles turned every way (many nearly edge-on, where the
 *     rough area is closest to zero) give the same bytes with lazy lighting (culling ahead, on one
 *     thread on demand, on two in passes) as without it (every vertex transformed and lit), for
 *     each cull mode and front face, and the culling ahead did cull triangles.
 * Every expectation is the exact pipeline's own result (the reference this shortcut must equal);
 * the random inputs come from splitmix64.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lux_internal.h"
#include "splitmix.h"
#include "util.h"

static uint64_t rng = 0x5eedab1eull;

static double uniform(double lo, double hi)
{
    return lo + (hi - lo) * (double)(splitmix64(&rng) >> 11) * (1.0 / 9007199254740992.0);
}

/* A random unit axis and an angle: the rotation matrix r (row-major). */
static void random_rotation(double r[3][3])
{
    double ax[3], n = 0;
    do {
        n = 0;
        for (int k = 0; k < 3; k++) { ax[k] = uniform(-1, 1); n += ax[k] * ax[k]; }
    } while (n < 0.01 || n > 1);
    n = sqrt(n);
    for (int k = 0; k < 3; k++) ax[k] /= n;
    double a = uniform(0, 6.283185307179586), c = cos(a), s = sin(a), t = 1 - c;
    double x = ax[0], y = ax[1], z = ax[2];
    double m[3][3] = {{t * x * x + c, t * x * y - s * z, t * x * z + s * y},
                      {t * x * y + s * z, t * y * y + c, t * y * z - s * x},
                      {t * x * z - s * y, t * y * z + s * x, t * z * z + c}};
    memcpy(r, m, sizeof m);
}

/* Modelview = translate(t) rotate(r) scale(sc), loaded as a column-major float matrix; an eye-space
 * point e maps back to object space by its inverse. */
typedef struct mv {
    double r[3][3], sc[3], t[3];
} mv;

static void random_mv(mv *m, double size)
{
    random_rotation(m->r);
    double base = size * pow(10.0, uniform(-1, 1));
    for (int k = 0; k < 3; k++) m->sc[k] = base * (uniform(0, 1) < 0.7 ? 1.0 : pow(10.0, uniform(-0.5, 0.5)));
    for (int k = 0; k < 3; k++) m->t[k] = uniform(-2, 2);
}

static void load_mv(lux_context *ctx, const mv *m)
{
    float f[16] = {0};
    for (int col = 0; col < 3; col++)
        for (int row = 0; row < 3; row++) f[4 * col + row] = (float)(m->r[row][col] * m->sc[col]);
    for (int row = 0; row < 3; row++) f[12 + row] = (float)m->t[row];
    f[15] = 1.0f;
    lux_matrix_mode(ctx, LUX_MODELVIEW);
    lux_load_matrixf(ctx, f);
}

static void object_of_eye(const mv *m, const double e[3], double p[3])
{
    double d[3];
    for (int k = 0; k < 3; k++) d[k] = e[k] - m->t[k];
    for (int k = 0; k < 3; k++) p[k] = (m->r[0][k] * d[0] + m->r[1][k] * d[1] + m->r[2][k] * d[2]) / m->sc[k];
}

/* A random projection; the eye-space point of NDC (x, y) at depth fraction u between near and far. */
typedef struct proj {
    int ortho;
    double l, r, b, t, n, f;
} proj;

static void random_proj(lux_context *ctx, proj *p)
{
    p->ortho = uniform(0, 1) < 0.25;
    p->n = pow(10.0, uniform(-2, 1));
    p->f = p->n * pow(10.0, uniform(0.2, 3));
    double half = p->ortho ? pow(10.0, uniform(-1, 1.5)) : p->n * pow(10.0, uniform(-1, 0.6));
    double aspect = pow(10.0, uniform(-0.3, 0.3));
    double cx = uniform(-0.3, 0.3) * half, cy = uniform(-0.3, 0.3) * half;
    p->l = cx - half * aspect; p->r = cx + half * aspect;
    p->b = cy - half; p->t = cy + half;
    lux_matrix_mode(ctx, LUX_PROJECTION);
    lux_load_identity(ctx);
    if (p->ortho) lux_orthof(ctx, (float)p->l, (float)p->r, (float)p->b, (float)p->t, (float)p->n, (float)p->f);
    else lux_frustumf(ctx, (float)p->l, (float)p->r, (float)p->b, (float)p->t, (float)p->n, (float)p->f);
}

static void eye_of_ndc(const proj *p, double x, double y, double u, double e[3])
{
    double z = p->n + u * (p->f - p->n); /* distance in front of the eye */
    double s = p->ortho ? 1.0 : z / p->n;
    e[0] = (p->l + (x + 1) / 2 * (p->r - p->l)) * s;
    e[1] = (p->b + (y + 1) / 2 * (p->t - p->b)) * s;
    e[2] = -z;
}

static lux_context *open_fixed(tu_fb *fb, int w, int h, void *work, size_t work_size)
{
    lux_context *ctx = tu_open_work(fb, w, h, LUX_RGBA8888, LUX_FIXED, work, work_size);
    assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
    return ctx;
}

#define PROBES 24

static void test_bound(void **state)
{
    (void)state;
    static lux_fixed fpos[PROBES][3];
    static float flpos[PROBES][3];
    long probes = 0, sure = 0, setups = 0;
    double worst = 0; /* largest |exact - rough| / e of a sure vertex */
    lux_context *ctx = open_fixed(&tu_fb0, 16, 16, NULL, 0);
    for (int trial = 0; trial < 4000; trial++) {
        /* viewports from a pixel to LUX_MAX_SIZE, most of them display-sized */
        int vw, vh;
        double kind = uniform(0, 1);
        if (kind < 0.5) { vw = 320; vh = 240; }
        else if (kind < 0.8) { vw = 1 + (int)uniform(0, 1024); vh = 1 + (int)uniform(0, 1024); }
        else { vw = 1 + (int)uniform(0, LUX_MAX_SIZE); vh = 1 + (int)uniform(0, LUX_MAX_SIZE); }
        lux_viewport(ctx, (int)uniform(-50, 50), (int)uniform(-50, 50), vw, vh);
        proj p;
        random_proj(ctx, &p);
        mv m;
        random_mv(&m, pow(10.0, uniform(-2, 2)));
        load_mv(ctx, &m);
        int use_float = uniform(0, 1) < 0.3;
        for (int i = 0; i < PROBES; i++) {
            /* mostly inside the guard band, some outside it or behind the near plane */
            double e[3], o[3];
            double reach = i < PROBES * 3 / 4 ? 1.9 : 4.0;
            eye_of_ndc(&p, uniform(-reach, reach), uniform(-reach, reach), uniform(i < PROBES - 2 ? 0 : -0.1, 1.05), e);
            object_of_eye(&m, e, o);
            for (int k = 0; k < 3; k++) {
                double v = o[k] > 32000 ? 32000 : o[k] < -32000 ? -32000 : o[k];
                fpos[i][k] = (lux_fixed)llround(v * 65536.0);
                flpos[i][k] = (float)v;
            }
        }
        if (use_float) lux_vertex_pointer(ctx, 3, LUX_FLOAT_TYPE, 0, flpos);
        else lux_vertex_pointer(ctx, 3, LUX_FIXED_TYPE, 0, fpos);
        lux_enable_client_state(ctx, LUX_VERTEX_ARRAY);
        assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
        for (int i = 0; i < PROBES; i++) {
            int32_t out[6];
            if (!lux__ahead_probe_x(ctx, i, out)) break; /* the state does not suit culling ahead */
            if (i == 0) setups++;
            probes++;
            if (out[2] < 0) continue;
            sure++;
            if (out[5])
                fail_msg("trial %d vertex %d (viewport %dx%d, %s): sure ahead, but the exact path clips it", trial, i, vw,
                         vh, p.ortho ? "ortho" : "frustum");
            long dx = labs((long)out[3] - out[0]), dy = labs((long)out[4] - out[1]);
            if (dx > out[2] || dy > out[2])
                fail_msg("trial %d vertex %d (viewport %dx%d, %s, %s): rough (%d, %d) +- %d sub-pixels, exact (%d, %d)", trial, i,
                         vw, vh, p.ortho ? "ortho" : "frustum", use_float ? "float array" : "S15.16 array", out[0], out[1],
                         out[2], out[3], out[4]);
            double ratio = (double)(dx > dy ? dx : dy) / (double)out[2];
            if (ratio > worst) worst = ratio;
        }
    }
    printf("culling ahead: %ld of %ld states set up, %ld of %ld vertices sure, the largest error %.2f of its bound\n",
           setups, 4000L, sure, probes, worst);
    /* the check above must have had something to check */
    if (setups < 3000 || sure < probes / 3)
        fail_msg("only %ld states set up and %ld of %ld vertices sure: the bound was hardly tested", setups, sure, probes);
}

/* A mesh of small triangles about the view's centre, each turned at random and many of them
 * nearly edge-on (the third vertex pushed towards the plane through the eye and the first edge),
 * drawn lit and culled; its bytes with lazy lighting (culling ahead) against without. */
#define TRIS 600
#define W 64
#define H 64

static lux_fixed mesh_pos[3 * TRIS][3], mesh_nrm[3 * TRIS][3];
static uint16_t mesh_idx[3 * TRIS];
static unsigned char work_mem[1 << 20];

static void make_mesh(double size)
{
    for (int t = 0; t < TRIS; t++) {
        double a[3] = {uniform(-1, 1), uniform(-1, 1), uniform(-1, 1) - 4};
        double d1[3], d2[3], n[3];
        for (int k = 0; k < 3; k++) { d1[k] = uniform(-size, size); d2[k] = uniform(-size, size); }
        if (t % 2 == 0) {
            /* nearly edge-on: d2 moved into the plane of the eye ray to a and d1, then nudged */
            double ray[3] = {a[0], a[1], a[2]};
            double pn[3] = {ray[1] * d1[2] - ray[2] * d1[1], ray[2] * d1[0] - ray[0] * d1[2], ray[0] * d1[1] - ray[1] * d1[0]};
            double pl = pn[0] * pn[0] + pn[1] * pn[1] + pn[2] * pn[2], dot = 0;
            for (int k = 0; k < 3; k++) dot += pn[k] * d2[k];
            double keep = uniform(-1, 1) * pow(10.0, uniform(-4, -1));
            for (int k = 0; k < 3; k++) d2[k] -= (1 - keep) * dot / pl * pn[k];
        }
        n[0] = d1[1] * d2[2] - d1[2] * d2[1]; n[1] = d1[2] * d2[0] - d1[0] * d2[2]; n[2] = d1[0] * d2[1] - d1[1] * d2[0];
        double nl = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        if (nl == 0) nl = 1;
        for (int v = 0; v < 3; v++)
            for (int k = 0; k < 3; k++) {
                double x = a[k] + (v == 1 ? d1[k] : v == 2 ? d2[k] : 0);
                mesh_pos[3 * t + v][k] = (lux_fixed)llround(x * 65536.0);
                mesh_nrm[3 * t + v][k] = (lux_fixed)llround(n[k] / nl * 65536.0);
            }
    }
    for (int i = 0; i < 3 * TRIS; i++) mesh_idx[i] = (uint16_t)i;
}

/* jobs one after the other, last first (any order must give the same bytes) */
static void jobs_reversed(void *runner, lux_job_fn fn, void *arg, int count)
{
    (void)runner;
    for (int i = count - 1; i >= 0; i--) fn(arg, i);
}

static void render(int lazy, int threads, lux_enum cull, lux_enum front, unsigned char *out, uint32_t *culled)
{
    lux_context *ctx;
    if (threads == 1) {
        ctx = open_fixed(&tu_fb1, W, H, work_mem, sizeof work_mem);
    } else { /* tu_open_work's context with a runner of `threads` jobs */
        static union { uint64_t align; unsigned char b[LUX_CONTEXT_SIZE_MAX]; } mem;
        lux_desc d = tu_fb1.desc;
        d.jobs.run = jobs_reversed;
        d.jobs.threads = threads;
        ctx = NULL;
        assert_int_equal(lux_init(&ctx, mem.b, sizeof mem.b, &d), LUX_OK);
    }
    ctx->lazy_lighting = lazy;
    lux_matrix_mode(ctx, LUX_PROJECTION);
    lux_load_identity(ctx);
    lux_frustumf(ctx, -0.3f, 0.3f, -0.3f, 0.3f, 1.0f, 20.0f);
    lux_matrix_mode(ctx, LUX_MODELVIEW);
    lux_load_identity(ctx);
    const float lpos[4] = {0.3f, 0.5f, 1.0f, 0.0f}, spec[4] = {1, 1, 1, 1};
    lux_lightfv(ctx, LUX_LIGHT0, LUX_POSITION, lpos);
    lux_lightfv(ctx, LUX_LIGHT0, LUX_SPECULAR, spec);
    lux_materialfv(ctx, LUX_FRONT_AND_BACK, LUX_SPECULAR, spec);
    lux_materialf(ctx, LUX_FRONT_AND_BACK, LUX_SHININESS, 20.0f);
    lux_enable(ctx, LUX_LIGHTING);
    lux_enable(ctx, LUX_LIGHT0);
    lux_enable(ctx, LUX_DEPTH_TEST);
    lux_enable(ctx, LUX_CULL_FACE);
    lux_cull_face(ctx, cull);
    lux_front_face(ctx, front);
    lux_clear(ctx, LUX_COLOR_BUFFER_BIT | LUX_DEPTH_BUFFER_BIT);
    lux_vertex_pointer(ctx, 3, LUX_FIXED_TYPE, 0, mesh_pos);
    lux_normal_pointer(ctx, LUX_FIXED_TYPE, 0, mesh_nrm);
    lux_enable_client_state(ctx, LUX_VERTEX_ARRAY);
    lux_enable_client_state(ctx, LUX_NORMAL_ARRAY);
    lux_draw_elements(ctx, LUX_TRIANGLES, 3 * TRIS, LUX_UNSIGNED_SHORT, mesh_idx);
    assert_int_equal(lux_finish(ctx), LUX_OK);
    assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
    memcpy(out, tu_fb1.color.bytes, W * H * 4);
    *culled = ctx->ahead_culled;
    memset(tu_fb1.color.bytes, 0x5a, W * H * 4); /* (the next render must draw every byte itself) */
}

static void test_same_bytes(void **state)
{
    (void)state;
    static unsigned char ref[W * H * 4], got[W * H * 4];
    uint32_t culled_total = 0;
    long drawn = 0;
    for (int round = 0; round < 12; round++) {
        make_mesh(round % 3 == 0 ? 0.02 : round % 3 == 1 ? 0.08 : 0.3);
        const lux_enum cull = round % 2 ? LUX_FRONT : LUX_BACK, front = (round / 2) % 2 ? LUX_CW : LUX_CCW;
        uint32_t culled = 0, none = 0;
        render(0, 1, cull, front, ref, &none);
        if (none != 0) fail_msg("round %d: culled ahead without lazy lighting", round);
        for (int threads = 1; threads <= 2; threads++) {
            render(1, threads, cull, front, got, &culled);
            for (int i = 0; i < W * H * 4; i++)
                if (got[i] != ref[i])
                    fail_msg("round %d (cull %s, front %s, %d thread%s): byte %d (pixel %d, %d) is 0x%02x culling ahead, 0x%02x "
                             "transforming every vertex",
                             round, cull == LUX_FRONT ? "front" : "back", front == LUX_CW ? "cw" : "ccw", threads,
                             threads > 1 ? "s" : "", i, (i / 4) % W, (i / 4) / W, got[i], ref[i]);
            if (culled == 0) fail_msg("round %d, %d threads: nothing culled ahead", round, threads);
            culled_total += culled;
        }
        for (int i = 0; i < W * H; i++) drawn += ref[4 * i] | ref[4 * i + 1] | ref[4 * i + 2] ? 1 : 0;
    }
    printf("culling ahead: %u triangles culled ahead, %ld pixels drawn, same bytes\n", culled_total, drawn);
    if (culled_total < 2 * 12 * TRIS / 10) fail_msg("only %u triangles were culled ahead: the comparison tested little", culled_total);
    if (drawn < 12 * W * H / 20) fail_msg("only %ld pixels drawn: the comparison tested little", drawn);
}

static const struct CMUnitTest tests[] = {
    cmocka_unit_test(test_bound),
    cmocka_unit_test(test_same_bytes),
};

int main(void)
{
    tu_set_numeric(LUX_FIXED);
    return cmocka_run_group_tests_name("culling ahead (fixed context)", tests, NULL, NULL);
}
