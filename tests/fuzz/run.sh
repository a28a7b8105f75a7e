#!/usr/bin/env bash
# Runs the libFuzzer targets, config (INI text and --set overrides),
# controller (its inputs) and urdf (URDF text), in one of two modes:
#
#   run.sh BUILD_DIR check [RUNS [SEED]]
#     what `make fuzz` and `make check` (CI) run, a fixed amount of work
#     whatever the machine's speed: each target replays every file of its
#     corpus (exactly the same inputs everywhere), then executes RUNS inputs
#     (default 100000) mutated from that corpus with libFuzzer's random seed
#     SEED (default 1), from nothing else (no corpus kept from an earlier
#     run, no time limit, no reload), without address randomization: the
#     same inputs on every run of a build on a machine.
#   run.sh BUILD_DIR explore SECONDS [libFuzzer options, e.g. -jobs=2 -workers=2]
#     `make fuzz-explore`: open-ended, SECONDS per target from a random seed,
#     the inputs that reach new code kept in BUILD_DIR/corpus-<target>/, so
#     that the next exploration starts from them.
#
# A target's corpus: every file of tests/fuzz/corpus/<target>/ (every past
# finding, and generated seeds: a file dropped there is replayed), and for
# config every INI file of ini/ and tests/data/bad-ini/, for urdf the
# shipped arms (share/tfservo/robots/), tests/data/urdf/,
# tests/data/bad-urdf/ and deep, wide and long files made to size
# (tfservo-urdf-seeds); config and urdf fuzz with a dictionary (the shipped
# files' sections and keys and the syntax's tokens; URDF's elements and
# attributes). Any crash, hang (over 10 s on one input), leak or sanitizer
# report fails: exit code non-zero, the input saved in BUILD_DIR/artifacts/.
# A finding becomes a file of tests/fuzz/corpus/<target>/ with its fix.
set -euo pipefail
build=$(cd "$1" && pwd) mode=$2
shift 2
case $mode in
  check) runs=${1:-100000} seed=${2:-1}; shift $(($# < 2 ? $# : 2)) ;;
  explore) seconds=$1; shift ;;
  *) echo "run.sh: MODE is check or explore, not '$mode'" >&2; exit 2 ;;
esac
src=$(cd "$(dirname "$0")/../.." && pwd)
mkdir -p "$build/artifacts"

# The seed corpus of a target, assembled in BUILD_DIR/seeds-<target>/.
seeds() {
  local dir=$build/seeds-$1
  rm -rf "$dir" && mkdir -p "$dir"
  case $1 in
    config)
      find "$src/ini" "$src/tests/data/bad-ini" -name '*.ini' | while read -r f; do
        cp "$f" "$dir/$(echo "${f#"$src"/}" | tr / _)"
      done ;;
    urdf)
      cp "$src"/share/tfservo/robots/*.urdf "$src"/tests/data/urdf/*.urdf "$dir/"
      for f in "$src"/tests/data/bad-urdf/*.urdf; do cp "$f" "$dir/bad-$(basename "$f")"; done
      "$build/tfservo-urdf-seeds" "$dir" ;;
  esac
  if [ -d "$src/tests/fuzz/corpus/$1" ]; then
    find "$src/tests/fuzz/corpus/$1" -type f ! -name '*.md' -exec cp {} "$dir/" \;
  fi
  echo "$dir"
}

{
  grep -rhoE '^\[[a-z_.]+\]' "$src/ini"
  grep -rhoE '^[a-z_0-9.]+ *=' "$src/ini" | sed 's/ *=$//'
  printf '%s\n' '=' '[' ']' ';' '#' '//' '${' '$env{' '$eval{' '@define' 'e308' 'nan' 'inf' '1e-300'
} | sort -u | sed 's/\\/\\\\/g; s/"/\\"/g; s/.*/"&"/' > "$build/ini.dict"
printf '"\\xEF\\xBB\\xBF"\n"\\x00"\n' >> "$build/ini.dict"
{
  printf '%s\n' '<robot name="r">' '</robot>' '<link name="' '<joint name="' '</joint>' '</link>' \
    '<parent link="' '<child link="' '<origin xyz="' ' rpy="' '<axis xyz="' '<limit lower="' ' upper="' \
    ' velocity="' ' effort="' '<mimic joint="' '<inertial>' '<mass value="' '<inertia ixx="' \
    '<visual>' '<geometry>' '<box size="' '<cylinder radius="' ' length="' '<sphere radius="' \
    '<mesh filename="' 'type="revolute"' 'type="continuous"' 'type="prismatic"' 'type="fixed"' \
    'type="floating"' 'type="planar"' 'base_link' 'camera_link' '/>' 'nan' 'inf' '1e308' '-0'
} | sed 's/\\/\\\\/g; s/"/\\"/g; s/.*/"&"/' > "$build/urdf.dict"

# Without address randomization where the kernel allows it: the code's
# branches that depend on addresses (Eigen's alignment of its buffers,
# containers ordered by pointer) then go the same way on every run, so
# that the same coverage keeps the same inputs.
fixed=()
if setarch -R true 2> /dev/null; then fixed=(setarch -R); fi

# fuzz TARGET [libFuzzer options]: the target's run in this mode.
fuzz() {
  local target=$1 corpus
  shift
  corpus=$(seeds "$target")
  local options=(-timeout=10 -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$build/artifacts/$target-" "$@")
  case $target in
    config) options+=(-dict="$build/ini.dict") ;;
    controller) options+=(-max_len=1024) ;;
    urdf) options+=(-dict="$build/urdf.dict") ;;
  esac
  local fuzzer=$build/tfservo-fuzz-$target
  export LSAN_OPTIONS=suppressions=$src/tests/fuzz/lsan-urdfdom.supp
  if [ "$mode" = check ]; then
    local files=("$corpus"/*)
    if [ -e "${files[0]}" ]; then
      if ! "$fuzzer" "${options[@]}" "${files[@]}" > "$build/replay-$target.log" 2>&1; then
        cat "$build/replay-$target.log"
        echo "run.sh: $target: a file of its corpus fails (above)" >&2
        exit 1
      fi
      echo "== $target: the ${#files[@]} files of its corpus replayed, no finding"
    fi
    echo "== $target: $runs inputs from seed $seed"
    local scratch=$build/check-$target
    rm -rf "$scratch" && mkdir -p "$scratch"
    # No corpus reloaded while it runs (-reload=0, libFuzzer's is timed).
    "${fixed[@]}" "$fuzzer" "${options[@]}" -seed="$seed" -runs="$runs" -reload=0 "$scratch" "$corpus"
  else
    mkdir -p "$build/corpus-$target"
    "$fuzzer" "${options[@]}" -max_total_time="$seconds" "$build/corpus-$target" "$corpus"
  fi
}

fuzz config "$@"
fuzz controller "$@"
fuzz urdf "$@"
