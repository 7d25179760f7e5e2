#!/bin/sh
# Before/after wall-clock frames/s of a list of commits, for the optimisations that callgrind
# cannot see (cache traffic between the cores, waiting: bench/optimisations.md counts the same
# instructions for them). For every commit C given, lux-render is built at C's parent and at C
# (shared with callgrind-commits.sh: $BUILD/cgc/bin-SHA) and the two binaries take turns, REPS
# times each (default 5), on S1 float, S2 float, S4 float and S2 fixed with 2 threads, each run
# about half a second; a cell is the median frames/s of each side. Taking turns cancels slow drift
# of the machine; a busy machine still spoils a row (`uptime` is printed): run it on a quiet one.
# bench/wallclock.md keeps its rows: the commits measured now get theirs (replacing an earlier row
# of the same commit) after them. bench/run.py puts it at the end of bench/results.md.
#
#   sh bench/wallclock-commits.sh COMMIT...
set -eu
here=$(cd "$(dirname "$0")" && pwd)
. "$here/commit-binaries.sh"
reps=${REPS:-5}
mkdir -p "$work"
rows=$work/wall.tsv
touch "$rows"


fps() { # binary scene frames args...
  b=$1; s=$2; n=$3; shift 3
  "$b" "$repo/bench/scenes/$s" --bench "$n" "$@" | sed -n 's/^frames\/s: //p'
}

median() { sort -n | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

# one configuration: "before after" medians
pair() { # before-binary after-binary scene frames args...
  pb=$1; cb=$2; s=$3; n=$4; shift 4
  : >"$work/wall-a"; : >"$work/wall-b"
  i=0
  while [ $i -lt "$reps" ]; do
    fps "$pb" "$s" "$n" "$@" >>"$work/wall-a"
    fps "$cb" "$s" "$n" "$@" >>"$work/wall-b"
    i=$((i + 1))
  done
  echo "$(median <"$work/wall-a") $(median <"$work/wall-b")"
}

measured=""
for commit in "$@"; do
  c=$(git -C "$repo" rev-parse --short=7 "$commit")
  measured="$measured $c"
  p=$(git -C "$repo" rev-parse --short=7 "$commit^")
  pb=$(binary "$p"); cb=$(binary "$c")
  echo "wallclock-commits: $c (parent $p); $(uptime)" >&2
  cells="$(pair "$pb" "$cb" s1_bunny.scene 1000 --threads 2) $(pair "$pb" "$cb" s2_torus.scene 120 --threads 2)"
  cells="$cells $(pair "$pb" "$cb" s4_lights.scene 100 --threads 2) $(pair "$pb" "$cb" s2_torus.scene 100 --threads 2 --fixed)"
  subject=$(git -C "$repo" log -1 --format=%s "$c" | tr '\t|' ' /')
  grep -v "^$c	" "$rows" >"$rows.tmp" || true
  printf '%s\t%s\t%s\t%s\n' "$c" "$(date -u +%Y-%m-%d)" "$subject" "$cells" >>"$rows.tmp"
  mv "$rows.tmp" "$rows"
done

out=$repo/bench/wallclock.md
{
  echo "## Before / after per optimisation (wall clock, 2 threads)"
  echo
  echo "Written by \`sh bench/wallclock-commits.sh COMMIT...\` for the changes aimed at the wall clock"
  echo "with threads, which callgrind (above) counts about the same: lux-render built at each"
  echo "commit's parent and at the commit, the two taking turns $reps times on each configuration,"
  echo "each run about half a second; median frames/s of each side, measured on the day given."
  echo "On this shared VM, whose speed drifts by up to 1.5x within minutes, a row scatters by about"
  echo "5% either way (compare the rows' absolute values): the commit messages give the alternating"
  echo "runs made when each change was written, usually on a quieter machine. One cached binary ran"
  echo "S2 fixed 28% slower than a byte-identical copy of itself in another file (where the page"
  echo "cache put its code, not the code): a row far off the others is measured again from fresh"
  echo "builds (delete \$BUILD/cgc/bin-*)."
  echo "Each cell: before -> after (change)."
  echo
  echo "| commit | date | change | S1 float 2t | S2 float 2t | S4 float 2t | S2 fixed 2t |"
  echo "|---|---|---|---|---|---|---|"
  kept_rows "$out" "$measured"
  awk -F '\t' -v measured=" $measured " '
    function cell(a, b) { return sprintf("%.0f -> %.0f (%+.1f%%)", a, b, 100 * (b - a) / a) }
    index(measured, " " $1 " ") { split($4, x, " ")
      printf "| %s | %s | %s | %s | %s | %s | %s |\n", $1, $2, $3, cell(x[1], x[2]), cell(x[3], x[4]), cell(x[5], x[6]), cell(x[7], x[8]) }' "$rows"
} >"$out.tmp"
mv "$out.tmp" "$out"
echo "wallclock-commits: wrote $out" >&2
