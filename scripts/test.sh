#!/usr/bin/env bash
# Sets up, builds and runs the whole test suite through ctest; then builds it again with
# clang under AddressSanitizer and UndefinedBehaviorSanitizer, without the GPL ALGLIB
# reference (so that the permissive configuration is the one checked), runs the suite
# there, and runs each fuzz target for a fixed number of inputs from its corpus.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/build.sh"
(cd "$root/build" && ctest --output-on-failure -j"$(nproc)" "$@")
echo "== AddressSanitizer + UndefinedBehaviorSanitizer, without ALGLIB =="
bash "$root/scripts/build_sanitized.sh"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1
(cd "$root/build-san" && ctest --output-on-failure -j"$(nproc)" "$@")
echo "== fuzzing =="
bash "$root/scripts/fuzz.sh" -runs=20000 -seed=1  # seeded: the same inputs every CI run
