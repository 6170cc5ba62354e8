# The first family of simulated users: a test instrument, never in what a person runs live
# but the simulated sessions and the simulator runtime.
add_library(fa_sim STATIC calibration_truth.cpp simulated_body.cpp simulated_user.cpp simulation.cpp
                          simulation_outages.cpp simulation_prompted.cpp simulation_prompted_exercises.cpp
                          simulation_scripts.cpp)
target_include_directories(fa_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fa_sim PUBLIC fa_calibration)
