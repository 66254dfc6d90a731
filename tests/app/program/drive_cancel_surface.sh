#!/usr/bin/env bash
# Drives the viewer with real X events (run under a virtual display): opens a
# plan on a CT volume, types a new threshold into the panel's Bone threshold
# slider (as drive_threshold.sh), and while that surface is built clicks the
# status line's Cancel; then waits as long as the surface would take and
# saves the plan (Ctrl+S writes the plan it opened); every wait is bounded.
# usage: drive_cancel_surface.sh VIEWER PLAN WIDTHxHEIGHT SLIDER_X SLIDER_Y VALUE CANCEL_X CANCEL_Y OUT_DIR
set -u
viewer=$1 plan=$2 size=$3 x=$4 y=$5 value=$6 cancel_x=$7 cancel_y=$8 out=$9

source "$(dirname "$0")/viewer_session.sh"
start_viewer "$viewer" "$plan" --size "$size"

mv "$plan" "$out/opened.json"
type_into_slider "$x" "$y" "$value" # the surface at the new threshold starts, its bar and Cancel in the status line
xdotool mousemove --window "$window" "$cancel_x" "$cancel_y"
sleep 0.3
xwd -root -silent > "$out/building.xwd" 2>/dev/null # the bar, for a look (re-measure Cancel on it)
xdotool click 1
sleep 8 # longer than the surface would have taken
xdotool key ctrl+s
wait_until "$plan" test -s "$plan" || exit 1
exit 0
