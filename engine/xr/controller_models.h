#pragma once
// Where the paper's controller tip (the point that touches the wrist, recording-v1.md's wrist
// point) lies in the grip pose of each interaction profile.
#include <string>

#include "pose.h"

namespace fa::xr {

// metres, in the OpenXR grip pose's frame. One estimate for every profile, the one the
// simulated user's controllers have (SimulatedBody::wristOffset): OpenXR puts the grip origin
// in the closed fist, and the back end of a VIVE wand, Index or Touch controller sits about
// 8.5 cm behind it (+Z) and 1 cm below. Not measured on hardware here (engine/xr/README.md,
// "The parts"); a measured value per profile belongs in this function.
inline Vec3 wristOffsetOf(const std::string& /*interactionProfile*/) { return Vec3(0.0, -0.01, 0.085); }

}  // namespace fa::xr
