find_package(glfw3 3.3 REQUIRED)
find_package(OpenGL REQUIRED)

# MuJoCo's renderer in a GLFW window: the offscreen renderer and the viewer
add_library(mmc_render render.cc viewer.cc)
mmc_layer(mmc_render app)
target_link_libraries(mmc_render PUBLIC mmc_experiment mmc_mujoco PRIVATE glfw OpenGL::GL)

add_executable(cheetah-mmc main.cc)
target_link_libraries(cheetah-mmc PRIVATE mmc_experiment mmc_render CLI11::CLI11)
install(TARGETS cheetah-mmc RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
