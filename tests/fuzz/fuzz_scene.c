/* Fuzz target: the scene script parser (extra/scene/lux_scene.h). Bytes are a script: parse it; a
 * refusal must be one line "fuzz.scene:LINE: message" or "fuzz.scene: message"; a script that
 * parses and passes lux_scene_check (frames 0 and 3) is replayed on a small context (at most 48 x
 * 48, float or fixed, immediate or banded), where lux_scene_render must not fail (its header: a
 * failure there means a check was missing) and no guard byte may change.
 *
 * `obj` reads files: a script naming an absolute path, `..` or a backslash is skipped (it could
 * name a device or a huge file); relative paths resolve in a private folder holding two small OBJ
 * files and an MTL (tri.obj, quad.obj, quad.mtl). */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "fuzz.h"
#include "rb.h"
#include "scene/lux_scene.h"

static char base_dir[64];

static void write_file(const char *name, const char *text)
{
    char path[128];
    snprintf(path, sizeof path, "%s/%s", base_dir, name);
    FILE *f = fopen(path, "wb");
    if (!f) return;
    fputs(text, f);
    fclose(f);
}

static void remove_base_dir(void)
{
    static const char *const names[] = {"tri.obj", "quad.obj", "quad.mtl"};
    char path[128];
    for (int i = 0; i < 3; i++) { snprintf(path, sizeof path, "%s/%s", base_dir, names[i]); remove(path); }
    rmdir(base_dir);
}

static void make_base_dir(void)
{
    if (base_dir[0]) return;
    snprintf(base_dir, sizeof base_dir, "/tmp/lux-fuzz-scene-XXXXXX");
    if (!mkdtemp(base_dir)) { snprintf(base_dir, sizeof base_dir, "."); return; }
    atexit(remove_base_dir);
    write_file("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\n");
    write_file("quad.obj", "mtllib quad.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nusemtl red\nf 1 2 3 4\n");
    write_file("quad.mtl", "newmtl red\nKa 0.1 0 0\nKd 1 0 0\nKs 1 1 1\nNs 50\n");
}

static int mentions_outside_path(const uint8_t *d, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        if (d[i] == '/' || d[i] == '\\' || d[i] == '~') return 1;
        if (d[i] == '.' && i + 1 < n && d[i + 1] == '.') return 1;
    }
    return 0;
}

static void check_message(const char *err, const char *what)
{
    size_t len = strlen(err);
    if (len == 0 || strchr(err, '\n') || strncmp(err, "fuzz.scene:", 11) != 0) {
        fprintf(stderr, "fuzz_scene: %s: bad message \"%s\"\n", what, err);
        abort();
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    make_base_dir();
    if (mentions_outside_path(data, size)) return 0;
    char err[1024];
    lux_scene *scene = NULL;
    err[0] = 0;
    if (lux_scene_parse((const char *)data, size, "fuzz.scene", base_dir, &scene, err, sizeof err) != 0) {
        if (scene) { fprintf(stderr, "fuzz_scene: a failed parse returned a scene\n"); abort(); }
        check_message(err, "parse");
        return 0;
    }
    if (!scene) { fprintf(stderr, "fuzz_scene: parse succeeded without a scene\n"); abort(); }
    (void)lux_scene_command_count(scene);
    for (int frame = 0; frame < 4; frame += 3) {
        err[0] = 0;
        if (lux_scene_check(scene, frame, err, sizeof err) != 0) { check_message(err, "check"); continue; }
        int w = 0, h = 0;
        lux_scene_size(scene, frame, &w, &h);
        if (w < 1 || h < 1 || w > LUX_MAX_SIZE || h > LUX_MAX_SIZE) {
            fprintf(stderr, "fuzz_scene: checked scene has size %d x %d\n", w, h);
            abort();
        }
        long tris = lux_scene_triangles(scene, frame);
        if (tris < 0) { fprintf(stderr, "fuzz_scene: %ld triangles\n", tris); abort(); }
        if (tris > 200000) continue; /* valid, but too slow to render per input */
        rb_config cfg;
        memset(&cfg, 0, sizeof cfg);
        cfg.width = w < 48 ? w : 48;
        cfg.height = h < 48 ? h : 48;
        cfg.numeric = (size & 1) ? LUX_FIXED : LUX_FLOAT;
        cfg.format = (size & 2) ? LUX_RGB565 : LUX_RGBA8888;
        if (size & 4) { cfg.band_rows = 1 + (int)(size % 7) % cfg.height; cfg.work_triangles = (size_t)tris + 64; }
        rb_fb fb;
        if (rb_open(&fb, &cfg) != LUX_OK) { fprintf(stderr, "fuzz_scene: lux_init failed\n"); abort(); }
        err[0] = 0;
        if (lux_scene_render(scene, fb.ctx, frame, err, sizeof err) != 0 &&
            !(cfg.numeric == LUX_FIXED && strstr(err, "invalid value"))) {
            /* a fixed context refuses numbers beyond S15.16 (lux.h): a clean refusal, not a bug */
            fprintf(stderr, "fuzz_scene: lux_scene_render failed after lux_scene_check passed: %s\n", err);
            /* LUX_FUZZ_LENIENT=1: report and go on (to explore past a known finding) */
            if (!getenv("LUX_FUZZ_LENIENT")) abort();
            check_message(err, "render");
        }
        lux_status st = lux_finish(fb.ctx);
        if (st != LUX_OK && st != LUX_ERR_WORK) { fprintf(stderr, "fuzz_scene: lux_finish: %s\n", lux_status_string(st)); abort(); }
        if (!rb_guards_ok(&fb, "fuzz_scene")) abort();
        rb_close(&fb);
    }
    lux_scene_free(scene);
    return 0;
}
