/* Template: primitive assembly (GL's rules for every primitive type and its provoking vertex),
 * clipping against the view volume in homogeneous clip space, projection to window coordinates,
 * facing, culling and two-sided colour selection, then hand-over to the frame (lux__frame_emit).
 * Inputs: SCALAR, TAG, S_*; state.inc and light.inc included before. */

/* A convex polygon gains at most one vertex per plane (3 + 6); the buffers hold more, and a polygon
 * that would outgrow them (only rounding at extreme coordinates makes one non-convex) is dropped. */
#define LUX__MAX_CLIP_VERTS 12

/* Signed distance of clip-space point c to plane p with w scaled by g (inside >= 0): g w + x,
 * g w - x, g w + y, g w - y, g w + z, g w - z; g = 1 for the view volume's planes, 2 for the
 * guard band's sides. Clipping cuts against the guard band's sides and near and far (clip_dist),
 * never against the view volume's sides: an edge a clipped triangle shares with an unclipped
 * neighbour lies inside the guard band, so it stays whole (cut at a side of the view, its new end
 * would snap off the neighbour's edge and leave a pixel centre uncovered or covered twice). Fixed
 * point in 64 bits, exact (2w + x needs 18 integer bits; S15.16 sums would saturate). */
#if S_IS_FIXED
typedef int64_t TAG(lux__cdist);
#else
typedef SCALAR TAG(lux__cdist);
#endif
static TAG(lux__cdist) TAG(plane_dist)(const SCALAR c[4], int p, int g)
{
#if S_IS_FIXED
    int64_t w = (int64_t)c[3] * g, a = c[p >> 1];
#else
    SCALAR w = g == 2 ? c[3] + c[3] : c[3], a = c[p >> 1];
#endif
    return (p & 1) ? w - a : w + a;
}
static TAG(lux__cdist) TAG(clip_dist)(const SCALAR c[4], int p) { return TAG(plane_dist)(c, p, p < 4 ? 2 : 1); }

/* Outcode bits: 0..5 outside view plane i (w + x, w - x, ... < 0), 6 at the eye point (w = 0), 8..11
 * outside a side of the guard band |x|, |y| <= 2 w (2w + x, 2w - x, 2w + y, 2w - y < 0).
 * Triangles inside the near and far planes and the guard band are not clipped: the rasteriser
 * only visits the pixels of its target, and window coordinates from the guard band (within half a
 * viewport of it, and a viewport within LUX_MAX_SIZE of the frame) stay inside its +-4
 * LUX_MAX_SIZE. A clipped triangle becomes a fan of up to seven: a quad that overlaps the view on
 * every side (S3) was six triangles for every tile to set up. */
#define LUX__OUT_EYE (1u << 6)
#define LUX__OUT_GUARD (0xfu << 8)
#define LUX__OUT_CLIP (0x30u | LUX__OUT_EYE | LUX__OUT_GUARD) /* what makes a triangle clipped */
#define LUX__OUT_UNLIT (1u << 7) /* lazy lighting: transformed, not lit yet (no plane's bit) */
#define LUX__OUT_AHEAD (1u << 12) /* lazy lighting, fixed point: not transformed yet (ahead_vertex) */
#define LUX__OUT_NEEDED (1u << 13) /* and marked by a triangle not culled ahead (LAZY_MARK) */
static uint32_t TAG(outcode)(const SCALAR c[4])
{
    uint32_t code = 0;
#if S_IS_FIXED
    /* (the six view-plane signs unrolled: a loop over plane_dist measured 1.6% more of S2) */
    int64_t w = c[3];
    for (int k = 0; k < 3; k++) {
        if (w + c[k] < 0) code |= 1u << (2 * k);
        if (w - c[k] < 0) code |= 2u << (2 * k);
    }
#else
    for (int p = 0; p < 6; p++)
        if (!(TAG(plane_dist)(c, p, 1) >= 0)) code |= 1u << p; /* NaN counts as outside */
#endif
    /* inside the sides of the view volume is inside the guard band */
    if (code & 0xfu)
        for (int p = 0; p < 4; p++)
            if (!(TAG(plane_dist)(c, p, 2) >= 0)) code |= 0x100u << p;
    return code;
}

#if S_IS_FIXED
/* Sums in units of 2^-30 (lux__mx_sums, each under 2^62) in block form: out[k] 2^-f, f returned,
 * with every |out[k]| within 2^30 (2^31 after a matrix column saturated at S15.16): at most 28 fraction
 * bits (f = 30 - sh, sh >= 2 from the high words alone: a coordinate under 4 keeps 28 bits where
 * S15.16 kept 16), at least -1; each floored, well under the float pipeline's own rounding. */
LUX__INLINE_FAST int TAG(block_of_sums)(const int64_t s[4], SCALAR out[4])
{
#if LUX__REGS64
    /* with 64-bit registers: the same shift (the high word of s ^ (s >> 63) is h ^ (h >> 31)) and
     * the same low words, without the word form's loads of half a stored sum (a stall) */
    uint64_t m = 0;
    for (int k = 0; k < 4; k++) m |= (uint64_t)(s[k] ^ (s[k] >> 63));
    const uint32_t top = (uint32_t)(m >> 32);
    int sh = top ? 34 - lux__clz32(top) : 2;
    if (sh > 31) sh = 31;
    for (int k = 0; k < 4; k++) out[k] = (SCALAR)(s[k] >> sh);
    return 30 - sh;
#else
    /* in words (unrolled: loops cost a Cortex-M0 a third more) */
    const int32_t h0 = (int32_t)(s[0] >> 32), h1 = (int32_t)(s[1] >> 32), h2 = (int32_t)(s[2] >> 32),
                  h3 = (int32_t)(s[3] >> 32);
    /* |s| < 2^32 (1 + h ^ (h >> 31)) */
    uint32_t hi = (uint32_t)(h0 ^ (h0 >> 31)) | (uint32_t)(h1 ^ (h1 >> 31)) | (uint32_t)(h2 ^ (h2 >> 31)) |
                  (uint32_t)(h3 ^ (h3 >> 31));
    int sh = hi ? 34 - lux__clz32(hi) : 2;
    if (sh > 31) sh = 31; /* (|s| < 2^62) */
    /* s 2^-sh (sh in 2 .. 31) from the words: a variable 64-bit shift is a libgcc call on Armv6-M */
    const int up = 32 - sh;
    out[0] = (SCALAR)(((uint32_t)s[0] >> sh) | ((uint32_t)h0 << up));
    out[1] = (SCALAR)(((uint32_t)s[1] >> sh) | ((uint32_t)h1 << up));
    out[2] = (SCALAR)(((uint32_t)s[2] >> sh) | ((uint32_t)h2 << up));
    out[3] = (SCALAR)(((uint32_t)s[3] >> sh) | ((uint32_t)h3 << up));
    return 30 - sh;
#endif
}
/* A block-form mantissa with d fewer fraction bits (d >= 0), rounded half up: (v 2^-(d-1) + 1) / 2,
 * which neither overflows at |v| = 2^31 nor needs a 64-bit shift */
LUX__ALWAYS_INLINE SCALAR TAG(fewer_bits)(SCALAR v, int d)
{
    return d ? ((v >> (d - 1)) + 1) >> 1 : v;
}
#endif

/* Object position p (pfrac fraction bits in fixed point: S_POS_FRAC, or more from a float) to its
 * eye position eye4 and its clip coordinates. Fixed point takes the eye position to the projection
 * in block form (to lighting in S15.16) and keeps the clip coordinates so: in S15.16 each step
 * moved a window position by up to 2^-17 of w, a 1/256-pixel snap step from the float pipeline's
 * more often than the shading it decides deserves. */
static void TAG(transform)(const lux_context *ctx, const SCALAR p[4], int pfrac, SCALAR eye4[4],
                           TAG(lux__lit_vertex) *out)
{
    const TAG(lux__state) *st = ST(ctx);
#if S_IS_FIXED
    int64_t s[4];
    SCALAR eb[4];
    lux__mx_sums4(&st->modelview[ctx->mv_top], p, pfrac, s);
    int ef = TAG(block_of_sums)(s, eb);
    /* the eye position in S15.16 for lighting, rounded from the block form (an ulp from rounding
     * the sums at most) */
    if (ef >= 16) {
        for (int k = 0; k < 4; k++) eye4[k] = TAG(fewer_bits)(eb[k], ef - 16);
    } else { /* beyond S15.16's range (2^15): saturated, as before, for both */
        for (int k = 0; k < 4; k++) eye4[k] = lux__fx_sat64((int64_t)((uint64_t)(int64_t)eb[k] << (16 - ef)));
        memcpy(eb, eye4, sizeof eb);
        ef = 16;
    }
    lux__mx_sums4(&st->projection[ctx->proj_top], eb, ef, s);
    out->clip_frac = (int16_t)TAG(block_of_sums)(s, out->clip);
#else
    (void)pfrac;
    MAT_APPLY(&st->modelview[ctx->mv_top], p, eye4);
    MAT_APPLY(&st->projection[ctx->proj_top], eye4, out->clip);
    out->clip_frac = 0;
#endif
}

#if S_IS_FIXED
/* A lit vertex's clip coordinates with f fraction bits (f <= its clip_frac), rounded to nearest */
static void TAG(clip_at)(const TAG(lux__lit_vertex) *v, int f, SCALAR c[4])
{
    for (int k = 0; k < 4; k++) c[k] = TAG(fewer_bits)(v->clip[k], v->clip_frac - f);
}
#endif

/* The point of edge in -> out on plane p; always interpolated from the inside vertex so that two
 * triangles sharing the edge get the very same point (no cracks along clipped edges), with the
 * parameter and the interpolation in extra precision (double; Q30 for fixed point) and, in float,
 * the new point put exactly on the plane: a triangle with vertices at 1e30 still clips to the
 * screen. */
static void TAG(intersect)(const TAG(lux__lit_vertex) *in, const TAG(lux__lit_vertex) *out, int p,
                           TAG(lux__lit_vertex) *res, int varyings)
{
#if S_IS_FIXED
    /* the two block-form points at the fewer fraction bits of the two (rounded), and so the new one */
    SCALAR ci[4], co[4];
    int frac = in->clip_frac < out->clip_frac ? in->clip_frac : out->clip_frac;
    TAG(clip_at)(in, frac, ci);
    TAG(clip_at)(out, frac, co);
    res->clip_frac = (int16_t)frac;
    TAG(lux__cdist) di = TAG(clip_dist)(ci, p), dout = TAG(clip_dist)(co, p);
    /* di >= 0 > dout, di < 3 2^31 (block-form mantissas within 2^31): di 2^30 fits 63 bits */
    int64_t t = di - dout > 0 ? di * ((int64_t)1 << 30) / (di - dout) : 0;
#else
    const SCALAR *ci = in->clip, *co = out->clip;
    TAG(lux__cdist) di = TAG(clip_dist)(ci, p), dout = TAG(clip_dist)(co, p);
    TAG(lux__ratio) t = S_RATIO(di, dout);
    res->clip_frac = 0;
#endif
    for (int k = 0; k < 4; k++) res->clip[k] = S_LERP(ci[k], co[k], t);
    for (int f = 0; f < 2; f++)
        for (int k = 0; k < 4; k++) res->color[f][k] = S_LERP(in->color[f][k], out->color[f][k], t);
    for (int k = 0; k < 3 && varyings; k++) { /* set only for per-pixel shading */
        res->eye[k] = S_LERP(in->eye[k], out->eye[k], t);
        res->normal[k] = S_LERP(in->normal[k], out->normal[k], t);
    }
#if !S_IS_FIXED
    /* float coordinates can be 1e30 away; fixed ones are bounded and their Q30 interpolation
     * already lands within an ulp, where moving it could give a collinear triangle some area */
    SCALAR on = p < 4 ? S_ADD(res->clip[3], res->clip[3]) : res->clip[3];
    res->clip[p >> 1] = (p & 1) ? on : -on;
#endif
}

static int TAG(clip_polygon)(TAG(lux__lit_vertex) *poly, int n, uint32_t planes, TAG(lux__lit_vertex) *tmp,
                             int varyings)
{
    TAG(lux__lit_vertex) *src = poly, *dst = tmp;
    for (int p = 0; p < 6 && n >= 3; p++) {
        if (!(planes & (1u << p))) continue;
        int m = 0;
        for (int i = 0; i < n; i++) {
            const TAG(lux__lit_vertex) *a = &src[i], *b = &src[(i + 1) % n];
            int ain = TAG(clip_dist)(a->clip, p) >= 0, bin = TAG(clip_dist)(b->clip, p) >= 0;
            if (m + 2 > LUX__MAX_CLIP_VERTS) return 0;
            if (ain) dst[m++] = *a;
            if (ain != bin) {
                if (ain) TAG(intersect)(a, b, p, &dst[m], varyings);
                else TAG(intersect)(b, a, p, &dst[m], varyings);
                m++;
            }
        }
        n = m;
        TAG(lux__lit_vertex) *t = src; src = dst; dst = t;
    }
    if (src != poly) memcpy(poly, src, sizeof(*poly) * (size_t)(n > 0 ? n : 0));
    return n;
}

/* Window x, y (1/256 pixel, y down) and depth (2^-30) of a clip-space point with w > 0. In fixed
 * point q holds the reciprocal of w (lux__divisor's v) until set_weights replaces it by the
 * perspective weight, which then divides by it. */
static void TAG(project)(const lux_context *ctx, const SCALAR c[4], lux__rvert *rv)
{
#if S_IS_FIXED && LUX__ARMV6M_ASM
    lux__project_armv6m(c, ctx->viewport, ctx->desc.height, rv); /* (the same, in assembly) */
#else
    const int *vp = ctx->viewport;
    int64_t sx = (int64_t)vp[2] * (LUX__SUB / 2), sy = (int64_t)vp[3] * (LUX__SUB / 2);
    int64_t ox = (int64_t)vp[0] * LUX__SUB + sx;
    int64_t oy = (int64_t)vp[1] * LUX__SUB + sy; /* GL window y, from the bottom */
    int64_t fh = (int64_t)ctx->desc.height * LUX__SUB;
#if S_IS_FIXED
    /* one reciprocal of w for the three quotients (w > 0; sx, sy < 2^31) */
    lux__divisor dw;
    lux__divisor_init(&dw, (uint32_t)c[3]);
    /* rounded to nearest, as the float pipeline's llrint: a truncated quotient would put most
     * vertices half a sub-pixel unit from it (half of them one unit apart after the snap) */
    int64_t half = c[3] / 2, nx = lux__muls32(c[0], (int32_t)sx), ny = lux__muls32(c[1], (int32_t)sy);
    int64_t nz = (int64_t)((uint64_t)(int64_t)c[2] << 29); /* (a shift: gcc -Os calls __muldi3 for the product) */
    int64_t x = lux__sdiv64_by(nx + (nx < 0 ? -half : half), &dw);
    int64_t y = lux__sdiv64_by(ny + (ny < 0 ? -half : half), &dw);
    int64_t z = lux__sdiv64_by(nz + (nz < 0 ? -half : half), &dw);
    rv->q = dw.v;
#else
    double iw = 1.0 / (double)c[3];
    int64_t x = (int64_t)llrint((double)c[0] * iw * (double)sx), y = (int64_t)llrint((double)c[1] * iw * (double)sy);
    int64_t z = (int64_t)llrint((double)c[2] * iw * (double)(1 << 29));
#endif
    int64_t wx = ox + x, wy = fh - (oy + y), wz = z + (1 << 29);
    /* clipping bounds these to the viewport; the clamps only absorb rounding and huge viewports */
    const int64_t lim = (int64_t)4 * LUX_MAX_SIZE * LUX__SUB;
    rv->x = (int32_t)(wx < -lim ? -lim : wx > lim ? lim : wx);
    rv->y = (int32_t)(wy < -lim ? -lim : wy > lim ? lim : wy);
    rv->z = (uint32_t)(wz < 0 ? 0 : wz > (int64_t)LUX__Z_ONE ? LUX__Z_ONE : wz);
#endif
}

/* Whether back faces take the back colour (emit_polygon): else no one reads it. */
static int TAG(uses_back)(const lux_context *ctx) { return ctx->two_side && (ctx->enabled & LUX__EN_LIGHTING); }

static void TAG(set_rcolor)(uint16_t out[4], const SCALAR c[4])
{
    for (int k = 0; k < 4; k++) out[k] = (uint16_t)S_TO_UNIT_INT(TAG(clamp01)(c[k]), LUX__C_MAX);
}

/* Snap a lit vertex for the triangles that will share it: outcode, and where no clipping needs it its
 * window position (finish_geometry: 1 then) and colours (the projection is per vertex, not per
 * triangle). Lazy lighting snaps the colours later, of the vertices that drawn triangles use. */
static int TAG(finish_geometry)(const lux_context *ctx, TAG(lux__lit_vertex) *v)
{
    v->outcode = (uint16_t)TAG(outcode)(v->clip);
    if (v->outcode & LUX__OUT_CLIP) return 0;
    if (!(v->clip[3] > S_ZERO)) { v->outcode = LUX__OUT_EYE; return 0; } /* w = 0: the eye point itself */
    TAG(project)(ctx, v->clip, &v->win);
    return 1;
}
static void TAG(finish_colours)(const lux_context *ctx, TAG(lux__lit_vertex) *v)
{
    TAG(set_rcolor)(v->win.c, v->color[0]);
    if (TAG(uses_back)(ctx)) TAG(set_rcolor)(v->back16, v->color[1]);
}
static void TAG(finish_vertex)(const lux_context *ctx, TAG(lux__lit_vertex) *v)
{
    if (TAG(finish_geometry)(ctx, v)) TAG(finish_colours)(ctx, v);
}

/* Perspective weights w_min / w of one triangle, in units of 2^-30, or the affine flag when
 * perspective correction would change no colour by more than lux_hint's bound: the affine error
 * is about (colour range) (w_max / w_min - 1) / 4, and range is in 1/256 level, so with 2^slack = 4
 * x the bound in 1/256 level the test is range (w_max - w_min) < 2^slack w_min (1/8 level: 2^7).
 * Slack -1 (LUX_NICEST): affine only when every w is the same, where it is exact. The triangle's
 * w's are pw[0], pw[i1], pw[i2] (a polygon's), in fixed point with pf's fraction bits. */
static uint32_t TAG(set_weights)(lux__rtri *t, const SCALAR *pw, const int16_t *pf, int i1, int i2, uint32_t flags,
                                 int slack)
{
    int32_t range = 0;
    uint32_t in_range = LUX__R_IN_RANGE;
    for (int k = 0; k < 4; k++) {
        int32_t lo = t->v[0].c[k], hi = lo;
        for (int i = 1; i < 3; i++) { if (t->v[i].c[k] < lo) lo = t->v[i].c[k]; if (t->v[i].c[k] > hi) hi = t->v[i].c[k]; }
        if (hi - lo > range) range = hi - lo;
    }
    for (int i = 0; i < 3; i++) /* z in 2^20 .. LUX__Z_ONE - 2^20 */
        if (t->v[i].z - (1u << 20) > LUX__Z_ONE - (2u << 20)) in_range = 0;
    flags |= in_range;
    SCALAR w[3] = {pw[0], pw[i1], pw[i2]};
#if S_IS_FIXED
    const int at[3] = {0, i1, i2}, f[3] = {pf[0], pf[i1], pf[i2]};
    if (f[0] != f[1] || f[0] != f[2]) { /* block-form w's compared at the fewest fraction bits */
        int flo = f[0] < f[1] ? (f[0] < f[2] ? f[0] : f[2]) : (f[1] < f[2] ? f[1] : f[2]);
        for (int i = 0; i < 3; i++) w[i] >>= f[i] - flo;
    }
#else
    (void)pf;
#endif
    int imin = w[0] < w[1] ? (w[0] < w[2] ? 0 : 2) : (w[1] < w[2] ? 1 : 2);
    SCALAR wmin = w[imin];
    SCALAR wmax = w[0] > w[1] ? (w[0] > w[2] ? w[0] : w[2]) : (w[1] > w[2] ? w[1] : w[2]);
#if S_IS_FIXED
    int affine = slack < 0 ? wmax == wmin : lux__muls32(range, wmax - wmin) < (int64_t)wmin << slack;
#else
    int affine = slack < 0 ? wmax == wmin : (double)range * (double)(wmax - wmin) < (double)wmin * (double)(1 << slack);
#endif
    if (affine || (flags & LUX__R_AFFINE)) {
        for (int i = 0; i < 3; i++) t->v[i].q = LUX__Q_ONE;
        return flags | LUX__R_AFFINE;
    }
    for (int i = 0; i < 3; i++) {
#if S_IS_FIXED
        /* wmin 2^30 / w (w > 0) by project's reciprocal of vertex i's own w: wmin in its units;
         * the quotient is at most 2^30 */
        const uint32_t wi = (uint32_t)pw[at[i]];
        lux__divisor dw;
        dw.shift = lux__clz32(wi);
        dw.dn = wi << dw.shift;
        dw.v = t->v[i].q; /* project's reciprocal of w, carried by the record's vertex */
        int d = f[i] - f[imin];
        uint64_t num = (uint32_t)pw[at[imin]];
        if (d) num = d > 0 ? num << d : num >> -d; /* (rare: a 64-bit shift by a variable is a call on Armv6-M) */
        t->v[i].q = i == imin || num >= wi ? LUX__Q_ONE : (uint32_t)lux__udiv64_by(num << 30, &dw, 0);
#else
        t->v[i].q = i == imin ? LUX__Q_ONE : (uint32_t)llrint((double)wmin / (double)w[i] * (double)LUX__Q_ONE);
#endif
    }
    return flags;
}

/* Whether a triangle is dropped before the frame: its height is under one sub-pixel unit
 * (degenerate at the precision of the snap: collinear vertices, zero area in object space where GL
 * draws nothing, snap independently and may gain such a sliver of area, which would then hold the
 * pixel centres on their line), or its bounding box, set here, covers no pixel centre. */
static int TAG(dropped)(lux__rtri *t, int64_t a2)
{
    if (a2 <= 0) return 1;
    /* len, the largest |dx| or |dy| of an edge: every two corners of a triangle make an edge, so
     * it is the larger side of the bounding box (window coordinates are clamped to +-2^23
     * sub-pixels by project, so the sides fit 32 bits) */
    int32_t x0 = t->v[0].x, x1 = t->v[1].x, x2 = t->v[2].x, y0 = t->v[0].y, y1 = t->v[1].y, y2 = t->v[2].y;
    int32_t xlo = x0 < x1 ? x0 : x1, xhi = x0 < x1 ? x1 : x0, ylo = y0 < y1 ? y0 : y1, yhi = y0 < y1 ? y1 : y0;
    xlo = x2 < xlo ? x2 : xlo; xhi = x2 > xhi ? x2 : xhi;
    ylo = y2 < ylo ? y2 : ylo; yhi = y2 > yhi ? y2 : yhi;
    int32_t len = xhi - xlo > yhi - ylo ? xhi - xlo : yhi - ylo;
    if (a2 < len) return 1; /* height = a2 / |longest edge| <= a2 / len */
    return !lux__raster_bbox_of(t, xlo, xhi, ylo, yhi);
}

/* A vertex's varyings for per-pixel shading, as S15.16 integers (the raster interpolates them). */
static void TAG(varyings_of)(const TAG(lux__lit_vertex) *v, int32_t out[LUX__VARYINGS])
{
    for (int k = 0; k < 3; k++) { out[k] = S_TO_FIXED_SAT(v->eye[k]); out[3 + k] = S_TO_FIXED_SAT(v->normal[k]); }
}

/* A snapped vertex into a record with colour c (on a Cortex-M0 field by field: a struct copy is a
 * memcpy call there); q carries project's reciprocal of w to set_weights */
static void TAG(put_rvert)(lux__rvert *d, const lux__rvert *s, const uint16_t c[4])
{
#if defined(__ARM_ARCH_6M__) || defined(__ARM_ARCH_8M_BASE__)
    d->x = s->x; d->y = s->y; d->z = s->z; d->q = s->q;
    d->c[0] = c[0]; d->c[1] = c[1]; d->c[2] = c[2]; d->c[3] = c[3];
#else
    *d = *s; /* a few moves elsewhere */
    if (c != s->c) memcpy(d->c, c, sizeof d->c);
#endif
}

/* Whether a polygon of doubled signed window area `area` (y down) faces the front (GL 1.5,
 * section 2.14.1: a counter-clockwise triangle in GL's window has negative area here), and whether
 * it is dropped: no area, or culled (triangle() asks before lazy lighting lights the corners). */
static int TAG(faces_front)(const lux_context *ctx, int64_t area)
{
    int ccw = area < 0;
    return (ctx->front_face == LUX_CCW) ? ccw : !ccw;
}
static int TAG(culled)(const lux_context *ctx, int64_t area)
{
    if (area == 0) return 1;
    int front = TAG(faces_front)(ctx, area);
    return (ctx->enabled & LUX__EN_CULL_FACE) && (ctx->cull_mode == LUX_BACK ? !front : front);
}

/* Facing and colour choice of a projected polygon (pointers to its snapped vertices) that culling
 * keeps (the caller has asked culled() of its doubled signed area), then its fan of triangles to
 * the frame. back16 gives each vertex's snapped back colour; flat != NULL: the provoking vertex's
 * front and back colours for every vertex. */
static void TAG(emit_polygon)(lux_context *ctx, lux__sink *sink, const lux__rvert *const *rv, const uint16_t *const *back16,
                              const uint16_t *const *flat, const SCALAR *w, const int16_t *wf, int n,
                              const int32_t (*var)[LUX__VARYINGS],
                              uint32_t cut, int64_t area)
{
    int front = TAG(faces_front)(ctx, area);
    int back = TAG(uses_back)(ctx) && !front;
    uint32_t flags = lux__frame_flags(ctx);
    if (ctx->shade_model == LUX_FLAT) flags |= LUX__R_AFFINE;
    if (var) flags |= LUX__R_PHONG | (front ? 0u : LUX__R_BACK);
    flags |= cut;
    /* lux_hint's bound counts in the target's finest colour step: an error under 1/8 of it moves
     * hardly a pixel (RGB565: 1/2 level); a dithered target shows finer differences */
    int slack = ctx->persp_slack;
    if (slack >= 0 && !(flags & LUX__R_DITHER)) slack += ctx->persp_step_bits;
    for (int i = 1; i + 1 < n; i++) {
        lux__rtri scratch, *t = var ? &scratch : lux__frame_slot(ctx, sink, &scratch);
        int i1 = i, i2 = i + 1;
        if (area < 0) { i1 = i + 1; i2 = i; }
        TAG(put_rvert)(&t->v[0], rv[0], flat ? flat[back] : back ? back16[0] : rv[0]->c);
        TAG(put_rvert)(&t->v[1], rv[i1], flat ? flat[back] : back ? back16[i1] : rv[i1]->c);
        TAG(put_rvert)(&t->v[2], rv[i2], flat ? flat[back] : back ? back16[i2] : rv[i2]->c);
        /* a triangle's doubled area, positive in the record's order: the polygon's own for one
         * triangle (emit_polygon's sum), else this fan triangle's */
        int64_t a2 = n == 3 ? (area < 0 ? -area : area) : lux__area2(&t->v[0], &t->v[1], &t->v[2]);
        if (TAG(dropped)(t, a2)) continue; /* degenerate, thinner than the snap's precision, or empty */
        t->flags = TAG(set_weights)(t, w, wf, i1, i2, flags, slack);
        if (!var) {
            lux__frame_emit(ctx, sink, t);
            continue;
        }
        lux__varyings vy;
        memcpy(vy.v[0], var[0], sizeof vy.v[0]);
        memcpy(vy.v[1], var[i1], sizeof vy.v[1]);
        memcpy(vy.v[2], var[i2], sizeof vy.v[2]);
        lux__frame_emit_phong(ctx, sink, t, &vy);
    }
}

static void TAG(triangle_clipped)(lux_context *ctx, lux__sink *sink, const TAG(lux__lit_vertex) *a, const TAG(lux__lit_vertex) *b,
                                  const TAG(lux__lit_vertex) *c, const TAG(lux__lit_vertex) *provoking, uint32_t out, int phong);

/* Lazy lighting (draw_lit_once): on one thread, the draw's vertices transformed (LUX__OUT_UNLIT)
 * or in fixed point not even that (LUX__OUT_AHEAD) until the first triangle drawn with them needs
 * them (LAZY_ON_DEMAND); on threads, culling ahead in passes: a marking pass on one thread
 * (LAZY_MARK: the vertices of the triangles not culled ahead get LUX__OUT_NEEDED), the marked
 * vertices transformed and lit as every vertex is otherwise, on every thread, then the assembly,
 * which drops the triangles with a vertex left untransformed (LAZY_SKIP: culled ahead). */
enum { LAZY_ON_DEMAND, LAZY_MARK, LAZY_SKIP };
typedef struct TAG(lazy_lit) {
    TAG(lux__lit_vertex) *lit;
    int32_t lo; /* array index of lit[0] */
    int mode;   /* LAZY_* */
    TAG(vcache_entry) *cache; /* lit == NULL: the draw's vertex cache (lux__draw), one past its top
                                 entry; a vertex is the v of an entry, whose tag is its index */
} TAG(lazy_lit);
static void TAG(light_transformed)(const lux_context *ctx, int32_t i, TAG(lux__lit_vertex) *v);
/* The cache entry (the draw's own, writable) whose vertex v is, when lz is a vertex cache's */
static inline TAG(vcache_entry) *TAG(cache_entry)(const TAG(lazy_lit) *lz, const TAG(lux__lit_vertex) *v)
{
    return lz->cache + ((const TAG(vcache_entry) *)(const void *)v - lz->cache);
}
#if S_IS_FIXED
static int TAG(ahead_culled)(const lux_context *ctx, const TAG(lux__lit_vertex) *a, const TAG(lux__lit_vertex) *b,
                             const TAG(lux__lit_vertex) *c);
static void TAG(transform_ahead)(lux_context *ctx, const TAG(lazy_lit) *lz, const TAG(lux__lit_vertex) *a,
                                 const TAG(lux__lit_vertex) *b, const TAG(lux__lit_vertex) *c,
                                 const TAG(lux__lit_vertex) *provoking);
#endif

static void TAG(light_on_demand)(const lux_context *ctx, const TAG(lazy_lit) *lz, const TAG(lux__lit_vertex) *a,
                                 const TAG(lux__lit_vertex) *b, const TAG(lux__lit_vertex) *c,
                                 const TAG(lux__lit_vertex) *provoking)
{
    const TAG(lux__lit_vertex) *v[4] = {a, b, c, provoking};
    if (!lz->lit) { /* entries of the draw's vertex cache */
        for (int i = 0; i < 4; i++) {
            if (!(v[i]->outcode & LUX__OUT_UNLIT)) continue;
            TAG(vcache_entry) *e = TAG(cache_entry)(lz, v[i]);
            e->v.outcode = (uint16_t)(e->v.outcode & ~LUX__OUT_UNLIT);
            TAG(light_transformed)(ctx, e->tag, &e->v);
        }
        return;
    }
    for (int i = 0; i < 4; i++) {
        TAG(lux__lit_vertex) *mine = lz->lit + (v[i] - lz->lit); /* (the draw's own, writable) */
        if (!(mine->outcode & LUX__OUT_UNLIT)) continue;
        mine->outcode = (uint16_t)(mine->outcode & ~LUX__OUT_UNLIT);
        TAG(light_transformed)(ctx, lz->lo + (int32_t)(mine - lz->lit), mine);
    }
}

/* A triangle of lit vertices (or of lz's, lit here if it is drawn), with the provoking vertex's
 * colours for flat shading. */
static void TAG(triangle)(lux_context *ctx, lux__sink *sink, const TAG(lux__lit_vertex) *a, const TAG(lux__lit_vertex) *b,
                          const TAG(lux__lit_vertex) *c, const TAG(lux__lit_vertex) *provoking, const TAG(lazy_lit) *lz)
{
    if (ctx->enabled & LUX__EN_CULL_FACE && ctx->cull_mode == LUX_FRONT_AND_BACK) return;
#if S_IS_FIXED
    if (lz && ((a->outcode | b->outcode | c->outcode | provoking->outcode) & LUX__OUT_AHEAD)) {
        if (lz->mode == LAZY_SKIP) return; /* culled ahead by the marking pass (the same test) */
        if (TAG(ahead_culled)(ctx, a, b, c)) { ctx->ahead_culled++; return; }
        TAG(transform_ahead)(ctx, lz, a, b, c, provoking); /* (LAZY_MARK: marks them) */
        if (lz->mode == LAZY_MARK) return;
    }
#endif
    uint32_t oa = a->outcode, ob = b->outcode, oc = c->outcode;
    if (oa & ob & oc & 0x3fu) return; /* all outside one plane */
    int flat = ctx->shade_model == LUX_FLAT;
    int phong = TAG(per_pixel)(ctx) && !flat;
    if (!((oa | ob | oc) & LUX__OUT_CLIP)) {
        int64_t area = lux__area2(&a->win, &b->win, &c->win);
        if (TAG(culled)(ctx, area)) return;
        if (lz) TAG(light_on_demand)(ctx, lz, a, b, c, provoking);
        const lux__rvert *rvp[3];
        const uint16_t *backp[3];
        SCALAR w[3];
        int16_t wf[3];
        /* inside the near and far planes and the guard band: the vertices are projected already */
        const TAG(lux__lit_vertex) *in[3] = {a, b, c};
        int32_t var[3][LUX__VARYINGS];
        for (int i = 0; i < 3; i++) {
            rvp[i] = &in[i]->win;
            backp[i] = in[i]->back16;
            w[i] = in[i]->clip[3];
            wf[i] = in[i]->clip_frac;
            if (phong) TAG(varyings_of)(in[i], var[i]);
        }
        const uint16_t *flatc[2] = {provoking->win.c, provoking->back16};
        uint16_t snapped[2][4];
        if (flat && (provoking->outcode & LUX__OUT_CLIP)) {
            /* a quad's provoking vertex (its last) lies outside its first triangle: clipped, it
             * was never snapped (finish_vertex), so its colours are snapped here */
            TAG(set_rcolor)(snapped[0], provoking->color[0]);
            TAG(set_rcolor)(snapped[1], provoking->color[1]);
            flatc[0] = snapped[0];
            flatc[1] = snapped[1];
        }
        /* a vertex outside a side of the view volume (inside the guard band): cut to the viewport */
        TAG(emit_polygon)(ctx, sink, rvp, backp, flat ? flatc : NULL, w, wf, 3, phong ? (const int32_t (*)[LUX__VARYINGS])var : NULL,
                          ((oa | ob | oc) & 0xfu) ? LUX__R_CUT : 0u, area);
        return;
    }
    if ((oa | ob | oc) & LUX__OUT_EYE) return; /* a vertex at the eye point itself */
    if (lz) TAG(light_on_demand)(ctx, lz, a, b, c, provoking); /* (clipping interpolates colours) */
    TAG(triangle_clipped)(ctx, sink, a, b, c, provoking, oa | ob | oc, phong);
}

/* A triangle crossing the near or far plane or the guard band (its vertices' outcodes or'ed in
 * `out`): clipped, projected, emitted. Apart from triangle(), so the common unclipped path does not
 * carry its 3 KB of clip buffers. */
#if defined(__GNUC__)
__attribute__((noinline))
#endif
static void TAG(triangle_clipped)(lux_context *ctx, lux__sink *sink, const TAG(lux__lit_vertex) *a, const TAG(lux__lit_vertex) *b,
                                  const TAG(lux__lit_vertex) *c, const TAG(lux__lit_vertex) *provoking, uint32_t out, int phong)
{
    /* the guard band's sides that a vertex lies outside (planes 0..3), near and far (4, 5) */
    const uint32_t planes = ((out & LUX__OUT_GUARD) >> 8) | (out & 0x30u);
    int flat = ctx->shade_model == LUX_FLAT;
    const lux__rvert *rvp[LUX__MAX_CLIP_VERTS];
    const uint16_t *backp[LUX__MAX_CLIP_VERTS];
    SCALAR w[LUX__MAX_CLIP_VERTS];
    int16_t wf[LUX__MAX_CLIP_VERTS];
    lux__rvert rv[LUX__MAX_CLIP_VERTS];
    uint16_t back16[LUX__MAX_CLIP_VERTS][4];
    int32_t var[LUX__MAX_CLIP_VERTS][LUX__VARYINGS];
    TAG(lux__lit_vertex) poly[LUX__MAX_CLIP_VERTS], tmp[LUX__MAX_CLIP_VERTS];
    poly[0] = *a; poly[1] = *b; poly[2] = *c;
    if (flat)
        for (int i = 0; i < 3; i++) memcpy(poly[i].color, provoking->color, sizeof poly[i].color);
#if !S_IS_FIXED
    for (int i = 0; i < 3; i++)
        for (int k = 0; k < 4; k++)
            if (!S_FINITE(poly[i].clip[k])) return; /* NaN or infinite geometry is dropped */
#endif
    int n = TAG(clip_polygon)(poly, 3, planes, tmp, phong);
    if (n < 3) return;
    for (int i = 0; i < n; i++) {
        if (!(poly[i].clip[3] > S_ZERO)) return;
        TAG(project)(ctx, poly[i].clip, &rv[i]);
        TAG(set_rcolor)(rv[i].c, poly[i].color[0]);
        if (TAG(uses_back)(ctx)) TAG(set_rcolor)(back16[i], poly[i].color[1]);
        w[i] = poly[i].clip[3];
        wf[i] = poly[i].clip_frac;
        if (phong) TAG(varyings_of)(&poly[i], var[i]);
        rvp[i] = &rv[i];
        backp[i] = back16[i];
    }
    int64_t area = 0;
    for (int i = 1; i + 1 < n; i++) area += lux__area2(rvp[0], rvp[i], rvp[i + 1]);
    if (TAG(culled)(ctx, area)) return;
    /* a vertex outside a side of the view volume: the polygon may reach into the guard band */
    TAG(emit_polygon)(ctx, sink, rvp, backp, NULL, w, wf, n, phong ? (const int32_t (*)[LUX__VARYINGS])var : NULL,
                      (out & 0xfu) ? LUX__R_CUT : 0u, area);
}

/* The triangle k of a primitive of `count` vertices, as positions in the vertex list (GL's rules;
 * see lux.h): 0 when k is past the end. Index-based, so any range of triangles can be assembled on
 * its own (and in parallel). */
LUX__INLINE_FAST int TAG(prim_triangle)(lux_enum mode, int count, int k, int p[4])
{
    switch (mode) {
    case LUX_TRIANGLES:
        if ((int64_t)3 * k + 2 >= count) return 0; /* k >= count / 3, without a division per triangle */
        p[0] = 3 * k; p[1] = 3 * k + 1; p[2] = 3 * k + 2; p[3] = p[2];
        return 1;
    case LUX_TRIANGLE_STRIP:
        if (k >= count - 2) return 0;
        p[0] = (k & 1) ? k + 1 : k; p[1] = (k & 1) ? k : k + 1; p[2] = k + 2; p[3] = k + 2;
        return 1;
    case LUX_TRIANGLE_FAN: case LUX_POLYGON:
        if (k >= count - 2) return 0;
        p[0] = 0; p[1] = k + 1; p[2] = k + 2; p[3] = mode == LUX_POLYGON ? 0 : k + 2;
        return 1;
    case LUX_QUADS: {
        if (k >= (count / 4) * 2) return 0;
        int b = 4 * (k / 2);
        p[0] = b; p[1] = (k & 1) ? b + 2 : b + 1; p[2] = (k & 1) ? b + 3 : b + 2; p[3] = b + 3;
        return 1;
    }
    case LUX_QUAD_STRIP: {
        if (count < 4 || k >= ((count - 2) / 2) * 2) return 0;
        int b = 2 * (k / 2);
        p[0] = b; p[1] = (k & 1) ? b + 3 : b + 1; p[2] = (k & 1) ? b + 2 : b + 3; p[3] = b + 3;
        return 1;
    }
    default:
        return 0;
    }
}

static int TAG(prim_triangles)(lux_enum mode, int count)
{
    switch (mode) {
    case LUX_TRIANGLES: return count / 3;
    case LUX_QUADS: return (count / 4) * 2;
    case LUX_QUAD_STRIP: return count < 4 ? 0 : ((count - 2) / 2) * 2;
    default: return count > 2 ? count - 2 : 0;
    }
}

/* Feed the n-th vertex (0-based) of the current primitive and emit the triangles it completes,
 * by the same rules as the array path (prim_triangle): the last four vertices are kept by position
 * modulo 4, and the first apart (fans and polygons keep using it). */
static void TAG(assemble)(lux_context *ctx, const TAG(lux__lit_vertex) *v)
{
    TAG(lux__lit_vertex) *s = ST(ctx)->prim;
    int n = (int)ctx->prim_count++;
    s[n % 4] = *v;
    if (n == 0) s[4] = *v;
    int k0, k1; /* the triangles whose last vertex is n */
    switch (ctx->prim_mode) {
    case LUX_TRIANGLES: if (n % 3 != 2) return; k0 = k1 = n / 3; break;
    case LUX_QUADS: if (n % 4 != 3) return; k0 = 2 * (n / 4); k1 = k0 + 1; break;
    case LUX_QUAD_STRIP: if (n < 3 || n % 2 == 0) return; k0 = n - 3; k1 = n - 2; break;
    default: if (n < 2) return; k0 = k1 = n - 2; break; /* strip, fan, polygon */
    }
    for (int k = k0; k <= k1; k++) {
        int p[4];
        if (!TAG(prim_triangle)(ctx->prim_mode, n + 1, k, p)) continue;
        const TAG(lux__lit_vertex) *t[4];
        for (int i = 0; i < 4; i++) t[i] = p[i] == 0 ? &s[4] : &s[p[i] % 4];
        TAG(triangle)(ctx, &ctx->sink, t[0], t[1], t[2], t[3], NULL);
    }
}

void TAG(lux__vertex)(lux_context *ctx, const SCALAR v[4], int frac)
{
    LUX__CHECK(ctx);
    if (!ctx->prim_mode) { lux__error(ctx, LUX_INVALID_OPERATION); return; }
    if (ctx->prim_count >= (uint32_t)INT32_MAX - 4) { lux__error(ctx, LUX_INVALID_OPERATION); return; }
    if (ctx->dirty) TAG(validate)(ctx);
    TAG(lux__lit_vertex) lv;
    TAG(process_vertex)(ctx, v, frac, ST(ctx)->current_normal, ST(ctx)->current_color, &lv);
    TAG(finish_vertex)(ctx, &lv);
    TAG(assemble)(ctx, &lv);
}

/* ---- arrays ---- */

static const uint8_t *TAG(element)(const lux__array *a, int32_t i, int packed)
{
    int stride = a->stride ? a->stride : packed;
    return (const uint8_t *)a->pointer + (size_t)i * (size_t)stride;
}

static void TAG(fetch)(const lux__array *a, int32_t i, int n, SCALAR *out)
{
    int esize = a->type == LUX_UNSIGNED_BYTE ? 1 : 4;
    const uint8_t *p = TAG(element)(a, i, esize * a->size);
    int m = n < a->size ? n : a->size;
    /* one loop per type: the type is tested once a vertex, not once a component */
    if (a->type == LUX_FIXED_TYPE) {
        if (((uintptr_t)p & 3u) == 0) { /* aligned: no memcpy call per value */
            const lux_fixed *v = (const lux_fixed *)(const void *)p;
            for (int k = 0; k < m; k++) out[k] = S_FROM_FIXED(v[k]);
            return;
        }
        for (int k = 0; k < m; k++) {
            lux_fixed x;
            memcpy(&x, p + 4 * k, 4);
            out[k] = S_FROM_FIXED(x);
        }
    } else if (a->type == LUX_UNSIGNED_BYTE) {
        for (int k = 0; k < m; k++) out[k] = S_FROM_FIXED((lux_fixed)((p[k] * 65536 + 127) / 255)); /* as lux_color4ub */
#ifndef LUX_NO_FLOAT
    } else {
        for (int k = 0; k < m; k++) {
            float f;
            memcpy(&f, p + 4 * k, 4);
            out[k] = S_FINITE(f) ? (SCALAR)S_FROM_FLOAT_T(f) : S_ZERO;
        }
#endif
    }
}

/* Vertex i of the arrays: its position into p, and where its normal and colour are (the arrays'
 * values in nrm and col, or the current ones); the colour only when pc is not NULL. */
LUX__ALWAYS_INLINE void TAG(fetch_attributes)(const lux_context *ctx, int32_t i, SCALAR nrm[3], const SCALAR **pn,
                                              SCALAR col[4], const SCALAR **pc)
{
    const TAG(lux__state) *st = ST(ctx);
    *pn = st->current_normal;
    if (ctx->array[1].enabled) { TAG(fetch)(&ctx->array[1], i, 3, nrm); *pn = nrm; }
    if (!pc) return;
    *pc = st->current_color;
    if (ctx->array[2].enabled) { col[3] = S_ONE; TAG(fetch)(&ctx->array[2], i, 4, col); *pc = col; }
}
/* Vertex i's position into p; its fraction bits returned (S_POS_FRAC, or in fixed point more from
 * a float array: lux__float_to_block) */
LUX__ALWAYS_INLINE int TAG(fetch_position)(const lux_context *ctx, int32_t i, SCALAR p[4])
{
#if S_IS_FIXED && !defined(LUX_NO_FLOAT)
    const lux__array *a = &ctx->array[0];
    if (a->type == LUX_FLOAT_TYPE) {
        float f[4] = {0.0f, 0.0f, 0.0f, 1.0f};
        const uint8_t *src = TAG(element)(a, i, 4 * a->size);
        /* each value's exponent as it is read: a 16-byte load of the four just stored would wait
         * for the stores to retire */
        int e = a->size < 4 ? 1 : -126; /* (w = 1's) */
        for (int k = 0; k < a->size; k++) {
            float x;
            memcpy(&x, src + 4 * k, sizeof x);
            if (!S_FINITE(x)) x = 0.0f; /* as fetch */
            int ek = lux__float_exponent(x);
            if (ek > e) e = ek;
            f[k] = x;
        }
        return lux__float_to_block_e(f, e, p);
    }
#endif
    const lux__array *pa = &ctx->array[0];
    if (pa->type == LUX_FIXED_TYPE && pa->size == 3) { /* the common layout, aligned: three loads */
        const uint8_t *src = TAG(element)(pa, i, 12);
        if (((uintptr_t)src & 3u) == 0) {
            const lux_fixed *v = (const lux_fixed *)(const void *)src;
            p[0] = S_FROM_FIXED(v[0]);
            p[1] = S_FROM_FIXED(v[1]);
            p[2] = S_FROM_FIXED(v[2]);
            p[3] = S_ONE;
            return S_POS_FRAC;
        }
    }
    p[0] = p[1] = p[2] = S_ZERO;
    p[3] = S_ONE;
    TAG(fetch)(pa, i, 4, p);
    return S_POS_FRAC;
}
LUX__ALWAYS_INLINE int TAG(fetch_vertex)(const lux_context *ctx, int32_t i, SCALAR p[4], SCALAR nrm[3],
                                         const SCALAR **pn, SCALAR col[4], const SCALAR **pc)
{
    int frac = TAG(fetch_position)(ctx, i, p);
    TAG(fetch_attributes)(ctx, i, nrm, pn, col, pc);
    return frac;
}

static void TAG(array_vertex)(lux_context *ctx, int32_t i, TAG(lux__lit_vertex) *out)
{
    SCALAR p[4], nrm[3], col[4];
    const SCALAR *pn, *pc;
    int frac = TAG(fetch_vertex)(ctx, i, p, nrm, &pn, col, &pc);
    TAG(process_vertex)(ctx, p, frac, pn, pc, out);
    TAG(finish_vertex)(ctx, out);
}

/* Lazy lighting (draw_lit_once): vertex i transformed, projected and snapped as array_vertex does,
 * but not lit (LUX__OUT_UNLIT); its Cartesian eye position (eye_and_normal's) is kept in eye. */
static void TAG(transform_vertex)(const lux_context *ctx, int32_t i, TAG(lux__lit_vertex) *out)
{
    SCALAR p[4], eye4[4];
    int frac = TAG(fetch_position)(ctx, i, p);
    TAG(transform)(ctx, p, frac, eye4, out);
    TAG(eye_cartesian)(eye4, out->eye);
    (void)TAG(finish_geometry)(ctx, out);
    out->outcode = (uint16_t)(out->outcode | LUX__OUT_UNLIT);
}

/* Lazy lighting, on demand: vertex i (transform_vertex's) lit and its colours snapped, with the
 * very operations of array_vertex (its eye position, of w 1, passes eye_and_normal unchanged). */
static void TAG(light_transformed)(const lux_context *ctx, int32_t i, TAG(lux__lit_vertex) *v)
{
    SCALAR nrm[3], col[4], eye[3], n[3];
    const SCALAR *pn, *pc;
    TAG(fetch_attributes)(ctx, i, nrm, &pn, col, &pc);
    const SCALAR eye4[4] = {v->eye[0], v->eye[1], v->eye[2], S_ONE};
    TAG(eye_and_normal)(ctx, eye4, pn, eye, n);
    TAG(light_vertex)(ctx, eye, n, pc, v->color);
    if (!(v->outcode & LUX__OUT_CLIP)) TAG(finish_colours)(ctx, v);
}

#if S_IS_FIXED
/* ---- Culling ahead of the transform (lazy lighting's draws, fixed point) ----
 * About half of a closed mesh's triangles face away from the eye, and the vertices that only they
 * use need no transform at all: on a Cortex-M0 a transform is some 2,600 instructions (the 64-bit
 * products of two matrices, three exact quotients for the window position). So before such a draw
 * transforms anything, every vertex gets a rough window position from the composite matrix
 * P MV held in 14-bit words (each product one 32-bit multiply) and a bound e on its distance, on
 * either axis, from the position the exact transform snaps it to. A triangle whose area from the
 * rough positions lies farther from zero than those distances can move it (ahead_culled) has the
 * sign of the exact one: culling drops it then, and its vertices stay untransformed unless a
 * drawn triangle needs them (transform_ahead). The same bytes: only triangles that the exact path
 * culls are dropped (tests/core/test_ahead.c checks the bound and the bytes).
 *
 * Rows r of the composite matrix (X and Y scaled by the viewport's half size in window units of
 * 2^-U pixel, then Z, W): the three linear entries are m[c] 2^-fr (|m| < 2^14, one exponent a
 * row: a rotation's entries are alike), the translation mt 2^-ft. A position p with pfrac
 * fraction bits is rounded to 15-bit words q = p 2^-sh; its w is 1, so q3 = 2^(pfrac - sh) is
 * exact. In units of 2^-(F + pfrac - sh), F = min(fr, ft), the row's value is
 *     S = floor((m0 q0 + m1 q1 + m2 q2) 2^-(fr - F)) + mt 2^(pfrac - sh - (ft - F))
 * (each product under 2^29, the sum under 2^31), and bound[r] bounds its distance from the exact
 * pipeline's: |m| |dq| + |dm| |q| a column (dq, dm <= 1/2, |q| <= 2^15), the translation's
 * |dm| 2^14, the floors and the pipeline's own rounding (ahead_setup). */
typedef struct TAG(ahead_row) {
    int32_t m[3], mt;
    int32_t drot, dt; /* fr - F, ft - F */
} TAG(ahead_row);
typedef struct TAG(ahead) {
    /* (the scalars first, within a Cortex-M0's load offsets; the rows are walked by a pointer) */
    int32_t bz, bw;        /* bound[Z], bound[W] */
    int32_t h[2];          /* F_W - F_X - 15, F_W - F_Y - 15: the window offsets' scale */
    int32_t gz;            /* F_W - F_Z */
    int32_t guard[2];      /* the guard band's half size (the viewport's size), window units */
    int32_t c1, c2, eb;    /* e's part (K + (|offset| + 64) bound[W]) / S_W, K the larger of
                              bound[X] 2^(F_W - F_X), bound[Y] 2^(F_W - F_Y): (c1 + (|offset| + 64) c2)
                              2^(eb + 30 - 8) */
    int units;             /* U */
    TAG(ahead_row) row[4]; /* X, Y, Z, W */
} TAG(ahead);

/* Bits of v (0 for 0): fixed.h's lux__bit_length64, always inline here, since an out-of-line copy
 * of it in pipe_fixed.o would count in the lighting core's 16 KB (docs/embedded.md) */
LUX__ALWAYS_INLINE int TAG(ahead_bits)(uint64_t v)
{
    uint32_t hi = (uint32_t)(v >> 32), lo = (uint32_t)v;
    return hi ? 64 - lux__clz32(hi) : lo ? 32 - lux__clz32(lo) : 0;
}

/* The row sums of |entry|, an entry q 2^-e of column e (16 .. 30), each rounded up to 2^-16 */
static uint64_t TAG(ahead_abs16)(const lux__mat_x *mx, int row)
{
    uint64_t sum = 0;
    for (int c = 0; c < 4; c++) {
        int32_t q = mx->q[4 * c + row];
        uint64_t a = q < 0 ? (uint64_t)0 - (uint64_t)(int64_t)q : (uint64_t)q;
        int s = mx->e[c] - 16;
        sum += (a + ((uint64_t)1 << s) - 1) >> s;
    }
    return sum;
}

/* ceil(v 2^s) for v < 2^40, or `cap` when it would reach it */
static uint64_t TAG(ahead_ceil_shift)(uint64_t v, int s, uint64_t cap)
{
    if (s >= 0) return s >= 24 || v >= (cap >> s) ? cap : v << s;
    return -s >= 63 ? (v != 0) : (v >> -s) + ((v & (((uint64_t)1 << -s) - 1)) != 0);
}

/* round(v 2^-sh) (exact when sh <= 0); its error |v 2^-sh - m| in units of 2^-16, rounded up, in *err */
static int32_t TAG(ahead_mantissa)(int64_t v, int sh, uint32_t *err)
{
    *err = 0;
    if (sh <= 0) return (int32_t)(v * ((int64_t)1 << -sh));
    int64_t m = (v + ((int64_t)1 << (sh - 1))) >> sh, d = v - m * ((int64_t)1 << sh); /* |d| <= 2^(sh-1) */
    uint64_t ad = (uint64_t)(d < 0 ? -d : d);
    *err = (uint32_t)TAG(ahead_ceil_shift)(ad, 16 - sh, (uint64_t)1 << 16);
    return (int32_t)m;
}

/* The composite matrix and the bounds for the current viewport and matrices; 0 when they do not
 * suit (a viewport too large for the window units, a matrix that saturated, a zero W row). */
static int TAG(ahead_setup)(const lux_context *ctx, TAG(ahead) *ah)
{
    const TAG(lux__state) *st = ST(ctx);
    const lux__mat_x *P = &st->projection[ctx->proj_top], *M = &st->modelview[ctx->mv_top];
    /* window units of 2^-U pixel, U <= 6: the guard band (twice the viewport) within +-2^15 */
    const int vw = ctx->viewport[2], vh = ctx->viewport[3];
    int U = 6;
    while (U > 1 && (vw << U > (1 << 15) || vh << U > (1 << 15))) U--;
    if (vw <= 0 || vh <= 0 || vw << U > (1 << 15) || vh << U > (1 << 15)) return 0;
    ah->units = U;
    ah->guard[0] = vw << U;
    ah->guard[1] = vh << U;
    lux__mat_x c;
    lux__mx_mul(&c, P, M);
    for (int k = 0; k < 16; k++) /* a column at S15.16 holding 2^14 or more may have saturated */
        if (c.e[k / 4] == LUX__MX_EMIN && (c.q[k] > (1 << 30) || c.q[k] < -(1 << 30))) return 0;
    /* the pipeline's own error (eye position and clip coordinates in block form, each floored to
     * 2^-27 of its largest part plus 2^-27; products floored to 2^-30) and this composite's
     * rounding are under 2^-26 (2 Psum Msum |p| + Psum + 4) in clip units, Psum and Msum the
     * largest row sums of |P| and |MV|, |p| (>= 1, w) the position's largest part: with
     * |p| <= 2^(15 + sh - pfrac) and 2^(pfrac - sh) <= 2^14, under 2^-11 (2 Psum Msum + Psum + 4)
     * in a row's units (times its scale and 2^F) */
    uint64_t psum = 0, msum = 0;
    for (int r = 0; r < 4; r++) {
        uint64_t a = TAG(ahead_abs16)(P, r), b = TAG(ahead_abs16)(M, r);
        psum = a > psum ? a : psum;
        msum = b > msum ? b : msum;
    }
    if (psum >= ((uint64_t)1 << 28) || msum >= ((uint64_t)1 << 28)) return 0;
    /* in 2^-32: 2 Psum Msum + Psum + 4; then in 2^-12 */
    uint64_t perr = ((2 * psum * msum + ((psum + 4 * 65536u) << 16)) >> 20) + 1;
    const int64_t scale[4] = {(int64_t)vw << (U - 1), (int64_t)vh << (U - 1), 1, 1};
    int F[4];
    uint64_t bound[4];
    for (int r = 0; r < 4; r++) {
        TAG(ahead_row) *w = &ah->row[r];
        int64_t v[4];
        int fr = INT32_MAX, ft = INT32_MAX;
        for (int k = 0; k < 4; k++) { /* entry k is v[k] 2^-e[k], |v| under 2^49 */
            v[k] = scale[r] * c.q[4 * k + r];
            if (v[k] == 0) continue;
            int f = c.e[k] - (TAG(ahead_bits)(v[k] < 0 ? (uint64_t)0 - (uint64_t)v[k] : (uint64_t)v[k]) - 14);
            if (k == 3) ft = f;
            else if (f < fr) fr = f;
        }
        uint32_t dm[4] = {0, 0, 0, 0}; /* each mantissa's rounding error, 2^-16 */
        for (int pass = 0; pass < 2; pass++) { /* a mantissa rounded up to 2^14: one bit fewer */
            int over = 0;
            for (int k = 0; k < 3; k++) {
                w->m[k] = fr == INT32_MAX ? 0 : TAG(ahead_mantissa)(v[k], c.e[k] - fr, &dm[k]);
                over |= w->m[k] >= (1 << 14) || w->m[k] <= -(1 << 14);
            }
            if (!over) break;
            fr--;
        }
        w->mt = ft == INT32_MAX ? 0 : TAG(ahead_mantissa)(v[3], c.e[3] - ft, &dm[3]);
        if (w->mt >= (1 << 14) || w->mt <= -(1 << 14)) { ft--; w->mt = TAG(ahead_mantissa)(v[3], c.e[3] - ft, &dm[3]); }
        if (fr == INT32_MAX && ft == INT32_MAX) fr = ft = 0; /* a row of zeros */
        else if (fr == INT32_MAX) fr = ft;
        else if (ft == INT32_MAX) ft = fr;
        F[r] = fr < ft ? fr : ft;
        uint64_t b = 0;
        w->drot = fr - F[r];
        w->dt = ft - F[r];
        if (w->drot > 30) { w->m[0] = w->m[1] = w->m[2] = 0; w->drot = 0; b += 2; } /* under 2 units */
        if (w->dt > 45) { w->mt = 0; w->dt = 0; b += 1; }                            /* under a unit */
        /* (sum |m| |dq| + |dm| 2^15 + |dm| |dq|) 2^-drot and the floor (|dq| <= 1/2); |dm| 2^14
         * 2^-dt and the floor */
        uint64_t am = 0;
        for (int k = 0; k < 3; k++)
            am += (uint64_t)(w->m[k] < 0 ? -(int64_t)w->m[k] : w->m[k]) * 32768u + (uint64_t)dm[k] * 32768u + dm[k];
        b += TAG(ahead_ceil_shift)(am, -w->drot - 16, 1u << 20) + 1;
        b += TAG(ahead_ceil_shift)((uint64_t)dm[3] << 14, -w->dt - 16, 1u << 20) + 1;
        b += TAG(ahead_ceil_shift)(perr * (uint64_t)scale[r], F[r] - 23, (uint64_t)1 << 20) + 16;
        if (b >= ((uint64_t)1 << 18)) return 0;
        bound[r] = b;
    }
    if (ah->row[3].m[0] == 0 && ah->row[3].m[1] == 0 && ah->row[3].m[2] == 0 && ah->row[3].mt == 0) return 0;
    ah->bz = (int32_t)bound[2];
    ah->bw = (int32_t)bound[3];
    ah->h[0] = F[3] - F[0] - 15;
    ah->h[1] = F[3] - F[1] - 15;
    ah->gz = F[3] - F[2];
    /* e's constants at a common exponent b: c2 = bound[W] 2^-b <= 256, c1 = K 2^-b <= 2^16 */
    int bits_k = TAG(ahead_bits)(bound[0] > bound[1] ? bound[0] : bound[1]) + (F[3] - (F[0] < F[1] ? F[0] : F[1]));
    int b = TAG(ahead_bits)(bound[3]) - 8;
    if (bits_k - 16 > b) b = bits_k - 16;
    for (;; b++) {
        uint64_t k0 = TAG(ahead_ceil_shift)(bound[0], F[3] - F[0] - b, (uint64_t)1 << 17);
        uint64_t k1 = TAG(ahead_ceil_shift)(bound[1], F[3] - F[1] - b, (uint64_t)1 << 17);
        uint64_t c2 = TAG(ahead_ceil_shift)(bound[3], -b, (uint64_t)1 << 17);
        uint64_t c1 = k0 > k1 ? k0 : k1;
        if (c1 <= ((uint64_t)1 << 16) && c2 <= 256u) { ah->c1 = (int32_t)c1; ah->c2 = (int32_t)c2; break; }
        if (b > 64) return 0;
    }
    ah->eb = b + 8 - 30;
    return 1;
}

/* Whether a 2^g < b for certain (a, b < 2^31): a floored quotient or product errs to the safe side */
LUX__ALWAYS_INLINE int TAG(ahead_below)(uint32_t a, int g, uint32_t b)
{
    if (g >= 0) return g < 31 && a < (b >> g);
    return (-g > 31 ? 0u : a >> -g) < b;
}

/* Vertex i's rough window position (normal[0], normal[1]: x, and y down, from the viewport's
 * centre in 2^-U pixel) and its bound e (normal[2], or -1 when the vertex is not surely inside the
 * near and far planes and the guard band, with w clearly above 0: then no triangle of it is
 * culled ahead); outcode LUX__OUT_AHEAD until transform_ahead. */
static void TAG(ahead_vertex)(const lux_context *ctx, const TAG(ahead) *ah, int32_t i, TAG(lux__lit_vertex) *out)
{
    SCALAR p[4];
    int frac = TAG(fetch_position)(ctx, i, p);
    out->outcode = (uint16_t)LUX__OUT_AHEAD;
    out->normal[2] = -1;
    if (p[3] != (SCALAR)1 << frac) return; /* w != 1: the exact path */
    uint32_t big = (uint32_t)1 << frac;
    for (int k = 0; k < 3; k++) big |= p[k] < 0 ? (uint32_t)0 - (uint32_t)p[k] : (uint32_t)p[k];
    int sh = 17 - lux__clz32(big); /* bits - 15 */
    sh = sh > 0 ? sh : 0;
    const int32_t q0 = TAG(fewer_bits)(p[0], sh), q1 = TAG(fewer_bits)(p[1], sh), q2 = TAG(fewer_bits)(p[2], sh);
    const int tq = frac - sh; /* q3 = 2^tq, tq <= 14 */
    int32_t S[4];
    const TAG(ahead_row) *w = ah->row;
    for (int r = 0; r < 4; r++, w++) {
        int32_t s = (w->m[0] * q0 + w->m[1] * q1 + w->m[2] * q2) >> w->drot;
        int t = tq - w->dt;
        S[r] = s + (t >= 0 ? (int32_t)((uint32_t)w->mt << t) : w->mt >> (-t > 31 ? 31 : -t));
    }
    const int32_t sw = S[3];
    if (sw < (1 << 18) || sw <= 16 * ah->bw) return; /* w clearly positive */
    uint32_t az = (uint32_t)(S[2] < 0 ? -S[2] : S[2]) + (uint32_t)ah->bz;
    if (!TAG(ahead_below)(az, ah->gz, (uint32_t)(sw - ah->bw))) return; /* |z| < w */
    /* S_W's top 16 bits and their reciprocal: S / S_W = S 2^-k r 2^-30, within 2^-15 relatively */
    const int k = 16 - lux__clz32((uint32_t)sw); /* 3 .. 15 */
    const uint32_t r = lux__recip30((uint32_t)sw >> k);
    int32_t off[2];
    uint32_t amax = 0;
    for (int x = 0; x < 2; x++) {
        uint32_t a = (uint32_t)(S[x] < 0 ? -S[x] : S[x]);
        int s = ah->h[x] - k; /* offset = S 2^(h + 15 - k) r 2^-30 = (S 2^(h - k)) r 2^-15 */
        if (s >= 0) {
            if (s >= 17 || a >= (1u << (17 - s))) return;
            a <<= s;
        } else { /* rounded: within half a unit */
            a = -s > 31 ? 0u : ((a >> (-s - 1)) + 1u) >> 1;
        }
        if (a >= (1u << 17)) return;
        uint32_t o = (a * r + (1u << 14)) >> 15; /* rounded; under 2^32 */
        if (o >= (1u << 15)) return;
        off[x] = S[x] < 0 ? -(int32_t)o : (int32_t)o;
        amax = o > amax ? o : amax;
    }
    /* e: (K + (|offset| + e) bound[W]) / S_W with e <= 64 and 1 / S_W <= (r + 1) 2^-(30 + k),
     * rounded up; then the rounding of S 2^(h - k) (half a unit), 2^-15 between r 2^-15 and
     * 2^(15 + k) / S_W (times S 2^(h - k) <= 2 (|offset| + 1)), the final rounding (half a unit)
     * and the snap (half a sub-pixel, an eighth of a unit at most) */
    uint32_t n = (((uint32_t)ah->c1 + (amax + 64u) * (uint32_t)ah->c2) >> 8) + 1u; /* under 2^15.1 */
    n *= r + 1u;
    int s = ah->eb - k;
    int32_t e;
    if (s >= 0) {
        if (s > 6 || n >= (1u << (31 - s))) return;
        e = (int32_t)(n << s);
    } else {
        e = (int32_t)((-s > 31 ? 0u : n >> -s) + 1u);
    }
    e += (int32_t)(amax >> 13) + 2;
    if (e > 64) return;
    if ((off[0] < 0 ? -off[0] : off[0]) + e >= ah->guard[0] || (off[1] < 0 ? -off[1] : off[1]) + e >= ah->guard[1])
        return; /* surely inside the guard band: |x|, |y| < 2 w */
    out->normal[0] = off[0];
    out->normal[1] = -off[1];
    out->normal[2] = e;
}

/* Whether culling drops triangle a, b, c for certain, by its rough positions: each within e of
 * its exact one on both axes, so the doubled area (b - a) x (c - a) moves by at most
 * 2 e (|x1| + |y1| + |x2| + |y2|) + 8 e^2 (b - a = (x1, y1), c - a = (x2, y2)) */
static int TAG(ahead_culled)(const lux_context *ctx, const TAG(lux__lit_vertex) *a, const TAG(lux__lit_vertex) *b,
                             const TAG(lux__lit_vertex) *c)
{
    int32_t ea = a->normal[2], eb = b->normal[2], ec = c->normal[2];
    if ((ea | eb | ec) < 0) return 0;
    int32_t e = ea > eb ? ea : eb;
    e = e > ec ? e : ec;
    int32_t x1 = b->normal[0] - a->normal[0], y1 = b->normal[1] - a->normal[1];
    int32_t x2 = c->normal[0] - a->normal[0], y2 = c->normal[1] - a->normal[1];
    uint32_t ax1 = (uint32_t)(x1 < 0 ? -x1 : x1), ay1 = (uint32_t)(y1 < 0 ? -y1 : y1);
    uint32_t ax2 = (uint32_t)(x2 < 0 ? -x2 : x2), ay2 = (uint32_t)(y2 < 0 ? -y2 : y2);
    if ((ax1 | ay1 | ax2 | ay2) >= (1u << 15)) return 0; /* the products stay under 2^30 */
    int32_t area = x1 * y2 - x2 * y1;
    int32_t margin = 2 * e * ((int32_t)(ax1 + ay1 + ax2 + ay2) + 4 * e); /* under 2^24 */
    if (area <= margin && area >= -margin) return 0;
    return TAG(culled)(ctx, area);
}

/* The vertices of a triangle that is not culled ahead, transformed (as transform_vertex), or in
 * the marking pass marked */
static void TAG(transform_ahead)(lux_context *ctx, const TAG(lazy_lit) *lz, const TAG(lux__lit_vertex) *a,
                                 const TAG(lux__lit_vertex) *b, const TAG(lux__lit_vertex) *c,
                                 const TAG(lux__lit_vertex) *provoking)
{
    const TAG(lux__lit_vertex) *v[4] = {a, b, c, provoking};
    if (!lz->lit) { /* entries of the draw's vertex cache (lux__draw) */
        for (int i = 0; i < 4; i++) {
            if (!(v[i]->outcode & LUX__OUT_AHEAD)) continue;
            TAG(vcache_entry) *e = TAG(cache_entry)(lz, v[i]);
            TAG(transform_vertex)(ctx, e->tag, &e->v);
        }
        return;
    }
    for (int i = 0; i < 4; i++) {
        TAG(lux__lit_vertex) *mine = lz->lit + (v[i] - lz->lit); /* (the draw's own, writable) */
        if (!(mine->outcode & LUX__OUT_AHEAD)) continue;
        if (lz->mode == LAZY_MARK) mine->outcode = (uint16_t)(mine->outcode | LUX__OUT_NEEDED);
        else TAG(transform_vertex)(ctx, lz->lo + (int32_t)(mine - lz->lit), mine);
    }
}
#endif

#if S_IS_FIXED
/* Test hook (tests/core/test_ahead.c): array vertex i as ahead_vertex places it and as the exact
 * transform does, in window sub-pixels (y down): rough x, y and e (-1: not sure), exact x, y (valid
 * when not clipped) and whether the exact path clips it; 0 when ahead_setup refuses the state. */
int TAG(lux__ahead_probe)(lux_context *ctx, int32_t i, int32_t out[6])
{
    if (ctx->dirty) TAG(validate)(ctx);
    TAG(ahead) ah;
    if (!TAG(ahead_setup)(ctx, &ah)) return 0;
    TAG(lux__lit_vertex) v, x;
    TAG(ahead_vertex)(ctx, &ah, i, &v);
    const int unit = 1 << (LUX_SUBPIXEL_BITS - ah.units);
    const int32_t cx = ctx->viewport[0] * LUX__SUB + ctx->viewport[2] * (LUX__SUB / 2);
    const int32_t cy = ctx->desc.height * LUX__SUB - (ctx->viewport[1] * LUX__SUB + ctx->viewport[3] * (LUX__SUB / 2));
    const int sure = v.normal[2] >= 0; /* (else ahead_vertex left the position unset) */
    out[0] = sure ? cx + v.normal[0] * unit : 0;
    out[1] = sure ? cy + v.normal[1] * unit : 0;
    out[2] = sure ? v.normal[2] * unit : -1;
    TAG(transform_vertex)(ctx, i, &x);
    out[3] = x.win.x;
    out[4] = x.win.y;
    out[5] = (x.outcode & LUX__OUT_CLIP) != 0;
    return 1;
}
#endif

LUX__INLINE_FAST int32_t TAG(index_at)(lux_enum type, const void *indices, int first, int k)
{
    if (!indices) return first + k;
    if (type == LUX_UNSIGNED_BYTE) return ((const uint8_t *)indices)[k];
    if (type == LUX_UNSIGNED_SHORT) return ((const uint16_t *)indices)[k];
    return (int32_t)(((const uint32_t *)indices)[k] & 0x7fffffffu);
}

/* A draw whose vertices are lit once into borrowed work memory, then assembled by index. A draw is
 * one or more index lists of one primitive type (lux_multi_draw_elements); triangles are numbered
 * across the lists, and each job assembles a contiguous range of those numbers. */
typedef struct TAG(draw_job) {
    lux_context *ctx;
    lux_enum mode, type;
    const int *counts;
    const void *const *lists;     /* NULL: one list of consecutive vertices from `first` */
    int drawcount, first, lo, nverts, ntris, parts;
    int checked;                  /* the range was the caller's (lux_draw_range_elements): test
                                     every index against it */
    TAG(lux__lit_vertex) *lit;
    const TAG(lazy_lit) *lz;      /* lazy lighting: the vertices, lit on demand (else NULL) */
#if S_IS_FIXED
    const struct TAG(ahead) *ah;  /* culling ahead on threads: the rough pass's state */
#endif
    lux__sink part[LUX__MAX_PARTS];
} TAG(draw_job);

#if !S_IS_FIXED && !defined(__OPTIMIZE_SIZE__)
/* Vertices a .. b - 1 of the job as array_vertex would light them (light_job has checked that
 * light_lanes applies, or that lighting is off), LUX__LANES at a time: fetched one by one,
 * transformed and lit as structures of arrays (process_vertex's and eye_and_normal's operations
 * in their order), then finished one by one. Unlit, a vertex keeps its colour, as in
 * process_vertex. */
static void TAG(light_range_lanes)(TAG(draw_job) *j, int a, int b)
{
    enum { B = LUX__LANES };
    const lux_context *ctx = j->ctx;
    const TAG(lux__state) *st = ST(ctx);
    const float *M = st->modelview[ctx->mv_top].m, *P = st->projection[ctx->proj_top].m, *N = st->_normal_matrix;
    const int normalize = (ctx->enabled & LUX__EN_NORMALIZE) != 0, rescale = (ctx->enabled & LUX__EN_RESCALE) != 0;
    const int lit = (ctx->enabled & LUX__EN_LIGHTING) != 0;
    /* the vertex colour is read for colour material, or unlit to keep */
    const int want_colour = (ctx->enabled & LUX__EN_COLOR_MATERIAL) != 0 || !lit;
    TAG(lux__lanes) v;
    for (int i0 = a; i0 < b; i0 += B) {
        int n = b - i0 < B ? b - i0 : B;
        float p[4][B], q[3][B], e[4][B], c[4][B];
        for (int k = 0; k < B; k++) {
            /* a short last block repeats its first vertex in the lanes past its end */
            int i = i0 + (k < n ? k : 0);
            if (k < n && i + 4 < b) LUX__PREFETCH(&j->lit[i + 4], sizeof *j->lit, 1); /* as light_job */
            SCALAR pos[4], nrm[3], col[4];
            const SCALAR *pn, *pc;
            (void)TAG(fetch_vertex)(ctx, j->lo + i, pos, nrm, &pn, col, want_colour ? &pc : NULL);
            for (int r = 0; r < 4; r++) p[r][k] = pos[r];
            for (int r = 0; r < 3; r++) q[r][k] = pn[r];
            if (want_colour)
                for (int r = 0; r < 4; r++) v.vc[r][k] = pc[r];
        }
        for (int r = 0; r < 4; r++)
            for (int k = 0; k < B; k++) e[r][k] = S_DOT4(M[r], p[0][k], M[4 + r], p[1][k], M[8 + r], p[2][k], M[12 + r], p[3][k]);
        for (int r = 0; r < 4; r++)
            for (int k = 0; k < B; k++) c[r][k] = S_DOT4(P[r], e[0][k], P[4 + r], e[1][k], P[8 + r], e[2][k], P[12 + r], e[3][k]);
        float (*front)[B] = v.vc, (*back)[B] = v.vc; /* unlit: the vertex colour, as process_vertex */
        if (lit) {
            for (int k = 0; k < B; k++) {
                v.nx[k] = S_DOT3(N[0], q[0][k], N[1], q[1][k], N[2], q[2][k]);
                v.ny[k] = S_DOT3(N[3], q[0][k], N[4], q[1][k], N[5], q[2][k]);
                v.nz[k] = S_DOT3(N[6], q[0][k], N[7], q[1][k], N[8], q[2][k]);
            }
            if (normalize) {
                int32_t ok[B];
                TAG(normalize_lanes)(v.nx, v.ny, v.nz, ok);
            } else if (rescale) {
                for (int k = 0; k < B; k++) { v.nx[k] *= st->_rescale; v.ny[k] *= st->_rescale; v.nz[k] *= st->_rescale; }
            }
            for (int k = 0; k < B; k++) {
                float w = e[3][k];
                int32_t divide = (w != S_ONE) & (w != S_ZERO);
                float x = e[0][k] / w, y = e[1][k] / w, z = e[2][k] / w;
                v.ex[k] = divide ? x : e[0][k];
                v.ey[k] = divide ? y : e[1][k];
                v.ez[k] = divide ? z : e[2][k];
            }
            TAG(light_lanes)(ctx, &v);
            front = v.out;
            back = ctx->two_side ? v.back : v.out;
        }
        for (int k = 0; k < n; k++) {
            TAG(lux__lit_vertex) *out = &j->lit[i0 + k];
            for (int r = 0; r < 4; r++) {
                out->clip[r] = c[r][k];
                out->color[0][r] = front[r][k];
                out->color[1][r] = back[r][k];
            }
            TAG(finish_vertex)(ctx, out);
        }
    }
}
#endif

static void TAG(light_job)(void *arg, int job)
{
    TAG(draw_job) *j = (TAG(draw_job) *)arg;
    const int part = lux__job_part(job, j->parts, lux__threads(j->ctx));
    int64_t lo, hi;
    lux__part_range(j->nverts, j->parts, part, &lo, &hi);
    int a = (int)lo, b = (int)hi;
#if !S_IS_FIXED && !defined(__OPTIMIZE_SIZE__)
    if (!(j->ctx->enabled & LUX__EN_LIGHTING) || (!TAG(per_pixel)(j->ctx) && TAG(lanes_apply)(j->ctx))) {
        TAG(light_range_lanes)(j, a, b);
        return;
    }
#endif
    for (int i = a; i < b; i++) {
        /* the lit vertex four ahead, for writing: last frame's assembly on the other core may
         * still hold it */
        if (i + 4 < b) LUX__PREFETCH(&j->lit[i + 4], sizeof *j->lit, 1);
        TAG(array_vertex)(j->ctx, j->lo + i, &j->lit[i]);
    }
}

#if S_IS_FIXED
/* Culling ahead on threads (draw_lit_once), the first pass: the rough positions of a part's
 * vertices */
static void TAG(ahead_job)(void *arg, int job)
{
    TAG(draw_job) *j = (TAG(draw_job) *)arg;
    int64_t lo, hi;
    lux__part_range(j->nverts, j->parts, lux__job_part(job, j->parts, lux__threads(j->ctx)), &lo, &hi);
    for (int i = (int)lo; i < (int)hi; i++) TAG(ahead_vertex)(j->ctx, j->ah, j->lo + i, &j->lit[i]);
}
/* The third: the part's vertices that the marking pass marked, transformed and lit as light_job
 * does every vertex */
static void TAG(needed_job)(void *arg, int job)
{
    TAG(draw_job) *j = (TAG(draw_job) *)arg;
    int64_t lo, hi;
    lux__part_range(j->nverts, j->parts, lux__job_part(job, j->parts, lux__threads(j->ctx)), &lo, &hi);
    for (int i = (int)lo; i < (int)hi; i++)
        if (j->lit[i].outcode & LUX__OUT_NEEDED) TAG(array_vertex)(j->ctx, j->lo + i, &j->lit[i]);
}
#endif

#if !S_IS_FIXED
int TAG(lux__light_arrays)(lux_context *ctx, int first, int count, int lanes, SCALAR (*colors)[2][4], SCALAR (*clip)[4])
{
    if (ctx->dirty) TAG(validate)(ctx);
    if (TAG(per_pixel)(ctx) || first < 0 || count < 0) return 0;
#if !defined(__OPTIMIZE_SIZE__)
    if (lanes && (ctx->enabled & LUX__EN_LIGHTING) && !TAG(lanes_apply)(ctx)) return 0;
#else
    if (lanes) return 0;
#endif
    TAG(lux__lit_vertex) lit[16];
    TAG(draw_job) j;
    memset(&j, 0, sizeof j);
    j.ctx = ctx;
    j.lit = lit;
    for (int at = 0; at < count; at += 16) {
        int n = count - at < 16 ? count - at : 16;
        j.lo = first + at;
#if !defined(__OPTIMIZE_SIZE__)
        if (lanes) TAG(light_range_lanes)(&j, 0, n);
        else
#endif
            for (int i = 0; i < n; i++) TAG(array_vertex)(ctx, j.lo + i, &lit[i]);
        for (int i = 0; i < n; i++) {
            memcpy(colors[at + i], lit[i].color, sizeof colors[0]);
            memcpy(clip[at + i], lit[i].clip, sizeof clip[0]);
        }
    }
    return 1;
}
#endif

/* Whether vertex i (from the range's first) is in the draw's lit range. Only a caller's range
 * (lux_draw_range_elements, j->checked) can miss an index; GL leaves such triangles undefined, lux
 * skips them. */
static inline int TAG(lit_has)(const TAG(draw_job) *j, int32_t i)
{
    return (uint32_t)i < (uint32_t)j->nverts;
}

/* Triangles k0 .. k1 - 1 of an index list of LUX_TRIANGLES (16- or 32-bit indices, as index_at). */
static void TAG(assemble_triangles)(TAG(draw_job) *j, lux__sink *sink, const void *ix, int k0, int k1)
{
    const TAG(lux__lit_vertex) *lit = j->lit;
    const TAG(lazy_lit) *lz = j->lz;
    const int32_t lo = j->lo;
    if (j->checked && j->type == LUX_UNSIGNED_SHORT) { /* the caller's range: three compares a triangle */
        const uint16_t *q = (const uint16_t *)ix + 3 * (size_t)k0;
        const uint32_t n = (uint32_t)j->nverts;
        for (int k = k0; k < k1; k++, q += 3) {
            const uint32_t i0 = (uint32_t)(q[0] - lo), i1 = (uint32_t)(q[1] - lo), i2 = (uint32_t)(q[2] - lo);
            if (i0 < n && i1 < n && i2 < n) TAG(triangle)(j->ctx, sink, &lit[i0], &lit[i1], &lit[i2], &lit[i2], lz);
        }
        return;
    }
    if (j->checked) { /* the caller's range: one test a triangle, in a loop of its own */
        for (int k = k0; k < k1; k++) {
            if (k + 6 < k1 && j->type == LUX_UNSIGNED_INT) /* (as below) */
                for (int i = 3 * k + 18; i < 3 * k + 21; i++) {
                    int32_t at = TAG(index_at)(LUX_UNSIGNED_INT, ix, 0, i) - lo;
                    if (TAG(lit_has)(j, at)) LUX__PREFETCH(&lit[at], sizeof *lit, 0);
                }
            int32_t i0 = TAG(index_at)(j->type, ix, 0, 3 * k) - lo, i1 = TAG(index_at)(j->type, ix, 0, 3 * k + 1) - lo,
                    i2 = TAG(index_at)(j->type, ix, 0, 3 * k + 2) - lo;
            if (TAG(lit_has)(j, i0) && TAG(lit_has)(j, i1) && TAG(lit_has)(j, i2))
                TAG(triangle)(j->ctx, sink, &lit[i0], &lit[i1], &lit[i2], &lit[i2], lz);
        }
        return;
    }
    if (j->type == LUX_UNSIGNED_SHORT) {
        const uint16_t *q = (const uint16_t *)ix + 3 * (size_t)k0;
        for (int k = k0; k < k1; k++, q += 3) {
            const TAG(lux__lit_vertex) *c = &lit[q[2] - lo];
            TAG(triangle)(j->ctx, sink, &lit[q[0] - lo], &lit[q[1] - lo], c, c, lz);
        }
        return;
    }
    const uint32_t *q = (const uint32_t *)ix + 3 * (size_t)k0;
    for (int k = k0; k < k1; k++, q += 3) {
        /* index order is not memory order: the vertices of the triangle six ahead on their
         * way (with threads the other core often lit them) */
        if (k + 6 < k1)
            for (int i = 18; i < 21; i++) LUX__PREFETCH(&lit[(int32_t)(q[i] & 0x7fffffffu) - lo], sizeof *lit, 0);
        const TAG(lux__lit_vertex) *c = &lit[(int32_t)(q[2] & 0x7fffffffu) - lo];
        TAG(triangle)(j->ctx, sink, &lit[(int32_t)(q[0] & 0x7fffffffu) - lo], &lit[(int32_t)(q[1] & 0x7fffffffu) - lo], c, c, lz);
    }
}

/* Triangles k0 .. k1 - 1 of an index list of any mode: with mode and type constant at the call
 * (assemble_list), prim_triangle and index_at fold to that pair's arithmetic. */
LUX__INLINE_FAST void TAG(assemble_range)(TAG(draw_job) *j, lux__sink *sink, const void *ix, int count, int k0, int k1,
                                            const lux_enum mode, const lux_enum type)
{
    for (int k = k0; k < k1; k++) {
        int p[4];
        if (!TAG(prim_triangle)(mode, count, k, p)) break;
        int32_t at[4];
        for (int i = 0; i < 3; i++) at[i] = TAG(index_at)(type, ix, j->first, p[i]) - j->lo;
        /* the provoking vertex: the third or the first but in half of the quads (GL: a quad's last) */
        at[3] = p[3] == p[2] ? at[2] : p[3] == p[0] ? at[0] : TAG(index_at)(type, ix, j->first, p[3]) - j->lo;
        if (j->checked && !(TAG(lit_has)(j, at[0]) && TAG(lit_has)(j, at[1]) && TAG(lit_has)(j, at[2]) && TAG(lit_has)(j, at[3])))
            continue;
        const TAG(lux__lit_vertex) *v[4];
        for (int i = 0; i < 4; i++) v[i] = &j->lit[at[i]];
        TAG(triangle)(j->ctx, sink, v[0], v[1], v[2], v[3], j->lz);
    }
}

static void TAG(assemble_list)(TAG(draw_job) *j, lux__sink *sink, const void *ix, int count, int k0, int k1)
{
    if (j->mode == LUX_TRIANGLES && ix && j->type != LUX_UNSIGNED_BYTE) {
        /* the common indexed case (OBJ meshes, 16-bit index lists) stepping through the list, no
         * bound test (k < count / 3, so 3 k + 2 < count): on a Cortex-M0 2% of the bunny frame
         * fewer than assemble_range with these constants */
        TAG(assemble_triangles)(j, sink, ix, k0, k1);
        return;
    }
#if !defined(__OPTIMIZE_SIZE__)
    /* strips and fans of 32-bit indices (the shapes of lux-render) in loops of their own */
    if (ix && j->type == LUX_UNSIGNED_INT) {
        switch (j->mode) {
        case LUX_QUAD_STRIP: TAG(assemble_range)(j, sink, ix, count, k0, k1, LUX_QUAD_STRIP, LUX_UNSIGNED_INT); return;
        case LUX_TRIANGLE_STRIP: TAG(assemble_range)(j, sink, ix, count, k0, k1, LUX_TRIANGLE_STRIP, LUX_UNSIGNED_INT); return;
        case LUX_TRIANGLE_FAN: TAG(assemble_range)(j, sink, ix, count, k0, k1, LUX_TRIANGLE_FAN, LUX_UNSIGNED_INT); return;
        default: break;
        }
    }
#endif
    TAG(assemble_range)(j, sink, ix, count, k0, k1, j->mode, j->type);
}

static void TAG(assemble_job)(void *arg, int job)
{
    TAG(draw_job) *j = (TAG(draw_job) *)arg;
    const int part = lux__job_part(job, j->parts, lux__threads(j->ctx));
    int64_t lo, hi;
    lux__part_range(j->ntris, j->parts, part, &lo, &hi);
    int a = (int)lo, b = (int)hi;
    /* the part's sink is counted in a local: two parts' sinks share a cache line of j->part, and
     * a count there per record would move that line between the cores (false sharing) */
    lux__sink sink = j->part[part];
    int base = 0; /* number of the first triangle of list d */
    for (int d = 0; d < j->drawcount && base < b; d++) {
        int n = TAG(prim_triangles)(j->mode, j->counts[d]);
        const void *ix = j->lists ? j->lists[d] : NULL;
        int k0 = a > base ? a - base : 0, k1 = b - base < n ? b - base : n;
        TAG(assemble_list)(j, &sink, ix, j->counts[d], k0, k1);
        base += n;
    }
    j->part[part] = sink;
}

static int TAG(draw_lit_once)(lux_context *ctx, lux_enum mode, int first, const int *counts, lux_enum type,
                              const void *const *lists, int drawcount, const int32_t *range)
{
    int32_t lo, hi;
    int64_t ntris = 0, nindices = 0;
    for (int d = 0; d < drawcount; d++) {
        nindices += counts[d];
        ntris += TAG(prim_triangles)(mode, counts[d]);
    }
    int threads = lux__threads(ctx);
    if (range) lo = range[0], hi = range[1];
    else lux__index_range(ctx, type, first, counts, lists, drawcount, nindices, &lo, &hi);
    if (hi < lo || ntris == 0) return 1;
    if (ntris > INT32_MAX) return 0;
    size_t nverts = (size_t)(hi - lo) + 1;
    if (nverts > (size_t)INT32_MAX / sizeof(TAG(lux__lit_vertex))) return 0;
    TAG(draw_job) j;
    /* room for a record per triangle stays in front of the borrowed vertices (clipping into fans
     * may need more: then lux_finish reports LUX_ERR_WORK, as it would without the borrowing) */
    j.lit = (TAG(lux__lit_vertex) *)lux__work_borrow(ctx, nverts * sizeof(TAG(lux__lit_vertex)), (size_t)ntris);
    if (!j.lit) return 0;
    j.ctx = ctx; j.mode = mode; j.type = type; j.counts = counts; j.lists = lists; j.drawcount = drawcount;
    j.first = first; j.lo = lo; j.nverts = (int)nverts; j.ntris = (int)ntris; j.checked = range != NULL;
    TAG(lazy_lit) lazy = {j.lit, lo, LAZY_ON_DEMAND, NULL};
    j.lz = NULL;
#if S_IS_FIXED
    TAG(ahead) ah;
    j.ah = &ah;
#endif
    const int lazy_on = ctx->lazy_lighting && (ctx->enabled & LUX__EN_LIGHTING) && (ctx->enabled & LUX__EN_CULL_FACE) &&
                        !TAG(per_pixel)(ctx);
    /* enough work per job to pay for handing it out */
    j.parts = threads > 1 && j.nverts >= LUX__PART_MIN ? (threads * 4 < LUX__MAX_PARTS ? threads * 4 : LUX__MAX_PARTS) : 1;
    if (lazy_on && threads == 1) {
        /* Lazy lighting (lux_init: ctx->lazy_lighting): about half of a closed mesh's vertices
         * belong to culled triangles only. Every vertex is transformed and snapped here, and the
         * assembly lights one when the first triangle it draws needs it (light_on_demand): the
         * same bytes, since a vertex's lighting depends on nothing else. One thread only: two
         * could light the same vertex at once. */
#if S_IS_FIXED
        /* culling ahead of the transform: the vertices only culled triangles use stay as they are */
        if (TAG(ahead_setup)(ctx, &ah))
            for (int i = 0; i < j.nverts; i++) TAG(ahead_vertex)(ctx, &ah, j.lo + i, &j.lit[i]);
        else
#endif
            for (int i = 0; i < j.nverts; i++) TAG(transform_vertex)(ctx, j.lo + i, &j.lit[i]);
        j.lz = &lazy;
#if S_IS_FIXED
    } else if (lazy_on && TAG(ahead_setup)(ctx, &ah)) {
        /* Threads cannot transform or light on demand (two could do one vertex at once), but they
         * can cull ahead in passes: the rough positions in parallel, the marks on this thread
         * alone (the only writes that triangles of two parts would share), then the marked
         * vertices transformed and lit in parallel, as light_job lights every vertex; the
         * assembly drops the triangles culled ahead. The same bytes. */
        lux__run_jobs(ctx, TAG(ahead_job), &j, j.parts);
        const int parts = j.parts;
        lazy.mode = LAZY_MARK;
        j.lz = &lazy;
        j.parts = 1;
        j.part[0] = ctx->sink; /* (nothing is emitted) */
        TAG(assemble_job)(&j, 0);
        j.parts = parts;
        lux__run_jobs(ctx, TAG(needed_job), &j, j.parts);
        lazy.mode = LAZY_SKIP;
#endif
    } else {
        lux__run_jobs(ctx, TAG(light_job), &j, j.parts);
    }
    const int aparts = threads * LUX__ASSEMBLY_PARTS;
    j.parts = threads > 1 && ctx->deferred && j.ntris >= LUX__PART_MIN ? (aparts < LUX__MAX_PARTS ? aparts : LUX__MAX_PARTS) : 1;
    if (j.parts == 1) {
        j.part[0] = ctx->sink;
        TAG(assemble_job)(&j, 0);
        ctx->sink = j.part[0];
    } else {
        /* each job fills its own share of the free records; the shares then join the frame in
         * job order, which is the order a single thread would have produced */
        size_t free_recs = ctx->sink.cap - ctx->sink.count, share = free_recs / (size_t)j.parts;
        for (int p = 0; p < j.parts; p++) {
            j.part[p].rec = ctx->sink.rec + ctx->sink.count + (size_t)p * share;
            j.part[p].count = 0;
            j.part[p].cap = share;
            j.part[p].overflow = 0;
        }
        lux__run_jobs(ctx, TAG(assemble_job), &j, j.parts);
        int overflow = 0;
        for (int p = 0; p < j.parts; p++) overflow |= j.part[p].overflow;
        if (overflow) {
            /* a share ran out although the whole may fit: assemble again in one piece */
            j.parts = 1;
            j.part[0] = ctx->sink;
            TAG(assemble_job)(&j, 0);
            ctx->sink = j.part[0];
        } else {
            lux__frame_add_parts(ctx, j.part, j.parts);
        }
    }
    lux__work_return(ctx);
    return 1;
}

/* lux__draw's borrowed vertex cache (top, size) when fewer than LUX__VCACHE_SLACK records' room is
 * left in front of it: the same memory's top half (its lower slots stay where they are), or, below
 * twice the context's cache, the context's cache with its tags emptied (top NULL) */
static void TAG(vcache_yield)(lux_context *ctx, TAG(vcache_entry) **top, int32_t *size)
{
    if (*size / 2 > LUX__VCACHE_SIZE) {
        *size /= 2;
        (void)lux__work_borrow(ctx, (size_t)*size * sizeof(TAG(vcache_entry)), 0); /* (it fits) */
        return;
    }
    lux__work_return(ctx);
    *top = NULL;
    *size = LUX__VCACHE_SIZE;
    for (int32_t i = 0; i < LUX__VCACHE_SIZE; i++) ST(ctx)->cache_tag[i] = -1;
}
/* The sink's count from which fewer than LUX__VCACHE_SLACK records' room is left in front of the
 * borrowed cache (never, without one): only lux__work_borrow and lux__work_return move sink.cap,
 * so it holds until the next vcache_yield, and the test is one compare a triangle */
static size_t TAG(vcache_crowded_at)(const lux_context *ctx, const TAG(vcache_entry) *top)
{
    if (!top || !ctx->deferred) return SIZE_MAX;
    return ctx->sink.cap + 1u > LUX__VCACHE_SLACK ? ctx->sink.cap + 1u - LUX__VCACHE_SLACK : 0u;
}
#define VCACHE_CROWDED(ctx, at) ((ctx)->sink.count >= (at))
#define VCACHE_YIELD(ctx, top, size, at)                                                           \
    do {                                                                                          \
        TAG(vcache_yield)(ctx, &(top), &(size));                                                  \
        (at) = TAG(vcache_crowded_at)(ctx, top);                                                  \
    } while (0)

static void TAG(draw_cached)(lux_context *ctx, lux_enum mode, int first, const int *counts, lux_enum type,
                             const void *const *lists, int drawcount);

/* A triangle list on threads without room to light its whole index range once (an RP2040's two
 * cores: the vertex cache is one thread's, two could fill one slot at once): in runs of
 * consecutive triangles, each as long as its index range and a record per triangle fit the work
 * memory left, each drawn by draw_lit_once (its passes as jobs) with its range. A vertex shared by
 * two runs is transformed (and lit) in both; the runs' records follow each other in the list's
 * order, so the frame has the bytes of one draw. Only where the list has locality (a run's range
 * at most its triangles + 256 vertices: obj2c's order, or any strip-like mesh); else, and when the
 * records leave too little room, the rest of the list goes through the vertex cache. Returns the
 * triangles drawn in runs. */
#define RUN_MIN 64 /* triangles: a shorter run (but the list's last) is not worth its passes */
#define INDEX_BYTES(type) ((type) == LUX_UNSIGNED_BYTE ? 1u : (type) == LUX_UNSIGNED_SHORT ? 2u : 4u)
static int TAG(draw_runs)(lux_context *ctx, int first, int count, lux_enum type, const void *list)
{
    const int ntris = count / 3;
    const size_t esize = INDEX_BYTES(type);
    const size_t per_tri = ctx->deferred ? sizeof(lux__rtri) : 0u, per_vert = sizeof(TAG(lux__lit_vertex));
    int k = 0;
    while (k < ntris) {
        /* draw_lit_once's borrow: its vertices, a record per triangle in front, alignment */
        const size_t room = lux__work_room(ctx);
        if (room < 16u + per_vert) break;
        /* (the divisions once a run: a Cortex-M0 has no divider) */
        const size_t cap = room - 16u, max_nv = cap / per_vert, max_t = per_tri ? cap / per_tri : (size_t)ntris;
        const uint16_t *q16 = type == LUX_UNSIGNED_SHORT ? (const uint16_t *)list : NULL;
        int32_t lo = INT32_MAX, hi = -1;
        int e = k;
        for (; e < ntris; e++) {
            int32_t l = lo, h = hi;
            for (int c = 0; c < 3; c++) {
                const int32_t i = q16 ? q16[3 * e + c] : TAG(index_at)(type, list, first, 3 * e + c);
                l = i < l ? i : l;
                h = i > h ? i : h;
            }
            const size_t nv = (size_t)(h - l) + 1u, nt = (size_t)(e - k) + 1u; /* (indices are under 2^31) */
            if (nv > max_nv || nt > max_t || nt * per_tri > cap - nv * per_vert) break;
            lo = l;
            hi = h;
        }
        const int t = e - k;
        if (t == 0 || (t < RUN_MIN && e < ntris) || hi - lo + 1 > t + 256) break;
        const int32_t run_range[2] = {lo, hi};
        const int run_count = 3 * t;
        const void *run_list = (const uint8_t *)list + (size_t)3 * (size_t)k * esize;
        if (!TAG(draw_lit_once)(ctx, LUX_TRIANGLES, first, &run_count, type, &run_list, 1, run_range)) break;
        lux__frame_settle(ctx); /* its parts, before the next run records */
        ctx->lit_runs++;
        k = e;
    }
    return k;
}
#undef RUN_MIN

/* Arguments are checked by the entry points (api/context.c). lists == NULL: one list of `counts[0]`
 * consecutive vertices from `first` (draw_arrays). */
void TAG(lux__draw)(lux_context *ctx, lux_enum mode, int first, const int *counts, lux_enum type,
                    const void *const *lists, int drawcount, const int32_t *range)
{
    if (ctx->dirty) TAG(validate)(ctx);
    lux__frame_settle(ctx); /* the last draw's parts, before this one records */
    if (TAG(draw_lit_once)(ctx, mode, first, counts, type, lists, drawcount, range)) return;
    if (lux__threads(ctx) > 1 && mode == LUX_TRIANGLES && lists) {
        for (int d = 0; d < drawcount; d++) {
            const int done = TAG(draw_runs)(ctx, first, counts[d], type, lists[d]);
            if (3 * done >= counts[d]) continue;
            const int rest = counts[d] - 3 * done;
            const void *rest_list = (const uint8_t *)lists[d] + (size_t)3 * (size_t)done * INDEX_BYTES(type);
            TAG(draw_cached)(ctx, mode, first, &rest, type, &rest_list, 1);
        }
        return;
    }
    TAG(draw_cached)(ctx, mode, first, counts, type, lists, drawcount);
}
#undef INDEX_BYTES

/* lux__draw without room to light the draw's vertices once */
static void TAG(draw_cached)(lux_context *ctx, lux_enum mode, int first, const int *counts, lux_enum type,
                             const void *const *lists, int drawcount)
{
    /* No work memory for the whole vertex range: stream through a direct-mapped vertex cache, in
     * the spare work memory the largest power of two of entries (up to 4096) that it holds, else
     * the context's own 32. The borrowed cache sits at the end of the work memory, slot s the s-th
     * entry down from there, so that halving it keeps its lower slots where they are (an index's
     * slot is idx mod size) and hands the upper half's memory to the records: whenever fewer than
     * LUX__VCACHE_SLACK records are left before it, it halves (down to the context's cache), so the
     * draw records as many triangles as it would without a cache (it borrowed room for every one
     * before, and so got none in a work area sized for the visible triangles). */
    TAG(lux__state) *st = ST(ctx);
    TAG(vcache_entry) *top = NULL; /* borrowed: slot s is top[-1 - s] */
    int32_t size = LUX__VCACHE_SIZE;
    for (int32_t n = 4096; lists && n > LUX__VCACHE_SIZE; n /= 2) { /* (draw_arrays has no use for one) */
        uint8_t *mem = (uint8_t *)lux__work_borrow(ctx, (size_t)n * sizeof(TAG(vcache_entry)), LUX__VCACHE_SLACK);
        if (mem) {
            top = (TAG(vcache_entry) *)(void *)mem + n;
            size = n;
            break;
        }
    }
    size_t crowded_at = TAG(vcache_crowded_at)(ctx, top);
    /* lazy lighting (as draw_lit_once's) in the borrowed cache, for triangle lists: a missing vertex
     * is transformed only, lit when a triangle drawn with it needs it (light_on_demand) */
    const int lazy_on = ctx->lazy_lighting && (ctx->enabled & LUX__EN_LIGHTING) && (ctx->enabled & LUX__EN_CULL_FACE) &&
                        !TAG(per_pixel)(ctx) && mode == LUX_TRIANGLES;
    for (int d = 0; d < drawcount; d++) {
        const void *ix = lists ? lists[d] : NULL;
        ctx->prim_mode = mode;
        ctx->prim_count = 0;
        for (int32_t i = 0; i < size; i++) {
            if (top) top[-1 - i].tag = -1;
            else st->cache_tag[i] = -1;
        }
        int k = 0;
        if (lazy_on && ix) {
            TAG(lazy_lit) lz = {NULL, 0, LAZY_ON_DEMAND, top};
#if S_IS_FIXED
            /* culling ahead too: a missing corner gets its rough position only, and triangle()
             * transforms the corners of a triangle it does not cull ahead (transform_ahead) */
            TAG(ahead) ah;
            const int ahead = TAG(ahead_setup)(ctx, &ah);
#define CACHE_FILL(e, i)                                                                      \
    do {                                                                                      \
        if (ahead) TAG(ahead_vertex)(ctx, &ah, i, &(e)->v);                                   \
        else TAG(transform_vertex)(ctx, i, &(e)->v);                                          \
    } while (0)
#else
#define CACHE_FILL(e, i) TAG(transform_vertex)(ctx, i, &(e)->v)
#endif
            /* 16-bit lists (OBJ meshes, firmware) read in line: index_at is a call under -Os */
            const uint16_t *q16 = type == LUX_UNSIGNED_SHORT ? (const uint16_t *)ix : NULL;
            const int count = counts[d];
            for (; k + 2 < count; k += 3) {
                if (VCACHE_CROWDED(ctx, crowded_at)) VCACHE_YIELD(ctx, top, size, crowded_at);
                if (!top) break; /* the rest through the context's cache */
                int32_t i0, i1, i2;
                if (q16) {
                    i0 = q16[k]; i1 = q16[k + 1]; i2 = q16[k + 2];
                } else {
                    i0 = TAG(index_at)(type, ix, first, k); i1 = TAG(index_at)(type, ix, first, k + 1);
                    i2 = TAG(index_at)(type, ix, first, k + 2);
                }
                const int32_t s0 = i0 & (size - 1), s1 = i1 & (size - 1), s2 = i2 & (size - 1);
                TAG(vcache_entry) *e0 = &top[-1 - s0], *e1 = &top[-1 - s1], *e2 = &top[-1 - s2];
                if ((s0 == s1 && i0 != i1) || (s0 == s2 && i0 != i2) || (s1 == s2 && i1 != i2)) {
                    /* two corners in one slot: this triangle through copies, lit as they come */
                    TAG(lux__lit_vertex) lv[3];
                    const int32_t id[3] = {i0, i1, i2};
                    for (int i = 0; i < 3; i++) TAG(array_vertex)(ctx, id[i], &lv[i]);
                    TAG(triangle)(ctx, &ctx->sink, &lv[0], &lv[1], &lv[2], &lv[2], NULL);
                    continue;
                }
                if (e0->tag != i0) { CACHE_FILL(e0, i0); e0->tag = i0; }
                if (e1->tag != i1) { CACHE_FILL(e1, i1); e1->tag = i1; }
                if (e2->tag != i2) { CACHE_FILL(e2, i2); e2->tag = i2; }
                TAG(triangle)(ctx, &ctx->sink, &e0->v, &e1->v, &e2->v, &e2->v, &lz);
            }
#undef CACHE_FILL
        }
        for (; k < counts[d]; k++) {
            int32_t idx = TAG(index_at)(type, ix, first, k);
            if (!ix) {
                TAG(lux__lit_vertex) lv;
                TAG(array_vertex)(ctx, idx, &lv);
                TAG(assemble)(ctx, &lv);
                continue;
            }
            if (VCACHE_CROWDED(ctx, crowded_at)) VCACHE_YIELD(ctx, top, size, crowded_at);
            int32_t slot = idx & (size - 1);
            TAG(lux__lit_vertex) *v = top ? &top[-1 - slot].v : &st->cache[slot];
            int32_t *tag = top ? &top[-1 - slot].tag : &st->cache_tag[slot];
            if (*tag != idx) {
                TAG(array_vertex)(ctx, idx, v);
                *tag = idx;
            }
            TAG(assemble)(ctx, v);
        }
    }
    if (top) lux__work_return(ctx);
    ctx->prim_mode = 0;
    ctx->prim_count = 0;
}
#undef VCACHE_CROWDED
#undef VCACHE_YIELD
