#!/usr/bin/env bash
# Drives the viewer with real X events (run under a virtual display): Alt+click
# at a window pixel, two wheel notches with Alt held, Keep (Ctrl+K), Save plan
# (Ctrl+S) and quick export (Ctrl+E). The plan is saved once after the click
# (copied to placed.json) and once at the end; every wait is bounded.
# usage: drive_viewer.sh VIEWER MESH WIDTHxHEIGHT CLICK_X CLICK_Y PLAN EXPORT OUT_DIR
set -u
viewer=$1 mesh=$2 size=$3 x=$4 y=$5 plan=$6 export=$7 out=$8

source "$(dirname "$0")/viewer_session.sh"
start_viewer "$viewer" "$mesh" --size "$size" --view coronal

rm -f "$plan" "$export"
xdotool mousemove --window "$window" "$x" "$y"
sleep 0.3
xdotool keydown alt
sleep 0.3
xdotool click 1
sleep 0.5
xdotool key ctrl+s
wait_until "$plan" test -s "$plan" || exit 1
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
wait_until "$plan" test -s "$plan" || exit 1
xdotool key ctrl+e
wait_until "$export" test -s "$export" || exit 1
exit 0
