#!/usr/bin/env bash
# Drives the viewer with real X events (run under a virtual display): with the
# current plate placed from the command line, the plan is saved (Ctrl+S) as
# OUT_DIR/before.json, G (Centre on gap) slides the plate, the plan is saved as
# OUT_DIR/centred.json, Ctrl+Z undoes the slide and the plan is saved as
# OUT_DIR/undone.json, and the panel's Centre on gap button (at BUTTON_X,
# BUTTON_Y) slides it again: OUT_DIR/clicked.json; every wait is bounded.
# usage: drive_centre_on_gap.sh VIEWER MESH PLATE CENTER WIDTHxHEIGHT BUTTON_X BUTTON_Y PLAN OUT_DIR
set -u
viewer=$1 mesh=$2 plate=$3 center=$4 size=$5 button_x=$6 button_y=$7 plan=$8 out=$9

source "$(dirname "$0")/viewer_session.sh"
start_viewer "$viewer" "$mesh" --plate "$plate" --center "$center" --angle 0 --size "$size" --view axial

rm -f "$plan"
save_as before
press g
save_as centred
xdotool key ctrl+z
save_as undone
xdotool mousemove --window "$window" "$button_x" "$button_y" click 1
save_as clicked
exit 0
