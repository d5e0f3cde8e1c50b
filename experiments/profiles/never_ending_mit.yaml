# The recommended never-ending setting beside MIT's controller: the same map, its
# deployed output not low-passed (motor_map.output_filter_cycles 0). Beside our
# controller the one-cycle filter keeps the deployed map from following the trot's own
# pitch ripple; beside MIT's, whose attitude control is softer, its lag turns the map's
# answer to the robot's slow roll and pitch swings into a push that feeds them, and a map
# that learned without rocking the robot rocks it once deployed. Learning is unchanged:
# the filter acts on a deployed map only. The plants study compares the two
# (docs/MIT_BACKEND.md, "Two controllers on two plants").
profile: never_ending
motor_map:
  output_filter_cycles: 0
