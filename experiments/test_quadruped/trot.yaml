# The second quadruped trotting under the same stack, from its robot YAML alone;
# --set locomotion.command.vx_mps=0.5 walks it.
name: test_quadruped_trot
seed: 1
duration_s: 20.0
robot: ../../models/test_quadruped/robot.yaml
controller: locomotion
initial:
  p_WB_m: [0.0, 0.0, 0.36]
locomotion:
  gait: trot
  command:
    ramp_s: 1.0
log:
  period_s: 0.01
  metrics_start_s: 5.0
