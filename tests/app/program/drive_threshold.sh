#!/usr/bin/env bash
# Drives the viewer with real X events (run under a virtual display): opens a
# plan on a CT volume, Ctrl+clicks the panel's Bone threshold slider at a window
# pixel, types a new threshold, waits for the surface and saves the plan (Ctrl+S
# writes the plan it opened); every wait is bounded.
# usage: drive_threshold.sh VIEWER PLAN WIDTHxHEIGHT SLIDER_X SLIDER_Y VALUE OUT_DIR
set -u
viewer=$1 plan=$2 size=$3 x=$4 y=$5 value=$6 out=$7

source "$(dirname "$0")/viewer_session.sh"
start_viewer "$viewer" "$plan" --size "$size"

mv "$plan" "$out/opened.json"
xdotool mousemove --window "$window" "$x" "$y"
sleep 0.3
xdotool keydown ctrl click 1 keyup ctrl # Ctrl+click: the slider takes a typed value
sleep 0.3
xdotool key ctrl+a
sleep 0.3
xdotool type --delay 100 "$value"
sleep 0.3
# Return makes the field let go of the keyboard, so Ctrl+S reaches the viewer;
# on a busy machine a key can land while the field is still taking the text, so
# both are sent again until the plan is there.
for _ in 1 2 3; do
  xdotool key Return
  sleep 1 # the surface at the new threshold is built and the plates moved
  xdotool key ctrl+s
  wait_tenths=30 wait_until "$plan" test -s "$plan" 2>/dev/null && exit 0
done
echo "the plan was not saved after three tries" >&2
exit 1
