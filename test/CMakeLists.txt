# SPDX-License-Identifier: GPL-3.0-or-later
# Cross-module tests: comparisons with ViSP's first-order PBVS, allocation checks, the installed package.
sovs_add_gtest(testCompareFirstOrderPBVS testCompareFirstOrderPBVS.cpp LIBS visp_sovs visp_robot LABELS integration)
if(BUILD_ROBOT_MUJOCO)
  sovs_add_gtest(testNoAllocation testNoAllocation.cpp LIBS visp_sovs visp_robot_mujoco LABELS integration)
  target_compile_definitions(testNoAllocation PRIVATE SOVS_HAVE_ROBOT_MUJOCO)
else()
  sovs_add_gtest(testNoAllocation testNoAllocation.cpp LIBS visp_sovs LABELS integration)
endif()
if(BUILD_ROBOT_MUJOCO AND BUILD_VISION_SIM)
  sovs_add_gtest(testVisionInTheLoop testVisionInTheLoop.cpp LIBS visp_sovs visp_tag_pose visp_vision_sim visp_robot_mujoco visp_robot
                 LABELS integration)
endif()

# Installs sovs into a scratch prefix and builds a downstream project against it with find_package(sovs).
add_test(NAME testInstalledPackage
         COMMAND ${CMAKE_COMMAND} -DSOVS_BINARY_DIR=${CMAKE_BINARY_DIR} -DDOWNSTREAM_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/downstream
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/downstream-check -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}
                 -DSANITIZE=${SOVS_SANITIZE} -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/downstream/check.cmake)
set_tests_properties(testInstalledPackage PROPERTIES LABELS integration TIMEOUT 900 RUN_SERIAL TRUE
                                                FIXTURES_SETUP sovs_installed)
if(TARGET visp_study)
  sovs_add_gtest(testGen3SecondOrderPD testGen3SecondOrderPD.cpp LIBS visp_study LABELS integration)
  # One hour of simulated time at 1 kHz (about a minute in Release). Under the sanitizers, which run the same code
  # about 10 times slower, 5 minutes and no memory check: AddressSanitizer keeps freed blocks in quarantine.
  sovs_add_gtest(testGen3Soak testGen3Soak.cpp LIBS visp_study LABELS soak)
  if(SOVS_SANITIZE)
    target_compile_definitions(testGen3Soak PRIVATE SOVS_SOAK_SECONDS=300. SOVS_SOAK_CHECK_MEMORY=0)
  else()
    target_compile_definitions(testGen3Soak PRIVATE SOVS_SOAK_SECONDS=3600. SOVS_SOAK_CHECK_MEMORY=1)
  endif()
  set_tests_properties(testGen3Soak PROPERTIES TIMEOUT 1200)
endif()

# Every source file of the tree carries the licence's SPDX line.
add_test(NAME testSpdxLines COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_spdx.cmake)
set_tests_properties(testSpdxLines PROPERTIES LABELS integration)

if(TARGET sovs-experiments)
  # scripts/slurm-study refuses bad arguments and a missing sbatch (no Slurm needed).
  add_test(NAME slurm-study-refusals
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/check_slurm_study_refusals.sh $<TARGET_FILE:sovs-experiments>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/slurm-study-refusals)
  set_tests_properties(slurm-study-refusals PROPERTIES LABELS app)
  # scripts/slurm-study on a real single-node Slurm that the test starts (root, Debian's slurm-wlm and munge), else
  # skipped; alone, for its 5 minutes' budget on 2 cores.
  add_test(NAME slurm-study
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/check_slurm_study.sh $<TARGET_FILE:sovs-experiments>
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(slurm-study PROPERTIES LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 330 RUN_SERIAL TRUE)
endif()

# scripts/run-fuzz refuses bad arguments and a build folder configured without SOVS_FUZZ before it installs anything.
add_test(NAME run-fuzz-refusals COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_run_fuzz_refusals.sh ${PROJECT_SOURCE_DIR}
                                        ${CMAKE_CURRENT_BINARY_DIR}/run-fuzz-refusals)
set_tests_properties(run-fuzz-refusals PROPERTIES LABELS integration TIMEOUT 120)

# The GNU parallel and Slurm recipes of doc/scaling.md are the lines the scaling and Slurm tests run, word for word.
add_test(NAME readme-recipes COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_readme_recipes.sh ${PROJECT_SOURCE_DIR}
                                     gnu-parallel slurm-study)
set_tests_properties(readme-recipes PROPERTIES LABELS integration)

# No source starts a program through a shell: no system(), no popen().
add_test(NAME testNoShell COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_shell.cmake)
set_tests_properties(testNoShell PROPERTIES LABELS integration)
# The same check on a tree with two calls and three longer names that end the same way (std::system_error, ...).
add_test(NAME testNoShellCatches
         COMMAND ${CMAKE_COMMAND} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/no-shell-check
                 -DCHECK=${CMAKE_CURRENT_SOURCE_DIR}/check_no_shell.cmake -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_shell_catches.cmake)
set_tests_properties(testNoShellCatches PROPERTIES LABELS integration)

# scripts/compare-study, which compares two study output folders run by run.
add_test(NAME compare-study COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_compare_study.sh ${PROJECT_SOURCE_DIR}
                                    ${CMAKE_CURRENT_BINARY_DIR}/compare-study)
set_tests_properties(compare-study PROPERTIES LABELS integration FAIL_REGULAR_EXPRESSION "FAIL")

# scripts/check-study-checksums, which checks a study's outputs against the recorded checksums of the default study.
add_test(NAME check-study-checksums COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/study/check_study_checksums.sh
                                            ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/check-study-checksums)
set_tests_properties(check-study-checksums PROPERTIES LABELS integration FAIL_REGULAR_EXPRESSION "FAIL")
