/* The float pipeline transforms and lights a draw's vertices eight at a time (light_lanes, lib/pipeline/light.inc)
 * when it has work memory to light each vertex once, and one at a time otherwise (the vertex
 * cache of a context without work memory, begin/end). The lanes must give the very same bits: this
 * draws the same vertex arrays on a context with work memory and on one without, under random
 * lighting states (every kind of light, attenuation, spot cones and exponents, local viewer,
 * shininess 0, 1, integer and not, normalize, rescale, colour material of every face and mode,
 * two-sided lighting with different front and back materials,
 * w != 1, zero and huge normals), and
 * compares the frames byte for byte (dithering on, so a colour's fraction of a level reaches the
 * bytes), and the lit colours themselves bit for bit (lux__light_arrays_f, the library's internal
 * entry for this test: a frame shows a relative difference of 1e-5 in every vertex's red, not one
 * of a unit in the last place). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "lux_internal.h" /* lux__light_arrays_f */
#include "splitmix.h"
#include "util.h"

#define W 64
#define H 64
#define GRID 13 /* vertices per side: (GRID - 1)^2 x 2 triangles, 3 vertices each (not a multiple of 8) */
#define NV ((GRID - 1) * (GRID - 1) * 6)

static uint64_t rng = 0x6c616e6573ull;
static double uni(void) { return (double)(splitmix64(&rng) >> 11) * (1.0 / 9007199254740992.0); }
static double range(double lo, double hi) { return lo + (hi - lo) * uni(); }
static int pick(int n) { return (int)(splitmix64(&rng) % (uint64_t)n); }

static union {
    uint64_t align;
    unsigned char bytes[1 << 20];
} work;
static float pos[NV][4], nrm[NV][3], col[NV][4], lit_lanes[NV][2][4], lit_one[NV][2][4], clip_lanes[NV][4], clip_one[NV][4];

static lux_context *open_ctx(tu_fb *fb, int with_work)
{
    return tu_open_work(fb, W, H, LUX_RGBA8888, LUX_FLOAT, with_work ? work.bytes : NULL, with_work ? sizeof work.bytes : 0);
}

static void rgba(float *c, double scale)
{
    for (int k = 0; k < 3; k++) c[k] = pick(4) == 0 ? 0.0f : (float)range(0, scale);
    c[3] = (float)range(0.5, 1);
}

/* One random state (seeded per case), set on ctx; the same calls on both contexts. */
static void set_state(lux_context *ctx, uint64_t seed)
{
    uint64_t keep = rng;
    rng = seed;
    float c[4];
    lux_clear_color(ctx, 0.1f, 0.1f, 0.2f, 1);
    lux_clear(ctx, LUX_COLOR_BUFFER_BIT | LUX_DEPTH_BUFFER_BIT);
    tu_frustum(ctx, -1, 1, -1, 1, 1, 20);
    if (pick(8)) lux_enable(ctx, LUX_LIGHTING); /* unlit: transformed eight at a time too */
    lux_enable(ctx, LUX_DITHER);
    int lights = 1 + pick(8);
    float at_light[4] = {1, 1, 1, 1}; /* a positional light's place (eye space) */
    for (int i = 0; i < lights; i++) {
        lux_enum L = LUX_LIGHT0 + (lux_enum)pick(8);
        lux_enable(ctx, L);
        float p[4] = {(float)range(-3, 3), (float)range(-3, 3), (float)range(-2, 3), pick(2) ? 1.0f : 0.0f};
        if (pick(8) == 0) p[0] = p[1] = p[2] = 0; /* at the eye, or a zero direction */
        lux_lightfv(ctx, L, LUX_POSITION, p);
        if (p[3] != 0) memcpy(at_light, p, sizeof at_light);
        rgba(c, 0.3); lux_lightfv(ctx, L, LUX_AMBIENT, c);
        rgba(c, 1.0); lux_lightfv(ctx, L, LUX_DIFFUSE, c);
        rgba(c, 1.0); lux_lightfv(ctx, L, LUX_SPECULAR, c);
        if (p[3] != 0 && pick(2)) {
            lux_lightf(ctx, L, LUX_CONSTANT_ATTENUATION, pick(4) == 0 ? 0.0f : (float)range(0.2, 1.5));
            lux_lightf(ctx, L, LUX_LINEAR_ATTENUATION, (float)range(0, 0.5));
            lux_lightf(ctx, L, LUX_QUADRATIC_ATTENUATION, (float)range(0, 0.2));
        }
        if (pick(2)) {
            static const float exps[] = {0, 1, 2, 7.5f, 32, 128};
            float dir[3] = {(float)range(-1, 1), (float)range(-1, 1), (float)range(-1.5, 0.5)};
            lux_lightfv(ctx, L, LUX_SPOT_DIRECTION, dir);
            lux_lightf(ctx, L, LUX_SPOT_CUTOFF, pick(4) == 0 ? 90.0f : (float)range(5, 80));
            lux_lightf(ctx, L, LUX_SPOT_EXPONENT, exps[pick(6)]);
        }
    }
    rgba(c, 0.3); lux_light_modelfv(ctx, LUX_LIGHT_MODEL_AMBIENT, c);
    lux_light_modelf(ctx, LUX_LIGHT_MODEL_LOCAL_VIEWER, (float)pick(2));
    lux_light_modelf(ctx, LUX_LIGHT_MODEL_TWO_SIDE, (float)pick(2));
    for (int f = 0; f < 2; f++) { /* front and back apart (two-sided lighting shows both) */
        lux_enum face = f ? LUX_BACK : LUX_FRONT;
        rgba(c, 1); lux_materialfv(ctx, face, LUX_AMBIENT, c);
        rgba(c, 1); lux_materialfv(ctx, face, LUX_DIFFUSE, c);
        rgba(c, 1); lux_materialfv(ctx, face, LUX_SPECULAR, c);
        rgba(c, 0.2); lux_materialfv(ctx, face, LUX_EMISSION, c);
    }
    /* colour material in half the cases: any face and mode, from a colour array or the current colour */
    int use_cm = pick(2), colour_array = pick(2);
    if (use_cm) {
        static const lux_enum faces[] = {LUX_FRONT, LUX_BACK, LUX_FRONT_AND_BACK};
        static const lux_enum modes[] = {LUX_AMBIENT, LUX_DIFFUSE, LUX_SPECULAR, LUX_EMISSION, LUX_AMBIENT_AND_DIFFUSE};
        lux_color_material(ctx, faces[pick(3)], modes[pick(5)]);
        lux_enable(ctx, LUX_COLOR_MATERIAL);
        lux_color4f(ctx, (float)range(0, 1), (float)range(0, 1), (float)range(0, 1), (float)range(0.3, 1));
    }
    static const float shine[] = {0, 1, 5, 32, 17.3f, 128};
    lux_materialf(ctx, LUX_FRONT, LUX_SHININESS, shine[pick(6)]);
    lux_materialf(ctx, LUX_BACK, LUX_SHININESS, shine[pick(6)]);
    int nm = pick(3);
    if (nm == 1) lux_enable(ctx, LUX_NORMALIZE);
    if (nm == 2) lux_enable(ctx, LUX_RESCALE_NORMAL);
    lux_translatef(ctx, 0, 0, (float)range(-6, -3));
    lux_rotatef(ctx, (float)range(0, 360), (float)range(-1, 1), (float)range(-1, 1), 1);
    float s = (float)range(0.5, 2);
    lux_scalef(ctx, s, nm == 2 ? s : (float)range(0.5, 2), s); /* rescale: uniform */
    /* a quarter of the cases in eye space, with the vertices where the one-vertex code takes its
     * rare ways: at the eye (local viewer: no direction to it), at a light (no direction from it),
     * too far for squares in float (the scaled length), at infinity (w = 0) */
    int special = pick(4) == 0;
    if (special) lux_load_identity(ctx);
    /* the mesh: a jittered grid, normals random (some zero, some huge), some w != 1 */
    int v = 0;
    for (int j = 0; j + 1 < GRID; j++)
        for (int i = 0; i + 1 < GRID; i++) {
            static const int corner[6][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 0}, {1, 1}, {0, 1}};
            for (int k = 0; k < 6; k++, v++) {
                double x = -1.5 + 3.0 * (i + corner[k][0]) / (GRID - 1), y = -1.5 + 3.0 * (j + corner[k][1]) / (GRID - 1);
                double w = pick(10) == 0 ? range(0.5, 2) : 1.0;
                pos[v][0] = (float)(x * w); pos[v][1] = (float)(y * w);
                pos[v][2] = (float)(range(-0.5, 0.5) * w); pos[v][3] = (float)w;
                double n[3] = {range(-1, 1), range(-1, 1), range(-1, 1)};
                int odd = pick(40);
                double m = odd == 0 ? 0.0 : odd == 1 ? 1e25 : odd == 2 ? 1e-25 : range(0.3, 3);
                for (int k2 = 0; k2 < 3; k2++) nrm[v][k2] = (float)(n[k2] * m);
                for (int k2 = 0; k2 < 4; k2++) col[v][k2] = (float)range(-0.1, 1.1); /* (clamped by GL's rules) */
            }
        }
    if (special) {
        static const float eye_point[4] = {0, 0, 0, 1}, far_point[4] = {3e17f, -2e17f, -4e17f, 1}, infinite[4] = {1, 2, -3, 0};
        memcpy(pos[0], eye_point, sizeof pos[0]);
        memcpy(pos[1], at_light, sizeof pos[1]);
        memcpy(pos[2], far_point, sizeof pos[2]);
        memcpy(pos[3], infinite, sizeof pos[3]);
    }
    lux_enable_client_state(ctx, LUX_VERTEX_ARRAY);
    lux_enable_client_state(ctx, LUX_NORMAL_ARRAY);
    lux_vertex_pointer(ctx, 4, LUX_FLOAT_TYPE, 0, pos);
    lux_normal_pointer(ctx, LUX_FLOAT_TYPE, 0, nrm);
    if (colour_array) {
        lux_enable_client_state(ctx, LUX_COLOR_ARRAY);
        lux_color_pointer(ctx, 4, LUX_FLOAT_TYPE, 0, col);
    }
    rng = keep;
}

static void test_lanes_same_bytes(void **state)
{
    (void)state;
    static unsigned char lanes[W * H * 4];
    int cases = 1000, distinct = 0, changed = 0;
    static unsigned char last[W * H * 4];
    for (int n = 0; n < cases; n++) {
        uint64_t seed = splitmix64(&rng);
        /* with work memory: every vertex lit once, eight at a time */
        lux_context *a = open_ctx(&tu_fb0, 1);
        set_state(a, seed);
        lux_draw_arrays(a, LUX_TRIANGLES, 0, NV);
        assert_int_equal(lux_finish(a), LUX_OK);
        tu_expect_error(a, LUX_NO_ERROR, "draw (work memory)");
        memcpy(lanes, tu_fb0.color.bytes, sizeof lanes);
        /* without: the vertex cache, one at a time */
        lux_context *b = open_ctx(&tu_fb1, 0);
        set_state(b, seed);
        lux_draw_arrays(b, LUX_TRIANGLES, 0, NV);
        assert_int_equal(lux_finish(b), LUX_OK);
        tu_expect_error(b, LUX_NO_ERROR, "draw (no work memory)");
        /* the colours, bit for bit */
        assert_int_equal(lux__light_arrays_f(b, 0, NV, 1, lit_lanes, clip_lanes), 1);
        assert_int_equal(lux__light_arrays_f(b, 0, NV, 0, lit_one, clip_one), 1);
        for (int i = 0; i < NV; i++) {
            if (memcmp(clip_lanes[i], clip_one[i], sizeof clip_one[i]) != 0)
                fail_msg("case %d (seed %016llx): vertex %d at clip (%.9g,%.9g,%.9g,%.9g) eight at a time and (%.9g,%.9g,%.9g,%.9g) "
                         "one at a time", n, (unsigned long long)seed, i, clip_lanes[i][0], clip_lanes[i][1], clip_lanes[i][2],
                         clip_lanes[i][3], clip_one[i][0], clip_one[i][1], clip_one[i][2], clip_one[i][3]);
            for (int f = 0; f < 2; f++)
                if (memcmp(lit_lanes[i][f], lit_one[i][f], sizeof lit_one[i][f]) != 0)
                    fail_msg("case %d (seed %016llx): vertex %d's %s colour (%.9g,%.9g,%.9g,%.9g) eight at a time and "
                             "(%.9g,%.9g,%.9g,%.9g) one at a time", n, (unsigned long long)seed, i, f ? "back" : "front",
                             lit_lanes[i][f][0], lit_lanes[i][f][1], lit_lanes[i][f][2], lit_lanes[i][f][3], lit_one[i][f][0],
                             lit_one[i][f][1], lit_one[i][f][2], lit_one[i][f][3]);
        }
        for (int i = 0; i < W * H; i++) {
            const unsigned char *p = lanes + 4 * i, *q = tu_fb1.color.bytes + 4 * i;
            if (memcmp(p, q, 4) != 0)
                fail_msg("case %d (seed %016llx): pixel (%d,%d) is (%d,%d,%d,%d) lit eight at a time and (%d,%d,%d,%d) "
                         "one at a time", n, (unsigned long long)seed, i % W, i / W, p[0], p[1], p[2], p[3], q[0], q[1],
                         q[2], q[3]);
            distinct += i > 0 && memcmp(p, p - 4, 4) != 0;
        }
        changed += memcmp(last, lanes, sizeof last) != 0;
        memcpy(last, lanes, sizeof last);
    }
    /* the cases light something, differently each time: colours change along the rows (smooth
     * shading leaves neighbours equal in most places), and every frame differs from the last */
    if (distinct < cases * W * H / 10 || changed < cases)
        fail_msg("the frames are too plain to compare: %d changes of colour along rows, %d of %d frames new", distinct,
                 changed, cases);
}

int main(void)
{
    static const struct CMUnitTest tests[] = {cmocka_unit_test(test_lanes_same_bytes)};
    tu_set_numeric(LUX_FLOAT);
    return cmocka_run_group_tests_name("light lanes (float context)", tests, NULL, NULL);
}
