#!/usr/bin/env bash
# The paper's traces do not change: runs every ini/paper/*.ini (the
# experiments placed and tuned as the paper's, docs/paper.md) and every
# ini/paper-guessed/*.ini (the earlier ones, with a guessed target) with both
# feature sources (projection, and rendered images with no images recorded),
# hashes trace.csv and summary.json (without its wall_time_s line, the only
# value that differs between two identical runs) and compares them with the
# recorded hashes in paper_traces.sha256 beside this script.
#
#   paper_traces.sh TFSERVO_RUN SOURCE_DIR WORK_DIR            check
#   paper_traces.sh TFSERVO_RUN SOURCE_DIR WORK_DIR --record   write the hashes
#
# Re-record only when an issue changes the paper's runs on purpose, and say
# so in the commit message.
set -euo pipefail
run=$1 src=$2 work=$3 mode=${4:-check}
reference="$src/tests/invariance/paper_traces.sha256"
rm -rf "$work" && mkdir -p "$work"
actual="$work/actual.sha256"
: > "$actual"
for folder in paper-guessed paper; do
  for ini in "$src/ini/$folder"/*.ini; do
    name=$(basename "$ini" .ini)
    for source in projection image; do
      out="$work/$folder/$name-$source"
      "$run" "$ini" --out "$out" --quiet --set features.source=$source \
        --set output.images=none
      sha_trace=$(sha256sum < "$out/trace.csv" | cut -d' ' -f1)
      sha_summary=$(grep -v '"wall_time_s":' "$out/summary.json" | sha256sum | cut -d' ' -f1)
      echo "$sha_trace  $folder/$name.ini $source trace.csv" >> "$actual"
      echo "$sha_summary  $folder/$name.ini $source summary.json" >> "$actual"
    done
  done
done
if [ "$mode" = --record ]; then
  cp "$actual" "$reference"
  echo "paper_traces: recorded $(wc -l < "$actual") hashes in $reference"
  exit 0
fi
if diff -u "$reference" "$actual"; then
  for folder in paper-guessed paper; do
    echo "paper_traces: ini/$folder: $(grep -c "  $folder/" "$actual") files identical to the recorded hashes"
  done
else
  echo "paper_traces: the paper's traces changed (lines above: - recorded, + now)" >&2
  exit 1
fi
