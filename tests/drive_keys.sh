#!/usr/bin/env bash
# Drives `aif view --drive` with synthetic key events (xdotool's XTEST) inside an X server that
# xvfb-run started: seven presses, then a key held for a second, then Esc.
#   tests/drive_keys.sh AIF OUT
set -euo pipefail
aif=$1 out=$2
"$aif" view --drive --out "$out" --width 800 --height 600 --set task.max_steps=400 &
pid=$!
window=$(timeout 30 xdotool search --sync --name "aif view" | head -1)
xdotool windowfocus --sync "$window"
sleep 1
for key in w w w a a d x; do
  xdotool key "$key"
  sleep 0.2
done
xdotool keydown q
sleep 1
xdotool keyup q
sleep 0.5
xdotool key Escape
wait "$pid"
