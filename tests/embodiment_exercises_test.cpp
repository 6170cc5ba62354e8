// The embodiment exercises' logic (§4.2.2): the touch-your-body prompts detected on the
// avatar's joints, and the basketball game's rules.
#include <gtest/gtest.h>

#include <set>

#include "basketball_game.h"
#include "procedural_avatar.h"
#include "touch_prompts.h"

namespace fa {
namespace {

TEST(TouchPrompts, EveryPromptIsOneAPersonCanDo) {
    std::set<std::string> texts;
    for (const TouchPrompt& p : touchPrompts()) {
        texts.insert(p.text);
        const bool left = p.hand == HumanBone::LeftHand;
        EXPECT_NE(p.target, left ? HumanBone::LeftLowerArm : HumanBone::RightLowerArm) << p.text;
        EXPECT_NE(p.target, left ? HumanBone::LeftUpperArm : HumanBone::RightUpperArm) << p.text;
        EXPECT_NE(p.text.find(left ? "left hand" : "right hand"), std::string::npos) << p.text;
    }
    EXPECT_EQ(texts.size(), touchPrompts().size());
    EXPECT_TRUE(texts.count("Touch your left knee with your right hand"));
    EXPECT_GE(texts.size(), 14u);
}

TEST(TouchPrompts, MetWhenThePalmStaysOnTheTargetLongEnough) {
    const Skeleton s = makeProceduralSkeleton(*presetProportions("SA_male"), "SA_male");
    std::vector<glm::dmat4> world = modelTransforms(s);
    TouchPromptSequence sequence(3);
    const TouchPrompt first = sequence.current();
    const Vec3 target(world[s.bone[index(first.target)]][3]);
    // Move the whole hand (wrist and fingers) so its palm lands 5 cm from the target.
    const Vec3 palm = TouchPromptSequence::palm(s, world, first.hand);
    const Vec3 shift = target + Vec3(0.05, 0, 0) - palm;
    std::vector<int> handJoints{s.bone[index(first.hand)]};
    for (size_t j = 0; j < s.joints.size(); ++j)
        for (size_t k = 0; k < handJoints.size(); ++k)
            if (s.joints[j].parent == handJoints[k]) {
                handJoints.push_back(int(j));
                break;
            }
    std::vector<glm::dmat4> touching = world;
    for (int j : handJoints) touching[j][3] += glm::dvec4(shift, 0.0);
    EXPECT_NEAR(glm::distance(TouchPromptSequence::palm(s, touching, first.hand), target), 0.05, 1e-9);

    EXPECT_FALSE(sequence.update(s, world, 0.0));      // hand at the side: not touching
    EXPECT_FALSE(sequence.update(s, touching, 1.0));   // touching starts
    EXPECT_FALSE(sequence.update(s, touching, 1.2));   // 0.2 s: not yet
    EXPECT_FALSE(sequence.update(s, world, 1.25));     // let go: starts over
    EXPECT_FALSE(sequence.update(s, touching, 1.3));
    EXPECT_FALSE(sequence.update(s, touching, 1.5));
    EXPECT_TRUE(sequence.update(s, touching, 1.61));   // held 0.31 s
    EXPECT_EQ(sequence.completed(), 1);
    EXPECT_NE(sequence.current().text, first.text);    // on to the next prompt

    // The same seed gives the same order; seeds differ in where they start.
    EXPECT_EQ(TouchPromptSequence(3).current().text, first.text);
    std::set<std::string> firsts;
    for (std::uint64_t seed = 1; seed <= 10; ++seed) firsts.insert(TouchPromptSequence(seed).current().text);
    EXPECT_GE(firsts.size(), 3u);
}

std::array<Vec3, 2> hands(const Vec3& left, const Vec3& right) { return {left, right}; }

TEST(Basketball, GrabWithTheBallsHandAndDropItInTheBasket) {
    BasketballRoom room;
    room.centre = Vec3(2.0, 0.0, -1.0);
    room.forward = Vec3(1, 0, 0);
    BasketballGame game(room, 7);
    const Vec3 rest(2.0, 1.0, -1.0);
    for (int round = 0; round < 20; ++round) {
        const BasketballGame::Ball ball = game.ball();
        const int own = ball.colour == BasketballGame::Hand::Left ? 0 : 1;
        std::array<Vec3, 2> palms = hands(rest, rest);
        // The other hand tries first: refused.
        palms[1 - own] = ball.position;
        game.update(palms, {own == 1, own == 0});
        EXPECT_FALSE(game.ball().held);
        EXPECT_EQ(game.wrongHand(), round + 1);
        game.update(palms, {false, false});
        // A trigger already held when the hand arrives does not grab: it takes a press.
        palms = hands(rest, rest);
        std::array<bool, 2> held{};
        held[own] = true;
        game.update(palms, held);
        palms[own] = ball.position;
        game.update(palms, held);
        EXPECT_FALSE(game.ball().held);
        game.update(palms, {false, false});
        // Grab, carry over the rim, let go.
        game.update(palms, held);
        ASSERT_TRUE(game.ball().held) << round;
        const Vec3 basket = game.basket();
        palms[own] = basket + Vec3(0.05, 0.1, 0.0);
        game.update(palms, held);
        EXPECT_EQ(game.ball().position, palms[own]);  // the ball follows the hand
        game.update(palms, {false, false});
        EXPECT_EQ(game.score(), round + 1);
        EXPECT_FALSE(game.ball().held);
        // Baskets lie within the room's reach, between hip and head height.
        const Vec3 b = game.basket() - room.centre;
        EXPECT_LE(std::hypot(b.x, b.z), room.reach + 1e-9);
        EXPECT_GE(std::hypot(b.x, b.z), 0.4 - 1e-9);
        EXPECT_GE(b.y, 0.8);
        EXPECT_LE(b.y, 1.4);
    }
    // A ball let go away from the basket is a miss.
    const BasketballGame::Ball ball = game.ball();
    const int own = ball.colour == BasketballGame::Hand::Left ? 0 : 1;
    std::array<Vec3, 2> palms = hands(rest, rest);
    palms[own] = ball.position;
    std::array<bool, 2> held{};
    held[own] = true;
    game.update(palms, held);
    palms[own] = game.basket() + Vec3(0.5, 0, 0);
    game.update(palms, held);
    game.update(palms, {false, false});
    EXPECT_EQ(game.misses(), 1);
    EXPECT_EQ(game.score(), 20);
}

}  // namespace
}  // namespace fa
