// A linear Kalman filter for the body's position and velocity (as in the MIT
// controller), from the IMU and leg kinematics. Orientation and angular velocity come
// straight from the IMU.
//
// State x (18) = [p_WB (3), v_WB (3), p_WF for 4 feet (12)], W frame. Per step dt:
//   p <- p + v dt,  v <- v + (R_WB a_B + g) dt,  feet held
// with process noise sigma^2 dt on each block (feet in swing get a huge one, so they
// follow the kinematics freely). Measurements (28), for each foot i:
//   p_WF,i - p_WB = R_WB p_BF,i(q)                          (leg kinematics)
//   v_WB = -R_WB (w_B x p_BF,i + J_i(q) qd_i)               (a stance foot does not move)
//   z of p_WF,i = the initial ground height (flat ground, as in the MIT filter)
// each with its standard deviation, made huge for a foot that is not both scheduled in
// stance and sensing contact. On sloped terrain use the ground truth instead.
#pragma once

#include <Eigen/Core>

#include "common/config.h"
#include "common/robot_state.h"
#include "common/sensors.h"
#include "model/robot_description.h"

namespace mmc::control {

struct KalmanParams {
  double sigma_position = 0.02;      // process, m / sqrt(s)
  double sigma_acceleration = 0.5;   // process, m/s^2 / sqrt(s)
  double sigma_foot = 0.002;         // process, stance feet, m / sqrt(s)
  double sigma_kinematics = 0.002;   // measurement, m
  double sigma_velocity = 0.05;      // measurement, m/s
  double sigma_height = 0.01;        // measurement, m
  double swing_factor = 1e4;         // scales the sigmas of a foot in swing

  template <class V>
  void Visit(V& v) {
    v("sigma_position", sigma_position, Range{1e-6, 10.0}, kMeterPerRootSecond);
    v("sigma_acceleration", sigma_acceleration, Range{1e-6, 100.0}, kMeterPerSecondSquaredPerRootSecond);
    v("sigma_foot", sigma_foot, Range{1e-6, 10.0}, kMeterPerRootSecond);
    v("sigma_kinematics", sigma_kinematics, Range{1e-6, 1.0}, kMeter);
    v("sigma_velocity", sigma_velocity, Range{1e-6, 10.0}, kMeterPerSecond);
    v("sigma_height", sigma_height, Range{1e-6, 1.0}, kMeter);
    v("swing_factor", swing_factor, Range{1.0, 1e8}, kUnitless);
  }
};

class KalmanEstimator {
 public:
  // `robot` must outlive the estimator; its leg chains give the foot kinematics.
  KalmanEstimator(const KalmanParams& params, const model::RobotDescription& robot);

  // Starts from a known state (the initial pose).
  void Reset(const RobotState& s);

  // One filter step of dt; `stance` marks the feet trusted to be on the ground.
  // Writes the full estimated RobotState.
  void Update(const SensorData& m, const std::array<bool, kNumLegs>& stance, double dt,
              RobotState* out);

  template <class A>
  void State(A& ar) {
    ar(p_BF_)(x_)(P_)(ground_z_);
  }

 private:
  KalmanParams params_;
  const model::RobotDescription* robot_;
  LegVectors p_BF_ = ZeroLegVectors();  // this step's leg kinematics, for the measurement and the output
  Eigen::Matrix<double, 18, 1> x_;
  Eigen::Matrix<double, 18, 18> P_;
  double ground_z_ = 0.0;
};

}  // namespace mmc::control
