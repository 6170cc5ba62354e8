# The live pose out by the VMC protocol: OSC 1.0 packing, the pose in Unity's frame, the sender.
add_library(fa_vmc STATIC osc_packet.cpp vmc_pose.cpp vmc_sender.cpp)
target_include_directories(fa_vmc PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fa_vmc PUBLIC fa_calibration)
