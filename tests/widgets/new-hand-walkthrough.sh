#!/usr/bin/env bash
# Issue 32's acceptance, tried as a new user would: the editor in a real X window (Xvfb, no window
# manager) driven by xdotool. For each of three grasps: File > New Hand (Ctrl+Shift+N), at most 5
# edits in the dialog (each a field changed by keyboard, counted below), OK, Save As; then the
# saved file is analysed by the CLI: stable, grasp_valid true, force-closed.
# usage: new-hand-walkthrough.sh EDITOR CLI [SCREENSHOT_DIR]
set -euo pipefail
editor=$1
cli=$2
shots=${3:-}
for tool in xvfb-run xdotool python3; do
  command -v "$tool" >/dev/null || { echo "FAIL: $tool is needed (bash .ci/install-deps installs it)"; exit 1; }
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export XDG_CONFIG_HOME="$work/config" XDG_DATA_HOME="$work/data" XDG_RUNTIME_DIR="$work/run"
mkdir -p "$XDG_CONFIG_HOME" "$XDG_DATA_HOME" "$XDG_RUNTIME_DIR"
chmod 700 "$XDG_RUNTIME_DIR"
export EDITOR_BIN="$editor" WORK="$work" SHOTS="$shots"
xvfb-run -a -s "-screen 0 1680x1050x24" bash -c '
  set -u
  "$EDITOR_BIN" >/dev/null 2>&1 &
  pid=$!
  trap "kill $pid 2>/dev/null" EXIT
  win=$(timeout 30 xdotool search --sync --name "Prehensile" | head -1)
  [ -n "$win" ] || { echo "FAIL: the editor window did not appear"; exit 1; }
  sleep 2
  xdotool mousemove 800 600 click 1
  # Waits up to 15 s for a window whose name matches $1 to be visible (or, with "gone", to go).
  waitfor() {
    for _ in $(seq 1 60); do
      if [ "${2:-}" = gone ]; then
        [ -z "$(xdotool search --onlyvisible --name "$1" 2>/dev/null)" ] && return 0
      else
        [ -n "$(xdotool search --onlyvisible --name "$1" 2>/dev/null)" ] && return 0
      fi
      sleep 0.25
    done
    return 1
  }
  edits=0
  # One edit: a mnemonic that focuses a field, then what is typed into it.
  field() { xdotool key "alt+$1"; sleep 0.2; xdotool key ctrl+a; xdotool type --delay 40 "$2"; sleep 0.2; edits=$((edits + 1)); }
  # One edit: a mnemonic that focuses a list, then the first letters of the item.
  choose() { xdotool key "alt+$1"; sleep 0.2; xdotool type --delay 80 "$2"; sleep 0.2; edits=$((edits + 1)); }
  hand() {
    name=$1; shift
    edits=0
    xdotool key ctrl+shift+n
    waitfor "New Hand" || { echo "FAIL: $name: Ctrl+Shift+N opened no New Hand dialog"; exit 1; }
    sleep 1
    "$@"
    xdotool key alt+t # the focus to the Template list: a spin box keeps Return to itself
    sleep 2 # the preview rebuilds once the edits pause
    if [ -n "$SHOTS" ]; then import -window root "$SHOTS/new-hand-$name.png"; fi
    # OK is enabled once the rebuild after the last edit is done: Return until the dialog goes.
    for _ in $(seq 1 30); do
      [ -z "$(xdotool search --onlyvisible --name "New Hand" 2>/dev/null)" ] && break
      xdotool key Return
      sleep 0.5
    done
    waitfor "New Hand" gone || { echo "FAIL: $name: OK did not close the dialog"; exit 1; }
    sleep 1
    xdotool key ctrl+shift+s
    waitfor "Save" || { echo "FAIL: $name: Ctrl+Shift+S opened no save dialog"; exit 1; }
    sleep 1
    xdotool type --delay 20 "$WORK/$name.grasp.json"
    xdotool key Return
    for _ in $(seq 1 40); do [ -f "$WORK/$name.grasp.json" ] && break; sleep 0.25; done
    [ -f "$WORK/$name.grasp.json" ] || { echo "FAIL: $name: nothing was saved"; exit 1; }
    sleep 1
    if [ -n "$SHOTS" ]; then import -window root "$SHOTS/new-hand-$name-grasp.png"; fi
    [ "$edits" -le 5 ] || { echo "FAIL: $name took $edits edits (at most 5)"; exit 1; }
    echo "$name: $edits edits from File > New Hand"
  }
  disc() { :; } # the dialog starts with three fingers at 120 degrees round a 30 mm disc, rolling, mu 0.5
  ellipse() { choose t "Tw"; choose o "E"; field a 20; choose c "Sl"; field r 0; } # sliding, mu 0: frictionless
  square() { choose o "R"; field a 50; field b 5; field p 2; choose c "S"; } # S after Rolling: sticking (mu 0.5)
  hand disc disc
  hand ellipse ellipse
  hand square square
'
for name in disc ellipse square; do
  "$cli" analyze "$work/$name.grasp.json" --format json > "$work/$name.json" ||
    { echo "FAIL: $name: analyze exited $?"; exit 1; }
  python3 - "$name" "$work/$name.json" <<'PY'
import json, sys
name, path = sys.argv[1], sys.argv[2]
a = json.load(open(path))
problems = []
if a["verdict"] != "stable": problems.append("verdict " + a["verdict"])
if a["grasp_valid"] is not True: problems.append("grasp_valid false")
if a["force_closure"]["closed"] is not True: problems.append("not force-closed: " + str(a["force_closure"]["why"]))
if name == "ellipse" and any(c.get("friction", 0) != 0 or c.get("contact_model", "sliding") != "sliding"
                          for c in a.get("contacts", [])):
    problems.append("not frictionless")
if problems:
    print("FAIL: " + name + ": " + "; ".join(problems)); sys.exit(1)
print(name + ": stable, layout-valid, force-closed")
PY
done
