/* lux_png: PNG files for lux colour buffers (outside the core: needs libpng and stdio).
 *
 *   uint8_t rgba[W * H * 4];  ... render ...
 *   char err[256];
 *   if (lux_png_write("out.png", LUX_RGB565, buf, 0, W, H, err, sizeof err) != 0)
 *       fprintf(stderr, "%s\n", err);
 *
 * Every call returns 0 on success; on failure -1 and a one-line message (no newline, naming the
 * file) in err, which may be NULL. Nothing here crashes on bad arguments: NULL pointers, sizes
 * outside 1..LUX_PNG_MAX_SIZE and strides shorter than a row are errors.
 *
 * Writing is atomic: the PNG goes to ".lux-XXXXXX.tmp" in PATH's directory, is flushed to disk
 * (fsync) and then rename()d over PATH. A failure (disk full, unwritable directory, a directory
 * named PATH) removes the temporary file and leaves an existing PATH untouched. An existing PATH
 * that is no regular file (a device such as /dev/null, a FIFO) is written to directly, never
 * replaced. A symbolic link is followed: the file it names is replaced in its own directory and
 * the link stays (a dangling link is replaced by the file). The new file's permissions are 0666 minus the umask, as fopen() would give. Link with liblux_png.a, liblux.a and `pkg-config
 * --libs libpng`.
 */
#ifndef LUX_PNG_H
#define LUX_PNG_H

#include <stddef.h>
#include <stdint.h>

#include "lux/lux.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Largest width or height read or written. 32768^2 RGBA8 pixels are 4 GiB, the most a reader
 * should allocate for one image; it also leaves room for contact sheets of LUX_MAX_SIZE images. */
#define LUX_PNG_MAX_SIZE 32768

/* Write 8-bit RGBA, top row first. stride: bytes from one row to the next, 0 = width * 4. */
int lux_png_write_rgba8(const char *path, const uint8_t *rgba, int width, int height, int stride,
                        char *err, size_t err_size);

/* Write a colour buffer in any lux_format, converted by lux_format_to_rgba8: LUX_RGBA8888 as an
 * RGBA PNG, LUX_GRAY8 and LUX_MONO1 as grey, the other formats as RGB (5 and 6 bit channels with
 * their high bits replicated). stride: bytes from one row to the next, 0 = packed
 * (lux_format_row_bytes). */
int lux_png_write(const char *path, lux_format format, const void *pixels, int stride, int width,
                  int height, char *err, size_t err_size);

/* Read any PNG libpng reads (grey, palette, 1..16 bits, interlaced, with or without alpha) into
 * malloc'd 8-bit RGBA, stride width * 4, top row first; the caller frees *rgba with free(). Values
 * are the file's, without gamma correction: 16-bit samples are rounded to 8 bits, missing alpha is
 * 255, tRNS becomes alpha. On failure *rgba is NULL and *width, *height are 0. */
int lux_png_read_rgba8(const char *path, uint8_t **rgba, int *width, int *height, char *err,
                       size_t err_size);

#ifdef __cplusplus
}
#endif
#endif /* LUX_PNG_H */
