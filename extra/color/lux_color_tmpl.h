/* lux_color_tmpl.h: the colour models written once, instantiated for float and for S15.16 fixed
 * point by lux_color.c (Mesa's template technique). No include guard: included once per type.
 *
 * Inputs, defined by the includer and #undef'd at the end of this file:
 *   CT             the scalar type (float or lux_fixed)
 *   CMTL           the material preset struct of that type
 *   PUB(name)      public name: lux_color_##name##f or ...x
 *   TAG(name)      private name of this instantiation
 *   CK(x)          a constant from a decimal literal
 *   CMUL(a, b)     a * b
 *   CDIV(a, b)     a / b, b != 0
 *   CMULI(a, i)    a * int i;  CDIVI(a, i): a / int i, i > 0
 *   CFLOORI(x)     floor(x) as an int, for x in 0..6
 *   CFROMI(i)      int i as CT
 *   CCLAMP01(x)    x clamped to [0, 1] (NaN -> 0)
 *   CWRAP360(h)    h modulo 360 in [0, 360) (NaN -> 0)
 *   CRAMP_T(v, lo, hi)          (v - lo) / (hi - lo) clamped to [0, 1], 0 when lo == hi
 *   CLERP_HUE(t, a, b)          a + t (b - a), modulo 360, without overflow
 */

static CT TAG(max3)(CT a, CT b, CT c)
{
    CT m = a > b ? a : b;
    return m > c ? m : c;
}

static CT TAG(min3)(CT a, CT b, CT c)
{
    CT m = a < b ? a : b;
    return m < c ? m : c;
}

void PUB(rgb_to_cmy)(const CT rgb[3], CT cmy[3])
{
    int i;
    for (i = 0; i < 3; i++)
        cmy[i] = CK(1.0) - CCLAMP01(rgb[i]);
}

void PUB(cmy_to_rgb)(const CT cmy[3], CT rgb[3])
{
    int i;
    for (i = 0; i < 3; i++)
        rgb[i] = CK(1.0) - CCLAMP01(cmy[i]);
}

void PUB(rgb_to_cmyk)(const CT rgb[3], CT cmyk[4])
{
    CT c[3], k, d;
    int i;
    for (i = 0; i < 3; i++)
        c[i] = CCLAMP01(rgb[i]);
    k = CK(1.0) - TAG(max3)(c[0], c[1], c[2]);
    d = CK(1.0) - k;
    for (i = 0; i < 3; i++) /* (1 - R - K) / (1 - K), 0 for black (d == 0) */
        c[i] = d > CK(0.0) ? CCLAMP01(CDIV(CK(1.0) - c[i] - k, d)) : CK(0.0);
    cmyk[0] = c[0];
    cmyk[1] = c[1];
    cmyk[2] = c[2];
    cmyk[3] = k;
}

void PUB(cmyk_to_rgb)(const CT cmyk[4], CT rgb[3])
{
    CT w = CK(1.0) - CCLAMP01(cmyk[3]), c[3];
    int i;
    for (i = 0; i < 3; i++)
        c[i] = CMUL(CK(1.0) - CCLAMP01(cmyk[i]), w);
    for (i = 0; i < 3; i++)
        rgb[i] = c[i];
}

void PUB(rgb_to_hsv)(const CT rgb[3], CT hsv[3])
{
    CT r = CCLAMP01(rgb[0]), g = CCLAMP01(rgb[1]), b = CCLAMP01(rgb[2]);
    CT mx = TAG(max3)(r, g, b), mn = TAG(min3)(r, g, b), c = mx - mn, h;
    if (c <= CK(0.0))
        h = CK(0.0);                              /* grey: no hue */
    else if (mx == r) {
        h = CMULI(CDIV(g - b, c), 60);            /* -60..60 */
        if (h < CK(0.0))
            h += CK(360.0);
    } else if (mx == g)
        h = CMULI(CDIV(b - r, c), 60) + CK(120.0);
    else
        h = CMULI(CDIV(r - g, c), 60) + CK(240.0);
    hsv[0] = h >= CK(360.0) ? h - CK(360.0) : h;
    hsv[1] = mx > CK(0.0) ? CDIV(c, mx) : CK(0.0);
    hsv[2] = mx;
}

void PUB(hsv_to_rgb)(const CT hsv[3], CT rgb[3])
{
    CT h = CWRAP360(hsv[0]), s = CCLAMP01(hsv[1]), v = CCLAMP01(hsv[2]);
    CT hp = CDIVI(h, 60), f, p, q, t;
    int sector = CFLOORI(hp);
    if (sector > 5)
        sector = 5;
    if (sector < 0)
        sector = 0;
    f = CCLAMP01(hp - CFROMI(sector));
    p = CMUL(v, CK(1.0) - s);
    q = CMUL(v, CK(1.0) - CMUL(s, f));
    t = CMUL(v, CK(1.0) - CMUL(s, CK(1.0) - f));
    switch (sector) {
    case 0: rgb[0] = v; rgb[1] = t; rgb[2] = p; break;
    case 1: rgb[0] = q; rgb[1] = v; rgb[2] = p; break;
    case 2: rgb[0] = p; rgb[1] = v; rgb[2] = t; break;
    case 3: rgb[0] = p; rgb[1] = q; rgb[2] = v; break;
    case 4: rgb[0] = t; rgb[1] = p; rgb[2] = v; break;
    default: rgb[0] = v; rgb[1] = p; rgb[2] = q; break;
    }
}

void PUB(hsv_ramp)(CT value, CT lo, CT hi, CT hue_lo, CT hue_hi, CT rgb[3])
{
    CT hsv[3];
    hsv[0] = CLERP_HUE(CRAMP_T(value, lo, hi), hue_lo, hue_hi);
    hsv[1] = CK(1.0);
    hsv[2] = CK(1.0);
    PUB(hsv_to_rgb)(hsv, rgb);
}

void PUB(filter)(const CT light[3], const CT transmission[3], CT out[3])
{
    int i;
    for (i = 0; i < 3; i++)
        out[i] = CMUL(light[i], CCLAMP01(transmission[i]));
}

void PUB(add_light)(const CT a[3], const CT b[3], CT out[3])
{
    int i;
    for (i = 0; i < 3; i++) {
        CT s = CCLAMP01(a[i]) + CCLAMP01(b[i]);
        out[i] = s > CK(1.0) ? CK(1.0) : s;
    }
}

void PUB(mix_inks)(const CT a[3], const CT b[3], CT out[3])
{
    int i;
    for (i = 0; i < 3; i++) {
        CT ink = (CK(1.0) - CCLAMP01(a[i])) + (CK(1.0) - CCLAMP01(b[i])); /* CMY amounts add */
        out[i] = ink >= CK(1.0) ? CK(0.0) : CK(1.0) - ink;
    }
}

static void TAG(set4)(CT dst[4], const CT base[3], CT scale)
{
    int i;
    for (i = 0; i < 3; i++)
        dst[i] = CMUL(CCLAMP01(base[i]), scale);
    dst[3] = CK(1.0);
}

static void TAG(grey4)(CT dst[4], CT level)
{
    dst[0] = dst[1] = dst[2] = level;
    dst[3] = CK(1.0);
}

int PUB(preset)(lux_preset kind, const CT base[3], CMTL *out)
{
    CMTL m;
    if (!base || !out)
        return -1;
    TAG(grey4)(m.emission, CK(0.0));
    switch (kind) {
    case LUX_PRESET_MATTE:    /* high diffuse colour, low specular */
        TAG(set4)(m.ambient, base, CK(1.0));
        TAG(set4)(m.diffuse, base, CK(1.0));
        TAG(grey4)(m.specular, CK(0.05));
        m.shininess = CK(8.0);
        break;
    case LUX_PRESET_PLASTIC:  /* diffuse colour, white specular */
        TAG(set4)(m.ambient, base, CK(1.0));
        TAG(set4)(m.diffuse, base, CK(1.0));
        TAG(grey4)(m.specular, CK(0.8));
        m.shininess = CK(32.0);
        break;
    case LUX_PRESET_METAL:    /* low diffuse, high specular of the metal's colour */
        TAG(set4)(m.ambient, base, CK(0.25));
        TAG(set4)(m.diffuse, base, CK(0.35));
        TAG(set4)(m.specular, base, CK(1.0));
        m.shininess = CK(64.0);
        break;
    default:
        return -1;
    }
    *out = m;
    return 0;
}

#undef CT
#undef CMTL
#undef PUB
#undef TAG
#undef CK
#undef CMUL
#undef CDIV
#undef CMULI
#undef CDIVI
#undef CFLOORI
#undef CFROMI
#undef CCLAMP01
#undef CWRAP360
#undef CRAMP_T
#undef CLERP_HUE
