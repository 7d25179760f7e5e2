/* Template: per-vertex transform and the GL 1.x lighting equation (OpenGL 1.5 specification,
 * section 2.14.1; written out once in include/lux/lux.h). Inputs: SCALAR, TAG, S_* (scalar_*.h),
 * and state.inc included before (ST, mat_apply4, clamp01). */

/* Derived state: recomputed only when the state it comes from changed (ctx->dirty). */
static void TAG(validate)(lux_context *ctx)
{
    TAG(lux__state) *st = ST(ctx);
    if (ctx->dirty & LUX__DIRTY_NORMAL_MATRIX) {
        const SCALAR *m = st->modelview[ctx->mv_top];
        /* a[r][c] = m[c*4+r]; N = inverse transpose = cofactor matrix / determinant */
#define A(r, c) m[(c) * 4 + (r)]
        SCALAR cof[9];
        cof[0] = S_SUB(S_MUL(A(1, 1), A(2, 2)), S_MUL(A(1, 2), A(2, 1)));
        cof[1] = S_SUB(S_MUL(A(1, 2), A(2, 0)), S_MUL(A(1, 0), A(2, 2)));
        cof[2] = S_SUB(S_MUL(A(1, 0), A(2, 1)), S_MUL(A(1, 1), A(2, 0)));
        cof[3] = S_SUB(S_MUL(A(0, 2), A(2, 1)), S_MUL(A(0, 1), A(2, 2)));
        cof[4] = S_SUB(S_MUL(A(0, 0), A(2, 2)), S_MUL(A(0, 2), A(2, 0)));
        cof[5] = S_SUB(S_MUL(A(0, 1), A(2, 0)), S_MUL(A(0, 0), A(2, 1)));
        cof[6] = S_SUB(S_MUL(A(0, 1), A(1, 2)), S_MUL(A(0, 2), A(1, 1)));
        cof[7] = S_SUB(S_MUL(A(0, 2), A(1, 0)), S_MUL(A(0, 0), A(1, 2)));
        cof[8] = S_SUB(S_MUL(A(0, 0), A(1, 1)), S_MUL(A(0, 1), A(1, 0)));
        SCALAR det = S_DOT3(A(0, 0), cof[0], A(0, 1), cof[1], A(0, 2), cof[2]);
#undef A
        for (int i = 0; i < 9; i++) st->_normal_matrix[i] = det != S_ZERO ? S_DIV(cof[i], det) : cof[i];
        /* GL_RESCALE_NORMAL: 1 / length of the third row of the inverse = third column of N */
        const SCALAR *n = st->_normal_matrix;
        SCALAR len = S_LENGTH3(n[2], n[5], n[8]);
        st->_rescale = len > S_ZERO ? S_DIV(S_ONE, len) : S_ONE;
    }
    if (ctx->dirty & LUX__DIRTY_LIGHTS) {
        for (int i = 0; i < LUX_MAX_LIGHTS; i++) {
            TAG(lux__light_params) *L = &st->light[i];
            memcpy(L->_spot_unit, L->spot_direction, sizeof L->_spot_unit);
            if (!TAG(lux__normalize3)(L->_spot_unit)) { L->_spot_unit[0] = L->_spot_unit[1] = S_ZERO; L->_spot_unit[2] = -S_ONE; }
            SCALAR s, c;
            TAG(lux__sincos_deg)(L->spot_cutoff, &s, &c);
            L->_cos_cutoff = c;
            if (L->position[3] != S_ZERO) {
                for (int k = 0; k < 3; k++) L->_point[k] = S_DIV(L->position[k], L->position[3]);
            } else {
                memcpy(L->_vp_unit, L->position, sizeof L->_vp_unit);
                if (!TAG(lux__normalize3)(L->_vp_unit)) { L->_vp_unit[0] = L->_vp_unit[1] = S_ZERO; L->_vp_unit[2] = S_ONE; }
                SCALAR h[3] = {L->_vp_unit[0], L->_vp_unit[1], L->_vp_unit[2] + S_ONE};
                if (!TAG(lux__normalize3)(h)) { h[0] = h[1] = S_ZERO; h[2] = S_ONE; }
                memcpy(L->_h_infinite, h, sizeof h);
            }
            for (int f = 0; f < 2; f++)
                for (int k = 0; k < 3; k++) {
                    const TAG(lux__material_params) *M = &st->material[f];
                    L->_prod[f][0][k] = S_MUL(M->ambient[k], L->ambient[k]);
                    L->_prod[f][1][k] = S_MUL(M->diffuse[k], L->diffuse[k]);
                    L->_prod[f][2][k] = S_MUL(M->specular[k], L->specular[k]);
                }
        }
    }
    ctx->dirty = 0;
}

/* The material colours of one face with colour material applied for the vertex colour `vc`. */
typedef struct TAG(face_material) {
    const SCALAR *ambient, *diffuse, *specular, *emission;
    SCALAR shininess;
} TAG(face_material);

static void TAG(face_material_for)(const lux_context *ctx, int face, const SCALAR *vc, TAG(face_material) *fm)
{
    const TAG(lux__material_params) *M = &ctx->s.TAG(sel).material[face];
    fm->ambient = M->ambient; fm->diffuse = M->diffuse; fm->specular = M->specular; fm->emission = M->emission;
    fm->shininess = M->shininess;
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
 * GL leaves it) eye-space normal n, vertex colour vc. Writes front (and back when two-sided). */
static void TAG(light_vertex)(const lux_context *ctx, const SCALAR eye[3], const SCALAR n[3], const SCALAR *vc,
                              SCALAR out[2][4])
{
    const TAG(lux__state) *st = &ctx->s.TAG(sel);
    int faces = ctx->two_side ? 2 : 1;
    TAG(face_material) fm[2];
    SCALAR acc[2][3];
    for (int f = 0; f < faces; f++) {
        TAG(face_material_for)(ctx, f, vc, &fm[f]);
        for (int k = 0; k < 3; k++)
            acc[f][k] = S_ADD(fm[f].emission[k], S_MUL(fm[f].ambient[k], st->model_ambient[k]));
    }
    /* unit vector from the vertex to the eye, for the local viewer (the eye is at the origin) */
    SCALAR to_eye[3] = {S_ZERO, S_ZERO, S_ONE};
    if (ctx->local_viewer) {
        to_eye[0] = -eye[0]; to_eye[1] = -eye[1]; to_eye[2] = -eye[2];
        if (!TAG(lux__normalize3)(to_eye)) { to_eye[0] = to_eye[1] = S_ZERO; to_eye[2] = S_ONE; }
    }
    const int cm = (ctx->enabled & LUX__EN_COLOR_MATERIAL) != 0;
    uint32_t on = ctx->lights_on;
    for (int i = 0; on; i++, on >>= 1) {
        if (!(on & 1u)) continue;
        const TAG(lux__light_params) *L = &st->light[i];
        SCALAR vp[3], h[3], scale = S_ONE; /* spot factor */
        TAG(lux__recip) att = S_RECIP_HI(S_ONE);
        int attenuated = 0;
        int have_h = 0;
        if (L->position[3] == S_ZERO) {
            memcpy(vp, L->_vp_unit, sizeof vp);
            if (!ctx->local_viewer) { memcpy(h, L->_h_infinite, sizeof h); have_h = 1; }
        } else {
            vp[0] = S_SUB(L->_point[0], eye[0]); vp[1] = S_SUB(L->_point[1], eye[1]); vp[2] = S_SUB(L->_point[2], eye[2]);
            SCALAR d = S_LENGTH3(vp[0], vp[1], vp[2]);
            if (d > S_ZERO) { /* one reciprocal for the three components */
                TAG(lux__recip) inv_d = S_RECIP_HI(d);
                for (int k = 0; k < 3; k++) vp[k] = S_MUL_HI(vp[k], inv_d);
            }
            else { vp[0] = vp[1] = S_ZERO; vp[2] = S_ONE; }
            if (L->attenuation[1] != S_ZERO || L->attenuation[2] != S_ZERO || L->attenuation[0] != S_ONE) {
                SCALAR k = S_ADD(S_ADD(L->attenuation[0], S_MUL(L->attenuation[1], d)), S_MUL(S_MUL(L->attenuation[2], d), d));
                if (k > S_ZERO) { att = S_RECIP_HI(k); attenuated = 1; } /* k = 0: GL leaves it undefined */
            }
        }
        if (L->spot_cutoff != S_INT(180)) {
            /* unit vector from the light to the vertex, against the spot direction */
            SCALAR c = -S_DOT3(vp[0], L->_spot_unit[0], vp[1], L->_spot_unit[1], vp[2], L->_spot_unit[2]);
            if (c < L->_cos_cutoff) continue; /* outside the cone: this light adds nothing */
            scale = S_MUL(scale, S_POW(c > S_ZERO ? c : S_ZERO, L->spot_exponent));
        }
        SCALAR ndotl = S_DOT3(n[0], vp[0], n[1], vp[1], n[2], vp[2]);
        SCALAR ndoth = S_ZERO;
        /* a face the light does not reach (n.L <= 0 for it) has no diffuse or specular term */
        int reached = ndotl > S_ZERO || (faces == 2 && ndotl < S_ZERO);
        if (reached && !(ctx->enabled & LUX__EN_PHONG)) {
            if (!have_h) {
                h[0] = S_ADD(vp[0], to_eye[0]); h[1] = S_ADD(vp[1], to_eye[1]); h[2] = S_ADD(vp[2], to_eye[2]);
                if (!TAG(lux__normalize3)(h)) { h[0] = h[1] = S_ZERO; h[2] = S_ONE; }
            }
            ndoth = S_DOT3(n[0], h[0], n[1], h[1], n[2], h[2]);
        }
        for (int f = 0; f < faces; f++) {
            /* the back face sees the negated normal: n.L and n.h change sign */
            SCALAR nl = f ? -ndotl : ndotl;
            SCALAR t[3];
            /* material x light colours: precomputed per state change unless colour material
             * replaces a material colour per vertex */
            SCALAR pa[3], pd[3], ps[3];
            if (cm) {
                for (int k = 0; k < 3; k++) {
                    pa[k] = S_MUL(fm[f].ambient[k], L->ambient[k]);
                    pd[k] = S_MUL(fm[f].diffuse[k], L->diffuse[k]);
                    ps[k] = S_MUL(fm[f].specular[k], L->specular[k]);
                }
            } else {
                memcpy(pa, L->_prod[f][0], sizeof pa);
                memcpy(pd, L->_prod[f][1], sizeof pd);
                memcpy(ps, L->_prod[f][2], sizeof ps);
            }
            for (int k = 0; k < 3; k++) t[k] = pa[k];
            if (nl > S_ZERO) {
                SCALAR spec;
                if (ctx->enabled & LUX__EN_PHONG) {
                    /* the course notes' Phong: r = 2 (n.l) n - l against the view vector, with
                     * this face's normal */
                    SCALAR two_nl = S_ADD(nl, nl), nn[3] = {f ? -n[0] : n[0], f ? -n[1] : n[1], f ? -n[2] : n[2]};
                    SCALAR r[3] = {S_SUB(S_MUL(two_nl, nn[0]), vp[0]), S_SUB(S_MUL(two_nl, nn[1]), vp[1]), S_SUB(S_MUL(two_nl, nn[2]), vp[2])};
                    SCALAR x = S_DOT3(r[0], to_eye[0], r[1], to_eye[1], r[2], to_eye[2]);
                    spec = S_POW(x > S_ZERO ? x : S_ZERO, fm[f].shininess);
                } else {
                    SCALAR x = f ? -ndoth : ndoth;
                    spec = S_POW(x > S_ZERO ? x : S_ZERO, fm[f].shininess);
                }
                for (int k = 0; k < 3; k++)
                    t[k] = S_ADD(S_ADD(t[k], S_MUL(nl, pd[k])), S_MUL(spec, ps[k]));
            }
            for (int k = 0; k < 3; k++) {
                SCALAR c = S_MUL(scale, t[k]);
                acc[f][k] = S_ADD(acc[f][k], attenuated ? S_MUL_HI(c, att) : c);
            }
        }
    }
    for (int f = 0; f < faces; f++) {
        for (int k = 0; k < 3; k++) out[f][k] = TAG(clamp01)(acc[f][k]);
        out[f][3] = TAG(clamp01)(fm[f].diffuse[3]);
    }
    if (faces == 1) memcpy(out[1], out[0], sizeof(SCALAR) * 4);
}

/* Per-pixel shading is on: the vertex stage only transforms, the raster lights each pixel. */
static int TAG(per_pixel)(const lux_context *ctx)
{
    return ctx->shade_model == LUX_PHONG && (ctx->enabled & LUX__EN_LIGHTING) && !ctx->deferred;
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
        (void)TAG(lux__normalize3)(n);
    } else if (ctx->enabled & LUX__EN_RESCALE) {
        for (int k = 0; k < 3; k++) n[k] = S_MUL(n[k], st->_rescale);
    }
    for (int k = 0; k < 3; k++)
        eye[k] = (eye4[3] != S_ONE && eye4[3] != S_ZERO) ? S_DIV(eye4[k], eye4[3]) : eye4[k];
}

/* Transform and light one vertex (object position p, normal, colour) into a lit vertex. */
static void TAG(process_vertex)(const lux_context *ctx, const SCALAR p[4], const SCALAR *normal, const SCALAR *vc,
                                TAG(lux__lit_vertex) *out)
{
    const TAG(lux__state) *st = &ctx->s.TAG(sel);
    SCALAR eye4[4];
    TAG(mat_apply4)(st->modelview[ctx->mv_top], p, eye4);
    TAG(mat_apply4)(st->projection[ctx->proj_top], eye4, out->clip);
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
        TAG(mat_apply4)(st->modelview[ctx->mv_top], pos, eye4);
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
