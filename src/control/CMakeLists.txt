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
  compensation/compensator_stack.cc
  compensation/stance_projection.cc)
mmc_layer(mmc_control control)
target_link_libraries(mmc_control PUBLIC mmc_model mmc_qp mmc_common)
