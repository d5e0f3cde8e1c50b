#!/usr/bin/env bash
# Sets up, builds and runs the whole test suite through ctest; then builds again without
# the GPL ALGLIB reference (the permissive configuration) and runs its suite too.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/build.sh"
(cd "$root/build" && ctest --output-on-failure -j"$(nproc)" "$@")
echo "== without ALGLIB =="
cmake -S "$root" -B "$root/build-noalglib" -DCMAKE_BUILD_TYPE=Release -DMMC_WITH_ALGLIB=OFF >/dev/null
cmake --build "$root/build-noalglib" -j"$(nproc)"
cd "$root/build-noalglib"
ctest --output-on-failure -j"$(nproc)" "$@"
