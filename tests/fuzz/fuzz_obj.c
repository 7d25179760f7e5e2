/* Fuzz target: the OBJ/MTL loader (extra/obj/lux_obj.h, C++ over tinyobjloader). Bytes are an OBJ
 * file: loaded from memory (MTL files are looked for in a private folder holding one, a.mtl) and,
 * every fourth input, from a temporary file through lux_obj_load. A refusal must be a one-line
 * message naming the file; a loaded mesh must be consistent (indices in range, counts within
 * LUX_OBJ_MAX_COUNT, per-triangle arrays present), survive lux_obj_smooth_normals and draw
 * (lux_obj_draw) into a small guarded context without an error. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "fuzz.h"
#include "obj/lux_obj.h"
#include "rb.h"

static char dir[64];

static void remove_dir(void)
{
    char path[128];
    snprintf(path, sizeof path, "%s/a.mtl", dir);
    remove(path);
    rmdir(dir);
}

static void make_dir(void)
{
    if (dir[0]) return;
    snprintf(dir, sizeof dir, "/tmp/lux-fuzz-obj-XXXXXX");
    if (!mkdtemp(dir)) { snprintf(dir, sizeof dir, "/tmp"); return; }
    atexit(remove_dir);
    char path[128];
    snprintf(path, sizeof path, "%s/a.mtl", dir);
    FILE *f = fopen(path, "wb");
    if (f) { fputs("newmtl m\nKa 0.1 0.2 0.3\nKd 1 0.5 0\nKs 1 1 1\nKe 0 0 0.1\nNs 900\nd 0.5\n", f); fclose(f); }
}

static void bad(const char *what)
{
    fprintf(stderr, "fuzz_obj: %s\n", what);
    abort();
}

static void check_mesh(const lux_obj_mesh *m)
{
    if (m->vertex_count < 0 || m->vertex_count > LUX_OBJ_MAX_COUNT) bad("vertex count out of range");
    if (m->triangle_count < 1 || m->triangle_count > LUX_OBJ_MAX_COUNT) bad("triangle count out of range");
    if (!m->positions || !m->indices || !m->triangle_material || !m->triangle_normals) bad("missing arrays");
    for (long i = 0; i < 3L * m->triangle_count; i++)
        if (m->indices[i] >= (uint32_t)m->vertex_count) bad("index out of range");
    for (int i = 0; i < m->triangle_count; i++) {
        if (m->triangle_material[i] < -1 || m->triangle_material[i] >= m->material_count) bad("material index out of range");
        if (m->triangle_normals[i] > 1) bad("triangle_normals not 0 or 1");
        if (m->triangle_normals[i] && !m->normals) bad("a triangle with normals but no normal array");
    }
    for (int i = 0; i < m->material_count; i++)
        if (!(m->materials[i].shininess >= 0 && m->materials[i].shininess <= 128)) bad("shininess outside 0..128");
    if (!m->warnings) bad("warnings is NULL");
}

static void check_message(const char *err, const char *name)
{
    if (!err[0] || strchr(err, '\n') || strncmp(err, name, strlen(name)) != 0) {
        fprintf(stderr, "fuzz_obj: bad message \"%s\" (expected \"%s...\" on one line)\n", err, name);
        abort();
    }
}

static void draw(const lux_obj_mesh *m, size_t seed)
{
    rb_config cfg;
    memset(&cfg, 0, sizeof cfg);
    cfg.width = 24; cfg.height = 18;
    cfg.numeric = (seed & 1) ? LUX_FIXED : LUX_FLOAT;
    rb_fb fb;
    if (rb_open(&fb, &cfg) != LUX_OK) bad("lux_init failed");
    lux_context *ctx = fb.ctx;
    lux_enable(ctx, LUX_LIGHTING);
    lux_enable(ctx, LUX_LIGHT0);
    lux_enable(ctx, LUX_DEPTH_TEST);
    lux_matrix_mode(ctx, LUX_PROJECTION);
    lux_perspectivef(ctx, 45, 1.33f, 0.1f, 100);
    lux_matrix_mode(ctx, LUX_MODELVIEW);
    lux_look_atf(ctx, 0, 0, 5, 0, 0, 0, 0, 1, 0);
    lux_obj_draw(ctx, m, LUX_OBJ_MTL);
    if (lux_get_error(ctx) != LUX_NO_ERROR) bad("lux_obj_draw raised a lux error");
    lux_finish(ctx);
    if (!rb_guards_ok(&fb, "fuzz_obj")) abort();
    rb_close(&fb);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    make_dir();
    char err[1024];
    lux_obj_mesh *mesh = NULL;
    err[0] = 0;
    int rc = lux_obj_load_memory((const char *)data, size, "fuzz.obj", dir, &mesh, err, sizeof err);
    if (rc != 0) {
        if (mesh) bad("a failed load returned a mesh");
        check_message(err, "fuzz.obj");
    } else {
        if (!mesh) bad("load succeeded without a mesh");
        check_mesh(mesh);
        if (lux_obj_smooth_normals(mesh, (float)(size % 200), err, sizeof err) == 0) check_mesh(mesh);
        if (mesh->triangle_count <= 20000) draw(mesh, size);
        lux_obj_free(mesh);
    }
    /* through a file too (lux_obj_load), now and then: the same verdict */
    if (size % 4 == 0) {
        char path[128];
        snprintf(path, sizeof path, "%s/in-%d.obj", dir, (int)getpid());
        FILE *f = fopen(path, "wb");
        if (!f) return 0;
        if (size) fwrite(data, 1, size, f);
        fclose(f);
        lux_obj_mesh *m2 = NULL;
        int rc2 = lux_obj_load(path, &m2, err, sizeof err);
        if ((rc2 == 0) != (rc == 0)) {
            fprintf(stderr, "fuzz_obj: lux_obj_load (%d) and lux_obj_load_memory (%d) disagree: %s\n", rc2, rc, rc2 ? err : "");
            abort();
        }
        if (rc2 == 0) { check_mesh(m2); lux_obj_free(m2); }
        else check_message(err, path);
        remove(path);
    }
    return 0;
}
