# The Python module, for Debian's interpreter (the one Debian's NumPy is built for) unless
# -DPython3_EXECUTABLE names another. It lands in <build>/python with its type stub, so
# that PYTHONPATH=<build>/python imports it, and installs among that Python's packages.
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG REQUIRED)

# NO_EXTRAS: no link-time optimisation, which the instrumented (fuzz) build cannot link
# across the module's files, and no stripping
pybind11_add_module(cheetah_mmc NO_EXTRAS module.cc convert.cc simulation.cc motor_map_bindings.cc)
mmc_layer(cheetah_mmc python)
target_link_libraries(cheetah_mmc PRIVATE mmc_experiment mmc_motormap)
set(MMC_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
set_target_properties(cheetah_mmc PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${MMC_PYTHON_DIR})
configure_file(cheetah_mmc.pyi ${MMC_PYTHON_DIR}/cheetah_mmc.pyi COPYONLY)

set(MMC_PYTHON_INSTALL_DIR
    lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages
    CACHE STRING "Where cmake --install puts the module, relative to the prefix")
install(TARGETS cheetah_mmc LIBRARY DESTINATION ${MMC_PYTHON_INSTALL_DIR})
install(FILES cheetah_mmc.pyi DESTINATION ${MMC_PYTHON_INSTALL_DIR})
