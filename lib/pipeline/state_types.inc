/* Template: the API state of one pipeline, in its number type. Included by lux_internal.h once per
 * pipeline with SCALAR, MATRIX and TAG defined (see lib/math/scalar_*.h). Fields starting with _ are derived
 * state, recomputed by validate() when ctx->dirty says the state they come from changed. */

#ifndef LUX__LIGHT_DIRECTIONAL
/* _kind bits of a light, set by validate() so the lighting loop tests bits, not light parameters */
#define LUX__LIGHT_DIRECTIONAL 0x01u  /* w = 0: constant direction, no distance */
#define LUX__LIGHT_SPOT 0x02u         /* cutoff != 180 */
#define LUX__LIGHT_ATTENUATED 0x04u   /* attenuation != (1, 0, 0) */
/* How a power x^s is evaluated, chosen when s is set (mode of lux__power) */
#define LUX__POW_ONE 0                /* s = 0: 1 (0 is also the state after reset, s = 0) */
#define LUX__POW_LINEAR 1             /* s = 1: x */
#define LUX__POW_SQUARING 2           /* integer s: repeated squaring, exact to rounding */
#define LUX__POW_TABLE 3              /* fixed point, s >= 2: quadratic interpolation in a table */
#define LUX__POW_GENERAL 4            /* anything else: S_POW */
#define LUX__SHINE_STEPS 256          /* table intervals over [x0, 1] (x0 where x^s < 2^-16) */
#endif

/* x^s for one exponent (shininess or spot exponent), set up by validate() */
typedef struct TAG(lux__power) {
    SCALAR s;
    int32_t mode;                /* LUX__POW_* */
    int32_t n;                   /* SQUARING: the integer exponent */
    int32_t shift;               /* TABLE: table step 2^shift (fixed-point units) */
    SCALAR x0;                   /* TABLE: first abscissa; x <= x0 gives 0 */
    int32_t table;               /* TABLE: the face whose _shine_table holds x^s at x0 + i 2^shift */
} TAG(lux__power);

typedef struct TAG(lux__light_params) {
    SCALAR ambient[4], diffuse[4], specular[4];
    SCALAR position[4];          /* eye space: transformed by the modelview current when set */
    SCALAR spot_direction[3];    /* eye space, as transformed */
    SCALAR spot_exponent, spot_cutoff;
    SCALAR attenuation[3];       /* constant, linear, quadratic */
    SCALAR _spot_unit[3];        /* spot_direction normalised */
    SCALAR _cos_cutoff;
    SCALAR _point[3];            /* positional light: position / w */
    SCALAR _vp_unit[3];          /* directional light: unit vector towards it */
    SCALAR _h_infinite[3];       /* directional light, infinite viewer: unit half vector */
    SCALAR _prod[2][3][3];       /* per face: material x light ambient, diffuse, specular (valid
                                    while colour material is off) */
    uint32_t _kind;              /* LUX__LIGHT_* */
    uint8_t _amb_faces[2];       /* faces (bit f) whose ambient product can be non-zero: [0] with
                                    the material's colours, [1] with colour material on */
    uint8_t _spec_faces[2];      /* the same for the specular product */
    TAG(lux__power) _spot_pow;   /* spot exponent */
} TAG(lux__light_params);

typedef struct TAG(lux__material_params) {
    SCALAR ambient[4], diffuse[4], specular[4], emission[4];
    SCALAR shininess;
} TAG(lux__material_params);

/* A transformed and lit vertex: clip coordinates, front and back colours (clipping interpolates
 * these), and, for a vertex that needs no clipping (no LUX__OUT_CLIP bit), its window position and colours
 * already snapped, so the triangles sharing it do not project it again. */
typedef struct TAG(lux__lit_vertex) {
    /* (the halfwords first: a Cortex-M0 loads a halfword with an immediate offset under 64 only,
     * and every triangle reads its corners' outcodes) */
    uint16_t outcode;
    int16_t clip_frac;     /* fixed point: the clip coordinates' fraction bits (float: 0, unused) */
    uint16_t back16[4];    /* the back colour, snapped */
    SCALAR clip[4];        /* fixed point: in block form, clip[k] 2^-clip_frac (primitive.inc's block_of_sums) */
    SCALAR color[2][4];
    SCALAR eye[3], normal[3]; /* per-pixel shading only: eye position and normal, interpolated;
                                 normal[] holds culling ahead's rough position instead in fixed
                                 point's lazy draws, which never shade per pixel (primitive.inc) */
    lux__rvert win;        /* window x, y, z and the front colour; valid then */
} TAG(lux__lit_vertex);

/* An entry of a draw's vertex cache in borrowed work memory (lux__draw) */
typedef struct TAG(vcache_entry) {
    TAG(lux__lit_vertex) v;
    int32_t tag;           /* the vertex index it holds, -1 for none */
} TAG(vcache_entry);

typedef struct TAG(lux__state) {
    MATRIX modelview[LUX_MAX_MODELVIEW_STACK_DEPTH];
    MATRIX projection[LUX_MAX_PROJECTION_STACK_DEPTH];
    TAG(lux__light_params) light[LUX_MAX_LIGHTS];
    TAG(lux__material_params) material[2];   /* front, back */
    SCALAR model_ambient[4];
    SCALAR current_color[4];
    SCALAR current_normal[3];
    SCALAR _normal_matrix[9];         /* inverse transpose of the modelview's upper 3x3, row-major */
    SCALAR _rescale;                  /* GL_RESCALE_NORMAL's factor */
    SCALAR _base[2][3];               /* per face: emission + ambient x model ambient (no colour material) */
    TAG(lux__power) _shine[2];        /* per face: the shininess power */
    SCALAR _shine_table[2][LUX__SHINE_STEPS + 2];
    TAG(lux__lit_vertex) prim[5];         /* begin/end: the last four vertices and the first */
    TAG(lux__lit_vertex) cache[LUX__VCACHE_SIZE]; /* draw_elements: post-transform vertex cache */
    int32_t cache_tag[LUX__VCACHE_SIZE];
} TAG(lux__state);
