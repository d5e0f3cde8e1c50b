#!/usr/bin/env bash
# Runs each fuzz target of build-san (scripts/build_sanitized.sh) from its corpus in
# tests/fuzz/corpus. Arguments go to libFuzzer: CI gives -runs=20000; a longer search is,
# for example, `fuzz.sh -max_total_time=600`. New inputs and libFuzzer's artifacts go to a
# scratch folder of this run's own (two runs at once share nothing); an input that crashes
# is then copied to tests/fuzz/crashes/ and the script fails: add it to the target's
# corpus once fixed, so that every build replays it.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
args=("$@")
[[ ${#args[@]} -eq 0 ]] && args=(-max_total_time=300)
crashes="$root/tests/fuzz/crashes"
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
export ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1
for target in scenario map load; do
  mkdir -p "$scratch/$target" "$scratch/artifacts"
  start=$(date +%s)
  "$root/build-san/bin/fuzz_$target" -seed=1 -rss_limit_mb=4096 -artifact_prefix="$scratch/artifacts/${target}-" \
    "${args[@]}" "$scratch/$target" "$root/tests/fuzz/corpus/$target" > "$scratch/$target.log" 2>&1 || {
    tail -40 "$scratch/$target.log"
    mkdir -p "$crashes"
    cp "$scratch/artifacts/"* "$crashes/" 2> /dev/null || true
    echo "fuzz_$target: a crash; its input is in $crashes"
    exit 1
  }
  echo "fuzz_$target: $(grep -o 'Done [0-9]* runs' "$scratch/$target.log" | tail -1) in $(( $(date +%s) - start )) s"
done
