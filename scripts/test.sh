#!/usr/bin/env bash
# The README's test command: sets up, builds (Release) and runs every test but the slow
# ones (ctest labels unit, loop, python, script; see docs/TESTING.md). Extra arguments go
# to ctest. .ci/run adds the slow tests, the sanitized suite and the fuzzing
# (scripts/test_deep.sh).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/build.sh"
(cd "$root/build" && ctest --output-on-failure -j"$(nproc)" -LE slow "$@")
