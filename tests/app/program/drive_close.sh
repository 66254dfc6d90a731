#!/usr/bin/env bash
# Drives the viewer with real X events (run under a virtual display): the
# current plate is placed from the command line (an unsaved plan), the window
# is asked to close as a window manager would; the viewer must still run (it
# asks), then a click at a window pixel answers and the viewer must exit;
# every wait is bounded.
# usage: drive_close.sh VIEWER WM_CLOSE MESH CENTER WIDTHxHEIGHT BUTTON_X BUTTON_Y OUT_DIR
set -u
viewer=$1 wm_close=$2 mesh=$3 center=$4 size=$5 x=$6 y=$7 out=$8

source "$(dirname "$0")/viewer_session.sh"
start_viewer "$viewer" "$mesh" --plate M-4138 --center "$center" --size "$size"

"$wm_close" "$window" || exit 1
sleep 1
kill -0 "$pid" 2>/dev/null || { echo "the viewer closed without asking" >&2; exit 1; }
xdotool mousemove --window "$window" "$x" "$y" click 1
wait_for_exit || exit 1
exit 0
