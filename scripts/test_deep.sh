#!/usr/bin/env bash
# What CI runs after the README's test command (scripts/test.sh): the slow tests of the
# Release build; then the build again with clang under AddressSanitizer and
# UndefinedBehaviorSanitizer, without the GPL ALGLIB reference (so that the permissive
# configuration is the one checked), and there every unit and Python test and the short
# loops (the closed loop's events, the stand-up, the scenarios and profiles, every
# compensator's checkpoint, the CLI); then each fuzz target for a fixed number of inputs
# from its corpus; then the mit backend, built from MIT's Cheetah-Software source
# (MMC_SHARED_DIR) into the same build/ (our libraries are compiled once; only what links
# the backend is rebuilt), and its tests (ctest's mit label).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
echo "== slow tests =="
(cd "$root/build" && ctest --output-on-failure -j"$(nproc)" -L slow)
echo "== AddressSanitizer + UndefinedBehaviorSanitizer, without ALGLIB =="
bash "$root/scripts/build_sanitized.sh"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1
short_loops='^(ClosedLoopTest|StandUpTest|ScenarioTest|ProfileTest|CheckpointTest|Registry/CheckpointContractTest|CliTest)\.'
(cd "$root/build-san" && ctest --output-on-failure -j"$(nproc)" -L "unit|python" -LE slow &&
  ctest --output-on-failure -j"$(nproc)" -L loop -R "$short_loops")
echo "== fuzzing =="
bash "$root/scripts/fuzz.sh" -runs=20000 -seed=1  # seeded: the same inputs every CI run
echo "== the mit backend (MIT's Cheetah-Software) =="
cheetah_source="${MMC_SHARED_DIR:-$root/../shared}/third_party/cheetah-software"
if [[ -d "$cheetah_source" || "${CI:-}" == true ]]; then
  MMC_MIT_BUILD_DIR="$root/build" bash "$root/scripts/build_mit.sh" cheetah-mmc cheetah_mmc mit_test \
    mit_backend_test mit_bridge_test mit_plant_test
  (cd "$root/build" && ctest --output-on-failure --no-tests=error -L mit)
else
  echo "SKIPPED: no Cheetah-Software source at $cheetah_source (set MMC_SHARED_DIR)"
fi
