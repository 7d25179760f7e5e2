#!/bin/sh
# Before/after instruction counts of a list of commits (issue 7: each optimisation backed by a
# before/after line). For every commit C given, lux-render is built at C's parent and at C (each
# tree once, in a git worktree under $BUILD/cgc/) and callgrind counts instructions per frame,
# (Ir(3 frames) - Ir(1 frame)) / 2, on:
#   S1 float, 1 thread; S1 fixed, 1 thread; S2 float, 2 threads (all threads' instructions, so
#   the work that threading adds counts); S3 float, 1 thread.
# Deterministic, so it may run beside other work. bench/optimisations.md keeps its rows: the
# commits measured now get theirs (replacing an earlier row of the same commit) after them; the
# counts are cached in $BUILD/cgc/. bench/run.py puts that file at the end of bench/results.md.
#
#   sh bench/callgrind-commits.sh COMMIT...      (e.g. $(git rev-list --reverse A..B))
set -eu
here=$(cd "$(dirname "$0")" && pwd)
. "$here/commit-binaries.sh"
mkdir -p "$work"
rows=$work/rows.tsv
touch "$rows"


# instructions per frame: binary scene args...
per_frame() {
  b=$1; s=$2; shift 2
  one=$(valgrind --tool=callgrind --callgrind-out-file=/dev/null "$b" "$repo/bench/scenes/$s" --bench 1 "$@" 2>&1 |
        sed -n 's/.*refs: *//p' | tr -d ,)
  three=$(valgrind --tool=callgrind --callgrind-out-file=/dev/null "$b" "$repo/bench/scenes/$s" --bench 3 "$@" 2>&1 |
          sed -n 's/.*refs: *//p' | tr -d ,)
  echo $(( (three - one) / 2 ))
}

# the four counts of a commit, cached
counts() {
  c=$(git -C "$repo" rev-parse --short=7 "$1")
  if [ ! -s "$work/counts-$c" ]; then
    b=$(binary "$c")
    echo "$(per_frame "$b" s1_bunny.scene --threads 1) $(per_frame "$b" s1_bunny.scene --threads 1 --fixed)" \
         "$(per_frame "$b" s2_torus.scene --threads 2) $(per_frame "$b" s3_fill.scene --threads 1)" >"$work/counts-$c.tmp"
    mv "$work/counts-$c.tmp" "$work/counts-$c"
  fi
  cat "$work/counts-$c"
}

measured=""
for commit in "$@"; do
  c=$(git -C "$repo" rev-parse --short=7 "$commit")
  measured="$measured $c"
  p=$(git -C "$repo" rev-parse --short=7 "$commit^")
  echo "callgrind-commits: $c (parent $p)" >&2
  before=$(counts "$p")
  after=$(counts "$c")
  subject=$(git -C "$repo" log -1 --format=%s "$c" | tr '\t|' ' /')
  grep -v "^$c	" "$rows" >"$rows.tmp" || true
  printf '%s\t%s\t%s\t%s\t%s\n' "$c" "$(git -C "$repo" log -1 --format=%cs "$c")" "$subject" "$before" "$after" >>"$rows.tmp"
  mv "$rows.tmp" "$rows"
done

out=$repo/bench/optimisations.md
{
  echo "## Before / after per optimisation (callgrind, deterministic)"
  echo
  echo "Written by \`sh bench/callgrind-commits.sh COMMIT...\`: lux-render built at each commit's parent"
  echo "and at the commit, instructions per frame counted by callgrind, (Ir(3 frames) - Ir(1)) / 2. S2"
  echo "with 2 threads counts every thread's instructions, so work that threading adds (records,"
  echo "binning) shows; wall-clock effects of the threading itself (waiting, cache traffic) do not,"
  echo "and the pool's polling makes that count vary by about 0.01% between runs. A merge commit is"
  echo "measured against its first parent (main before the merge). Changes aimed at the wall clock"
  echo "with threads (the pool's scheduling, prefetches) count about the same here or slightly more:"
  echo 'their alternating wall-clock runs are in their commit messages, and `make bench` runs before'
  echo "and after them are in the history table above."
  echo "Each cell: before -> after (change)."
  echo
  echo "| commit | date | change | S1 float 1t | S1 fixed 1t | S2 float 2t | S3 float 1t |"
  echo "|---|---|---|---|---|---|---|"
  kept_rows "$out" "$measured"
  awk -F '\t' -v measured=" $measured " '
    function cell(a, b) { if (a == b) return sprintf("%.2f M (same)", a / 1e6)
                          return sprintf("%.2f -> %.2f M (%+.1f%%)", a / 1e6, b / 1e6, 100 * (b - a) / a) }
    index(measured, " " $1 " ") { split($4, x, " "); split($5, y, " ")
      printf "| %s | %s | %s | %s | %s | %s | %s |\n", $1, $2, $3, cell(x[1], y[1]), cell(x[2], y[2]), cell(x[3], y[3]), cell(x[4], y[4]) }' "$rows"
} >"$out.tmp"
mv "$out.tmp" "$out"
echo "callgrind-commits: wrote $out" >&2
