/* Template: the API state of one pipeline: matrices, lights, light model, materials, current values.
 * Inputs (defined by the includer, see lib/math/scalar_*.h): SCALAR, TAG, S_* operations.
 * Every setter checks all its arguments before it changes anything (GL: a failing call changes no
 * state), and records GL's error on the context. */

#define ST(ctx) (&(ctx)->s.TAG(sel))
/* the state member of the union for this pipeline: s.f or s.x */
#define sel_f f
#define sel_x x

static SCALAR *TAG(current_matrix)(lux_context *ctx)
{
    return ctx->matrix_mode == LUX_PROJECTION ? ST(ctx)->projection[ctx->proj_top]
                                              : ST(ctx)->modelview[ctx->mv_top];
}

static void TAG(matrix_changed)(lux_context *ctx)
{
    if (ctx->matrix_mode == LUX_MODELVIEW) ctx->dirty |= LUX__DIRTY_NORMAL_MATRIX;
}

static void TAG(set_identity)(SCALAR m[16])
{
    for (int i = 0; i < 16; i++) m[i] = (i % 5 == 0) ? S_ONE : S_ZERO;
}

/* out = m * v for a 4-vector */
static void TAG(mat_apply4)(const SCALAR m[16], const SCALAR v[4], SCALAR out[4])
{
    S_MAT4_APPLY(m, v, out);
}

/* out = a * b, column-major 4x4 (out may alias neither input): column c of out is a times
 * column c of b (S_MAT4_APPLY is S_DOT4 per row, so the bits of sixteen S_DOT4s, in less code) */
static void TAG(mat_mul)(SCALAR out[16], const SCALAR a[16], const SCALAR b[16])
{
    for (int c = 0; c < 4; c++) S_MAT4_APPLY(a, b + 4 * c, out + 4 * c);
}

static int TAG(all_finite)(const SCALAR *v, int n)
{
    for (int i = 0; i < n; i++)
        if (!S_FINITE(v[i])) return 0;
    return 1;
}

static void TAG(post_multiply)(lux_context *ctx, const SCALAR m[16])
{
    SCALAR *cur = TAG(current_matrix)(ctx);
    SCALAR tmp[16];
    TAG(mat_mul)(tmp, cur, m);
    memcpy(cur, tmp, sizeof tmp);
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
        memcpy(ST(ctx)->projection[ctx->proj_top + 1], ST(ctx)->projection[ctx->proj_top], sizeof(SCALAR) * 16);
        ctx->proj_top++;
    } else {
        if (ctx->mv_top + 1 >= LUX_MAX_MODELVIEW_STACK_DEPTH) { lux__error(ctx, LUX_STACK_OVERFLOW); return; }
        memcpy(ST(ctx)->modelview[ctx->mv_top + 1], ST(ctx)->modelview[ctx->mv_top], sizeof(SCALAR) * 16);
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

void TAG(lux__load_matrix)(lux_context *ctx, const SCALAR m[16])
{
    LUX__OUTSIDE_BEGIN(ctx);
    if (!m) { lux__error(ctx, LUX_INVALID_VALUE); return; }
    if (!TAG(all_finite)(m, 16)) { lux__error(ctx, LUX_INVALID_VALUE); return; }
    memcpy(TAG(current_matrix)(ctx), m, sizeof(SCALAR) * 16);
    TAG(matrix_changed)(ctx);
}

void TAG(lux__mult_matrix)(lux_context *ctx, const SCALAR m[16])
{
    LUX__OUTSIDE_BEGIN(ctx);
    if (!m || !TAG(all_finite)(m, 16)) { lux__error(ctx, LUX_INVALID_VALUE); return; }
    TAG(post_multiply)(ctx, m);
}

void TAG(lux__translate)(lux_context *ctx, SCALAR x, SCALAR y, SCALAR z)
{
    LUX__OUTSIDE_BEGIN(ctx);
    SCALAR v[3] = {x, y, z};
    if (!TAG(all_finite)(v, 3)) { lux__error(ctx, LUX_INVALID_VALUE); return; }
    SCALAR m[16];
    TAG(set_identity)(m);
    m[12] = x; m[13] = y; m[14] = z;
    TAG(post_multiply)(ctx, m);
}

void TAG(lux__scale)(lux_context *ctx, SCALAR x, SCALAR y, SCALAR z)
{
    LUX__OUTSIDE_BEGIN(ctx);
    SCALAR v[3] = {x, y, z};
    if (!TAG(all_finite)(v, 3)) { lux__error(ctx, LUX_INVALID_VALUE); return; }
    SCALAR m[16];
    TAG(set_identity)(m);
    m[0] = x; m[5] = y; m[10] = z;
    TAG(post_multiply)(ctx, m);
}

/* glRotate: the matrix of the OpenGL 1.5 specification, section 2.11.2 */
void TAG(lux__rotate)(lux_context *ctx, SCALAR degrees, SCALAR x, SCALAR y, SCALAR z)
{
    LUX__OUTSIDE_BEGIN(ctx);
    SCALAR a[4] = {degrees, x, y, z};
    if (!TAG(all_finite)(a, 4)) { lux__error(ctx, LUX_INVALID_VALUE); return; }
    SCALAR u[3] = {x, y, z};
    if (!TAG(lux__normalize3)(u)) return; /* a zero axis rotates nothing */
    SCALAR s, c;
    TAG(lux__sincos_deg)(degrees, &s, &c);
    SCALAR omc = S_ONE - c;
    SCALAR m[16];
    TAG(set_identity)(m);
    SCALAR xs = S_MUL(u[0], s), ys = S_MUL(u[1], s), zs = S_MUL(u[2], s);
    SCALAR xy = S_MUL(S_MUL(u[0], u[1]), omc), xz = S_MUL(S_MUL(u[0], u[2]), omc),
           yz = S_MUL(S_MUL(u[1], u[2]), omc);
    m[0] = S_MUL(S_MUL(u[0], u[0]), omc) + c; m[4] = xy - zs; m[8] = xz + ys;
    m[1] = xy + zs; m[5] = S_MUL(S_MUL(u[1], u[1]), omc) + c; m[9] = yz - xs;
    m[2] = xz - ys; m[6] = yz + xs; m[10] = S_MUL(S_MUL(u[2], u[2]), omc) + c;
    TAG(post_multiply)(ctx, m);
}

/* glFrustum (perspective != 0) and glOrtho, p = left, right, bottom, top, near, far: one body, as
 * the two matrices share their quotients (x, y, z below) and differ in where they go */
static void TAG(frustum_or_ortho)(lux_context *ctx, const SCALAR p[6], int perspective)
{
    LUX__OUTSIDE_BEGIN(ctx);
    SCALAR l = p[0], r = p[1], b = p[2], t = p[3], n = p[4], f = p[5];
    if (!TAG(all_finite)(p, 6) || (perspective && (!(n > S_ZERO) || !(f > S_ZERO))) || l == r || b == t || n == f) {
        lux__error(ctx, LUX_INVALID_VALUE);
        return;
    }
    SCALAR m[16];
    TAG(set_identity)(m);
    SCALAR k = perspective ? S_ADD(n, n) : S_INT(2), rl = S_SUB(r, l), tb = S_SUB(t, b), nf = S_SUB(n, f), fn = S_SUB(f, n);
    m[0] = S_DIV(k, rl);
    m[5] = S_DIV(k, tb);
    SCALAR x = S_DIV(S_ADD(r, l), rl), y = S_DIV(S_ADD(t, b), tb), z = S_DIV(S_ADD(f, n), perspective ? nf : fn);
    if (perspective) {
        m[8] = x; m[9] = y; m[10] = z;
        m[11] = -S_ONE;
        m[14] = S_MULDIV(k, f, nf);
        m[15] = S_ZERO;
    } else {
        m[10] = S_DIV(-k, fn);
        m[12] = -x; m[13] = -y; m[14] = -z;
    }
    TAG(post_multiply)(ctx, m);
}

void TAG(lux__frustum)(lux_context *ctx, const SCALAR p[6]) { TAG(frustum_or_ortho)(ctx, p, 1); }
void TAG(lux__ortho)(lux_context *ctx, const SCALAR p[6]) { TAG(frustum_or_ortho)(ctx, p, 0); }

/* gluPerspective */
void TAG(lux__perspective)(lux_context *ctx, SCALAR fovy, SCALAR aspect, SCALAR zn, SCALAR zf)
{
    LUX__OUTSIDE_BEGIN(ctx);
    SCALAR a[4] = {fovy, aspect, zn, zf};
    if (!TAG(all_finite)(a, 4) || !(fovy > S_ZERO) || !(fovy < S_INT(180)) || aspect == S_ZERO ||
        !(zn > S_ZERO) || !(zf > S_ZERO) || zn == zf) {
        lux__error(ctx, LUX_INVALID_VALUE);
        return;
    }
    SCALAR s, c;
    TAG(lux__sincos_deg)(S_DIV(fovy, S_INT(2)), &s, &c);
    SCALAR cot = S_DIV(c, s);
    SCALAR m[16] = {0};
    m[0] = S_DIV(cot, aspect);
    m[5] = cot;
    m[10] = S_DIV(S_ADD(zf, zn), S_SUB(zn, zf));
    m[11] = -S_ONE;
    m[14] = S_MULDIV(S_ADD(zf, zf), zn, S_SUB(zn, zf));
    TAG(post_multiply)(ctx, m);
}

static void TAG(cross3)(const SCALAR a[3], const SCALAR b[3], SCALAR out[3])
{
    out[0] = S_MUL(a[1], b[2]) - S_MUL(a[2], b[1]);
    out[1] = S_MUL(a[2], b[0]) - S_MUL(a[0], b[2]);
    out[2] = S_MUL(a[0], b[1]) - S_MUL(a[1], b[0]);
}

/* gluLookAt: p = eye, centre, up */
void TAG(lux__look_at)(lux_context *ctx, const SCALAR p[9])
{
    LUX__OUTSIDE_BEGIN(ctx);
    if (!TAG(all_finite)(p, 9)) { lux__error(ctx, LUX_INVALID_VALUE); return; }
    SCALAR f[3] = {S_SUB(p[3], p[0]), S_SUB(p[4], p[1]), S_SUB(p[5], p[2])};
    SCALAR up[3] = {p[6], p[7], p[8]};
    SCALAR s[3], u[3];
    if (!TAG(lux__normalize3)(f) || !TAG(lux__normalize3)(up)) { lux__error(ctx, LUX_INVALID_VALUE); return; }
    TAG(cross3)(f, up, s);
    if (!TAG(lux__normalize3)(s)) { lux__error(ctx, LUX_INVALID_VALUE); return; }
    TAG(cross3)(s, f, u);
    SCALAR m[16];
    TAG(set_identity)(m);
    m[0] = s[0]; m[4] = s[1]; m[8] = s[2];
    m[1] = u[0]; m[5] = u[1]; m[9] = u[2];
    m[2] = -f[0]; m[6] = -f[1]; m[10] = -f[2];
    m[12] = -S_DOT3(s[0], p[0], s[1], p[1], s[2], p[2]);
    m[13] = -S_DOT3(u[0], p[0], u[1], p[1], u[2], p[2]);
    m[14] = S_DOT3(f[0], p[0], f[1], p[1], f[2], p[2]);
    TAG(post_multiply)(ctx, m);
}

void TAG(lux__get_matrix)(lux_context *ctx, lux_enum which, SCALAR m[16])
{
    LUX__CHECK(ctx);
    if (!m) { lux__error(ctx, LUX_INVALID_VALUE); return; }
    if (which == LUX_MODELVIEW_MATRIX) memcpy(m, ST(ctx)->modelview[ctx->mv_top], sizeof(SCALAR) * 16);
    else if (which == LUX_PROJECTION_MATRIX) memcpy(m, ST(ctx)->projection[ctx->proj_top], sizeof(SCALAR) * 16);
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
    const SCALAR *mv = ST(ctx)->modelview[ctx->mv_top];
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
    case LUX_POSITION: TAG(mat_apply4)(mv, p, L->position); break;
    case LUX_SPOT_DIRECTION:
        for (int r = 0; r < 3; r++) L->spot_direction[r] = S_DOT3(mv[r], p[0], mv[4 + r], p[1], mv[8 + r], p[2]);
        break;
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
        break;
    case LUX_LIGHT_MODEL_LOCAL_VIEWER: ctx->local_viewer = p[0] != S_ZERO; ctx->dirty |= LUX__DIRTY_LIGHTS; break;
    case LUX_LIGHT_MODEL_TWO_SIDE: ctx->two_side = p[0] != S_ZERO; break;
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
    for (int i = 0; i < LUX_MAX_MODELVIEW_STACK_DEPTH; i++) TAG(set_identity)(st->modelview[i]);
    for (int i = 0; i < LUX_MAX_PROJECTION_STACK_DEPTH; i++) TAG(set_identity)(st->projection[i]);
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
