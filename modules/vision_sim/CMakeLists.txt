file(GLOB VISION_SIM_SOURCES CONFIGURE_DEPENDS src/*.cpp)
sovs_add_module(vision_sim SOURCES ${VISION_SIM_SOURCES} DEPENDS visp_core visp_vision visp_detection visp_robot
                                                                  visp_io)

if(BUILD_TESTS)
  file(GLOB VISION_SIM_TESTS CONFIGURE_DEPENDS test/*.cpp)
  foreach(src ${VISION_SIM_TESTS})
    get_filename_component(name ${src} NAME_WE)
    sovs_add_gtest(${name} ${src} LIBS visp_vision_sim LABELS vision_sim)
  endforeach()
endif()

if(BUILD_BENCHMARKS)
  file(GLOB VISION_SIM_BENCHMARKS CONFIGURE_DEPENDS benchmark/*.cpp)
  foreach(src ${VISION_SIM_BENCHMARKS})
    get_filename_component(name ${src} NAME_WE)
    sovs_add_benchmark(${name} ${src} LIBS visp_vision_sim)
  endforeach()
endif()
