#include "experiment/robot_report.h"

#include <cmath>

#include "model/load.h"
#include "model/robot_description.h"

namespace mmc::experiment {
namespace {

nlohmann::json Array(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json Description(const model::RobotDescription& robot) {
  const model::RobotParams& robot_params = robot.params;
  const auto& I = robot.inertia_stand_B;
  return {
      {"robot", robot_params.name},
      {"legs", robot_params.leg_names},
      {"stand_q_rad", robot_params.stand_q_rad},
      {"com_stand_B_m", {robot.com_stand_B.x(), robot.com_stand_B.y(), robot.com_stand_B.z()}},
      {"inertia_stand_B_kg_m2",
       {{I(0, 0), I(0, 1), I(0, 2)}, {I(1, 0), I(1, 1), I(1, 2)}, {I(2, 0), I(2, 1), I(2, 2)}}},
      {"mpc_mass_kg", robot.mpc_mass_kg},
      {"mpc_inertia_B_kg_m2", {robot.mpc_inertia_B.x(), robot.mpc_inertia_B.y(), robot.mpc_inertia_B.z()}},
      {"compensation_max_force_n", robot.compensation_max_force_n},
      {"compensation_max_force_rate_n_per_s", robot.compensation_max_force_rate_n_per_s},
      {"body_height_m", robot.body_height_m},
      {"leg_reach_m", robot.leg_reach_m},
      {"foot_radius_m", robot.foot_radius_m},
      {"joint_inertia_stand_kg_m2", Array(robot.joint_inertia_stand)},
      {"motor", NameOf(robot_params.motor.model, model::kMotorModelTypeNames)}};
}

// One leg, in the controller's order: what the description derived, and whether the
// motors can hold the stand pose, on the nominal robot (tau) and with the load (tau_loaded).
nlohmann::json Leg(const mjModel* nominal, const model::RobotDescription& robot, int leg, const Vec12& tau,
                   const Vec12& tau_loaded) {
  const auto& index = robot.index;
  nlohmann::json l;
  const int k = kJointsPerLeg * leg;
  const Vec3 q = robot.stand_q.segment<3>(k);
  const model::FootContact foot = model::FindFootContact(nominal, index.foot_geom[leg], index.joint_id[k + 2]);
  l["stand_q_rad"] = Array(q);
  l["foot_stand_B_m"] = Array(robot.legs[leg].FootPosition(q));
  const char* foot_geom = mj_id2name(nominal, mjOBJ_GEOM, index.foot_geom[leg]);
  l["foot"] = {{"geom", foot_geom ? foot_geom : ""}, {"shape", foot.shape}, {"contact_radius_m", foot.radius_m}};
  l["hip_B_m"] = Array(robot.legs[leg].root_B());
  for (int j = 0; j < kJointsPerLeg; ++j) {
    const std::string joint = mj_id2name(nominal, mjOBJ_JOINT, index.joint_id[k + j]);
    const char* actuator = mj_id2name(nominal, mjOBJ_ACTUATOR, index.actuator_id[k + j]);
    const double limit = robot.torque_limit_nm[k + j];
    l["joints"][robot.params.joint_names[j]] = {
        {"joint", joint},
        {"actuator", actuator ? actuator : ""},
        {"axis_B", Array(robot.joint_axis_B[leg][j])},
        {"range_rad", {robot.q_min[k + j], robot.q_max[k + j]}},
        {"torque_limit_nm", limit},
        {"torque_per_control", robot.torque_per_control[k + j]},
        {"stand_torque_nm", tau[k + j]},
        {"stand_torque_of_limit", std::abs(tau[k + j]) / limit},
        {"stand_torque_loaded_nm", tau_loaded[k + j]},
        {"stand_torque_loaded_of_limit", std::abs(tau_loaded[k + j]) / limit}};
  }
  return l;
}

// The controller's numbers as this scenario runs them (scaled to the robot where its
// YAML names the robot they were tuned on).
nlohmann::json Controller(const Scenario& s, const model::RobotParams& robot_params) {
  const auto& loco = s.locomotion;
  const auto& map = s.compensators.get<compensators::MotorMapPlugin::Params>();
  return {{"scaled_from", robot_params.scale_from},
          {"gait_period_s", loco.gait_period_s},
          {"mpc_period_s", loco.mpc.period_s},
          {"mpc_f_max_n", loco.mpc.f_max_n},
          {"swing_height_m", loco.swing.height_m},
          {"swing_max_offset_m", loco.swing.max_offset_m},
          {"wbic_kp_ori", loco.wbic.kp_ori},
          {"wbic_kp_pos", loco.wbic.kp_pos},
          {"kp_joint", loco.leg.kp_joint},
          {"kd_joint", loco.leg.kd_joint},
          {"kd_stance_cartesian", loco.leg.kd_stance_cartesian},
          {"stand_up_kp", s.stand_up.kp},
          {"map_alpha_n", map.map.alpha},
          {"map_max_force_n", map.max_force_n}};
}

}  // namespace

nlohmann::json RobotReport(const Scenario& s) {
  const model::LoadedRobot loaded = CompiledRobot(s);
  const mjModel* nominal = loaded.model.get();
  const model::RobotDescription& robot = loaded.robot;
  const model::RobotParams& robot_params = robot.params;
  const auto& index = robot.index;
  model::ModelPtr plant = model::CopyModel(nominal);
  model::ApplyLoad(s.load, robot, plant.get());

  nlohmann::json j;
  j["robot"] = s.robot;
  j["model"] = robot_params.mjcf;
  j["bodies"] = nlohmann::json::array();
  for (int b = 1; b < nominal->nbody; ++b) {
    nlohmann::json e = {{"name", mj_id2name(nominal, mjOBJ_BODY, b)},
                        {"mass_kg", nominal->body_mass[b]}};
    if (plant->body_mass[b] != nominal->body_mass[b]) e["plant_mass_kg"] = plant->body_mass[b];
    j["bodies"].push_back(e);
  }
  for (int leg = 0; leg < kNumLegs; ++leg) {
    j["leg_link_mass_kg"][robot_params.leg_names[leg]] = {
        {"nominal", model::LegLinkMass(nominal, index, leg)},
        {"plant", model::LegLinkMass(plant.get(), index, leg)}};
  }
  j["total_mass_kg"] = {{"nominal", model::TotalMass(nominal)},
                        {"plant", model::TotalMass(plant.get())}};
  j["description"] = Description(robot);
  const Vec12 tau = model::StaticStandTorques(nominal, robot);
  const Vec12 tau_loaded = model::StaticStandTorques(plant.get(), robot);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    j["legs"][robot_params.leg_names[leg]] = Leg(nominal, robot, leg, tau, tau_loaded);
  }
  const model::StandLoad worst = model::WorstStandShare(tau, robot);
  const model::StandLoad worst_loaded = model::WorstStandShare(tau_loaded, robot);
  const std::string worst_joint = mj_id2name(nominal, mjOBJ_JOINT, index.joint_id[worst.joint]);
  j["stand_torque_loaded_of_limit_max"] = worst_loaded.share;
  j["stand_torque_loaded_worst_joint"] = mj_id2name(nominal, mjOBJ_JOINT, index.joint_id[worst_loaded.joint]);
  j["stand_torque_share_max"] = robot_params.stand_torque_share_max;
  if (worst_loaded.share > robot_params.stand_torque_share_max) {
    j["stand_leg_extension_that_holds"] = model::StandLegExtensionThatHolds(
        nominal, plant.get(), robot, robot_params.stand_torque_share_max);
  }
  j["stand_torque_of_limit_max"] = worst.share;
  j["controller"] = Controller(s, robot_params);
  j["stand_torque_worst_joint"] = worst_joint;
  j["load"] = {{"front_leg_mass_scale", s.load.front_leg_mass_scale},
               {"rear_leg_mass_scale", s.load.rear_leg_mass_scale},
               {"payload_kg", s.load.payload_kg}};
  return j;
}

}  // namespace mmc::experiment
