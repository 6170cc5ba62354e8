#include "headset_exercises.h"

#include <cstdlib>
#include <string>

#include "error.h"

namespace fa {

std::uint64_t parseExerciseSeed(const std::string& text) {
    if (text.empty()) return 1;
    const char* v = text.c_str();
    char* end = nullptr;
    const unsigned long long seed = std::strtoull(v, &end, 10);
    if (*end || v[0] == '-' || v[0] == '+')
        throw InputError(std::string("FITTED_AVATARS_EXERCISE_SEED '") + v + "' is not a whole number");
    return seed;
}

BasketballRoom exerciseRoomAt(const Pose& root, const Pose& hmd) {
    BasketballRoom room;
    room.centre = Vec3(root.position.x, 0.0, root.position.z);
    Vec3 forward = hmd.rotation * Vec3(0, 0, -1);
    forward.y = 0;
    room.forward = glm::length(forward) < 1e-6 ? Vec3(0, 0, -1) : glm::normalize(forward);
    return room;
}

}  // namespace fa
