#!/usr/bin/env bash
# Drives the viewer with real X events (run under a virtual display): with an
# unsaved plate placed from the command line, the panel's Open plan button
# (the plan field holds another plan) asks first: Cancel, then Ctrl+E exports
# the plates (the unsaved one still); Open plan again, Open without saving, and
# Ctrl+S saves the plan now open; every wait is bounded.
# usage: drive_open_prompt.sh VIEWER MESH CENTER WIDTHxHEIGHT OPEN_X OPEN_Y CANCEL_X CANCEL_Y DISCARD_X DISCARD_Y PLAN EXPORT OUT_DIR
set -u
viewer=$1 mesh=$2 center=$3 size=$4 open_x=$5 open_y=$6 cancel_x=$7 cancel_y=$8 discard_x=$9 discard_y=${10}
plan=${11} export=${12} out=${13}

source "$(dirname "$0")/viewer_session.sh"
start_viewer "$viewer" "$mesh" --plate M-4138 --center "$center" --size "$size" --view coronal

rm -f "$export"
xdotool mousemove --window "$window" "$open_x" "$open_y" click 1
sleep 1
xdotool mousemove --window "$window" "$cancel_x" "$cancel_y" click 1
sleep 0.5
xdotool key ctrl+e
wait_until "$export" test -s "$export" || exit 1

cp "$plan" "$out/other.json"
xdotool mousemove --window "$window" "$open_x" "$open_y" click 1
sleep 1
xdotool mousemove --window "$window" "$discard_x" "$discard_y" click 1
sleep 1
rm -f "$plan"
xdotool key ctrl+s
wait_until "$plan" test -s "$plan" || exit 1
exit 0
