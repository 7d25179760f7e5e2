#!/bin/sh
# `make install` into a temporary PREFIX, then a program built only from what was installed
# (pkg-config lux through PKG_CONFIG_PATH) links and runs, and the installed lux-render works.
# Env: MAKE, CC, LUX_TEST_TMPDIR. The build goes to a scratch BUILD folder (so a lux.pc generated
# earlier for another PREFIX cannot be installed), and only lux-render is installed as a tool
# (TOOLS=...), so that other parts' half-written tools do not decide this test.
MAKE=${MAKE:-make}
CC=${CC:-cc}
T=$(mktemp -d "${LUX_TEST_TMPDIR:-/tmp}/install-XXXXXX") || exit 1
P=$T/prefix
fail() { echo "test_install: FAIL: $*" >&2; rm -rf "$T"; exit 1; }

$MAKE --no-print-directory install BUILD="$T/build" PREFIX="$P" TOOLS="$T/build/bin/lux-render" \
    >"$T/log" 2>&1 ||
    { cat "$T/log" >&2; fail "make install"; }
for f in include/lux/lux.h include/lux/threads.h include/lux/png.h lib/liblux.a lib/liblux.so \
         lib/pkgconfig/lux.pc bin/lux-render; do
    [ -e "$P/$f" ] || fail "$f not installed"
done
# the shared library under its soname (the name a program records), linked from liblux.so
[ "$(readelf -d "$P/lib/liblux.so" | sed -n 's/.*(SONAME).*\[\(.*\)\]/\1/p')" = liblux.so.0 ] ||
    fail "liblux.so has no soname liblux.so.0: $(readelf -d "$P/lib/liblux.so" | grep SONAME)"
[ -L "$P/lib/liblux.so" ] && [ -L "$P/lib/liblux.so.0" ] && [ -f "$P/lib/liblux.so.$(sed -n 's/^#define LUX_VERSION "\(.*\)"/\1/p' include/lux/lux.h)" ] ||
    fail "liblux.so, liblux.so.0 and liblux.so.VERSION not installed as file and links: $(ls "$P/lib")"
# every installed header's library, and its pkg-config file
for h in "$P"/include/lux/*.h; do
    n=$(basename "$h" .h)
    [ "$n" = lux ] && continue
    f=lib/liblux_$n.a; [ -e "$P/$f" ] || fail "include/lux/$n.h is installed but not $f"
    f=lib/pkgconfig/lux-$n.pc; [ -e "$P/$f" ] || fail "include/lux/$n.h is installed but not $f"
done
grep -qx "prefix=$P" "$P/lib/pkgconfig/lux.pc" || fail "lux.pc does not name prefix $P: $(head -1 "$P/lib/pkgconfig/lux.pc")"

export PKG_CONFIG_PATH="$P/lib/pkgconfig"
[ "$(pkg-config --modversion lux)" = "$(sed -n 's/^#define LUX_VERSION "\(.*\)"/\1/p' include/lux/lux.h)" ] ||
    fail "pkg-config --modversion lux: $(pkg-config --modversion lux 2>&1)"

cat >"$T/prog.c" <<'EOF'
#include <lux/lux.h>
#include <stdio.h>
#include <string.h>
int main(void)
{
    static union { unsigned char bytes[LUX_CONTEXT_SIZE_MAX]; double align; } mem;
    unsigned char color[4 * 4 * 4];
    unsigned int depth[4 * 4];
    lux_desc d;
    lux_context *ctx;
    memset(&d, 0, sizeof d);
    d.width = d.height = 4;
    d.color = color;
    d.depth = depth;
    if (lux_init(&ctx, mem.bytes, sizeof mem.bytes, &d) != LUX_OK)
        return 1;
    lux_clear_color(ctx, 1, 0, 0, 1);
    lux_clear(ctx, LUX_COLOR_BUFFER_BIT | LUX_DEPTH_BUFFER_BIT);
    lux_color4f(ctx, 0, 1, 0, 1);
    lux_begin(ctx, LUX_TRIANGLES);
    lux_vertex3f(ctx, -1, -1, 0);
    lux_vertex3f(ctx, 3, -1, 0);
    lux_vertex3f(ctx, -1, 3, 0);
    lux_end(ctx);
    lux_finish(ctx);
    printf("%s %u %u %u\n", LUX_VERSION, color[0], color[1], color[2]);
    return 0;
}
EOF
# shared (the default when both are installed) and static
$CC -std=c99 -o "$T/prog" "$T/prog.c" $(pkg-config --cflags --libs lux) >"$T/log" 2>&1 ||
    { cat "$T/log" >&2; fail "building against the installed lux.pc"; }
out=$(LD_LIBRARY_PATH="$P/lib" "$T/prog") || fail "the program did not run"
[ "$out" = "$(pkg-config --modversion lux) 0 255 0" ] || fail "the program printed '$out'"
$CC -std=c99 -o "$T/prog-static" "$T/prog.c" $(pkg-config --cflags lux) "$P/lib/liblux.a" -lm >"$T/log" 2>&1 ||
    { cat "$T/log" >&2; fail "static link"; }
[ "$("$T/prog-static")" = "$out" ] || fail "the static program differs"

# the companions through their pkg-config files: classic GL names on a context whose frame the
# pthreads pool renders in tiles, written with lux_png (lux-gl, lux-threads, lux-png)
cat >"$T/gl.c" <<'EOF'
#include <lux/gl.h>
#include <lux/png.h>
#include <lux/threads.h>
#include <stdio.h>
#include <string.h>
int main(int argc, char **argv)
{
    static union { unsigned char bytes[LUX_CONTEXT_SIZE_MAX]; double align; } mem;
    static unsigned char color[16 * 16 * 4], work[1 << 16];
    static unsigned int depth[16 * 16];
    char err[256];
    lux_thread_pool *pool = lux_thread_pool_create(2, err, sizeof err);
    lux_desc d;
    lux_context *ctx;
    if (argc < 2 || !pool) return 1;
    memset(&d, 0, sizeof d);
    d.width = d.height = 16;
    d.color = color;
    d.depth = depth;
    d.jobs = lux_thread_pool_jobs(pool);
    d.work = work;
    d.work_size = sizeof work;
    if (lux_init(&ctx, mem.bytes, sizeof mem.bytes, &d) != LUX_OK) return 1;
    luxgl_make_current(ctx);
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColor3f(1, 1, 0);
    glBegin(GL_TRIANGLES);
    glVertex3f(-1, -1, 0); glVertex3f(3, -1, 0); glVertex3f(-1, 3, 0);
    glEnd();
    glFinish();
    if (glGetError() != GL_NO_ERROR) return 1;
    if (lux_png_write(argv[1], LUX_RGBA8888, color, 16 * 4, 16, 16, err, sizeof err) != 0) return 1;
    printf("%u %u %u\n", color[0], color[1], color[2]);
    lux_thread_pool_destroy(pool);
    return 0;
}
EOF
$CC -std=c99 -o "$T/gl" "$T/gl.c" $(pkg-config --cflags --libs lux-gl lux-threads lux-png lux-color) >"$T/log" 2>&1 ||
    { cat "$T/log" >&2; fail "building with lux-gl, lux-threads and lux-png"; }
out=$(LD_LIBRARY_PATH="$P/lib" "$T/gl" "$T/gl.png") || fail "the GL program did not run"
[ "$out" = "255 255 0" ] || fail "the GL program printed '$out'"
[ "$(head -c 4 "$T/gl.png" | od -An -c | tr -d ' ')" = "211PNG" ] || fail "the GL program wrote no PNG"

# the installed renderer
printf 'size 8 8\ncolor 0 0 1\nbegin quads\nvertex -1 -1 0\nvertex 1 -1 0\nvertex 1 1 0\nvertex -1 1 0\nend\n' >"$T/s.scene"
"$P/bin/lux-render" "$T/s.scene" -o "$T/s.png" >"$T/log" 2>&1 || { cat "$T/log" >&2; fail "installed lux-render"; }
[ -s "$T/s.png" ] || fail "installed lux-render wrote nothing"
"$P/bin/lux-render" --version | grep -q "^lux-render " || fail "installed lux-render --version"

# tools/install-deps on a machine with nothing installed, not as root (fake dpkg-query and id):
# it names the missing packages and fails; --demo (make demo) names only the demo's three
mkdir "$T/fake"
printf '#!/bin/sh\nexit 1\n' >"$T/fake/dpkg-query"
printf '#!/bin/sh\necho 1000\n' >"$T/fake/id"
chmod +x "$T/fake/dpkg-query" "$T/fake/id"
PATH="$T/fake:$PATH" sh tools/install-deps --demo 2>"$T/deps" && fail "install-deps --demo succeeded with nothing installed"
[ "$(sed -n 's/^ *apt-get install//p' "$T/deps")" = " build-essential pkg-config libpng-dev" ] ||
    fail "install-deps --demo: $(cat "$T/deps")"
PATH="$T/fake:$PATH" sh tools/install-deps 2>"$T/deps" && fail "install-deps succeeded with nothing installed"
for p in libcmocka-dev libtinyobjloader-dev libosmesa6-dev qemu-system-arm gcc-arm-none-eabi; do
    grep -q " $p" "$T/deps" || fail "install-deps does not ask for $p: $(cat "$T/deps")"
done

rm -rf "$T"
echo "test_install: make install, pkg-config lux, shared and static builds and lux-render all work"
