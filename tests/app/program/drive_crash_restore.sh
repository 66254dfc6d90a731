#!/usr/bin/env bash
# Drives the viewer with real X events (run under a virtual display): Alt+click
# places a plate, two wheel notches turn it and Ctrl+K keeps it, which writes
# the autosave at once (copied to OUT_DIR/autosave.json); then the viewer is
# killed (SIGKILL: no chance to save or clean up) and started again on the same
# bone, the restore prompt's Restore button is clicked and Ctrl+S saves the
# plan restored; every wait is bounded.
# usage: drive_crash_restore.sh VIEWER MESH WIDTHxHEIGHT CLICK_X CLICK_Y AUTOSAVE RESTORE_X RESTORE_Y PLAN OUT_DIR
set -u
viewer=$1 mesh=$2 size=$3 x=$4 y=$5 autosave=$6 restore_x=$7 restore_y=$8 plan=$9 out=${10}

source "$(dirname "$0")/viewer_session.sh"
rm -f "$plan" "$autosave"
start_viewer "$viewer" "$mesh" --size "$size" --view coronal

xdotool mousemove --window "$window" "$x" "$y"
sleep 0.3
alt_click
turn_plate 2
xdotool key ctrl+k
wait_until "$autosave" test -s "$autosave" || exit 1
cp "$autosave" "$out/autosave.json"
kill -KILL "$pid"
wait "$pid" 2>/dev/null
[ -s "$autosave" ] || { echo "the autosave did not survive the kill" >&2; exit 1; }
[ -e "$plan" ] && { echo "a plan was saved before the kill" >&2; exit 1; }

start_viewer "$viewer" "$mesh" --size "$size" --view coronal
xdotool mousemove --window "$window" "$restore_x" "$restore_y" click 1
sleep 0.5
xdotool key ctrl+s
wait_until "$plan" test -s "$plan" || exit 1
# The viewer removes the autosave just after the plan is written: the test
# checks that it did, so it is given the moment to (its absence is not waited
# for here as a condition: a viewer that keeps it fails the test's check).
wait_until "the autosave's removal" test ! -e "$autosave" || true
exit 0
