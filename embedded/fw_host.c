/* The firmware test programs' platform on the build machine: stdio and exit(). */
#include <stdio.h>
#include <stdlib.h>

#include "fw.h"

void fw_write(const char *text)
{
    fputs(text, stdout);
}

void fw_exit(int code)
{
    fflush(stdout);
    exit(code);
}

void fw_show_rows(const uint16_t *rows, int count, int width, int height, int stride_bytes)
{
    static FILE *ppm;
    static int written;
    const char *path = getenv("FW_SCENE_PPM");
    if (!path)
        return;
    if (!ppm) {
        ppm = fopen(path, "wb");
        if (!ppm) {
            perror(path);
            return;
        }
        fprintf(ppm, "P6\n%d %d\n255\n", width, height);
    }
    for (int r = 0; r < count; r++) {
        const uint16_t *px = (const uint16_t *)(const void *)((const unsigned char *)rows + r * stride_bytes);
        for (int x = 0; x < width; x++) {
            unsigned v = px[x];
            unsigned char rgb[3];
            rgb[0] = (unsigned char)(((v >> 11) & 31u) * 255u / 31u);
            rgb[1] = (unsigned char)(((v >> 5) & 63u) * 255u / 63u);
            rgb[2] = (unsigned char)((v & 31u) * 255u / 31u);
            fwrite(rgb, 1, 3, ppm);
        }
    }
    written += count;
    if (written >= height) {
        if (fclose(ppm) != 0)
            perror(path);
        ppm = NULL;
        written = 0;
    }
}

uint32_t fw_stack_used(void)
{
    return 0u;
}
