#include "pose_solver_turns.h"

#include <cmath>

namespace fa::spine {

// glm::slerp(identity, q, t) written out without its acos and three sines for t one of the
// shares 1, 1/2 and 1/3 (any other t: one atan2 and a sine and cosine). With half angle a
// (cos a = w, sin a = |v|), q^t = (cos ta, v sin ta / sin a):
//   t = 1/2: cos(a/2) = sqrt((1 + w) / 2) and sin(a/2) / sin a = 1 / (2 cos(a/2));
//   t = 1/3: y = cos(a/3) solves 4y^3 - 3y = w (the triple-angle formula) on [cos(pi/6), 1],
//            and sin(a/3) / sin a = 1 / (3 - 4 sin^2(a/3)) = 1 / (4y^2 - 1).
// Newton's method on the cubic from a second-order start (error at most 0.007 at a = pi/2,
// about (1 - w)^3 for small turns) converges to rounding in three steps.
Quat fractionOf(const Quat& q, double t) {
    if (t == 1.0) return q;
    const Vec3 v(q.x, q.y, q.z);
    if (t == 0.5) {
        const double y = std::sqrt(0.5 * (1.0 + q.w));
        const Vec3 u = v * (0.5 / y);
        return Quat(y, u.x, u.y, u.z);
    }
    if (std::abs(t - 1.0 / 3.0) < 1e-15) {
        const double e = 1.0 - q.w;
        double y = 1.0 - e / 9.0 - 4.0 * e * e / 243.0;
        for (int step = 0; step < 3; ++step) y -= (4.0 * y * y * y - 3.0 * y - q.w) / (12.0 * y * y - 3.0);
        const Vec3 u = v * (1.0 / (4.0 * y * y - 1.0));
        return Quat(y, u.x, u.y, u.z);
    }
    const double s = glm::length(v);  // sin(half angle)
    if (!(s > 1e-300)) return Quat(1, 0, 0, 0);
    const double half = t * std::atan2(s, q.w);
    const Vec3 axis = v * (std::sin(half) / s);
    return Quat(std::cos(half), axis.x, axis.y, axis.z);
}

}  // namespace fa::spine
