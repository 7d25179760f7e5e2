# Sourced by callgrind-commits.sh and wallclock-commits.sh (which set here): the repository, the
# build folder ($BUILD, default build), the commits' work folder, and binary: lux-render built at
# a commit, once, in a git worktree under $work, kept as $work/bin-SHA.
repo=$(cd "$here/.." && pwd)
build=${BUILD:-build}
case $build in /*) ;; *) build=$repo/$build ;; esac
work=$build/cgc
binary() {
  c=$(git -C "$repo" rev-parse --short=7 "$1")
  if [ ! -x "$work/bin-$c" ]; then
    rm -rf "$work/wt-$c"
    git -C "$repo" worktree add -q --detach "$work/wt-$c" "$c"
    make -C "$work/wt-$c" -j2 build/bin/lux-render >"$work/build-$c.log" 2>&1 ||
      { echo "$(basename "$0"): build of $c failed, see $work/build-$c.log" >&2; exit 1; }
    cp "$work/wt-$c/build/bin/lux-render" "$work/bin-$c"
    git -C "$repo" worktree remove --force "$work/wt-$c"
  fi
  echo "$work/bin-$c"
}

# The table rows already in file $1 (the committed table: earlier rows are kept there, not only
# in $work, which a fresh clone lacks), less those of the commits in $2 (measured again now).
kept_rows() {
  [ -f "$1" ] || return 0
  grep '^| [0-9a-f]\{7,\} |' "$1" | while IFS= read -r line; do
    c=$(printf '%s\n' "$line" | cut -d'|' -f2 | tr -d ' ')
    case " $2 " in *" $c "*) ;; *) printf '%s\n' "$line" ;; esac
  done
}
