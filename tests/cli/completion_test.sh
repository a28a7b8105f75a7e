#!/usr/bin/env bash
# completion_test.sh COMPLETION_SCRIPT EXE...
# The bash completion of every command: it is registered for each of them,
# and completes options, option values and the argument as the commands
# define them (the expectations below are written from their --help, not
# read from it).
set -euo pipefail
script=$1
shift
for exe in "$@"; do PATH=$(dirname "$exe"):$PATH; done
# shellcheck source=/dev/null
source "$script"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/runs/a" "$work/sub"
touch "$work/x.ini" "$work/notes.txt" "$work/sub/y.ini"
cd "$work"

failures=0
# candidates WORD...: in $got, the candidates for the last word, sorted,
# on one line (folders without the "/" that readline adds on screen). In
# this shell, not a subshell, as bash runs completions.
candidates() {
  COMP_WORDS=("$@")
  COMP_CWORD=$(($# - 1))
  COMPREPLY=()
  _tfservo
  got=$(printf '%s\n' "${COMPREPLY[@]}" | sort | tr '\n' ' ' | sed 's/ $//')
}
expect() {
  local want=$1
  shift
  candidates "$@"
  if [ "$got" != "$want" ]; then
    echo "FAIL: '$*' completes to '$got', expected '$want'"
    failures=$((failures + 1))
  fi
}
expect_has() {
  local want=$1
  shift
  candidates "$@"
  if ! grep -qw -- "$want" <<<"$got"; then
    echo "FAIL: '$*' completes to '$got', without '$want'"
    failures=$((failures + 1))
  fi
}

for exe in "$@"; do
  name=$(basename "$exe")
  complete -p "$name" | grep -q -- '-F _tfservo' || {
    echo "FAIL: no completion registered for $name"
    failures=$((failures + 1))
  }
  expect_has --help "$name" --he
done

expect "--set" tfservo-run --se
expect "--list-keys" tfservo-run --li
expect "--report-only --resume --resume-changed" tfservo-campaign --re
expect "--jobs" tfservo-campaign --jo
expect "--gnuplot" tfservo-plot --gn
expect "--line-length-m --line-width-m" tfservo-target --line
# Values by placeholder.
expect "DEBUG ERROR INFO WARN" tfservo-run --verbosity ""
expect "ERROR" tfservo-run -v E
expect "a4 fit letter" tfservo-target --page ""
expect "line point" tfservo-target -t ""
expect "controller.lambda= controller.lambda_at_infinity= controller.lambda_at_zero= controller.lambda_slope_at_zero=" \
  tfservo-run --set controller.lam
expect_has "robot.q_init=" tfservo-run -s robot.q
expect "runs sub" tfservo-run --out ""
expect "runs sub x.ini" tfservo-target --from ""
# The argument: INI files and folders; a run folder for tfservo-plot.
expect "runs sub x.ini" tfservo-run ""
expect "sub/y.ini" tfservo-campaign sub/
expect "runs sub" tfservo-plot ""
expect "runs/a" tfservo-plot runs/
if [ "$failures" -ne 0 ]; then
  echo "completion_test: $failures failures"
  exit 1
fi
echo "completion_test: every command's options, values and argument complete"
