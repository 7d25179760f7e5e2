#!/bin/sh
# lux-render from the outside: options, exit codes, messages, no output file on any error, frames,
# --bench's lines (and that threads and bands give the same checksum), every formats, every
# examples/scenes file, and every OBJ of assimp-testmodels rendered or refused cleanly.
# Env: LUX_RENDER (the binary), LUX_TEST_TMPDIR (a scratch folder).
R=${LUX_RENDER:-build/bin/lux-render}
T=$(mktemp -d "${LUX_TEST_TMPDIR:-/tmp}/cli-XXXXXX") || exit 1
fails=0
checks=0

fail() { echo "test_cli: FAIL: $*" >&2; fails=$((fails + 1)); }
ok() { checks=$((checks + 1)); }

# expect STATUS CMD...: run, keep stdout in $T/out and stderr in $T/err, compare the status
expect() {
    want=$1; shift
    "$@" >"$T/out" 2>"$T/err"
    got=$?
    if [ "$got" != "$want" ]; then
        fail "'$*' exited $got, expected $want; stderr: $(head -c 300 "$T/err")"
        return 1
    fi
    ok
    return 0
}
# stderr_is TEXT: the whole of stderr is that one line
stderr_is() {
    if [ "$(cat "$T/err")" != "$1" ]; then fail "stderr '$(cat "$T/err")', expected '$1'"; else ok; fi
}
stderr_has() {
    if ! grep -qF -- "$1" "$T/err"; then fail "stderr '$(cat "$T/err")' lacks '$1'"; else ok; fi
}
is_png() {
    if [ "$(head -c 8 "$1" | od -An -tx1 | tr -d ' \n')" != "89504e470d0a1a0a" ]; then
        fail "$1 is not a PNG"
    else ok; fi
}
# is_whole_png FILE: a PNG that ends with its IEND chunk (not cut short)
is_whole_png() {
    is_png "$1"
    if [ "$(tail -c 12 "$1" | od -An -tx1 | tr -d ' \n')" != "0000000049454e44ae426082" ]; then
        fail "$1 does not end with IEND"
    else ok; fi
}
png_size() { # WIDTH HEIGHT of a PNG's IHDR
    od -An -tu1 -j16 -N8 "$1" | awk '{ print $1*16777216+$2*65536+$3*256+$4, $5*16777216+$6*65536+$7*256+$8 }'
}
absent() {
    if [ -e "$1" ]; then fail "$1 was written"; else ok; fi
}

cat >"$T/tri.scene" <<'EOF'
size 40 30
begin triangles
color 1 0 0
vertex -1 -1 0
vertex 1 -1 0
vertex -1 1 0
end
EOF

# ---- options -----------------------------------------------------------------------------------
expect 0 "$R" --help && for o in -o --fixed --format --band --threads --size --frames --bench \
        --help --version rgba8888 rgb888 rgb565 rgb565be rgb332 gray8 mono1 frames/s: triangles/s: checksum:; do
    grep -qF -- "$o" "$T/out" || fail "--help does not mention $o"
done
# the default thread count is the CPUs the process may run on (taskset: one)
if command -v taskset >/dev/null 2>&1; then
    taskset -c 0 "$R" --help >"$T/out" 2>&1
    grep -qF "here 1)" "$T/out" || fail "--help under taskset -c 0: $(grep -F -- --threads "$T/out")"
fi
expect 0 "$R" --version && { grep -qx "lux-render 0.1.0 (lux 0.1.0)" "$T/out" || fail "--version: $(cat "$T/out")"; }
expect 2 "$R" && stderr_has "no scene given"
expect 2 "$R" "$T/tri.scene" && stderr_has "no output file"
expect 2 "$R" "$T/tri.scene" -o "$T/x.png" --bogus && stderr_has "unknown option '--bogus'"
expect 2 "$R" "$T/tri.scene" -o && stderr_has "'-o' needs a value"
expect 2 "$R" "$T/tri.scene" -o "$T/x.png" --format rgb444 && stderr_has "unknown format 'rgb444'"
expect 2 "$R" "$T/tri.scene" -o "$T/x.png" --size 0x10 && stderr_has "--size"
expect 2 "$R" "$T/tri.scene" -o "$T/x.png" --size 64 && stderr_has "--size"
expect 2 "$R" "$T/tri.scene" -o "$T/x.png" --size 8193x10
expect 2 "$R" "$T/tri.scene" -o "$T/x.png" --threads 0 && stderr_has "--threads"
expect 2 "$R" "$T/tri.scene" -o "$T/x.png" --threads 2x
expect 2 "$R" "$T/tri.scene" -o "$T/x.png" --band 0
expect 2 "$R" "$T/tri.scene" -o "$T/x.png" --frames -1
expect 2 "$R" "$T/tri.scene" --bench 0
expect 2 "$R" "$T/tri.scene" -o "$T/x.png" --frames 2 --bench 2 && stderr_has "cannot be combined"
expect 2 "$R" "$T/tri.scene" "$T/tri.scene" -o "$T/x.png"
absent "$T/x.png"

# ---- a render ----------------------------------------------------------------------------------
expect 0 "$R" "$T/tri.scene" -o "$T/tri.png" && is_png "$T/tri.png"
[ "$(png_size "$T/tri.png")" = "40 30" ] || fail "size $(png_size "$T/tri.png"), expected 40 30"
expect 0 "$R" "$T/tri.scene" -o "$T/big.png" --size 64x48 && is_png "$T/big.png"
[ "$(png_size "$T/big.png")" = "64 48" ] || fail "--size: $(png_size "$T/big.png")"
expect 2 "$R" "$T/tri.scene" --output="$T/eq.png" && stderr_has "unknown option '--output"
expect 0 "$R" "$T/tri.scene" -o "$T/eq.png" --threads=1 --format=rgb565 && is_png "$T/eq.png"
[ -z "$(ls -A "$T" | grep -e '\.tmp' -e '\.part' -e '^\.lux-')" ] || fail "temporary files left: $(ls "$T")"

# ---- errors: FILE:LINE: message, status 1, nothing written, an existing file untouched ----------
printf 'size 16 16\nclear\ntranslate 1 2\n' >"$T/bad.scene"
expect 1 "$R" "$T/bad.scene" -o "$T/bad.png" &&
    stderr_is "$T/bad.scene:3: wrong number of arguments to 'translate' (usage: translate X Y Z)"
absent "$T/bad.png"
cp "$T/tri.png" "$T/keep.png"
expect 1 "$R" "$T/bad.scene" -o "$T/keep.png"
cmp -s "$T/tri.png" "$T/keep.png" || fail "a failed render changed an existing output file"
expect 1 "$R" "$T/nothere.scene" -o "$T/n.png" &&
    stderr_is "$T/nothere.scene: cannot open: No such file or directory"
printf 'size 8 8\n\001\002binary\n' >"$T/junk.scene"
expect 1 "$R" "$T/junk.scene" -o "$T/j.png" && stderr_has "junk.scene:2: binary data"
printf '\377\376s\000i\000' >"$T/utf16.scene"
expect 1 "$R" "$T/utf16.scene" -o "$T/u.png" && stderr_has "utf16.scene:1: UTF-16"
awk 'BEGIN { s = "clear"; for (i = 0; i < 5000; i++) s = s " "; print "size 8 8"; print s }' >"$T/long.scene"
expect 1 "$R" "$T/long.scene" -o "$T/l.png" && stderr_is "$T/long.scene:2: line longer than 4096 bytes"
printf 'size 8 8\nobj missing.obj\n' >"$T/noobj.scene"
expect 1 "$R" "$T/noobj.scene" -o "$T/o.png" &&
    stderr_is "$T/noobj.scene:2: obj: $T/missing.obj: cannot open: No such file or directory"
printf 'size 8 8\nbegin quads\nvertex 0 0 0\n' >"$T/open.scene"
expect 1 "$R" "$T/open.scene" -o "$T/o.png" && stderr_is "$T/open.scene:2: begin without end"
absent "$T/j.png"; absent "$T/u.png"; absent "$T/l.png"; absent "$T/o.png"
# an unwritable output
expect 1 "$R" "$T/tri.scene" -o "$T/no/such/dir/x.png" && stderr_has "x.png"
# an output that is a directory
mkdir "$T/adir.png"
expect 1 "$R" "$T/tri.scene" -o "$T/adir.png"

# ---- frames -----------------------------------------------------------------------------------
printf 'size 16 8\ncolor 1 frame 0\ntranslate frame 0 0\nbegin triangles\nvertex -1 -1 0\nvertex 0 -1 0\nvertex -1 1 0\nend\n' >"$T/anim.scene"
expect 0 "$R" "$T/anim.scene" -o "$T/anim.png" --frames 3
for i in 0000 0001 0002; do is_png "$T/anim-$i.png"; done
absent "$T/anim-0003.png"; absent "$T/anim.png"
cmp -s "$T/anim-0000.png" "$T/anim-0001.png" && fail "frames 0 and 1 are identical"
[ -s "$T/err" ] && fail "progress bar on a non-terminal stderr: $(cat "$T/err")"
# a frame-dependent error at frame 8 stops before anything is written
printf 'size 8 8\nlight frame diffuse 1 1 1\n' >"$T/lf.scene"
expect 1 "$R" "$T/lf.scene" -o "$T/lf.png" --frames 9 &&
    stderr_is "$T/lf.scene:2: light index 8 outside 0..7 (frame 8)"
absent "$T/lf-0000.png"
expect 0 "$R" "$T/lf.scene" -o "$T/lf.png" --frames 8
is_png "$T/lf-0007.png"
[ -z "$(ls -A "$T" | grep -e '\.part' -e '\.tmp' -e '^\.lux-')" ] || fail "temporary files left: $(ls "$T")"
# a run that fails while putting its frames in place leaves every file as it was: frame 1's name is
# a directory, frame 0's old file comes back (it was replaced by the new frame 0 and kept)
mkdir "$T/tx"
echo old >"$T/tx/a-0000.png"
mkdir "$T/tx/a-0001.png"
expect 1 "$R" "$T/anim.scene" -o "$T/tx/a.png" --frames 3 && stderr_has "a-0001.png"
[ "$(cat "$T/tx/a-0000.png")" = old ] || fail "a failed --frames run replaced an existing frame"
absent "$T/tx/a-0002.png"
[ -z "$(ls -A "$T/tx" | grep -e '\.part' -e '\.tmp' -e '^\.lux-')" ] || fail "temporary files left: $(ls -A "$T/tx")"
# a file named like a temporary one is the user's: never written or removed
echo precious >"$T/tx/b-0000.png.part"
printf 'size 8 8\ntranslate 40000 0 0\n' >"$T/fx.scene"
expect 1 "$R" "$T/fx.scene" -o "$T/tx/b.png" --frames 2 --fixed
[ "$(cat "$T/tx/b-0000.png.part")" = precious ] || fail "a --frames run removed or wrote a file of the user's"
# shade_model phong: per-pixel shading, which lux does in immediate mode: lux-render takes one
# thread for it (a spot whose cone misses the quad's corners lights its middle only per pixel);
# asked for two threads it shades smooth and says so
cat >"$T/phong.scene" <<'EOF'
size 32 32
matrix_mode projection
perspective 45 1 0.1 100
matrix_mode modelview
lookat 0 3 3  0 0 0  0 1 0
enable lighting
enable light0
enable depth_test
light 0 position 0 2 0 1
light 0 spot_direction 0 -1 0
light 0 spot_cutoff 30
shade_model phong
begin quads
normal 0 1 0
vertex -2 0 -2
vertex -2 0 2
vertex 2 0 2
vertex 2 0 -2
end
EOF
sed 's/^shade_model phong/shade_model smooth/' "$T/phong.scene" >"$T/smooth.scene"
expect 0 "$R" "$T/phong.scene" -o "$T/phong.png" && [ ! -s "$T/err" ] || fail "phong: stderr $(cat "$T/err")"
expect 0 "$R" "$T/smooth.scene" -o "$T/smooth.png"
cmp -s "$T/phong.png" "$T/smooth.png" && fail "shade_model phong rendered as smooth"
expect 0 "$R" "$T/phong.scene" -o "$T/phong2.png" --threads 2 && stderr_has "shade_model phong shades as smooth"
cmp -s "$T/phong2.png" "$T/smooth.png" || fail "phong on 2 threads is not the smooth image"
# -o -: the PNG on standard output, a pipe or a file (the same bytes as -o FILE); not with --frames
"$R" "$T/tri.scene" -o - | cat >"$T/piped.png" || fail "-o - into a pipe"
"$R" "$T/tri.scene" -o - >"$T/redir.png" || fail "-o - into a file"
expect 0 "$R" "$T/tri.scene" -o "$T/direct.png"
cmp -s "$T/piped.png" "$T/direct.png" || fail "-o - into a pipe differs from -o FILE"
cmp -s "$T/redir.png" "$T/direct.png" || fail "-o - into a file differs from -o FILE"
[ ! -e /dev/stdout ] || [ -L /dev/stdout ] || [ -c /dev/stdout ] || fail "/dev/stdout was replaced: $(ls -l /dev/stdout)"
expect 2 "$R" "$T/tri.scene" -o - --frames 2 && stderr_has "standard output"
# the message says why a value the float pipeline takes fails in fixed point
expect 1 "$R" "$T/fx.scene" -o "$T/fx.png" --fixed &&
    stderr_is "$T/fx.scene:2: 'translate' failed in lux: invalid value (on a fixed-point context every value must also lie within -32768..32767)"
# interrupted: the temporary files go with it. (A background job of this script ignores SIGINT,
# and lux-render must leave an ignored signal ignored: it is still running after one.)
"$R" "$T/anim.scene" -o "$T/tx/c.png" --frames 100000 --size 512x512 >/dev/null 2>&1 &
pid=$!
sleep 1
kill -INT $pid 2>/dev/null
sleep 0.2
kill -0 $pid 2>/dev/null || fail "a SIGINT that the caller ignores ended a --frames run"
kill -TERM $pid 2>/dev/null
wait $pid 2>/dev/null
[ -z "$(ls -A "$T/tx" | grep -e '^\.lux-' -e '^c-')" ] || fail "an interrupted --frames run left: $(ls -A "$T/tx" | head -5)"
# a single image interrupted at various times (rendering or writing its 8192 x 8192 PNG, which
# takes a second or two): the whole image or none, and no temporary file
printf 'size 8192 8192\nclear\n' >"$T/huge.scene"
for d in 0.3 0.8 1.3 1.8; do
    "$R" "$T/huge.scene" -o "$T/tx/h.png" --threads 1 >/dev/null 2>&1 &
    pid=$!
    sleep $d
    kill -TERM $pid 2>/dev/null
    wait $pid 2>/dev/null
    [ -z "$(ls -A "$T/tx" | grep -e '^\.lux-')" ] || fail "a single render interrupted after ${d}s left: $(ls -A "$T/tx" | head -5)"
    [ ! -e "$T/tx/h.png" ] || is_whole_png "$T/tx/h.png"
    rm -f "$T/tx/h.png"
done

# ---- output that cannot be written: an error, and no PNG left behind ----------------------------
if [ -w /dev/full ]; then
    "$R" --help >/dev/full 2>"$T/err"; [ $? -eq 1 ] || fail "--help to a full stdout did not fail"
    "$R" --version >/dev/full 2>"$T/err"; [ $? -eq 1 ] || fail "--version to a full stdout did not fail"
    "$R" "$T/tri.scene" --bench 2 -o "$T/bf.png" >/dev/full 2>"$T/err"
    [ $? -eq 1 ] || fail "--bench to a full stdout did not fail"
    absent "$T/bf.png"
fi
# an existing output that is no regular file is written to, never replaced
mkfifo "$T/fifo.png"
timeout 20 cat "$T/fifo.png" >"$T/fifo.out" &   # (a FIFO replaced by a file never gets a writer)
expect 0 "$R" "$T/tri.scene" -o "$T/fifo.png"
wait
[ -p "$T/fifo.png" ] || fail "the FIFO output was replaced by a file"
is_png "$T/fifo.out"
# an output name as long as a name may be
long=$(printf '%0251d' 0 | tr 0 a).png
expect 0 "$R" "$T/tri.scene" -o "$T/$long" && is_png "$T/$long"
rm -f "$T/$long" "$T/fifo.png" "$T/fifo.out"

# ---- bench: the three lines; the same checksum for every thread count and band height ----------
bench() { # prints the checksum
    "$R" "$@" >"$T/bench" 2>"$T/err" || { fail "bench $*: $(cat "$T/err")"; return; }
    [ "$(wc -l <"$T/bench")" -eq 3 ] || fail "bench $*: $(cat "$T/bench")"
    grep -Eqx 'frames/s: [0-9]+(\.[0-9]+)?' "$T/bench" || fail "bench $*: no frames/s line"
    grep -Eqx 'triangles/s: [0-9]+' "$T/bench" || fail "bench $*: no triangles/s line"
    grep -Eqx 'checksum: [0-9a-f]{16}' "$T/bench" || fail "bench $*: no checksum line"
    sed -n 's/^checksum: //p' "$T/bench"
}
S=examples/scenes/bunny.scene
for numeric in "" --fixed; do
    ref=$(bench $S --bench 3 --threads 1 $numeric)
    for variant in "--threads 2" "--threads 3" "--band 16" "--band 7 --threads 2" "--band 1" "--band 500"; do
        c=$(bench $S --bench 3 $variant $numeric)
        [ "$c" = "$ref" ] || fail "bunny $numeric $variant: checksum $c, single-threaded $ref"
    done
done
# shapes are multi-draws of many strips (the index range and the assembly split across lists)
for S in bench/scenes/s2_torus.scene bench/scenes/s4_lights.scene; do
    for numeric in "" --fixed; do
        ref=$(bench $S --size 96x72 --bench 2 --threads 1 $numeric)
        for variant in "--threads 2" "--threads 3" "--band 9 --threads 2"; do
            c=$(bench $S --size 96x72 --bench 2 $variant $numeric)
            [ "$c" = "$ref" ] || fail "$S $numeric $variant: checksum $c, single-threaded $ref"
        done
    done
done
# the checksum is that of the written PNG's buffer: the same for --bench with -o and a plain render
c1=$(bench "$T/tri.scene" --bench 1 -o "$T/b.png")
is_png "$T/b.png"
cmp -s "$T/b.png" "$T/tri.png" || fail "--bench -o wrote a different image"
# frame is substituted in bench (frames 0..N-1): the last frame differs from frame 0
c0=$(bench "$T/anim.scene" --bench 1)
c2=$(bench "$T/anim.scene" --bench 2)
[ "$c0" != "$c2" ] || fail "--bench 2 checksum equals --bench 1's: frame not substituted"
# FNV-1a 64 of the packed rows, independently computed: a 2x1 black RGBA frame
printf 'size 2 1\n' >"$T/tiny.scene"
c=$(bench "$T/tiny.scene" --bench 1)
# bytes 00 00 00 ff 00 00 00 ff, hashed by hand: h = (h ^ byte) * 0x100000001b3 from 0xcbf29ce484222325
want=28f2e7c5d2aa2275
[ "$c" = "$want" ] || fail "checksum of a 2x1 black frame: $c, FNV-1a says $want"

# ---- every format, float and fixed -------------------------------------------------------------
for f in rgba8888 rgb888 rgb565 rgb565be rgb332 gray8 mono1; do
    for numeric in "" --fixed; do
        expect 0 "$R" examples/scenes/swatches.scene -o "$T/sw-$f.png" --format $f $numeric && is_png "$T/sw-$f.png"
    done
done

# ---- every example scene -----------------------------------------------------------------------
for s in examples/scenes/*.scene; do
    n=$(basename "$s" .scene)
    expect 0 "$R" "$s" -o "$T/ex-$n.png" && is_png "$T/ex-$n.png"
    expect 0 "$R" "$s" -o "$T/exf-$n.png" --fixed --band 16 && is_png "$T/exf-$n.png"
done
expect 0 "$R" examples/scenes/turntable.scene -o "$T/turn.png" --frames 4 --size 80x60
is_png "$T/turn-0003.png"

# ---- every OBJ of assimp-testmodels: rendered, or refused with one FILE:LINE line -------------
if [ -d /usr/share/assimp/models/OBJ ]; then
    rendered=0 refused=0
    for m in /usr/share/assimp/models/OBJ/*.obj /usr/share/assimp/models/invalid/*.obj; do
        for opts in "" "mtl smooth 60"; do
            printf 'size 64 48\nmatrix_mode projection\nperspective 45 1.33 0.1 1000\nmatrix_mode modelview\nlookat 0 0 8 0 0 0 0 1 0\nenable lighting\nenable light0\nenable depth_test\nobj "%s" %s\n' "$m" "$opts" >"$T/m.scene"
            rm -f "$T/m.png"
            "$R" "$T/m.scene" -o "$T/m.png" >"$T/out" 2>"$T/err"
            st=$?
            case $st in
            0) is_png "$T/m.png"; rendered=$((rendered + 1)) ;;
            1) absent "$T/m.png"
               [ "$(wc -l <"$T/err")" -eq 1 ] || fail "$m: more than one line: $(cat "$T/err")"
               grep -q "^$T/m.scene:9: obj: $m" "$T/err" || fail "$m: message $(cat "$T/err")"
               refused=$((refused + 1)) ;;
            *) fail "$m ($opts): exit status $st (a crash?): $(cat "$T/err")" ;;
            esac
        done
    done
    echo "test_cli: assimp models: $rendered renders, $refused refusals"
    [ $rendered -ge 30 ] || fail "only $rendered assimp renders"
else
    echo "test_cli: assimp-testmodels not installed: models skipped"
fi

rm -rf "$T"
if [ $fails -ne 0 ]; then
    echo "test_cli: $fails of $((checks + fails)) checks failed" >&2
    exit 1
fi
echo "test_cli: all $checks checks passed"
