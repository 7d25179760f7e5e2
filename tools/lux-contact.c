/* lux-contact: a contact sheet of PNG images, one row per scene, a label drawn above each row.
 *
 *   lux-contact OUT.png [--background R,G,B] --label TEXT A.png B.png HEAT.png [--label ...]...
 *
 * Each --label starts a row; the images after it (one or more, normally the reference, the lux
 * image and their heatmap) are placed side by side under it. When the first two images of a row
 * have the same size, a second, smaller line under the label gives their comparison (imgdiff_lib:
 * max_diff, within1, psnr, coverage mismatch against the --background colour, default 0,0,0). A row
 * of exactly two images gets their heatmap computed as its third image. Transparent pixels are
 * composited over the sheet's grey. Exit 0 on success, 2 on an error (one line on stderr).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "imgdiff_lib.h"
#include "lux/png.h"

#define EXIT_ERROR 2

/* Layout, in output pixels. */
#define MARGIN 8           /* around the sheet and between images and rows */
#define LABEL_SCALE 2      /* each font pixel of a label is LABEL_SCALE x LABEL_SCALE */
#define STATS_SCALE 1      /* the comparison line under it */
#define GLYPH_W 5          /* the font: 5x7 pixels a glyph ... */
#define GLYPH_H 7
#define ADVANCE_W 6        /* ... one column of space after each glyph */
#define LINE_GAP 3         /* between the label and the comparison line, and under them */
static const uint8_t sheet_bg[3] = {48, 48, 48};
static const uint8_t label_fg[3] = {240, 240, 240};
static const uint8_t stats_fg[3] = {176, 176, 176};

/* A 5x7 font for ASCII 32..126 drawn for lux: 7 rows a glyph, top first; bit 4 is the leftmost
 * column. Characters outside the range are drawn as '?'. */
#define FONT_FIRST 32
#define FONT_LAST 126
static const uint8_t font5x7[FONT_LAST - FONT_FIRST + 1][GLYPH_H] = {
    {0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00}, /* space */
    {0x04, 0x04, 0x04, 0x04, 0x04, 0x00, 0x04}, /* ! */
    {0x0a, 0x0a, 0x0a, 0x00, 0x00, 0x00, 0x00}, /* " */
    {0x0a, 0x0a, 0x1f, 0x0a, 0x1f, 0x0a, 0x0a}, /* # */
    {0x04, 0x0f, 0x14, 0x0e, 0x05, 0x1e, 0x04}, /* $ */
    {0x18, 0x19, 0x02, 0x04, 0x08, 0x13, 0x03}, /* % */
    {0x0c, 0x12, 0x14, 0x08, 0x15, 0x12, 0x0d}, /* & */
    {0x04, 0x04, 0x08, 0x00, 0x00, 0x00, 0x00}, /* ' */
    {0x02, 0x04, 0x08, 0x08, 0x08, 0x04, 0x02}, /* ( */
    {0x08, 0x04, 0x02, 0x02, 0x02, 0x04, 0x08}, /* ) */
    {0x00, 0x04, 0x15, 0x0e, 0x15, 0x04, 0x00}, /* * */
    {0x00, 0x04, 0x04, 0x1f, 0x04, 0x04, 0x00}, /* + */
    {0x00, 0x00, 0x00, 0x00, 0x0c, 0x04, 0x08}, /* , */
    {0x00, 0x00, 0x00, 0x1f, 0x00, 0x00, 0x00}, /* - */
    {0x00, 0x00, 0x00, 0x00, 0x00, 0x0c, 0x0c}, /* . */
    {0x00, 0x01, 0x02, 0x04, 0x08, 0x10, 0x00}, /* / */
    {0x0e, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0e}, /* 0 */
    {0x04, 0x0c, 0x04, 0x04, 0x04, 0x04, 0x0e}, /* 1 */
    {0x0e, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1f}, /* 2 */
    {0x1f, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0e}, /* 3 */
    {0x02, 0x06, 0x0a, 0x12, 0x1f, 0x02, 0x02}, /* 4 */
    {0x1f, 0x10, 0x1e, 0x01, 0x01, 0x11, 0x0e}, /* 5 */
    {0x06, 0x08, 0x10, 0x1e, 0x11, 0x11, 0x0e}, /* 6 */
    {0x1f, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08}, /* 7 */
    {0x0e, 0x11, 0x11, 0x0e, 0x11, 0x11, 0x0e}, /* 8 */
    {0x0e, 0x11, 0x11, 0x0f, 0x01, 0x02, 0x0c}, /* 9 */
    {0x00, 0x0c, 0x0c, 0x00, 0x0c, 0x0c, 0x00}, /* : */
    {0x00, 0x0c, 0x0c, 0x00, 0x0c, 0x04, 0x08}, /* ; */
    {0x02, 0x04, 0x08, 0x10, 0x08, 0x04, 0x02}, /* < */
    {0x00, 0x00, 0x1f, 0x00, 0x1f, 0x00, 0x00}, /* = */
    {0x08, 0x04, 0x02, 0x01, 0x02, 0x04, 0x08}, /* > */
    {0x0e, 0x11, 0x01, 0x02, 0x04, 0x00, 0x04}, /* ? */
    {0x0e, 0x11, 0x01, 0x0d, 0x15, 0x15, 0x0e}, /* @ */
    {0x0e, 0x11, 0x11, 0x1f, 0x11, 0x11, 0x11}, /* A */
    {0x1e, 0x11, 0x11, 0x1e, 0x11, 0x11, 0x1e}, /* B */
    {0x0e, 0x11, 0x10, 0x10, 0x10, 0x11, 0x0e}, /* C */
    {0x1c, 0x12, 0x11, 0x11, 0x11, 0x12, 0x1c}, /* D */
    {0x1f, 0x10, 0x10, 0x1e, 0x10, 0x10, 0x1f}, /* E */
    {0x1f, 0x10, 0x10, 0x1e, 0x10, 0x10, 0x10}, /* F */
    {0x0e, 0x11, 0x10, 0x17, 0x11, 0x11, 0x0f}, /* G */
    {0x11, 0x11, 0x11, 0x1f, 0x11, 0x11, 0x11}, /* H */
    {0x0e, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0e}, /* I */
    {0x07, 0x02, 0x02, 0x02, 0x02, 0x12, 0x0c}, /* J */
    {0x11, 0x12, 0x14, 0x18, 0x14, 0x12, 0x11}, /* K */
    {0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x1f}, /* L */
    {0x11, 0x1b, 0x15, 0x15, 0x11, 0x11, 0x11}, /* M */
    {0x11, 0x11, 0x19, 0x15, 0x13, 0x11, 0x11}, /* N */
    {0x0e, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0e}, /* O */
    {0x1e, 0x11, 0x11, 0x1e, 0x10, 0x10, 0x10}, /* P */
    {0x0e, 0x11, 0x11, 0x11, 0x15, 0x12, 0x0d}, /* Q */
    {0x1e, 0x11, 0x11, 0x1e, 0x14, 0x12, 0x11}, /* R */
    {0x0f, 0x10, 0x10, 0x0e, 0x01, 0x01, 0x1e}, /* S */
    {0x1f, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04}, /* T */
    {0x11, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0e}, /* U */
    {0x11, 0x11, 0x11, 0x11, 0x11, 0x0a, 0x04}, /* V */
    {0x11, 0x11, 0x11, 0x15, 0x15, 0x15, 0x0a}, /* W */
    {0x11, 0x11, 0x0a, 0x04, 0x0a, 0x11, 0x11}, /* X */
    {0x11, 0x11, 0x0a, 0x04, 0x04, 0x04, 0x04}, /* Y */
    {0x1f, 0x01, 0x02, 0x04, 0x08, 0x10, 0x1f}, /* Z */
    {0x0e, 0x08, 0x08, 0x08, 0x08, 0x08, 0x0e}, /* [ */
    {0x00, 0x10, 0x08, 0x04, 0x02, 0x01, 0x00}, /* backslash */
    {0x0e, 0x02, 0x02, 0x02, 0x02, 0x02, 0x0e}, /* ] */
    {0x04, 0x0a, 0x11, 0x00, 0x00, 0x00, 0x00}, /* ^ */
    {0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x1f}, /* _ */
    {0x08, 0x04, 0x02, 0x00, 0x00, 0x00, 0x00}, /* ` */
    {0x00, 0x00, 0x0e, 0x01, 0x0f, 0x11, 0x0f}, /* a */
    {0x10, 0x10, 0x16, 0x19, 0x11, 0x11, 0x1e}, /* b */
    {0x00, 0x00, 0x0e, 0x10, 0x10, 0x11, 0x0e}, /* c */
    {0x01, 0x01, 0x0d, 0x13, 0x11, 0x11, 0x0f}, /* d */
    {0x00, 0x00, 0x0e, 0x11, 0x1f, 0x10, 0x0e}, /* e */
    {0x06, 0x09, 0x08, 0x1c, 0x08, 0x08, 0x08}, /* f */
    {0x00, 0x0f, 0x11, 0x11, 0x0f, 0x01, 0x0e}, /* g */
    {0x10, 0x10, 0x16, 0x19, 0x11, 0x11, 0x11}, /* h */
    {0x04, 0x00, 0x0c, 0x04, 0x04, 0x04, 0x0e}, /* i */
    {0x02, 0x00, 0x06, 0x02, 0x02, 0x12, 0x0c}, /* j */
    {0x10, 0x10, 0x12, 0x14, 0x18, 0x14, 0x12}, /* k */
    {0x0c, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0e}, /* l */
    {0x00, 0x00, 0x1a, 0x15, 0x15, 0x11, 0x11}, /* m */
    {0x00, 0x00, 0x16, 0x19, 0x11, 0x11, 0x11}, /* n */
    {0x00, 0x00, 0x0e, 0x11, 0x11, 0x11, 0x0e}, /* o */
    {0x00, 0x00, 0x1e, 0x11, 0x1e, 0x10, 0x10}, /* p */
    {0x00, 0x00, 0x0d, 0x13, 0x0f, 0x01, 0x01}, /* q */
    {0x00, 0x00, 0x16, 0x19, 0x10, 0x10, 0x10}, /* r */
    {0x00, 0x00, 0x0e, 0x10, 0x0e, 0x01, 0x1e}, /* s */
    {0x08, 0x08, 0x1c, 0x08, 0x08, 0x09, 0x06}, /* t */
    {0x00, 0x00, 0x11, 0x11, 0x11, 0x13, 0x0d}, /* u */
    {0x00, 0x00, 0x11, 0x11, 0x11, 0x0a, 0x04}, /* v */
    {0x00, 0x00, 0x11, 0x11, 0x15, 0x15, 0x0a}, /* w */
    {0x00, 0x00, 0x11, 0x0a, 0x04, 0x0a, 0x11}, /* x */
    {0x00, 0x00, 0x11, 0x11, 0x0f, 0x01, 0x0e}, /* y */
    {0x00, 0x00, 0x1f, 0x02, 0x04, 0x08, 0x1f}, /* z */
    {0x02, 0x04, 0x04, 0x08, 0x04, 0x04, 0x02}, /* { */
    {0x04, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04}, /* | */
    {0x08, 0x04, 0x04, 0x02, 0x04, 0x04, 0x08}, /* } */
    {0x00, 0x00, 0x08, 0x15, 0x02, 0x00, 0x00}, /* ~ */
};

typedef struct image {
    const char *path;
    uint8_t *rgba;        /* malloc'd; packed RGBA8 */
    int width, height;
} image;

typedef struct row {
    const char *label;
    const char **paths;   /* the row's image arguments */
    image *images;        /* calloc'd: slots = count + 1 (room for a computed heatmap) */
    int count, slots;
    char stats[160];      /* the comparison line, "" if none */
    int width, height;    /* of the whole row, label included, without the margins around it */
} row;

/* Width in pixels of text drawn at scale (no space after the last glyph). */
static int text_width(const char *text, int scale)
{
    size_t n = strlen(text);
    return n ? (int)(n * ADVANCE_W - (ADVANCE_W - GLYPH_W)) * scale : 0;
}

static void put_pixel(uint8_t *sheet, int sheet_w, int x, int y, const uint8_t rgb[3])
{
    uint8_t *p = sheet + ((size_t)y * (size_t)sheet_w + (size_t)x) * 4;
    p[0] = rgb[0], p[1] = rgb[1], p[2] = rgb[2], p[3] = 255;
}

static void draw_text(uint8_t *sheet, int sheet_w, int x0, int y0, const char *text, int scale,
                      const uint8_t rgb[3])
{
    for (const unsigned char *c = (const unsigned char *)text; *c; c++, x0 += ADVANCE_W * scale) {
        int ch = *c >= FONT_FIRST && *c <= FONT_LAST ? *c : '?';
        const uint8_t *glyph = font5x7[ch - FONT_FIRST];
        for (int gy = 0; gy < GLYPH_H; gy++)
            for (int gx = 0; gx < GLYPH_W; gx++)
                if (glyph[gy] & (0x10 >> gx))
                    for (int sy = 0; sy < scale; sy++)
                        for (int sx = 0; sx < scale; sx++)
                            put_pixel(sheet, sheet_w, x0 + gx * scale + sx, y0 + gy * scale + sy,
                                      rgb);
    }
}

/* Copy an image into the sheet, composited over the sheet's background by its alpha. */
static void draw_image(uint8_t *sheet, int sheet_w, int x0, int y0, const image *im)
{
    for (int y = 0; y < im->height; y++)
        for (int x = 0; x < im->width; x++) {
            const uint8_t *s = im->rgba + ((size_t)y * (size_t)im->width + (size_t)x) * 4;
            uint8_t *d = sheet + ((size_t)(y0 + y) * (size_t)sheet_w + (size_t)(x0 + x)) * 4;
            unsigned a = s[3];
            for (int c = 0; c < 3; c++)
                d[c] = (uint8_t)((s[c] * a + d[c] * (255 - a) + 127) / 255);
            d[3] = 255;
        }
}

/* A percentage from 1/10000 percent, 2 decimals, rounded down (up: rounded up). */
static void format_pct(char *out, size_t size, uint64_t ppm, int up)
{
    uint64_t hundredths = up ? (ppm + 99) / 100 : ppm / 100;
    snprintf(out, size, "%llu.%02llu", (unsigned long long)(hundredths / 100),
             (unsigned long long)(hundredths % 100));
}

static int label_height(const row *r)
{
    int h = GLYPH_H * LABEL_SCALE + LINE_GAP;
    if (r->stats[0])
        h += GLYPH_H * STATS_SCALE + LINE_GAP;
    return h;
}

static const char usage[] =
    "usage: lux-contact OUT.png [--background R,G,B] --label TEXT A.png B.png HEAT.png\n"
    "                   [--label TEXT A.png B.png HEAT.png]...\n"
    "One row per --label: the label, the comparison of the row's first two images, the images.\n"
    "A row of two images gets their heatmap (lux-imgdiff's) as a third.\n";

int main(int argc, char **argv)
{
    uint8_t background[3] = {0, 0, 0};
    const char *out_path = NULL;
    int status = EXIT_ERROR, nrows = 0;
    char err[512];
    row *rows = calloc((size_t)argc, sizeof *rows);
    const char **paths = calloc((size_t)argc, sizeof *paths);
    int npaths = 0;
    uint8_t *sheet = NULL;
    if (!rows || !paths) {
        fputs("lux-contact: out of memory\n", stderr);
        goto done;
    }

    /* Arguments: OUT.png, options, then rows of --label TEXT IMAGE... */
    for (int i = 1; i < argc; i++) {
        const char *arg = argv[i];
        if (!strcmp(arg, "--help") || !strcmp(arg, "-h")) {
            fputs(usage, stdout);
            status = 0;
            goto done;
        } else if (!strcmp(arg, "--background") || !strcmp(arg, "--label")) {
            if (i + 1 >= argc) {
                fprintf(stderr, "lux-contact: %s needs a value\n", arg);
                goto done;
            }
            if (arg[2] == 'b') {
                if (lux_imgdiff_parse_rgb(argv[++i], background) != 0) {
                    fprintf(stderr, "lux-contact: bad --background '%s' (want R,G,B, 0..255)\n",
                            argv[i]);
                    goto done;
                }
            } else {
                rows[nrows].label = argv[++i];
                rows[nrows].paths = paths + npaths;
                nrows++;
            }
        } else if (arg[0] == '-' && arg[1] == '-') {
            fprintf(stderr, "lux-contact: unknown option %s (see --help)\n", arg);
            goto done;
        } else if (!out_path) {
            out_path = arg;
        } else if (nrows == 0) {
            fprintf(stderr, "lux-contact: image %s before the first --label\n", arg);
            goto done;
        } else {
            paths[npaths++] = arg;
            rows[nrows - 1].count++;
        }
    }
    if (!out_path || nrows == 0) {
        fputs(usage, stderr);
        goto done;
    }

    /* Read the images, compare each row's first two, lay the rows out. */
    int sheet_w = 0, sheet_h = MARGIN;
    for (int r = 0; r < nrows; r++) {
        row *rw = &rows[r];
        if (rw->count == 0) {
            fprintf(stderr, "lux-contact: --label '%s' has no images\n", rw->label);
            goto done;
        }
        rw->slots = rw->count + 1;
        rw->images = calloc((size_t)rw->slots, sizeof *rw->images);
        if (!rw->images) {
            fputs("lux-contact: out of memory\n", stderr);
            goto done;
        }
        for (int k = 0; k < rw->count; k++) {
            image *im = &rw->images[k];
            im->path = rw->paths[k];
            if (lux_png_read_rgba8(im->path, &im->rgba, &im->width, &im->height, err,
                                   sizeof err) != 0) {
                fprintf(stderr, "lux-contact: %s\n", err);
                goto done;
            }
        }
        image *a = &rw->images[0], *b = &rw->images[1];
        if (rw->count >= 2 && a->width == b->width && a->height == b->height) {
            lux_imgdiff_result d;
            image *heat = rw->count == 2 ? &rw->images[2] : NULL;
            if (heat) {
                heat->path = "(heatmap)";
                heat->width = a->width, heat->height = a->height;
                heat->rgba = malloc((size_t)a->width * (size_t)a->height * 4);
                if (!heat->rgba) {
                    fputs("lux-contact: out of memory\n", stderr);
                    goto done;
                }
                rw->count = 3;
            }
            lux_imgdiff_compare(a->rgba, b->rgba, a->width, a->height, background,
                                heat ? heat->rgba : NULL, &d);
            char within1[24], coverage[24], psnr[24];
            format_pct(within1, sizeof within1, lux_imgdiff_ppm_down(d.within1, d.pixels), 0);
            format_pct(coverage, sizeof coverage,
                       lux_imgdiff_ppm_up(d.coverage_mismatch, d.pixels), 1);
            if (d.sum_sq_rgb == 0)
                snprintf(psnr, sizeof psnr, "inf");
            else
                snprintf(psnr, sizeof psnr, "%.2f", d.psnr);
            snprintf(rw->stats, sizeof rw->stats,
                     "max_diff %d  within1 %s%%  psnr %s dB  coverage mismatch %s%%", d.max_diff,
                     within1, psnr, coverage);
        }
        int images_w = 0, images_h = 0;
        for (int k = 0; k < rw->count; k++) {
            images_w += (k ? MARGIN : 0) + rw->images[k].width;
            if (rw->images[k].height > images_h)
                images_h = rw->images[k].height;
        }
        rw->width = images_w;
        if (text_width(rw->label, LABEL_SCALE) > rw->width)
            rw->width = text_width(rw->label, LABEL_SCALE);
        if (text_width(rw->stats, STATS_SCALE) > rw->width)
            rw->width = text_width(rw->stats, STATS_SCALE);
        rw->height = label_height(rw) + images_h;
        if (rw->width + 2 * MARGIN > sheet_w)
            sheet_w = rw->width + 2 * MARGIN;
        sheet_h += rw->height + MARGIN;
        if (sheet_w > LUX_PNG_MAX_SIZE || sheet_h > LUX_PNG_MAX_SIZE) {
            fprintf(stderr, "lux-contact: the sheet would be over %d pixels wide or high\n",
                    LUX_PNG_MAX_SIZE);
            goto done;
        }
    }

    /* Draw. */
    sheet = malloc((size_t)sheet_w * (size_t)sheet_h * 4);
    if (!sheet) {
        fputs("lux-contact: out of memory\n", stderr);
        goto done;
    }
    for (int py = 0; py < sheet_h; py++)
        for (int px = 0; px < sheet_w; px++)
            put_pixel(sheet, sheet_w, px, py, sheet_bg);
    int y = MARGIN;
    for (int r = 0; r < nrows; r++) {
        const row *rw = &rows[r];
        draw_text(sheet, sheet_w, MARGIN, y, rw->label, LABEL_SCALE, label_fg);
        if (rw->stats[0])
            draw_text(sheet, sheet_w, MARGIN, y + GLYPH_H * LABEL_SCALE + LINE_GAP, rw->stats,
                      STATS_SCALE, stats_fg);
        int x = MARGIN;
        for (int k = 0; k < rw->count; k++) {
            draw_image(sheet, sheet_w, x, y + label_height(rw), &rw->images[k]);
            x += rw->images[k].width + MARGIN;
        }
        y += rw->height + MARGIN;
    }
    if (lux_png_write_rgba8(out_path, sheet, sheet_w, sheet_h, 0, err, sizeof err) != 0) {
        fprintf(stderr, "lux-contact: %s\n", err);
        goto done;
    }
    status = 0;

done:
    for (int r = 0; r < nrows; r++) {
        if (rows[r].images)
            for (int k = 0; k < rows[r].slots; k++)
                free(rows[r].images[k].rgba);
        free(rows[r].images);
    }
    free(rows);
    free(paths);
    free(sheet);
    return status;
}
