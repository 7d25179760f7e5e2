/* The rasteriser: fill rule and watertightness, a golden coverage mask, degenerate triangles,
 * clipping, depth ordering, culling, every primitive type with its provoking vertex, smooth and
 * perspective-correct interpolation, vertex arrays. On a float and on a fixed-point context.
 *
 * Coverage expectations are computed here in exact integer arithmetic: vertices are placed on the
 * 1/256 pixel grid lux snaps to (LUX_SUBPIXEL_BITS), tu_window_coords() maps object x, y to window
 * x, y exactly (the ortho and viewport factors are powers of two), and a pixel (x, y) is covered
 * when its centre (x + 0.5, y + 0.5) is inside the triangle or on a top or left edge. GL window
 * coordinates have y up; the buffer holds the top row first, so "top" is the side of larger window
 * y (the top of the picture as shown). */
#include "util.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "splitmix.h"

#define W 32
#define H 32
#define SUB 256 /* 1 << LUX_SUBPIXEL_BITS */

typedef struct sv {
    long x, y; /* 1/256 pixel */
} sv;

typedef struct tri {
    sv v[3];
} tri;

static lux_context *win_setup(lux_context *ctx, int w, int h)
{
    tu_window_coords(ctx, w, h);
    lux_clear_color(ctx, 0, 0, 0, 0);
    lux_clear(ctx, LUX_COLOR_BUFFER_BIT | LUX_DEPTH_BUFFER_BIT);
    lux_color4f(ctx, 1, 1, 1, 1);
    assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
    return ctx;
}

static lux_context *win(tu_fb *fb, int w, int h) { return win_setup(tu_open(fb, w, h), w, h); }

static void clear_all(lux_context *ctx)
{
    lux_clear(ctx, LUX_COLOR_BUFFER_BIT | LUX_DEPTH_BUFFER_BIT);
}

static int covered(const tu_fb *fb, int x, int y)
{
    const unsigned char *p = tu_px(fb, x, y);
    return p[0] | p[1] | p[2] | p[3];
}

static void vtx(lux_context *ctx, sv p)
{
    lux_vertex3f(ctx, (float)p.x / SUB, (float)p.y / SUB, 0.0f);
}

static void draw_tri(lux_context *ctx, const tri *t)
{
    lux_begin(ctx, LUX_TRIANGLES);
    vtx(ctx, t->v[0]);
    vtx(ctx, t->v[1]);
    vtx(ctx, t->v[2]);
    lux_end(ctx);
    lux_finish(ctx);
}

static long long orient(sv a, sv b, sv c)
{
    return (long long)(b.x - a.x) * (c.y - a.y) - (long long)(b.y - a.y) * (c.x - a.x);
}

/* The top-left rule for a counter-clockwise (y up) edge a->b, interior on its left: a left edge
 * goes down (dy < 0); a top edge is horizontal with the interior below it (dx < 0). */
static int top_left(sv a, sv b)
{
    long dx = b.x - a.x, dy = b.y - a.y;
    return dy < 0 || (dy == 0 && dx < 0);
}

/* Reference coverage of pixel (px, py) (window coordinates, y up). */
static int ref_inside(const tri *t, int px, int py)
{
    sv c, v0 = t->v[0], v1 = t->v[1], v2 = t->v[2];
    long long area = orient(v0, v1, v2);
    const sv *e[3][2];
    int i;
    if (area == 0)
        return 0;
    if (area < 0) {
        sv s = v1;
        v1 = v2;
        v2 = s;
    }
    c.x = (long)px * SUB + SUB / 2;
    c.y = (long)py * SUB + SUB / 2;
    e[0][0] = &v0, e[0][1] = &v1;
    e[1][0] = &v1, e[1][1] = &v2;
    e[2][0] = &v2, e[2][1] = &v0;
    for (i = 0; i < 3; i++) {
        long long d = orient(*e[i][0], *e[i][1], c);
        if (d < 0 || (d == 0 && !top_left(*e[i][0], *e[i][1])))
            return 0;
    }
    return 1;
}

static sv P(double x, double y)
{
    sv s;
    s.x = lround(x * SUB);
    s.y = lround(y * SUB);
    return s;
}

static tri T3(sv a, sv b, sv c)
{
    tri t;
    t.v[0] = a;
    t.v[1] = b;
    t.v[2] = c;
    return t;
}

/* Print a map of expected vs rendered coverage, top row first: '#' both, '.' neither,
 * '-' missing (expected, not drawn), '+' extra (drawn, not expected). */
static void print_mask(const char *title, const unsigned char *expect, const unsigned char *got, int w, int h)
{
    int x, y;
    print_message("%s [%s]: '#' covered, '-' missing, '+' extra (top row first)\n", title, tu_numeric_label());
    for (y = h - 1; y >= 0; y--) {
        char line[TU_MAX_W + 1];
        for (x = 0; x < w; x++) {
            int e = expect[y * w + x], g = got[y * w + x];
            line[x] = e && g ? '#' : !e && !g ? '.' : e ? '-' : '+';
        }
        line[w] = 0;
        print_message("  %2d %s\n", y, line);
    }
}

/* ---- fill rule and watertightness ------------------------------------------------------------- */

static unsigned long lcg_state;
static unsigned long lcg(void)
{
    lcg_state = (lcg_state * 1103515245ul + 12345ul) & 0x7ffffffful;
    return lcg_state >> 8;
}

/* Jitter in 1/256 pixel: arbitrary, on a half-pixel (pixel centres and edges), or none. */
static long jitter(long range)
{
    unsigned long k = lcg() % 3;
    long r = (long)(lcg() % (unsigned long)(2 * range + 1)) - range;
    if (k == 0)
        return r;
    if (k == 1)
        return (r / (SUB / 2)) * (SUB / 2);
    return 0;
}

#define MAX_TRIS 512

/* Grid mesh over the whole window: n x n cells, interior vertices jittered by up to `range`
 * (boundary vertices move only along the boundary), cells split along alternating diagonals,
 * every other triangle wound clockwise. offset moves interior grid lines by a constant. */
static int grid_mesh(tri *out, int n, long range, long offset, unsigned long seed)
{
    static sv g[17][17];
    int i, j, k = 0;
    long cell = W * SUB / n;
    lcg_state = seed;
    for (j = 0; j <= n; j++)
        for (i = 0; i <= n; i++) {
            sv p;
            p.x = i * cell;
            p.y = j * cell;
            if (i > 0 && i < n)
                p.x += offset + (range ? jitter(range) : 0);
            if (j > 0 && j < n)
                p.y += offset + (range ? jitter(range) : 0);
            g[j][i] = p;
        }
    for (j = 0; j < n; j++)
        for (i = 0; i < n; i++) {
            sv a = g[j][i], b = g[j][i + 1], c = g[j + 1][i + 1], d = g[j + 1][i];
            tri t1, t2;
            if ((i + j) & 1) {
                t1 = T3(a, b, c);
                t2 = T3(a, c, d);
            } else {
                t1 = T3(a, b, d);
                t2 = T3(b, c, d);
            }
            if (k & 2) { /* clockwise */
                sv s = t1.v[1];
                t1.v[1] = t1.v[2];
                t1.v[2] = s;
            }
            out[k++] = t1;
            out[k++] = t2;
        }
    return k;
}

/* A fan around `centre` to points along the window's border (counter-clockwise from (0,0)). */
static int fan_mesh(tri *out, sv centre, const double *border_t, int nb)
{
    int i, k = 0;
    static sv rim[64];
    /* border parameter t in [0, 4): 0..1 bottom, 1..2 right, 2..3 top, 3..4 left */
    for (i = 0; i < nb; i++) {
        double t = border_t[i], f = t - floor(t);
        int side = (int)floor(t);
        if (side == 0)
            rim[i] = P(f * W, 0);
        else if (side == 1)
            rim[i] = P(W, f * H);
        else if (side == 2)
            rim[i] = P((1 - f) * W, H);
        else
            rim[i] = P(0, (1 - f) * H);
    }
    for (i = 0; i < nb; i++)
        out[k++] = T3(centre, rim[i], rim[(i + 1) % nb]);
    return k;
}

/* Horizontal strips between rows at the given heights, each row with its own x positions. */
static int strip_mesh(tri *out, const double *ys, int rows, unsigned long seed)
{
    static sv pts[16][8];
    int r, i, k = 0, m = 7;
    lcg_state = seed;
    for (r = 0; r < rows; r++) {
        long prev = 0;
        for (i = 0; i < m; i++) {
            long x;
            if (i == 0)
                x = 0;
            else if (i == m - 1)
                x = W * SUB;
            else {
                long lo = prev + SUB, hi = (long)(W * SUB * i / (m - 1)) + SUB;
                x = lo + (long)(lcg() % (unsigned long)(hi - lo + 1));
                if (lcg() & 1)
                    x = (x / (SUB / 2)) * (SUB / 2);
                if (x <= prev)
                    x = prev + SUB / 2;
            }
            pts[r][i].x = x;
            pts[r][i].y = lround(ys[r] * SUB);
            prev = x;
        }
    }
    for (r = 0; r + 1 < rows; r++)
        for (i = 0; i + 1 < m; i++) {
            /* strip order B0 T0 B1 T1 ...: triangles (Bi, Ti, Bi+1) and (Ti, Bi+1, Ti+1) */
            out[k++] = T3(pts[r][i], pts[r + 1][i], pts[r][i + 1]);
            out[k++] = T3(pts[r + 1][i], pts[r][i + 1], pts[r + 1][i + 1]);
        }
    return k;
}

/* The mesh must tile the window: no triangle degenerate, and the areas sum to the window's.
 * (Consistent orientation plus total area, for a mesh built as a topological disc whose boundary is
 * the window's, means no overlap.) */
static void check_tiling(const tri *t, int n, const char *name)
{
    long long sum = 0;
    int i;
    for (i = 0; i < n; i++) {
        long long a = orient(t[i].v[0], t[i].v[1], t[i].v[2]);
        if (a == 0)
            fail_msg("test bug: mesh %s triangle %d is degenerate", name, i);
        sum += a > 0 ? a : -a;
    }
    if (sum != 2LL * W * SUB * H * SUB)
        fail_msg("test bug: mesh %s covers %lld, not the window's %lld", name, sum, 2LL * W * SUB * H * SUB);
}

static void watertight(const char *name, const tri *t, int n)
{
    static unsigned char hits[W * H], expect[W * H], got[W * H];
    int i, x, y, bad = 0, refbad = 0, first_ref = -1;
    memset(hits, 0, sizeof hits);
    for (i = 0; i < n; i++) {
        lux_context *ctx = win(&tu_fb0, W, H);
        int mismatch = 0;
        draw_tri(ctx, &t[i]);
        assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
        for (y = 0; y < H; y++)
            for (x = 0; x < W; x++) {
                int c = covered(&tu_fb0, x, y) != 0, e = ref_inside(&t[i], x, y);
                if (c)
                    hits[y * W + x]++;
                if (c != e)
                    mismatch = 1;
                expect[y * W + x] = (unsigned char)e;
                got[y * W + x] = (unsigned char)c;
            }
        if (mismatch) {
            refbad++;
            if (first_ref < 0) {
                first_ref = i;
                print_message("mesh %s, triangle %d: (%g,%g) (%g,%g) (%g,%g) differs from the top-left rule:\n", name,
                              i, (double)t[i].v[0].x / SUB, (double)t[i].v[0].y / SUB, (double)t[i].v[1].x / SUB,
                              (double)t[i].v[1].y / SUB, (double)t[i].v[2].x / SUB, (double)t[i].v[2].y / SUB);
                print_mask(name, expect, got, W, H);
            }
        }
    }
    for (y = 0; y < H; y++)
        for (x = 0; x < W; x++)
            if (hits[y * W + x] != 1)
                bad++;
    if (bad) {
        print_message("mesh %s [%s]: hit counts per pixel (top row first), '1' is right:\n", name, tu_numeric_label());
        for (y = H - 1; y >= 0; y--) {
            char line[W + 1];
            for (x = 0; x < W; x++)
                line[x] = (char)(hits[y * W + x] < 10 ? '0' + hits[y * W + x] : '*');
            line[W] = 0;
            print_message("  %2d %s\n", y, line);
        }
        fail_msg("mesh %s (%d triangles): %d pixels not hit exactly once [%s]", name, n, bad, tu_numeric_label());
    }
    if (refbad)
        fail_msg("mesh %s: %d of %d triangles cover other pixels than the top-left rule [%s]", name, refbad, n,
                 tu_numeric_label());
}

static void test_watertight_grids(void **state)
{
    static tri t[MAX_TRIS];
    int n;
    (void)state;
    n = grid_mesh(t, 8, 0, 0, 1);
    check_tiling(t, n, "integer grid");
    watertight("integer grid (diagonals through pixel centres)", t, n);
    n = grid_mesh(t, 8, 0, SUB / 2, 1);
    check_tiling(t, n, "half-pixel grid");
    watertight("grid lines through pixel centres", t, n);
    n = grid_mesh(t, 8, SUB, 0, 12345);
    check_tiling(t, n, "jittered grid");
    watertight("jittered grid (sub-pixel, irregular shared edges)", t, n);
    n = grid_mesh(t, 16, SUB / 2, 0, 777);
    check_tiling(t, n, "fine jittered grid");
    watertight("fine jittered grid", t, n);
}

static void test_watertight_fans_strips(void **state)
{
    static const double border1[] = {0, 0.13, 0.5, 0.77, 1, 1.2, 1.5, 1.91, 2, 2.33, 2.5, 2.6, 3, 3.25, 3.5, 3.99};
    static const double border2[] = {0, 0.015625 * 17, 0.5, 1, 1 + 0.015625 * 33, 2, 2.5, 3, 3.5};
    static const double ys1[] = {0, 3.3, 7.5, 12, 16.5, 20.75, 26.1, 32};
    static const double ys2[] = {0, 0.5, 1.5, 9.5, 10, 31.5, 32};
    static tri t[MAX_TRIS];
    int n;
    (void)state;
    n = fan_mesh(t, P(13.3, 17.7), border1, 16);
    check_tiling(t, n, "fan");
    watertight("fan around (13.3,17.7)", t, n);
    n = fan_mesh(t, P(16.5, 16.5), border2, 9);
    check_tiling(t, n, "fan at a pixel centre");
    watertight("fan around the pixel centre (16.5,16.5)", t, n);
    n = strip_mesh(t, ys1, 8, 99);
    check_tiling(t, n, "strips");
    watertight("strips", t, n);
    n = strip_mesh(t, ys2, 7, 4242);
    check_tiling(t, n, "strips on pixel centres");
    watertight("strips with rows through pixel centres", t, n);
}


static lux_context *perspective_window(void);

/* A jittered grid on a tilted plane in perspective, larger than the view on every side (it crosses
 * the near plane off screen): after projection the shared vertices are arbitrary and snapped by
 * lux, edges may be clipped at the screen border, and still every pixel is hit exactly once. */
static void test_watertight_perspective(void **state)
{
    enum { N = 16 };
    static float g[N + 1][N + 1][3];
    static unsigned char hits[W * H];
    int i, j, x, y, bad = 0, n = 0;
    (void)state;
    lcg_state = 2024;
    for (j = 0; j <= N; j++)
        for (i = 0; i <= N; i++) {
            double jx = (i > 0 && i < N) ? ((double)(lcg() % 1001) - 500) / 1500 : 0;
            double jy = (j > 0 && j < N) ? ((double)(lcg() % 1001) - 500) / 1500 : 0;
            g[j][i][0] = (float)(-12 + 24.0 * i / N + jx);
            g[j][i][1] = (float)(-12 + 24.0 * j / N + jy);
            g[j][i][2] = 0;
        }
    memset(hits, 0, sizeof hits);
    for (j = 0; j < N; j++)
        for (i = 0; i < N; i++) {
            int t;
            for (t = 0; t < 2; t++) {
                const float *a = g[j][i], *b = t ? g[j + 1][i + 1] : g[j][i + 1], *c = t ? g[j + 1][i] : g[j + 1][i + 1];
                lux_context *ctx = perspective_window();
                lux_translatef(ctx, 0, 0, -3);
                lux_rotatef(ctx, 20, 1, 0, 0);
                lux_rotatef(ctx, 15, 0, 1, 0);
                lux_begin(ctx, LUX_TRIANGLES);
                lux_vertex3fv(ctx, a);
                if ((i + j + t) & 1) { /* both windings */
                    lux_vertex3fv(ctx, c);
                    lux_vertex3fv(ctx, b);
                } else {
                    lux_vertex3fv(ctx, b);
                    lux_vertex3fv(ctx, c);
                }
                lux_end(ctx);
                lux_finish(ctx);
                for (y = 0; y < H; y++)
                    for (x = 0; x < W; x++)
                        if (covered(&tu_fb0, x, y)) {
                            hits[y * W + x]++;
                            n++;
                        }
            }
        }
    for (y = 0; y < H; y++)
        for (x = 0; x < W; x++)
            bad += hits[y * W + x] != 1;
    if (bad) {
        print_message("perspective mesh [%s]: hit counts per pixel (top row first), '1' is right:\n", tu_numeric_label());
        for (y = H - 1; y >= 0; y--) {
            char line[W + 1];
            for (x = 0; x < W; x++)
                line[x] = (char)(hits[y * W + x] < 10 ? '0' + hits[y * W + x] : '*');
            line[W] = 0;
            print_message("  %2d %s\n", y, line);
        }
        fail_msg("perspective mesh: %d pixels not hit exactly once (%d hits in all) [%s]", bad, n, tu_numeric_label());
    }
}

/* Fans reaching past the guard band (a vertex beyond twice the view's half-width from its centre
 * is clipped) next to triangles that stay inside it (drawn whole): the clipped triangle must keep
 * the edge they share whole. When clipping cut it at a side of the view, the cut point's snap
 * moved that edge off its neighbour's by up to half a sub-pixel unit: of 3000 such fans in a
 * 37 x 29 window, 28 left a pixel centre uncovered and 34 covered one twice. Two of those cases as
 * they were found, then a sweep of fans of 5 to 10 triangles, radius 28 to 44 pixels around a
 * centre in the window: every pixel hit at most once, every centre inside the fan by 1/20 pixel
 * hit. */
static int fan_hits(const float (*pts)[2], int k, float cx, float cy, unsigned char *hits)
{
    int i, x, y, bad = 0;
    memset(hits, 0, W * H);
    for (i = 0; i < k; i++) {
        lux_context *ctx = win(&tu_fb0, W, H);
        lux_begin(ctx, LUX_TRIANGLES);
        lux_vertex2f(ctx, cx, cy);
        lux_vertex2f(ctx, pts[i][0], pts[i][1]);
        lux_vertex2f(ctx, pts[(i + 1) % k][0], pts[(i + 1) % k][1]);
        lux_end(ctx);
        lux_finish(ctx);
        assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
        for (y = 0; y < H; y++)
            for (x = 0; x < W; x++)
                if (covered(&tu_fb0, x, y)) hits[y * W + x]++;
    }
    for (y = 0; y < H; y++)
        for (x = 0; x < W; x++) {
            double px = x + 0.5, py = y + 0.5;
            int inside = 1;
            for (i = 0; i < k && inside; i++) {
                const float *a = pts[i], *b = pts[(i + 1) % k];
                double ex = b[0] - a[0], ey = b[1] - a[1];
                /* the fan winds counter-clockwise: inside is on each edge's left */
                if ((ex * (py - a[1]) - ey * (px - a[0])) / sqrt(ex * ex + ey * ey) < 0.05) inside = 0;
            }
            if (hits[y * W + x] > 1 || (inside && hits[y * W + x] == 0)) bad++;
        }
    return bad;
}

/* Hits of two triangles in a w x h window: at pixel (px, py), and the most of any pixel */
static void pair_hits(int w, int h, const float (*t)[3][2], int px, int py, int *at, int *most)
{
    static unsigned char hits[TU_MAX_W * TU_MAX_H];
    int i, j, x, y;
    memset(hits, 0, sizeof hits);
    for (i = 0; i < 2; i++) {
        lux_context *ctx = win(&tu_fb0, w, h);
        lux_begin(ctx, LUX_TRIANGLES);
        for (j = 0; j < 3; j++) lux_vertex2f(ctx, t[i][j][0], t[i][j][1]);
        lux_end(ctx);
        lux_finish(ctx);
        for (y = 0; y < h; y++)
            for (x = 0; x < w; x++)
                if (covered(&tu_fb0, x, y)) hits[y * w + x]++;
    }
    *at = hits[py * w + px];
    for (*most = 0, i = 0; i < w * h; i++)
        if (hits[i] > *most) *most = hits[i];
}

static void test_watertight_guard_band(void **state)
{
    /* as found, in a 37 x 29 window: the edge A-B shared by a triangle clipped (its third vertex
     * 2.5 half-heights below the centre) and one drawn whole; pixel (21, 3) lies on it, inside
     * both together, and was left uncovered; in the second pair pixel (4, 21) was covered twice */
    static const float crack[2][3][2] = {
        {{20.1938896f, 4.42150021f}, {29.1776505f, -22.0333595f}, {44.3977737f, -12.6797495f}},
        {{20.1938896f, 4.42150021f}, {44.3977737f, -12.6797495f}, {47.1766548f, 4.77796316f}}};
    static const float twice[2][3][2] = {
        {{29.48f, 18.0f}, {9.12049103f, 52.430954f}, {-10.1331444f, 23.5496655f}},
        {{29.48f, 18.0f}, {-10.1331444f, 23.5496655f}, {0.442710876f, -9.51065063f}}};
    static unsigned char hits[W * H];
    float pts[10][2];
    int trial, i, bad, at, most, worst = 0, failed = 0;
    (void)state;
    pair_hits(37, 29, crack, 21, 3, &at, &most);
    if (at != 1 || most > 1)
        fail_msg("the crack as found: pixel (21, 3) hit %d times, some pixel %d times [%s]", at, most, tu_numeric_label());
    pair_hits(37, 29, twice, 4, 21, &at, &most);
    if (at != 1 || most > 1)
        fail_msg("the double hit as found: pixel (4, 21) hit %d times, some pixel %d times [%s]", at, most,
                 tu_numeric_label());
    lcg_state = 4242;
    for (trial = 0; trial < 1200; trial++) {
        int k = 5 + trial % 6;
        float cx = 2 + (float)(lcg() % 10000) / 10000 * (W - 4), cy = 2 + (float)(lcg() % 10000) / 10000 * (H - 4);
        float r0 = 28 + (float)(trial % 17), a0 = (float)(lcg() % 10000) / 10000 * 6.2831853f;
        for (i = 0; i < k; i++) {
            float a = a0 + 6.2831853f * (float)i / (float)k, r = r0 * (0.8f + 0.4f * (float)(lcg() % 10000) / 10000);
            pts[i][0] = cx + r * cosf(a);
            pts[i][1] = cy + r * sinf(a);
        }
        bad = fan_hits((const float (*)[2])pts, k, cx, cy, hits);
        if (bad) {
            failed++;
            if (bad > worst) worst = bad;
        }
    }
    if (failed)
        fail_msg("%d of 1200 fans across the guard band hit pixels other than once (up to %d pixels) [%s]", failed,
                 worst, tu_numeric_label());
}

/* ---- golden masks ----------------------------------------------------------------------------- */

static int golden(const char *name, tri t)
{
    static unsigned char expect[16 * 16], got[16 * 16];
    lux_context *ctx = win(&tu_fb0, 16, 16);
    int x, y, bad = 0;
    draw_tri(ctx, &t);
    for (y = 0; y < 16; y++)
        for (x = 0; x < 16; x++) {
            expect[y * 16 + x] = (unsigned char)ref_inside(&t, x, y);
            got[y * 16 + x] = (unsigned char)(covered(&tu_fb0, x, y) != 0);
            bad += expect[y * 16 + x] != got[y * 16 + x];
        }
    if (bad) {
        print_mask(name, expect, got, 16, 16);
        print_message("  %s: %d pixels differ\n", name, bad);
    }
    return bad;
}

static void test_golden_masks(void **state)
{
    int bad = 0;
    (void)state;
    /* right triangle with its legs through pixel centres: the left leg is in, the bottom leg
     * (a bottom edge) and the hypotenuse (a right edge) are out */
    bad += golden("legs on centres (left in, bottom out)", T3(P(2.5, 2.5), P(10.5, 2.5), P(2.5, 10.5)));
    /* the mirror image: top edge in, right edge out */
    bad += golden("top edge in, right edge out", T3(P(10.5, 10.5), P(2.5, 10.5), P(10.5, 2.5)));
    /* the same, clockwise */
    bad += golden("clockwise: top in, right out", T3(P(10.5, 10.5), P(10.5, 2.5), P(2.5, 10.5)));
    /* vertices at pixel corners */
    bad += golden("integer vertices", T3(P(1, 1), P(14, 3), P(5, 15)));
    /* arbitrary sub-pixel vertices */
    bad += golden("sub-pixel vertices", T3(P(0.6015625, 1.30078125), P(15.1, 6.75), P(3.25, 14.9)));
    /* a sliver narrower than a pixel */
    bad += golden("sliver", T3(P(0.25, 0.5), P(15.5, 7.9), P(15.5, 8.4)));
    /* a tiny triangle around one centre, and one between centres */
    bad += golden("tiny around a centre", T3(P(7.3, 7.3), P(7.8, 7.4), P(7.5, 7.8)));
    bad += golden("tiny between centres", T3(P(7.6, 7.6), P(8.4, 7.6), P(8.0, 7.9)));
    /* a vertex exactly on a centre, edges of every slope through centres */
    bad += golden("vertex on a centre", T3(P(8.5, 8.5), P(0.5, 4.5), P(12.5, 0.5)));
    /* flat bottom and flat top, long and thin */
    bad += golden("flat top on centres", T3(P(1.5, 12.5), P(14.5, 12.5), P(8.0, 3.2)));
    bad += golden("flat bottom on centres", T3(P(1.5, 3.5), P(8.0, 12.8), P(14.5, 3.5)));
    if (bad)
        fail_msg("golden masks: %d pixels differ from the top-left rule [%s]", bad, tu_numeric_label());
}

/* A test of the test: the comparison must notice a one-pixel difference. */
static void test_golden_detects_difference(void **state)
{
    tri t = T3(P(2.5, 2.5), P(10.5, 2.5), P(2.5, 10.5));
    int x, y, n = 0;
    (void)state;
    /* Moving the triangle right by 1/256 pixel takes the centres on its left edge out. */
    for (y = 0; y < 16; y++)
        for (x = 0; x < 16; x++) {
            tri u = t;
            int k;
            for (k = 0; k < 3; k++)
                u.v[k].x += 1;
            n += ref_inside(&t, x, y) != ref_inside(&u, x, y);
        }
    assert_true(n > 0);
    /* the rule: centre (2.5, y.5) is on the left edge, in; (x.5, 2.5) on the bottom edge, out */
    assert_true(ref_inside(&t, 2, 5));
    assert_false(ref_inside(&t, 5, 2));
    assert_false(ref_inside(&t, 6, 6)); /* (6.5, 6.5) on the hypotenuse x + y = 13, a right edge */
    assert_true(ref_inside(&t, 5, 6));
}

/* ---- degenerate triangles ----------------------------------------------------------------------- */

static void test_degenerate(void **state)
{
    static const double d[][6] = {
        {1, 1, 1, 1, 1, 1},                /* one point */
        {1.5, 1.5, 1.5, 1.5, 20.5, 20.5},  /* two equal vertices, on pixel centres */
        {0.5, 0.5, 10.5, 10.5, 30.5, 30.5}, /* collinear through centres */
        {0.5, 3.5, 31.5, 3.5, 16.5, 3.5},  /* horizontal line on centres */
        {7.5, 0, 7.5, 31, 7.5, 12},        /* vertical line on centres */
        {3.25, 1.125, 19.25, 9.125, 11.25, 5.125}, /* collinear sub-pixel */
    };
    size_t i;
    int x, y;
    (void)state;
    for (i = 0; i < sizeof d / sizeof d[0]; i++) {
        lux_context *ctx = win(&tu_fb0, W, H);
        tri t = T3(P(d[i][0], d[i][1]), P(d[i][2], d[i][3]), P(d[i][4], d[i][5]));
        int n = 0;
        assert_int_equal(orient(t.v[0], t.v[1], t.v[2]), 0);
        draw_tri(ctx, &t);
        /* also as part of a strip (as strips stitch with repeated vertices) */
        lux_begin(ctx, LUX_TRIANGLE_STRIP);
        vtx(ctx, t.v[0]);
        vtx(ctx, t.v[1]);
        vtx(ctx, t.v[2]);
        vtx(ctx, t.v[2]);
        lux_end(ctx);
        lux_finish(ctx);
        for (y = 0; y < H; y++)
            for (x = 0; x < W; x++)
                n += covered(&tu_fb0, x, y) != 0;
        if (n)
            fail_msg("degenerate triangle %zu drew %d pixels [%s]", i, n, tu_numeric_label());
    }
}

/* ---- clipping ----------------------------------------------------------------------------------- */

static lux_context *perspective_window(void)
{
    lux_context *ctx = win(&tu_fb0, W, H);
    tu_frustum(ctx, -1, 1, -1, 1, 1, 10);
    return ctx;
}

static void expect_rows(const char *what, int lo, int hi)
{
    int x, y, bad = 0;
    static unsigned char e[W * H], g[W * H];
    for (y = 0; y < H; y++)
        for (x = 0; x < W; x++) {
            e[y * W + x] = (unsigned char)(y >= lo && y <= hi);
            g[y * W + x] = (unsigned char)(covered(&tu_fb0, x, y) != 0);
            bad += e[y * W + x] != g[y * W + x];
        }
    if (bad) {
        print_mask(what, e, g, W, H);
        fail_msg("%s: %d pixels wrong [%s]", what, bad, tu_numeric_label());
    }
}

static void test_near_plane_clipping(void **state)
{
    lux_context *ctx = perspective_window();
    (void)state;
    /* A floor y = -1 from z = -5 to z = +5 (behind the eye). In front of the near plane z = -1 it
     * projects to y_ndc = -1/(-z) in [-1, -0.2] at full width: window rows with centres below
     * 12.8, i.e. rows 0..12. The part behind the eye must not wrap to the top of the screen. */
    lux_begin(ctx, LUX_TRIANGLES);
    lux_vertex3f(ctx, -20, -1, -5);
    lux_vertex3f(ctx, 20, -1, -5);
    lux_vertex3f(ctx, 0, -1, 5);
    lux_end(ctx);
    lux_finish(ctx);
    expect_rows("floor crossing the near plane", 0, 12);
    /* Wound the other way, with the vertex behind the eye first. */
    ctx = perspective_window();
    lux_begin(ctx, LUX_TRIANGLES);
    lux_vertex3f(ctx, 0, -1, 5);
    lux_vertex3f(ctx, -20, -1, -5);
    lux_vertex3f(ctx, 20, -1, -5);
    lux_end(ctx);
    lux_finish(ctx);
    expect_rows("floor crossing the near plane (other order)", 0, 12);
    /* Two vertices behind the eye. */
    ctx = perspective_window();
    lux_begin(ctx, LUX_TRIANGLES);
    lux_vertex3f(ctx, -40, -1, 5);
    lux_vertex3f(ctx, 0, -1, -5);
    lux_vertex3f(ctx, 40, -1, 5);
    lux_end(ctx);
    lux_finish(ctx);
    /* half-width at depth z: 40 (5 + z)/10 over -z; at z = -4.57 (row 12): 0.37/4.57... only a
     * narrow wedge: check just that nothing lies above row 12 */
    {
        int x, y, n = 0, top = 0;
        for (y = 0; y < H; y++)
            for (x = 0; x < W; x++)
                if (covered(&tu_fb0, x, y)) {
                    n++;
                    if (y > 12)
                        top++;
                }
        if (n == 0 || top)
            fail_msg("two vertices behind the eye: %d pixels drawn, %d above row 12 [%s]", n, top, tu_numeric_label());
    }
    /* Entirely behind the eye: nothing. */
    ctx = perspective_window();
    lux_begin(ctx, LUX_TRIANGLES);
    lux_vertex3f(ctx, -20, -1, 2);
    lux_vertex3f(ctx, 20, -1, 2);
    lux_vertex3f(ctx, 0, 5, 8);
    lux_end(ctx);
    lux_finish(ctx);
    expect_rows("triangle behind the eye", 1, 0);
    /* A floor from z = -2 to z = -20 with the far plane at 10: rows 8..13 (centres between
     * y_ndc -1/2 at z = -2 and -1/10 at the far plane: windows rows 8 (8.5) to 13 (13.5)). */
    ctx = perspective_window();
    lux_begin(ctx, LUX_QUADS);
    lux_vertex3f(ctx, -30, -1, -2);
    lux_vertex3f(ctx, 30, -1, -2);
    lux_vertex3f(ctx, 30, -1, -20);
    lux_vertex3f(ctx, -30, -1, -20);
    lux_end(ctx);
    lux_finish(ctx);
    expect_rows("floor crossing the far plane", 8, 13);
}

static void test_huge_triangles(void **state)
{
    lux_context *ctx = win(&tu_fb0, W, H);
    int x, y, bad = 0;
    (void)state;
    /* A triangle far larger than the screen covers all of it once. */
    lux_begin(ctx, LUX_TRIANGLES);
    lux_vertex3f(ctx, -3000, -3000, 0);
    lux_vertex3f(ctx, 3000, -3000, 0);
    lux_vertex3f(ctx, 0, 3000, 0);
    lux_end(ctx);
    lux_finish(ctx);
    expect_rows("huge triangle", 0, H - 1);
    /* A huge one whose hypotenuse x + y = 32.3 crosses the screen: covered iff x + y <= 31. */
    ctx = win(&tu_fb0, W, H);
    lux_begin(ctx, LUX_TRIANGLES);
    lux_vertex3f(ctx, -3000, -3000, 0);
    lux_vertex3f(ctx, 3032.3f, -3000, 0);
    lux_vertex3f(ctx, -3000, 3032.3f, 0);
    lux_end(ctx);
    lux_finish(ctx);
    for (y = 0; y < H; y++)
        for (x = 0; x < W; x++)
            bad += (covered(&tu_fb0, x, y) != 0) != (x + y <= 31);
    if (bad)
        fail_msg("huge triangle with an edge across the screen: %d pixels wrong [%s]", bad, tu_numeric_label());
}

/* ---- depth ---------------------------------------------------------------------------------------- */

static void quad(lux_context *ctx, double x0, double y0, double x1, double y1, double z, double r, double g,
                 double b)
{
    lux_color4f(ctx, (float)r, (float)g, (float)b, 1);
    lux_begin(ctx, LUX_QUADS);
    lux_vertex3f(ctx, (float)x0, (float)y0, (float)z);
    lux_vertex3f(ctx, (float)x1, (float)y0, (float)z);
    lux_vertex3f(ctx, (float)x1, (float)y1, (float)z);
    lux_vertex3f(ctx, (float)x0, (float)y1, (float)z);
    lux_end(ctx);
}

static void expect_px(const char *what, int x, int y, int r, int g, int b)
{
    const unsigned char *p = tu_px(&tu_fb0, x, y);
    if (p[0] != r || p[1] != g || p[2] != b)
        fail_msg("%s: pixel (%d,%d) = (%d,%d,%d), expected (%d,%d,%d) [%s]", what, x, y, p[0], p[1], p[2], r, g, b,
                 tu_numeric_label());
}

static void test_depth_ordering(void **state)
{
    int order;
    (void)state;
    /* ortho(.., -1, 1): z_obj +0.5 is nearer (window depth 0.25) than -0.5 (0.75) */
    for (order = 0; order < 2; order++) {
        lux_context *ctx = win(&tu_fb0, W, H);
        lux_enable(ctx, LUX_DEPTH_TEST);
        if (order == 0) {
            quad(ctx, 2, 2, 20, 20, -0.5, 1, 0, 0); /* red, far */
            quad(ctx, 10, 10, 30, 30, 0.5, 0, 1, 0); /* green, near */
        } else {
            quad(ctx, 10, 10, 30, 30, 0.5, 0, 1, 0);
            quad(ctx, 2, 2, 20, 20, -0.5, 1, 0, 0);
        }
        lux_finish(ctx);
        expect_px(order ? "LESS, near drawn first: overlap" : "LESS, far drawn first: overlap", 15, 15, 0, 255, 0);
        expect_px("red alone", 5, 5, 255, 0, 0);
        expect_px("green alone", 25, 25, 0, 255, 0);
        expect_px("background", 25, 5, 0, 0, 0);
    }
    {
        /* equal depth: LESS keeps the first, LEQUAL takes the second */
        lux_context *ctx = win(&tu_fb0, W, H);
        lux_enable(ctx, LUX_DEPTH_TEST);
        quad(ctx, 2, 2, 20, 20, 0.25, 1, 0, 0);
        quad(ctx, 2, 2, 20, 20, 0.25, 0, 0, 1);
        lux_finish(ctx);
        expect_px("LESS at equal depth keeps the first", 10, 10, 255, 0, 0);
        lux_depth_func(ctx, LUX_LEQUAL);
        quad(ctx, 2, 2, 20, 20, 0.25, 0, 0, 1);
        lux_finish(ctx);
        expect_px("LEQUAL at equal depth takes the second", 10, 10, 0, 0, 255);
        lux_depth_func(ctx, LUX_GREATER);
        quad(ctx, 2, 2, 20, 20, -0.5, 0, 1, 0); /* farther: passes GREATER */
        lux_finish(ctx);
        expect_px("GREATER passes a farther fragment", 10, 10, 0, 255, 0);
        lux_depth_func(ctx, LUX_NEVER);
        quad(ctx, 2, 2, 20, 20, 0.9, 1, 1, 1);
        lux_finish(ctx);
        expect_px("NEVER", 10, 10, 0, 255, 0);
        lux_depth_func(ctx, LUX_ALWAYS);
        quad(ctx, 2, 2, 20, 20, -0.9, 1, 1, 0);
        lux_finish(ctx);
        expect_px("ALWAYS", 10, 10, 255, 255, 0);
    }
    {
        /* depth mask off: the near quad is drawn but leaves the depth buffer alone */
        lux_context *ctx = win(&tu_fb0, W, H);
        lux_enable(ctx, LUX_DEPTH_TEST);
        lux_depth_mask(ctx, 0);
        quad(ctx, 2, 2, 20, 20, 0.5, 1, 0, 0);
        quad(ctx, 2, 2, 20, 20, -0.5, 0, 1, 0);
        lux_finish(ctx);
        expect_px("depth mask off: the far quad overwrites", 10, 10, 0, 255, 0);
        /* ... and a clear of the depth buffer changes nothing (GL: the write mask applies to
         * glClear): the depth of 0.25 stays, so a quad at 0.5 fails LESS; with the mask on the
         * clear to 1 lets it through */
        ctx = win(&tu_fb0, W, H);
        lux_enable(ctx, LUX_DEPTH_TEST);
        lux_clear_depth(ctx, 0.25f);
        lux_clear(ctx, LUX_DEPTH_BUFFER_BIT);
        lux_depth_mask(ctx, 0);
        lux_clear_depth(ctx, 1.0f);
        lux_clear(ctx, LUX_COLOR_BUFFER_BIT | LUX_DEPTH_BUFFER_BIT);
        quad(ctx, 2, 2, 20, 20, 0.0, 1, 0, 0); /* window depth 0.5 */
        lux_finish(ctx);
        expect_px("depth mask off: a depth clear leaves the depth", 10, 10, 0, 0, 0);
        lux_depth_mask(ctx, 1);
        lux_clear(ctx, LUX_DEPTH_BUFFER_BIT);
        quad(ctx, 2, 2, 20, 20, 0.0, 1, 0, 0);
        lux_finish(ctx);
        expect_px("depth mask on: the depth clear lets the quad through", 10, 10, 255, 0, 0);
        /* depth test off: painter's order */
        ctx = win(&tu_fb0, W, H);
        quad(ctx, 2, 2, 20, 20, 0.5, 1, 0, 0);
        quad(ctx, 2, 2, 20, 20, -0.5, 0, 1, 0);
        lux_finish(ctx);
        expect_px("depth test off: painter's order", 10, 10, 0, 255, 0);
    }
    {
        /* interpenetrating quads: depth interpolated per pixel. Red slopes from z -1 (far) at
         * x = 0 to +1 (near) at x = 32, green is flat at z = 0: green where x + 0.5 < 16. */
        lux_context *ctx = win(&tu_fb0, W, H);
        int x;
        lux_enable(ctx, LUX_DEPTH_TEST);
        quad(ctx, 0, 0, 32, 32, 0, 0, 1, 0);
        lux_color4f(ctx, 1, 0, 0, 1);
        lux_begin(ctx, LUX_QUADS);
        lux_vertex3f(ctx, 0, 0, -0.999f);
        lux_vertex3f(ctx, 32, 0, 0.999f);
        lux_vertex3f(ctx, 32, 32, 0.999f);
        lux_vertex3f(ctx, 0, 32, -0.999f);
        lux_end(ctx);
        lux_finish(ctx);
        for (x = 0; x < W; x++) {
            char what[64];
            snprintf(what, sizeof what, "interpenetrating quads, column %d", x);
            if (x < 16)
                expect_px(what, x, 7, 0, 255, 0);
            else
                expect_px(what, x, 7, 255, 0, 0);
        }
    }
}

/* ---- culling ---------------------------------------------------------------------------------------- */

static int draw_wound(lux_context *ctx, int ccw)
{
    int x, y, n = 0;
    clear_all(ctx);
    lux_begin(ctx, LUX_TRIANGLES);
    lux_vertex2f(ctx, 4, 4);
    if (ccw) {
        lux_vertex2f(ctx, 28, 4);
        lux_vertex2f(ctx, 16, 28);
    } else {
        lux_vertex2f(ctx, 16, 28);
        lux_vertex2f(ctx, 28, 4);
    }
    lux_end(ctx);
    lux_finish(ctx);
    for (y = 0; y < H; y++)
        for (x = 0; x < W; x++)
            n += covered(&tu_fb0, x, y) != 0;
    return n;
}

static void test_culling(void **state)
{
    static const struct {
        int cull;
        lux_enum mode, front;
        int ccw_drawn, cw_drawn;
    } cases[] = {
        {0, LUX_BACK, LUX_CCW, 1, 1},
        {1, LUX_BACK, LUX_CCW, 1, 0},
        {1, LUX_FRONT, LUX_CCW, 0, 1},
        {1, LUX_FRONT_AND_BACK, LUX_CCW, 0, 0},
        {1, LUX_BACK, LUX_CW, 0, 1},
        {1, LUX_FRONT, LUX_CW, 1, 0},
        {0, LUX_FRONT_AND_BACK, LUX_CW, 1, 1},
    };
    size_t i;
    (void)state;
    for (i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        lux_context *ctx = win(&tu_fb0, W, H);
        int a, b;
        if (cases[i].cull)
            lux_enable(ctx, LUX_CULL_FACE);
        lux_cull_face(ctx, cases[i].mode);
        lux_front_face(ctx, cases[i].front);
        assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
        a = draw_wound(ctx, 1);
        b = draw_wound(ctx, 0);
        if ((a > 0) != cases[i].ccw_drawn || (b > 0) != cases[i].cw_drawn)
            fail_msg("culling %s, cull_face 0x%x, front_face %s: CCW drew %d pixels, CW %d; expected CCW %s, CW %s [%s]",
                     cases[i].cull ? "on" : "off", cases[i].mode, cases[i].front == LUX_CCW ? "CCW" : "CW", a, b,
                     cases[i].ccw_drawn ? "drawn" : "culled", cases[i].cw_drawn ? "drawn" : "culled",
                     tu_numeric_label());
    }
    {
        /* winding is judged in window space: a mirroring modelview (scale x by -1) turns a CCW
         * object triangle into a CW window triangle */
        lux_context *ctx = win(&tu_fb0, W, H);
        lux_enable(ctx, LUX_CULL_FACE);
        lux_translatef(ctx, 32, 0, 0);
        lux_scalef(ctx, -1, 1, 1);
        if (draw_wound(ctx, 1) != 0)
            fail_msg("a mirrored CCW triangle is back-facing and culled [%s]", tu_numeric_label());
        if (draw_wound(ctx, 0) == 0)
            fail_msg("a mirrored CW triangle is front-facing and drawn [%s]", tu_numeric_label());
    }
}

/* ---- primitive types, provoking vertex ------------------------------------------------------------ */

typedef struct pv {
    float x, y;
} pv;

static void vcolor(lux_context *ctx, int k)
{
    lux_color4ub(ctx, (uint8_t)(40 + (k * 71) % 200), (uint8_t)(20 + (k * 113) % 230), (uint8_t)(10 + (k * 37) % 240),
                 255);
}

static void draw_prim(lux_context *ctx, lux_enum mode, const pv *v, int n)
{
    int k;
    lux_begin(ctx, mode);
    for (k = 0; k < n; k++) {
        vcolor(ctx, k);
        lux_vertex2f(ctx, v[k].x, v[k].y);
    }
    lux_end(ctx);
    lux_finish(ctx);
}

/* The GL decomposition into triangles (indices) and each triangle's provoking vertex. */
static int decompose(lux_enum mode, int n, int idx[][3], int *prov)
{
    int i, t = 0;
    switch (mode) {
    case LUX_TRIANGLES:
        for (i = 0; i + 2 < n; i += 3) {
            idx[t][0] = i, idx[t][1] = i + 1, idx[t][2] = i + 2, prov[t++] = i + 2;
        }
        break;
    case LUX_TRIANGLE_STRIP:
        for (i = 0; i + 2 < n; i++) {
            if (i & 1)
                idx[t][0] = i + 1, idx[t][1] = i, idx[t][2] = i + 2;
            else
                idx[t][0] = i, idx[t][1] = i + 1, idx[t][2] = i + 2;
            prov[t++] = i + 2;
        }
        break;
    case LUX_TRIANGLE_FAN:
        for (i = 1; i + 1 < n; i++) {
            idx[t][0] = 0, idx[t][1] = i, idx[t][2] = i + 1, prov[t++] = i + 1;
        }
        break;
    case LUX_QUADS:
        for (i = 0; i + 3 < n; i += 4) {
            idx[t][0] = i, idx[t][1] = i + 1, idx[t][2] = i + 2, prov[t++] = i + 3;
            idx[t][0] = i, idx[t][1] = i + 2, idx[t][2] = i + 3, prov[t++] = i + 3;
        }
        break;
    case LUX_QUAD_STRIP:
        for (i = 0; 2 * i + 3 < n; i++) {
            idx[t][0] = 2 * i, idx[t][1] = 2 * i + 1, idx[t][2] = 2 * i + 3, prov[t++] = 2 * i + 3;
            idx[t][0] = 2 * i, idx[t][1] = 2 * i + 3, idx[t][2] = 2 * i + 2, prov[t++] = 2 * i + 3;
        }
        break;
    case LUX_POLYGON:
        for (i = 1; i + 1 < n; i++) {
            idx[t][0] = 0, idx[t][1] = i, idx[t][2] = i + 1, prov[t++] = 0;
        }
        break;
    default:
        break;
    }
    return t;
}

static void draw_equivalent(lux_context *ctx, const pv *v, int idx[][3], const int *prov, int nt, int flat)
{
    int t, k;
    lux_begin(ctx, LUX_TRIANGLES);
    for (t = 0; t < nt; t++)
        for (k = 0; k < 3; k++) {
            vcolor(ctx, flat ? prov[t] : idx[t][k]);
            lux_vertex2f(ctx, v[idx[t][k]].x, v[idx[t][k]].y);
        }
    lux_end(ctx);
    lux_finish(ctx);
}

static void test_primitive_types(void **state)
{
    static const pv tris[] = {{1, 1}, {15, 2.5f}, {7.25f, 14}, {17, 3}, {31, 9}, {20.5f, 30}};
    static const pv strip[] = {{1, 2}, {3.5f, 29}, {9, 1.5f}, {12, 30.25f}, {18.75f, 3}, {22, 27}, {30, 1}, {31, 31}};
    static const pv fan[] = {{15.3f, 16.1f}, {2, 2}, {16, 0.5f}, {30, 3}, {31, 20}, {17, 31}, {1, 25}};
    static const pv quads[] = {{1, 1}, {14, 2}, {15, 15}, {2.5f, 13}, {17, 18}, {30, 17}, {31, 31}, {18, 29.5f}};
    static const pv qstrip[] = {{1, 1}, {2, 30}, {11, 2.5f}, {10, 31}, {20, 0.5f}, {21.25f, 29}, {31, 3}, {30, 30}};
    static const pv poly[] = {{16, 1}, {29, 7}, {31, 20}, {20, 31}, {5, 27}, {1, 10}};
    static const struct {
        lux_enum mode;
        const char *name;
        const pv *v;
        int n;
    } prims[] = {
        {LUX_TRIANGLES, "triangles", tris, 6},
        {LUX_TRIANGLE_STRIP, "triangle strip", strip, 8},
        {LUX_TRIANGLE_FAN, "triangle fan", fan, 7},
        {LUX_QUADS, "quads", quads, 8},
        {LUX_QUAD_STRIP, "quad strip", qstrip, 8},
        {LUX_POLYGON, "polygon", poly, 6},
    };
    static unsigned char a[W * H * 4];
    int idx[16][3], prov[16];
    size_t p;
    (void)state;
    for (p = 0; p < sizeof prims / sizeof prims[0]; p++) {
        int flat, nt = decompose(prims[p].mode, prims[p].n, idx, prov);
        for (flat = 0; flat < 2; flat++) {
            lux_context *ctx = win(&tu_fb0, W, H);
            int i, cov = 0, worst = 0, at = -1;
            if (flat)
                lux_shade_model(ctx, LUX_FLAT);
            draw_prim(ctx, prims[p].mode, prims[p].v, prims[p].n);
            assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
            memcpy(a, tu_fb0.color.bytes, sizeof a);
            ctx = win(&tu_fb0, W, H);
            draw_equivalent(ctx, prims[p].v, idx, prov, nt, flat);
            for (i = 0; i < W * H; i++) {
                const unsigned char *x = a + 4 * i, *y = tu_fb0.color.bytes + 4 * i;
                int k, cx = x[0] | x[1] | x[2], cy = y[0] | y[1] | y[2];
                if ((cx != 0) != (cy != 0))
                    cov++;
                for (k = 0; k < 4; k++) {
                    int d = abs(x[k] - y[k]);
                    if (d > worst)
                        worst = d, at = i;
                }
            }
            if (cov)
                fail_msg("%s (%s): coverage differs from the equivalent triangles on %d pixels [%s]", prims[p].name,
                         flat ? "flat" : "smooth", cov, tu_numeric_label());
            /* flat: the provoking vertex colour exactly; smooth: the same interpolation, within 1 */
            if (worst > (flat ? 0 : 1))
                fail_msg("%s (%s): pixel (%d,%d) is (%d,%d,%d), the equivalent triangles give (%d,%d,%d)%s [%s]",
                         prims[p].name, flat ? "flat" : "smooth", at % W, H - 1 - at / W, a[4 * at], a[4 * at + 1],
                         a[4 * at + 2], tu_fb0.color.bytes[4 * at], tu_fb0.color.bytes[4 * at + 1],
                         tu_fb0.color.bytes[4 * at + 2], flat ? " (provoking vertex?)" : "", tu_numeric_label());
        }
    }
}

/* ---- interpolation ------------------------------------------------------------------------------------ */

/* Smooth triangles whose vertex colours sit at 0 and 255 levels (the affine span loops take them
 * unclamped: raster.h's LUX__R_IN_RANGE says why an overshoot of the planes under half a level
 * rounds as the clamp would): small ones, slivers under half a pixel thick (their gradients from
 * large basis values), and ones with their corners on pixel centres (so that edges between two
 * corners at 0 pass through centres, where the exact value is 0 and the planes' rounding may take
 * it below). Every pixel the triangle covers (alpha 255 on a clear alpha of 0) must hold the colour
 * interpolated in double precision at its centre within one level (corners on the 1/256-pixel
 * grid, so lux snaps nothing). A value just below 0 that wrapped without the rounding's 2^15
 * would show as 255. */
static double extreme_channel(uint64_t *rng)
{
    uint64_t c = splitmix64(rng) % 4;
    return c < 2 ? 0.0 : c == 2 ? 1.0 : (double)(splitmix64(rng) % 256) / 255;
}

static void test_affine_extremes(void **state)
{
    uint64_t rng = 0xe87;
    int checked[3] = {0, 0, 0}, worst = 0;
    static const char *const kinds[3] = {"small", "thin", "on centres"};
    (void)state;
    for (int n = 0; n < 900; n++) {
        lux_context *ctx = win(&tu_fb0, W, H); /* clear colour 0, alpha 0 */
        double x[3], y[3], c[3][3];
        const int kind = n % 3;
        for (int i = 0; i < 3; i++) {
            x[i] = (double)(splitmix64(&rng) % (W * SUB)) / SUB;
            y[i] = (double)(splitmix64(&rng) % (H * SUB)) / SUB;
            if (kind == 2) { x[i] = floor(x[i] / 4) + 0.5; y[i] = floor(y[i] / 4) + 0.5; } /* within 8 px */
        }
        if (kind == 1) { /* the third corner within 0.4 pixel of the first edge's line */
            double t = (double)(splitmix64(&rng) % 1001) / 1000, len = hypot(x[1] - x[0], y[1] - y[0]) + 1e-9;
            double off = ((double)(splitmix64(&rng) % 801) / 1000 - 0.4);
            x[2] = floor((x[0] + t * (x[1] - x[0]) - off * (y[1] - y[0]) / len) * SUB + 0.5) / SUB;
            y[2] = floor((y[0] + t * (y[1] - y[0]) + off * (x[1] - x[0]) / len) * SUB + 0.5) / SUB;
        }
        lux_begin(ctx, LUX_TRIANGLES);
        for (int i = 0; i < 3; i++) {
            for (int k = 0; k < 3; k++) c[i][k] = extreme_channel(&rng);
            lux_color4f(ctx, (float)c[i][0], (float)c[i][1], (float)c[i][2], 1);
            lux_vertex2f(ctx, (float)x[i], (float)y[i]);
        }
        lux_end(ctx);
        lux_finish(ctx);
        assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
        double area = (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]);
        for (int py = 0; py < H; py++)
            for (int px = 0; px < W; px++) {
                const unsigned char *p = tu_px(&tu_fb0, px, py);
                if (p[3] == 0) continue; /* not covered */
                if (p[3] != 255 || area == 0)
                    fail_msg("triangle %d (%s) pixel (%d,%d): alpha %d [%s]", n, kinds[kind], px, py, p[3], tu_numeric_label());
                double cx = px + 0.5, cy = py + 0.5, l[3];
                for (int i = 0; i < 3; i++) { /* the weight of vertex i */
                    int j = (i + 1) % 3, k = (i + 2) % 3;
                    l[i] = ((x[k] - x[j]) * (cy - y[j]) - (cx - x[j]) * (y[k] - y[j])) / area;
                }
                for (int k = 0; k < 3; k++) {
                    double e = 255 * (l[0] * c[0][k] + l[1] * c[1][k] + l[2] * c[2][k]);
                    int d = abs((int)p[k] - (int)floor(e + 0.5));
                    if (d > worst) worst = d;
                    if (d > 1)
                        fail_msg("triangle %d (%s) pixel (%d,%d) channel %d: %d, expected %.3f levels [%s]", n,
                                 kinds[kind], px, py, k, p[k], e, tu_numeric_label());
                }
                checked[kind]++;
            }
    }
    if (checked[0] < 2000 || checked[1] < 50 || checked[2] < 1000)
        fail_msg("only %d, %d and %d pixels checked [%s]", checked[0], checked[1], checked[2], tu_numeric_label());
    print_message("affine extremes [%s]: %d, %d and %d pixels, worst %d level\n", tu_numeric_label(), checked[0],
                  checked[1], checked[2], worst);
}

static void test_smooth_interpolation(void **state)
{
    lux_context *ctx = win(&tu_fb0, W, H);
    int x, y, worst = 0, wx = 0, wy = 0, n = 0;
    (void)state;
    /* red at (0,0), green at (32,0), blue at (0,32): at the centre (x+.5, y+.5) the barycentric
     * weights are 1 - u - v, u = (x+.5)/32, v = (y+.5)/32 */
    lux_begin(ctx, LUX_TRIANGLES);
    lux_color4f(ctx, 1, 0, 0, 1);
    lux_vertex2f(ctx, 0, 0);
    lux_color4f(ctx, 0, 1, 0, 1);
    lux_vertex2f(ctx, 32, 0);
    lux_color4f(ctx, 0, 0, 1, 1);
    lux_vertex2f(ctx, 0, 32);
    lux_end(ctx);
    lux_finish(ctx);
    for (y = 0; y < H; y++)
        for (x = 0; x < W; x++) {
            double u = (x + 0.5) / 32, v = (y + 0.5) / 32, e[3];
            const unsigned char *p = tu_px(&tu_fb0, x, y);
            int k;
            if (1 - u - v <= 0)
                continue;
            e[0] = 1 - u - v;
            e[1] = u;
            e[2] = v;
            n++;
            for (k = 0; k < 3; k++) {
                int d = abs(p[k] - (int)floor(e[k] * 255 + 0.5));
                if (d > worst)
                    worst = d, wx = x, wy = y;
            }
            if (p[3] != 255)
                fail_msg("alpha at (%d,%d) = %d, expected 255", x, y, p[3]);
        }
    assert_true(n > 400);
    if (worst > 1) {
        const unsigned char *p = tu_px(&tu_fb0, wx, wy);
        double u = (wx + 0.5) / 32, v = (wy + 0.5) / 32;
        fail_msg("smooth shading: pixel (%d,%d) = (%d,%d,%d), expected (%.2f,%.2f,%.2f) within 1 [%s]", wx, wy, p[0],
                 p[1], p[2], (1 - u - v) * 255, u * 255, v * 255, tu_numeric_label());
    }
}

/* An RGB triangle (red, green, blue vertices) at eye positions V under perspective_window(), drawn
 * and finished; its window positions and clip w (frustum(-1,1,-1,1,1,10): w_clip = -z_eye, x_clip
 * = x_eye) into sx, sy, w. */
static void draw_rgb_eye_triangle(lux_context *ctx, const double V[3][3], double sx[3], double sy[3], double w[3])
{
    for (int k = 0; k < 3; k++) {
        w[k] = -V[k][2];
        sx[k] = (V[k][0] / w[k] + 1) * W / 2.0;
        sy[k] = (V[k][1] / w[k] + 1) * H / 2.0;
    }
    lux_begin(ctx, LUX_TRIANGLES);
    for (int k = 0; k < 3; k++) {
        lux_color4f(ctx, k == 0, k == 1, k == 2, 1);
        lux_vertex3f(ctx, (float)V[k][0], (float)V[k][1], (float)V[k][2]);
    }
    lux_end(ctx);
    lux_finish(ctx);
}

/* Screen-space barycentrics a of pixel (x, y)'s centre; 0 near an edge (any a < 0.02) or outside. */
static int interior_barycentrics(const double sx[3], const double sy[3], int x, int y, double a[3])
{
    double cx = x + 0.5, cy = y + 0.5;
    double area = (sx[1] - sx[0]) * (sy[2] - sy[0]) - (sy[1] - sy[0]) * (sx[2] - sx[0]);
    a[0] = ((sx[1] - cx) * (sy[2] - cy) - (sy[1] - cy) * (sx[2] - cx)) / area;
    a[1] = ((sx[2] - cx) * (sy[0] - cy) - (sy[2] - cy) * (sx[0] - cx)) / area;
    a[2] = 1 - a[0] - a[1];
    return a[0] >= 0.02 && a[1] >= 0.02 && a[2] >= 0.02;
}

/* Perspective-correct interpolation (GL 1.5 section 3.5.1, equation 3.9): with screen-space
 * barycentrics a_i and clip w_i, c = sum(a_i c_i / w_i) / sum(a_i / w_i). */
static void perspective_case(int affine)
{
    /* frustum(-1,1,-1,1,1,10), vertices A, B near (w = 1.5) and C far (w = 9) */
    static const double V[3][3] = {{-1.5, -1.5, -1.5}, {1.5, -1.5, -1.5}, {0, 2.7, -9}};
    lux_context *ctx = perspective_window();
    double sx[3], sy[3], w[3], maxdiff = 0;
    int x, y, k, worst = 0, wx = 0, wy = 0, tol = tu_numeric == LUX_FIXED ? 2 : 1;
    double wexp[3] = {0, 0, 0};
    if (affine)
        lux_enable(ctx, LUX_AFFINE);
    draw_rgb_eye_triangle(ctx, V, sx, sy, w);
    for (y = 0; y < H; y++)
        for (x = 0; x < W; x++) {
            double a[3], s = 0, e[3];
            const unsigned char *p = tu_px(&tu_fb0, x, y);
            if (!interior_barycentrics(sx, sy, x, y, a))
                continue;
            for (k = 0; k < 3; k++)
                s += a[k] / w[k];
            for (k = 0; k < 3; k++) {
                double persp = a[k] / w[k] / s;
                int d;
                e[k] = affine ? a[k] : persp;
                if (fabs(persp - a[k]) > maxdiff)
                    maxdiff = fabs(persp - a[k]);
                d = abs(p[k] - (int)floor(e[k] * 255 + 0.5));
                if (d > worst) {
                    worst = d;
                    wx = x, wy = y;
                }
            }
            if (worst > tol && wexp[0] == 0 && wexp[1] == 0 && wexp[2] == 0)
                wexp[0] = e[0], wexp[1] = e[1], wexp[2] = e[2];
        }
    /* the case discriminates: perspective and affine differ by many levels somewhere */
    assert_true(maxdiff * 255 > 20);
    if (worst > tol) {
        const unsigned char *p = tu_px(&tu_fb0, wx, wy);
        fail_msg("%s interpolation: worst pixel (%d,%d) = (%d,%d,%d) is %d levels off (tolerance %d); e.g. "
                 "expected (%.2f,%.2f,%.2f) at the first bad pixel [%s]",
                 affine ? "LUX_AFFINE" : "perspective-correct", wx, wy, p[0], p[1], p[2], worst, tol,
                 wexp[0] * 255, wexp[1] * 255, wexp[2] * 255, tu_numeric_label());
    }
}

static void test_perspective_interpolation(void **state)
{
    (void)state;
    perspective_case(0);
    perspective_case(1);
}

/* lux_hint(LUX_PERSPECTIVE_CORRECTION_HINT): a triangle under mild perspective (w 1.5 and 1.52) with
 * the full colour range, whose affine error, range (w_max / w_min - 1) / 4, is 0.85 of a level:
 * above DONT_CARE's bound (1/8 level), under FASTEST's (1 level). Each mode's image is checked
 * against its own analytic value (equation 3.9, or screen-linear barycentrics), and the two differ. */
static unsigned hint_case_then(lux_enum mode, lux_enum then_target, lux_enum then_mode, lux_enum then_error,
                               int want_affine, unsigned char *image)
{
    static const double V[3][3] = {{-1.4, -1.4, -1.5}, {1.4, -1.4, -1.5}, {0, 1.4, -1.52}};
    lux_context *ctx = perspective_window();
    double sx[3], sy[3], w[3], maxdiff = 0;
    int x, y, k, worst = 0, wx = 0, wy = 0, tol = tu_numeric == LUX_FIXED ? 2 : 1;
    unsigned n = 0;
    if (mode) { /* 0: the context's default */
        lux_hint(ctx, LUX_PERSPECTIVE_CORRECTION_HINT, mode);
        tu_expect_error(ctx, LUX_NO_ERROR, "lux_hint");
    }
    if (then_target) { /* a second hint, which must not change the first's */
        lux_hint(ctx, then_target, then_mode);
        tu_expect_error(ctx, then_error, "a second lux_hint");
    }
    draw_rgb_eye_triangle(ctx, V, sx, sy, w);
    for (y = 0; y < H; y++)
        for (x = 0; x < W; x++) {
            double a[3], s = 0;
            const unsigned char *p = tu_px(&tu_fb0, x, y);
            memcpy(image + 4 * (y * W + x), p, 4);
            if (!interior_barycentrics(sx, sy, x, y, a))
                continue;
            n++;
            for (k = 0; k < 3; k++)
                s += a[k] / w[k];
            for (k = 0; k < 3; k++) {
                double persp = a[k] / w[k] / s, e = want_affine ? a[k] : persp;
                int d = abs(p[k] - (int)floor(e * 255 + 0.5));
                if (fabs(persp - a[k]) > maxdiff)
                    maxdiff = fabs(persp - a[k]);
                if (d > worst) {
                    worst = d;
                    wx = x, wy = y;
                }
            }
        }
    /* the two interpolations differ by more than half a level somewhere, by at most one */
    assert_true(maxdiff * 255 > 0.5 && maxdiff * 255 < 1.0);
    assert_true(n > 300);
    if (worst > tol)
        fail_msg("lux_hint 0x%x: pixel (%d,%d) is %d levels from the %s value (tolerance %d) [%s]", (unsigned)mode, wx,
                 wy, worst, want_affine ? "affine" : "perspective-correct", tol, tu_numeric_label());
    return n;
}

static unsigned hint_case(lux_enum mode, int want_affine, unsigned char *image)
{
    return hint_case_then(mode, 0, 0, LUX_NO_ERROR, want_affine, image);
}

static void test_perspective_hint(void **state)
{
    static unsigned char dont_care[W * H * 4], fastest[W * H * 4], nicest[W * H * 4], def[W * H * 4];
    (void)state;
    hint_case(0, 0, def);
    hint_case(LUX_DONT_CARE, 0, dont_care);
    hint_case(LUX_FASTEST, 1, fastest);
    hint_case(LUX_NICEST, 0, nicest);
    /* FASTEST took the affine loop: its image is not DONT_CARE's (0.85 level apart flips many
     * roundings); NICEST is perspective-correct where DONT_CARE already was */
    int differ = 0;
    for (int i = 0; i < W * H * 4; i++) differ += dont_care[i] != fastest[i];
    if (differ < 10) fail_msg("LUX_FASTEST drew what LUX_DONT_CARE drew (%d bytes differ) [%s]", differ, tu_numeric_label());
    assert_memory_equal(dont_care, nicest, sizeof nicest);
    assert_memory_equal(dont_care, def, sizeof def);
    /* GL's other hints are accepted and change nothing; a bad target or mode is refused and leaves
     * the perspective hint as it was */
    static const lux_enum others[] = {LUX_POINT_SMOOTH_HINT, LUX_LINE_SMOOTH_HINT, LUX_POLYGON_SMOOTH_HINT, LUX_FOG_HINT,
                                      LUX_GENERATE_MIPMAP_HINT};
    static unsigned char again[W * H * 4];
    for (size_t i = 0; i < sizeof others / sizeof others[0]; i++) {
        hint_case_then(LUX_DONT_CARE, others[i], i % 2 ? LUX_FASTEST : LUX_NICEST, LUX_NO_ERROR, 0, again);
        assert_memory_equal(dont_care, again, sizeof again);
        hint_case_then(LUX_FASTEST, others[i], LUX_DONT_CARE, LUX_NO_ERROR, 1, again);
        assert_memory_equal(fastest, again, sizeof again);
    }
    hint_case_then(LUX_FASTEST, LUX_FOG_HINT, LUX_SMOOTH, LUX_INVALID_ENUM, 1, again);
    assert_memory_equal(fastest, again, sizeof again);
    hint_case_then(LUX_FASTEST, LUX_PERSPECTIVE_CORRECTION_HINT, 0, LUX_INVALID_ENUM, 1, again);
    assert_memory_equal(fastest, again, sizeof again);
    hint_case_then(LUX_FASTEST, 0x0C55 /* GL_FOG_HINT + 1 */, LUX_NICEST, LUX_INVALID_ENUM, 1, again);
    assert_memory_equal(fastest, again, sizeof again);
    /* a hint in begin/end is refused too */
    lux_context *ctx = perspective_window();
    lux_hint(ctx, 0x0C4F /* below GL's first hint */, LUX_FASTEST);
    tu_expect_error(ctx, LUX_INVALID_ENUM, "lux_hint(bad target)");
    lux_hint(ctx, LUX_PERSPECTIVE_CORRECTION_HINT, LUX_SMOOTH);
    tu_expect_error(ctx, LUX_INVALID_ENUM, "lux_hint(bad mode)");
    lux_begin(ctx, LUX_TRIANGLES);
    lux_hint(ctx, LUX_PERSPECTIVE_CORRECTION_HINT, LUX_NICEST);
    lux_end(ctx);
    tu_expect_error(ctx, LUX_INVALID_OPERATION, "lux_hint in begin/end");
}

/* The hint's bound counts in the target's finest colour step (<lux/lux.h>): a triangle whose
 * affine error, range (w_max / w_min - 1) / 4, is 0.30 of a level lies above RGBA8888's
 * DONT_CARE bound (1/8 level) and under RGB565's (1/8 of its 4-level green step), unless the
 * RGB565 target dithers. Each image is compared with the same triangle drawn in the forced modes,
 * LUX_AFFINE and LUX_NICEST, whose values test_perspective_hint checks against equation 3.9 and
 * screen-linear barycentrics; the forced images differ, so each comparison can fail. */
static void step_case(lux_format format, lux_enum hint, int affine, int dither, unsigned char *rgba)
{
    static const double V[3][3] = {{-1.4, -1.4, -1.5}, {1.4, -1.4, -1.5}, {0, 1.4, -1.507}};
    double sx[3], sy[3], w[3];
    lux_context *ctx = tu_open_fmt(&tu_fb0, W, H, format, tu_numeric);
    tu_frustum(ctx, -1, 1, -1, 1, 1, 10);
    if (hint) lux_hint(ctx, LUX_PERSPECTIVE_CORRECTION_HINT, hint);
    if (affine) lux_enable(ctx, LUX_AFFINE);
    if (dither) lux_enable(ctx, LUX_DITHER);
    lux_clear_color(ctx, 0, 0, 0, 0);
    lux_clear(ctx, LUX_COLOR_BUFFER_BIT | LUX_DEPTH_BUFFER_BIT);
    draw_rgb_eye_triangle(ctx, V, sx, sy, w);
    assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
    double err = 255.0 * (w[2] / w[0] - 1) / 4;
    assert_true(err > 0.125 && err < 0.5);
    int bits = format == LUX_RGBA8888 ? 32 : 16;
    assert_int_equal(lux_format_to_rgba8(format, tu_fb0.color.bytes, W * bits / 8, W, H, rgba, W * 4), LUX_OK);
}

static int bytes_differ(const unsigned char *a, const unsigned char *b)
{
    int n = 0;
    for (int i = 0; i < W * H * 4; i++) n += a[i] != b[i];
    return n;
}

static void test_hint_counts_in_steps(void **state)
{
    static unsigned char def[W * H * 4], aff[W * H * 4], exact[W * H * 4], fast[W * H * 4];
    (void)state;
    /* RGBA8888: perspective-correct, as LUX_NICEST */
    step_case(LUX_RGBA8888, 0, 0, 0, def);
    step_case(LUX_RGBA8888, LUX_NICEST, 0, 0, exact);
    step_case(LUX_RGBA8888, 0, 1, 0, aff);
    if (bytes_differ(aff, exact) < 10) fail_msg("RGBA8888: the forced modes drew alike [%s]", tu_numeric_label());
    assert_memory_equal(def, exact, sizeof def);
    /* RGB565: affine, as LUX_AFFINE (and as LUX_FASTEST) */
    step_case(LUX_RGB565, 0, 0, 0, def);
    step_case(LUX_RGB565, LUX_NICEST, 0, 0, exact);
    step_case(LUX_RGB565, 0, 1, 0, aff);
    step_case(LUX_RGB565, LUX_FASTEST, 0, 0, fast);
    if (bytes_differ(aff, exact) < 3) fail_msg("RGB565: the forced modes drew alike [%s]", tu_numeric_label());
    assert_memory_equal(def, aff, sizeof def);
    assert_memory_equal(fast, aff, sizeof fast);
    /* RGB565 dithered: perspective-correct again */
    step_case(LUX_RGB565, 0, 0, 1, def);
    step_case(LUX_RGB565, LUX_NICEST, 0, 1, exact);
    step_case(LUX_RGB565, 0, 1, 1, aff);
    if (bytes_differ(aff, exact) < 3) fail_msg("RGB565 dithered: the forced modes drew alike [%s]", tu_numeric_label());
    assert_memory_equal(def, exact, sizeof def);
}

/* ---- vertex arrays ------------------------------------------------------------------------------------ */

#define GN 5
static float gpos[GN * GN][3], gnrm[GN * GN][3];
static uint8_t gcol[GN * GN][4];
static uint16_t gidx16[(GN - 1) * (GN - 1) * 6];
static int gnidx;

static void make_grid(void)
{
    int i, j, k = 0;
    for (j = 0; j < GN; j++)
        for (i = 0; i < GN; i++) {
            int v = j * GN + i;
            double x = -1 + 2.0 * i / (GN - 1), y = -1 + 2.0 * j / (GN - 1), z = -3 - 0.5 * sin(x * 2 + y);
            double nx = 0.3 * sin(y * 3), ny = 0.2 * cos(x * 2), nz = 1, l = sqrt(nx * nx + ny * ny + nz * nz);
            gpos[v][0] = (float)x;
            gpos[v][1] = (float)y;
            gpos[v][2] = (float)z;
            gnrm[v][0] = (float)(nx / l);
            gnrm[v][1] = (float)(ny / l);
            gnrm[v][2] = (float)(nz / l);
            gcol[v][0] = (uint8_t)(50 + 40 * i);
            gcol[v][1] = (uint8_t)(30 + 50 * j);
            gcol[v][2] = (uint8_t)(200 - 30 * i);
            gcol[v][3] = 255;
        }
    for (j = 0; j + 1 < GN; j++)
        for (i = 0; i + 1 < GN; i++) {
            int a = j * GN + i, b = a + 1, c = a + GN + 1, d = a + GN;
            gidx16[k++] = (uint16_t)a, gidx16[k++] = (uint16_t)b, gidx16[k++] = (uint16_t)c;
            gidx16[k++] = (uint16_t)a, gidx16[k++] = (uint16_t)c, gidx16[k++] = (uint16_t)d;
        }
    gnidx = k;
}

static lux_context *lit_setup(lux_context *ctx)
{
    const float lp[4] = {1, 2, 3, 0}, spec[4] = {0.6f, 0.6f, 0.6f, 1};
    tu_frustum(ctx, -0.5f, 0.5f, -0.5f, 0.5f, 1, 10); /* (the modelview is win's identity already) */
    lux_enable(ctx, LUX_LIGHTING);
    lux_enable(ctx, LUX_LIGHT0);
    lux_lightfv(ctx, LUX_LIGHT0, LUX_POSITION, lp);
    lux_materialfv(ctx, LUX_FRONT_AND_BACK, LUX_SPECULAR, spec);
    lux_materialf(ctx, LUX_FRONT_AND_BACK, LUX_SHININESS, 20);
    lux_enable(ctx, LUX_COLOR_MATERIAL);
    lux_enable(ctx, LUX_DEPTH_TEST);
    lux_rotatef(ctx, 10, 0, 1, 0);
    return ctx;
}

static lux_context *lit_scene(void) { return lit_setup(win(&tu_fb0, W, H)); }
/* the same with work memory (a draw's vertices lit once) */
static lux_context *lit_scene_work(void *work, size_t size)
{
    return lit_setup(win_setup(tu_open_work(&tu_fb0, W, H, LUX_RGBA8888, tu_numeric, work, size), W, H));
}

static void compare_frames(const char *what, const unsigned char *c0, const uint32_t *d0)
{
    int i;
    for (i = 0; i < W * H * 4; i++)
        if (c0[i] != tu_fb0.color.bytes[i])
            fail_msg("%s: colour byte %d (pixel %d, %d) = %d, immediate mode gave %d [%s]", what, i, (i / 4) % W,
                     H - 1 - i / 4 / W, tu_fb0.color.bytes[i], c0[i], tu_numeric_label());
    for (i = 0; i < W * H; i++)
        if (d0[i] != tu_fb0.depth[i])
            fail_msg("%s: depth of pixel %d = 0x%x, immediate mode gave 0x%x [%s]", what, i, tu_fb0.depth[i], d0[i],
                     tu_numeric_label());
}

/* Packed positions and normals of `type` (float or S15.16) and RGBA8 colours as the context's arrays */
static void lit_arrays_of(lux_context *ctx, lux_enum type, const void *pos, const void *nrm, const void *col)
{
    lux_enable_client_state(ctx, LUX_VERTEX_ARRAY);
    lux_enable_client_state(ctx, LUX_NORMAL_ARRAY);
    lux_enable_client_state(ctx, LUX_COLOR_ARRAY);
    lux_vertex_pointer(ctx, 3, type, 0, pos);
    lux_normal_pointer(ctx, type, 0, nrm);
    lux_color_pointer(ctx, 4, LUX_UNSIGNED_BYTE, 0, col);
}
static void lit_arrays(lux_context *ctx, const void *pos, const void *nrm, const void *col)
{
    lit_arrays_of(ctx, LUX_FLOAT_TYPE, pos, nrm, col);
}

static void test_vertex_arrays(void **state)
{
    static unsigned char c0[W * H * 4];
    static uint32_t d0[W * H];
    static float flat_pos[96][3], flat_nrm[96][3];
    static uint8_t flat_col[96][4];
    static struct {
        float p[3];
        float pad;
        uint8_t c[4];
        float n[3];
    } inter[GN * GN];
    static lux_fixed xpos[GN * GN][3], xnrm[GN * GN][3];
    uint8_t idx8[96];
    uint32_t idx32[96];
    lux_context *ctx;
    int i, n, covered_px = 0;
    (void)state;
    make_grid();
    /* immediate mode */
    ctx = lit_scene();
    lux_begin(ctx, LUX_TRIANGLES);
    for (i = 0; i < gnidx; i++) {
        int v = gidx16[i];
        lux_color4ub(ctx, gcol[v][0], gcol[v][1], gcol[v][2], gcol[v][3]);
        lux_normal3fv(ctx, gnrm[v]);
        lux_vertex3fv(ctx, gpos[v]);
    }
    lux_end(ctx);
    lux_finish(ctx);
    assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
    memcpy(c0, tu_fb0.color.bytes, sizeof c0);
    memcpy(d0, tu_fb0.depth, sizeof d0);
    for (i = 0; i < W * H; i++)
        covered_px += (c0[4 * i] | c0[4 * i + 1] | c0[4 * i + 2]) != 0;
    assert_true(covered_px > W * H / 4); /* the scene shows */

    /* draw_arrays on the expanded (non-indexed) arrays, packed */
    n = gnidx;
    for (i = 0; i < n; i++) {
        memcpy(flat_pos[i], gpos[gidx16[i]], sizeof flat_pos[i]);
        memcpy(flat_nrm[i], gnrm[gidx16[i]], sizeof flat_nrm[i]);
        memcpy(flat_col[i], gcol[gidx16[i]], sizeof flat_col[i]);
        idx8[i] = (uint8_t)gidx16[i];
        idx32[i] = gidx16[i];
    }
    ctx = lit_scene();
    lit_arrays(ctx, flat_pos, flat_nrm, flat_col);
    lux_draw_arrays(ctx, LUX_TRIANGLES, 0, n);
    lux_finish(ctx);
    assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
    compare_frames("draw_arrays", c0, d0);

    /* draw_arrays in two parts with `first` */
    ctx = lit_scene();
    lit_arrays(ctx, flat_pos, flat_nrm, flat_col);
    lux_draw_arrays(ctx, LUX_TRIANGLES, 0, 24);
    lux_draw_arrays(ctx, LUX_TRIANGLES, 24, n - 24);
    lux_finish(ctx);
    compare_frames("draw_arrays with first", c0, d0);

    /* draw_elements, shared vertices, each index type; interleaved arrays with a stride */
    for (i = 0; i < GN * GN; i++) {
        memcpy(inter[i].p, gpos[i], sizeof inter[i].p);
        memcpy(inter[i].n, gnrm[i], sizeof inter[i].n);
        memcpy(inter[i].c, gcol[i], sizeof inter[i].c);
        inter[i].pad = -1234.0f;
    }
    {
        static const lux_enum types[3] = {LUX_UNSIGNED_BYTE, LUX_UNSIGNED_SHORT, LUX_UNSIGNED_INT};
        const void *ptrs[3];
        int t;
        ptrs[0] = idx8;
        ptrs[1] = gidx16;
        ptrs[2] = idx32;
        for (t = 0; t < 3; t++) {
            char what[64];
            ctx = lit_scene();
            lux_enable_client_state(ctx, LUX_VERTEX_ARRAY);
            lux_enable_client_state(ctx, LUX_NORMAL_ARRAY);
            lux_enable_client_state(ctx, LUX_COLOR_ARRAY);
            lux_vertex_pointer(ctx, 3, LUX_FLOAT_TYPE, (int)sizeof inter[0], inter[0].p);
            lux_normal_pointer(ctx, LUX_FLOAT_TYPE, (int)sizeof inter[0], inter[0].n);
            lux_color_pointer(ctx, 4, LUX_UNSIGNED_BYTE, (int)sizeof inter[0], inter[0].c);
            lux_draw_elements(ctx, LUX_TRIANGLES, gnidx, types[t], ptrs[t]);
            lux_finish(ctx);
            assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
            snprintf(what, sizeof what, "draw_elements (index type 0x%x, interleaved)", types[t]);
            compare_frames(what, c0, d0);
        }
    }

    /* fixed-point arrays against fixed-point immediate mode */
    for (i = 0; i < GN * GN; i++) {
        int k;
        for (k = 0; k < 3; k++) {
            xpos[i][k] = tu_fx((double)gpos[i][k]);
            xnrm[i][k] = tu_fx((double)gnrm[i][k]);
        }
    }
    ctx = lit_scene();
    lux_begin(ctx, LUX_TRIANGLES);
    for (i = 0; i < gnidx; i++) {
        int v = gidx16[i];
        lux_color4ub(ctx, gcol[v][0], gcol[v][1], gcol[v][2], gcol[v][3]);
        lux_normal3x(ctx, xnrm[v][0], xnrm[v][1], xnrm[v][2]);
        lux_vertex3x(ctx, xpos[v][0], xpos[v][1], xpos[v][2]);
    }
    lux_end(ctx);
    lux_finish(ctx);
    memcpy(c0, tu_fb0.color.bytes, sizeof c0);
    memcpy(d0, tu_fb0.depth, sizeof d0);
    ctx = lit_scene();
    lit_arrays_of(ctx, LUX_FIXED_TYPE, xpos, xnrm, gcol);
    lux_draw_elements(ctx, LUX_TRIANGLES, gnidx, LUX_UNSIGNED_SHORT, gidx16);
    lux_finish(ctx);
    assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
    compare_frames("fixed-point arrays vs lux_vertex3x", c0, d0);
}

/* lux_draw_range_elements: the frames of lux_draw_elements for any range that holds the indices,
 * each index type, with work memory (the vertices lit once, over the given range) and without (the
 * vertex cache); with work memory a range that leaves out the largest index leaves out exactly the
 * triangles that name it; and GL's errors. */
static void test_draw_range_elements(void **state)
{
    static unsigned char c0[W * H * 4], c1[W * H * 4];
    static uint32_t d0[W * H], d1[W * H];
    static uint8_t idx8[96], work[160 * 1024];
    static uint32_t idx32[96];
    static uint16_t inside[96];
    /* the grid's arrays with room for the loose range's vertices after them (lux lights every vertex
     * of the range: the arrays must hold them, as GL's) */
    enum { ROOM = GN * GN + 300 };
    static float pos[ROOM][3], nrm[ROOM][3];
    static uint8_t col[ROOM][4];
    (void)state;
    make_grid();
    memcpy(pos, gpos, sizeof gpos);
    memcpy(nrm, gnrm, sizeof gnrm);
    memcpy(col, gcol, sizeof gcol);
    int lo = 1 << 30, hi = -1;
    for (int i = 0; i < gnidx; i++) {
        idx8[i] = (uint8_t)gidx16[i];
        idx32[i] = gidx16[i];
        lo = gidx16[i] < lo ? gidx16[i] : lo;
        hi = gidx16[i] > hi ? gidx16[i] : hi;
    }
    static const lux_enum types[3] = {LUX_UNSIGNED_BYTE, LUX_UNSIGNED_SHORT, LUX_UNSIGNED_INT};
    const void *ptrs[3] = {idx8, gidx16, idx32};
    for (int with_work = 0; with_work < 2; with_work++) {
        for (int pass = 0; pass < 6; pass++) {
            /* pass 0: lux_draw_elements (the reference); 1-3: ranges holding every index; 4: one
             * leaving out the largest, 5: the smallest (the first corner of the first triangle) */
            static const int extra_end[6] = {0, 0, 0, 300, -1, 0};
            for (int t = 0; t < 3; t++) {
                lux_context *ctx = with_work ? lit_scene_work(work, sizeof work) : lit_scene();
                lit_arrays(ctx, pos, nrm, col);
                unsigned start = pass == 2 ? 0u : pass == 5 ? (unsigned)lo + 1u : (unsigned)lo;
                unsigned end = (unsigned)(hi + extra_end[pass]);
                if (pass == 0) lux_draw_elements(ctx, LUX_TRIANGLES, gnidx, types[t], ptrs[t]);
                else lux_draw_range_elements(ctx, LUX_TRIANGLES, start, end, gnidx, types[t], ptrs[t]);
                lux_finish(ctx);
                assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
                char what[96];
                snprintf(what, sizeof what, "draw_range_elements %u..%u, index type 0x%x, %s", start, end, types[t],
                         with_work ? "lit once" : "vertex cache");
                if (pass == 0 && t == 0) {
                    memcpy(c0, tu_fb0.color.bytes, sizeof c0);
                    memcpy(d0, tu_fb0.depth, sizeof d0);
                } else if (pass < 4) {
                    compare_frames(what, c0, d0);
                } else if (with_work) {
                    memcpy(c1, tu_fb0.color.bytes, sizeof c1);
                    memcpy(d1, tu_fb0.depth, sizeof d1);
                    /* the reference: the triangles without the index left out, drawn as elements */
                    const int out = pass == 4 ? hi : lo;
                    int n = 0;
                    for (int k = 0; k < gnidx; k += 3)
                        if (gidx16[k] != out && gidx16[k + 1] != out && gidx16[k + 2] != out) {
                            memcpy(&inside[n], &gidx16[k], 3 * sizeof inside[0]);
                            n += 3;
                        }
                    assert_true(n > 0 && n < gnidx);
                    ctx = lit_scene_work(work, sizeof work);
                    lit_arrays(ctx, pos, nrm, col);
                    lux_draw_elements(ctx, LUX_TRIANGLES, n, LUX_UNSIGNED_SHORT, inside);
                    lux_finish(ctx);
                    compare_frames(what, c1, d1);
                    if (!memcmp(c0, c1, sizeof c0)) fail_msg("%s: drew the triangles of the index left out", what);
                }
            }
        }
    }
    /* GL's errors, each leaving the frame alone */
    lux_context *ctx = lit_scene();
    lux_enable_client_state(ctx, LUX_VERTEX_ARRAY);
    lux_vertex_pointer(ctx, 3, LUX_FLOAT_TYPE, 0, pos);
    lux_draw_range_elements(ctx, LUX_TRIANGLES, 5, 4, gnidx, LUX_UNSIGNED_SHORT, gidx16);
    tu_expect_error(ctx, LUX_INVALID_VALUE, "draw_range_elements(end < start)");
    lux_draw_range_elements(ctx, LUX_TRIANGLES, 0, 24, -3, LUX_UNSIGNED_SHORT, gidx16);
    tu_expect_error(ctx, LUX_INVALID_VALUE, "draw_range_elements(count < 0)");
    lux_draw_range_elements(ctx, LUX_TRIANGLES, 0, 24, 3, LUX_UNSIGNED_SHORT, NULL);
    tu_expect_error(ctx, LUX_INVALID_VALUE, "draw_range_elements(no indices)");
    lux_draw_range_elements(ctx, LUX_TRIANGLES, 0, 24, gnidx, LUX_FLOAT_TYPE, gidx16);
    tu_expect_error(ctx, LUX_INVALID_ENUM, "draw_range_elements(float indices)");
    lux_draw_range_elements(ctx, 0x1234, 0, 24, gnidx, LUX_UNSIGNED_SHORT, gidx16);
    tu_expect_error(ctx, LUX_INVALID_ENUM, "draw_range_elements(bad mode)");
    lux_draw_range_elements(ctx, LUX_TRIANGLES, 0, 24, 0, LUX_UNSIGNED_SHORT, NULL);
    tu_expect_error(ctx, LUX_NO_ERROR, "draw_range_elements(count 0)");
    lux_begin(ctx, LUX_TRIANGLES);
    lux_draw_range_elements(ctx, LUX_TRIANGLES, 0, 24, gnidx, LUX_UNSIGNED_SHORT, gidx16);
    lux_end(ctx);
    tu_expect_error(ctx, LUX_INVALID_OPERATION, "draw_range_elements in begin/end");
    lux_finish(ctx);
    for (int i = 0; i < W * H * 4; i++)
        if (tu_fb0.color.bytes[i] != 0) fail_msg("a refused draw_range_elements drew pixel byte %d", i);
}

/* A strip by range with work memory: the range short of the last vertex leaves out the last
 * triangle, the one that names it. */
static void test_draw_range_strip(void **state)
{
    static const float v[8][2] = {{1, 2}, {3.5f, 29}, {9, 1.5f}, {12, 30.25f}, {18.75f, 3}, {22, 27}, {30, 1}, {31, 31}};
    static const uint32_t ix[8] = {0, 1, 2, 3, 4, 5, 6, 7};
    static unsigned char full[W * H * 4], seven[W * H * 4];
    static uint8_t work[64 * 1024];
    (void)state;
    for (int k = 0; k < 3; k++) {
        lux_context *ctx = win_setup(tu_open_work(&tu_fb0, W, H, LUX_RGBA8888, tu_numeric, work, sizeof work), W, H);
        lux_enable_client_state(ctx, LUX_VERTEX_ARRAY);
        lux_vertex_pointer(ctx, 2, LUX_FLOAT_TYPE, 0, v);
        if (k == 0) lux_draw_arrays(ctx, LUX_TRIANGLE_STRIP, 0, 8);
        else if (k == 1) lux_draw_arrays(ctx, LUX_TRIANGLE_STRIP, 0, 7);
        else lux_draw_range_elements(ctx, LUX_TRIANGLE_STRIP, 0, 6, 8, LUX_UNSIGNED_INT, ix);
        lux_finish(ctx);
        assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
        if (k == 0) memcpy(full, tu_fb0.color.bytes, sizeof full);
        else if (k == 1) memcpy(seven, tu_fb0.color.bytes, sizeof seven);
    }
    assert_memory_not_equal(full, seven, sizeof full);
    if (memcmp(seven, tu_fb0.color.bytes, sizeof seven))
        fail_msg("draw_range_elements(strip, 0..6) is not the strip of the first seven vertices [%s]", tu_numeric_label());
}

static void test_arrays_strip(void **state)
{
    static const float v[8][2] = {{1, 2}, {3.5f, 29}, {9, 1.5f}, {12, 30.25f}, {18.75f, 3}, {22, 27}, {30, 1}, {31, 31}};
    static uint8_t col[8][4];
    static unsigned char c0[W * H * 4];
    lux_context *ctx;
    int i;
    (void)state;
    for (i = 0; i < 8; i++) {
        col[i][0] = (uint8_t)(30 * i);
        col[i][1] = (uint8_t)(255 - 30 * i);
        col[i][2] = (uint8_t)(100 + 19 * i);
        col[i][3] = 255;
    }
    ctx = win(&tu_fb0, W, H);
    lux_begin(ctx, LUX_TRIANGLE_STRIP);
    for (i = 0; i < 8; i++) {
        lux_color4ub(ctx, col[i][0], col[i][1], col[i][2], col[i][3]);
        lux_vertex2f(ctx, v[i][0], v[i][1]);
    }
    lux_end(ctx);
    lux_finish(ctx);
    memcpy(c0, tu_fb0.color.bytes, sizeof c0);
    ctx = win(&tu_fb0, W, H);
    lux_enable_client_state(ctx, LUX_VERTEX_ARRAY);
    lux_enable_client_state(ctx, LUX_COLOR_ARRAY);
    lux_vertex_pointer(ctx, 2, LUX_FLOAT_TYPE, 0, v);
    lux_color_pointer(ctx, 4, LUX_UNSIGNED_BYTE, 0, col);
    lux_draw_arrays(ctx, LUX_TRIANGLE_STRIP, 0, 8);
    lux_finish(ctx);
    assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
    if (memcmp(c0, tu_fb0.color.bytes, sizeof c0))
        fail_msg("draw_arrays(TRIANGLE_STRIP) differs from begin(TRIANGLE_STRIP) [%s]", tu_numeric_label());
}


/* ---- lit pixels: lighting reaches the framebuffer, rounded as GL does ------------------------------- */

static void expect_px_tol(const char *what, int x, int y, double r, double g, double b, int tol)
{
    const unsigned char *p = tu_px(&tu_fb0, x, y);
    int e[3], k;
    e[0] = (int)floor(r * 255 + 0.5);
    e[1] = (int)floor(g * 255 + 0.5);
    e[2] = (int)floor(b * 255 + 0.5);
    for (k = 0; k < 3; k++)
        if (abs(p[k] - e[k]) > tol)
            fail_msg("%s: pixel (%d,%d) = (%d,%d,%d), expected round(255 c) = (%d,%d,%d) within %d [%s]", what, x, y,
                     p[0], p[1], p[2], e[0], e[1], e[2], tol, tu_numeric_label());
}

static void test_lit_pixels(void **state)
{
    lux_context *ctx = win(&tu_fb0, W, H);
    const float back_diffuse[4] = {0.2f, 0.4f, 0.9f, 1}, front_diffuse[4] = {0.9f, 0.5f, 0.1f, 1};
    int tol = tu_numeric == LUX_FIXED ? 1 : 0;
    (void)state;
    /* defaults with light0: 0.2 * 0.2 + 0.8 = 0.84 -> round(214.2) = 214 */
    lux_enable(ctx, LUX_LIGHTING);
    lux_enable(ctx, LUX_LIGHT0);
    lux_normal3f(ctx, 0, 0, 1);
    quad(ctx, 0, 0, 16, 32, 0, 1, 1, 1);
    /* light0 at 60 degrees: 0.04 + 0.8 * 0.5 = 0.44 -> round(112.2) = 112 */
    {
        const float pos[4] = {(float)sin(60 * 3.14159265358979323846 / 180), 0,
                              (float)cos(60 * 3.14159265358979323846 / 180), 0};
        lux_lightfv(ctx, LUX_LIGHT0, LUX_POSITION, pos);
    }
    quad(ctx, 16, 0, 32, 32, 0, 1, 1, 1);
    lux_finish(ctx);
    expect_px_tol("default lighting, light0 along the normal: 0.84", 5, 5, 0.84, 0.84, 0.84, tol);
    expect_px_tol("light0 at 60 degrees: 0.44", 20, 20, 0.44, 0.44, 0.44, tol);

    /* Two-sided lighting on a clockwise (back-facing) triangle: the back material with the
     * flipped normal. Normal +z toward the light, so the front would be 0.04 + 0.8 * d_front;
     * the back sees -z: only e + a_m * a_s = 0.2 * 0.2 of the back material ambient. Then with
     * the normal -z the back is lit: 0.04 + d_back. */
    ctx = win(&tu_fb0, W, H);
    lux_enable(ctx, LUX_LIGHTING);
    lux_enable(ctx, LUX_LIGHT0);
    lux_light_modelf(ctx, LUX_LIGHT_MODEL_TWO_SIDE, 1);
    lux_materialfv(ctx, LUX_FRONT, LUX_DIFFUSE, front_diffuse);
    lux_materialfv(ctx, LUX_BACK, LUX_DIFFUSE, back_diffuse);
    lux_normal3f(ctx, 0, 0, -1);
    lux_begin(ctx, LUX_TRIANGLES); /* clockwise in window space: a back face */
    lux_vertex2f(ctx, 0, 0);
    lux_vertex2f(ctx, 0, 16);
    lux_vertex2f(ctx, 32, 0);
    lux_end(ctx);
    lux_normal3f(ctx, 0, 0, 1);
    lux_begin(ctx, LUX_TRIANGLES); /* counter-clockwise: a front face */
    lux_vertex2f(ctx, 0, 16);
    lux_vertex2f(ctx, 32, 16);
    lux_vertex2f(ctx, 0, 32);
    lux_end(ctx);
    lux_finish(ctx);
    expect_px_tol("two-sided: back face, back material, flipped normal lit", 2, 2, 0.04 + 0.2, 0.04 + 0.4, 0.04 + 0.9,
                  tol);
    expect_px_tol("two-sided: front face, front material", 2, 18, 0.04 + 0.9, 0.04 + 0.5, 0.04 + 0.1, tol);
    /* one-sided: the back face takes the front colour */
    ctx = win(&tu_fb0, W, H);
    lux_enable(ctx, LUX_LIGHTING);
    lux_enable(ctx, LUX_LIGHT0);
    lux_materialfv(ctx, LUX_FRONT, LUX_DIFFUSE, front_diffuse);
    lux_materialfv(ctx, LUX_BACK, LUX_DIFFUSE, back_diffuse);
    lux_normal3f(ctx, 0, 0, 1);
    lux_begin(ctx, LUX_TRIANGLES);
    lux_vertex2f(ctx, 0, 0);
    lux_vertex2f(ctx, 0, 16);
    lux_vertex2f(ctx, 32, 0);
    lux_end(ctx);
    lux_finish(ctx);
    expect_px_tol("one-sided: a back face shows the front colour", 2, 2, 0.04 + 0.9, 0.04 + 0.5, 0.04 + 0.1, tol);
}

static void test_depth_formats(void **state)
{
    static union {
        uint64_t a;
        unsigned char b[LUX_CONTEXT_SIZE_MAX];
    } mem;
    static uint16_t d16[W * H];
    lux_desc d;
    lux_context *ctx = NULL;
    int fmt;
    (void)state;
    for (fmt = 0; fmt < 2; fmt++) {
        memset(&d, 0, sizeof d);
        d.width = W;
        d.height = H;
        d.numeric = tu_numeric;
        d.color = tu_fb0.color.bytes;
        d.depth_format = fmt ? LUX_DEPTH_NONE : LUX_DEPTH16;
        d.depth = fmt ? NULL : d16;
        tu_fb0.desc = d;
        assert_int_equal(lux_init(&ctx, mem.b, sizeof mem.b, &d), LUX_OK);
        tu_window_coords(ctx, W, H);
        lux_clear_color(ctx, 0, 0, 0, 0);
        lux_clear(ctx, LUX_COLOR_BUFFER_BIT | LUX_DEPTH_BUFFER_BIT);
        lux_enable(ctx, LUX_DEPTH_TEST);
        quad(ctx, 2, 2, 20, 20, 0.5, 0, 1, 0);   /* near, first */
        quad(ctx, 10, 10, 30, 30, -0.5, 1, 0, 0); /* far, second */
        lux_finish(ctx);
        assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
        if (fmt) /* no depth buffer: the depth test always passes, painter's order */
            expect_px("DEPTH_NONE: painter's order", 15, 15, 255, 0, 0);
        else {
            expect_px("DEPTH16: the near quad stays in front", 15, 15, 0, 255, 0);
            /* depth 16: z * 65535 for the window depth 0.25 of z_obj 0.5; cleared to 1 */
            if (abs((int)d16[(H - 1 - 15) * W + 15] - 16384) > 1 || d16[0] != 65535)
                fail_msg("DEPTH16 values: %u at the near quad (expected 0.25 * 65535 = 16383.75), %u cleared "
                         "(expected 65535) [%s]", d16[(H - 1 - 15) * W + 15], d16[0], tu_numeric_label());
        }
        expect_px("far quad alone", 25, 25, 255, 0, 0);
    }
}


/* The viewport maps NDC [-1,1] to x..x+w, y..y+h (GL: y from the bottom). */
static void test_viewport(void **state)
{
    lux_context *ctx = win(&tu_fb0, W, H);
    int x, y, bad = 0;
    static unsigned char e[W * H], g[W * H];
    (void)state;
    lux_viewport(ctx, 4, 8, 16, 8);
    lux_matrix_mode(ctx, LUX_PROJECTION);
    lux_load_identity(ctx);
    lux_matrix_mode(ctx, LUX_MODELVIEW);
    lux_load_identity(ctx);
    /* a quad over all of NDC, then quads reaching past it: 1.5 (inside the guard band, not
     * clipped, so the raster must stop at the viewport itself) and 3 (clipped); each covers the
     * viewport and nothing else */
    static const double reach[] = {1, 1.5, 3};
    for (size_t k = 0; k < sizeof reach / sizeof reach[0]; k++) {
        clear_all(ctx);
        quad(ctx, -reach[k], -reach[k], reach[k], reach[k], 0, 1, 1, 1);
        lux_finish(ctx);
        for (y = 0; y < H; y++)
            for (x = 0; x < W; x++) {
                e[y * W + x] = (unsigned char)(x >= 4 && x < 20 && y >= 8 && y < 16);
                g[y * W + x] = (unsigned char)(covered(&tu_fb0, x, y) != 0);
                bad += e[y * W + x] != g[y * W + x];
            }
        if (bad) {
            print_mask("viewport (4, 8, 16, 8)", e, g, W, H);
            fail_msg("viewport (4,8,16,8), a quad to NDC +-%g: %d pixels wrong [%s]", reach[k], bad,
                     tu_numeric_label());
        }
    }
    /* NDC (0.5, 0.5) lands on window (4 + 12, 8 + 6); one pixel is 1/8 NDC in x, 1/4 in y: a quad
     * from window (15, 13) to (17, 15) */
    clear_all(ctx);
    quad(ctx, 0.5 - 1.0 / 8, 0.5 - 1.0 / 4, 0.5 + 1.0 / 8, 0.5 + 1.0 / 4, 0, 1, 0, 0);
    lux_finish(ctx);
    for (y = 0; y < H; y++)
        for (x = 0; x < W; x++) {
            int want = (x == 15 || x == 16) && (y == 13 || y == 14);
            if ((covered(&tu_fb0, x, y) != 0) != want)
                fail_msg("viewport: NDC (0.5,0.5) +- 1 pixel should cover window pixels x 15..16, y 13..14; "
                         "pixel (%d,%d) is %s [%s]", x, y, want ? "missing" : "extra", tu_numeric_label());
        }
}

/* ---- RGB565 spans, aligned or not ------------------------------------------------------------------- */

/* RGB565 with 16-bit depth, LESS and LEQUAL, on small smooth triangles (most with a colour at 0 or
 * 1, so that their spans clamp): drawn into an aligned colour buffer they take raster.c's halfword
 * loops of the 32-bit cores (span565_small; test-halves runs this file in that build), into one at
 * an odd address the byte-store loops, and the two images must be the same bytes. Each triangle is drawn twice, in other colours at the same
 * depths: LESS must keep the image of the first layer alone and LEQUAL give that of the second
 * alone (GL 1.5 section 4.1.5), and the two must differ. */
#define R565_TRIS 48
static unsigned char r565_color[W * H * 2 + 2];
static uint16_t r565_depth[W * H];

/* a colour channel: inside (0, 1), where the span needs no clamp, or at 0 or 1 (one in 12 each),
 * where it does (the loops that clamp) */
static double r565_channel(uint64_t *colours)
{
    uint64_t c = splitmix64(colours) % 1200;
    return c < 100 ? 0.0 : c >= 1100 ? 1.0 : 0.05 + 0.9 * (double)(c - 100) / 1000;
}

static void r565_draw(int odd, lux_enum func, int layers, unsigned char *out)
{
    lux_desc d;
    lux_context *ctx = NULL;
    memset(&d, 0, sizeof d);
    d.width = W;
    d.height = H;
    d.numeric = tu_numeric;
    d.format = LUX_RGB565;
    d.color = r565_color + odd;
    d.depth_format = LUX_DEPTH16;
    d.depth = r565_depth;
    assert_int_equal(lux_init(&ctx, tu_fb0.mem.bytes, sizeof tu_fb0.mem.bytes, &d), LUX_OK);
    tu_window_coords(ctx, W, H);
    lux_enable(ctx, LUX_DEPTH_TEST);
    lux_depth_func(ctx, func);
    lux_clear_color(ctx, 0, 0, 0, 0);
    lux_clear(ctx, LUX_COLOR_BUFFER_BIT | LUX_DEPTH_BUFFER_BIT);
    for (int layer = 0; layer < 2; layer++) {
        if (!(layers & (1 << layer))) continue;
        uint64_t geometry = 565, colours = 1 + (uint64_t)layer;
        lux_begin(ctx, LUX_TRIANGLES);
        for (int i = 0; i < R565_TRIS; i++) {
            double cx = (double)(splitmix64(&geometry) % (W * 16)) / 16, cy = (double)(splitmix64(&geometry) % (H * 16)) / 16;
            for (int k = 0; k < 3; k++) {
                double r = r565_channel(&colours), g = r565_channel(&colours), b = r565_channel(&colours);
                double x = cx + (double)(splitmix64(&geometry) % 160) / 16 - 5;
                double y = cy + (double)(splitmix64(&geometry) % 160) / 16 - 5;
                double z = (double)(splitmix64(&geometry) % 1600) / 1000 - 0.8;
                lux_color3f(ctx, (float)r, (float)g, (float)b);
                lux_vertex3f(ctx, (float)x, (float)y, (float)z);
            }
        }
        lux_end(ctx);
    }
    assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
    memcpy(out, r565_color + odd, W * H * 2);
}

static void test_rgb565_spans(void **state)
{
    static unsigned char img[2][2][4][W * H * 2]; /* [odd][func LESS, LEQUAL][layers] */
    static const lux_enum funcs[2] = {LUX_LESS, LUX_LEQUAL};
    (void)state;
    for (int odd = 0; odd < 2; odd++)
        for (int f = 0; f < 2; f++)
            for (int layers = 1; layers < 4; layers++) r565_draw(odd, funcs[f], layers, img[odd][f][layers]);
    for (int f = 0; f < 2; f++)
        for (int layers = 1; layers < 4; layers++)
            if (memcmp(img[0][f][layers], img[1][f][layers], W * H * 2) != 0)
                fail_msg("RGB565 %s, layers %d: the aligned buffer's bytes differ from the odd one's [%s]",
                         f ? "LEQUAL" : "LESS", layers, tu_numeric_label());
    int covered = 0;
    for (int i = 0; i < W * H * 2; i++) covered += img[0][0][1][i] != 0;
    if (covered < W * H / 2) fail_msg("RGB565: the first layer covers only %d bytes [%s]", covered, tu_numeric_label());
    if (memcmp(img[0][0][3], img[0][0][1], W * H * 2) != 0)
        fail_msg("RGB565 LESS: the second layer at equal depths replaced pixels of the first [%s]", tu_numeric_label());
    if (memcmp(img[0][1][3], img[0][1][2], W * H * 2) != 0)
        fail_msg("RGB565 LEQUAL: the second layer at equal depths is not the image of its own [%s]", tu_numeric_label());
    if (memcmp(img[0][0][1], img[0][1][2], W * H * 2) == 0)
        fail_msg("RGB565: the two layers drew alike [%s]", tu_numeric_label());
}

#define T(f) cmocka_unit_test(f)
static const struct CMUnitTest tests[] = {
    T(test_golden_detects_difference),
    T(test_golden_masks),
    T(test_watertight_grids),
    T(test_watertight_fans_strips),
    T(test_watertight_perspective),
    T(test_watertight_guard_band),
    T(test_degenerate),
    T(test_near_plane_clipping),
    T(test_huge_triangles),
    T(test_depth_ordering),
    T(test_culling),
    T(test_primitive_types),
    T(test_smooth_interpolation),
    T(test_affine_extremes),
    T(test_perspective_interpolation),
    T(test_perspective_hint),
    T(test_hint_counts_in_steps),
    T(test_vertex_arrays),
    T(test_arrays_strip),
    T(test_draw_range_elements),
    T(test_draw_range_strip),
    T(test_lit_pixels),
    T(test_depth_formats),
    T(test_rgb565_spans),
    T(test_viewport),
};

int main(void)
{
    int failed = 0;
    tu_set_numeric(LUX_FLOAT);
    failed += cmocka_run_group_tests_name("raster (float context)", tests, NULL, NULL);
    tu_set_numeric(LUX_FIXED);
    failed += cmocka_run_group_tests_name("raster (fixed context)", tests, NULL, NULL);
    return failed ? 1 : 0;
}
