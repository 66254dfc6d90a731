#!/usr/bin/env bash
# Drives the viewer with real X events (run under a virtual display) on a CT
# volume: the Fracture tool (its button at TOOL_X, TOOL_Y) on, a fracture line
# drawn through the three window pixels LINE ("x y x y x y"): two Alt+clicks, one
# at STRAY taken back with Backspace, a value typed into the text field at
# FIELD and ended with Enter (the field's Enter: the line stays open), and an
# Alt+double-click on the third that adds it and ends the line; the tool off; an Alt+click at NEAR places the plate across the line, the Add
# parallel plate button (at PARALLEL) places the second one; then three undos
# (Ctrl+Z) and three redos (Ctrl+Y). The plan is saved (Ctrl+S) after the line,
# after each placement and after every undo and redo, as OUT_DIR/<step>.json;
# every wait is bounded.
# usage: drive_fracture.sh VIEWER VOLUME ISO WIDTHxHEIGHT TOOL_X TOOL_Y LINE STRAY_X STRAY_Y FIELD_X FIELD_Y NEAR_X NEAR_Y PARALLEL_X PARALLEL_Y PLAN OUT_DIR
set -u
viewer=$1 volume=$2 iso=$3 size=$4 tool_x=$5 tool_y=$6 line=$7 stray_x=$8 stray_y=$9 field_x=${10} field_y=${11}
near_x=${12} near_y=${13} parallel_x=${14} parallel_y=${15} plan=${16} out=${17}
read -r x1 y1 x2 y2 x3 y3 <<< "$line"

source "$(dirname "$0")/viewer_session.sh"
start_viewer "$viewer" "$volume" --iso "$iso" --plate M-4138 --size "$size" --view coronal

rm -f "$plan"
click_at "$tool_x" "$tool_y"
for point in "$x1 $y1" "$x2 $y2" "$stray_x $stray_y"; do
  # shellcheck disable=SC2086 # two numbers
  xdotool mousemove --window "$window" $point
  sleep 0.2
  alt_click
done
press BackSpace
click_at "$field_x" "$field_y"
press ctrl a
xdotool type --delay 100 5
press Return
xdotool mousemove --window "$window" "$x3" "$y3"
sleep 0.2
alt_double_click
save_as drawn
click_at "$tool_x" "$tool_y"

xdotool mousemove --window "$window" "$near_x" "$near_y"
sleep 0.2
alt_click
save_as across
click_at "$parallel_x" "$parallel_y"
save_as parallel

for step in 1 2 3; do
  xdotool key ctrl+z
  save_as "undo$step"
done
for step in 1 2 3; do
  xdotool key ctrl+y
  save_as "redo$step"
done
exit 0
