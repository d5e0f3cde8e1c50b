// Records real MPC and WBIC QPs from trots (in place and at 1 m/s, nominal and with the
// front legs x2) into tests/data/trot_qps.txt for the agreement test. Run it again when
// the controller's QPs change: build/bin/record_qps tests/data/trot_qps.txt
#include <fstream>
#include <iostream>

#include "common/resources.h"
#include "experiment/closed_loop.h"
#include "support/qp_text.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: record_qps OUT.txt\n";
    return 2;
  }
  std::ofstream out(argv[1]);
  for (const char* file : {"trot_in_place.yaml", "walk_1mps.yaml"}) {
    for (const char* load : {"1", "2"}) {
      auto s = mmc::experiment::LoadScenario(mmc::DataPath(std::string("experiments/") + file),
                                             {std::string("load.front_leg_mass_scale=") + load});
      mmc::experiment::ClosedLoop sim(s);
      const std::string tag = s.name + "_load" + load;
      // two MPC and two WBIC problems, at 3 s and 3.5 s
      for (int k = 0; k < 2; ++k) {
        while (sim.time_s() < 3.0 + 0.5 * k - 1e-9) sim.Step();
        const auto* loco = sim.locomotion();
        mmc::qp::testing::WriteQp(out, tag + "_mpc_" + std::to_string(k), loco->mpc().problem());
        mmc::qp::testing::WriteQp(out, tag + "_wbic_" + std::to_string(k), loco->wbic()->qp_problem());
      }
    }
  }
  return 0;
}
