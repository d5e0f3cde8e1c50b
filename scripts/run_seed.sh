#!/usr/bin/env bash
# Every experiment and baseline of the paper for one seed (called by reproduce.sh).
# usage: run_seed.sh SEED OUT_ROOT
set -euo pipefail
seed=$1
out=$2/seed_$seed
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cli="$root/build/bin/cheetah-mmc"
exp="$root/experiments/paper"
mkdir -p "$out"
run() {  # NAME SCENARIO [--set ...]: a fall is a result, not an error
  local name=$1 scenario=$2
  shift 2
  "$cli" run "$scenario" --set seed="$seed" --set motor_map.map.seed="$seed" "$@" \
    --out "$out/$name" > "$out/$name.stdout" 2>&1 || [[ $? -eq 1 ]]
}
# learning: loaded (the paper's case) and nominal (the map must learn to do nothing)
run learn "$exp/learn_in_place.yaml"
run learn_nominal "$exp/learn_in_place.yaml" --set load.front_leg_mass_scale=1
map=("--set" "motor_map.load_file=$out/learn/map.bin")
always_on=("--set" "motor_map.enabled=true" "--set" "motor_map.toggle_times_s=[]")
baselines() {  # SETTING SCENARIO [--set ...]: MPC-WBIC alone, MIT's integral, the oracle
  local setting=$1 scenario=$2
  shift 2
  run "${setting}_mpc" "$scenario" "$@" --set motor_map.mode=off
  run "${setting}_integral" "$scenario" "$@" --set motor_map.mode=off \
    --set mit_integral.enabled=true
  run "${setting}_oracle" "$scenario" "$@" --set motor_map.mode=off \
    --set controller_knows_load=true
}
# in place, 10 kHz: baselines, then the map always on, then the on/off test of Fig. 9
inplace=("--set" "log.metrics_start_s=5")
baselines inplace "$exp/test_in_place.yaml" "${inplace[@]}"
run inplace_map "$exp/test_in_place.yaml" "${inplace[@]}" "${map[@]}" "${always_on[@]}"
run inplace_onoff "$exp/test_in_place.yaml" "${map[@]}"
# the same map looked up at 100 Hz and 500 Hz instead of 10 kHz: the rate comparison
run inplace_map_100hz "$exp/test_in_place.yaml" "${inplace[@]}" "${map[@]}" "${always_on[@]}" \
  --set motor_map.deploy_period_s=0.01
run inplace_map_500hz "$exp/test_in_place.yaml" "${inplace[@]}" "${map[@]}" "${always_on[@]}" \
  --set motor_map.deploy_period_s=0.002
# no disturbance: the nominal robot with and without the map it learned
run nominal_mpc "$exp/test_in_place.yaml" "${inplace[@]}" --set load.front_leg_mass_scale=1 \
  --set motor_map.mode=off
run nominal_map "$exp/test_in_place.yaml" "${inplace[@]}" --set load.front_leg_mass_scale=1 \
  --set "motor_map.load_file=$out/learn_nominal/map.bin" "${always_on[@]}"
# walking at 1 m/s with the map trained in place
walk=("--set" "log.metrics_start_s=4")
baselines walk "$exp/walk_1mps.yaml" "${walk[@]}"
run walk_map "$exp/walk_1mps.yaml" "${walk[@]}" "${map[@]}" "${always_on[@]}"
run walk_onoff "$exp/walk_1mps.yaml" "${map[@]}"
# slopes, with never-ending learning from the in-place map
baselines slopes "$exp/slopes.yaml"
run slopes_map "$exp/slopes.yaml" "${map[@]}"
