#!/usr/bin/env bash
# Reproduces every experiment and baseline over 10 seeds, then writes docs/RESULTS.md and
# the figures. The runs are the sweep specs of experiments/sweeps/reproduce, run by the
# local sweep engine (GNU parallel over the cores).
# usage: reproduce.sh [SEEDS] [--resume]   (default 10 seeds; --resume keeps the runs that
# finished before an interruption and runs the rest)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seeds=10
resume=false
for arg in "$@"; do
  case $arg in
    --resume) resume=true ;;
    *[!0-9]* | "") echo "usage: reproduce.sh [SEEDS] [--resume]" >&2; exit 2 ;;
    *) seeds=$arg ;;
  esac
done
bash "$root/scripts/build.sh"
out="$root/out/reproduce"
if ! $resume; then rm -rf "$out"; fi
mkdir -p "$out"
for spec in tuned paper ablation; do
  /usr/bin/python3 "$root/scripts/sweep.py" run "$root/experiments/sweeps/reproduce/$spec.yaml" \
    --out "$out" --seeds "$seeds"
done
/usr/bin/python3 "$root/scripts/plot_run.py" "$out/seed_1/learn" "$out/seed_1/inplace_onoff" \
  "$out/seed_1/walk_onoff" "$out/seed_1/slopes_map" "$out/seed_1/slopes_mpc"
if command -v xvfb-run > /dev/null; then
  # Fig. 10(c): side views walking with the map (3.5 s) and without it (7.5 s)
  xvfb-run -a -s "-screen 0 1280x1024x24" "$root/build/bin/cheetah-mmc" render \
    "$root/experiments/paper/walk_1mps.yaml" --set motor_map.load_file="$out/seed_1/learn/map.bin" \
    --camera side --snapshot 3.5,7.5 --video "$out/seed_1/walk_onoff/side.mp4" \
    --out "$out/seed_1/walk_onoff" > /dev/null
fi
# each method's controller time per control period, on the idle machine: 5 repetitions,
# interleaved, so that a change of the machine's speed does not fall on a few methods
"$root/build/bin/bench_control" --benchmark_filter=BM_ControllerPeriod \
  --benchmark_repetitions=5 --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true \
  --benchmark_format=json > "$out/bench_control.json"
/usr/bin/python3 "$root/scripts/aggregate.py" "$out" "$root/docs/RESULTS.md"  # and docs/learning_seeds.png
echo "results: $root/docs/RESULTS.md; runs and figures: $out"
