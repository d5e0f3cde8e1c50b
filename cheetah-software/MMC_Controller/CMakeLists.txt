# cheetah-mmc's controller for a Cheetah-Software tree, built there as user/MMC_Controller
# (beside MIT_Controller, which it extends and whose sources it compiles unchanged):
#   mmc_ctrl         the robot's executable: MIT's controller with the motor map beside it
#   mmc_mit_bridge   (MMC_SIM_BRIDGE=ON) the library cheetah-mmc's simulation steps
# MMC_SOURCE_DIR is a cheetah-mmc checkout: the map is compiled from its src/.
if(NOT MMC_SOURCE_DIR)
  message(FATAL_ERROR "MMC_Controller: configure with -DMMC_SOURCE_DIR=<a cheetah-mmc checkout>")
endif()
option(MMC_SIM_BRIDGE "Build the simulation bridge library for cheetah-mmc" OFF)

set(mit_dir ${PROJECT_SOURCE_DIR}/user/MIT_Controller)
set(mit_includes
  ${CMAKE_CURRENT_SOURCE_DIR} ${mit_dir} ${mit_dir}/Controllers
  ${PROJECT_SOURCE_DIR}/robot/include ${PROJECT_SOURCE_DIR}/common/include
  ${PROJECT_SOURCE_DIR}/common/FootstepPlanner ${PROJECT_SOURCE_DIR}/third-party
  ${PROJECT_SOURCE_DIR}/third-party/ParamHandler ${PROJECT_SOURCE_DIR}/lcm-types/cpp
  ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})

# MIT_Controller's sources as they are, but its main, with MMC_Controller on top
file(GLOB_RECURSE mit_sources ${mit_dir}/*.cpp)
list(FILTER mit_sources EXCLUDE REGEX "/main\\.cpp$")
list(FILTER mit_sources EXCLUDE REGEX "/Controllers/(WBC|WBC_Ctrl|VisionMPC)/")
add_library(mmc_mit_controller SHARED ${mit_sources} MMC_Controller.cpp)
target_include_directories(mmc_mit_controller PUBLIC ${mit_includes})
target_include_directories(mmc_mit_controller SYSTEM PUBLIC ${PROJECT_SOURCE_DIR}/third-party/qpOASES/include)
target_link_libraries(mmc_mit_controller PUBLIC robot biomimetics dynacore_param_handler qpOASES
                      Goldfarb_Optimizer osqp WBC_Ctrl VisionMPC)

# the motor map and the safety stage, from cheetah-mmc (C++20, Eigen, yaml-cpp)
find_package(yaml-cpp REQUIRED)
set(mmc_src ${MMC_SOURCE_DIR}/src)
add_library(mmc_map_core STATIC
  ${mmc_src}/common/atomic_file.cc ${mmc_src}/common/clock.cc ${mmc_src}/common/config.cc
  ${mmc_src}/common/rotation.cc ${mmc_src}/motormap/motor_map.cc ${mmc_src}/motormap/motor_map_file.cc
  ${mmc_src}/control/compensation/compensator_stack.cc
  ${mmc_src}/control/compensation/stance_projection.cc
  ${mmc_src}/compensators/motor_map/attitude_motor_map.cc ${mmc_src}/mit/stack_hook.cc)
set_target_properties(mmc_map_core PROPERTIES CXX_STANDARD 20 CXX_STANDARD_REQUIRED ON
                      POSITION_INDEPENDENT_CODE ON)
# the winner search's min-reduction vectorises without an OpenMP runtime; and the tree's
# own -Werror (MINI_CHEETAH_BUILD) is for its code, not for a dependency's
target_compile_options(mmc_map_core PRIVATE -fopenmp-simd -Wno-error)
target_include_directories(mmc_map_core PUBLIC ${mmc_src} ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mmc_map_core PUBLIC yaml-cpp)

add_executable(mmc_ctrl main.cpp)
set_target_properties(mmc_ctrl PROPERTIES CXX_STANDARD 20 CXX_STANDARD_REQUIRED ON)
target_link_libraries(mmc_ctrl mmc_mit_controller mmc_map_core)

if(MMC_SIM_BRIDGE)
  add_library(mmc_mit_bridge SHARED sim_bridge.cpp)
  target_link_libraries(mmc_mit_bridge PUBLIC mmc_mit_controller)
endif()
