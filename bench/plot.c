/* lux-bench-plot: the bar chart of bench/results.png (frames/s per scene and configuration).
 *
 *   lux-bench-plot OUT.png DATA.txt
 *
 * DATA.txt, one record per line, fields separated by tabs:
 *   title  TEXT                     the chart's title (once)
 *   note   TEXT                     a line under the title (any number)
 *   panel  NAME  UNIT               starts a panel (one per scene), its bars follow
 *   bar    LABEL VALUE COLOUR       COLOUR 0..7 indexes the legend; VALUE < 0: not measured
 *   legend COLOUR TEXT              a legend entry
 * Text is drawn with a built-in 5x7 font (upper case; lower case is shown as upper case).
 * Written through the project's PNG component (include/lux/png.h).
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lux/png.h"

#define MAX_PANELS 12
#define MAX_BARS 16
#define MAX_LEGEND 8
#define MAX_NOTES 6
#define TEXT_MAX 160

typedef struct bar { char label[TEXT_MAX]; double value; int colour; } bar;
typedef struct panel { char name[TEXT_MAX], unit[TEXT_MAX]; bar bars[MAX_BARS]; int nbars; } panel;

static panel g_panels[MAX_PANELS];
static int g_npanels;
static char g_title[TEXT_MAX];
static char g_notes[MAX_NOTES][TEXT_MAX];
static int g_nnotes;
static char g_legend[MAX_LEGEND][TEXT_MAX];
static int g_has_legend[MAX_LEGEND];

static const uint8_t k_palette[MAX_LEGEND][3] = {
    {230, 120, 40}, {250, 170, 90}, {40, 110, 200}, {110, 170, 240},
    {60, 160, 80}, {130, 210, 140}, {150, 150, 150}, {200, 80, 160},
};

/* ---- image and font ------------------------------------------------------------------------ */

static uint8_t *g_img;
static int g_w, g_h;

static void put(int x, int y, const uint8_t c[3])
{
    if (x < 0 || y < 0 || x >= g_w || y >= g_h) return;
    uint8_t *p = g_img + ((size_t)y * (size_t)g_w + (size_t)x) * 4;
    p[0] = c[0]; p[1] = c[1]; p[2] = c[2]; p[3] = 255;
}

static void rect(int x0, int y0, int x1, int y1, const uint8_t c[3])
{
    for (int y = y0; y < y1; y++)
        for (int x = x0; x < x1; x++) put(x, y, c);
}

/* 5x7 glyphs, rows top to bottom, bit 4 the leftmost column. */
typedef struct glyph { char ch; uint8_t rows[7]; } glyph;
static const glyph k_font[] = {
    {'0', {14, 17, 19, 21, 25, 17, 14}}, {'1', {4, 12, 4, 4, 4, 4, 14}},
    {'2', {14, 17, 1, 2, 4, 8, 31}},     {'3', {31, 2, 4, 2, 1, 17, 14}},
    {'4', {2, 6, 10, 18, 31, 2, 2}},     {'5', {31, 16, 30, 1, 1, 17, 14}},
    {'6', {6, 8, 16, 30, 17, 17, 14}},   {'7', {31, 1, 2, 4, 8, 8, 8}},
    {'8', {14, 17, 17, 14, 17, 17, 14}}, {'9', {14, 17, 17, 15, 1, 2, 12}},
    {'A', {14, 17, 17, 31, 17, 17, 17}}, {'B', {30, 17, 17, 30, 17, 17, 30}},
    {'C', {14, 17, 16, 16, 16, 17, 14}}, {'D', {28, 18, 17, 17, 17, 18, 28}},
    {'E', {31, 16, 16, 30, 16, 16, 31}}, {'F', {31, 16, 16, 30, 16, 16, 16}},
    {'G', {14, 17, 16, 23, 17, 17, 15}}, {'H', {17, 17, 17, 31, 17, 17, 17}},
    {'I', {14, 4, 4, 4, 4, 4, 14}},      {'J', {7, 2, 2, 2, 2, 18, 12}},
    {'K', {17, 18, 20, 24, 20, 18, 17}}, {'L', {16, 16, 16, 16, 16, 16, 31}},
    {'M', {17, 27, 21, 21, 17, 17, 17}}, {'N', {17, 17, 25, 21, 19, 17, 17}},
    {'O', {14, 17, 17, 17, 17, 17, 14}}, {'P', {30, 17, 17, 30, 16, 16, 16}},
    {'Q', {14, 17, 17, 17, 21, 18, 13}}, {'R', {30, 17, 17, 30, 20, 18, 17}},
    {'S', {15, 16, 16, 14, 1, 1, 30}},   {'T', {31, 4, 4, 4, 4, 4, 4}},
    {'U', {17, 17, 17, 17, 17, 17, 14}}, {'V', {17, 17, 17, 17, 17, 10, 4}},
    {'W', {17, 17, 17, 21, 21, 21, 10}}, {'X', {17, 17, 10, 4, 10, 17, 17}},
    {'Y', {17, 17, 17, 10, 4, 4, 4}},    {'Z', {31, 1, 2, 4, 8, 16, 31}},
    {'.', {0, 0, 0, 0, 0, 12, 12}},      {',', {0, 0, 0, 0, 12, 4, 8}},
    {':', {0, 12, 12, 0, 12, 12, 0}},    {'/', {0, 1, 2, 4, 8, 16, 0}},
    {'-', {0, 0, 0, 31, 0, 0, 0}},       {'(', {2, 4, 8, 8, 8, 4, 2}},
    {')', {8, 4, 2, 2, 2, 4, 8}},        {'%', {24, 25, 2, 4, 8, 19, 3}},
    {'=', {0, 0, 31, 0, 31, 0, 0}},      {'+', {0, 4, 4, 31, 4, 4, 0}},
    {'_', {0, 0, 0, 0, 0, 0, 31}},       {'<', {2, 4, 8, 16, 8, 4, 2}},
    {'>', {8, 4, 2, 1, 2, 4, 8}},        {'*', {0, 4, 21, 14, 21, 4, 0}},
    {'#', {10, 10, 31, 10, 31, 10, 10}}, {'\'', {12, 4, 8, 0, 0, 0, 0}},
    {'?', {14, 17, 1, 2, 4, 0, 4}},      {'!', {4, 4, 4, 4, 4, 0, 4}},
};

static const uint8_t *glyph_rows(char ch)
{
    if (ch >= 'a' && ch <= 'z') ch = (char)(ch - 'a' + 'A');
    for (size_t i = 0; i < sizeof k_font / sizeof k_font[0]; i++)
        if (k_font[i].ch == ch) return k_font[i].rows;
    return NULL; /* blank */
}

/* Width in pixels of text at scale s: 6 columns a character (5 and a gap). */
static int text_width(const char *t, int s) { return (int)strlen(t) * 6 * s; }

static void text(int x, int y, const char *t, int s, const uint8_t c[3])
{
    for (; *t; t++, x += 6 * s) {
        const uint8_t *rows = glyph_rows(*t);
        if (!rows) continue;
        for (int r = 0; r < 7; r++)
            for (int col = 0; col < 5; col++)
                if (rows[r] & (16 >> col)) rect(x + col * s, y + r * s, x + (col + 1) * s, y + (r + 1) * s, c);
    }
}

/* ---- input --------------------------------------------------------------------------------- */

static int split_tabs(char *line, char **f, int max)
{
    int n = 0;
    char *p = line;
    while (n < max) {
        f[n++] = p;
        char *t = strchr(p, '\t');
        if (!t) break;
        *t = 0;
        p = t + 1;
    }
    return n;
}

static void copy_text(char *dst, const char *src)
{
    snprintf(dst, TEXT_MAX, "%s", src);
}

static int read_data(const char *path)
{
    FILE *f = fopen(path, "r");
    if (!f) { fprintf(stderr, "lux-bench-plot: %s: cannot open\n", path); return -1; }
    char line[1024];
    int ln = 0;
    while (fgets(line, sizeof line, f)) {
        ln++;
        line[strcspn(line, "\r\n")] = 0;
        if (!line[0]) continue;
        char *fld[5];
        int n = split_tabs(line, fld, 5);
        if (strcmp(fld[0], "title") == 0 && n >= 2) copy_text(g_title, fld[1]);
        else if (strcmp(fld[0], "note") == 0 && n >= 2) {
            if (g_nnotes < MAX_NOTES) copy_text(g_notes[g_nnotes++], fld[1]);
        } else if (strcmp(fld[0], "panel") == 0 && n >= 2 && g_npanels < MAX_PANELS) {
            panel *p = &g_panels[g_npanels++];
            copy_text(p->name, fld[1]);
            copy_text(p->unit, n >= 3 ? fld[2] : "");
        } else if (strcmp(fld[0], "bar") == 0 && n >= 4 && g_npanels > 0) {
            panel *p = &g_panels[g_npanels - 1];
            if (p->nbars >= MAX_BARS) continue;
            bar *b = &p->bars[p->nbars++];
            char *end1, *end2;
            copy_text(b->label, fld[1]);
            b->value = strtod(fld[2], &end1);
            long c = strtol(fld[3], &end2, 10);
            if (end1 == fld[2] || *end1 || end2 == fld[3] || *end2 || c < 0 || c >= MAX_LEGEND || !isfinite(b->value)) {
                fprintf(stderr, "lux-bench-plot: %s:%d: bad bar (want LABEL, VALUE, COLOUR 0..%d)\n", path, ln,
                        MAX_LEGEND - 1);
                fclose(f);
                return -1;
            }
            b->colour = (int)c;
        } else if (strcmp(fld[0], "legend") == 0 && n >= 3) {
            char *end;
            long c = strtol(fld[1], &end, 10);
            if (end == fld[1] || *end || c < 0 || c >= MAX_LEGEND) {
                fprintf(stderr, "lux-bench-plot: %s:%d: bad legend colour\n", path, ln);
                fclose(f);
                return -1;
            }
            copy_text(g_legend[(int)c], fld[2]);
            g_has_legend[(int)c] = 1;
        } else {
            fprintf(stderr, "lux-bench-plot: %s:%d: bad record\n", path, ln);
            fclose(f);
            return -1;
        }
    }
    fclose(f);
    return 0;
}

/* ---- drawing ------------------------------------------------------------------------------- */

/* A round number >= v: 1, 2 or 5 times a power of ten. */
static double nice_ceil(double v)
{
    if (!(v > 0)) return 1;
    double p = pow(10, floor(log10(v)));
    double m = v / p;
    return (m <= 1 ? 1 : m <= 2 ? 2 : m <= 5 ? 5 : 10) * p;
}

static void format_value(char *buf, size_t n, double v)
{
    if (v == 0) snprintf(buf, n, "0");
    else if (v >= 100) snprintf(buf, n, "%.0f", v);
    else if (v >= 10) snprintf(buf, n, "%.1f", v);
    else snprintf(buf, n, "%.2f", v);
}

static void draw_panel(const panel *p, int x0, int y0, int pw, int ph)
{
    static const uint8_t ink[3] = {30, 30, 30}, grid[3] = {225, 225, 225}, axis[3] = {120, 120, 120};
    static const uint8_t frame[3] = {250, 250, 250};
    rect(x0, y0, x0 + pw, y0 + ph, frame);
    text(x0 + 10, y0 + 8, p->name, 2, ink);
    int top = y0 + 40, bottom = y0 + ph - 20, left = x0 + 60, right = x0 + pw - 10;
    double vmax = 0;
    for (int i = 0; i < p->nbars; i++) if (p->bars[i].value > vmax) vmax = p->bars[i].value;
    double ymax = nice_ceil(vmax * 1.12);
    char buf[64];
    for (int k = 0; k <= 4; k++) {
        int y = bottom - (int)((bottom - top) * k / 4.0);
        rect(left, y, right, y + 1, grid);
        format_value(buf, sizeof buf, ymax * k / 4);
        text(left - 6 - text_width(buf, 1), y - 3, buf, 1, axis);
    }
    text(x0 + 10, y0 + 28, p->unit, 1, axis);
    rect(left, top, left + 1, bottom, axis);
    rect(left, bottom, right, bottom + 1, axis);
    if (p->nbars == 0) return;
    int slot = (right - left) / p->nbars, bw = slot * 7 / 10 < 48 ? slot * 7 / 10 : 48;
    for (int i = 0; i < p->nbars; i++) {
        const bar *b = &p->bars[i];
        int bx = left + i * slot + (slot - bw) / 2;
        if (b->value < 0) {
            text(bx + bw / 2 - text_width("N/A", 1) / 2, bottom - 12, "N/A", 1, axis);
            continue;
        }
        int bh = (int)((bottom - top) * (b->value / ymax) + 0.5);
        rect(bx, bottom - bh, bx + bw, bottom, k_palette[b->colour]);
        format_value(buf, sizeof buf, b->value);
        text(bx + bw / 2 - text_width(buf, 1) / 2, bottom - bh - 10, buf, 1, ink);
    }
}

int main(int argc, char **argv)
{
    if (argc != 3) {
        fprintf(stderr, "usage: lux-bench-plot OUT.png DATA.txt\n");
        return 2;
    }
    if (read_data(argv[2]) != 0) return 1;
    if (g_npanels == 0) { fprintf(stderr, "lux-bench-plot: %s: no panel\n", argv[2]); return 1; }
    int cols = g_npanels < 3 ? g_npanels : 3, rows = (g_npanels + cols - 1) / cols;
    int pw = 460, ph = 300, gap = 14;
    int head = 46 + 14 * g_nnotes, legend_h = 40;
    g_w = cols * pw + (cols + 1) * gap;
    g_h = head + rows * ph + (rows + 1) * gap + legend_h;
    g_img = malloc((size_t)g_w * (size_t)g_h * 4);
    if (!g_img) { fprintf(stderr, "lux-bench-plot: out of memory\n"); return 1; }
    static const uint8_t bg[3] = {236, 236, 240}, ink[3] = {20, 20, 20}, grey[3] = {90, 90, 90};
    rect(0, 0, g_w, g_h, bg);
    text(gap, 12, g_title, 3, ink);
    for (int i = 0; i < g_nnotes; i++) text(gap, 42 + 14 * i, g_notes[i], 1, grey);
    for (int i = 0; i < g_npanels; i++) {
        int c = i % cols, r = i / cols;
        draw_panel(&g_panels[i], gap + c * (pw + gap), head + gap + r * (ph + gap), pw, ph);
    }
    int lx = gap, ly = g_h - legend_h + 8;
    for (int c = 0; c < MAX_LEGEND; c++) {
        if (!g_has_legend[c]) continue;
        rect(lx, ly, lx + 18, ly + 14, k_palette[c]);
        text(lx + 24, ly + 3, g_legend[c], 1, ink);
        lx += 24 + text_width(g_legend[c], 1) + 24;
    }
    char err[256];
    int rc = lux_png_write_rgba8(argv[1], g_img, g_w, g_h, 0, err, sizeof err);
    free(g_img);
    if (rc != 0) { fprintf(stderr, "lux-bench-plot: %s\n", err); return 1; }
    return 0;
}
