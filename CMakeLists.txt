cmake_minimum_required(VERSION 3.22)
project(cheetah_mmc VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)  # the static layers link into the Python module too
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(MMC_PYTHON "Build the Python module cheetah_mmc (pybind11)" ON)
option(MMC_WITH_ALGLIB "Build the GPL ALGLIB reference QP adapter (tests and benchmarks only)" ON)
include(CTest)  # BUILD_TESTING: the tests and the benchmarks
include(GNUInstallDirs)

add_compile_options(-Wall -Wextra -Wpedantic)

# AddressSanitizer and UndefinedBehaviorSanitizer on everything we build; any report
# fails (no recovery). MMC_FUZZ (clang) also instruments every target for libFuzzer's
# coverage and builds the fuzz targets as fuzzers; without it they run their corpus once.
option(MMC_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(MMC_FUZZ "Build the fuzz targets with libFuzzer (clang)" OFF)
if(MMC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(MMC_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MMC_FUZZ needs clang (libFuzzer): configure with CXX=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Debian's mujocoConfig.cmake names include folders that its -dev package does not ship,
# so locate the library directly
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(MUJOCO_LIBRARY mujoco REQUIRED)
add_library(mmc_mujoco INTERFACE)
target_include_directories(mmc_mujoco INTERFACE ${MUJOCO_INCLUDE_DIR})
target_link_libraries(mmc_mujoco INTERFACE ${MUJOCO_LIBRARY})
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# One folder of src/ is one layer and one target. A layer's headers are reachable only
# through its own include folder, which holds nothing but a link to that layer: a target
# can include "model/..." only if it links mmc_model, so an upward include fails to build.
function(mmc_layer target layer)
  set(dir ${CMAKE_BINARY_DIR}/include/${layer})
  file(MAKE_DIRECTORY ${dir})
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/src/${layer} ${dir}/${layer} SYMBOLIC)
  target_include_directories(${target} PUBLIC ${dir})
endfunction()

# The shipped data, found at run time beside the binaries: bin/../share/cheetah-mmc, in
# the build tree as in an install
set(MMC_DATA_DIR ${CMAKE_BINARY_DIR}/share/cheetah-mmc)
file(MAKE_DIRECTORY ${MMC_DATA_DIR})
foreach(d models experiments)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${d} ${MMC_DATA_DIR}/${d} SYMBOLIC)
endforeach()
install(DIRECTORY models experiments DESTINATION ${CMAKE_INSTALL_DATADIR}/cheetah-mmc)

add_subdirectory(src/common)
add_subdirectory(src/model)
add_subdirectory(src/qp)
add_subdirectory(src/motormap)
add_subdirectory(src/control)
add_subdirectory(src/compensators)
add_subdirectory(src/sim)
include(cmake/CheetahSoftware.cmake)
add_subdirectory(src/mit)
add_subdirectory(src/backends)
add_subdirectory(src/plants)
add_subdirectory(src/experiment)
add_subdirectory(src/app)
if(MMC_PYTHON)
  add_subdirectory(src/python)
endif()

option(MMC_BENCHMARKS "Build the Google Benchmark targets (with the tests)" ON)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
  if(MMC_BENCHMARKS)
    find_package(benchmark REQUIRED)
    add_subdirectory(bench)
  endif()
endif()
