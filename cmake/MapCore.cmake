# The robot side of cheetah-mmc: the motor map, its compensator and safety stage, and the
# hook MMC_Controller calls, with nothing of MuJoCo. mmc_ctrl links it in a Cheetah-Software
# tree (cheetah-software/MMC_Controller); this project's build links it alone in a test, so
# that a source missing here fails this build, not only a robot owner's.
#
#   mmc_add_map_core(<target> <hook include folder>)
#
# The hook's header (leg_force_hook.h) sits in MMC_Controller's folder, named by the caller.
set(MMC_MAP_CORE_SRC ${CMAKE_CURRENT_LIST_DIR}/../src)

function(mmc_add_map_core target hook_dir)
  set(s ${MMC_MAP_CORE_SRC})
  add_library(${target} STATIC
    ${s}/common/atomic_file.cc ${s}/common/clock.cc ${s}/common/config.cc ${s}/common/rotation.cc
    ${s}/motormap/motor_map.cc ${s}/motormap/motor_map_file.cc
    ${s}/control/compensation/compensator_stack.cc ${s}/control/compensation/stance_projection.cc
    ${s}/compensators/motor_map/attitude_motor_map.cc ${s}/mit/stack_hook.cc)
  set_target_properties(${target} PROPERTIES CXX_STANDARD 20 CXX_STANDARD_REQUIRED ON
                        POSITION_INDEPENDENT_CODE ON)
  # the winner search's min-reduction vectorises without an OpenMP runtime; and a host
  # tree's -Werror is for its own code, not for a dependency's
  target_compile_options(${target} PRIVATE -fopenmp-simd -Wno-error)
  target_include_directories(${target} PUBLIC ${s} ${hook_dir})
  find_package(Eigen3 3.4 REQUIRED NO_MODULE)
  find_package(yaml-cpp REQUIRED)
  target_link_libraries(${target} PUBLIC Eigen3::Eigen yaml-cpp)
endfunction()
