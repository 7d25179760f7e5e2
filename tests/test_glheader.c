/* Tests of <lux/gl.h>: a GL 1.x style program renders the same bytes as the same scene in lux_*
 * calls; enum values are GL's; integer parameters convert as GL says; no current context is safe. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "lux/gl.h"

#define W 64
#define H 48

typedef struct target {
    lux_context *ctx;
    void *mem;
    uint8_t color[W * H * 4];
    uint32_t depth[W * H];
} target;

static target *target_new(void)
{
    lux_desc desc;
    target *t = calloc(1, sizeof *t);
    assert_non_null(t);
    t->mem = malloc(lux_context_size());
    assert_non_null(t->mem);
    memset(&desc, 0, sizeof desc);
    desc.width = W;
    desc.height = H;
    desc.numeric = LUX_FLOAT;
    desc.format = LUX_RGBA8888;
    desc.color = t->color;
    desc.depth_format = LUX_DEPTH32;
    desc.depth = t->depth;
    assert_int_equal(lux_init(&t->ctx, t->mem, lux_context_size(), &desc), LUX_OK);
    return t;
}

static void target_free(target *t)
{
    free(t->mem);
    free(t);
}

/* Scene data shared by both versions: a quad through vertex arrays and indices. */
static const float quad_v[] = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};
static const float quad_n[] = {0, 0, 1, 0, 0, 1, 0.6f, 0, 0.8f, 0, 0.6f, 0.8f};
static const uint8_t quad_c[] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 0, 255};
static const uint16_t quad_i[] = {0, 1, 2, 0, 2, 3};

/* The scene as a classic GL program. `shininess` lets a test change one thing. */
static void scene_gl(int shininess)
{
    const GLfloat amb[] = {0.1f, 0.1f, 0.1f, 1}, pos0[] = {1, 2, 3, 0};
    const GLint diffuse1[] = {1 << 30, 1 << 29, INT32_MAX, INT32_MAX}; /* 0.5, 0.25, 1, 1 */
    const GLint pos1[] = {-2, 1, 2, 1};
    const GLfloat red[] = {0.9f, 0.2f, 0.1f, 1}, white[] = {1, 1, 1, 1};
    glClearColor(0.1f, 0.2f, 0.3f, 1);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    glShadeModel(GL_SMOOTH);
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.8, 0.8, -0.6, 0.6, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0, 0.5, 4, 0, 0, 0, 0, 1, 0);
    glEnable(GL_LIGHTING);
    glEnable(GL_NORMALIZE);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos0);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glEnable(GL_LIGHT1);
    glLightiv(GL_LIGHT1, GL_DIFFUSE, diffuse1);
    glLightiv(GL_LIGHT1, GL_POSITION, pos1);
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.1f);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMateriali(GL_FRONT, GL_SHININESS, shininess);

    /* a cube of quads, scaled and turned */
    glPushMatrix();
    glTranslated(-0.9, 0, 0);
    glRotatef(30, 1, 1, 0);
    glScalef(0.6f, 0.6f, 0.6f);
    glBegin(GL_QUADS);
    glNormal3f(0, 0, 1);
    glVertex3f(-1, -1, 1); glVertex3f(1, -1, 1); glVertex3f(1, 1, 1); glVertex3f(-1, 1, 1);
    glNormal3f(1, 0, 0);
    glVertex3f(1, -1, 1); glVertex3f(1, -1, -1); glVertex3f(1, 1, -1); glVertex3f(1, 1, 1);
    glNormal3f(0, 1, 0);
    glVertex3f(-1, 1, 1); glVertex3f(1, 1, 1); glVertex3f(1, 1, -1); glVertex3f(-1, 1, -1);
    glEnd();
    glPopMatrix();

    /* coloured triangles with colour material */
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glPushMatrix();
    glTranslatef(0.9f, 0, 0);
    glRotated(-20, 0, 1, 0);
    glBegin(GL_TRIANGLE_FAN);
    glNormal3f(0, 0, 1);
    glColor3ub(255, 128, 0);
    glVertex2f(0, 0);
    glColor3f(0, 1, 0.5f);
    glVertex3f(0.7f, -0.5f, 0);
    glColor4f(0.2f, 0.3f, 1, 1);
    glVertex4f(0.7f, 0.5f, 0, 1);
    glColor4ub(255, 255, 255, 255);
    glVertex3f(0, 0.8f, 0);
    glEnd();
    glPopMatrix();

    /* vertex arrays */
    glPushMatrix();
    glTranslatef(0, -0.9f, -1);
    glScaled(0.5, 0.3, 0.5);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, quad_v);
    glNormalPointer(GL_FLOAT, 0, quad_n);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, quad_c);
    glDrawRangeElements(GL_TRIANGLES, 0, 3, 6, GL_UNSIGNED_SHORT, quad_i); /* the lux scene: lux_draw_elements */
    glTranslatef(2.5f, 0, 0);
    glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    glPopMatrix();
    glDisable(GL_COLOR_MATERIAL);
    glFinish();
}

/* The same scene in lux_* calls. */
static void scene_lux(lux_context *c, int shininess)
{
    const float amb[] = {0.1f, 0.1f, 0.1f, 1}, pos0[] = {1, 2, 3, 0};
    const lux_fixed diffuse1[] = {LUX_FIXED_ONE / 2, LUX_FIXED_ONE / 4, LUX_FIXED_ONE, LUX_FIXED_ONE};
    const lux_fixed pos1[] = {LUX_FX(-2), LUX_FX(1), LUX_FX(2), LUX_FX(1)};
    const float red[] = {0.9f, 0.2f, 0.1f, 1}, white[] = {1, 1, 1, 1};
    lux_clear_color(c, 0.1f, 0.2f, 0.3f, 1);
    lux_clear_depth(c, 1.0f);
    lux_clear(c, LUX_COLOR_BUFFER_BIT | LUX_DEPTH_BUFFER_BIT);
    lux_enable(c, LUX_DEPTH_TEST);
    lux_depth_func(c, LUX_LEQUAL);
    lux_enable(c, LUX_CULL_FACE);
    lux_cull_face(c, LUX_BACK);
    lux_front_face(c, LUX_CCW);
    lux_shade_model(c, LUX_SMOOTH);
    lux_viewport(c, 0, 0, W, H);
    lux_matrix_mode(c, LUX_PROJECTION);
    lux_load_identity(c);
    lux_frustumf(c, -0.8f, 0.8f, -0.6f, 0.6f, 1, 10);
    lux_matrix_mode(c, LUX_MODELVIEW);
    lux_load_identity(c);
    lux_look_atf(c, 0, 0.5f, 4, 0, 0, 0, 0, 1, 0);
    lux_enable(c, LUX_LIGHTING);
    lux_enable(c, LUX_NORMALIZE);
    lux_light_modelfv(c, LUX_LIGHT_MODEL_AMBIENT, amb);
    lux_light_modelx(c, LUX_LIGHT_MODEL_LOCAL_VIEWER, LUX_FIXED_ONE);
    lux_enable(c, LUX_LIGHT0);
    lux_lightfv(c, LUX_LIGHT0, LUX_POSITION, pos0);
    lux_lightfv(c, LUX_LIGHT0, LUX_SPECULAR, white);
    lux_enable(c, LUX_LIGHT0 + 1);
    lux_lightxv(c, LUX_LIGHT0 + 1, LUX_DIFFUSE, diffuse1);
    lux_lightxv(c, LUX_LIGHT0 + 1, LUX_POSITION, pos1);
    lux_lightf(c, LUX_LIGHT0 + 1, LUX_LINEAR_ATTENUATION, 0.1f);
    lux_materialfv(c, LUX_FRONT, LUX_AMBIENT_AND_DIFFUSE, red);
    lux_materialfv(c, LUX_FRONT, LUX_SPECULAR, white);
    lux_materialx(c, LUX_FRONT, LUX_SHININESS, shininess * LUX_FIXED_ONE);

    lux_push_matrix(c);
    lux_translatef(c, -0.9f, 0, 0);
    lux_rotatef(c, 30, 1, 1, 0);
    lux_scalef(c, 0.6f, 0.6f, 0.6f);
    lux_begin(c, LUX_QUADS);
    lux_normal3f(c, 0, 0, 1);
    lux_vertex3f(c, -1, -1, 1); lux_vertex3f(c, 1, -1, 1); lux_vertex3f(c, 1, 1, 1); lux_vertex3f(c, -1, 1, 1);
    lux_normal3f(c, 1, 0, 0);
    lux_vertex3f(c, 1, -1, 1); lux_vertex3f(c, 1, -1, -1); lux_vertex3f(c, 1, 1, -1); lux_vertex3f(c, 1, 1, 1);
    lux_normal3f(c, 0, 1, 0);
    lux_vertex3f(c, -1, 1, 1); lux_vertex3f(c, 1, 1, 1); lux_vertex3f(c, 1, 1, -1); lux_vertex3f(c, -1, 1, -1);
    lux_end(c);
    lux_pop_matrix(c);

    lux_enable(c, LUX_COLOR_MATERIAL);
    lux_color_material(c, LUX_FRONT_AND_BACK, LUX_AMBIENT_AND_DIFFUSE);
    lux_push_matrix(c);
    lux_translatef(c, 0.9f, 0, 0);
    lux_rotatef(c, -20, 0, 1, 0);
    lux_begin(c, LUX_TRIANGLE_FAN);
    lux_normal3f(c, 0, 0, 1);
    lux_color4ub(c, 255, 128, 0, 255);
    lux_vertex2f(c, 0, 0);
    lux_color3f(c, 0, 1, 0.5f);
    lux_vertex3f(c, 0.7f, -0.5f, 0);
    lux_color4f(c, 0.2f, 0.3f, 1, 1);
    lux_vertex4f(c, 0.7f, 0.5f, 0, 1);
    lux_color4ub(c, 255, 255, 255, 255);
    lux_vertex3f(c, 0, 0.8f, 0);
    lux_end(c);
    lux_pop_matrix(c);

    lux_push_matrix(c);
    lux_translatef(c, 0, -0.9f, -1);
    lux_scalef(c, 0.5f, 0.3f, 0.5f);
    lux_enable_client_state(c, LUX_VERTEX_ARRAY);
    lux_enable_client_state(c, LUX_NORMAL_ARRAY);
    lux_enable_client_state(c, LUX_COLOR_ARRAY);
    lux_vertex_pointer(c, 3, LUX_FLOAT_TYPE, 0, quad_v);
    lux_normal_pointer(c, LUX_FLOAT_TYPE, 0, quad_n);
    lux_color_pointer(c, 4, LUX_UNSIGNED_BYTE, 0, quad_c);
    lux_draw_elements(c, LUX_TRIANGLES, 6, LUX_UNSIGNED_SHORT, quad_i);
    lux_translatef(c, 2.5f, 0, 0);
    lux_draw_arrays(c, LUX_TRIANGLE_FAN, 0, 4);
    lux_disable_client_state(c, LUX_COLOR_ARRAY);
    lux_disable_client_state(c, LUX_NORMAL_ARRAY);
    lux_disable_client_state(c, LUX_VERTEX_ARRAY);
    lux_pop_matrix(c);
    lux_disable(c, LUX_COLOR_MATERIAL);
    (void)lux_finish(c);
}

static size_t pixels_unlike_background(const uint8_t *rgba)
{
    size_t i, n = 0;
    for (i = 0; i < (size_t)W * H; i++)
        if (memcmp(rgba + 4 * i, rgba, 4) != 0)
            n++;
    return n;
}

static void test_same_bytes(void **state)
{
    target *a = target_new(), *b = target_new(), *d = target_new();
    (void)state;
    luxgl_make_current(a->ctx);
    assert_ptr_equal(luxgl_current(), a->ctx);
    scene_gl(20);
    assert_int_equal(glGetError(), GL_NO_ERROR);
    scene_lux(b->ctx, 20);
    assert_int_equal(lux_get_error(b->ctx), LUX_NO_ERROR);
    /* something was drawn, and every byte agrees */
    assert_true(pixels_unlike_background(a->color) > W * H / 16);
    assert_memory_equal(a->color, b->color, sizeof a->color);
    assert_memory_equal(a->depth, b->depth, sizeof a->depth);
    /* the comparison can fail: one parameter changed changes the bytes */
    luxgl_make_current(d->ctx);
    scene_gl(90);
    assert_true(memcmp(a->color, d->color, sizeof a->color) != 0);
    luxgl_make_current(NULL);
    target_free(a);
    target_free(b);
    target_free(d);
}

/* The values are GL's (OpenGL 1.5 / ES 1.1 headers). */
static void test_enum_values(void **state)
{
    static const struct { unsigned got, want; const char *name; } e[] = {
#define E(name, value) {name, value, #name}
        E(GL_NO_ERROR, 0), E(GL_INVALID_ENUM, 0x0500), E(GL_INVALID_VALUE, 0x0501),
        E(GL_INVALID_OPERATION, 0x0502), E(GL_STACK_OVERFLOW, 0x0503),
        E(GL_STACK_UNDERFLOW, 0x0504), E(GL_OUT_OF_MEMORY, 0x0505),
        E(GL_TRIANGLES, 0x0004), E(GL_TRIANGLE_STRIP, 0x0005), E(GL_TRIANGLE_FAN, 0x0006),
        E(GL_QUADS, 0x0007), E(GL_QUAD_STRIP, 0x0008), E(GL_POLYGON, 0x0009),
        E(GL_CULL_FACE, 0x0B44), E(GL_LIGHTING, 0x0B50), E(GL_COLOR_MATERIAL, 0x0B57),
        E(GL_DEPTH_TEST, 0x0B71), E(GL_NORMALIZE, 0x0BA1), E(GL_DITHER, 0x0BD0),
        E(GL_RESCALE_NORMAL, 0x803A), E(GL_LIGHT0, 0x4000), E(GL_LIGHT1, 0x4001),
        E(GL_LIGHT7, 0x4007), E(GL_VERTEX_ARRAY, 0x8074), E(GL_NORMAL_ARRAY, 0x8075),
        E(GL_COLOR_ARRAY, 0x8076), E(GL_UNSIGNED_BYTE, 0x1401), E(GL_UNSIGNED_SHORT, 0x1403),
        E(GL_UNSIGNED_INT, 0x1405), E(GL_FLOAT, 0x1406), E(GL_FIXED, 0x140C),
        E(GL_FRONT, 0x0404), E(GL_BACK, 0x0405), E(GL_FRONT_AND_BACK, 0x0408), E(GL_CW, 0x0900),
        E(GL_CCW, 0x0901), E(GL_PERSPECTIVE_CORRECTION_HINT, 0x0C50), E(GL_POINT_SMOOTH_HINT, 0x0C51),
        E(GL_LINE_SMOOTH_HINT, 0x0C52), E(GL_POLYGON_SMOOTH_HINT, 0x0C53), E(GL_FOG_HINT, 0x0C54),
        E(GL_GENERATE_MIPMAP_HINT, 0x8192), E(GL_DONT_CARE, 0x1100),
        E(GL_FASTEST, 0x1101), E(GL_NICEST, 0x1102), E(GL_FLAT, 0x1D00), E(GL_SMOOTH, 0x1D01), E(GL_NEVER, 0x0200),
        E(GL_LESS, 0x0201), E(GL_EQUAL, 0x0202), E(GL_LEQUAL, 0x0203), E(GL_GREATER, 0x0204),
        E(GL_NOTEQUAL, 0x0205), E(GL_GEQUAL, 0x0206), E(GL_ALWAYS, 0x0207),
        E(GL_MODELVIEW, 0x1700), E(GL_PROJECTION, 0x1701), E(GL_MODELVIEW_MATRIX, 0x0BA6),
        E(GL_PROJECTION_MATRIX, 0x0BA7), E(GL_AMBIENT, 0x1200), E(GL_DIFFUSE, 0x1201),
        E(GL_SPECULAR, 0x1202), E(GL_POSITION, 0x1203), E(GL_SPOT_DIRECTION, 0x1204),
        E(GL_SPOT_EXPONENT, 0x1205), E(GL_SPOT_CUTOFF, 0x1206),
        E(GL_CONSTANT_ATTENUATION, 0x1207), E(GL_LINEAR_ATTENUATION, 0x1208),
        E(GL_QUADRATIC_ATTENUATION, 0x1209), E(GL_EMISSION, 0x1600), E(GL_SHININESS, 0x1601),
        E(GL_AMBIENT_AND_DIFFUSE, 0x1602), E(GL_LIGHT_MODEL_LOCAL_VIEWER, 0x0B51),
        E(GL_LIGHT_MODEL_TWO_SIDE, 0x0B52), E(GL_LIGHT_MODEL_AMBIENT, 0x0B53),
        E(GL_DEPTH_BUFFER_BIT, 0x00000100), E(GL_COLOR_BUFFER_BIT, 0x00004000),
        E(GL_TRUE, 1), E(GL_FALSE, 0),
#undef E
    };
    size_t i;
    (void)state;
    for (i = 0; i < sizeof e / sizeof e[0]; i++)
        if (e[i].got != e[i].want)
            fail_msg("%s is 0x%x, GL says 0x%x", e[i].name, e[i].got, e[i].want);
    assert_int_equal(sizeof(GLfixed), 4);
    assert_int_equal(sizeof(GLubyte), 1);
}

static void test_state_and_integers(void **state)
{
    target *t = target_new();
    const GLint color[] = {INT32_MAX, 0, INT32_MIN, INT32_MAX};
    const GLint pos[] = {1, -2, 3, 0};
    const GLint mat[] = {INT32_MAX / 2, 0, 0, INT32_MAX};
    GLfloat got[4], m[16];
    (void)state;
    luxgl_make_current(t->ctx);
    assert_true(glIsEnabled(GL_LIGHTING) == GL_FALSE);
    glEnable(GL_LIGHTING);
    assert_true(glIsEnabled(GL_LIGHTING) == GL_TRUE);
    glDisable(GL_LIGHTING);
    assert_true(glIsEnabled(GL_LIGHTING) == GL_FALSE);
    /* integer colours map the int range onto [-1, 1]; positions convert directly */
    glLightiv(GL_LIGHT2, GL_DIFFUSE, color);
    glGetLightfv(GL_LIGHT2, GL_DIFFUSE, got);
    assert_true(fabsf(got[0] - 1) < 1e-4f && fabsf(got[1]) < 1e-4f && fabsf(got[2] + 1) < 1e-4f);
    glLightiv(GL_LIGHT2, GL_POSITION, pos);
    glGetLightfv(GL_LIGHT2, GL_POSITION, got);
    assert_true(got[0] == 1 && got[1] == -2 && got[2] == 3 && got[3] == 0);
    glLighti(GL_LIGHT2, GL_SPOT_CUTOFF, 45);
    glGetLightfv(GL_LIGHT2, GL_SPOT_CUTOFF, got);
    assert_true(got[0] == 45);
    glMaterialiv(GL_FRONT, GL_DIFFUSE, mat);
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, got);
    assert_true(fabsf(got[0] - 0.5f) < 1e-4f);
    glMateriali(GL_FRONT, GL_SHININESS, 51);
    glGetMaterialfv(GL_FRONT, GL_SHININESS, got);
    assert_true(got[0] == 51);
    assert_int_equal(glGetError(), GL_NO_ERROR);
    /* matrices, double forms */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslated(1, 2, 3);
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    assert_true(m[12] == 1 && m[13] == 2 && m[14] == 3);
    {
        const GLdouble d[16] = {2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1};
        glLoadMatrixd(d);
        glMultMatrixd(d);
        glGetFloatv(GL_MODELVIEW_MATRIX, m);
        assert_true(m[0] == 4 && m[5] == 4 && m[10] == 4 && m[15] == 1);
    }
    /* errors pass through and stick until read, as in GL */
    glEnable(0x1234);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 500);
    assert_int_equal(glGetError(), GL_INVALID_ENUM);
    assert_int_equal(glGetError(), GL_NO_ERROR);
    glPopMatrix();
    assert_int_equal(glGetError(), GL_STACK_UNDERFLOW);
    luxgl_make_current(NULL);
    target_free(t);
}

static void test_no_current_context(void **state)
{
    (void)state;
    luxgl_make_current(NULL);
    assert_null(luxgl_current());
    /* every call is a no-op; glGetError says why nothing happens */
    glEnable(GL_LIGHTING);
    glBegin(GL_TRIANGLES);
    glVertex3f(0, 0, 0);
    glEnd();
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    assert_true(glIsEnabled(GL_LIGHTING) == GL_FALSE);
    assert_int_equal(glGetError(), GL_INVALID_OPERATION);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_same_bytes),
        cmocka_unit_test(test_enum_values),
        cmocka_unit_test(test_state_and_integers),
        cmocka_unit_test(test_no_current_context),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
