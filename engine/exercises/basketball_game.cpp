#include "basketball_game.h"

#include <cmath>

namespace fa {

namespace {

double uniform(std::mt19937_64& rng, double a, double b) {
    return a + (b - a) * (static_cast<double>(rng() >> 11) * 0x1.0p-53);
}

}  // namespace

BasketballGame::BasketballGame(const BasketballRoom& room, std::uint64_t seed) : room_(room), rng_(seed) {
    room_.forward.y = 0;
    room_.forward = glm::length(room_.forward) > 1e-9 ? glm::normalize(room_.forward) : Vec3(0, 0, -1);
    newRound();
}

void BasketballGame::newRound() {
    const Vec3 right = glm::cross(room_.forward, Vec3(0, 1, 0));
    // The ball on a stand in front of the user, toward its hand's side; the basket anywhere
    // around the user but behind them, at a height between the hips and the head.
    ball_.colour = (rng_() & 1) ? Hand::Right : Hand::Left;
    const double side = ball_.colour == Hand::Right ? 1.0 : -1.0;
    ball_.position = room_.centre + 0.45 * room_.forward + 0.25 * side * right + Vec3(0, 1.0, 0);
    ball_.held = false;
    const double angle = uniform(rng_, -2.0, 2.0);  // radians either side of the mirror
    const double distance = uniform(rng_, 0.4, room_.reach);
    const Vec3 direction = std::cos(angle) * room_.forward + std::sin(angle) * right;
    basket_ = room_.centre + distance * direction + Vec3(0, uniform(rng_, 0.8, 1.4), 0);
}

void BasketballGame::update(const std::array<Vec3, 2>& palms, const std::array<bool, 2>& triggers) {
    const int own = ball_.colour == Hand::Left ? 0 : 1;
    for (int h = 0; h < 2; ++h) {
        const bool pressed = triggers[h] && !wasPressed_[h];
        wasPressed_[h] = triggers[h];
        if (!pressed || ball_.held) continue;
        if (glm::distance(palms[h], ball_.position) > kGrabReach) continue;
        if (h == own) ball_.held = true;
        else ++wrongHand_;
    }
    if (!ball_.held) return;
    ball_.position = palms[own];
    if (triggers[own]) return;
    // Let go: in if the ball is over the rim and not far above or below it.
    const Vec3 d = ball_.position - basket_;
    const bool in = std::hypot(d.x, d.z) < kBasketRadius && std::abs(d.y) < 0.2;
    if (in) ++score_;
    else ++misses_;
    newRound();
}

}  // namespace fa
