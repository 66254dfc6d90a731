#!/usr/bin/env bash
# The viewer's frame-time benchmark: the whole program under a virtual display
# (Mesa's llvmpipe), spinning the view 3 degrees a frame so that every frame is
# drawn anew, at 1280x800, on the 100 k-triangle skull and on it subdivided to
# 1.6 M triangles (the size of a fine CT's bone surface). Prints the median
# frame time of each of three runs, the median of those, and their ratio.
# usage: bench/viewer_frames.sh [BUILD_DIR] [SKULL.stl]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
build="${1:-$here/../build}"
skull="${2:-$here/../../shared/data/skull_yahoo.stl}"
platefit="$build/platefit"
[ -x "$platefit" ] || { echo "no $platefit: build first" >&2; exit 2; }
[ -f "$skull" ] || { echo "no skull at $skull (pass one)" >&2; exit 2; }
command -v xvfb-run > /dev/null || { echo "xvfb-run is missing (Debian's xvfb)" >&2; exit 2; }

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$platefit" bench --mesh "$skull" --subdivide 2 --keep-subdivided "$work/skull_1.6M.stl" --runs 1 > /dev/null

# Median frame time (ms) of one 60-frame spinning run.
frame_median() {
  xvfb-run -a -s '-screen 0 1280x800x24' "$platefit" "$1" --size 1280x800 --frames 60 --spin 3 2> /dev/null |
    sed -n 's/^frame time .*median \([0-9.]*\) ms.*/\1/p'
}
median3() { printf '%s\n' "$@" | sort -g | sed -n 2p; }

declare -A result
for mesh in "$skull" "$work/skull_1.6M.stl"; do
  runs=()
  for _ in 1 2 3; do runs+=("$(frame_median "$mesh")"); done
  result[$mesh]=$(median3 "${runs[@]}")
  echo "$(basename "$mesh"): frame medians ${runs[*]} ms -> ${result[$mesh]} ms"
done
awk -v big="${result[$work/skull_1.6M.stl]}" -v small="${result[$skull]}" \
  'BEGIN { printf "1.6 M over 100 k triangles: %.2fx\n", big / small }'
