#!/usr/bin/env bash
# Reproduces every experiment and baseline over 10 seeds, in parallel over the cores,
# then writes docs/RESULTS.md and the figures. usage: reproduce.sh [SEEDS] (default 10)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seeds=${1:-10}
bash "$root/scripts/build.sh"
out="$root/out/reproduce"
rm -rf "$out"
mkdir -p "$out"
seq 1 "$seeds" | xargs -P "$(nproc)" -I{} bash "$root/scripts/run_seed.sh" {} "$out"
/usr/bin/python3 "$root/scripts/plot_run.py" "$out/seed_1/learn" "$out/seed_1/inplace_onoff" \
  "$out/seed_1/walk_onoff" "$out/seed_1/slopes_map" "$out/seed_1/slopes_mpc"
/usr/bin/python3 "$root/scripts/aggregate.py" "$out" "$root/docs/RESULTS.md"  # and docs/learning_seeds.png
echo "results: $root/docs/RESULTS.md; runs and figures: $out"
