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
if command -v xvfb-run > /dev/null; then
  # Fig. 10(c): side views walking with the map (3.5 s) and without it (7.5 s)
  xvfb-run -a -s "-screen 0 1280x1024x24" "$root/build/bin/cheetah-mmc" render \
    "$root/experiments/paper/walk_1mps.yaml" --set motor_map.load_file="$out/seed_1/learn/map.bin" \
    --camera side --snapshot 3.5,7.5 --video "$out/seed_1/walk_onoff/side.mp4" \
    --out "$out/seed_1/walk_onoff" > /dev/null
fi
# each method's controller time per control period, on the idle machine: 5 repetitions
"$root/build/bin/bench_control" --benchmark_filter=BM_ControllerPeriod \
  --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
  --benchmark_format=json > "$out/bench_control.json"
/usr/bin/python3 "$root/scripts/aggregate.py" "$out" "$root/docs/RESULTS.md"  # and docs/learning_seeds.png
echo "results: $root/docs/RESULTS.md; runs and figures: $out"
