# SPDX-License-Identifier: GPL-3.0-or-later
# The standalone build's helper that starts other programs (gnuplot, ffmpeg); the contrib build has none to start.
add_subdirectory(child_process)
add_subdirectory(sovs)
add_subdirectory(tag_pose)
if(BUILD_ROBOT_MUJOCO)
  add_subdirectory(robot_mujoco)
endif()
if(BUILD_VISION_SIM)
  add_subdirectory(vision_sim)
endif()
# The arm renderer and the videos' frames and encoder, when EGL was found (top-level CMakeLists.txt).
if(SOVS_HAVE_ARM_RENDERER)
  add_subdirectory(arm_render)
endif()
# The study of the paper runs the simulated arm and the rendered camera.
if(BUILD_ROBOT_MUJOCO AND BUILD_VISION_SIM)
  add_subdirectory(study)
endif()
