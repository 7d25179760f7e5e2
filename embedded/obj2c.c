/* obj2c: convert a Wavefront OBJ mesh with per-vertex normals into a C source file for the firmware
 * test programs (see fw_mesh.h): S15.16 positions and normals, one output vertex per distinct
 * (position, normal) pair, polygons split into triangle fans, 16-bit indices.
 *
 *   obj2c [--keep-order] input.obj output.c
 *
 * Unless --keep-order is given, the triangles are reordered for vertex locality (order_for_cache)
 * and the vertices numbered in order of first use, so that a draw's direct-mapped vertex cache
 * (lux keys it by index modulo its size) holds every vertex while its triangles are drawn.
 *
 * Reads `v`, `vn` and `f` (v, v/t, v//n, v/t/n; negative indices count back from the last); other
 * statements are ignored. Errors name file:line and leave no output file behind. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define OBJ2C_LINE_MAX 4096
#define OBJ2C_MAX_OUT 65535         /* 16-bit indices */
#define OBJ2C_MAX_COORD 32767.0     /* S15.16 range */

typedef struct { double *v; size_t n, cap; } dvec;
typedef struct { long *v; size_t n, cap; } lvec;

static const char *g_path;
static long g_line;

static void die(const char *what)
{
    if (g_line > 0)
        fprintf(stderr, "%s:%ld: %s\n", g_path, g_line, what);
    else
        fprintf(stderr, "obj2c: %s: %s\n", g_path, what);
    exit(1);
}

static void *grow(void *p, size_t *cap, size_t need, size_t elem)
{
    if (need <= *cap)
        return p;
    size_t cap2 = *cap ? *cap * 2 : 1024;
    while (cap2 < need)
        cap2 *= 2;
    p = realloc(p, cap2 * elem);
    if (!p)
        die("out of memory");
    *cap = cap2;
    return p;
}

static void dpush(dvec *a, double x)
{
    a->v = grow(a->v, &a->cap, a->n + 1, sizeof *a->v);
    a->v[a->n++] = x;
}

static void lpush(lvec *a, long x)
{
    a->v = grow(a->v, &a->cap, a->n + 1, sizeof *a->v);
    a->v[a->n++] = x;
}

static double parse_coord(char **s)
{
    char *end;
    errno = 0;
    double x = strtod(*s, &end);
    if (end == *s || errno != 0 || !(fabs(x) <= OBJ2C_MAX_COORD))
        die("expected a number in S15.16 range (|x| <= 32767)");
    *s = end;
    return x;
}

/* Resolve a 1-based (or negative, relative) OBJ index against `count` elements. */
static long resolve(long idx, size_t count, const char *kind)
{
    char msg[96];
    long r = idx > 0 ? idx - 1 : (long)count + idx;
    if (idx == 0 || r < 0 || (size_t)r >= count) {
        snprintf(msg, sizeof msg, "%s index %ld out of range (1..%lu defined)", kind, idx,
                 (unsigned long)count);
        die(msg);
    }
    return r;
}

/* Open-addressing map from (position, normal) to output vertex. */
typedef struct { long p, n; long out; } slot;
static slot *g_map;
static size_t g_map_cap;

static long find_or_add(long p, long n, lvec *out_p, lvec *out_n)
{
    size_t h = ((size_t)p * 2654435761u ^ (size_t)n * 40503u) & (g_map_cap - 1);
    while (g_map[h].out >= 0) {
        if (g_map[h].p == p && g_map[h].n == n)
            return g_map[h].out;
        h = (h + 1) & (g_map_cap - 1);
    }
    if (out_p->n >= OBJ2C_MAX_OUT)
        die("more than 65535 distinct vertices (16-bit indices)");
    g_map[h].p = p;
    g_map[h].n = n;
    g_map[h].out = (long)out_p->n;
    lpush(out_p, p);
    lpush(out_n, n);
    return g_map[h].out;
}

/* Vertex locality: the triangles sorted by their centroid along the longest axis of the mesh's
 * bounding box (stable), the vertices then numbered in order of first use. A sweep along one axis
 * keeps the vertices in use at any time to a cross-section of the mesh, and first-use numbering
 * makes them consecutive indices: for the bunny any triangle's indices then lie within 177 of
 * the oldest vertex still to be used (1,827 in the file's order), so a cache of 256 entries
 * transforms and lights each of its 1,839 vertices once (a simulation of the draw's cache: 4,983
 * loads in the file's order). Winding and the triangles themselves are unchanged. */
static const double *g_key;
static int by_key(const void *a, const void *b)
{
    long i = *(const long *)a, j = *(const long *)b;
    if (g_key[i] != g_key[j]) return g_key[i] < g_key[j] ? -1 : 1;
    return i < j ? -1 : i > j; /* stable */
}

static void order_for_cache(lvec *tris, lvec *outp, lvec *outn, const dvec *pos)
{
    size_t nt = tris->n / 3, nv = outp->n;
    double lo[3], hi[3];
    for (int k = 0; k < 3; k++) lo[k] = hi[k] = pos->v[outp->v[0] * 3 + k];
    for (size_t i = 0; i < nv; i++)
        for (int k = 0; k < 3; k++) {
            double x = pos->v[outp->v[i] * 3 + k];
            if (x < lo[k]) lo[k] = x;
            if (x > hi[k]) hi[k] = x;
        }
    int axis = 0;
    for (int k = 1; k < 3; k++)
        if (hi[k] - lo[k] > hi[axis] - lo[axis]) axis = k;
    double *key = malloc(nt * sizeof *key);
    long *order = malloc(nt * sizeof *order), *newid = malloc(nv * sizeof *newid),
         *sorted = malloc(tris->n * sizeof *sorted), *np = malloc(nv * sizeof *np), *nn = malloc(nv * sizeof *nn);
    if (!key || !order || !newid || !sorted || !np || !nn)
        die("out of memory");
    for (size_t t = 0; t < nt; t++) {
        key[t] = 0.0;
        for (size_t c = 0; c < 3; c++) key[t] += pos->v[outp->v[tris->v[t * 3 + c]] * 3 + axis];
        order[t] = (long)t;
    }
    g_key = key;
    qsort(order, nt, sizeof *order, by_key);
    for (size_t i = 0; i < nv; i++) newid[i] = -1;
    long next = 0;
    for (size_t t = 0; t < nt; t++)
        for (size_t c = 0; c < 3; c++) {
            long v = tris->v[(size_t)order[t] * 3 + c];
            if (newid[v] < 0) {
                np[next] = outp->v[v];
                nn[next] = outn->v[v];
                newid[v] = next++;
            }
            sorted[t * 3 + c] = newid[v];
        }
    /* every vertex is a corner of some triangle (find_or_add adds only corners) */
    memcpy(tris->v, sorted, tris->n * sizeof *sorted);
    memcpy(outp->v, np, nv * sizeof *np);
    memcpy(outn->v, nn, nv * sizeof *nn);
    free(key); free(order); free(newid); free(sorted); free(np); free(nn);
}

static long fx(double x)
{
    return (long)floor(x * 65536.0 + 0.5);
}

int main(int argc, char **argv)
{
    int keep_order = argc == 4 && strcmp(argv[1], "--keep-order") == 0;
    if (keep_order) {
        argv++;
        argc--;
    }
    if (argc != 3) {
        fprintf(stderr, "usage: obj2c [--keep-order] input.obj output.c\n");
        return 2;
    }
    g_path = argv[1];
    FILE *in = fopen(argv[1], "r");
    if (!in) {
        perror(argv[1]);
        return 1;
    }
    dvec pos = {0}, nrm = {0};
    lvec outp = {0}, outn = {0}, tris = {0};
    g_map_cap = 1u << 18;            /* > 2 * 65535 slots: the map never fills */
    g_map = malloc(g_map_cap * sizeof *g_map);
    if (!g_map)
        die("out of memory");
    for (size_t i = 0; i < g_map_cap; i++)
        g_map[i].out = -1;

    char line[OBJ2C_LINE_MAX];
    while (fgets(line, sizeof line, in)) {
        g_line++;
        if (!strchr(line, '\n') && !feof(in))
            die("line longer than 4095 characters");
        char *s = line;
        while (*s == ' ' || *s == '\t')
            s++;
        if (s[0] == 'v' && (s[1] == ' ' || s[1] == '\t')) {
            s += 2;
            for (int k = 0; k < 3; k++)
                dpush(&pos, parse_coord(&s));
        } else if (s[0] == 'v' && s[1] == 'n' && (s[2] == ' ' || s[2] == '\t')) {
            s += 3;
            double n[3], len;
            for (int k = 0; k < 3; k++)
                n[k] = parse_coord(&s);
            len = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
            if (!(len > 0.0))
                die("zero-length normal");
            for (int k = 0; k < 3; k++)
                dpush(&nrm, n[k] / len);
        } else if (s[0] == 'f' && (s[1] == ' ' || s[1] == '\t')) {
            long corner[3], first = -1, prev = -1;
            int count = 0;
            s += 2;
            for (;;) {
                while (*s == ' ' || *s == '\t' || *s == '\r' || *s == '\n')
                    s++;
                if (*s == '\0')
                    break;
                char *end;
                long vi = strtol(s, &end, 10), ni = 0;
                if (end == s)
                    die("bad face corner (expected v//n or v/t/n)");
                s = end;
                if (*s == '/') {
                    s++;
                    if (*s != '/') {
                        (void)strtol(s, &end, 10);
                        if (end == s)
                            die("bad texture index in face corner");
                        s = end;
                    }
                    if (*s == '/') {
                        s++;
                        ni = strtol(s, &end, 10);
                        if (end == s)
                            die("bad normal index in face corner");
                        s = end;
                    }
                }
                if (*s != '\0' && *s != ' ' && *s != '\t' && *s != '\r' && *s != '\n')
                    die("bad face corner (expected v//n or v/t/n)");
                if (ni == 0)
                    die("face corner without a normal (obj2c needs per-vertex normals)");
                long v = find_or_add(resolve(vi, pos.n / 3, "vertex"),
                                     resolve(ni, nrm.n / 3, "normal"), &outp, &outn);
                count++;
                if (count == 1)
                    first = v;
                else if (count >= 3) {
                    corner[0] = first;
                    corner[1] = prev;
                    corner[2] = v;
                    for (int k = 0; k < 3; k++)
                        lpush(&tris, corner[k]);
                }
                prev = v;
            }
            if (count < 3)
                die("face with fewer than 3 corners");
        }
    }
    if (ferror(in))
        die("read error");
    fclose(in);
    g_line = 0;
    if (tris.n == 0)
        die("no faces");
    if (!keep_order)
        order_for_cache(&tris, &outp, &outn, &pos);

    /* Write to a temporary name, then rename: never a half-written output. */
    char tmp[4096];
    if (snprintf(tmp, sizeof tmp, "%s.tmp", argv[2]) >= (int)sizeof tmp)
        die("output path too long");
    FILE *out = fopen(tmp, "w");
    if (!out) {
        perror(tmp);
        return 1;
    }
    fprintf(out, "/* Generated by embedded/obj2c from %s: do not edit. */\n#include \"fw_mesh.h\"\n\n",
            argv[1]);
    fprintf(out, "const int fw_mesh_vertex_count = %lu;\nconst int fw_mesh_triangle_count = %lu;\n\n",
            (unsigned long)outp.n, (unsigned long)(tris.n / 3));
    for (int which = 0; which < 2; which++) {
        fprintf(out, "const lux_fixed fw_mesh_%s[%lu] = {\n", which ? "normals" : "positions",
                (unsigned long)(outp.n * 3));
        for (size_t i = 0; i < outp.n; i++) {
            const double *src = which ? &nrm.v[outn.v[i] * 3] : &pos.v[outp.v[i] * 3];
            fprintf(out, "    %ld, %ld, %ld,\n", fx(src[0]), fx(src[1]), fx(src[2]));
        }
        fprintf(out, "};\n\n");
    }
    fprintf(out, "const uint16_t fw_mesh_indices[%lu] = {\n", (unsigned long)tris.n);
    for (size_t i = 0; i < tris.n; i += 3)
        fprintf(out, "    %ld, %ld, %ld,\n", tris.v[i], tris.v[i + 1], tris.v[i + 2]);
    fprintf(out, "};\n");
    if (ferror(out) || fclose(out) != 0) {
        remove(tmp);
        die("write error");
    }
    if (rename(tmp, argv[2]) != 0) {
        remove(tmp);
        perror(argv[2]);
        return 1;
    }
    return 0;
}
