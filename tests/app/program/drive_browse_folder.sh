#!/usr/bin/env bash
# Drives the viewer with real X events (run under a virtual display): with a
# plan open, clicks the Open field's browse button, empties the file name and
# clicks the browser's Open folder button; the viewer's log then holds what
# opening that folder said; every wait is bounded.
# usage: drive_browse_folder.sh VIEWER PLAN WIDTHxHEIGHT BROWSE_X BROWSE_Y NAME_X NAME_Y OPEN_X OPEN_Y OUT_DIR
set -u
viewer=$1 plan=$2 size=$3 browse_x=$4 browse_y=$5 name_x=$6 name_y=$7 open_x=$8 open_y=$9 out=${10}

source "$(dirname "$0")/viewer_session.sh"
start_viewer "$viewer" "$plan" --size "$size"

xdotool mousemove --window "$window" "$browse_x" "$browse_y" click 1
sleep 1
xdotool mousemove --window "$window" "$name_x" "$name_y" click 1
sleep 0.3
press ctrl a
sleep 0.2
press BackSpace
sleep 0.3
xdotool mousemove --window "$window" "$open_x" "$open_y" click 1
wait_until "a message in the viewer's log" grep -q "cannot read" "$out/viewer.log" || exit 1
exit 0
