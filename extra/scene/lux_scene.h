/* lux_scene: the scene script of lux-render (docs/scene-format.md), parsed, checked and replayed
 * on a lux context (outside the core: needs stdio, malloc, lux_obj and lux_shapes).
 *
 *   lux_scene *scene;
 *   char err[512];
 *   if (lux_scene_load("turntable.scene", &scene, err, sizeof err) != 0
 *       || lux_scene_check(scene, frame, err, sizeof err) != 0) { fprintf(stderr, "%s\n", err); ... }
 *   lux_scene_size(scene, frame, &width, &height);      // size W H, default 320 x 240
 *   ... lux_init a fresh context of that size ...
 *   if (lux_scene_render(scene, ctx, frame, err, sizeof err) != 0) ...
 *   lux_finish(ctx);
 *   lux_scene_free(scene);
 *
 * Loading reads and checks the whole script (syntax, argument counts, numbers, names, begin/end
 * nesting, matrix stack depths) and loads every OBJ it names; lux_scene_check checks the values
 * for one frame index (where `frame` stands for a number, its range depends on the frame). Every
 * message is "FILE:LINE: message" (no newline). Nothing is drawn until both have succeeded.
 */
#ifndef LUX_SCENE_H
#define LUX_SCENE_H

#include <stddef.h>

#include "lux/lux.h"

#ifdef __cplusplus
extern "C" {
#endif

#define LUX_SCENE_MAX_LINE 4096      /* bytes in a line, its end excluded */
#define LUX_SCENE_MAX_FILE_SIZE ((size_t)64 << 20)
#define LUX_SCENE_DEFAULT_WIDTH 320
#define LUX_SCENE_DEFAULT_HEIGHT 240

typedef struct lux_scene lux_scene;

/* Read, parse and check a script; OBJ paths are relative to the script's folder. 0, or -1 with
 * *scene NULL and the message in err (may be NULL). */
int lux_scene_load(const char *path, lux_scene **scene, char *err, size_t err_size);

/* The same from memory: `name` is the FILE of messages, `base_dir` the folder OBJ paths are
 * relative to (NULL: the current directory). */
int lux_scene_parse(const char *text, size_t size, const char *name, const char *base_dir,
                    lux_scene **scene, char *err, size_t err_size);

void lux_scene_free(lux_scene *scene);

/* Check every value of the script with `frame` substituted (ranges as GL refuses them, integer
 * arguments, sizes). 0 or -1 and a message; the message names the frame when `frame` caused it. */
int lux_scene_check(const lux_scene *scene, int frame, char *err, size_t err_size);

/* The framebuffer size for `frame` (its `size` line, else 320 x 240). */
void lux_scene_size(const lux_scene *scene, int frame, int *width, int *height);

/* Triangles the script submits for `frame` (begin/end, shapes and OBJ meshes, before culling and
 * clipping): the figure of lux-render --bench and the first guess for desc.work. */
long lux_scene_triangles(const lux_scene *scene, int frame);
/* An upper bound on the vertices of the scene's largest array draw at `frame` (a shape or an OBJ),
 * for sizing the work memory that lights each vertex once (lux_draw_work_size). */
long lux_scene_largest_draw(const lux_scene *scene, int frame);

/* Replay the script for `frame` on ctx, which must be freshly initialised (lux_init): sets the
 * viewport to the whole desc size, clears to opaque black with depth 1, restores GL's clear colour
 * (0, 0, 0, 0), then runs each command. Does not call lux_finish. Returns -1 with
 * "FILE:LINE: ..." if a lux call reports an error (lux_get_error) or a shape refuses its
 * arguments; both mean a check was missing, since lux_scene_check passed. */
int lux_scene_render(const lux_scene *scene, lux_context *ctx, int frame, char *err,
                     size_t err_size);

/* Whether the script selects per-pixel shading (`shade_model phong`), which lux does in immediate
 * mode only (lux.h, LUX_PHONG): a renderer then wants one thread and no bands. */
int lux_scene_per_pixel(const lux_scene *scene);

/* Number of commands (for tests). */
int lux_scene_command_count(const lux_scene *scene);

#ifdef __cplusplus
}
#endif
#endif /* LUX_SCENE_H */
