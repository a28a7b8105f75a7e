#!/usr/bin/env bash
# sceneviewer_test.sh TFSERVO_RUN SOURCE_DIR OUT_DIR
# Records the paper's Table 1 run (thresholds, exact projection), opens its
# <name>.3Dscene in MRPT's SceneViewer3D under Xvfb and takes a screenshot
# (OUT_DIR/sceneviewer.png). Fails if the viewer died or printed an error,
# if the screenshot is blank, or if the scene's colours are missing from it:
# the activation box (orange), the start and end frustums (blue, red).
set -euo pipefail
run_exe=$1 src=$2 out=$3
. "$(dirname "$0")/screenshot_checks.sh"

require_tools SceneViewer3D xvfb-run xdotool import identify convert

work=$out/sceneviewer-work
rm -rf "$work" && mkdir -p "$work/home"
rm -f "$out/sceneviewer.png"

"$run_exe" "$src/ini/paper/table1_thresholds.ini" --out "$work/run" --quiet \
  --set features.source=projection
scene=$work/run/table1_thresholds.3Dscene
test -s "$scene" || { echo "FAIL: no scene $scene"; exit 1; }

cat > "$work/drive.sh" <<'DRIVE'
set -u
. "$VIEWER_CHECKS"
scene=$1 work=$2 out=$3
SceneViewer3D "$scene" > "$work/viewer.log" 2>&1 &
pid=$!
win=$(timeout 60 xdotool search --sync --onlyvisible --pid "$pid" | head -1)
[ -n "$win" ] || { echo "FAIL: no SceneViewer3D window"; kill "$pid"; exit 1; }
# No window manager under Xvfb: place and size the window ourselves.
place_window "$win"
sleep 6
kill -0 "$pid" 2>/dev/null || { echo "FAIL: SceneViewer3D exited"; exit 1; }
import -window root "$out/sceneviewer.png"
kill "$pid"
wait "$pid" 2>/dev/null
exit 0
DRIVE

HOME=$work/home VIEWER_CHECKS=$(dirname "$0")/screenshot_checks.sh xvfb-run -a -s "-screen 0 1280x1024x24" \
  bash "$work/drive.sh" "$scene" "$work" "$out"

expect_clean_log "$work/viewer.log" "SceneViewer3D loading $scene"
png=$out/sceneviewer.png
expect_not_blank "$png" 64 0.02
# The colours of the scene (RunScene.cpp).
expect_colour "$png" "rgb(255,150,0)" activation_box 0.0001
expect_colour "$png" "rgb(0,120,255)" camera_start 0.0001
expect_colour "$png" "rgb(255,40,40)" camera_end 0.0001
echo "PASS: screenshot in $png"
