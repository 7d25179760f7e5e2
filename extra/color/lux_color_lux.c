/* lux_color_apply_preset*: the material presets set on a lux context (needs liblux). */
#include "lux/color.h"

void lux_color_apply_presetx(lux_context *ctx, lux_enum face, const lux_material_presetx *m)
{
    if (!m)
        return;
    lux_materialxv(ctx, face, LUX_AMBIENT, m->ambient);
    lux_materialxv(ctx, face, LUX_DIFFUSE, m->diffuse);
    lux_materialxv(ctx, face, LUX_SPECULAR, m->specular);
    lux_materialxv(ctx, face, LUX_EMISSION, m->emission);
    lux_materialx(ctx, face, LUX_SHININESS, m->shininess);
}

#ifndef LUX_NO_FLOAT
void lux_color_apply_presetf(lux_context *ctx, lux_enum face, const lux_material_presetf *m)
{
    if (!m)
        return;
    lux_materialfv(ctx, face, LUX_AMBIENT, m->ambient);
    lux_materialfv(ctx, face, LUX_DIFFUSE, m->diffuse);
    lux_materialfv(ctx, face, LUX_SPECULAR, m->specular);
    lux_materialfv(ctx, face, LUX_EMISSION, m->emission);
    lux_materialf(ctx, face, LUX_SHININESS, m->shininess);
}
#endif
