find_package(mujoco REQUIRED)

file(GLOB_RECURSE ROBOT_MUJOCO_SOURCES CONFIGURE_DEPENDS src/*.cpp)
sovs_add_module(robot_mujoco SOURCES ${ROBOT_MUJOCO_SOURCES} DEPENDS visp_sovs visp_core visp_robot mujoco::mujoco
                                                                    Eigen3::Eigen)

if(BUILD_TESTS)
  file(GLOB_RECURSE ROBOT_MUJOCO_TESTS CONFIGURE_DEPENDS test/*.cpp)
  foreach(src ${ROBOT_MUJOCO_TESTS})
    get_filename_component(name ${src} NAME_WE)
    sovs_add_gtest(${name} ${src} LIBS visp_robot_mujoco LABELS robot_mujoco)
  endforeach()
endif()

if(BUILD_BENCHMARKS)
  file(GLOB ROBOT_MUJOCO_BENCHMARKS CONFIGURE_DEPENDS benchmark/*.cpp)
  foreach(src ${ROBOT_MUJOCO_BENCHMARKS})
    get_filename_component(name ${src} NAME_WE)
    sovs_add_benchmark(${name} ${src} LIBS visp_robot_mujoco)
  endforeach()
endif()
