#!/usr/bin/env bash
# The sanitized build in build-san: clang, ASan + UBSan on every target, libFuzzer
# coverage and the fuzz targets, without ALGLIB.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/setup.sh"
# -O1 and line tables only, to keep CI within its time (the reports still name file and
# line); no benchmarks: timings under sanitizers mean nothing. The Python module is built
# too: its tests preload the sanitizers' runtime into Python.
CC=clang CXX=clang++ cmake -S "$root" -B "$root/build-san" -DCMAKE_BUILD_TYPE=Sanitize \
  -DCMAKE_CXX_FLAGS_SANITIZE="-O1 -gline-tables-only -Wno-pass-failed" -DMMC_SANITIZE=ON -DMMC_FUZZ=ON \
  -DMMC_WITH_ALGLIB=OFF -DMMC_BENCHMARKS=OFF -DMMC_PYTHON=ON > /dev/null
cmake --build "$root/build-san" -j"$(nproc)"
