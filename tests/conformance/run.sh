#!/bin/sh
# The conformance suite (issue 4): every tests/conformance/*.scene rendered by lux (float and fixed
# pipelines) and by Mesa's fixed-function pipeline (OSMesa, softpipe and llvmpipe), and measured.
#
#   tests/conformance/run.sh [--check] [--report] [-j N] [SCENE.scene ...]
#
#   --check    enforce the thresholds: exit 1 if any enforced comparison fails (make test)
#   --report   write docs/conformance.md and the contact sheet docs/conformance.png
#   -j N       scenes rendered in parallel (default: the number of CPUs)
#
# Thresholds, per scene and per Mesa driver (issue 4):
#   float and fixed: at least 99.9% of pixels within 1 level of Mesa, no channel more than 2 levels
#           off away from edges (lux-imgdiff --max-diff-interior: see docs/conformance.md for what
#           it excuses), at most 0.1% covered in only one image. Until 25 December 2026 the fixed
#           pipeline had issue 4's looser ones (ISSUE4_FIXED_THRESH: 99% within 1, none beyond 4
#           away from edges; still reported for the noise floor); now it puts vertices where the
#           float one does.
#   fixed against lux float (issue 5): at least 99.95% within 1, no channel of any pixel more than
#           2 levels off (edges included: the fixed pipeline keeps the float one's window positions)
# The noise floor is softpipe against llvmpipe on the same scene. Against llvmpipe every scene is
# enforced. Against softpipe a scene is enforced when softpipe and llvmpipe themselves agree within
# the same thresholds; where they do not (they split smooth quads along different diagonals), the
# softpipe comparison is measured and reported as "not enforced": the two references disagree more
# than the threshold allows, so the one lux is not built to match (lux splits as llvmpipe) cannot
# judge it.
#
# Where Mesa is wrong against the specification, the scene has a file of the same name in
# equivalent/ (a scene Mesa renders correctly with the same expected image) that is used as the
# reference instead, and `# probe: X,Y=R,G,B` lines with values computed by hand from the lighting
# equation, which lux's images are checked against (within 1, both pipelines) and which
# the report also shows for Mesa's rendering of the original scene.
#
# Environment: BUILD (default build), OUT (default $BUILD/conformance), LUX_RENDER, MESA_RENDER,
# IMGDIFF, CONTACT, PROBE (the tools, default $BUILD/bin/...).
set -u

here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
cd "$root" || exit 2
BUILD=${BUILD:-build}
OUT=${OUT:-$BUILD/conformance}
LUX_RENDER=${LUX_RENDER:-$BUILD/bin/lux-render}
MESA_RENDER=${MESA_RENDER:-$BUILD/bin/lux-mesa-render}
IMGDIFF=${IMGDIFF:-$BUILD/bin/lux-imgdiff}
CONTACT=${CONTACT:-$BUILD/bin/lux-contact}
PROBE=${PROBE:-$BUILD/bin/lux-png-probe}

FLOAT_THRESH="--min-within1 99.9 --max-coverage-pct 0.1 --max-diff-interior 2"
ISSUE4_FIXED_THRESH="--min-within1 99 --max-diff-interior 4"
FX_FLOAT_THRESH="--min-within1 99.95 --max-diff 2 --max-coverage-pct 0"

# ---- one scene (run in parallel by the main part below) ----------------------------------------
# Writes $OUT/NAME.tsv: one line per comparison,
#   scene pipeline reference within1 within2 max_diff psnr coverage_mismatch coverage_pct status
# status: pass, FAIL, exempt (softpipe not enforced: the floor is above the threshold), error;
# for the floor line (softpipe against llvmpipe): pass (within lux's thresholds and issue 4's
# fixed ones), float-only (within lux's only), above (within neither).
# And $OUT/NAME.log with every command's messages.
if [ "${1:-}" = "--one" ]; then
    scene=$2
    name=$(basename "$scene" .scene)
    o=$OUT/$name
    log=$o.log
    tsv=$o.tsv
    : > "$log"
    ref=$scene
    [ -f "$here/equivalent/$name.scene" ] && ref=$here/equivalent/$name.scene

    ok_mesa=1
    for d in softpipe llvmpipe; do
        if ! GALLIUM_DRIVER=$d "$MESA_RENDER" "$ref" -o "$o-$d.png" >>"$log" 2>&1; then
            echo "lux-mesa-render ($d) failed on $ref" >>"$log"
            ok_mesa=0
        fi
        if [ "$ref" != "$scene" ]; then
            GALLIUM_DRIVER=$d "$MESA_RENDER" "$scene" -o "$o-$d-original.png" >>"$log" 2>&1
        fi
    done
    ok_float=1
    "$LUX_RENDER" "$scene" -o "$o-float.png" >>"$log" 2>&1 || ok_float=0
    ok_fixed=1
    "$LUX_RENDER" --fixed "$scene" -o "$o-fixed.png" >>"$log" 2>&1 || ok_fixed=0

    # the background for "covered": the clear colour of the scene's last `clear` (black if none),
    # as lux-render and the Mesa player put it in 8 bits; without it a scene clearing to another
    # colour counted every pixel as covered in both images
    bg=$(awk '$1 == "clear_color" { c = sprintf("%d,%d,%d", $2 * 255 + 0.5, $3 * 255 + 0.5, $4 * 255 + 0.5) }
              $1 == "clear" { bg = c }
              BEGIN { c = "0,0,0"; bg = "0,0,0" } END { print bg }' "$scene")

    # diff A B THRESHOLDS -> "within1 within2 max_diff psnr covmis covpct rc"
    diff_line() {
        a=$1 b=$2 heat=$3
        shift 3
        res=$("$IMGDIFF" "$a" "$b" --heatmap "$heat" --background "$bg" "$@" 2>>"$log")
        rc=$?
        printf '%s vs %s:\n%s\n' "$a" "$b" "$res" >>"$log" # (beyond4_at_edges and all: the log keeps them)
        echo "$res" | awk -v rc=$rc -F': *' '
            { v[$1] = $2 }
            END {
                w1 = v["within1"]; w2 = v["within2"]; sub(/%.*/, "", w1); sub(/%.*/, "", w2)
                cp = v["coverage_mismatch_pct"]; sub(/%.*/, "", cp)
                cm = v["coverage_mismatch"]; sub(/ .*/, "", cm)
                if (w1 == "") { print "- - - - - - 2"; exit }
                printf "%s %s %s %s %s %s %d\n", w1, w2, v["max_diff"], v["psnr"], cm, cp, rc
            }'
    }

    : > "$tsv"
    floor_float=2 floor_fixed=2
    if [ $ok_mesa = 1 ]; then
        set -- $(diff_line "$o-softpipe.png" "$o-llvmpipe.png" "$o-floor-heat.png" $ISSUE4_FIXED_THRESH)
        floor_fixed=$7
        set -- $(diff_line "$o-softpipe.png" "$o-llvmpipe.png" "$o-floor-heat.png" $FLOAT_THRESH)
        floor_float=$7
        # floor status: pass (within lux's thresholds and issue 4's fixed ones), float-only (lux's
        # only), above
        if [ "$7" = 0 ] && [ "$floor_fixed" = 0 ]; then fs=pass
        elif [ "$7" = 0 ]; then fs=float-only
        else fs=above
        fi
        printf '%s\tfloor\tsoftpipe-llvmpipe\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$name" "$1" "$2" "$3" \
            "$4" "$5" "$6" "$fs" >> "$tsv"
    fi
    for p in float fixed; do
        eval okp=\$ok_$p
        th=$FLOAT_THRESH; fl=$floor_float # (the same for fixed point)
        for d in llvmpipe softpipe; do
            if [ $okp = 0 ] || [ $ok_mesa = 0 ]; then
                printf '%s\t%s\t%s\t-\t-\t-\t-\t-\t-\terror\n' "$name" "$p" "$d" >> "$tsv"
                continue
            fi
            set -- $(diff_line "$o-$p.png" "$o-$d.png" "$o-$p-$d-heat.png" $th)
            if [ "$7" = 0 ]; then st=pass
            elif [ "$7" = 1 ] && [ $d = softpipe ] && [ "$fl" != 0 ]; then st=exempt
            elif [ "$7" = 1 ]; then st=FAIL
            else st=error
            fi
            printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$name" "$p" "$d" "$1" "$2" "$3" "$4" \
                "$5" "$6" "$st" >> "$tsv"
        done
        # issue 5: the fixed-point pipeline against the float one, at its own (tighter) thresholds
        if [ $p = fixed ]; then
            if [ $ok_fixed = 1 ] && [ $ok_float = 1 ]; then
                set -- $(diff_line "$o-fixed.png" "$o-float.png" "$o-fixed-float-heat.png" $FX_FLOAT_THRESH)
                if [ "$7" = 0 ]; then st=pass; elif [ "$7" = 1 ]; then st=FAIL; else st=error; fi
                printf '%s\tfixed\tlux-float\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$name" "$1" "$2" "$3" "$4" \
                    "$5" "$6" "$st" >> "$tsv"
            else
                printf '%s\tfixed\tlux-float\t-\t-\t-\t-\t-\t-\terror\n' "$name" >> "$tsv"
            fi
        fi
        # hand-computed values, where the scene has them
        probes=$(sed -n 's/^# probe: *//p' "$scene")
        if [ -n "$probes" ]; then
            tol=1
            if [ $okp = 1 ] && "$PROBE" "$o-$p.png" --tol $tol $probes >>"$log" 2>&1; then st=pass
            else st=FAIL
            fi
            printf '%s\t%s\thand-computed\t-\t-\t-\t-\t-\t-\t%s\n' "$name" "$p" "$st" >> "$tsv"
        fi
    done
    if [ -n "$(sed -n 's/^# probe: *//p' "$scene")" ]; then
        for d in softpipe llvmpipe; do
            "$PROBE" "$o-$d-original.png" --tol 1 $(sed -n 's/^# probe: *//p' "$scene") \
                > "$o-$d-original.probe" 2>&1
        done
    fi
    exit 0
fi

# ---- main ---------------------------------------------------------------------------------------
check=0 report=0 jobs=$(nproc 2>/dev/null || echo 2)
while [ $# -gt 0 ]; do
    case $1 in
    --check) check=1 ;;
    --report) report=1 ;;
    -j) jobs=$2; shift ;;
    -h|--help) sed -n '2,/^set -u/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    -*) echo "run.sh: unknown option $1" >&2; exit 2 ;;
    *) break ;;
    esac
    shift
done
for t in "$LUX_RENDER" "$MESA_RENDER" "$IMGDIFF" "$PROBE"; do
    [ -x "$t" ] || { echo "run.sh: $t is missing (make it first)" >&2; exit 2; }
done
if [ $# -gt 0 ]; then scenes="$*"; else scenes=$(ls tests/conformance/*.scene); fi
mkdir -p "$OUT"
for s in $scenes; do rm -f "$OUT/$(basename "$s" .scene).tsv"; done
echo "conformance: $(echo $scenes | wc -w) scenes, lux float and fixed against Mesa softpipe and llvmpipe"
printf '%s\n' $scenes | xargs -P "$jobs" -I{} sh "$0" --one {}

results=$OUT/results.tsv
printf 'scene\tpipeline\treference\twithin1\twithin2\tmax_diff\tpsnr\tcoverage_mismatch\tcoverage_pct\tstatus\n' > "$results"
for s in $scenes; do
    n=$(basename "$s" .scene)
    if [ -s "$OUT/$n.tsv" ]; then cat "$OUT/$n.tsv" >> "$results"
    else printf '%s\tall\t-\t-\t-\t-\t-\t-\t-\terror\n' "$n" >> "$results"
    fi
done

# summary on the terminal
awk -F'\t' 'NR > 1 && $2 != "floor" {
        n[$10]++
        if ($10 == "FAIL" || $10 == "error")
            printf "  %-8s %-38s %-6s vs %-13s within1 %s%%, max_diff %s, coverage %s (%s%%)\n",
                   $10, $1, $2, $3, $4, $6, $8, $9
    }
    NR > 1 && $2 == "floor" && $10 != "pass" { floor++ }
    END {
        printf "conformance: %d pass, %d FAIL, %d error, %d not enforced (softpipe, where softpipe and llvmpipe differ beyond a threshold: %d scenes)\n",
               n["pass"], n["FAIL"], n["error"], n["exempt"], floor
    }' "$results"
echo "conformance: results in $results, images and heatmaps in $OUT/"

if [ $report = 1 ]; then
    sh "$here/report.sh" "$results" "$OUT" || exit 2
fi
if [ $check = 1 ] && awk -F'\t' 'NR > 1 && ($10 == "FAIL" || $10 == "error") { bad = 1 } END { exit !bad }' "$results"; then
    echo "conformance: FAILED (see the lines above; logs in $OUT/*.log)" >&2
    exit 1
fi
exit 0
