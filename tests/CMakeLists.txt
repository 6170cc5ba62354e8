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
fa_test(simulation_test)
fa_test(calibration_flow_test)
fa_test(cli_test)

# The accuracy evaluation of steps 1 and 2 (README, "Accuracy"): a command, not a timed test.
if(FA_BENCHMARKS)
  add_executable(calibration-accuracy bench/calibration_accuracy.cpp)
  target_link_libraries(calibration-accuracy PRIVATE fa_engine fa_calibration)
endif()

add_subdirectory(fuzz)

target_compile_definitions(cli_test PRIVATE FA_EXECUTABLE="$<TARGET_FILE:fitted-avatars>")
add_dependencies(cli_test fitted-avatars)
