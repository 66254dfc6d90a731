#!/usr/bin/env bash
# Drives the viewer with real X events (run under a virtual display): Alt+click
# at a window pixel, two wheel notches with Alt held, Keep (Ctrl+K), Save plan
# (Ctrl+S) and quick export (Ctrl+E). The plan is saved once after the click
# (copied to placed.json) and once at the end; every wait is bounded.
# usage: drive_viewer.sh VIEWER MESH WIDTHxHEIGHT CLICK_X CLICK_Y PLAN EXPORT OUT_DIR
set -u
viewer=$1 mesh=$2 size=$3 x=$4 y=$5 plan=$6 export=$7 out=$8

"$viewer" "$mesh" --size "$size" --view coronal > "$out/viewer.log" 2>&1 &
pid=$!
trap 'kill "$pid" 2>/dev/null; wait "$pid" 2>/dev/null' EXIT

# A file written by the viewer (saving renames a finished temporary into place).
wait_for() {
  for _ in $(seq 100); do
    [ -s "$1" ] && return 0
    kill -0 "$pid" 2>/dev/null || { echo "the viewer exited early" >&2; return 1; }
    sleep 0.1
  done
  echo "timed out waiting for $1" >&2
  return 1
}

window=$(timeout 15 xdotool search --sync --onlyvisible --name '^platefit$' | head -n 1)
[ -n "$window" ] || { echo "no platefit window appeared" >&2; exit 1; }
sleep 1.5 # the mesh is loaded and the first frames drawn

rm -f "$plan" "$export"
xdotool mousemove --window "$window" "$x" "$y"
sleep 0.3
xdotool keydown alt
sleep 0.3
xdotool click 1
sleep 0.5
xdotool key ctrl+s
wait_for "$plan" || exit 1
mv "$plan" "$out/placed.json"

xdotool click 4
sleep 0.3
xdotool click 4
sleep 0.3
xdotool keyup alt
sleep 0.3
xdotool key ctrl+k
sleep 0.3
xdotool key ctrl+s
wait_for "$plan" || exit 1
xdotool key ctrl+e
wait_for "$export" || exit 1
xwd -root -silent > "$out/screen.xwd" 2>/dev/null || true # for a look when the test fails
exit 0
