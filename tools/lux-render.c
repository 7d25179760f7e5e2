/* lux-render: render a scene script (docs/scene-format.md) to PNG with lux.
 *
 * Every frame the tool will render is checked before the first is drawn, so a mistake anywhere
 * in the script (or for any frame index) writes nothing. With --frames, the PNGs go to temporary
 * names first and are renamed into place only when all frames have been written.
 */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <limits.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "lux/lux.h"
#include "lux/png.h"
#include "lux/threads.h"
#include "scene/lux_scene.h"

#define PROG "lux-render"
#define MAX_FRAMES 1000000
/* First guess for desc.work: the submitted triangles and a quarter more for clipping, grown by
 * doubling up to this many triangles when lux_finish reports LUX_ERR_WORK. */
#define WORK_TRIANGLES_MAX ((size_t)1 << 26)

static void usage(FILE *f)
{
    fprintf(f,
        "usage: " PROG " SCENE -o OUT.png [options]\n"
        "       " PROG " SCENE --bench N [options]\n"
        "\n"
        "Render the scene script SCENE (one GL 1.x call per line, see docs/scene-format.md) with\n"
        "lux and write a PNG. The whole script is checked first: a mistake prints FILE:LINE: message\n"
        "on stderr, exits with status 1 and writes no file.\n"
        "\n"
        "options:\n"
        "  -o OUT.png        the output file (with --frames: OUT-0000.png, OUT-0001.png, ...);\n"
        "                    - for standard output\n"
        "  --fixed           use the fixed-point pipeline (default: float)\n"
        "  --format FMT      colour buffer format: rgba8888 (default), rgb888, rgb565, rgb565be,\n"
        "                    rgb332, gray8, mono1; the PNG shows what that buffer holds\n"
        "  --band ROWS       render in bands of ROWS rows through the band interface\n"
        "                    (desc.band_rows and desc.flush), assembled into the full image\n"
        "  --threads N       render on N threads (default: the CPUs it may run on, here %d)\n"
        "  --size WxH        override the script's size (1..%d each)\n"
        "  --frames N        render frames 0..N-1 (the word frame in the script is the index) to\n"
        "                    OUT-0000.png ...; a progress bar on stderr when it is a terminal\n"
        "  --bench N         after a warm-up frame, render frames 0..N-1 without writing PNGs\n"
        "                    (with -o: the last frame is written) and print\n"
        "                      frames/s: X\n"
        "                      triangles/s: Y   (triangles submitted, before culling)\n"
        "                      checksum: Z      (64-bit FNV-1a of the last frame's packed rows)\n"
        "  --help            this text\n"
        "  --version         the version\n"
        "\n"
        "The depth buffer is 32-bit; each frame starts cleared to opaque black with depth 1.\n"
        "Exit status: 0 success, 1 an error in the scene or while rendering, 2 a usage error.\n",
        lux_thread_cpu_count(), LUX_MAX_SIZE);
}

static int usage_error(const char *fmt, const char *arg)
{
    fprintf(stderr, PROG ": ");
    fprintf(stderr, fmt, arg);
    fprintf(stderr, " (see " PROG " --help)\n");
    return 2;
}

/* A whole decimal integer in lo..hi. */
static int parse_int(const char *s, long lo, long hi, long *out)
{
    char *end;
    long v;
    if (!s || !*s)
        return -1;
    errno = 0;
    v = strtol(s, &end, 10);
    if (errno || *end || end == s || v < lo || v > hi)
        return -1;
    *out = v;
    return 0;
}

typedef struct options {
    const char *scene;
    const char *out;
    int fixed;
    lux_format format;
    int band;
    int threads;
    int width, height;  /* 0: the script's */
    int frames;         /* 0: a single render */
    int bench;          /* 0: no benchmark */
    int threads_given;  /* --threads was on the command line */
} options;

static int parse_args(int argc, char **argv, options *o)
{
    int i;
    memset(o, 0, sizeof *o);
    o->format = LUX_RGBA8888;
    o->threads = lux_thread_cpu_count();
    for (i = 1; i < argc; i++) {
        const char *a = argv[i], *val = NULL;
        char name[32];
        const char *eq;
        long n;
        if (a[0] != '-' || strcmp(a, "-") == 0) {
            if (o->scene)
                return usage_error("more than one scene: '%s'", a);
            o->scene = a;
            continue;
        }
        /* --name=value or --name value */
        eq = strchr(a, '=');
        if (a[1] == '-' && eq && (size_t)(eq - a) < sizeof name) {
            memcpy(name, a, (size_t)(eq - a));
            name[eq - a] = '\0';
            val = eq + 1;
            a = name;
        }
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            usage(stdout);
            return 1;
        }
        if (strcmp(a, "--version") == 0) {
            printf(PROG " %s (lux %s)\n", LUX_VERSION, LUX_VERSION);
            return 1;
        }
        if (strcmp(a, "--fixed") == 0) {
            if (val)
                return usage_error("'%s' takes no value", a);
            o->fixed = 1;
            continue;
        }
        if (strcmp(a, "-o") != 0 && strcmp(a, "--format") != 0 && strcmp(a, "--band") != 0 &&
            strcmp(a, "--threads") != 0 && strcmp(a, "--size") != 0 &&
            strcmp(a, "--frames") != 0 && strcmp(a, "--bench") != 0)
            return usage_error("unknown option '%s'", argv[i]);
        if (!val) {
            if (i + 1 >= argc)
                return usage_error("'%s' needs a value", a);
            val = argv[++i];
        }
        if (strcmp(a, "-o") == 0) {
            if (!*val)
                return usage_error("'-o' needs a file name%s", "");
            o->out = strcmp(val, "-") == 0 ? "/dev/stdout" : val; /* lux_png follows the link */
        } else if (strcmp(a, "--format") == 0) {
            int f;
            for (f = 1; f < LUX_FORMAT_COUNT; f++) {
                const char *fname = lux_format_name((lux_format)f);
                if (fname && strcmp(fname, val) == 0)
                    break;
            }
            if (f == LUX_FORMAT_COUNT)
                return usage_error("unknown format '%s' (rgba8888, rgb888, rgb565, rgb565be, "
                                   "rgb332, gray8, mono1)", val);
            o->format = (lux_format)f;
        } else if (strcmp(a, "--band") == 0) {
            if (parse_int(val, 1, LUX_MAX_SIZE, &n) != 0)
                return usage_error("--band: '%s' is not a row count 1..8192", val);
            o->band = (int)n;
        } else if (strcmp(a, "--threads") == 0) {
            if (parse_int(val, 1, LUX_THREADS_MAX, &n) != 0)
                return usage_error("--threads: '%s' is not a thread count 1..256", val);
            o->threads = (int)n;
            o->threads_given = 1;
        } else if (strcmp(a, "--size") == 0) {
            const char *x = strchr(val, 'x');
            char w[16];
            long h;
            if (!x || (size_t)(x - val) >= sizeof w)
                return usage_error("--size: '%s' is not WxH", val);
            memcpy(w, val, (size_t)(x - val));
            w[x - val] = '\0';
            if (parse_int(w, 1, LUX_MAX_SIZE, &n) != 0 || parse_int(x + 1, 1, LUX_MAX_SIZE, &h) != 0)
                return usage_error("--size: '%s' is not WxH with each 1..8192", val);
            o->width = (int)n;
            o->height = (int)h;
        } else if (strcmp(a, "--frames") == 0) {
            if (parse_int(val, 1, MAX_FRAMES, &n) != 0)
                return usage_error("--frames: '%s' is not a frame count 1..1000000", val);
            o->frames = (int)n;
        } else {
            if (parse_int(val, 1, MAX_FRAMES, &n) != 0)
                return usage_error("--bench: '%s' is not a frame count 1..1000000", val);
            o->bench = (int)n;
        }
    }
    if (!o->scene)
        return usage_error("no scene given%s", "");
    if (o->frames && o->bench)
        return usage_error("--frames and --bench cannot be combined%s", "");
    if (!o->out && !o->bench)
        return usage_error("no output file (-o OUT.png)%s", "");
    if (o->out && strcmp(o->out, "/dev/stdout") == 0) {
        if (o->frames || o->bench)
            return usage_error("-o - (standard output) takes one image, not --frames or --bench%s", "");
        if (isatty(1))
            return usage_error("-o -: standard output is a terminal, not a place for a PNG%s", "");
    }
    return 0;
}

/* ------------------------------------------------------------------------------------------- */

typedef struct renderer {
    const options *opt;
    const lux_scene *scene;
    lux_thread_pool *pool;
    int width, height;
    size_t row_bytes;
    uint8_t *image;          /* the full frame in the chosen format, packed rows */
    void *band_color;        /* --band: one band of colour */
    void *depth;
    void *ctx_mem;
    void *work;
    size_t work_size;
    size_t work_triangles;
    char err[1024];
} renderer;

static void assemble_band(void *user, const lux_band *band)
{
    renderer *r = (renderer *)user;
    int y;
    for (y = 0; y < band->rows; y++) {
        int row = band->y + y;
        if (row < 0 || row >= r->height)
            continue;
        memcpy(r->image + (size_t)row * r->row_bytes,
               (const uint8_t *)band->color + (size_t)y * (size_t)band->color_stride, r->row_bytes);
    }
}

static void fill_desc(const renderer *r, lux_desc *d)
{
    memset(d, 0, sizeof *d);
    d->width = r->width;
    d->height = r->height;
    d->numeric = r->opt->fixed ? LUX_FIXED : LUX_FLOAT;
    d->format = r->opt->format;
    d->depth_format = LUX_DEPTH32;
    if (r->opt->band > 0) {
        /* a band taller than the frame is one band of the whole frame (lux_init refuses more) */
        d->band_rows = r->opt->band < r->height ? r->opt->band : r->height;
        d->flush = assemble_band;
        d->user = (void *)r;
    }
    if (r->pool && lux_thread_pool_threads(r->pool) > 1)
        d->jobs = lux_thread_pool_jobs(r->pool);
}

static int deferred(const lux_desc *d)
{
    return d->band_rows > 0 || d->jobs.threads > 1;
}

static void free_buffers(renderer *r)
{
    free(r->image);
    free(r->band_color);
    free(r->depth);
    free(r->work);
    r->image = NULL;
    r->band_color = r->depth = r->work = NULL;
    r->work_size = 0;
}

/* (Re)allocate the buffers for a width x height frame. */
static int size_buffers(renderer *r, int width, int height)
{
    lux_desc d;
    size_t color_size, depth_size;
    if (r->image && width == r->width && height == r->height)
        return 0;
    free_buffers(r);
    r->width = width;
    r->height = height;
    r->row_bytes = lux_format_row_bytes(r->opt->format, width);
    fill_desc(r, &d);
    color_size = lux_color_buffer_size(&d);
    depth_size = lux_depth_buffer_size(&d);
    r->image = (uint8_t *)calloc((size_t)height, r->row_bytes);
    if (d.band_rows > 0)
        r->band_color = malloc(color_size ? color_size : 1);
    r->depth = malloc(depth_size ? depth_size : 1);
    if (!r->image || !r->depth || (d.band_rows > 0 && !r->band_color) || !color_size) {
        snprintf(r->err, sizeof r->err, "out of memory for a %dx%d frame", width, height);
        return -1;
    }
    return 0;
}

/* A draw of more vertices than this is lit through lux's vertex cache instead (the same bytes):
 * 453 MB of lit vertices at most */
#define LIT_VERTICES_MAX ((size_t)1 << 22)

static int grow_work(renderer *r, const lux_desc *d, size_t triangles, size_t vertices)
{
    /* records for every triangle (deferred mode only: immediate mode draws them at once), and
     * room for the largest array draw to be lit once per vertex, up to LIT_VERTICES_MAX (three
     * vertices a triangle reserved for a sphere of 4096 x 4096 was 13.6 GB) */
    if (vertices > LIT_VERTICES_MAX)
        vertices = LIT_VERTICES_MAX;
    size_t need = (deferred(d) ? lux_work_size(d, triangles) : 0) + lux_draw_work_size(d, vertices);
    void *w;
    if (need <= r->work_size && r->work)
        return 0;
    free(r->work);
    r->work = NULL;
    r->work_size = 0;
    w = malloc(need);
    if (!w) {
        snprintf(r->err, sizeof r->err, "out of memory for the work area (%zu bytes)", need);
        return -1;
    }
    r->work = w;
    r->work_size = need;
    return 0;
}

/* Render one frame into r->image. */
static int render_frame(renderer *r, int frame)
{
    int w, h;
    lux_desc d;
    lux_context *ctx;
    lux_status st;
    size_t submitted;

    lux_scene_size(r->scene, frame, &w, &h);
    if (r->opt->width)
        w = r->opt->width, h = r->opt->height;
    if (size_buffers(r, w, h) != 0)
        return -1;
    submitted = (size_t)lux_scene_triangles(r->scene, frame);
    if (r->work_triangles < submitted + submitted / 4 + 64)
        r->work_triangles = submitted + submitted / 4 + 64;
    for (;;) {
        fill_desc(r, &d);
        d.color = d.band_rows > 0 ? r->band_color : (void *)r->image;
        d.depth = r->depth;
        if (grow_work(r, &d, r->work_triangles, (size_t)lux_scene_largest_draw(r->scene, frame)) != 0)
            return -1;
        d.work = r->work;
        d.work_size = r->work_size;
        st = lux_init(&ctx, r->ctx_mem, lux_context_size(), &d);
        if (st != LUX_OK) {
            snprintf(r->err, sizeof r->err, "lux_init: %s%s", lux_status_string(st),
                     st == LUX_ERR_UNSUPPORTED && r->opt->fixed
                         ? " (this lux has no fixed-point pipeline)" : "");
            return -1;
        }
        if (lux_scene_render(r->scene, ctx, frame, r->err, sizeof r->err) != 0)
            return -1;
        st = lux_finish(ctx);
        if (st == LUX_ERR_WORK && deferred(&d) && r->work_triangles < WORK_TRIANGLES_MAX) {
            r->work_triangles *= 2;
            continue;
        }
        if (st != LUX_OK) {
            snprintf(r->err, sizeof r->err, "lux_finish (frame %d): %s", frame,
                     lux_status_string(st));
            return -1;
        }
        return 0;
    }
}

static uint64_t checksum(const renderer *r)
{
    uint64_t h = 0xcbf29ce484222325ull; /* FNV-1a 64 offset basis */
    size_t i, n = r->row_bytes * (size_t)r->height;
    for (i = 0; i < n; i++) {
        h ^= r->image[i];
        h *= 0x100000001b3ull; /* FNV 64 prime */
    }
    return h;
}

static double now_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

/* The signals that end a render early and whose end must leave no temporary file behind */
static const int stop_signals[3] = {SIGINT, SIGTERM, SIGHUP};

/* The frame as a PNG at `path`, with the stop signals held while lux_png writes its temporary
 * file and renames it onto `path`: a signal meanwhile is taken after the rename, so an
 * interrupted run leaves the whole new file or the old one, never a temporary (or half) file */
static int write_png(renderer *r, const char *path)
{
    sigset_t hold, old;
    sigemptyset(&hold);
    for (int i = 0; i < 3; i++)
        sigaddset(&hold, stop_signals[i]);
    sigprocmask(SIG_BLOCK, &hold, &old);
    int rc = lux_png_write(path, r->opt->format, r->image, (int)r->row_bytes, r->width, r->height,
                           r->err, sizeof r->err);
    sigprocmask(SIG_SETMASK, &old, NULL);
    return rc;
}

/* OUT.png -> OUT-0007.png */
static char *frame_path(const char *out, int frame)
{
    size_t n = strlen(out), stem = n;
    char *p;
    if (n >= 4 && strcmp(out + n - 4, ".png") == 0)
        stem = n - 4;
    p = (char *)malloc(stem + 32);
    if (p)
        snprintf(p, stem + 32, "%.*s-%04d.png", (int)stem, out, frame);
    return p;
}

static void progress(int done, int total)
{
    const int width = 40;
    int i, filled = (int)((long)done * width / total);
    fprintf(stderr, "\r" PROG ": [");
    for (i = 0; i < width; i++)
        fputc(i < filled ? '#' : '.', stderr);
    fprintf(stderr, "] %d/%d", done, total);
    if (done == total)
        fputc('\n', stderr);
    fflush(stderr);
}

/* --frames writes every frame to a temporary file of its own (".lux-frame-XXXXXX" beside the
 * output, made with O_EXCL: never a file of the user's), then renames them all into place; if a
 * rename fails, the ones before it are undone (an output that existed is restored from a hard
 * link kept as a backup), so a failed run leaves the files as they were. On SIGINT, SIGTERM or
 * SIGHUP the temporary files are removed before the signal takes its course. */
static char **cleanup_paths;
static volatile sig_atomic_t cleanup_count;

static void cleanup_on_signal(int sig)
{
    for (sig_atomic_t i = 0; i < cleanup_count; i++)
        if (cleanup_paths[i])
            unlink(cleanup_paths[i]);
    signal(sig, SIG_DFL);
    raise(sig);
}

/* A new, empty file "DIR/.lux-frame-XXXXXX" (DIR: that of out): its malloc'ed path, or NULL */
static char *new_temp(const char *out)
{
    const char *slash = strrchr(out, '/');
    int dir = slash ? (int)(slash - out + 1) : 0;
    size_t n = (size_t)dir + sizeof ".lux-frame-XXXXXX";
    char *p = (char *)malloc(n);
    int fd;
    if (!p)
        return NULL;
    snprintf(p, n, "%.*s.lux-frame-XXXXXX", dir, out);
    fd = mkstemp(p);
    if (fd < 0) {
        free(p);
        return NULL;
    }
    close(fd);
    return p;
}

static int run_frames(renderer *r)
{
    const options *o = r->opt;
    const int n = o->frames;
    char **final = (char **)calloc((size_t)n, sizeof *final);
    char **temp = (char **)calloc(2 * (size_t)n, sizeof *temp); /* n parts, then n backups */
    int f, rc = 0, bar = isatty(2), placed = 0;
    struct sigaction sa, old[3];
    memset(old, 0, sizeof old); /* (SIG_DFL, should sigaction fail to read one) */
    if (!final || !temp) {
        free(final);
        free(temp);
        snprintf(r->err, sizeof r->err, "out of memory");
        return -1;
    }
    cleanup_paths = temp;
    cleanup_count = 0;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = cleanup_on_signal;
    sigemptyset(&sa.sa_mask);
    /* a signal the caller ignores stays ignored (a shell's background job ignores SIGINT) */
    for (f = 0; f < 3; f++)
        if (sigaction(stop_signals[f], NULL, &old[f]) == 0 && old[f].sa_handler != SIG_IGN)
            sigaction(stop_signals[f], &sa, NULL);
    for (f = 0; f < n && rc == 0; f++) {
        final[f] = frame_path(o->out, f);
        temp[f] = final[f] ? new_temp(o->out) : NULL;
        cleanup_count = f + 1;
        if (!temp[f]) {
            snprintf(r->err, sizeof r->err, "%s: cannot create a temporary file beside it: %s",
                     final[f] ? final[f] : o->out, final[f] ? strerror(errno) : "out of memory");
            rc = -1;
        } else if (render_frame(r, f) != 0 || write_png(r, temp[f]) != 0) {
            rc = -1;
        } else if (bar) {
            progress(f + 1, n);
        }
    }
    if (bar && rc != 0)
        fputc('\n', stderr);
    /* an output that exists is kept as a hard link until every frame is in place; one that is no
     * regular file is not replaced at all */
    for (f = 0; f < n && rc == 0; f++) {
        struct stat st;
        if (lstat(final[f], &st) != 0)
            continue;
        if (!S_ISREG(st.st_mode)) {
            snprintf(r->err, sizeof r->err, "%s: exists and is not a regular file", final[f]);
            rc = -1;
            break;
        }
        temp[n + f] = new_temp(o->out);
        cleanup_count = n + f + 1;
        if (!temp[n + f] || unlink(temp[n + f]) != 0 || link(final[f], temp[n + f]) != 0) {
            snprintf(r->err, sizeof r->err, "%s: cannot keep a copy while replacing it: %s", final[f],
                     strerror(errno));
            rc = -1;
        }
    }
    for (f = 0; f < n && rc == 0; f++, placed++)
        if (rename(temp[f], final[f]) != 0) {
            snprintf(r->err, sizeof r->err, "%s: cannot rename into place: %s", final[f],
                     strerror(errno));
            rc = -1;
            break;
        }
    if (rc != 0)
        for (f = 0; f < placed; f++) { /* undo: the old file back, or none */
            if (temp[n + f])
                rename(temp[n + f], final[f]);
            else
                unlink(final[f]);
        }
    /* the backups, and after a failure the parts (those placed and undone are gone already) */
    for (f = 0; f < 2 * n; f++)
        if (temp[f] && (f >= n || rc != 0))
            unlink(temp[f]);
    for (f = 0; f < 3; f++)
        sigaction(stop_signals[f], &old[f], NULL);
    cleanup_count = 0;
    cleanup_paths = NULL;
    for (f = 0; f < n; f++)
        free(final[f]);
    for (f = 0; f < 2 * n; f++)
        free(temp[f]);
    free(final);
    free(temp);
    return rc;
}

static int run_bench(renderer *r)
{
    const options *o = r->opt;
    double t0, t1, triangles = 0;
    int f;
    if (render_frame(r, 0) != 0) /* warm-up: caches, page faults, the work area's size */
        return -1;
    for (f = 0; f < o->bench; f++)
        triangles += (double)lux_scene_triangles(r->scene, f);
    t0 = now_seconds();
    for (f = 0; f < o->bench; f++)
        if (render_frame(r, f) != 0)
            return -1;
    t1 = now_seconds();
    if (t1 <= t0)
        t1 = t0 + 1e-9;
    printf("frames/s: %.2f\n", (double)o->bench / (t1 - t0));
    printf("triangles/s: %.0f\n", triangles / (t1 - t0));
    printf("checksum: %016llx\n", (unsigned long long)checksum(r));
    /* the figures first: when they cannot be written, no PNG is left behind either */
    if (fflush(stdout) != 0) {
        snprintf(r->err, sizeof r->err, PROG ": cannot write to stdout: %s", strerror(errno));
        return -1;
    }
    if (o->out && write_png(r, o->out) != 0)
        return -1;
    return 0;
}

int main(int argc, char **argv)
{
    options o;
    renderer r;
    lux_scene *scene = NULL;
    int rc, f, last;
    char err[1024];

    rc = parse_args(argc, argv, &o);
    if (rc == 1 && fflush(stdout) != 0) { /* --help, --version: they too must reach stdout */
        fprintf(stderr, PROG ": cannot write to stdout: %s\n", strerror(errno));
        return 1;
    }
    if (rc != 0)
        return rc == 1 ? 0 : rc;

    if (lux_scene_load(o.scene, &scene, err, sizeof err) != 0) {
        fprintf(stderr, "%s\n", err);
        return 1;
    }
    last = o.bench ? o.bench : o.frames ? o.frames : 1;
    for (f = 0; f < last; f++)
        if (lux_scene_check(scene, f, err, sizeof err) != 0) {
            fprintf(stderr, "%s\n", err);
            lux_scene_free(scene);
            return 1;
        }

    /* per-pixel shading is immediate mode's (lux.h): one thread, no bands, unless asked otherwise */
    if (lux_scene_per_pixel(scene)) {
        if (!o.threads_given && !o.band)
            o.threads = 1;
        else if (o.threads > 1 || o.band)
            fprintf(stderr, PROG ": %s: shade_model phong shades as smooth with %s (use --threads 1 "
                    "without --band for per-pixel shading)\n", o.scene, o.band ? "--band" : "more than one thread");
    }
    memset(&r, 0, sizeof r);
    r.opt = &o;
    r.scene = scene;
    r.ctx_mem = malloc(lux_context_size());
    if (!r.ctx_mem) {
        fprintf(stderr, PROG ": out of memory\n");
        lux_scene_free(scene);
        return 1;
    }
    if (o.threads > 1) {
        r.pool = lux_thread_pool_create(o.threads, err, sizeof err);
        if (!r.pool) {
            fprintf(stderr, PROG ": %s\n", err);
            free(r.ctx_mem);
            lux_scene_free(scene);
            return 1;
        }
    }

    if (o.bench)
        rc = run_bench(&r);
    else if (o.frames)
        rc = run_frames(&r);
    else
        rc = (render_frame(&r, 0) == 0 && write_png(&r, o.out) == 0) ? 0 : -1;
    if (rc != 0)
        fprintf(stderr, "%s%s\n", strchr(r.err, ':') ? "" : PROG ": ", r.err);

    lux_thread_pool_destroy(r.pool);
    free_buffers(&r);
    free(r.ctx_mem);
    lux_scene_free(scene);
    if (rc == 0 && fflush(stdout) != 0) {
        fprintf(stderr, PROG ": cannot write to stdout: %s\n", strerror(errno));
        return 1;
    }
    return rc == 0 ? 0 : 1;
}
