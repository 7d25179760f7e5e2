/* Template of span_simd.c: one vectorised span for a vector of W 32-bit lanes. Inputs: W, FN
 * (the function's name), ATTR (its target attribute, or nothing). Lane i holds pixel x + i; the
 * planes step by W gx per block, modulo 2^32 like the scalar loop, so every lane holds the value
 * the scalar loop would have at that pixel. Only whole blocks are drawn; the caller's loop draws
 * the rest. */
ATTR static int FN(const lux__span_rgba *s)
{
    typedef uint32_t vu __attribute__((vector_size(4 * W)));
    typedef int32_t vs __attribute__((vector_size(4 * W)));
    vu lane;
    for (int i = 0; i < W; i++) lane[i] = (uint32_t)i;
    vu z = s->z + lane * s->gz, c[4];
    for (int k = 0; k < 4; k++) c[k] = s->c[k] + lane * s->g[k];
    const uint32_t wz = s->gz * (uint32_t)W;
    uint32_t wc[4];
    for (int k = 0; k < 4; k++) wc[k] = s->g[k] * (uint32_t)W;
    const vs zero = {0}, top = zero + (255 << 16), zone = zero + (int32_t)LUX__Z_ONE;
    int x = s->x0;
    for (; x + W <= s->x1; x += W, z += wz) {
        vu pass = ~(vu){0};
        if (s->depth) {
            vu zz = z;
            if (s->clamp) { /* depth_of: negative to 0, past 1.0 to 1.0 */
                vs v = (vs)z;
                v &= ~(v >> 31);
                vs over = v > zone;
                zz = (vu)((v & ~over) | (zone & over));
            }
            vu stored;
            memcpy(&stored, s->depth + x, sizeof stored);
            pass = (vu)(zz < stored + s->le);
            uint32_t any = 0;
            for (int i = 0; i < W; i++) any |= pass[i];
            if (!any) { for (int k = 0; k < 4; k++) c[k] += wc[k]; continue; }
            vu nz = (zz & pass) | (stored & ~pass);
            memcpy(s->depth + x, &nz, sizeof nz);
        }
        vu px = {0};
        for (int k = 0; k < 4; k++) {
            vu l;
            if (s->clamp) { /* level_of: clamp to [0, 255] levels, then round */
                vs v = (vs)c[k];
                v &= ~(v >> 31);
                vs over = v > top;
                v = (v & ~over) | (top & over);
                l = ((vu)v + 0x8000u) >> 16;
            } else {
                l = ((c[k] + 0x8000u) >> 16) & 0xffu; /* as the scalar loop's byte store */
            }
            px |= l << (8 * k); /* little-endian: R is the lowest byte, as the scalar loop stores it */
            c[k] += wc[k];
        }
        uint8_t *p = s->color + 4 * (size_t)x;
        if (s->depth) {
            vu old;
            memcpy(&old, p, sizeof old);
            px = (px & pass) | (old & ~pass);
        }
        memcpy(p, &px, sizeof px);
    }
    return x - s->x0;
}
