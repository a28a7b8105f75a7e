#!/usr/bin/env bash
# display_retry_test.sh TFSERVO_RUN SOURCE_DIR OUT_DIR
# tfservo-run --gui asks an X server that does not answer yet again, for
# about 2 s (LiveView::kDisplayWait_s), as X clients started by scripts must
# (`timeout 120 xvfb-run -a tfservo-run X.ini --gui` met a server not yet
# listening: exit 2, "does not open"):
# 1. an Xvfb started 0.5 s after the command is taken: --print-config, which
#    checks the display first and opens no window, exits 0;
# 2. a display where no server ever answers is refused after about 2 s:
#    exit 2, one line on stderr.
set -euo pipefail
run_exe=$1 src=$2 out=$3
. "$(dirname "$0")/screenshot_checks.sh"

require_tools Xvfb
work=$out/display-retry-work
rm -rf "$work" && mkdir -p "$work"
ini=$src/ini/paper/table1_thresholds.ini

# A display number no server holds (its lock and socket absent).
free_display() {
  local n
  for n in $(seq 150 250); do
    [ -e "/tmp/.X$n-lock" ] || [ -e "/tmp/.X11-unix/X$n" ] || { echo "$n"; return; }
  done
  echo "FAIL: no free display number in 150..250" >&2; exit 1
}

n=$(free_display)
(sleep 0.5; exec Xvfb ":$n" -screen 0 640x480x24 -nolisten tcp) > "$work/xvfb.log" 2>&1 &
server=$!
trap 'kill "$server" 2>/dev/null || true; wait "$server" 2>/dev/null || true' EXIT
code=0
DISPLAY=":$n" "$run_exe" "$ini" --gui --print-config > "$work/late.out" 2> "$work/late.err" || code=$?
[ "$code" -eq 0 ] || { echo "FAIL: a server up after 0.5 s was not taken (exit $code): $(cat "$work/late.err")"; exit 1; }
grep -q '^\[experiment\]' "$work/late.out" || { echo "FAIL: no configuration printed"; exit 1; }
echo "a display up 0.5 s late: taken"
kill "$server"; wait "$server" 2>/dev/null || true
trap - EXIT

n=$(free_display)
start=$(date +%s%N)
code=0
DISPLAY=":$n" "$run_exe" "$ini" --gui --print-config > "$work/none.out" 2> "$work/none.err" || code=$?
elapsed_ms=$((($(date +%s%N) - start) / 1000000))
[ "$code" -eq 2 ] || { echo "FAIL: no server: exit $code, expected 2"; exit 1; }
[ "$(wc -l < "$work/none.err")" -eq 1 ] || { echo "FAIL: not one line: $(cat "$work/none.err")"; exit 1; }
grep -q "^tfservo-run: --gui: expected a display (DISPLAY=:$n does not open within 2 s" "$work/none.err" ||
  { echo "FAIL: $(cat "$work/none.err")"; exit 1; }
# About 2 s: asked again until then, not much longer.
[ "$elapsed_ms" -ge 1900 ] && [ "$elapsed_ms" -le 8000 ] ||
  { echo "FAIL: refused after $elapsed_ms ms, expected about 2000"; exit 1; }
echo "no server: refused after $elapsed_ms ms"
echo "PASS"
