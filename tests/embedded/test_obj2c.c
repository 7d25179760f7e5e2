/* embedded/obj2c, the firmware's mesh compiler, run as a program on the bunny and on broken files:
 *   - its vertex-locality order (the default) holds the same triangles as --keep-order, each with
 *     its corners in the same cyclic order (winding), and numbers vertices in order of first use;
 *   - a direct-mapped cache of 256 entries keyed by index modulo 256 (what lux__draw borrows)
 *     loads each of the ordered mesh's vertices once, and loads the file's order's many times over
 *     (so the simulation can tell the two apart);
 *   - bad input gives file:line and a non-zero exit, and leaves no output file.
 *
 *   test_obj2c OBJ2C BUNNY.OBJ WORKDIR */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <cmocka.h>

static const char *g_obj2c, *g_bunny, *g_work;

typedef struct mesh {
    long nv, nt;
    long *pos, *nrm; /* 3 per vertex, S15.16 */
    long *idx;       /* 3 per triangle */
} mesh;

/* the numbers of the array whose declaration starts with `decl`, up to its closing brace */
static long *read_array(const char *text, const char *decl, long n)
{
    const char *s = strstr(text, decl);
    assert_non_null(s);
    s = strchr(s, '{');
    assert_non_null(s);
    s++;
    long *out = malloc((size_t)n * sizeof *out);
    assert_non_null(out);
    for (long i = 0; i < n; i++) {
        char *end;
        out[i] = strtol(s, &end, 10);
        assert_true(end != s);
        s = end;
        while (*s == ',' || *s == ' ' || *s == '\n') s++;
    }
    assert_int_equal(*s, '}');
    return out;
}

static char *slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    assert_non_null(f);
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *text = malloc((size_t)n + 1);
    assert_non_null(text);
    assert_int_equal(fread(text, 1, (size_t)n, f), (size_t)n);
    text[n] = '\0';
    fclose(f);
    return text;
}

static int run_obj2c(const char *flags, const char *in, const char *out, const char *log)
{
    char cmd[4096];
    snprintf(cmd, sizeof cmd, "'%s' %s '%s' '%s' 2>'%s'", g_obj2c, flags, in, out, log);
    return system(cmd);
}

static mesh compile(const char *flags, const char *name)
{
    char out[1024], log[1024];
    snprintf(out, sizeof out, "%s/%s.c", g_work, name);
    snprintf(log, sizeof log, "%s/%s.log", g_work, name);
    assert_int_equal(run_obj2c(flags, g_bunny, out, log), 0);
    char *text = slurp(out);
    mesh m;
    const char *s = strstr(text, "fw_mesh_vertex_count = ");
    assert_non_null(s);
    m.nv = strtol(s + strlen("fw_mesh_vertex_count = "), NULL, 10);
    s = strstr(text, "fw_mesh_triangle_count = ");
    assert_non_null(s);
    m.nt = strtol(s + strlen("fw_mesh_triangle_count = "), NULL, 10);
    m.pos = read_array(text, "fw_mesh_positions[", 3 * m.nv);
    m.nrm = read_array(text, "fw_mesh_normals[", 3 * m.nv);
    m.idx = read_array(text, "fw_mesh_indices[", 3 * m.nt);
    free(text);
    return m;
}

/* A triangle as its corners' six numbers each, rotated so that the smallest corner comes first:
 * equal for the same triangle with the same winding, whatever its first corner and numbering. */
typedef struct corners { long c[3][6]; } corners;
static int corner_cmp(const long *a, const long *b) { return memcmp(a, b, 6 * sizeof *a) == 0 ? 0 : 1; }
static int lex(const long *a, const long *b)
{
    for (int k = 0; k < 6; k++)
        if (a[k] != b[k]) return a[k] < b[k] ? -1 : 1;
    return 0;
}
static int tri_cmp(const void *pa, const void *pb)
{
    const corners *a = pa, *b = pb;
    for (int i = 0; i < 3; i++) {
        int c = lex(a->c[i], b->c[i]);
        if (c) return c;
    }
    return 0;
}

static corners *triangles_of(const mesh *m)
{
    corners *t = malloc((size_t)m->nt * sizeof *t);
    assert_non_null(t);
    for (long i = 0; i < m->nt; i++) {
        long c[3][6];
        for (int k = 0; k < 3; k++) {
            long v = m->idx[3 * i + k];
            assert_true(v >= 0 && v < m->nv);
            for (int j = 0; j < 3; j++) c[k][j] = m->pos[3 * v + j], c[k][3 + j] = m->nrm[3 * v + j];
        }
        int first = 0;
        for (int k = 1; k < 3; k++)
            if (lex(c[k], c[first]) < 0) first = k;
        for (int k = 0; k < 3; k++) memcpy(t[i].c[k], c[(first + k) % 3], sizeof c[0]);
    }
    qsort(t, (size_t)m->nt, sizeof *t, tri_cmp);
    return t;
}

/* vertex loads of a direct-mapped cache of `slots` entries (slot = index mod slots) */
static long cache_loads(const mesh *m, long slots)
{
    long *tag = malloc((size_t)slots * sizeof *tag), loads = 0;
    assert_non_null(tag);
    for (long s = 0; s < slots; s++) tag[s] = -1;
    for (long i = 0; i < 3 * m->nt; i++) {
        long v = m->idx[i];
        if (tag[v % slots] != v) tag[v % slots] = v, loads++;
    }
    free(tag);
    return loads;
}

static void free_mesh(mesh *m) { free(m->pos); free(m->nrm); free(m->idx); }

static void test_order_keeps_triangles(void **state)
{
    (void)state;
    mesh sorted = compile("", "ordered"), kept = compile("--keep-order", "kept");
    assert_int_equal(sorted.nv, kept.nv);
    assert_int_equal(sorted.nt, kept.nt);
    corners *a = triangles_of(&sorted), *b = triangles_of(&kept);
    for (long i = 0; i < sorted.nt; i++)
        for (int k = 0; k < 3; k++)
            if (corner_cmp(a[i].c[k], b[i].c[k]) != 0) fail_msg("triangle %ld of the sorted lists differs", i);
    /* the order did change (else the rest proves nothing) */
    long moved = 0;
    for (long i = 0; i < 3 * sorted.nt; i++) moved += sorted.idx[i] != kept.idx[i];
    assert_true(moved > sorted.nt);
    free(a); free(b);
    free_mesh(&sorted); free_mesh(&kept);
}

static void test_first_use_numbering(void **state)
{
    (void)state;
    mesh m = compile("", "ordered");
    long next = 0;
    for (long i = 0; i < 3 * m.nt; i++) {
        long v = m.idx[i];
        if (v > next) fail_msg("index %ld at corner %ld before %ld was used", v, i, next);
        if (v == next) next++;
    }
    assert_int_equal(next, m.nv); /* every vertex is used */
    free_mesh(&m);
}

static void test_cache_loads(void **state)
{
    (void)state;
    mesh sorted = compile("", "ordered"), kept = compile("--keep-order", "kept");
    assert_int_equal(cache_loads(&sorted, 256), sorted.nv);
    long file_order = cache_loads(&kept, 256);
    printf("obj2c: 256-entry cache loads %ld vertices in the file's order, %ld ordered (%ld vertices)\n",
           file_order, cache_loads(&sorted, 256), sorted.nv);
    assert_true(file_order > 2 * kept.nv);
    free_mesh(&sorted); free_mesh(&kept);
}

/* a broken file: non-zero exit, file:line on stderr, no output (nor its temporary) left */
static void expect_error(const char *name, const char *text, const char *where)
{
    char in[1024], out[1024], tmp[1100], log[1024];
    snprintf(in, sizeof in, "%s/%s.obj", g_work, name);
    snprintf(out, sizeof out, "%s/%s.c", g_work, name);
    snprintf(tmp, sizeof tmp, "%s.tmp", out);
    snprintf(log, sizeof log, "%s/%s.log", g_work, name);
    FILE *f = fopen(in, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
    remove(out);
    assert_int_not_equal(run_obj2c("", in, out, log), 0);
    struct stat st;
    assert_int_not_equal(stat(out, &st), 0);
    assert_int_not_equal(stat(tmp, &st), 0);
    char *msg = slurp(log), want[1200];
    snprintf(want, sizeof want, "%s%s", in, where);
    if (!strstr(msg, want)) fail_msg("%s: expected '%s' in: %s", name, want, msg);
    free(msg);
}

static void test_bad_input(void **state)
{
    (void)state;
    expect_error("no_normal", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", ":4:");
    expect_error("bad_index", "v 0 0 0\nvn 0 0 1\nf 1//1 2//1 9//1\n", ":3:");
    expect_error("zero_normal", "v 0 0 0\nvn 0 0 0\n", ":2:");
    expect_error("huge", "v 1e9 0 0\n", ":1:");
    expect_error("no_faces", "v 0 0 0\n", ": no faces");
}

int main(int argc, char **argv)
{
    if (argc != 4) {
        fprintf(stderr, "usage: test_obj2c OBJ2C BUNNY.OBJ WORKDIR\n");
        return 2;
    }
    g_obj2c = argv[1];
    g_bunny = argv[2];
    g_work = argv[3];
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_order_keeps_triangles),
        cmocka_unit_test(test_first_use_numbering),
        cmocka_unit_test(test_cache_loads),
        cmocka_unit_test(test_bad_input),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
