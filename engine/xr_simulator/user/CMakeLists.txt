# The simulator runtime's scripted user, with no OpenXR in it: what plays the six devices (a
# recording, or the built-in simulated user following the session's prompts), their faults (role
# swaps, garbage, dropouts), and what the user does with the app: points at the panel, picks an
# avatar in the chooser, answers the study's conditions, does the exercises. The runtime's OpenXR
# objects (the folder above) ask it where each device is at a time; its options come from the
# runtime's one environment reader (sim_environment.h, read by ../sim_environment.cpp).
add_library(fa_sim_user STATIC sim_chooser.cpp sim_conditions.cpp sim_exercises.cpp sim_garbage.cpp sim_playback.cpp
                               sim_pointing.cpp sim_swaps.cpp)
target_include_directories(fa_sim_user PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fa_sim_user PUBLIC fa_sim fa_exercises fa_io fa_avatar_make fa_user_path fa_calibration)
set_target_properties(fa_sim_user PROPERTIES POSITION_INDEPENDENT_CODE ON)
