# Sourced by the drive_*.sh scripts: starts the viewer (arguments: its command
# line) in the background, stops it on exit, and waits for its window.
# Defines $pid, $window, wait_until (a bounded wait for a condition), wait_for_exit, save_as, press,
# alt_click, alt_double_click, turn_plate, draw_line and click_at; the caller sets $out, the folder for the viewer's log.
start_viewer() {
  "$@" > "$out/viewer.log" 2>&1 &
  pid=$!
  # The whole virtual screen is kept in $out/screen.xwd for a look when a step failed.
  trap 'status=$?; [ $status -ne 0 ] && xwd -root -silent > "$out/screen.xwd" 2>/dev/null
        kill "$pid" 2>/dev/null; wait "$pid" 2>/dev/null' EXIT
  window=$(timeout 15 xdotool search --sync --onlyvisible --name '^platefit$' | head -n 1)
  [ -n "$window" ] || { echo "no platefit window appeared" >&2; exit 1; }
  sleep 1.5 # the bone is loaded and the first frames drawn
}

# wait_until DESCRIPTION COMMAND...: up to 10 s (or $wait_tenths tenths) for COMMAND to succeed.
wait_until() {
  local what=$1
  shift
  for _ in $(seq "${wait_tenths:-100}"); do
    "$@" && return 0
    kill -0 "$pid" 2>/dev/null || { echo "the viewer exited early" >&2; return 1; }
    sleep 0.1
  done
  echo "timed out waiting for $what" >&2
  return 1
}

# wait_for_exit: up to 10 s for the viewer to end (here, ending is the point:
# wait_until would take it for a failure when it ends between two looks).
wait_for_exit() {
  for _ in $(seq 100); do
    kill -0 "$pid" 2>/dev/null || return 0
    sleep 0.1
  done
  echo "timed out waiting for the viewer to exit" >&2
  return 1
}

# save_as NAME: Ctrl+S, and the plan (the caller's $plan, where the viewer
# saves) kept as $out/NAME.json.
save_as() {
  sleep 0.3
  xdotool key ctrl+s
  wait_until "$plan" test -s "$plan" || exit 1
  mv "$plan" "$out/$1.json"
}

# press [MODIFIER...] KEY: the keys held down for a few frames. ImGui 1.86 (Debian 12)
# samples key state once per frame, so a press and release within one frame
# (what `xdotool key` sends) can be missed by its text fields.
press() {
  local key
  for key in "$@"; do xdotool keydown "$key"; done
  sleep 0.25
  for ((i = $#; i >= 1; i--)); do xdotool keyup "${!i}"; done
}

# alt_click: a click with Alt held (pick mode) where the pointer is.
alt_click() {
  xdotool keydown alt
  sleep 0.3
  xdotool click 1
  sleep 0.3
  xdotool keyup alt
  sleep 0.3
}

# alt_double_click: a double-click with Alt held where the pointer is.
alt_double_click() {
  xdotool keydown alt
  sleep 0.3
  xdotool click --repeat 2 --delay 150 1
  sleep 0.3
  xdotool keyup alt
  sleep 0.3
}

# turn_plate N: N wheel notches with Alt held where the pointer is, 0.3 s
# apart (one burst: one undo step); the current plate turns N wheel steps.
turn_plate() {
  xdotool keydown alt
  sleep 0.3
  for _ in $(seq "$1"); do
    xdotool click 4
    sleep 0.3
  done
  xdotool keyup alt
  sleep 0.3
}

# draw_line X Y [X Y ...]: with the Fracture tool on, an Alt+click at each
# window pixel in turn (a point of the line each), then Enter ends the line.
draw_line() {
  while [ $# -ge 2 ]; do
    xdotool mousemove --window "$window" "$1" "$2"
    sleep 0.2
    alt_click
    shift 2
  done
  press Return
}

# click_at X Y: a plain click at a window pixel (a panel button).
click_at() {
  xdotool mousemove --window "$window" "$1" "$2" click 1
  sleep 0.3
}

# type_into_slider X Y VALUE: Ctrl+click the slider at a window pixel (it then
# takes a typed value; Ctrl held over frames, see press), type VALUE over what
# it holds, and press Return.
type_into_slider() {
  xdotool mousemove --window "$window" "$1" "$2"
  sleep 0.3
  xdotool keydown ctrl
  sleep 0.25
  xdotool click 1
  sleep 0.25
  xdotool keyup ctrl
  sleep 0.3
  press ctrl a
  sleep 0.2
  xdotool type --delay 100 -- "$3"
  sleep 0.2
  press Return
}
