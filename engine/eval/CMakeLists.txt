# The evaluation: the paper's accuracy measures against motion capture, and their plots.
add_library(fa_eval STATIC accuracy_evaluation.cpp svg_plot.cpp)
target_include_directories(fa_eval PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fa_eval PUBLIC fa_io fa_anim fa_calibration)
