/* lux_scene: every command parsed and rendered with golden properties (pixels, matrices, light
 * and material state), every error path with its message and line, `frame` substitution, the same
 * scene as a script and as C calls giving the same bytes (float and fixed), and every file of
 * examples/scenes rendered. */
#define _POSIX_C_SOURCE 200809L
#include <dirent.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cmocka.h>

#include "obj/lux_obj.h"
#include "scene/lux_scene.h"
#include "shapes/lux_shapes.h"

#define EXAMPLES "examples/scenes"

static char tmpdir[512];

static const char *tmp_path(const char *name)
{
    static char path[1024];
    snprintf(path, sizeof path, "%s/%s", tmpdir, name);
    return path;
}

static void write_file(const char *name, const char *text)
{
    FILE *f = fopen(tmp_path(name), "wb");
    assert_non_null(f);
    assert_int_equal(fwrite(text, 1, strlen(text), f), strlen(text));
    fclose(f);
}

/* ---- rendering helpers ---------------------------------------------------------------------- */

typedef struct image {
    int w, h;
    lux_numeric numeric;
    uint8_t *color;   /* RGBA8888 */
    uint32_t *depth;
    void *mem;
    lux_context *ctx; /* kept after the render, for state queries */
} image;

static void image_free(image *im)
{
    free(im->color);
    free(im->depth);
    free(im->mem);
    memset(im, 0, sizeof *im);
}

static void image_init(image *im, int w, int h, lux_numeric numeric)
{
    lux_desc d;
    memset(im, 0, sizeof *im);
    im->w = w;
    im->h = h;
    im->numeric = numeric;
    im->color = (uint8_t *)calloc((size_t)w * (size_t)h, 4);
    im->depth = (uint32_t *)calloc((size_t)w * (size_t)h, 4);
    im->mem = malloc(lux_context_size());
    assert_non_null(im->color);
    assert_non_null(im->depth);
    assert_non_null(im->mem);
    memset(&d, 0, sizeof d);
    d.width = w;
    d.height = h;
    d.numeric = numeric;
    d.color = im->color;
    d.depth = im->depth;
    assert_int_equal(lux_init(&im->ctx, im->mem, lux_context_size(), &d), LUX_OK);
}

static lux_scene *parse_ok(const char *text)
{
    lux_scene *s = NULL;
    char err[1024];
    if (lux_scene_parse(text, strlen(text), "t.scene", tmpdir, &s, err, sizeof err) != 0)
        fail_msg("unexpected parse error: %s", err);
    return s;
}

/* Parse, check and render `text` for `frame` into a fresh image of the scene's size. */
static void render_numeric(const char *text, int frame, image *im, lux_numeric numeric)
{
    lux_scene *s = parse_ok(text);
    char err[1024];
    int w, h;
    if (lux_scene_check(s, frame, err, sizeof err) != 0)
        fail_msg("unexpected check error: %s", err);
    lux_scene_size(s, frame, &w, &h);
    image_init(im, w, h, numeric);
    if (lux_scene_render(s, im->ctx, frame, err, sizeof err) != 0)
        fail_msg("unexpected render error: %s", err);
    assert_int_equal(lux_finish(im->ctx), LUX_OK);
    lux_scene_free(s);
}

static void render(const char *text, int frame, image *im)
{
    render_numeric(text, frame, im, LUX_FLOAT);
}

/* Pixel at x, y counted from the top row (the buffer's order). */
static const uint8_t *px(const image *im, int x, int y)
{
    return im->color + 4 * ((size_t)y * (size_t)im->w + (size_t)x);
}

static void expect_rgba(const image *im, int x, int y, int r, int g, int b, int a, int tol)
{
    const uint8_t *p = px(im, x, y);
    if (abs(p[0] - r) > tol || abs(p[1] - g) > tol || abs(p[2] - b) > tol || abs(p[3] - a) > tol)
        fail_msg("pixel (%d, %d) is %d %d %d %d, expected %d %d %d %d (+-%d)", x, y, p[0], p[1],
                 p[2], p[3], r, g, b, a, tol);
}

#define SQUARE(z) \
    "begin quads\nvertex -1 -1 " #z "\nvertex 1 -1 " #z "\nvertex 1 1 " #z "\nvertex -1 1 " #z "\nend\n"
/* a square around the centre pixel small enough that per-vertex lighting equals the centre's */
#define SMALL "scale 0.01 0.01 1\n" SQUARE(0)
/* +z towards the viewer (glOrtho's near plane at z = 1), with depth test and unit normals */
#define VIEW "matrix_mode projection\northo -1 1 -1 1 -1 1\nmatrix_mode modelview\n" \
             "enable depth_test\nenable normalize\n"
#define LIT "enable lighting\nenable light0\nlight_model ambient 0 0 0 1\n"

/* ---- errors --------------------------------------------------------------------------------- */

typedef struct error_case {
    const char *text;
    int line;
    const char *message; /* a part of the message after "t.scene:LINE: " */
} error_case;

static void expect_parse_error(const char *text, size_t size, int line, const char *message)
{
    lux_scene *s = (lux_scene *)1;
    char err[1024], prefix[64];
    memset(err, 0, sizeof err);
    if (lux_scene_parse(text, size, "t.scene", tmpdir, &s, err, sizeof err) != -1)
        fail_msg("accepted: %s", text);
    assert_null(s);
    snprintf(prefix, sizeof prefix, "t.scene:%d: ", line);
    if (strncmp(err, prefix, strlen(prefix)) != 0 || !strstr(err, message))
        fail_msg("script '%.60s': message '%s', expected '%s...%s'", text, err, prefix, message);
    assert_null(strchr(err, '\n'));
}

static void test_parse_errors(void **state)
{
    static const error_case cases[] = {
        {"rotat 1 0 0 0\n", 1, "unknown command 'rotat'"},
        {"\n\ntranslate 1 2\n", 3, "wrong number of arguments to 'translate' (usage: translate X Y Z)"},
        {"translate 1 2 3 4\n", 1, "wrong number of arguments to 'translate'"},
        {"translate 1,5 0 0\n", 1, "bad number '1,5'"},
        {"translate nan 0 0\n", 1, "bad number 'nan'"},
        {"translate inf 0 0\n", 1, "bad number 'inf'"},
        {"translate 0x10 0 0\n", 1, "bad number '0x10'"},
        {"translate 1e39 0 0\n", 1, "number out of range '1e39'"},
        {"translate 1e 0 0\n", 1, "bad number '1e'"},
        {"translate . 0 0\n", 1, "bad number '.'"},
        {"translate frames 0 0\n", 1, "bad number 'frames'"},
        {"size 320.5 240\n", 1, "'size' expects an integer, got '320.5'"},
        {"size 10 10\n# c\nsize 20 20\n", 3, "size given twice (first at line 1)"},
        {"clear_color 1 1\n", 1, "wrong number of arguments to 'clear_color'"},
        {"clear 1\n", 1, "wrong number of arguments to 'clear'"},
        {"identity x\n", 1, "wrong number of arguments to 'identity'"},
        {"push 1\n", 1, "wrong number of arguments to 'push'"},
        {"enable fog\n", 1, "unknown capability 'fog'"},
        {"disable\n", 1, "wrong number of arguments to 'disable'"},
        {"matrix_mode texture\n", 1, "unknown matrix mode 'texture'"},
        {"shade_model glossy\n", 1, "unknown shade model 'glossy' (one of: smooth, flat, phong)"},
        {"front_face left\n", 1, "unknown front face 'left'"},
        {"hint perspective_correction\n", 1, "wrong number of arguments to 'hint'"},
        {"hint shade fastest\n", 1,
         "unknown hint 'shade' (one of: perspective_correction, point_smooth, line_smooth, polygon_smooth, fog, generate_mipmap)"},
        {"hint perspective_correction quick\n", 1, "unknown hint mode 'quick' (one of: dont_care, fastest, nicest)"},
        {"cull_face none\n", 1, "unknown face 'none'"},
        {"perspective 45 1 1\n", 1, "wrong number of arguments to 'perspective'"},
        {"ortho 0 1 0 1 0\n", 1, "wrong number of arguments to 'ortho'"},
        {"frustum 0 1 0 1 0 1 2\n", 1, "wrong number of arguments to 'frustum'"},
        {"lookat 0 0 5 0 0 0 0 1\n", 1, "wrong number of arguments to 'lookat'"},
        {"rotate 1 0 0\n", 1, "wrong number of arguments to 'rotate'"},
        {"light 0 colour 1 1 1\n", 1, "unknown light parameter 'colour'"},
        {"light 0 position 1 1 1\n", 1, "wrong number of arguments to 'light N position'"},
        {"light 0 diffuse 1 1\n", 1, "wrong number of arguments to 'light N diffuse'"},
        {"light 0 spot_cutoff\n", 1, "wrong number of arguments to 'light'"},
        {"light 0 spot_direction 1 1 1 1\n", 1, "wrong number of arguments"},
        {"light 1.5 diffuse 1 1 1\n", 1, "'light' expects an integer, got '1.5'"},
        {"light_model ambient 1 1\n", 1, "wrong number of arguments to 'light_model ambient'"},
        {"light_model two_side 1 1\n", 1, "wrong number of arguments to 'light_model two_side'"},
        {"light_model local_viewer 0.5\n", 1, "expects an integer"},
        {"light_model fog 1\n", 1, "unknown light model parameter 'fog'"},
        {"material side diffuse 1 1 1\n", 1, "unknown face 'side'"},
        {"material front shine 1\n", 1, "unknown material parameter 'shine'"},
        {"material front shininess 1 2\n", 1, "wrong number of arguments"},
        {"material front diffuse 1 1 1 1 1\n", 1, "wrong number of arguments"},
        {"color_material front glow\n", 1, "unknown material parameter 'glow'"},
        {"pop\n", 1, "stack underflow: pop without a matching push on the modelview stack"},
        {"matrix_mode projection\npush\npush\n", 3,
         "stack overflow: push on a full projection stack (2 matrices)"},
        {"matrix_mode projection\npush\nmatrix_mode modelview\npop\n", 4, "stack underflow"},
        {"push\npop\npop\n", 3, "stack underflow"},
        {"begin triangles\nbegin triangles\n", 2, "begin inside begin (the open one is at line 1)"},
        {"end\n", 1, "end without begin"},
        {"\nbegin triangles\nvertex 0 0 0\n", 2, "begin without end"},
        {"begin triangles\ntranslate 1 0 0\nend\n", 2,
         "'translate' between begin (line 1) and end: only color, normal and vertex"},
        {"begin quads\nsphere 1 8 8\nend\n", 2, "'sphere' between begin"},
        {"begin triangles\nclear\nend\n", 2, "'clear' between begin"},
        {"begin lines\n", 1, "unknown primitive 'lines'"},
        {"begin\n", 1, "wrong number of arguments to 'begin'"},
        {"vertex 0 0 0\n", 1, "vertex outside begin/end"},
        {"begin triangles\nvertex 0 0\nend\n", 2, "wrong number of arguments to 'vertex'"},
        {"begin triangles\nnormal 0 0\nend\n", 2, "wrong number of arguments to 'normal'"},
        {"color 1 1 1 1 1\n", 1, "wrong number of arguments to 'color'"},
        {"obj\n", 1, "wrong number of arguments to 'obj'"},
        {"\nobj missing.obj\n", 2, "obj: "},
        {"obj missing.obj\n", 1, "missing.obj: cannot open: No such file or directory"},
        {"obj sq.obj glossy\n", 1, "obj: unknown option 'glossy'"},
        {"obj sq.obj mtl mtl\n", 1, "obj: 'mtl' given twice"},
        {"obj sq.obj smooth 30 mtl smooth\n", 1, "obj: 'smooth' given twice"},
        {"obj sq.obj smooth 200\n", 1, "obj: crease angle 200 outside 0..180"},
        {"obj sq.obj smooth frame\n", 1, "cannot be 'frame'"},
        {"obj bad.obj\n", 1, "obj: "},
        {"sphere 1 8.5 8\n", 1, "'sphere' expects an integer, got '8.5'"},
        {"sphere 1 8\n", 1, "wrong number of arguments to 'sphere' (usage: sphere RADIUS SLICES STACKS)"},
        {"cube\n", 1, "wrong number of arguments to 'cube'"},
        {"cone 1 1 8\n", 1, "wrong number of arguments to 'cone'"},
        {"cylinder 1 1 8\n", 1, "usage: cylinder RADIUS HEIGHT SLICES STACKS"},
        {"torus 1 2 3\n", 1, "wrong number of arguments to 'torus'"},
        {"teapot 1 2 3\n", 1, "usage: teapot SIZE [GRID]"},
        {"translate \"1 0 0\n", 1, "unterminated quote"},
        {"obj \"sq.obj\"mtl\n", 1, "a quoted word must be followed by a blank"},
        {"translate 1 0 0\x01\n", 1, "binary data (byte 0x01)"},
        {"# fine\nclear\x7f\n", 2, "binary data (byte 0x7f)"},
        {"size 8 8\n# caf\xe9\n", 2, "not UTF-8 text (byte 0xe9 at column 6"}, /* Latin-1 */
        {"# \xc0\xaf overlong\n", 1, "not UTF-8 text (byte 0xc0 at column 3"},
        {"# \xed\xa0\x80 surrogate\n", 1, "not UTF-8 text (byte 0xed at column 3"},
        {"# \xf4\x90\x80\x80 above U+10FFFF\n", 1, "not UTF-8 text (byte 0xf4 at column 3"},
        {"# cut \xe2\x82\n", 1, "not UTF-8 text (byte 0xe2 at column 7"},
        {"\x89PNG\r\n\x1a\n", 1, "not UTF-8 text (byte 0x89 at column 1"}, /* a PNG */
        {"a b c d e f g h i j k l m n o p q\n", 1, "too many arguments (at most 15 after the command)"},
        {"a b c d e f g h i j k l m n o p\n", 1, "unknown command 'a'"}, /* 15 arguments: split */
        {"translate 1 0 0\rscale 1 1 1\n", 1, "stray carriage return"},
    };
    size_t i;
    char push32[32 * 5 + 1], longline[LUX_SCENE_MAX_LINE + 100];
    (void)state;
    write_file("sq.obj", "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nf 1 2 3 4\n");
    write_file("bad.obj", "v 0 0 0\nf 1 2 3\n");
    for (i = 0; i < sizeof cases / sizeof cases[0]; i++)
        expect_parse_error(cases[i].text, strlen(cases[i].text), cases[i].line, cases[i].message);
    /* the OBJ's own file and line come through */
    expect_parse_error("obj bad.obj\n", 12, 1, "bad.obj:2: vertex index '2' out of range");

    /* 31 pushes fit the 32-matrix modelview stack, the 32nd overflows */
    for (i = 0; i < 32; i++)
        memcpy(push32 + 5 * i, "push\n", 5);
    push32[sizeof push32 - 1] = '\0';
    lux_scene_free(parse_ok("push\npush\n"));
    {
        char ok[31 * 5 + 1];
        memcpy(ok, push32, 31 * 5);
        ok[31 * 5] = '\0';
        lux_scene_free(parse_ok(ok));
    }
    expect_parse_error(push32, strlen(push32), 32,
                       "stack overflow: push on a full modelview stack (32 matrices)");

    /* a line of 4096 bytes is fine, one more is not */
    memset(longline, ' ', sizeof longline);
    memcpy(longline, "clear", 5);
    longline[LUX_SCENE_MAX_LINE] = '\n';
    lux_scene_free(parse_ok((longline[LUX_SCENE_MAX_LINE + 1] = '\0', longline)));
    longline[LUX_SCENE_MAX_LINE] = ' ';
    longline[LUX_SCENE_MAX_LINE + 1] = '\n';
    longline[LUX_SCENE_MAX_LINE + 2] = '\0';
    expect_parse_error(longline, strlen(longline), 1, "line longer than 4096 bytes");
    /* the limit leaves out the line's end, CR LF as LF (a 4096-byte line then CR LF was refused);
     * a CR that does not end the line still counts */
    longline[LUX_SCENE_MAX_LINE] = '\r';
    longline[LUX_SCENE_MAX_LINE + 1] = '\n';
    lux_scene_free(parse_ok(longline));
    longline[LUX_SCENE_MAX_LINE + 1] = ' ';
    longline[LUX_SCENE_MAX_LINE + 2] = '\n';
    longline[LUX_SCENE_MAX_LINE + 3] = '\0';
    expect_parse_error(longline, strlen(longline), 1, "line longer than 4096 bytes");

    /* UTF-16 with and without a byte-order mark, and a NUL byte */
    expect_parse_error("\xFF\xFEs\0i\0z\0e\0", 10, 1, "UTF-16 text");
    expect_parse_error("\xFE\xFF\0s\0i", 6, 1, "UTF-16 text");
    expect_parse_error("s\0i\0z\0e\0", 8, 1, "UTF-16 text");
    expect_parse_error("clear\nclear\0\n", 13, 2, "binary data (byte 0x00)");
}

static void test_load_errors(void **state)
{
    lux_scene *s = (lux_scene *)1;
    char err[1024];
    (void)state;
    assert_int_equal(lux_scene_load("/nonexistent/a.scene", &s, err, sizeof err), -1);
    assert_null(s);
    assert_string_equal(err, "/nonexistent/a.scene: cannot open: No such file or directory");
    write_file("e.scene", "clear\n\nbogus\n");
    assert_int_equal(lux_scene_load(tmp_path("e.scene"), &s, err, sizeof err), -1);
    assert_non_null(strstr(err, "e.scene:3: unknown command 'bogus'"));
    assert_int_equal(strncmp(err, tmp_path("e.scene"), strlen(tmp_path("e.scene"))), 0);
    assert_int_equal(lux_scene_load(NULL, &s, err, sizeof err), -1);
    /* a script of exactly LUX_SCENE_MAX_FILE_SIZE bytes is read (it was refused), one more is not */
    {
        FILE *f = fopen(tmp_path("big.scene"), "wb");
        static char chunk[1 << 16];
        size_t left = LUX_SCENE_MAX_FILE_SIZE - 9;
        assert_non_null(f);
        fputs("size 8 8\n", f);
        memset(chunk, ' ', sizeof chunk);
        for (size_t i = 0; i < sizeof chunk; i += 64) chunk[i] = '\n';
        while (left > 0) {
            size_t n = left < sizeof chunk ? left : sizeof chunk;
            assert_int_equal(fwrite(chunk, 1, n, f), n);
            left -= n;
        }
        fclose(f);
        assert_int_equal(lux_scene_load(tmp_path("big.scene"), &s, err, sizeof err), 0);
        lux_scene_free(s);
        f = fopen(tmp_path("big.scene"), "ab");
        assert_non_null(f);
        fputc('\n', f);
        fclose(f);
        assert_int_equal(lux_scene_load(tmp_path("big.scene"), &s, err, sizeof err), -1);
        assert_non_null(strstr(err, "file larger than 64 MiB"));
        remove(tmp_path("big.scene"));
    }
}

/* ---- the largest draw's vertices: a bound that holds ----------------------------------------- */

typedef struct vcount {
    float (*v)[6]; /* position and normal of every vertex sent */
    size_t n, cap;
    float normal[3];
} vcount;

static void vc_begin(void *u, unsigned mode) { (void)u; (void)mode; }
static void vc_end(void *u) { (void)u; }
static void vc_normal(void *u, float x, float y, float z)
{
    vcount *c = (vcount *)u;
    c->normal[0] = x; c->normal[1] = y; c->normal[2] = z;
}
static void vc_vertex(void *u, float x, float y, float z)
{
    vcount *c = (vcount *)u;
    if (c->n == c->cap) {
        c->cap = c->cap ? 2 * c->cap : 1024;
        c->v = (float (*)[6])realloc(c->v, c->cap * sizeof *c->v);
        assert_non_null(c->v);
    }
    float *p = c->v[c->n++];
    p[0] = x; p[1] = y; p[2] = z; p[3] = c->normal[0]; p[4] = c->normal[1]; p[5] = c->normal[2];
}
static int vc_cmp(const void *a, const void *b) { return memcmp(a, b, 6 * sizeof(float)); }

/* Distinct (position, normal) pairs the sink saw: what a batch keeps (lux_shapes_lux.c merges
 * equal ones) */
static size_t vc_distinct(vcount *c)
{
    size_t d = 0;
    qsort(c->v, c->n, sizeof *c->v, vc_cmp);
    for (size_t i = 0; i < c->n; i++)
        if (i == 0 || memcmp(c->v[i], c->v[i - 1], sizeof *c->v) != 0) d++;
    return d;
}

/* lux-render sizes the memory that lights each vertex once by lux_scene_largest_draw: for every
 * shape it must be at least the vertices the shape's batch holds (else that draw falls back to
 * the vertex cache), and not far above (it replaced three vertices a triangle: 13.6 GB of work
 * memory for a sphere of 4096 x 4096) */
static void test_largest_draw(void **state)
{
    static const struct { const char *line; int kind; float a, b; int i, j; } shapes[] = {
        {"sphere 1 7 5", 0, 1, 0, 7, 5},       {"sphere 2 3 2", 0, 2, 0, 3, 2},
        {"cone 1 2 9 4", 1, 1, 2, 9, 4},       {"cylinder 1 2 6 3", 2, 1, 2, 6, 3},
        {"torus 0.3 1 10 7", 3, 0.3f, 1, 10, 7}, {"teapot 1 3", 4, 1, 0, 3, 0},
        {"cube 1", 5, 1, 0, 0, 0},
    };
    (void)state;
    for (size_t k = 0; k < sizeof shapes / sizeof shapes[0]; k++) {
        vcount c;
        memset(&c, 0, sizeof c);
        lux_shape_sink sink = {&c, vc_begin, vc_normal, vc_vertex, vc_end};
        switch (shapes[k].kind) {
        case 0: assert_int_equal(lux_shape_sphere(&sink, shapes[k].a, shapes[k].i, shapes[k].j), 0); break;
        case 1: assert_int_equal(lux_shape_cone(&sink, shapes[k].a, shapes[k].b, shapes[k].i, shapes[k].j), 0); break;
        case 2: assert_int_equal(lux_shape_cylinder(&sink, shapes[k].a, shapes[k].b, shapes[k].i, shapes[k].j), 0); break;
        case 3: assert_int_equal(lux_shape_torus(&sink, shapes[k].a, shapes[k].b, shapes[k].i, shapes[k].j), 0); break;
        case 4: assert_int_equal(lux_shape_teapot(&sink, shapes[k].a, shapes[k].i), 0); break;
        default: assert_int_equal(lux_shape_cube(&sink, shapes[k].a), 0); break;
        }
        size_t have = vc_distinct(&c);
        free(c.v);
        char text[128];
        snprintf(text, sizeof text, "size 8 8\n%s\n", shapes[k].line);
        lux_scene *sc = parse_ok(text);
        long bound = lux_scene_largest_draw(sc, 0);
        lux_scene_free(sc);
        if (bound < (long)have || bound > 2 * (long)have + 64)
            fail_msg("%s: largest draw bound %ld for a batch of %zu vertices", shapes[k].line, bound, have);
    }
    /* an OBJ: its vertices */
    write_file("ld.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n");
    lux_scene *sc = parse_ok("size 8 8\nobj ld.obj\nsphere 1 3 2\n");
    assert_int_equal(lux_scene_largest_draw(sc, 0), 12); /* the sphere's 4 x 3 over the OBJ's 4 */
    lux_scene_free(sc);
}

typedef struct check_case {
    const char *text;
    int frame;
    int line;
    const char *message; /* NULL: must pass */
} check_case;

static void test_check_errors(void **state)
{
    static const check_case cases[] = {
        {"size 0 10\n", 0, 1, "size 0 10: width and height must be within 1..8192"},
        {"size 10 8193\n", 0, 1, "size 10 8193: width and height must be within 1..8192"},
        {"size 8192 1\n", 0, 0, NULL},
        {"material front shininess 129\n", 0, 1, "shininess 129 outside 0..128"},
        {"material back shininess -1\n", 0, 1, "shininess -1 outside 0..128"},
        {"material front shininess 128\n", 0, 0, NULL},
        {"\nlight 8 diffuse 1 1 1\n", 0, 2, "light index 8 outside 0..7"},
        {"light -1 diffuse 1 1 1\n", 0, 1, "light index -1 outside 0..7"},
        {"light 0 spot_cutoff 91\n", 0, 1, "spot cutoff 91 outside 0..90 and not 180"},
        {"light 0 spot_cutoff -1\n", 0, 1, "spot cutoff -1 outside 0..90 and not 180"},
        {"light 0 spot_cutoff 180\n", 0, 0, NULL},
        {"light 0 spot_cutoff 90\n", 0, 0, NULL},
        {"light 0 spot_exponent 129\n", 0, 1, "spot exponent 129 outside 0..128"},
        {"light 0 linear_attenuation -0.5\n", 0, 1, "attenuation -0.5 is negative"},
        {"light 0 constant_attenuation -1\n", 0, 1, "attenuation -1 is negative"},
        {"light 0 quadratic_attenuation -2\n", 0, 1, "attenuation -2 is negative"},
        {"light_model two_side 2\n", 0, 1, "light_model: 2 is not 0 or 1"},
        {"perspective 0 1 1 10\n", 0, 1, "FOVY must be between 0 and 180"},
        {"perspective 180 1 1 10\n", 0, 1, "FOVY"},
        {"perspective 45 0 1 10\n", 0, 1, "ASPECT must not be 0"},
        {"perspective 45 1 0 10\n", 0, 1, "NEAR and FAR must be > 0"},
        {"perspective 45 1 1 1\n", 0, 1, "NEAR and FAR must differ"},
        {"ortho 1 1 0 1 0 1\n", 0, 1, "ortho: L and R must differ"},
        {"ortho 0 1 1 1 0 1\n", 0, 1, "ortho: B and T must differ"},
        {"ortho 0 1 0 1 1 1\n", 0, 1, "ortho: N and F must differ"},
        {"ortho -1 1 -1 1 1 -1\n", 0, 0, NULL},
        {"frustum -1 1 -1 1 0 10\n", 0, 1, "frustum: N and F must be > 0"},
        {"lookat 1 2 3 1 2 3 0 1 0\n", 0, 1, "the eye and the centre are the same point"},
        {"lookat 0 0 5 0 0 0 0 0 1\n", 0, 1, "UP is zero or parallel"},
        {"lookat 0 0 5 0 0 0 0 0 0\n", 0, 1, "UP is zero or parallel"},
        {"rotate 30 0 0 0\n", 0, 1, "rotate: the axis is zero"},
        {"sphere 0 8 8\n", 0, 1, "sphere: RADIUS must be > 0"},
        {"sphere 1 2 8\n", 0, 1, "SLICES must be 3..4096 and STACKS 2..4096"},
        {"sphere 1 8 1\n", 0, 1, "SLICES must be 3..4096 and STACKS 2..4096"},
        {"sphere 1 4097 8\n", 0, 1, "SLICES"},
        {"cube -1\n", 0, 1, "cube: SIZE must be > 0"},
        {"cone 1 1 3 0\n", 0, 1, "cone: SLICES must be 3..4096 and STACKS 1..4096"},
        {"cone 0 1 3 1\n", 0, 1, "cone: BASE and HEIGHT must be > 0"},
        {"cylinder 1 0 8 1\n", 0, 1, "cylinder: RADIUS and HEIGHT must be > 0"},
        {"torus 1 2 3 2\n", 0, 1, "torus: SIDES and RINGS must be 3..4096"},
        {"torus 0 2 3 3\n", 0, 1, "torus: INNER and OUTER must be > 0"},
        {"teapot 1 0\n", 0, 1, "teapot: GRID must be 1..4096"},
        {"teapot 0\n", 0, 1, "teapot: SIZE must be > 0"},
        /* `frame` is checked with its value */
        {"light frame diffuse 1 1 1\n", 7, 0, NULL},
        {"light frame diffuse 1 1 1\n", 8, 1, "light index 8 outside 0..7 (frame 8)"},
        {"material front shininess frame\n", 128, 0, NULL},
        {"material front shininess frame\n", 129, 1, "shininess 129 outside 0..128 (frame 129)"},
        {"size frame 10\n", 0, 1, "size 0 10: width and height must be within 1..8192 (frame 0)"},
        {"rotate 30 frame 0 0\n", 0, 1, "rotate: the axis is zero (frame 0)"},
        {"rotate 30 frame 0 0\n", 1, 0, NULL},
        {"sphere 1 frame 4\n", 2, 1, "(frame 2)"},
    };
    size_t i;
    (void)state;
    for (i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        const check_case *c = &cases[i];
        lux_scene *s = parse_ok(c->text);
        char err[1024], prefix[64];
        int rc = lux_scene_check(s, c->frame, err, sizeof err);
        lux_scene_free(s);
        if (!c->message) {
            if (rc != 0)
                fail_msg("'%s' frame %d refused: %s", c->text, c->frame, err);
            continue;
        }
        if (rc != -1)
            fail_msg("'%s' frame %d accepted", c->text, c->frame);
        snprintf(prefix, sizeof prefix, "t.scene:%d: ", c->line);
        if (strncmp(err, prefix, strlen(prefix)) != 0 || !strstr(err, c->message))
            fail_msg("'%s': message '%s', expected '%s...%s'", c->text, err, prefix, c->message);
    }
}

/* ---- syntax that is accepted ---------------------------------------------------------------- */

static void test_syntax(void **state)
{
    lux_scene *s;
    int w, h;
    (void)state;
    s = parse_ok("");
    assert_int_equal(lux_scene_command_count(s), 0);
    lux_scene_size(s, 0, &w, &h);
    assert_int_equal(w, 320);
    assert_int_equal(h, 240);
    lux_scene_free(s);

    s = parse_ok("\xEF\xBB\xBF# a comment\r\n\r\n  \tsize 64 48 # trailing comment\r\n"
                 "translate +1 -.5 2.e1\ntranslate 1E2 .25 -0\nclear_color 1 1 1#c\n"
                 "# UTF-8: caf\xc3\xa9, \xe2\x82\xac, \xed\x9f\xbf, \xef\xbf\xbd, \xf0\x9f\x98\x80, \xf4\x8f\xbf\xbf\n");
    assert_int_equal(lux_scene_command_count(s), 4);
    lux_scene_size(s, 0, &w, &h);
    assert_int_equal(w, 64);
    assert_int_equal(h, 48);
    lux_scene_free(s);

    /* per-pixel shading is asked for by any `shade_model phong` (lux-render: immediate mode) */
    s = parse_ok("shade_model flat\nshade_model phong\nshade_model smooth\n");
    assert_int_equal(lux_scene_per_pixel(s), 1);
    lux_scene_free(s);
    s = parse_ok("shade_model flat\n");
    assert_int_equal(lux_scene_per_pixel(s), 0);
    lux_scene_free(s);

    s = parse_ok("size frame 16\n");
    lux_scene_size(s, 5, &w, &h);
    assert_int_equal(w, 5);
    assert_int_equal(h, 16);
    lux_scene_free(s);

    /* quoted paths */
    write_file("with space.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    s = parse_ok("obj \"with space.obj\" mtl smooth 30\n");
    assert_int_equal(lux_scene_command_count(s), 1);
    lux_scene_free(s);
}

static void test_triangle_count(void **state)
{
    lux_scene *s;
    (void)state;
    write_file("sq.obj", "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nf 1 2 3 4\n");
    s = parse_ok("begin triangles\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nvertex 0 0 0\nend\n"
                 "begin triangle_strip\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nvertex 1 1 0\nend\n"
                 "begin triangle_fan\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nend\n"
                 "begin quads\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nvertex 1 1 0\nend\n"
                 "begin quad_strip\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nvertex 1 1 0\n"
                 "vertex 0 2 0\nvertex 1 2 0\nend\n"
                 "begin polygon\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nvertex 1 1 0\n"
                 "vertex 2 2 0\nend\n"
                 "obj sq.obj\n");
    /* 1 + 2 + 1 + 2 + 4 + 3 + 2 */
    assert_int_equal(lux_scene_triangles(s, 0), 15);
    lux_scene_free(s);
    s = parse_ok("sphere 1 8 4\ncube 1\ncone 1 1 8 2\ncylinder 1 1 8 2\ntorus 1 2 8 4\n"
                 "teapot 1 2\nsphere 1 frame 4\n");
    assert_int_equal(lux_scene_triangles(s, 10),
                     2 * 8 * 3 + 12 + 2 * 8 * 2 + 2 * 8 * 3 + 2 * 8 * 4 + 64 * 4 + 2 * 10 * 3);
    lux_scene_free(s);
}

/* ---- rendering: golden properties ----------------------------------------------------------- */

static void test_red_triangle(void **state)
{
    image im;
    (void)state;
    render("size 32 32\nbegin triangles\ncolor 1 0 0\nvertex -1 -1 0\nvertex 1 -1 0\n"
           "vertex -1 1 0\nend\n", 0, &im);
    assert_int_equal(im.w, 32);
    expect_rgba(&im, 4, 27, 255, 0, 0, 255, 0);  /* lower left: inside */
    expect_rgba(&im, 27, 4, 0, 0, 0, 255, 0);    /* upper right: the opaque black start */
    expect_rgba(&im, 0, 31, 255, 0, 0, 255, 0);  /* the corner pixel */
    expect_rgba(&im, 31, 0, 0, 0, 0, 255, 0);
    image_free(&im);

    /* vertex X Y Z W: the same triangle with w = 2 */
    {
        image a;
        render("size 32 32\nbegin triangles\ncolor 1 0 0\nvertex -2 -2 0 2\nvertex 2 -2 0 2\n"
               "vertex -2 2 0 2\nend\n", 0, &a);
        render("size 32 32\nbegin triangles\ncolor 1 0 0\nvertex -1 -1 0\nvertex 1 -1 0\n"
               "vertex -1 1 0\nend\n", 0, &im);
        assert_memory_equal(a.color, im.color, 32 * 32 * 4);
        image_free(&a);
        image_free(&im);
    }
}

static void test_clear(void **state)
{
    image im;
    (void)state;
    render("size 8 8\n", 0, &im);
    expect_rgba(&im, 3, 3, 0, 0, 0, 255, 0); /* the frame starts opaque black */
    image_free(&im);
    render("size 8 8\nclear\n", 0, &im);
    expect_rgba(&im, 3, 3, 0, 0, 0, 0, 0); /* GL's default clear colour */
    image_free(&im);
    render("size 8 8\nclear_color 0 0 1 0.5\nclear\n", 0, &im);
    expect_rgba(&im, 3, 3, 0, 0, 255, 128, 1);
    image_free(&im);
    /* clear_color only affects later clears */
    render("size 8 8\nclear_color 0 0 1\n", 0, &im);
    expect_rgba(&im, 3, 3, 0, 0, 0, 255, 0);
    image_free(&im);
    /* clear also clears depth: a far square after a near one and a clear is drawn */
    render("size 8 8\nenable depth_test\ncolor 1 0 0\n" SQUARE(-0.5) "clear\ncolor 0 1 0\n"
           SQUARE(0.5), 0, &im);
    expect_rgba(&im, 3, 3, 0, 255, 0, 255, 0);
    image_free(&im);
}

static void test_frame_substitution(void **state)
{
    image a, b;
    const char *text = "size 16 16\ncolor 1 frame 0\nmatrix_mode modelview\n"
                       "translate frame 0 0\nbegin quads\nvertex -1 -1 0\nvertex 0 -1 0\n"
                       "vertex 0 1 0\nvertex -1 1 0\nend\n";
    (void)state;
    render(text, 0, &a);
    render(text, 1, &b);
    expect_rgba(&a, 4, 8, 255, 0, 0, 255, 0);   /* frame 0: red, left half */
    expect_rgba(&a, 12, 8, 0, 0, 0, 255, 0);
    expect_rgba(&b, 4, 8, 0, 0, 0, 255, 0);     /* frame 1: yellow, moved to the right half */
    expect_rgba(&b, 12, 8, 255, 255, 0, 255, 0);
    image_free(&a);
    image_free(&b);
}

static void test_matrices(void **state)
{
    image im;
    float m[16], want[16];
    uint64_t mem[LUX_CONTEXT_SIZE_MAX / 8];
    uint8_t color[4];
    uint32_t depth[1];
    lux_context *ref;
    lux_desc d;
    (void)state;
    render("size 4 4\nmatrix_mode projection\nfrustum -1 1 -1 1 1 10\npush\northo -2 2 -2 2 -1 1\n"
           "pop\nperspective 60 1.5 0.5 20\nmatrix_mode modelview\nlookat 1 2 3 0 0 0 0 1 0\n"
           "translate 1 0 0\npush\nscale 2 2 2\npop\nrotate 90 0 0 1\npush\nidentity\nscale 3 3 3\n",
           0, &im);
    memset(&d, 0, sizeof d);
    d.width = d.height = 1;
    d.color = color;
    d.depth = depth;
    assert_int_equal(lux_init(&ref, mem, sizeof mem, &d), LUX_OK);
    lux_matrix_mode(ref, LUX_PROJECTION);
    lux_frustumf(ref, -1, 1, -1, 1, 1, 10);
    lux_perspectivef(ref, 60, 1.5f, 0.5f, 20);
    lux_get_matrixf(im.ctx, LUX_PROJECTION_MATRIX, m);
    lux_get_matrixf(ref, LUX_PROJECTION_MATRIX, want);
    assert_memory_equal(m, want, sizeof m);
    lux_matrix_mode(ref, LUX_MODELVIEW);
    lux_scalef(ref, 3, 3, 3);
    lux_get_matrixf(im.ctx, LUX_MODELVIEW_MATRIX, m);
    lux_get_matrixf(ref, LUX_MODELVIEW_MATRIX, want);
    assert_memory_equal(m, want, sizeof m);
    /* and pop returns to lookat * translate * rotate */
    lux_pop_matrix(im.ctx);
    lux_load_identity(ref);
    lux_look_atf(ref, 1, 2, 3, 0, 0, 0, 0, 1, 0);
    lux_translatef(ref, 1, 0, 0);
    lux_rotatef(ref, 90, 0, 0, 1);
    lux_get_matrixf(im.ctx, LUX_MODELVIEW_MATRIX, m);
    lux_get_matrixf(ref, LUX_MODELVIEW_MATRIX, want);
    assert_memory_equal(m, want, sizeof m);
    assert_int_equal(lux_get_error(im.ctx), LUX_NO_ERROR);
    image_free(&im);

    /* ortho maps its box to the viewport: a unit square at the centre covers the middle half */
    render("size 16 16\nmatrix_mode projection\northo -2 2 -2 2 -1 1\nmatrix_mode modelview\n"
           "color 1 1 1\nbegin quads\nvertex -1 -1 0\nvertex 1 -1 0\nvertex 1 1 0\nvertex -1 1 0\n"
           "end\n", 0, &im);
    expect_rgba(&im, 4, 4, 255, 255, 255, 255, 0);
    expect_rgba(&im, 11, 11, 255, 255, 255, 255, 0);
    expect_rgba(&im, 3, 3, 0, 0, 0, 255, 0);
    expect_rgba(&im, 12, 12, 0, 0, 0, 255, 0);
    image_free(&im);
}

/* The middle half of a 16x16 frame (pixels 4..11) is white, the rest black. */
static void expect_middle_half(const image *im, const char *what)
{
    int x, y;
    for (y = 0; y < 16; y++)
        for (x = 0; x < 16; x++) {
            int inside = x >= 4 && x < 12 && y >= 4 && y < 12;
            if (px(im, x, y)[0] != (inside ? 255 : 0))
                fail_msg("%s: pixel (%d, %d) is %d", what, x, y, px(im, x, y)[0]);
        }
}

static void test_transforms(void **state)
{
    static const char *const views[] = {
        /* a 2x2 square seen so that it covers the middle half of the frame */
        "matrix_mode projection\nperspective 90 1 0.5 10\nmatrix_mode modelview\ntranslate 0 0 -2\n",
        "matrix_mode projection\nfrustum -0.5 0.5 -0.5 0.5 0.5 10\nmatrix_mode modelview\nlookat 0 0 2 0 0 0 0 1 0\n",
        "matrix_mode projection\northo -2 2 -2 2 -1 1\nmatrix_mode modelview\n",
        "scale 0.5 0.5 0.5\n",
        "push\nscale 9 9 9\npop\nscale 0.25 0.5 1\nscale 2 1 1\n",
        "rotate 90 0 0 1\nscale 0.5 0.5 1\nidentity\nscale 0.5 0.5 1\n",
    };
    size_t i;
    (void)state;
    for (i = 0; i < sizeof views / sizeof views[0]; i++) {
        image im;
        char text[1024];
        snprintf(text, sizeof text, "size 16 16\n%scolor 1 1 1\n" SQUARE(0), views[i]);
        render(text, 0, &im);
        expect_middle_half(&im, views[i]);
        image_free(&im);
    }
    /* rotate 90 about z turns the lower-left triangle (x + y < 0) into the lower-right one
     * (y < x) */
    {
        image im;
        render("size 16 16\nrotate 90 0 0 1\ncolor 1 1 1\nbegin triangles\nvertex -1 -1 0\n"
               "vertex 1 -1 0\nvertex -1 1 0\nend\n", 0, &im);
        expect_rgba(&im, 13, 3, 255, 255, 255, 255, 0); /* (0.69, 0.56): only the rotated one */
        expect_rgba(&im, 13, 10, 255, 255, 255, 255, 0);
        expect_rgba(&im, 2, 12, 0, 0, 0, 255, 0);       /* (-0.69, -0.56): only the original */
        expect_rgba(&im, 2, 5, 0, 0, 0, 255, 0);
        image_free(&im);
    }
}

static void test_enables(void **state)
{
    image im;
    (void)state;
    render("size 4 4\nenable lighting\nenable light3\nenable light7\nenable depth_test\n"
           "enable cull_face\nenable normalize\nenable rescale_normal\nenable color_material\n"
           "enable dither\nenable phong_specular\nenable affine\ndisable light7\n", 0, &im);
    assert_true(lux_is_enabled(im.ctx, LUX_LIGHTING));
    assert_true(lux_is_enabled(im.ctx, LUX_LIGHT0 + 3));
    assert_false(lux_is_enabled(im.ctx, LUX_LIGHT0 + 7));
    assert_false(lux_is_enabled(im.ctx, LUX_LIGHT0));
    assert_true(lux_is_enabled(im.ctx, LUX_DEPTH_TEST));
    assert_true(lux_is_enabled(im.ctx, LUX_CULL_FACE));
    assert_true(lux_is_enabled(im.ctx, LUX_NORMALIZE));
    assert_true(lux_is_enabled(im.ctx, LUX_RESCALE_NORMAL));
    assert_true(lux_is_enabled(im.ctx, LUX_COLOR_MATERIAL));
    assert_true(lux_is_enabled(im.ctx, LUX_DITHER));
    assert_true(lux_is_enabled(im.ctx, LUX_PHONG_SPECULAR));
    assert_true(lux_is_enabled(im.ctx, LUX_AFFINE));
    image_free(&im);
}

static void test_light_state(void **state)
{
    image im;
    float v[4];
    (void)state;
    render("size 4 4\nmatrix_mode modelview\ntranslate 1 2 3\nlight 0 position 0 0 0 1\n"
           "identity\nrotate 90 0 1 0\nlight 1 position 0 0 1 0\nlight 1 spot_direction 0 0 -1\n"
           "identity\nlight 2 ambient 0.1 0.2 0.3\nlight 2 diffuse 0.4 0.5 0.6 0.7\n"
           "light 2 specular 1 0 1\nlight 2 spot_exponent 12\nlight 2 spot_cutoff 45\n"
           "light 2 constant_attenuation 2\nlight 2 linear_attenuation 0.5\n"
           "light 2 quadratic_attenuation 0.25\n", 0, &im);
    /* positions are transformed by the modelview current at their line, not at the end */
    lux_get_lightfv(im.ctx, LUX_LIGHT0, LUX_POSITION, v);
    assert_float_equal(v[0], 1, 1e-5f);
    assert_float_equal(v[1], 2, 1e-5f);
    assert_float_equal(v[2], 3, 1e-5f);
    assert_float_equal(v[3], 1, 1e-5f);
    lux_get_lightfv(im.ctx, LUX_LIGHT0 + 1, LUX_POSITION, v);
    assert_float_equal(v[0], 1, 1e-5f);
    assert_float_equal(v[1], 0, 1e-5f);
    assert_float_equal(v[2], 0, 1e-5f);
    assert_float_equal(v[3], 0, 1e-5f);
    lux_get_lightfv(im.ctx, LUX_LIGHT0 + 1, LUX_SPOT_DIRECTION, v);
    assert_float_equal(v[0], -1, 1e-5f);
    assert_float_equal(v[2], 0, 1e-5f);
    lux_get_lightfv(im.ctx, LUX_LIGHT0 + 2, LUX_AMBIENT, v);
    assert_float_equal(v[2], 0.3f, 1e-4f);
    assert_float_equal(v[3], 1, 0); /* A omitted: 1 */
    lux_get_lightfv(im.ctx, LUX_LIGHT0 + 2, LUX_DIFFUSE, v);
    assert_float_equal(v[3], 0.7f, 1e-4f);
    lux_get_lightfv(im.ctx, LUX_LIGHT0 + 2, LUX_SPECULAR, v);
    assert_float_equal(v[0], 1, 0);
    assert_float_equal(v[1], 0, 0);
    lux_get_lightfv(im.ctx, LUX_LIGHT0 + 2, LUX_SPOT_EXPONENT, v);
    assert_float_equal(v[0], 12, 1e-4f);
    lux_get_lightfv(im.ctx, LUX_LIGHT0 + 2, LUX_SPOT_CUTOFF, v);
    assert_float_equal(v[0], 45, 1e-4f);
    lux_get_lightfv(im.ctx, LUX_LIGHT0 + 2, LUX_CONSTANT_ATTENUATION, v);
    assert_float_equal(v[0], 2, 1e-4f);
    lux_get_lightfv(im.ctx, LUX_LIGHT0 + 2, LUX_LINEAR_ATTENUATION, v);
    assert_float_equal(v[0], 0.5f, 1e-4f);
    lux_get_lightfv(im.ctx, LUX_LIGHT0 + 2, LUX_QUADRATIC_ATTENUATION, v);
    assert_float_equal(v[0], 0.25f, 1e-4f);
    image_free(&im);
}

static void test_material_state(void **state)
{
    image im;
    float v[4];
    (void)state;
    render("size 4 4\nmaterial front ambient 0.1 0.2 0.3\nmaterial back diffuse 0.4 0.5 0.6 0.5\n"
           "material front_and_back specular 0.7 0.8 0.9\nmaterial front emission 0 0.5 0\n"
           "material back ambient_and_diffuse 0.25 0.25 0.75\nmaterial front shininess 10\n"
           "material back shininess 100\n", 0, &im);
    lux_get_materialfv(im.ctx, LUX_FRONT, LUX_AMBIENT, v);
    assert_float_equal(v[1], 0.2f, 1e-4f);
    assert_float_equal(v[3], 1, 0);
    lux_get_materialfv(im.ctx, LUX_FRONT, LUX_DIFFUSE, v);
    assert_float_equal(v[0], 0.8f, 1e-4f); /* GL's default, untouched */
    lux_get_materialfv(im.ctx, LUX_BACK, LUX_DIFFUSE, v);
    assert_float_equal(v[2], 0.75f, 1e-4f); /* ambient_and_diffuse came later */
    lux_get_materialfv(im.ctx, LUX_BACK, LUX_AMBIENT, v);
    assert_float_equal(v[0], 0.25f, 1e-4f);
    lux_get_materialfv(im.ctx, LUX_BACK, LUX_SPECULAR, v);
    assert_float_equal(v[2], 0.9f, 1e-4f);
    lux_get_materialfv(im.ctx, LUX_FRONT, LUX_EMISSION, v);
    assert_float_equal(v[1], 0.5f, 1e-4f);
    lux_get_materialfv(im.ctx, LUX_FRONT, LUX_SHININESS, v);
    assert_float_equal(v[0], 10, 1e-4f);
    lux_get_materialfv(im.ctx, LUX_BACK, LUX_SHININESS, v);
    assert_float_equal(v[0], 100, 1e-4f);
    image_free(&im);
}

static void test_lighting(void **state)
{
    image im;
    (void)state;
    /* diffuse: material red, white light along the normal */
    render("size 8 8\n" LIT "material front diffuse 1 0 0\nnormal 0 0 1\n" SQUARE(0), 0, &im);
    expect_rgba(&im, 4, 4, 255, 0, 0, 255, 0);
    image_free(&im);
    /* light colour */
    render("size 8 8\n" LIT "light 0 diffuse 0.5 0.5 0.5\nmaterial front diffuse 1 1 1\n"
           SQUARE(0), 0, &im);
    expect_rgba(&im, 4, 4, 128, 128, 128, 255, 1);
    image_free(&im);
    /* light ambient only (the normal faces away): 0.2 (GL's material ambient) * 1 */
    render("size 8 8\n" LIT "light 0 ambient 0 0 1\nnormal 0 0 -1\n" SQUARE(0), 0, &im);
    expect_rgba(&im, 4, 4, 0, 0, 51, 255, 1);
    image_free(&im);
    /* global ambient */
    render("size 8 8\nenable lighting\nlight_model ambient 0 1 0\nmaterial front ambient 0 0.5 0\n"
           SQUARE(0), 0, &im);
    expect_rgba(&im, 4, 4, 0, 128, 0, 255, 1);
    image_free(&im);
    /* emission */
    render("size 8 8\nenable lighting\nlight_model ambient 0 0 0\nmaterial front emission 0 0 0.5\n"
           SQUARE(0), 0, &im);
    expect_rgba(&im, 4, 4, 0, 0, 128, 255, 1);
    image_free(&im);
    /* specular: a directional light along the normal, infinite viewer: n.h = 1 */
    render("size 8 8\n" LIT "light 0 diffuse 0 0 0\nlight 0 specular 1 1 1\n"
           "material front specular 0 1 0\nmaterial front shininess 20\n" SQUARE(0), 0, &im);
    expect_rgba(&im, 4, 4, 0, 255, 0, 255, 1);
    image_free(&im);
    /* colour material: the current colour replaces the diffuse colour */
    render("size 8 8\n" LIT "enable color_material\ncolor_material front diffuse\ncolor 0 1 1\n"
           SQUARE(0), 0, &im);
    expect_rgba(&im, 4, 4, 0, 255, 255, 255, 1);
    image_free(&im);
    /* attenuation: positional light 1 unit in front of the centre, constant 2 halves it */
    render("size 9 9\n" LIT "light 0 position 0 0 1 1\nlight 0 constant_attenuation 2\n"
           "material front diffuse 1 1 1\n" SMALL, 0, &im);
    expect_rgba(&im, 4, 4, 128, 128, 128, 255, 2);
    image_free(&im);
    /* a spotlight pointing away leaves the square dark; pointing at it, lit */
    render("size 9 9\n" LIT "light 0 position 0 0 1 1\nlight 0 spot_direction 0 0 1\n"
           "light 0 spot_cutoff 30\nmaterial front diffuse 1 1 1\n" SMALL, 0, &im);
    expect_rgba(&im, 4, 4, 0, 0, 0, 255, 0);
    image_free(&im);
    render("size 9 9\n" LIT "light 0 position 0 0 1 1\nlight 0 spot_direction 0 0 -1\n"
           "light 0 spot_cutoff 30\nlight 0 spot_exponent 0\nmaterial front diffuse 1 1 1\n"
           SMALL, 0, &im);
    expect_rgba(&im, 4, 4, 255, 255, 255, 255, 2);
    image_free(&im);
}

static void test_two_side(void **state)
{
    image im;
    /* a clockwise (back-facing) square, front material red, back green */
    const char *cw = "begin quads\nvertex -1 -1 0\nvertex -1 1 0\nvertex 1 1 0\nvertex 1 -1 0\nend\n";
    char text[1024];
    (void)state;
    snprintf(text, sizeof text, "size 8 8\n" LIT "material front diffuse 1 0 0\n"
             "material back diffuse 0 1 0\nlight_model two_side 1\n%s", cw);
    render(text, 0, &im);
    /* the back face is lit with the back material and the negated normal (0,0,-1 -> 0,0,1) */
    expect_rgba(&im, 4, 4, 0, 0, 0, 255, 0);
    image_free(&im);
    snprintf(text, sizeof text, "size 8 8\n" LIT "material front diffuse 1 0 0\n"
             "material back diffuse 0 1 0\nlight_model two_side 1\nnormal 0 0 -1\n%s", cw);
    render(text, 0, &im);
    expect_rgba(&im, 4, 4, 0, 255, 0, 255, 0);
    image_free(&im);
    snprintf(text, sizeof text, "size 8 8\n" LIT "material front diffuse 1 0 0\n"
             "material back diffuse 0 1 0\nlight_model two_side 0\n%s", cw);
    render(text, 0, &im);
    expect_rgba(&im, 4, 4, 255, 0, 0, 255, 0);
    image_free(&im);
    /* local viewer changes the specular highlight's position: different bytes */
    {
        image a, b;
        const char *base = "size 16 16\n" LIT "light 0 diffuse 0 0 0\nlight 0 specular 1 1 1\n"
                           "material front specular 1 1 1\nmaterial front shininess 4\n"
                           "light 0 position 1 0 1 0\nlight_model local_viewer %d\n"
                           "translate 0 0 -0.5\n" SQUARE(0);
        snprintf(text, sizeof text, base, 0);
        render(text, 0, &a);
        snprintf(text, sizeof text, base, 1);
        render(text, 0, &b);
        assert_memory_not_equal(a.color, b.color, 16 * 16 * 4);
        image_free(&a);
        image_free(&b);
    }
}

static void test_shading_and_culling(void **state)
{
    image im;
    const char *tri = "begin triangles\ncolor 1 0 0\nvertex -1 -1 0\ncolor 0 1 0\nvertex 1 -1 0\n"
                      "color 0 0 1\nvertex -1 1 0\nend\n";
    char text[1024];
    (void)state;
    snprintf(text, sizeof text, "size 16 16\nshade_model flat\n%s", tri);
    render(text, 0, &im);
    expect_rgba(&im, 1, 14, 0, 0, 255, 255, 0); /* flat: the last vertex's colour */
    expect_rgba(&im, 6, 9, 0, 0, 255, 255, 0);
    image_free(&im);
    snprintf(text, sizeof text, "size 16 16\nshade_model smooth\n%s", tri);
    render(text, 0, &im);
    assert_true(px(&im, 1, 14)[0] > 200); /* near the red vertex */
    assert_true(px(&im, 1, 2)[2] > 200);  /* near the blue vertex */
    image_free(&im);
    /* culling: the triangle is counter-clockwise */
    snprintf(text, sizeof text, "size 16 16\nenable cull_face\n%s", tri);
    render(text, 0, &im);
    assert_true(px(&im, 4, 11)[3] == 255 && (px(&im, 4, 11)[0] || px(&im, 4, 11)[1]));
    image_free(&im);
    snprintf(text, sizeof text, "size 16 16\nenable cull_face\nfront_face cw\n%s", tri);
    render(text, 0, &im);
    expect_rgba(&im, 4, 11, 0, 0, 0, 255, 0);
    image_free(&im);
    /* hint perspective_correction reaches lux_hint: under mild perspective (an affine error of 0.85
     * level) fastest draws affine and differs from the default, nicest does not (tests/core's
     * test_perspective_hint checks the values) */
    const char *mild = "size 32 32\nmatrix_mode projection\nfrustum -1 1 -1 1 1 10\nmatrix_mode modelview\n%s"
                       "begin triangles\ncolor 1 0 0\nvertex -1.4 -1.4 -1.5\ncolor 0 1 0\nvertex 1.4 -1.4 -1.5\n"
                       "color 0 0 1\nvertex 0 1.4 -1.52\nend\n";
    image def, fast, nice;
    snprintf(text, sizeof text, mild, "");
    render(text, 0, &def);
    snprintf(text, sizeof text, mild, "hint perspective_correction fastest\n");
    render(text, 0, &fast);
    snprintf(text, sizeof text, mild, "hint perspective_correction nicest\n");
    render(text, 0, &nice);
    assert_memory_not_equal(def.color, fast.color, 32 * 32 * 4);
    assert_memory_equal(def.color, nice.color, 32 * 32 * 4);
    /* GL's other hints parse and change nothing, before or after the perspective one */
    image other;
    snprintf(text, sizeof text, mild, "hint fog fastest\nhint point_smooth nicest\n");
    render(text, 0, &other);
    assert_memory_equal(def.color, other.color, 32 * 32 * 4);
    image_free(&other);
    snprintf(text, sizeof text, mild,
             "hint perspective_correction fastest\nhint line_smooth nicest\nhint polygon_smooth dont_care\n"
             "hint generate_mipmap nicest\n");
    render(text, 0, &other);
    assert_memory_equal(fast.color, other.color, 32 * 32 * 4);
    image_free(&other);
    image_free(&def);
    image_free(&fast);
    image_free(&nice);
    snprintf(text, sizeof text, "size 16 16\nenable cull_face\ncull_face front\n%s", tri);
    render(text, 0, &im);
    expect_rgba(&im, 4, 11, 0, 0, 0, 255, 0);
    image_free(&im);
    snprintf(text, sizeof text, "size 16 16\nenable cull_face\ncull_face front_and_back\n"
             "front_face cw\n%s", tri);
    render(text, 0, &im);
    expect_rgba(&im, 4, 11, 0, 0, 0, 255, 0);
    image_free(&im);
    snprintf(text, sizeof text, "size 16 16\nenable cull_face\ndisable cull_face\n%s", tri);
    render(text, 0, &im);
    assert_true(px(&im, 4, 11)[0] || px(&im, 4, 11)[1]);
    image_free(&im);
}

static void test_depth(void **state)
{
    image im;
    (void)state;
    /* the nearer (NDC z -0.5) green square drawn first wins with the depth test */
    render("size 8 8\nenable depth_test\ncolor 0 1 0\n" SQUARE(-0.5) "color 1 0 0\n" SQUARE(0.5),
           0, &im);
    expect_rgba(&im, 4, 4, 0, 255, 0, 255, 0);
    image_free(&im);
    render("size 8 8\ncolor 0 1 0\n" SQUARE(-0.5) "color 1 0 0\n" SQUARE(0.5), 0, &im);
    expect_rgba(&im, 4, 4, 255, 0, 0, 255, 0);
    image_free(&im);
}

static void test_primitives(void **state)
{
    static const char *const shapes[] = {
        "begin triangles\nvertex -1 -1 0\nvertex 1 -1 0\nvertex 1 1 0\n"
        "vertex -1 -1 0\nvertex 1 1 0\nvertex -1 1 0\nend\n",
        "begin triangle_strip\nvertex -1 -1 0\nvertex 1 -1 0\nvertex -1 1 0\nvertex 1 1 0\nend\n",
        "begin triangle_fan\nvertex -1 -1 0\nvertex 1 -1 0\nvertex 1 1 0\nvertex -1 1 0\nend\n",
        "begin quads\nvertex -1 -1 0\nvertex 1 -1 0\nvertex 1 1 0\nvertex -1 1 0\nend\n",
        "begin quad_strip\nvertex -1 -1 0\nvertex 1 -1 0\nvertex -1 0 0\nvertex 1 0 0\n"
        "vertex -1 1 0\nvertex 1 1 0\nend\n",
        "begin polygon\nvertex -1 -1 0\nvertex 1 -1 0\nvertex 1 1 0\nvertex 0 1.5 0\n"
        "vertex -1 1 0\nend\n",
    };
    size_t i;
    (void)state;
    for (i = 0; i < sizeof shapes / sizeof shapes[0]; i++) {
        image im;
        char text[1024];
        int x, y;
        /* every pixel covered, once each, with culling on: all are counter-clockwise */
        snprintf(text, sizeof text, "size 8 8\nenable cull_face\ncolor 1 0.5 0\n%s", shapes[i]);
        render(text, 0, &im);
        for (y = 0; y < 8; y++)
            for (x = 0; x < 8; x++)
                expect_rgba(&im, x, y, 255, 128, 0, 255, 1);
        image_free(&im);
    }
}

static void test_obj_command(void **state)
{
    image im;
    (void)state;
    write_file("sq.obj", "mtllib sq.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n"
                         "usemtl blue\nf 1 2 3 4\n");
    write_file("sq.mtl", "newmtl blue\nKa 0 0 0\nKd 0 0 1\nKs 0 0 0\n");
    write_file("half.obj", "v -1 -1 0\nv 0 -1 0\nv 0 1 0\nv -1 1 0\nf 1 2 3 4\n");

    /* unlit: the current colour */
    render("size 8 8\ncolor 1 1 0\nobj sq.obj\n", 0, &im);
    expect_rgba(&im, 4, 4, 255, 255, 0, 255, 0);
    image_free(&im);
    /* lit without mtl: the current material (GL's 0.8 grey) */
    render("size 8 8\n" LIT "obj sq.obj\n", 0, &im);
    expect_rgba(&im, 4, 4, 204, 204, 204, 255, 1);
    image_free(&im);
    /* lit with mtl: the MTL's Kd; then the material is restored for what follows */
    render("size 8 8\n" LIT "obj sq.obj mtl\n", 0, &im);
    expect_rgba(&im, 4, 4, 0, 0, 255, 255, 1);
    {
        float v[4];
        lux_get_materialfv(im.ctx, LUX_FRONT, LUX_DIFFUSE, v);
        assert_float_equal(v[0], 0.8f, 1e-4f);
    }
    image_free(&im);
    /* obj leaves the current colour and normal as they were */
    render("size 8 8\ncolor 0 1 0\nobj half.obj\nbegin quads\nvertex 0 -1 0\nvertex 1 -1 0\n"
           "vertex 1 1 0\nvertex 0 1 0\nend\n", 0, &im);
    expect_rgba(&im, 6, 4, 0, 255, 0, 255, 0);
    image_free(&im);
    write_file("n.obj", "v -1 -1 0\nv 0 -1 0\nv 0 1 0\nv -1 1 0\nvn 0 0 -1\n"
                        "f 1//1 2//1 3//1 4//1\n");
    render("size 8 8\n" LIT "normal 0 0 1\nobj n.obj\nbegin quads\nvertex 0 -1 0\nvertex 1 -1 0\n"
           "vertex 1 1 0\nvertex 0 1 0\nend\n", 0, &im);
    expect_rgba(&im, 1, 4, 0, 0, 0, 255, 0);        /* the OBJ's normal faces away */
    expect_rgba(&im, 6, 4, 204, 204, 204, 255, 1);  /* the current normal (0,0,1) again */
    image_free(&im);
    /* smooth: a pyramid without normals, seen from the apex, gets a smooth centre */
    write_file("pyr.obj", "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nv 0 0 0.9\n"
                          "f 1 2 5\nf 2 3 5\nf 3 4 5\nf 4 1 5\n");
    {
        image flat, smooth;
        render("size 16 16\n" LIT "normal 0 0 1\nobj pyr.obj\n", 0, &flat);
        render("size 16 16\n" LIT "obj pyr.obj smooth\n", 0, &smooth);
        expect_rgba(&flat, 8, 8, 204, 204, 204, 255, 1);   /* the current normal everywhere */
        expect_rgba(&flat, 1, 8, 204, 204, 204, 255, 1);
        expect_rgba(&smooth, 8, 8, 204, 204, 204, 255, 5); /* the apex normal is (0,0,1) */
        assert_true(px(&smooth, 1, 8)[0] < 190);            /* slanted at the base */
        image_free(&flat);
        image_free(&smooth);
    }
}

static void test_shapes_command(void **state)
{
    image im;
    (void)state;
    render("size 16 16\n" VIEW LIT "sphere 0.8 16 8\n", 0, &im);
    expect_rgba(&im, 8, 8, 204, 204, 204, 255, 8); /* near the pole facing the light */
    expect_rgba(&im, 0, 0, 0, 0, 0, 255, 0);
    image_free(&im);
    render("size 16 16\n" VIEW LIT "cube 1\n", 0, &im);
    expect_rgba(&im, 8, 8, 204, 204, 204, 255, 1); /* the +z face */
    expect_rgba(&im, 1, 1, 0, 0, 0, 255, 0);
    image_free(&im);
    /* the torus's hole */
    render("size 16 16\n" VIEW LIT "torus 0.2 0.6 12 24\n", 0, &im);
    expect_rgba(&im, 8, 8, 0, 0, 0, 255, 0);
    assert_true(px(&im, 8, 2)[0] > 100);
    image_free(&im);
    /* cone and cylinder along +z, seen from +z: the apex or the top cap is near */
    render("size 16 16\n" VIEW LIT "scale 1 1 0.5\ncone 0.8 1 16 2\n", 0, &im);
    assert_true(px(&im, 8, 8)[0] > 50);
    expect_rgba(&im, 0, 0, 0, 0, 0, 255, 0);
    image_free(&im);
    render("size 16 16\n" VIEW LIT "scale 1 1 0.5\ncylinder 0.8 1 16 2\n", 0, &im);
    expect_rgba(&im, 8, 8, 204, 204, 204, 255, 1); /* the cap at z = height faces +z */
    image_free(&im);
    render("size 16 16\n" VIEW LIT "teapot 0.6 4\n", 0, &im);
    assert_true(px(&im, 8, 8)[0] > 50);
    expect_rgba(&im, 0, 0, 0, 0, 0, 255, 0);
    image_free(&im);
}

/* ---- the same scene as a script and as C calls ---------------------------------------------- */

static const char *equiv_script =
    "size 48 32\n"
    "clear_color 0.1 0.2 0.3 1\nclear\n"
    "matrix_mode projection\nperspective 50 1.5 0.5 20\nmatrix_mode modelview\n"
    "lookat 0 1 4 0 0 0 0 1 0\n"
    "enable depth_test\nenable cull_face\nenable lighting\nenable normalize\n"
    "light_model ambient 0.15 0.15 0.15 1\nlight_model two_side 1\nlight_model local_viewer 1\n"
    "enable light0\nlight 0 position 1 1 1 0\nlight 0 diffuse 0.9 0.9 0.8\nlight 0 specular 1 1 1\n"
    "enable light1\nlight 1 position -1 1 2 1\nlight 1 diffuse 0.2 0.3 0.9\n"
    "light 1 spot_direction 0.5 -0.5 -1\nlight 1 spot_cutoff 40\nlight 1 spot_exponent 4\n"
    "light 1 linear_attenuation 0.2\nlight 1 quadratic_attenuation 0.05\n"
    "material front_and_back ambient_and_diffuse 0.8 0.4 0.2\nmaterial front specular 0.6 0.6 0.6\n"
    "material front shininess 30\nmaterial back diffuse 0.2 0.8 0.2\n"
    "push\nrotate frame 0 1 0\ntranslate -1 0 0\nsphere 0.7 16 8\npop\n"
    "push\ntranslate 1 0 0\nrotate 30 1 0 0\nscale 2 2 2\n"
    "obj eq.obj mtl\npop\n"
    "enable color_material\ncolor_material front ambient_and_diffuse\n"
    "shade_model flat\nbegin triangle_fan\ncolor 1 0 0\nnormal 0 1 0\nvertex -2 -1 2\n"
    "color 0 1 0\nvertex 2 -1 2\ncolor 0 0 1\nvertex 2 -1 -2\nvertex -2 -1 -2\nend\n"
    "shade_model smooth\nbegin quad_strip\nnormal 0 0 1\ncolor 1 1 0\nvertex -1.5 0.8 -1\n"
    "vertex -1.5 1.2 -1\ncolor 0 1 1\nvertex 1.5 0.8 -1\nvertex 1.5 1.2 -1 1\nend\n";

static void equiv_calls(lux_context *ctx, const lux_obj_mesh *mesh, int frame)
{
    static const float amb[4] = {0.15f, 0.15f, 0.15f, 1}, p0[4] = {1, 1, 1, 0};
    static const float d0[4] = {0.9f, 0.9f, 0.8f, 1}, white[4] = {1, 1, 1, 1};
    static const float p1[4] = {-1, 1, 2, 1}, d1[4] = {0.2f, 0.3f, 0.9f, 1};
    static const float dir1[3] = {0.5f, -0.5f, -1}, ad[4] = {0.8f, 0.4f, 0.2f, 1};
    static const float spec[4] = {0.6f, 0.6f, 0.6f, 1}, back[4] = {0.2f, 0.8f, 0.2f, 1};
    lux_shape_sink sink = lux_shape_sink_lux(ctx);
    /* what lux_scene_render does first */
    lux_viewport(ctx, 0, 0, 48, 32);
    lux_clear_color(ctx, 0, 0, 0, 1);
    lux_clear_depth(ctx, 1);
    lux_clear(ctx, LUX_COLOR_BUFFER_BIT | LUX_DEPTH_BUFFER_BIT);
    lux_clear_color(ctx, 0, 0, 0, 0);
    /* the script */
    lux_clear_color(ctx, 0.1f, 0.2f, 0.3f, 1);
    lux_clear(ctx, LUX_COLOR_BUFFER_BIT | LUX_DEPTH_BUFFER_BIT);
    lux_matrix_mode(ctx, LUX_PROJECTION);
    lux_perspectivef(ctx, 50, 1.5f, 0.5f, 20);
    lux_matrix_mode(ctx, LUX_MODELVIEW);
    lux_look_atf(ctx, 0, 1, 4, 0, 0, 0, 0, 1, 0);
    lux_enable(ctx, LUX_DEPTH_TEST);
    lux_enable(ctx, LUX_CULL_FACE);
    lux_enable(ctx, LUX_LIGHTING);
    lux_enable(ctx, LUX_NORMALIZE);
    lux_light_modelfv(ctx, LUX_LIGHT_MODEL_AMBIENT, amb);
    lux_light_modelf(ctx, LUX_LIGHT_MODEL_TWO_SIDE, 1);
    lux_light_modelf(ctx, LUX_LIGHT_MODEL_LOCAL_VIEWER, 1);
    lux_enable(ctx, LUX_LIGHT0);
    lux_lightfv(ctx, LUX_LIGHT0, LUX_POSITION, p0);
    lux_lightfv(ctx, LUX_LIGHT0, LUX_DIFFUSE, d0);
    lux_lightfv(ctx, LUX_LIGHT0, LUX_SPECULAR, white);
    lux_enable(ctx, LUX_LIGHT0 + 1);
    lux_lightfv(ctx, LUX_LIGHT0 + 1, LUX_POSITION, p1);
    lux_lightfv(ctx, LUX_LIGHT0 + 1, LUX_DIFFUSE, d1);
    lux_lightfv(ctx, LUX_LIGHT0 + 1, LUX_SPOT_DIRECTION, dir1);
    lux_lightf(ctx, LUX_LIGHT0 + 1, LUX_SPOT_CUTOFF, 40);
    lux_lightf(ctx, LUX_LIGHT0 + 1, LUX_SPOT_EXPONENT, 4);
    lux_lightf(ctx, LUX_LIGHT0 + 1, LUX_LINEAR_ATTENUATION, 0.2f);
    lux_lightf(ctx, LUX_LIGHT0 + 1, LUX_QUADRATIC_ATTENUATION, 0.05f);
    lux_materialfv(ctx, LUX_FRONT_AND_BACK, LUX_AMBIENT_AND_DIFFUSE, ad);
    lux_materialfv(ctx, LUX_FRONT, LUX_SPECULAR, spec);
    lux_materialf(ctx, LUX_FRONT, LUX_SHININESS, 30);
    lux_materialfv(ctx, LUX_BACK, LUX_DIFFUSE, back);
    lux_push_matrix(ctx);
    lux_rotatef(ctx, (float)frame, 0, 1, 0);
    lux_translatef(ctx, -1, 0, 0);
    assert_int_equal(lux_shape_sphere(&sink, 0.7f, 16, 8), 0);
    lux_pop_matrix(ctx);
    lux_push_matrix(ctx);
    lux_translatef(ctx, 1, 0, 0);
    lux_rotatef(ctx, 30, 1, 0, 0);
    lux_scalef(ctx, 2, 2, 2);
    lux_obj_draw(ctx, mesh, LUX_OBJ_MTL);
    lux_pop_matrix(ctx);
    lux_enable(ctx, LUX_COLOR_MATERIAL);
    lux_color_material(ctx, LUX_FRONT, LUX_AMBIENT_AND_DIFFUSE);
    lux_shade_model(ctx, LUX_FLAT);
    lux_begin(ctx, LUX_TRIANGLE_FAN);
    lux_color4f(ctx, 1, 0, 0, 1);
    lux_normal3f(ctx, 0, 1, 0);
    lux_vertex3f(ctx, -2, -1, 2);
    lux_color4f(ctx, 0, 1, 0, 1);
    lux_vertex3f(ctx, 2, -1, 2);
    lux_color4f(ctx, 0, 0, 1, 1);
    lux_vertex3f(ctx, 2, -1, -2);
    lux_vertex3f(ctx, -2, -1, -2);
    lux_end(ctx);
    lux_shade_model(ctx, LUX_SMOOTH);
    lux_begin(ctx, LUX_QUAD_STRIP);
    lux_normal3f(ctx, 0, 0, 1);
    lux_color4f(ctx, 1, 1, 0, 1);
    lux_vertex3f(ctx, -1.5f, 0.8f, -1);
    lux_vertex3f(ctx, -1.5f, 1.2f, -1);
    lux_color4f(ctx, 0, 1, 1, 1);
    lux_vertex3f(ctx, 1.5f, 0.8f, -1);
    lux_vertex4f(ctx, 1.5f, 1.2f, -1, 1);
    lux_end(ctx);
}

static void equivalence(lux_numeric numeric)
{
    image script, calls;
    lux_obj_mesh *mesh = NULL;
    char err[512];
    int frame = 25;
    write_file("eq.obj", "mtllib eq.mtl\nv -0.3 -0.3 0\nv 0.3 -0.3 0\nv 0.3 0.3 0\nv -0.3 0.3 0\n"
                         "v 0 0 0.3\nvn 0 0 1\nusemtl shiny\nf 1//1 2//1 5//1\nf 2//1 3//1 5//1\n"
                         "usemtl none\nf 3//1 4//1 5//1\nf 4 1 5\n");
    write_file("eq.mtl", "newmtl shiny\nKa 0.1 0.1 0.1\nKd 0.2 0.9 0.9\nKs 1 1 1\nNs 80\n");
    render_numeric(equiv_script, frame, &script, numeric);
    image_init(&calls, 48, 32, numeric);
    if (lux_obj_load(tmp_path("eq.obj"), &mesh, err, sizeof err) != 0)
        fail_msg("%s", err);
    equiv_calls(calls.ctx, mesh, frame);
    assert_int_equal(lux_get_error(calls.ctx), LUX_NO_ERROR);
    assert_int_equal(lux_finish(calls.ctx), LUX_OK);
    assert_memory_equal(script.color, calls.color, 48 * 32 * 4);
    /* and the picture is not trivial: several distinct colours */
    {
        int i, distinct = 0;
        for (i = 1; i < 48 * 32; i++)
            distinct += memcmp(script.color + 4 * i, script.color + 4 * (i - 1), 4) != 0;
        assert_true(distinct > 100);
    }
    lux_obj_free(mesh);
    image_free(&script);
    image_free(&calls);
}

static void test_equivalence_float(void **state)
{
    (void)state;
    equivalence(LUX_FLOAT);
}

static void test_equivalence_fixed(void **state)
{
    (void)state;
    equivalence(LUX_FIXED);
}

/* ---- examples/scenes ------------------------------------------------------------------------ */

static void test_examples(void **state)
{
    DIR *d = opendir(EXAMPLES);
    struct dirent *e;
    int count = 0;
    (void)state;
    assert_non_null(d);
    while ((e = readdir(d)) != NULL) {
        char path[1024], err[1024];
        size_t n = strlen(e->d_name);
        lux_scene *s = NULL;
        int frame;
        if (n < 6 || strcmp(e->d_name + n - 6, ".scene") != 0)
            continue;
        snprintf(path, sizeof path, "%s/%s", EXAMPLES, e->d_name);
        if (lux_scene_load(path, &s, err, sizeof err) != 0)
            fail_msg("%s", err);
        for (frame = 0; frame < 2; frame++) {
            image im;
            int w, h, i, lit = 0;
            if (lux_scene_check(s, frame, err, sizeof err) != 0)
                fail_msg("%s", err);
            lux_scene_size(s, frame, &w, &h);
            image_init(&im, w, h, frame ? LUX_FIXED : LUX_FLOAT);
            if (lux_scene_render(s, im.ctx, frame, err, sizeof err) != 0)
                fail_msg("%s", err);
            assert_int_equal(lux_finish(im.ctx), LUX_OK);
            for (i = 0; i < w * h; i++)
                lit += (im.color[4 * i] | im.color[4 * i + 1] | im.color[4 * i + 2]) > 40;
            print_message("    %s frame %d (%s): %d of %d pixels lit\n", path, frame,
                          frame ? "fixed" : "float", lit, w * h);
            assert_true(lit > w * h / 20);
            image_free(&im);
        }
        lux_scene_free(s);
        count++;
    }
    closedir(d);
    assert_true(count >= 5);
}

int main(void)
{
    const char *base = getenv("LUX_TEST_TMPDIR");
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_parse_errors),
        cmocka_unit_test(test_load_errors),
        cmocka_unit_test(test_largest_draw),
        cmocka_unit_test(test_check_errors),
        cmocka_unit_test(test_syntax),
        cmocka_unit_test(test_triangle_count),
        cmocka_unit_test(test_red_triangle),
        cmocka_unit_test(test_clear),
        cmocka_unit_test(test_frame_substitution),
        cmocka_unit_test(test_matrices),
        cmocka_unit_test(test_transforms),
        cmocka_unit_test(test_enables),
        cmocka_unit_test(test_light_state),
        cmocka_unit_test(test_material_state),
        cmocka_unit_test(test_lighting),
        cmocka_unit_test(test_two_side),
        cmocka_unit_test(test_shading_and_culling),
        cmocka_unit_test(test_depth),
        cmocka_unit_test(test_primitives),
        cmocka_unit_test(test_obj_command),
        cmocka_unit_test(test_shapes_command),
        cmocka_unit_test(test_equivalence_float),
        cmocka_unit_test(test_equivalence_fixed),
        cmocka_unit_test(test_examples),
    };
    snprintf(tmpdir, sizeof tmpdir, "%s/scene-XXXXXX", base ? base : "/tmp");
    if (!mkdtemp(tmpdir)) {
        perror(tmpdir);
        return 1;
    }
    return cmocka_run_group_tests_name("lux_scene", tests, NULL, NULL);
}
