#pragma once
// The touch-your-body prompts of the embodiment exercises (§4.2.2, "Attention only phase"):
// "touch your left knee with your right hand", detected from the avatar's own joints, so what
// counts is what the user sees in the mirror: the avatar's hand on the avatar's knee.
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "humanoid.h"

namespace fa {

struct TouchPrompt {
    HumanBone hand;    // LeftHand or RightHand: the wrist joint; the palm is taken ahead of it
    HumanBone target;  // the joint to touch
    std::string text;  // "Touch your left knee with your right hand"
};

// Every prompt a person can do standing: each hand to the knees, the opposite shoulder and
// elbow, the head, the chest and the hips. Never a hand to its own elbow.
const std::vector<TouchPrompt>& touchPrompts();

// Follows one prompt after another, in a shuffled order drawn from `seed`, each met when the
// palm stays within `reach` of the target for `hold` seconds.
class TouchPromptSequence {
public:
    explicit TouchPromptSequence(std::uint64_t seed, double reach = 0.12, double hold = 0.3);

    const TouchPrompt& current() const { return order_[next_ % order_.size()]; }
    int completed() const { return completed_; }

    // One frame: the avatar's joints (stage space, by skeleton index) and the time in seconds.
    // Returns true when this frame completed the current prompt (the next one is then current).
    bool update(const Skeleton& skeleton, const std::vector<glm::dmat4>& world, double time);
    // Passes over the current prompt without counting it (one the user gave up on).
    void skip();

    // The palm: 8 cm ahead of the wrist along the hand bone (toward its first child), the
    // point that touches. Exposed for the tests and the UI's marker.
    static Vec3 palm(const Skeleton& skeleton, const std::vector<glm::dmat4>& world, HumanBone hand);

private:
    std::vector<TouchPrompt> order_;
    size_t next_ = 0;
    int completed_ = 0;
    double reach_, hold_;
    std::optional<double> touchingSince_;
};

}  // namespace fa
