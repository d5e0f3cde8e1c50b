# Stand up from lying folded on the ground, then hold (joint PD, Kp 80, Kd 1).
name: stand_up
seed: 1
duration_s: 5.0
controller: stand_up
initial:
  posture: folded
stand_up:
  kp: 80.0
  kd: 1.0
  rise_time_s: 1.5
safety:
  arm_after_s: 2.5
log:
  period_s: 0.01
  metrics_start_s: 4.0
