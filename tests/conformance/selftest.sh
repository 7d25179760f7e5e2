#!/bin/sh
# Proves the conformance harness can fail (make test-conformance runs it first):
#   1. "lux" replaced by Mesa llvmpipe itself passes a plain scene (04) ...
#   2. ... and fails the scene where Mesa is wrong (44): the hand-computed probes catch it;
#   3. lux with affine colour interpolation forced (`enable affine` put in front of the script) fails
#      the perspective-correct scene (33);
#   4. lux with the Phong specular option (`enable phong_specular`) fails the specular scene (04).
set -u
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
cd "$root" || exit 2
BUILD=${BUILD:-build}
tmp=$BUILD/conformance-selftest
rm -rf "$tmp"
mkdir -p "$tmp/scenes"
abs=$(cd "$tmp" && pwd)
broot=$(cd "$BUILD" && pwd)

# a "lux-render" that is Mesa llvmpipe
cat > "$tmp/mesa-as-lux" <<EOF
#!/bin/sh
[ "\$1" = --fixed ] && shift
GALLIUM_DRIVER=llvmpipe exec "$broot/bin/lux-mesa-render" "\$@"
EOF
# a lux-render with one command put in front of the script (called as run.sh calls lux-render:
# [--fixed] SCENE -o OUT; for scenes without relative paths)
cat > "$tmp/lux-with" <<EOF
#!/bin/sh
fixed=""
if [ "\$1" = --fixed ]; then fixed=--fixed; shift; fi
s=\$1
shift
t="$abs/scenes/\$(basename "\$s")"
{ echo "\$LUX_WITH"; cat "\$s"; } > "\$t"
exec "$broot/bin/lux-render" \$fixed "\$t" "\$@"
EOF
chmod +x "$tmp/mesa-as-lux" "$tmp/lux-with"

failed=0
# expect pass DESCRIPTION command...          the harness must pass
# expect fail=PATTERN DESCRIPTION command...  it must fail with a "FAIL" line matching PATTERN
expect() {
    want=$1 what=$2
    shift 2
    if "$@" > "$tmp/last.log" 2>&1; then got=pass; else got=fail; fi
    case $want in
    pass) ok=$([ $got = pass ] && echo 1 || echo 0) ;;
    fail=*) ok=$([ $got = fail ] && grep -q "FAIL *${want#fail=}" "$tmp/last.log" && echo 1 || echo 0) ;;
    esac
    if [ "$ok" = 1 ]; then
        echo "conformance selftest: ok: $what ($got, as it must)"
    else
        echo "conformance selftest: FAILED: $what should ${want%%=*} but did $got" >&2
        sed 's/^/    /' "$tmp/last.log" >&2
        failed=1
    fi
}
c=tests/conformance
run="sh $here/run.sh --check -j 2"
expect pass "Mesa llvmpipe as lux on 04" \
    env OUT="$tmp/a" LUX_RENDER="$tmp/mesa-as-lux" $run $c/04-specular-infinite.scene
expect "fail=44-color-material-back-begin-end *float *vs hand-computed" \
    "Mesa llvmpipe as lux on 44 (Mesa's colour-material bug, caught by the hand-computed values)" \
    env OUT="$tmp/b" LUX_RENDER="$tmp/mesa-as-lux" $run $c/44-color-material-back-begin-end.scene
expect "fail=33-perspective-near *float *vs llvmpipe" "lux float with affine interpolation on 33" \
    env OUT="$tmp/c" LUX_WITH="enable affine" LUX_RENDER="$tmp/lux-with" $run $c/33-perspective-near.scene
expect "fail=04-specular-infinite *float *vs llvmpipe" "lux float with Phong specular on 04" \
    env OUT="$tmp/d" LUX_WITH="enable phong_specular" LUX_RENDER="$tmp/lux-with" $run $c/04-specular-infinite.scene
exit $failed
