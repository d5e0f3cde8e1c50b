#!/usr/bin/env bash
# Builds cheetah-mmc with the mit locomotion backend into build-mit/ (or the build folder
# MMC_MIT_BUILD_DIR names, which CI points at build/ so that our libraries are compiled
# once): MIT's Cheetah-Software
# from $MMC_SHARED_DIR/third_party/cheetah-software (default: ../shared beside the
# checkout), patched in a copy in the build tree, with MMC_Controller in it (about 10
# minutes on 2 cores the first time). Arguments name targets to build (default: all).
# Without the source it builds without the backend and says so; under CI=true that is an
# error.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/setup.sh"
shared="${MMC_SHARED_DIR:-$root/../shared}"
build="${MMC_MIT_BUILD_DIR:-$root/build-mit}"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DMMC_CHEETAH_SOFTWARE=ON \
  -DMMC_SHARED_DIR="$shared" >/dev/null
targets=()
for t in "$@"; do targets+=(--target "$t"); done
cmake --build "$build" -j"$(nproc)" "${targets[@]}"
