/* Helpers shared by tests/test_png.c and tests/test_imgdiff.c: a private temporary directory per
 * test, file contents, and a count of leftover "*.tmp-*" files. */
#ifndef LUX_PNG_TESTUTIL_H
#define LUX_PNG_TESTUTIL_H

#include <stddef.h>
#include <stdint.h>

/* A new empty directory under $LUX_TEST_TMPDIR (default /tmp); malloc'd path, NULL on failure. */
char *tu_make_dir(const char *prefix);
/* Remove the directory and everything in it (one level of subdirectories). */
void tu_remove_dir(const char *dir);
/* Entries of dir whose name contains ".tmp-" (what an interrupted atomic write would leave). */
int tu_count_tmp(const char *dir);
/* dir "/" name into out (asserts it fits). */
void tu_join(char *out, size_t out_size, const char *dir, const char *name);
/* Whole file into malloc'd *data; 0 or -1. */
int tu_read_file(const char *path, uint8_t **data, size_t *size);
int tu_write_file(const char *path, const void *data, size_t size);

#endif
