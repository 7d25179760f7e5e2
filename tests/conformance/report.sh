#!/bin/sh
# Writes docs/conformance.md and docs/conformance.png from run.sh's results (run.sh --report calls
# it; `make conformance`).
#   report.sh RESULTS.tsv OUTDIR
set -u
results=$1
out=$2
here=$(cd "$(dirname "$0")" && pwd)
BUILD=${BUILD:-build}
CONTACT=${CONTACT:-$BUILD/bin/lux-contact}
MESA_RENDER=${MESA_RENDER:-$BUILD/bin/lux-mesa-render}
DOCS=${DOCS:-docs}
md=$DOCS/conformance.md
png=$DOCS/conformance.png
mkdir -p "$DOCS"

mesa_sp=$(GALLIUM_DRIVER=softpipe "$MESA_RENDER" --info 2>/dev/null)
# scenes where Mesa's two drivers differ by more than 4 levels somewhere (the noise floor rows)
floor_beyond4=$(awk -F'\t' '$2 == "floor" && $6 + 0 > 4 { n++ } END { print n + 0 }' "$results")
mesa_lp=$(GALLIUM_DRIVER=llvmpipe "$MESA_RENDER" --info 2>/dev/null)

{
cat <<EOF
# Conformance against Mesa

lux's images measured against a real OpenGL implementation's fixed-function pipeline: every scene
script in \`tests/conformance/\` (a comment at the top of each says what it covers) is rendered by
\`lux-render\` (float and \`--fixed\`) and by \`lux-mesa-render\`, a separate player of the same
script format written against OpenGL 1.x (glLightfv, glMaterialfv, glBegin ...) into an OSMesa
buffer, with Mesa's two software drivers:

- softpipe: $mesa_sp
- llvmpipe: $mesa_lp

Regenerate with \`make conformance\` (this file and \`docs/conformance.png\`); \`make test\` runs the
same comparisons with the thresholds enforced (\`make test-conformance\`). Images, heat maps and logs
are written to \`build/conformance/\`.

## Thresholds (per scene, per Mesa driver)

| pipeline | within 1 level | largest difference | covered by one image only |
|---|---|---|---|
| float and fixed | at least 99.9% of pixels | at most 2, away from edges (below) | at most 0.1% of pixels |
| fixed against lux float (issue 5) | at least 99.95% of pixels | at most 2, edges included | none |

Issue 4 asks the fixed pipeline for "at least 99% within 1, none beyond 4"; until 25 December
2026 it was held at that, and since then at the float pipeline's thresholds, since it puts its
vertices where the float one does (issue 5's check, the last row). Taken literally over every
pixel, "none beyond 4" fails Mesa's own two drivers against each other on $floor_beyond4 of these
scenes (the noise floor below): at a silhouette or crease, which triangle owns a pixel turns on
where its edge passes the pixel centre, a sub-pixel matter, and the pixel then shows the
neighbouring triangle's (or the background's) colour, however different. lux snaps its vertices
a 1/256-pixel step apart from Mesa now and then, and gives a few such pixels to the other side.
So the largest difference against Mesa is enforced over every pixel *except* those a sub-pixel shift could explain
(\`lux-imgdiff --max-diff-interior\`): a pixel whose value in each image lies within 4 levels of
the range the other image takes over the 8 pixels around it, where that range spans more than 4
levels (both ways: a wrong line one or two pixels wide would otherwise excuse itself). That excuses edges, and also steep gradients (the rim of a small specular highlight);
lux-imgdiff counts the excused pixels beyond 4 (\`beyond4_at_edges\`, in its output and in the logs
in \`build/conformance/\`). A wrong colour in a flat area or a gentle gradient is never excused
(tests/test_imgdiff.c checks both).

The float check's largest difference (at most 2 away from edges, added on 24 December 2026, when
every float comparison against llvmpipe was within 1 there) keeps the 0.1% of pixels the other
two allow from being wrong by any amount in a flat area.

The fixed pipeline against lux's float one (issue 5: "none beyond 2") is held over every pixel,
edges included, with no pixel covered by one image only (since 25 December 2026). The excuse above
is for different snaps, and fixed point no longer snaps differently: a float position keeps its 24
bits on a fixed context, and the eye and clip positions keep 28 bits in block form (docs/design.md,
"Numbers"). Before that, three scenes (15, 16, 37) each had one silhouette pixel that went to
another triangle or to the background.

What the thresholds catch, measured by rendering deliberately wrong copies of scenes with lux
only (24 December 2026): every widespread error of 2 levels or more fails both pipelines' checks
(a uniform +2, the light's specular 2% low, linear attenuation 1% high, shininess 3% high); a
uniform +1 passes both. The fixed-point thresholds are looser where errors are local: a tight
highlight drawn with shininess up to about 17% off (up to 13 levels at its rim) passes them, the
float ones catch it.

"Within 1": every channel (R, G, B, A) of the pixel differs by at most 1 of 255. "Covered": the
pixel's RGB differs from the background (the clear colour of the scene's last \`clear\`, black
if it has none). Against llvmpipe every scene is enforced. Against
softpipe a scene is enforced when softpipe and llvmpipe agree with each other within the same
thresholds (the noise floor, below); where they do not, it is measured and marked *not enforced*:
the two drivers split smooth quads along different diagonals (GL leaves the split to the
implementation; lux splits (a,b,c),(a,c,d) as llvmpipe does). Mesa rounds colours lying exactly
halfway between two levels to even; the scenes avoid such ties and coplanar surfaces.

EOF
awk -F'\t' 'NR > 1 && $2 != "floor" { n[$10]++; t++ }
    NR > 1 && $2 == "floor" { s++; if ($10 == "pass" || $10 == "float-only") fp++; if ($10 == "pass") fx++ }
    END {
        printf "## Summary\n\n%d scenes; %d comparisons: **%d pass, %d fail, %d errors**, %d not enforced. ", s, t, n["pass"], n["FAIL"], n["error"], n["exempt"]
        printf "softpipe and llvmpipe agree within the float thresholds on %d of %d scenes, within the fixed ones on %d.\n\n", fp, s, fx
    }' "$results"

echo "## Failing comparisons"
echo
awk -F'\t' 'NR > 1 && $2 != "floor" && ($10 == "FAIL" || $10 == "error") {
        n++
        if ($3 == "hand-computed") printf "- %s, %s: the hand-computed values (see below)\n", $1, $2
        else printf "- %s, %s against %s%s: %s%% within 1, max diff %s, %s pixels covered by one image only\n", $1, $2, ($3 == "lux-float" ? "" : "Mesa "), $3, $4, $6, $8
    }
    END { if (!n) print "None." }' "$results"
echo
echo "## Results"
echo
echo "| scene | pipeline | reference | % within 1 | % within 2 | max diff | coverage mismatches | result |"
echo "|---|---|---|---|---|---|---|---|"
awk -F'\t' 'NR > 1 && $2 != "floor" {
        st = $10
        if (st == "pass") st = "pass"
        else if (st == "FAIL") st = "**FAIL**"
        else if (st == "exempt") st = "not enforced"
        else if (st == "error") st = "**error**"
        cov = ($8 == "-") ? "-" : sprintf("%s (%s%%)", $8, $9)
        ref = $3
        if (ref == "llvmpipe" || ref == "softpipe") ref = "Mesa " ref
        if (ref == "lux-float") ref = "lux float (issue 5)"
        printf "| %s | %s | %s | %s | %s | %s | %s | %s |\n", $1, $2, ref, $4, $5, $6, cov, st
    }' "$results"
echo
echo "## Noise floor: softpipe against llvmpipe"
echo
echo "| scene | % within 1 | % within 2 | max diff | coverage mismatches | within the thresholds | within issue 4's fixed thresholds |"
echo "|---|---|---|---|---|---|---|"
awk -F'\t' 'NR > 1 && $2 == "floor" {
        printf "| %s | %s | %s | %s | %s (%s%%) | %s | %s |\n", $1, $4, $5, $6, $8, $9,
               ($10 == "pass" || $10 == "float-only") ? "yes" : "no", ($10 == "pass") ? "yes" : "no"
    }' "$results"
echo
echo "## Where Mesa is wrong: excluded and checked by hand"
echo
for probe in "$out"/*-softpipe-original.probe; do
    [ -f "$probe" ] || continue
    name=$(basename "$probe" -softpipe-original.probe)
    cat <<EOF
\`$name.scene\`: colour material for back faces only (\`color_material back diffuse\`) with the
colour changing inside begin/end. Mesa 22.3 gets green and blue wrong (red is right), differently
per driver. The scene's comment derives the expected colours from the lighting equation; its
\`# probe:\` lines are checked in lux's images, and the reference image lux is compared with comes
from \`equivalent/$name.scene\` (the same scene with \`color_material front_and_back\`, which changes
nothing there since every face is a back face, and which Mesa renders correctly). Mesa on the
original scene, against the hand-computed values:

\`\`\`
EOF
    echo "softpipe:"
    sed "s#$out/##" "$probe"
    echo "llvmpipe:"
    sed "s#$out/##" "$out/$name-llvmpipe-original.probe"
    echo '```'
    echo
    echo "lux against the same values: see the \`hand-computed\` rows of the results table."
    echo
done
cat <<EOF
## Contact sheet

\`docs/conformance.png\`: for each scene, lux float | Mesa llvmpipe | their difference (black: equal;
blue 1 level, cyan 4, green 16, yellow 64, red 255; magenta: covered in one image only).
EOF
} > "$md.tmp" && mv "$md.tmp" "$md" || exit 1
echo "conformance: wrote $md"

if [ -x "$CONTACT" ]; then
    set --
    for f in $(awk -F'\t' 'NR > 1 && $2 == "floor" { print $1 }' "$results"); do
        [ -f "$out/$f-float.png" ] && [ -f "$out/$f-llvmpipe.png" ] || continue
        set -- "$@" --label "$f" "$out/$f-float.png" "$out/$f-llvmpipe.png" "$out/$f-float-llvmpipe-heat.png"
    done
    if [ $# -gt 0 ] && "$CONTACT" "$png" "$@"; then
        echo "conformance: wrote $png"
    else
        echo "conformance: no contact sheet (lux-contact failed or no images)" >&2
    fi
fi
