#!/usr/bin/env bash
# The sanitized run of `make test-sanitize`, in a build made with
# -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all:
# the unit tests (ctest -L unit), then every ini/paper experiment once
# (rendered images and the detectors in the loop, the files' own feature
# source). Any sanitizer report ends its process with an error, so the
# test or the experiment fails, and so does this script.
#
#   run.sh BUILD_DIR [JOBS]
set -euo pipefail
build=$(cd "$1" && pwd) jobs=${2:-2}
src=$(cd "$(dirname "$0")/../.." && pwd)
export ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:detect_stack_use_after_return=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS=suppressions=$src/tests/sanitize/lsan.supp:print_suppressions=0
start=$(date +%s)
(cd "$build" && ctest --output-on-failure -j"$jobs" -L unit)
unit_end=$(date +%s)
work=$build/paper-sanitized
rm -rf "$work"
n=0
for ini in "$src"/ini/paper/*.ini; do
  name=$(basename "$ini" .ini)
  "$build/apps/tfservo-run/tfservo-run" "$ini" --quiet --no-images --out "$work/$name"
  echo "sanitize: $name: $(grep -o '"status": "[a-z_]*"' "$work/$name/summary.json")"
  n=$((n + 1))
done
end=$(date +%s)
echo "sanitize: unit tests $((unit_end - start)) s, $n paper experiments $((end - unit_end)) s"
