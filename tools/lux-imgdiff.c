/* lux-imgdiff: compare two PNG images and print how far apart they are (definitions in
 * tools/imgdiff_lib.h). Exit 0 when compared, 1 when a --min/--max threshold is missed, 2 on an
 * error (bad arguments, unreadable file, different sizes, heatmap not written).
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "imgdiff_lib.h"
#include "lux/png.h"

#define EXIT_THRESHOLD 1
#define EXIT_ERROR 2

static const char usage[] =
    "usage: lux-imgdiff A.png B.png [--heatmap OUT.png] [--background R,G,B] [--json]\n"
    "                   [--min-within1 PCT] [--max-diff N] [--max-diff-interior N]\n"
    "                   [--max-coverage-pct PCT]\n"
    "Prints pixels, identical, within1, within2, within4 (% of pixels whose every channel R,G,B,A\n"
    "differs by at most 0, 1, 2, 4 levels), max_diff, max_diff_interior (over the pixels that a\n"
    "sub-pixel shift cannot explain: either image's pixel outside the other image's range over\n"
    "the 3x3 pixels around it, or where that range is flat), beyond4_at_edges (pixels beyond 4\n"
    "explained so),\n"
    "psnr (dB over RGB, inf when identical),\n"
    "coverage_mismatch and coverage_mismatch_pct (pixels that differ from the background colour,\n"
    "default 0,0,0, in exactly one image). --heatmap: black = same, blue..red for 1..255 levels,\n"
    "magenta = coverage mismatch. Exit 0 when compared, 1 when a threshold is missed, 2 on error.\n";

/* A percentage 0..100 or a level 0..255, the whole argument a number. */
static int parse_number(const char *text, double lo, double hi, double *value)
{
    char *end;
    errno = 0;
    double v = strtod(text, &end);
    if (end == text || *end != '\0' || errno != 0 || !(v >= lo && v <= hi))
        return -1;
    *value = v;
    return 0;
}

int main(int argc, char **argv)
{
    const char *paths[2] = {NULL, NULL};
    const char *heatmap_path = NULL;
    uint8_t background[3] = {0, 0, 0};
    int json = 0, npaths = 0;
    double min_within1 = -1, max_diff = -1, max_diff_interior = -1, max_coverage_pct = -1;

    for (int i = 1; i < argc; i++) {
        const char *arg = argv[i];
        const char *value = i + 1 < argc ? argv[i + 1] : NULL;
        if (!strcmp(arg, "--help") || !strcmp(arg, "-h")) {
            fputs(usage, stdout);
            return 0;
        } else if (!strcmp(arg, "--json")) {
            json = 1;
            continue;
        } else if (arg[0] == '-' && arg[1] == '-') {
            if (!value) {
                fprintf(stderr, "lux-imgdiff: %s needs a value\n", arg);
                return EXIT_ERROR;
            }
            int bad;
            if (!strcmp(arg, "--heatmap"))
                heatmap_path = value, bad = 0;
            else if (!strcmp(arg, "--background"))
                bad = lux_imgdiff_parse_rgb(value, background);
            else if (!strcmp(arg, "--min-within1"))
                bad = parse_number(value, 0, 100, &min_within1);
            else if (!strcmp(arg, "--max-diff"))
                bad = parse_number(value, 0, 255, &max_diff);
            else if (!strcmp(arg, "--max-diff-interior"))
                bad = parse_number(value, 0, 255, &max_diff_interior);
            else if (!strcmp(arg, "--max-coverage-pct"))
                bad = parse_number(value, 0, 100, &max_coverage_pct);
            else {
                fprintf(stderr, "lux-imgdiff: unknown option %s (see --help)\n", arg);
                return EXIT_ERROR;
            }
            if (bad) {
                fprintf(stderr, "lux-imgdiff: bad value for %s: '%s' (%s)\n", arg, value,
                        !strcmp(arg, "--background")     ? "want R,G,B with each 0..255"
                        : !strncmp(arg, "--max-diff", 10) ? "want 0..255"
                                                         : "want a percentage 0..100");
                return EXIT_ERROR;
            }
            i++;
        } else if (npaths < 2) {
            paths[npaths++] = arg;
        } else {
            fprintf(stderr, "lux-imgdiff: more than two images given ('%s')\n", arg);
            return EXIT_ERROR;
        }
    }
    if (npaths != 2) {
        fputs(usage, stderr);
        return EXIT_ERROR;
    }

    char err[512];
    uint8_t *heat = NULL;
    lux_imgdiff_result r;
    if (lux_imgdiff_compare_files(paths[0], paths[1], background, heatmap_path ? &heat : NULL,
                                  &r, err, sizeof err) != 0) {
        fprintf(stderr, "lux-imgdiff: %s\n", err);
        return EXIT_ERROR;
    }
    if (heatmap_path) {
        int w = lux_png_write_rgba8(heatmap_path, heat, r.width, r.height, 0, err, sizeof err);
        free(heat);
        if (w != 0) {
            fprintf(stderr, "lux-imgdiff: %s\n", err);
            return EXIT_ERROR;
        }
    }
    lux_imgdiff_print(stdout, &r, json);
    if (fflush(stdout) != 0 || ferror(stdout)) {
        fprintf(stderr, "lux-imgdiff: cannot write the results: %s\n", strerror(errno));
        return EXIT_ERROR;
    }

    /* Thresholds compare the exact counts, not the rounded percentages printed. */
    int status = 0;
    double pixels = (double)r.pixels;
    if (min_within1 >= 0 && (double)r.within1 * 100.0 < min_within1 * pixels) {
        fprintf(stderr, "lux-imgdiff: %s vs %s: within1 %.4f%% is under --min-within1 %g\n",
                paths[0], paths[1], (double)r.within1 * 100.0 / pixels, min_within1);
        status = EXIT_THRESHOLD;
    }
    if (max_diff >= 0 && r.max_diff > max_diff) {
        fprintf(stderr, "lux-imgdiff: %s vs %s: max_diff %d is over --max-diff %g\n", paths[0],
                paths[1], r.max_diff, max_diff);
        status = EXIT_THRESHOLD;
    }
    if (max_diff_interior >= 0 && r.max_diff_interior > max_diff_interior) {
        fprintf(stderr, "lux-imgdiff: %s vs %s: max_diff_interior %d is over --max-diff-interior %g\n",
                paths[0], paths[1], r.max_diff_interior, max_diff_interior);
        status = EXIT_THRESHOLD;
    }
    if (max_coverage_pct >= 0 && (double)r.coverage_mismatch * 100.0 > max_coverage_pct * pixels) {
        fprintf(stderr,
                "lux-imgdiff: %s vs %s: coverage_mismatch %.4f%% is over --max-coverage-pct %g\n",
                paths[0], paths[1], (double)r.coverage_mismatch * 100.0 / pixels,
                max_coverage_pct);
        status = EXIT_THRESHOLD;
    }
    return status;
}
