find_package(mujoco REQUIRED)

file(GLOB_RECURSE ROBOT_MUJOCO_SOURCES CONFIGURE_DEPENDS src/*.cpp)
sovs_add_module(robot_mujoco SOURCES ${ROBOT_MUJOCO_SOURCES} DEPENDS visp_sovs visp_core visp_robot mujoco::mujoco
                                                                    Eigen3::Eigen)
sovs_add_module_tests(robot_mujoco LIBS visp_robot_mujoco)
sovs_add_module_benchmarks(LIBS visp_robot_mujoco)
