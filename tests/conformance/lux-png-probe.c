/* lux-png-probe: check pixels of a PNG against hand-computed values.
 *
 *   lux-png-probe IMAGE.png [--tol N] X,Y=R,G,B[,A] ...
 *
 * Each probe names a pixel (x from the left, y from the top) and its expected bytes; a probe
 * without A leaves alpha unchecked. Prints one line per probe. Exit 0 when every channel of every
 * probe is within N (default 1) of its expected value, 1 when one is not, 2 on an error. The
 * conformance suite uses it where Mesa is wrong against the specification and the expected values
 * come from the lighting equation by hand (see tests/conformance/44-*.scene).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lux/png.h"

static int parse_probe(const char *s, int *x, int *y, int v[4], int *nv)
{
    int n = 0, k;
    char tail;
    k = sscanf(s, "%d,%d=%d,%d,%d,%d%c", x, y, &v[0], &v[1], &v[2], &v[3], &tail);
    if (k == 6)
        n = 4;
    else if (k == 5 && sscanf(s, "%d,%d=%d,%d,%d%c", x, y, &v[0], &v[1], &v[2], &tail) == 5)
        n = 3;
    else
        return -1;
    for (k = 0; k < n; k++)
        if (v[k] < 0 || v[k] > 255)
            return -1;
    *nv = n;
    return 0;
}

int main(int argc, char **argv)
{
    const char *path = NULL;
    int tol = 1, i, failed = 0, probes = 0, width, height;
    uint8_t *rgba = NULL;
    char err[512];

    for (i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--tol") == 0 && i + 1 < argc) {
            char *end;
            long t = strtol(argv[++i], &end, 10);
            if (*end || t < 0 || t > 255) {
                fprintf(stderr, "lux-png-probe: --tol wants 0..255, not '%s'\n", argv[i]);
                return 2;
            }
            tol = (int)t;
        } else if (!path && !strchr(argv[i], '=')) {
            path = argv[i];
        }
    }
    if (!path) {
        fprintf(stderr, "usage: lux-png-probe IMAGE.png [--tol N] X,Y=R,G,B[,A] ...\n");
        return 2;
    }
    if (lux_png_read_rgba8(path, &rgba, &width, &height, err, sizeof err) != 0) {
        fprintf(stderr, "lux-png-probe: %s\n", err);
        return 2;
    }
    for (i = 1; i < argc; i++) {
        int x, y, v[4], nv, k, bad = 0;
        const uint8_t *p;
        if (strcmp(argv[i], "--tol") == 0) {
            i++;
            continue;
        }
        if (argv[i] == path)
            continue;
        if (parse_probe(argv[i], &x, &y, v, &nv) != 0) {
            fprintf(stderr, "lux-png-probe: bad probe '%s' (want X,Y=R,G,B[,A])\n", argv[i]);
            free(rgba);
            return 2;
        }
        if (x < 0 || y < 0 || x >= width || y >= height) {
            fprintf(stderr, "lux-png-probe: probe %d,%d is outside the %dx%d image\n", x, y, width,
                    height);
            free(rgba);
            return 2;
        }
        p = rgba + ((size_t)y * (size_t)width + (size_t)x) * 4;
        for (k = 0; k < nv; k++)
            if (abs((int)p[k] - v[k]) > tol)
                bad = 1;
        printf("%s %s %d,%d: %d %d %d %d, expected %d %d %d", bad ? "FAIL" : "ok  ", path, x, y,
               p[0], p[1], p[2], p[3], v[0], v[1], v[2]);
        if (nv == 4)
            printf(" %d", v[3]);
        printf(" (within %d)\n", tol);
        failed |= bad;
        probes++;
    }
    free(rgba);
    if (probes == 0) {
        fprintf(stderr, "lux-png-probe: no probes given\n");
        return 2;
    }
    return failed ? 1 : 0;
}
