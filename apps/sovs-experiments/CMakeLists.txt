# SPDX-License-Identifier: GPL-3.0-or-later
# sovs-experiments: the command line over the study library (visp_study), and what it writes from the runs made,
# the report and the figures, which the app's tests also drive.
add_library(sovs-experiments-report STATIC report.cpp rotation_report.cpp sweep_report.cpp limits_report.cpp plots.cpp)
target_include_directories(sovs-experiments-report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sovs-experiments-report PUBLIC visp_study sovs-child-process)

add_executable(sovs-experiments main.cpp)
target_link_libraries(sovs-experiments PRIVATE sovs-experiments-report visp_study sovs-child-process)
install(TARGETS sovs-experiments RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Videos of the runs (--video, sovs-video) when the arm renderer was built; otherwise --video says why it is missing.
if(SOVS_HAVE_ARM_RENDERER)
  # video.cpp compiled once for the two programs, the test and the benchmark.
  add_library(sovs-video-frames OBJECT video.cpp)
  target_link_libraries(sovs-video-frames PUBLIC visp_arm_render visp_study visp_vision_sim visp_io sovs-child-process)
  target_link_libraries(sovs-experiments PRIVATE sovs-video-frames)
  add_executable(sovs-video video_main.cpp)
  target_link_libraries(sovs-video PRIVATE sovs-video-frames)
  target_compile_definitions(sovs-video PRIVATE SOVS_DATA_DIR="${SOVS_DATA_DIR}")
  install(TARGETS sovs-video RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  if(BUILD_TESTS)
    # Videos of a short section III run and a short section IV run, checked with ffprobe and on decoded frames.
    sovs_add_gtest(testRunVideo test/testRunVideo.cpp LIBS sovs-video-frames LABELS app)
    target_compile_definitions(testRunVideo PRIVATE SOVS_EXPERIMENTS_EXE="$<TARGET_FILE:sovs-experiments>"
                                                    SOVS_TEST_DIR="${CMAKE_CURRENT_BINARY_DIR}/video-test")
    add_dependencies(testRunVideo sovs-experiments)

    # sovs-video refuses bad options and inputs with the value or the file in the message, exit status 1.
    set(video_dir ${CMAKE_CURRENT_BINARY_DIR}/video-cli)
    set(video_csv ${video_dir}/run/fixed-L1_SO_L1_Lv_noise0_seed1.csv)
    add_test(NAME sovs-video-inputs COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test/make_video_inputs.sh
                                            $<TARGET_FILE:sovs-experiments> ${video_dir})
    set_tests_properties(sovs-video-inputs PROPERTIES LABELS app FIXTURES_SETUP video-inputs)
    function(sovs_video_refuses name expected)
      cmake_parse_arguments(V "" "PATH" "" ${ARGN})
      sovs_add_refusal_test(sovs-video-refuses-${name} sovs-video "${expected}" ${V_UNPARSED_ARGUMENTS})
      set_tests_properties(sovs-video-refuses-${name} PROPERTIES FIXTURES_REQUIRED video-inputs TIMEOUT 120)
      if(V_PATH)
        set_tests_properties(sovs-video-refuses-${name} PROPERTIES ENVIRONMENT "PATH=${V_PATH}:$ENV{PATH}")
      endif()
    endfunction()
    sovs_video_refuses(fps "--fps 1e12 is out of bounds: 0.1 <= F <= 1000" --fps 1e12 ${video_csv})
    sovs_video_refuses(fps-zero "--fps 0 is out of bounds: 0.1 <= F <= 1000" --fps 0 ${video_csv})
    sovs_video_refuses(fps-nan "--fps expects a number, got 'nan'" --fps nan ${video_csv})
    sovs_video_refuses(fps-twice "option --fps is given twice" --fps 25 --fps 30 ${video_csv})
    sovs_video_refuses(timeout "--timeout 0 is out of bounds: 0.1 <= S <= 3600" --timeout 0 ${video_csv})
    sovs_video_refuses(model "--model '/nonexistent.xml' is not a readable file" --model /nonexistent.xml ${video_csv})
    sovs_video_refuses(unknown-option "unknown option '--bogus'" --bogus ${video_csv})
    sovs_video_refuses(no-run "no run given" --fps 25)
    sovs_video_refuses(folder "cannot read the time series '${video_dir}': it is a folder" ${video_dir})
    sovs_video_refuses(frame-before "time -1 s is outside the run '${video_csv}' (0 to 1 s)" NO_FILE ${video_dir}/f.png
                       --frame -1 ${video_dir}/f.png ${video_csv})
    sovs_video_refuses(frame-after "time 1e+09 s is outside the run '${video_csv}' (0 to 1 s)" NO_FILE ${video_dir}/f.png
                       --frame 1e9 ${video_dir}/f.png ${video_csv})
    sovs_video_refuses(frame-extension "'${video_dir}/f.tif' is not a .png, .jpg or .jpeg file" NO_FILE
                       ${video_dir}/f.tif --frame 0.5 ${video_dir}/f.tif ${video_csv})
    sovs_video_refuses(frame-missing-folder "cannot write '${video_dir}/missing/f.png' (No such file or directory)"
                       --frame 0.5 ${video_dir}/missing/f.png ${video_csv})
    sovs_video_refuses(frame-proc "cannot write '/proc/f.png'" --frame 0.5 /proc/f.png ${video_csv})
    sovs_video_refuses(frame-full-disk "cannot write '${video_dir}/full.png' (No space left on device)" --frame 0.5
                       ${video_dir}/full.png ${video_csv})
    sovs_video_refuses(not-finite "'${video_dir}/fixed-L1_nan.csv' line 4, column 'err_t': nan is not finite"
                       ${video_dir}/fixed-L1_nan.csv)
    sovs_video_refuses(billions-of-frames "1e+08 s at 25 frames per second make 2.5e+09 frames, more than the 100000"
                       ${video_dir}/fixed-L1_far.csv)
    sovs_video_refuses(frames-overflow "1e+300 s at 25 frames per second make 2.5e+301 frames" --frame 0
                       ${video_dir}/f.png ${video_dir}/fixed-L1_farther.csv)
    # ffmpeg programs that misbehave: no video written is an error, one that never reads meets the time limit.
    sovs_video_refuses(ffmpeg-writes-nothing
                       "ffmpeg ended with exit status 0 but wrote no complete video to '${video_dir}/run/fixed-L1_SO_L1_Lv_noise0_seed1.mp4'"
                       PATH ${video_dir}/bin-writes-nothing ${video_csv})
    sovs_video_refuses(ffmpeg-never-reads "ffmpeg stopped taking the frames of '${video_dir}/run/fixed-L1_SO_L1_Lv_noise0_seed1.mp4' (it took none for the time limit)"
                       PATH ${video_dir}/bin-never-reads --timeout 1 ${video_csv})
    # SIGTERM stops sovs-video and its ffmpeg, and sovs-experiments --video with its; a read-only folder is named as
    # such; an ffmpeg that writes nothing fails the study.
    add_test(NAME sovs-video-children COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test/check_video_children.sh
                                              $<TARGET_FILE:sovs-video> $<TARGET_FILE:sovs-experiments> ${video_dir})
    set_tests_properties(sovs-video-children PROPERTIES LABELS app FIXTURES_REQUIRED video-inputs TIMEOUT 120
                         FAIL_REGULAR_EXPRESSION "FAIL")
    set_tests_properties(sovs-video-refuses-ffmpeg-never-reads sovs-video-refuses-ffmpeg-writes-nothing
                         sovs-video-children PROPERTIES RESOURCE_LOCK video-cli-run)
  endif()
  if(BUILD_BENCHMARKS)
    sovs_add_benchmark(benchmarkVideoFrame benchmarkVideoFrame.cpp LIBS sovs-video-frames)
    target_compile_definitions(benchmarkVideoFrame PRIVATE SOVS_EXPERIMENTS_EXE="$<TARGET_FILE:sovs-experiments>"
                                                           SOVS_BENCHMARK_DIR="${CMAKE_CURRENT_BINARY_DIR}/video-benchmark")
    add_dependencies(benchmarkVideoFrame sovs-experiments)
  endif()
else()
  target_sources(sovs-experiments PRIVATE video_unavailable.cpp)
  if(NOT BUILD_ARM_RENDERER)
    set(missing "sovs was configured with BUILD_ARM_RENDERER=OFF")
  else()
    set(missing "EGL was not found when sovs was configured (Debian: apt-get install libegl-dev libgl1-mesa-dri, then reconfigure)")
  endif()
  target_compile_definitions(sovs-experiments PRIVATE SOVS_VIDEO_MISSING="${missing}")
endif()

if(BUILD_TESTS)
  # --help lists every option group.
  add_test(NAME sovs-experiments-help COMMAND sovs-experiments --help)
  set_tests_properties(sovs-experiments-help PROPERTIES LABELS app PASS_REGULAR_EXPRESSION
                       "--scenario.*--controller.*--feature.*--edot.*--noise.*--seeds.*--duration.*--servo-rate.*--out")
  # Without gnuplot on the PATH the study still runs and says, in one line, that it draws no figure.
  add_test(NAME sovs-experiments-without-gnuplot
           COMMAND ${CMAKE_COMMAND} -E env PATH=/nonexistent $<TARGET_FILE:sovs-experiments> --scenario fixed-L1
                   --controller SO --noise 0 --duration 0.2 --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/without-gnuplot)
  set_tests_properties(sovs-experiments-without-gnuplot PROPERTIES LABELS app PASS_REGULAR_EXPRESSION
                       "gnuplot not found, no figures drawn")
  # --help states the bounds and the rule of the rates.
  add_test(NAME sovs-experiments-help-bounds COMMAND sovs-experiments --help)
  set_tests_properties(sovs-experiments-help-bounds PROPERTIES LABELS app PASS_REGULAR_EXPRESSION
                       "--seeds N[^\n]*1 <= N <= 1000.*--duration T[^\n]*0.1 <= T <= 600.*physics rate must be an integer multiple of the torque rate.*--sigma-t M[^\n]*0 <= M <= 0.1.*--occlusion T[^\n]*0 <= T <= 600")

  # A value repeated in a list is one run, not two runs writing the same time series.
  add_test(NAME sovs-experiments-repeated-values
           COMMAND sovs-experiments --scenario fixed-L1,fixed-L1 --controller SO,SO,FO --edot Lv,Lv --noise 0,0 --list)
  set_tests_properties(sovs-experiments-repeated-values PROPERTIES LABELS app PASS_REGULAR_EXPRESSION
                       "^fixed-L1_SO_L1_Lv_noise0_seed1\nfixed-L1_FO_L1_noise0_seed1\n$")

  # Bad values are refused before anything is written, with the option and the value in the message.
  set(refused_out ${CMAKE_CURRENT_BINARY_DIR}/refused)
  function(sovs_experiments_refuses name expected)
    # A folder of its own: a test that fails by running is not seen again in the others.
    sovs_add_refusal_test(sovs-experiments-refuses-${name} sovs-experiments "${expected}" NO_FILE
                          ${refused_out}-${name} --out ${refused_out}-${name} ${ARGN})
  endfunction()
  sovs_experiments_refuses(controller "--controller: unknown value 'PID'" --controller PID)
  sovs_experiments_refuses(unknown-option "unknown option '--bogus'" --bogus)
  sovs_experiments_refuses(missing-value "option --seed needs a value" --seed)
  sovs_experiments_refuses(sigma-t "--sigma-t -1 is out of bounds: 0 <= M <= 0.1" --sigma-t -1)
  sovs_experiments_refuses(occlusion "--occlusion -1 is out of bounds: 0 <= T <= 600" --occlusion -1)
  sovs_experiments_refuses(occlusion-after-end "--occlusion 20 s starts after the end of the section IV runs (15 s)"
                           --occlusion 20)
  sovs_experiments_refuses(duration "--duration 1e308 is out of bounds: 0.1 <= T <= 600" --duration 1e308)
  sovs_experiments_refuses(seeds "--seeds 1000000000 is out of bounds: integer 1 to 1000" --seeds 1000000000 --list)
  sovs_experiments_refuses(seed-integer "--seed expects an integer, got '2.5'" --seed 2.5)
  sovs_experiments_refuses(torque-rate "--torque-rate 1e6 is out of bounds: 1 <= R <= 100000" --torque-rate 1e6)
  sovs_experiments_refuses(torque-rate-multiple
                           "--physics-rate 1000 Hz must be an integer multiple of --torque-rate 2000 Hz"
                           --torque-rate 2000)
  sovs_experiments_refuses(servo-rate-multiple "--torque-rate 1000 Hz must be an integer multiple of --servo-rate 30 Hz"
                           --servo-rate 30)
  sovs_experiments_refuses(log-rate-multiple "--torque-rate 1000 Hz must be an integer multiple of --log-rate 300 Hz"
                           --log-rate 300)
  sovs_experiments_refuses(physics-rate "--physics-rate 50 is out of bounds: 100 < R <= 100000" --physics-rate 50)
  sovs_experiments_refuses(gain-nan "--so-kp expects a number, got 'nan'" --so-kp nan)
  sovs_experiments_refuses(real-so-kd "--real-so-kd -3 is out of bounds: 0 <= K <= 1000" --real-so-kd -3)
  sovs_experiments_refuses(velocity-limits "--velocity-limits: unknown value 'fast'" --velocity-limits fast)
  sovs_experiments_refuses(controller-model "the controller's model '/nonexistent.xml' does not exist"
                           --controller-model /nonexistent.xml)
  sovs_experiments_refuses(empty-selection "the selection leaves no run" --scenario fixed-ibvs --controller FO)
  sovs_experiments_refuses(robot "ur10\" is neither an arm name (gen3, ur5e, panda) nor an MJCF file" --robot ur10)
  sovs_experiments_refuses(robot-file "/nonexistent.xml\" is neither an arm name" --robot /nonexistent.xml)
  sovs_experiments_refuses(robot-and-model "--robot and --model both name the plant: give one of them" --robot ur5e
                           --model ${PROJECT_SOURCE_DIR}/data/kinova_gen3.xml)
  sovs_experiments_refuses(camera-site "no site \"lens\" in" --camera-site lens)
  # The Panda's file has Franka's one speed-limit set: --velocity-limits hard asked for says what to do.
  sovs_experiments_refuses(robot-limit-set "has no speed-limit set \"hard\"" --robot panda --velocity-limits hard)
  # The limits modes: an unknown mode, --limits-aware (the mode scale) against another mode, a margin that is negative,
  # not a number, absurd or without the QP that applies it.
  sovs_experiments_refuses(limits-mode "--limits-mode: unknown value 'hard' (expected none, scale, qp)"
                           --limits-mode hard)
  sovs_experiments_refuses(limits-mode-conflict
                           "--limits-aware (the mode scale) and --limits-mode qp contradict each other: give one of them"
                           --limits-aware --limits-mode qp)
  sovs_experiments_refuses(visibility-margin-negative "--visibility-margin -1 is out of bounds: 0 <= PX <= 300"
                           --limits-mode qp --visibility-margin -1)
  sovs_experiments_refuses(visibility-margin-nan "--visibility-margin expects a number, got 'nan'" --limits-mode qp
                           --visibility-margin nan)
  sovs_experiments_refuses(visibility-margin-text "--visibility-margin expects a number, got '20px'" --limits-mode qp
                           --visibility-margin 20px)
  sovs_experiments_refuses(visibility-margin-absurd "--visibility-margin 1e6 is out of bounds: 0 <= PX <= 300"
                           --limits-mode qp --visibility-margin 1e6)
  sovs_experiments_refuses(visibility-margin-without-qp
                           "--visibility-margin acts through the QP of --limits-mode qp, and the limits mode is none"
                           --visibility-margin 20)
  # --limits-mode qp keeps the SO-IBVS run within the limits and the corners in the image (check_limits_qp.sh).
  add_test(NAME sovs-experiments-limits-qp
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test/check_limits_qp.sh $<TARGET_FILE:sovs-experiments>
                   ${CMAKE_CURRENT_BINARY_DIR}/limits-qp)
  set_tests_properties(sovs-experiments-limits-qp PROPERTIES LABELS app TIMEOUT 300 FAIL_REGULAR_EXPRESSION "FAIL")
  # The desired frame's motion is planned where the reference moves; at a fixed one it would be L v exactly.
  sovs_experiments_refuses(edot-motion-fixed "the selection leaves no run" --scenario fixed-L1,fixed-L2,real-L1
                           --controller SO --edot motion)

  # The estimators beyond the paper, and where each is planned: the observer in every PBVS scenario (with
  # --pose-filter for the others), the desired motion on the two tracking scenarios, tracking-L1 with SO only.
  add_test(NAME sovs-experiments-beyond-the-paper
           COMMAND sovs-experiments --scenario fixed-L1,fixed-ibvs,tracking-L2,tracking-L1,real-L2 --edot motion,observer
                   --noise 0 --pose-filter --list)
  set_tests_properties(sovs-experiments-beyond-the-paper PROPERTIES LABELS app PASS_REGULAR_EXPRESSION
                       "^fixed-L1_FO_L1_noise0_seed1\nfixed-L1_FOFF_L1_noise0_seed1\nfixed-L1_SO_L1_observer_noise0_seed1\ntracking-L2_FO_L2_noise0_seed1\ntracking-L2_FOFF_L2_noise0_seed1\ntracking-L2_SO_L2_motion_noise0_seed1\ntracking-L2_SO_L2_observer_noise0_seed1\ntracking-L1_SO_L1_motion_noise0_seed1\ntracking-L1_SO_L1_observer_noise0_seed1\nreal-L2_FO_L2_noise0_seed1\nreal-L2_SO_L2_observer_noise0_seed1\n$")
  # --pose-filter in front of FO and SO on the noisy tracking run: less torque variation, no added lag.
  add_test(NAME sovs-experiments-pose-filter
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test/check_pose_filter.sh $<TARGET_FILE:sovs-experiments>
                   ${CMAKE_CURRENT_BINARY_DIR}/pose-filter)
  set_tests_properties(sovs-experiments-pose-filter PROPERTIES LABELS app TIMEOUT 300)

  # An arm without a hard speed-limit set runs with no other option, on its nominal set; asked for, the hard set is
  # refused with the fix.
  add_test(NAME sovs-experiments-ur5e-nominal-limits
           COMMAND sovs-experiments --robot ur5e --scenario fixed-L1 --controller SO --noise 0 --duration 0.2
                   --no-plots --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/ur5e-nominal-limits)
  set_tests_properties(sovs-experiments-ur5e-nominal-limits PROPERTIES LABELS app TIMEOUT 120)
  add_test(NAME sovs-experiments-ur5e-hard-limits-refused
           COMMAND sovs-experiments --robot ur5e --velocity-limits hard --scenario fixed-L1 --list)
  set_tests_properties(sovs-experiments-ur5e-hard-limits-refused PROPERTIES LABELS app WILL_FAIL TRUE)
  add_test(NAME sovs-experiments-ur5e-hard-limits-message
           COMMAND sovs-experiments --robot ur5e --velocity-limits hard --scenario fixed-L1 --list)
  set_tests_properties(sovs-experiments-ur5e-hard-limits-message PROPERTIES LABELS app PASS_REGULAR_EXPRESSION
                       "universal_robots_ur5e.xml\" has no speed-limit set \"hard\": add <custom><numeric name=\"sovs_velocity_limit_hard\"")

  # A run the arm cannot start (its initial pose out of reach) is "not ok" with a note; the study still completes.
  add_test(NAME sovs-experiments-unreachable
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test/check_unreachable.sh $<TARGET_FILE:sovs-experiments>
                   ${PROJECT_SOURCE_DIR}/data/universal_robots_ur5e.xml ${CMAKE_CURRENT_BINARY_DIR}/unreachable)
  set_tests_properties(sovs-experiments-unreachable PROPERTIES LABELS app TIMEOUT 300 FAIL_REGULAR_EXPRESSION "FAIL")

  # The report names the runs that passed near a singularity (sigma_min below 0.02), and only those.
  add_test(NAME sovs-experiments-near-singular
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test/check_near_singular.sh $<TARGET_FILE:sovs-experiments>
                   ${PROJECT_SOURCE_DIR}/data/universal_robots_ur5e.xml ${CMAKE_CURRENT_BINARY_DIR}/near-singular)
  set_tests_properties(sovs-experiments-near-singular PROPERTIES LABELS app TIMEOUT 300 FAIL_REGULAR_EXPRESSION "FAIL")

  # The Panda's section III placement: its fixed-scene PBVS runs converge, with the translation alone they do not.
  add_test(NAME sovs-experiments-panda-placement
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test/check_panda_placement.sh $<TARGET_FILE:sovs-experiments>
                   ${PROJECT_SOURCE_DIR}/data/franka_emika_panda.xml ${CMAKE_CURRENT_BINARY_DIR}/panda-placement)
  set_tests_properties(sovs-experiments-panda-placement PROPERTIES LABELS app TIMEOUT 300 FAIL_REGULAR_EXPRESSION "FAIL")

  # A shard's manifest records the arm and its model file only when --robot names the plant.
  add_test(NAME sovs-experiments-manifest-arm
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test/check_manifest_arm.sh $<TARGET_FILE:sovs-experiments>
                   ${CMAKE_CURRENT_BINARY_DIR}/manifest-arm)
  set_tests_properties(sovs-experiments-manifest-arm PROPERTIES LABELS app TIMEOUT 120 FAIL_REGULAR_EXPRESSION "FAIL")

  # A failed write (the file a link to /dev/full, a full disk) is an error naming the file, and exit status 1.
  set(one_run --scenario fixed-L1 --controller SO --noise 0 --duration 1 --quiet)
  foreach(full metrics.csv fixed-L1_SO_L1_Lv_noise0_seed1.csv.part report.md fig2-fixed-L1.gp fig2-fixed-L1.png)
    set(dir ${CMAKE_CURRENT_BINARY_DIR}/full-disk/${full})
    set(expected "cannot write '${dir}/${full}' (No space left on device)")
    if(full MATCHES "png$")
      set(expected "gnuplot failed to write '${dir}/${full}'")
    endif()
    add_test(NAME sovs-experiments-full-disk-${full}
             COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:sovs-experiments> "-DARGS=${one_run};--out;${dir}" -DDIR=${dir}
                     -DFULL=${full} "-DEXPECT=${expected}" -P ${CMAKE_CURRENT_SOURCE_DIR}/test/check_write_error.cmake)
    set_tests_properties(sovs-experiments-full-disk-${full} PROPERTIES LABELS app)
  endforeach()

  # Ctrl-C and SIGTERM: no half-written time series, a metrics row for every one, the missing runs in report.md.
  foreach(signal INT TERM)
    set(status 130)
    if(signal STREQUAL "TERM")
      set(status 143)
    endif()
    add_test(NAME sovs-experiments-interrupted-${signal}
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test/check_interrupt.sh $<TARGET_FILE:sovs-experiments>
                     ${CMAKE_CURRENT_BINARY_DIR}/interrupted-${signal} ${signal} ${status} 1)
    set_tests_properties(sovs-experiments-interrupted-${signal} PROPERTIES LABELS app TIMEOUT 900)
    # The same with two runs at a time: the completed ones kept in plan order, the one stopped midway named.
    add_test(NAME sovs-experiments-interrupted-${signal}-jobs2
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test/check_interrupt.sh $<TARGET_FILE:sovs-experiments>
                     ${CMAKE_CURRENT_BINARY_DIR}/interrupted-${signal}-jobs2 ${signal} ${status} 2)
    set_tests_properties(sovs-experiments-interrupted-${signal}-jobs2 PROPERTIES LABELS app TIMEOUT 900)
  endforeach()

  # The same outputs whatever the number of jobs, and from three shards (GNU parallel) merged; a sweep's runs, column
  # and table.
  foreach(mode jobs shard sweep)
    add_test(NAME sovs-experiments-scaling-${mode}
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test/check_scaling.sh $<TARGET_FILE:sovs-experiments>
                     ${CMAKE_CURRENT_BINARY_DIR}/scaling-${mode} ${mode})
    set_tests_properties(sovs-experiments-scaling-${mode} PROPERTIES LABELS app TIMEOUT 900 PASS_REGULAR_EXPRESSION
                         "byte-identical|sweep of so-kp" FAIL_REGULAR_EXPRESSION "FAIL")
  endforeach()
  # A sweep lists its runs value by value; a bad name or value is refused with the bound, like the option itself.
  add_test(NAME sovs-experiments-sweep-list
           COMMAND sovs-experiments --scenario fixed-L1 --controller SO,FO --edot Lv --noise 0 --sweep fo-kp=1,2.5 --list)
  set_tests_properties(sovs-experiments-sweep-list PROPERTIES LABELS app PASS_REGULAR_EXPRESSION
                       "^fixed-L1_SO_L1_Lv_noise0_seed1_fo-kp1\nfixed-L1_FO_L1_noise0_seed1_fo-kp1\nfixed-L1_SO_L1_Lv_noise0_seed1_fo-kp2.5\nfixed-L1_FO_L1_noise0_seed1_fo-kp2.5\n$")
  # --shard 2/3 lists the runs i with i mod 3 = 1 of the selection.
  add_test(NAME sovs-experiments-shard-list
           COMMAND sovs-experiments --scenario fixed-L1,fixed-L2 --edot Lv --noise 0 --shard 2/3 --list)
  set_tests_properties(sovs-experiments-shard-list PROPERTIES LABELS app PASS_REGULAR_EXPRESSION
                       "^fixed-L1_FOFF_L1_noise0_seed1\nfixed-L2_FOFF_L2_noise0_seed1\n$")
  sovs_experiments_refuses(sweep-name "--sweep: 'fo-form' is not a numeric option (expected one of servo-rate" --sweep fo-form=1)
  sovs_experiments_refuses(sweep-value "--so-kp -1 is out of bounds: 0 < K <= 10000" --sweep so-kp=4,-1)
  sovs_experiments_refuses(sweep-form "--sweep expects NAME=LIST" --sweep so-kp)
  sovs_experiments_refuses(sweep-rates "--torque-rate 1000 Hz must be an integer multiple of --servo-rate 30 Hz"
                           --sweep servo-rate=20,30)
  sovs_experiments_refuses(jobs "--jobs 0 is out of bounds: integer 1 to 1024" --jobs 0)
  sovs_experiments_refuses(shard "--shard K 4 is out of bounds: integer 1 to 3" --shard 4/3)
  sovs_experiments_refuses(shard-form "--shard expects K/N" --shard 2)
  # A second value of a single-valued option would replace the first; a swept option given on its own too would
  # put in the report a value no run used.
  sovs_experiments_refuses(sweep-twice "option --sweep is given twice" --sweep so-kp=4 --sweep so-kp=8 --list)
  sovs_experiments_refuses(shard-twice "option --shard is given twice" --shard 2/2 --shard 1/2 --list)
  sovs_experiments_refuses(option-twice "option --so-kd is given twice" --so-kd 4 --so-kd 5)
  sovs_experiments_refuses(sweep-and-option
                           "--so-kp and --sweep so-kp=...: the sweep sets --so-kp for each run" --sweep so-kp=4,8
                           --so-kp 5)
  sovs_experiments_refuses(seed-and-seeds "--seed and --seeds both choose the seeds" --seeds 3 --seed 2)
  sovs_experiments_refuses(merge-and-shard "--shard does not go with --merge" --merge ${refused_out} --shard 1/2)
  sovs_experiments_refuses(merge-and-list "--list does not go with --merge" --merge ${refused_out} --list)
  sovs_experiments_refuses(merge-no-shard "'${CMAKE_CURRENT_SOURCE_DIR}' has no shard.txt" --merge
                           ${CMAKE_CURRENT_SOURCE_DIR})
  # A shard records its arguments one a line: a model path with a tab is refused before any run.
  set(tabbed_model "${CMAKE_CURRENT_BINARY_DIR}/model\twith a tab.xml")
  configure_file(${SOVS_DATA_DIR}/kinova_gen3.xml "${tabbed_model}" COPYONLY)
  sovs_experiments_refuses(shard-tab-in-argument "--shard: the argument '${tabbed_model}' holds a tab"
                           --scenario fixed-L1 --controller SO --noise 0 --duration 0.2 --controller-model
                           "${tabbed_model}" --shard 1/2)
  set(values 1)
  foreach(k RANGE 2 1001)
    string(APPEND values ",${k}")
  endforeach()
  sovs_experiments_refuses(sweep-values "--sweep so-kp: more than 1000 values" --sweep so-kp=${values} --list)
  # Two values of a sweep that differ make two run ids that differ, however close the values.
  add_test(NAME sovs-experiments-sweep-close-values
           COMMAND sovs-experiments --scenario fixed-L1 --controller SO --edot Lv --noise 0 --sweep so-kp=4,4.00000000001,4.0
                   --list)
  set_tests_properties(sovs-experiments-sweep-close-values PROPERTIES LABELS app PASS_REGULAR_EXPRESSION
                       "^fixed-L1_SO_L1_Lv_noise0_seed1_so-kp4\nfixed-L1_SO_L1_Lv_noise0_seed1_so-kp4.00000000001\n$")

  # The shards' manifest and --merge on shards made without a simulation, and each way they can be damaged or mixed.
  sovs_add_gtest(testShardMerge test/testShardMerge.cpp LIBS sovs-experiments-report LABELS app)
  target_compile_definitions(testShardMerge PRIVATE SOVS_TEST_DIR="${CMAKE_CURRENT_BINARY_DIR}/shard-merge")
  # A value that is not finite in a plotted column of a time series: refused, naming the file, line and column.
  sovs_add_gtest(testFigures test/testFigures.cpp LIBS sovs-experiments-report LABELS app)
  target_compile_definitions(testFigures PRIVATE SOVS_TEST_DIR="${CMAKE_CURRENT_BINARY_DIR}/figures")

  # The rotation feature: large-rotation plans L1 against T1, FO and SO with L v, by default; the Table I/II
  # scenarios plan theta u only when --feature lists it, and section IV not at all.
  add_test(NAME sovs-experiments-large-rotation-list
           COMMAND sovs-experiments --scenario large-rotation --noise 0 --list)
  set_tests_properties(sovs-experiments-large-rotation-list PROPERTIES LABELS app PASS_REGULAR_EXPRESSION
                       "^large-rotation-90_FO_L1_noise0_seed1\nlarge-rotation-90_SO_L1_Lv_noise0_seed1\nlarge-rotation-90_FO_T1_noise0_seed1\nlarge-rotation-90_SO_T1_Lv_noise0_seed1\nlarge-rotation-150_FO_L1_noise0_seed1\n.*large-rotation-179_SO_T1_Lv_noise0_seed1\n$")
  add_test(NAME sovs-experiments-theta-u-list
           COMMAND sovs-experiments --scenario fixed-L1,fixed-L2,real-L1,large-rotation --feature T1,T2 --controller FOFF,SO
                   --edot Lv --noise 0 --list)
  set_tests_properties(sovs-experiments-theta-u-list PROPERTIES LABELS app PASS_REGULAR_EXPRESSION
                       "^fixed-L1_FOFF_T1_noise0_seed1\nfixed-L1_SO_T1_Lv_noise0_seed1\nfixed-L2_FOFF_T2_noise0_seed1\nfixed-L2_SO_T2_Lv_noise0_seed1\nlarge-rotation-90_FOFF_T1_noise0_seed1\nlarge-rotation-90_SO_T1_Lv_noise0_seed1\nlarge-rotation-90_FOFF_T2_noise0_seed1\nlarge-rotation-90_SO_T2_Lv_noise0_seed1\nlarge-rotation-150_FOFF_T1")
  add_test(NAME sovs-experiments-quaternion-by-default
           COMMAND sovs-experiments --scenario fixed-L1 --controller SO --edot Lv --noise 0 --list)
  set_tests_properties(sovs-experiments-quaternion-by-default PROPERTIES LABELS app PASS_REGULAR_EXPRESSION
                       "^fixed-L1_SO_L1_Lv_noise0_seed1\n$")
  sovs_experiments_refuses(feature "--feature: unknown value 'T3' (expected L1, L2, G1, G2, G3, T1, T2)" --feature T3)
  sovs_experiments_refuses(scenario "--scenario: unknown value 'large-rotation-90'" --scenario large-rotation-90)
  sovs_experiments_refuses(theta-u-section-iv "the selection leaves no run" --scenario real-L1,real-L2 --feature T1,T2)
  sovs_experiments_refuses(theta-u-ibvs "the selection leaves no run" --scenario fixed-ibvs --feature T1)
  # The starts of large-rotation are reached, and the peak angular acceleration is the closed form at rest.
  add_test(NAME sovs-experiments-large-rotation
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test/check_large_rotation.sh $<TARGET_FILE:sovs-experiments>
                   ${CMAKE_CURRENT_BINARY_DIR}/large-rotation)
  set_tests_properties(sovs-experiments-large-rotation PROPERTIES LABELS app TIMEOUT 300 PASS_REGULAR_EXPRESSION
                       "every start reached" FAIL_REGULAR_EXPRESSION "FAIL")

  # An output folder named with quotes, semicolons and commands: figures drawn, nothing run; a NaN in a plotted column
  # is refused with the file, line and column.
  add_test(NAME sovs-experiments-quoted-out
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test/check_quoted_out.sh $<TARGET_FILE:sovs-experiments>
                   ${CMAKE_CURRENT_BINARY_DIR}/quoted-out)
  set_tests_properties(sovs-experiments-quoted-out PROPERTIES LABELS app TIMEOUT 300 FAIL_REGULAR_EXPRESSION "FAIL")

  # SIGTERM while the figures are drawn stops every gnuplot, and the study says so; a gnuplot that draws nothing is an
  # error, whatever an earlier study left in the folder.
  add_test(NAME sovs-experiments-gnuplot-stopped
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test/check_gnuplot_stopped.sh $<TARGET_FILE:sovs-experiments>
                   ${CMAKE_CURRENT_BINARY_DIR}/gnuplot-stopped)
  set_tests_properties(sovs-experiments-gnuplot-stopped PROPERTIES LABELS app TIMEOUT 120 FAIL_REGULAR_EXPRESSION
                       "FAIL")

  # A quick run of one scenario, twice with the same seed: metrics.csv has every row and column asked for, finite
  # values, and the same numbers both times.
  add_test(NAME sovs-experiments-quick-run
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:sovs-experiments> -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/quick-run
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/test/check_quick_run.cmake)
  set_tests_properties(sovs-experiments-quick-run PROPERTIES LABELS app TIMEOUT 600)
endif()
