#!/usr/bin/env bash
# Drives the viewer with real X events (run under a virtual display) on a bone
# with a gap through it, in the coronal view: an Alt+click at the window pixel
# GAP places the plate (saved as OUT_DIR/placed.json); the Fracture tool (its
# button at TOOL_X, TOOL_Y) on, a line drawn through the three pixels LINE ("x y
# x y x y") and ended with Enter (drawn.json); the tool off, an Alt+click at
# BESIDE places the plate across the line (across.json); an Alt+click at EMPTY,
# where no bone is, changes nothing (empty.json). Every wait is bounded.
# usage: drive_gap_pick.sh VIEWER MESH WIDTHxHEIGHT GAP_X GAP_Y TOOL_X TOOL_Y LINE BESIDE_X BESIDE_Y EMPTY_X EMPTY_Y PLAN OUT_DIR
set -u
viewer=$1 mesh=$2 size=$3 gap_x=$4 gap_y=$5 tool_x=$6 tool_y=$7 line=$8 beside_x=$9 beside_y=${10}
empty_x=${11} empty_y=${12} plan=${13} out=${14}

source "$(dirname "$0")/viewer_session.sh"
start_viewer "$viewer" "$mesh" --plate M-4320 --size "$size" --view coronal

rm -f "$plan"
xdotool mousemove --window "$window" "$gap_x" "$gap_y"
sleep 0.2
alt_click
save_as placed

click_at "$tool_x" "$tool_y"
# shellcheck disable=SC2086 # six numbers
draw_line $line
save_as drawn
click_at "$tool_x" "$tool_y"

xdotool mousemove --window "$window" "$beside_x" "$beside_y"
sleep 0.2
alt_click
save_as across

xdotool mousemove --window "$window" "$empty_x" "$empty_y"
sleep 0.2
alt_click
save_as empty
exit 0
