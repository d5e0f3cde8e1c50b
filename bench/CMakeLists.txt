# Benchmarks are built like tests; run them with build/bin/bench_*.
function(mmc_bench name)
  cmake_parse_arguments(B "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_link_libraries(${name} PRIVATE ${B_LIBS} mmc_test_support benchmark::benchmark)
endfunction()

mmc_bench(bench_sim SOURCES bench_sim.cc LIBS mmc_sim)
mmc_bench(bench_motormap SOURCES bench_motormap.cc LIBS mmc_compensators)
if(MMC_WITH_ALGLIB)
  mmc_bench(bench_qp SOURCES bench_qp.cc LIBS mmc_qp mmc_qp_alglib)
endif()
mmc_bench(bench_control SOURCES bench_control.cc LIBS mmc_experiment)
if(MMC_HAVE_CHEETAH_SOFTWARE)  # and MIT's stack beside ours
  target_compile_definitions(bench_control PRIVATE MMC_HAVE_CHEETAH_SOFTWARE)
endif()
