include(GoogleTest)

function(fa_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE fa_engine fa_calibration GTest::gtest_main Threads::Threads)
  target_compile_definitions(${name} PRIVATE
    FA_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared"
    FA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

fa_test(recording_io_test)
fa_test(profile_io_test)
fa_test(linear_algebra_test)
fa_test(plane_fit_test)
fa_test(sphere_fit_test)
fa_test(tracker_identification_test)
fa_test(sphere_capture_test)
fa_test(head_centre_test)
fa_test(trigger_press_test)
fa_test(measurements_test)
# HasSubstr on error messages.
target_link_libraries(plane_fit_test PRIVATE GTest::gmock)
target_link_libraries(sphere_fit_test PRIVATE GTest::gmock)
target_link_libraries(tracker_identification_test PRIVATE GTest::gmock)
target_link_libraries(sphere_capture_test PRIVATE GTest::gmock)
fa_test(shoulder_fit_test)
fa_test(skeleton_fit_test)
fa_test(walkin_offsets_test)
fa_test(pose_solver_test)
fa_test(simulation_test)
fa_test(calibration_flow_test)
fa_test(cli_test)
fa_test(avatar_gltf_test)
target_link_libraries(avatar_gltf_test PRIVATE GTest::gmock fa::json)
fa_test(two_bone_ik_test)

# The accuracy evaluation of steps 1 and 2 (README, "Accuracy"): a command, not a timed test.
if(FA_BENCHMARKS)
  add_executable(calibration-accuracy bench/calibration_accuracy.cpp)
  target_link_libraries(calibration-accuracy PRIVATE fa_engine fa_calibration)
  add_executable(avatar-accuracy bench/avatar_accuracy.cpp)
  target_link_libraries(avatar-accuracy PRIVATE fa_engine fa_calibration)
  add_executable(motion-accuracy bench/motion_accuracy.cpp)
  target_link_libraries(motion-accuracy PRIVATE fa_engine fa_calibration)
endif()

add_subdirectory(fuzz)

target_compile_definitions(cli_test PRIVATE FA_EXECUTABLE="$<TARGET_FILE:fitted-avatars>")
add_dependencies(cli_test fitted-avatars)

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
target_link_libraries(joints_csv_test PRIVATE GTest::gmock)
fa_test(svg_plot_test)
fa_test(evaluate_cli_test)
target_link_libraries(evaluate_cli_test PRIVATE fa::json)
target_compile_definitions(evaluate_cli_test PRIVATE FA_EXECUTABLE="$<TARGET_FILE:fitted-avatars>")
add_dependencies(evaluate_cli_test fitted-avatars)

# OpenXR: the simulator runtime and the OpenXR program, through Debian's loader with the core
# validation layer (xr_test_support.h sets the environment in each test process).
foreach(xr_test xr_runtime_test xr_session_test xr_cli_test)
  fa_test(${xr_test})
  target_link_libraries(${xr_test} PRIVATE fa_xr)
  target_compile_definitions(${xr_test} PRIVATE
    FA_XR_SIMULATOR_MANIFEST="${FA_XR_SIMULATOR_MANIFEST}"
    FA_EXECUTABLE="$<TARGET_FILE:fitted-avatars>")
  add_dependencies(${xr_test} fitted-avatars fitted-avatars-simulator)
endforeach()
target_compile_options(xr_runtime_test PRIVATE -Wno-missing-field-initializers)
target_compile_options(xr_session_test PRIVATE -Wno-missing-field-initializers)
