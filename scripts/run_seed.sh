#!/usr/bin/env bash
# Every experiment and baseline of the paper for one seed (called by reproduce.sh): the
# tuned profile in full with every method of the comparison, the paper profile's headline
# runs, and the ablation from the paper profile towards the tuned one. usage: run_seed.sh SEED OUT_ROOT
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
  mkdir -p "$(dirname "$out/$name")"
  "$cli" run "$scenario" --set seed="$seed" --set motor_map.map.seed="$seed" "$@" \
    --out "$out/$name" > "$out/$name.stdout" 2>&1 || [[ $? -eq 1 ]]
}
once() {  # NAME SCENARIO [--set ...]: a run without a map is deterministic: seed 1 only
  if [[ $seed -eq 1 ]]; then run "$@"; fi
}
always_on=("--set" "motor_map.enabled=true" "--set" "motor_map.toggle_times_s=[]")
inplace=("--set" "log.metrics_start_s=5")
walk=("--set" "log.metrics_start_s=4")

# --- the tuned profile (this project's choices) -------------------------------------------
tuned=("--set" "profile=tuned")
# learning: loaded (the paper's case) and nominal (the map must learn to do nothing)
run learn "$exp/learn_in_place.yaml" "${tuned[@]}"
run learn_nominal "$exp/learn_in_place.yaml" "${tuned[@]}" --set load.front_leg_mass_scale=1
map=("--set" "motor_map.load_file=$out/learn/map.bin")
# the attitude map (roll and pitch), learned the same two ways
att=("--set" "motor_map.axes=roll_pitch")
run learn_att "$exp/learn_in_place.yaml" "${tuned[@]}" "${att[@]}"
run learn_att_nominal "$exp/learn_in_place.yaml" "${tuned[@]}" "${att[@]}" \
  --set load.front_leg_mass_scale=1
amap=("${att[@]}" "--set" "motor_map.load_file=$out/learn_att/map.bin")
pi=("--set" "attitude_pi.enabled=true")
l1=("--set" "l1_adaptive.enabled=true")
off=("--set" "motor_map.mode=off")
baselines() {  # SETTING SCENARIO [--set ...]: every method without a map, each once
  local setting=$1 scenario=$2
  shift 2
  once "${setting}_mpc" "$scenario" "$@" "${off[@]}"
  once "${setting}_integral" "$scenario" "$@" "${off[@]}" --set mit_integral.enabled=true
  once "${setting}_pi" "$scenario" "$@" "${off[@]}" "${pi[@]}"
  once "${setting}_l1" "$scenario" "$@" "${off[@]}" "${l1[@]}"
  once "${setting}_l1_pi" "$scenario" "$@" "${off[@]}" "${l1[@]}" "${pi[@]}"
  if [[ $setting != step ]]; then  # the oracle knows a load that does not change
    once "${setting}_oracle" "$scenario" "$@" "${off[@]}" --set controller_knows_load=true
  fi
}
# in place, 10 kHz: baselines, then the map always on, then the on/off test of Fig. 9
baselines inplace "$exp/test_in_place.yaml" "${tuned[@]}" "${inplace[@]}"
run inplace_map "$exp/test_in_place.yaml" "${tuned[@]}" "${inplace[@]}" "${map[@]}" "${always_on[@]}"
run inplace_onoff "$exp/test_in_place.yaml" "${tuned[@]}" "${map[@]}"
run inplace_map_pi "$exp/test_in_place.yaml" "${tuned[@]}" "${inplace[@]}" "${map[@]}" \
  "${always_on[@]}" "${pi[@]}"
run inplace_att "$exp/test_in_place.yaml" "${tuned[@]}" "${inplace[@]}" "${amap[@]}" "${always_on[@]}"
# the same map looked up at 100 Hz and 500 Hz instead of 10 kHz: the rate comparison
run inplace_map_100hz "$exp/test_in_place.yaml" "${tuned[@]}" "${inplace[@]}" "${map[@]}" \
  "${always_on[@]}" --set motor_map.deploy_period_s=0.01
run inplace_map_500hz "$exp/test_in_place.yaml" "${tuned[@]}" "${inplace[@]}" "${map[@]}" \
  "${always_on[@]}" --set motor_map.deploy_period_s=0.002
# no disturbance: the nominal robot with and without the map it learned
once nominal_mpc "$exp/test_in_place.yaml" "${tuned[@]}" "${inplace[@]}" \
  --set load.front_leg_mass_scale=1 --set motor_map.mode=off
run nominal_map "$exp/test_in_place.yaml" "${tuned[@]}" "${inplace[@]}" \
  --set load.front_leg_mass_scale=1 --set "motor_map.load_file=$out/learn_nominal/map.bin" \
  "${always_on[@]}"
# walking at 1 m/s with the map trained in place; 0.5 and 1.5 m/s beside it
baselines walk "$exp/walk_1mps.yaml" "${tuned[@]}" "${walk[@]}"
run walk_map "$exp/walk_1mps.yaml" "${tuned[@]}" "${walk[@]}" "${map[@]}" "${always_on[@]}"
run walk_onoff "$exp/walk_1mps.yaml" "${tuned[@]}" "${map[@]}"
run walk_map_pi "$exp/walk_1mps.yaml" "${tuned[@]}" "${walk[@]}" "${map[@]}" "${always_on[@]}" "${pi[@]}"
run walk_att "$exp/walk_1mps.yaml" "${tuned[@]}" "${walk[@]}" "${amap[@]}" "${always_on[@]}"
for v in 0.5 1.5; do
  speed=("--set" "locomotion.command.vx_mps=$v")
  once "walk${v}_mpc" "$exp/walk_1mps.yaml" "${tuned[@]}" "${walk[@]}" "${speed[@]}" --set motor_map.mode=off
  run "walk${v}_map" "$exp/walk_1mps.yaml" "${tuned[@]}" "${walk[@]}" "${speed[@]}" "${map[@]}" \
    "${always_on[@]}"
done
# slopes, with never-ending learning from the in-place map, and from a fresh map
baselines slopes "$exp/slopes.yaml" "${tuned[@]}"
run slopes_map "$exp/slopes.yaml" "${tuned[@]}" "${map[@]}"
run slopes_fresh "$exp/slopes.yaml" "${tuned[@]}" --set 'motor_map.load_file=""'
run slopes_map_pi "$exp/slopes.yaml" "${tuned[@]}" "${map[@]}" "${pi[@]}"
run slopes_att "$exp/slopes.yaml" "${tuned[@]}" "${amap[@]}"
# the payload step while walking (the unloaded robot; 3 kg on at 10 s, off at 25 s); the
# maps learn on, from the ones learned on the unloaded robot
step=("$root/experiments/loads/payload_step_walk.yaml" "${tuned[@]}")
ne=("--set" "motor_map.mode=never_ending")
baselines step "${step[@]}"
run step_map "${step[@]}" "${ne[@]}" --set "motor_map.load_file=$out/learn_nominal/map.bin"
run step_map_pi "${step[@]}" "${ne[@]}" --set "motor_map.load_file=$out/learn_nominal/map.bin" "${pi[@]}"
run step_att "${step[@]}" "${ne[@]}" "${att[@]}" --set "motor_map.load_file=$out/learn_att_nominal/map.bin"

# --- the paper profile (the method as written), 10 kHz --------------------------------------
paper=("--set" "profile=paper")
run paper_learn "$exp/learn_in_place.yaml" "${paper[@]}"
pmap=("--set" "motor_map.load_file=$out/paper_learn/map.bin")
once paper_inplace_mpc "$exp/test_in_place.yaml" "${paper[@]}" "${inplace[@]}" --set motor_map.mode=off
run paper_inplace_map "$exp/test_in_place.yaml" "${paper[@]}" "${inplace[@]}" "${pmap[@]}" "${always_on[@]}"
run paper_inplace_onoff "$exp/test_in_place.yaml" "${paper[@]}" "${pmap[@]}"
for v in 0.5 1.0 1.5; do
  speed=("--set" "locomotion.command.vx_mps=$v")
  once "paper_walk${v}_mpc" "$exp/walk_1mps.yaml" "${paper[@]}" "${walk[@]}" "${speed[@]}" --set motor_map.mode=off
  run "paper_walk${v}_map" "$exp/walk_1mps.yaml" "${paper[@]}" "${walk[@]}" "${speed[@]}" "${pmap[@]}" \
    "${always_on[@]}"
done
run paper_walk_onoff "$exp/walk_1mps.yaml" "${paper[@]}" "${pmap[@]}"

# --- ablation: from the paper profile, one deviation at a time, and from the tuned profile,
# one of its choices undone at a time ------------------------------------------------------
# Learning as above; the tests at 2 ms physics with the map at 500 Hz (shorter runs, the
# same seeds), so that every row, the profiles' own included, is measured alike.
fast=("--set" "plant.physics_dt_s=0.002" "--set" "motor_map.deploy_period_s=0.002")
learn_only=()  # overrides for the learning run alone
base=("${paper[@]}")  # the profile a row starts from
ablate() {  # ROW [--set ...]: the overrides apply to the learning and the tests
  local row=$1
  shift
  local learned="$out/ablate_$row/learn"
  case $row in
    paper) learned="$out/paper_learn" ;;
    tuned) learned="$out/learn" ;;
    *) run "ablate_$row/learn" "$exp/learn_in_place.yaml" "${base[@]}" "$@" "${learn_only[@]}" ;;
  esac
  local m=("--set" "motor_map.load_file=$learned/map.bin")
  once "ablate_$row/inplace_mpc" "$exp/test_in_place.yaml" "${base[@]}" "$@" "${fast[@]}" \
    "${inplace[@]}" --set motor_map.mode=off
  run "ablate_$row/inplace_map" "$exp/test_in_place.yaml" "${base[@]}" "$@" "${fast[@]}" \
    "${inplace[@]}" "${m[@]}" "${always_on[@]}"
  once "ablate_$row/walk_mpc" "$exp/walk_1mps.yaml" "${base[@]}" "$@" "${fast[@]}" "${walk[@]}" \
    --set motor_map.mode=off
  run "ablate_$row/walk_map" "$exp/walk_1mps.yaml" "${base[@]}" "$@" "${fast[@]}" "${walk[@]}" \
    "${m[@]}" "${always_on[@]}"
}
ablate paper
ablate mirror --set motor_map.mirror_symmetric=true
ablate alpha --set "motor_map.map.alpha=[2,0,10]"
ablate scale --set "motor_map.map.input_scale=[1,10]"
ablate mpc_weights --set "locomotion.mpc.weights=[3,3,10,2,2,50,0,0,0.3,0.2,0.2,0.1]" \
  --set locomotion.mpc.alpha=1e-5
ablate linear --set motor_map.map.schedule=linear
learn_only=("--set" "duration_s=100" "--set" "log.metrics_start_s=80")
ablate epochs_980
learn_only=()
base=("${tuned[@]}")
ablate tuned
ablate tuned_no_mirror --set motor_map.mirror_symmetric=false
ablate tuned_alpha --set "motor_map.map.alpha=[1,1,5]"
ablate tuned_scale --set "motor_map.map.input_scale=[1,1]"
ablate tuned_mpc_weights --set "locomotion.mpc.weights=[0.25,0.25,10,2,2,50,0,0,0.3,0.2,0.2,0.1]" \
  --set locomotion.mpc.alpha=4e-5
