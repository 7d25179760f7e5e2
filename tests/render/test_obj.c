/* lux_obj: loading (counts, fans, vertex sharing, materials), every refusal with its line, MTL
 * errors and special files, smooth normals (area weights, crease angle, fans of many triangles at
 * one position), the real models of assimp-testmodels, and drawing through
 * lux (colours where expected, the material restored). */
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
#include <sys/stat.h>
#include <unistd.h>

#include <cmocka.h>

#include "obj/lux_obj.h"

#define BUNNY "examples/scenes/bunny.obj" /* a copy of ../shared/data/bunny.obj */
#define ASSIMP_OBJ "/usr/share/assimp/models/OBJ"
#define ASSIMP_INVALID "/usr/share/assimp/models/invalid"

static char tmpdir[512];

static const char *tmp_path(const char *name)
{
    static char path[1024];
    snprintf(path, sizeof path, "%s/%s", tmpdir, name);
    return path;
}

/* The loader's stat calls, through this (the link wraps stat): how many named a file ending in
 * stat_watch */
static const char *stat_watch = "";
static int stat_watched;
int __real_stat(const char *path, struct stat *st);
int __wrap_stat(const char *path, struct stat *st);
int __wrap_stat(const char *path, struct stat *st)
{
    size_t n = strlen(path), k = strlen(stat_watch);
    if (k && n >= k && strcmp(path + n - k, stat_watch) == 0) stat_watched++;
    return __real_stat(path, st);
}

static void write_file(const char *name, const char *text, size_t size)
{
    FILE *f = fopen(tmp_path(name), "wb");
    assert_non_null(f);
    assert_int_equal(fwrite(text, 1, size, f), size);
    fclose(f);
}

static lux_obj_mesh *load_text(const char *text)
{
    lux_obj_mesh *m = NULL;
    char err[512];
    if (lux_obj_load_memory(text, strlen(text), "t.obj", NULL, &m, err, sizeof err) != 0)
        fail_msg("unexpected refusal: %s", err);
    return m;
}

/* The text must be refused with exactly "t.obj:LINE: ..." containing `want`. */
static void expect_refusal(const char *text, size_t size, int line, const char *want)
{
    lux_obj_mesh *m = (lux_obj_mesh *)1;
    char err[512], prefix[32];
    memset(err, 0, sizeof err);
    assert_int_equal(lux_obj_load_memory(text, size, "t.obj", NULL, &m, err, sizeof err), -1);
    assert_null(m);
    if (line > 0)
        snprintf(prefix, sizeof prefix, "t.obj:%d: ", line);
    else
        snprintf(prefix, sizeof prefix, "t.obj: ");
    if (strncmp(err, prefix, strlen(prefix)) != 0 || !strstr(err, want))
        fail_msg("message '%s', expected '%s...%s'", err, prefix, want);
}

#define TRI "v 0 0 0\nv 1 0 0\nv 0 1 0\n"

/* The mesh's runs: every triangle once, in order, in runs as long as material and normals stay the
 * same (each run's triangles share both, neighbouring runs differ in one), each with the smallest
 * and largest index its triangles name; returns how many runs. */
static int check_runs(const lux_obj_mesh *m)
{
    int t = 0;
    for (int r = 0; r < m->run_count; r++) {
        const lux_obj_run *run = &m->runs[r];
        if (run->first != t || run->count < 1 || t + run->count > m->triangle_count)
            fail_msg("run %d: triangles %d + %d, expected from %d of %d", r, run->first, run->count, t, m->triangle_count);
        uint32_t lo = UINT32_MAX, hi = 0;
        for (int k = t; k < t + run->count; k++) {
            if (m->triangle_material[k] != run->material || m->triangle_normals[k] != run->normals)
                fail_msg("run %d: triangle %d has material %d normals %d, the run %d and %d", r, k, m->triangle_material[k],
                         m->triangle_normals[k], run->material, run->normals);
            for (int c = 0; c < 3; c++) {
                uint32_t i = m->indices[3 * k + c];
                lo = i < lo ? i : lo;
                hi = i > hi ? i : hi;
            }
        }
        if (run->min_index != lo || run->max_index != hi)
            fail_msg("run %d: indices %u .. %u, its triangles name %u .. %u", r, run->min_index, run->max_index, lo, hi);
        if (r > 0 && m->runs[r - 1].material == run->material && m->runs[r - 1].normals == run->normals)
            fail_msg("runs %d and %d could be one", r - 1, r);
        t += run->count;
    }
    if (t != m->triangle_count) fail_msg("the runs hold %d of %d triangles", t, m->triangle_count);
    return m->run_count;
}

/* ---- loading -------------------------------------------------------------------------------- */

static void test_bunny(void **state)
{
    lux_obj_mesh *m = NULL;
    char err[512];
    int i;
    (void)state;
    if (lux_obj_load(BUNNY, &m, err, sizeof err) != 0)
        fail_msg("%s", err);
    assert_int_equal(m->triangle_count, 3674);
    assert_int_equal(m->position_count, 1839);
    assert_int_equal(m->vertex_count, 1839); /* v//v: one vertex per position */
    assert_non_null(m->normals);
    for (i = 0; i < m->triangle_count; i++) {
        assert_int_equal(m->triangle_normals[i], 1);
        assert_int_equal(m->triangle_material[i], -1);
    }
    for (i = 0; i < 3 * m->triangle_count; i++)
        assert_true(m->indices[i] < (uint32_t)m->vertex_count);
    assert_true(fabsf(m->bounds_min[1] - -0.003149f) < 1e-5f);
    assert_true(fabsf(m->bounds_max[1] - 9.654748f) < 1e-5f);
    assert_int_equal(check_runs(m), 1);
    assert_int_equal(m->runs[0].min_index, 0);
    assert_int_equal(m->runs[0].max_index, 1838);
    lux_obj_free(m);
}

static void test_fans_and_sharing(void **state)
{
    lux_obj_mesh *m;
    (void)state;
    /* a pentagon: 3 triangles (0,1,2) (0,2,3) (0,3,4) */
    m = load_text("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0.5 2 0\nv 0 1 0\nf 1 2 3 4 5\n");
    assert_int_equal(m->triangle_count, 3);
    assert_int_equal(m->vertex_count, 5);
    assert_null(m->normals);
    {
        static const uint32_t want[9] = {0, 1, 2, 0, 2, 3, 0, 3, 4};
        assert_memory_equal(m->indices, want, sizeof want);
    }
    lux_obj_free(m);

    /* the same position with two normals is two vertices; negative indices are relative */
    m = load_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvn 0 0 1\nvn 0 0 -1\n"
                  "f 1//1 2//1 3//1\nf -4//-1 -1//-1 -2//-1\n");
    assert_int_equal(m->triangle_count, 2);
    assert_int_equal(m->vertex_count, 6);
    assert_non_null(m->normals);
    assert_float_equal(m->normals[3 * m->indices[3] + 2], -1.0f, 0);
    assert_float_equal(m->positions[3 * m->indices[4] + 0], 1.0f, 0); /* -1 = the 4th position */
    assert_float_equal(m->positions[3 * m->indices[4] + 1], 1.0f, 0);
    lux_obj_free(m);

    /* forward references are allowed (the whole file defines the range), v/vt/vn parsed */
    m = load_text("vt 0 0\nf 1/1/1 2/1/1 3/1/1\n" TRI "vn 0 0 1\n");
    assert_int_equal(m->triangle_count, 1);
    assert_int_equal(m->triangle_normals[0], 1);
    lux_obj_free(m);

    /* a face with and one without normals */
    m = load_text(TRI "vn 0 0 1\nf 1//1 2//1 3//1\nf 1 2 3\n");
    assert_int_equal(m->triangle_normals[0], 1);
    assert_int_equal(m->triangle_normals[1], 0);
    lux_obj_free(m);

    /* CR LF, a UTF-8 byte-order mark, comments, tabs, and w after x y z */
    m = load_text("\xEF\xBB\xBF# c\r\nv\t0 0 0 1\r\nv 1 0 0\r\nv 0 1 0\r\n\r\nf 1 2 3\r\n");
    assert_int_equal(m->triangle_count, 1);
    lux_obj_free(m);
}

static void test_refusals(void **state)
{
    char face[4096], nul[] = TRI "f 1 2 3\nv 0\0 0 0\n";
    size_t n;
    int i;
    (void)state;
    expect_refusal("v 1 2\n", 6, 1, "'v' needs 3 numbers");
    expect_refusal("v 1 2 3\nvn 0 1\n", 15, 2, "'vn' needs 3 numbers");
    expect_refusal(TRI "v nan 0 0\n", strlen(TRI) + 10, 4, "bad number 'nan'");
    expect_refusal(TRI "v inf 0 0\n", strlen(TRI) + 10, 4, "bad number 'inf'");
    expect_refusal("v 1 2 3.1+e2\n", 13, 1, "bad number '3.1+e2'");
    expect_refusal("v 0x10 0 0\n", 11, 1, "bad number");
    expect_refusal("v 1e39 0 0\n", 11, 1, "number out of range");
    expect_refusal(TRI "f 1 2 4\n", strlen(TRI) + 8, 4, "vertex index '4' out of range");
    expect_refusal(TRI "f -1 -2 -4\n", strlen(TRI) + 11, 4, "before this line");
    expect_refusal(TRI "f 0 1 2\n", strlen(TRI) + 8, 4, "index 0");
    expect_refusal(TRI "f 1 2\n", strlen(TRI) + 6, 4, "fewer than 3");
    expect_refusal(TRI "f 1 2 x\n", strlen(TRI) + 8, 4, "bad vertex index 'x'");
    expect_refusal(TRI "f 1/q 2 3\n", strlen(TRI) + 10, 4, "bad texture coordinate index");
    expect_refusal(TRI "f 1//2 2//2 3//2\n", strlen(TRI) + 17, 4, "normal index '2' out of range");
    expect_refusal(TRI "f 1// 2 3\n", strlen(TRI) + 10, 4, "bad face corner");
    expect_refusal(TRI "f 1/1/1/1 2 3\n", strlen(TRI) + 14, 4, "bad face corner '1/1/1/1'");
    expect_refusal(TRI "f 99999999999999999999 2 3\n", strlen(TRI) + 27, 4, "out of range");
    n = (size_t)snprintf(face, sizeof face, TRI "f");
    for (i = 0; i < 256; i++)
        n += (size_t)snprintf(face + n, sizeof face - n, " %d", 1 + i % 3);
    face[n++] = '\n';
    expect_refusal(face, n, 4, "more than 255 vertices");
    expect_refusal(nul, sizeof nul - 1, 5, "binary data");
    expect_refusal("\xFF\xFEv\0 \0", 6, 1, "UTF-16");
    expect_refusal("", 0, 0, "no faces");
    expect_refusal(TRI "l 1 2\np 3\n", strlen(TRI) + 10, 0, "no faces");
    expect_refusal("\r\n\rv 1 2\n", 9, 3, "'v' needs 3 numbers"); /* a lone CR ends a line too */
}

static void test_missing_file(void **state)
{
    lux_obj_mesh *m = (lux_obj_mesh *)1;
    char err[512];
    (void)state;
    assert_int_equal(lux_obj_load("/nonexistent/x.obj", &m, err, sizeof err), -1);
    assert_null(m);
    assert_string_equal(err, "/nonexistent/x.obj: cannot open: No such file or directory");
    assert_int_equal(lux_obj_load(NULL, &m, err, sizeof err), -1);
    assert_int_equal(lux_obj_load(BUNNY, NULL, NULL, 0), -1);
    /* a directory */
    assert_int_equal(lux_obj_load("/usr", &m, err, sizeof err), -1);
    assert_null(m);
}

static void test_materials(void **state)
{
    lux_obj_mesh *m = NULL;
    char err[512];
    const char *obj = "mtllib quad.mtl\n" TRI "v 1 1 0\n"
                      "usemtl red\nf 1 2 3\nusemtl glass\nf 2 4 3\nusemtl nothing\nf 1 2 4\n";
    const char *mtl = "newmtl red\nKa 0.1 0.2 0.3\nKd 0.9 0 0\nKs 0.5 0.5 0.5\nKe 0 0 0.25\n"
                      "Ns 500\n\nnewmtl glass\nKd 0 0 1\nd 0.5\nNs 10\n";
    (void)state;
    write_file("quad.obj", obj, strlen(obj));
    write_file("quad.mtl", mtl, strlen(mtl));
    if (lux_obj_load(tmp_path("quad.obj"), &m, err, sizeof err) != 0)
        fail_msg("%s", err);
    assert_int_equal(m->material_count, 2);
    assert_string_equal(m->materials[0].name, "red");
    assert_float_equal(m->materials[0].ambient[2], 0.3f, 1e-6f);
    assert_float_equal(m->materials[0].diffuse[0], 0.9f, 1e-6f);
    assert_float_equal(m->materials[0].diffuse[3], 1.0f, 0);
    assert_float_equal(m->materials[0].specular[1], 0.5f, 1e-6f);
    assert_float_equal(m->materials[0].emission[2], 0.25f, 1e-6f);
    assert_float_equal(m->materials[0].shininess, 128.0f, 0); /* Ns 500 clamped to GL's range */
    assert_float_equal(m->materials[1].diffuse[3], 0.5f, 1e-6f);
    assert_float_equal(m->materials[1].shininess, 10.0f, 0);
    assert_int_equal(m->triangle_material[0], 0);
    assert_int_equal(m->triangle_material[1], 1);
    assert_int_equal(m->triangle_material[2], -1);
    assert_non_null(strstr(m->warnings, "nothing"));
    assert_int_equal(check_runs(m), 3);
    assert_int_equal(m->runs[1].min_index, 1); /* f 2 4 3 */
    assert_int_equal(m->runs[1].max_index, 3);
    lux_obj_free(m);

    /* a missing MTL file is a warning, not an error */
    write_file("nomtl.obj", "mtllib gone.mtl\nusemtl red\n" TRI "f 1 2 3\n",
               strlen("mtllib gone.mtl\nusemtl red\n" TRI "f 1 2 3\n"));
    if (lux_obj_load(tmp_path("nomtl.obj"), &m, err, sizeof err) != 0)
        fail_msg("%s", err);
    assert_int_equal(m->material_count, 0);
    assert_int_equal(m->triangle_material[0], -1);
    assert_non_null(strstr(m->warnings, "gone.mtl"));
    lux_obj_free(m);
}

/* A growing text buffer for the large generated files below. */
typedef struct text {
    char *p;
    size_t n, cap;
} text;

static void appendf(text *t, const char *fmt, ...)
{
    for (;;) {
        va_list ap;
        int k;
        va_start(ap, fmt);
        k = vsnprintf(t->p ? t->p + t->n : NULL, t->p ? t->cap - t->n : 0, fmt, ap);
        va_end(ap);
        assert_true(k >= 0);
        if (t->p && t->n + (size_t)k < t->cap) {
            t->n += (size_t)k;
            return;
        }
        t->cap = 2 * (t->cap + (size_t)k) + 4096;
        t->p = (char *)realloc(t->p, t->cap);
        assert_non_null(t->p);
    }
}

/* Load tmp_path(obj) with lux_obj_load_flags; the message must start with `prefix` (a path under
 * the temporary folder) and contain `want`. */
static void expect_mtl_refusal(const char *obj, const char *prefix, const char *want)
{
    lux_obj_mesh *m = (lux_obj_mesh *)1;
    char err[1024], path[1024], pre[1024];
    snprintf(path, sizeof path, "%s", tmp_path(obj));
    snprintf(pre, sizeof pre, "%s", tmp_path(prefix));
    assert_int_equal(lux_obj_load_flags(path, LUX_OBJ_MTL, &m, err, sizeof err), -1);
    assert_null(m);
    if (strncmp(err, pre, strlen(pre)) != 0 || !strstr(err, want))
        fail_msg("message '%s', expected '%s...%s'", err, pre, want);
}

/* MTL errors name the MTL and its line, never the OBJ's (which once got the blame, with the
 * OBJ's last checked line). */
static void test_mtl_errors(void **state)
{
    (void)state;
    write_file("m.mtl", "newmtl red\nKd 1e39 0 0\n", strlen("newmtl red\nKd 1e39 0 0\n"));
    write_file("m.obj", "mtllib m.mtl\n" TRI "f 1 2 3\n# c\n# c\n",
               strlen("mtllib m.mtl\n" TRI "f 1 2 3\n# c\n# c\n"));
    expect_mtl_refusal("m.obj", "m.mtl:2: ", "material 'red': Kd is not a finite number");

    /* the second material's block, the last Ns in it (tinyobjloader reads 0e999 as nan); the
     * first mtllib file that loads is used, a later one still read */
    write_file("m2.mtl", "# two\nnewmtl a\nKd 1 1 1\nNs 5\nnewmtl b\r\nNs 1\r\n  Ns\t0e999 \r\nKa 0 0 0\n",
               strlen("# two\nnewmtl a\nKd 1 1 1\nNs 5\nnewmtl b\r\nNs 1\r\n  Ns\t0e999 \r\nKa 0 0 0\n"));
    write_file("m2.obj", "mtllib gone.mtl m2.mtl\n" TRI "f 1 2 3\n",
               strlen("mtllib gone.mtl m2.mtl\n" TRI "f 1 2 3\n"));
    expect_mtl_refusal("m2.obj", "m2.mtl:7: ", "material 'b': Ns is not a finite number");

    /* dissolve: a `Tr` when there is no `d`; with a `d` the `d` (Tr is then ignored) */
    write_file("m3.mtl", "newmtl t\nTr -1e39\n", strlen("newmtl t\nTr -1e39\n"));
    write_file("m3.obj", "mtllib m3.mtl\n" TRI "f 1 2 3\n", strlen("mtllib m3.mtl\n" TRI "f 1 2 3\n"));
    expect_mtl_refusal("m3.obj", "m3.mtl:2: ", "material 't': Tr is not a finite number");
    write_file("m3.mtl", "newmtl t\nd 1e40\nTr 0.5\n", strlen("newmtl t\nd 1e40\nTr 0.5\n"));
    expect_mtl_refusal("m3.obj", "m3.mtl:2: ", "material 't': d is not a finite number");

    /* no newmtl at all: the whole file is one (unnamed) material */
    write_file("m3.mtl", "\nKe 0 1e39 0\n", strlen("\nKe 0 1e39 0\n"));
    expect_mtl_refusal("m3.obj", "m3.mtl:2: ", "material '': Ke is not a finite number");

    /* the same through lux_obj_load (which reads materials) and from memory */
    {
        lux_obj_mesh *m = NULL;
        char err[1024], want[1024];
        const char *obj = "mtllib m.mtl\n" TRI "f 1 2 3\n";
        snprintf(want, sizeof want, "%s/m.mtl:2: material 'red'", tmpdir);
        assert_int_equal(lux_obj_load(tmp_path("m.obj"), &m, err, sizeof err), -1);
        assert_non_null(strstr(err, "m.mtl:2: material 'red'"));
        assert_int_equal(lux_obj_load_memory(obj, strlen(obj), "t.obj", tmpdir, &m, err, sizeof err),
                         -1);
        assert_int_equal(strncmp(err, want, strlen(want)), 0);
    }
}

/* MTL numbers are read as strictly as the OBJ's (tinyobjloader read "nan", "x", "1,5" or "0x1" as
 * 0 and ignored missing or extra numbers), and a colour of one number is grey, as the MTL format
 * says (tinyobjloader made Kd 0.5 red: 0.5 0 0). */
static void test_mtl_numbers(void **state)
{
    static const struct { const char *line, *want; } bad[] = {
        {"Kd 1 nan 0", "material 'a': Kd: bad number 'nan'"},
        {"Kd 1 inf 0", "material 'a': Kd: bad number 'inf'"},
        {"Ka x 0 0", "material 'a': Ka: bad number 'x'"},
        {"Ks 1,5 0 0", "material 'a': Ks: bad number '1,5'"},
        {"Ke 0x1 0 0", "material 'a': Ke: bad number '0x1'"},
        {"Kd 1 2", "material 'a': Kd takes 1 or 3 numbers"},
        {"Kd 1 0 0 0", "material 'a': Kd takes 1 or 3 numbers"},
        {"Kd", "material 'a': Kd takes 1 or 3 numbers"},
        {"Ns abc", "material 'a': Ns: bad number 'abc'"},
        {"Ns 10 20", "material 'a': Ns takes 1 number"},
        {"d nan", "material 'a': d: bad number 'nan'"},
        {"Tr -", "material 'a': Tr: bad number '-'"},
        {"Kd 1 1e999 0", "material 'a': Kd is not a finite number"},
    };
    char mtl[128];
    lux_obj_mesh *m = NULL;
    char err[1024];
    (void)state;
    write_file("n.obj", "mtllib n.mtl\nusemtl a\n" TRI "f 1 2 3\n", strlen("mtllib n.mtl\nusemtl a\n" TRI "f 1 2 3\n"));
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        /* the statement on line 3, after a good one: a bad statement is refused even if a later
         * one would win */
        snprintf(mtl, sizeof mtl, "newmtl a\nKd 1 1 1\n%s\nKd 0 0 0\n", bad[i].line);
        write_file("n.mtl", mtl, strlen(mtl));
        expect_mtl_refusal("n.obj", "n.mtl:3: ", bad[i].want);
    }
    /* grey from one number; three are taken as they are; blanks and tabs around them */
    snprintf(mtl, sizeof mtl, "newmtl a\nKd 0.5\nKa\t0.25 \nKs 1 0.5 0\nNs 8\n");
    write_file("n.mtl", mtl, strlen(mtl));
    if (lux_obj_load(tmp_path("n.obj"), &m, err, sizeof err) != 0)
        fail_msg("%s", err);
    assert_int_equal(m->material_count, 1);
    assert_float_equal(m->materials[0].diffuse[1], 0.5f, 0.0f);
    assert_float_equal(m->materials[0].diffuse[2], 0.5f, 0.0f);
    assert_float_equal(m->materials[0].ambient[2], 0.25f, 0.0f);
    assert_float_equal(m->materials[0].specular[1], 0.5f, 0.0f);
    assert_float_equal(m->materials[0].specular[2], 0.0f, 0.0f);
    assert_float_equal(m->materials[0].shininess, 8.0f, 0.0f);
    lux_obj_free(m);
}

/* Without LUX_OBJ_MTL no MTL file is opened: not a bad one, not a FIFO (which would block), not
 * /dev/zero (endless); with it, what is not a regular file is skipped like a missing MTL, without
 * opening it, and an MTL over LUX_OBJ_MAX_MTL_SIZE is refused without reading it. */
static void test_mtl_only_when_asked(void **state)
{
    lux_obj_mesh *m = NULL;
    char err[1024];
    const char *obj = "mtllib m.mtl\nmtllib fifo.mtl\nmtllib /dev/zero\nmtllib /dev/zero\n"
                      "mtllib sub.mtl\nusemtl red\n" TRI "f 1 2 3\n";
    FILE *f;
    (void)state;
    write_file("m.mtl", "newmtl red\nKd 1e39 0 0\n", strlen("newmtl red\nKd 1e39 0 0\n"));
    write_file("special.obj", obj, strlen(obj));
    assert_int_equal(mkdir(tmp_path("sub.mtl"), 0700), 0);
    assert_int_equal(mkfifo(tmp_path("fifo.mtl"), 0600), 0);
    alarm(60); /* if a FIFO is ever opened again, fail (SIGALRM) instead of hanging */

    if (lux_obj_load_flags(tmp_path("special.obj"), 0, &m, err, sizeof err) != 0)
        fail_msg("%s", err);
    assert_int_equal(m->material_count, 0);
    assert_int_equal(m->triangle_material[0], -1);
    /* nothing opened, so nothing to report (only the unknown `usemtl red`) */
    assert_null(strstr(m->warnings, "m.mtl"));
    assert_null(strstr(m->warnings, "fifo.mtl"));
    assert_null(strstr(m->warnings, "sub.mtl"));
    assert_null(strstr(m->warnings, "/dev/zero"));
    lux_obj_free(m);
    /* the same from memory without a folder (no default materials either) */
    assert_int_equal(lux_obj_load_memory(obj, strlen(obj), "t.obj", NULL, &m, err, sizeof err), 0);
    assert_int_equal(m->material_count, 0);
    lux_obj_free(m);

    /* with materials: the bad MTL is an error; the special files alone are warnings */
    expect_mtl_refusal("special.obj", "m.mtl:2: ", "Kd is not a finite number");
    write_file("m.mtl", "newmtl red\nKd 1 0 0\n", strlen("newmtl red\nKd 1 0 0\n"));
    if (lux_obj_load_flags(tmp_path("special.obj"), LUX_OBJ_MTL, &m, err, sizeof err) != 0)
        fail_msg("%s", err);
    assert_int_equal(m->material_count, 1);
    assert_int_equal(m->triangle_material[0], 0);
    assert_non_null(strstr(m->warnings, "fifo.mtl: not a regular file (materials not loaded)"));
    assert_non_null(strstr(m->warnings, "/dev/zero: not a regular file"));
    assert_non_null(strstr(m->warnings, "sub.mtl: not a regular file"));
    lux_obj_free(m);
    alarm(0);

    /* a missing MTL named again and again is looked up and reported once */
    {
        const char *again = "mtllib gone.mtl\nmtllib gone.mtl\n" TRI "mtllib gone.mtl also-gone.mtl gone.mtl\nf 1 2 3\n";
        write_file("again.obj", again, strlen(again));
        stat_watch = "/gone.mtl";
        stat_watched = 0;
        if (lux_obj_load_flags(tmp_path("again.obj"), LUX_OBJ_MTL, &m, err, sizeof err) != 0)
            fail_msg("%s", err);
        stat_watch = "";
        if (stat_watched != 1) fail_msg("gone.mtl looked up %d times", stat_watched);
        int gone = 0, also = 0;
        for (const char *w = m->warnings; (w = strstr(w, "gone.mtl: cannot open")) != NULL; w++)
            gone += w == m->warnings || w[-1] == '/';
        for (const char *w = m->warnings; (w = strstr(w, "also-gone.mtl: cannot open")) != NULL; w++) also++;
        if (gone != 1 || also != 1) fail_msg("warned %d and %d times:\n%s", gone, also, m->warnings);
        lux_obj_free(m);
    }

    /* one byte over the limit (a sparse file): refused, naming the MTL */
    f = fopen(tmp_path("big.mtl"), "wb");
    assert_non_null(f);
    fclose(f);
    assert_int_equal(truncate(tmp_path("big.mtl"), (off_t)LUX_OBJ_MAX_MTL_SIZE + 1), 0);
    write_file("big.obj", "mtllib big.mtl\n" TRI "f 1 2 3\n", strlen("mtllib big.mtl\n" TRI "f 1 2 3\n"));
    expect_mtl_refusal("big.obj", "big.mtl: ", "MTL file larger than 64 MiB");
    if (lux_obj_load_flags(tmp_path("big.obj"), 0, &m, err, sizeof err) != 0)
        fail_msg("%s", err);
    lux_obj_free(m);
    assert_int_equal(unlink(tmp_path("big.mtl")), 0);
}

/* An MTL's materials are bounded by count, not only by bytes (tinyobjloader keeps about 2 KB per
 * `newmtl`: a 4 MiB MTL took 1 GB); one file named twice (a.mtl, ./a.mtl) is read once. */
static void test_mtl_limits(void **state)
{
    text t = {NULL, 0, 0};
    lux_obj_mesh *m = NULL;
    char err[1024], where[64];
    int i;
    (void)state;
    for (i = 0; i < LUX_OBJ_MAX_MATERIALS; i++)
        appendf(&t, "newmtl m%d\nKd 1 0 0\n", i);
    write_file("lim.mtl", t.p, t.n);
    write_file("lim.obj", "mtllib lim.mtl\nusemtl m65535\n" TRI "f 1 2 3\n",
               strlen("mtllib lim.mtl\nusemtl m65535\n" TRI "f 1 2 3\n"));
    if (lux_obj_load(tmp_path("lim.obj"), &m, err, sizeof err) != 0)
        fail_msg("%s", err);
    assert_int_equal(m->material_count, LUX_OBJ_MAX_MATERIALS);
    assert_int_equal(m->triangle_material[0], LUX_OBJ_MAX_MATERIALS - 1);
    lux_obj_free(m);
    appendf(&t, "newmtl one_more\n");
    write_file("lim.mtl", t.p, t.n);
    snprintf(where, sizeof where, "lim.mtl:%d: ", 2 * LUX_OBJ_MAX_MATERIALS + 1);
    expect_mtl_refusal("lim.obj", where, "more than 65536 materials");
    free(t.p);

    /* the limit is on the whole mesh: two files of 40000 each */
    t.p = NULL, t.n = t.cap = 0;
    for (i = 0; i < 40000; i++)
        appendf(&t, "newmtl m%d\n", i);
    write_file("lim2.mtl", t.p, t.n);
    write_file("lim3.mtl", t.p, t.n);
    free(t.p);
    write_file("lim2.obj", "mtllib lim2.mtl\nmtllib lim3.mtl\n" TRI "f 1 2 3\n",
               strlen("mtllib lim2.mtl\nmtllib lim3.mtl\n" TRI "f 1 2 3\n"));
    expect_mtl_refusal("lim2.obj", "lim3.mtl:25537: ", "more than 65536 materials");

    /* the same file under three names: read once (a second read only added unreachable copies) */
    write_file("one.mtl", "newmtl a\nKd 1 0 0\nnewmtl b\n", strlen("newmtl a\nKd 1 0 0\nnewmtl b\n"));
    write_file("one.obj", "mtllib one.mtl\nmtllib ./one.mtl\nmtllib .//one.mtl\nusemtl b\n" TRI "f 1 2 3\n",
               strlen("mtllib one.mtl\nmtllib ./one.mtl\nmtllib .//one.mtl\nusemtl b\n" TRI "f 1 2 3\n"));
    if (lux_obj_load(tmp_path("one.obj"), &m, err, sizeof err) != 0)
        fail_msg("%s", err);
    assert_int_equal(m->material_count, 2);
    assert_int_equal(m->triangle_material[0], 1);
    lux_obj_free(m);
}

/* tinyobjloader adds a warning line for every unknown `usemtl`: 1,000,000 such lines (14 MB) made
 * 40 MB of warnings, kept with the mesh. Now repeats are dropped and at most the first 100 lines
 * kept, with a count of the rest; a later, different warning (a missing MTL) is still listed. */
static void test_warnings_bounded(void **state)
{
    text t = {NULL, 0, 0};
    lux_obj_mesh *m = NULL;
    char err[1024];
    int i;
    (void)state;
    appendf(&t, TRI "f 1 2 3\n");
    for (i = 0; i < 1000000; i++)
        appendf(&t, "usemtl nosuch\n");
    appendf(&t, "mtllib gone.mtl\n");
    for (i = 0; i < 300000; i++)
        appendf(&t, "usemtl n%d\nf 1 2 3\n", i);
    write_file("warn.obj", t.p, t.n);
    free(t.p);
    if (lux_obj_load(tmp_path("warn.obj"), &m, err, sizeof err) != 0)
        fail_msg("%s", err);
    assert_int_equal(m->triangle_count, 300001);
    assert_true(strlen(m->warnings) <= 20000);
    assert_non_null(strstr(m->warnings, "material [ 'nosuch' ] not found"));
    assert_null(strstr(strstr(m->warnings, "'nosuch'") + 1, "'nosuch'")); /* once */
    assert_non_null(strstr(m->warnings, "gone.mtl: cannot open"));
    assert_non_null(strstr(m->warnings, "material [ 'n0' ] not found"));
    assert_non_null(strstr(m->warnings, "more warning lines not listed"));
    assert_int_equal(m->warnings[strlen(m->warnings) - 1], '\n');
    lux_obj_free(m);

    /* a few warnings are all kept, as they were */
    m = load_text("usemtl a\nusemtl b\nusemtl a\n" TRI "f 1 2 3\n");
    assert_string_equal(m->warnings, "material [ 'a' ] not found in .mtl\n"
                                     "material [ 'b' ] not found in .mtl\n");
    lux_obj_free(m);
}

/* ---- smooth normals ------------------------------------------------------------------------- */

static const char *cube_text =
    "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n"
    "f 5 6 7 8\nf 2 1 4 3\nf 1 5 8 4\nf 6 2 3 7\nf 8 7 3 4\nf 1 2 6 5\n";

static void test_smooth_normals(void **state)
{
    lux_obj_mesh *m;
    char err[256];
    int i;
    (void)state;
    /* crease 180: every corner at a position gets the same normal (the area-weighted sum of all
     * triangles there), pointing out into the position's octant */
    m = load_text(cube_text);
    check_runs(m);
    assert_int_equal(lux_obj_smooth_normals(m, 180, err, sizeof err), 0);
    for (i = 0; i < m->triangle_count; i++)
        assert_int_equal(m->triangle_normals[i], 1);
    assert_int_equal(check_runs(m), 1); /* rebuilt: the normals are all there now */
    {
        uint32_t first[8];
        for (i = 0; i < 8; i++)
            first[i] = UINT32_MAX;
        for (i = 0; i < 3 * m->triangle_count; i++) {
            uint32_t v = m->indices[i];
            const float *p = m->positions + 3 * v, *n = m->normals + 3 * v;
            int k, pos = m->vertex_position[v];
            assert_float_equal(n[0] * n[0] + n[1] * n[1] + n[2] * n[2], 1.0f, 1e-6f);
            for (k = 0; k < 3; k++)
                assert_true(n[k] * p[k] > 0.3f);
            if (first[pos] == UINT32_MAX)
                first[pos] = v;
            assert_int_equal(first[pos], v); /* one vertex per position */
        }
    }
    /* and no other: the vertices without normals the triangles used before are gone */
    assert_int_equal(m->vertex_count, 8);
    lux_obj_free(m);

    /* crease 60: the faces meet at 90 degrees, so every corner keeps its face's normal */
    m = load_text(cube_text);
    assert_int_equal(lux_obj_smooth_normals(m, 60, err, sizeof err), 0);
    assert_int_equal(m->vertex_count, 24); /* 8 corners of 3 faces each */
    for (i = 0; i < 3 * m->triangle_count; i += 3) {
        const float *n = m->normals + 3 * m->indices[i];
        assert_float_equal(fabsf(n[0]) + fabsf(n[1]) + fabsf(n[2]), 1.0f, 1e-6f);
        assert_memory_equal(n, m->normals + 3 * m->indices[i + 1], 3 * sizeof(float));
    }
    lux_obj_free(m);

    /* area weighting: at the shared corner (0,0,0) a triangle of area 2 facing +z and one of
     * area 0.5 facing +x give (0.5, 0, 2) normalised */
    m = load_text("v 0 0 0\nv 2 0 0\nv 0 2 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 4 5\n");
    assert_int_equal(lux_obj_smooth_normals(m, 180, err, sizeof err), 0);
    {
        const float *n = m->normals + 3 * m->indices[0];
        float l = sqrtf(0.25f + 4.0f);
        assert_float_equal(n[0], 0.5f / l, 1e-6f);
        assert_float_equal(n[1], 0.0f, 1e-6f);
        assert_float_equal(n[2], 2.0f / l, 1e-6f);
    }
    lux_obj_free(m);

    /* normals from the file are kept; a degenerate face gets (0, 0, 1) */
    m = load_text(TRI "vn 1 0 0\nf 1//1 2//1 3//1\nf 1 1 1\n");
    assert_int_equal(lux_obj_smooth_normals(m, 180, err, sizeof err), 0);
    assert_float_equal(m->normals[3 * m->indices[0]], 1.0f, 0);
    assert_float_equal(m->normals[3 * m->indices[3] + 2], 1.0f, 0);
    assert_int_equal(lux_obj_smooth_normals(m, NAN, err, sizeof err), -1);
    lux_obj_free(m);
}

/* ---- smooth normals at scale: no longer quadratic in the corners at one position ------------ */

/* The audit's degenerate fan: faces `f 1 2 3 1 2 3 ...` of 255 corners, fanned into triangles that
 * repeat (1,2,3) and degenerate ones like (1,3,1), about 420,000 corners at position 1. Comparing
 * every pair of corners there took about 10 minutes (400 such lines: 34 s). Every corner gets
 * the one face normal, (0,0,1), also the degenerate triangles (whose zero normal takes them all). */
static void test_smooth_degenerate_fan(void **state)
{
    text t = {NULL, 0, 0};
    lux_obj_mesh *m = NULL;
    char err[256];
    int i, k;
    (void)state;
    appendf(&t, TRI);
    for (i = 0; i < 1000; i++) {
        appendf(&t, "f");
        for (k = 0; k < 85; k++)
            appendf(&t, " 1 2 3");
        appendf(&t, "\n");
    }
    if (lux_obj_load_memory(t.p, t.n, "fan.obj", NULL, &m, err, sizeof err) != 0)
        fail_msg("%s", err);
    free(t.p);
    assert_int_equal(m->triangle_count, 1000 * 253);
    assert_int_equal(lux_obj_smooth_normals(m, 30, err, sizeof err), 0);
    {
        uint32_t used[3] = {UINT32_MAX, UINT32_MAX, UINT32_MAX};
        for (i = 0; i < 3 * m->triangle_count; i++) {
            uint32_t v = m->indices[i];
            int p = m->vertex_position[v];
            assert_float_equal(m->normals[3 * v], 0.0f, 0);
            assert_float_equal(m->normals[3 * v + 1], 0.0f, 0);
            assert_float_equal(m->normals[3 * v + 2], 1.0f, 0);
            if (used[p] == UINT32_MAX)
                used[p] = v;
            assert_int_equal(used[p], v); /* one vertex per position */
        }
    }
    lux_obj_free(m);
}

/* A flat disc in the plane y = z (exactly, in floats), fanned around its centre: 300,000 face
 * normals of one direction whose lengths all differ, so 300,000 distinct normals at one position,
 * all within the crease of each other. The pairwise comparison took about 4 minutes here. */
static void test_smooth_wide_fan(void **state)
{
    const int n = 300000;
    text t = {NULL, 0, 0};
    lux_obj_mesh *m = NULL;
    char err[256];
    int i, centre_vertex = -1;
    (void)state;
    appendf(&t, "v 0 0 0\n");
    for (i = 0; i < n; i++) {
        double a = 6.283185307179586 * i / n;
        appendf(&t, "v %.7f %.7f %.7f\n", cos(a), sin(a), sin(a));
    }
    for (i = 0; i < n; i++)
        appendf(&t, "f 1 %d %d\n", 2 + i, 2 + (i + 1) % n);
    if (lux_obj_load_memory(t.p, t.n, "disc.obj", NULL, &m, err, sizeof err) != 0)
        fail_msg("%s", err);
    free(t.p);
    assert_int_equal(lux_obj_smooth_normals(m, 60, err, sizeof err), 0);
    for (i = 0; i < 3 * m->triangle_count; i++) {
        uint32_t v = m->indices[i];
        const float *nv = m->normals + 3 * v;
        /* the plane's normal: (1,0,0) x (0,1,1), normalised */
        assert_float_equal(nv[0], 0.0f, 0);
        assert_float_equal(nv[1], -0.70710678f, 1e-6f);
        assert_float_equal(nv[2], 0.70710678f, 1e-6f);
        if (m->vertex_position[v] == 0) {
            if (centre_vertex < 0)
                centre_vertex = (int)v;
            assert_int_equal(v, centre_vertex); /* the same sum for every corner there */
        }
    }
    lux_obj_free(m);
}

/* The apex of a cone of 5000 sides: 5000 normals on a circle, most pairs beyond the crease, so
 * each corner sums only its neighbours within the crease (the search for them is no longer a scan
 * of all triangles). A few corners are checked against that scan done here. */
static void test_smooth_many_normals(void **state)
{
    const int n = 5000;
    static const float creases[] = {0, 1, 30, 90, 120};
    text t = {NULL, 0, 0};
    char err[256];
    int i, c;
    (void)state;
    appendf(&t, "v 0 0 0.7\n");
    for (i = 0; i < n; i++) {
        double a = 6.283185307179586 * i / n;
        appendf(&t, "v %.7f %.7f 0\n", cos(a), sin(a));
    }
    for (i = 0; i < n; i++)
        appendf(&t, "f 1 %d %d\n", 2 + i, 2 + (i + 1) % n);
    for (c = 0; c < (int)(sizeof creases / sizeof creases[0]); c++) {
        lux_obj_mesh *m = NULL;
        double (*fn)[3];
        double cosc = cos(creases[c] * 3.14159265358979323846 / 180.0);
        if (lux_obj_load_memory(t.p, t.n, "cone.obj", NULL, &m, err, sizeof err) != 0)
            fail_msg("%s", err);
        fn = (double (*)[3])malloc((size_t)n * sizeof *fn);
        assert_non_null(fn);
        for (i = 0; i < n; i++) {
            const float *a = m->positions + 3 * m->indices[3 * i];
            const float *b = m->positions + 3 * m->indices[3 * i + 1];
            const float *d = m->positions + 3 * m->indices[3 * i + 2];
            double u[3] = {(double)b[0] - a[0], (double)b[1] - a[1], (double)b[2] - a[2]};
            double v[3] = {(double)d[0] - a[0], (double)d[1] - a[1], (double)d[2] - a[2]};
            fn[i][0] = u[1] * v[2] - u[2] * v[1];
            fn[i][1] = u[2] * v[0] - u[0] * v[2];
            fn[i][2] = u[0] * v[1] - u[1] * v[0];
        }
        assert_int_equal(lux_obj_smooth_normals(m, creases[c], err, sizeof err), 0);
        for (i = 0; i < n; i += 97) {
            const float *got = m->normals + 3 * m->indices[3 * i]; /* the apex corner */
            double s[3] = {0, 0, 0}, l;
            double lt = sqrt(fn[i][0] * fn[i][0] + fn[i][1] * fn[i][1] + fn[i][2] * fn[i][2]);
            int j, k;
            for (j = 0; j < n; j++) {
                double lu = sqrt(fn[j][0] * fn[j][0] + fn[j][1] * fn[j][1] + fn[j][2] * fn[j][2]);
                double d = fn[i][0] * fn[j][0] + fn[i][1] * fn[j][1] + fn[i][2] * fn[j][2];
                if (j != i && d < cosc * lt * lu)
                    continue;
                for (k = 0; k < 3; k++)
                    s[k] += fn[j][k];
            }
            l = sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
            for (k = 0; k < 3; k++)
                if (fabs(got[k] - s[k] / l) > 1e-6)
                    fail_msg("crease %g, triangle %d: normal[%d] %.9g, expected %.9g",
                             (double)creases[c], i, k, (double)got[k], s[k] / l);
        }
        free(fn);
        lux_obj_free(m);
    }
    free(t.p);
}

/* ---- the real models ------------------------------------------------------------------------ */

/* Every OBJ of a folder is loaded or refused with a message naming it; loaded meshes are sane. */
static int load_folder(const char *dir, int *loaded, int *refused)
{
    DIR *d = opendir(dir);
    struct dirent *e;
    if (!d)
        return -1;
    while ((e = readdir(d)) != NULL) {
        char path[1024], err[1024];
        lux_obj_mesh *m = NULL;
        size_t n = strlen(e->d_name);
        int i;
        if (n < 4 || strcmp(e->d_name + n - 4, ".obj") != 0)
            continue;
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        err[0] = '\0';
        if (lux_obj_load(path, &m, err, sizeof err) != 0) {
            assert_null(m);
            assert_int_equal(strncmp(err, path, strlen(path)), 0);
            assert_null(strchr(err, '\n'));
            print_message("    refused %s\n", err);
            ++*refused;
            continue;
        }
        assert_true(m->triangle_count > 0);
        for (i = 0; i < 3 * m->triangle_count; i++)
            assert_true(m->indices[i] < (uint32_t)m->vertex_count);
        for (i = 0; i < m->triangle_count; i++)
            assert_true(m->triangle_material[i] >= -1 &&
                        m->triangle_material[i] < m->material_count);
        for (i = 0; i < 3 * m->vertex_count; i++)
            assert_true(isfinite(m->positions[i]));
        assert_int_equal(lux_obj_smooth_normals(m, 60, err, sizeof err), 0);
        print_message("    loaded  %s: %d triangles, %d materials\n", path, m->triangle_count,
                      m->material_count);
        ++*loaded;
        lux_obj_free(m);
    }
    closedir(d);
    return 0;
}

static void test_assimp_models(void **state)
{
    int loaded = 0, refused = 0;
    (void)state;
    if (load_folder(ASSIMP_OBJ, &loaded, &refused) != 0 ||
        load_folder(ASSIMP_INVALID, &loaded, &refused) != 0) {
        print_message("assimp-testmodels not installed: skipped\n");
        skip();
    }
    /* the real models load (spider, Wuson, regr01 ...); the broken ones are refused */
    assert_true(loaded >= 15);
    assert_true(refused >= 4); /* empty.obj, malformed.obj, malformed2.obj, box_UTF16BE.obj */
}

static void test_assimp_specific(void **state)
{
    lux_obj_mesh *m = NULL;
    char err[1024];
    (void)state;
    if (access(ASSIMP_OBJ "/spider.obj", R_OK) != 0)
        skip();
    assert_int_equal(lux_obj_load(ASSIMP_INVALID "/malformed.obj", &m, err, sizeof err), -1);
    assert_non_null(strstr(err, "malformed.obj:23: vertex index '12' out of range (8 vertices defined)"));
    assert_int_equal(lux_obj_load(ASSIMP_INVALID "/empty.obj", &m, err, sizeof err), -1);
    assert_non_null(strstr(err, "no faces"));
    assert_int_equal(lux_obj_load(ASSIMP_OBJ "/box_UTF16BE.obj", &m, err, sizeof err), -1);
    assert_non_null(strstr(err, "UTF-16"));
    if (lux_obj_load(ASSIMP_OBJ "/spider.obj", &m, err, sizeof err) != 0)
        fail_msg("%s", err);
    assert_int_equal(m->position_count, 762);
    assert_true(m->material_count >= 4);
    assert_non_null(m->normals);
    lux_obj_free(m);
    /* its 4 KB line is a face of 936 corners: more than tinyobjloader can hold */
    assert_int_equal(lux_obj_load(ASSIMP_OBJ "/box_longline.obj", &m, err, sizeof err), -1);
    assert_non_null(strstr(err, "box_longline.obj:24: face with more than 255 vertices"));
}

/* ---- drawing -------------------------------------------------------------------------------- */

#define W 16
#define H 16

typedef struct target {
    uint64_t mem[LUX_CONTEXT_SIZE_MAX / 8];
    uint8_t color[W * H * 4];
    uint32_t depth[W * H];
    lux_context *ctx;
} target;

static void init_target(target *t)
{
    lux_desc d;
    memset(&d, 0, sizeof d);
    d.width = W;
    d.height = H;
    d.color = t->color;
    d.depth = t->depth;
    assert_int_equal(lux_init(&t->ctx, t->mem, sizeof t->mem, &d), LUX_OK);
    lux_clear_color(t->ctx, 0, 0, 0, 1);
    lux_clear(t->ctx, LUX_COLOR_BUFFER_BIT | LUX_DEPTH_BUFFER_BIT);
}

static const uint8_t *pixel(const target *t, int x, int y_from_top)
{
    return t->color + 4 * (y_from_top * W + x);
}

/* A square covering the whole viewport, two triangles, no normals, materials from MTL text. */
static void test_draw(void **state)
{
    static target t;
    lux_obj_mesh *m = NULL;
    char err[512];
    float before[4], after[4], spec[4];
    const char *obj = "mtllib sq.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n"
                      "usemtl green\nf 1 2 3\nusemtl none\nf 1 3 4\n";
    const char *mtl = "newmtl green\nKa 0 0 0\nKd 0 1 0\nKs 0 0 0\n";
    (void)state;
    write_file("sq.obj", obj, strlen(obj));
    write_file("sq.mtl", mtl, strlen(mtl));
    if (lux_obj_load(tmp_path("sq.obj"), &m, err, sizeof err) != 0)
        fail_msg("%s", err);

    /* unlit: the current colour everywhere */
    init_target(&t);
    lux_color4f(t.ctx, 1, 0, 0, 1);
    lux_obj_draw(t.ctx, m, LUX_OBJ_MTL);
    lux_finish(t.ctx);
    assert_int_equal(lux_get_error(t.ctx), LUX_NO_ERROR);
    assert_int_equal(pixel(&t, 12, 12)[0], 255); /* lower right: triangle 1 */
    assert_int_equal(pixel(&t, 3, 3)[0], 255);   /* upper left: triangle 2 */

    /* lit, light along the current normal (0,0,1): triangle 1 green from its MTL, triangle 2 the
     * current material's diffuse (0.8 grey by GL's default) */
    init_target(&t);
    lux_enable(t.ctx, LUX_LIGHTING);
    lux_enable(t.ctx, LUX_LIGHT0);
    {
        static const float zero[4] = {0, 0, 0, 1};
        lux_light_modelfv(t.ctx, LUX_LIGHT_MODEL_AMBIENT, zero);
    }
    lux_get_materialfv(t.ctx, LUX_FRONT, LUX_DIFFUSE, before);
    lux_get_materialfv(t.ctx, LUX_FRONT, LUX_SPECULAR, spec);
    lux_obj_draw(t.ctx, m, LUX_OBJ_MTL);
    lux_finish(t.ctx);
    assert_int_equal(lux_get_error(t.ctx), LUX_NO_ERROR);
    {
        const uint8_t *a = pixel(&t, 12, 12), *b = pixel(&t, 3, 3);
        assert_int_equal(a[0], 0);
        assert_int_equal(a[1], 255);
        assert_int_equal(a[2], 0);
        assert_int_equal(b[0], 204);
        assert_int_equal(b[1], 204);
        assert_int_equal(b[2], 204);
    }
    lux_get_materialfv(t.ctx, LUX_FRONT, LUX_DIFFUSE, after);
    assert_memory_equal(before, after, sizeof before); /* restored */

    /* without LUX_OBJ_MTL every face has the current material */
    init_target(&t);
    lux_enable(t.ctx, LUX_LIGHTING);
    lux_enable(t.ctx, LUX_LIGHT0);
    lux_obj_draw(t.ctx, m, 0);
    lux_finish(t.ctx);
    assert_memory_equal(pixel(&t, 12, 12), pixel(&t, 3, 3), 4);
    lux_obj_free(m);
}

/* Normals from the file are used: a face whose normal faces away from the light is dark. */
static void test_draw_normals(void **state)
{
    static target t;
    lux_obj_mesh *m = load_text("v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvn 0 0 1\nvn 0 0 -1\n"
                                "f 1//1 2//1 3//1\nf 1//2 3//2 4//2\n");
    static const float zero[4] = {0, 0, 0, 1};
    (void)state;
    init_target(&t);
    lux_enable(t.ctx, LUX_LIGHTING);
    lux_enable(t.ctx, LUX_LIGHT0);
    lux_light_modelfv(t.ctx, LUX_LIGHT_MODEL_AMBIENT, zero);
    lux_obj_draw(t.ctx, m, 0);
    lux_finish(t.ctx);
    assert_int_equal(pixel(&t, 12, 12)[0], 204);
    assert_int_equal(pixel(&t, 3, 3)[0], 0);
    assert_int_equal(check_runs(m), 1);
    lux_obj_free(m);
    /* faces with and without normals take runs of their own, drawn with and without the array */
    m = load_text("v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvn 0 0 -1\nf 1//1 2//1 3//1\nf 1 3 4\n");
    assert_int_equal(check_runs(m), 2);
    init_target(&t);
    lux_enable(t.ctx, LUX_LIGHTING);
    lux_enable(t.ctx, LUX_LIGHT0);
    lux_light_modelfv(t.ctx, LUX_LIGHT_MODEL_AMBIENT, zero);
    lux_normal3f(t.ctx, 0, 0, 1);
    lux_obj_draw(t.ctx, m, 0);
    lux_finish(t.ctx);
    assert_int_equal(lux_get_error(t.ctx), LUX_NO_ERROR);
    assert_int_equal(pixel(&t, 12, 12)[0], 0); /* the file's normal faces away from the light */
    assert_int_equal(pixel(&t, 3, 3)[0], 204); /* the current normal faces it */
    /* the same mesh made by hand, without runs: lux_obj_draw finds them */
    lux_obj_mesh bare = *m;
    bare.runs = NULL;
    bare.run_count = 0;
    init_target(&t);
    lux_enable(t.ctx, LUX_LIGHTING);
    lux_enable(t.ctx, LUX_LIGHT0);
    lux_light_modelfv(t.ctx, LUX_LIGHT_MODEL_AMBIENT, zero);
    lux_normal3f(t.ctx, 0, 0, 1);
    lux_obj_draw(t.ctx, &bare, 0);
    lux_finish(t.ctx);
    assert_int_equal(lux_get_error(t.ctx), LUX_NO_ERROR);
    assert_int_equal(pixel(&t, 12, 12)[0], 0);
    assert_int_equal(pixel(&t, 3, 3)[0], 204);
    lux_obj_free(m);
}

int main(void)
{
    const char *base = getenv("LUX_TEST_TMPDIR");
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bunny),
        cmocka_unit_test(test_fans_and_sharing),
        cmocka_unit_test(test_refusals),
        cmocka_unit_test(test_missing_file),
        cmocka_unit_test(test_materials),
        cmocka_unit_test(test_mtl_errors),
        cmocka_unit_test(test_mtl_numbers),
        cmocka_unit_test(test_mtl_only_when_asked),
        cmocka_unit_test(test_mtl_limits),
        cmocka_unit_test(test_warnings_bounded),
        cmocka_unit_test(test_smooth_normals),
        cmocka_unit_test(test_smooth_degenerate_fan),
        cmocka_unit_test(test_smooth_wide_fan),
        cmocka_unit_test(test_smooth_many_normals),
        cmocka_unit_test(test_assimp_models),
        cmocka_unit_test(test_assimp_specific),
        cmocka_unit_test(test_draw),
        cmocka_unit_test(test_draw_normals),
    };
    snprintf(tmpdir, sizeof tmpdir, "%s/obj-XXXXXX", base ? base : "/tmp");
    if (!mkdtemp(tmpdir)) {
        perror(tmpdir);
        return 1;
    }
    return cmocka_run_group_tests_name("lux_obj", tests, NULL, NULL);
}
