/* lux_shapes: glut's solids with analytic normals (see lux_shapes.h for the conventions).
 *
 * Every shape works out its points in double and sends floats. Angles are computed from the integer
 * step (i * 2 pi / n), never accumulated, and the last step of a closed loop reuses step 0 exactly,
 * so seams close bit for bit.
 */
#include "shapes/lux_shapes.h"

#include <math.h>

#define SHAPE_PI 3.14159265358979323846

static int sink_ok(const lux_shape_sink *s)
{
    return s && s->begin && s->normal && s->vertex && s->end;
}

static int size_ok(float x)
{
    return isfinite(x) && x > 0.0f;
}

static int count_ok(int n, int min)
{
    return n >= min && n <= LUX_SHAPE_MAX_DIVISIONS;
}

/* Normal then vertex, as glNormal3f + glVertex3f. */
static void emit(const lux_shape_sink *s, double nx, double ny, double nz, double x, double y,
                 double z)
{
    s->normal(s->user, (float)nx, (float)ny, (float)nz);
    s->vertex(s->user, (float)x, (float)y, (float)z);
}

/* cos and sin of step j of n around a full turn; step n is step 0, so loops close exactly. */
static void turn(int j, int n, double *c, double *s)
{
    double a;
    if (j >= n)
        j -= n;
    a = 2.0 * SHAPE_PI * (double)j / (double)n;
    *c = cos(a);
    *s = sin(a);
}

/* ---------------------------------------------------------------------------------------------- */

int lux_shape_sphere(const lux_shape_sink *s, float radius, int slices, int stacks)
{
    int i, j;
    double r = radius;
    if (!sink_ok(s) || !size_ok(radius) || !count_ok(slices, 3) || !count_ok(stacks, 2))
        return -1;
    /* Latitude i runs from the north pole (i = 0, z = +r) to the south pole (i = stacks). With u
     * going south and v east (counter-clockwise seen from +z), du x dv points out, so each strip
     * pair is (northern ring, southern ring) and each fan runs east around its pole as seen from
     * outside. */
    s->begin(s->user, LUX_TRIANGLE_FAN);
    emit(s, 0, 0, 1, 0, 0, r);
    {
        double p = SHAPE_PI / (double)stacks, sp = sin(p), cp = cos(p);
        for (j = 0; j <= slices; j++) {
            double c, sn;
            turn(j, slices, &c, &sn);
            emit(s, sp * c, sp * sn, cp, r * sp * c, r * sp * sn, r * cp);
        }
    }
    s->end(s->user);
    for (i = 1; i < stacks - 1; i++) {
        double p0 = SHAPE_PI * (double)i / (double)stacks;
        double p1 = SHAPE_PI * (double)(i + 1) / (double)stacks;
        double s0 = sin(p0), c0 = cos(p0), s1 = sin(p1), c1 = cos(p1);
        s->begin(s->user, LUX_QUAD_STRIP);
        for (j = 0; j <= slices; j++) {
            double c, sn;
            turn(j, slices, &c, &sn);
            emit(s, s0 * c, s0 * sn, c0, r * s0 * c, r * s0 * sn, r * c0);
            emit(s, s1 * c, s1 * sn, c1, r * s1 * c, r * s1 * sn, r * c1);
        }
        s->end(s->user);
    }
    s->begin(s->user, LUX_TRIANGLE_FAN);
    emit(s, 0, 0, -1, 0, 0, -r);
    {
        double p = SHAPE_PI * (double)(stacks - 1) / (double)stacks, sp = sin(p), cp = cos(p);
        for (j = slices; j >= 0; j--) {
            double c, sn;
            turn(j, slices, &c, &sn);
            emit(s, sp * c, sp * sn, cp, r * sp * c, r * sp * sn, r * cp);
        }
    }
    s->end(s->user);
    return 0;
}

/* ---------------------------------------------------------------------------------------------- */

int lux_shape_cube(const lux_shape_sink *s, float size)
{
    /* Each face: its normal n and two edge directions a, b with a x b = n, so the corners
     * n-a-b, n+a-b, n+a+b, n-a+b run counter-clockwise seen from outside. */
    static const signed char face[6][3][3] = {
        {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}},   {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
        {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}},   {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},   {{0, 0, -1}, {0, 1, 0}, {1, 0, 0}},
    };
    static const signed char corner[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    double h = 0.5 * (double)size;
    int f, k, c;
    if (!sink_ok(s) || !size_ok(size))
        return -1;
    s->begin(s->user, LUX_QUADS);
    for (f = 0; f < 6; f++) {
        for (k = 0; k < 4; k++) {
            double p[3];
            for (c = 0; c < 3; c++)
                p[c] = h * (face[f][0][c] + corner[k][0] * face[f][1][c] + corner[k][1] * face[f][2][c]);
            emit(s, face[f][0][0], face[f][0][1], face[f][0][2], p[0], p[1], p[2]);
        }
    }
    s->end(s->user);
    return 0;
}

/* ---------------------------------------------------------------------------------------------- */

/* A disc of radius r at height z facing +z (up = 1) or -z (up = 0): a fan running counter-clockwise
 * as seen from the side it faces. */
static void disc(const lux_shape_sink *s, double r, double z, int slices, int up)
{
    int k;
    s->begin(s->user, LUX_TRIANGLE_FAN);
    emit(s, 0, 0, up ? 1 : -1, 0, 0, z);
    for (k = 0; k <= slices; k++) {
        double c, sn;
        turn(up ? k : slices - k, slices, &c, &sn);
        emit(s, 0, 0, up ? 1 : -1, r * c, r * sn, z);
    }
    s->end(s->user);
}

int lux_shape_cone(const lux_shape_sink *s, float base, float height, int slices, int stacks)
{
    double r = base, h = height, len, nr, nz;
    int i, j;
    if (!sink_ok(s) || !size_ok(base) || !size_ok(height) || !count_ok(slices, 3) ||
        !count_ok(stacks, 1))
        return -1;
    /* The side's normal at angle a: (h cos a, h sin a, r) / |(h, r)|, perpendicular to the slant
     * (-r cos a, -r sin a, h), the same all the way up a line from the base to the apex. */
    len = sqrt(h * h + r * r);
    nr = h / len;
    nz = r / len;
    disc(s, r, 0.0, slices, 0);
    /* Bands from the base up; ring i at z = h i / stacks with radius r (1 - i / stacks). */
    for (i = 0; i + 1 < stacks; i++) {
        double z0 = h * (double)i / (double)stacks, z1 = h * (double)(i + 1) / (double)stacks;
        double r0 = r - r * (double)i / (double)stacks, r1 = r - r * (double)(i + 1) / (double)stacks;
        s->begin(s->user, LUX_QUAD_STRIP);
        for (j = 0; j <= slices; j++) {
            double c, sn;
            turn(j, slices, &c, &sn);
            emit(s, nr * c, nr * sn, nz, r1 * c, r1 * sn, z1);
            emit(s, nr * c, nr * sn, nz, r0 * c, r0 * sn, z0);
        }
        s->end(s->user);
    }
    /* The top band: one triangle per slice, its apex vertex carrying the normal of the slice's
     * middle (the apex has no normal of its own: the notes' singularity). */
    {
        double zt = h * (double)(stacks - 1) / (double)stacks, rt = r / (double)stacks;
        s->begin(s->user, LUX_TRIANGLES);
        for (j = 0; j < slices; j++) {
            double c0, s0, c1, s1, a = 2.0 * SHAPE_PI * ((double)j + 0.5) / (double)slices;
            turn(j, slices, &c0, &s0);
            turn(j + 1, slices, &c1, &s1);
            emit(s, nr * c0, nr * s0, nz, rt * c0, rt * s0, zt);
            emit(s, nr * c1, nr * s1, nz, rt * c1, rt * s1, zt);
            emit(s, nr * cos(a), nr * sin(a), nz, 0, 0, h);
        }
        s->end(s->user);
    }
    return 0;
}

int lux_shape_cylinder(const lux_shape_sink *s, float radius, float height, int slices, int stacks)
{
    double r = radius, h = height;
    int i, j;
    if (!sink_ok(s) || !size_ok(radius) || !size_ok(height) || !count_ok(slices, 3) ||
        !count_ok(stacks, 1))
        return -1;
    disc(s, r, 0.0, slices, 0);
    for (i = 0; i < stacks; i++) {
        double z0 = h * (double)i / (double)stacks, z1 = h * (double)(i + 1) / (double)stacks;
        s->begin(s->user, LUX_QUAD_STRIP);
        for (j = 0; j <= slices; j++) {
            double c, sn;
            turn(j, slices, &c, &sn);
            emit(s, c, sn, 0, r * c, r * sn, z1);
            emit(s, c, sn, 0, r * c, r * sn, z0);
        }
        s->end(s->user);
    }
    disc(s, r, h, slices, 1);
    return 0;
}

/* ---------------------------------------------------------------------------------------------- */

int lux_shape_torus(const lux_shape_sink *s, float inner, float outer, int sides, int rings)
{
    double r = inner, R = outer;
    int i, j;
    if (!sink_ok(s) || !size_ok(inner) || !size_ok(outer) || !count_ok(sides, 3) ||
        !count_ok(rings, 3))
        return -1;
    /* p(a, b) = ((R + r cos b) cos a, (R + r cos b) sin a, r sin b), n = (cos b cos a, cos b sin a,
     * sin b): a around the z axis, b around the tube. dp/da x dp/db points out, so each strip pair
     * is (ring a_i, ring a_i+1) at the same b. */
    for (i = 0; i < rings; i++) {
        double ca0, sa0, ca1, sa1;
        turn(i, rings, &ca0, &sa0);
        turn(i + 1, rings, &ca1, &sa1);
        s->begin(s->user, LUX_QUAD_STRIP);
        for (j = 0; j <= sides; j++) {
            double cb, sb, d;
            turn(j, sides, &cb, &sb);
            d = R + r * cb;
            emit(s, cb * ca0, cb * sa0, sb, d * ca0, d * sa0, r * sb);
            emit(s, cb * ca1, cb * sa1, sb, d * ca1, d * sa1, r * sb);
        }
        s->end(s->user);
    }
    return 0;
}

/* ---------------------------------------------------------------------------------------------- *
 * The Utah teapot
 *
 * Newell's 1975 data (32 bicubic Bezier patches over 306 control points; see F. Crow, "The Origins
 * of the Teapot", IEEE CG&A 7(1), 1987) is, written out, four surfaces of revolution and two
 * y-mirrored tubes. It is typed here in that form, which is both shorter and checkable:
 *
 *   - rim, body, lid and bottom: a cubic profile (r, z) turned through four quarter turns. Each
 *     quarter patch has the columns (r, 0), (r, k), (k, r), (0, r): Newell's quarter-circle
 *     approximation with k = 0.56 r (rounded to 3 decimals in the data, and 0.45 for the lid knob's
 *     0.8, both kept as published).
 *   - handle and spout: two cubic curves A and B in the xz plane and a half-width w per row; a half
 *     patch has the columns (A, 0), (A, -w), (B, -w), (B, 0), the other half is its mirror in y.
 *
 * Each patch is set up with rows i along the profile (u) and columns j (v) such that dP/du x dP/dv
 * points out of the teapot; the emitted strips then run counter-clockwise from outside.
 * ---------------------------------------------------------------------------------------------- */

typedef struct tea_ring { float r, z, k; } tea_ring;
typedef struct tea_path { float ax, az, bx, bz, w; } tea_path;

/* Profiles of the surfaces of revolution, each a cubic segment of 4 rings. Rim and body go from top
 * to bottom, the lid from its axis outwards, the bottom from its edge in to the axis (so that each
 * faces out). */
static const tea_ring tea_revolved[6][4] = {
    /* rim */
    {{1.4f, 2.4f, 0.784f}, {1.3375f, 2.53125f, 0.749f}, {1.4375f, 2.53125f, 0.805f}, {1.5f, 2.4f, 0.84f}},
    /* body, upper and lower */
    {{1.5f, 2.4f, 0.84f}, {1.75f, 1.875f, 0.98f}, {2.0f, 1.35f, 1.12f}, {2.0f, 0.9f, 1.12f}},
    {{2.0f, 0.9f, 1.12f}, {2.0f, 0.45f, 1.12f}, {1.5f, 0.225f, 0.84f}, {1.5f, 0.15f, 0.84f}},
    /* lid: knob, then the lid proper */
    {{0.0f, 3.15f, 0.0f}, {0.8f, 3.15f, 0.45f}, {0.0f, 2.85f, 0.0f}, {0.2f, 2.7f, 0.112f}},
    {{0.2f, 2.7f, 0.112f}, {0.4f, 2.55f, 0.224f}, {1.3f, 2.55f, 0.728f}, {1.3f, 2.4f, 0.728f}},
    /* bottom, from the body's foot to the centre */
    {{1.5f, 0.15f, 0.84f}, {1.5f, 0.075f, 0.84f}, {1.425f, 0.0f, 0.798f}, {0.0f, 0.0f, 0.0f}},
};

/* Handle (from the body out and down) and spout (from the body out to its tip): 7 rows each, two
 * cubic segments sharing row 3. Handle: A inner, B outer; spout: A upper, B lower. */
static const tea_path tea_handle[7] = {
    {-1.6f, 2.025f, -1.5f, 2.25f, 0.3f},    {-2.3f, 2.025f, -2.5f, 2.25f, 0.3f},
    {-2.7f, 2.025f, -3.0f, 2.25f, 0.3f},    {-2.7f, 1.8f, -3.0f, 1.8f, 0.3f},
    {-2.7f, 1.575f, -3.0f, 1.35f, 0.3f},    {-2.5f, 1.125f, -2.65f, 0.9375f, 0.3f},
    {-2.0f, 0.9f, -1.9f, 0.6f, 0.3f},
};
static const tea_path tea_spout[7] = {
    {1.7f, 1.425f, 1.7f, 0.6f, 0.66f},      {2.6f, 1.425f, 3.1f, 0.825f, 0.66f},
    {2.3f, 2.1f, 2.4f, 2.025f, 0.25f},      {2.7f, 2.4f, 3.3f, 2.4f, 0.25f},
    {2.8f, 2.475f, 3.525f, 2.49375f, 0.25f}, {2.9f, 2.475f, 3.45f, 2.5125f, 0.15f},
    {2.8f, 2.4f, 3.2f, 2.4f, 0.15f},
};

#define TEA_PATCHES 32

/* Control points of patch `index` (0..31), cp[i][j][xyz] in Newell's coordinates (z up). */
static void tea_patch(int index, double cp[4][4][3])
{
    int i, j;
    if (index < 24) {
        const tea_ring *ring = tea_revolved[index / 4];
        int q = index % 4;
        for (i = 0; i < 4; i++) {
            double r = ring[i].r, k = ring[i].k;
            double col[4][2];
            col[0][0] = r; col[0][1] = 0;
            col[1][0] = r; col[1][1] = k;
            col[2][0] = k; col[2][1] = r;
            col[3][0] = 0; col[3][1] = r;
            for (j = 0; j < 4; j++) {
                double x = col[j][0], y = col[j][1], t;
                int n;
                for (n = 0; n < q; n++) { /* a quarter turn counter-clockwise */
                    t = x;
                    x = -y;
                    y = t;
                }
                cp[i][j][0] = x;
                cp[i][j][1] = y;
                cp[i][j][2] = ring[i].z;
            }
        }
    } else {
        int t = index - 24;                              /* 0..7 */
        const tea_path *path = (t < 4 ? tea_handle : tea_spout) + 3 * (t % 2);
        int mirror = (t / 2) % 2;                        /* 0: the -y half, 1: the +y half */
        for (i = 0; i < 4; i++) {
            const tea_path *p = &path[i];
            /* -y half, outward order: (B,0) (B,-w) (A,-w) (A,0); the +y half mirrors y, which
             * flips orientation, so its columns also run the other way: (A,0) (A,w) (B,w) (B,0). */
            double col[4][3];
            col[0][0] = p->bx; col[0][1] = 0;     col[0][2] = p->bz;
            col[1][0] = p->bx; col[1][1] = -p->w; col[1][2] = p->bz;
            col[2][0] = p->ax; col[2][1] = -p->w; col[2][2] = p->az;
            col[3][0] = p->ax; col[3][1] = 0;     col[3][2] = p->az;
            for (j = 0; j < 4; j++) {
                int c = mirror ? 3 - j : j;
                cp[i][j][0] = col[c][0];
                cp[i][j][1] = mirror ? -col[c][1] : col[c][1];
                cp[i][j][2] = col[c][2];
            }
        }
    }
}

/* Cubic Bernstein polynomials and their derivatives at t. */
static void bernstein(double t, double b[4], double d[4])
{
    double s = 1.0 - t;
    b[0] = s * s * s;
    b[1] = 3.0 * t * s * s;
    b[2] = 3.0 * t * t * s;
    b[3] = t * t * t;
    d[0] = -3.0 * s * s;
    d[1] = 3.0 * s * s - 6.0 * t * s;
    d[2] = 6.0 * t * s - 3.0 * t * t;
    d[3] = 3.0 * t * t;
}

/* Below this squared length (Newell units, about 1 across) a tangent has vanished: only the poles,
 * where a whole row of control points coincides, come near it (exactly 0 there; elsewhere the
 * tangents are at least about 0.1 long). */
#define TEA_DEGENERATE 1e-12

static void cross(const double a[3], const double b[3], double out[3])
{
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

/* Point and unit outward normal of a patch at (u, v). */
static void tea_eval(double cp[4][4][3], double u, double v, double p[3], double n[3])
{
    double bu[4], du[4], bv[4], dv[4], pu[3] = {0, 0, 0}, pv[3] = {0, 0, 0}, puv[3] = {0, 0, 0};
    double len;
    int i, j, c;
    bernstein(u, bu, du);
    bernstein(v, bv, dv);
    p[0] = p[1] = p[2] = 0;
    for (i = 0; i < 4; i++)
        for (j = 0; j < 4; j++)
            for (c = 0; c < 3; c++) {
                p[c] += bu[i] * bv[j] * cp[i][j][c];
                pu[c] += du[i] * bv[j] * cp[i][j][c];
                pv[c] += bu[i] * dv[j] * cp[i][j][c];
                puv[c] += du[i] * dv[j] * cp[i][j][c];
            }
    if (pv[0] * pv[0] + pv[1] * pv[1] + pv[2] * pv[2] < TEA_DEGENERATE) {
        /* A pole: the row at u0 is one point, so dP/dv = (u - u0) d2P/dudv + O((u - u0)^2) and
         * the normal's limit is the direction of dP/du x d2P/dudv times the sign of (u - u0). */
        double sign = u < 0.5 ? 1.0 : -1.0;
        for (c = 0; c < 3; c++)
            pv[c] = sign * puv[c];
    }
    cross(pu, pv, n);
    len = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (len > 0)
        for (c = 0; c < 3; c++)
            n[c] /= len;
}

int lux_shape_teapot(const lux_shape_sink *s, float size, int grid)
{
    double scale = 0.5 * (double)size;
    int patch, a, b;
    if (!sink_ok(s) || !size_ok(size) || !count_ok(grid, 1))
        return -1;
    for (patch = 0; patch < TEA_PATCHES; patch++) {
        double cp[4][4][3];
        tea_patch(patch, cp);
        for (a = 0; a < grid; a++) {
            double u0 = (double)a / (double)grid, u1 = (double)(a + 1) / (double)grid;
            s->begin(s->user, LUX_QUAD_STRIP);
            for (b = 0; b <= grid; b++) {
                double v = (double)b / (double)grid, p[3], n[3];
                int k;
                for (k = 0; k < 2; k++) {
                    tea_eval(cp, k ? u1 : u0, v, p, n);
                    /* glutSolidTeapot: translate z by -1.5, scale by size / 2, rotate -90 degrees
                     * about x: (x, y, z) -> (x, z, -y). */
                    emit(s, n[0], n[2], -n[1], scale * p[0], scale * (p[2] - 1.5), -scale * p[1]);
                }
            }
            s->end(s->user);
        }
    }
    return 0;
}
