/* Template of span_simd.c: one vectorised span for a vector of W 32-bit lanes. Inputs: W, FN
 * (the function's name), LOOP (the name of its loop body), ATTR (its target attribute, or
 * nothing) and MASK(v) (the lanes' top bits as an int, bit i for lane i). Lane i holds pixel
 * x + i; the planes step by W gx per block, modulo 2^32 like the scalar loop, so every lane holds
 * the value the scalar loop would have at that pixel. Only whole blocks are drawn; the caller's
 * loop draws the rest. */

/* The loop for one combination of `clamp` and `with_depth`: both are constants at each call, so
 * every combination compiles to its own loop with the span's fields in registers and no test of
 * them per block. */
ATTR static inline __attribute__((always_inline)) int LOOP(const lux__span_rgba *s, const int clamp,
                                                           const int with_depth)
{
    typedef uint32_t vu __attribute__((vector_size(4 * W)));
    typedef int32_t vs __attribute__((vector_size(4 * W)));
    uint8_t *const color = s->color;
    uint32_t *const depth = s->depth;
    const int x1 = s->x1, all = (1 << W) - 1;
    vu lane;
    for (int i = 0; i < W; i++) lane[i] = (uint32_t)i;
    /* without the clamp a level is ((c + 2^15) >> 16) & 255: the rounding 2^15 is added once here
     * (the same sum modulo 2^32); with it the clamp comes first */
    const uint32_t round = clamp ? 0u : 0x8000u;
    vu z = s->z + lane * s->gz;
    vu r = (s->c[0] + round) + lane * s->g[0], g = (s->c[1] + round) + lane * s->g[1];
    vu b = (s->c[2] + round) + lane * s->g[2], a = (s->c[3] + round) + lane * s->g[3];
    const uint32_t wz = s->gz * (uint32_t)W, wr = s->g[0] * (uint32_t)W, wg = s->g[1] * (uint32_t)W;
    const uint32_t wb = s->g[2] * (uint32_t)W, wa = s->g[3] * (uint32_t)W;
    const vs zero = {0}, top = zero + (255 << 16), zone = zero + (int32_t)LUX__Z_ONE;
    /* unsigned a < b as signed (a ^ 2^31) < (b ^ 2^31); the xor of b = stored + le is an add */
    const vu bias = (vu){0} + 0x80000000u, le_bias = (vu){0} + (s->le + 0x80000000u);
    int x = s->x0;
    for (; x + W <= x1; x += W, z += wz, r += wr, g += wg, b += wb, a += wa) {
        int pass = all;
        vu pass_v = ~(vu){0};
        if (with_depth) {
            vu zz = z;
            if (clamp) { /* depth_of: negative to 0, past 1.0 to 1.0 */
                vs v = (vs)z;
                v &= ~(v >> 31);
                vs over = v > zone;
                zz = (vu)((v & ~over) | (zone & over));
            }
            vu stored;
            memcpy(&stored, depth + x, sizeof stored);
            pass_v = (vu)((vs)(zz ^ bias) < (vs)(stored + le_bias));
            pass = MASK(pass_v);
            if (pass == 0) continue;
            if (pass != all) zz = (zz & pass_v) | (stored & ~pass_v);
            memcpy(depth + x, &zz, sizeof zz);
        }
        vu px;
        if (clamp) { /* level_of: clamp to [0, 255] levels, then round */
            vu l[4], c[4] = {r, g, b, a};
            for (int k = 0; k < 4; k++) {
                vs v = (vs)c[k];
                v &= ~(v >> 31);
                vs over = v > top;
                v = (v & ~over) | (top & over);
                l[k] = ((vu)v + 0x8000u) >> 16;
            }
            px = l[0] | (l[1] << 8) | (l[2] << 16) | (l[3] << 24);
        } else {
            /* the byte (c >> 16) & 255 moved to byte k of the pixel (R lowest, little-endian, as
             * the scalar loop stores it) */
            px = ((r >> 16) & 0xffu) | ((g >> 8) & 0xff00u) | (b & 0xff0000u) | ((a << 8) & 0xff000000u);
        }
        uint8_t *p = color + 4 * (size_t)x;
        if (pass != all) {
            vu old;
            memcpy(&old, p, sizeof old);
            px = (px & pass_v) | (old & ~pass_v);
        }
        memcpy(p, &px, sizeof px);
    }
    return x - s->x0;
}

ATTR static int FN(const lux__span_rgba *s)
{
    if (s->depth) return s->clamp ? LOOP(s, 1, 1) : LOOP(s, 0, 1);
    return s->clamp ? LOOP(s, 1, 0) : LOOP(s, 0, 0);
}
