#include "python/simulation.h"

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <csignal>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "experiment/robot_report.h"
#include "experiment/runner.h"
#include "experiment/scenario.h"
#include "experiment/signals.h"
#include "model/load.h"
#include "python/convert.h"
#include "sim/csv_log.h"

namespace mmc::python {
namespace {

using experiment::RunDriver;
using experiment::Scenario;

// Physics steps between two looks at Python's pending signals, with the GIL released.
constexpr std::int64_t kStepsPerChunk = 2000;

// A count of physics steps: an integer (Python's or NumPy's) in [0, 2^63).
std::int64_t StepCount(const py::object& n) {
  const py::module_ numbers = py::module_::import("numbers");
  if (py::isinstance<py::bool_>(n) || !py::isinstance(n, numbers.attr("Integral"))) {
    throw py::type_error("step: n must be an integer number of steps, got " +
                         std::string(py::str(n.get_type().attr("__name__"))) + " " + std::string(py::repr(n)));
  }
  const py::int_ value(n);
  int overflow = 0;
  const long long v = PyLong_AsLongLongAndOverflow(value.ptr(), &overflow);
  if (overflow != 0 || v < 0) {
    throw py::value_error("step: n is " + std::string(py::repr(n)) + ", allowed range [0, " +
                          std::to_string(std::numeric_limits<long long>::max()) + "]");
  }
  return v;
}

std::string ScenarioYaml(const Scenario& s) {
  YAML::Emitter out;
  out << SaveParams(s);
  return std::string(out.c_str()) + "\n";
}

// Steps `driver` up to `n` times (n < 0: to the end) with the GIL released, looking for
// Ctrl-C between chunks. Returns the steps taken.
std::int64_t StepReleased(RunDriver& driver, std::int64_t n) {
  std::int64_t taken = 0;
  while (n < 0 || taken < n) {
    const std::int64_t chunk = n < 0 ? kStepsPerChunk : std::min(kStepsPerChunk, n - taken);
    std::int64_t done = 0;
    {
      py::gil_scoped_release release;
      while (done < chunk && driver.Step()) ++done;
    }
    taken += done;
    if (done < chunk) break;
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  }
  return taken;
}

// One simulation; its calls from several Python threads take turns. A call takes the
// lock with the GIL released (the call holding the lock may be waiting for the GIL), then
// runs with the GIL held, releasing it again while it steps.
class Simulation {
 public:
  Simulation(const Scenario& s, bool record_log) : scenario_(s), record_log_(record_log) { ResetLocked(); }

  void Reset() { Locked([&] { ResetLocked(); }); }

  bool Step(const py::object& n) {
    const std::int64_t steps = StepCount(n);
    return Locked([&] {
      StepReleased(D(), steps);
      if (D().ended()) D().Finish();
      return !D().ended();
    });
  }

  py::dict Run() {
    return Locked([&] {
      StepReleased(D(), -1);
      return SummaryLocked();
    });
  }

  py::dict Summary() {
    return Locked([&] { return SummaryLocked(); });
  }

  py::dict State() {
    return Locked([&] { return StateLocked(); });
  }

  void SetLoad(const py::dict& fields) {
    Locked([&] {
      if (D().ended()) {
        throw std::runtime_error("set_load: the run has ended (t = " + std::to_string(D().sim().time_s()) +
                                 " s); reset() starts it over");
      }
      D().sim().plant().SetLoad(ParamsFrom<model::LoadParams>(fields, "set_load"));
    });
  }

  py::object Load() {
    return Locked([&] { return FromYaml(SaveParams(D().sim().plant().load())); });
  }

  py::dict Log() {
    return Locked([&] {
      if (!log_) throw std::runtime_error("log: this simulation records no log (record_log=False)");
      std::vector<std::string> names;
      for (const auto& s : log_->signals()) names.push_back(s.name);
      return Columns(names, log_->values());
    });
  }

  double time_s() {
    return Locked([&] { return D().sim().time_s(); });
  }
  bool ended() {
    return Locked([&] { return D().ended(); });
  }
  const Scenario& scenario() const { return scenario_; }

 private:
  template <class F>
  std::invoke_result_t<F> Locked(F&& f) {
    std::unique_lock<std::mutex> lock(mu_, std::defer_lock);
    {
      py::gil_scoped_release release;
      lock.lock();
    }
    return f();
  }

  void ResetLocked() {
    log_.reset();
    driver_.reset();
    driver_ = std::make_unique<RunDriver>(scenario_);
    if (record_log_) {
      log_ = std::make_unique<experiment::MemoryLog>(experiment::StandardSignals(driver_->sim()),
                                                     scenario_.log.period_s, scenario_.plant.physics_dt_s);
      driver_->AddObserver(log_.get());
    }
  }
  // The run; a RuntimeError once a reset() has failed (the scenario could not start again).
  RunDriver& D() {
    if (!driver_) throw std::runtime_error("the simulation has no run: its last reset() failed");
    return *driver_;
  }
  const RunDriver& D() const { return const_cast<Simulation*>(this)->D(); }


  py::dict SummaryLocked() {
    if (!D().ended()) throw std::runtime_error("summary: the run has not ended; call run() or step() to its end");
    return FromJson(experiment::SummaryJson(scenario_, D().Finish()));
  }

  py::dict StateLocked() const {
    const experiment::ClosedLoop& sim = D().sim();
    const RobotState& x = sim.truth();
    py::dict d;
    d["time_s"] = x.time_s;
    d["rpy"] = Array(x.rpy.data(), {3});
    d["p_WB"] = Array(x.p_WB.data(), {3});
    d["v_WB"] = Array(x.v_WB.data(), {3});
    d["w_B"] = Array(x.w_B.data(), {3});
    d["q"] = Array(x.q.data(), {12});
    d["qd"] = Array(x.qd.data(), {12});
    d["tau"] = Array(x.tau.data(), {12});
    py::array_t<bool> contact(kNumLegs);
    py::array_t<double> p_WF({kNumLegs, 3}), f_B({kNumLegs, 3});
    for (int leg = 0; leg < kNumLegs; ++leg) {
      contact.mutable_at(leg) = x.contact[leg];
      for (int k = 0; k < 3; ++k) {
        p_WF.mutable_at(leg, k) = x.p_WF[leg][k];
        f_B.mutable_at(leg, k) = sim.compensation_f_B()[leg][k];
      }
    }
    d["contact"] = contact;
    d["p_WF"] = p_WF;
    d["compensation_f_B"] = f_B;
    nlohmann::json compensators = nlohmann::json::object();
    for (const auto& p : sim.plugins()) compensators[p->name()] = p->Snapshot(x.time_s);
    d["compensators"] = FromJson(compensators);
    // the motor map's, as before the plug-ins
    const nlohmann::json mm = compensators.value("motor_map", nlohmann::json::object());
    d["map_on"] = mm.value("on", false);
    d["map_updates"] = mm.value("updates", std::int64_t{0});
    d["load_events_applied"] = sim.load_events_applied();
    return d;
  }

  std::mutex mu_;
  Scenario scenario_;
  bool record_log_;
  std::unique_ptr<RunDriver> driver_;
  std::unique_ptr<experiment::MemoryLog> log_;
};

// Looks for Python's pending signals every kStepsPerChunk steps of a run that released
// the GIL; on one (Ctrl-C) it asks the run to stop, as the CLI's signal handler does.
class PythonSignals final : public experiment::Observer {
 public:
  void OnStep(const experiment::ClosedLoop&, const experiment::RunResult&) override {
    if (++steps_ % kStepsPerChunk != 0 || raised_) return;
    py::gil_scoped_acquire acquire;
    if (PyErr_CheckSignals() != 0) {
      raised_ = true;
      experiment::RequestStop(SIGINT);
    }
  }
  // With the GIL held: the exception of the signal (KeyboardInterrupt), if there was one.
  void Rethrow() {
    if (!raised_) return;
    experiment::RequestStop(0);
    throw py::error_already_set();
  }

 private:
  std::int64_t steps_ = 0;
  bool raised_ = false;
};

// Runs a scenario exactly as `cheetah-mmc run` does, writing out_dir if given. Ctrl-C
// stops it as it stops the CLI (the results so far and a checkpoint are written), then
// raises KeyboardInterrupt.
py::dict RunToFolder(const Scenario& s, const std::string& out_dir) {
  experiment::RunResult r;
  PythonSignals signals;
  {
    py::gil_scoped_release release;
    r = experiment::RunScenario(s, out_dir, {&signals});
  }
  signals.Rethrow();
  return FromJson(experiment::SummaryJson(s, r));
}

}  // namespace

void BindSimulation(py::module_& m) {
  py::class_<Scenario>(m, "Scenario")
      .def_readwrite("name", &Scenario::name)
      .def_readwrite("seed", &Scenario::seed)
      .def_readwrite("duration_s", &Scenario::duration_s)
      .def_readonly("profile", &Scenario::profile)
      .def_property_readonly("controller", [](const Scenario& s) { return NameOf(s.controller, experiment::kControllerTypeNames); })
      .def("to_yaml", &ScenarioYaml)
      .def("with_overrides",
           [](const Scenario& s, const std::vector<std::string>& overrides) {
             return experiment::ParseScenario(ScenarioYaml(s), s.name, overrides);
           },
           py::arg("overrides"))
      .def("__repr__", [](const Scenario& s) {
        return "<cheetah_mmc.Scenario '" + s.name + "' seed " + std::to_string(s.seed) + ", " +
               std::to_string(s.duration_s) + " s>";
      });

  m.def("load_scenario", &experiment::LoadScenario, py::arg("path"),
        py::arg("overrides") = std::vector<std::string>{});
  m.def("parse_scenario",
        [](const std::string& text, const std::vector<std::string>& overrides, const std::string& source) {
          return experiment::ParseScenario(text, source, overrides);
        },
        py::arg("text"), py::arg("overrides") = std::vector<std::string>{}, py::arg("source") = "<string>");
  m.def("default_scenario", &experiment::DefaultScenario, py::arg("overrides") = std::vector<std::string>{});
  m.def("run", &RunToFolder, py::arg("scenario"), py::arg("out_dir") = "");
  m.def("info",
        [](const std::optional<Scenario>& s) {
          nlohmann::json j;
          {
            py::gil_scoped_release release;
            j = experiment::RobotReport(s ? *s : experiment::DefaultScenario({}));
          }
          return FromJson(j);
        },
        py::arg("scenario") = py::none());
  m.def("read_log",
        [](const std::string& path) {
          sim::CsvTable t;
          {
            py::gil_scoped_release release;
            t = sim::ReadCsv(path);
          }
          return Columns(t.columns, t.values);
        },
        py::arg("path"));

  py::class_<Simulation>(m, "Simulation")
      .def(py::init<const Scenario&, bool>(), py::arg("scenario"), py::arg("record_log") = true)
      .def("reset", &Simulation::Reset)
      .def("step", &Simulation::Step, py::arg("n") = py::int_(1))
      .def("run", &Simulation::Run)
      .def("summary", &Simulation::Summary)
      .def("state", &Simulation::State)
      .def("set_load", [](Simulation& s, py::kwargs fields) { s.SetLoad(fields); })
      .def("load", &Simulation::Load)
      .def("log", &Simulation::Log)
      .def_property_readonly("time_s", &Simulation::time_s)
      .def_property_readonly("ended", &Simulation::ended)
      .def_property_readonly("scenario", &Simulation::scenario);

}

}  // namespace mmc::python
