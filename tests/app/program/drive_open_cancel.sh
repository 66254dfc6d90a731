#!/usr/bin/env bash
# Drives the viewer with real X events (run under a virtual display): with a
# plan open, types another CT volume into the panel's Open field and clicks
# Open; Esc cancels its threshold window and Ctrl+S saves the plan (copied to
# after_cancel.json). Then Open again, Enter opens that volume, and Ctrl+S saves
# the new plan beside it; every wait is bounded.
# usage: drive_open_cancel.sh VIEWER PLAN WIDTHxHEIGHT FIELD_X FIELD_Y BUTTON_X BUTTON_Y VOLUME NEW_PLAN OUT_DIR
set -u
viewer=$1 plan=$2 size=$3 field_x=$4 field_y=$5 button_x=$6 button_y=$7 volume=$8 new_plan=$9 out=${10}

source "$(dirname "$0")/viewer_session.sh"
start_viewer "$viewer" "$plan" --size "$size"

open_volume() {
  xdotool mousemove --window "$window" "$field_x" "$field_y" click 1
  sleep 0.3
  press ctrl a
  sleep 0.2
  xdotool type --delay 20 "$volume"
  sleep 0.3
  xdotool mousemove --window "$window" "$button_x" "$button_y" click 1
  sleep 1.5 # the volume is read and its preview shown
}

mv "$plan" "$out/opened.json"
open_volume
press Escape
sleep 0.5
xdotool key ctrl+s
wait_until "$plan" test -s "$plan" || exit 1
mv "$plan" "$out/after_cancel.json"

open_volume
press Return
sleep 1
xdotool key ctrl+s
wait_until "$new_plan" test -s "$new_plan" || exit 1
exit 0
