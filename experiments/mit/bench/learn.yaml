# The owner's bench, first half: this run is the simulator host. It plays MIT's simulator
# dynamics (plant.engine: mit) with the front legs' mass doubled, and drives an mmc_ctrl
# started by hand in its own process (locomotion.backend: mit_ctrl):
#   cheetah-mmc run experiments/mit/bench/learn.yaml --out out/bench_learn
#   mmc_ctrl m s --parameters experiments/mit/bench/learn.mmc.yaml --map out/bench/map.bin
# The gamepad, by the scenario's clock: the map switched off (B) at once, MIT's recovery
# stand at 3.5 s, its trot at 6.5 s, the map on (A) at 10 s; mmc_ctrl's map learns from
# then on and is saved to its map file every 10 s and when the host ends the run.
name: mit_bench_learn
seed: 1
duration_s: 60.0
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
safety:
  arm_after_s: 6.5  # MIT's start-up lays the robot down first
log:
  period_s: 0.01
  metrics_start_s: 40.0
