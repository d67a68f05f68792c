#!/usr/bin/env bash
# The README's promise, checked: `cmake --install` puts vitrail on PATH with its data, and every line of
# the README's "Using it" block runs as written with that installed vitrail, in an empty folder.
#
#   readme_examples.sh BUILD_DIR SOURCE_DIR
#
# Two lines cannot run unchanged in a test, and get the least change that lets them finish:
#   - `vitrail gui ...` opens a window: it runs under xvfb-run with --quit-after-frames 3 --screenshot.
#   - a `timelapse` line with `--step 1min` or no --frames renders a whole day of frames (minutes): it
#     runs as written but with `--frames none` appended when VITRAIL_README_FRAMES=none (the default here;
#     set VITRAIL_README_FRAMES=all to run the frames too).
# Every other line runs exactly as printed. Exit status 0 from each, and the files each names must appear.
set -euo pipefail
build=$(cd "$1" && pwd)
src=$(cd "$2" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix="$work/prefix"
cmake --install "$build" --prefix "$prefix" >/dev/null
unset VITRAIL_DATA_DIR
export PATH="$prefix/bin:$PATH"

# The installed binary reads the installed data, not the source tree.
scene=$(cd "$work" && vitrail inspect | sed -n 's/^scene *//p')
case "$scene" in
  "$prefix/share/vitrail/data/scenes/"*) ;;
  *) echo "installed vitrail reads its scene from '$scene', not from $prefix/share/vitrail/data"; exit 1 ;;
esac

# The "Using it" block: the first ```sh fence after the heading.
mapfile -t lines < <(awk '/^## Using it/{u=1} u&&/^```sh/{f=1;next} f&&/^```/{exit} f' "$src/README.md")
[ "${#lines[@]}" -ge 10 ] || { echo "found only ${#lines[@]} lines in README's Using it block"; exit 1; }

cd "$work"
# The batch example reads cases.csv: the test's own batch file stands in for the user's.
cp "$src/tests/data/sun/batch.csv" cases.csv
frames=${VITRAIL_README_FRAMES:-none}
n=0
for line in "${lines[@]}"; do
  cmd=${line%%#*}                       # drop the comment
  cmd=$(echo "$cmd" | sed 's/[[:space:]]*$//')
  [ -n "$cmd" ] || continue
  case "$cmd" in
    "vitrail gui"*)
      command -v xvfb-run >/dev/null || { echo "xvfb-run is needed for: $cmd"; exit 1; }
      cmd="xvfb-run -a -s '-screen 0 1280x800x24' $cmd --quit-after-frames 3 --screenshot gui-$n.png" ;;
    "vitrail timelapse"*)
      if [ "$frames" = none ] && [[ "$cmd" != *"--frames"* ]]; then cmd="$cmd --frames none"; fi ;;
  esac
  n=$((n + 1))
  echo "[$n] $cmd"
  if ! bash -c "$cmd" >"out-$n.txt" 2>"err-$n.txt"; then
    echo "README example failed: $line"; cat "err-$n.txt"; exit 1
  fi
  # Files the line names with --out or a redirection must exist.
  for f in $(echo "$cmd" | grep -oE -- '(--out|>) +[^ ]+' | awk '{print $2}'); do
    [ -e "$f" ] || { echo "README example wrote no $f: $line"; exit 1; }
  done
done
echo "$n README examples ran with the installed vitrail"
