# The program a person runs: one executable, one verb per job.
add_executable(fitted-avatars
  arguments.cpp
  main.cpp
  verb_calibrate.cpp
  verb_session.cpp
  verb_simulate.cpp
)
target_include_directories(fitted-avatars PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fitted-avatars PRIVATE fa_engine fa_calibration)
