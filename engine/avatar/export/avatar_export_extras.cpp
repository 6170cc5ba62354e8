// extras.fittedAvatars (avatar_export.h; the keys are documented in app/README.md, "export").
#include <nlohmann/json.hpp>

#include "avatar_export.h"

namespace fa {
namespace {

using Json = nlohmann::json;

Json vec(const Vec3& v) { return {v.x, v.y, v.z}; }

// glTF's order: translation [x, y, z] in metres, rotation a unit quaternion [x, y, z, w].
Json pose(const Pose& p, const char* joint) {
    const Quat q = glm::normalize(p.rotation);
    return {{"joint", joint}, {"translation", vec(p.position)}, {"rotation", {q.x, q.y, q.z, q.w}}};
}

}  // namespace

std::string exportExtrasJson(const Profile& profile, const FittedSkeleton& fitted, const std::string& avatarName,
                             ScalingMethod method, const TrackerOffsets* offsets, const std::string& walkinMode) {
    const Measurements& m = profile.measurements;
    Json out = {{"schema", "fitted-avatars export 1"},
                {"avatar", avatarName},
                {"method", scalingMethodName(method)},
                {"uniform_scale", fitted.uniformScale},
                {"eye_height_fitted", fitted.skeleton.eyeHeight},
                {"measurements",
                 {{"eye_height", m.eyeHeight},
                  {"root_height", m.rootHeight},
                  {"left_foot_height", m.leftFootHeight},
                  {"right_foot_height", m.rightFootHeight},
                  {"arm_length_left", m.armLengthLeft},
                  {"arm_length_right", m.armLengthRight},
                  {"leg_length", m.legLength},
                  {"torso_length", m.torsoLength},
                  {"neck_length", m.neckLength},
                  {"eyes_length", m.eyesLength},
                  {"shoulder_width", m.shoulderWidth}}},
                {"head_center", vec(profile.headCenter)}};
    Json chains = Json::array();
    for (const ChainReport& c : fitted.chains)
        chains.push_back({{"chain", c.chain}, {"original", c.original}, {"fitted", c.fitted}, {"target", c.target}});
    out["chains"] = chains;
    if (offsets)
        out["offsets"] = {{"walkin", walkinMode},
                          {"root", pose(offsets->root, "hips")},
                          {"left_foot", pose(offsets->leftFoot, "leftFoot")},
                          {"right_foot", pose(offsets->rightFoot, "rightFoot")}};
    return out.dump();
}

}  // namespace fa
