/* Template: per-vertex transform and the GL 1.x lighting equation (OpenGL 1.5 specification,
 * section 2.14.1; written out once in include/lux/lux.h). Inputs: SCALAR, TAG, S_* (scalar_*.h),
 * and state.inc included before (ST, clamp01). */

/* ---- scalar helpers of the lighting loop ---- */

/* |(x, y, z)| and its reciprocal (*inv, for S_MUL_HI); 0 (and *inv unset) for a zero vector. */
static inline SCALAR TAG(length_recip)(SCALAR x, SCALAR y, SCALAR z, TAG(lux__recip) *inv)
{
#if S_IS_FIXED
    uint64_t q = lux__fx_sumsq3(x, y, z);
    if (!q) return 0;
    lux_fixed len;
    *inv = lux__fx_rsqrt_q32(q, &len);
    return len;
#else
    float q = x * x + y * y + z * z;
    if (q > 1e-30f && q < 1e30f) {
        float d = sqrtf(q);
        *inv = 1.0f / d;
        return d;
    }
    float v[3] = {x, y, z}; /* squares that overflow or vanish: scaled first */
    float m = fabsf(x) > fabsf(y) ? fabsf(x) : fabsf(y);
    m = fabsf(z) > m ? fabsf(z) : m;
    if (!(m > 0.0f) || !isfinite(m)) return 0.0f;
    for (int k = 0; k < 3; k++) v[k] /= m;
    float d = m * sqrtf(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    *inv = 1.0f / d;
    return d;
#endif
}

/* 1/|(x, y, z)| (*inv, for S_MUL_HI) without the length itself; 0 for a zero vector, else 1. */
static inline int TAG(recip_length)(SCALAR x, SCALAR y, SCALAR z, TAG(lux__recip) *inv)
{
#if S_IS_FIXED
    uint64_t q = lux__fx_sumsq3(x, y, z);
    if (!q) return 0;
    *inv = lux__fx_rsqrt_q32(q, NULL);
    return 1;
#else
    return TAG(length_recip)(x, y, z, inv) > S_ZERO;
#endif
}

/* 1/k for k > 0, for S_MUL_HI. */
static inline TAG(lux__recip) TAG(recip)(SCALAR k)
{
#if S_IS_FIXED
    return lux__fx_rsqrt_q32(lux__mulu32((uint32_t)k, (uint32_t)k), NULL);
#else
    return 1.0f / k;
#endif
}

/* v to unit length in place; 0 (v unchanged) for the zero vector. */
static inline int TAG(unit3)(SCALAR v[3])
{
#if S_IS_FIXED
    TAG(lux__recip) inv;
    if (!TAG(recip_length)(v[0], v[1], v[2], &inv)) return 0;
    for (int k = 0; k < 3; k++) v[k] = S_MUL_HI(v[k], inv);
    return 1;
#else
    return TAG(lux__normalize3)(v);
#endif
}

/* ---- powers x^s (specular and spot), evaluated the way chosen when s was set ---- */

#if S_IS_FIXED
/* Quadratic interpolation through the table values at x0 + (i, i+1, i+2) 2^shift (Newton's forward
 * differences): error under 4e-5 for every s in [2, 128] with 256 steps over [x0, 1]. */
static lux_fixed lux__light_pow_table(const TAG(lux__power) *p, const lux_fixed *table, lux_fixed x)
{
    int k = p->shift;
    uint32_t dx = (uint32_t)(x - p->x0);
    uint32_t i = dx >> k;
    int32_t f = (int32_t)(dx & ((1u << k) - 1u));
    const lux_fixed *t = table + i;
    if (k == 0) return t[0];
    int32_t d1 = t[1] - t[0], d2 = t[2] - 2 * t[1] + t[0];
    /* u (u - 1) / 2 d2 = u ((u - 1) d2 / 2) with u = f 2^-k (arithmetic shifts, as fixed.h) */
    int32_t c = d1 + (((f - (1 << k)) * d2) >> (k + 1));
    return t[0] + ((f * c + (1 << (k - 1))) >> k);
}
#endif

/* Chooses how x^s is evaluated; for a shininess (table != NULL: face's table of index `face`)
 * the fixed pipeline fills a table. */
#if defined(__GNUC__) && defined(__OPTIMIZE_SIZE__)
__attribute__((noinline)) /* called for shininesses and spot exponents: one copy */
#endif
static void TAG(power_setup)(TAG(lux__power) *p, SCALAR s, SCALAR *table, int face)
{
    p->s = s;
    p->table = face;
    if (!(s > S_ZERO)) { p->mode = LUX__POW_ONE; return; }
    if (s == S_ONE) { p->mode = LUX__POW_LINEAR; return; }
#if S_IS_FIXED
    if (table && s >= S_INT(2)) {
        /* the finest step 2^k whose 256 steps below 1 reach an x0 with x0^s <= 2^-16 */
        int k = 0;
        while (k < 8 && lux__fx_pow(LUX_FIXED_ONE - (LUX__SHINE_STEPS << k), s) > 1) k++;
        p->shift = k;
        p->x0 = LUX_FIXED_ONE - (LUX__SHINE_STEPS << k);
        for (int i = 0; i < LUX__SHINE_STEPS + 2; i++) table[i] = lux__fx_pow(p->x0 + (i << k), s);
        p->mode = LUX__POW_TABLE;
        return;
    }
#else
    (void)table;
#endif
    for (int n = 2; n <= 128; n++)
        if (s == S_INT(n)) { p->mode = LUX__POW_SQUARING; p->n = n; return; }
    p->mode = LUX__POW_GENERAL;
}

/* x^s for x >= 0 (x <= 0 gives 0, except 0^0 = 1), as S_POW(x, s) to within its rounding. */
static inline SCALAR TAG(power)(const TAG(lux__power) *p, const SCALAR *table, SCALAR x)
{
#if !S_IS_FIXED
    (void)table; /* the float pipeline has no tables */
#endif
    if (p->mode == LUX__POW_ONE) return S_ONE;
    if (!(x > S_ZERO)) return S_ZERO;
    switch (p->mode) {
    case LUX__POW_LINEAR: return x;
#if S_IS_FIXED
    case LUX__POW_TABLE:
        if (x >= LUX_FIXED_ONE) break; /* (n.h)^s past 1: unnormalised normals */
        return x <= p->x0 ? 0 : lux__light_pow_table(p, table, x);
    case LUX__POW_SQUARING: {
        if (x > LUX_FIXED_ONE) break;
        uint32_t b = (uint32_t)x << 14, r = 1u << 30; /* Q2.30: 30 bits kept through the squarings */
        for (uint32_t n = (uint32_t)p->n;;) {
            if (n & 1u) r = (uint32_t)((lux__mulu32(r, b) + (1u << 29)) >> 30);
            n >>= 1;
            if (!n) break;
            b = (uint32_t)((lux__mulu32(b, b) + (1u << 29)) >> 30);
        }
        return (lux_fixed)((r + (1u << 13)) >> 14);
    }
#else
    case LUX__POW_SQUARING: {
        float r = 1.0f, b = x;
        for (int n = p->n;;) {
            if (n & 1) r *= b;
            n >>= 1;
            if (!n) break;
            b *= b;
        }
        return r;
    }
#endif
    default: break;
    }
    return S_POW(x, p->s);
}

/* e_cm + a_cm a_cs, the part of a face's colour no light adds to (GL 1.5, section 2.14.1): per
 * state change from the material, per vertex under colour material. */
static inline void TAG(scene_colour)(const SCALAR *emission, const SCALAR *ambient, const SCALAR *model_ambient,
                                     SCALAR out[3])
{
    for (int k = 0; k < 3; k++) out[k] = S_ADD(emission[k], S_MUL(ambient[k], model_ambient[k]));
}

/* Derived state: recomputed only when the state it comes from changed (ctx->dirty). */
static void TAG(validate)(lux_context *ctx)
{
    TAG(lux__state) *st = ST(ctx);
    if (ctx->dirty & LUX__DIRTY_NORMAL_MATRIX) {
        /* computed from the matrix's own precision (30 fraction bits in fixed point) and rounded
         * once into SCALAR, which the per-vertex normal transform uses */
        MAT_SCALAR m[16];
        MAT_TO_M(&st->modelview[ctx->mv_top], m);
        /* N = inverse transpose = cofactor matrix / determinant; cofactor i (row-major) is
         * m[k0] m[k1] - m[k2] m[k3] (m column-major: a[r][c] = m[c*4+r]), as a table so that
         * its 18 products are one call site each (code size on a Cortex-M0) */
        static const uint8_t cofactor[9][4] = {{5, 10, 9, 6}, {9, 2, 1, 10}, {1, 6, 5, 2}, {8, 6, 4, 10}, {0, 10, 8, 2}, {4, 2, 0, 6}, {4, 9, 8, 5}, {8, 1, 0, 9}, {0, 5, 4, 1}};
        MAT_SCALAR cof[9];
        for (int i = 0; i < 9; i++) {
            const uint8_t *k = cofactor[i];
            cof[i] = M_SUB(M_MUL(m[k[0]], m[k[1]]), M_MUL(m[k[2]], m[k[3]]));
        }
        MAT_SCALAR det = M_DOT3(m[0], cof[0], m[4], cof[1], m[8], cof[2]); /* along the first row */
        if (det == M_ZERO) det = M_ONE; /* singular: the cofactors as they are */
        for (int i = 0; i < 9; i++) st->_normal_matrix[i] = M_TO_S(M_DIV(cof[i], det));
        /* GL_RESCALE_NORMAL: 1 / length of the third row of the inverse = third column of N */
        const SCALAR *n = st->_normal_matrix;
        SCALAR len = S_LENGTH3(n[2], n[5], n[8]);
        st->_rescale = len > S_ZERO ? S_DIV(S_ONE, len) : S_ONE;
    }
    if (ctx->dirty & LUX__DIRTY_LIGHTS) {
        for (int f = 0; f < 2; f++) {
            const TAG(lux__material_params) *M = &st->material[f];
            TAG(scene_colour)(M->emission, M->ambient, st->model_ambient, st->_base[f]);
            /* the shininess table is rebuilt only when the shininess changed */
            if (st->_shine[f].s != M->shininess) TAG(power_setup)(&st->_shine[f], M->shininess, st->_shine_table[f], f);
        }
        for (int i = 0; i < LUX_MAX_LIGHTS; i++) {
            TAG(lux__light_params) *L = &st->light[i];
            memcpy(L->_spot_unit, L->spot_direction, sizeof L->_spot_unit);
            if (!TAG(lux__normalize3)(L->_spot_unit)) { L->_spot_unit[0] = L->_spot_unit[1] = S_ZERO; L->_spot_unit[2] = -S_ONE; }
            SCALAR s, c;
            TAG(lux__sincos_deg)(L->spot_cutoff, &s, &c);
            L->_cos_cutoff = c;
            uint32_t kind = 0;
            if (L->position[3] != S_ZERO) {
                for (int k = 0; k < 3; k++) L->_point[k] = S_DIV(L->position[k], L->position[3]);
                if (L->attenuation[1] != S_ZERO || L->attenuation[2] != S_ZERO || L->attenuation[0] != S_ONE)
                    kind |= LUX__LIGHT_ATTENUATED;
            } else {
                kind |= LUX__LIGHT_DIRECTIONAL;
                memcpy(L->_vp_unit, L->position, sizeof L->_vp_unit);
                if (!TAG(lux__normalize3)(L->_vp_unit)) { L->_vp_unit[0] = L->_vp_unit[1] = S_ZERO; L->_vp_unit[2] = S_ONE; }
                SCALAR h[3] = {L->_vp_unit[0], L->_vp_unit[1], L->_vp_unit[2] + S_ONE};
                if (!TAG(lux__normalize3)(h)) { h[0] = h[1] = S_ZERO; h[2] = S_ONE; }
                memcpy(L->_h_infinite, h, sizeof h);
            }
            if (L->spot_cutoff != S_INT(180)) kind |= LUX__LIGHT_SPOT;
            TAG(power_setup)(&L->_spot_pow, L->spot_exponent, NULL, 0);
            uint8_t amb = 0, spec = 0;
            for (int k = 0; k < 3; k++) {
                if (L->ambient[k] != S_ZERO) amb = 3;
                if (L->specular[k] != S_ZERO) spec = 3;
            }
            L->_amb_faces[1] = amb; /* colour material: any material colour, either face */
            L->_spec_faces[1] = spec;
            L->_amb_faces[0] = L->_spec_faces[0] = 0;
            for (int f = 0; f < 2; f++)
                for (int k = 0; k < 3; k++) {
                    const TAG(lux__material_params) *M = &st->material[f];
                    L->_prod[f][0][k] = S_MUL(M->ambient[k], L->ambient[k]);
                    L->_prod[f][1][k] = S_MUL(M->diffuse[k], L->diffuse[k]);
                    L->_prod[f][2][k] = S_MUL(M->specular[k], L->specular[k]);
                    if (L->_prod[f][0][k] != S_ZERO) L->_amb_faces[0] |= (uint8_t)(1u << f);
                    if (L->_prod[f][2][k] != S_ZERO) L->_spec_faces[0] |= (uint8_t)(1u << f);
                }
            L->_kind = kind;
        }
    }
    ctx->dirty = 0;
}

/* The material colours of one face with colour material applied for the vertex colour `vc`. */
typedef struct TAG(face_material) {
    const SCALAR *ambient, *diffuse, *specular, *emission;
} TAG(face_material);

static void TAG(face_material_for)(const lux_context *ctx, int face, const SCALAR *vc, TAG(face_material) *fm)
{
    const TAG(lux__material_params) *M = &ctx->s.TAG(sel).material[face];
    fm->ambient = M->ambient; fm->diffuse = M->diffuse; fm->specular = M->specular; fm->emission = M->emission;
    if (!(ctx->enabled & LUX__EN_COLOR_MATERIAL)) return;
    if (ctx->cm_face != LUX_FRONT_AND_BACK && (ctx->cm_face == LUX_BACK) != (face == 1)) return;
    switch (ctx->cm_mode) {
    case LUX_AMBIENT: fm->ambient = vc; break;
    case LUX_DIFFUSE: fm->diffuse = vc; break;
    case LUX_SPECULAR: fm->specular = vc; break;
    case LUX_EMISSION: fm->emission = vc; break;
    default: fm->ambient = vc; fm->diffuse = vc; break;
    }
}

/* Light one vertex: eye-space position `eye` (Cartesian: divided by w), unit (or as
 * GL leaves it) eye-space normal n, vertex colour vc. Writes front (and back when two-sided).
 * Per light (GL 1.5, section 2.14.1): att spot (a_cm a_l + (n.L) d_cm d_l + (n.h)^s s_cm s_l),
 * with each factor computed only when the light's _kind and the face need it. */
LUX__ALWAYS_INLINE void TAG(light_vertex_with)(const lux_context *ctx, const SCALAR eye[3], const SCALAR n[3],
                                                     const SCALAR *vc, SCALAR out[2][4], const int faces, const int cm,
                                                     const int phong)
{
    const TAG(lux__state) *st = &ctx->s.TAG(sel);
    TAG(face_material) fm[2];
    SCALAR acc[2][3];
    for (int f = 0; f < faces; f++) {
        TAG(face_material_for)(ctx, f, vc, &fm[f]);
        if (cm) {
            TAG(scene_colour)(fm[f].emission, fm[f].ambient, st->model_ambient, acc[f]);
        } else {
            /* element by element: gcc -Os makes a 12-byte memcpy a library call (a byte loop in
             * a small firmware's libc), per vertex */
            acc[f][0] = st->_base[f][0]; acc[f][1] = st->_base[f][1]; acc[f][2] = st->_base[f][2];
        }
    }
    /* unit vector from the vertex to the eye, for the local viewer (the eye is at the origin) */
    SCALAR to_eye[3] = {S_ZERO, S_ZERO, S_ONE};
    SCALAR n_dot_e = n[2];
    if (ctx->local_viewer) {
        to_eye[0] = -eye[0]; to_eye[1] = -eye[1]; to_eye[2] = -eye[2];
        if (!TAG(unit3)(to_eye)) { to_eye[0] = to_eye[1] = S_ZERO; to_eye[2] = S_ONE; }
        n_dot_e = S_DOT3(n[0], to_eye[0], n[1], to_eye[1], n[2], to_eye[2]);
    }
    const uint32_t face_bits = faces == 2 ? 3u : 1u;
    uint32_t on = ctx->lights_on;
    for (int i = 0; on; i++, on >>= 1) {
        if (!(on & 1u)) continue;
        const TAG(lux__light_params) *L = &st->light[i];
        const uint32_t kind = L->_kind;
        /* the faces whose ambient and specular products can be non-zero */
        const uint32_t amb = L->_amb_faces[cm] & face_bits, spec_on = L->_spec_faces[cm] & face_bits;
        SCALAR vp[3], d = S_ZERO;
        TAG(lux__recip) inv_d = 0;
        if (kind & LUX__LIGHT_DIRECTIONAL) {
            vp[0] = L->_vp_unit[0]; vp[1] = L->_vp_unit[1]; vp[2] = L->_vp_unit[2]; /* (no memcpy call) */
        } else {
            vp[0] = S_SUB(L->_point[0], eye[0]); vp[1] = S_SUB(L->_point[1], eye[1]); vp[2] = S_SUB(L->_point[2], eye[2]);
            if (!amb) {
                /* n.L has the sign of n.(P - V): a face the light does not reach is known before
                 * the square root (about half of the vertices of a closed mesh, per light) */
                SCALAR side = S_DOT3(n[0], vp[0], n[1], vp[1], n[2], vp[2]);
                if (!(side > S_ZERO) && !(faces == 2 && side < S_ZERO)) continue;
            }
#if S_IS_FIXED
            /* the distance itself only for attenuation (a fourth 64-bit product in fixed point) */
            if (!(kind & LUX__LIGHT_ATTENUATED)) d = TAG(recip_length)(vp[0], vp[1], vp[2], &inv_d) ? S_ONE : S_ZERO;
            else
#endif
                d = TAG(length_recip)(vp[0], vp[1], vp[2], &inv_d);
            if (d > S_ZERO) { for (int k = 0; k < 3; k++) vp[k] = S_MUL_HI(vp[k], inv_d); }
            else { vp[0] = vp[1] = S_ZERO; vp[2] = S_ONE; }
        }
        SCALAR ndotl = S_DOT3(n[0], vp[0], n[1], vp[1], n[2], vp[2]);
        /* the faces the light reaches (n.L > 0 for them: the back face sees -n) */
        uint32_t lit = (ndotl > S_ZERO ? 1u : 0u) | (faces == 2 && ndotl < S_ZERO ? 2u : 0u);
        if (!lit && !amb) continue; /* nothing this light could add */
        SCALAR spot = S_ONE;
        if (kind & LUX__LIGHT_SPOT) {
            /* unit vector from the light to the vertex, against the spot direction */
            SCALAR c = -S_DOT3(vp[0], L->_spot_unit[0], vp[1], L->_spot_unit[1], vp[2], L->_spot_unit[2]);
            if (c < L->_cos_cutoff) continue; /* outside the cone: this light adds nothing */
            spot = TAG(power)(&L->_spot_pow, NULL, c);
        }
        int attenuated = 0;
        TAG(lux__recip) att = 0;
        if (kind & LUX__LIGHT_ATTENUATED) {
            SCALAR k = S_ADD(S_ADD(L->attenuation[0], S_MUL(L->attenuation[1], d)), S_MUL(S_MUL(L->attenuation[2], d), d));
            if (k > S_ZERO) { att = TAG(recip)(k); attenuated = 1; } /* k = 0: GL leaves it undefined */
        }
        SCALAR ndoth = S_ZERO;
        if ((lit & spec_on) && !phong) {
            if ((kind & LUX__LIGHT_DIRECTIONAL) && !ctx->local_viewer) {
                ndoth = S_DOT3(n[0], L->_h_infinite[0], n[1], L->_h_infinite[1], n[2], L->_h_infinite[2]);
            } else {
                /* n.h = n.(vp + e) / |vp + e|, with n.vp and n.e already known */
                TAG(lux__recip) inv_h;
                if (TAG(recip_length)(S_ADD(vp[0], to_eye[0]), S_ADD(vp[1], to_eye[1]), S_ADD(vp[2], to_eye[2]), &inv_h))
                    ndoth = S_MUL_HI(S_ADD(ndotl, n_dot_e), inv_h);
                else
                    ndoth = n[2]; /* h = 0: GL leaves it undefined; (0, 0, 1) */
            }
        }
        for (int f = 0; f < faces; f++) {
            const uint32_t bit = 1u << f;
            if (!((lit | amb) & bit)) continue;
            /* material x light colours: precomputed per state change unless colour material
             * replaces a material colour per vertex */
            SCALAR pa[3], pd[3], ps[3];
            const SCALAR *cpa = pa, *cpd = pd, *cps = ps;
            if (cm) {
                for (int k = 0; k < 3; k++) {
                    pa[k] = S_MUL(fm[f].ambient[k], L->ambient[k]);
                    pd[k] = S_MUL(fm[f].diffuse[k], L->diffuse[k]);
                    ps[k] = S_MUL(fm[f].specular[k], L->specular[k]);
                }
            } else {
                cpa = L->_prod[f][0]; cpd = L->_prod[f][1]; cps = L->_prod[f][2];
            }
            /* the ambient, diffuse and specular weights of this face, spot factor included */
            SCALAR wa = (amb & bit) ? spot : S_ZERO, wd = S_ZERO, ws = S_ZERO;
            if (lit & bit) {
                SCALAR nl = f ? -ndotl : ndotl;
                wd = nl;
                if (spec_on & bit) {
                    SCALAR x;
                    if (phong) {
                        /* the course notes' Phong: r = 2 (n.l) n - l against the view vector, with
                         * this face's normal */
                        SCALAR two_nl = S_ADD(nl, nl), nn[3] = {f ? -n[0] : n[0], f ? -n[1] : n[1], f ? -n[2] : n[2]};
                        SCALAR r[3] = {S_SUB(S_MUL(two_nl, nn[0]), vp[0]), S_SUB(S_MUL(two_nl, nn[1]), vp[1]), S_SUB(S_MUL(two_nl, nn[2]), vp[2])};
                        x = S_DOT3(r[0], to_eye[0], r[1], to_eye[1], r[2], to_eye[2]);
                    } else {
                        x = f ? -ndoth : ndoth;
                    }
                    ws = TAG(power)(&st->_shine[f], st->_shine_table[st->_shine[f].table], x);
                }
                if (kind & LUX__LIGHT_SPOT) { wd = S_MUL(wd, spot); ws = S_MUL(ws, spot); }
            }
            for (int k = 0; k < 3; k++) {
                SCALAR c = S_DOT3(wa, cpa[k], wd, cpd[k], ws, cps[k]);
                acc[f][k] = S_ADD(acc[f][k], attenuated ? S_MUL_HI(c, att) : c);
            }
        }
    }
    for (int f = 0; f < faces; f++) {
        for (int k = 0; k < 3; k++) out[f][k] = TAG(clamp01)(acc[f][k]);
        out[f][3] = TAG(clamp01)(fm[f].diffuse[3]);
    }
    if (faces == 1) for (int k = 0; k < 4; k++) out[1][k] = out[0][k]; /* (no memcpy call) */
}

static void TAG(light_vertex)(const lux_context *ctx, const SCALAR eye[3], const SCALAR n[3], const SCALAR *vc,
                              SCALAR out[2][4])
{
    const int faces = ctx->two_side ? 2 : 1;
    const int cm = (ctx->enabled & LUX__EN_COLOR_MATERIAL) != 0;
    const int phong = (ctx->enabled & LUX__EN_PHONG) != 0;
    /* the common case (one face, material colours, Blinn) compiled on its own, with the state's
     * choices as constants: the compiler keeps the sums in registers and drops the other paths
     * (6% of S4's instructions on x86-64). Not when optimising for size: 1.6 KB more code on a
     * Cortex-M0 for 0.5% of the bunny frame. */
#if !defined(__OPTIMIZE_SIZE__)
    if (faces == 1 && !cm && !phong) TAG(light_vertex_with)(ctx, eye, n, vc, out, 1, 0, 0);
    else
#endif
        TAG(light_vertex_with)(ctx, eye, n, vc, out, faces, cm, phong);
}

#if !S_IS_FIXED && !defined(__OPTIMIZE_SIZE__)
/* ---- the same lighting for LUX__LANES vertices at once (structure of arrays) ----
 *
 * light_vertex_with with Blinn's specular (one face or two, colour material or not) lane by lane:
 * each lane takes the very operations of the one-vertex code in the same order, so its colours
 * are the same bits (tests/core/test_light_lanes.c). Where that code branches on a vertex's
 * values (a light behind the surface, outside its cone, k <= 0), every lane computes and a mask
 * keeps what it would have; a light whose mask is empty for all the lanes is left there, as the
 * one-vertex code leaves it per vertex. The loops over lanes have a constant count and no branch,
 * for the compiler to vectorise (pipe_float.c's flags in the Makefile let it: sqrtf without errno,
 * selects over values computed anyway). Float only: the fixed-point pipeline's products need 64
 * bits, which no vector unit of its targets has, and its Cortex-M0 code must stay small. */
#define LUX__LANES 8
typedef struct TAG(lux__lanes) {
    float ex[LUX__LANES], ey[LUX__LANES], ez[LUX__LANES]; /* eye position (Cartesian) */
    float nx[LUX__LANES], ny[LUX__LANES], nz[LUX__LANES]; /* eye normal, as the normal stage left it */
    float vc[4][LUX__LANES];                              /* vertex colour (colour material, unlit) */
    float out[4][LUX__LANES];                             /* the front colour */
    float back[4][LUX__LANES];                            /* the back colour (two-sided lighting) */
} TAG(lux__lanes);

/* Whether light_lanes computes what light_vertex would for this state. */
static int TAG(lanes_apply)(const lux_context *ctx)
{
    return !(ctx->enabled & LUX__EN_PHONG);
}

static int TAG(any_lane)(const int32_t *m)
{
    int32_t a = 0;
    for (int i = 0; i < LUX__LANES; i++) a |= m[i];
    return a != 0;
}

/* |v| and 1/|v| per lane as length_recip: the common range in the loop, the rest one by one. */
static void TAG(length_recip_lanes)(const float *x, const float *y, const float *z, float *len, float *inv)
{
    int32_t slow[LUX__LANES];
    for (int i = 0; i < LUX__LANES; i++) {
        float q = x[i] * x[i] + y[i] * y[i] + z[i] * z[i];
        int32_t fast = (q > 1e-30f) & (q < 1e30f);
        float d = sqrtf(fast ? q : 1.0f), r = 1.0f / d; /* (every operation before the selects) */
        len[i] = fast ? d : 0.0f;
        inv[i] = r;
        slow[i] = !fast;
    }
    if (TAG(any_lane)(slow))
        for (int i = 0; i < LUX__LANES; i++)
            if (slow[i]) len[i] = TAG(length_recip)(x[i], y[i], z[i], &inv[i]);
}

/* v to unit length per lane as lux__normalize3 (a lane it leaves unchanged: ok 0) */
static void TAG(normalize_lanes)(float *x, float *y, float *z, int32_t *ok)
{
    int32_t slow[LUX__LANES];
    for (int i = 0; i < LUX__LANES; i++) {
        float len2 = x[i] * x[i] + y[i] * y[i] + z[i] * z[i];
        int32_t fast = (len2 > 1e-30f) & (len2 < 1e30f);
        float inv = 1.0f / sqrtf(fast ? len2 : 1.0f), ux = x[i] * inv, uy = y[i] * inv, uz = z[i] * inv;
        x[i] = fast ? ux : x[i];
        y[i] = fast ? uy : y[i];
        z[i] = fast ? uz : z[i];
        ok[i] = fast;
        slow[i] = !fast;
    }
    if (TAG(any_lane)(slow))
        for (int i = 0; i < LUX__LANES; i++)
            if (slow[i]) {
                float v[3] = {x[i], y[i], z[i]};
                ok[i] = TAG(lux__normalize3)(v);
                x[i] = v[0]; y[i] = v[1]; z[i] = v[2];
            }
}

/* x^s per lane, as power (its mode is the state's, the same for every lane) */
static void TAG(power_lanes)(const TAG(lux__power) *p, const float *x, float *out)
{
    enum { B = LUX__LANES };
    switch (p->mode) {
    case LUX__POW_ONE:
        for (int i = 0; i < B; i++) out[i] = S_ONE;
        return;
    case LUX__POW_LINEAR:
        for (int i = 0; i < B; i++) out[i] = x[i] > S_ZERO ? x[i] : S_ZERO;
        return;
    case LUX__POW_SQUARING: {
        float b[B];
        for (int i = 0; i < B; i++) { out[i] = 1.0f; b[i] = x[i]; }
        for (int n = p->n;;) {
            if (n & 1) for (int i = 0; i < B; i++) out[i] *= b[i];
            n >>= 1;
            if (!n) break;
            for (int i = 0; i < B; i++) b[i] *= b[i];
        }
        for (int i = 0; i < B; i++) out[i] = x[i] > S_ZERO ? out[i] : S_ZERO;
        return;
    }
    default:
        for (int i = 0; i < B; i++) out[i] = TAG(power)(p, NULL, x[i]);
        return;
    }
}

/* Light the lanes' vertices (TAG(lanes_apply) holds). cm: colour material is on; faces: 2 with
 * two-sided lighting (the back face sees -n), else 1. Both are constants in each of
 * light_lanes' four calls, so that a copy makes no lane array it does not read. */
LUX__ALWAYS_INLINE void TAG(light_lanes_with)(const lux_context *ctx, TAG(lux__lanes) *v, const int cm, const int faces)
{
    enum { B = LUX__LANES };
    const TAG(lux__state) *st = &ctx->s.TAG(sel);
    /* each face's material, per lane: colour material puts the vertex colour in some of it
     * (face_material_for), and that face's sums then start from its e + a a_s (scene_colour) */
    float mat[2][4][4][B]; /* face; ambient, diffuse, specular, emission; channel; lane */
    float acc[2][3][B];
    for (int f = 0; f < faces; f++) {
        if (cm) {
            /* face_material_for's rule, with no colour: what it takes from the vertex comes out NULL */
            TAG(face_material) fm;
            TAG(face_material_for)(ctx, f, NULL, &fm);
            const SCALAR *src[4] = {fm.ambient, fm.diffuse, fm.specular, fm.emission};
            for (int m = 0; m < 4; m++)
                for (int k = 0; k < 4; k++)
                    for (int i = 0; i < B; i++) mat[f][m][k][i] = src[m] ? src[m][k] : v->vc[k][i];
            for (int k = 0; k < 3; k++)
                for (int i = 0; i < B; i++) acc[f][k][i] = S_ADD(mat[f][3][k][i], S_MUL(mat[f][0][k][i], st->model_ambient[k]));
        } else {
            for (int k = 0; k < 3; k++)
                for (int i = 0; i < B; i++) acc[f][k][i] = st->_base[f][k];
        }
    }
    /* the unit vector to the eye (local viewer) and n.e */
    float tx[B], ty[B], tz[B], nde[B];
    if (ctx->local_viewer) {
        int32_t ok[B];
        for (int i = 0; i < B; i++) { tx[i] = -v->ex[i]; ty[i] = -v->ey[i]; tz[i] = -v->ez[i]; }
        TAG(normalize_lanes)(tx, ty, tz, ok);
        for (int i = 0; i < B; i++) {
            tx[i] = ok[i] ? tx[i] : S_ZERO; ty[i] = ok[i] ? ty[i] : S_ZERO; tz[i] = ok[i] ? tz[i] : S_ONE;
            nde[i] = S_DOT3(v->nx[i], tx[i], v->ny[i], ty[i], v->nz[i], tz[i]);
        }
    } else {
        for (int i = 0; i < B; i++) { tx[i] = S_ZERO; ty[i] = S_ZERO; tz[i] = S_ONE; nde[i] = v->nz[i]; }
    }
    const uint32_t face_bits = faces == 2 ? 3u : 1u;
    uint32_t on = ctx->lights_on;
    for (int li = 0; on; li++, on >>= 1) {
        if (!(on & 1u)) continue;
        const TAG(lux__light_params) *L = &st->light[li];
        const uint32_t kind = L->_kind;
        /* the faces whose ambient and specular products can be non-zero */
        const uint32_t amb = L->_amb_faces[cm] & face_bits, spec_on = L->_spec_faces[cm] & face_bits;
        const int directional = (kind & LUX__LIGHT_DIRECTIONAL) != 0;
        float px[B], py[B], pz[B], d[B], ndotl[B], spot[B], att[B];
        int32_t keep[B]; /* the lanes this light may add to */
        if (directional) {
            for (int i = 0; i < B; i++) {
                px[i] = L->_vp_unit[0]; py[i] = L->_vp_unit[1]; pz[i] = L->_vp_unit[2];
                d[i] = S_ZERO; keep[i] = 1;
            }
        } else {
            float inv_d[B];
            for (int i = 0; i < B; i++) {
                px[i] = L->_point[0] - v->ex[i]; py[i] = L->_point[1] - v->ey[i]; pz[i] = L->_point[2] - v->ez[i];
                /* (light_vertex_with leaves a vertex the light does not face before the root) */
                float side = S_DOT3(v->nx[i], px[i], v->ny[i], py[i], v->nz[i], pz[i]);
                keep[i] = (amb != 0) | (side > S_ZERO) | (faces == 2 && side < S_ZERO);
            }
            if (!TAG(any_lane)(keep)) continue;
            TAG(length_recip_lanes)(px, py, pz, d, inv_d);
            for (int i = 0; i < B; i++) {
                int32_t some = d[i] > S_ZERO;
                float ux = px[i] * inv_d[i], uy = py[i] * inv_d[i], uz = pz[i] * inv_d[i];
                px[i] = some ? ux : S_ZERO;
                py[i] = some ? uy : S_ZERO;
                pz[i] = some ? uz : S_ONE;
            }
        }
        for (int i = 0; i < B; i++) {
            ndotl[i] = S_DOT3(v->nx[i], px[i], v->ny[i], py[i], v->nz[i], pz[i]);
            keep[i] &= (ndotl[i] > S_ZERO) | (faces == 2 && ndotl[i] < S_ZERO) | (amb != 0);
            /* 1 where the one-vertex code does not multiply: x 1 is x, bit for bit */
            spot[i] = S_ONE;
            att[i] = S_ONE;
        }
        if (!TAG(any_lane)(keep)) continue;
        if (kind & LUX__LIGHT_SPOT) {
            float c[B];
            for (int i = 0; i < B; i++) {
                c[i] = -S_DOT3(px[i], L->_spot_unit[0], py[i], L->_spot_unit[1], pz[i], L->_spot_unit[2]);
                keep[i] &= !(c[i] < L->_cos_cutoff);
            }
            if (!TAG(any_lane)(keep)) continue;
            TAG(power_lanes)(&L->_spot_pow, c, spot);
        }
        if (kind & LUX__LIGHT_ATTENUATED)
            for (int i = 0; i < B; i++) {
                float k = S_ADD(S_ADD(L->attenuation[0], S_MUL(L->attenuation[1], d[i])), S_MUL(S_MUL(L->attenuation[2], d[i]), d[i]));
                att[i] = 1.0f / (k > S_ZERO ? k : 1.0f); /* k = 0: GL leaves it undefined, not scaled */
            }
        float ndoth[B];
        if (spec_on) {
            if (directional && !ctx->local_viewer) {
                for (int i = 0; i < B; i++)
                    ndoth[i] = S_DOT3(v->nx[i], L->_h_infinite[0], v->ny[i], L->_h_infinite[1], v->nz[i], L->_h_infinite[2]);
            } else {
                float hx[B], hy[B], hz[B], hlen[B], inv_h[B];
                for (int i = 0; i < B; i++) { hx[i] = px[i] + tx[i]; hy[i] = py[i] + ty[i]; hz[i] = pz[i] + tz[i]; }
                TAG(length_recip_lanes)(hx, hy, hz, hlen, inv_h);
                /* h = 0: GL leaves it undefined; (0, 0, 1) */
                for (int i = 0; i < B; i++) {
                    float h = (ndotl[i] + nde[i]) * inv_h[i];
                    ndoth[i] = hlen[i] > S_ZERO ? h : v->nz[i];
                }
            }
        }
        for (int f = 0; f < faces; f++) {
            const int32_t amb_f = (amb >> f) & 1u, spec_f = (spec_on >> f) & 1u;
            float ws[B]; /* (n.h)^s of this face (the back face sees -n) */
            if (spec_f) {
                float x[B];
                for (int i = 0; i < B; i++) x[i] = f ? -ndoth[i] : ndoth[i];
                TAG(power_lanes)(&st->_shine[f], x, ws);
            } else {
                for (int i = 0; i < B; i++) ws[i] = S_ZERO;
            }
            /* material x light colours: the state's products, or per lane under colour material */
            float pr[3][3][B]; /* ambient, diffuse, specular; channel; lane */
            if (cm)
                for (int t = 0; t < 3; t++) {
                    const SCALAR *lc = t == 0 ? L->ambient : t == 1 ? L->diffuse : L->specular;
                    for (int k = 0; k < 3; k++)
                        for (int i = 0; i < B; i++) pr[t][k][i] = S_MUL(mat[f][t][k][i], lc[k]);
                }
#define LUX__PR(t, k) (cm ? pr[t][k][i] : L->_prod[f][t][k])
            for (int i = 0; i < B; i++) {
                float nl = f ? -ndotl[i] : ndotl[i];
                int32_t lit = nl > S_ZERO, keep_f = keep[i] & (lit | amb_f);
                float wa = amb_f ? spot[i] : S_ZERO, wd = (lit ? nl : S_ZERO) * spot[i], w_s = (lit ? ws[i] : S_ZERO) * spot[i];
                float c0 = S_DOT3(wa, LUX__PR(0, 0), wd, LUX__PR(1, 0), w_s, LUX__PR(2, 0)) * att[i];
                float c1 = S_DOT3(wa, LUX__PR(0, 1), wd, LUX__PR(1, 1), w_s, LUX__PR(2, 1)) * att[i];
                float c2 = S_DOT3(wa, LUX__PR(0, 2), wd, LUX__PR(1, 2), w_s, LUX__PR(2, 2)) * att[i];
                float s0 = acc[f][0][i] + c0, s1 = acc[f][1][i] + c1, s2 = acc[f][2][i] + c2;
                acc[f][0][i] = keep_f ? s0 : acc[f][0][i];
                acc[f][1][i] = keep_f ? s1 : acc[f][1][i];
                acc[f][2][i] = keep_f ? s2 : acc[f][2][i];
            }
#undef LUX__PR
        }
    }
    for (int f = 0; f < faces; f++) {
        float (*out)[B] = f ? v->back : v->out;
        for (int k = 0; k < 3; k++)
            for (int i = 0; i < B; i++) out[k][i] = TAG(clamp01)(acc[f][k][i]);
        for (int i = 0; i < B; i++) out[3][i] = TAG(clamp01)(cm ? mat[f][1][3][i] : st->material[f].diffuse[3]);
    }
}

static void TAG(light_lanes)(const lux_context *ctx, TAG(lux__lanes) *v)
{
    const int cm = (ctx->enabled & LUX__EN_COLOR_MATERIAL) != 0;
    if (ctx->two_side) {
        if (cm) TAG(light_lanes_with)(ctx, v, 1, 2);
        else TAG(light_lanes_with)(ctx, v, 0, 2);
    } else {
        if (cm) TAG(light_lanes_with)(ctx, v, 1, 1);
        else TAG(light_lanes_with)(ctx, v, 0, 1);
    }
}
#endif

/* Per-pixel shading is on: the vertex stage only transforms, the raster lights each pixel. */
static int TAG(per_pixel)(const lux_context *ctx)
{
    return ctx->shade_model == LUX_PHONG && (ctx->enabled & LUX__EN_LIGHTING) && !ctx->deferred;
}

/* GL's V in Cartesian form: the eye position divided by its w (unless w is 1 or 0). */
LUX__ALWAYS_INLINE void TAG(eye_cartesian)(const SCALAR eye4[4], SCALAR eye[3])
{
    for (int k = 0; k < 3; k++)
        eye[k] = (eye4[3] != S_ONE && eye4[3] != S_ZERO) ? S_DIV(eye4[k], eye4[3]) : eye4[k];
}

/* Eye position (divided by w, GL's V in Cartesian form) and the eye normal as GL's normal stage
 * leaves it (normalised or rescaled when asked). */
static void TAG(eye_and_normal)(const lux_context *ctx, const SCALAR eye4[4], const SCALAR *normal, SCALAR eye[3],
                                SCALAR n[3])
{
    const TAG(lux__state) *st = &ctx->s.TAG(sel);
    const SCALAR *N = st->_normal_matrix;
    for (int r = 0; r < 3; r++) n[r] = S_DOT3(N[r * 3], normal[0], N[r * 3 + 1], normal[1], N[r * 3 + 2], normal[2]);
    if (ctx->enabled & LUX__EN_NORMALIZE) {
        (void)TAG(unit3)(n);
    } else if (ctx->enabled & LUX__EN_RESCALE) {
        for (int k = 0; k < 3; k++) n[k] = S_MUL(n[k], st->_rescale);
    }
    TAG(eye_cartesian)(eye4, eye);
}

/* primitive.inc: object position p (pfrac fraction bits) to eye4 and out's clip coordinates */
static void TAG(transform)(const lux_context *ctx, const SCALAR p[4], int pfrac, SCALAR eye4[4],
                           TAG(lux__lit_vertex) *out);

/* Transform and light one vertex (object position p with pfrac fraction bits, normal, colour) into
 * a lit vertex. */
static void TAG(process_vertex)(const lux_context *ctx, const SCALAR p[4], int pfrac, const SCALAR *normal,
                                const SCALAR *vc, TAG(lux__lit_vertex) *out)
{
    SCALAR eye4[4];
    TAG(transform)(ctx, p, pfrac, eye4, out);
    if (!(ctx->enabled & LUX__EN_LIGHTING) || TAG(per_pixel)(ctx)) {
        /* unlit, or lit per pixel: the vertex carries its colour (colour material's input) */
        for (int k = 0; k < 4; k++) out->color[0][k] = out->color[1][k] = vc[k];
        if (TAG(per_pixel)(ctx)) TAG(eye_and_normal)(ctx, eye4, normal, out->eye, out->normal);
        return;
    }
    SCALAR eye[3], n[3];
    TAG(eye_and_normal)(ctx, eye4, normal, eye, n);
    TAG(light_vertex)(ctx, eye, n, vc, out->color);
}

void TAG(lux__lit_color)(lux_context *ctx, const SCALAR pos[4], const SCALAR n[3], SCALAR front[4], SCALAR back[4])
{
    LUX__CHECK(ctx);
    if (!pos || !n) { lux__error(ctx, LUX_INVALID_VALUE); return; }
    if (ctx->dirty) TAG(validate)(ctx);
    const TAG(lux__state) *st = &ctx->s.TAG(sel);
    SCALAR out[2][4];
    if (!(ctx->enabled & LUX__EN_LIGHTING)) {
        for (int k = 0; k < 4; k++) out[0][k] = out[1][k] = st->current_color[k];
    } else {
        SCALAR eye4[4], eye[3], nn[3];
        MAT_APPLY(&st->modelview[ctx->mv_top], pos, eye4);
        TAG(eye_and_normal)(ctx, eye4, n, eye, nn);
        TAG(light_vertex)(ctx, eye, nn, st->current_color, out);
    }
    if (front) memcpy(front, out[0], sizeof(SCALAR) * 4);
    if (back) memcpy(back, out[1], sizeof(SCALAR) * 4);
}

/* The raster's per-pixel shading (lux__shade_fn): the lighting equation at the interpolated eye
 * position and normal (renormalised: interpolation shortens it), with the interpolated vertex
 * colour as colour material's input. */
void TAG(lux__shade_pixel)(const void *user, const int32_t var[LUX__VARYINGS], const int64_t color[4], int back,
                           unsigned out[4])
{
    const lux_context *ctx = (const lux_context *)user;
    SCALAR eye[3], n[3], vc[4], lit[2][4];
    for (int k = 0; k < 3; k++) { eye[k] = S_FROM_FIXED(var[k]); n[k] = S_FROM_FIXED(var[3 + k]); }
    (void)TAG(lux__normalize3)(n);
    for (int k = 0; k < 4; k++) {
        int64_t c = color[k] < 0 ? 0 : color[k] > ((int64_t)255 << 16) ? ((int64_t)255 << 16) : color[k];
        vc[k] = S_FROM_FIXED((lux_fixed)(c / 255)); /* level * 2^16 / 255 = S15.16 of the colour */
    }
    TAG(light_vertex)(ctx, eye, n, vc, lit);
    for (int k = 0; k < 4; k++) out[k] = (unsigned)S_TO_UNIT_INT(TAG(clamp01)(lit[back ? 1 : 0][k]), 255);
}
