include(GoogleTest)

# One test binary per layer; each source file mirrors one in src/.
function(mmc_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;PROPERTIES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${T_PROPERTIES})
endfunction()

mmc_test(common_test SOURCES common/config_test.cc common/rotation_test.cc LIBS mmc_common)
mmc_test(model_test SOURCES model/model_test.cc LIBS mmc_model)
mmc_test(sim_test SOURCES sim/actuator_test.cc sim/scheduler_test.cc sim/plant_test.cc LIBS mmc_sim)
mmc_test(experiment_test SOURCES experiment/stand_up_test.cc experiment/locomotion_test.cc
         experiment/motor_map_loop_test.cc LIBS mmc_experiment)
# the render tests each start an X server through xvfb-run: one at a time
mmc_test(app_test SOURCES app/cli_test.cc app/render_test.cc LIBS nlohmann_json::nlohmann_json
         PROPERTIES RESOURCE_LOCK xvfb)
target_include_directories(app_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(app_test PRIVATE MMC_CLI="$<TARGET_FILE:cheetah-mmc>")
add_dependencies(app_test cheetah-mmc)
mmc_test(motormap_test SOURCES motormap/motor_map_test.cc LIBS mmc_motormap)
add_library(mmc_alloc_counter STATIC support/alloc_counter.cc)
target_include_directories(mmc_alloc_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
mmc_test(motormap_no_alloc_test SOURCES motormap/no_alloc_test.cc LIBS mmc_motormap mmc_alloc_counter)
if(MMC_WITH_ALGLIB)
  mmc_test(qp_test SOURCES qp/qp_test.cc LIBS mmc_qp mmc_qp_alglib)
endif()
mmc_test(qp_no_alloc_test SOURCES qp/no_alloc_test.cc LIBS mmc_qp mmc_alloc_counter)
mmc_test(control_test SOURCES control/gait_test.cc control/swing_test.cc control/mpc_test.cc
         LIBS mmc_control mmc_qp_alglib)
add_executable(record_qps qp/record_qps.cc)
target_link_libraries(record_qps PRIVATE mmc_experiment)
mmc_test(viewer_test SOURCES app/viewer_test.cc LIBS mmc_render)
