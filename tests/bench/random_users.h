#pragma once
// The simulated population the accuracy commands share: user i of `users` has a stature spread
// evenly over [minStature, maxStature] and proportions drawn from `seed`: shoulder width, arm
// length (each arm its own), hip and knee heights, the neck's place in the head, how far the
// shoulders rise with the arms.
#include <cstdint>
#include <random>

#include "simulated_body.h"

namespace fa::bench {

inline SimulatedBody randomBody(std::uint64_t seed, int i, int users, double shrugScale = 1.0,
                                double minStature = 1.2, double maxStature = 2.1) {
    std::mt19937_64 rng(seed * 7919 + 17);
    auto uniform = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
    // Eye height ~ 0.93 stature.
    const double stature = minStature + (maxStature - minStature) * (users > 1 ? i / double(users - 1) : 0.5);
    SimulatedBody b = scaledStandardBody(0.93 * stature);
    const double s = b.eyeHeight / 1.62;
    b.shoulderWidth *= uniform(0.85, 1.15);
    b.armLengthLeft *= uniform(0.93, 1.07);
    b.armLengthRight = b.armLengthLeft + uniform(-0.02, 0.02) * s;  // asymmetric arms
    b.hipHeight *= uniform(0.95, 1.05);
    b.kneeHeight = b.hipHeight * uniform(0.52, 0.56);
    b.neckBehindEyes *= uniform(0.85, 1.15);
    b.neckBelowEyes *= uniform(0.9, 1.1);
    b.shoulderRise = shrugScale * uniform(0.008, 0.02) * s;
    return b;
}

}  // namespace fa::bench
