#!/usr/bin/env bash
# The timed scenario of a mandibular midline fracture, driven with real X
# events (run under a virtual display): the Fracture tool (its button at
# TOOL_X, TOOL_Y) on, the line drawn through the window pixels LINE ("x y x y
# ..."), ended with Enter, the tool off; an Alt+click at NEAR places the first
# plate across it, Add parallel plate (at PARALLEL) keeps it and places the
# second, Ctrl+K keeps that, and Ctrl+E exports both to EXPORT (the viewer's
# default export path). Prints the wall time from the viewer's launch to the
# export written.
# usage: drive_fracture_pair.sh VIEWER VOLUME ISO WIDTHxHEIGHT TOOL_X TOOL_Y LINE NEAR_X NEAR_Y PARALLEL_X PARALLEL_Y EXPORT OUT_DIR
# app_viewer_program runs it on a copy of the bundled sample (viewer_fracture_test.cpp
# computes the chin's pixels); by hand, with the sample copied to /tmp/pair/skull.inr:
#   xvfb-run -a -s '-screen 0 1280x900x24' bash tests/app/program/drive_fracture_pair.sh build/platefit \
#     /tmp/pair/skull.inr 2.9 1000x700 265 168 '669 497 669 523 669 549' 677 514 85 331 \
#     /tmp/pair/skull_plates.stl /tmp/pair
set -u
viewer=$1 volume=$2 iso=$3 size=$4 tool_x=$5 tool_y=$6 line=$7 near_x=$8 near_y=$9
parallel_x=${10} parallel_y=${11} exported=${12} out=${13}

source "$(dirname "$0")/viewer_session.sh"
# A run before this one left its autosave beside the volume: the viewer would offer to restore it.
rm -f "$exported" "${volume%.*}_plan.autosave.json"
started=$EPOCHREALTIME
start_viewer "$viewer" "$volume" --iso "$iso" --plate M-4138 --size "$size" --view coronal

click_at "$tool_x" "$tool_y"
# shellcheck disable=SC2086 # the pixels, two numbers a point
draw_line $line
click_at "$tool_x" "$tool_y"
xdotool mousemove --window "$window" "$near_x" "$near_y"
sleep 0.2
alt_click
click_at "$parallel_x" "$parallel_y"
xdotool key ctrl+k
sleep 0.3
xdotool key ctrl+e
wait_until "$exported" test -s "$exported" || exit 1

awk -v from="$started" -v to="$EPOCHREALTIME" 'BEGIN { printf "mandibular pair planned and exported in %.1f s\n", to - from }'
exit 0
