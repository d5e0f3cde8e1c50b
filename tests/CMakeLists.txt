include(GoogleTest)

# What the tests and the benchmarks share: an allocation counter, QP generators and the
# recorded-QP reader, the shell runner and the Mini Cheetah's closed-form kinematics.
add_library(mmc_test_support STATIC support/mini_cheetah_fk.cc)
target_include_directories(mmc_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mmc_test_support PUBLIC mmc_qp mmc_common)
target_compile_definitions(mmc_test_support PUBLIC MMC_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

# counts every heap allocation of the binary that links it: the no-allocation tests only
add_library(mmc_alloc_counter STATIC support/alloc_counter.cc)
target_include_directories(mmc_alloc_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# The test pyramid, as ctest labels (docs/TESTING.md):
#   unit    one component, no closed loop: seconds in all
#   loop    the closed loop, the CLI and the renderer, each run short
#   python  the Python module and its examples
#   script  the sweep engines, Slurm and the installed tree
#   slow    long closed loops (tens of simulated seconds of learning): .ci/run only
# The README's test command runs all but slow; the sanitized build runs unit, loop and
# python.
set(MMC_SLOW_TESTS "MotorMapLoopTest.OnTheNominalRobotTheMapDoesNotHurt"
    "MotorMapLoopTest.TheAttitudeMapCancelsMostOfALateralPayloadsRoll"
    "RenderTest.TwoSecondVideoHasSixtyFrames")
list(JOIN MMC_SLOW_TESTS ":" MMC_SLOW_FILTER)

# One test binary per layer; each source file mirrors one in src/. LABEL (default unit)
# labels its tests, but those of MMC_SLOW_TESTS are slow.
function(mmc_test name)
  cmake_parse_arguments(T "" "LABEL" "SOURCES;LIBS;PROPERTIES" ${ARGN})
  if(NOT T_LABEL)
    set(T_LABEL unit)
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} mmc_test_support GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "-${MMC_SLOW_FILTER}"
                       PROPERTIES LABELS ${T_LABEL} ${T_PROPERTIES})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "${MMC_SLOW_FILTER}"
                       PROPERTIES LABELS slow ${T_PROPERTIES})
endfunction()

mmc_test(common_test SOURCES common/config_test.cc common/rotation_test.cc common/clock_test.cc
         LIBS mmc_common)
mmc_test(model_test SOURCES model/model_test.cc model/robot_description_test.cc model/mjcf_document_test.cc
         LIBS mmc_model)
mmc_test(sim_test SOURCES sim/actuator_test.cc sim/plant_test.cc sim/csv_log_test.cc LIBS mmc_sim)
mmc_test(experiment_test SOURCES experiment/stand_up_test.cc experiment/locomotion_test.cc
         experiment/motor_map_loop_test.cc experiment/closed_loop_test.cc
         experiment/second_robot_test.cc experiment/published_robots_test.cc experiment/profile_test.cc
         experiment/checkpoint_test.cc experiment/adaptation_loop_test.cc experiment/robot_scaling_test.cc
         LIBS mmc_experiment LABEL loop)
# the published third-party models are test data, read where MMC_SHARED_DIR says
target_compile_definitions(experiment_test PRIVATE MMC_SHARED_DIR_DEFAULT="${MMC_SHARED_DIR}")
# the CLI as a user runs it; the render tests each start an X server through xvfb-run,
# one at a time, and Mesa's driver leaks a little at exit, which LeakSanitizer would report
mmc_test(app_test SOURCES app/cli_test.cc LIBS mmc_sim nlohmann_json::nlohmann_json LABEL loop)
set(render_env)
if(MMC_SANITIZE)
  set(render_env ENVIRONMENT ASAN_OPTIONS=detect_leaks=0)
endif()
mmc_test(render_test SOURCES app/render_test.cc LIBS mmc_common nlohmann_json::nlohmann_json
         LABEL loop PROPERTIES RESOURCE_LOCK xvfb ${render_env})
foreach(t app_test render_test)
  target_compile_definitions(${t} PRIVATE MMC_CLI="$<TARGET_FILE:cheetah-mmc>"
                             MMC_BUILD_DIR="${CMAKE_BINARY_DIR}"
                             $<$<BOOL:${MMC_HAVE_CHEETAH_SOFTWARE}>:MMC_HAVE_CHEETAH_SOFTWARE>)
  add_dependencies(${t} cheetah-mmc)
endforeach()
mmc_test(mit_test SOURCES mit/stack_hook_test.cc LIBS mmc_mit mmc_compensators)
# the robot side as mmc_ctrl links it: the map core alone (cmake/MapCore.cmake), no layer
include(${PROJECT_SOURCE_DIR}/cmake/MapCore.cmake)
mmc_add_map_core(mmc_map_core ${PROJECT_SOURCE_DIR}/cheetah-software/MMC_Controller)
add_executable(map_core_test mit/map_core_test.cc)
target_include_directories(map_core_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(map_core_test PRIVATE mmc_map_core GTest::gtest_main)
gtest_discover_tests(map_core_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
# MIT's controller itself: only in a build with it (cmake/CheetahSoftware.cmake)
if(MMC_HAVE_CHEETAH_SOFTWARE)
  mmc_test(mit_backend_test SOURCES mit/mit_backend_test.cc LIBS mmc_experiment LABEL mit)
  target_compile_definitions(mit_backend_test PRIVATE MMC_CLI="$<TARGET_FILE:cheetah-mmc>")
  add_dependencies(mit_backend_test cheetah-mmc)
  mmc_test(mit_bridge_test SOURCES mit/bridge_test.cc LIBS mmc_cheetah_bridge LABEL mit)
  mmc_test(mit_plant_test SOURCES mit/mit_plant_test.cc LIBS mmc_mit LABEL mit)
  target_include_directories(mit_bridge_test PRIVATE ${PROJECT_SOURCE_DIR}/cheetah-software/MMC_Controller)
  target_compile_definitions(mit_bridge_test PRIVATE MMC_CHEETAH_CONFIG_DIR="${MMC_CHEETAH_TREE}/config")
endif()
mmc_test(motormap_test SOURCES motormap/motor_map_test.cc LIBS mmc_motormap)
if(NOT MMC_SANITIZE)  # the sanitizers own malloc
  mmc_test(motormap_no_alloc_test SOURCES motormap/no_alloc_test.cc LIBS mmc_motormap mmc_alloc_counter)
endif()
if(MMC_WITH_ALGLIB)
  mmc_test(qp_test SOURCES qp/qp_test.cc LIBS mmc_qp mmc_qp_alglib)
endif()
if(NOT MMC_SANITIZE)  # the sanitizers own malloc
  mmc_test(qp_no_alloc_test SOURCES qp/no_alloc_test.cc LIBS mmc_qp mmc_alloc_counter)
endif()
mmc_test(control_test SOURCES control/gait_test.cc control/swing_test.cc control/mpc_test.cc
         control/wbic_test.cc control/leg_controller_test.cc control/kalman_test.cc
         control/ground_plane_test.cc control/locomotion_test.cc control/compensator_stack_test.cc
         control/stance_projection_test.cc
         LIBS mmc_control mmc_sim)
mmc_test(compensators_test SOURCES compensators/attitude_motor_map_test.cc compensators/mit_integral_test.cc
         compensators/attitude_pi_test.cc compensators/l1_adaptive_test.cc
         LIBS mmc_compensators mmc_sim)
if(NOT MMC_SANITIZE)  # the sanitizers own malloc
  mmc_test(control_no_alloc_test SOURCES control/no_alloc_test.cc LIBS mmc_control mmc_alloc_counter)
endif()
add_executable(record_qps qp/record_qps.cc)
target_link_libraries(record_qps PRIVATE mmc_experiment mmc_test_support)
mmc_test(viewer_test SOURCES app/viewer_test.cc LIBS mmc_render)
target_compile_definitions(control_test PRIVATE MMC_WITH_ALGLIB=$<BOOL:${MMC_WITH_ALGLIB}>)
if(MMC_WITH_ALGLIB)
  target_link_libraries(control_test PRIVATE mmc_qp_alglib)
endif()

# The layers are enforced by the include folders: control cannot see experiment/.
set(MMC_CONTROL_INCLUDES "$<TARGET_PROPERTY:mmc_control,INTERFACE_INCLUDE_DIRECTORIES>")
foreach(name upward_include own_include)
  add_test(NAME LayeringTest.${name}
           COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only
                   "-I$<JOIN:${MMC_CONTROL_INCLUDES},;-I>" ${CMAKE_CURRENT_SOURCE_DIR}/build/${name}.cc
           COMMAND_EXPAND_LISTS)
endforeach()
set_tests_properties(LayeringTest.upward_include PROPERTIES
                     PASS_REGULAR_EXPRESSION "experiment/runner.h(: No such file|' file not found)")

set_tests_properties(LayeringTest.upward_include LayeringTest.own_include PROPERTIES LABELS unit)

# Every number declares its unit where its struct lists it: one without does not compile.
set(MMC_COMMON_INCLUDES "$<TARGET_PROPERTY:mmc_common,INTERFACE_INCLUDE_DIRECTORIES>")
add_test(NAME UnitsTest.ANumberWithoutAUnitDoesNotCompile
         COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only "-I$<JOIN:${MMC_COMMON_INCLUDES},;-I>"
                 ${CMAKE_CURRENT_SOURCE_DIR}/build/unitless_field.cc
         COMMAND_EXPAND_LISTS)
set_tests_properties(UnitsTest.ANumberWithoutAUnitDoesNotCompile PROPERTIES LABELS unit
                     PASS_REGULAR_EXPRESSION "unitless_field.cc:8:[0-9]+: error: no match(ing function)? for call")

# Every file a test writes is in a folder of its own (tests/support/test_dir.h): the lint
# fails on a fixed path under the temporary folder, and is shown one to catch.
set(temp_lint /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/build/temp_paths_lint.py)
add_test(NAME TempPathsLint.TheTestsNameNoFixedTemporaryPath COMMAND ${temp_lint} ${PROJECT_SOURCE_DIR})
add_test(NAME TempPathsLint.AFixedTemporaryPathIsFound
         COMMAND ${temp_lint} --text fixed.cc "std::ofstream(::testing::TempDir() + \"/map.bin\");")
set_tests_properties(TempPathsLint.AFixedTemporaryPathIsFound PROPERTIES
                     PASS_REGULAR_EXPRESSION "fixed.cc:1: a fixed path under the temporary folder")
set_tests_properties(TempPathsLint.TheTestsNameNoFixedTemporaryPath TempPathsLint.AFixedTemporaryPathIsFound
                     PROPERTIES LABELS unit)

# An installed cheetah-mmc runs from anywhere.
add_test(NAME InstallTest.RunsFromAnotherFolder
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/build/install_test.sh ${CMAKE_BINARY_DIR})
set_tests_properties(InstallTest.RunsFromAnotherFolder PROPERTIES LABELS script)

# The fuzz targets (tests/fuzz): libFuzzer binaries with MMC_FUZZ; otherwise each runs its
# corpus once, so that every build replays the inputs that once crashed.
foreach(target scenario map load)
  if(MMC_FUZZ)
    add_executable(fuzz_${target} fuzz/fuzz_${target}.cc)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    set(corpus_args -runs=0)
  else()
    add_executable(fuzz_${target} fuzz/fuzz_${target}.cc fuzz/corpus_main.cc)
    set(corpus_args)
  endif()
  target_link_libraries(fuzz_${target} PRIVATE mmc_experiment)
  add_test(NAME fuzz_corpus_${target}
           COMMAND fuzz_${target} ${corpus_args} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${target})
  set_tests_properties(fuzz_corpus_${target} PROPERTIES LABELS unit)
endforeach()

# the Python module: its tests under pytest (the slow ones, marked so, apart), and its
# examples as a user runs them. Sanitized, Python itself is not instrumented: the
# sanitizers' runtime is preloaded, and LeakSanitizer is off (the interpreter keeps its
# objects at exit).
if(MMC_PYTHON)
  set(python_env "PYTHONPATH=${CMAKE_BINARY_DIR}/python" "CHEETAH_MMC_CLI=$<TARGET_FILE:cheetah-mmc>"
      "MMC_EXAMPLES_DIR=${PROJECT_SOURCE_DIR}/examples/python")
  if(MMC_SANITIZE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libclang_rt.asan-x86_64.so
                    OUTPUT_VARIABLE asan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND python_env "LD_PRELOAD=${asan_runtime}" "ASAN_OPTIONS=detect_leaks=0")
  endif()
  set(pytest ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  add_test(NAME python_test COMMAND ${pytest} -m "not slow and not mit")
  add_test(NAME python_slow_test COMMAND ${pytest} -m "slow and not mit")
  if(MMC_HAVE_CHEETAH_SOFTWARE)
    # the bench's host holds MIT's shared memory, whose name is fixed: one test at a time
    add_test(NAME python_mit_test COMMAND ${pytest} -m mit)
    set_tests_properties(python_mit_test PROPERTIES ENVIRONMENT "${python_env};MMC_CTRL=${MMC_CTRL_EXECUTABLE}"
                         LABELS mit RESOURCE_LOCK mit_shared_memory)
  endif()
  add_test(NAME python_example_toy_plant
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/toy_plant.py)
  set_tests_properties(python_test python_slow_test python_example_toy_plant
                       PROPERTIES ENVIRONMENT "${python_env}")
  set_tests_properties(python_test python_example_toy_plant PROPERTIES LABELS python)
  set_tests_properties(python_slow_test PROPERTIES LABELS slow)
endif()

# the sweep engines: GNU parallel stopped midway and resumed, and a real single-node Slurm
# (root only: it starts munged, slurmctld and slurmd); scripts, so not rerun sanitized
if(NOT MMC_SANITIZE)
  add_test(NAME sweep_local_resume COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep/sweep_test.sh)
  add_test(NAME sweep_slurm COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/slurm_ci.sh)
  # the drift test: every generated table and quoted figure of the README and docs/ is
  # what the snapshots in docs/data/ give
  add_test(NAME results_check COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/results.py --check)
  set_tests_properties(results_check PROPERTIES LABELS script)
  set_tests_properties(sweep_local_resume sweep_slurm PROPERTIES
                       ENVIRONMENT "CHEETAH_MMC_CLI=$<TARGET_FILE:cheetah-mmc>" SKIP_RETURN_CODE 77
                       RESOURCE_LOCK cores LABELS script)
endif()
