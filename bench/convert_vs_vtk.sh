#!/usr/bin/env bash
# convert against a peer: the whole process of `platefit convert` of a synthetic
# 512 x 512 x 300 head CT (bench-volume's) to binary STL at 300 HU, against
# Python + VTK reading the same NRRD, vtkFlyingEdges3D at 300 and vtkSTLWriter
# (binary). VTK is the benchmark's peer, never platefit's dependency: install it
# by hand (`apt-get install python3-vtk9`); without it the script says so.
# Prints each side's wall times of three runs, their medians and the ratio, for
# platefit's default (the largest piece only) and with --all-pieces (every
# piece, as flying edges gives).
# usage: bench/convert_vs_vtk.sh [BUILD_DIR]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
build="${1:-$here/../build}"
platefit="$build/platefit"
python=/usr/bin/python3 # Debian's, where python3-vtk9 lives
[ -x "$platefit" ] || { echo "no $platefit: build first" >&2; exit 2; }
if ! "$python" -c 'import vtkmodules.vtkFiltersCore' 2> /dev/null; then
  echo "VTK is absent (no python3-vtk9 for $python): no peer to compare convert with" >&2
  exit 0
fi

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$platefit" bench-volume --runs 1 --keep-volume "$work/head.nrrd" > /dev/null

cat > "$work/vtk_convert.py" << 'EOF'
import sys
# Only the modules needed: `import vtk` loads the parallel ones, whose factory
# swaps in the MPI NRRD reader, which fails without MPI.
from vtkmodules.vtkIOImage import vtkNrrdReader
from vtkmodules.vtkFiltersCore import vtkFlyingEdges3D
from vtkmodules.vtkIOGeometry import vtkSTLWriter
reader = vtkNrrdReader()
reader.SetFileName(sys.argv[1])
surface = vtkFlyingEdges3D()
surface.SetInputConnection(reader.GetOutputPort())
surface.SetValue(0, 300.0)
surface.ComputeNormalsOff()
surface.ComputeGradientsOff()
surface.ComputeScalarsOff()
writer = vtkSTLWriter()
writer.SetInputConnection(surface.GetOutputPort())
writer.SetFileTypeToBinary()
writer.SetFileName(sys.argv[2])
writer.Write()
EOF

# Wall seconds of one run of the command given.
wall() {
  local start end
  start=$(date +%s.%N)
  "$@" > /dev/null 2> "$work/stderr" || { echo "failed: $*" >&2; cat "$work/stderr" >&2; exit 1; }
  end=$(date +%s.%N)
  awk -v a="$start" -v b="$end" 'BEGIN { printf "%.3f", b - a }'
}
median3() { printf '%s\n' "$@" | sort -g | sed -n 2p; }
runs3() {
  local r=()
  for _ in 1 2 3; do r+=("$(wall "$@")"); done
  echo "${r[*]}"
}

vtk_runs=$(runs3 "$python" "$work/vtk_convert.py" "$work/head.nrrd" "$work/vtk.stl")
largest_runs=$(runs3 "$platefit" convert "$work/head.nrrd" --iso 300 -o "$work/largest.stl")
all_runs=$(runs3 "$platefit" convert "$work/head.nrrd" --iso 300 --all-pieces -o "$work/all.stl")
# shellcheck disable=SC2086
vtk_median=$(median3 $vtk_runs)
# shellcheck disable=SC2086
largest_median=$(median3 $largest_runs)
# shellcheck disable=SC2086
all_median=$(median3 $all_runs)
triangles() { od -An -t u4 -j 80 -N 4 "$1" | tr -d ' '; }
echo "Python + VTK flying edges + STL writer: $vtk_runs s -> $vtk_median s ($(triangles "$work/vtk.stl") triangles)"
echo "platefit convert (largest piece):       $largest_runs s -> $largest_median s ($(triangles "$work/largest.stl") triangles)"
echo "platefit convert --all-pieces:          $all_runs s -> $all_median s ($(triangles "$work/all.stl") triangles)"
awk -v v="$vtk_median" -v l="$largest_median" -v a="$all_median" \
  'BEGIN { printf "platefit over VTK: %.2fx (largest piece), %.2fx (every piece)\n", l / v, a / v }'
