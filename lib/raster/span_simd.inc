/* Template of span_simd.c: one vectorised span for a vector of W 32-bit lanes. Inputs: W, FN (the
 * function's name), PFX(name) (names of its helpers), ATTR (its target attribute, or nothing),
 * MASK(v) (the lanes' top bits as an int, bit i for lane i) and, where the CPU has them, MASKLOAD
 * and MASKSTORE (loads and stores of the lanes whose top bit is set, touching no other byte). Lane
 * i holds pixel x + i; the planes step by W gx per block, modulo 2^32 like the scalar loop, so
 * every lane holds the value the scalar loop would have at that pixel. Whole blocks are drawn;
 * with MASKSTORE also the last part block, else the caller's loop draws the rest. The clears'
 * word fill comes with it (PFX(fill)). */

typedef uint32_t PFX(vu) __attribute__((vector_size(4 * W)));
typedef int32_t PFX(vs) __attribute__((vector_size(4 * W)));
typedef double PFX(vd) __attribute__((vector_size(8 * W)));

/* The planes of a block: depth, affine colours, perspective weights (q, p1, p2); and what every
 * block of a span reads, loaded once (the pixel stores might alias the span's fields). */
typedef struct PFX(lanes) {
    PFX(vu) z, c0, c1, c2, c3, q, p1, p2;
} PFX(lanes);
typedef struct PFX(fixed) {
    uint8_t *color;
    uint32_t *depth;
    uint32_t le_bias;      /* le + 2^31 */
    PFX(vu) base[4], d1[4], d2[4];
} PFX(fixed);

/* One block of pixels. live: the lanes inside the span (all of them but in the last part block,
 * where `tail` is 1 and memory is reached through the masked loads and stores only; `tail` 2:
 * some lanes dead, whole-vector loads and stores that write the dead lanes' bytes back as they
 * were, for a block the caller knows lies inside its target). The mode arguments are constants
 * at every call, so each combination compiles to its own code. */
ATTR static inline __attribute__((always_inline)) void PFX(block)(const PFX(fixed) *s, const PFX(lanes) *v,
                                                                    int x, PFX(vu) live, const int tail,
                                                                    const int clamp, const int with_depth,
                                                                    const int persp)
{
    typedef PFX(vu) vu;
    typedef PFX(vs) vs;
    const vs zero = {0};
    const int all = (1 << W) - 1;
    int pass = all;
    vu pass_v = live;
    if (with_depth) {
        vu zz = v->z;
        if (clamp || persp) { /* depth_of: negative to 0, past 1.0 to 1.0 */
            const vs zone = zero + (int32_t)LUX__Z_ONE;
            vs d = (vs)zz;
            d &= ~(d >> 31);
            vs over = d > zone;
            zz = (vu)((d & ~over) | (zone & over));
        }
        vu stored;
#ifdef MASKLOAD
        if (tail == 1) stored = (vu)MASKLOAD(s->depth + x, live);
        else
#endif
            memcpy(&stored, s->depth + x, sizeof stored);
        /* unsigned a < b as signed (a ^ 2^31) < (b ^ 2^31); the xor of b = stored + le is an add */
        const vu bias = (vu){0} + 0x80000000u;
        pass_v &= (vu)((vs)(zz ^ bias) < (vs)(stored + s->le_bias));
        pass = MASK(pass_v);
        if (pass == 0) return;
        if (pass != all) zz = (zz & pass_v) | (stored & ~pass_v);
#ifdef MASKSTORE
        if (tail == 1) MASKSTORE(s->depth + x, pass_v, zz);
        else
#endif
            memcpy(s->depth + x, &zz, sizeof zz);
    } else if (tail) {
        pass = MASK(pass_v);
    }
    vu px;
    if (persp) {
        /* persp_weights (raster.c) lane by lane; its one division, 2^30 + q16 / 2 over q16, in
         * doubles: the numerator is below 2^31 and q16 at most 2^17, so the correctly rounded
         * quotient is within 2^-23 of the exact one and at least 2^-17 below the next integer,
         * and truncating it gives the integer quotient */
        const vs one = zero + 1, q_one = zero + (1 << 14);
        vs qs = (vs)v->q, a = (vs)v->p1, b = (vs)v->p2;
        vs q16 = (vs)((vu)qs >> 14);
        vs big = qs > q_one;
        q16 = (q16 & big) | (one & ~big);
        vs a16 = (a >> 14) & ~(a >> 31), b16 = (b >> 14) & ~(b >> 31);
        vs lt = a16 < q16;
        a16 = (a16 & lt) | (q16 & ~lt);
        lt = b16 < q16;
        b16 = (b16 & lt) | (q16 & ~lt);
        vs num = (zero + (1 << 30)) + (q16 >> 1);
        vs r = __builtin_convertvector(__builtin_convertvector(num, PFX(vd)) / __builtin_convertvector(q16, PFX(vd)), vs);
        vu x1 = ((vu)a16 * (vu)r + 0x8000u) >> 16, y1 = ((vu)b16 * (vu)r + 0x8000u) >> 16;
        vs w1 = (vs)x1;
        lt = w1 < q_one;
        w1 = (w1 & lt) | (q_one & ~lt);
        vs rest = q_one - w1, w2 = (vs)y1;
        lt = w2 < rest;
        w2 = (w2 & lt) | (rest & ~lt);
        vu l[4];
        for (int k = 0; k < 4; k++) /* persp_level, in wrapping arithmetic (it never wraps) */
            l[k] = (vu)((vs)(s->base[k] + (vu)w1 * s->d1[k] + (vu)w2 * s->d2[k]) >> 22);
        px = l[0] | (l[1] << 8) | (l[2] << 16) | (l[3] << 24);
    } else if (clamp) { /* level_of: clamp to [0, 255] levels, then round */
        const vs top = zero + (255 << 16);
        vu l[4], cv[4] = {v->c0, v->c1, v->c2, v->c3};
        for (int k = 0; k < 4; k++) {
            vs c = (vs)cv[k];
            c &= ~(c >> 31);
            vs over = c > top;
            c = (c & ~over) | (top & over);
            l[k] = ((vu)c + 0x8000u) >> 16;
        }
        px = l[0] | (l[1] << 8) | (l[2] << 16) | (l[3] << 24);
    } else {
        /* the colours start with the rounding 2^15 added (LOOP): the byte (c >> 16) & 255 moved to
         * byte k of the pixel (R lowest, little-endian, as the scalar loop stores it) */
        px = ((v->c0 >> 16) & 0xffu) | ((v->c1 >> 8) & 0xff00u) | (v->c2 & 0xff0000u) | ((v->c3 << 8) & 0xff000000u);
    }
    uint8_t *p = s->color + 4 * (size_t)x;
#ifdef MASKSTORE
    if (tail == 1) {
        MASKSTORE((uint32_t *)(void *)p, pass_v, px);
        return;
    }
#endif
    if (pass != all) {
        vu old;
        memcpy(&old, p, sizeof old);
        px = (px & pass_v) | (old & ~pass_v);
    }
    memcpy(p, &px, sizeof px);
}

/* The planes at the pixels `at` lanes right of the span's x0 (on the row of its values). Without
 * the clamp an affine level is ((c + 2^15) >> 16) & 255: the rounding 2^15 is added once here (the
 * same sum modulo 2^32); with it the clamp comes first. */
ATTR static inline __attribute__((always_inline)) void PFX(planes_at)(PFX(lanes) *v, const lux__span_rgba *s,
                                                                        PFX(vu) at, const int clamp, const int persp)
{
    const uint32_t round = clamp ? 0u : 0x8000u;
    v->z = s->z + at * s->gz;
    if (persp) { /* the affine colours are not set */
        v->q = s->q + at * s->gq;
        v->p1 = s->p1 + at * s->gp1;
        v->p2 = s->p2 + at * s->gp2;
    } else {
        v->c0 = (s->c[0] + round) + at * s->g[0];
        v->c1 = (s->c[1] + round) + at * s->g[1];
        v->c2 = (s->c[2] + round) + at * s->g[2];
        v->c3 = (s->c[3] + round) + at * s->g[3];
    }
}

/* A step of every plane, n pixels right and r rows down (t: the rows' steps), taken once into a
 * local: the pixel stores might alias the span's fields, so the loops must not read them */
typedef struct PFX(steps) {
    uint32_t z, c[4], q, p1, p2;
} PFX(steps);
ATTR static inline __attribute__((always_inline)) PFX(steps) PFX(steps_of)(const lux__span_rgba *s, const lux__tri_rgba *t,
                                                                              uint32_t n, uint32_t r, const int persp)
{
    PFX(steps) st = {0, {0, 0, 0, 0}, 0, 0, 0};
    st.z = s->gz * n + (t ? t->zy * r : 0u);
    if (persp) {
        st.q = s->gq * n + (t ? t->qy * r : 0u);
        st.p1 = s->gp1 * n + (t ? t->p1y * r : 0u);
        st.p2 = s->gp2 * n + (t ? t->p2y * r : 0u);
    } else {
        for (int k = 0; k < 4; k++) st.c[k] = s->g[k] * n + (t ? t->cy[k] * r : 0u);
    }
    return st;
}
ATTR static inline __attribute__((always_inline)) void PFX(planes_step)(PFX(lanes) *v, const PFX(steps) *st,
                                                                          const int persp)
{
    v->z += st->z;
    if (persp) {
        v->q += st->q; v->p1 += st->p1; v->p2 += st->p2;
    } else {
        v->c0 += st->c[0]; v->c1 += st->c[1]; v->c2 += st->c[2]; v->c3 += st->c[3];
    }
}

/* What every block reads, loaded once (the pixel stores might alias the span's fields) */
ATTR static inline __attribute__((always_inline)) void PFX(fixed_of)(PFX(fixed) *f, const lux__span_rgba *s,
                                                                       uint8_t *color, uint32_t *depth,
                                                                       const int persp)
{
    f->color = color;
    f->depth = depth;
    f->le_bias = s->le + 0x80000000u;
    if (persp)
        for (int k = 0; k < 4; k++) {
            f->base[k] = (PFX(vu)){0} + (uint32_t)s->base[k];
            f->d1[k] = (PFX(vu)){0} + (uint32_t)s->d1[k];
            f->d2[k] = (PFX(vu)){0} + (uint32_t)s->d2[k];
        }
}

/* CALL(clamp, with_depth, persp) for the modes of span s and depth buffer d, each combination its
 * own compiled copy (perspective colours need no clamp: persp_level) */
#define PFX_BY_MODES(CALL, s, d)                                        \
    ((s)->persp ? ((d) ? CALL(1, 1, 1) : CALL(1, 0, 1))                 \
     : (d)      ? ((s)->clamp ? CALL(1, 1, 0) : CALL(0, 1, 0))          \
                : ((s)->clamp ? CALL(1, 0, 0) : CALL(0, 0, 0)))

/* The span for one combination of the modes (constants at each call). */
ATTR static inline __attribute__((always_inline)) int PFX(loop)(const lux__span_rgba *s, const int clamp,
                                                                  const int with_depth, const int persp)
{
    typedef PFX(vu) vu;
    vu lane;
    for (int i = 0; i < W; i++) lane[i] = (uint32_t)i;
    PFX(lanes) v;
    PFX(fixed) f;
    PFX(planes_at)(&v, s, lane, clamp, persp);
    PFX(fixed_of)(&f, s, s->color, s->depth, persp);
    const PFX(steps) block = PFX(steps_of)(s, NULL, W, 0, persp);
    const vu all_lanes = ~(vu){0};
    const int x1 = s->x1;
    int x = s->x0;
    for (; x + W <= x1; x += W) {
        PFX(block)(&f, &v, x, all_lanes, 0, clamp, with_depth, persp);
        PFX(planes_step)(&v, &block, persp);
    }
#ifdef MASKSTORE
    if (x < x1) {
        vu live = (vu)((PFX(vs))lane < (PFX(vs)){0} + (x1 - x));
        PFX(block)(&f, &v, x, live, 1, clamp, with_depth, persp);
        x = x1;
    }
#endif
    return x - s->x0;
}

/* A small triangle for one combination of the modes (lux__tri_rgba_simd): row by row, the box's
 * pixels in the lanes of one block (or of two: `two`), live where covered and inside the box,
 * through the block (`tail` as there). (Up to four blocks in arrays measured 2% slower on S1, and
 * boxes wider than two blocks gained nothing.) */
ATTR static inline __attribute__((always_inline)) int PFX(tri_loop)(const lux__tri_rgba *t, const int two,
                                                                      const int tail, const int clamp,
                                                                      const int with_depth, const int persp)
{
    typedef PFX(vu) vu;
    typedef PFX(vs) vs;
    const lux__span_rgba *s = &t->span;
    vs lane;
    for (int i = 0; i < W; i++) lane[i] = i;
    PFX(lanes) v[2];
    PFX(fixed) f;
    for (int h = 0; h <= two; h++) PFX(planes_at)(&v[h], s, (vu)(lane + h * W), clamp, persp);
    PFX(fixed_of)(&f, s, t->color, t->depth, persp);
    const PFX(steps) row_step = PFX(steps_of)(s, t, 0, 1, persp);
    /* lanes past the box's right end stay dead; the edge functions stepped a pixel a lane */
    const int width = s->x1 - s->x0;
    const vs inside0 = lane < (vs){0} + width, inside1 = lane + W < (vs){0} + width;
    vs e0 = t->e[0] + lane * t->ea[0], e1 = t->e[1] + lane * t->ea[1], e2 = t->e[2] + lane * t->ea[2];
    const int32_t ew0 = t->ea[0] * W, ew1 = t->ea[1] * W, ew2 = t->ea[2] * W;
    for (int row = 0; row < t->rows; row++) {
        vs in = ~((e0 | e1 | e2) >> 31) & inside0;
        if (MASK(in)) PFX(block)(&f, &v[0], s->x0, (vu)in, tail, clamp, with_depth, persp);
        if (two) {
            in = ~(((e0 + ew0) | (e1 + ew1) | (e2 + ew2)) >> 31) & inside1;
            if (MASK(in)) PFX(block)(&f, &v[1], s->x0 + W, (vu)in, tail, clamp, with_depth, persp);
        }
        e0 += t->eb[0]; e1 += t->eb[1]; e2 += t->eb[2];
        for (int h = 0; h <= two; h++) PFX(planes_step)(&v[h], &row_step, persp);
        f.color += t->color_stride;
        if (with_depth) f.depth = (uint32_t *)(void *)((uint8_t *)f.depth + t->depth_stride);
    }
    return 1;
}

/* With masked loads and stores, boxes up to two blocks wide; without, the same through whole
 * blocks when they lie inside the target (t->x_limit), else 0: the caller draws the triangle. */
ATTR static int PFX(tri)(const lux__tri_rgba *t)
{
    const lux__span_rgba *s = &t->span;
    const int width = s->x1 - s->x0, two = width > W;
    if (width > 2 * W) return 0;
#ifdef MASKSTORE
    const int tail = 1;
#else
    const int tail = 2;
    if (s->x0 + (two ? 2 * W : W) > t->x_limit) return 0;
#endif
#define PFX_TRI(c, d, p) (two ? PFX(tri_loop)(t, 1, tail, c, d, p) : PFX(tri_loop)(t, 0, tail, c, d, p))
    return PFX_BY_MODES(PFX_TRI, s, t->depth);
#undef PFX_TRI
}

/* The clears' inner loop (lux__fill32_simd): words w[0 .. k - 1] set to v, two vectors a step;
 * returns k. */
ATTR static size_t PFX(fill)(uint32_t *w, size_t n, uint32_t v)
{
    const PFX(vu) x = (PFX(vu)){0} + v;
    size_t k = 0;
    for (; k + 2u * W <= n; k += 2u * W) {
        memcpy(w + k, &x, sizeof x);
        memcpy(w + k + W, &x, sizeof x);
    }
    return k;
}

ATTR static int FN(const lux__span_rgba *s)
{
#define PFX_SPAN(c, d, p) PFX(loop)(s, c, d, p)
    return PFX_BY_MODES(PFX_SPAN, s, s->depth);
#undef PFX_SPAN
}
#undef PFX_BY_MODES
