# Prepares a build copy of Cheetah-Software (cmake -P):
#   -DSOURCE=<pristine tree, never written>  -DDEST=<the copy>  -DMMC=<cheetah-mmc checkout>
# It copies the tree, applies patches/*.patch in order, generates the LCM C++ types, and
# adds MMC_Controller as user/MMC_Controller (a link to this checkout's folder, so that
# edits rebuild) and its parameter file to config/, as an owner would in their own tree.
foreach(v SOURCE DEST MMC)
  if(NOT ${v})
    message(FATAL_ERROR "prepare.cmake: -D${v}= is required")
  endif()
endforeach()
if(EXISTS ${DEST}/.mmc-prepared)
  return()
endif()
file(REMOVE_RECURSE ${DEST})
file(COPY ${SOURCE}/ DESTINATION ${DEST})
file(GLOB patches ${MMC}/cheetah-software/patches/*.patch)
list(SORT patches)
find_program(PATCH patch REQUIRED)
foreach(p ${patches})
  execute_process(COMMAND ${PATCH} -p1 --forward -i ${p} WORKING_DIRECTORY ${DEST}
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "prepare.cmake: ${p} does not apply to ${SOURCE}")
  endif()
endforeach()
find_program(LCM_GEN lcm-gen REQUIRED)
file(GLOB lcm_types ${DEST}/lcm-types/*.lcm)
file(MAKE_DIRECTORY ${DEST}/lcm-types/cpp)
execute_process(COMMAND ${LCM_GEN} -x ${lcm_types} --cpp-hpath ${DEST}/lcm-types/cpp
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "prepare.cmake: lcm-gen failed on ${DEST}/lcm-types")
endif()
file(CREATE_LINK ${MMC}/cheetah-software/MMC_Controller ${DEST}/user/MMC_Controller SYMBOLIC)
file(CREATE_LINK ${MMC}/cheetah-software/config/mmc-ctrl-parameters.yaml
     ${DEST}/config/mmc-ctrl-parameters.yaml SYMBOLIC)
file(APPEND ${DEST}/user/CMakeLists.txt "add_subdirectory(MMC_Controller)\n")
file(WRITE ${DEST}/.mmc-prepared "")
