/* A mesh compiled into the firmware: S15.16 positions and unit normals, 16-bit triangle indices.
 * The definitions are generated from an OBJ file at build time by embedded/obj2c. */
#ifndef LUX_FW_MESH_H
#define LUX_FW_MESH_H

#include <stdint.h>

#include <lux/lux.h>

extern const int fw_mesh_vertex_count;
extern const int fw_mesh_triangle_count;
extern const lux_fixed fw_mesh_positions[];   /* x, y, z per vertex */
extern const lux_fixed fw_mesh_normals[];     /* nx, ny, nz per vertex */
extern const uint16_t fw_mesh_indices[];      /* 3 per triangle, counter-clockwise */

#endif
