# SPDX-License-Identifier: GPL-3.0-or-later
# Pictures and videos of the arm: the MuJoCo arm renderer (headless, EGL), the composer of a video's frames and the
# ffmpeg encoder. Built when EGL was found (SOVS_HAVE_ARM_RENDERER, top-level CMakeLists.txt); left out of the contrib
# build, where it would serve no program.
if(COMMAND vp_add_module)
  return()
endif()

find_package(mujoco REQUIRED)
file(GLOB ARM_RENDER_SOURCES CONFIGURE_DEPENDS src/*.cpp)
sovs_add_module(arm_render SOURCES ${ARM_RENDER_SOURCES} DEPENDS visp_core)
# MuJoCo's error handlers and its one-at-a-time loader, from robot_mujoco.
target_include_directories(visp_arm_render PRIVATE ${PROJECT_SOURCE_DIR}/modules/robot_mujoco/src/robot)
target_link_libraries(visp_arm_render PRIVATE visp_robot_mujoco mujoco::mujoco OpenGL::EGL sovs-child-process)
target_compile_definitions(visp_arm_render PUBLIC SOVS_HAVE_ARM_RENDERER)
sovs_add_module_tests(arm_render LIBS visp_arm_render visp_robot_mujoco sovs-child-process)
if(TARGET testVideoEncoder)
  target_compile_definitions(testVideoEncoder PRIVATE SOVS_TEST_DIR="${CMAKE_CURRENT_BINARY_DIR}/video-encoder-test")
endif()
sovs_add_module_benchmarks(LIBS visp_arm_render visp_robot_mujoco)
