# The faults study: what a real robot's imperfections do to every method, front legs x2,
# in place and at 1 m/s, with the Kalman estimator (the sensors reach the controller
# only through it). Each fault alone (docs/MODEL.md, "Faults a real robot has"), and the
# realistic profile:
#   ideal       no fault: the reference
#   noise       the IMU's white noise at the realistic profile's levels
#   gyro_bias   a constant gyro bias of 0.02 rad/s about x and y
#   mount       the IMU mounted pitched by 0.035 rad (2 deg)
#   encoders    98304 counts per joint revolution, 0.05 rad/s of noise on the rates
#   delay       2 ms each way between sensors, controller and motors
#   weak_motor  the left front knee at half its torque from 8 s
#   push        30 % of the loaded robot's weight (33.5 N) sideways for 0.1 s at 8 s
#   ice         friction 0.2 under the robot at the start (x in [-0.5, 0.5] m) and over
#               a metre at x in [8, 9] m, which the walk crosses
#   realistic   plant.profile: realistic
# Methods: MPC-WBIC alone, MIT's speed-gated integral, the attitude PI, L1-adaptive,
# L1 + PI (deterministic: seed 1, or 10 seeds under a random fault), and the pitch map
# learned in place on the fault-free robot (with the Kalman estimator), deployed as a
# static lookup (`map`) and learning on (`map_ne`, the paper's never-ending rule); under
# the realistic profile also the map learned under it (`map_own`).
# Part of scripts/reproduce.sh; scripts/results.py reads its table (docs/RESULTS.md,
# "Faults").
name: faults
scenario: ../paper/test_in_place.yaml
seeds: 10
layout: "{fault}/{speed}/seed_{seed}/{point}"
set: [profile=tuned, estimator.type=kalman, duration_s=20]
defs:
  off: &off [motor_map.mode=off]
  on: &on [motor_map.enabled=true, "motor_map.toggle_times_s=[]"]
  ideal_map: &ideal_map ["motor_map.load_file={point:learn@fault=ideal,speed=inplace}/map.bin"]
  learning: &learning [duration_s=102, log.metrics_start_s=82]
grid:
  fault:
    ideal: []
    noise: [plant.gyro_noise_rad_s=0.005, plant.accel_noise_mps2=0.005, plant.orientation_noise_rad=0.003]
    gyro_bias: ["plant.gyro_bias_rad_s=[0.02, 0.02, 0]"]
    mount: ["plant.imu_mount_rpy_rad=[0, 0.035, 0]"]
    encoders: [plant.encoder_counts_per_rev=98304, plant.encoder_rate_noise_rad_s=0.05]
    delay: [plant.sensor_delay_steps=20, plant.actuation_delay_steps=20]
    weak_motor: ["plant.motor_faults=[{joint: 5, torque_fraction: 0.5, t_s: 8}]"]
    push: ["push_events=[{t_s: 8, duration_s: 0.1, force_n: [0, 33.5, 0], frame: body}]"]
    ice: ["terrain.patches=[{x_m: [-0.5, 0.5], y_m: [-1, 1], friction: 0.2}, {x_m: [8, 9], y_m: [-1, 1], friction: 0.2}]"]
    realistic: [plant.profile=realistic]
  speed:
    inplace: [log.metrics_start_s=5]
    walk: [locomotion.command.vx_mps=1.0, locomotion.command.ramp_s=1.0, log.metrics_start_s=4]
points:
  - {name: learn, scenario: ../paper/learn_in_place.yaml, grid: {fault: [ideal, realistic], speed: [inplace]},
     set: [*learning]}
  # a method without randomness needs one seed where the fault has none either
  - {name: mpc, grid: {fault: [ideal, gyro_bias, mount, delay, weak_motor, push, ice]}, seeds: [1], set: [*off]}
  - {name: integral, grid: {fault: [ideal, gyro_bias, mount, delay, weak_motor, push, ice]}, seeds: [1],
     set: [*off, mit_integral.enabled=true]}
  - {name: pi, grid: {fault: [ideal, gyro_bias, mount, delay, weak_motor, push, ice]}, seeds: [1],
     set: [*off, attitude_pi.enabled=true]}
  - {name: l1, grid: {fault: [ideal, gyro_bias, mount, delay, weak_motor, push, ice]}, seeds: [1],
     set: [*off, l1_adaptive.enabled=true]}
  - {name: l1_pi, grid: {fault: [ideal, gyro_bias, mount, delay, weak_motor, push, ice]}, seeds: [1],
     set: [*off, l1_adaptive.enabled=true, attitude_pi.enabled=true]}
  - {name: mpc_r, grid: {fault: [noise, encoders, realistic]}, set: [*off]}
  - {name: integral_r, grid: {fault: [noise, encoders, realistic]}, set: [*off, mit_integral.enabled=true]}
  - {name: pi_r, grid: {fault: [noise, encoders, realistic]}, set: [*off, attitude_pi.enabled=true]}
  - {name: l1_r, grid: {fault: [noise, encoders, realistic]}, set: [*off, l1_adaptive.enabled=true]}
  - {name: l1_pi_r, grid: {fault: [noise, encoders, realistic]},
     set: [*off, l1_adaptive.enabled=true, attitude_pi.enabled=true]}
  - {name: map, set: [*on, *ideal_map]}
  - {name: map_ne, set: [*on, *ideal_map, motor_map.mode=never_ending]}
  - {name: map_own, grid: {fault: [realistic]}, set: [*on, "motor_map.load_file={point:learn@speed=inplace}/map.bin"]}

# The tables of docs/RESULTS.md ("Faults") and the README (scripts/sweeplib/tables.py).
tables:
  - name: faults
    title: "Faults: a real robot's sensors, motors and world"
    caption: "`experiments/sweeps/faults.yaml`, the tuned profile with the Kalman estimator, front legs x2, 20
      s; each fault alone (docs/MODEL.md) and the realistic profile. The maps were learned in place on the
      fault-free robot (`map_own`: under the realistic profile). 10 seeds for a map and under a random fault,
      one run otherwise. Each cell: the RMS attitude error (mean ± sd over seeds), then the worst seed's peak
      abs(pitch) / abs(roll), deg; falls in bold."
    across: {axis: speed, section: "### {label}", labels: {inplace: In place, walk: At 1 m/s}}
    rows: &faults
      - {label: "no fault (the Kalman estimator on perfect sensors)", point: [mpc, mpc_r], where: {fault: ideal}, key: ideal}
      - {label: "IMU white noise (0.005 rad/s, 0.005 m/s^2, 0.003 rad)", point: [mpc, mpc_r], where: {fault: noise}, key: noise}
      - {label: "gyro bias 0.02 rad/s about x and y", point: [mpc, mpc_r], where: {fault: gyro_bias}, key: gyro_bias}
      - {label: "IMU mounted pitched 0.035 rad (2 deg)", point: [mpc, mpc_r], where: {fault: mount}, key: mount}
      - {label: "encoders: 98304 counts/rev, 0.05 rad/s rate noise", point: [mpc, mpc_r], where: {fault: encoders}, key: encoders}
      - {label: "2 ms of delay each way", point: [mpc, mpc_r], where: {fault: delay}, key: delay}
      - {label: "left front knee at half torque from 8 s", point: [mpc, mpc_r], where: {fault: weak_motor}, key: weak_motor}
      - {label: "push: 33.5 N (30 % of the weight) sideways for 0.1 s at 8 s", point: [mpc, mpc_r], where: {fault: push}, key: push}
      - {label: "ice (friction 0.2) under the start and over x in [8, 9] m", point: [mpc, mpc_r], where: {fault: ice}, key: ice}
      - {label: "plant.profile: realistic", point: [mpc, mpc_r], where: {fault: realistic}, key: realistic}
    columns:
      - {head: fault, value: label}
      - {head: "MPC-WBIC alone", point: [mpc, mpc_r], key: mpc, value: template, missing: "", text: "{rms} ({peak}){fell}",
         parts: {rms: {value: stats, metric: steady.rms_attitude_deg},
                 peak: {value: worst, all: true, metric: [steady.peak_abs_pitch_deg, steady.peak_abs_roll_deg]},
                 fell: {value: falls, text: " **{fell} of {runs} fell**", zero: ""}}}
      - {head: "MIT's integral", point: [integral, integral_r], key: integral, value: template, missing: "", text: "{rms} ({peak}){fell}",
         parts: {rms: {value: stats, metric: steady.rms_attitude_deg},
                 peak: {value: worst, all: true, metric: [steady.peak_abs_pitch_deg, steady.peak_abs_roll_deg]},
                 fell: {value: falls, text: " **{fell} of {runs} fell**", zero: ""}}}
      - {head: "attitude PI", point: [pi, pi_r], key: pi, value: template, missing: "", text: "{rms} ({peak}){fell}",
         parts: {rms: {value: stats, metric: steady.rms_attitude_deg},
                 peak: {value: worst, all: true, metric: [steady.peak_abs_pitch_deg, steady.peak_abs_roll_deg]},
                 fell: {value: falls, text: " **{fell} of {runs} fell**", zero: ""}}}
      - {head: "L1-adaptive", point: [l1, l1_r], key: l1, value: template, missing: "", text: "{rms} ({peak}){fell}",
         parts: {rms: {value: stats, metric: steady.rms_attitude_deg},
                 peak: {value: worst, all: true, metric: [steady.peak_abs_pitch_deg, steady.peak_abs_roll_deg]},
                 fell: {value: falls, text: " **{fell} of {runs} fell**", zero: ""}}}
      - {head: "L1 + PI", point: [l1_pi, l1_pi_r], key: l1_pi, value: template, missing: "", text: "{rms} ({peak}){fell}",
         parts: {rms: {value: stats, metric: steady.rms_attitude_deg},
                 peak: {value: worst, all: true, metric: [steady.peak_abs_pitch_deg, steady.peak_abs_roll_deg]},
                 fell: {value: falls, text: " **{fell} of {runs} fell**", zero: ""}}}
      - {head: "pitch map, static", point: map, key: map, value: template, missing: "", text: "{rms} ({peak}){fell}",
         parts: {rms: {value: stats, metric: steady.rms_attitude_deg},
                 peak: {value: worst, all: true, metric: [steady.peak_abs_pitch_deg, steady.peak_abs_roll_deg]},
                 fell: {value: falls, text: " **{fell} of {runs} fell**", zero: ""}}}
      - {head: "pitch map, never-ending", point: map_ne, key: map_ne, value: template, missing: "", text: "{rms} ({peak}){fell}",
         parts: {rms: {value: stats, metric: steady.rms_attitude_deg},
                 peak: {value: worst, all: true, metric: [steady.peak_abs_pitch_deg, steady.peak_abs_roll_deg]},
                 fell: {value: falls, text: " **{fell} of {runs} fell**", zero: ""}}}
      - {head: "pitch map learned under the fault", point: map_own, key: map_own, value: template, missing: "", text: "{rms} ({peak}){fell}",
         parts: {rms: {value: stats, metric: steady.rms_attitude_deg},
                 peak: {value: worst, all: true, metric: [steady.peak_abs_pitch_deg, steady.peak_abs_roll_deg]},
                 fell: {value: falls, text: " **{fell} of {runs} fell**", zero: ""}}}
  - name: faults.recovery
    title: "Recovery after an event"
    level: 3
    caption: "From the push, or the motor's weakening, until the stride-averaged pitch and roll stay within
      0.5 deg for 2 s: median / worst seed; never: not within the run (the front legs' lean alone keeps
      MPC-WBIC alone outside the band)."
    rows:
      - {label: push, speed: inplace, point: mpc, where: {fault: push, speed: inplace}, events: push_events}
      - {label: push, speed: walk, point: mpc, where: {fault: push, speed: walk}, events: push_events}
      - {label: weak_motor, speed: inplace, point: mpc, where: {fault: weak_motor, speed: inplace}, events: motor_faults}
      - {label: weak_motor, speed: walk, point: mpc, where: {fault: weak_motor, speed: walk}, events: motor_faults}
    columns:
      - {head: event, value: label}
      - {head: speed, value: text, of: speed}
      - {head: "MPC-WBIC alone", point: [mpc, mpc_r], value: settle}
      - {head: "MIT's integral", point: [integral, integral_r], value: settle}
      - {head: "attitude PI", point: [pi, pi_r], value: settle}
      - {head: "L1-adaptive", point: [l1, l1_r], value: settle}
      - {head: "L1 + PI", point: [l1_pi, l1_pi_r], value: settle}
      - {head: "pitch map, static", point: map, value: settle}
      - {head: "pitch map, never-ending", point: map_ne, value: settle}
  - name: faults.readme
    rows:
      - {label: "no fault, in place", point: [mpc, mpc_r], where: {fault: ideal, speed: inplace}}
      - {label: "IMU pitched 2 deg, in place", point: [mpc, mpc_r], where: {fault: mount, speed: inplace}}
      - {label: "2 ms delay each way, 1 m/s", point: [mpc, mpc_r], where: {fault: delay, speed: walk}}
      - {label: "a knee at half torque, in place", point: [mpc, mpc_r], where: {fault: weak_motor, speed: inplace}}
      - {label: "push of 30 % of the weight, 1 m/s", point: [mpc, mpc_r], where: {fault: push, speed: walk}}
      - {label: "ice patch, 1 m/s", point: [mpc, mpc_r], where: {fault: ice, speed: walk}}
      - {label: "realistic profile, in place", point: [mpc, mpc_r], where: {fault: realistic, speed: inplace}}
      - {label: "realistic profile, 1 m/s", point: [mpc, mpc_r], where: {fault: realistic, speed: walk}}
    columns:
      - {head: "front legs x2: RMS attitude error, mean ± sd (worst seed's peak abs(pitch) or abs(roll)), deg;
          falls", value: label}
      - {head: "MPC-WBIC alone", point: [mpc, mpc_r], value: template, text: "{rms} (peak {peak}), {fell} fell",
         parts: {rms: {value: stats, metric: steady.rms_attitude_deg}, fell: {value: falls},
                 peak: {value: worst, all: true, together: true, metric: [steady.peak_abs_pitch_deg, steady.peak_abs_roll_deg]}}}
      - {head: "attitude PI", point: [pi, pi_r], value: template, text: "{rms} (peak {peak}), {fell} fell",
         parts: {rms: {value: stats, metric: steady.rms_attitude_deg}, fell: {value: falls},
                 peak: {value: worst, all: true, together: true, metric: [steady.peak_abs_pitch_deg, steady.peak_abs_roll_deg]}}}
      - {head: "L1 + PI", point: [l1_pi, l1_pi_r], value: template, text: "{rms} (peak {peak}), {fell} fell",
         parts: {rms: {value: stats, metric: steady.rms_attitude_deg}, fell: {value: falls},
                 peak: {value: worst, all: true, together: true, metric: [steady.peak_abs_pitch_deg, steady.peak_abs_roll_deg]}}}
      - {head: "pitch map, static", point: map, value: template, text: "{rms} (peak {peak}), {fell} fell",
         parts: {rms: {value: stats, metric: steady.rms_attitude_deg}, fell: {value: falls},
                 peak: {value: worst, all: true, together: true, metric: [steady.peak_abs_pitch_deg, steady.peak_abs_roll_deg]}}}
      - {head: "pitch map, never-ending", point: map_ne, value: template, text: "{rms} (peak {peak}), {fell} fell",
         parts: {rms: {value: stats, metric: steady.rms_attitude_deg}, fell: {value: falls},
                 peak: {value: worst, all: true, together: true, metric: [steady.peak_abs_pitch_deg, steady.peak_abs_roll_deg]}}}
