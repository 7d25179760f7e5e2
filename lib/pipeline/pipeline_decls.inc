/* Template: the functions each pipeline instance provides (lux__name_f and lux__name_x). */
void TAG(lux__reset)(lux_context *ctx);
void TAG(lux__load_identity)(lux_context *ctx);
void TAG(lux__push_matrix)(lux_context *ctx);
void TAG(lux__pop_matrix)(lux_context *ctx);
/* in matrix construction values (a fixed context keeps a float matrix's precision) */
void TAG(lux__load_matrix)(lux_context *ctx, const MAT_SCALAR m[16]);
void TAG(lux__mult_matrix)(lux_context *ctx, const MAT_SCALAR m[16]);
/* the builders: matrix entries in construction values too, angles (degrees) as SCALAR */
void TAG(lux__translate)(lux_context *ctx, MAT_SCALAR x, MAT_SCALAR y, MAT_SCALAR z);
void TAG(lux__rotate)(lux_context *ctx, SCALAR degrees, MAT_SCALAR x, MAT_SCALAR y, MAT_SCALAR z);
void TAG(lux__scale)(lux_context *ctx, MAT_SCALAR x, MAT_SCALAR y, MAT_SCALAR z);
void TAG(lux__frustum)(lux_context *ctx, const MAT_SCALAR p[6]);
void TAG(lux__ortho)(lux_context *ctx, const MAT_SCALAR p[6]);
void TAG(lux__perspective)(lux_context *ctx, SCALAR fovy, MAT_SCALAR aspect, MAT_SCALAR znear, MAT_SCALAR zfar);
void TAG(lux__look_at)(lux_context *ctx, const MAT_SCALAR p[9]);
void TAG(lux__get_matrix)(lux_context *ctx, lux_enum which, SCALAR m[16]);
void TAG(lux__light)(lux_context *ctx, lux_enum light, lux_enum pname, const SCALAR *p);
void TAG(lux__get_light)(lux_context *ctx, lux_enum light, lux_enum pname, SCALAR *p);
void TAG(lux__light_model)(lux_context *ctx, lux_enum pname, const SCALAR *p);
void TAG(lux__material)(lux_context *ctx, lux_enum face, lux_enum pname, const SCALAR *p);
void TAG(lux__get_material)(lux_context *ctx, lux_enum face, lux_enum pname, SCALAR *p);
void TAG(lux__track_color)(lux_context *ctx);
void TAG(lux__clear_color)(lux_context *ctx, const SCALAR c[4]);
void TAG(lux__clear_depth)(lux_context *ctx, SCALAR d);
void TAG(lux__normal)(lux_context *ctx, const SCALAR n[3]);
void TAG(lux__color)(lux_context *ctx, const SCALAR c[4]);
/* v with frac fraction bits in fixed point (16: S15.16; a float keeps up to 30, lux__float_to_block);
 * ignored in float */
void TAG(lux__vertex)(lux_context *ctx, const SCALAR v[4], int frac);
void TAG(lux__draw)(lux_context *ctx, lux_enum mode, int first, const int *counts, lux_enum type,
                    const void *const *lists, int drawcount, const int32_t *range);
void TAG(lux__lit_color)(lux_context *ctx, const SCALAR pos[4], const SCALAR n[3], SCALAR front[4], SCALAR back[4]);
void TAG(lux__shade_pixel)(const void *user, const int32_t var[LUX__VARYINGS], const int64_t color[4], int back,
                           unsigned out[4]);
