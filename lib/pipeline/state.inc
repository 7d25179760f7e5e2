/* Template: the API state of one pipeline: matrices, lights, light model, materials, current values.
 * Inputs (defined by the includer, see lib/math/scalar_*.h): SCALAR, TAG, S_* operations.
 * Every setter checks all its arguments before it changes anything (GL: a failing call changes no
 * state), and records GL's error on the context. */

#define ST(ctx) (&(ctx)->s.TAG(sel))
/* the state member of the union for this pipeline: s.f or s.x */
#define sel_f f
#define sel_x x

static MATRIX *TAG(current_matrix)(lux_context *ctx)
{
    return ctx->matrix_mode == LUX_PROJECTION ? &ST(ctx)->projection[ctx->proj_top]
                                              : &ST(ctx)->modelview[ctx->mv_top];
}

static void TAG(matrix_changed)(lux_context *ctx)
{
    if (ctx->matrix_mode == LUX_MODELVIEW) ctx->dirty |= LUX__DIRTY_NORMAL_MATRIX;
}

/* a builder's matrix starts as the identity, in construction values */
static void TAG(set_identity_m)(MAT_SCALAR m[16])
{
    for (int i = 0; i < 16; i++) m[i] = (i % 5 == 0) ? M_ONE : M_ZERO;
}

static void TAG(set_identity)(MATRIX *m)
{
    MAT_SCALAR id[16];
    TAG(set_identity_m)(id);
    MAT_FROM_M(m, id);
}

static int TAG(all_finite)(const SCALAR *v, int n)
{
    for (int i = 0; i < n; i++)
        if (!S_FINITE(v[i])) return 0;
    return 1;
}

/* current = current * m, m in construction values */
static void TAG(post_multiply)(lux_context *ctx, const MAT_SCALAR m[16])
{
    MATRIX *cur = TAG(current_matrix)(ctx);
    MATRIX b, tmp;
    MAT_FROM_M(&b, m);
    MAT_MUL(&tmp, cur, &b);
    *cur = tmp;
    TAG(matrix_changed)(ctx);
}

void TAG(lux__load_identity)(lux_context *ctx)
{
    LUX__OUTSIDE_BEGIN(ctx);
    TAG(set_identity)(TAG(current_matrix)(ctx));
    TAG(matrix_changed)(ctx);
}

void TAG(lux__push_matrix)(lux_context *ctx)
{
    LUX__OUTSIDE_BEGIN(ctx);
    if (ctx->matrix_mode == LUX_PROJECTION) {
        if (ctx->proj_top + 1 >= LUX_MAX_PROJECTION_STACK_DEPTH) { lux__error(ctx, LUX_STACK_OVERFLOW); return; }
        ST(ctx)->projection[ctx->proj_top + 1] = ST(ctx)->projection[ctx->proj_top];
        ctx->proj_top++;
    } else {
        if (ctx->mv_top + 1 >= LUX_MAX_MODELVIEW_STACK_DEPTH) { lux__error(ctx, LUX_STACK_OVERFLOW); return; }
        ST(ctx)->modelview[ctx->mv_top + 1] = ST(ctx)->modelview[ctx->mv_top];
        ctx->mv_top++;
    }
}

void TAG(lux__pop_matrix)(lux_context *ctx)
{
    LUX__OUTSIDE_BEGIN(ctx);
    int *top = ctx->matrix_mode == LUX_PROJECTION ? &ctx->proj_top : &ctx->mv_top;
    if (*top == 0) { lux__error(ctx, LUX_STACK_UNDERFLOW); return; }
    (*top)--;
    TAG(matrix_changed)(ctx);
}

/* m in construction values: a fixed context's entry points widen S15.16 (exactly) or float (to 30
 * fraction bits) on entry */
void TAG(lux__load_matrix)(lux_context *ctx, const MAT_SCALAR m[16])
{
    LUX__OUTSIDE_BEGIN(ctx);
    if (!m || !M_ALL_FINITE(m, 16)) { lux__error(ctx, LUX_INVALID_VALUE); return; }
    MAT_FROM_M(TAG(current_matrix)(ctx), m);
    TAG(matrix_changed)(ctx);
}

void TAG(lux__mult_matrix)(lux_context *ctx, const MAT_SCALAR m[16])
{
    LUX__OUTSIDE_BEGIN(ctx);
    if (!m || !M_ALL_FINITE(m, 16)) { lux__error(ctx, LUX_INVALID_VALUE); return; }
    TAG(post_multiply)(ctx, m);
}

/* The builders take the values that become matrix entries as construction values, like
 * load_matrix (a float argument on a fixed context keeps its 24 bits); angles are SCALAR. */
void TAG(lux__translate)(lux_context *ctx, MAT_SCALAR x, MAT_SCALAR y, MAT_SCALAR z)
{
    LUX__OUTSIDE_BEGIN(ctx);
    MAT_SCALAR v[3] = {x, y, z};
    if (!M_ALL_FINITE(v, 3)) { lux__error(ctx, LUX_INVALID_VALUE); return; }
    MAT_SCALAR m[16];
    TAG(set_identity_m)(m);
    m[12] = x; m[13] = y; m[14] = z;
    TAG(post_multiply)(ctx, m);
}

void TAG(lux__scale)(lux_context *ctx, MAT_SCALAR x, MAT_SCALAR y, MAT_SCALAR z)
{
    LUX__OUTSIDE_BEGIN(ctx);
    MAT_SCALAR v[3] = {x, y, z};
    if (!M_ALL_FINITE(v, 3)) { lux__error(ctx, LUX_INVALID_VALUE); return; }
    MAT_SCALAR m[16];
    TAG(set_identity_m)(m);
    m[0] = x; m[5] = y; m[10] = z;
    TAG(post_multiply)(ctx, m);
}

/* glRotate: the matrix of the OpenGL 1.5 specification, section 2.11.2 */
void TAG(lux__rotate)(lux_context *ctx, SCALAR degrees, MAT_SCALAR x, MAT_SCALAR y, MAT_SCALAR z)
{
    LUX__OUTSIDE_BEGIN(ctx);
    MAT_SCALAR u[3] = {x, y, z};
    if (!TAG(all_finite)(&degrees, 1) || !M_ALL_FINITE(u, 3)) { lux__error(ctx, LUX_INVALID_VALUE); return; }
    if (!M_NORMALIZE3(u)) return; /* a zero axis rotates nothing */
    MAT_SCALAR s, c;
    M_SINCOS_DEG(degrees, &s, &c);
    MAT_SCALAR omc = M_ONE - c;
    MAT_SCALAR m[16];
    TAG(set_identity_m)(m);
    /* entry (r, k) is u_r u_k (1 - c), plus c on the diagonal, plus or minus u_j s off it (j the
     * third axis: plus below the diagonal's cyclic order, as (x y (1 - c) + z s) at row y) */
    for (int k = 0; k < 3; k++)
        for (int r = 0; r < 3; r++) {
            MAT_SCALAR t = M_MUL(M_MUL(u[r], u[k]), omc);
            if (r == k) m[4 * k + r] = t + c;
            else if ((r + 3 - k) % 3 == 1) m[4 * k + r] = t + M_MUL(u[3 - r - k], s);
            else m[4 * k + r] = t - M_MUL(u[3 - r - k], s);
        }
    TAG(post_multiply)(ctx, m);
}

/* glFrustum (perspective != 0) and glOrtho, p = left, right, bottom, top, near, far: one body, as
 * the two matrices share their quotients (x, y, z below) and differ in where they go */
static void TAG(frustum_or_ortho)(lux_context *ctx, const MAT_SCALAR p[6], int perspective)
{
    LUX__OUTSIDE_BEGIN(ctx);
    if (!M_ALL_FINITE(p, 6) || (perspective && (!(p[4] > M_ZERO) || !(p[5] > M_ZERO))) || p[0] == p[1] ||
        p[2] == p[3] || p[4] == p[5]) {
        lux__error(ctx, LUX_INVALID_VALUE);
        return;
    }
    MAT_SCALAR l = p[0], r = p[1], b = p[2], t = p[3], n = p[4], f = p[5];
    MAT_SCALAR k = perspective ? M_ADD(n, n) : M_INT(2), rl = M_SUB(r, l), tb = M_SUB(t, b), nf = M_SUB(n, f),
               fn = M_SUB(f, n);
    /* the quotients 2n / (r - l), 2n / (t - b) (2 for ortho), and x, y, z */
    const MAT_SCALAR num[5] = {k, k, M_ADD(r, l), M_ADD(t, b), M_ADD(f, n)};
    const MAT_SCALAR den[5] = {rl, tb, rl, tb, perspective ? nf : fn};
    MAT_SCALAR q[5];
    for (int i = 0; i < 5; i++) q[i] = M_DIV(num[i], den[i]);
    MAT_SCALAR m[16];
    TAG(set_identity_m)(m);
    m[0] = q[0];
    m[5] = q[1];
    if (perspective) {
        m[8] = q[2]; m[9] = q[3]; m[10] = q[4];
        m[11] = -M_ONE;
        m[14] = M_MULDIV(k, f, nf);
        m[15] = M_ZERO;
    } else {
        m[10] = M_DIV(-k, fn);
        m[12] = -q[2]; m[13] = -q[3]; m[14] = -q[4];
    }
    TAG(post_multiply)(ctx, m);
}

void TAG(lux__frustum)(lux_context *ctx, const MAT_SCALAR p[6]) { TAG(frustum_or_ortho)(ctx, p, 1); }
void TAG(lux__ortho)(lux_context *ctx, const MAT_SCALAR p[6]) { TAG(frustum_or_ortho)(ctx, p, 0); }

/* gluPerspective */
void TAG(lux__perspective)(lux_context *ctx, SCALAR fovy, MAT_SCALAR aspect, MAT_SCALAR zn, MAT_SCALAR zf)
{
    LUX__OUTSIDE_BEGIN(ctx);
    MAT_SCALAR a[3] = {aspect, zn, zf};
    if (!TAG(all_finite)(&fovy, 1) || !M_ALL_FINITE(a, 3) || !(fovy > S_ZERO) || !(fovy < S_INT(180)) ||
        aspect == M_ZERO || !(zn > M_ZERO) || !(zf > M_ZERO) || zn == zf) {
        lux__error(ctx, LUX_INVALID_VALUE);
        return;
    }
    MAT_SCALAR s, c, n = zn, f = zf;
    M_SINCOS_DEG(S_DIV(fovy, S_INT(2)), &s, &c);
    MAT_SCALAR cot = M_DIV(c, s);
    MAT_SCALAR m[16];
    for (int i = 0; i < 16; i++) m[i] = M_ZERO;
    m[0] = M_DIV(cot, aspect);
    m[5] = cot;
    m[10] = M_DIV(M_ADD(f, n), M_SUB(n, f));
    m[11] = -M_ONE;
    m[14] = M_MULDIV(M_ADD(f, f), n, M_SUB(n, f));
    TAG(post_multiply)(ctx, m);
}

static void TAG(cross3)(const MAT_SCALAR a[3], const MAT_SCALAR b[3], MAT_SCALAR out[3])
{
    out[0] = M_MUL(a[1], b[2]) - M_MUL(a[2], b[1]);
    out[1] = M_MUL(a[2], b[0]) - M_MUL(a[0], b[2]);
    out[2] = M_MUL(a[0], b[1]) - M_MUL(a[1], b[0]);
}

static MAT_SCALAR TAG(dot3_m)(const MAT_SCALAR a[3], const MAT_SCALAR b[3])
{
    return M_DOT3(a[0], b[0], a[1], b[1], a[2], b[2]);
}

/* gluLookAt: p = eye, centre, up */
void TAG(lux__look_at)(lux_context *ctx, const MAT_SCALAR w[9])
{
    LUX__OUTSIDE_BEGIN(ctx);
    if (!M_ALL_FINITE(w, 9)) { lux__error(ctx, LUX_INVALID_VALUE); return; }
    const MAT_SCALAR *e = w, *up_in = w + 6; /* eye, centre, up */
    MAT_SCALAR f[3], up[3], s[3], u[3];
    for (int i = 0; i < 3; i++) { f[i] = M_SUB(w[3 + i], e[i]); up[i] = up_in[i]; }
    if (!M_NORMALIZE3(f) || !M_NORMALIZE3(up)) { lux__error(ctx, LUX_INVALID_VALUE); return; }
    TAG(cross3)(f, up, s);
    if (!M_NORMALIZE3(s)) { lux__error(ctx, LUX_INVALID_VALUE); return; }
    TAG(cross3)(s, f, u);
    MAT_SCALAR m[16];
    TAG(set_identity_m)(m);
    m[0] = s[0]; m[4] = s[1]; m[8] = s[2];
    m[1] = u[0]; m[5] = u[1]; m[9] = u[2];
    m[2] = -f[0]; m[6] = -f[1]; m[10] = -f[2];
    m[12] = -TAG(dot3_m)(s, e);
    m[13] = -TAG(dot3_m)(u, e);
    m[14] = TAG(dot3_m)(f, e);
    TAG(post_multiply)(ctx, m);
}

void TAG(lux__get_matrix)(lux_context *ctx, lux_enum which, SCALAR m[16])
{
    LUX__CHECK(ctx);
    if (!m) { lux__error(ctx, LUX_INVALID_VALUE); return; }
    if (which == LUX_MODELVIEW_MATRIX) MAT_TO_S(&ST(ctx)->modelview[ctx->mv_top], m);
    else if (which == LUX_PROJECTION_MATRIX) MAT_TO_S(&ST(ctx)->projection[ctx->proj_top], m);
    else lux__error(ctx, LUX_INVALID_ENUM);
}

/* ---- lights ---- */

static void TAG(copy4)(SCALAR *dst, const SCALAR *src) { memcpy(dst, src, sizeof(SCALAR) * 4); }

void TAG(lux__light)(lux_context *ctx, lux_enum light, lux_enum pname, const SCALAR *p)
{
    LUX__OUTSIDE_BEGIN(ctx);
    if (light < LUX_LIGHT0 || light >= LUX_LIGHT0 + LUX_MAX_LIGHTS) { lux__error(ctx, LUX_INVALID_ENUM); return; }
    if (!p) { lux__error(ctx, LUX_INVALID_VALUE); return; }
    TAG(lux__light_params) *L = &ST(ctx)->light[light - LUX_LIGHT0];
    const MATRIX *mv = &ST(ctx)->modelview[ctx->mv_top];
    switch (pname) {
    case LUX_AMBIENT: case LUX_DIFFUSE: case LUX_SPECULAR: case LUX_POSITION:
        if (!TAG(all_finite)(p, 4)) { lux__error(ctx, LUX_INVALID_VALUE); return; }
        break;
    case LUX_SPOT_DIRECTION:
        if (!TAG(all_finite)(p, 3)) { lux__error(ctx, LUX_INVALID_VALUE); return; }
        break;
    case LUX_SPOT_EXPONENT:
        if (!(p[0] >= S_ZERO && p[0] <= S_INT(128))) { lux__error(ctx, LUX_INVALID_VALUE); return; }
        break;
    case LUX_SPOT_CUTOFF:
        if (!((p[0] >= S_ZERO && p[0] <= S_INT(90)) || p[0] == S_INT(180))) { lux__error(ctx, LUX_INVALID_VALUE); return; }
        break;
    case LUX_CONSTANT_ATTENUATION: case LUX_LINEAR_ATTENUATION: case LUX_QUADRATIC_ATTENUATION:
        if (!(p[0] >= S_ZERO) || !S_FINITE(p[0])) { lux__error(ctx, LUX_INVALID_VALUE); return; }
        break;
    default:
        lux__error(ctx, LUX_INVALID_ENUM);
        return;
    }
    switch (pname) {
    case LUX_AMBIENT: TAG(copy4)(L->ambient, p); break;
    case LUX_DIFFUSE: TAG(copy4)(L->diffuse, p); break;
    case LUX_SPECULAR: TAG(copy4)(L->specular, p); break;
    case LUX_POSITION: MAT_APPLY(mv, p, L->position); break;
    case LUX_SPOT_DIRECTION: MAT_APPLY3(mv, p, L->spot_direction); break;
    case LUX_SPOT_EXPONENT: L->spot_exponent = p[0]; break;
    case LUX_SPOT_CUTOFF: L->spot_cutoff = p[0]; break;
    case LUX_CONSTANT_ATTENUATION: L->attenuation[0] = p[0]; break;
    case LUX_LINEAR_ATTENUATION: L->attenuation[1] = p[0]; break;
    default: L->attenuation[2] = p[0]; break;
    }
    ctx->dirty |= LUX__DIRTY_LIGHTS;
}

void TAG(lux__get_light)(lux_context *ctx, lux_enum light, lux_enum pname, SCALAR *p)
{
    LUX__CHECK(ctx);
    if (light < LUX_LIGHT0 || light >= LUX_LIGHT0 + LUX_MAX_LIGHTS) { lux__error(ctx, LUX_INVALID_ENUM); return; }
    if (!p) { lux__error(ctx, LUX_INVALID_VALUE); return; }
    const TAG(lux__light_params) *L = &ST(ctx)->light[light - LUX_LIGHT0];
    switch (pname) {
    case LUX_AMBIENT: TAG(copy4)(p, L->ambient); break;
    case LUX_DIFFUSE: TAG(copy4)(p, L->diffuse); break;
    case LUX_SPECULAR: TAG(copy4)(p, L->specular); break;
    case LUX_POSITION: TAG(copy4)(p, L->position); break;
    case LUX_SPOT_DIRECTION: memcpy(p, L->spot_direction, sizeof(SCALAR) * 3); break;
    case LUX_SPOT_EXPONENT: p[0] = L->spot_exponent; break;
    case LUX_SPOT_CUTOFF: p[0] = L->spot_cutoff; break;
    case LUX_CONSTANT_ATTENUATION: p[0] = L->attenuation[0]; break;
    case LUX_LINEAR_ATTENUATION: p[0] = L->attenuation[1]; break;
    case LUX_QUADRATIC_ATTENUATION: p[0] = L->attenuation[2]; break;
    default: lux__error(ctx, LUX_INVALID_ENUM); break;
    }
}

void TAG(lux__light_model)(lux_context *ctx, lux_enum pname, const SCALAR *p)
{
    LUX__OUTSIDE_BEGIN(ctx);
    if (!p) { lux__error(ctx, LUX_INVALID_VALUE); return; }
    switch (pname) {
    case LUX_LIGHT_MODEL_AMBIENT:
        if (!TAG(all_finite)(p, 4)) { lux__error(ctx, LUX_INVALID_VALUE); return; }
        TAG(copy4)(ST(ctx)->model_ambient, p);
        ctx->dirty |= LUX__DIRTY_LIGHTS; /* the scene colour (emission + ambient x model ambient) */
        break;
    case LUX_LIGHT_MODEL_LOCAL_VIEWER: case LUX_LIGHT_MODEL_TWO_SIDE:
        if (!S_FINITE(p[0])) { lux__error(ctx, LUX_INVALID_VALUE); return; } /* NaN is no boolean */
        if (pname == LUX_LIGHT_MODEL_TWO_SIDE) { ctx->two_side = p[0] != S_ZERO; break; }
        ctx->local_viewer = p[0] != S_ZERO;
        ctx->dirty |= LUX__DIRTY_LIGHTS;
        break;
    default: lux__error(ctx, LUX_INVALID_ENUM); break;
    }
}

/* ---- materials ---- */

static int TAG(face_range)(lux_enum face, int *first, int *last)
{
    switch (face) {
    case LUX_FRONT: *first = 0; *last = 0; return 1;
    case LUX_BACK: *first = 1; *last = 1; return 1;
    case LUX_FRONT_AND_BACK: *first = 0; *last = 1; return 1;
    default: return 0;
    }
}

void TAG(lux__material)(lux_context *ctx, lux_enum face, lux_enum pname, const SCALAR *p)
{
    LUX__CHECK(ctx); /* allowed between begin and end, as GL */
    int first, last;
    if (!TAG(face_range)(face, &first, &last)) { lux__error(ctx, LUX_INVALID_ENUM); return; }
    if (!p) { lux__error(ctx, LUX_INVALID_VALUE); return; }
    switch (pname) {
    case LUX_AMBIENT: case LUX_DIFFUSE: case LUX_SPECULAR: case LUX_EMISSION: case LUX_AMBIENT_AND_DIFFUSE:
        if (!TAG(all_finite)(p, 4)) { lux__error(ctx, LUX_INVALID_VALUE); return; }
        break;
    case LUX_SHININESS:
        if (!(p[0] >= S_ZERO && p[0] <= S_INT(128))) { lux__error(ctx, LUX_INVALID_VALUE); return; }
        break;
    default: lux__error(ctx, LUX_INVALID_ENUM); return;
    }
    for (int i = first; i <= last; i++) {
        TAG(lux__material_params) *M = &ST(ctx)->material[i];
        switch (pname) {
        case LUX_AMBIENT: TAG(copy4)(M->ambient, p); break;
        case LUX_DIFFUSE: TAG(copy4)(M->diffuse, p); break;
        case LUX_SPECULAR: TAG(copy4)(M->specular, p); break;
        case LUX_EMISSION: TAG(copy4)(M->emission, p); break;
        case LUX_AMBIENT_AND_DIFFUSE: TAG(copy4)(M->ambient, p); TAG(copy4)(M->diffuse, p); break;
        default: M->shininess = p[0]; break;
        }
    }
    ctx->dirty |= LUX__DIRTY_LIGHTS; /* the material x light products */
}

void TAG(lux__get_material)(lux_context *ctx, lux_enum face, lux_enum pname, SCALAR *p)
{
    LUX__CHECK(ctx);
    if ((face != LUX_FRONT && face != LUX_BACK) || !p) { lux__error(ctx, face == LUX_FRONT || face == LUX_BACK ? LUX_INVALID_VALUE : LUX_INVALID_ENUM); return; }
    const TAG(lux__material_params) *M = &ST(ctx)->material[face == LUX_BACK];
    switch (pname) {
    case LUX_AMBIENT: TAG(copy4)(p, M->ambient); break;
    case LUX_DIFFUSE: TAG(copy4)(p, M->diffuse); break;
    case LUX_SPECULAR: TAG(copy4)(p, M->specular); break;
    case LUX_EMISSION: TAG(copy4)(p, M->emission); break;
    case LUX_SHININESS: p[0] = M->shininess; break;
    default: lux__error(ctx, LUX_INVALID_ENUM); break;
    }
}

/* GL: while COLOR_MATERIAL is enabled, the current colour updates the chosen material colours. */
void TAG(lux__track_color)(lux_context *ctx)
{
    if (!(ctx->enabled & LUX__EN_COLOR_MATERIAL)) return;
    int first, last;
    if (!TAG(face_range)(ctx->cm_face, &first, &last)) return;
    const SCALAR *c = ST(ctx)->current_color;
    for (int i = first; i <= last; i++) {
        TAG(lux__material_params) *M = &ST(ctx)->material[i];
        switch (ctx->cm_mode) {
        case LUX_AMBIENT: TAG(copy4)(M->ambient, c); break;
        case LUX_DIFFUSE: TAG(copy4)(M->diffuse, c); break;
        case LUX_SPECULAR: TAG(copy4)(M->specular, c); break;
        case LUX_EMISSION: TAG(copy4)(M->emission, c); break;
        default: TAG(copy4)(M->ambient, c); TAG(copy4)(M->diffuse, c); break;
        }
    }
    /* no dirty bit: with colour material on, lighting multiplies the colours itself; turning it
     * off marks the products stale (api/context.c) */
}

/* ---- clear values and current vertex attributes ---- */

static SCALAR TAG(clamp01)(SCALAR v)
{
    return v > S_ONE ? S_ONE : (v > S_ZERO ? v : S_ZERO); /* NaN becomes 0 */
}

void TAG(lux__clear_color)(lux_context *ctx, const SCALAR c[4])
{
    LUX__OUTSIDE_BEGIN(ctx);
    for (int i = 0; i < 4; i++) ctx->clear_color[i] = (uint8_t)S_TO_UNIT_INT(TAG(clamp01)(c[i]), 255);
}

void TAG(lux__clear_depth)(lux_context *ctx, SCALAR d)
{
    LUX__OUTSIDE_BEGIN(ctx);
    ctx->clear_depth = (uint32_t)S_TO_UNIT_INT(TAG(clamp01)(d), LUX__Z_ONE);
}

void TAG(lux__normal)(lux_context *ctx, const SCALAR n[3])
{
    LUX__CHECK(ctx);
    memcpy(ST(ctx)->current_normal, n, sizeof(SCALAR) * 3);
}

void TAG(lux__color)(lux_context *ctx, const SCALAR c[4])
{
    LUX__CHECK(ctx);
    TAG(copy4)(ST(ctx)->current_color, c);
    TAG(lux__track_color)(ctx);
}

/* GL 1.5 defaults (section 6.2, state tables) */
void TAG(lux__reset)(lux_context *ctx)
{
    TAG(lux__state) *st = ST(ctx);
    memset(st, 0, sizeof *st);
    for (int i = 0; i < LUX_MAX_MODELVIEW_STACK_DEPTH; i++) TAG(set_identity)(&st->modelview[i]);
    for (int i = 0; i < LUX_MAX_PROJECTION_STACK_DEPTH; i++) TAG(set_identity)(&st->projection[i]);
    for (int i = 0; i < LUX_MAX_LIGHTS; i++) {
        TAG(lux__light_params) *L = &st->light[i];
        L->ambient[3] = S_ONE;
        if (i == 0) {
            for (int k = 0; k < 4; k++) L->diffuse[k] = L->specular[k] = S_ONE;
        } else {
            L->diffuse[3] = L->specular[3] = S_ONE;
        }
        L->position[2] = S_ONE;
        L->spot_direction[2] = -S_ONE;
        L->spot_cutoff = S_INT(180);
        L->attenuation[0] = S_ONE;
    }
    for (int f = 0; f < 2; f++) {
        TAG(lux__material_params) *M = &st->material[f];
        for (int k = 0; k < 3; k++) { M->ambient[k] = S_C(0.2); M->diffuse[k] = S_C(0.8); }
        M->ambient[3] = M->diffuse[3] = M->specular[3] = M->emission[3] = S_ONE;
    }
    for (int k = 0; k < 3; k++) st->model_ambient[k] = S_C(0.2);
    st->model_ambient[3] = S_ONE;
    for (int k = 0; k < 4; k++) st->current_color[k] = S_ONE;
    st->current_normal[2] = S_ONE;
    for (int i = 0; i < LUX__VCACHE_SIZE; i++) st->cache_tag[i] = -1;
    ctx->dirty = LUX__DIRTY_NORMAL_MATRIX | LUX__DIRTY_LIGHTS;
}
