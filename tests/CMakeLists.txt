include(GoogleTest)

function(fa_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE fa_engine fa_calibration GTest::gtest_main Threads::Threads)
  target_compile_definitions(${name} PRIVATE
    FA_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared"
    FA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 ${ARGN})
endfunction()

# A test that runs the program (FA_EXECUTABLE) or the simulator runtime through the loader
# (FA_XR_SIMULATOR_MANIFEST), built before it.
function(fa_on_simulator name)
  target_compile_definitions(${name} PRIVATE
    FA_XR_SIMULATOR_MANIFEST="${FA_XR_SIMULATOR_MANIFEST}"
    FA_EXECUTABLE="$<TARGET_FILE:fitted-avatars>")
  add_dependencies(${name} fitted-avatars fitted-avatars-simulator)
endfunction()

# Under the sanitizers the Vulkan tests run with lavapipe preloaded. The loader dlclose()s the
# driver at vkDestroyInstance, unmapping the globals through which lavapipe still holds a few
# blocks; LeakSanitizer, checking at exit, then reports those blocks as leaked from an
# "<unknown module>", a frame no suppression by library name can match. Preloaded, the driver
# stays mapped and its blocks stay reachable. Nothing of ours is hidden: an object we forget to
# destroy is reported by the validation layer, which these tests fail on. (tests/run.sh sets
# verify_asan_link_order=0 so ASan accepts a preloaded library.)
set(fa_vulkan_test_properties)
if(FA_SANITIZE OR FA_FUZZ)
  find_library(FA_LAVAPIPE vulkan_lvp)
  if(FA_LAVAPIPE)
    set(fa_vulkan_test_properties PROPERTIES ENVIRONMENT "LD_PRELOAD=${FA_LAVAPIPE}")
  endif()
endif()

# The longest tests start first: on a clean clone CTest has no timings of its own yet and runs
# the highest COST first, so that a long test does not start last and run alone.
set(fa_long_vulkan_test_properties PROPERTIES COST 40)
if(fa_vulkan_test_properties)
  set(fa_long_vulkan_test_properties ${fa_vulkan_test_properties} COST 40)
endif()

fa_test(recording_io_test)
# Its broken-recording cases are read from this file: editing it relinks the test, so that ctest
# discovers the cases anew (a renamed case would otherwise run as an empty filter and pass).
set_property(TARGET recording_io_test APPEND PROPERTY LINK_DEPENDS
             ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/broken_recordings.txt)
fa_test(profile_io_test)
fa_test(linear_algebra_test)
fa_test(plane_fit_test)
fa_test(sphere_fit_test)
fa_test(tracker_identification_test)
fa_test(sphere_capture_test)
fa_test(jump_filter_test)
fa_test(root_window_test)
fa_test(cohort_test)
target_link_libraries(cohort_test PRIVATE fa_cohort)
fa_test(outlier_rule_test)
fa_test(head_centre_test)
fa_test(trigger_press_test)
fa_test(measurements_test)
# HasSubstr on error messages.
foreach(t plane_fit_test sphere_fit_test tracker_identification_test sphere_capture_test)
  target_link_libraries(${t} PRIVATE GTest::gmock)
endforeach()
fa_test(body_symmetry_test)
fa_test(shoulder_fit_test)
fa_test(skeleton_fit_test)
fa_test(profile_adjustment_test)
fa_test(walkin_offsets_test)
fa_test(pose_solver_test)
# The solver as it was before it was rewritten for speed: the reference the rewrite must match.
target_sources(pose_solver_test PRIVATE reference_pose_solver.cpp)
fa_test(simulation_test)
fa_test(calibration_flow_test)
fa_test(calibration_glitch_test)
target_link_libraries(calibration_glitch_test PRIVATE GTest::gmock)
fa_test(calibration_legs_test)
target_link_libraries(calibration_legs_test PRIVATE fa_cohort GTest::gmock)
fa_test(calibration_hip_fallback_test)
target_link_libraries(calibration_hip_fallback_test PRIVATE fa_cohort GTest::gmock)
# The main job draws a picture of each step: a Vulkan test too.
fa_test(cli_test ${fa_vulkan_test_properties})
fa_test(avatar_gltf_test)
fa_test(image_decode_test)
target_link_libraries(image_decode_test PRIVATE fa::images)  # libjpeg writes the CMYK case
target_link_libraries(avatar_gltf_test PRIVATE GTest::gmock fa::json)
fa_test(two_bone_ik_test)
fa_test(spring_bone_job_test)
fa_test(spring_bones_gltf_test)
target_link_libraries(spring_bones_gltf_test PRIVATE GTest::gmock fa::json)
fa_test(skinning_test)

# The accuracy evaluation of steps 1 and 2 (README, "Accuracy"): a command, not a timed test.
if(FA_BENCHMARKS)
  add_executable(session-exercise-time bench/session_exercise_time.cpp)
  target_link_libraries(session-exercise-time PRIVATE fa_app)
  add_executable(calibration-accuracy bench/calibration_accuracy.cpp)
  target_link_libraries(calibration-accuracy PRIVATE fa_engine fa_calibration)
  add_executable(avatar-accuracy bench/avatar_accuracy.cpp)
  target_link_libraries(avatar-accuracy PRIVATE fa_engine fa_calibration)
  # The same on the second, independent family of simulated people (engine/cohort/).
  add_executable(cohort-accuracy bench/cohort_accuracy.cpp)
  target_link_libraries(cohort-accuracy PRIVATE fa_engine fa_cohort fa_calibration)
  # The shoulders' error split with the truth: girdle law, sway removal, tracking noise.
  add_executable(cohort-shoulder-split bench/cohort_shoulder_split.cpp)
  target_link_libraries(cohort-shoulder-split PRIVATE fa_engine fa_cohort fa_calibration)
  # The neck's error split with the truth: the cap's geometry, the trunk above the root, noise.
  add_executable(cohort-neck-split bench/cohort_neck_split.cpp)
  target_link_libraries(cohort-neck-split PRIVATE fa_engine fa_cohort fa_calibration)
  add_executable(cohort-simulate bench/cohort_simulate.cpp)
  target_link_libraries(cohort-simulate PRIVATE fa_engine fa_cohort fa_calibration)
  add_executable(cohort-exercise-time bench/cohort_exercise_time.cpp)
  target_link_libraries(cohort-exercise-time PRIVATE fa_engine fa_cohort fa_calibration)
  add_executable(motion-accuracy bench/motion_accuracy.cpp)
  target_link_libraries(motion-accuracy PRIVATE fa_engine fa_calibration)
  # What a frame costs (README, "Performance"): Google Benchmark, run by hand, never by ctest.
  add_executable(solve-benchmark bench/solve_benchmark.cpp reference_pose_solver.cpp)
  target_include_directories(solve-benchmark PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(solve-benchmark PRIVATE fa_engine fa_calibration benchmark::benchmark)
endif()

add_subdirectory(fuzz)

target_compile_definitions(cli_test PRIVATE FA_EXECUTABLE="$<TARGET_FILE:fitted-avatars>")
add_dependencies(cli_test fitted-avatars)
# `adjust`: the fine adjustment of a saved profile, the real executable.
fa_test(adjust_cli_test)
target_compile_definitions(adjust_cli_test PRIVATE FA_EXECUTABLE="$<TARGET_FILE:fitted-avatars>")
add_dependencies(adjust_cli_test fitted-avatars)
# The session with a saved profile, a step redone, dropouts, prompts (issue 7): draws pictures.
fa_test(session_cli_test ${fa_vulkan_test_properties})
target_link_libraries(session_cli_test PRIVATE fa::json)
target_compile_definitions(session_cli_test PRIVATE FA_EXECUTABLE="$<TARGET_FILE:fitted-avatars>")
add_dependencies(session_cli_test fitted-avatars)

# make-avatar: the procedural avatars, their .glb and the verb.
fa_test(procedural_avatar_test)
target_link_libraries(procedural_avatar_test PRIVATE GTest::gmock fa::json)
target_compile_definitions(procedural_avatar_test PRIVATE FA_EXECUTABLE="$<TARGET_FILE:fitted-avatars>")
add_dependencies(procedural_avatar_test fitted-avatars)

# The ten preset avatars the build made (app/CMakeLists.txt) through the Khronos glTF validator
# (npm gltf-validator, which third_party/setup.sh installs into BUILD/node; a build folder of
# its own, such as the sanitizer build, falls back to the default build's). Without node or the
# package these tests fail, saying so: an unvalidated avatar is not a passed test.
find_program(FA_NODE node)
set(fa_validator_dirs --validator ${CMAKE_BINARY_DIR}/node)
if(NOT CMAKE_BINARY_DIR STREQUAL "${CMAKE_SOURCE_DIR}/build")
  list(APPEND fa_validator_dirs --validator ${CMAKE_SOURCE_DIR}/build/node)
endif()
foreach(glb IN LISTS FA_PRESET_AVATAR_FILES)
  get_filename_component(preset ${glb} NAME_WE)
  if(FA_NODE)
    add_test(NAME gltf_validator.${preset}
             COMMAND ${FA_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/validate_gltf.mjs ${fa_validator_dirs} ${glb})
  else()
    add_test(NAME gltf_validator.${preset}
             COMMAND sh -c "echo 'gltf_validator: node is not installed; run third_party/setup.sh' >&2; exit 1")
  endif()
endforeach()

# The accuracy evaluation (evaluate): its metrics, JOINTS.csv, the figures and the verb.
fa_test(accuracy_evaluation_test)
fa_test(joints_csv_test)
fa_test(bvh_writer_test)
# The VMC stream (engine/vmc/); vmc_oscdump below checks it with liblo.
fa_test(osc_packet_test)
fa_test(vmc_pose_test)
fa_test(vmc_sender_test)
target_link_libraries(bvh_writer_test PRIVATE GTest::gmock)
target_link_libraries(joints_csv_test PRIVATE GTest::gmock)
fa_test(svg_plot_test)
fa_test(evaluate_cli_test)
target_link_libraries(evaluate_cli_test PRIVATE fa::json)
target_compile_definitions(evaluate_cli_test PRIVATE FA_EXECUTABLE="$<TARGET_FILE:fitted-avatars>")
add_dependencies(evaluate_cli_test fitted-avatars)

# The study (issue 7): questionnaire, Latin square, DA; and the profile's plausibility warnings.
fa_test(study_test)
target_link_libraries(study_test PRIVATE fa_app GTest::gmock)
target_compile_definitions(study_test PRIVATE FA_EXECUTABLE="$<TARGET_FILE:fitted-avatars>")
# The study's core alone (study_run.h): the order, the rows, a session ended early.
fa_test(study_run_test)
target_link_libraries(study_run_test PRIVATE fa_app GTest::gmock)
fa_test(plausibility_test)
fa_test(device_continuity_test)
target_link_libraries(device_continuity_test PRIVATE fa_xr)
fa_test(embodiment_exercises_test)
target_link_libraries(embodiment_exercises_test PRIVATE fa_app)
fa_test(desktop_session_exercises_test)
target_link_libraries(desktop_session_exercises_test PRIVATE fa_app)
fa_test(desktop_session_choice_test)
target_link_libraries(desktop_session_choice_test PRIVATE fa_app)
# The renderer (issue 5): its mathematics without a GPU, and its pictures on a Vulkan device
# (lavapipe without one) with the validation layer on.

fa_test(render_math_test)
target_link_libraries(render_math_test PRIVATE fa_render)
fa_test(render_test ${fa_vulkan_test_properties})
target_link_libraries(render_test PRIVATE fa_render)
# Step 2's point clouds and spheres, avatars' textures and materials, what bad input does to the
# renderer, and the exercises' props.
foreach(render_test render_capture_test render_texture_test render_material_test render_parts_test
        render_bad_input_test render_props_test render_first_person_test)
  fa_test(${render_test} ${fa_vulkan_test_properties})
  target_link_libraries(${render_test} PRIVATE fa_render)
endforeach()
# The headset's panel in the mirror, drawn through the renderer with the panel's extras.
fa_test(render_panel_test ${fa_vulkan_test_properties})
target_link_libraries(render_panel_test PRIVATE fa_render_panel fa_render fa::imgui)
fa_test(render_cli_test ${fa_vulkan_test_properties})
target_compile_definitions(render_cli_test PRIVATE FA_EXECUTABLE="$<TARGET_FILE:fitted-avatars>")
add_dependencies(render_cli_test fitted-avatars)
if(FA_BENCHMARKS)
  add_executable(render-benchmark bench/render_benchmark.cpp)
  target_link_libraries(render-benchmark PRIVATE fa_render fa_engine fa_calibration)
  # Issue 5's goal: the full scene (mirror, top view, ImGui panel) headless; frame_vs_vkcube.sh
  # runs it beside vkcube.
  # The session's own guide panel (desktop_panel.cpp is the executable's, not fa_app's).
  add_executable(full-frame-benchmark bench/full_frame_benchmark.cpp ${CMAKE_SOURCE_DIR}/app/desktop_panel.cpp
                 ${CMAKE_SOURCE_DIR}/app/desktop_adjustment_panel.cpp)
  target_link_libraries(full-frame-benchmark PRIVATE fa_app fa_render_ui fa_render fa_engine fa_calibration fa::imgui)
  target_compile_options(full-frame-benchmark PRIVATE -Wno-missing-field-initializers)
  add_executable(render-window bench/render_window.cpp)
  target_link_libraries(render-window PRIVATE fa_render_window fa_render fa_engine fa_calibration fa::glfw fa::imgui)
endif()

# The window target needs an X server: Xvfb, started for the test by xvfb-run (Debian's xvfb).
find_program(FA_XVFB_RUN xvfb-run)

# A test that needs an X server: the executable `name` (the caller's, with its own sources and
# libraries) run whole under xvfb-run (Debian's xvfb), lavapipe preloaded under the sanitizers
# like the other Vulkan tests; where xvfb-run is missing, a test that fails saying so.
function(fa_xvfb_test name)
  if(FA_XVFB_RUN)
    add_test(NAME ${name} COMMAND ${FA_XVFB_RUN} -a -s "-screen 0 1024x768x24" $<TARGET_FILE:${name}>)
    if(fa_vulkan_test_properties)
      set_tests_properties(${name} ${fa_vulkan_test_properties})
    endif()
  else()
    add_test(NAME ${name}
             COMMAND sh -c "echo '${name}: xvfb-run is not installed; run third_party/setup.sh' >&2; exit 1")
  endif()
endfunction()
# The real executable under xvfb-run (a window of its own): its test, built after it.
function(fa_program_xvfb_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE fa_engine fa_calibration GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE FA_EXECUTABLE="$<TARGET_FILE:fitted-avatars>")
  add_dependencies(${name} fitted-avatars)
  fa_xvfb_test(${name})
endfunction()
# A window in the test process under xvfb-run, built with the app sources it names (the
# executable's, not fa_app's).
function(fa_app_window_test name)
  set(sources)
  foreach(source ${ARGN})
    list(APPEND sources ${CMAKE_SOURCE_DIR}/app/${source})
  endforeach()
  add_executable(${name} ${name}.cpp ${sources})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/app)
  target_link_libraries(${name} PRIVATE fa_app fa_render_window fa_render fa_engine fa_calibration fa::glfw
                        fa::imgui GTest::gtest_main Threads::Threads)
  fa_xvfb_test(${name})
endfunction()
add_executable(window_test window_test.cpp)
target_link_libraries(window_test PRIVATE fa_render_window fa_render fa_engine fa::glfw fa::imgui GTest::gtest_main)
fa_xvfb_test(window_test)
# The guided session in a window: the real executable under xvfb-run, like window_test.
fa_program_xvfb_test(desktop_session_test)
# `session --desktop --profile P.json`: the same executable, straight to the exercises.
fa_program_xvfb_test(desktop_profile_session_test)
# The desktop window's avatar chooser clicked through ImGui's input, in a real window under
# xvfb-run (its panel and the chooser are the executable's sources, not fa_app's).
fa_app_window_test(desktop_chooser_test desktop_chooser.cpp desktop_panel.cpp desktop_adjustment_panel.cpp)
# The side panel over its cleared backdrop gives ImGui's own blended background's pixels:
# offscreen, no window.
fa_test(desktop_panel_backdrop_test ${fa_vulkan_test_properties})
target_sources(desktop_panel_backdrop_test PRIVATE ${CMAKE_SOURCE_DIR}/app/desktop_panel.cpp
               ${CMAKE_SOURCE_DIR}/app/desktop_adjustment_panel.cpp)
target_include_directories(desktop_panel_backdrop_test PRIVATE ${CMAKE_SOURCE_DIR}/app)
target_link_libraries(desktop_panel_backdrop_test PRIVATE fa_app fa_render_ui fa_render fa::imgui)
target_compile_options(desktop_panel_backdrop_test PRIVATE -Wno-missing-field-initializers)
# The guide panel's fine adjustment sliders dragged through ImGui's input, like the chooser.
fa_app_window_test(desktop_adjustment_test desktop_panel.cpp desktop_adjustment_panel.cpp)
# `study --desktop` (issue 7): the real executable under xvfb-run, like the desktop session.
fa_program_xvfb_test(desktop_study_test)
# The headset session's spectator window: the real executable through the loader, under
# xvfb-run like the desktop session.
add_executable(xr_spectator_test xr_spectator_test.cpp)
target_link_libraries(xr_spectator_test PRIVATE fa_engine fa_calibration GTest::gtest_main)
fa_on_simulator(xr_spectator_test)
fa_xvfb_test(xr_spectator_test)
fa_test(recorded_moment_test)
target_link_libraries(recorded_moment_test PRIVATE fa_render)

# The guided session with the prompted simulated user (issue 7): no pictures, no Vulkan.
fa_test(guided_session_test)
target_link_libraries(guided_session_test PRIVATE fa_app)
# The live calibration core on its own, fed by a played recording.
fa_test(live_calibration_test)
target_link_libraries(live_calibration_test PRIVATE fa_app)
# The exercises' core on its own, fed by the simulated user with a device taken away.
fa_test(exercise_run_test)
target_link_libraries(exercise_run_test PRIVATE fa_app)
fa_test(dropout_watch_test)
target_link_libraries(dropout_watch_test PRIVATE fa_app)

# The headless session's step pictures (issue 7), on lavapipe with the validation layer.
fa_test(session_pictures_test ${fa_vulkan_test_properties})
target_link_libraries(session_pictures_test PRIVATE fa_app)
target_compile_definitions(session_pictures_test PRIVATE FA_EXECUTABLE="$<TARGET_FILE:fitted-avatars>")

# OpenXR: the simulator runtime and the OpenXR program, through Debian's loader with the core
# validation layer (xr_test_support.h sets the environment in each test process).
foreach(xr_test xr_runtime_test xr_profiles_test xr_session_test xr_cli_test xr_runtimes_test xr_runtime_probe_test)
  fa_test(${xr_test})
  target_link_libraries(${xr_test} PRIVATE fa_xr)
  fa_on_simulator(${xr_test})
endforeach()
# The rendered session (XR_KHR_vulkan_enable2): a Vulkan test as well, lavapipe preloaded under
# the sanitizers like the others.
fa_test(xr_render_test ${fa_long_vulkan_test_properties})
target_link_libraries(xr_render_test PRIVATE fa_render fa_engine)
fa_on_simulator(xr_render_test)
# The headset's embodiment exercises (issue 7): headless and rendered, the runtime's user
# following its exercise script.
fa_test(xr_exercises_test ${fa_long_vulkan_test_properties})
target_link_libraries(xr_exercises_test PRIVATE fa_app)
fa_on_simulator(xr_exercises_test)
# The study in the headset (issue 7): study --xr --headless, the runtime's user doing the four
# conditions one after another (FITTED_AVATARS_SIM_CONDITIONS).
fa_test(xr_study_test)
target_link_libraries(xr_study_test PRIVATE fa_app)
fa_on_simulator(xr_study_test)
# XR_KHR_vulkan_enable2 by the raw API: the runtime's Vulkan instance, device, swapchains.
fa_test(xr_swapchain_test ${fa_vulkan_test_properties})
target_link_libraries(xr_swapchain_test PRIVATE fa_xr fa_render)
fa_on_simulator(xr_swapchain_test)
target_compile_options(xr_swapchain_test PRIVATE -Wno-missing-field-initializers)
target_compile_options(xr_runtime_test PRIVATE -Wno-missing-field-initializers)
# The headset panel's geometry (issue 7): plain mathematics, the mirror's placement from fa_render.
fa_test(panel_layout_test)
target_link_libraries(panel_layout_test PRIVATE fa_render)
fa_test(xr_panel_pointer_test)
target_link_libraries(xr_panel_pointer_test PRIVATE fa_app)
# session --xr --profile's start: the profile's roles among the runtime's devices.
fa_test(xr_profile_start_test)
target_link_libraries(xr_profile_start_test PRIVATE fa_app)
# The avatar chooser in the headset: its dwell rule, and the simulated user choosing on it.
fa_test(xr_chooser_test ${fa_long_vulkan_test_properties})
target_link_libraries(xr_chooser_test PRIVATE fa_app)
fa_on_simulator(xr_chooser_test)
# The panel in the rendered headset session and the simulated user answering on it.
fa_test(xr_panel_test ${fa_vulkan_test_properties})
target_link_libraries(xr_panel_test PRIVATE fa_app)
fa_on_simulator(xr_panel_test)
target_compile_options(xr_session_test PRIVATE -Wno-missing-field-initializers)

# animate --vmc received by liblo's oscdump (Debian's liblo-tools, installed by
# third_party/setup.sh): a missing oscdump fails the test, as a missing hello_xr does.
find_program(FA_OSCDUMP oscdump)
if(NOT FA_OSCDUMP)
  set(FA_OSCDUMP oscdump-not-installed)
endif()
add_test(NAME vmc_oscdump
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/vmc_oscdump.sh $<TARGET_FILE:fitted-avatars> ${FA_OSCDUMP}
          ${CMAKE_CURRENT_BINARY_DIR}/vmc_oscdump)
set_tests_properties(vmc_oscdump PROPERTIES TIMEOUT 120)
# session --vmc received by oscdump: the headless session, the window (xvfb-run) and the headset's through the
# simulator runtime (the headless session draws its pictures: lavapipe under the sanitizers).
add_test(NAME vmc_session_oscdump
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/vmc_session_oscdump.sh $<TARGET_FILE:fitted-avatars> ${FA_OSCDUMP}
          ${FA_XR_SIMULATOR_MANIFEST} ${CMAKE_CURRENT_BINARY_DIR}/vmc_session_oscdump ${FA_XVFB_RUN})
set_tests_properties(vmc_session_oscdump PROPERTIES TIMEOUT 300 COST 30)
if(fa_vulkan_test_properties)
  set_tests_properties(vmc_session_oscdump ${fa_vulkan_test_properties})
endif()

# Khronos's hello_xr (Debian's libopenxr-utils) on the simulator runtime (issue 20): both
# Vulkan bindings, each reference space, through the loader with the core validation layer.
# One short recording for all six: the first 10 s of the simulated user's calibration.
find_program(FA_HELLO_XR hello_xr)
if(NOT FA_HELLO_XR)
  set(FA_HELLO_XR hello_xr-not-installed)
endif()
set(fa_hello_xr_dir ${CMAKE_CURRENT_BINARY_DIR}/hello_xr)
add_test(NAME hello_xr.recording
  COMMAND sh -c "mkdir -p \"$2\" && \"$1\" simulate calibration --seed 4 --out \"$2/full.csv\" >/dev/null && awk -F, '/^#/ || /^time,/ || $1 < 10' \"$2/full.csv\" >\"$2/10s.csv\""
          fixture $<TARGET_FILE:fitted-avatars> ${fa_hello_xr_dir})
set_tests_properties(hello_xr.recording PROPERTIES FIXTURES_SETUP hello_xr_recording)
set(fa_hello_xr_env)
if(FA_SANITIZE OR FA_FUZZ)
  # The instrumented runtime in an uninstrumented program needs the sanitizer's runtime first.
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    set(fa_asan_name libclang_rt.asan-x86_64.so)
  else()
    set(fa_asan_name libasan.so)
  endif()
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=${fa_asan_name}
                  OUTPUT_VARIABLE fa_asan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(fa_hello_xr_env ENVIRONMENT "FA_ASAN_RUNTIME=${fa_asan_runtime}")
endif()
foreach(graphics Vulkan2 Vulkan)
  foreach(space Stage Local View)
    add_test(NAME hello_xr.${graphics}.${space}
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hello_xr_run.sh ${FA_HELLO_XR} ${FA_XR_SIMULATOR_MANIFEST}
              ${fa_hello_xr_dir}/10s.csv ${fa_hello_xr_dir}/${graphics}-${space} ${graphics} ${space})
    set_tests_properties(hello_xr.${graphics}.${space} PROPERTIES FIXTURES_REQUIRED hello_xr_recording
                         TIMEOUT 320 ${fa_hello_xr_env})
  endforeach()
endforeach()
target_compile_options(xr_profiles_test PRIVATE -Wno-missing-field-initializers)

# The long tests that are not discovered from gtest (fa_long_vulkan_test_properties above).
foreach(long desktop_session_test xr_spectator_test desktop_study_test)
  if(TEST ${long})
    set_tests_properties(${long} PROPERTIES COST 30)
  endif()
endforeach()

# export (issue 19): the document edit in process, then the files of the ten presets,
# cryptovoxels.vrm and a VRM 1.0 avatar written here, made once by the export.files fixture and
# checked by their consumers: the Khronos validator, Debian's blender (one run for every file:
# it takes seconds to start) and step 3 run again on each exported avatar (export_cli_test).
fa_test(avatar_export_test)
target_link_libraries(avatar_export_test PRIVATE GTest::gmock fa::json)
add_executable(write-vrm1-avatar write_vrm1_avatar.cpp)
target_link_libraries(write-vrm1-avatar PRIVATE fa_engine fa_calibration fa::json)
set(fa_export_dir ${CMAKE_CURRENT_BINARY_DIR}/export)
add_test(NAME export.files
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/export_files.sh $<TARGET_FILE:fitted-avatars>
          $<TARGET_FILE:write-vrm1-avatar> ${CMAKE_SOURCE_DIR}/../shared ${fa_export_dir})
set_tests_properties(export.files PROPERTIES FIXTURES_SETUP export_files COST 20 LABELS export TIMEOUT 300)
set(fa_export_files)
foreach(preset SA_male SA_female N_SA_male N_SA_female W_SA_male W_SA_female L_LA_male L_LA_female S_LA_male S_LA_female)
  list(APPEND fa_export_files ${fa_export_dir}/${preset}.glb)
endforeach()
list(APPEND fa_export_files ${fa_export_dir}/cryptovoxels.vrm ${fa_export_dir}/vrm1.vrm)
if(FA_NODE)
  add_test(NAME export.gltf_validator
           COMMAND ${FA_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/validate_gltf.mjs ${fa_validator_dirs} ${fa_export_files})
else()
  add_test(NAME export.gltf_validator
           COMMAND sh -c "echo 'export.gltf_validator: node is not installed; run third_party/setup.sh' >&2; exit 1")
endif()
set_tests_properties(export.gltf_validator PROPERTIES FIXTURES_REQUIRED export_files LABELS export)
find_program(FA_BLENDER blender)
if(NOT FA_BLENDER)
  set(FA_BLENDER blender-not-installed)
endif()
# Every exported file: an import takes Blender a fraction of a second.
set(fa_blender_gltf_args)
foreach(file ${fa_export_files})
  list(APPEND fa_blender_gltf_args --gltf ${file})
endforeach()
add_test(NAME export.blender
  COMMAND ${FA_BLENDER} -b --factory-startup --python-exit-code 1 --python ${CMAKE_CURRENT_SOURCE_DIR}/blender_check.py --
          ${fa_blender_gltf_args} --bvh ${fa_export_dir}/motion.bvh ${fa_export_dir}/joints.csv)
set_tests_properties(export.blender PROPERTIES FIXTURES_REQUIRED export_files COST 30 LABELS "export;blender" TIMEOUT 300)
# The VMC stream received by Blender showing the exported avatar (issue 19's end to end).
add_test(NAME export.vmc_blender
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/vmc_blender.sh $<TARGET_FILE:fitted-avatars> ${FA_OSCDUMP} ${FA_BLENDER}
          ${fa_export_dir} ${CMAKE_SOURCE_DIR}/../shared ${CMAKE_CURRENT_BINARY_DIR}/vmc_blender)
set_tests_properties(export.vmc_blender PROPERTIES FIXTURES_REQUIRED export_files COST 30 LABELS "export;blender" TIMEOUT 300)
fa_test(export_cli_test PROPERTIES FIXTURES_REQUIRED export_files LABELS export)
target_link_libraries(export_cli_test PRIVATE fa::json)
target_compile_definitions(export_cli_test PRIVATE FA_EXECUTABLE="$<TARGET_FILE:fitted-avatars>"
                           FA_EXPORT_DIR="${fa_export_dir}")
add_dependencies(export_cli_test fitted-avatars write-vrm1-avatar)

# Test files compile at -O0 with one precompiled header (tests/test_pch.h). The code under test
# is in the libraries, which keep the build's optimisation; a test file's own code is thin, and
# at -O3 its gtest macros took most of the build's time (tests/README.md, "CI time"). Every
# gtest executable of this folder reuses the one header, so the flags it is built with are the
# ones they all share.
add_library(fa_test_pch OBJECT test_pch.cpp)
target_link_libraries(fa_test_pch PRIVATE GTest::gtest GTest::gmock fa_glm)
target_compile_options(fa_test_pch PRIVATE -O0)
target_precompile_headers(fa_test_pch PRIVATE test_pch.h)
get_property(fa_test_targets DIRECTORY PROPERTY BUILDSYSTEM_TARGETS)
foreach(t ${fa_test_targets})
  get_target_property(fa_links ${t} LINK_LIBRARIES)
  if(fa_links MATCHES "GTest::gtest" AND NOT t STREQUAL fa_test_pch)
    target_compile_options(${t} PRIVATE -O0)
    target_precompile_headers(${t} REUSE_FROM fa_test_pch)
  endif()
endforeach()
