// Convex MPC on a single rigid body (Di Carlo et al. 2018).
//
// State x (13) = [roll, pitch, yaw, p_W (3), w_W (3), v_W (3), -g], with p_W the centre of
// mass, p_WB + R_WB c_B for the nominal model's COM offset c_B; inputs are the
// ground-reaction forces f_i (3 per foot, in W, on the robot). Continuous dynamics over
// step k of the horizon, with the yaw psi held:
//   d(rpy)/dt = Rz(psi)^T w,  dp/dt = v,
//   dw/dt = I_W^-1 sum r_i(k) x f_i + a_w,  dv/dt = sum f_i / m + g + a_v  (I_W = Rz I_B Rz^T),
// with (a_w, a_v) a known disturbance the command may carry (zero without one), entered
// through the constant state -g.
// Lever arms r_i(k) = p_i(k) - p(k), by `lever_arms`:
//   held       r_i(k) = p_WF_i - p_W now, for every step (Di Carlo et al.; MIT's code)
//   predicted  p(k) = p_W + v_des (k + 1/2) dt, the COM moving with the command, and
//              p_i(k) the foothold the foot pushes on during step k: where it stands, the
//              swing planner's footstep for a foot in the air, and one stride
//              (v_des T_gait) beyond that for each later touchdown in the horizon.
// Held lever arms misplace a walking robot's feet in the prediction (planted feet stay
// ahead of a body that moves on; a foot in the air counts where it is, not where it will
// land), which biased the plan nose-down with speed (docs/WALKING.md).
// Zero-order hold, exact because A^3 = 0 and A^2 B = 0:
//   A_d = I + A dt + A^2 dt^2 / 2,  B_d(k) = B(k) dt + A B(k) dt^2 / 2.
// Condensed over N steps, X = A_qp x0 + B_qp U with block (i, k) of B_qp = A_d^(i-k) B_d(k),
//   H = 2 (B_qp^T S B_qp + alpha I),  g = 2 B_qp^T S (A_qp x0 - X_ref)
// with S = diag(Q) per step. Forces of feet in swing at a step are removed from U. Each
// stance foot and step has the friction pyramid |f_x|, |f_y| <= mu f_z and
// 0 <= f_z <= f_max. The object copies as a whole: a copy is an independent MPC.
#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>

#include "common/config.h"
#include "common/robot_state.h"
#include "control/body_model.h"
#include "qp/dual_active_set.h"

namespace mmc::control {

inline constexpr int kMaxHorizon = 30;
using ContactPlan = std::array<std::array<bool, kNumLegs>, kMaxHorizon>;

enum class LeverArms { kHeld, kPredicted };
inline constexpr Names<LeverArms, 2> kLeverArmsNames = {{{LeverArms::kHeld, "held"},
                                                         {LeverArms::kPredicted, "predicted"}}};

// The weights' units: the inverse square of each error's, rpy (rad), p (m), w (rad/s), v (m/s).
inline const Units kMpcWeightUnits = {kUnitless,        kUnitless,        kUnitless,
                                      kPerMeterSquared, kPerMeterSquared, kPerMeterSquared,
                                      kSecondSquared,   kSecondSquared,   kSecondSquared,
                                      kSecondSquaredPerMeterSquared, kSecondSquaredPerMeterSquared,
                                      kSecondSquaredPerMeterSquared};

struct MpcParams {
  double period_s = 0.026;   // dt_mpc: also the discretisation step
  int horizon = 10;
  // roll, pitch, yaw, x, y, z, wx, wy, wz, vx, vy, vz. MIT's roll and pitch weights are
  // 0.25 and their alpha 4e-5; on our MuJoCo model those leave the nominal robot leaning
  // nose-down in a trot, so roll and pitch are retuned to 3 and alpha to 1e-5
  // (docs/METHOD.md, "Two profiles", has the measured effect).
  std::array<double, 12> weights = {3, 3, 10, 2, 2, 50, 0, 0, 0.3, 0.2, 0.2, 0.1};
  double alpha = 1e-5;       // force regularisation
  double f_max_n = 120.0;
  double max_lead_m = 0.1;   // the reference start stays this close to the body
  LeverArms lever_arms = LeverArms::kPredicted;  // see above

  template <class V>
  void Visit(V& v) {
    v("period_s", period_s, Range{0.001, 0.2}, kSecond);
    v("horizon", horizon, Range{1, kMaxHorizon}, kCount);
    v("weights", weights, Range{0.0, 1e6}, kMpcWeightUnits);
    v("alpha", alpha, Range{0.0, 1.0}, kPerNewtonSquared);
    v("f_max_n", f_max_n, Range{1.0, 2000.0}, kNewton);
    v("max_lead_m", max_lead_m, Range{0.0, 10.0}, kMeter);
    v("lever_arms", lever_arms, kLeverArmsNames);
  }
};

// What the body should do: velocities in the yaw-aligned frame and the ground height.
struct MpcCommand {
  Vec3 v_des = Vec3::Zero();   // (forward, left, up) m/s in the yaw frame
  double yaw_rate = 0.0;       // rad/s
  double ground_z_m = 0.0;     // ground height under the body
  Vec3 rpy_ref = Vec3::Zero(); // roll and pitch references (+ nose-down), rad; yaw unused
  // for predicted lever arms: where each foot pushes next (its position in stance, its
  // footstep in swing), in W, and the gait period that spaces later footholds
  LegVectors foothold_W = ZeroLegVectors();
  double gait_period_s = 0.0;
  // the disturbance the model adds, in W: angular (rad/s^2) and linear (m/s^2)
  Vec3 dw_dt_W = Vec3::Zero();
  Vec3 dv_dt_W = Vec3::Zero();

  template <class A>
  void State(A& ar) {
    ar(v_des)(yaw_rate)(ground_z_m)(rpy_ref)(foothold_W)(gait_period_s)(dw_dt_W)(dv_dt_W);
  }
};

class ConvexMpc {
 public:
  ConvexMpc(const MpcParams& params, const BodyModel& body);

  void Reset(const RobotState& s);

  // Builds and solves the QP; returns false (and zero forces) if the QP failed.
  bool Update(const RobotState& s, const ContactPlan& contact, const MpcCommand& cmd);

  // Ground-reaction force on the robot at foot i, in W, N, for the current step.
  const LegVectors& forces() const { return f_W_; }
  double period_s() const { return params_.period_s; }
  const MpcParams& params() const { return params_; }
  const qp::QpProblem& problem() const { return qp_; }
  const qp::QpResult& result() const { return result_; }
  // The reference state for step k + 1 (its position is the COM's).
  const Eigen::Matrix<double, 13, 1>& reference(int k) const { return x_ref_[k]; }
  const Vec3& com_offset_B() const { return body_.com_B; }
  // The last Update's model: A_d (13 x 13), B_d(k) (13 x 12, foot i in columns 3i..3i+2)
  // for step k; the condensed B_qp (13 N x n_var); the QP variable index of the force of
  // foot i at step k (its 3 components from there), -1 for a foot in swing.
  const Eigen::Matrix<double, 13, 13>& a_d() const { return Ad_; }
  const Eigen::Matrix<double, 13, 12>& b_d(int k) const { return Bd_[k]; }
  const Eigen::MatrixXd& b_qp() const { return Bqp_; }
  int variable(int k, int leg) const { return column_[k * kNumLegs + leg]; }
  const BodyModel& body() const { return body_; }
  // The checkpoint's fields (common/state_io.h): the reference; the QP is rebuilt each call.
  template <class A>
  void State(A& ar) {
    ar(p_des_)(yaw_des_)(f_W_)(x_ref_);
  }

 private:
  // A_d, and B_d(k) for every step from the lever arms of the plan.
  void Discretise(const RobotState& s, const Vec3& p_com, const ContactPlan& contact,
                  const MpcCommand& cmd, const Vec3& v_des_W);

  // constant after construction
  MpcParams params_;
  BodyModel body_;
  Eigen::VectorXd s_diag_;
  // state
  Vec3 p_des_ = Vec3::Zero();    // integrated reference position
  double yaw_des_ = 0.0;
  LegVectors f_W_ = ZeroLegVectors();
  std::array<Eigen::Matrix<double, 13, 1>, kMaxHorizon> x_ref_;
  // workspace
  qp::DualActiveSetSolver solver_;
  qp::QpProblem qp_;
  qp::QpResult result_;
  Eigen::Matrix<double, 13, 13> Ad_;
  std::array<Eigen::Matrix<double, 13, 12>, kMaxHorizon> Bd_;
  std::array<Eigen::Matrix<double, 13, 13>, kMaxHorizon + 1> Apow_;
  Eigen::MatrixXd Bqp_;          // 13 N x (3 stance feet-steps)
  Eigen::VectorXd err_;
  std::array<int, kMaxHorizon * kNumLegs> column_{};  // variable index of (step, leg), -1 if swing
};

}  // namespace mmc::control
