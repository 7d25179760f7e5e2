#!/bin/sh
# Hostile files through lux-render (issue 9), beyond tests/render/test_cli.sh (which covers the
# renderer's own error messages and the assimp *.obj files): here every file of assimp-testmodels'
# OBJ/ and invalid/ folders whatever its kind (.obj, .mtl, .jpg, .3ds, ...) given to `obj`, float
# and fixed; malformed scene scripts (empty, binary junk, UTF-16/UTF-8 BOMs, a 1 MiB line, huge and
# odd numbers, CR line ends, NUL bytes, huge vertex counts, folders); an existing output untouched by
# every failure; outputs that cannot be written, including a write that fails midway (file size
# limit: EFBIG, as a full disk gives ENOSPC).
# Each case: status 0 and a PNG, or status 1, exactly one line "FILE:LINE: message" (or "FILE:
# message") on stderr, and no output file. A signal, another status or a leftover temporary file
# fails. Env: LUX_RENDER (the binary), LUX_TEST_TMPDIR (a scratch folder).
R=${LUX_RENDER:-build/bin/lux-render}
T=${LUX_TEST_TMPDIR:-/tmp}/robust-files.$$
rm -rf "$T" && mkdir -p "$T" || exit 1
fails=0 checks=0 rendered=0 refused=0
fail() { echo "test_files: FAIL: $*" >&2; fails=$((fails + 1)); }

[ -x "$R" ] || { echo "test_files: $R not built" >&2; exit 1; }
# every run is bounded: a hang fails (status 124) instead of stalling the suite
TO=
command -v timeout >/dev/null 2>&1 && TO="timeout 120"

# run SCENE EXPECT [options]: EXPECT is ok, error or either. The output $T/out.png starts as a copy
# of a marker file, which a failure must leave as it was.
printf 'not a png: must stay as it is\n' >"$T/marker"
run() {
    scene=$1 want=$2
    shift 2
    cp "$T/marker" "$T/out.png"
    $TO "$R" "$scene" -o "$T/out.png" "$@" >"$T/stdout" 2>"$T/stderr"
    st=$?
    checks=$((checks + 1))
    case $st in
    0)
        if [ "$want" = error ]; then fail "$scene $*: rendered, expected an error"; return; fi
        cmp -s "$T/marker" "$T/out.png" && { fail "$scene $*: status 0 but no PNG written"; return; }
        head -c 8 "$T/out.png" | od -An -c | grep -q 'P   N   G' || fail "$scene $*: output is not a PNG"
        rendered=$((rendered + 1)) ;;
    1)
        if [ "$want" = ok ]; then fail "$scene $*: status 1: $(head -c 300 "$T/stderr")"; return; fi
        cmp -s "$T/marker" "$T/out.png" || fail "$scene $*: a failed render changed the existing output"
        lines=$(wc -l <"$T/stderr")
        [ "$lines" -eq 1 ] || fail "$scene $*: $lines lines on stderr: $(head -c 300 "$T/stderr")"
        case $(cat "$T/stderr") in
        "$scene:"[0-9]*": "?*|"$scene: "?*) ;;
        *) fail "$scene $*: message not 'FILE:LINE: ...': $(head -c 300 "$T/stderr")" ;;
        esac
        refused=$((refused + 1)) ;;
    *)
        fail "$scene $*: status $st (a crash, a signal, a sanitizer report or a hang): $(head -c 300 "$T/stderr")" ;;
    esac
    leftover=$(ls -a "$T" | grep -e '\.part' -e '\.tmp' -e '^\.lux-')
    [ -z "$leftover" ] || { fail "$scene $*: temporary files left: $leftover"; rm -f "$T"/*.part "$T"/*.tmp* "$T"/.lux-*; }
}

# ---- every assimp model file, whatever its kind ------------------------------------------------
HEAD='size 48 36
matrix_mode projection
perspective 45 1.33 0.1 1000
matrix_mode modelview
lookat 0 0 8 0 0 0 0 1 0
enable lighting
enable light0
enable depth_test'
n_models=0
for dir in /usr/share/assimp/models/OBJ /usr/share/assimp/models/invalid; do
    [ -d "$dir" ] || continue
    for m in "$dir"/*; do
        [ -f "$m" ] || continue
        n_models=$((n_models + 1))
        for opts in "" "mtl" "smooth 30 mtl"; do
            printf '%s\nobj "%s" %s\n' "$HEAD" "$m" "$opts" >"$T/m.scene"
            run "$T/m.scene" either
            run "$T/m.scene" either --fixed --band 5
        done
    done
done
[ $n_models -gt 0 ] || echo "test_files: assimp-testmodels not installed: models skipped"

# ---- malformed scene scripts -------------------------------------------------------------------
s() { printf "$2" >"$T/$1.scene"; }
s empty ''
s comment '# nothing but a comment'
s noeol 'size 8 8\nclear'
s cr 'size 8 8\rclear\r'
s crlf 'size 8 8\r\nclear\r\n'
s nul 'size 8 8\nclear\000\n'
s nul_end 'size 8 8\n\000'
s bom8 '\357\273\277size 8 8\n'
s utf16le '\377\376s\000i\000z\000e\000 \0008\000 \0008\000\n\000'
s utf16be '\376\377\000s\000i\000z\000e\000 \0008\000 \0008\000\n'
s utf16nobom 's\000i\000z\000e\000 \0008\000\n\000'
s latin1 'size 8 8\n# caf\351\ncolor 1 1 1\n'
s bigsize 'size 99999999999999999999 8\n'
s size0 'size 0 0\n'
s sizeneg 'size -8 8\n'
s sizefloat 'size 8.5 8\n'
s overflow 'size 8 8\ntranslate 1e999 0 0\n'
s hugef 'size 8 8\nscale 3e38 3e38 3e38\nscale 3e38 3e38 3e38\nbegin triangles\nvertex 1e38 1e38 0\nvertex -1e38 0 0\nvertex 0 -1e38 0\nend\n'
s denorm 'size 8 8\nbegin triangles\nvertex 1e-45 0 0\nvertex 1e-320 1 0\nvertex 0 1e-40 0\nend\n'
s nan 'size 8 8\ncolor nan 1 1\n'
s inf 'size 8 8\nvertex inf 0 0\n'
s infcolor 'size 8 8\nbegin triangles\ncolor inf -inf 1\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nend\n'
s hex 'size 8 8\ntranslate 0x10 0 0\n'
s plus 'size 8 8\ntranslate +1 -0 .5\n'
s trailing 'size 8 8\ntranslate 1x 0 0\n'
s manydigits 'size 8 8\ntranslate 1.00000000000000000000000000000000000000000000000000000000000000000000000000001 0 0\n'
s bigexp 'size 8 8\nlight 0 position 1e38 1e38 1e38 1\nlight 0 quadratic_attenuation 3e38\nenable lighting\nenable light0\nbegin triangles\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nend\n'
s shine 'size 8 8\nmaterial front shininess 128.0001\n'
s cutoff 'size 8 8\nlight 0 spot_cutoff 90.0001\n'
s lightidx 'size 8 8\nlight 99999999999 diffuse 1 1 1\n'
s unknown 'size 8 8\nfrobnicate\n'
s args 'size 8 8\nvertex\n'
s toomany 'size 8 8\nclear 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20\n'
s push33 'size 8 8\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\npush\n'
s pop 'size 8 8\npop\n'
s endonly 'size 8 8\nend\n'
s nested 'size 8 8\nbegin triangles\nbegin triangles\n'
s inside 'size 8 8\nbegin triangles\nclear\nend\n'
s frame 'size frame frame\n'
s objdir 'size 8 8\nobj .\n'
s objdev 'size 8 8\nobj /dev/null\n'
s objempty 'size 8 8\nobj ""\n'
s quote 'size 8 8\nobj "unterminated\n'
# a 1 MiB line, a 4096-byte line (the limit) and 100000 lines
awk 'BEGIN { s = "#"; while (length(s) < 1048576) s = s s; print "size 8 8"; print s }' >"$T/longline.scene"
awk 'BEGIN { s = "#"; while (length(s) < 4096) s = s "x"; print "size 8 8"; print s }' >"$T/limitline.scene"
awk 'BEGIN { print "size 8 8"; for (i = 0; i < 100000; i++) print "color 1 1 1" }' >"$T/manylines.scene"
# huge vertex counts: 300000 vertices in one strip (renders), and an unclosed one
awk 'BEGIN { print "size 16 16"; print "begin triangle_strip"; for (i = 0; i < 300000; i++) printf "vertex %d %d 0\n", i % 3 - 1, (i / 3) % 2 - 0.5; print "end" }' >"$T/manyverts.scene"
# binary junk: deterministic pseudo-random bytes (awk's srand), with and without a valid first line
awk 'BEGIN { srand(9); for (i = 0; i < 4096; i++) printf "%c", int(rand() * 256) }' >"$T/junk.scene" 2>/dev/null
{ printf 'size 8 8\n'; cat "$T/junk.scene"; } >"$T/junk2.scene"
head -c 2048 "$R" >"$T/elf.scene"
mkdir -p "$T/adir.scene"

for f in "$T"/*.scene; do
    case $(basename "$f") in
    m.scene) continue ;;
    comment.scene|empty.scene|noeol.scene|crlf.scene|plus.scene|manydigits.scene|latin1.scene|hugef.scene|\
    denorm.scene|bigexp.scene|limitline.scene|manylines.scene|manyverts.scene|bom8.scene|cr.scene)
        want=either ;;  # each renders or is refused, the renderer's choice
    # (overflow.scene, 1e999, and infcolor.scene, inf: numbers docs/scene-format.md refuses)
    *) want=error ;;
    esac
    run "$f" $want
    run "$f" $want --fixed --format mono1 --band 3 --threads 2
done

# ---- outputs that cannot be written ------------------------------------------------------------
printf 'size 8 8\nclear\n' >"$T/ok.scene"
run "$T/ok.scene" ok
for out in "$T/no/such/dir/x.png" "/proc/version/x.png" "$T/adir.scene" ""; do
    checks=$((checks + 1))
    $TO "$R" "$T/ok.scene" -o "$out" >"$T/stdout" 2>"$T/stderr"
    st=$?
    [ $st -eq 1 ] || [ $st -eq 2 ] || fail "output '$out': status $st, expected 1 (or 2 for a usage error)"
    [ "$(wc -l <"$T/stderr")" -ge 1 ] || fail "output '$out': no message"
done
# a write that fails midway: the file size limit (EFBIG, as a full disk's ENOSPC), with SIGXFSZ
# ignored so that the write returns an error instead of killing the process
cp "$T/marker" "$T/big.png"
checks=$((checks + 1))
(trap '' XFSZ; ulimit -f 8 && exec $TO "$R" "$T/ok.scene" -o "$T/big.png" --size 2048x2048) >"$T/stdout" 2>"$T/stderr"
st=$?
[ $st -eq 1 ] || fail "write past the file size limit: status $st, expected 1: $(head -c 300 "$T/stderr")"
[ "$(wc -l <"$T/stderr")" -eq 1 ] || fail "write past the file size limit: message: $(head -c 300 "$T/stderr")"
cmp -s "$T/marker" "$T/big.png" || fail "write past the file size limit changed the existing output"
leftover=$(ls -a "$T" | grep -e '\.part' -e '\.tmp' -e '^\.lux-')
[ -z "$leftover" ] || fail "write past the file size limit left: $leftover"

rm -rf "$T"
echo "test_files: $n_models model files, $checks runs: $rendered rendered, $refused refused cleanly"
if [ $fails -ne 0 ]; then
    echo "test_files: $fails failures" >&2
    exit 1
fi
echo "test_files: all checks passed"
