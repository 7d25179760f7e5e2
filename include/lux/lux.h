/* lux 0.1.0: the OpenGL 1.x fixed-function lighting pipeline, in float and in fixed point.
 *
 * A C99 software rasteriser small and strict enough to link into a microcontroller: no global state,
 * no malloc, every byte supplied by the caller; vertices lit per vertex by the GL 1.x lighting
 * equation, Gouraud- or flat-shaded, depth-tested, written straight into the pixel format of the
 * caller's display.
 *
 * GUIDE
 *   1. Fill a zero-initialised lux_desc: width, height and the colour buffer are required; every other
 *      field has a default, written beside it.
 *   2. Give lux the context's storage: lux_context_size() bytes (or more), aligned to 8.
 *        static unsigned char mem[LUX_CONTEXT_SIZE_MAX];        // or malloc(lux_context_size())
 *        lux_context *ctx;
 *        if (lux_init(&ctx, mem, sizeof mem, &desc) != LUX_OK) ...
 *   3. Make the GL 1.x calls you know, with `lux_` in place of `gl`, the context first:
 *        lux_matrix_mode(ctx, LUX_PROJECTION); lux_perspectivef(ctx, 45, 4.0f/3, 0.1f, 100);
 *        lux_enable(ctx, LUX_LIGHTING); lux_enable(ctx, LUX_LIGHT0); lux_enable(ctx, LUX_DEPTH_TEST);
 *        lux_clear(ctx, LUX_COLOR_BUFFER_BIT | LUX_DEPTH_BUFFER_BIT);
 *        lux_begin(ctx, LUX_TRIANGLES); lux_normal3f(...); lux_vertex3f(...); ... lux_end(ctx);
 *        lux_finish(ctx);
 *   4. Bad arguments set a GL-style error (lux_get_error) and change nothing, as in GL.
 *
 * RENDERING MODES
 *   - Immediate (default): each triangle is rasterised into the full colour and depth buffers as
 *     soon as it is complete.
 *   - Deferred (desc.band_rows > 0, or desc.jobs with more than one thread): clears and triangles are
 *     recorded into desc.work; lux_finish() rasterises the recorded frame band by band (calling
 *     desc.flush with each finished band) or tile by tile on the caller's job runner. The bytes are
 *     identical to the immediate mode's, whatever the band height or thread count, for a frame
 *     that starts with a clear of colour and depth (the usual frame; with depth writes on, since
 *     under lux_depth_mask(0) a clear keeps the depth, as GL's). Without one, immediate and
 *     tile modes draw over what the buffers hold, as GL does, but each band starts black with depth
 *     1: the band buffer holds the band before.
 *
 * NUMBERS
 *   A context is float (LUX_FLOAT) or fixed point (LUX_FIXED), chosen at lux_init. Both run the same
 *   pipeline source. Float entry points (`...f`, `...fv`) work on both kinds of context (converted on
 *   entry); fixed entry points (`...x`, `...xv`, OpenGL ES 1.1 Common-Lite style) take S15.16
 *   lux_fixed. Building with LUX_NO_FLOAT removes the float pipeline and every float entry point.
 *
 * FIXED-POINT RANGES (a fixed context; every product, quotient and sum saturates, none wraps)
 *   - values: S15.16, -32767.99998 .. 32767.99998, resolution 1/65536;
 *   - object and eye coordinates, matrix entries, light positions: within that range after every
 *     transform (beyond it they saturate: the geometry is clamped, not drawn correctly); clip
 *     coordinates are kept in block form (below) and do not saturate;
 *   - light distances: up to 32767; attenuation 1/(k0 + k1 d + k2 d^2) keeps 30 fraction bits of
 *     1/k, and k saturates at 32767;
 *   - colours of lights and materials: the whole range (negative lights too); results clamped;
 *   - normals: any length (NORMALIZE keeps 30 bits of direction for very short ones);
 *   - shininess and spot exponent 0..128, spot cutoff 0..90 or 180, attenuations >= 0: outside,
 *     LUX_INVALID_VALUE and no change;
 *   - float calls on a fixed context: NaN, infinities and values beyond the range (-32768 up to,
 *     not including, 32768) are refused with LUX_INVALID_VALUE for matrices, lights, the light
 *     model and materials, and the ranges above are checked on the float before it is rounded;
 *     colours, normals and vertices saturate.
 *   Internally: unit vectors and colours S15.16, dot products with one rounding of a 64-bit sum,
 *   the shininess power from a 258-entry table of x^s built when the shininess changes, other
 *   powers from 66- and 34-entry log2 and exp2 tables (errors measured in
 *   tests/core/test_light_powers.c), window coordinates 1/256 pixel, depth 2^-30. Positions from
 *   float calls and float arrays, the eye position on its way to the projection, and clip
 *   coordinates are in block form: an int32 per coordinate and one exponent per vertex (up to 30
 *   fraction bits for a float position, 28 after a transform), so a fixed context puts a vertex
 *   where a float one does, within far less than the 1/256-pixel snap (the window positions of
 *   the conformance scenes match the float pipeline's: docs/conformance.md).
 *
 * THE LIGHTING EQUATION (OpenGL 1.5 specification, section 2.14.1), evaluated per vertex:
 *
 *   colour = e_m + a_m * a_s                                  emission + global ambient
 *          + sum over enabled lights i of
 *              att_i * spot_i * ( a_m * a_i                    per-light ambient
 *                               + max(n.L, 0) * d_m * d_i      Lambert diffuse
 *                               + f_i * (n.h)^s_m * s_m * s_i ) specular
 *   alpha  = alpha of d_m
 *
 *   L      unit vector from the vertex to light i (its direction, for w = 0 lights)
 *   h      L + (0,0,1) (infinite viewer) or L + unit vector to the eye (local viewer), normalised;
 *          with LUX_PHONG_SPECULAR enabled, (n.h) is replaced by (r.v), r = 2(n.L)n - L, the course
 *          notes' Phong model
 *   f_i    1 if n.L > 0, else 0
 *   att_i  1 / (k0 + k1 d + k2 d^2) for positional lights (d the distance), 1 for directional ones;
 *          where k0 + k1 d + k2 d^2 is 0 (all three 0, or the light at the vertex with k0 = 0), GL
 *          leaves the result undefined: lux takes att_i = 1 (Mesa divides by zero and saturates)
 *   spot_i 1 when the cutoff is 180; else (max(-L.dir, 0))^exponent inside the cone, 0 outside
 *   Each product is component-wise on R, G, B. Light colours may be negative (the course notes:
 *   shadows by subtracting light); only the sum is clamped to [0, 1]. Colour material replaces the
 *   chosen material colour by the current colour. Two-sided lighting lights back faces with the back
 *   material and the negated normal.
 *
 * DEPTH
 *   Window depth is interpolated linearly in screen space with 30 fractional bits and stored as 16
 *   bits (LUX_DEPTH16: z * 65535 rounded down, exactly (Z - Z / 2^16) / 2^14 in integers for
 *   Z = z * 2^30, which is 1 more than the floor for 1 in 2^14 depths) or 32 bits (LUX_DEPTH32:
 *   z * 2^30, the full precision).
 *
 * RASTERISATION
 *   Pixel centres at +0.5, 8 bits of sub-pixel precision, the top-left fill rule: triangles sharing an
 *   edge touch each pixel exactly once. Colours are interpolated perspective-correct (GL's rule); a
 *   triangle whose perspective error would stay under 1/8 of the target's finest colour step (an
 *   8-bit level; 1/2 level on RGB565, whose green steps are 4 levels) is interpolated affinely
 *   (cheaper, and within rounding of the exact result); lux_hint(LUX_PERSPECTIVE_CORRECTION_HINT)
 *   moves that bound to 1 step (LUX_FASTEST) or to exact only (LUX_NICEST). LUX_AFFINE forces
 *   affine interpolation everywhere.
 */
#ifndef LUX_LUX_H
#define LUX_LUX_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define LUX_VERSION_MAJOR 0
#define LUX_VERSION_MINOR 1
#define LUX_VERSION_PATCH 0
#define LUX_VERSION "0.1.0"

/* ---------------------------------------------------------------------------------------------
 * Limits (GL's minimums where GL names one)
 * ------------------------------------------------------------------------------------------- */
#define LUX_MAX_LIGHTS 8
#define LUX_MAX_MODELVIEW_STACK_DEPTH 32
#define LUX_MAX_PROJECTION_STACK_DEPTH 2
#define LUX_MAX_SIZE 8192          /* largest width or height, in pixels */
#define LUX_SUBPIXEL_BITS 8        /* window coordinates are snapped to 1/256 pixel */
/* Build option: the pixel formats compiled in, a bit mask of 1 << lux_format (default all). A
 * firmware that drives one RGB565 display builds with -DLUX_FORMATS=0x08 to save code; lux_init
 * refuses the others with LUX_ERR_UNSUPPORTED. */
#ifndef LUX_FORMATS
#define LUX_FORMATS 0xFFu
#endif

/* ---------------------------------------------------------------------------------------------
 * Fixed point: S15.16, as OpenGL ES 1.1's GLfixed
 * ------------------------------------------------------------------------------------------- */
typedef int32_t lux_fixed;
#define LUX_FIXED_ONE ((lux_fixed)0x10000)
/* A compile-time constant: LUX_FX(1.5) == 0x18000. The conversion is folded by the compiler, so it
 * costs no float instruction even with LUX_NO_FLOAT. */
#define LUX_FX(x) ((lux_fixed)((x) * 65536.0 + ((x) >= 0 ? 0.5 : -0.5)))

/* ---------------------------------------------------------------------------------------------
 * Enumerations: the values are OpenGL's, so <lux/gl.h> maps GL names one to one
 * ------------------------------------------------------------------------------------------- */
typedef unsigned int lux_enum;
typedef unsigned int lux_bitfield;

/* errors (lux_get_error) */
#define LUX_NO_ERROR 0
#define LUX_INVALID_ENUM 0x0500
#define LUX_INVALID_VALUE 0x0501
#define LUX_INVALID_OPERATION 0x0502
#define LUX_STACK_OVERFLOW 0x0503
#define LUX_STACK_UNDERFLOW 0x0504
#define LUX_OUT_OF_MEMORY 0x0505

/* primitives (lux_begin, lux_draw_arrays, lux_draw_elements) */
#define LUX_TRIANGLES 0x0004
#define LUX_TRIANGLE_STRIP 0x0005
#define LUX_TRIANGLE_FAN 0x0006
#define LUX_QUADS 0x0007
#define LUX_QUAD_STRIP 0x0008
#define LUX_POLYGON 0x0009

/* capabilities (lux_enable, lux_disable, lux_is_enabled) */
#define LUX_CULL_FACE 0x0B44
#define LUX_LIGHTING 0x0B50
#define LUX_COLOR_MATERIAL 0x0B57
#define LUX_DEPTH_TEST 0x0B71
#define LUX_NORMALIZE 0x0BA1
#define LUX_DITHER 0x0BD0          /* ordered dithering for formats under 8 bits a channel; default off */
#define LUX_RESCALE_NORMAL 0x803A
#define LUX_LIGHT0 0x4000          /* LUX_LIGHT0 + i, i < LUX_MAX_LIGHTS */
#define LUX_LIGHT1 0x4001
#define LUX_LIGHT2 0x4002
#define LUX_LIGHT3 0x4003
#define LUX_LIGHT4 0x4004
#define LUX_LIGHT5 0x4005
#define LUX_LIGHT6 0x4006
#define LUX_LIGHT7 0x4007
#define LUX_PHONG_SPECULAR 0x10001 /* lux extension: specular (r.v)^s instead of Blinn-Phong (n.h)^s */
#define LUX_AFFINE 0x10002         /* lux extension: affine colour interpolation everywhere */

/* client arrays (lux_enable_client_state) */
#define LUX_VERTEX_ARRAY 0x8074
#define LUX_NORMAL_ARRAY 0x8075
#define LUX_COLOR_ARRAY 0x8076

/* array element types */
#define LUX_UNSIGNED_BYTE 0x1401
#define LUX_UNSIGNED_SHORT 0x1403
#define LUX_UNSIGNED_INT 0x1405
#define LUX_FLOAT_TYPE 0x1406      /* GL_FLOAT */
#define LUX_FIXED_TYPE 0x140C      /* GL_FIXED */

/* faces, winding, shading, depth functions */
#define LUX_FRONT 0x0404
#define LUX_BACK 0x0405
#define LUX_FRONT_AND_BACK 0x0408
#define LUX_CW 0x0900
#define LUX_CCW 0x0901
#define LUX_FLAT 0x1D00
#define LUX_SMOOTH 0x1D01
/* lux extension for lux_shade_model: per-pixel (Phong) shading, the lighting equation evaluated at
 * every pixel from the interpolated eye position and normal (renormalised), float and fixed.
 * Immediate mode only: in the deferred modes (bands, threads) it shades as LUX_SMOOTH, because
 * pixels are shaded at lux_finish, when the lighting state may have changed. */
#define LUX_PHONG 0x10003
/* lux_hint: GL's perspective-correction hint and its modes */
#define LUX_PERSPECTIVE_CORRECTION_HINT 0x0C50
#define LUX_POINT_SMOOTH_HINT 0x0C51   /* accepted and ignored (lux_hint) */
#define LUX_LINE_SMOOTH_HINT 0x0C52
#define LUX_POLYGON_SMOOTH_HINT 0x0C53
#define LUX_FOG_HINT 0x0C54
#define LUX_GENERATE_MIPMAP_HINT 0x8192
#define LUX_DONT_CARE 0x1100
#define LUX_FASTEST 0x1101
#define LUX_NICEST 0x1102
#define LUX_NEVER 0x0200
#define LUX_LESS 0x0201
#define LUX_EQUAL 0x0202
#define LUX_LEQUAL 0x0203
#define LUX_GREATER 0x0204
#define LUX_NOTEQUAL 0x0205
#define LUX_GEQUAL 0x0206
#define LUX_ALWAYS 0x0207

/* matrices */
#define LUX_MODELVIEW 0x1700
#define LUX_PROJECTION 0x1701
#define LUX_MODELVIEW_MATRIX 0x0BA6
#define LUX_PROJECTION_MATRIX 0x0BA7

/* light parameters (lux_light*) */
#define LUX_AMBIENT 0x1200
#define LUX_DIFFUSE 0x1201
#define LUX_SPECULAR 0x1202
#define LUX_POSITION 0x1203
#define LUX_SPOT_DIRECTION 0x1204
#define LUX_SPOT_EXPONENT 0x1205
#define LUX_SPOT_CUTOFF 0x1206
#define LUX_CONSTANT_ATTENUATION 0x1207
#define LUX_LINEAR_ATTENUATION 0x1208
#define LUX_QUADRATIC_ATTENUATION 0x1209

/* material parameters (lux_material*, lux_color_material) */
#define LUX_EMISSION 0x1600
#define LUX_SHININESS 0x1601
#define LUX_AMBIENT_AND_DIFFUSE 0x1602

/* light model parameters (lux_light_model*) */
#define LUX_LIGHT_MODEL_LOCAL_VIEWER 0x0B51
#define LUX_LIGHT_MODEL_TWO_SIDE 0x0B52
#define LUX_LIGHT_MODEL_AMBIENT 0x0B53

/* clear mask bits */
#define LUX_DEPTH_BUFFER_BIT 0x00000100
#define LUX_COLOR_BUFFER_BIT 0x00004000

/* ---------------------------------------------------------------------------------------------
 * Context creation
 * ------------------------------------------------------------------------------------------- */
typedef struct lux_context lux_context;

/* Status of the fallible calls that are not GL calls (lux_init, lux_finish). */
typedef enum lux_status {
    LUX_OK = 0,
    LUX_ERR_ARGUMENT,       /* a null pointer, a size outside 1..LUX_MAX_SIZE, an unknown enum */
    LUX_ERR_STORAGE,        /* the context storage is too small or misaligned */
    LUX_ERR_WORK,           /* desc.work is missing or too small for the deferred mode asked for */
    LUX_ERR_UNSUPPORTED     /* e.g. a float context in a LUX_NO_FLOAT build */
} lux_status;

typedef enum lux_numeric {
    LUX_NUMERIC_DEFAULT = 0, /* LUX_FLOAT, or LUX_FIXED in a LUX_NO_FLOAT build */
    LUX_FLOAT,
    LUX_FIXED
} lux_numeric;

/* Colour buffer formats. Pixels are written in this format directly, once per pixel. */
typedef enum lux_format {
    LUX_FORMAT_DEFAULT = 0, /* LUX_RGBA8888 */
    LUX_RGBA8888,           /* bytes R, G, B, A */
    LUX_RGB888,             /* bytes R, G, B */
    LUX_RGB565,             /* uint16_t in native byte order: R in bits 15..11, G 10..5, B 4..0 */
    LUX_RGB565BE,           /* the same 16 bits, big-endian (high byte first), as SPI displays take it */
    LUX_RGB332,             /* one byte: R in bits 7..5, G 4..2, B 1..0 */
    LUX_GRAY8,              /* one byte of luma, round(0.299 R + 0.587 G + 0.114 B) (Rec. 601, the
                               weights in 16 fraction bits) */
    LUX_MONO1,              /* one bit a pixel, 1 = luma >= 128, most significant bit leftmost */
    LUX_FORMAT_COUNT
} lux_format;

typedef enum lux_depth_format {
    LUX_DEPTH_DEFAULT = 0,  /* LUX_DEPTH32 */
    LUX_DEPTH_NONE,         /* no depth buffer: depth test always passes, painter's order */
    LUX_DEPTH16,            /* uint16_t per pixel */
    LUX_DEPTH32             /* uint32_t per pixel */
} lux_depth_format;

/* A finished band (or, in immediate mode, the whole frame) handed to desc.flush. */
typedef struct lux_band {
    int y;                  /* first row of the band on the screen */
    int rows;               /* rows in this band (the last band may be shorter) */
    int width;
    lux_format format;
    const void *color;      /* the band's first row */
    int color_stride;       /* bytes from one row to the next */
} lux_band;
typedef void (*lux_flush_fn)(void *user, const lux_band *band);

/* Threads: the caller's job runner. run() must call fn(arg, i) once for every i in 0..count-1, in
 * any order, possibly in parallel, and return when all have returned. Index i stands for the same
 * work every frame (a vertex range, a band of tiles), so a runner that gives it to the same core
 * each time keeps that work's memory in the core's cache: core c of n taking c, c + n, c + 2n, ...
 * first and then helping with what the others have left (as extra/threads does) also balances
 * neighbouring tiles, which cost about the same; lux numbers a draw's vertex ranges so that such a
 * runner gives each core one stretch of the draw (its triangles' vertices then mostly lit there). */
typedef void (*lux_job_fn)(void *arg, int index);
typedef struct lux_jobs {
    void (*run)(void *runner, lux_job_fn fn, void *arg, int count);
    void *runner;
    int threads;            /* how many jobs the runner really runs at once: 1 (default) to
                             * LUX_MAX_THREADS (lux_init refuses more) */
} lux_jobs;
#define LUX_MAX_THREADS 256

typedef struct lux_desc {
    int width, height;      /* required: 1..LUX_MAX_SIZE */
    lux_numeric numeric;    /* default LUX_FLOAT (LUX_FIXED in a LUX_NO_FLOAT build) */
    lux_format format;      /* default LUX_RGBA8888 */
    void *color;            /* required: the colour buffer (the whole frame, or one band) */
    int color_stride;       /* default: the packed row size of the format */
    lux_depth_format depth_format; /* default LUX_DEPTH32 */
    void *depth;            /* required unless depth_format is LUX_DEPTH_NONE (same rows as color);
                               aligned to its element size, as are depth_stride's rows */
    int depth_stride;       /* default: packed */
    int band_rows;          /* default 0: color and depth hold the whole frame; else they hold this
                               many rows and lux_finish renders band by band */
    int band_buffers;       /* bands in flight (default 1): with band_rows and a job runner of
                               more than one thread, color and depth hold this many bands one
                               after another (band_buffers x band_rows rows) and lux_finish renders
                               that many bands at once, one a job, then flushes them in order: a
                               two-core chip rasterises in bands on both cores (at most
                               LUX_MAX_THREADS; extra buffers beyond the threads go unused) */
    lux_flush_fn flush;     /* called with each finished band (or the frame); default none */
    void *user;             /* passed to flush */
    lux_jobs jobs;          /* default: single-threaded */
    void *work;             /* deferred modes: storage for the recorded frame (see lux_work_size) */
    size_t work_size;
} lux_desc;

/* Bytes of context storage lux_init needs (a compile-time upper bound is LUX_CONTEXT_SIZE_MAX). */
size_t lux_context_size(void);
#define LUX_CONTEXT_SIZE_MAX 16384
/* Bytes of desc.work for the deferred modes to record a frame of up to `triangles` post-clip
 * triangles and clears: LUX_RECORD_BYTES * triangles + 16 (triangles 0 counts as 1: lux_init wants
 * room for one record). For binning, lux_finish also borrows
 * 4 bytes per record and tile (or band) it touches, 4 (tiles + 17) bytes, and 4 bytes per tile for
 * each range of records it counts: one with one thread; with threads up to 2 x threads + 8 (the
 * recorded frame in 2 x threads pieces from 4096 records, and each share of the last parallel
 * draw), each then rounded up to 16 tiles, plus LUX_RECORD_BYTES + 8 (a record it keeps free in
 * front of them, and alignment). If they do not fit, every tile scans all the records
 * instead (the same pixels, more time). Tiles on threads with 4096 records or more take 4 bytes
 * per record and tile instead when that much is free (binned in one pass: faster). In bands, lux_finish then takes what work memory is still
 * free, up to 512 x 164 bytes (172 on 64-bit hosts), to keep the set-up of each triangle that
 * reaches into the next band, so that it is set up once, not in every band it touches; with less
 * room it keeps fewer (again the same pixels, more time). */
#define LUX_RECORD_BYTES 84
size_t lux_work_size(const lux_desc *desc, size_t triangles);
/* Bytes an array draw of `vertices` vertices (its index range) borrows from the end of desc.work
 * while it runs, to transform and light each vertex once:
 * LUX_LIT_VERTEX_BYTES * vertices + 8 + 2 * LUX_RECORD_BYTES (the draw keeps one record spare in
 * front of its vertices, and the frame's clear takes one that a count of triangles leaves out).
 * Without that room the draw still works (same bytes, more lighting): with threads, a triangle list
 * whose order has locality goes in runs of consecutive triangles whose index ranges fit, each lit
 * once by the jobs; otherwise through a vertex cache: a direct-mapped one in whatever work memory
 * the records leave (up to 4096 vertices, halved whenever the records need its room, so it never
 * costs a recorded triangle), else 32 entries in the context. Order a mesh's triangles and
 * vertices for locality (embedded/obj2c does) and both need little room.
 * Built for a microcontroller (Arm's M profile, bare-metal RISC-V, Xtensa), such a draw on one
 * thread with face culling on lights a vertex only when the first triangle drawn with it needs it
 * (the same bytes; on a closed mesh about half of the vertices are never lit). */
#define LUX_LIT_VERTEX_BYTES 108
size_t lux_draw_work_size(const lux_desc *desc, size_t vertices);
/* Bytes of colour and depth buffer a desc needs (band_rows x band_buffers rows when band_rows > 0). */
size_t lux_color_buffer_size(const lux_desc *desc);
size_t lux_depth_buffer_size(const lux_desc *desc);
/* Create a context in mem (aligned to 8, at least lux_context_size() bytes). */
lux_status lux_init(lux_context **ctx, void *mem, size_t mem_size, const lux_desc *desc);
/* A short text for a status code. */
const char *lux_status_string(lux_status status);
/* The desc the context was created with, defaults filled in. */
const lux_desc *lux_get_desc(const lux_context *ctx);
/* "float" or "fixed". */
const char *lux_numeric_name(const lux_context *ctx);

/* Render what is recorded (deferred modes), call desc.flush, and start a new frame. Immediate mode:
 * only calls desc.flush with the whole frame. Returns LUX_ERR_WORK if the recording overflowed (the
 * frame is then rendered from the triangles that fitted and the error is reported). */
lux_status lux_finish(lux_context *ctx);

/* ---------------------------------------------------------------------------------------------
 * Errors (GL's rules: the first error sticks until read; a failing call changes no state, and a
 * failing getter writes nothing; between lux_begin and lux_end only vertex attributes, materials
 * and lux_end are taken, every other call, getters included, sets LUX_INVALID_OPERATION)
 * ------------------------------------------------------------------------------------------- */
/* Returns and clears the error. It answers between lux_begin and lux_end too, where GL makes
 * glGetError itself an INVALID_OPERATION (Mesa records it and returns 0): lux keeps the errors of
 * the calls inside a primitive readable where they happen, and a GL program never asks there. */
lux_enum lux_get_error(lux_context *ctx);
const char *lux_error_string(lux_enum error);    /* "invalid enum", ... */

/* ---------------------------------------------------------------------------------------------
 * Viewport, clearing
 * ------------------------------------------------------------------------------------------- */
void lux_viewport(lux_context *ctx, int x, int y, int width, int height); /* GL: y from the bottom */
void lux_clear(lux_context *ctx, lux_bitfield mask);   /* LUX_COLOR_BUFFER_BIT | LUX_DEPTH_BUFFER_BIT;
                                                          as GL, lux_depth_mask(0) keeps the depth and
                                                          LUX_DITHER dithers the colour */
void lux_clear_colorx(lux_context *ctx, lux_fixed r, lux_fixed g, lux_fixed b, lux_fixed a);
void lux_clear_depthx(lux_context *ctx, lux_fixed depth);  /* clamped to [0, 1]; default 1 */

/* ---------------------------------------------------------------------------------------------
 * Matrices (column-major, as GL)
 * ------------------------------------------------------------------------------------------- */
void lux_matrix_mode(lux_context *ctx, lux_enum mode);   /* LUX_MODELVIEW or LUX_PROJECTION */
void lux_load_identity(lux_context *ctx);
void lux_push_matrix(lux_context *ctx);                  /* LUX_STACK_OVERFLOW when full */
void lux_pop_matrix(lux_context *ctx);                   /* LUX_STACK_UNDERFLOW at the bottom */
void lux_load_matrixx(lux_context *ctx, const lux_fixed m[16]);
void lux_mult_matrixx(lux_context *ctx, const lux_fixed m[16]);
void lux_translatex(lux_context *ctx, lux_fixed x, lux_fixed y, lux_fixed z);
void lux_rotatex(lux_context *ctx, lux_fixed degrees, lux_fixed x, lux_fixed y, lux_fixed z);
void lux_scalex(lux_context *ctx, lux_fixed x, lux_fixed y, lux_fixed z);
void lux_frustumx(lux_context *ctx, lux_fixed l, lux_fixed r, lux_fixed b, lux_fixed t, lux_fixed n, lux_fixed f);
void lux_orthox(lux_context *ctx, lux_fixed l, lux_fixed r, lux_fixed b, lux_fixed t, lux_fixed n, lux_fixed f);
/* gluPerspective and gluLookAt */
void lux_perspectivex(lux_context *ctx, lux_fixed fovy_degrees, lux_fixed aspect, lux_fixed znear, lux_fixed zfar);
void lux_look_atx(lux_context *ctx, lux_fixed ex, lux_fixed ey, lux_fixed ez, lux_fixed cx, lux_fixed cy,
                  lux_fixed cz, lux_fixed ux, lux_fixed uy, lux_fixed uz);
/* The current matrix of LUX_MODELVIEW_MATRIX or LUX_PROJECTION_MATRIX. */
void lux_get_matrixx(lux_context *ctx, lux_enum which, lux_fixed m[16]);

/* ---------------------------------------------------------------------------------------------
 * Enables and per-fragment state
 * ------------------------------------------------------------------------------------------- */
void lux_enable(lux_context *ctx, lux_enum cap);
void lux_disable(lux_context *ctx, lux_enum cap);
int lux_is_enabled(lux_context *ctx, lux_enum cap);
void lux_shade_model(lux_context *ctx, lux_enum mode);   /* LUX_SMOOTH (default), LUX_FLAT, LUX_PHONG */
void lux_front_face(lux_context *ctx, lux_enum mode);    /* LUX_CCW (default) or LUX_CW */
void lux_cull_face(lux_context *ctx, lux_enum mode);     /* LUX_BACK (default), LUX_FRONT, LUX_FRONT_AND_BACK */
void lux_depth_func(lux_context *ctx, lux_enum func);    /* LUX_LESS (default) ... LUX_ALWAYS */
void lux_depth_mask(lux_context *ctx, int write);        /* default 1 */
/* glHint(GL_PERSPECTIVE_CORRECTION_HINT, mode): how colours are interpolated across a triangle
 * drawn in perspective. Each triangle is drawn either perspective-correct (a reciprocal per pixel)
 * or with screen-linear (affine) colours, which costs half the instructions a pixel on a Cortex-M0;
 * the rasteriser takes the affine loop when its error, estimated per triangle as
 * (colour range) (w_max / w_min - 1) / 4, stays under the mode's bound, counted in the target's
 * finest colour step: 2^(8 - the most bits of a channel) levels of 8 bits (RGBA8888, RGB888,
 * GRAY8: 1 level; RGB565: 4, the green step being 255 / 63; RGB332: 32; MONO1: 128), or 1 level
 * while LUX_DITHER is on (the dither shows differences finer than a step):
 *   LUX_DONT_CARE (default)  1/8 step (RGB565: 1/2 level, under a sixteenth of its red step)
 *   LUX_FASTEST              1 step (RGB565: 4 levels)
 *   LUX_NICEST               never, unless every vertex has the same w (then affine is exact)
 * Depth is always interpolated exactly (it is linear in the window). Read at draw time: a
 * triangle keeps the mode it was drawn with. GL's other hint targets (LUX_POINT_SMOOTH_HINT,
 * LUX_LINE_SMOOTH_HINT, LUX_POLYGON_SMOOTH_HINT, LUX_FOG_HINT, LUX_GENERATE_MIPMAP_HINT) are
 * accepted with any of the three modes and change nothing, as GL allows: lux draws no points,
 * lines, fog or textures, and its polygons are not antialiased. Other targets or modes:
 * LUX_INVALID_ENUM, and nothing changes. */
void lux_hint(lux_context *ctx, lux_enum target, lux_enum mode);

/* ---------------------------------------------------------------------------------------------
 * Lights, light model, materials
 *   light:  LUX_LIGHT0 + i; positions and spot directions are transformed by the modelview matrix
 *           current at the call, as glLightfv does.
 *   ranges: spot exponent 0..128; spot cutoff 0..90 or 180; attenuation >= 0; shininess 0..128
 *           (outside: LUX_INVALID_VALUE, nothing changes).
 * ------------------------------------------------------------------------------------------- */
void lux_lightx(lux_context *ctx, lux_enum light, lux_enum pname, lux_fixed param);
void lux_lightxv(lux_context *ctx, lux_enum light, lux_enum pname, const lux_fixed *params);
void lux_light_modelx(lux_context *ctx, lux_enum pname, lux_fixed param);
void lux_light_modelxv(lux_context *ctx, lux_enum pname, const lux_fixed *params);
void lux_materialx(lux_context *ctx, lux_enum face, lux_enum pname, lux_fixed param);
void lux_materialxv(lux_context *ctx, lux_enum face, lux_enum pname, const lux_fixed *params);
/* Which material colour(s) track the current colour while LUX_COLOR_MATERIAL is enabled;
 * default LUX_FRONT_AND_BACK, LUX_AMBIENT_AND_DIFFUSE. */
void lux_color_material(lux_context *ctx, lux_enum face, lux_enum mode);
void lux_get_lightxv(lux_context *ctx, lux_enum light, lux_enum pname, lux_fixed *params);
void lux_get_materialxv(lux_context *ctx, lux_enum face, lux_enum pname, lux_fixed *params);

/* ---------------------------------------------------------------------------------------------
 * Vertices: immediate mode
 * ------------------------------------------------------------------------------------------- */
void lux_begin(lux_context *ctx, lux_enum mode);   /* one of the primitives above */
void lux_end(lux_context *ctx);
void lux_normal3x(lux_context *ctx, lux_fixed nx, lux_fixed ny, lux_fixed nz);
void lux_color4x(lux_context *ctx, lux_fixed r, lux_fixed g, lux_fixed b, lux_fixed a);
void lux_color4ub(lux_context *ctx, uint8_t r, uint8_t g, uint8_t b, uint8_t a);
void lux_vertex3x(lux_context *ctx, lux_fixed x, lux_fixed y, lux_fixed z);
void lux_vertex4x(lux_context *ctx, lux_fixed x, lux_fixed y, lux_fixed z, lux_fixed w);

/* ---------------------------------------------------------------------------------------------
 * Vertices: arrays (the fast path for meshes: each vertex of a draw is transformed and lit once)
 *   size 2..4 for vertices, 3 or 4 for colours; type LUX_FLOAT_TYPE or LUX_FIXED_TYPE (colours also
 *   LUX_UNSIGNED_BYTE); stride 0 means packed. Pointers are read at draw time.
 * ------------------------------------------------------------------------------------------- */
void lux_enable_client_state(lux_context *ctx, lux_enum array);
void lux_disable_client_state(lux_context *ctx, lux_enum array);
void lux_vertex_pointer(lux_context *ctx, int size, lux_enum type, int stride, const void *pointer);
void lux_normal_pointer(lux_context *ctx, lux_enum type, int stride, const void *pointer);
void lux_color_pointer(lux_context *ctx, int size, lux_enum type, int stride, const void *pointer);
void lux_draw_arrays(lux_context *ctx, lux_enum mode, int first, int count);
/* type: LUX_UNSIGNED_BYTE, LUX_UNSIGNED_SHORT or LUX_UNSIGNED_INT */
void lux_draw_elements(lux_context *ctx, lux_enum mode, int count, lux_enum type, const void *indices);
/* glDrawRangeElements (GL 1.2): lux_draw_elements with the caller's word that every index lies in
 * start .. end, so that lux does not search the list for its smallest and largest index (a pass over
 * the indices, as jobs with threads). With work memory lux lights every vertex of the range, so the
 * arrays must hold them all, as in GL. Indices outside the range leave the result undefined, as in
 * GL: lux reads the arrays only where indices point (as lux_draw_elements does) and leaves out the
 * triangles it cannot take from the range it lit. end < start or count < 0: LUX_INVALID_VALUE. */
void lux_draw_range_elements(lux_context *ctx, lux_enum mode, unsigned start, unsigned end, int count, lux_enum type,
                             const void *indices);
/* glMultiDrawElements (GL 1.4): drawcount index lists of one primitive type drawn as one batch, so
 * a mesh made of many strips is transformed and lit once per vertex and assembled in parallel. */
void lux_multi_draw_elements(lux_context *ctx, lux_enum mode, const int *counts, lux_enum type,
                             const void *const *indices, int drawcount);

/* ---------------------------------------------------------------------------------------------
 * Inspection: the colour the lighting stage gives a vertex at `position` (object space) with
 * `normal`, the current colour and the current state (front and back). For tests and for learning.
 * ------------------------------------------------------------------------------------------- */
void lux_lit_colorx(lux_context *ctx, const lux_fixed position[4], const lux_fixed normal[3],
                    lux_fixed front[4], lux_fixed back[4]);

/* ---------------------------------------------------------------------------------------------
 * Pixel formats
 * ------------------------------------------------------------------------------------------- */
/* Bits per pixel of a format (1 for LUX_MONO1), 0 for an unknown one. */
int lux_format_bits(lux_format format);
/* Packed bytes of one row of `width` pixels. */
size_t lux_format_row_bytes(lux_format format, int width);
/* Name as the renderer's --format takes it: "rgba8888", "rgb565", ...; NULL if unknown. */
const char *lux_format_name(lux_format format);
/* Expand `rows` rows of `width` pixels of `format` into RGBA8888 (what the buffer holds, as a PNG
 * shows it: grey and mono become grey, 5 and 6 bit channels replicate their high bits). A stride of
 * 0 is the row's own bytes. LUX_ERR_ARGUMENT, and nothing written, for a null pointer, a size outside
 * 1..LUX_MAX_SIZE, an unknown format or a stride below the row's bytes (negative included). */
lux_status lux_format_to_rgba8(lux_format format, const void *src, int src_stride, int width, int rows,
                               uint8_t *dst, int dst_stride);

/* ---------------------------------------------------------------------------------------------
 * Float entry points (absent in a LUX_NO_FLOAT build)
 * ------------------------------------------------------------------------------------------- */
#ifndef LUX_NO_FLOAT
/* On a fixed context the matrix calls (load, mult, translate, scale, rotate's axis, frustum, ortho,
 * perspective's aspect and planes, look_at) keep a float's 24 bits: they build the matrix from it
 * with 30 fraction bits, as from an S15.16 argument. Vertices (lux_vertex*f, and float vertex
 * arrays) keep them too, in block form (see NUMBERS); angles and every other value are converted
 * to S15.16. */
void lux_clear_color(lux_context *ctx, float r, float g, float b, float a);
void lux_clear_depth(lux_context *ctx, float depth);
void lux_load_matrixf(lux_context *ctx, const float m[16]);
void lux_mult_matrixf(lux_context *ctx, const float m[16]);
void lux_translatef(lux_context *ctx, float x, float y, float z);
void lux_rotatef(lux_context *ctx, float degrees, float x, float y, float z);
void lux_scalef(lux_context *ctx, float x, float y, float z);
void lux_frustumf(lux_context *ctx, float l, float r, float b, float t, float n, float f);
void lux_orthof(lux_context *ctx, float l, float r, float b, float t, float n, float f);
void lux_perspectivef(lux_context *ctx, float fovy_degrees, float aspect, float znear, float zfar);
void lux_look_atf(lux_context *ctx, float ex, float ey, float ez, float cx, float cy, float cz,
                  float ux, float uy, float uz);
void lux_get_matrixf(lux_context *ctx, lux_enum which, float m[16]);
void lux_lightf(lux_context *ctx, lux_enum light, lux_enum pname, float param);
void lux_lightfv(lux_context *ctx, lux_enum light, lux_enum pname, const float *params);
void lux_light_modelf(lux_context *ctx, lux_enum pname, float param);
void lux_light_modelfv(lux_context *ctx, lux_enum pname, const float *params);
void lux_materialf(lux_context *ctx, lux_enum face, lux_enum pname, float param);
void lux_materialfv(lux_context *ctx, lux_enum face, lux_enum pname, const float *params);
void lux_get_lightfv(lux_context *ctx, lux_enum light, lux_enum pname, float *params);
void lux_get_materialfv(lux_context *ctx, lux_enum face, lux_enum pname, float *params);
void lux_normal3f(lux_context *ctx, float nx, float ny, float nz);
void lux_normal3fv(lux_context *ctx, const float n[3]);
void lux_color3f(lux_context *ctx, float r, float g, float b);
void lux_color4f(lux_context *ctx, float r, float g, float b, float a);
void lux_color3fv(lux_context *ctx, const float c[3]);
void lux_color4fv(lux_context *ctx, const float c[4]);
void lux_vertex2f(lux_context *ctx, float x, float y);
void lux_vertex3f(lux_context *ctx, float x, float y, float z);
void lux_vertex4f(lux_context *ctx, float x, float y, float z, float w);
void lux_vertex3fv(lux_context *ctx, const float v[3]);
void lux_vertex4fv(lux_context *ctx, const float v[4]);
void lux_lit_colorf(lux_context *ctx, const float position[4], const float normal[3], float front[4],
                    float back[4]);
#endif

#ifdef __cplusplus
}
#endif
#endif /* LUX_LUX_H */
