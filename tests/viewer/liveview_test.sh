#!/usr/bin/env bash
# liveview_test.sh TFSERVO_RUN SOURCE_DIR OUT_DIR
# tfservo-run --gui under Xvfb:
# 1. --gui-speed 0, 150 frames: the run ends by itself (max_frames), the
#    window stays; a screenshot of it (OUT_DIR/liveview.png) must not be
#    blank and must show the scene (the orange activation box) and the
#    camera image's overlay (green current, red desired feature); ESC then
#    quits with exit code 0.
# 2. --gui-speed 0.5, up to 1000 frames: ESC in the window during the run
#    ends it with status interrupted and complete outputs (trace.csv has
#    every frame of summary.json, the rawlog and the .3Dscene are there),
#    and no faster than half real time (frames <= wall time * 0.5 / 40 ms + 3:
#    frame 0 is shown at once, the frame whose show() finds the window
#    closed returns without its wait, and the interrupted frame follows it).
set -euo pipefail
run_exe=$1 src=$2 out=$3
. "$(dirname "$0")/screenshot_checks.sh"

require_tools xvfb-run xdotool import identify convert

work=$out/liveview-work
rm -rf "$work" && mkdir -p "$work/home"
rm -f "$out/liveview.png"
ini=$src/ini/paper/table1_thresholds.ini

cat > "$work/drive.sh" <<'DRIVE'
set -u
run_exe=$1 ini=$2 work=$3 out=$4
# The window of a tfservo-run started in the background, placed at (0, 0).
window_of() {
  win=$(timeout 60 xdotool search --sync --onlyvisible --pid "$1" | head -1)
  [ -n "$win" ] || { echo "FAIL: no tfservo-run window"; kill "$1"; exit 1; }
  xdotool windowmove "$win" 0 0
}
# ESC into the window (focused by a click on its 3D view: no window manager
# gives it the focus), then at most 30 s for the process to end.
escape_and_wait() {
  xdotool windowfocus "$win" mousemove 300 300 click 1
  sleep 0.5
  xdotool key Escape
  for _ in $(seq 60); do kill -0 "$1" 2>/dev/null || break; sleep 0.5; done
  kill -0 "$1" 2>/dev/null && { echo "FAIL: tfservo-run still running after ESC"; kill "$1"; exit 1; }
  wait "$1"; echo "exit code $?" >> "$2"
}

"$run_exe" "$ini" --out "$work/fast" --gui --gui-speed 0 \
  --set experiment.max_frames=150 > "$work/fast.log" 2>&1 &
pid=$!
window_of "$pid"
# summary.json is written when the run has ended (its log may sit in a
# pipe buffer until the process exits).
for _ in $(seq 240); do test -s "$work/fast/summary.json" && break; sleep 1; done
test -s "$work/fast/summary.json" || { echo "FAIL: the run did not end"; kill "$pid"; exit 1; }
sleep 3
# The window is 1200x800 (LiveView.cpp) at the top left of the screen.
import -window root -crop 1200x800+0+0 +repage "$out/liveview.png"
escape_and_wait "$pid" "$work/fast.log"

"$run_exe" "$ini" --out "$work/paced" --gui --gui-speed 0.5 \
  --set experiment.max_frames=1000 > "$work/paced.log" 2>&1 &
pid=$!
window_of "$pid"
sleep 4
escape_and_wait "$pid" "$work/paced.log"
exit 0
DRIVE

HOME=$work/home xvfb-run -a -s "-screen 0 1280x1024x24" \
  bash "$work/drive.sh" "$run_exe" "$ini" "$work" "$out"

for run in fast paced; do
  echo "--- tfservo-run --gui ($run)"
  cat "$work/$run.log"
  grep -q "^exit code 0$" "$work/$run.log" || { echo "FAIL: $run run did not exit with 0"; exit 1; }
  dir=$work/$run
  for f in effective.ini trace.csv summary.json table1_thresholds.rawlog table1_thresholds.3Dscene; do
    test -s "$dir/$f" || { echo "FAIL: $run run left no $f"; exit 1; }
  done
  frames=$(sed -n 's/^ *"frames": *\([0-9]*\).*/\1/p' "$dir/summary.json")
  rows=$(($(wc -l < "$dir/trace.csv") - 1))
  [ "$rows" -eq "$frames" ] || { echo "FAIL: $run: trace.csv has $rows rows, summary $frames frames"; exit 1; }
done
grep -q '"status": "max_frames"' "$work/fast/summary.json" ||
  { echo "FAIL: the fast run did not end with max_frames"; exit 1; }
grep -q '"status": "interrupted"' "$work/paced/summary.json" ||
  { echo "FAIL: ESC did not interrupt the paced run"; exit 1; }
frames=$(sed -n 's/^ *"frames": *\([0-9]*\).*/\1/p' "$work/paced/summary.json")
wall=$(sed -n 's/^ *"wall_time_s": *\([0-9.e+-]*\).*/\1/p' "$work/paced/summary.json")
echo "paced run: $frames frames in $wall s wall"
awk "BEGIN{exit !($frames < 1000 && $frames <= $wall * 0.5 / 0.04 + 3)}" ||
  { echo "FAIL: $frames frames in $wall s is faster than half real time"; exit 1; }

png=$out/liveview.png
expect_not_blank "$png" 64 0.02
# The scene (RunScene.cpp) and the overlay of the camera image (Overlay.h).
expect_colour "$png" "rgb(255,150,0)" activation_box 0.0001
expect_colour "$png" "rgb(0,255,0)" overlay_current 0.00002
expect_colour "$png" "rgb(255,0,0)" overlay_desired 0.00002
echo "PASS: screenshot in $png"
