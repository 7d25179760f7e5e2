/* A main() for the fuzz targets without libFuzzer: runs LLVMFuzzerTestOneInput once on each file
 * named on the command line, and on each regular file of each folder named (not recursive). A
 * finding aborts, as under libFuzzer; exit status 0 when every input ran. */
#define _POSIX_C_SOURCE 200809L
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "fuzz.h"

static int run_file(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) { fprintf(stderr, "replay: cannot open %s\n", path); return 1; }
    size_t cap = 4096, len = 0;
    unsigned char *buf = (unsigned char *)malloc(cap);
    for (;;) {
        if (!buf) { fclose(f); fprintf(stderr, "replay: out of memory\n"); return 1; }
        size_t got = fread(buf + len, 1, cap - len, f);
        len += got;
        if (got == 0) break;
        if (len == cap) { cap *= 2; buf = (unsigned char *)realloc(buf, cap); }
    }
    fclose(f);
    /* an exact-size copy, so that AddressSanitizer sees a read past the input */
    unsigned char *exact = (unsigned char *)malloc(len ? len : 1);
    if (!exact) { free(buf); return 1; }
    if (len) memcpy(exact, buf, len);
    free(buf);
    LLVMFuzzerTestOneInput(exact, len);
    free(exact);
    return 0;
}

int main(int argc, char **argv)
{
    int failed = 0, n = 0;
    for (int i = 1; i < argc; i++) {
        struct stat st;
        if (stat(argv[i], &st) != 0) continue; /* an empty regressions folder may be absent */
        if (!S_ISDIR(st.st_mode)) { failed |= run_file(argv[i]); n++; continue; }
        DIR *d = opendir(argv[i]);
        if (!d) { fprintf(stderr, "replay: cannot read %s\n", argv[i]); failed = 1; continue; }
        struct dirent *e;
        while ((e = readdir(d)) != NULL) {
            if (e->d_name[0] == '.') continue;
            size_t len = strlen(argv[i]) + strlen(e->d_name) + 2;
            char *p = (char *)malloc(len);
            if (!p) { failed = 1; break; }
            snprintf(p, len, "%s/%s", argv[i], e->d_name);
            if (stat(p, &st) == 0 && S_ISREG(st.st_mode)) { failed |= run_file(p); n++; }
            free(p);
        }
        closedir(d);
    }
    fprintf(stderr, "replay: %d inputs%s\n", n, failed ? ", some unreadable" : "");
    if (n == 0) { fprintf(stderr, "replay: no inputs at all (a wrong corpus path?)\n"); return 1; }
    return failed;
}
