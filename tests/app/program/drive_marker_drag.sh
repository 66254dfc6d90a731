#!/usr/bin/env bash
# Drives the viewer with real X events (run under a virtual display): the
# current plate (M-4322, or PLATE) is placed from the command line (at angle
# 0), then with Alt held the left button drags the marker at one window pixel
# (a baseline marker, or a shaped plate's arm end) to another in small steps,
# and Ctrl+S saves the plan; every wait is bounded.
# usage: drive_marker_drag.sh VIEWER MESH CENTER WIDTHxHEIGHT FROM_X FROM_Y TO_X TO_Y PLAN OUT_DIR [PLATE]
set -u
viewer=$1 mesh=$2 center=$3 size=$4 from_x=$5 from_y=$6 to_x=$7 to_y=$8 plan=$9 out=${10} plate=${11:-M-4322}

source "$(dirname "$0")/viewer_session.sh"
start_viewer "$viewer" "$mesh" --plate "$plate" --center "$center" --angle 0 --size "$size" --view coronal

rm -f "$plan"
xdotool mousemove --window "$window" "$from_x" "$from_y"
sleep 0.3
xdotool keydown alt
sleep 0.3
xdotool mousedown 1
sleep 0.3
for i in 1 2 3 4 5; do # the marker follows the cursor frame by frame
  xdotool mousemove --window "$window" $((from_x + (to_x - from_x) * i / 5)) $((from_y + (to_y - from_y) * i / 5))
  sleep 0.2
done
xdotool mouseup 1
sleep 0.3
xdotool keyup alt
sleep 0.3
xdotool key ctrl+s
wait_until "$plan" test -s "$plan" || exit 1
exit 0
