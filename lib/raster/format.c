/* Pixel format facts and the expansion of any format to RGBA8888 (for PNG output and tests). */
#include "lux_mem.h"
#include "raster/format.h"

static const struct { const char *name; int bits; } formats[LUX_FORMAT_COUNT] = {
    {"rgba8888", 32}, {"rgba8888", 32}, {"rgb888", 24}, {"rgb565", 16}, {"rgb565be", 16},
    {"rgb332", 8}, {"gray8", 8}, {"mono1", 1},
};

int lux_format_bits(lux_format f)
{
    return (unsigned)f < LUX_FORMAT_COUNT ? formats[f].bits : 0;
}

const char *lux_format_name(lux_format f)
{
    return (unsigned)f < LUX_FORMAT_COUNT ? formats[f].name : NULL;
}

size_t lux_format_row_bytes(lux_format f, int width)
{
    if (width <= 0 || (unsigned)f >= LUX_FORMAT_COUNT) return 0;
    return ((size_t)width * (size_t)formats[f].bits + 7u) / 8u;
}

lux_status lux_format_to_rgba8(lux_format f, const void *src, int src_stride, int width, int rows, uint8_t *dst,
                               int dst_stride)
{
    if (!src || !dst || width <= 0 || width > LUX_MAX_SIZE || rows <= 0 || rows > LUX_MAX_SIZE ||
        (unsigned)f >= LUX_FORMAT_COUNT)
        return LUX_ERR_ARGUMENT;
    int row = (int)lux_format_row_bytes(f, width); /* (under 2^15 bytes) */
    if (src_stride == 0) src_stride = row;
    if (dst_stride == 0) dst_stride = width * 4;
    if (src_stride < row || dst_stride < width * 4) return LUX_ERR_ARGUMENT;
    for (int y = 0; y < rows; y++) {
        const uint8_t *s = (const uint8_t *)src + (size_t)y * (size_t)src_stride;
        uint8_t *d = dst + (size_t)y * (size_t)dst_stride;
        for (int x = 0; x < width; x++, d += 4) {
            unsigned r, g, b, a = 255, v;
            switch (f) {
            case LUX_RGB888: r = s[3 * x]; g = s[3 * x + 1]; b = s[3 * x + 2]; break;
            case LUX_RGB565: { uint16_t h; memcpy(&h, s + 2 * x, 2); v = h; goto unpack565; }
            case LUX_RGB565BE: v = ((unsigned)s[2 * x] << 8) | s[2 * x + 1];
            unpack565:
                r = (v >> 11) & 31u; g = (v >> 5) & 63u; b = v & 31u;
                r = (r << 3) | (r >> 2); g = (g << 2) | (g >> 4); b = (b << 3) | (b >> 2);
                break;
            case LUX_RGB332:
                v = s[x];
                r = (v >> 5) & 7u; g = (v >> 2) & 7u; b = v & 3u;
                r = (r << 5) | (r << 2) | (r >> 1); g = (g << 5) | (g << 2) | (g >> 1); b = b * 85u;
                break;
            case LUX_GRAY8: r = g = b = s[x]; break;
            case LUX_MONO1: r = g = b = (s[x >> 3] & (0x80u >> (x & 7))) ? 255u : 0u; break;
            default: r = s[4 * x]; g = s[4 * x + 1]; b = s[4 * x + 2]; a = s[4 * x + 3]; break;
            }
            d[0] = (uint8_t)r; d[1] = (uint8_t)g; d[2] = (uint8_t)b; d[3] = (uint8_t)a;
        }
    }
    return LUX_OK;
}
