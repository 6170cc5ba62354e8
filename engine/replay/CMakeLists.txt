# A recording replayed through the calibrated avatar, offline: one moment's devices, facing and
# skinning palette (steps 3 and 4, the pose solver, spring bones stepped up to it), for the
# pictures of `render` and the sessions. Not per frame, and not the renderer's: it draws what
# it is given.
add_library(fa_replay STATIC recorded_moment.cpp)
target_include_directories(fa_replay PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fa_replay PUBLIC fa_anim fa_io fa_avatar fa_calibration)
