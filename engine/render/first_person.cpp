#include "first_person.h"

namespace fa::render {

std::vector<bool> firstPersonHeadJoints(const Avatar& avatar) {
    const Skeleton& s = avatar.skeleton;
    const int top = avatar.firstPersonJoint >= 0 ? avatar.firstPersonJoint : s.bone[index(HumanBone::Head)];
    std::vector<bool> head(s.joints.size(), false);
    for (size_t j = 0; j < s.joints.size(); ++j)  // parents come first
        head[j] = static_cast<int>(j) == top || (s.joints[j].parent >= 0 && head[s.joints[j].parent]);
    return head;
}

FirstPersonSplit splitForFirstPerson(FirstPersonUse use, const std::vector<AvatarVertex>& vertices,
                                     const std::vector<std::uint32_t>& indices, const std::vector<bool>& headJoints) {
    FirstPersonSplit out;
    if (use == FirstPersonUse::Both) out.both = indices;
    if (use == FirstPersonUse::ThirdPersonOnly) out.thirdPersonOnly = indices;
    if (use == FirstPersonUse::FirstPersonOnly) out.firstPersonOnly = indices;
    if (use != FirstPersonUse::Auto) return out;
    auto ofTheHead = [&](std::uint32_t i) {
        const AvatarVertex& v = vertices[i];
        float w = 0;
        for (int k = 0; k < 4; ++k)
            if (v.joints[k] < headJoints.size() && headJoints[v.joints[k]]) w += v.weights[k];
        return w >= kHeadWeight;
    };
    for (size_t t = 0; t + 2 < indices.size(); t += 3) {
        const bool head = ofTheHead(indices[t]) || ofTheHead(indices[t + 1]) || ofTheHead(indices[t + 2]);
        std::vector<std::uint32_t>& into = head ? out.thirdPersonOnly : out.both;
        into.insert(into.end(), indices.begin() + t, indices.begin() + t + 3);
    }
    return out;
}

}  // namespace fa::render
