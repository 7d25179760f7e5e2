/* lux-mesa-render: the conformance reference. Plays a lux scene script (docs/scene-format.md,
 * issue 3) through real OpenGL 1.x calls into an OSMesa RGBA buffer with a depth buffer and writes
 * a PNG, so lux's images can be measured against Mesa's own fixed-function pipeline.
 *
 *   lux-mesa-render SCENE -o OUT.png [--size WxH] [--frame F] [--bench N]
 *
 * The script parser here is deliberately independent of lux's (extra/scene/): two separate
 * implementations of the same format, so a misreading in one shows up as a difference.
 * Mesa's driver is chosen by the environment: GALLIUM_DRIVER=softpipe or llvmpipe (the default),
 * LP_NUM_THREADS for llvmpipe's threads.
 *
 * Procedural shapes come from the shared tessellation library (extra/shapes) and OBJ models from
 * the shared loader (extra/obj): the geometry is not what is under test, the lighting is.
 */
#define _POSIX_C_SOURCE 200809L

#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glu.h>

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "lux/png.h"
#include "obj/lux_obj.h"
#include "shapes/lux_shapes.h"

#define MAX_ARGS 10
#define MAX_TOKENS 16

/* ---------------------------------------------------------------------------------------------
 * Commands
 * ------------------------------------------------------------------------------------------- */
enum op {
    OP_SIZE, OP_CLEAR_COLOR, OP_CLEAR, OP_MATRIX_MODE, OP_IDENTITY, OP_PUSH, OP_POP, OP_PERSPECTIVE,
    OP_ORTHO, OP_FRUSTUM, OP_LOOKAT, OP_TRANSLATE, OP_ROTATE, OP_SCALE, OP_ENABLE, OP_DISABLE,
    OP_SHADE_MODEL, OP_FRONT_FACE, OP_CULL_FACE, OP_HINT, OP_LIGHT, OP_LIGHT_MODEL, OP_MATERIAL,
    OP_COLOR_MATERIAL, OP_BEGIN, OP_COLOR, OP_NORMAL, OP_VERTEX, OP_END, OP_OBJ, OP_SPHERE, OP_CUBE,
    OP_CONE, OP_TORUS, OP_CYLINDER, OP_TEAPOT
};

/* A number, or the word `frame` (the frame index, known only when the frame is played). */
typedef struct num {
    float value;
    int is_frame;
} num;

typedef struct cmd {
    int line;
    enum op op;
    GLenum e1, e2;        /* enums: cap, mode, light, pname, face ... */
    int nargs;
    num a[MAX_ARGS];
    char *path;           /* obj: resolved path */
    int mtl;              /* obj: materials from the MTL */
    float crease;         /* obj: smooth normals with this crease angle, or -1 */
} cmd;

typedef struct scene {
    const char *file;
    char *dir;            /* the script's folder, for relative paths */
    cmd *cmds;
    int count, cap;
    int width, height;    /* from `size` (last one wins), default 320 x 240 */
} scene;

static const char *g_prog = "lux-mesa-render";

static void die(const char *fmt, ...)
{
    va_list ap;
    fprintf(stderr, "%s: ", g_prog);
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
    exit(1);
}

static void fail_at(const scene *s, int line, const char *fmt, ...)
{
    va_list ap;
    fprintf(stderr, "%s:%d: ", s->file, line);
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
    exit(1);
}

static float numv(const num *n, int frame)
{
    return n->is_frame ? (float)frame : n->value;
}

/* ---------------------------------------------------------------------------------------------
 * Parsing: tokens, numbers, enum words
 * ------------------------------------------------------------------------------------------- */
static int parse_num(const char *tok, num *out)
{
    char *end;
    double v;
    if (strcmp(tok, "frame") == 0) {
        out->is_frame = 1;
        out->value = 0;
        return 1;
    }
    errno = 0;
    v = strtod(tok, &end);
    if (end == tok || *end != '\0' || errno == ERANGE || !isfinite(v) || fabs(v) > 3.0e38)
        return 0;
    /* hexadecimal floats, "inf" and "nan" are not decimal numbers */
    if (strpbrk(tok, "xXnN") != NULL)
        return 0;
    out->is_frame = 0;
    out->value = (float)v;
    return 1;
}

typedef struct word {
    const char *name;
    GLenum value;
} word;

static int lookup(const word *w, const char *tok, GLenum *out)
{
    for (; w->name; w++)
        if (strcmp(w->name, tok) == 0) {
            *out = w->value;
            return 1;
        }
    return 0;
}

static const word w_caps[] = {
    {"lighting", GL_LIGHTING}, {"depth_test", GL_DEPTH_TEST}, {"cull_face", GL_CULL_FACE},
    {"normalize", GL_NORMALIZE}, {"rescale_normal", GL_RESCALE_NORMAL},
    {"color_material", GL_COLOR_MATERIAL}, {"light0", GL_LIGHT0}, {"light1", GL_LIGHT1},
    {"light2", GL_LIGHT2}, {"light3", GL_LIGHT3}, {"light4", GL_LIGHT4}, {"light5", GL_LIGHT5},
    {"light6", GL_LIGHT6}, {"light7", GL_LIGHT7}, {NULL, 0}};
static const word w_matrix[] = {{"projection", GL_PROJECTION}, {"modelview", GL_MODELVIEW}, {NULL, 0}};
static const word w_shade[] = {{"smooth", GL_SMOOTH}, {"flat", GL_FLAT}, {NULL, 0}};
static const word w_hint_targets[] = {{"perspective_correction", GL_PERSPECTIVE_CORRECTION_HINT},
                                      {"point_smooth", GL_POINT_SMOOTH_HINT},
                                      {"line_smooth", GL_LINE_SMOOTH_HINT},
                                      {"polygon_smooth", GL_POLYGON_SMOOTH_HINT},
                                      {"fog", GL_FOG_HINT},
                                      {"generate_mipmap", GL_GENERATE_MIPMAP_HINT},
                                      {NULL, 0}};
static const word w_hint_modes[] = {{"dont_care", GL_DONT_CARE}, {"fastest", GL_FASTEST}, {"nicest", GL_NICEST}, {NULL, 0}};
static const word w_winding[] = {{"ccw", GL_CCW}, {"cw", GL_CW}, {NULL, 0}};
static const word w_faces[] = {
    {"front", GL_FRONT}, {"back", GL_BACK}, {"front_and_back", GL_FRONT_AND_BACK}, {NULL, 0}};
static const word w_light_colors[] = {
    {"ambient", GL_AMBIENT}, {"diffuse", GL_DIFFUSE}, {"specular", GL_SPECULAR}, {NULL, 0}};
static const word w_light_scalars[] = {
    {"spot_exponent", GL_SPOT_EXPONENT}, {"spot_cutoff", GL_SPOT_CUTOFF},
    {"constant_attenuation", GL_CONSTANT_ATTENUATION}, {"linear_attenuation", GL_LINEAR_ATTENUATION},
    {"quadratic_attenuation", GL_QUADRATIC_ATTENUATION}, {NULL, 0}};
static const word w_material_colors[] = {
    {"ambient", GL_AMBIENT}, {"diffuse", GL_DIFFUSE}, {"specular", GL_SPECULAR},
    {"emission", GL_EMISSION}, {"ambient_and_diffuse", GL_AMBIENT_AND_DIFFUSE}, {NULL, 0}};
static const word w_prims[] = {
    {"triangles", GL_TRIANGLES}, {"triangle_strip", GL_TRIANGLE_STRIP},
    {"triangle_fan", GL_TRIANGLE_FAN}, {"quads", GL_QUADS}, {"quad_strip", GL_QUAD_STRIP},
    {"polygon", GL_POLYGON}, {NULL, 0}};

static char *join_path(const char *dir, const char *rel)
{
    size_t n;
    char *p;
    if (rel[0] == '/' || dir[0] == '\0')
        dir = "";
    n = strlen(dir) + strlen(rel) + 2;
    p = malloc(n);
    if (!p)
        die("out of memory");
    if (dir[0])
        snprintf(p, n, "%s/%s", dir, rel);
    else
        snprintf(p, n, "%s", rel);
    return p;
}

/* Parse the numbers tok[first..first+count-1] into c->a. */
static void nums(const scene *s, cmd *c, char **tok, int first, int count)
{
    int i;
    for (i = 0; i < count; i++)
        if (!parse_num(tok[first + i], &c->a[c->nargs + i]))
            fail_at(s, c->line, "bad number '%s'", tok[first + i]);
    c->nargs += count;
}

/* An R G B [A] colour from tok[first..]: three or four numbers, alpha 1 when left out. */
static void color_args(const scene *s, int line, cmd *c, char **tok, int ntok, int first, const char *what)
{
    if (ntok - first != 3 && ntok - first != 4)
        fail_at(s, line, "%s takes R G B [A]", what);
    nums(s, c, tok, first, ntok - first);
    if (c->nargs == 3)
        c->a[c->nargs++].value = 1.0f;
}

static void want(const scene *s, int line, const char *name, int ntok, int lo, int hi)
{
    int n = ntok - 1;
    if (n < lo || n > hi) {
        if (lo == hi)
            fail_at(s, line, "%s takes %d argument%s, not %d", name, lo, lo == 1 ? "" : "s", n);
        fail_at(s, line, "%s takes %d to %d arguments, not %d", name, lo, hi, n);
    }
}

static void enum_arg(const scene *s, int line, const word *w, const char *tok, GLenum *out,
                     const char *what)
{
    if (!lookup(w, tok, out))
        fail_at(s, line, "unknown %s '%s'", what, tok);
}

static void parse_line(scene *s, int line, char **tok, int ntok)
{
    cmd c;
    const char *k = tok[0];
    memset(&c, 0, sizeof c);
    c.line = line;

#define SIMPLE(NAME, OP, LO, HI)                                                                   \
    if (strcmp(k, NAME) == 0) {                                                                    \
        want(s, line, NAME, ntok, LO, HI);                                                         \
        c.op = OP;                                                                                 \
        nums(s, &c, tok, 1, ntok - 1);                                                             \
        goto done;                                                                                 \
    }
    SIMPLE("size", OP_SIZE, 2, 2)
    SIMPLE("clear_color", OP_CLEAR_COLOR, 3, 4)
    SIMPLE("clear", OP_CLEAR, 0, 0)
    SIMPLE("identity", OP_IDENTITY, 0, 0)
    SIMPLE("push", OP_PUSH, 0, 0)
    SIMPLE("pop", OP_POP, 0, 0)
    SIMPLE("perspective", OP_PERSPECTIVE, 4, 4)
    SIMPLE("ortho", OP_ORTHO, 6, 6)
    SIMPLE("frustum", OP_FRUSTUM, 6, 6)
    SIMPLE("lookat", OP_LOOKAT, 9, 9)
    SIMPLE("translate", OP_TRANSLATE, 3, 3)
    SIMPLE("rotate", OP_ROTATE, 4, 4)
    SIMPLE("scale", OP_SCALE, 3, 3)
    SIMPLE("color", OP_COLOR, 3, 4)
    SIMPLE("normal", OP_NORMAL, 3, 3)
    SIMPLE("vertex", OP_VERTEX, 3, 4)
    SIMPLE("end", OP_END, 0, 0)
    SIMPLE("sphere", OP_SPHERE, 3, 3)
    SIMPLE("cube", OP_CUBE, 1, 1)
    SIMPLE("cone", OP_CONE, 4, 4)
    SIMPLE("torus", OP_TORUS, 4, 4)
    SIMPLE("cylinder", OP_CYLINDER, 4, 4)
    SIMPLE("teapot", OP_TEAPOT, 1, 2)
#undef SIMPLE

    if (strcmp(k, "matrix_mode") == 0) {
        want(s, line, k, ntok, 1, 1);
        c.op = OP_MATRIX_MODE;
        enum_arg(s, line, w_matrix, tok[1], &c.e1, "matrix mode");
    } else if (strcmp(k, "enable") == 0 || strcmp(k, "disable") == 0) {
        want(s, line, k, ntok, 1, 1);
        c.op = k[0] == 'e' ? OP_ENABLE : OP_DISABLE;
        enum_arg(s, line, w_caps, tok[1], &c.e1, "capability");
    } else if (strcmp(k, "shade_model") == 0) {
        want(s, line, k, ntok, 1, 1);
        c.op = OP_SHADE_MODEL;
        enum_arg(s, line, w_shade, tok[1], &c.e1, "shade model");
    } else if (strcmp(k, "front_face") == 0) {
        want(s, line, k, ntok, 1, 1);
        c.op = OP_FRONT_FACE;
        enum_arg(s, line, w_winding, tok[1], &c.e1, "winding");
    } else if (strcmp(k, "cull_face") == 0) {
        want(s, line, k, ntok, 1, 1);
        c.op = OP_CULL_FACE;
        enum_arg(s, line, w_faces, tok[1], &c.e1, "face");
    } else if (strcmp(k, "hint") == 0) {
        want(s, line, k, ntok, 2, 2);
        c.op = OP_HINT;
        enum_arg(s, line, w_hint_targets, tok[1], &c.e1, "hint");
        enum_arg(s, line, w_hint_modes, tok[2], &c.e2, "hint mode");
    } else if (strcmp(k, "light") == 0) {
        num idx;
        if (ntok < 3)
            fail_at(s, line, "light takes a light index, a parameter and its values");
        if (!parse_num(tok[1], &idx) || idx.is_frame || idx.value != floorf(idx.value))
            fail_at(s, line, "bad light index '%s'", tok[1]);
        if (idx.value < 0 || idx.value > 7)
            fail_at(s, line, "light index %s out of range 0..7", tok[1]);
        c.op = OP_LIGHT;
        c.e1 = GL_LIGHT0 + (GLenum)idx.value;
        if (lookup(w_light_colors, tok[2], &c.e2)) {
            color_args(s, line, &c, tok, ntok, 3, "light colour");
        } else if (strcmp(tok[2], "position") == 0) {
            c.e2 = GL_POSITION;
            if (ntok != 7)
                fail_at(s, line, "light position takes X Y Z W");
            nums(s, &c, tok, 3, 4);
        } else if (strcmp(tok[2], "spot_direction") == 0) {
            c.e2 = GL_SPOT_DIRECTION;
            if (ntok != 6)
                fail_at(s, line, "light spot_direction takes X Y Z");
            nums(s, &c, tok, 3, 3);
        } else if (lookup(w_light_scalars, tok[2], &c.e2)) {
            if (ntok != 4)
                fail_at(s, line, "light %s takes one value", tok[2]);
            nums(s, &c, tok, 3, 1);
        } else {
            fail_at(s, line, "unknown light parameter '%s'", tok[2]);
        }
    } else if (strcmp(k, "light_model") == 0) {
        if (ntok < 2)
            fail_at(s, line, "light_model takes a parameter and its values");
        c.op = OP_LIGHT_MODEL;
        if (strcmp(tok[1], "ambient") == 0) {
            c.e1 = GL_LIGHT_MODEL_AMBIENT;
            color_args(s, line, &c, tok, ntok, 2, "light_model ambient");
        } else if (strcmp(tok[1], "local_viewer") == 0 || strcmp(tok[1], "two_side") == 0) {
            c.e1 = tok[1][0] == 'l' ? GL_LIGHT_MODEL_LOCAL_VIEWER : GL_LIGHT_MODEL_TWO_SIDE;
            if (ntok != 3)
                fail_at(s, line, "light_model %s takes 0 or 1", tok[1]);
            if (strcmp(tok[2], "0") != 0 && strcmp(tok[2], "1") != 0)
                fail_at(s, line, "light_model %s takes 0 or 1, not '%s'", tok[1], tok[2]);
            c.nargs = 1;
            c.a[0].value = tok[2][0] == '1' ? 1.0f : 0.0f;
        } else {
            fail_at(s, line, "unknown light_model parameter '%s'", tok[1]);
        }
    } else if (strcmp(k, "material") == 0) {
        if (ntok < 3)
            fail_at(s, line, "material takes a face, a parameter and its values");
        c.op = OP_MATERIAL;
        enum_arg(s, line, w_faces, tok[1], &c.e1, "face");
        if (lookup(w_material_colors, tok[2], &c.e2)) {
            color_args(s, line, &c, tok, ntok, 3, "material colour");
        } else if (strcmp(tok[2], "shininess") == 0) {
            c.e2 = GL_SHININESS;
            if (ntok != 4)
                fail_at(s, line, "material shininess takes one value");
            nums(s, &c, tok, 3, 1);
        } else {
            fail_at(s, line, "unknown material parameter '%s'", tok[2]);
        }
    } else if (strcmp(k, "color_material") == 0) {
        want(s, line, k, ntok, 2, 2);
        c.op = OP_COLOR_MATERIAL;
        enum_arg(s, line, w_faces, tok[1], &c.e1, "face");
        enum_arg(s, line, w_material_colors, tok[2], &c.e2, "colour material mode");
    } else if (strcmp(k, "begin") == 0) {
        want(s, line, k, ntok, 1, 1);
        c.op = OP_BEGIN;
        enum_arg(s, line, w_prims, tok[1], &c.e1, "primitive");
    } else if (strcmp(k, "obj") == 0) {
        int t = 2;
        want(s, line, k, ntok, 1, 4);
        c.op = OP_OBJ;
        c.crease = -1.0f;
        if (t < ntok && strcmp(tok[t], "mtl") == 0) {
            c.mtl = 1;
            t++;
        }
        if (t < ntok && strcmp(tok[t], "smooth") == 0) {
            num cr;
            c.crease = 180.0f;
            t++;
            if (t < ntok) {
                if (!parse_num(tok[t], &cr) || cr.is_frame || cr.value < 0 || cr.value > 180)
                    fail_at(s, line, "obj smooth takes a crease angle in 0..180, not '%s'", tok[t]);
                c.crease = cr.value;
                t++;
            }
        }
        if (t != ntok)
            fail_at(s, line, "obj takes PATH [mtl] [smooth [CREASE]], not '%s'", tok[t]);
        c.path = join_path(s->dir, tok[1]);
    } else {
        fail_at(s, line, "unknown command '%s'", k);
    }

done:
    if (s->count == s->cap) {
        s->cap = s->cap ? s->cap * 2 : 256;
        s->cmds = realloc(s->cmds, (size_t)s->cap * sizeof *s->cmds);
        if (!s->cmds)
            die("out of memory");
    }
    s->cmds[s->count++] = c;
}

static void load_scene(scene *s, const char *file)
{
    FILE *f = fopen(file, "r");
    char buf[4096];
    int line = 0;
    const char *slash;

    memset(s, 0, sizeof *s);
    s->file = file;
    s->width = 320;
    s->height = 240;
    slash = strrchr(file, '/');
    if (slash) {
        size_t n = (size_t)(slash - file);
        s->dir = malloc(n + 1);
        if (!s->dir)
            die("out of memory");
        memcpy(s->dir, file, n);
        s->dir[n] = '\0';
        if (n == 0) { /* a script in / */
            free(s->dir);
            s->dir = strdup("/");
            if (!s->dir)
                die("out of memory");
        }
    } else {
        s->dir = calloc(1, 1);
    }
    if (!f)
        die("%s: %s", file, strerror(errno));
    while (fgets(buf, sizeof buf, f)) {
        char *tok[MAX_TOKENS + 1];
        int ntok = 0;
        char *p = buf;
        line++;
        if (!strchr(buf, '\n') && !feof(f))
            fail_at(s, line, "line too long");
        /* words: blank-separated, or in double quotes (which may hold blanks and #); # starts a
         * comment */
        for (;;) {
            while (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n')
                p++;
            if (*p == '\0' || *p == '#')
                break;
            if (ntok == MAX_TOKENS)
                fail_at(s, line, "too many words");
            if (*p == '"') {
                char *q = strchr(p + 1, '"');
                if (!q)
                    fail_at(s, line, "unterminated quote");
                tok[ntok++] = p + 1;
                *q = '\0';
                p = q + 1;
                continue;
            }
            tok[ntok++] = p;
            while (*p && *p != ' ' && *p != '\t' && *p != '\r' && *p != '\n')
                p++;
            if (*p)
                *p++ = '\0';
        }
        if (ntok == 0)
            continue;
        parse_line(s, line, tok, ntok);
    }
    if (ferror(f))
        die("%s: read error", file);
    fclose(f);
}

/* ---------------------------------------------------------------------------------------------
 * Checking: the whole script before anything is drawn (ranges as GL refuses them, the matrix
 * stacks, begin/end), for one frame value.
 * ------------------------------------------------------------------------------------------- */
static lux_obj_mesh *get_obj(const scene *s, const cmd *c);

static void check_scene(scene *s, int frame)
{
    int depth[2] = {1, 1}; /* modelview, projection */
    int limit[2] = {32, 2};
    int mode = 0, inside = 0, i;
    for (i = 0; i < s->count; i++) {
        const cmd *c = &s->cmds[i];
        float v0 = c->nargs > 0 ? numv(&c->a[0], frame) : 0;
        if (inside && c->op != OP_COLOR && c->op != OP_NORMAL && c->op != OP_VERTEX && c->op != OP_END)
            fail_at(s, c->line, "only color, normal and vertex may appear between begin and end");
        switch (c->op) {
        case OP_SIZE: {
            float v1 = numv(&c->a[1], frame);
            if (v0 != floorf(v0) || v1 != floorf(v1) || v0 < 1 || v0 > 8192 || v1 < 1 || v1 > 8192)
                fail_at(s, c->line, "size must be whole numbers in 1..8192");
            s->width = (int)v0;
            s->height = (int)v1;
            break;
        }
        case OP_MATRIX_MODE:
            mode = c->e1 == GL_PROJECTION;
            break;
        case OP_PUSH:
            if (depth[mode] == limit[mode])
                fail_at(s, c->line, "push: stack overflow (%s stack holds %d matrices)",
                        mode ? "projection" : "modelview", limit[mode]);
            depth[mode]++;
            break;
        case OP_POP:
            if (depth[mode] == 1)
                fail_at(s, c->line, "pop: stack underflow");
            depth[mode]--;
            break;
        case OP_BEGIN:
            inside = 1;
            break;
        case OP_END:
            if (!inside)
                fail_at(s, c->line, "end without begin");
            inside = 0;
            break;
        case OP_LIGHT:
            if (c->e2 == GL_SPOT_EXPONENT && !(v0 >= 0 && v0 <= 128))
                fail_at(s, c->line, "spot_exponent must be in 0..128");
            if (c->e2 == GL_SPOT_CUTOFF && !((v0 >= 0 && v0 <= 90) || v0 == 180))
                fail_at(s, c->line, "spot_cutoff must be in 0..90 or 180");
            if ((c->e2 == GL_CONSTANT_ATTENUATION || c->e2 == GL_LINEAR_ATTENUATION ||
                 c->e2 == GL_QUADRATIC_ATTENUATION) && v0 < 0)
                fail_at(s, c->line, "attenuation must not be negative");
            break;
        case OP_OBJ:
            get_obj(s, c); /* load (and so check) every model before drawing */
            break;
        case OP_MATERIAL:
            if (c->e2 == GL_SHININESS && !(v0 >= 0 && v0 <= 128))
                fail_at(s, c->line, "shininess must be in 0..128");
            break;
        case OP_SPHERE:
        case OP_CONE:
        case OP_TORUS:
        case OP_CYLINDER: {
            int a = c->op == OP_SPHERE ? 1 : 2;
            float n0 = numv(&c->a[a], frame), n1 = numv(&c->a[a + 1], frame);
            if (n0 != floorf(n0) || n1 != floorf(n1) || n0 < 1 || n1 < 1 || n0 > 4096 || n1 > 4096)
                fail_at(s, c->line, "subdivisions must be whole numbers in 1..4096");
            break;
        }
        default:
            break;
        }
    }
    if (inside)
        fail_at(s, s->cmds[s->count - 1].line, "begin without end");
}

/* ---------------------------------------------------------------------------------------------
 * Playing: each command as its GL call
 * ------------------------------------------------------------------------------------------- */
static void sink_begin(void *user, unsigned mode)
{
    (void)user;
    glBegin((GLenum)mode);
}
static void sink_normal(void *user, float x, float y, float z)
{
    (void)user;
    glNormal3f(x, y, z);
}
static void sink_vertex(void *user, float x, float y, float z)
{
    (void)user;
    glVertex3f(x, y, z);
}
static void sink_end(void *user)
{
    (void)user;
    glEnd();
}

/* OBJ meshes, loaded once per path (a --bench run plays the script many times). */
typedef struct loaded_obj {
    const char *path;
    float crease;
    lux_obj_mesh *mesh;
} loaded_obj;

static loaded_obj *g_objs;
static int g_nobjs;

static lux_obj_mesh *get_obj(const scene *s, const cmd *c)
{
    int i;
    char err[512];
    lux_obj_mesh *m = NULL;
    for (i = 0; i < g_nobjs; i++)
        if (strcmp(g_objs[i].path, c->path) == 0 && g_objs[i].crease == c->crease)
            return g_objs[i].mesh;
    if (lux_obj_load(c->path, &m, err, sizeof err) != 0 || !m)
        fail_at(s, c->line, "obj: %s", err);
    if (c->crease >= 0 && lux_obj_smooth_normals(m, c->crease, err, sizeof err) != 0)
        fail_at(s, c->line, "obj: %s", err);
    g_objs = realloc(g_objs, (size_t)(g_nobjs + 1) * sizeof *g_objs);
    if (!g_objs)
        die("out of memory");
    g_objs[g_nobjs].path = c->path;
    g_objs[g_nobjs].crease = c->crease;
    g_objs[g_nobjs].mesh = m;
    g_nobjs++;
    return m;
}

static void set_obj_material(const lux_obj_material *m)
{
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, m->ambient);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, m->diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, m->specular);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, m->emission);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, m->shininess);
}

/* The mesh as GL arrays: one glDrawRangeElements per run of triangles with the same material and
 * the same kind of normals (from the file, or the current normal), the mesh's runs, with their index
 * ranges as lux-render draws them. With `mtl`, each run's MTL material for front and back; the
 * material, colour and normal from before are restored afterwards. */
static void draw_obj(const scene *s, const cmd *c)
{
    const lux_obj_mesh *m = get_obj(s, c);
    glPushAttrib(GL_CURRENT_BIT | GL_LIGHTING_BIT);
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, m->positions);
    if (m->normals)
        glNormalPointer(GL_FLOAT, 0, m->normals);
    for (int r = 0; r < m->run_count; r++) {
        const lux_obj_run *run = &m->runs[r];
        int mat = run->material;
        if (c->mtl && mat >= 0 && mat < m->material_count)
            set_obj_material(&m->materials[mat]);
        if (m->normals && run->normals)
            glEnableClientState(GL_NORMAL_ARRAY);
        else
            glDisableClientState(GL_NORMAL_ARRAY);
        glDrawRangeElements(GL_TRIANGLES, run->min_index, run->max_index, 3 * run->count, GL_UNSIGNED_INT,
                            m->indices + 3 * (size_t)run->first);
    }
    glPopClientAttrib();
    glPopAttrib();
}

static void play(const scene *s, int frame)
{
    lux_shape_sink sink;
    int i;
    sink.user = NULL;
    sink.begin = sink_begin;
    sink.normal = sink_normal;
    sink.vertex = sink_vertex;
    sink.end = sink_end;

    for (i = 0; i < s->count; i++) {
        const cmd *c = &s->cmds[i];
        float v[MAX_ARGS];
        int j, r = 0;
        for (j = 0; j < c->nargs; j++)
            v[j] = numv(&c->a[j], frame);
        switch (c->op) {
        case OP_SIZE: /* the framebuffer and viewport were sized before playing */
            break;
        case OP_CLEAR_COLOR:
            glClearColor(v[0], v[1], v[2], c->nargs == 4 ? v[3] : 1.0f);
            break;
        case OP_CLEAR:
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            break;
        case OP_MATRIX_MODE:
            glMatrixMode(c->e1);
            break;
        case OP_IDENTITY:
            glLoadIdentity();
            break;
        case OP_PUSH:
            glPushMatrix();
            break;
        case OP_POP:
            glPopMatrix();
            break;
        case OP_PERSPECTIVE:
            gluPerspective(v[0], v[1], v[2], v[3]);
            break;
        case OP_ORTHO:
            glOrtho(v[0], v[1], v[2], v[3], v[4], v[5]);
            break;
        case OP_FRUSTUM:
            glFrustum(v[0], v[1], v[2], v[3], v[4], v[5]);
            break;
        case OP_LOOKAT:
            gluLookAt(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]);
            break;
        case OP_TRANSLATE:
            glTranslatef(v[0], v[1], v[2]);
            break;
        case OP_ROTATE:
            glRotatef(v[0], v[1], v[2], v[3]);
            break;
        case OP_SCALE:
            glScalef(v[0], v[1], v[2]);
            break;
        case OP_ENABLE:
            glEnable(c->e1);
            break;
        case OP_DISABLE:
            glDisable(c->e1);
            break;
        case OP_SHADE_MODEL:
            glShadeModel(c->e1);
            break;
        case OP_FRONT_FACE:
            glFrontFace(c->e1);
            break;
        case OP_CULL_FACE:
            glCullFace(c->e1);
            break;
        case OP_HINT:
            glHint(c->e1, c->e2);
            break;
        case OP_LIGHT:
            if (c->nargs == 1)
                glLightf(c->e1, c->e2, v[0]);
            else
                glLightfv(c->e1, c->e2, v);
            break;
        case OP_LIGHT_MODEL:
            if (c->e1 == GL_LIGHT_MODEL_AMBIENT)
                glLightModelfv(c->e1, v);
            else
                glLightModeli(c->e1, v[0] != 0.0f ? GL_TRUE : GL_FALSE);
            break;
        case OP_MATERIAL:
            if (c->e2 == GL_SHININESS)
                glMaterialf(c->e1, c->e2, v[0]);
            else
                glMaterialfv(c->e1, c->e2, v);
            break;
        case OP_COLOR_MATERIAL:
            glColorMaterial(c->e1, c->e2);
            break;
        case OP_BEGIN:
            glBegin(c->e1);
            break;
        case OP_COLOR:
            glColor4f(v[0], v[1], v[2], c->nargs == 4 ? v[3] : 1.0f);
            break;
        case OP_NORMAL:
            glNormal3f(v[0], v[1], v[2]);
            break;
        case OP_VERTEX:
            if (c->nargs == 4)
                glVertex4f(v[0], v[1], v[2], v[3]);
            else
                glVertex3f(v[0], v[1], v[2]);
            break;
        case OP_END:
            glEnd();
            break;
        case OP_OBJ:
            draw_obj(s, c);
            break;
        case OP_SPHERE:
            r = lux_shape_sphere(&sink, v[0], (int)v[1], (int)v[2]);
            break;
        case OP_CUBE:
            r = lux_shape_cube(&sink, v[0]);
            break;
        case OP_CONE:
            r = lux_shape_cone(&sink, v[0], v[1], (int)v[2], (int)v[3]);
            break;
        case OP_TORUS:
            r = lux_shape_torus(&sink, v[0], v[1], (int)v[2], (int)v[3]);
            break;
        case OP_CYLINDER:
            r = lux_shape_cylinder(&sink, v[0], v[1], (int)v[2], (int)v[3]);
            break;
        case OP_TEAPOT:
            r = lux_shape_teapot(&sink, v[0], c->nargs > 1 ? (int)v[1] : 8); /* lux_scene: TEAPOT_DEFAULT_GRID */
            break;
        }
        if (r != 0)
            fail_at(s, c->line, "the shape's arguments are out of range");
    }
    {
        GLenum e = glGetError();
        if (e != GL_NO_ERROR)
            die("%s: GL error 0x%04x while playing the script", s->file, (unsigned)e);
    }
}

/* The state every frame starts from: GL's defaults, the frame cleared to opaque black with depth
 * 1 (as lux-render starts its frames); the clear colour for later `clear`s is GL's (0, 0, 0, 0). */
static void frame_start(int width, int height)
{
    glViewport(0, 0, width, height);
    glClearColor(0, 0, 0, 1);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glClearColor(0, 0, 0, 0);
}

/* Undo what a frame left behind (for --bench): attributes by the push made in frame_begin,
 * matrices by popping to the bottom of each stack. */
static void reset_matrices(void)
{
    static const GLenum modes[2] = {GL_PROJECTION, GL_MODELVIEW};
    static const GLenum depths[2] = {GL_PROJECTION_STACK_DEPTH, GL_MODELVIEW_STACK_DEPTH};
    int m;
    for (m = 0; m < 2; m++) {
        GLint d = 1;
        glMatrixMode(modes[m]);
        glGetIntegerv(depths[m], &d);
        while (d-- > 1)
            glPopMatrix();
        glLoadIdentity();
    }
}

static double now_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static void usage(FILE *f)
{
    fprintf(f,
            "usage: lux-mesa-render SCENE -o OUT.png [--size WxH] [--frame F] [--bench N]\n"
            "       lux-mesa-render --info\n"
            "Renders a lux scene script through OpenGL 1.x calls into an OSMesa buffer.\n"
            "  -o OUT.png     the PNG to write (top row first, RGBA)\n"
            "  --size WxH     override the script's size\n"
            "  --frame F      the value of the word `frame` (default 0)\n"
            "  --bench N      render N frames after a warm-up and print `frames/s: X`\n"
            "  --info         print the Mesa renderer and GL version, and exit\n"
            "The Mesa driver comes from the environment: GALLIUM_DRIVER=softpipe|llvmpipe,\n"
            "LP_NUM_THREADS for llvmpipe.\n");
}

static int parse_int(const char *s, int lo, int hi, int *out)
{
    char *end;
    long v;
    errno = 0;
    v = strtol(s, &end, 10);
    if (end == s || *end || errno || v < lo || v > hi)
        return 0;
    *out = (int)v;
    return 1;
}

int main(int argc, char **argv)
{
    const char *scene_path = NULL, *out = NULL;
    int width = 0, height = 0, frame = 0, bench = 0, info = 0, i;
    scene s;
    OSMesaContext ctx;
    uint8_t *buf;
    char err[512];

    for (i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            usage(stdout);
            return 0;
        } else if (strcmp(a, "--info") == 0) {
            info = 1;
        } else if (strcmp(a, "-o") == 0 && i + 1 < argc) {
            out = argv[++i];
        } else if (strcmp(a, "--size") == 0 && i + 1 < argc) {
            char *x = strchr(argv[++i], 'x');
            char wbuf[32];
            size_t n = x ? (size_t)(x - argv[i]) : 0;
            if (!x || n == 0 || n >= sizeof wbuf)
                die("--size takes WxH, not '%s'", argv[i]);
            memcpy(wbuf, argv[i], n);
            wbuf[n] = '\0';
            if (!parse_int(wbuf, 1, 8192, &width) || !parse_int(x + 1, 1, 8192, &height))
                die("--size takes WxH with W and H in 1..8192, not '%s'", argv[i]);
        } else if (strcmp(a, "--frame") == 0 && i + 1 < argc) {
            if (!parse_int(argv[++i], 0, 1000000000, &frame))
                die("--frame takes a frame index, not '%s'", argv[i]);
        } else if (strcmp(a, "--bench") == 0 && i + 1 < argc) {
            if (!parse_int(argv[++i], 1, 1000000000, &bench))
                die("--bench takes a positive frame count, not '%s'", argv[i]);
        } else if (a[0] == '-' && a[1] != '\0') {
            usage(stderr);
            die("unknown or incomplete option '%s'", a);
        } else if (!scene_path) {
            scene_path = a;
        } else {
            die("more than one scene given ('%s' and '%s')", scene_path, a);
        }
    }
    if (info) { /* the renderer and version of the driver the environment selects */
        static uint8_t one[4];
        ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
        if (!ctx || !OSMesaMakeCurrent(ctx, one, GL_UNSIGNED_BYTE, 1, 1))
            die("cannot create an OSMesa context");
        printf("%s, OpenGL %s\n", (const char *)glGetString(GL_RENDERER),
               (const char *)glGetString(GL_VERSION));
        OSMesaDestroyContext(ctx);
        return 0;
    }
    if (!scene_path) {
        usage(stderr);
        return 1;
    }
    if (!out && !bench)
        die("no output: give -o OUT.png (or --bench N)");

    load_scene(&s, scene_path);
    check_scene(&s, frame);
    if (bench > 1)
        check_scene(&s, bench - 1);
    if (width == 0) {
        width = s.width;
        height = s.height;
    }

    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx)
        die("OSMesaCreateContextExt failed");
    buf = calloc((size_t)width * (size_t)height, 4);
    if (!buf)
        die("out of memory");
    if (!OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, width, height))
        die("OSMesaMakeCurrent failed");
    OSMesaPixelStore(OSMESA_Y_UP, 0); /* the buffer's first row is the top row, as PNG wants */

    if (bench) {
        double t0, t1;
        int f, warm = bench < 3 ? bench : 3;
        glPushAttrib(GL_ALL_ATTRIB_BITS);
        for (f = 0; f < warm; f++) {
            frame_start(width, height);
            play(&s, f);
            glFinish();
            glPopAttrib();
            glPushAttrib(GL_ALL_ATTRIB_BITS);
            reset_matrices();
        }
        t0 = now_seconds();
        for (f = 0; f < bench; f++) {
            frame_start(width, height);
            play(&s, f);
            glFinish();
            glPopAttrib();
            glPushAttrib(GL_ALL_ATTRIB_BITS);
            reset_matrices();
        }
        t1 = now_seconds();
        printf("frames/s: %.2f\n", (double)bench / (t1 - t0 > 1e-9 ? t1 - t0 : 1e-9));
        if (out) {
            frame_start(width, height);
            play(&s, frame);
            glFinish();
        }
    } else {
        frame_start(width, height);
        play(&s, frame);
        glFinish();
    }

    if (out && lux_png_write_rgba8(out, buf, width, height, width * 4, err, sizeof err) != 0)
        die("%s", err);

    OSMesaDestroyContext(ctx);
    free(buf);
    return 0;
}
