add_library(mmc_control
  stand_up/stand_up.cc
  gait/gait.cc
  estimator/ground_plane.cc
  estimator/kalman.cc
  mpc/convex_mpc.cc
  swing/swing.cc
  wbc/wbic.cc
  leg/leg_controller.cc
  locomotion/locomotion.cc
  mmc/attitude_motor_map.cc
  compensators/attitude_pi.cc
  compensators/l1_adaptive.cc
  compensators/mit_integral.cc
  compensators/registry.cc)
mmc_layer(mmc_control control)
target_link_libraries(mmc_control PUBLIC mmc_model mmc_qp mmc_motormap mmc_common)
