// cheetah-mmc: the command-line front end.
//   cheetah-mmc info [--set key=value]...
//   cheetah-mmc run SCENARIO.yaml [--set key=value]... [--out DIR]
// Exit codes: 0 success, 1 the run failed (e.g. the robot fell), 2 bad input.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "experiment/runner.h"
#include "experiment/scenario.h"
#include "model/load.h"
#include "model/robot_index.h"
#include "model/scene.h"

namespace {

using mmc::experiment::Scenario;

nlohmann::json InfoJson(const Scenario& s) {
  const mmc::model::ModelPtr nominal = mmc::model::LoadScene(s.model, s.terrain);
  const auto index = mmc::model::RobotIndex::Build(nominal.get());
  mmc::model::ModelPtr plant = mmc::model::CopyModel(nominal.get());
  mmc::model::ApplyLoad(s.load, index, plant.get());

  nlohmann::json j;
  j["model"] = s.model;
  j["bodies"] = nlohmann::json::array();
  for (int b = 1; b < nominal->nbody; ++b) {
    nlohmann::json e = {{"name", mj_id2name(nominal.get(), mjOBJ_BODY, b)},
                        {"mass_kg", nominal->body_mass[b]}};
    if (plant->body_mass[b] != nominal->body_mass[b]) e["plant_mass_kg"] = plant->body_mass[b];
    j["bodies"].push_back(e);
  }
  for (int leg = 0; leg < mmc::kNumLegs; ++leg) {
    j["leg_link_mass_kg"][mmc::kLegNames[leg]] = {
        {"nominal", mmc::model::LegLinkMass(nominal.get(), index, leg)},
        {"plant", mmc::model::LegLinkMass(plant.get(), index, leg)}};
  }
  j["total_mass_kg"] = {{"nominal", mmc::model::TotalMass(nominal.get())},
                        {"plant", mmc::model::TotalMass(plant.get())}};
  j["load"] = {{"front_leg_mass_scale", s.load.front_leg_mass_scale},
               {"rear_leg_mass_scale", s.load.rear_leg_mass_scale},
               {"payload_kg", s.load.payload_kg}};
  return j;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"cheetah-mmc: Mini Cheetah attitude control with MPC, WBIC and a motor map"};
  app.require_subcommand(1);

  std::vector<std::string> overrides;
  auto* info = app.add_subcommand("info", "Print the model's masses as JSON (nominal and plant)");
  info->add_option("--set", overrides, "Override a scenario field, e.g. load.front_leg_mass_scale=2")
      ->type_name("KEY=VALUE");

  std::string scenario_path, out_dir;
  auto* run = app.add_subcommand("run", "Run a scenario and write its results");
  run->add_option("scenario", scenario_path, "Scenario YAML file")->required();
  run->add_option("--set", overrides, "Override a scenario field (repeatable)")
      ->type_name("KEY=VALUE");
  run->add_option("--out", out_dir, "Output folder (default: out/<scenario name>)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }

  try {
    if (*info) {
      std::cout << InfoJson(mmc::experiment::DefaultScenario(overrides)).dump(2) << "\n";
      return 0;
    }
    const Scenario s = mmc::experiment::LoadScenario(scenario_path, overrides);
    if (out_dir.empty()) out_dir = "out/" + s.name;
    const auto r = mmc::experiment::RunScenario(s, out_dir);
    const auto summary = mmc::experiment::SummaryJson(s, r);
    std::cout << summary.dump(2) << "\nwrote " << std::filesystem::absolute(out_dir).string()
              << "\n";
    return r.status == "completed" ? 0 : 1;
  } catch (const mmc::ConfigError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}
