# cheetah-mmc's controller for a Cheetah-Software tree, built there as user/MMC_Controller
# (beside MIT_Controller, which it extends and whose sources it compiles unchanged):
#   mmc_ctrl         the robot's executable: MIT's controller with the motor map beside it
#   mmc_mit_bridge   (MMC_SIM_BRIDGE=ON) the library cheetah-mmc's simulation steps
#   mmc_mit_plant    (MMC_SIM_BRIDGE=ON) MIT's simulator dynamics, cheetah-mmc's `mit` plant
#   mmc_mit_host     (MMC_SIM_BRIDGE=ON) the simulator's side of MIT's shared memory, which
#                    drives an mmc_ctrl in its own process (backend `mit_ctrl`)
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

# the motor map and the safety stage: cheetah-mmc's map core (C++20, Eigen, yaml-cpp), one
# target whose sources cheetah-mmc keeps in one list
include(${MMC_SOURCE_DIR}/cmake/MapCore.cmake)
mmc_add_map_core(mmc_map_core ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(mmc_ctrl main.cpp)
set_target_properties(mmc_ctrl PROPERTIES CXX_STANDARD 20 CXX_STANDARD_REQUIRED ON)
target_link_libraries(mmc_ctrl mmc_mit_controller mmc_map_core)

if(MMC_SIM_BRIDGE)
  add_library(mmc_mit_bridge SHARED sim_bridge.cpp)
  target_link_libraries(mmc_mit_bridge PUBLIC mmc_mit_controller)
  # MIT's simulator dynamics alone, for cheetah-mmc's `mit` plant
  add_library(mmc_mit_plant SHARED sim_plant.cpp)
  target_include_directories(mmc_mit_plant PRIVATE ${mit_includes})
  target_link_libraries(mmc_mit_plant PUBLIC biomimetics)
  add_library(mmc_mit_host SHARED sim_host.cpp)
  target_include_directories(mmc_mit_host PRIVATE ${mit_includes})
  target_link_libraries(mmc_mit_host PUBLIC biomimetics pthread)
endif()
