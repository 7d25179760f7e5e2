/* lux_color: the course's colour lessons as code (outside the core: link build/liblux_color.a).
 *
 *   - colour models: RGB <-> CMY, RGB <-> CMYK, RGB <-> HSV, and an HSV ramp for false colour
 *   - mixing: additive light (red + green = yellow) and subtractive ink (yellow + magenta = red)
 *   - filters: light through glass or off paper, component by component (lux_color_filter*)
 *   - material presets from one base colour (the notes' matte, plastic, metal)
 *   - colour vision deficiency simulation on RGBA8 images (Machado, Oliveira & Fernandes 2009)
 *
 * NUMBERS
 *   Every function has a float version (suffix f, absent in a LUX_NO_FLOAT build) and a fixed-point
 *   one (suffix x, lux_fixed S15.16, 1.0 = LUX_FIXED_ONE), both compiled from one source. Colour
 *   components are 0..1; inputs outside are clamped (NaN counts as 0) except where a function says
 *   otherwise. Hue is in degrees, 0..360 (red 0, yellow 60, green 120, cyan 180, blue 240,
 *   magenta 300); any hue is accepted and taken modulo 360. Arrays may alias (in == out is fine).
 *   The fixed versions agree with the float ones to within 2^-14 (a few LSBs; the tests hold them to
 *   it).
 *
 * CONVENTIONS (the course notes)
 *   CMY  = 1 - RGB (ink removes the light it absorbs)
 *   CMYK: black extraction K = 1 - max(R, G, B); C = (1 - R - K) / (1 - K), likewise M, Y; for pure
 *         black (K = 1) C = M = Y = 0. Back: R = (1 - C)(1 - K).
 *   HSV  (A. R. Smith, "Color Gamut Transform Pairs", SIGGRAPH 1978): V = max, S = (max - min) / max
 *         (0 for black), H from the sector of the largest component; greys have H = 0.
 */
#ifndef LUX_COLOR_H
#define LUX_COLOR_H

#include <stddef.h>
#include <stdint.h>

#include "lux/lux.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The notes' three material types. 0 is no preset (an error), as lux's enums reserve 0. */
typedef enum lux_preset {
    LUX_PRESET_MATTE = 1,   /* diffuse = ambient = base, specular 0.05 grey, shininess 8 */
    LUX_PRESET_PLASTIC,     /* diffuse = ambient = base, white specular 0.8, shininess 32 */
    LUX_PRESET_METAL        /* ambient 0.25 base, diffuse 0.35 base, specular = base, shininess 64 */
} lux_preset;

/* Colour vision deficiencies (dichromacies) simulated by lux_color_cvd_rgba8. */
typedef enum lux_cvd {
    LUX_CVD_PROTANOPIA = 1, /* no long-wavelength (red) cones */
    LUX_CVD_DEUTERANOPIA,   /* no medium-wavelength (green) cones: the notes' example */
    LUX_CVD_TRITANOPIA      /* no short-wavelength (blue) cones */
} lux_cvd;

/* A material: the four colours of glMaterial (RGBA, alpha 1) and the shininess (0..128), ready for
 * lux_materialfv / lux_materialxv (or lux_color_apply_preset*). */
typedef struct lux_material_presetx {
    lux_fixed ambient[4], diffuse[4], specular[4], emission[4];
    lux_fixed shininess;
} lux_material_presetx;

/* ---------------------------------------------------------------------------------------------
 * Fixed point (S15.16)
 * ------------------------------------------------------------------------------------------- */
void lux_color_rgb_to_cmyx(const lux_fixed rgb[3], lux_fixed cmy[3]);
void lux_color_cmy_to_rgbx(const lux_fixed cmy[3], lux_fixed rgb[3]);
void lux_color_rgb_to_cmykx(const lux_fixed rgb[3], lux_fixed cmyk[4]);
void lux_color_cmyk_to_rgbx(const lux_fixed cmyk[4], lux_fixed rgb[3]);
void lux_color_rgb_to_hsvx(const lux_fixed rgb[3], lux_fixed hsv[3]);   /* hsv[0] in degrees */
void lux_color_hsv_to_rgbx(const lux_fixed hsv[3], lux_fixed rgb[3]);
/* The HSV ramp: value in [lo, hi] (clamped; lo == hi gives hue_lo) to the fully saturated, full
 * value colour whose hue runs linearly from hue_lo to hue_hi: (240, 0) is the classic blue, cyan,
 * green, yellow, red ramp. lo > hi runs the ramp backwards. */
void lux_color_hsv_rampx(lux_fixed value, lux_fixed lo, lux_fixed hi, lux_fixed hue_lo,
                         lux_fixed hue_hi, lux_fixed rgb[3]);
/* Light through a filter (coloured glass) or off a surface (paper): out = light * transmission,
 * component by component. transmission is clamped to 0..1, light is not (lights may be brighter
 * than 1 or negative, as lux's lights may). White through red glass = red; red through green
 * glass = black. */
void lux_color_filterx(const lux_fixed light[3], const lux_fixed transmission[3], lux_fixed out[3]);
/* Additive mixing of lights: min(a + b, 1) per component (red + green = yellow). */
void lux_color_add_lightx(const lux_fixed a[3], const lux_fixed b[3], lux_fixed out[3]);
/* Subtractive mixing of inks given by their RGB colours: their CMY amounts add (to at most 1), so
 * yellow + magenta = red and cyan + magenta + yellow = black. */
void lux_color_mix_inksx(const lux_fixed a[3], const lux_fixed b[3], lux_fixed out[3]);
/* A material of the given kind from a base colour. Returns 0, or -1 (out untouched) for an unknown
 * kind or NULL pointers. */
int lux_color_presetx(lux_preset kind, const lux_fixed base[3], lux_material_presetx *out);
/* Set all five material parameters of `face` on a context (in lux_color_lux.c: needs liblux). */
void lux_color_apply_presetx(lux_context *ctx, lux_enum face, const lux_material_presetx *m);

/* ---------------------------------------------------------------------------------------------
 * Float
 * ------------------------------------------------------------------------------------------- */
#ifndef LUX_NO_FLOAT
typedef struct lux_material_presetf {
    float ambient[4], diffuse[4], specular[4], emission[4];
    float shininess;
} lux_material_presetf;

void lux_color_rgb_to_cmyf(const float rgb[3], float cmy[3]);
void lux_color_cmy_to_rgbf(const float cmy[3], float rgb[3]);
void lux_color_rgb_to_cmykf(const float rgb[3], float cmyk[4]);
void lux_color_cmyk_to_rgbf(const float cmyk[4], float rgb[3]);
void lux_color_rgb_to_hsvf(const float rgb[3], float hsv[3]);
void lux_color_hsv_to_rgbf(const float hsv[3], float rgb[3]);
void lux_color_hsv_rampf(float value, float lo, float hi, float hue_lo, float hue_hi, float rgb[3]);
void lux_color_filterf(const float light[3], const float transmission[3], float out[3]);
void lux_color_add_lightf(const float a[3], const float b[3], float out[3]);
void lux_color_mix_inksf(const float a[3], const float b[3], float out[3]);
int lux_color_presetf(lux_preset kind, const float base[3], lux_material_presetf *out);
void lux_color_apply_presetf(lux_context *ctx, lux_enum face, const lux_material_presetf *m);

/* ---------------------------------------------------------------------------------------------
 * Colour vision deficiency simulation
 *
 * G. M. Machado, M. M. Oliveira, L. A. F. Fernandes, "A Physiologically-based Model for Simulation
 * of Color Vision Deficiency", IEEE TVCG 15(6), 2009, table of simulation matrices: each pixel is
 * decoded from sRGB to linear light (IEC 61966-2-1), multiplied by the 3x3 matrix of the deficiency
 * and re-encoded. The severity 1.0 (dichromacy) matrices are the paper's; a severity s in 0..1 uses
 * (1 - s) I + s M, a linear stand-in for the paper's anomalous trichromacy steps. Each matrix row
 * sums to 1, so greys stay grey. Alpha is copied.
 * ------------------------------------------------------------------------------------------- */
/* The row-major matrix in linear RGB for a deficiency and severity. Returns 0, or -1 for an
 * unknown type or a severity outside 0..1 (or NaN). */
int lux_color_cvd_matrixf(lux_cvd type, float severity, float m[9]);
/* Simulate on `width` x `height` RGBA8 pixels, top row first; strides in bytes, 0 = width * 4.
 * src and dst may be the same buffer (with the same stride). Returns 0, or -1 (dst untouched) for
 * NULL buffers, sizes < 1, strides shorter than a row, or the errors of lux_color_cvd_matrixf. */
int lux_color_cvd_rgba8(lux_cvd type, float severity, const uint8_t *src, int src_stride,
                        uint8_t *dst, int dst_stride, int width, int height);
/* sRGB transfer functions on 0..1 (IEC 61966-2-1), as used above. */
float lux_color_srgb_to_linearf(float c);
float lux_color_linear_to_srgbf(float c);
#endif

#ifdef __cplusplus
}
#endif
#endif /* LUX_COLOR_H */
