# The embodiment exercises' rules (§4.2.2) and the panel's geometry, for every surface.
add_library(fa_exercises STATIC basketball_game.cpp headset_exercises.cpp panel_layout.cpp touch_prompts.cpp)
target_include_directories(fa_exercises PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fa_exercises PUBLIC fa_calibration)
