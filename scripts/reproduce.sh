#!/usr/bin/env bash
# Reproduces the paper's experiments with every baseline over 10 seeds, both profiles, the
# ablation, the rocking study, the walking study, the baselines' gain sweeps, the adaptation
# study (load steps with the maps learning), the faults study (a real robot's sensors,
# motors and world), where their models are the published quadrupeds (docs/ROBOTS.md),
# and, where Cheetah-Software's source is, MIT's stack beside ours on both plants
# (docs/MIT_BACKEND.md); with
# --all also the load grid (about an hour more). Then snapshots the tables into docs/data,
# draws the figures and writes docs/RESULTS.md and the README's and docs' tables
# (scripts/results.py). The runs are the sweep specs of experiments/sweeps, run by the
# local sweep engine (GNU parallel over the cores).
# usage: reproduce.sh [SEEDS] [--all] [--resume]   (default 10 seeds; --resume keeps the
# runs that finished before an interruption and runs the rest)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seeds=10
resume=false
all=false
for arg in "$@"; do
  case $arg in
    --resume) resume=true ;;
    --all) all=true ;;
    *[!0-9]* | "") echo "usage: reproduce.sh [SEEDS] [--all] [--resume]" >&2; exit 2 ;;
    *) seeds=$arg ;;
  esac
done
bash "$root/scripts/build.sh"
out="$root/out"
if ! $resume; then rm -rf "$out/reproduce" "$out/sweeps"; fi
mkdir -p "$out/reproduce" "$out/sweeps"
sweep() {  # SPEC OUT [--seeds N]
  /usr/bin/python3 "$root/scripts/sweep.py" run "$root/experiments/sweeps/$1" --out "$out/$2" "${@:3}"
}
for spec in tuned paper ablation; do sweep "reproduce/$spec.yaml" reproduce --seeds "$seeds"; done
sweep rocking.yaml sweeps/rocking
sweep walking.yaml sweeps/walking
sweep gains/attitude_pi.yaml sweeps/gains_attitude_pi
sweep gains/l1_adaptive.yaml sweeps/gains_l1_adaptive
sweep adaptation.yaml sweeps/adaptation --seeds "$seeds"
sweep faults.yaml sweeps/faults --seeds "$seeds"
if $all; then sweep load_grid.yaml sweeps/load_grid --seeds "$seeds"; fi
shared="${MMC_SHARED_DIR:-$root/../shared}"
# the published quadrupeds (docs/ROBOTS.md), where their models are: their robot files name
# the models' folder through MMC_SHARED_DIR
if [[ -d "$shared/robots" ]]; then
  MMC_SHARED_DIR="$shared" sweep robots.yaml sweeps/robots
else
  echo "reproduce: no published robot models (MMC_SHARED_DIR): the robots tables keep their snapshots"
fi
# MIT's Cheetah-Software beside ours (docs/MIT_BACKEND.md), where its source is
if [[ -d "$shared/third_party/cheetah-software" ]]; then
  bash "$root/scripts/build_mit.sh" cheetah-mmc bench_control
  for spec in mit plants mit_walk_learning adaptation_mit; do
    CHEETAH_MMC_CLI="$root/build-mit/bin/cheetah-mmc" sweep "$spec.yaml" "sweeps/$spec" --seeds "$seeds"
  done
  "$root/build-mit/bin/bench_control" --benchmark_filter='BM_ControlPeriod|BM_ControllerPeriod/0$|BM_MitControlPeriod' \
    --benchmark_repetitions=10 --benchmark_report_aggregates_only=true --benchmark_format=json \
    > "$out/sweeps/mit/bench_mit.json"
else
  echo "reproduce: no Cheetah-Software source (MMC_SHARED_DIR): the tables of MIT's stack keep their snapshots"
fi
if command -v xvfb-run > /dev/null; then
  # Fig. 10(c): walking with the map (3.5 s) and without it (7.5 s), from the side and the front
  for camera in side front; do
    xvfb-run -a -s "-screen 0 1280x1024x24" "$root/build/bin/cheetah-mmc" render \
      "$root/experiments/paper/walk_1mps.yaml" --set motor_map.load_file="$out/reproduce/seed_1/learn/map.bin" \
      --camera "$camera" --snapshot 3.5,7.5 --video "$out/reproduce/seed_1/walk_onoff/$camera.mp4" \
      --out "$out/reproduce/seed_1/walk_onoff/$camera" > /dev/null
  done
  mkdir -p "$root/docs/figures"
  cp "$out/reproduce/seed_1/walk_onoff/side/snapshot_3.5s.png" "$root/docs/figures/robot_side.png"
  cp "$out/reproduce/seed_1/walk_onoff/front/snapshot_3.5s.png" "$root/docs/figures/robot_front.png"
fi
# each method's controller time per control period, on the idle machine: 5 repetitions,
# interleaved, so that a change of the machine's speed does not fall on a few methods
"$root/build/bin/bench_control" --benchmark_filter=BM_ControllerPeriod \
  --benchmark_repetitions=5 --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true \
  --benchmark_format=json > "$out/reproduce/bench_control.json"
/usr/bin/python3 "$root/scripts/results.py" --collect "$out"
echo "results: $root/docs/RESULTS.md; runs and figures: $out"
