#include "touch_prompts.h"

#include <algorithm>

namespace fa {

const std::vector<TouchPrompt>& touchPrompts() {
    static const std::vector<TouchPrompt> prompts = [] {
        struct Target {
            HumanBone bone;
            const char* words;
            int side;  // -1 left, +1 right, 0 middle
        };
        const Target targets[] = {{HumanBone::LeftLowerLeg, "left knee", -1},   {HumanBone::RightLowerLeg, "right knee", 1},
                                  {HumanBone::LeftUpperArm, "left shoulder", -1}, {HumanBone::RightUpperArm, "right shoulder", 1},
                                  {HumanBone::LeftLowerArm, "left elbow", -1},  {HumanBone::RightLowerArm, "right elbow", 1},
                                  {HumanBone::Head, "head", 0},                 {HumanBone::Chest, "chest", 0},
                                  {HumanBone::LeftUpperLeg, "left hip", -1},    {HumanBone::RightUpperLeg, "right hip", 1}};
        std::vector<TouchPrompt> out;
        for (int hand = -1; hand <= 1; hand += 2)
            for (const Target& t : targets) {
                const bool elbow = t.bone == HumanBone::LeftLowerArm || t.bone == HumanBone::RightLowerArm;
                const bool shoulder = t.bone == HumanBone::LeftUpperArm || t.bone == HumanBone::RightUpperArm;
                // A hand reaches neither its own elbow nor, comfortably, its own shoulder.
                if ((elbow || shoulder) && t.side == hand) continue;
                out.push_back({hand < 0 ? HumanBone::LeftHand : HumanBone::RightHand, t.bone,
                               std::string("Touch your ") + t.words + " with your " + (hand < 0 ? "left" : "right") + " hand"});
            }
        return out;
    }();
    return prompts;
}

TouchPromptSequence::TouchPromptSequence(std::uint64_t seed, double reach, double hold)
    : order_(touchPrompts()), reach_(reach), hold_(hold) {
    std::mt19937_64 rng(seed);
    for (size_t i = order_.size(); i > 1; --i) std::swap(order_[i - 1], order_[rng() % i]);
}

Vec3 TouchPromptSequence::palm(const Skeleton& s, const std::vector<glm::dmat4>& world, HumanBone hand) {
    const int j = s.bone[index(hand)];
    const Vec3 wrist(world[j][3]);
    for (size_t c = 0; c < s.joints.size(); ++c)
        if (s.joints[c].parent == j) {
            const Vec3 toward = Vec3(world[c][3]) - wrist;
            const double length = glm::length(toward);
            if (length > 1e-6) return wrist + toward * (std::min(0.08, 2.0 * length) / length);
        }
    return wrist;  // a hand without fingers: the wrist itself
}

void TouchPromptSequence::skip() {
    ++next_;
    touchingSince_.reset();
}

bool TouchPromptSequence::update(const Skeleton& s, const std::vector<glm::dmat4>& world, double time) {
    const TouchPrompt& p = current();
    if (!s.has(p.target) || !s.has(p.hand)) {  // an avatar without that joint: skip the prompt
        ++next_;
        touchingSince_.reset();
        return false;
    }
    const double distance = glm::distance(palm(s, world, p.hand), Vec3(world[s.bone[index(p.target)]][3]));
    if (distance > reach_) {
        touchingSince_.reset();
        return false;
    }
    if (!touchingSince_) touchingSince_ = time;
    if (time - *touchingSince_ < hold_) return false;
    ++completed_;
    ++next_;
    touchingSince_.reset();
    return true;
}

}  // namespace fa
