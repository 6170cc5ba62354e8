#pragma once
// The basketball game of the embodiment exercises (§4.2.2, "Motion only phase"): a coloured
// ball to grab with the hand of its colour (left red, right blue) and drop into a basket that
// appears at a random place in the room, so the user watches the avatar's arms. Pure game
// state, stepped each frame with the hands; the renderer draws what it says.
#include <array>
#include <cstdint>
#include <random>

#include "pose.h"

namespace fa {

struct BasketballRoom {
    Vec3 centre{0.0};            // where the user stands, stage space (floor)
    Vec3 forward{0, 0, -1};      // toward the mirror, horizontal
    double reach = 0.9;          // baskets appear 0.4 m to this far from the centre
};

class BasketballGame {
public:
    enum class Hand { Left, Right };
    struct Ball {
        Hand colour = Hand::Left;  // the hand that may hold it: left red, right blue
        Vec3 position{0.0};        // stage space, its centre
        bool held = false;
    };
    static constexpr double kBallRadius = 0.09;
    static constexpr double kBasketRadius = 0.16;  // the rim, horizontal
    static constexpr double kGrabReach = 0.13;     // hand to ball centre

    BasketballGame(const BasketballRoom& room, std::uint64_t seed);

    // One frame: each hand's palm (stage space) and whether its trigger is held.
    void update(const std::array<Vec3, 2>& palms, const std::array<bool, 2>& triggers);

    const Ball& ball() const { return ball_; }
    Vec3 basket() const { return basket_; }  // centre of the rim, stage space
    int score() const { return score_; }
    int misses() const { return misses_; }          // balls let go outside the basket
    int wrongHand() const { return wrongHand_; }    // grabs tried with the other hand
    // The next ball and basket without playing this one (neither in nor missed), as the game
    // draws them from its seed: what a script that must know the rounds ahead walks through
    // on a copy (sim_exercises.cpp, the simulator runtime's user).
    void skipRound() { newRound(); }

private:
    void newRound();

    BasketballRoom room_;
    std::mt19937_64 rng_;
    Ball ball_;
    Vec3 basket_{0.0};
    std::array<bool, 2> wasPressed_{};
    int score_ = 0, misses_ = 0, wrongHand_ = 0;
};

}  // namespace fa
