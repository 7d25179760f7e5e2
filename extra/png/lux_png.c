/* lux_png: PNG reading and atomic PNG writing over libpng (see include/lux/png.h).
 *
 * libpng reports errors by longjmp() out of the failing call. Every setjmp() here sits in a small
 * function (write_body, read_body) whose own locals are never used after the jump: all state that
 * must survive it (open file, buffers, the message) lives in a struct owned by the caller, so no
 * variable is left indeterminate by the jump (C99 7.13.2.1) and nothing needs `volatile`.
 */
#define _XOPEN_SOURCE 700 /* open, fdopen, fsync, clock_gettime (POSIX.1-2008) and realpath (XSI) */

#include "lux/png.h"

#include <errno.h>
#include <fcntl.h>
#include <png.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <time.h>
#include <unistd.h>

/* Tries at a fresh temporary name before giving up: each collision needs a file of that exact
 * random name (36^6 of them) to exist already, so 100 failures mean something else is wrong. */
#define TEMP_ATTEMPTS 100
#define TEMP_SUFFIX_LEN 6

/* State shared with the libpng callbacks and kept across a longjmp. */
typedef struct png_job {
    FILE *fp;             /* the file read, or the temporary file written */
    int io_errno;         /* errno of a failed fwrite/fflush/fread, 0 if none */
    char msg[400];        /* libpng's error message (and the warning before it) */
    char warning[160];    /* its last warning: often the reason for the error that follows */
} png_job;

/* Format a one-line message into err (when given) and return -1. */
static int fail(char *err, size_t err_size, const char *fmt, ...)
{
    if (err && err_size > 0) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(err, err_size, fmt, ap);
        va_end(ap);
        for (char *c = err; *c; c++)
            if (*c == '\n' || *c == '\r')
                *c = ' ';
    }
    return -1;
}

static void error_cb(png_structp png, png_const_charp msg)
{
    png_job *job = (png_job *)png_get_error_ptr(png);
    if (!msg)
        msg = "libpng error";
    if (job->warning[0]) /* e.g. "Invalid IHDR data (Image width exceeds user limit in IHDR)" */
        snprintf(job->msg, sizeof job->msg, "%s (%s)", msg, job->warning);
    else
        snprintf(job->msg, sizeof job->msg, "%s", msg);
    png_longjmp(png, 1);
}

/* Warnings (a bad ancillary chunk, ...) leave the pixels alone: kept only to explain an error. */
static void warning_cb(png_structp png, png_const_charp msg)
{
    png_job *job = (png_job *)png_get_error_ptr(png);
    snprintf(job->warning, sizeof job->warning, "%s", msg ? msg : "");
}

static void write_cb(png_structp png, png_bytep data, size_t len)
{
    png_job *job = (png_job *)png_get_io_ptr(png);
    errno = 0;
    if (fwrite(data, 1, len, job->fp) != len) {
        job->io_errno = errno ? errno : EIO;
        png_error(png, "write failed");
    }
}

static void flush_cb(png_structp png)
{
    png_job *job = (png_job *)png_get_io_ptr(png);
    errno = 0;
    if (fflush(job->fp) == EOF) {
        job->io_errno = errno ? errno : EIO;
        png_error(png, "write failed");
    }
}

static void read_cb(png_structp png, png_bytep data, size_t len)
{
    png_job *job = (png_job *)png_get_io_ptr(png);
    errno = 0;
    if (fread(data, 1, len, job->fp) != len) {
        if (ferror(job->fp)) {
            job->io_errno = errno ? errno : EIO;
            png_error(png, "read failed");
        }
        png_error(png, "unexpected end of file (truncated PNG)");
    }
}

/* ---------------------------------------------------------------------------------------------
 * Writing
 * ------------------------------------------------------------------------------------------- */

/* Where the rows come from: RGBA8 rows used as they are, or rows of a lux_format converted. */
typedef struct row_source {
    const uint8_t *pixels;
    size_t stride;
    int width, height;
    lux_format format;    /* LUX_RGBA8888: rows written directly */
    int color_type;       /* PNG_COLOR_TYPE_RGBA, _RGB or _GRAY */
    uint8_t *rgba_row;    /* width * 4 bytes of scratch for a converted row */
    uint8_t *packed_row;  /* width * 3 bytes: the converted row as RGB or grey */
} row_source;

static const uint8_t *source_row(const row_source *src, int y)
{
    const uint8_t *row = src->pixels + (size_t)y * src->stride;
    if (src->format == LUX_RGBA8888)
        return row;
    lux_format_to_rgba8(src->format, row, (int)src->stride, src->width, 1, src->rgba_row,
                        src->width * 4);
    const uint8_t *in = src->rgba_row;
    uint8_t *out = src->packed_row;
    if (src->color_type == PNG_COLOR_TYPE_GRAY) {
        for (int x = 0; x < src->width; x++)
            out[x] = in[4 * x]; /* grey formats expand to R = G = B */
    } else {
        for (int x = 0; x < src->width; x++) {
            out[3 * x + 0] = in[4 * x + 0];
            out[3 * x + 1] = in[4 * x + 1];
            out[3 * x + 2] = in[4 * x + 2];
        }
    }
    return out;
}

/* Encode the whole image into job->fp. -1 after a libpng error (message in job->msg). */
static int write_body(png_structp png, png_infop info, png_job *job, const row_source *src)
{
    if (setjmp(png_jmpbuf(png)))
        return -1;
    png_set_write_fn(png, job, write_cb, flush_cb);
    png_set_IHDR(png, info, (png_uint_32)src->width, (png_uint_32)src->height, 8, src->color_type,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < src->height; y++)
        png_write_row(png, source_row(src, y));
    png_write_end(png, info);
    return 0;
}

/* A well-mixed 64-bit value (an xorshift-multiply finaliser) for the temporary file's name. */
static uint64_t mix64(uint64_t x)
{
    x ^= x >> 31;
    x *= UINT64_C(0x7fb5d329728ea185);
    x ^= x >> 27;
    x *= UINT64_C(0x81dadef4bc2dd44d);
    x ^= x >> 33;
    return x;
}

/* Create ".lux-XXXXXX.tmp" in PATH's directory with O_EXCL (never an existing file), mode 0666
 * minus the umask. A short name of its own, not PATH with a suffix: PATH may be as long as a name
 * can be (NAME_MAX). */
static FILE *create_temp(const char *path, char *tmp, size_t tmp_size, int *error)
{
    const char *slash = strrchr(path, '/');
    int dir = slash ? (int)(slash - path + 1) : 0;
    static const char digits[] = "0123456789abcdefghijklmnopqrstuvwxyz";
    struct timespec ts = {0, 0};
    clock_gettime(CLOCK_REALTIME, &ts);
    uint64_t seed = mix64((uint64_t)ts.tv_sec * UINT64_C(1000000000) + (uint64_t)ts.tv_nsec) ^
                    mix64((uint64_t)getpid()) ^ mix64((uint64_t)(uintptr_t)&ts);
    for (int attempt = 0; attempt < TEMP_ATTEMPTS; attempt++) {
        uint64_t r = mix64(seed + (uint64_t)attempt);
        char suffix[TEMP_SUFFIX_LEN + 1];
        for (int i = 0; i < TEMP_SUFFIX_LEN; i++, r /= 36)
            suffix[i] = digits[r % 36];
        suffix[TEMP_SUFFIX_LEN] = '\0';
        snprintf(tmp, tmp_size, "%.*s.lux-%s.tmp", dir, path, suffix);
        int fd = open(tmp, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd < 0) {
            if (errno == EEXIST)
                continue;
            *error = errno;
            return NULL;
        }
        FILE *fp = fdopen(fd, "wb");
        if (!fp) {
            *error = errno;
            close(fd);
            unlink(tmp);
        }
        return fp;
    }
    *error = EEXIST;
    return NULL;
}

/* Write src to path atomically; an existing path that is no regular file (a device such as
 * /dev/null, a FIFO) is written to directly: replacing it by a file would destroy it. A symbolic
 * link is followed: the file it names is replaced, never the link (as root, -o /dev/stdout with
 * stdout a file had replaced the link /dev/stdout itself). Messages name the caller's path. */
static int write_png(const char *path, row_source *src, char *err, size_t err_size)
{
    struct stat lst;
    char *real = lstat(path, &lst) == 0 && S_ISLNK(lst.st_mode) ? realpath(path, NULL) : NULL;
    const char *target = real ? real : path; /* a dangling link (no realpath): replaced */
    size_t tmp_size = strlen(target) + sizeof ".lux-.tmp" + TEMP_SUFFIX_LEN;
    char *tmp = malloc(tmp_size);
    if (!tmp) {
        free(real);
        return fail(err, err_size, "%s: out of memory", path);
    }

    int error = 0;
    png_job job;
    memset(&job, 0, sizeof job);
    struct stat st;
    int direct = stat(target, &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode);
    if (direct) {
        int fd = open(target, O_WRONLY | O_CLOEXEC);
        job.fp = fd >= 0 ? fdopen(fd, "wb") : NULL;
        if (!job.fp) {
            error = errno;
            if (fd >= 0) close(fd);
            fail(err, err_size, "%s: cannot open: %s", path, strerror(error));
            free(tmp);
            free(real);
            return -1;
        }
        snprintf(tmp, tmp_size, "%s", target);
    } else {
        job.fp = create_temp(target, tmp, tmp_size, &error);
    }
    if (!job.fp) {
        fail(err, err_size, "%s: cannot create %s: %s", path, tmp, strerror(error));
        free(tmp);
        free(real);
        return -1;
    }

    int ok = 0;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &job, error_cb, warning_cb);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    if (!png || !info) {
        fail(err, err_size, "%s: out of memory", path);
    } else if (write_body(png, info, &job, src) != 0) {
        if (job.io_errno)
            fail(err, err_size, "%s: cannot write %s: %s", path, tmp, strerror(job.io_errno));
        else
            fail(err, err_size, "%s: %s", path, job.msg);
    } else if ((errno = 0, fflush(job.fp)) == EOF) {
        fail(err, err_size, "%s: cannot write %s: %s", path, tmp, strerror(errno ? errno : EIO));
    } else if (!direct && fsync(fileno(job.fp)) != 0 && errno != EINVAL) {
        /* EINVAL: the file system cannot sync (the data is written all the same) */
        fail(err, err_size, "%s: cannot sync %s: %s", path, tmp, strerror(errno));
    } else {
        ok = 1;
    }
    if (png)
        png_destroy_write_struct(&png, info ? &info : NULL);

    errno = 0;
    int closed = fclose(job.fp);
    if (ok && closed != 0) {
        fail(err, err_size, "%s: cannot write %s: %s", path, tmp, strerror(errno ? errno : EIO));
        ok = 0;
    }
    if (ok && !direct && rename(tmp, target) != 0) {
        fail(err, err_size, "%s: cannot rename %s to it: %s", path, tmp, strerror(errno));
        ok = 0;
    }
    if (!ok && !direct)
        unlink(tmp);
    free(tmp);
    free(real);
    return ok ? 0 : -1;
}

/* The checks both writers share: path, pixels, sizes. */
static int check_args(const char *fn, const char *path, const void *pixels, int width, int height,
                      char *err, size_t err_size)
{
    if (!path)
        return fail(err, err_size, "%s: path is NULL", fn);
    if (!*path)
        return fail(err, err_size, "%s: path is empty", fn);
    if (!pixels)
        return fail(err, err_size, "%s: pixels are NULL", path);
    if (width < 1 || width > LUX_PNG_MAX_SIZE || height < 1 || height > LUX_PNG_MAX_SIZE)
        return fail(err, err_size, "%s: size %dx%d outside 1..%d", path, width, height,
                    LUX_PNG_MAX_SIZE);
    return 0;
}

int lux_png_write_rgba8(const char *path, const uint8_t *rgba, int width, int height, int stride,
                        char *err, size_t err_size)
{
    if (check_args("lux_png_write_rgba8", path, rgba, width, height, err, err_size) != 0)
        return -1;
    if (stride == 0)
        stride = width * 4;
    if (stride < width * 4)
        return fail(err, err_size, "%s: stride %d shorter than a row of %d bytes", path, stride,
                    width * 4);
    row_source src;
    memset(&src, 0, sizeof src);
    src.pixels = rgba;
    src.stride = (size_t)stride;
    src.width = width;
    src.height = height;
    src.format = LUX_RGBA8888;
    src.color_type = PNG_COLOR_TYPE_RGBA;
    return write_png(path, &src, err, err_size);
}

int lux_png_write(const char *path, lux_format format, const void *pixels, int stride, int width,
                  int height, char *err, size_t err_size)
{
    if (check_args("lux_png_write", path, pixels, width, height, err, err_size) != 0)
        return -1;
    if (format == LUX_FORMAT_DEFAULT)
        format = LUX_RGBA8888;
    if (format < LUX_RGBA8888 || format >= LUX_FORMAT_COUNT || lux_format_bits(format) == 0)
        return fail(err, err_size, "%s: unknown pixel format %d", path, (int)format);
    size_t row_bytes = lux_format_row_bytes(format, width);
    if (stride == 0)
        stride = (int)row_bytes;
    if (stride < 0 || (size_t)stride < row_bytes)
        return fail(err, err_size, "%s: stride %d shorter than a row of %zu bytes", path, stride,
                    row_bytes);

    row_source src;
    memset(&src, 0, sizeof src);
    src.pixels = (const uint8_t *)pixels;
    src.stride = (size_t)stride;
    src.width = width;
    src.height = height;
    src.format = format;
    src.color_type = format == LUX_RGBA8888                        ? PNG_COLOR_TYPE_RGBA
                     : format == LUX_GRAY8 || format == LUX_MONO1 ? PNG_COLOR_TYPE_GRAY
                                                                   : PNG_COLOR_TYPE_RGB;
    if (format != LUX_RGBA8888) {
        src.rgba_row = malloc((size_t)width * 7); /* 4 bytes RGBA scratch + 3 bytes packed */
        if (!src.rgba_row)
            return fail(err, err_size, "%s: out of memory", path);
        src.packed_row = src.rgba_row + (size_t)width * 4;
    }
    int r = write_png(path, &src, err, err_size);
    free(src.rgba_row);
    return r;
}

/* ---------------------------------------------------------------------------------------------
 * Reading
 * ------------------------------------------------------------------------------------------- */

/* What read_body allocates; freed by the caller whether or not libpng jumped. */
typedef struct read_out {
    uint8_t *rgba;
    png_bytep *rows;
    png_uint_32 width, height;
} read_out;

static int read_body(png_structp png, png_infop info, png_job *job, read_out *out)
{
    if (setjmp(png_jmpbuf(png)))
        return -1;
    png_set_read_fn(png, job, read_cb);
    png_set_user_limits(png, LUX_PNG_MAX_SIZE, LUX_PNG_MAX_SIZE);
    png_read_info(png, info);

    int bit_depth = 0, color_type = 0;
    png_get_IHDR(png, info, &out->width, &out->height, &bit_depth, &color_type, NULL, NULL, NULL);
    /* Transformations to 8-bit RGBA, no gamma correction: the file's values as they are. */
    if (color_type == PNG_COLOR_TYPE_PALETTE)
        png_set_palette_to_rgb(png);
    if (color_type == PNG_COLOR_TYPE_GRAY && bit_depth < 8)
        png_set_expand_gray_1_2_4_to_8(png);
    int has_alpha = (color_type & PNG_COLOR_MASK_ALPHA) != 0;
    if (png_get_valid(png, info, PNG_INFO_tRNS)) {
        png_set_tRNS_to_alpha(png);
        has_alpha = 1;
    }
    if (bit_depth == 16) {
#ifdef PNG_READ_SCALE_16_TO_8_SUPPORTED
        png_set_scale_16(png); /* rounded: v * 255 / 65535 */
#else
        png_set_strip_16(png);
#endif
    }
    if (!(color_type & PNG_COLOR_MASK_COLOR))
        png_set_gray_to_rgb(png);
    if (!has_alpha)
        png_set_filler(png, 0xFF, PNG_FILLER_AFTER);
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    if (png_get_rowbytes(png, info) != (size_t)out->width * 4)
        png_error(png, "cannot convert to 8-bit RGBA");

    out->rgba = malloc((size_t)out->width * out->height * 4);
    out->rows = malloc(sizeof *out->rows * out->height);
    if (!out->rgba || !out->rows)
        png_error(png, "out of memory");
    for (png_uint_32 y = 0; y < out->height; y++)
        out->rows[y] = out->rgba + (size_t)y * out->width * 4;
    png_read_image(png, out->rows);
    png_read_end(png, NULL);
    return 0;
}

int lux_png_read_rgba8(const char *path, uint8_t **rgba, int *width, int *height, char *err,
                       size_t err_size)
{
    if (rgba)
        *rgba = NULL;
    if (width)
        *width = 0;
    if (height)
        *height = 0;
    if (!path)
        return fail(err, err_size, "lux_png_read_rgba8: path is NULL");
    if (!rgba || !width || !height)
        return fail(err, err_size, "%s: NULL output pointer", path);

    png_job job;
    memset(&job, 0, sizeof job);
    job.fp = fopen(path, "rb");
    if (!job.fp)
        return fail(err, err_size, "%s: cannot open: %s", path, strerror(errno));

    unsigned char sig[8];
    size_t got = fread(sig, 1, sizeof sig, job.fp);
    if (got != sizeof sig || png_sig_cmp(sig, 0, sizeof sig) != 0) {
        int e = ferror(job.fp) ? errno : 0;
        fclose(job.fp);
        if (e)
            return fail(err, err_size, "%s: cannot read: %s", path, strerror(e));
        return fail(err, err_size, "%s: not a PNG file", path);
    }

    int ok = 0;
    read_out out;
    memset(&out, 0, sizeof out);
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &job, error_cb, warning_cb);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    if (!png || !info) {
        fail(err, err_size, "%s: out of memory", path);
    } else {
        png_set_sig_bytes(png, (int)sizeof sig);
        if (read_body(png, info, &job, &out) != 0) {
            if (job.io_errno)
                fail(err, err_size, "%s: cannot read: %s", path, strerror(job.io_errno));
            else
                fail(err, err_size, "%s: %s", path, job.msg);
        } else {
            ok = 1;
        }
    }
    if (png)
        png_destroy_read_struct(&png, info ? &info : NULL, NULL);
    fclose(job.fp);
    free(out.rows);
    if (!ok) {
        free(out.rgba);
        return -1;
    }
    *rgba = out.rgba;
    *width = (int)out.width;
    *height = (int)out.height;
    return 0;
}
