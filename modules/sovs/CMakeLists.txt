file(GLOB_RECURSE SOVS_SOURCES CONFIGURE_DEPENDS src/*.cpp)
sovs_add_module(sovs SOURCES ${SOVS_SOURCES} DEPENDS visp_core visp_visual_features visp_vs Eigen3::Eigen)
sovs_add_module_tests(sovs LIBS visp_sovs visp_robot)
sovs_add_module_benchmarks(LIBS visp_sovs)
