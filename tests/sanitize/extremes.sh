#!/usr/bin/env bash
# Every numeric key of the schema at extreme values, through a sanitized
# tfservo-run (`make test-sanitize` builds one): each value must be refused
# (exit code 2, one line) or run (exit code 0, or 1 with summary.json status
# error); a sanitizer report, a crash or any other exit code is a finding.
# The keys and their defaults come from `tfservo-run --list-keys`; a vector
# key gets the value in its first element, then in all of them. Each run is
# a few frames of the Table 1 experiment with rendered images (and a line
# target for the [features] line keys), so the renderer and both detectors
# see the values.
#
#   extremes.sh SANITIZED_BUILD_DIR [WORK_DIR]   (docs/reliability.md)
set -uo pipefail
build=$(cd "$1" && pwd) work=${2:-/tmp/tfservo-extremes}
src=$(cd "$(dirname "$0")/../.." && pwd)
run=$build/apps/tfservo-run/tfservo-run
export ASAN_OPTIONS=detect_leaks=1:halt_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS=suppressions=$src/tests/sanitize/lsan.supp
rm -rf "$work" && mkdir -p "$work"
values=(0 -1 1e-300 1e300 -1e300 2147483648)
refused=0 ran=0 failed=0 findings=0
try() {  # try SECTION.KEY VALUE [extra --set ...]
  local assignment="$1=$2" out="$work/run"
  shift 2
  rm -rf "$out"
  "$run" "$src/ini/paper/table1_thresholds.ini" --quiet --set experiment.max_frames=3 --set output.rawlog=false \
    "$@" --set "$assignment" --out "$out" > "$work/stdout" 2> "$work/stderr"
  local rc=$?
  if [ $rc -eq 2 ] && [ "$(wc -l < "$work/stderr")" -eq 1 ]; then
    refused=$((refused + 1))
  elif [ $rc -eq 0 ] && ! grep -q "runtime error\|Sanitizer" "$work/stderr"; then
    ran=$((ran + 1))
  elif [ $rc -eq 1 ] && grep -q '"status": "error"' "$out/summary.json" 2> /dev/null; then
    failed=$((failed + 1))
    echo "failed run (status error): $assignment: $(cat "$work/stderr")"
  else
    findings=$((findings + 1))
    echo "FINDING: $assignment (exit code $rc)"
    head -20 "$work/stderr"
  fi
}
section=""
while IFS= read -r line; do
  if [[ $line =~ ^\[([a-z_]+)\]$ ]]; then
    section=${BASH_REMATCH[1]}
    continue
  fi
  [[ $line =~ ^\ \ ([a-z_0-9]+)\ =\ (.*)$ ]] || continue
  key=${BASH_REMATCH[1]} default=${BASH_REMATCH[2]% (*)}
  extra=()
  [[ $key == line_* ]] && extra=(--set target.type=line --set 'features.desired=[0 90]')
  if [[ $default =~ ^\[(.+)\]$ ]]; then
    read -r -a elements <<< "${BASH_REMATCH[1]}"
    for v in "${values[@]}"; do
      rest=("${elements[@]:1}")
      try "$section.$key" "[$v ${rest[*]}]" "${extra[@]}"
      all=$(printf -- "$v %.0s" "${elements[@]}")
      try "$section.$key" "[${all% }]" "${extra[@]}"
    done
  elif [[ $default =~ ^-?[0-9.e+-]+$ ]]; then
    for v in "${values[@]}"; do try "$section.$key" "$v" "${extra[@]}"; done
  fi
done < <("$run" --list-keys)
echo "extremes: $((refused + ran + failed + findings)) runs: $refused refused (exit 2), $ran ran (exit 0), $failed failed with status error (exit 1), $findings findings"
[ $findings -eq 0 ]
