# The second, independent family of simulated people (README.md here): a test instrument that
# knows only calibration's data types, so that it shares no code, and no mistake, with the
# first simulator.
add_library(fa_cohort STATIC
  artefacts.cpp
  body.cpp
  live_user.cpp
  movements.cpp
  person.cpp
  script.cpp
  styles.cpp
)
target_include_directories(fa_cohort PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fa_cohort PUBLIC fa_calibration)
