add_library(mmc_qp problem.cc dual_active_set.cc)
mmc_layer(mmc_qp qp)
target_link_libraries(mmc_qp PUBLIC Eigen3::Eigen)

# The reference solver. ALGLIB is GPL: it lives in its own target, linked only by tests
# and benchmarks, so that the libraries above stay permissively licensable.
if(MMC_WITH_ALGLIB)
  find_path(ALGLIB_INCLUDE_DIR optimization.h PATH_SUFFIXES libalglib REQUIRED)
  find_library(ALGLIB_LIBRARY alglib REQUIRED)
  add_library(mmc_qp_alglib alglib_solver.cc)
  target_include_directories(mmc_qp_alglib PRIVATE ${ALGLIB_INCLUDE_DIR})
  target_link_libraries(mmc_qp_alglib PUBLIC mmc_qp PRIVATE ${ALGLIB_LIBRARY})
endif()
