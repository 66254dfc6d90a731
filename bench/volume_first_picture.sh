#!/usr/bin/env bash
# "Volume open to first surface on screen": the whole viewer under a virtual
# display (Mesa's llvmpipe) opening a synthetic head CT of 512x512x300 int16
# voxels (platefit bench-volume's) without a threshold, as a newcomer does.
# Prints, as medians of K runs, when the volume was read, when its step-2
# preview and its full surface were first drawn, and when the bone was ready to
# plan on (its BVH), all from the moment the volume began to be read; and the
# time of `platefit convert` of the same file at 300 HU, the figure the full
# surface is measured against.
# usage: bench/volume_first_picture.sh [BUILD_DIR] [RUNS]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
build="${1:-$here/../build}"
runs="${2:-3}"
platefit="$build/platefit"
[ -x "$platefit" ] || { echo "no $platefit: build first" >&2; exit 2; }
command -v xvfb-run > /dev/null || { echo "xvfb-run is missing (Debian's xvfb)" >&2; exit 2; }

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
volume="$work/head.nrrd"
"$platefit" bench-volume --runs 1 --keep-volume "$volume" > /dev/null

median() { printf '%s\n' "$@" | sort -g | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }

convert_ms=()
for _ in $(seq "$runs"); do
  start=$(date +%s%N)
  "$platefit" convert "$volume" --iso bone -o "$work/head.stl" > /dev/null
  convert_ms+=($(( ($(date +%s%N) - start) / 1000000 )))
done

declare -A times
stages=("volume read" "preview built" "preview on screen" "full mesh built" "full surface on screen" "ready to plan")
for _ in $(seq "$runs"); do
  line=$(xvfb-run -a -s '-screen 0 1280x800x24' "$platefit" "$volume" --size 1280x800 --frames 150 2> /dev/null |
    sed -n 's/^CT volume: //p')
  for stage in "${stages[@]}"; do
    times[$stage]+=" $(sed -n "s/.*$stage \([0-9]*\) ms.*/\1/p" <<< "$line")"
  done
done

convert=$(median "${convert_ms[@]}")
echo "synthetic head CT 512 x 512 x 300 int16, medians of $runs runs"
echo "  convert at 300 HU (read, isosurface, STL)   $convert ms   (runs:${convert_ms[*]/#/ })"
for stage in "${stages[@]}"; do
  # shellcheck disable=SC2086
  printf '  viewer: %-34s %s ms   (runs:%s)\n' "$stage" "$(median ${times[$stage]})" "${times[$stage]}"
done
# shellcheck disable=SC2086
full=$(median ${times["full surface on screen"]})
awk -v full="$full" -v convert="$convert" \
  'BEGIN { printf "  volume open to first surface on screen: full surface / convert = %.2fx\n", full / convert }'
