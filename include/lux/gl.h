/* lux/gl.h: the classic OpenGL 1.x names over a "current" lux context, for porting old GL code.
 *
 *   #include <lux/gl.h>                       // instead of <GL/gl.h> and <GL/glu.h>
 *   lux_init(&ctx, mem, sizeof mem, &desc);
 *   luxgl_make_current(ctx);
 *   glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
 *   glBegin(GL_TRIANGLES); glNormal3f(0, 0, 1); glVertex3f(...); ... glEnd();
 *   glFinish();                               // lux_finish: renders (deferred modes) and flushes
 *   // link: pkg-config --libs lux-gl (installed), or build/liblux_gl.a build/liblux.a -lm
 *
 * THE ONE PIECE OF GLOBAL STATE IN LUX
 *   GL calls name no context, so this header keeps one: luxgl_make_current() stores a pointer in
 *   extra/gl/lux_gl.c, and every gl* function below is a static inline wrapper that passes it to
 *   the lux_* call of the same meaning. Nothing else in lux has global state. The pointer is one
 *   per program, not per thread: use one thread for GL-style calls, or use the lux_* API, which
 *   takes the context explicitly. With no current context (NULL) every call does nothing and
 *   glGetError returns GL_INVALID_OPERATION.
 *
 * WHAT IS THERE
 *   The GL_* names for every LUX_* value (the values are GL's, so each is the LUX_* macro), the GL
 *   scalar types, and the calls lux implements: enables, lights, light model, materials, colour
 *   material, immediate mode, matrices (with gluPerspective and gluLookAt), viewport, clearing,
 *   shading, culling, depth, errors, glFlush/glFinish, vertex arrays. Double-precision variants
 *   (glTranslated, glFrustum, ...) convert to float. The OpenGL ES 1.1 fixed-point calls (glLightx,
 *   glTranslatex, ...) go to lux's fixed entry points. Anything else (textures, lines, points,
 *   blending, glut) is not declared, so code using it fails to compile rather than misbehave.
 *
 * DIFFERENCES FROM GL
 *   - glFlush and glFinish both call lux_finish(), which in lux's deferred modes renders the
 *     recorded frame and starts a new one: call one of them once per frame, at its end.
 *   - Integer colours (glLightiv, glMaterialiv, glLightModeliv) map linearly as GL says: the full
 *     int range to [-1, 1], c = (2i + 1) / (2^32 - 1). Other integer parameters convert directly.
 *   - In a LUX_NO_FLOAT build only the fixed-point (x) and integer calls exist.
 */
#ifndef LUX_GL_H
#define LUX_GL_H

#if defined(__gl_h_) || defined(__GL_H__) || defined(GL_VERSION_1_1)
#error "lux/gl.h replaces <GL/gl.h>: include only one of them"
#endif

#include "lux/lux.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---------------------------------------------------------------------------------------------
 * The current context (extra/gl/lux_gl.c, build/liblux_gl.a)
 * ------------------------------------------------------------------------------------------- */
void luxgl_make_current(lux_context *ctx);  /* NULL: no current context */
lux_context *luxgl_current(void);

/* ---------------------------------------------------------------------------------------------
 * Types
 * ------------------------------------------------------------------------------------------- */
typedef unsigned int GLenum;
typedef unsigned char GLboolean;
typedef unsigned int GLbitfield;
typedef void GLvoid;
typedef signed char GLbyte;
typedef short GLshort;
typedef int GLint;
typedef int GLsizei;
typedef unsigned char GLubyte;
typedef unsigned short GLushort;
typedef unsigned int GLuint;
typedef float GLfloat;
typedef float GLclampf;
typedef double GLdouble;
typedef double GLclampd;
typedef lux_fixed GLfixed;
typedef lux_fixed GLclampx;

/* ---------------------------------------------------------------------------------------------
 * Enumerations: GL's names for lux's values
 * ------------------------------------------------------------------------------------------- */
#define GL_FALSE 0
#define GL_TRUE 1

#define GL_NO_ERROR LUX_NO_ERROR
#define GL_INVALID_ENUM LUX_INVALID_ENUM
#define GL_INVALID_VALUE LUX_INVALID_VALUE
#define GL_INVALID_OPERATION LUX_INVALID_OPERATION
#define GL_STACK_OVERFLOW LUX_STACK_OVERFLOW
#define GL_STACK_UNDERFLOW LUX_STACK_UNDERFLOW
#define GL_OUT_OF_MEMORY LUX_OUT_OF_MEMORY

#define GL_TRIANGLES LUX_TRIANGLES
#define GL_TRIANGLE_STRIP LUX_TRIANGLE_STRIP
#define GL_TRIANGLE_FAN LUX_TRIANGLE_FAN
#define GL_QUADS LUX_QUADS
#define GL_QUAD_STRIP LUX_QUAD_STRIP
#define GL_POLYGON LUX_POLYGON

#define GL_CULL_FACE LUX_CULL_FACE
#define GL_LIGHTING LUX_LIGHTING
#define GL_COLOR_MATERIAL LUX_COLOR_MATERIAL
#define GL_DEPTH_TEST LUX_DEPTH_TEST
#define GL_NORMALIZE LUX_NORMALIZE
#define GL_DITHER LUX_DITHER
#define GL_RESCALE_NORMAL LUX_RESCALE_NORMAL
#define GL_LIGHT0 (LUX_LIGHT0 + 0)
#define GL_LIGHT1 (LUX_LIGHT0 + 1)
#define GL_LIGHT2 (LUX_LIGHT0 + 2)
#define GL_LIGHT3 (LUX_LIGHT0 + 3)
#define GL_LIGHT4 (LUX_LIGHT0 + 4)
#define GL_LIGHT5 (LUX_LIGHT0 + 5)
#define GL_LIGHT6 (LUX_LIGHT0 + 6)
#define GL_LIGHT7 (LUX_LIGHT0 + 7)
#define GL_MAX_LIGHTS_VALUE LUX_MAX_LIGHTS /* lux: the number itself (GL_MAX_LIGHTS is a query) */

#define GL_VERTEX_ARRAY LUX_VERTEX_ARRAY
#define GL_NORMAL_ARRAY LUX_NORMAL_ARRAY
#define GL_COLOR_ARRAY LUX_COLOR_ARRAY

#define GL_UNSIGNED_BYTE LUX_UNSIGNED_BYTE
#define GL_UNSIGNED_SHORT LUX_UNSIGNED_SHORT
#define GL_UNSIGNED_INT LUX_UNSIGNED_INT
#define GL_FLOAT LUX_FLOAT_TYPE
#define GL_FIXED LUX_FIXED_TYPE

#define GL_FRONT LUX_FRONT
#define GL_BACK LUX_BACK
#define GL_FRONT_AND_BACK LUX_FRONT_AND_BACK
#define GL_CW LUX_CW
#define GL_CCW LUX_CCW
#define GL_FLAT LUX_FLAT
#define GL_SMOOTH LUX_SMOOTH
#define GL_PERSPECTIVE_CORRECTION_HINT LUX_PERSPECTIVE_CORRECTION_HINT
#define GL_POINT_SMOOTH_HINT LUX_POINT_SMOOTH_HINT
#define GL_LINE_SMOOTH_HINT LUX_LINE_SMOOTH_HINT
#define GL_POLYGON_SMOOTH_HINT LUX_POLYGON_SMOOTH_HINT
#define GL_FOG_HINT LUX_FOG_HINT
#define GL_GENERATE_MIPMAP_HINT LUX_GENERATE_MIPMAP_HINT
#define GL_DONT_CARE LUX_DONT_CARE
#define GL_FASTEST LUX_FASTEST
#define GL_NICEST LUX_NICEST
#define GL_NEVER LUX_NEVER
#define GL_LESS LUX_LESS
#define GL_EQUAL LUX_EQUAL
#define GL_LEQUAL LUX_LEQUAL
#define GL_GREATER LUX_GREATER
#define GL_NOTEQUAL LUX_NOTEQUAL
#define GL_GEQUAL LUX_GEQUAL
#define GL_ALWAYS LUX_ALWAYS

#define GL_MODELVIEW LUX_MODELVIEW
#define GL_PROJECTION LUX_PROJECTION
#define GL_MODELVIEW_MATRIX LUX_MODELVIEW_MATRIX
#define GL_PROJECTION_MATRIX LUX_PROJECTION_MATRIX

#define GL_AMBIENT LUX_AMBIENT
#define GL_DIFFUSE LUX_DIFFUSE
#define GL_SPECULAR LUX_SPECULAR
#define GL_POSITION LUX_POSITION
#define GL_SPOT_DIRECTION LUX_SPOT_DIRECTION
#define GL_SPOT_EXPONENT LUX_SPOT_EXPONENT
#define GL_SPOT_CUTOFF LUX_SPOT_CUTOFF
#define GL_CONSTANT_ATTENUATION LUX_CONSTANT_ATTENUATION
#define GL_LINEAR_ATTENUATION LUX_LINEAR_ATTENUATION
#define GL_QUADRATIC_ATTENUATION LUX_QUADRATIC_ATTENUATION
#define GL_EMISSION LUX_EMISSION
#define GL_SHININESS LUX_SHININESS
#define GL_AMBIENT_AND_DIFFUSE LUX_AMBIENT_AND_DIFFUSE
#define GL_LIGHT_MODEL_LOCAL_VIEWER LUX_LIGHT_MODEL_LOCAL_VIEWER
#define GL_LIGHT_MODEL_TWO_SIDE LUX_LIGHT_MODEL_TWO_SIDE
#define GL_LIGHT_MODEL_AMBIENT LUX_LIGHT_MODEL_AMBIENT

#define GL_DEPTH_BUFFER_BIT LUX_DEPTH_BUFFER_BIT
#define GL_COLOR_BUFFER_BIT LUX_COLOR_BUFFER_BIT

/* ---------------------------------------------------------------------------------------------
 * The wrappers
 * ------------------------------------------------------------------------------------------- */
/* Run `call` (which names the context luxgl_ctx_) if there is a current context. */
#define LUXGL_CALL_(call)                                                                          \
    do {                                                                                           \
        lux_context *luxgl_ctx_ = luxgl_current();                                                 \
        if (luxgl_ctx_)                                                                            \
            call;                                                                                  \
    } while (0)

/* How many values an array parameter has (unknown names: 1, and lux reports GL_INVALID_ENUM). */
static inline int luxgl_count_(GLenum pname)
{
    switch (pname) {
    case GL_AMBIENT: case GL_DIFFUSE: case GL_SPECULAR: case GL_POSITION: case GL_EMISSION:
    case GL_AMBIENT_AND_DIFFUSE: case GL_LIGHT_MODEL_AMBIENT:
        return 4;
    case GL_SPOT_DIRECTION:
        return 3;
    default:
        return 1;
    }
}

static inline int luxgl_is_color_(GLenum pname)
{
    return pname == GL_AMBIENT || pname == GL_DIFFUSE || pname == GL_SPECULAR ||
           pname == GL_EMISSION || pname == GL_AMBIENT_AND_DIFFUSE ||
           pname == GL_LIGHT_MODEL_AMBIENT;
}

/* An integer parameter as S15.16, converted directly (saturated to the S15.16 range). */
static inline lux_fixed luxgl_int_to_fixed_(GLint i)
{
    return i > 32767 ? INT32_MAX : i < -32768 ? INT32_MIN : (lux_fixed)(i * 65536);
}

/* Integer array parameters as S15.16: colours by GL's linear map of the int range to [-1, 1],
 * (2i + 1) / (2^32 - 1), the others converted directly. */
static inline void luxgl_ints_to_fixed_(GLenum pname, const GLint *in, lux_fixed out[4])
{
    int i, n = luxgl_count_(pname), color = luxgl_is_color_(pname);
    for (i = 0; i < n; i++)
        out[i] = color ? (lux_fixed)(((int64_t)in[i] * 2 + 1) * 65536 / (int64_t)0xFFFFFFFF)
                       : luxgl_int_to_fixed_(in[i]);
}

static inline void glEnable(GLenum cap) { LUXGL_CALL_(lux_enable(luxgl_ctx_, cap)); }
static inline void glDisable(GLenum cap) { LUXGL_CALL_(lux_disable(luxgl_ctx_, cap)); }
static inline GLboolean glIsEnabled(GLenum cap)
{
    lux_context *ctx = luxgl_current();
    return (GLboolean)(ctx && lux_is_enabled(ctx, cap) ? GL_TRUE : GL_FALSE);
}
static inline GLenum glGetError(void)
{
    lux_context *ctx = luxgl_current();
    return ctx ? lux_get_error(ctx) : (GLenum)GL_INVALID_OPERATION;
}
static inline void glFlush(void) { LUXGL_CALL_((void)lux_finish(luxgl_ctx_)); }
static inline void glFinish(void) { LUXGL_CALL_((void)lux_finish(luxgl_ctx_)); }

static inline void glViewport(GLint x, GLint y, GLsizei width, GLsizei height)
{
    LUXGL_CALL_(lux_viewport(luxgl_ctx_, x, y, width, height));
}
static inline void glClear(GLbitfield mask) { LUXGL_CALL_(lux_clear(luxgl_ctx_, mask)); }
static inline void glShadeModel(GLenum mode) { LUXGL_CALL_(lux_shade_model(luxgl_ctx_, mode)); }
static inline void glHint(GLenum target, GLenum mode) { LUXGL_CALL_(lux_hint(luxgl_ctx_, target, mode)); }
static inline void glFrontFace(GLenum mode) { LUXGL_CALL_(lux_front_face(luxgl_ctx_, mode)); }
static inline void glCullFace(GLenum mode) { LUXGL_CALL_(lux_cull_face(luxgl_ctx_, mode)); }
static inline void glDepthFunc(GLenum func) { LUXGL_CALL_(lux_depth_func(luxgl_ctx_, func)); }
static inline void glDepthMask(GLboolean flag)
{
    LUXGL_CALL_(lux_depth_mask(luxgl_ctx_, flag != GL_FALSE));
}
static inline void glColorMaterial(GLenum face, GLenum mode)
{
    LUXGL_CALL_(lux_color_material(luxgl_ctx_, face, mode));
}

/* matrices */
static inline void glMatrixMode(GLenum mode) { LUXGL_CALL_(lux_matrix_mode(luxgl_ctx_, mode)); }
static inline void glLoadIdentity(void) { LUXGL_CALL_(lux_load_identity(luxgl_ctx_)); }
static inline void glPushMatrix(void) { LUXGL_CALL_(lux_push_matrix(luxgl_ctx_)); }
static inline void glPopMatrix(void) { LUXGL_CALL_(lux_pop_matrix(luxgl_ctx_)); }

/* lights, light model, materials: integer and fixed forms */
static inline void glLightx(GLenum light, GLenum pname, GLfixed param)
{
    LUXGL_CALL_(lux_lightx(luxgl_ctx_, light, pname, param));
}
static inline void glLightxv(GLenum light, GLenum pname, const GLfixed *params)
{
    LUXGL_CALL_(lux_lightxv(luxgl_ctx_, light, pname, params));
}
static inline void glLighti(GLenum light, GLenum pname, GLint param)
{
    LUXGL_CALL_(lux_lightx(luxgl_ctx_, light, pname, luxgl_int_to_fixed_(param)));
}
static inline void glLightiv(GLenum light, GLenum pname, const GLint *params)
{
    lux_fixed v[4] = {0, 0, 0, 0};
    if (!params)
        return;
    luxgl_ints_to_fixed_(pname, params, v);
    LUXGL_CALL_(lux_lightxv(luxgl_ctx_, light, pname, v));
}
static inline void glLightModelx(GLenum pname, GLfixed param)
{
    LUXGL_CALL_(lux_light_modelx(luxgl_ctx_, pname, param));
}
static inline void glLightModelxv(GLenum pname, const GLfixed *params)
{
    LUXGL_CALL_(lux_light_modelxv(luxgl_ctx_, pname, params));
}
static inline void glLightModeli(GLenum pname, GLint param)
{
    LUXGL_CALL_(lux_light_modelx(luxgl_ctx_, pname, luxgl_int_to_fixed_(param)));
}
static inline void glLightModeliv(GLenum pname, const GLint *params)
{
    lux_fixed v[4] = {0, 0, 0, 0};
    if (!params)
        return;
    luxgl_ints_to_fixed_(pname, params, v);
    LUXGL_CALL_(lux_light_modelxv(luxgl_ctx_, pname, v));
}
static inline void glMaterialx(GLenum face, GLenum pname, GLfixed param)
{
    LUXGL_CALL_(lux_materialx(luxgl_ctx_, face, pname, param));
}
static inline void glMaterialxv(GLenum face, GLenum pname, const GLfixed *params)
{
    LUXGL_CALL_(lux_materialxv(luxgl_ctx_, face, pname, params));
}
static inline void glMateriali(GLenum face, GLenum pname, GLint param)
{
    LUXGL_CALL_(lux_materialx(luxgl_ctx_, face, pname, luxgl_int_to_fixed_(param)));
}
static inline void glMaterialiv(GLenum face, GLenum pname, const GLint *params)
{
    lux_fixed v[4] = {0, 0, 0, 0};
    if (!params)
        return;
    luxgl_ints_to_fixed_(pname, params, v);
    LUXGL_CALL_(lux_materialxv(luxgl_ctx_, face, pname, v));
}

/* immediate mode */
static inline void glBegin(GLenum mode) { LUXGL_CALL_(lux_begin(luxgl_ctx_, mode)); }
static inline void glEnd(void) { LUXGL_CALL_(lux_end(luxgl_ctx_)); }
static inline void glColor3ub(GLubyte r, GLubyte g, GLubyte b)
{
    LUXGL_CALL_(lux_color4ub(luxgl_ctx_, r, g, b, 255));
}
static inline void glColor4ub(GLubyte r, GLubyte g, GLubyte b, GLubyte a)
{
    LUXGL_CALL_(lux_color4ub(luxgl_ctx_, r, g, b, a));
}

/* vertex arrays */
static inline void glEnableClientState(GLenum array)
{
    LUXGL_CALL_(lux_enable_client_state(luxgl_ctx_, array));
}
static inline void glDisableClientState(GLenum array)
{
    LUXGL_CALL_(lux_disable_client_state(luxgl_ctx_, array));
}
static inline void glVertexPointer(GLint size, GLenum type, GLsizei stride, const GLvoid *pointer)
{
    LUXGL_CALL_(lux_vertex_pointer(luxgl_ctx_, size, type, stride, pointer));
}
static inline void glNormalPointer(GLenum type, GLsizei stride, const GLvoid *pointer)
{
    LUXGL_CALL_(lux_normal_pointer(luxgl_ctx_, type, stride, pointer));
}
static inline void glColorPointer(GLint size, GLenum type, GLsizei stride, const GLvoid *pointer)
{
    LUXGL_CALL_(lux_color_pointer(luxgl_ctx_, size, type, stride, pointer));
}
static inline void glDrawArrays(GLenum mode, GLint first, GLsizei count)
{
    LUXGL_CALL_(lux_draw_arrays(luxgl_ctx_, mode, first, count));
}
static inline void glDrawElements(GLenum mode, GLsizei count, GLenum type, const GLvoid *indices)
{
    LUXGL_CALL_(lux_draw_elements(luxgl_ctx_, mode, count, type, indices));
}
static inline void glDrawRangeElements(GLenum mode, GLuint start, GLuint end, GLsizei count, GLenum type,
                                       const GLvoid *indices)
{
    LUXGL_CALL_(lux_draw_range_elements(luxgl_ctx_, mode, start, end, count, type, indices));
}

/* OpenGL ES 1.1 fixed-point forms */
static inline void glClearColorx(GLclampx r, GLclampx g, GLclampx b, GLclampx a)
{
    LUXGL_CALL_(lux_clear_colorx(luxgl_ctx_, r, g, b, a));
}
static inline void glClearDepthx(GLclampx depth) { LUXGL_CALL_(lux_clear_depthx(luxgl_ctx_, depth)); }
static inline void glLoadMatrixx(const GLfixed *m) { LUXGL_CALL_(lux_load_matrixx(luxgl_ctx_, m)); }
static inline void glMultMatrixx(const GLfixed *m) { LUXGL_CALL_(lux_mult_matrixx(luxgl_ctx_, m)); }
static inline void glTranslatex(GLfixed x, GLfixed y, GLfixed z)
{
    LUXGL_CALL_(lux_translatex(luxgl_ctx_, x, y, z));
}
static inline void glRotatex(GLfixed angle, GLfixed x, GLfixed y, GLfixed z)
{
    LUXGL_CALL_(lux_rotatex(luxgl_ctx_, angle, x, y, z));
}
static inline void glScalex(GLfixed x, GLfixed y, GLfixed z)
{
    LUXGL_CALL_(lux_scalex(luxgl_ctx_, x, y, z));
}
static inline void glFrustumx(GLfixed l, GLfixed r, GLfixed b, GLfixed t, GLfixed n, GLfixed f)
{
    LUXGL_CALL_(lux_frustumx(luxgl_ctx_, l, r, b, t, n, f));
}
static inline void glOrthox(GLfixed l, GLfixed r, GLfixed b, GLfixed t, GLfixed n, GLfixed f)
{
    LUXGL_CALL_(lux_orthox(luxgl_ctx_, l, r, b, t, n, f));
}
static inline void glNormal3x(GLfixed x, GLfixed y, GLfixed z)
{
    LUXGL_CALL_(lux_normal3x(luxgl_ctx_, x, y, z));
}
static inline void glColor4x(GLfixed r, GLfixed g, GLfixed b, GLfixed a)
{
    LUXGL_CALL_(lux_color4x(luxgl_ctx_, r, g, b, a));
}

#ifndef LUX_NO_FLOAT
/* float and double forms */
static inline void glClearColor(GLclampf r, GLclampf g, GLclampf b, GLclampf a)
{
    LUXGL_CALL_(lux_clear_color(luxgl_ctx_, r, g, b, a));
}
static inline void glClearDepth(GLclampd depth)
{
    LUXGL_CALL_(lux_clear_depth(luxgl_ctx_, (float)depth));
}
static inline void glClearDepthf(GLclampf depth) { LUXGL_CALL_(lux_clear_depth(luxgl_ctx_, depth)); }

static inline void glLoadMatrixf(const GLfloat *m) { LUXGL_CALL_(lux_load_matrixf(luxgl_ctx_, m)); }
static inline void glMultMatrixf(const GLfloat *m) { LUXGL_CALL_(lux_mult_matrixf(luxgl_ctx_, m)); }
static inline void glLoadMatrixd(const GLdouble *m)
{
    float f[16];
    int i;
    if (!m)
        return;
    for (i = 0; i < 16; i++)
        f[i] = (float)m[i];
    LUXGL_CALL_(lux_load_matrixf(luxgl_ctx_, f));
}
static inline void glMultMatrixd(const GLdouble *m)
{
    float f[16];
    int i;
    if (!m)
        return;
    for (i = 0; i < 16; i++)
        f[i] = (float)m[i];
    LUXGL_CALL_(lux_mult_matrixf(luxgl_ctx_, f));
}
static inline void glTranslatef(GLfloat x, GLfloat y, GLfloat z)
{
    LUXGL_CALL_(lux_translatef(luxgl_ctx_, x, y, z));
}
static inline void glTranslated(GLdouble x, GLdouble y, GLdouble z)
{
    LUXGL_CALL_(lux_translatef(luxgl_ctx_, (float)x, (float)y, (float)z));
}
static inline void glRotatef(GLfloat angle, GLfloat x, GLfloat y, GLfloat z)
{
    LUXGL_CALL_(lux_rotatef(luxgl_ctx_, angle, x, y, z));
}
static inline void glRotated(GLdouble angle, GLdouble x, GLdouble y, GLdouble z)
{
    LUXGL_CALL_(lux_rotatef(luxgl_ctx_, (float)angle, (float)x, (float)y, (float)z));
}
static inline void glScalef(GLfloat x, GLfloat y, GLfloat z)
{
    LUXGL_CALL_(lux_scalef(luxgl_ctx_, x, y, z));
}
static inline void glScaled(GLdouble x, GLdouble y, GLdouble z)
{
    LUXGL_CALL_(lux_scalef(luxgl_ctx_, (float)x, (float)y, (float)z));
}
static inline void glFrustum(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f)
{
    LUXGL_CALL_(lux_frustumf(luxgl_ctx_, (float)l, (float)r, (float)b, (float)t, (float)n, (float)f));
}
static inline void glOrtho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f)
{
    LUXGL_CALL_(lux_orthof(luxgl_ctx_, (float)l, (float)r, (float)b, (float)t, (float)n, (float)f));
}
/* <GL/glu.h>'s two matrix helpers */
static inline void gluPerspective(GLdouble fovy, GLdouble aspect, GLdouble znear, GLdouble zfar)
{
    LUXGL_CALL_(lux_perspectivef(luxgl_ctx_, (float)fovy, (float)aspect, (float)znear, (float)zfar));
}
static inline void gluLookAt(GLdouble ex, GLdouble ey, GLdouble ez, GLdouble cx, GLdouble cy,
                             GLdouble cz, GLdouble ux, GLdouble uy, GLdouble uz)
{
    LUXGL_CALL_(lux_look_atf(luxgl_ctx_, (float)ex, (float)ey, (float)ez, (float)cx, (float)cy,
                             (float)cz, (float)ux, (float)uy, (float)uz));
}
static inline void glGetFloatv(GLenum pname, GLfloat *params) /* the two matrices only */
{
    LUXGL_CALL_(lux_get_matrixf(luxgl_ctx_, pname, params));
}

static inline void glLightf(GLenum light, GLenum pname, GLfloat param)
{
    LUXGL_CALL_(lux_lightf(luxgl_ctx_, light, pname, param));
}
static inline void glLightfv(GLenum light, GLenum pname, const GLfloat *params)
{
    LUXGL_CALL_(lux_lightfv(luxgl_ctx_, light, pname, params));
}
static inline void glGetLightfv(GLenum light, GLenum pname, GLfloat *params)
{
    LUXGL_CALL_(lux_get_lightfv(luxgl_ctx_, light, pname, params));
}
static inline void glLightModelf(GLenum pname, GLfloat param)
{
    LUXGL_CALL_(lux_light_modelf(luxgl_ctx_, pname, param));
}
static inline void glLightModelfv(GLenum pname, const GLfloat *params)
{
    LUXGL_CALL_(lux_light_modelfv(luxgl_ctx_, pname, params));
}
static inline void glMaterialf(GLenum face, GLenum pname, GLfloat param)
{
    LUXGL_CALL_(lux_materialf(luxgl_ctx_, face, pname, param));
}
static inline void glMaterialfv(GLenum face, GLenum pname, const GLfloat *params)
{
    LUXGL_CALL_(lux_materialfv(luxgl_ctx_, face, pname, params));
}
static inline void glGetMaterialfv(GLenum face, GLenum pname, GLfloat *params)
{
    LUXGL_CALL_(lux_get_materialfv(luxgl_ctx_, face, pname, params));
}

static inline void glNormal3f(GLfloat x, GLfloat y, GLfloat z)
{
    LUXGL_CALL_(lux_normal3f(luxgl_ctx_, x, y, z));
}
static inline void glNormal3d(GLdouble x, GLdouble y, GLdouble z)
{
    LUXGL_CALL_(lux_normal3f(luxgl_ctx_, (float)x, (float)y, (float)z));
}
static inline void glNormal3fv(const GLfloat *v) { LUXGL_CALL_(lux_normal3fv(luxgl_ctx_, v)); }
static inline void glColor3f(GLfloat r, GLfloat g, GLfloat b)
{
    LUXGL_CALL_(lux_color3f(luxgl_ctx_, r, g, b));
}
static inline void glColor4f(GLfloat r, GLfloat g, GLfloat b, GLfloat a)
{
    LUXGL_CALL_(lux_color4f(luxgl_ctx_, r, g, b, a));
}
static inline void glColor3d(GLdouble r, GLdouble g, GLdouble b)
{
    LUXGL_CALL_(lux_color3f(luxgl_ctx_, (float)r, (float)g, (float)b));
}
static inline void glColor3fv(const GLfloat *c) { LUXGL_CALL_(lux_color3fv(luxgl_ctx_, c)); }
static inline void glColor4fv(const GLfloat *c) { LUXGL_CALL_(lux_color4fv(luxgl_ctx_, c)); }
static inline void glVertex2f(GLfloat x, GLfloat y) { LUXGL_CALL_(lux_vertex2f(luxgl_ctx_, x, y)); }
static inline void glVertex3f(GLfloat x, GLfloat y, GLfloat z)
{
    LUXGL_CALL_(lux_vertex3f(luxgl_ctx_, x, y, z));
}
static inline void glVertex4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w)
{
    LUXGL_CALL_(lux_vertex4f(luxgl_ctx_, x, y, z, w));
}
static inline void glVertex2d(GLdouble x, GLdouble y)
{
    LUXGL_CALL_(lux_vertex2f(luxgl_ctx_, (float)x, (float)y));
}
static inline void glVertex3d(GLdouble x, GLdouble y, GLdouble z)
{
    LUXGL_CALL_(lux_vertex3f(luxgl_ctx_, (float)x, (float)y, (float)z));
}
static inline void glVertex3fv(const GLfloat *v) { LUXGL_CALL_(lux_vertex3fv(luxgl_ctx_, v)); }
static inline void glVertex4fv(const GLfloat *v) { LUXGL_CALL_(lux_vertex4fv(luxgl_ctx_, v)); }
#endif /* LUX_NO_FLOAT */

#ifdef __cplusplus
}
#endif
#endif /* LUX_GL_H */
