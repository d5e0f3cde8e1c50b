// Our QP solver and the ALGLIB reference on the same MPC- and WBIC-shaped problems.
#include <benchmark/benchmark.h>

#include "support/qp_text.h"
#include "support/random_qp.h"
#include "qp/alglib_solver.h"
#include "qp/dual_active_set.h"

namespace mmc::qp {
namespace {

std::vector<QpProblem> MpcProblems(bool eliminate_swing) {
  std::mt19937_64 rng(42);
  testing::MpcShape shape;
  shape.eliminate_swing = eliminate_swing;
  std::vector<QpProblem> v;
  for (int i = 0; i < 16; ++i) v.push_back(testing::RandomMpcQp(rng, shape));
  return v;
}

std::vector<QpProblem> WbicProblems(int contacts) {
  std::mt19937_64 rng(43);
  std::vector<QpProblem> v;
  for (int i = 0; i < 16; ++i) v.push_back(testing::RandomWbicQp(rng, contacts));
  return v;
}

// the MPC QPs recorded from real trots (tests/data/trot_qps.txt)
std::vector<QpProblem> RecordedMpcProblems() {
  std::vector<QpProblem> v;
  for (auto& q : testing::ReadQps(std::string(MMC_TEST_DATA_DIR) + "/trot_qps.txt")) {
    if (q.name.find("_mpc_") != std::string::npos) v.push_back(std::move(q.problem));
  }
  return v;
}

template <class Solver>
void Run(benchmark::State& st, const std::vector<QpProblem>& problems) {
  Solver solver;
  QpResult r;
  std::size_t i = 0;
  for (auto _ : st) {
    solver.Solve(problems[i++ % problems.size()], &r);
    benchmark::DoNotOptimize(r.x.data());
  }
  st.counters["n"] = problems[0].num_vars();
  st.counters["rows"] = problems[0].num_rows() + problems[0].num_vars();
}

void BM_MpcRecorded_Ours(benchmark::State& st) { Run<DualActiveSetSolver>(st, RecordedMpcProblems()); }
void BM_MpcRecorded_Alglib(benchmark::State& st) { Run<AlglibDenseIpmSolver>(st, RecordedMpcProblems()); }
void BM_MpcTrot_Ours(benchmark::State& st) { Run<DualActiveSetSolver>(st, MpcProblems(true)); }
void BM_MpcTrot_Alglib(benchmark::State& st) { Run<AlglibDenseIpmSolver>(st, MpcProblems(true)); }
void BM_MpcFull_Ours(benchmark::State& st) { Run<DualActiveSetSolver>(st, MpcProblems(false)); }
void BM_MpcFull_Alglib(benchmark::State& st) { Run<AlglibDenseIpmSolver>(st, MpcProblems(false)); }
void BM_Wbic2_Ours(benchmark::State& st) { Run<DualActiveSetSolver>(st, WbicProblems(2)); }
void BM_Wbic2_Alglib(benchmark::State& st) { Run<AlglibDenseIpmSolver>(st, WbicProblems(2)); }
void BM_Wbic4_Ours(benchmark::State& st) { Run<DualActiveSetSolver>(st, WbicProblems(4)); }
void BM_Wbic4_Alglib(benchmark::State& st) { Run<AlglibDenseIpmSolver>(st, WbicProblems(4)); }

BENCHMARK(BM_MpcRecorded_Ours)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MpcRecorded_Alglib)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MpcTrot_Ours)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MpcTrot_Alglib)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MpcFull_Ours)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MpcFull_Alglib)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Wbic2_Ours)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Wbic2_Alglib)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Wbic4_Ours)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Wbic4_Alglib)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace mmc::qp

BENCHMARK_MAIN();
