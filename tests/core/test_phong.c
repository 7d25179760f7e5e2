/* Per-pixel (Phong) shading, LUX_PHONG: the lighting equation evaluated at each pixel from the
 * interpolated, renormalised normal. Expected colours are computed here in double precision from
 * the GL 1.5 equation at the pixel's interpolated normal (never by lux). */
#include <math.h>
#include <string.h>

#include "util.h"

#define W 48
#define H 48

/* A window-coordinate triangle (ortho, so screen-space interpolation is exact) whose vertex
 * normals lean apart: at the centroid the interpolated normal is (0, 0, 1) after renormalising. */
static const float tri_xy[3][2] = {{4, 4}, {44, 4}, {24, 44}};
static const float tri_n[3][3] = {{-0.6f, -0.3f, 0.74f}, {0.6f, -0.3f, 0.74f}, {0.0f, 0.6f, 0.8f}};

static void setup_lights(lux_context *ctx)
{
    const float pos[4] = {0.3f, 0.2f, 1.0f, 0.0f};
    const float spec[4] = {1, 1, 1, 1};
    const float diff[4] = {0.7f, 0.5f, 0.3f, 1};
    lux_lightfv(ctx, LUX_LIGHT0, LUX_POSITION, pos);
    lux_materialfv(ctx, LUX_FRONT, LUX_DIFFUSE, diff);
    lux_materialfv(ctx, LUX_FRONT, LUX_SPECULAR, spec);
    lux_materialf(ctx, LUX_FRONT, LUX_SHININESS, 40);
    lux_enable(ctx, LUX_LIGHTING);
    lux_enable(ctx, LUX_LIGHT0);
}

static void draw_tri(lux_context *ctx)
{
    lux_begin(ctx, LUX_TRIANGLES);
    for (int i = 0; i < 3; i++) {
        lux_normal3f(ctx, tri_n[i][0], tri_n[i][1], tri_n[i][2]);
        lux_vertex2f(ctx, tri_xy[i][0], tri_xy[i][1]);
    }
    lux_end(ctx);
}

/* The GL 1.5 colour (one directional light, infinite viewer, default ambient) at normal n. */
static void expected(const double n_in[3], double out[3])
{
    double n[3] = {n_in[0], n_in[1], n_in[2]};
    double len = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (int k = 0; k < 3; k++) n[k] /= len;
    double l[3] = {0.3, 0.2, 1.0}, ll = sqrt(0.09 + 0.04 + 1.0);
    for (int k = 0; k < 3; k++) l[k] /= ll;
    double h[3] = {l[0], l[1], l[2] + 1.0}, hl = sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
    for (int k = 0; k < 3; k++) h[k] /= hl;
    double nl = n[0] * l[0] + n[1] * l[1] + n[2] * l[2], nh = n[0] * h[0] + n[1] * h[1] + n[2] * h[2];
    const double diff[3] = {0.7, 0.5, 0.3};
    for (int k = 0; k < 3; k++) {
        double c = 0.2 * 0.2 /* global ambient x material ambient */ + (nl > 0 ? nl * diff[k] : 0) +
                   (nl > 0 && nh > 0 ? pow(nh, 40) : 0);
        out[k] = c > 1 ? 1 : c;
    }
}

/* The pixel at window (x, y): its barycentric weights in the triangle, the interpolated normal. */
static void normal_at(double x, double y, double n[3])
{
    double x0 = tri_xy[0][0], y0 = tri_xy[0][1], x1 = tri_xy[1][0], y1 = tri_xy[1][1], x2 = tri_xy[2][0], y2 = tri_xy[2][1];
    double d = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0);
    double b1 = ((x - x0) * (y2 - y0) - (x2 - x0) * (y - y0)) / d;
    double b2 = ((x1 - x0) * (y - y0) - (x - x0) * (y1 - y0)) / d;
    double b0 = 1 - b1 - b2;
    for (int k = 0; k < 3; k++) n[k] = b0 * tri_n[0][k] + b1 * tri_n[1][k] + b2 * tri_n[2][k];
}

/* Every covered pixel inside the triangle matches the equation at its own interpolated normal. */
static void test_phong_pixels_follow_the_equation(void **state)
{
    (void)state;
    lux_context *ctx = tu_open(&tu_fb0, W, H);
    tu_window_coords(ctx, W, H);
    setup_lights(ctx);
    lux_shade_model(ctx, LUX_PHONG);
    assert_int_equal(lux_get_error(ctx), LUX_NO_ERROR);
    draw_tri(ctx);
    int checked = 0;
    double worst = 0;
    for (int y = 8; y < 36; y += 3)
        for (int x = 10; x < 38; x += 3) {
            double n[3], want[3];
            normal_at(x + 0.5, y + 0.5, n);
            /* inside with a margin, where the pixel is certainly covered */
            double x0 = x + 0.5, y0 = y + 0.5;
            if (y0 < 6 || (y0 - 4) > 2 * (x0 - 4) - 4 || (y0 - 4) > 2 * (44 - x0) - 4) continue;
            expected(n, want);
            const unsigned char *p = tu_px(&tu_fb0, x, y);
            for (int k = 0; k < 3; k++) {
                double err = fabs(p[k] - want[k] * 255.0);
                if (err > worst) worst = err;
                /* float: rounding only; fixed: 1/255 as the lighting tests allow, and 1 more for
                 * the interpolated normal's 16 fraction bits near the highlight */
                if (err > (tu_numeric == LUX_FLOAT ? 1.0 : 2.5))
                    fail_msg("%s: pixel (%d, %d) channel %d = %d, equation at the interpolated normal %.2f",
                             tu_numeric_label(), x, y, k, p[k], want[k] * 255.0);
            }
            checked++;
        }
    print_message("%s: %d pixels checked, largest difference %.2f levels\n", tu_numeric_label(), checked, worst);
    assert_true(checked > 30);
}

/* Gouraud interpolates the vertex colours instead: at the centroid the highlight the interpolated
 * normal points at is missing (the vertices' own normals are far from it). */
static void test_phong_differs_from_gouraud(void **state)
{
    (void)state;
    unsigned char ph[4], gr[4];
    for (int pass = 0; pass < 2; pass++) {
        lux_context *ctx = tu_open(&tu_fb0, W, H);
        tu_window_coords(ctx, W, H);
        setup_lights(ctx);
        lux_shade_model(ctx, pass ? LUX_SMOOTH : LUX_PHONG);
        draw_tri(ctx);
        memcpy(pass ? gr : ph, tu_px(&tu_fb0, 24, 17), 4);
    }
    double n[3], want[3];
    normal_at(24.5, 17.5, n);
    expected(n, want);
    /* the highlight at the centre: Phong has it, Gouraud is darker by many levels */
    assert_true(want[0] * 255 > 200);
    assert_true(ph[0] > 200);
    assert_true(ph[0] > gr[0] + 20);
}

/* In a deferred mode (bands) pixels are shaded at lux_finish, when the state may have changed, so
 * LUX_PHONG shades as LUX_SMOOTH there (lux.h): the bytes equal a smooth render's. */
static void test_phong_in_bands_is_smooth(void **state)
{
    (void)state;
    static unsigned char work[1 << 16];
    static unsigned char smooth[W * H * 4];
    lux_context *ctx = tu_open(&tu_fb0, W, H);
    tu_window_coords(ctx, W, H);
    setup_lights(ctx);
    draw_tri(ctx);
    memcpy(smooth, tu_fb0.color.bytes, sizeof smooth);

    tu_fb0.desc.band_rows = H / 2;
    tu_fb0.desc.work = work;
    tu_fb0.desc.work_size = sizeof work;
    memset(tu_fb0.color.bytes, 0, sizeof tu_fb0.color.bytes);
    assert_int_equal(lux_init(&ctx, tu_fb0.mem.bytes, sizeof tu_fb0.mem.bytes, &tu_fb0.desc), LUX_OK);
    /* one band holds H/2 rows of the buffer: render into it and compare the last band's rows */
    tu_window_coords(ctx, W, H);
    setup_lights(ctx);
    lux_shade_model(ctx, LUX_PHONG);
    lux_clear(ctx, LUX_COLOR_BUFFER_BIT | LUX_DEPTH_BUFFER_BIT);
    draw_tri(ctx);
    assert_int_equal(lux_finish(ctx), LUX_OK);
    /* the buffer now holds the frame's last band: rows H/2 .. H-1 from the top */
    assert_memory_equal(tu_fb0.color.bytes, smooth + (size_t)(H / 2) * W * 4, (size_t)(H / 2) * W * 4);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_phong_pixels_follow_the_equation),
        cmocka_unit_test(test_phong_differs_from_gouraud),
        cmocka_unit_test(test_phong_in_bands_is_smooth),
    };
    int failed = 0;
    tu_set_numeric(LUX_FLOAT);
    failed += cmocka_run_group_tests_name("per-pixel shading (float context)", tests, NULL, NULL);
    tu_set_numeric(LUX_FIXED);
    failed += cmocka_run_group_tests_name("per-pixel shading (fixed context)", tests, NULL, NULL);
    return failed ? 1 : 0;
}
