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
type_into_slider "$x" "$y" "$value" # Return: the field lets go of the keyboard, so Ctrl+S reaches the viewer
sleep 1.5    # the surface at the new threshold is built and the plates moved
xdotool key ctrl+s
wait_until "$plan" test -s "$plan" || exit 1
exit 0
