#!/usr/bin/env bash
# Runs the libFuzzer targets for SECONDS seconds each (CI: 60).
# tfservo-fuzz-config starts from the seed corpus: every INI file of ini/ and tests/data/bad-ini/, and
# tests/fuzz/seeds/ (INI text with --set overrides after NUL bytes), with a
# dictionary of the shipped files' sections and keys. Any crash, hang
# (over 10 s on one input), leak or sanitizer report fails: exit code
# non-zero, the input saved in BUILD_DIR/artifacts/. New inputs that reach
# new code are kept in BUILD_DIR/corpus/, so a later run starts from them.
# tfservo-fuzz-controller starts from its own corpus, BUILD_DIR/corpus-controller/
# (random bytes decode to every strategy, so it needs no seeds).
# tfservo-fuzz-urdf starts from BUILD_DIR/corpus-urdf/ and the seeds: the
# shipped arms (share/tfservo/robots/), tests/data/urdf/ and
# tests/data/bad-urdf/, and deep, wide and long files made to size
# (tfservo-urdf-seeds), with a dictionary of URDF's elements and attributes.
#
#   run.sh BUILD_DIR SECONDS [libFuzzer options, e.g. -jobs=2 -workers=2]
set -euo pipefail
build=$1 seconds=$2
shift 2
src=$(cd "$(dirname "$0")/../.." && pwd)
seeds=$build/seeds
mkdir -p "$build/corpus" "$build/artifacts" "$seeds"
find "$src/ini" "$src/tests/data/bad-ini" -name '*.ini' | while read -r f; do
  cp "$f" "$seeds/$(echo "${f#"$src"/}" | tr / _)"
done
cp "$src"/tests/fuzz/seeds/* "$seeds/"
{
  grep -rhoE '^\[[a-z_.]+\]' "$src/ini"
  grep -rhoE '^[a-z_0-9.]+ *=' "$src/ini" | sed 's/ *=$//'
  printf '%s\n' '=' '[' ']' ';' '#' '//' '${' '$env{' '$eval{' '@define' 'e308' 'nan' 'inf' '1e-300'
} | sort -u | sed 's/\\/\\\\/g; s/"/\\"/g; s/.*/"&"/' > "$build/ini.dict"
printf '"\\xEF\\xBB\\xBF"\n"\\x00"\n' >> "$build/ini.dict"
LSAN_OPTIONS=suppressions=$src/tests/fuzz/lsan-urdfdom.supp "$build/tfservo-fuzz-config" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
  -print_final_stats=1 -dict="$build/ini.dict" -artifact_prefix="$build/artifacts/" "$@" \
  "$build/corpus" "$seeds"
mkdir -p "$build/corpus-controller"
"$build/tfservo-fuzz-controller" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
  -max_len=1024 -print_final_stats=1 -artifact_prefix="$build/artifacts/controller-" "$@" \
  "$build/corpus-controller"
urdf_seeds=$build/seeds-urdf
mkdir -p "$build/corpus-urdf" "$urdf_seeds"
cp "$src"/share/tfservo/robots/*.urdf "$src"/tests/data/urdf/*.urdf "$urdf_seeds/"
for f in "$src"/tests/data/bad-urdf/*.urdf; do cp "$f" "$urdf_seeds/bad-$(basename "$f")"; done
"$build/tfservo-urdf-seeds" "$urdf_seeds"
{
  printf '%s\n' '<robot name="r">' '</robot>' '<link name="' '<joint name="' '</joint>' '</link>' \
    '<parent link="' '<child link="' '<origin xyz="' ' rpy="' '<axis xyz="' '<limit lower="' ' upper="' \
    ' velocity="' ' effort="' '<mimic joint="' '<inertial>' '<mass value="' '<inertia ixx="' \
    '<visual>' '<geometry>' '<box size="' '<cylinder radius="' ' length="' '<sphere radius="' \
    '<mesh filename="' 'type="revolute"' 'type="continuous"' 'type="prismatic"' 'type="fixed"' \
    'type="floating"' 'type="planar"' 'base_link' 'camera_link' '/>' 'nan' 'inf' '1e308' '-0'
} | sed 's/\\/\\\\/g; s/"/\\"/g; s/.*/"&"/' > "$build/urdf.dict"
LSAN_OPTIONS=suppressions=$src/tests/fuzz/lsan-urdfdom.supp exec "$build/tfservo-fuzz-urdf" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
  -print_final_stats=1 -dict="$build/urdf.dict" -artifact_prefix="$build/artifacts/urdf-" "$@" \
  "$build/corpus-urdf" "$urdf_seeds"
