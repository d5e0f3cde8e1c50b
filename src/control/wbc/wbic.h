// Whole-body impulse control (Kim et al. 2019) on the NOMINAL MuJoCo model.
//
// Generalised coordinates are MuJoCo's: qd = [v_W (3), w_B (3), joint rates (12)], nv = 18
// (the robot description checks that the model has no other degree of freedom).
// Tasks, by priority: stance-foot contact (J_c), body orientation, body position, swing
// feet. With N_0 = I and J_pre,i = J_i N_(i-1):
//   kinematic pass (pseudo-inverse J^+ = J^T (J J^T)^+), starting from the contact null space
//   (N_i = N_(i-1) (I - J_pre,i^+ J_pre,i)):
//     dq_i  = dq_(i-1) + J_pre,i^+ (e_i - J_i dq_(i-1)),   qd_i = qd_(i-1) + J_pre,i^+ (xd_i - J_i qd_(i-1))
//   acceleration pass (dynamically consistent J_bar = M^-1 J^T (J M^-1 J^T)^+):
//     qdd_i = qdd_(i-1) + J_bar_pre,i (xdd_cmd,i - J_i qdd_(i-1)),  xdd_cmd = a + Kp e + Kd (xd_des - xd)
//   (the J_dot qd terms are zero for the body tasks and neglected for the feet).
// Each task is data (its Jacobian, the columns where that Jacobian is not zero, and its
// targets), so the passes multiply only those columns: the body's tasks touch the six
// floating-base columns, a foot's the base's and its leg's. The projectors are idempotent
// (the kinematic one orthogonally, the dynamic one in the M^-1 inner product), so
// N_(i-1) J_pre,i^+ = J_pre,i^+ and N_(i-1) J_bar_pre,i = J_bar_pre,i, and each update is
// N_i = N_(i-1) - J_pre,i^+ J_pre,i. M^-1 uses the tree: the legs' joints do not couple,
// so with the base block A (6 x 6), the legs' D = blockdiag(D_l) (3 x 3 each) and B (6 x 12),
//   S = A - B D^-1 B^T,   M^-1 = [S^-1, -S^-1 B D^-1; -D^-1 B^T S^-1, D^-1 + D^-1 B^T S^-1 B D^-1].
// The QP relaxes the base acceleration and the reaction forces around the MPC's:
//   min  w_fb |d_fb|^2 + w_f |d_f|^2
//   s.t. rows 0..5 of  M (qdd + [d_fb; 0]) + h = J_c^T (f_mpc + d_f)
//        friction pyramid and 0 <= f_z <= f_z_max on f = f_mpc + d_f
// solved over d_f alone, the equality rows giving d_fb (wbic.cc).
// and the joint torques are the joint rows of M qdd + h - J_c^T f. M, h = C + g and the
// Jacobians come from MuJoCo, evaluated on the nominal model at the estimated state.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <array>

#include "common/config.h"
#include "common/robot_state.h"
#include "control/swing/swing.h"
#include "model/mujoco_ptr.h"
#include "model/robot_description.h"
#include "qp/dual_active_set.h"

namespace mmc::control {

struct WbicParams {
  double period_s = 0.002;     // 500 Hz
  double kp_ori = 100.0, kd_ori = 10.0;
  double kp_pos = 100.0, kd_pos = 10.0;
  double kp_swing = 500.0, kd_swing = 10.0;
  double w_base = 0.1;         // QP weight on the base-acceleration relaxation
  double w_force = 1.0;        // QP weight on the force relaxation
  double fz_max_n = 1500.0;

  template <class V>
  void Visit(V& v) {
    v("period_s", period_s, Range{1e-4, 0.05}, Fixed(kSecond, "the control rate, whole physics steps"));
    v("kp_ori", kp_ori, Range{0.0, 1e4}, kPerSecondSquared);
    v("kd_ori", kd_ori, Range{0.0, 1e3}, kPerSecond);
    v("kp_pos", kp_pos, Range{0.0, 1e4}, kPerSecondSquared);
    v("kd_pos", kd_pos, Range{0.0, 1e3}, kPerSecond);
    v("kp_swing", kp_swing, Range{0.0, 1e5}, kPerSecondSquared);
    v("kd_swing", kd_swing, Range{0.0, 1e3}, kPerSecond);
    v("w_base", w_base, Range{1e-6, 1e6}, kPerAccelerationSquared);
    v("w_force", w_force, Range{1e-6, 1e6}, kPerNewtonSquared);
    v("fz_max_n", fz_max_n, Range{1.0, 1e5}, kNewton);
  }
};

struct WbicCommand {
  Vec3 rpy_des = Vec3::Zero();   // body orientation, rad
  Vec3 w_des_W = Vec3::Zero();   // body angular velocity, rad/s
  Vec3 p_des_W = Vec3::Zero();   // body position, m
  Vec3 v_des_W = Vec3::Zero();   // body velocity, m/s
  std::array<bool, kNumLegs> stance{};
  LegVectors f_mpc_W = ZeroLegVectors();    // MPC reaction forces on the robot, N
  std::array<FootTarget, kNumLegs> swing{};  // targets of the swing feet, W
};

struct WbicOutput {
  using VecN = Eigen::Matrix<double, 6 + kNumJoints, 1>;
  Vec12 tau_ff = Vec12::Zero();   // joint torques, N m
  Vec12 q_des = Vec12::Zero();    // joint position targets, rad
  Vec12 qd_des = Vec12::Zero();   // joint velocity targets, rad/s
  LegVectors f_W = ZeroLegVectors();  // reaction forces after the QP, N
  // the passes' results, in MuJoCo's generalised coordinates
  VecN dq = VecN::Zero();         // position step of the kinematic pass
  VecN qd_cmd = VecN::Zero();     // velocity of the kinematic pass
  VecN qdd_cmd = VecN::Zero();    // acceleration of the task hierarchy, before the QP
  VecN qdd = VecN::Zero();        // after the QP's base relaxation: M qdd + h = S^T tau + J_c^T f
  bool qp_ok = false;

  template <class A>
  void State(A& ar) {
    ar(tau_ff)(q_des)(qd_des)(f_W)(dq)(qd_cmd)(qdd_cmd)(qdd)(qp_ok);
  }
};

class Wbic {
 public:
  // `nominal` is the controller's model and `robot` its description: both must outlive
  // the Wbic and are never written. mu: the friction coefficient of the pyramid.
  Wbic(const mjModel* nominal, const model::RobotDescription& robot, const WbicParams& params,
       double mu);

  // Allocates nothing once the contact count has been seen.
  void Update(const RobotState& s, const WbicCommand& cmd, WbicOutput* out);

  const qp::QpProblem& qp_problem() const { return qp_; }

  // M^-1 of a floating-base tree's mass matrix by the block structure above: the base's
  // six columns from base_col, each leg's three from leg_cols[leg].
  static void InvertTreeMassMatrix(const Eigen::Matrix<double, 6 + kNumJoints, 6 + kNumJoints>& M, int base_col,
                                   const std::array<int, kNumLegs>& leg_cols,
                                   Eigen::Matrix<double, 6 + kNumJoints, 6 + kNumJoints>* inv);

  static constexpr int kNv = 6 + kNumJoints;  // generalised velocities of the floating base
  using MatN = Eigen::Matrix<double, kNv, kNv>;
  using VecN = Eigen::Matrix<double, kNv, 1>;
  using Jac3 = Eigen::Matrix<double, 3, kNv>;

 private:
  static constexpr int kMaxC = 3 * kNumLegs;  // contact rows at most
  // One task of the hierarchy: J (3 x nv, in W) is zero outside the six floating-base
  // columns and, for a foot, its leg's three (from leg_col on; -1 for a body task).
  struct Task {
    const Jac3* J = nullptr;
    int leg_col = -1;
    Vec3 e = Vec3::Zero();        // position error (kinematic pass)
    Vec3 xd_des = Vec3::Zero();   // desired velocity (kinematic pass)
    Vec3 xdd_cmd = Vec3::Zero();  // commanded acceleration (acceleration pass)
  };
  using JacC = Eigen::Matrix<double, Eigen::Dynamic, kNv, 0, kMaxC, kNv>;
  using VecC = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxC, 1>;

  void Evaluate(const RobotState& s);
  // The body tasks' columns (the floating base) and a foot's (the base and its leg).
  Task BodyTask(const Jac3& J) const;
  Task FootTask(int leg) const;
  // Adds one task to both passes and updates the null-space projectors.
  void AddTask(const Task& t);
  // The stance feet's contact Jacobian Jc and its null spaces, kinematic and dynamically
  // consistent, which the tasks start from; the number of stance feet.
  int ContactNullSpaces(const WbicCommand& cmd);
  // The body orientation, body position and swing feet tasks, in that priority.
  void AddTasks(const RobotState& s, const WbicCommand& cmd);
  // J X over the task's columns.
  template <class X>
  Eigen::Matrix<double, 3, X::ColsAtCompileTime> Times(const Task& t, const X& x) const;

  // constant after construction
  const mjModel* model_;
  const model::RobotIndex* index_;
  int base_col_;                         // the floating base's first column
  std::array<int, kNumLegs> leg_col_{};  // each leg's first column
  WbicParams params_;
  double mu_;
  // workspace: the nominal model's data and the passes' matrices
  model::ScratchData data_;
  MatN M_, Minv_, N_kin_, N_dyn_;
  VecN h_, dq_, qd_cmd_, qdd_;
  std::array<Jac3, kNumLegs> J_foot_;   // W
  Jac3 J_body_pos_, J_body_ori_;        // W
  JacC Jc_;
  Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor, 3, kNv> jacp_, jacr_;
  qp::DualActiveSetSolver solver_;
  qp::QpProblem qp_;
  qp::QpResult qp_result_;
};

}  // namespace mmc::control
