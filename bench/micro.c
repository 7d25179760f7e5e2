/* lux-bench-micro: micro-benchmarks of lux through its C API (issue 7).
 *
 *   vertex: ns per lit vertex, unlit (transform only) and with 1, 2 and 8 lights. Triangles of
 *           lux_draw_arrays whose vertices all lie behind the eye (outside the near plane): each
 *           vertex is transformed and lit, then the triangle is rejected by its outcodes
 *           (lib/pipeline/primitive.inc), so no rasterisation is counted. The context has work
 *           memory for a draw's vertices, as lux-render's: each is lit once into it (in float
 *           eight at a time, light_lanes), not through the vertex cache.
 *   pixel:  ns per shaded pixel: screen-covering quads drawn back to front (every fragment passes
 *           the depth test and is written), minus a frame with only the clear; also ns per
 *           depth-rejected pixel (front to back) and ns per cleared pixel.
 *
 * In the style of lz4's fullbench: every case is run once as a warm-up, then timed in samples of
 * at least --min-ms milliseconds, and the median of --runs samples is printed; the harness's own
 * overhead (the clock, an empty draw call) is printed too. Each case checks its answer, so a fast
 * wrong one fails (exit status 1): no GL error; the vertex cases leave the colour buffer untouched
 * (all rejected) and lux_lit_colorf agrees with an independent double-precision evaluation of the
 * GL 1.x lighting equation (OpenGL 1.5 specification, section 2.14.1) for that state; the pixel
 * cases cover every pixel and give the same framebuffer checksum in every sample.
 *
 * usage: lux-bench-micro [--float|--fixed] [--runs N] [--min-ms MS] [--quick]
 */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "lux/lux.h"

#define W 640
#define H 480
#define VERTS (3 * 2048) /* vertices per lux_draw_arrays call in the vertex cases */
#define MAX_RUNS 64
#define PI 3.14159265358979323846

static int g_runs = 7;
static double g_min_ms = 20.0;
static int g_failed = 0;

static double now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

static double median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, cmp_double);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

static uint64_t fnv1a(const void *data, size_t n, uint64_t h)
{
    const uint8_t *p = data;
    for (size_t i = 0; i < n; i++) {
        h ^= p[i];
        h *= 1099511628211ull;
    }
    return h;
}
#define FNV_INIT 14695981039346656037ull

static void fail(const char *what, const char *detail)
{
    fprintf(stderr, "lux-bench-micro: FAILED: %s: %s\n", what, detail);
    g_failed = 1;
}

/* ---- a context with its buffers ------------------------------------------------------------ */

typedef struct bench_ctx {
    lux_context *ctx;
    void *mem;
    void *work;
    void *color;
    uint32_t *depth;
    size_t color_size;
    lux_numeric numeric;
    lux_format format;
} bench_ctx;

static int bench_open(bench_ctx *b, lux_numeric numeric, lux_format format)
{
    lux_desc d;
    memset(b, 0, sizeof *b);
    memset(&d, 0, sizeof d);
    d.width = W;
    d.height = H;
    d.numeric = numeric;
    d.format = format;
    d.depth_format = LUX_DEPTH32;
    b->color_size = lux_color_buffer_size(&d);
    b->color = calloc(1, b->color_size);
    b->depth = calloc(1, lux_depth_buffer_size(&d));
    b->mem = malloc(lux_context_size());
    /* work memory for one draw's vertices, as lux-render gives it: each vertex is then lit once
     * into it (in float eight at a time), not through the vertex cache */
    d.work_size = lux_draw_work_size(&d, VERTS) + lux_work_size(&d, 64);
    b->work = malloc(d.work_size);
    d.work = b->work;
    d.color = b->color;
    d.depth = b->depth;
    if (!b->color || !b->depth || !b->mem || !b->work) {
        fail("setup", "out of memory");
        return -1;
    }
    lux_status s = lux_init(&b->ctx, b->mem, lux_context_size(), &d);
    if (s != LUX_OK) {
        fail("lux_init", lux_status_string(s));
        return -1;
    }
    b->numeric = numeric;
    b->format = format;
    return 0;
}

static void bench_close(bench_ctx *b)
{
    free(b->color);
    free(b->depth);
    free(b->mem);
    free(b->work);
    memset(b, 0, sizeof *b);
}

static int check_error(bench_ctx *b, const char *what)
{
    lux_enum e = lux_get_error(b->ctx);
    if (e != LUX_NO_ERROR) {
        fail(what, lux_error_string(e));
        return -1;
    }
    return 0;
}

/* ---- the lighting state of the bench scenes, and a reference evaluation --------------------- */

typedef struct ref_light {
    double ambient[3], diffuse[3], specular[3];
    double position[4];       /* eye space */
    double spot_direction[3]; /* eye space */
    double spot_exponent, spot_cutoff;
    double k0, k1, k2;
} ref_light;

/* light0 and light1 as issue 7 defines them; lights 2..7 as bench/scenes/s4_lights.scene. */
static const ref_light k_lights[8] = {
    {{0, 0, 0}, {1, 1, 1}, {1, 1, 1}, {1, 1, 1, 0}, {0, 0, -1}, 0, 180, 1, 0, 0},
    {{0, 0, 0}, {0.6, 0.6, 0.9}, {0.3, 0.3, 0.3}, {-2, 2, 2, 1}, {0, 0, -1}, 0, 180, 1, 0, 0.05},
    {{0, 0, 0}, {0.25, 0.15, 0.15}, {0.2, 0.2, 0.2}, {-1, 0.5, 0.5, 0}, {0, 0, -1}, 0, 180, 1, 0, 0},
    {{0, 0, 0}, {0.15, 0.3, 0.15}, {0.2, 0.2, 0.2}, {2, -1, 3, 1}, {0, 0, -1}, 0, 180, 1, 0.1, 0},
    {{0, 0, 0}, {0.4, 0.4, 0.4}, {0.3, 0.3, 0.3}, {0, 3, 3, 1}, {0, -1, -1}, 10, 30, 1, 0, 0},
    {{0, 0, 0}, {0.3, 0.2, 0.4}, {0.2, 0.2, 0.2}, {-3, 0, 2, 1}, {1, 0, -0.6}, 4, 45, 0.8, 0, 0.02},
    {{0, 0, 0}, {0.15, 0.15, 0.2}, {0.2, 0.2, 0.2}, {0, 0, 4, 1}, {0, 0, -1}, 0, 180, 1, 0.05, 0.01},
    {{0, 0, 0}, {0.25, 0.25, 0.1}, {0.3, 0.3, 0.3}, {3, 3, 1, 1}, {-1, -1, -0.5}, 2, 60, 1, 0, 0.03},
};
static const double k_global_ambient[3] = {0.2, 0.2, 0.2};
static const double k_mat_ad[3] = {0.8, 0.5, 0.3};
static const double k_mat_spec[3] = {0.5, 0.5, 0.5};
static const double k_shininess = 32;

/* Set lights 0..nlights-1 (in eye space: the modelview is the identity here) and the material. */
static void setup_lighting(lux_context *ctx, int nlights)
{
    float ga[4] = {0.2f, 0.2f, 0.2f, 1};
    float ad[4] = {0.8f, 0.5f, 0.3f, 1}, sp[4] = {0.5f, 0.5f, 0.5f, 1};
    lux_matrix_mode(ctx, LUX_MODELVIEW);
    lux_load_identity(ctx);
    lux_light_modelfv(ctx, LUX_LIGHT_MODEL_AMBIENT, ga);
    for (int i = 0; i < 8; i++) {
        const ref_light *L = &k_lights[i];
        lux_enum l = LUX_LIGHT0 + (lux_enum)i;
        float a[4] = {0, 0, 0, 1}, d[4], s[4], p[4], sd[3];
        for (int k = 0; k < 3; k++) {
            d[k] = (float)L->diffuse[k];
            s[k] = (float)L->specular[k];
            sd[k] = (float)L->spot_direction[k];
        }
        d[3] = s[3] = 1;
        for (int k = 0; k < 4; k++) p[k] = (float)L->position[k];
        lux_lightfv(ctx, l, LUX_AMBIENT, a);
        lux_lightfv(ctx, l, LUX_DIFFUSE, d);
        lux_lightfv(ctx, l, LUX_SPECULAR, s);
        lux_lightfv(ctx, l, LUX_POSITION, p);
        lux_lightfv(ctx, l, LUX_SPOT_DIRECTION, sd);
        lux_lightf(ctx, l, LUX_SPOT_EXPONENT, (float)L->spot_exponent);
        lux_lightf(ctx, l, LUX_SPOT_CUTOFF, (float)L->spot_cutoff);
        lux_lightf(ctx, l, LUX_CONSTANT_ATTENUATION, (float)L->k0);
        lux_lightf(ctx, l, LUX_LINEAR_ATTENUATION, (float)L->k1);
        lux_lightf(ctx, l, LUX_QUADRATIC_ATTENUATION, (float)L->k2);
        if (i < nlights) lux_enable(ctx, l);
        else lux_disable(ctx, l);
    }
    lux_materialfv(ctx, LUX_FRONT_AND_BACK, LUX_AMBIENT_AND_DIFFUSE, ad);
    lux_materialfv(ctx, LUX_FRONT_AND_BACK, LUX_SPECULAR, sp);
    lux_materialf(ctx, LUX_FRONT_AND_BACK, LUX_SHININESS, (float)k_shininess);
    if (nlights > 0) lux_enable(ctx, LUX_LIGHTING);
    else lux_disable(ctx, LUX_LIGHTING);
}

static double dot3(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

static void normalize3(double *v)
{
    double l = sqrt(dot3(v, v));
    if (l > 0)
        for (int k = 0; k < 3; k++) v[k] /= l;
}

/* The GL 1.x lighting equation (front face, infinite viewer, no colour material), in double:
 * eye-space position e (w = 1) and unit eye-space normal n. */
static void ref_lit(int nlights, const double e[3], const double n[3], double out[3])
{
    for (int k = 0; k < 3; k++) out[k] = k_mat_ad[k] * k_global_ambient[k];
    for (int i = 0; i < nlights; i++) {
        const ref_light *L = &k_lights[i];
        double VP[3], att = 1, spot = 1;
        if (L->position[3] != 0) {
            for (int k = 0; k < 3; k++) VP[k] = L->position[k] / L->position[3] - e[k];
            double d = sqrt(dot3(VP, VP));
            att = 1 / (L->k0 + L->k1 * d + L->k2 * d * d);
            normalize3(VP);
        } else {
            for (int k = 0; k < 3; k++) VP[k] = L->position[k];
            normalize3(VP);
        }
        if (L->spot_cutoff != 180) {
            double sd[3] = {L->spot_direction[0], L->spot_direction[1], L->spot_direction[2]};
            normalize3(sd);
            double c = -dot3(VP, sd);
            spot = c >= cos(L->spot_cutoff * PI / 180) ? pow(c > 0 ? c : 0, L->spot_exponent) : 0;
        }
        double ndl = dot3(n, VP);
        double h[3] = {VP[0], VP[1], VP[2] + 1};
        normalize3(h);
        double ndh = dot3(n, h);
        double spec = ndl > 0 && ndh > 0 ? pow(ndh, k_shininess) : 0;
        if (ndl < 0) ndl = 0;
        for (int k = 0; k < 3; k++)
            out[k] += att * spot * (ndl * k_mat_ad[k] * L->diffuse[k] + spec * k_mat_spec[k] * L->specular[k]);
    }
    for (int k = 0; k < 3; k++) out[k] = out[k] < 0 ? 0 : out[k] > 1 ? 1 : out[k];
}

/* ---- timing -------------------------------------------------------------------------------- */

typedef void (*work_fn)(void *arg);

/* Median over g_runs samples of ns per call of fn, each sample calling fn enough times to last
 * g_min_ms; the first call is a warm-up. *min_out: the fastest sample. */
static double time_ns(work_fn fn, void *arg, double *min_out)
{
    double samples[MAX_RUNS];
    fn(arg); /* warm-up */
    long reps = 1;
    for (;;) { /* calibrate */
        double t0 = now_ns();
        for (long r = 0; r < reps; r++) fn(arg);
        double dt = now_ns() - t0;
        if (dt >= g_min_ms * 1e6 || reps >= (1L << 30)) break;
        double want = dt > 0 ? g_min_ms * 1e6 / dt * (double)reps * 1.1 : (double)reps * 10;
        reps = want > (double)reps * 10 ? reps * 10 : (long)want + 1;
    }
    for (int s = 0; s < g_runs; s++) {
        double t0 = now_ns();
        for (long r = 0; r < reps; r++) fn(arg);
        samples[s] = (now_ns() - t0) / (double)reps;
    }
    double m = median(samples, g_runs);
    if (min_out) *min_out = samples[0]; /* sorted by median() */
    return m;
}

/* ---- harness overhead --------------------------------------------------------------------- */

static volatile double g_sink;
static void work_clock(void *arg)
{
    (void)arg;
    g_sink = now_ns();
}

typedef struct vertex_case {
    bench_ctx b;
    int nlights;
    int count; /* vertices per draw */
    float *fpos, *fnrm;
    lux_fixed *xpos, *xnrm;
    double *epos, *enrm; /* eye-space positions and normals, for the reference */
} vertex_case;

static void work_draw(void *arg)
{
    vertex_case *c = arg;
    lux_draw_arrays(c->b.ctx, LUX_TRIANGLES, 0, c->count);
}

/* ---- vertex cases ------------------------------------------------------------------------- */

/* The modelview of the geometry: a general rotation (20 degrees about x, then 37 about y). */
static void model_rotation(double R[9])
{
    double a = 20 * PI / 180, b = 37 * PI / 180;
    double Rx[9] = {1, 0, 0, 0, cos(a), -sin(a), 0, sin(a), cos(a)}; /* row-major */
    double Ry[9] = {cos(b), 0, sin(b), 0, 1, 0, -sin(b), 0, cos(b)};
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++) {
            double s = 0;
            for (int k = 0; k < 3; k++) s += Rx[r * 3 + k] * Ry[k * 3 + c];
            R[r * 3 + c] = s;
        }
}

static uint32_t g_rng = 12345u;
static double rnd(void) /* [0, 1), deterministic */
{
    g_rng = g_rng * 1664525u + 1013904223u;
    return (double)(g_rng >> 8) / 16777216.0;
}

static int vertex_case_open(vertex_case *c, lux_numeric numeric, int nlights)
{
    memset(c, 0, sizeof *c);
    if (bench_open(&c->b, numeric, LUX_RGBA8888) != 0) return -1;
    lux_context *ctx = c->b.ctx;
    c->nlights = nlights;
    c->count = VERTS;
    size_t n = (size_t)c->count;
    c->fpos = malloc(n * 3 * sizeof(float));
    c->fnrm = malloc(n * 3 * sizeof(float));
    c->xpos = malloc(n * 3 * sizeof(lux_fixed));
    c->xnrm = malloc(n * 3 * sizeof(lux_fixed));
    c->epos = malloc(n * 3 * sizeof(double));
    c->enrm = malloc(n * 3 * sizeof(double));
    if (!c->fpos || !c->fnrm || !c->xpos || !c->xnrm || !c->epos || !c->enrm) {
        fail("setup", "out of memory");
        return -1;
    }
    double R[9];
    model_rotation(R);
    g_rng = 12345u;
    for (size_t i = 0; i < n; i++) {
        /* eye space: behind the eye (z in 0.5..3), near the lights; unit normals in every direction */
        double e[3] = {-2 + 4 * rnd(), -2 + 4 * rnd(), 0.5 + 2.5 * rnd()};
        double z = -1 + 2 * rnd(), t = 2 * PI * rnd(), r = sqrt(1 - z * z);
        double ne[3] = {r * cos(t), r * sin(t), z};
        for (int k = 0; k < 3; k++) {
            /* object space = R^T * eye space (R is a rotation) */
            double po = R[0 * 3 + k] * e[0] + R[1 * 3 + k] * e[1] + R[2 * 3 + k] * e[2];
            double no = R[0 * 3 + k] * ne[0] + R[1 * 3 + k] * ne[1] + R[2 * 3 + k] * ne[2];
            c->fpos[i * 3 + (size_t)k] = (float)po;
            c->fnrm[i * 3 + (size_t)k] = (float)no;
            c->xpos[i * 3 + (size_t)k] = (lux_fixed)lrint(po * 65536.0);
            c->xnrm[i * 3 + (size_t)k] = (lux_fixed)lrint(no * 65536.0);
            c->epos[i * 3 + (size_t)k] = e[k];
            c->enrm[i * 3 + (size_t)k] = ne[k];
        }
    }
    lux_matrix_mode(ctx, LUX_PROJECTION);
    lux_load_identity(ctx);
    lux_perspectivef(ctx, 45, 4.0f / 3, 0.1f, 100);
    setup_lighting(ctx, nlights); /* leaves the modelview the identity */
    float M[16] = {0};
    for (int r = 0; r < 3; r++)
        for (int col = 0; col < 3; col++) M[col * 4 + r] = (float)R[r * 3 + col];
    M[15] = 1;
    lux_load_matrixf(ctx, M);
    lux_enable(ctx, LUX_DEPTH_TEST);
    lux_enable(ctx, LUX_CULL_FACE);
    lux_enable_client_state(ctx, LUX_VERTEX_ARRAY);
    lux_enable_client_state(ctx, LUX_NORMAL_ARRAY);
    if (numeric == LUX_FIXED) {
        lux_vertex_pointer(ctx, 3, LUX_FIXED_TYPE, 0, c->xpos);
        lux_normal_pointer(ctx, LUX_FIXED_TYPE, 0, c->xnrm);
    } else {
        lux_vertex_pointer(ctx, 3, LUX_FLOAT_TYPE, 0, c->fpos);
        lux_normal_pointer(ctx, LUX_FLOAT_TYPE, 0, c->fnrm);
    }
    lux_clear_color(ctx, 0.25f, 0.5f, 0.75f, 1);
    lux_clear(ctx, LUX_COLOR_BUFFER_BIT | LUX_DEPTH_BUFFER_BIT);
    return check_error(&c->b, "vertex setup");
}

static void vertex_case_close(vertex_case *c)
{
    free(c->fpos); free(c->fnrm); free(c->xpos); free(c->xnrm); free(c->epos); free(c->enrm);
    bench_close(&c->b);
}

/* lux_lit_colorf against ref_lit at every vertex of the array; the reference must also vary (some
 * vertices lit well above the ambient term), or the comparison would prove little. */
static int vertex_case_verify(vertex_case *c, const char *name)
{
    double tol = c->b.numeric == LUX_FIXED ? 4.0 / 255 : 1.0 / 255, worst = 0, brightest = 0;
    for (int i = 0; i < c->count && c->nlights > 0; i++) {
        float p[4] = {c->fpos[i * 3], c->fpos[i * 3 + 1], c->fpos[i * 3 + 2], 1};
        float nn[3] = {c->fnrm[i * 3], c->fnrm[i * 3 + 1], c->fnrm[i * 3 + 2]};
        float front[4], back[4];
        double want[3];
        lux_lit_colorf(c->b.ctx, p, nn, front, back);
        ref_lit(c->nlights, &c->epos[i * 3], &c->enrm[i * 3], want);
        for (int k = 0; k < 3; k++) {
            double d = fabs((double)front[k] - want[k]);
            if (d > worst) worst = d;
            if (want[k] - k_mat_ad[k] * k_global_ambient[k] > brightest)
                brightest = want[k] - k_mat_ad[k] * k_global_ambient[k];
        }
    }
    char msg[160];
    if (worst > tol) {
        snprintf(msg, sizeof msg, "lit colour differs from the reference by %.4f (tolerance %.4f)", worst, tol);
        fail(name, msg);
        return -1;
    }
    if (c->nlights > 0 && brightest < 0.25) {
        fail(name, "the reference colours hardly vary: the check would prove nothing");
        return -1;
    }
    return check_error(&c->b, name);
}

static uint64_t color_checksum(const bench_ctx *b)
{
    return fnv1a(b->color, b->color_size, FNV_INIT);
}

/* One result line: "KIND NUMERIC WHAT   X ns/UNIT  ..." (bench/run.py reads these). mn < 0: no min. */
static void print_result(const char *kind, const char *numeric, const char *what, double ns, double mn,
                         const char *unit, const char *extra)
{
    char m[48] = "";
    if (mn >= 0) snprintf(m, sizeof m, "  (fastest %.2f)", mn);
    printf("%-6s %-5s %-44s %9.2f ns/%s%s%s\n", kind, numeric, what, ns, unit, m, extra);
    fflush(stdout);
}

static void run_vertex(lux_numeric numeric, int nlights, const char *what, double *ns_out)
{
    vertex_case c;
    const char *nn = numeric == LUX_FIXED ? "fixed" : "float";
    char name[96];
    snprintf(name, sizeof name, "vertex %s %s", nn, what);
    if (vertex_case_open(&c, numeric, nlights) != 0) { vertex_case_close(&c); return; }
    uint64_t before = color_checksum(&c.b);
    double mn, ns = time_ns(work_draw, &c, &mn);
    ns /= c.count;
    mn /= c.count;
    if (color_checksum(&c.b) != before) fail(name, "the colour buffer changed: triangles were not all rejected");
    (void)check_error(&c.b, name);
    (void)vertex_case_verify(&c, name);
    print_result("vertex", nn, what, ns, mn, "vertex", "");
    if (ns_out) *ns_out = ns;
    vertex_case_close(&c);
}

/* ---- pixel cases -------------------------------------------------------------------------- */

typedef struct pixel_case {
    bench_ctx b;
    int quads;         /* how many quads a frame draws */
    int front_to_back; /* order */
    float fv[32 * 4 * 3];
    lux_fixed xv[32 * 4 * 3];
} pixel_case;

static void pixel_frame(void *arg)
{
    pixel_case *c = arg;
    lux_context *ctx = c->b.ctx;
    lux_clear(ctx, LUX_COLOR_BUFFER_BIT | LUX_DEPTH_BUFFER_BIT);
    if (c->quads > 0) {
        /* the arrays hold quad 31 (farthest) first */
        if (c->front_to_back)
            for (int q = 0; q < c->quads; q++) lux_draw_arrays(ctx, LUX_QUADS, (31 - q) * 4, 4);
        else
            lux_draw_arrays(ctx, LUX_QUADS, (32 - c->quads) * 4, c->quads * 4);
    }
    (void)lux_finish(ctx);
}

static int pixel_case_open(pixel_case *c, lux_numeric numeric, lux_format format, int quads, int ftb)
{
    memset(c, 0, sizeof *c);
    if (bench_open(&c->b, numeric, format) != 0) return -1;
    lux_context *ctx = c->b.ctx;
    c->quads = quads;
    c->front_to_back = ftb;
    /* S3's quads: eye z = -2 - 0.1 i, 10% larger than the view at that depth */
    for (int j = 0; j < 32; j++) {
        int i = 31 - j;
        double d = 2 + 0.1 * i, hh = d * tan(22.5 * PI / 180) * 1.1, hw = hh * 4 / 3;
        double v[4][3] = {{-hw, -hh, -d}, {hw, -hh, -d}, {hw, hh, -d}, {-hw, hh, -d}};
        for (int k = 0; k < 4; k++)
            for (int a = 0; a < 3; a++) {
                c->fv[(j * 4 + k) * 3 + a] = (float)v[k][a];
                c->xv[(j * 4 + k) * 3 + a] = (lux_fixed)lrint(v[k][a] * 65536.0);
            }
    }
    lux_matrix_mode(ctx, LUX_PROJECTION);
    lux_load_identity(ctx);
    lux_perspectivef(ctx, 45, 4.0f / 3, 0.1f, 100);
    setup_lighting(ctx, 2);
    lux_normal3f(ctx, 0, 0, 1);
    lux_enable(ctx, LUX_DEPTH_TEST);
    lux_enable(ctx, LUX_CULL_FACE);
    lux_clear_color(ctx, 0, 0, 0, 1);
    lux_enable_client_state(ctx, LUX_VERTEX_ARRAY);
    if (numeric == LUX_FIXED) lux_vertex_pointer(ctx, 3, LUX_FIXED_TYPE, 0, c->xv);
    else lux_vertex_pointer(ctx, 3, LUX_FLOAT_TYPE, 0, c->fv);
    return check_error(&c->b, "pixel setup");
}

/* One frame's time (median ns) and checks: the same checksum after the timing as after a single
 * frame, and (with quads) every pixel covered. */
static double run_pixel_frame(lux_numeric numeric, lux_format format, int quads, int ftb, const char *name,
                              double *fastest)
{
    pixel_case c;
    double ns = -1, mn;
    if (pixel_case_open(&c, numeric, format, quads, ftb) != 0) { bench_close(&c.b); return -1; }
    lux_clear(c.b.ctx, LUX_DEPTH_BUFFER_BIT);
    (void)lux_finish(c.b.ctx);
    uint32_t cleared = c.b.depth[0];
    pixel_frame(&c);
    uint64_t want = color_checksum(&c.b);
    ns = time_ns(pixel_frame, &c, &mn);
    *fastest = mn;
    if (color_checksum(&c.b) != want) fail(name, "the framebuffer differs between frames");
    if (quads > 0) {
        long covered = 0;
        for (long i = 0; i < (long)W * H; i++) covered += c.b.depth[i] != cleared;
        if (covered != (long)W * H) {
            char msg[96];
            snprintf(msg, sizeof msg, "%ld of %d pixels covered", covered, W * H);
            fail(name, msg);
        }
    }
    (void)check_error(&c.b, name);
    bench_close(&c.b);
    return ns;
}

static void run_pixels(lux_numeric numeric, lux_format format)
{
    const char *nn = numeric == LUX_FIXED ? "fixed" : "float";
    const char *fn = lux_format_name(format);
    char name[96], what[96], extra[96];
    double px = (double)W * H;
    snprintf(name, sizeof name, "pixel %s %s", nn, fn);
    double m0, m1, m32, mf;
    double t0 = run_pixel_frame(numeric, format, 0, 0, name, &m0);
    double t1 = run_pixel_frame(numeric, format, 1, 0, name, &m1);
    double t32 = run_pixel_frame(numeric, format, 32, 0, name, &m32);
    double tf = run_pixel_frame(numeric, format, 32, 1, name, &mf);
    if (t0 < 0 || t1 < 0 || t32 < 0 || tf < 0) return;
    double shaded = (t32 - t0) / (32 * px), rejected = (tf - t1) / (31 * px), clear = t0 / px;
    /* the same from the fastest samples (less disturbed by other processes) */
    double shaded_f = (m32 - m0) / (32 * px), rejected_f = (mf - m1) / (31 * px), clear_f = m0 / px;
    snprintf(what, sizeof what, "%s shaded (depth pass, written)", fn);
    snprintf(extra, sizeof extra, "  = %.1f Mpixels/s", 1e3 / shaded);
    print_result("pixel", nn, what, shaded, shaded_f, "pixel", extra);
    snprintf(what, sizeof what, "%s depth-rejected (front to back)", fn);
    snprintf(extra, sizeof extra, "  = %.1f Mpixels/s", 1e3 / rejected);
    print_result("pixel", nn, what, rejected, rejected_f, "pixel", extra);
    snprintf(what, sizeof what, "%s clear colour+depth32, finish", fn);
    print_result("pixel", nn, what, clear, clear_f, "pixel", "");
}

/* ---- main --------------------------------------------------------------------------------- */

static void usage(FILE *f)
{
    fprintf(f,
        "usage: lux-bench-micro [--float|--fixed] [--runs N] [--min-ms MS] [--quick]\n"
        "Micro-benchmarks of lux through the C API: ns per lit vertex (unlit, 1, 2, 8 lights) and ns\n"
        "per shaded pixel, float and fixed point. Median of N samples (default 7) of at least MS\n"
        "milliseconds each (default 20) after a warm-up. --quick: 3 samples of 2 ms (a smoke test).\n"
        "Every case checks its result; exit status 1 if one is wrong.\n");
}

int main(int argc, char **argv)
{
    int do_float = 1, do_fixed = 1;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--float") == 0) { do_float = 1; do_fixed = 0; }
        else if (strcmp(argv[i], "--fixed") == 0) { do_fixed = 1; do_float = 0; }
        else if (strcmp(argv[i], "--quick") == 0) { g_runs = 3; g_min_ms = 2; }
        else if (strcmp(argv[i], "--runs") == 0 && i + 1 < argc) {
            g_runs = atoi(argv[++i]);
            if (g_runs < 1 || g_runs > MAX_RUNS) { fprintf(stderr, "--runs: 1..%d\n", MAX_RUNS); return 2; }
        } else if (strcmp(argv[i], "--min-ms") == 0 && i + 1 < argc) {
            g_min_ms = atof(argv[++i]);
            if (!(g_min_ms > 0 && g_min_ms < 10000)) { fprintf(stderr, "--min-ms: 0..10000\n"); return 2; }
        } else if (strcmp(argv[i], "--help") == 0) { usage(stdout); return 0; }
        else { usage(stderr); return 2; }
    }
    printf("lux-bench-micro (lux %s): %dx%d, median of %d samples of >= %.0f ms each, after a warm-up\n",
           LUX_VERSION, W, H, g_runs, g_min_ms);

    /* harness overhead: the clock, and an empty draw call (count 0) */
    {
        double mn, ns = time_ns(work_clock, NULL, &mn);
        vertex_case c;
        if (vertex_case_open(&c, LUX_FLOAT, 1) == 0) {
            c.count = 0;
            double mn2, ns2 = time_ns(work_draw, &c, &mn2);
            printf("harness: clock_gettime %.1f ns per call; empty lux_draw_arrays %.1f ns per call "
                   "(%.4f ns per vertex of a %d-vertex draw)\n", ns, ns2, ns2 / VERTS, VERTS);
            (void)check_error(&c.b, "empty draw");
        }
        vertex_case_close(&c);
    }
    for (int pass = 0; pass < 2; pass++) {
        lux_numeric numeric = pass ? LUX_FIXED : LUX_FLOAT;
        if ((pass == 0 && !do_float) || (pass == 1 && !do_fixed)) continue;
        double n0 = 0, n1 = 0, n8 = 0;
        run_vertex(numeric, 0, "unlit (transform, clip test only)", &n0);
        run_vertex(numeric, 1, "1 light (directional)", &n1);
        run_vertex(numeric, 2, "2 lights (S1/S2: directional + positional)", NULL);
        run_vertex(numeric, 8, "8 lights (S4: spot, attenuation)", &n8);
        if (n1 > 0 && n8 > 0 && n8 < 1.5 * n1)
            printf("note: 8 lights cost under 1.5x one light: is the lighting really done per vertex?\n");
        (void)n0;
        run_pixels(numeric, LUX_RGBA8888);
        run_pixels(numeric, LUX_RGB565);
    }
    if (g_failed) {
        fprintf(stderr, "lux-bench-micro: some results were wrong (see above)\n");
        return 1;
    }
    return 0;
}
