# The owner's bench, second half: the host again, with an mmc_ctrl that deploys the map
# the first half learned:
#   cheetah-mmc run experiments/mit/bench/deploy.yaml --out out/bench_deploy
#   mmc_ctrl m s --parameters experiments/mit/bench/deploy.mmc.yaml --map out/bench/map.bin
# The gamepad: the map off (B) until 10 s, on (A) until 20 s, off (B) until 25 s, on again.
name: mit_bench_deploy
seed: 1
duration_s: 30.0
controller: locomotion
locomotion:
  backend: mit_ctrl
estimator:
  type: kalman  # MIT's own, in mmc_ctrl
plant:
  engine: mit
load:
  front_leg_mass_scale: 2.0
mit_ctrl:
  stand_at_s: 3.5
  walk_at_s: 6.5
  map_switch:
    - {t_s: 0.0, on: false}
    - {t_s: 10.0, on: true}
    - {t_s: 20.0, on: false}
    - {t_s: 25.0, on: true}
safety:
  arm_after_s: 6.5  # MIT's start-up lays the robot down first
log:
  period_s: 0.002
  metrics_start_s: 10.0
  window_settle_s: 2.0
