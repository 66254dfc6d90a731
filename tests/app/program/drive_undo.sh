#!/usr/bin/env bash
# Drives the viewer with real X events (run under a virtual display): with the
# current plate placed from the command line, three edits (two wheel notches
# with Alt held, Keep with Ctrl+K, an Alt+click that places the next plate),
# then three undos (Ctrl+Z, Ctrl+Z, the Undo button) and three redos
# (Ctrl+Shift+Z, Ctrl+Y, the Redo button). The plan is saved (Ctrl+S) before
# the edits and after each step, as OUT_DIR/<step>.json; every wait is bounded.
# usage: drive_undo.sh VIEWER MESH CENTER WIDTHxHEIGHT CLICK_X CLICK_Y UNDO_X UNDO_Y REDO_X REDO_Y PLAN OUT_DIR
set -u
viewer=$1 mesh=$2 center=$3 size=$4 x=$5 y=$6 undo_x=$7 undo_y=$8 redo_x=$9 redo_y=${10} plan=${11} out=${12}

source "$(dirname "$0")/viewer_session.sh"
start_viewer "$viewer" "$mesh" --plate M-4138 --center "$center" --angle 0 --size "$size" --view coronal

rm -f "$plan"
save_as start

xdotool mousemove --window "$window" "$x" "$y"
sleep 0.3
turn_plate 2 # two notches in a burst: one step
save_as turned

xdotool key ctrl+k
save_as kept

alt_click
save_as placed

xdotool key ctrl+z
save_as undo1
xdotool key ctrl+z
save_as undo2
xdotool mousemove --window "$window" "$undo_x" "$undo_y" click 1
save_as undo3

xdotool key ctrl+shift+z
save_as redo1
xdotool key ctrl+y
save_as redo2
xdotool mousemove --window "$window" "$redo_x" "$redo_y" click 1
save_as redo3
exit 0
