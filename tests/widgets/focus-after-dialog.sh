#!/usr/bin/env bash
# The editor in a real X window (Xvfb, no window manager), driven by xdotool as a user drives it:
# an edit by keyboard (Ctrl+B balances a grasp opened unbalanced), Ctrl+O (which asks about the
# unsaved change first) cancelled with Escape, then Ctrl+Z must undo the edit without a click first. The window title's
# modified mark says whether it did.
# usage: focus-after-dialog.sh EDITOR PROJECT
set -euo pipefail
editor=$1
project=$2
for tool in xvfb-run xdotool python3; do
  command -v "$tool" >/dev/null || { echo "FAIL: $tool is needed (bash .ci/install-deps installs it)"; exit 1; }
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
python3 - "$project" "$work/unbalanced.grasp.json" <<'PY'
import json, sys
g = json.load(open(sys.argv[1]))
g["object"]["mass"] = 0.1  # 100 g: the file's forces no longer carry the load
json.dump(g, open(sys.argv[2], "w"), indent=1)
PY
export XDG_CONFIG_HOME="$work/config" XDG_DATA_HOME="$work/data" XDG_RUNTIME_DIR="$work/run"
mkdir -p "$XDG_CONFIG_HOME" "$XDG_DATA_HOME" "$XDG_RUNTIME_DIR"
chmod 700 "$XDG_RUNTIME_DIR"
export EDITOR_BIN="$editor" GRASP="$work/unbalanced.grasp.json"
xvfb-run -a -s "-screen 0 1280x800x24" bash -c '
  set -u
  "$EDITOR_BIN" "$GRASP" >/dev/null 2>&1 &
  pid=$!
  trap "kill $pid 2>/dev/null" EXIT
  title() { xdotool getwindowname "$win"; }
  # Waits up to 10 s for the title to show (1) or not show (0) the modified mark.
  modified() {
    for _ in $(seq 1 40); do
      case "$(title)" in *"*"*) now=1 ;; *) now=0 ;; esac
      [ "$now" = "$1" ] && return 0
      sleep 0.25
    done
    return 1
  }
  win=$(timeout 30 xdotool search --sync --name "unbalanced" | head -1)
  [ -n "$win" ] || { echo "FAIL: the editor window did not appear"; exit 1; }
  sleep 2
  xdotool mousemove 600 650 click 1
  sleep 0.5
  xdotool key ctrl+b
  modified 1 || { echo "FAIL: Ctrl+B made no edit (title: $(title))"; exit 1; }
  xdotool key ctrl+o
  dialog=$(timeout 15 xdotool search --sync --name "Unsaved changes|Open grasp" | head -1)
  [ -n "$dialog" ] || { echo "FAIL: Ctrl+O opened no dialog"; exit 1; }
  sleep 1
  xdotool key Escape
  for _ in $(seq 1 40); do
    [ -z "$(xdotool search --onlyvisible --name "Unsaved changes|Open grasp" 2>/dev/null)" ] && break
    sleep 0.25
  done
  [ -z "$(xdotool search --onlyvisible --name "Unsaved changes|Open grasp" 2>/dev/null)" ] ||
    { echo "FAIL: Escape did not close the dialog"; exit 1; }
  sleep 0.5
  xdotool key ctrl+z
  modified 0 || { echo "FAIL: Ctrl+Z after the dialog did nothing: the window still reads \"$(title)\""; exit 1; }
  echo "Ctrl+B, Ctrl+O and Escape, Ctrl+Z: the edit was undone (title: $(title))"
'
