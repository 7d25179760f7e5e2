/* lux_scene: the scene script (docs/scene-format.md): a whole script is parsed into a checked
 * command list first, then replayed on a lux context once per frame.
 *
 * Three stages, so that nothing is drawn from a script with a mistake anywhere in it:
 *   parse  (lux_scene_parse)  text -> commands: syntax, names, argument counts, number syntax,
 *                             begin/end nesting, matrix stack depths, `size` once; OBJ files loaded;
 *   check  (lux_scene_check)  values for one frame index, since `frame` may stand for any number:
 *                             ranges as GL refuses them, integer arguments;
 *   render (lux_scene_render) the lux calls, with lux_get_error after each command as a last guard.
 */
#define _POSIX_C_SOURCE 200809L
#include "scene/lux_scene.h"

#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "obj/lux_obj.h"
#include "shapes/lux_shapes.h"

/* ------------------------------------------------------------------------------------------- */

enum op {
    OP_SIZE, OP_CLEAR_COLOR, OP_CLEAR, OP_MATRIX_MODE, OP_IDENTITY, OP_PUSH, OP_POP,
    OP_PERSPECTIVE, OP_ORTHO, OP_FRUSTUM, OP_LOOKAT, OP_TRANSLATE, OP_ROTATE, OP_SCALE,
    OP_ENABLE, OP_DISABLE, OP_SHADE_MODEL, OP_FRONT_FACE, OP_CULL_FACE, OP_HINT, OP_LIGHT, OP_LIGHT_MODEL,
    OP_MATERIAL, OP_COLOR_MATERIAL, OP_BEGIN, OP_END, OP_COLOR, OP_NORMAL, OP_VERTEX, OP_OBJ,
    OP_SPHERE, OP_CUBE, OP_CONE, OP_CYLINDER, OP_TORUS, OP_TEAPOT, OP_COUNT
};

/* Name and usage of each command, in enum order (the usage is quoted in argument-count errors). */
static const struct {
    const char *name;
    const char *usage;
} op_info[OP_COUNT] = {
    {"size", "size W H"},
    {"clear_color", "clear_color R G B [A]"},
    {"clear", "clear"},
    {"matrix_mode", "matrix_mode projection|modelview"},
    {"identity", "identity"},
    {"push", "push"},
    {"pop", "pop"},
    {"perspective", "perspective FOVY ASPECT NEAR FAR"},
    {"ortho", "ortho L R B T N F"},
    {"frustum", "frustum L R B T N F"},
    {"lookat", "lookat EX EY EZ CX CY CZ UX UY UZ"},
    {"translate", "translate X Y Z"},
    {"rotate", "rotate DEG X Y Z"},
    {"scale", "scale X Y Z"},
    {"enable", "enable CAP"},
    {"disable", "disable CAP"},
    {"shade_model", "shade_model smooth|flat|phong"},
    {"front_face", "front_face ccw|cw"},
    {"cull_face", "cull_face front|back|front_and_back"},
    {"hint", "hint perspective_correction|point_smooth|line_smooth|polygon_smooth|fog|generate_mipmap dont_care|fastest|nicest"},
    {"light", "light N PARAM VALUES (see docs/scene-format.md)"},
    {"light_model", "light_model ambient R G B [A] | local_viewer 0|1 | two_side 0|1"},
    {"material", "material FACE ambient|diffuse|specular|emission|ambient_and_diffuse R G B [A] | "
                 "material FACE shininess S"},
    {"color_material", "color_material FACE ambient|diffuse|specular|emission|ambient_and_diffuse"},
    {"begin", "begin triangles|triangle_strip|triangle_fan|quads|quad_strip|polygon"},
    {"end", "end"},
    {"color", "color R G B [A]"},
    {"normal", "normal X Y Z"},
    {"vertex", "vertex X Y Z [W]"},
    {"obj", "obj PATH [mtl] [smooth [CREASE_DEGREES]]"},
    {"sphere", "sphere RADIUS SLICES STACKS"},
    {"cube", "cube SIZE"},
    {"cone", "cone BASE HEIGHT SLICES STACKS"},
    {"cylinder", "cylinder RADIUS HEIGHT SLICES STACKS"},
    {"torus", "torus INNER OUTER SIDES RINGS"},
    {"teapot", "teapot SIZE [GRID]"},
};

typedef struct keyword {
    const char *name;
    lux_enum value;
} keyword;

static const keyword caps[] = {
    {"lighting", LUX_LIGHTING}, {"depth_test", LUX_DEPTH_TEST}, {"cull_face", LUX_CULL_FACE},
    {"normalize", LUX_NORMALIZE}, {"rescale_normal", LUX_RESCALE_NORMAL},
    {"color_material", LUX_COLOR_MATERIAL}, {"dither", LUX_DITHER},
    {"phong_specular", LUX_PHONG_SPECULAR}, {"affine", LUX_AFFINE},
    {"light0", LUX_LIGHT0}, {"light1", LUX_LIGHT0 + 1}, {"light2", LUX_LIGHT0 + 2},
    {"light3", LUX_LIGHT0 + 3}, {"light4", LUX_LIGHT0 + 4}, {"light5", LUX_LIGHT0 + 5},
    {"light6", LUX_LIGHT0 + 6}, {"light7", LUX_LIGHT0 + 7}, {NULL, 0}};
static const keyword matrix_modes[] = {
    {"modelview", LUX_MODELVIEW}, {"projection", LUX_PROJECTION}, {NULL, 0}};
static const keyword shade_models[] = {{"smooth", LUX_SMOOTH}, {"flat", LUX_FLAT}, {"phong", LUX_PHONG}, {NULL, 0}};
static const keyword hint_targets[] = {{"perspective_correction", LUX_PERSPECTIVE_CORRECTION_HINT},
                                       {"point_smooth", LUX_POINT_SMOOTH_HINT},
                                       {"line_smooth", LUX_LINE_SMOOTH_HINT},
                                       {"polygon_smooth", LUX_POLYGON_SMOOTH_HINT},
                                       {"fog", LUX_FOG_HINT},
                                       {"generate_mipmap", LUX_GENERATE_MIPMAP_HINT},
                                       {NULL, 0}};
static const keyword hint_modes[] = {{"dont_care", LUX_DONT_CARE}, {"fastest", LUX_FASTEST}, {"nicest", LUX_NICEST}, {NULL, 0}};
static const keyword front_faces[] = {{"ccw", LUX_CCW}, {"cw", LUX_CW}, {NULL, 0}};
static const keyword faces[] = {
    {"front", LUX_FRONT}, {"back", LUX_BACK}, {"front_and_back", LUX_FRONT_AND_BACK}, {NULL, 0}};
static const keyword material_colors[] = {
    {"ambient", LUX_AMBIENT}, {"diffuse", LUX_DIFFUSE}, {"specular", LUX_SPECULAR},
    {"emission", LUX_EMISSION}, {"ambient_and_diffuse", LUX_AMBIENT_AND_DIFFUSE}, {NULL, 0}};
static const keyword light_params[] = {
    {"ambient", LUX_AMBIENT}, {"diffuse", LUX_DIFFUSE}, {"specular", LUX_SPECULAR},
    {"position", LUX_POSITION}, {"spot_direction", LUX_SPOT_DIRECTION},
    {"spot_exponent", LUX_SPOT_EXPONENT}, {"spot_cutoff", LUX_SPOT_CUTOFF},
    {"constant_attenuation", LUX_CONSTANT_ATTENUATION},
    {"linear_attenuation", LUX_LINEAR_ATTENUATION},
    {"quadratic_attenuation", LUX_QUADRATIC_ATTENUATION}, {NULL, 0}};
static const keyword light_model_params[] = {
    {"ambient", LUX_LIGHT_MODEL_AMBIENT}, {"local_viewer", LUX_LIGHT_MODEL_LOCAL_VIEWER},
    {"two_side", LUX_LIGHT_MODEL_TWO_SIDE}, {NULL, 0}};
static const keyword primitives[] = {
    {"triangles", LUX_TRIANGLES}, {"triangle_strip", LUX_TRIANGLE_STRIP},
    {"triangle_fan", LUX_TRIANGLE_FAN}, {"quads", LUX_QUADS}, {"quad_strip", LUX_QUAD_STRIP},
    {"polygon", LUX_POLYGON}, {NULL, 0}};

#define MAX_NUMS 10
#define MAX_TOKENS 16
#define TEAPOT_DEFAULT_GRID 8
#define OBJ_DEFAULT_CREASE 180.0f

typedef struct cmd {
    int op;
    int line;
    lux_enum e0, e1;        /* keywords (cap, face, parameter, mode) */
    int n;                  /* numbers in v */
    float v[MAX_NUMS];
    unsigned frame_mask;    /* bit i: v[i] is the word `frame` */
    long tris;              /* begin: triangles of its block */
    int mesh;               /* obj: index into meshes */
    unsigned obj_flags;
} cmd;

struct lux_scene {
    char *name;
    cmd *cmds;
    int count, cap;
    lux_obj_mesh **meshes;
    int mesh_count;
    int size_cmd;           /* index of the `size` command, or -1 */
    lux_shape_batch **shapes; /* per command: a shape built once (no `frame` in its arguments) */
};

/* ------------------------------------------------------------------------------------------- */

static void errf(char *err, size_t err_size, const char *name, int line, const char *fmt, ...)
{
    char msg[768];
    va_list ap;
    if (!err || err_size == 0)
        return;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    if (line > 0)
        snprintf(err, err_size, "%s:%d: %s", name, line, msg);
    else
        snprintf(err, err_size, "%s: %s", name, msg);
}

static const char *keyword_list(const keyword *k, char *buf, size_t size)
{
    size_t used = 0;
    buf[0] = '\0';
    for (; k->name; k++) {
        int w = snprintf(buf + used, size - used, "%s%s", used ? ", " : "", k->name);
        if (w < 0 || (size_t)w >= size - used)
            break;
        used += (size_t)w;
    }
    return buf;
}

static int find_keyword(const keyword *k, const char *word, lux_enum *out)
{
    for (; k->name; k++)
        if (strcmp(k->name, word) == 0) {
            *out = k->value;
            return 1;
        }
    return 0;
}

/* Strict decimal, as the format says: [+-] digits [. digits] [(e|E) [+-] digits]. */
static int is_decimal(const char *s)
{
    size_t i = 0, digits = 0, e = 0;
    if (s[i] == '+' || s[i] == '-')
        i++;
    while (s[i] >= '0' && s[i] <= '9')
        i++, digits++;
    if (s[i] == '.') {
        i++;
        while (s[i] >= '0' && s[i] <= '9')
            i++, digits++;
    }
    if (!digits)
        return 0;
    if (s[i] == 'e' || s[i] == 'E') {
        i++;
        if (s[i] == '+' || s[i] == '-')
            i++;
        while (s[i] >= '0' && s[i] <= '9')
            i++, e++;
        if (!e)
            return 0;
    }
    return s[i] == '\0';
}

static int is_integer(const char *s)
{
    size_t i = 0;
    if (s[i] == '+' || s[i] == '-')
        i++;
    if (!(s[i] >= '0' && s[i] <= '9'))
        return 0;
    while (s[i] >= '0' && s[i] <= '9')
        i++;
    return s[i] == '\0';
}

/* ------------------------------------------------------------------------------------------- */

typedef struct parser {
    lux_scene *scene;
    const char *name;
    const char *base_dir;
    char *err;
    size_t err_size;
    int line;
    char *tok[MAX_TOKENS];
    int ntok;
    int in_begin, begin_line, begin_cmd;
    long begin_vertices;
    lux_enum begin_mode;
    lux_enum matrix_mode;
    int depth_modelview, depth_projection;
} parser;

static int fail(parser *p, const char *fmt, ...)
{
    char msg[640];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    errf(p->err, p->err_size, p->name, p->line, "%s", msg);
    return -1;
}

static int usage_error(parser *p, int op)
{
    return fail(p, "wrong number of arguments to '%s' (usage: %s)", op_info[op].name,
                op_info[op].usage);
}

/* Number token -> c->v[c->n]; `integer`: only an integer (or `frame`). */
static int number(parser *p, cmd *c, const char *t, int integer)
{
    double d;
    if (c->n >= MAX_NUMS)
        return fail(p, "too many numbers");
    if (strcmp(t, "frame") == 0) {
        c->frame_mask |= 1u << c->n;
        c->v[c->n++] = 0.0f;
        return 0;
    }
    if (integer ? !is_integer(t) : !is_decimal(t)) {
        if (integer && is_decimal(t))
            return fail(p, "'%s' expects an integer, got '%.40s'", op_info[c->op].name, t);
        return fail(p, "bad number '%.40s' (decimal numbers or the word frame)", t);
    }
    d = strtod(t, NULL);
    if (!(fabs(d) <= FLT_MAX))
        return fail(p, "number out of range '%.40s'", t);
    c->v[c->n++] = (float)d;
    return 0;
}

/* Tokens first..ntok-1 as numbers, between lo and hi of them; int_mask bit i: the i-th is an
 * integer. */
static int numbers(parser *p, cmd *c, int first, int lo, int hi, unsigned int_mask)
{
    int count = p->ntok - first, i;
    if (count < lo || count > hi)
        return usage_error(p, c->op);
    for (i = 0; i < count; i++)
        if (number(p, c, p->tok[first + i], (int_mask >> i) & 1u) != 0)
            return -1;
    return 0;
}

static int word(parser *p, const keyword *k, const char *t, lux_enum *out, const char *what)
{
    char list[512];
    if (find_keyword(k, t, out))
        return 0;
    return fail(p, "unknown %s '%.40s' (one of: %s)", what, t, keyword_list(k, list, sizeof list));
}

static int push_cmd(parser *p, const cmd *c)
{
    lux_scene *s = p->scene;
    if (s->count == s->cap) {
        int cap = s->cap ? 2 * s->cap : 64;
        cmd *n = (cmd *)realloc(s->cmds, (size_t)cap * sizeof *n);
        if (!n)
            return fail(p, "out of memory");
        s->cmds = n;
        s->cap = cap;
    }
    s->cmds[s->count++] = *c;
    return 0;
}

static long triangles_of(lux_enum mode, long n)
{
    switch (mode) {
    case LUX_TRIANGLES: return n / 3;
    case LUX_TRIANGLE_STRIP:
    case LUX_TRIANGLE_FAN:
    case LUX_POLYGON: return n >= 3 ? n - 2 : 0;
    case LUX_QUADS: return (n / 4) * 2;
    case LUX_QUAD_STRIP: return n >= 4 ? ((n - 2) / 2) * 2 : 0;
    default: return 0;
    }
}

static int load_obj(parser *p, cmd *c)
{
    char path[4096], oerr[640];
    const char *file = p->tok[1];
    lux_obj_mesh *mesh = NULL, **grown;
    int i, smooth = 0;
    float crease = OBJ_DEFAULT_CREASE;

    for (i = 2; i < p->ntok; i++) {
        if (strcmp(p->tok[i], "mtl") == 0) {
            if (c->obj_flags & LUX_OBJ_MTL)
                return fail(p, "obj: 'mtl' given twice");
            c->obj_flags |= LUX_OBJ_MTL;
        } else if (strcmp(p->tok[i], "smooth") == 0) {
            if (smooth)
                return fail(p, "obj: 'smooth' given twice");
            smooth = 1;
            if (i + 1 < p->ntok && strcmp(p->tok[i + 1], "mtl") != 0) {
                const char *t = p->tok[++i];
                if (strcmp(t, "frame") == 0)
                    return fail(p, "obj: the crease angle cannot be 'frame' (meshes are "
                                   "prepared once)");
                if (!is_decimal(t))
                    return fail(p, "bad number '%.40s' (decimal numbers or the word frame)", t);
                crease = (float)strtod(t, NULL);
                if (!(crease >= 0.0f && crease <= 180.0f))
                    return fail(p, "obj: crease angle %g outside 0..180", (double)crease);
            }
        } else {
            return fail(p, "obj: unknown option '%.40s' (usage: %s)", p->tok[i],
                        op_info[OP_OBJ].usage);
        }
    }
    if (file[0] == '/' || !p->base_dir)
        snprintf(path, sizeof path, "%s", file);
    else
        snprintf(path, sizeof path, "%s/%s", p->base_dir, file);
    if (strlen(path) >= sizeof path - 1)
        return fail(p, "obj: path too long");
    if (lux_obj_load_flags(path, c->obj_flags & LUX_OBJ_MTL, &mesh, oerr, sizeof oerr) != 0)
        return fail(p, "obj: %s", oerr);
    if (smooth && lux_obj_smooth_normals(mesh, crease, oerr, sizeof oerr) != 0) {
        lux_obj_free(mesh);
        return fail(p, "obj: %s: %s", path, oerr);
    }
    grown = (lux_obj_mesh **)realloc(p->scene->meshes,
                                     (size_t)(p->scene->mesh_count + 1) * sizeof *grown);
    if (!grown) {
        lux_obj_free(mesh);
        return fail(p, "out of memory");
    }
    p->scene->meshes = grown;
    c->mesh = p->scene->mesh_count;
    grown[p->scene->mesh_count++] = mesh;
    return 0;
}

/* One tokenised line -> a command (or none). */
static int parse_line(parser *p)
{
    cmd c;
    const char *t0 = p->tok[0];
    int op, args = p->ntok - 1;

    memset(&c, 0, sizeof c);
    c.line = p->line;
    c.mesh = -1;
    for (op = 0; op < OP_COUNT; op++)
        if (strcmp(op_info[op].name, t0) == 0)
            break;
    if (op == OP_COUNT)
        return fail(p, "unknown command '%.40s'", t0);
    c.op = op;

    if (p->in_begin && op != OP_COLOR && op != OP_NORMAL && op != OP_VERTEX && op != OP_END &&
        op != OP_BEGIN)
        return fail(p, "'%s' between begin (line %d) and end: only color, normal and vertex may "
                       "appear there", t0, p->begin_line);

    switch (op) {
    case OP_SIZE:
        if (numbers(p, &c, 1, 2, 2, 3u) != 0)
            return -1;
        if (p->scene->size_cmd >= 0)
            return fail(p, "size given twice (first at line %d)",
                        p->scene->cmds[p->scene->size_cmd].line);
        p->scene->size_cmd = p->scene->count;
        break;
    case OP_CLEAR_COLOR:
    case OP_COLOR:
        if (numbers(p, &c, 1, 3, 4, 0) != 0)
            return -1;
        break;
    case OP_CLEAR:
    case OP_IDENTITY:
        if (args != 0)
            return usage_error(p, op);
        break;
    case OP_PUSH:
    case OP_POP: {
        int *depth = p->matrix_mode == LUX_PROJECTION ? &p->depth_projection : &p->depth_modelview;
        int max = p->matrix_mode == LUX_PROJECTION ? LUX_MAX_PROJECTION_STACK_DEPTH
                                                   : LUX_MAX_MODELVIEW_STACK_DEPTH;
        const char *stack = p->matrix_mode == LUX_PROJECTION ? "projection" : "modelview";
        if (args != 0)
            return usage_error(p, op);
        if (op == OP_PUSH && *depth >= max)
            return fail(p, "stack overflow: push on a full %s stack (%d matrices)", stack, max);
        if (op == OP_POP && *depth <= 1)
            return fail(p, "stack underflow: pop without a matching push on the %s stack", stack);
        *depth += op == OP_PUSH ? 1 : -1;
        break;
    }
    case OP_MATRIX_MODE:
        if (args != 1)
            return usage_error(p, op);
        if (word(p, matrix_modes, p->tok[1], &c.e0, "matrix mode") != 0)
            return -1;
        p->matrix_mode = c.e0;
        break;
    case OP_PERSPECTIVE:
        if (numbers(p, &c, 1, 4, 4, 0) != 0)
            return -1;
        break;
    case OP_ORTHO:
    case OP_FRUSTUM:
        if (numbers(p, &c, 1, 6, 6, 0) != 0)
            return -1;
        break;
    case OP_LOOKAT:
        if (numbers(p, &c, 1, 9, 9, 0) != 0)
            return -1;
        break;
    case OP_TRANSLATE:
    case OP_SCALE:
    case OP_NORMAL:
        if (numbers(p, &c, 1, 3, 3, 0) != 0)
            return -1;
        break;
    case OP_ROTATE:
        if (numbers(p, &c, 1, 4, 4, 0) != 0)
            return -1;
        break;
    case OP_ENABLE:
    case OP_DISABLE:
        if (args != 1)
            return usage_error(p, op);
        if (word(p, caps, p->tok[1], &c.e0, "capability") != 0)
            return -1;
        break;
    case OP_SHADE_MODEL:
        if (args != 1)
            return usage_error(p, op);
        if (word(p, shade_models, p->tok[1], &c.e0, "shade model") != 0)
            return -1;
        break;
    case OP_HINT:
        if (args != 2)
            return usage_error(p, op);
        if (word(p, hint_targets, p->tok[1], &c.e0, "hint") != 0 || word(p, hint_modes, p->tok[2], &c.e1, "hint mode") != 0)
            return -1;
        break;
    case OP_FRONT_FACE:
        if (args != 1)
            return usage_error(p, op);
        if (word(p, front_faces, p->tok[1], &c.e0, "front face") != 0)
            return -1;
        break;
    case OP_CULL_FACE:
        if (args != 1)
            return usage_error(p, op);
        if (word(p, faces, p->tok[1], &c.e0, "face") != 0)
            return -1;
        break;
    case OP_LIGHT: {
        int lo, hi;
        if (args < 3)
            return usage_error(p, op);
        if (number(p, &c, p->tok[1], 1) != 0)
            return -1;
        if (word(p, light_params, p->tok[2], &c.e0, "light parameter") != 0)
            return -1;
        switch (c.e0) {
        case LUX_AMBIENT:
        case LUX_DIFFUSE:
        case LUX_SPECULAR: lo = 3, hi = 4; break;
        case LUX_POSITION: lo = hi = 4; break;
        case LUX_SPOT_DIRECTION: lo = hi = 3; break;
        default: lo = hi = 1; break;
        }
        if (args - 2 < lo || args - 2 > hi)
            return fail(p, "wrong number of arguments to 'light N %s' (%s%d numbers)",
                        p->tok[2], lo == hi ? "" : "3 or ", hi);
        if (numbers(p, &c, 3, lo, hi, 0) != 0)
            return -1;
        break;
    }
    case OP_LIGHT_MODEL:
        if (args < 2)
            return usage_error(p, op);
        if (word(p, light_model_params, p->tok[1], &c.e0, "light model parameter") != 0)
            return -1;
        if (c.e0 == LUX_LIGHT_MODEL_AMBIENT) {
            if (args - 1 < 3 || args - 1 > 4)
                return fail(p, "wrong number of arguments to 'light_model ambient' (R G B [A])");
            if (numbers(p, &c, 2, 3, 4, 0) != 0)
                return -1;
        } else {
            if (args != 2)
                return fail(p, "wrong number of arguments to 'light_model %s' (0 or 1)",
                            p->tok[1]);
            if (numbers(p, &c, 2, 1, 1, 1u) != 0)
                return -1;
        }
        break;
    case OP_MATERIAL:
        if (args < 3)
            return usage_error(p, op);
        if (word(p, faces, p->tok[1], &c.e0, "face") != 0)
            return -1;
        if (strcmp(p->tok[2], "shininess") == 0) {
            c.e1 = LUX_SHININESS;
            if (args != 3)
                return fail(p, "wrong number of arguments to 'material FACE shininess' (one "
                               "number)");
            if (numbers(p, &c, 3, 1, 1, 0) != 0)
                return -1;
        } else {
            if (word(p, material_colors, p->tok[2], &c.e1, "material parameter") != 0)
                return -1;
            if (args - 2 < 3 || args - 2 > 4)
                return fail(p, "wrong number of arguments to 'material FACE %s' (R G B [A])",
                            p->tok[2]);
            if (numbers(p, &c, 3, 3, 4, 0) != 0)
                return -1;
        }
        break;
    case OP_COLOR_MATERIAL:
        if (args != 2)
            return usage_error(p, op);
        if (word(p, faces, p->tok[1], &c.e0, "face") != 0 ||
            word(p, material_colors, p->tok[2], &c.e1, "material parameter") != 0)
            return -1;
        break;
    case OP_BEGIN:
        if (args != 1)
            return usage_error(p, op);
        if (p->in_begin)
            return fail(p, "begin inside begin (the open one is at line %d)", p->begin_line);
        if (word(p, primitives, p->tok[1], &c.e0, "primitive") != 0)
            return -1;
        p->in_begin = 1;
        p->begin_line = p->line;
        p->begin_cmd = p->scene->count;
        p->begin_vertices = 0;
        p->begin_mode = c.e0;
        break;
    case OP_END:
        if (args != 0)
            return usage_error(p, op);
        if (!p->in_begin)
            return fail(p, "end without begin");
        p->in_begin = 0;
        p->scene->cmds[p->begin_cmd].tris = triangles_of(p->begin_mode, p->begin_vertices);
        break;
    case OP_VERTEX:
        if (numbers(p, &c, 1, 3, 4, 0) != 0)
            return -1;
        if (!p->in_begin)
            return fail(p, "vertex outside begin/end");
        p->begin_vertices++;
        break;
    case OP_OBJ:
        if (args < 1)
            return usage_error(p, op);
        if (load_obj(p, &c) != 0)
            return -1;
        break;
    case OP_SPHERE:
        if (numbers(p, &c, 1, 3, 3, 6u) != 0)
            return -1;
        break;
    case OP_CUBE:
        if (numbers(p, &c, 1, 1, 1, 0) != 0)
            return -1;
        break;
    case OP_CONE:
    case OP_CYLINDER:
    case OP_TORUS:
        if (numbers(p, &c, 1, 4, 4, 12u) != 0)
            return -1;
        break;
    case OP_TEAPOT:
        if (numbers(p, &c, 1, 1, 2, 2u) != 0)
            return -1;
        if (c.n == 1)
            c.v[c.n++] = TEAPOT_DEFAULT_GRID;
        break;
    default:
        return fail(p, "internal: command without a parser");
    }
    return push_cmd(p, &c);
}

/* The offset of the first byte of s[0..n) that is not well-formed UTF-8 (Unicode 15, table 3-7:
 * no overlong forms, no surrogates, nothing above U+10FFFF), or n if there is none. */
static size_t utf8_bad(const unsigned char *s, size_t n)
{
    size_t i = 0;
    while (i < n) {
        unsigned c = s[i], lo = 0x80, hi = 0xBF;
        size_t k;
        if (c < 0x80) { i++; continue; }
        if (c >= 0xC2 && c <= 0xDF) k = 1;
        else if (c >= 0xE0 && c <= 0xEF) { k = 2; if (c == 0xE0) lo = 0xA0; if (c == 0xED) hi = 0x9F; }
        else if (c >= 0xF0 && c <= 0xF4) { k = 3; if (c == 0xF0) lo = 0x90; if (c == 0xF4) hi = 0x8F; }
        else return i;
        for (size_t j = 1; j <= k; j++) {
            unsigned d = i + j < n ? s[i + j] : 0;
            if (d < (j == 1 ? lo : 0x80) || d > (j == 1 ? hi : 0xBF)) return i;
        }
        i += k + 1;
    }
    return n;
}

/* Split p's line buffer into tokens: blanks separate, `#` starts a comment, "..." quotes. */
static int tokenise(parser *p, char *s)
{
    p->ntok = 0;
    for (;;) {
        while (*s == ' ' || *s == '\t')
            s++;
        if (*s == '\0' || *s == '#')
            return 0;
        if (p->ntok == MAX_TOKENS)
            return fail(p, "too many arguments (at most %d after the command)", MAX_TOKENS - 1);
        if (*s == '"') {
            char *close = strchr(s + 1, '"');
            if (!close)
                return fail(p, "unterminated quote");
            p->tok[p->ntok++] = s + 1;
            *close = '\0';
            s = close + 1;
            if (*s != '\0' && *s != ' ' && *s != '\t' && *s != '#')
                return fail(p, "a quoted word must be followed by a blank");
            continue;
        }
        p->tok[p->ntok++] = s;
        while (*s != '\0' && *s != ' ' && *s != '\t' && *s != '#')
            s++;
        if (*s == '#') {
            *s = '\0';
            return 0;
        }
        if (*s != '\0')
            *s++ = '\0';
    }
}

int lux_scene_parse(const char *text, size_t size, const char *name, const char *base_dir,
                    lux_scene **out, char *err, size_t err_size)
{
    parser p;
    lux_scene *s;
    char line[LUX_SCENE_MAX_LINE + 1];
    size_t i = 0;
    const unsigned char *u = (const unsigned char *)text;

    if (out)
        *out = NULL;
    if (!name)
        name = "(scene)";
    if (!out || (!text && size)) {
        errf(err, err_size, name, 0, "lux_scene_parse: null argument");
        return -1;
    }
    memset(&p, 0, sizeof p);
    p.name = name;
    p.base_dir = base_dir;
    p.err = err;
    p.err_size = err_size;
    p.matrix_mode = LUX_MODELVIEW;
    p.depth_modelview = p.depth_projection = 1;

    if (size >= 2 && ((u[0] == 0xFE && u[1] == 0xFF) || (u[0] == 0xFF && u[1] == 0xFE) ||
                      (u[0] == 0 && u[1] != 0) || (u[0] != 0 && u[1] == 0))) {
        errf(err, err_size, name, 1, "UTF-16 text (save the script as UTF-8 or ASCII)");
        return -1;
    }
    if (size >= 3 && u[0] == 0xEF && u[1] == 0xBB && u[2] == 0xBF)
        i = 3;

    s = (lux_scene *)calloc(1, sizeof *s);
    if (!s || !(s->name = (char *)malloc(strlen(name) + 1))) {
        free(s);
        errf(err, err_size, name, 0, "out of memory");
        return -1;
    }
    strcpy(s->name, name);
    s->size_cmd = -1;
    p.scene = s;

    while (i < size) {
        size_t n = 0;
        p.line++;
        while (i < size && text[i] != '\n') {
            unsigned char ch = (unsigned char)text[i];
            if ((ch < 0x20 && ch != '\t' && ch != '\r') || ch == 0x7f) {
                fail(&p, "binary data (byte 0x%02x): not a scene script", ch);
                goto failed;
            }
            /* (the limit leaves out the line's end, a CR LF one included) */
            if (n == LUX_SCENE_MAX_LINE && !(ch == '\r' && (i + 1 == size || text[i + 1] == '\n'))) {
                fail(&p, "line longer than %d bytes", LUX_SCENE_MAX_LINE);
                goto failed;
            }
            line[n++] = (char)ch;
            i++;
        }
        if (i < size)
            i++; /* the '\n' */
        if (n > 0 && line[n - 1] == '\r')
            n--;
        line[n] = '\0';
        if (memchr(line, '\r', n)) {
            fail(&p, "stray carriage return (line ends must be LF or CR LF)");
            goto failed;
        }
        size_t bad = utf8_bad((const unsigned char *)line, n);
        if (bad < n) {
            fail(&p, "not UTF-8 text (byte 0x%02x at column %zu; save the script as UTF-8 or ASCII)",
                 (unsigned char)line[bad], bad + 1);
            goto failed;
        }
        if (tokenise(&p, line) != 0)
            goto failed;
        if (p.ntok > 0 && parse_line(&p) != 0)
            goto failed;
    }
    if (p.in_begin) {
        p.line = p.begin_line;
        fail(&p, "begin without end");
        goto failed;
    }
    *out = s;
    return 0;
failed:
    lux_scene_free(s);
    return -1;
}

int lux_scene_load(const char *path, lux_scene **out, char *err, size_t err_size)
{
    FILE *f;
    char *buf = NULL, *dir = NULL, *slash;
    size_t len = 0, cap = 0, got;
    int rc;

    if (out)
        *out = NULL;
    if (!path || !out) {
        errf(err, err_size, path ? path : "(scene)", 0, "lux_scene_load: null argument");
        return -1;
    }
    f = fopen(path, "rb");
    if (!f) {
        errf(err, err_size, path, 0, "cannot open: %s", strerror(errno));
        return -1;
    }
    for (;;) {
        if (len == cap) {
            char *n;
            /* room for one byte past the limit: a file of exactly the limit is read whole */
            if (cap > LUX_SCENE_MAX_FILE_SIZE) {
                fclose(f);
                free(buf);
                errf(err, err_size, path, 0, "file larger than %zu MiB",
                     LUX_SCENE_MAX_FILE_SIZE >> 20);
                return -1;
            }
            cap = cap ? 2 * cap : 65536;
            if (cap > LUX_SCENE_MAX_FILE_SIZE) cap = LUX_SCENE_MAX_FILE_SIZE + 1;
            n = (char *)realloc(buf, cap);
            if (!n) {
                fclose(f);
                free(buf);
                errf(err, err_size, path, 0, "out of memory");
                return -1;
            }
            buf = n;
        }
        got = fread(buf + len, 1, cap - len, f);
        len += got;
        if (got == 0)
            break;
    }
    if (ferror(f)) {
        int e = errno;
        fclose(f);
        free(buf);
        errf(err, err_size, path, 0, "read error: %s", strerror(e));
        return -1;
    }
    fclose(f);
    dir = (char *)malloc(strlen(path) + 2);
    if (!dir) {
        free(buf);
        errf(err, err_size, path, 0, "out of memory");
        return -1;
    }
    strcpy(dir, path);
    slash = strrchr(dir, '/');
    if (!slash)
        strcpy(dir, ".");
    else if (slash == dir)
        dir[1] = '\0';
    else
        *slash = '\0';
    rc = lux_scene_parse(buf, len, path, dir, out, err, err_size);
    free(dir);
    free(buf);
    return rc;
}

void lux_scene_free(lux_scene *s)
{
    int i;
    if (!s)
        return;
    for (i = 0; i < s->mesh_count; i++)
        lux_obj_free(s->meshes[i]);
    free(s->meshes);
    if (s->shapes)
        for (i = 0; i < s->count; i++) lux_shape_batch_destroy(s->shapes[i]);
    free(s->shapes);
    free(s->cmds);
    free(s->name);
    free(s);
}

int lux_scene_command_count(const lux_scene *s)
{
    return s ? s->count : 0;
}

int lux_scene_per_pixel(const lux_scene *s)
{
    for (int i = 0; s && i < s->count; i++)
        if (s->cmds[i].op == OP_SHADE_MODEL && s->cmds[i].e0 == LUX_PHONG) return 1;
    return 0;
}

/* ------------------------------------------------------------------------------------------- */

static float val(const cmd *c, int i, int frame)
{
    return ((c->frame_mask >> i) & 1u) ? (float)frame : c->v[i];
}

void lux_scene_size(const lux_scene *s, int frame, int *width, int *height)
{
    int w = LUX_SCENE_DEFAULT_WIDTH, h = LUX_SCENE_DEFAULT_HEIGHT;
    if (s && s->size_cmd >= 0) {
        const cmd *c = &s->cmds[s->size_cmd];
        w = (int)val(c, 0, frame);
        h = (int)val(c, 1, frame);
    }
    if (width)
        *width = w;
    if (height)
        *height = h;
}

static int divisions_ok(float v, int lo)
{
    return v >= (float)lo && v <= (float)LUX_SHAPE_MAX_DIVISIONS;
}

static int positive(float v)
{
    return v > 0.0f && v <= FLT_MAX;
}

int lux_scene_check(const lux_scene *s, int frame, char *err, size_t err_size)
{
    int k;
    char at[48];
    if (!s) {
        errf(err, err_size, "(scene)", 0, "lux_scene_check: null scene");
        return -1;
    }
    for (k = 0; k < s->count; k++) {
        const cmd *c = &s->cmds[k];
        const char *bad = NULL;
        char msg[256];
        float a = c->n > 0 ? val(c, 0, frame) : 0, b = c->n > 1 ? val(c, 1, frame) : 0;
        float x = c->n > 2 ? val(c, 2, frame) : 0, y = c->n > 3 ? val(c, 3, frame) : 0;
        msg[0] = '\0';
        switch (c->op) {
        case OP_SIZE:
            if (!(a >= 1 && a <= LUX_MAX_SIZE && b >= 1 && b <= LUX_MAX_SIZE))
                snprintf(msg, sizeof msg, "size %g %g: width and height must be within 1..%d", (double)a, (double)b,
                         LUX_MAX_SIZE);
            break;
        case OP_PERSPECTIVE:
            if (!(a > 0 && a < 180))
                bad = "perspective: FOVY must be between 0 and 180 degrees (exclusive)";
            else if (b == 0)
                bad = "perspective: ASPECT must not be 0";
            else if (!(x > 0 && y > 0))
                bad = "perspective: NEAR and FAR must be > 0";
            else if (x == y)
                bad = "perspective: NEAR and FAR must differ";
            break;
        case OP_ORTHO:
        case OP_FRUSTUM: {
            float n = val(c, 4, frame), f = val(c, 5, frame);
            const char *pair = a == b ? "L and R" : x == y ? "B and T" : n == f ? "N and F" : NULL;
            if (pair)
                snprintf(msg, sizeof msg, "%s: %s must differ", op_info[c->op].name, pair);
            else if (c->op == OP_FRUSTUM && !(n > 0 && f > 0))
                bad = "frustum: N and F must be > 0";
            break;
        }
        case OP_LOOKAT: {
            double fw[3], up[3], cr[3], lf, lu, lc;
            int i;
            for (i = 0; i < 3; i++) {
                fw[i] = (double)val(c, 3 + i, frame) - (double)val(c, i, frame);
                up[i] = val(c, 6 + i, frame);
            }
            cr[0] = fw[1] * up[2] - fw[2] * up[1];
            cr[1] = fw[2] * up[0] - fw[0] * up[2];
            cr[2] = fw[0] * up[1] - fw[1] * up[0];
            lf = sqrt(fw[0] * fw[0] + fw[1] * fw[1] + fw[2] * fw[2]);
            lu = sqrt(up[0] * up[0] + up[1] * up[1] + up[2] * up[2]);
            lc = sqrt(cr[0] * cr[0] + cr[1] * cr[1] + cr[2] * cr[2]);
            if (!(lf > 0))
                bad = "lookat: the eye and the centre are the same point";
            else if (!(lu > 0) || !(lc > 1e-9 * lf * lu) || !isfinite(lc))
                bad = "lookat: UP is zero or parallel to the view direction";
            break;
        }
        case OP_ROTATE:
            if (b == 0 && x == 0 && y == 0)
                bad = "rotate: the axis is zero";
            break;
        case OP_LIGHT:
            if (!(a >= 0 && a < LUX_MAX_LIGHTS)) {
                snprintf(msg, sizeof msg, "light index %g outside 0..%d", (double)a,
                         LUX_MAX_LIGHTS - 1);
                break;
            }
            if (c->e0 == LUX_SPOT_EXPONENT && !(b >= 0 && b <= 128))
                snprintf(msg, sizeof msg, "spot exponent %g outside 0..128", (double)b);
            else if (c->e0 == LUX_SPOT_CUTOFF && !((b >= 0 && b <= 90) || b == 180))
                snprintf(msg, sizeof msg, "spot cutoff %g outside 0..90 and not 180", (double)b);
            else if ((c->e0 == LUX_CONSTANT_ATTENUATION || c->e0 == LUX_LINEAR_ATTENUATION ||
                      c->e0 == LUX_QUADRATIC_ATTENUATION) && !(b >= 0))
                snprintf(msg, sizeof msg, "attenuation %g is negative", (double)b);
            break;
        case OP_LIGHT_MODEL:
            if (c->e0 != LUX_LIGHT_MODEL_AMBIENT && a != 0 && a != 1)
                snprintf(msg, sizeof msg, "light_model: %g is not 0 or 1", (double)a);
            break;
        case OP_MATERIAL:
            if (c->e1 == LUX_SHININESS && !(a >= 0 && a <= 128))
                snprintf(msg, sizeof msg, "shininess %g outside 0..128", (double)a);
            break;
        case OP_SPHERE:
            if (!positive(a))
                bad = "sphere: RADIUS must be > 0";
            else if (!divisions_ok(b, 3) || !divisions_ok(x, 2))
                snprintf(msg, sizeof msg, "sphere: SLICES must be 3..%d and STACKS 2..%d",
                         LUX_SHAPE_MAX_DIVISIONS, LUX_SHAPE_MAX_DIVISIONS);
            break;
        case OP_CUBE:
            if (!positive(a))
                bad = "cube: SIZE must be > 0";
            break;
        case OP_CONE:
        case OP_CYLINDER:
            if (!positive(a) || !positive(b))
                snprintf(msg, sizeof msg, "%s: %s and HEIGHT must be > 0", op_info[c->op].name,
                         c->op == OP_CONE ? "BASE" : "RADIUS");
            else if (!divisions_ok(x, 3) || !divisions_ok(y, 1))
                snprintf(msg, sizeof msg, "%s: SLICES must be 3..%d and STACKS 1..%d",
                         op_info[c->op].name, LUX_SHAPE_MAX_DIVISIONS, LUX_SHAPE_MAX_DIVISIONS);
            break;
        case OP_TORUS:
            if (!positive(a) || !positive(b))
                bad = "torus: INNER and OUTER must be > 0";
            else if (!divisions_ok(x, 3) || !divisions_ok(y, 3))
                snprintf(msg, sizeof msg, "torus: SIDES and RINGS must be 3..%d",
                         LUX_SHAPE_MAX_DIVISIONS);
            break;
        case OP_TEAPOT:
            if (!positive(a))
                bad = "teapot: SIZE must be > 0";
            else if (!divisions_ok(b, 1))
                snprintf(msg, sizeof msg, "teapot: GRID must be 1..%d", LUX_SHAPE_MAX_DIVISIONS);
            break;
        default:
            break;
        }
        if (bad || msg[0]) {
            at[0] = '\0';
            if (c->frame_mask)
                snprintf(at, sizeof at, " (frame %d)", frame);
            errf(err, err_size, s->name, c->line, "%s%s", bad ? bad : msg, at);
            return -1;
        }
    }
    return 0;
}

/* A shape's division count as a long for the estimate: NaN, negative and huge values cannot be
 * converted as they are (undefined behaviour); the checker refuses them anyway. */
static long count_of(float v)
{
    if (!(v >= 0.0f)) return 0;
    if (v > 1e6f) return 1000000L;
    return (long)v;
}

/* What command c draws at `frame`: its triangles, and a bound on the vertices of its array draw
 * (a shape's grid of (slices + 1) x (stacks + 1) vertices at most, shared ones being merged, with
 * the cone's and the cylinder's caps; begin/end draws no array) */
static void cmd_size(const lux_scene *s, const cmd *c, int frame, long *tris, long *verts)
{
    long b = c->n > 1 ? count_of(val(c, 1, frame)) : 0;
    long x = c->n > 2 ? count_of(val(c, 2, frame)) : 0, y = c->n > 3 ? count_of(val(c, 3, frame)) : 0;
    *tris = *verts = 0;
    switch (c->op) {
    case OP_BEGIN: *tris = c->tris; break;
    case OP_OBJ: *tris = s->meshes[c->mesh]->triangle_count; *verts = s->meshes[c->mesh]->vertex_count; break;
    case OP_SPHERE: *tris = 2 * b * (x - 1); *verts = (b + 1) * (x + 1); break;
    case OP_CUBE: *tris = 12; *verts = 24; break;
    case OP_CONE: *tris = 2 * x * y; *verts = (x + 1) * (y + 1) + x + 2; break;
    case OP_CYLINDER: *tris = 2 * x * (y + 1); *verts = (x + 1) * (y + 1) + 2 * (x + 2); break;
    case OP_TORUS: *tris = 2 * x * y; *verts = (x + 1) * (y + 1); break;
    case OP_TEAPOT: *tris = 64 * b * b; *verts = 32 * (b + 1) * (b + 1); break;
    default: break;
    }
}

long lux_scene_triangles(const lux_scene *s, int frame)
{
    long total = 0, t, v;
    for (int k = 0; s && k < s->count; k++) {
        cmd_size(s, &s->cmds[k], frame, &t, &v);
        total += t;
    }
    return total;
}

long lux_scene_largest_draw(const lux_scene *s, int frame)
{
    long most = 0, t, v;
    for (int k = 0; s && k < s->count; k++) {
        cmd_size(s, &s->cmds[k], frame, &t, &v);
        most = v > most ? v : most;
    }
    return most;
}

/* ------------------------------------------------------------------------------------------- */

/* Shapes go through a sink that forwards to lux and remembers the last normal, so that `obj`
 * can restore the current normal whatever came before it. */
typedef struct tracking_sink {
    lux_shape_sink lux;
    float normal[3];
} tracking_sink;

static void ts_begin(void *u, unsigned mode)
{
    tracking_sink *t = (tracking_sink *)u;
    t->lux.begin(t->lux.user, mode);
}
static void ts_normal(void *u, float x, float y, float z)
{
    tracking_sink *t = (tracking_sink *)u;
    t->normal[0] = x, t->normal[1] = y, t->normal[2] = z;
    t->lux.normal(t->lux.user, x, y, z);
}
static void ts_vertex(void *u, float x, float y, float z)
{
    tracking_sink *t = (tracking_sink *)u;
    t->lux.vertex(t->lux.user, x, y, z);
}
static void ts_end(void *u)
{
    tracking_sink *t = (tracking_sink *)u;
    t->lux.end(t->lux.user);
}

static void color4(float out[4], const cmd *c, int first, int frame)
{
    int i;
    for (i = 0; i < 3; i++)
        out[i] = val(c, first + i, frame);
    out[3] = c->n > first + 3 ? val(c, first + 3, frame) : 1.0f;
}

/* A shape whose arguments do not use `frame` is built once, kept in the scene and drawn from there
 * every frame. Returns 1 when it drew (or failed: *rc) that way, 0 to build it as usual. */
static int cached_shape(const lux_scene *s, int k, const cmd *c, lux_context *ctx, float normal[3], int *rc)
{
    if (c->frame_mask || !s->shapes) return 0;
    lux_shape_batch *b = s->shapes[k];
    if (!b) {
        lux_shape_batch *nb = lux_shape_batch_create(ctx);
        if (!nb) return 0;
        lux_shape_sink sink = lux_shape_sink_batch(nb);
        const float *v = c->v;
        switch (c->op) {
        case OP_SPHERE: *rc = lux_shape_sphere(&sink, v[0], (int)v[1], (int)v[2]); break;
        case OP_CUBE: *rc = lux_shape_cube(&sink, v[0]); break;
        case OP_CONE: *rc = lux_shape_cone(&sink, v[0], v[1], (int)v[2], (int)v[3]); break;
        case OP_CYLINDER: *rc = lux_shape_cylinder(&sink, v[0], v[1], (int)v[2], (int)v[3]); break;
        case OP_TORUS: *rc = lux_shape_torus(&sink, v[0], v[1], (int)v[2], (int)v[3]); break;
        default: *rc = lux_shape_teapot(&sink, v[0], (int)v[1]); break;
        }
        if (*rc != 0) { lux_shape_batch_destroy(nb); return 0; } /* let the usual path report it */
        s->shapes[k] = b = nb;
    }
    *rc = lux_shape_batch_draw_kept(b, ctx);
    lux_shape_batch_last_normal(b, normal);
    lux_normal3f(ctx, normal[0], normal[1], normal[2]);
    return 1;
}

/* Shapes are collected whole by a batching sink and drawn as one multi-draw (each vertex lit once,
 * in parallel on the context's job runner); the bytes are those of immediate mode. */
static int render(const lux_scene *s, lux_context *ctx, int frame, char *err, size_t err_size,
                  lux_shape_batch *batch)
{
    const lux_desc *desc;
    float color[4] = {1, 1, 1, 1}, normal[3] = {0, 0, 1}, v[MAX_NUMS];
    tracking_sink track;
    lux_shape_sink sink;
    int k, in_begin = 0;
    lux_enum e;

    if (!s || !ctx) {
        errf(err, err_size, s ? s->name : "(scene)", 0, "lux_scene_render: null argument");
        return -1;
    }
    desc = lux_get_desc(ctx);
    track.lux = batch ? lux_shape_sink_batch(batch) : lux_shape_sink_lux(ctx);
    /* the shape cache is the scene's own memory, not its contents: renders of one scene are
     * sequential (lux-render, the tests), so filling it here is safe */
    if (batch && !s->shapes && s->count > 0) ((lux_scene *)s)->shapes = calloc((size_t)s->count, sizeof *s->shapes);
    sink.user = &track;
    sink.begin = ts_begin;
    sink.normal = ts_normal;
    sink.vertex = ts_vertex;
    sink.end = ts_end;

    lux_viewport(ctx, 0, 0, desc->width, desc->height);
    lux_clear_color(ctx, 0, 0, 0, 1);
    lux_clear_depth(ctx, 1);
    lux_clear(ctx, LUX_COLOR_BUFFER_BIT | LUX_DEPTH_BUFFER_BIT);
    lux_clear_color(ctx, 0, 0, 0, 0);
    e = lux_get_error(ctx);
    if (e != LUX_NO_ERROR) {
        errf(err, err_size, s->name, 0, "lux error before the first command: %s",
             lux_error_string(e));
        return -1;
    }

    for (k = 0; k < s->count; k++) {
        const cmd *c = &s->cmds[k];
        int i, rc = 0;
        for (i = 0; i < c->n; i++)
            v[i] = val(c, i, frame);
        track.normal[0] = normal[0], track.normal[1] = normal[1], track.normal[2] = normal[2];
        switch (c->op) {
        case OP_SIZE: break;
        case OP_CLEAR_COLOR: {
            float cc[4];
            color4(cc, c, 0, frame);
            lux_clear_color(ctx, cc[0], cc[1], cc[2], cc[3]);
            break;
        }
        case OP_CLEAR: lux_clear(ctx, LUX_COLOR_BUFFER_BIT | LUX_DEPTH_BUFFER_BIT); break;
        case OP_MATRIX_MODE: lux_matrix_mode(ctx, c->e0); break;
        case OP_IDENTITY: lux_load_identity(ctx); break;
        case OP_PUSH: lux_push_matrix(ctx); break;
        case OP_POP: lux_pop_matrix(ctx); break;
        case OP_PERSPECTIVE: lux_perspectivef(ctx, v[0], v[1], v[2], v[3]); break;
        case OP_ORTHO: lux_orthof(ctx, v[0], v[1], v[2], v[3], v[4], v[5]); break;
        case OP_FRUSTUM: lux_frustumf(ctx, v[0], v[1], v[2], v[3], v[4], v[5]); break;
        case OP_LOOKAT:
            lux_look_atf(ctx, v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]);
            break;
        case OP_TRANSLATE: lux_translatef(ctx, v[0], v[1], v[2]); break;
        case OP_ROTATE: lux_rotatef(ctx, v[0], v[1], v[2], v[3]); break;
        case OP_SCALE: lux_scalef(ctx, v[0], v[1], v[2]); break;
        case OP_ENABLE: lux_enable(ctx, c->e0); break;
        case OP_DISABLE: lux_disable(ctx, c->e0); break;
        case OP_SHADE_MODEL: lux_shade_model(ctx, c->e0); break;
        case OP_FRONT_FACE: lux_front_face(ctx, c->e0); break;
        case OP_CULL_FACE: lux_cull_face(ctx, c->e0); break;
        case OP_HINT: lux_hint(ctx, c->e0, c->e1); break;
        case OP_LIGHT: {
            lux_enum light = LUX_LIGHT0 + (lux_enum)v[0];
            if (c->e0 == LUX_AMBIENT || c->e0 == LUX_DIFFUSE || c->e0 == LUX_SPECULAR) {
                float lc[4];
                color4(lc, c, 1, frame);
                lux_lightfv(ctx, light, c->e0, lc);
            } else if (c->e0 == LUX_POSITION || c->e0 == LUX_SPOT_DIRECTION) {
                lux_lightfv(ctx, light, c->e0, v + 1);
            } else {
                lux_lightf(ctx, light, c->e0, v[1]);
            }
            break;
        }
        case OP_LIGHT_MODEL:
            if (c->e0 == LUX_LIGHT_MODEL_AMBIENT) {
                float mc[4];
                color4(mc, c, 0, frame);
                lux_light_modelfv(ctx, c->e0, mc);
            } else {
                lux_light_modelf(ctx, c->e0, v[0]);
            }
            break;
        case OP_MATERIAL:
            if (c->e1 == LUX_SHININESS) {
                lux_materialf(ctx, c->e0, LUX_SHININESS, v[0]);
            } else {
                float mc[4];
                color4(mc, c, 0, frame);
                lux_materialfv(ctx, c->e0, c->e1, mc);
            }
            break;
        case OP_COLOR_MATERIAL: lux_color_material(ctx, c->e0, c->e1); break;
        case OP_BEGIN:
            lux_begin(ctx, c->e0);
            in_begin = 1;
            break;
        case OP_END:
            lux_end(ctx);
            in_begin = 0;
            break;
        case OP_COLOR:
            color4(color, c, 0, frame);
            lux_color4f(ctx, color[0], color[1], color[2], color[3]);
            break;
        case OP_NORMAL:
            normal[0] = v[0], normal[1] = v[1], normal[2] = v[2];
            lux_normal3f(ctx, v[0], v[1], v[2]);
            break;
        case OP_VERTEX:
            if (c->n == 4)
                lux_vertex4f(ctx, v[0], v[1], v[2], v[3]);
            else
                lux_vertex3f(ctx, v[0], v[1], v[2]);
            break;
        case OP_OBJ:
            lux_obj_draw(ctx, s->meshes[c->mesh], c->obj_flags);
            /* the rule of the format: obj leaves the current colour and normal as they were */
            lux_color4f(ctx, color[0], color[1], color[2], color[3]);
            lux_normal3f(ctx, normal[0], normal[1], normal[2]);
            break;
        case OP_SPHERE: case OP_CUBE: case OP_CONE: case OP_CYLINDER: case OP_TORUS: case OP_TEAPOT:
            if (cached_shape(s, k, c, ctx, normal, &rc)) break;
            switch (c->op) {
        case OP_SPHERE: rc = lux_shape_sphere(&sink, v[0], (int)v[1], (int)v[2]); break;
        case OP_CUBE: rc = lux_shape_cube(&sink, v[0]); break;
        case OP_CONE: rc = lux_shape_cone(&sink, v[0], v[1], (int)v[2], (int)v[3]); break;
        case OP_CYLINDER: rc = lux_shape_cylinder(&sink, v[0], v[1], (int)v[2], (int)v[3]); break;
        case OP_TORUS: rc = lux_shape_torus(&sink, v[0], v[1], (int)v[2], (int)v[3]); break;
        case OP_TEAPOT: rc = lux_shape_teapot(&sink, v[0], (int)v[1]); break;
        default: break;
            }
            break;
        default: break;
        }
        if (c->op >= OP_SPHERE && c->op <= OP_TEAPOT && !(s->shapes && s->shapes[k])) {
            normal[0] = track.normal[0], normal[1] = track.normal[1], normal[2] = track.normal[2];
            if (batch) {
                if (rc == 0 && lux_shape_batch_draw(batch) != 0) {
                    errf(err, err_size, s->name, c->line, "%s: out of memory", op_info[c->op].name);
                    return -1;
                }
                /* as after the shape's last glNormal in immediate mode */
                lux_normal3f(ctx, normal[0], normal[1], normal[2]);
            }
            if (rc != 0) {
                errf(err, err_size, s->name, c->line, "%s: the shape refused its arguments",
                     op_info[c->op].name);
                return -1;
            }
        }
        /* lux_get_error inside begin/end would itself be an error, as in GL: check at `end` */
        if (!in_begin && (e = lux_get_error(ctx)) != LUX_NO_ERROR) {
            /* on a fixed-point context the usual cause: a value beyond S15.16 (lux.h) */
            int fixed = lux_get_desc(ctx) && lux_get_desc(ctx)->numeric == LUX_FIXED;
            errf(err, err_size, s->name, c->line, "'%s' failed in lux: %s%s", op_info[c->op].name,
                 lux_error_string(e),
                 fixed && e == LUX_INVALID_VALUE ? " (on a fixed-point context every value must also lie within -32768..32767)" : "");
            return -1;
        }
    }
    return 0;
}

int lux_scene_render(const lux_scene *s, lux_context *ctx, int frame, char *err, size_t err_size)
{
    lux_shape_batch *batch = ctx ? lux_shape_batch_create(ctx) : NULL; /* NULL: immediate mode */
    int rc = render(s, ctx, frame, err, err_size, batch);
    lux_shape_batch_destroy(batch);
    return rc;
}
