#!/usr/bin/env bash
# rawlogviewer_test.sh TFSERVO_RUN SOURCE_DIR OUT_DIR
# Records a 50-frame tfservo rawlog, opens it in MRPT's RawLogViewer under
# Xvfb and takes two screenshots: the viewer as the file loads
# (OUT_DIR/rawlogviewer.png: tree of observations, rawlog comment, dataset
# statistics) and with the first camera image selected
# (OUT_DIR/rawlogviewer-image.png). Reads the viewer's statistics and load
# message back through the clipboard. Fails if the viewer died, printed or
# showed a load error, loaded fewer observations than recorded, or if a
# screenshot is blank.
set -euo pipefail
run_exe=$1 src=$2 out=$3
. "$(dirname "$0")/screenshot_checks.sh"

require_tools RawLogViewer xvfb-run xdotool xclip import identify

work=$out/work
rm -rf "$work" && mkdir -p "$work/home/.RawLogViewer"
rm -f "$out"/rawlogviewer*.png

"$run_exe" "$src/ini/paper/table1_thresholds.ini" --out "$work/run" --quiet \
  --set experiment.max_frames=50
rawlog=$work/run/table1_thresholds.rawlog
test -s "$rawlog" || { echo "FAIL: no rawlog $rawlog"; exit 1; }

# A private HOME: RawLogViewer keeps its settings in ~/.RawLogViewer/; no
# "tip of the day" dialog over the main window.
printf '[tips]\nshow=false\n' > "$work/home/.RawLogViewer/config.cfg"

cat > "$work/drive.sh" <<'DRIVE'
set -u
. "$VIEWER_CHECKS"
rawlog=$1 work=$2 out=$3
RawLogViewer "$rawlog" > "$work/viewer.log" 2>&1 &
pid=$!
alive() { kill -0 "$pid" 2>/dev/null || { echo "FAIL: RawLogViewer exited"; exit 1; }; }
# The text of the viewer's text control under (x, y), through the clipboard,
# into $3; retried with longer waits until it holds the pattern $4 (a loaded
# or busy machine makes the viewer and the clipboard slow to answer).
copy_text() {
  for attempt in 1 2 3 4 5 6 7 8 9 10; do
    xdotool mousemove "$1" "$2" click 1; sleep 0.5
    xdotool key ctrl+a; xdotool key ctrl+c; sleep "0.$attempt"
    xclip -selection clipboard -o > "$3" 2>&1 || true
    grep -q -E "$4" "$3" && return 0
    sleep "$attempt"
  done
  return 0  # the checks below say what is missing
}
# No window manager under Xvfb: place and size the main window ourselves;
# the coordinates below are those of this 1280x1024 layout.
win=$(timeout 60 xdotool search --sync --onlyvisible --pid "$pid" | head -1)
[ -n "$win" ] || { echo "FAIL: no RawLogViewer window"; kill "$pid"; exit 1; }
place_window "$win"
sleep 5
alive
xdotool getwindowname "$win" > "$work/window-title.txt"
import -window root "$out/rawlogviewer.png"
# The viewer's own account of the load: "Dataset statistics & info", then
# the "End of load message" tab.
copy_text 627 680 "$out/viewer-statistics.txt" "^Rawlog entries"
xdotool mousemove 682 554 click 1; sleep 1
copy_text 627 680 "$out/viewer-load-message.txt" "[Ll]oad|EOF|Message"
# Select the first observation of the tree, the camera image of frame 0.
xdotool mousemove 120 122 click 1
sleep 2
import -window root "$out/rawlogviewer-image.png"
alive
kill "$pid"
wait "$pid" 2>/dev/null
exit 0
DRIVE

HOME=$work/home VIEWER_CHECKS=$(dirname "$0")/screenshot_checks.sh xvfb-run -a -s "-screen 0 1280x1024x24" \
  bash "$work/drive.sh" "$rawlog" "$work" "$out"

expect_clean_log "$work/viewer.log" "RawLogViewer loading $rawlog"
# The viewer reads a rawlog until its stream ends: the one exception its
# load message may hold is that end of file.
echo "--- RawLogViewer load message"
cat "$out/viewer-load-message.txt"
echo "---"
if grep -i -q 'not registered' "$out/viewer-load-message.txt" ||
   grep '^Message:' "$out/viewer-load-message.txt" | grep -v -q 'Cannot read object due to EOF'; then
  echo "FAIL: RawLogViewer did not load $rawlog to its end"
  exit 1
fi
# Every observation loaded: 7 per frame (frames from the run's summary.json),
# the rawlog comment apart; every class and sensor label there.
frames=$(sed -n 's/^ *"frames": *\([0-9]*\).*/\1/p' "$work/run/summary.json")
echo "--- RawLogViewer statistics"
cat "$out/viewer-statistics.txt"
echo "---"
grep -E -q "^Rawlog entries +: $((7 * frames))\$" "$out/viewer-statistics.txt" ||
  { echo "FAIL: the viewer did not load $((7 * frames)) entries ($frames frames)"; exit 1; }
for name in mrpt::obs::CObservationImage mrpt::obs::CObservationRobotPose \
            mrpt::obs::CObservationRawDAQ CAMERA CAMERA_POSE JOINT_Q JOINT_DQ \
            FEATURES FEATURE_ERROR COST; do
  grep -q " $name :" "$out/viewer-statistics.txt" ||
    { echo "FAIL: $name not in the viewer's statistics"; exit 1; }
done
grep -q "RawlogViewer" "$work/window-title.txt" ||
  { echo "FAIL: window title $(cat "$work/window-title.txt")"; exit 1; }

for png in "$out/rawlogviewer.png" "$out/rawlogviewer-image.png"; do
  expect_not_blank "$png" 256 0.05
done
echo "PASS: screenshots in $out"
