/* imgdiff_lib: compare two RGBA8 images (lux-imgdiff, lux-contact and the tests use it).
 *
 * Definitions, per pixel, over the four channels R, G, B, A of images A and B:
 *   d              = max over the channels of |A - B|          (0..255)
 *   identical      : d == 0
 *   withinN        : d <= N                                     (N = 1, 2, 4)
 *   max_diff       = the largest d of the image
 *   psnr           = 10 log10(255^2 / MSE) dB, MSE the mean of the squared R, G, B differences
 *                    over all pixels and the three channels (alpha is not part of it); infinite
 *                    when MSE is 0
 *   covered        : the pixel's R, G, B differ from the background colour (alpha ignored)
 *   coverage_mismatch : covered in exactly one of the two images
 * Percentages are printed rounded towards "worse" (identical and withinN down, the coverage
 * mismatch up), so a single differing pixel never prints as 100% or 0%.
 *
 * Heatmap (lux_imgdiff_heat_color): black where d == 0, magenta (255,0,255) where the coverage
 * differs, else a ramp on log2(d): blue (d = 1), cyan (4), green (16), yellow (64), red (255). The
 * ramp never passes through black or magenta.
 */
#ifndef LUX_IMGDIFF_LIB_H
#define LUX_IMGDIFF_LIB_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

typedef struct lux_imgdiff_result {
    int width, height;
    uint64_t pixels;
    uint64_t identical;           /* pixel counts */
    uint64_t within1, within2, within4;
    uint64_t coverage_mismatch;
    int max_diff;                 /* 0..255 */
    /* Edge pixels: where each image's pixel lies within 4 levels of the range the other image takes
     * over the 8 pixels around it, and that range is not flat (both ways, so a wrong line in a flat
     * area cannot excuse itself): what a triangle edge or silhouette placed a sub-pixel apart
     * produces. The largest difference elsewhere (in flat or smooth
     * regions), and the count of pixels beyond 4 levels that are edge pixels. */
    int max_diff_interior;
    uint64_t beyond4_at_edges;
    uint64_t sum_sq_rgb;          /* sum of the squared R, G, B differences */
    double psnr;                  /* dB; HUGE_VAL (infinity) when sum_sq_rgb is 0 */
} lux_imgdiff_result;

/* Compare two packed RGBA8 images (stride width * 4) of the same size. background: the clear
 * colour R, G, B that counts as "not covered". heatmap: NULL, or width * height * 4 bytes that
 * receive the RGBA heatmap. 0, or -1 for a size under 1 or NULL images. */
int lux_imgdiff_compare(const uint8_t *a, const uint8_t *b, int width, int height,
                        const uint8_t background[3], uint8_t *heatmap, lux_imgdiff_result *result);

/* Read two PNG files and compare them. heatmap: NULL, or where a malloc'd heatmap is returned
 * (free() it). 0, or -1 with a one-line message in err (unreadable file, different sizes). */
int lux_imgdiff_compare_files(const char *path_a, const char *path_b,
                              const uint8_t background[3], uint8_t **heatmap,
                              lux_imgdiff_result *result, char *err, size_t err_size);

/* The heatmap colour of a pixel: max channel difference d, coverage_mismatch 0 or 1. */
void lux_imgdiff_heat_color(int d, int coverage_mismatch, uint8_t rgb[3]);

/* Percent of pixels, as 1/10000 of a percent (1000000 = 100%), rounded down or up. */
uint64_t lux_imgdiff_ppm_down(uint64_t count, uint64_t pixels);
uint64_t lux_imgdiff_ppm_up(uint64_t count, uint64_t pixels);

/* Print the result: "key: value" lines (pixels, identical, within1, within2, within4, max_diff,
 * psnr, coverage_mismatch, coverage_mismatch_pct), or the same keys as a JSON object (psnr null
 * when infinite, JSON having no infinity). Percentages with 4 decimals, psnr with 2 or "inf". */
void lux_imgdiff_print(FILE *out, const lux_imgdiff_result *result, int json);

/* Parse "R,G,B" (each 0..255) into rgb. 0, or -1 if malformed. */
int lux_imgdiff_parse_rgb(const char *text, uint8_t rgb[3]);

#endif /* LUX_IMGDIFF_LIB_H */
