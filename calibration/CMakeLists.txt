# The seed paper's mathematics. Standard library and GLM only: nothing that draws or talks to
# devices (STYLE.md).
add_library(fa_calibration STATIC
  avatar_coupling.cpp
  calibration_flow.cpp
  calibration_flow_devices.cpp
  calibration_flow_step2.cpp
  calibration_flow_symmetry.cpp
  recording_playback.cpp
  root_window.cpp
  head_centre.cpp
  humanoid.cpp
  jump_filter.cpp
  linear_algebra.cpp
  measurements.cpp
  outlier_rule.cpp
  plane_fit.cpp
  plausibility.cpp
  profile.cpp
  profile_adjustment.cpp
  recording.cpp
  body_symmetry.cpp
  shoulder_fit.cpp
  skeleton_fit.cpp
  sphere_capture.cpp
  sphere_fit.cpp
  tracker_identification.cpp
  trigger_press.cpp
  walkin_offsets.cpp
)
target_include_directories(fa_calibration PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fa_calibration PUBLIC fa::glm)
