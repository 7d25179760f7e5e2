/* imgdiff_lib: image comparison shared by lux-imgdiff, lux-contact and the tests. */
#include "imgdiff_lib.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "lux/png.h"

/* Whether pixel (x, y) of `img` is what a sub-pixel shift of `other` could give there: every channel
 * lies within 4 levels of the range `other` takes over the 8 pixels around (x, y), and that range
 * is not flat (it spans an edge or a steep gradient). The usual neighbourhood tolerance of image
 * comparisons: a triangle edge or silhouette placed a fraction of a pixel apart moves whole pixels
 * between triangles, but never outside the colours next to them. */
static int neighbourhood_explains(const uint8_t *img, const uint8_t *other, int width, int height, int x, int y)
{
    const uint8_t *p = img + 4 * ((size_t)y * (size_t)width + (size_t)x);
    int lo[4] = {255, 255, 255, 255}, hi[4] = {0, 0, 0, 0};
    for (int dy = -1; dy <= 1; dy++)
        for (int dx = -1; dx <= 1; dx++) {
            int nx = x + dx, ny = y + dy;
            if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
            const uint8_t *q = other + 4 * ((size_t)ny * (size_t)width + (size_t)nx);
            for (int c = 0; c < 4; c++) {
                if (q[c] < lo[c]) lo[c] = q[c];
                if (q[c] > hi[c]) hi[c] = q[c];
            }
        }
    int steep = 0;
    for (int c = 0; c < 4; c++) {
        if (p[c] < lo[c] - 4 || p[c] > hi[c] + 4) return 0;
        if (hi[c] - lo[c] > 4) steep = 1;
    }
    return steep;
}

int lux_imgdiff_compare(const uint8_t *a, const uint8_t *b, int width, int height,
                        const uint8_t background[3], uint8_t *heatmap, lux_imgdiff_result *result)
{
    if (!a || !b || !result || width < 1 || height < 1)
        return -1;
    static const uint8_t black[3] = {0, 0, 0};
    const uint8_t *bg = background ? background : black;
    lux_imgdiff_result r;
    memset(&r, 0, sizeof r);
    r.width = width;
    r.height = height;
    r.pixels = (uint64_t)width * (uint64_t)height;
    for (uint64_t i = 0; i < r.pixels; i++) {
        const uint8_t *pa = a + 4 * i, *pb = b + 4 * i;
        int d = 0;
        for (int c = 0; c < 4; c++) {
            int e = abs((int)pa[c] - (int)pb[c]);
            if (c < 3)
                r.sum_sq_rgb += (uint64_t)(e * e);
            if (e > d)
                d = e;
        }
        r.identical += d == 0;
        r.within1 += d <= 1;
        r.within2 += d <= 2;
        r.within4 += d <= 4;
        if (d > r.max_diff)
            r.max_diff = d;
        if (d > 4 || d > r.max_diff_interior) {
            int x = (int)(i % (uint64_t)width), y = (int)(i / (uint64_t)width);
            /* both ways: each image's pixel must be one the other image has around it. With only
             * one of the two (||), a wrong line or stripe 1-2 pixels wide in a flat area excused
             * itself: its own pixels made its neighbourhood "steep" for the other image's pixel. */
            int edge = neighbourhood_explains(a, b, width, height, x, y) && neighbourhood_explains(b, a, width, height, x, y);
            if (!edge && d > r.max_diff_interior) r.max_diff_interior = d;
            if (edge && d > 4) r.beyond4_at_edges++;
        }
        int covered_a = pa[0] != bg[0] || pa[1] != bg[1] || pa[2] != bg[2];
        int covered_b = pb[0] != bg[0] || pb[1] != bg[1] || pb[2] != bg[2];
        int mismatch = covered_a != covered_b;
        r.coverage_mismatch += (uint64_t)mismatch;
        if (heatmap) {
            lux_imgdiff_heat_color(d, mismatch, heatmap + 4 * i);
            heatmap[4 * i + 3] = 255;
        }
    }
    if (r.sum_sq_rgb == 0) {
        r.psnr = HUGE_VAL;
    } else {
        double mse = (double)r.sum_sq_rgb / (3.0 * (double)r.pixels);
        r.psnr = 10.0 * log10(255.0 * 255.0 / mse);
    }
    *result = r;
    return 0;
}

int lux_imgdiff_compare_files(const char *path_a, const char *path_b,
                              const uint8_t background[3], uint8_t **heatmap,
                              lux_imgdiff_result *result, char *err, size_t err_size)
{
    uint8_t *a = NULL, *b = NULL;
    int wa, ha, wb, hb, r = -1;
    if (heatmap)
        *heatmap = NULL;
    if (lux_png_read_rgba8(path_a, &a, &wa, &ha, err, err_size) != 0)
        return -1;
    if (lux_png_read_rgba8(path_b, &b, &wb, &hb, err, err_size) != 0)
        goto done;
    if (wa != wb || ha != hb) {
        if (err && err_size)
            snprintf(err, err_size, "%s is %dx%d but %s is %dx%d: different sizes", path_a, wa,
                     ha, path_b, wb, hb);
        goto done;
    }
    uint8_t *heat = NULL;
    if (heatmap) {
        heat = malloc((size_t)wa * (size_t)ha * 4);
        if (!heat) {
            if (err && err_size)
                snprintf(err, err_size, "%s: out of memory for the heatmap", path_a);
            goto done;
        }
    }
    lux_imgdiff_compare(a, b, wa, ha, background, heat, result);
    if (heatmap)
        *heatmap = heat;
    r = 0;
done:
    free(a);
    free(b);
    return r;
}

/* The heatmap ramp: colours at t = 0, 1/4, 2/4, 3/4, 1 along t = log2(d) / log2(255). */
static const uint8_t ramp[5][3] = {
    {0, 64, 255},  /* d = 1: blue, clearly brighter than black */
    {0, 224, 255}, /* d = 4: cyan */
    {0, 255, 64},  /* d = 16: green */
    {255, 255, 0}, /* d = 64: yellow */
    {255, 0, 0},   /* d = 255: red */
};

void lux_imgdiff_heat_color(int d, int coverage_mismatch, uint8_t rgb[3])
{
    if (coverage_mismatch) {
        rgb[0] = 255, rgb[1] = 0, rgb[2] = 255;
        return;
    }
    if (d <= 0) {
        rgb[0] = rgb[1] = rgb[2] = 0;
        return;
    }
    if (d > 255)
        d = 255;
    double t = 4.0 * log2((double)d) / log2(255.0); /* 0..4 */
    int k = (int)t;
    if (k > 3)
        k = 3;
    double f = t - k;
    for (int c = 0; c < 3; c++)
        rgb[c] = (uint8_t)lround(ramp[k][c] + f * (ramp[k + 1][c] - ramp[k][c]));
}

uint64_t lux_imgdiff_ppm_down(uint64_t count, uint64_t pixels)
{
    return pixels ? count * 1000000u / pixels : 0;
}

uint64_t lux_imgdiff_ppm_up(uint64_t count, uint64_t pixels)
{
    return pixels ? (count * 1000000u + pixels - 1) / pixels : 0;
}

/* One "key: value" line, or one JSON member (a comma after all but the last). */
static void print_kv(FILE *out, int json, const char *key, const char *value, int last)
{
    if (json)
        fprintf(out, "  \"%s\": %s%s\n", key, value, last ? "" : ",");
    else
        fprintf(out, "%s: %s\n", key, value);
}

static void print_pct(FILE *out, int json, const char *key, uint64_t ppm, int last)
{
    char value[48];
    snprintf(value, sizeof value, "%llu.%04llu", (unsigned long long)(ppm / 10000),
             (unsigned long long)(ppm % 10000));
    print_kv(out, json, key, value, last);
}

void lux_imgdiff_print(FILE *out, const lux_imgdiff_result *r, int json)
{
    char psnr[32], pixels[32], max_diff[16], coverage[32];
    if (isinf(r->psnr))
        snprintf(psnr, sizeof psnr, "%s", json ? "null" : "inf");
    else
        snprintf(psnr, sizeof psnr, "%.2f", r->psnr);
    snprintf(pixels, sizeof pixels, "%llu", (unsigned long long)r->pixels);
    snprintf(max_diff, sizeof max_diff, "%d", r->max_diff);
    snprintf(coverage, sizeof coverage, "%llu", (unsigned long long)r->coverage_mismatch);

    if (json)
        fputs("{\n", out);
    print_kv(out, json, "pixels", pixels, 0);
    print_pct(out, json, "identical", lux_imgdiff_ppm_down(r->identical, r->pixels), 0);
    print_pct(out, json, "within1", lux_imgdiff_ppm_down(r->within1, r->pixels), 0);
    print_pct(out, json, "within2", lux_imgdiff_ppm_down(r->within2, r->pixels), 0);
    print_pct(out, json, "within4", lux_imgdiff_ppm_down(r->within4, r->pixels), 0);
    print_kv(out, json, "max_diff", max_diff, 0);
    char mdi[16], b4e[32];
    snprintf(mdi, sizeof mdi, "%d", r->max_diff_interior);
    snprintf(b4e, sizeof b4e, "%llu", (unsigned long long)r->beyond4_at_edges);
    print_kv(out, json, "max_diff_interior", mdi, 0);
    print_kv(out, json, "beyond4_at_edges", b4e, 0);
    print_kv(out, json, "psnr", psnr, 0);
    print_kv(out, json, "coverage_mismatch", coverage, 0);
    print_pct(out, json, "coverage_mismatch_pct",
              lux_imgdiff_ppm_up(r->coverage_mismatch, r->pixels), 1);
    if (json)
        fputs("}\n", out);
}

int lux_imgdiff_parse_rgb(const char *text, uint8_t rgb[3])
{
    const char *p = text;
    if (!p)
        return -1;
    for (int c = 0; c < 3; c++) {
        if (*p < '0' || *p > '9')
            return -1;
        long v = 0;
        while (*p >= '0' && *p <= '9') {
            v = v * 10 + (*p++ - '0');
            if (v > 255)
                return -1;
        }
        rgb[c] = (uint8_t)v;
        if (*p != (c < 2 ? ',' : '\0'))
            return -1;
        p += c < 2;
    }
    return 0;
}
